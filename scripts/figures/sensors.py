"""What a run's sensors saw, from the frames and the truth alone: camera frames beside their true
depth and ids, the LADAR's true returns by what they hit."""
import math
import os

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import LogNorm

from .common import above_and_side, ordinal, save, settings_text
from .vocabulary import FRUIT_CLASS, ID_CLASSES, LEAF_CLASS, OTHER_CLASS, TREE_COLOURS, number
from .volumetry import LADAR_SETTINGS


def read_png(path):
    """A PNG's samples as stored: 16-bit greyscale as integers (not scaled to 0–1, as plt.imread
    would), RGBA8 as raw bytes (no premultiplication, no colour management)."""
    from PIL import Image  # matplotlib's own dependency
    with Image.open(path) as image:
        return np.array(image)


def decode_ids(rgba):
    """The 32-bit ids of an ids PNG: little-endian over R, G, B, A (R the low byte)."""
    b = rgba.astype(np.uint32)
    return b[..., 0] | b[..., 1] << 8 | b[..., 2] << 16 | b[..., 3] << 24


def class_colours(classes):
    """An RGB image (0–1) of an array of id classes, in ID_CLASSES's colours."""
    table = np.array([matplotlib.colors.to_rgb(ID_CLASSES.get(c, OTHER_CLASS)[1]) for c in range(16)])
    return table[classes]


def class_handles(counts, total, marker=False, with_n=False):
    """Legend entries for the classes, each with its share of the total (and n), "none" where absent."""
    handles = []
    for c, (label, colour) in list(ID_CLASSES.items()) + [(None, OTHER_CLASS)]:
        n = counts.get(c, 0) if c is not None else sum(v for k, v in counts.items() if k not in ID_CLASSES)
        if c is None and not n:
            continue
        share = f"{100 * n / total:.2g} %" if n and total else "none"
        label = f"{label}: " + (f"{n} ({share})" if with_n and n else share)
        handles.append(plt.Line2D([], [], marker="o", ls="none", color=colour, label=label) if marker
                       else matplotlib.patches.Patch(facecolor=colour, edgecolor="0.5", lw=0.4, label=label))
    return handles


def frame_times(folder):
    path = os.path.join(folder, "truth", "camera_poses.tum")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [float(line.split()[0]) for line in f if line.strip() and not line.startswith("#")]


def camera_frame_names(folder):
    camera = os.path.join(folder, "camera")
    if not os.path.isdir(camera):
        return []
    return sorted(f for f in os.listdir(camera) if len(f) == 10 and f[:6].isdigit() and f.endswith(".png"))


CAMERA_SETTINGS = {"vehicle": ("platform.type", "sensors.camera.preset", "sensors.camera.fps", "platform.vehicle.speed_mps",
                               "grove.light.sun"),
                   "arm": ("platform.type", "sensors.camera.preset", "platform.arm.path.shots", "grove.light.sun")}


def image_grid(nrows, ncols, aspect, image_w=3.7, gap=0.12, left=0.45, right=0.1, top=0.5, bottom=0.3):
    """A figure of nrows × ncols image axes, each image_w inches wide and aspect (height / width)
    as tall, gap inches apart, with margins in inches; and key(column, below, tall): the box
    (x0, y0, width, height in figure fractions) under the bottom image of that column, below
    inches under it and tall inches high."""
    image_h = image_w * aspect
    width = left + ncols * image_w + (ncols - 1) * gap + right
    height = top + nrows * image_h + (nrows - 1) * gap + bottom
    fig = plt.figure(figsize=(width, height))
    axes = np.array([[fig.add_axes(((left + j * (image_w + gap)) / width, (height - top - (i + 1) * image_h - i * gap) / height,
                                    image_w / width, image_h / height)) for j in range(ncols)] for i in range(nrows)])

    def key(column, below, tall):
        return ((left + column * (image_w + gap)) / width, (bottom - below - tall) / height, image_w / width, tall / height)
    return fig, axes, key


DEPTH_LOG_RATIO = 10  # the farthest depth shown over the nearest beyond which the scale is logarithmic


