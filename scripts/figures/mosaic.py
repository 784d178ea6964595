"""A run's mosaics: on the true panorama and as made, and their camera paths."""
import csv
import math
import os

import matplotlib.pyplot as plt
import numpy as np

from .common import save, settings_text
from .vocabulary import METHOD_ORDER, MOSAIC_METHODS, method_label, number


MOSAIC_SETTINGS = ("platform.vehicle.speed_mps", "platform.vehicle.vibration.amplitude_m",
                   "platform.vehicle.camera_mount.y_m", "platform.vehicle.camera_mount.roll_deg")


def mosaic_note(score):
    parts = []
    if number(score.get("path_error_px")) is not None:
        parts.append(f"path error {score['path_error_px']:.1f} px")
    if number(score.get("ssim")) is not None:
        parts.append(f"SSIM {score['ssim']:.3f}, PSNR {score['psnr_db']:.1f} dB")
    elif score.get("registration", "ok") != "ok":
        parts.append(str(score["registration"]))
    if number(score.get("seam_discord")) is not None:
        parts.append(f"seam discord {score['seam_discord']:.1f}")
    return " — " + "; ".join(parts) if parts else ""


def cropped(image):
    """An RGBA image cut to the box of its opaque pixels (a mosaic's canvas is mostly empty)."""
    if image.ndim == 3 and image.shape[2] == 4:
        rows = np.where(image[:, :, 3].max(axis=1) > 0)[0]
        cols = np.where(image[:, :, 3].max(axis=0) > 0)[0]
        if len(rows) and len(cols):
            return image[rows[0]:rows[-1] + 1, cols[0]:cols[-1] + 1]
    return image


def image_rows(rows, out_dir, name, title, caption, crop):
    """Images one above the other, each under its title ((title, path or None) rows), each row as
    tall as its image at the figure's width."""
    images = [cropped(plt.imread(p)) if crop and p else plt.imread(p) if p else None for _, p in rows]
    width = 11.0
    heights = [max(0.5, width * im.shape[0] / im.shape[1]) if im is not None else 0.4 for im in images]
    fig, axes = plt.subplots(len(rows), 1, figsize=(width, sum(heights) + 0.45 * len(rows) + 0.6), squeeze=False,
                             gridspec_kw={"height_ratios": heights})
    for ax, (label, _), im in zip(axes[:, 0], rows, images):
        if im is not None:
            ax.imshow(im)
            label += f" ({im.shape[1]}×{im.shape[0]} px)"
        else:
            ax.text(0.5, 0.5, "no image", ha="center", va="center", fontsize=8, transform=ax.transAxes)
        ax.set_title(label, fontsize=8)
        ax.set_xticks([]), ax.set_yticks([])
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    save(fig, out_dir, name, caption)


def mosaic_path_figure(path_csv, out_dir, settings):
    paths = {}
    with open(path_csv, newline="") as f:
        for r in csv.DictReader(f):
            paths.setdefault(r["method"], []).append(r)
    if not paths:
        return
    fig, ax = plt.subplots(figsize=(9, 3.8))
    first = next(iter(paths.values()))
    ax.plot([float(r["true_x_px"]) for r in first], [float(r["true_y_px"]) for r in first], "k-", lw=2, label="truth")
    for m in [m for m in METHOD_ORDER if m in paths] + sorted(set(paths) - set(METHOD_ORDER)):
        ax.plot([number(r["x_px"]) or math.nan for r in paths[m]], [number(r["y_px"]) or math.nan for r in paths[m]],
                label=f"{method_label(m)} ({len(paths[m])} frames)")
    ax.invert_yaxis()
    ax.set_xlabel("x (mosaic px)", fontsize=8)
    ax.set_ylabel("y (mosaic px, down)", fontsize=8)
    ax.set_title("camera path: each method against the true image motion (cf. dissertation Fig 7-8)", fontsize=9)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    save(fig, out_dir, "fig7-8_mosaic_path",
         "The camera's path through the mosaic (px) as each method estimated it, against the true image motion (black). "
         + settings)


def mosaic_figures(folder, out_dir, metrics, scenario):
    """The true panorama above each method's mosaic registered onto it (Fig 7-9), the mosaics as
    made, and each method's path against the true one (Fig 7-8)."""
    settings = settings_text(scenario, MOSAIC_SETTINGS)
    truth = os.path.join(folder, "truth", "panorama.png")
    registered = [m for m in MOSAIC_METHODS if os.path.exists(os.path.join(folder, "mosaic", "registered", m + ".png"))]
    if os.path.exists(truth):
        rows = [("true panorama (pushbroom along the path)", truth)]
        rows += [(method_label(m) + mosaic_note(metrics.get(m, {})), os.path.join(folder, "mosaic", "registered", m + ".png"))
                 for m in registered]
        rows += [(method_label(m) + mosaic_note(metrics.get(m, {})) + " (not registered)", None)
                 for m in MOSAIC_METHODS if m in metrics and m not in registered]
        image_rows(rows, out_dir, "fig7-9_mosaics_on_truth",
                   "each method's mosaic registered onto the true panorama (cf. dissertation Fig 7-9)",
                   "The true panorama of the canopy face (top) and each method's mosaic registered onto it, with its path "
                   "error, SSIM and PSNR against the truth (canopy pixels) and seam discord (cf. Fig 7-9: the crop-edge "
                   "method's frontal view beside a panorama program's). " + settings, crop=False)
    shown = [m for m in MOSAIC_METHODS if os.path.exists(os.path.join(folder, "mosaic", m + ".png"))]
    if shown:
        image_rows([(method_label(m) + mosaic_note(metrics.get(m, {})), os.path.join(folder, "mosaic", m + ".png"))
                    for m in shown], out_dir, "mosaics", "the mosaics as made, each cut to its covered area",
                   "Each method's mosaic as it made it, cut to the box of its covered (opaque) pixels and scaled to the figure's "
                   "width (each one's size in px in its title). " + settings, crop=True)
    path_csv = os.path.join(folder, "mosaic", "path.csv")
    if os.path.exists(path_csv):
        mosaic_path_figure(path_csv, out_dir, settings)
