"""What the figures share: saving a figure with its caption (captions.json), figure names after the
dissertation, a run's settings from its scenario.yaml for a caption, a cloud's two views."""
import json
import math
import os

import matplotlib.pyplot as plt
import numpy as np

from .vocabulary import parameter, value_label


# ---------------------------------------------------------------------------------------------
# Output: every figure with its caption.

CAPTIONS = {}


def save(fig, out_dir, name, caption):
    os.makedirs(out_dir, exist_ok=True)
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out_dir, f"{name}.{ext}"), dpi=120, metadata={"Date": None} if ext == "svg" else {})
    plt.close(fig)
    CAPTIONS[name] = caption
    print(os.path.join(out_dir, name + ".{png,svg}"))


def write_captions(out_dir):
    if not CAPTIONS:
        return
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, "captions.json"), "w", encoding="utf-8") as f:
        json.dump(CAPTIONS, f, ensure_ascii=False, indent=1, sort_keys=True)
        f.write("\n")
    print(os.path.join(out_dir, "captions.json"))


def ordinal(k):
    return f"{k}" + ("th" if 10 <= k % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(k % 10, "th"))


def cf(reference):
    return f" (cf. dissertation {reference})" if reference else ""


def figure_name(reference, base):
    """fig8-11_<base> for "Fig 8-11", table9-1_<base> for "Table 9-1", else <base>."""
    if not reference:
        return base
    kind, number_ = reference.split()[:2]
    return f"{'fig' if kind.startswith('Fig') else 'table'}{number_}_{base}"


# ---------------------------------------------------------------------------------------------
# A run's settings, read from its scenario.yaml (block style, as 'grove run' writes it).

def read_scenario(folder):
    """Dotted key → value text of the run's scenario.yaml; {} where there is none."""
    path = os.path.join(folder, "scenario.yaml")
    if not os.path.exists(path):
        return {}
    flat, stack = {}, []
    with open(path) as f:
        for raw in f:
            line = raw.split(" #")[0].rstrip()
            if not line.strip() or line.lstrip().startswith(("#", "-")) or ":" not in line:
                continue
            indent = len(line) - len(line.lstrip())
            key, _, value = line.strip().partition(":")
            stack = [(i, k) for i, k in stack if i < indent]
            dotted = ".".join([k for _, k in stack] + [key])
            if value.strip():
                flat[dotted] = value.strip()
            else:
                stack.append((indent, key))
    return flat


def settings_text(scenario, keys):
    """'label = value' of the keys the run has, for a caption."""
    parts = [f"{parameter(k)[0]} = {value_label(k, scenario[k])}" for k in keys if k in scenario]
    return ("Settings: " + "; ".join(parts) + ".") if parts else ""


# ---------------------------------------------------------------------------------------------
# A cloud's two views, for the LADAR's figures.

def above_and_side(xs, ys, zs, width=10.0, band=0.0, turn=False):
    """A figure for a cloud: the view from above (x, y) over the side view (along the cloud's
    longest direction, z), each as tall as its extent at the figure's width, band inches more
    at the top (for a legend); the side view's horizontal coordinate of each point, increasing
    to the right of the view from above; and whether that view is turned a quarter (with turn, a
    cloud longer north–south than east–west is drawn with north to the right: draw y, x on it)."""
    turned = bool(turn and len(xs) and np.ptp(ys) > np.ptp(xs))
    if turned:
        xs, ys = ys, xs
    angle = principal_angle(xs, ys)
    along = (xs - xs.mean()) * math.cos(angle) + (ys - ys.mean()) * math.sin(angle)
    along = -along if math.cos(angle) < 0 else along
    top_h = width * np.ptp(ys) / max(np.ptp(xs), 1e-6) if len(xs) else 3
    side_h = width * np.ptp(zs) / max(np.ptp(along), 1e-6) if len(xs) else 2
    fig, (ax, side) = plt.subplots(2, 1, figsize=(width, min(12, max(2, top_h) + max(1.2, side_h) + 1.6) + band),
                                   gridspec_kw={"height_ratios": [max(2, top_h), max(1.2, side_h)]})
    ax.set_xlabel("y north (m)" if turned else "x east (m)", fontsize=8)
    ax.set_ylabel("x east (m), down" if turned else "y north (m)", fontsize=8)
    if turned:
        ax.invert_yaxis()  # north to the right puts east down
    side.set_xlabel("along the cloud's longest direction (m)", fontsize=8)
    side.set_ylabel("z up (m)", fontsize=8)
    side.set_title("from the side", fontsize=8)
    return fig, ax, side, along, turned


def principal_angle(xs, ys):
    if len(xs) < 2:
        return 0.0
    c = np.cov(np.vstack([xs, ys]))
    return 0.5 * math.atan2(2 * c[0, 1], c[0, 0] - c[1, 1])