def sensor_camera_figure(folder, out_dir, scenario, names):
    """The first, middle and last frame, a row each: the RGB as delivered, the true depth on one
    colour scale (no surface: no data) and the true ids by class."""
    picked = list(dict.fromkeys((names[0], names[len(names) // 2], names[-1])))
    times = frame_times(folder)
    frames = []
    for name in picked:
        truth = [os.path.join(folder, "truth", kind, name) for kind in ("depth", "ids")]
        depth = read_png(truth[0]).astype(float) / 1000.0 if os.path.exists(truth[0]) else None  # mm → m
        if depth is not None:
            depth[depth == 0] = math.nan  # 0: no surface
        ids = decode_ids(read_png(truth[1])) if os.path.exists(truth[1]) else None
        frames.append((int(name[:6]), plt.imread(os.path.join(folder, "camera", name)), depth, ids))
    valid = np.concatenate([d[~np.isnan(d)] for _, _, d, _ in frames if d is not None] or [np.zeros(0)])
    lo, hi = (float(valid.min()), float(np.percentile(valid, 99.5))) if len(valid) else (0.0, 1.0)
    classes = np.concatenate([(i >> 28).ravel() for _, _, _, i in frames if i is not None] or [np.zeros(0, np.uint32)])
    counts = dict(zip(*(v.tolist() for v in np.unique(classes, return_counts=True))))
    height, width = frames[0][1].shape[:2]
    depth_pixels = sum(d.size for _, _, d, _ in frames if d is not None)
    no_surface = f"{100 * (depth_pixels - len(valid)) / depth_pixels:.2g} % of the pixels" if depth_pixels else "no depth"
    fig, axes, key = image_grid(len(frames), 3, height / width, top=0.6, bottom=1.05)
    cmap = matplotlib.colormaps["viridis"].copy()
    cmap.set_bad("0.82")
    log = hi > DEPTH_LOG_RATIO * lo  # near leaves and a far background: a log scale keeps both apart
    norm = LogNorm(vmin=lo, vmax=hi) if log else matplotlib.colors.Normalize(vmin=lo, vmax=hi)
    shown = None
    for row, (number_, rgb, depth, ids) in enumerate(frames):
        panels = (rgb, depth, None if ids is None else class_colours(ids >> 28))
        for ax, image in zip(axes[row], panels):
            if image is None:
                ax.text(0.5, 0.5, "no truth for this frame", ha="center", va="center", fontsize=8, transform=ax.transAxes)
            elif image is depth:
                shown = ax.imshow(image, cmap=cmap, norm=norm, interpolation="nearest")
            else:
                ax.imshow(image, interpolation="nearest")
            ax.set_xticks([]), ax.set_yticks([])
        when = f"\nt = {times[number_]:.2f} s" if number_ < len(times) else ""
        axes[row][0].set_ylabel(f"frame {number_}{when}", fontsize=8)
    for ax, title in zip(axes[0], ("RGB frame as delivered (camera/)", "true depth along the optical axis (truth/depth/)",
                                   "true ids by class (truth/ids/)")):
        ax.set_title(title, fontsize=8)
    axes[-1][0].set_xlabel(f"{width}×{height} px, lens distortion as delivered", fontsize=7)
    if shown is not None:
        bar = fig.colorbar(shown, cax=fig.add_axes(key(1, 0.3, 0.14)), orientation="horizontal",
                           extend="max" if valid.max() > hi else "neither")
        bar.set_label("depth (m" + (", log" if log else "") + "); light grey: no surface", fontsize=7)
        if log:
            ticks = [t for t in (0.1, 0.2, 0.3, 0.5, 0.7, 1, 2, 3, 5, 7, 10, 20, 30, 50, 70, 100, 200) if lo <= t <= hi]
            bar.set_ticks(ticks, labels=[f"{t:g}" for t in ticks])
            bar.ax.minorticks_off()
        bar.ax.tick_params(labelsize=7)
    if len(classes):
        x0, y0, w, _ = key(2, 0.1, 0.0)
        fig.legend(handles=class_handles(counts, len(classes)), loc="upper center", bbox_to_anchor=(x0 + w / 2, y0),
                   ncol=3, fontsize=6.5, frameon=False, title="class: share of the pixels shown", title_fontsize=7)
    fig.suptitle(f"what the camera saw: {len(frames)} of {len(names)} frames with their true depth and ids", fontsize=9)
    save(fig, out_dir, "sensor_camera_frames",
         ("The first, middle and last" if len(frames) == 3 else "All") + f" of the run's {len(names)} camera frames (frames "
         f"{', '.join(str(f[0]) for f in frames)}; {width}×{height} px), a row each: the RGB frame as delivered, its true "
         f"depth along the optical axis (truth/depth/, mm stored, drawn in m on one " + ("logarithmic " if log else "")
         + f"scale for all rows, {lo:.2f}–{hi:.2f} m" + (", the farthest 0.5 % beyond it at the top colour" if valid.max() > hi else "")
         + f"; light grey: no surface, not 0: {no_surface}) and its true ids by class (truth/ids/, the 32-bit id little-endian over "
         "RGBA, class = id >> 28), with each class's share of the pixels shown. "
         + settings_text(scenario, CAMERA_SETTINGS.get(scenario.get("platform.type"), CAMERA_SETTINGS["vehicle"])))


LADAR_PATTERN_SETTINGS = {"line_2d": ("sensors.ladar.pattern", "sensors.ladar.beams", "sensors.ladar.fov_deg"),
                          "spinning_3d": ("sensors.ladar.pattern", "sensors.ladar.channels", "sensors.ladar.azimuth_steps")}
LADAR_RETURN_LIMIT = 200000  # returns drawn at most: beyond, every k-th
RASTERIZE_OVER = 20000  # points: drawn as an image inside the SVG beyond this many


def read_ladar_returns(path, max_range):
    """Each true return's point (o + range·d, n×3), id and scan; a beam at the maximum range (or
    beyond) has no return. And the number of beams and of scans (with a return or not)."""
    with open(path) as f:
        header = f.readline().strip().split(",")
        table = np.loadtxt(f, delimiter=",", ndmin=2)
    if not len(table):
        return np.zeros((0, 3)), np.zeros(0, np.int64), np.zeros(0), 0, 0
    col = {name: table[:, k] for k, name in enumerate(header)}
    max_range = max_range if max_range is not None else col["range_m"].max()
    hit = col["range_m"] < max_range - 1e-6
    o = np.column_stack([col["ox_m"], col["oy_m"], col["oz_m"]])[hit]
    d = np.column_stack([col["dx"], col["dy"], col["dz"]])[hit]
    return (o + col["range_m"][hit, None] * d, col["id"][hit].astype(np.int64), col["scan"][hit], len(table),
            len(set(col["scan"].tolist())))


def sensor_ladar_figure(folder, out_dir, scenario):
    """The true returns from above and from the side, coloured by what they hit: each class in its
    colour, the leaves a colour per tree."""
    points, ids, scans, beams, all_scans = read_ladar_returns(os.path.join(folder, "truth", "ladar_clean.csv"),
                                                   number(scenario.get("sensors.ladar.max_range_m")))
    if not len(points):
        return
    step = max(1, math.ceil(len(points) / LADAR_RETURN_LIMIT))
    shown, shown_ids = points[::step], ids[::step]
    classes, trees = shown_ids >> 28, (shown_ids >> 16) & 0xfff
    all_classes = ids >> 28
    leaf_trees = sorted(set(((ids[all_classes == LEAF_CLASS] >> 16) & 0xfff).tolist()))
    size = 1.5 if len(shown) > 5000 else 4.0  # points' area; fruit's, more
    layers = [(classes == c, ID_CLASSES.get(c, OTHER_CLASS)[1], 6 * size if c == FRUIT_CLASS else size)
              for c in sorted(set(classes.tolist())) if c != LEAF_CLASS]
    tree_colour = {t: TREE_COLOURS[k % len(TREE_COLOURS)] for k, t in enumerate(leaf_trees)}  # neighbours differ
    layers += [((classes == LEAF_CLASS) & (trees == t), tree_colour[t], size) for t in leaf_trees]
    layers.sort(key=lambda layer: layer[2])  # fruit on top
    counts = dict(zip(*(v.tolist() for v in np.unique(all_classes, return_counts=True))))
    entries = len([c for c in counts if c != LEAF_CLASS]) + (len(leaf_trees) if len(leaf_trees) <= 8 else 1)
    band = 0.5 + 0.2 * math.ceil(entries / 4)  # inches for the title and the legend
    fig, ax, side, along, turned = above_and_side(shown[:, 0], shown[:, 1], shown[:, 2], band=band, turn=True)
    above = (shown[:, 1], shown[:, 0]) if turned else (shown[:, 0], shown[:, 1])
    for view, h, v in ((ax, *above), (side, along, shown[:, 2])):
        for mask, colour, size in layers:
            view.scatter(h[mask], v[mask], s=size, c=colour, lw=0, rasterized=len(shown) > RASTERIZE_OVER)
        view.set_aspect("equal")
        view.tick_params(labelsize=7)
        view.grid(True, alpha=0.3)
    ax.set_title("from above" + (", north to the right" if turned else ""), fontsize=8)
    handles = [h for h in class_handles(counts, len(ids), marker=True, with_n=True) if not h.get_label().endswith("none")]
    handles = [h for h in handles if not h.get_label().startswith(ID_CLASSES[LEAF_CLASS][0] + ":")]
    if len(leaf_trees) <= 8:
        tree_of_leaf = (ids[all_classes == LEAF_CLASS] >> 16) & 0xfff
        handles += [plt.Line2D([], [], marker="o", ls="none", color=tree_colour[t],
                               label=f"leaves of tree {t}: {int((tree_of_leaf == t).sum())}") for t in leaf_trees]
    elif leaf_trees:
        handles.append(plt.Line2D([], [], marker="o", ls="none", color=TREE_COLOURS[0],
                                  label=f"leaves: a colour per tree ({len(leaf_trees)} trees)"))
    fig.suptitle("what the LADAR saw: its true returns (truth/ladar_clean.csv) by what they hit", fontsize=9)
    height = fig.get_figheight()
    fig.legend(handles=handles, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, 1 - 0.3 / height), ncol=min(4, len(handles)),
               frameon=False, title=f"what the returns hit (n = {len(ids)} returns)", title_fontsize=7)
    fig.tight_layout(rect=(0, 0, 1, 1 - band / height))
    hit = ", ".join(f"{ID_CLASSES.get(c, OTHER_CLASS)[0]} {n}" for c, n in counts.items())
    save(fig, out_dir, "sensor_ladar_cloud",
         f"The LADAR's true returns (truth/ladar_clean.csv: point = origin + range · direction; n = {len(ids)} returns of "
         f"{beams} beams in {all_scans} scans, {len(set(scans.tolist()))} of them with a return; a beam at the maximum range "
         f"has no return and is left "
         f"out" + (f"; every {ordinal(step)} return drawn" if step > 1 else "") + ") from above and from the side, at equal "
         f"aspect, coloured by the class of what each hit (the leaves a colour per tree, {len(leaf_trees)} trees): "
         f"{hit}. " + settings_text(scenario, LADAR_PATTERN_SETTINGS.get(scenario.get("sensors.ladar.pattern"), ())
                                    + tuple(k for k in LADAR_SETTINGS if k != "sensors.ladar.beams")
                                    + ("sensors.ladar.rate_hz", "sensors.ladar.max_range_m")))


def sensor_figures(folder, out_dir, scenario):
    names = camera_frame_names(folder)
    if names:
        sensor_camera_figure(folder, out_dir, scenario, names)
    if os.path.exists(os.path.join(folder, "truth", "ladar_clean.csv")):
        sensor_ladar_figure(folder, out_dir, scenario)
