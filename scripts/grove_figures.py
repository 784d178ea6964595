#!/usr/bin/python3
"""Figures of a Virtual Grove run or sweep folder, made from its CSV and JSON files alone.

usage: grove_figures.py DIR

A sweep folder (summary.csv): with a seed axis (summary_by_seed.csv), each metric as mean ± 95 %
interval over the seeds against the parameter with the most values, every other swept axis as
lines or facets; for every swept parameter, each method's median 3D error against
it (the other parameters at their first value); with two or more, each pair of them as a family
of curves (the real front end and the truth control apart); and the reconstruction views (true vs
reconstructed vertices) at the parameter's smallest and largest value. A run folder
(metrics.json): each method's errors, and its reconstruction view. Writes DIR/figures/*.png, *.svg.
"""
import csv
import json
import math
import os
import struct
import sys

try:
    import matplotlib
except ImportError:
    sys.exit("grove figures: matplotlib is missing for /usr/bin/python3; run scripts/install-deps.sh "
             "(Debian's python3-matplotlib)")

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

plt.rcParams["svg.hashsalt"] = "virtual-grove"  # byte-identical SVGs from the same data
NODATA = -9999.0  # the GeoTIFFs' NoData (app/gis_layers.h)
FLOOR_M = 1e-6  # errors below 1 µm (exact up to rounding) are drawn at 1 µm on the log scale
SCENARIO_SECTIONS = ("name", "seed", "grove", "platform", "sensors", "scan", "pipeline")
METHOD_ORDER = ("plucker", "plucker_tracks", "dlt", "bundle_adjusted", "eight_point", "eight_point_ransac", "opencv_5pt")
LABELS = {"plucker": "Plücker lines", "plucker_tracks": "Plücker lines, N-view tracks", "dlt": "DLT (OpenCV)", "eight_point": "8-point",
          "eight_point_ransac": "8-point + RANSAC", "opencv_5pt": "5-point (OpenCV)",
          "bundle_adjusted": "bundle adjusted"}


def save(fig, out_dir, name):
    os.makedirs(out_dir, exist_ok=True)
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out_dir, f"{name}.{ext}"), dpi=120, metadata={"Date": None} if ext == "svg" else {})
    plt.close(fig)
    print(os.path.join(out_dir, name + ".{png,svg}"))


def number(text):
    try:
        value = float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


# What a sweep's figures plot against each parameter: (file name, column pattern with {} for the
# method, or a list of (legend, column), axis label, log).
FAMILIES = (("error", "recon.{}.median_error_m", "median 3D error (m; < 1 µm drawn at 1 µm)", True),
            ("volume_error", "volumetry.volume_error_pct.{}", "mean |volume error| (%)", False),
            ("tracking_error", "tracking.{}.endpoint_error_px", "mean endpoint error (px)", False),
            ("tracking_held", "tracking.{}.held_fraction", "share of hidden frames held within 3 px", False),
            ("fruit_f1", "detection.{}.all.f1", "fruit F1, one to one (chance_*: uniform detections)", False),
            ("fruit_recall_ripe", "detection.{}.all.ripe.recall", "ripe fruit recall", False),
            ("fruit_recall_unripe", "detection.{}.all.unripe.recall", "unripe fruit recall", False),
            ("mosaic_path_error", "mosaic.{}.path_error_px", "mean camera-path error (px)", False),
            ("mosaic_drift", "mosaic.{}.drift_px_per_10m", "vertical drift against the truth (px per 10 m)", False),
            ("mosaic_deviation", "mosaic.{}.vertical_deviation_px_per_10m", "the mosaic's own vertical deviation (px per 10 m)", False),
            ("mosaic_ssim", "mosaic.{}.ssim", "SSIM against the true panorama (canopy)", False),
            ("mosaic_psnr", "mosaic.{}.psnr_db", "PSNR against the true panorama (dB, canopy)", False),
            ("mosaic_seam_discord", "mosaic.{}.seam_discord", "grey-level discord along the seams", False),
            ("fruit_precision", "detection.{}.all.precision", "fruit precision, one to one", False))
VOLUME_METHODS = ("delaunay", "convex_hull", "alpha_shape")
MOSAIC_METHODS = ("crop_edge", "crop_edge_gps", "homography_chain", "opencv_scans")
LABELS.update({"crop_edge": "crop edge (ch. 7)", "crop_edge_gps": "crop edge, levelled by GPS", "homography_chain": "homography chain",
               "opencv_scans": "OpenCV Stitcher (SCANS)"})
LABELS.update({"leaf_points": "leaf-detection points (Table 5-1)", "chance_leaf_points": "chance (leaf points' count)",
               "shape": "round leaf patches", "colour": "orange colour", "chance_shape": "chance (shape's count)",
               "chance_colour": "chance (colour's count)"})
LABELS.update({"delaunay": "Delaunay tetrahedra (A-19)", "convex_hull": "convex hull", "alpha_shape": "alpha shape",
               "lk": "Lucas–Kanade", "active_mesh": "active mesh", "active_tree": "multilayered active tree", "ripe": "ripe", "unripe": "unripe (green)",
               "lk_nodes": "Lucas–Kanade on the nodes", "active_mesh_as_printed": "active mesh, α as printed (6-3)",
               "active_tree_per_layer_noise": "active tree, less noise higher up",
               "active_tree_upper_layers": "active tree, upper layers",
               "active_tree_per_layer_noise_upper_layers": "active tree (less noise higher up), upper layers"})


def methods_of(columns, pattern="recon.{}.median_error_m"):
    prefix, suffix = pattern.split("{}")
    found = {c[len(prefix):len(c) - len(suffix)] for c in columns
             if c.startswith(prefix) and c.endswith(suffix) and "." not in c[len(prefix):len(c) - len(suffix)]}
    order = (METHOD_ORDER + VOLUME_METHODS + ("lk", "lk_nodes", "active_mesh", "active_mesh_as_printed", "active_tree",
                                              "active_tree_per_layer_noise", "ripe", "unripe") + MOSAIC_METHODS)
    return [m for m in order if m in found] + sorted(found - set(order))


def as_axis_value(text):
    value = number(text)
    if value is not None:
        return value
    return {"false": 0.0, "true": 1.0}.get(text)


def reconstruction_view(ax, vertices_csv, methods, title):
    """True vertices (grey) and each method's estimates, on the plane the truth spreads most in."""
    rows = {}
    with open(vertices_csv, newline="") as f:
        for r in csv.DictReader(f):
            rows.setdefault(r["method"], []).append(r)
    truth = [(float(r["true_x_m"]), float(r["true_y_m"]), float(r["true_z_m"])) for r in rows.get(methods[0], [])]
    if not truth:
        ax.set_title(title + " (no vertices)")
        return
    # Seen from the side: the axis the vertices spread most along, and the one they spread least
    # along (the depth of a canopy patch), where triangulation errors show.
    spread = [max(p[i] for p in truth) - min(p[i] for p in truth) for i in range(3)]
    order = sorted(range(3), key=lambda i: -spread[i])
    a, b = order[0], order[2]
    names = "xyz"
    step = max(1, len(truth) // 4000)
    ax.scatter([p[a] for p in truth][::step], [p[b] for p in truth][::step], s=2, c="0.6", label="truth")
    for m in methods:
        est = [(float(r["x_m"]), float(r["y_m"]), float(r["z_m"])) for r in rows.get(m, [])][::step]
        ax.scatter([p[a] for p in est], [p[b] for p in est], s=2, label=LABELS.get(m, m))
    lo = [min(p[i] for p in truth) for i in (a, b)]
    hi = [max(p[i] for p in truth) for i in (a, b)]
    margin = [0.25 * (h - l) + 0.01 for l, h in zip(lo, hi)]
    ax.set_xlim(lo[0] - margin[0], hi[0] + margin[0])
    ax.set_ylim(lo[1] - margin[1], hi[1] + margin[1])
    ax.set_aspect("equal")
    ax.set_xlabel(f"{names[a]} (m)")
    ax.set_ylabel(f"{names[b]} (m)")
    ax.set_title(title)
    ax.legend(markerscale=4, fontsize=7, loc="upper right")


# Swept keys drawn in the unit a reader expects: (axis label, factor from the key's own unit).
PARAMETERS = {"pipeline.reconstruct.pixel_noise_px": ("feature noise (px: uniform ± or Gaussian σ)", 1.0),
              "pipeline.reconstruct.max_matches_per_pair": ("correspondences per pair", 1.0),
              "platform.arm.reported_pose_error.position_m": ("per-frame pose error (mm: σ, or the bound)", 1000.0),
              "platform.arm.reported_pose_error.bias_position_m": ("reported-pose bias (in)", 1.0 / 0.0254),
              "pipeline.tracking.dropout": ("per-frame dropout (%)", 100.0),
              "pipeline.tracking.noise_px": ("measurement noise σ (px)", 1.0),
              "pipeline.tracking.measurement": ("measurement", 1.0),
              "grove.occluders.spacing_m": ("swaying occluders, spacing (m; 0: none)", 1.0),
              "grove.light.sun": ("sun", 1.0)}
M_TO_IN = 1.0 / 0.0254
GRID_METRICS = (("median_error_m", "median 3D error (in)", M_TO_IN, True),
                ("aligned_median_error_m", "median after per-pair alignment (in)", M_TO_IN, True),
                ("outlier_share", "share of points off by > 1 in", 1.0, False))
GRID_METHODS = ("plucker", "plucker_tracks", "eight_point", "eight_point_ransac")
FIG_8_11_IN = 6.3264  # the dissertation's 8-point error at ±4 px from 15 in


def parameter_label(key):
    return PARAMETERS.get(key, (key, 1.0))


def sweep_grid_figures(folder, rows, columns, params, out_dir):
    """Two swept parameters at once: each metric against one, a line for each value of the other,
    a column per method; the real front end (recon) and the truth control (recon_control) apart.
    With more parameters, the rest sit at their first value (said in the title)."""
    first = {p: rows[0][p] for p in params}
    for p in params:
        for q in params:
            values_p = list(dict.fromkeys(r[p] for r in rows))
            values_q = list(dict.fromkeys(r[q] for r in rows))
            if q == p or len(values_p) < 2 or not 2 <= len(values_q) <= 8:
                continue
            if not all(as_axis_value(v) is not None for v in values_p):
                continue
            others = [o for o in params if o not in (p, q)]
            subset = [r for r in rows if all(r[o] == first[o] for o in others)]
            xs = [as_axis_value(v) for v in values_p]
            spans_decades = min(xs) > 0 and max(xs) >= 20 * min(xs)  # e.g. 8 … 1000 correspondences
            label_p, scale_p = parameter_label(p)
            label_q, scale_q = parameter_label(q)
            for section, title in (("recon", "the run's front end"), ("recon_control", "truth-correspondence control")):
                methods = [m for m in GRID_METHODS if f"{section}.{m}.median_error_m" in columns]
                if not methods:
                    continue
                fig, axes = plt.subplots(len(GRID_METRICS), len(methods), figsize=(3.6 * len(methods), 2.9 * len(GRID_METRICS)),
                                         squeeze=False, sharex=True)
                for j, m in enumerate(methods):
                    matches = next((r.get(f"{section}.{m}.matches", "") for r in subset if r.get(f"{section}.{m}.matches")), "")
                    for i, (key, ylabel, factor, log) in enumerate(GRID_METRICS):
                        ax = axes[i][j]
                        column = f"{section}.{m}.{key}"
                        drawn = []
                        for v in sorted(values_q, key=lambda x: as_axis_value(x) if as_axis_value(x) is not None else 0):
                            line = sorted((r for r in subset if r[q] == v), key=lambda r: as_axis_value(r[p]))
                            pts = [(as_axis_value(r[p]) * scale_p, number(r.get(column, ""))) for r in line]
                            pts = [(x, max(y * factor, FLOOR_M * factor) if log else y * factor) for x, y in pts if y is not None]
                            q_value = as_axis_value(v)
                            legend = f"{q_value * scale_q:g}" if q_value is not None else v
                            ax.plot([x for x, _ in pts], [y for _, y in pts], marker="o", ms=3, label=legend)
                            drawn += [y for _, y in pts]
                        if log:
                            ax.set_yscale("log")
                            if drawn and max(drawn) < 1.5 * min(drawn):  # flat: a decade each side, not ticks at 1e-6
                                ax.set_ylim(min(drawn) / 10, max(drawn) * 10)
                        if spans_decades:
                            ax.set_xscale("log")
                        if key == "median_error_m" and m.startswith("eight_point") and "pipeline.reconstruct.pixel_noise_px" in params:
                            ax.axhline(FIG_8_11_IN, color="0.3", ls="--", lw=0.8)
                            ax.annotate("Fig 8-11: 6.33 in at ±4 px", (0.02, FIG_8_11_IN), xycoords=("axes fraction", "data"),
                                        fontsize=6, va="bottom")
                        if key == "median_error_m" and p.endswith("bias_position_m"):
                            xs = sorted(x * scale_p for x in (as_axis_value(v) for v in values_p) if x > 0)
                            ax.plot(xs, xs, color="0.3", ls="--", lw=0.8)
                            ax.annotate("error = the bias", (xs[-1], xs[-1]), fontsize=6, ha="right", va="bottom")
                        if i == 0:
                            ax.set_title(f"{LABELS.get(m, m)}" + (f" ({matches})" if matches else ""), fontsize=9)
                        if j == 0:
                            ax.set_ylabel(ylabel, fontsize=8)
                        if i == len(GRID_METRICS) - 1:
                            ax.set_xlabel(label_p, fontsize=8)
                        ax.tick_params(labelsize=7)
                        ax.grid(True, which="both", alpha=0.3)
                axes[-1][-1].legend(title=label_q, fontsize=6, title_fontsize=6, loc="best")
                n = [number(r.get(f"{section}.{methods[0]}.points", "")) for r in subset]
                n = [x for x in n if x is not None]
                fixed = ", ".join(f"{parameter_label(o)[0]} = {first[o]}" for o in others)
                fig.suptitle(f"{title}: " + ", ".join(GRID_METRICS[i][1].split(" (")[0] for i in range(len(GRID_METRICS))) +
                             f" vs {label_p.split(' (')[0]}, by {label_q.split(' (')[0]}" +
                             (f"\n(n per point: {int(min(n))}–{int(max(n))} for {LABELS.get(methods[0], methods[0])})" if n else "") +
                             (f"\n({fixed})" if fixed else "") + "; errors under 1 µm (exact) drawn at 1 µm", fontsize=9)
                fig.tight_layout()
                save(fig, out_dir, f"{section}_vs_{p.split('.')[-1]}_by_{q.split('.')[-1]}")


def sweep_figures(folder):
    with open(os.path.join(folder, "summary.csv"), newline="") as f:
        reader = csv.DictReader(f)
        columns = reader.fieldnames or []
        rows = [r for r in reader if r["status"] == "done"]
    if not rows:
        sys.exit(f"{folder}/summary.csv: no finished point to draw")
    params = [c for c in columns if c.split(".")[0] in SCENARIO_SECTIONS]
    out_dir = os.path.join(folder, "figures")
    seed_figures(folder, out_dir)
    fruit_detection_table(folder, rows, params, out_dir)
    if len(params) >= 2:
        sweep_grid_figures(folder, rows, columns, params, out_dir)
    first = {p: rows[0][p] for p in params}
    for p in params:
        values = list(dict.fromkeys(r[p] for r in rows))  # first-seen order: the sweep's own
        if len(values) < 2:
            continue
        numeric = all(as_axis_value(v) is not None for v in values)
        if numeric:
            values.sort(key=as_axis_value)
        position = {v: (as_axis_value(v) if numeric else i) for i, v in enumerate(values)}
        others = [q for q in params if q != p]
        line = sorted((r for r in rows if all(r[q] == first[q] for q in others)), key=lambda r: position[r[p]])
        fixed = ", ".join(f"{q.split('.')[-1]}={first[q]}" for q in others)
        short = p.split(".")[-1]
        for name, pattern, label, log in FAMILIES:
            if isinstance(pattern, str):
                series = [(LABELS.get(m, m), pattern.format(m)) for m in methods_of(columns, pattern)]
            else:
                series = [(title, column) for title, column in pattern if column in columns]
            if not series:
                continue
            fig, ax = plt.subplots(figsize=(6, 4))
            for title, column in series:
                pts = [(position[r[p]], number(r.get(column, ""))) for r in line]
                pts = [(x, max(y, FLOOR_M) if log else y) for x, y in pts if y is not None]
                ax.plot([x for x, _ in pts], [y for _, y in pts], marker="o", label=title)
            if log:
                ax.set_yscale("log")
            if not numeric:
                ax.set_xticks(range(len(values)), values)
            ax.set_xlabel(p)
            ax.set_ylabel(label)
            ax.set_title(f"{label.split(' (')[0]} vs {short}" + (f"\n({fixed})" if fixed else ""), fontsize=9)
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=8)
            fig.tight_layout()
            save(fig, out_dir, f"{name}_vs_{short}")
        # The reconstruction at both ends of this parameter's range.
        recon_methods = methods_of(columns)
        if recon_methods:
            fig, axes = plt.subplots(1, 2, figsize=(11, 4.8))
            shown = [m for m in ("plucker", "eight_point") if m in recon_methods] or recon_methods[:2]
            for ax, r in zip(axes, (line[0], line[-1])):
                vertices = os.path.join(folder, r["point"], "recon", "vertices.csv")
                if os.path.exists(vertices):
                    reconstruction_view(ax, vertices, shown, f"{short} = {r[p]}")
            fig.tight_layout()
            save(fig, out_dir, "reconstruction_" + short)


# What a sweep with a seed axis draws from summary_by_seed.csv, each as mean ± 95 % interval over
# the seeds: (file name, section, metric under the method, axis label).
SEED_METRICS = (("tracking_median", "tracking", "median_error_px", "median endpoint error (px)"),
                ("tracking_p95", "tracking", "p95_error_px", "p95 endpoint error (px)"),
                ("tracking_drift", "tracking", "drift_px", "error at each track's end (px)"),
                ("tracking_growth", "tracking", "error_growth_px_per_frame", "error growth with a track's age (px/frame)"),
                ("tracking_held", "tracking", "held_fraction", "share of hidden frames held within 3 px"),
                ("tracking_lifetime", "tracking", "mean_lifetime_frames", "mean lifetime (frames)"),
                ("tracking_common_median", "tracking_common", "median_error_px", "median endpoint error, common pairs (px)"),
                ("tracking_common_p95", "tracking_common", "p95_error_px", "p95 endpoint error, common pairs (px)"),
                ("fruit_f1", "detection", "all.f1", "fruit F1, one to one (chance_*: uniform detections)"),
                ("recon_error", "recon", "median_error_m", "median 3D error (m)"),
                ("mosaic_path_error", "mosaic", "path_error_px", "mean camera-path error (px)"))


def seed_figures(folder, out_dir):
    """summary_by_seed.csv: each metric against the swept parameter with the most values, a line
    (mean ± 95 % interval over the seeds) for each value of the next, a column per method and a
    row per combination of the other parameters, so that every swept axis is drawn."""
    path = os.path.join(folder, "summary_by_seed.csv")
    if not os.path.exists(path):
        return
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        columns = reader.fieldnames or []
        rows = list(reader)
    params = [c for c in columns if c.split(".")[0] in SCENARIO_SECTIONS and c != "seed"]
    if not rows or not params:
        return
    values = {p: list(dict.fromkeys(r[p] for r in rows)) for p in params}
    for p in params:
        if all(as_axis_value(v) is not None for v in values[p]):
            values[p].sort(key=as_axis_value)
    numeric = [p for p in params if all(as_axis_value(v) is not None for v in values[p]) and len(values[p]) >= 2]
    if not numeric:
        return
    x_param = max(numeric, key=lambda p: len(values[p]))
    rest = [p for p in params if p != x_param and len(values[p]) >= 2]
    line_param = next((p for p in rest if len(values[p]) <= 8), None)
    facet_params = [p for p in rest if p != line_param]
    facets = [{}]
    for p in facet_params:
        facets = [dict(f, **{p: v}) for f in facets for v in values[p]]
    label_x, scale_x = parameter_label(x_param)
    label_line, scale_line = parameter_label(line_param) if line_param else ("", 1.0)
    counts = [int(number(r["seeds"])) for r in rows if number(r.get("seeds", "")) is not None]  # seeds per combination
    seeds = f"{min(counts)}" if counts and min(counts) == max(counts) else f"{min(counts)}–{max(counts)}" if counts else "?"
    for name, section, metric, ylabel in SEED_METRICS:
        suffix = f".{metric}.mean"
        methods = methods_of(columns, f"{section}.{{}}{suffix}")
        if not methods:
            continue
        # A row per facet, a column per method; one facet wraps its methods four to a row.
        cells = [(facet, m) for facet in facets for m in methods]
        ncols = len(methods) if len(facets) > 1 else min(4, len(methods))
        nrows = math.ceil(len(cells) / ncols)
        fig, axes = plt.subplots(nrows, ncols, figsize=(3.4 * ncols, 2.6 * nrows + 0.8), squeeze=False, sharex=True, sharey="row")
        for ax in axes.flat[len(cells):]:
            ax.set_visible(False)
        for index, (facet, m) in enumerate(cells):
            i, j = divmod(index, ncols)
            subset = [r for r in rows if all(r[p] == v for p, v in facet.items())]
            ax = axes[i][j]
            column = f"{section}.{m}.{metric}"
            for v in (values[line_param] if line_param else [None]):
                line = sorted((r for r in subset if line_param is None or r[line_param] == v), key=lambda r: as_axis_value(r[x_param]))
                pts = [(as_axis_value(r[x_param]) * scale_x, number(r.get(column + ".mean", "")), number(r.get(column + ".ci95", "")))
                       for r in line]
                pts = [(x, y, e or 0.0) for x, y, e in pts if y is not None]
                if not pts:
                    continue
                legend = None
                if line_param:
                    value = as_axis_value(v)
                    legend = f"{value * scale_line:g}" if value is not None else v
                ax.errorbar([x for x, _, _ in pts], [y for _, y, _ in pts], yerr=[e for _, _, e in pts], marker="o", ms=3,
                            capsize=2, lw=1, label=legend)
            ax.set_title(LABELS.get(m, m), fontsize=8)
            if j == 0:
                where = ", ".join(f"{parameter_label(p)[0].split(' (')[0]} = {v}" for p, v in facet.items())
                ax.set_ylabel(ylabel + (f"\n{where}" if where else ""), fontsize=7)
            if index + ncols >= len(cells):
                ax.set_xlabel(label_x, fontsize=8)
                ax.xaxis.set_tick_params(labelbottom=True)
            ax.tick_params(labelsize=7)
            ax.grid(True, alpha=0.3)
        if line_param:
            axes[0][ncols - 1].legend(title=label_line, fontsize=6, title_fontsize=6, loc="best")
        fig.suptitle(f"{ylabel}: mean ± 95 % interval over {seeds} seeds per point", fontsize=9)
        fig.tight_layout()
        save(fig, out_dir, f"seeds_{name}")


PLY_TYPES = {"char": "b", "uchar": "B", "short": "h", "ushort": "H", "int": "i", "uint": "I", "float": "f", "double": "d",
             "int8": "b", "uint8": "B", "int16": "h", "uint16": "H", "int32": "i", "uint32": "I", "float32": "f",
             "float64": "d"}


T95 = (12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
       2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042)  # as app/sweep.cc


def mean_ci(values):
    """Mean and the two-sided 95 % Student-t half-width (None for fewer than two values)."""
    values = [v for v in values if v is not None]
    if not values:
        return None, None
    m = sum(values) / len(values)
    if len(values) < 2:
        return m, None
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1))
    return m, (T95[len(values) - 2] if len(values) - 1 <= len(T95) else 1.96) * sd / math.sqrt(len(values))


def fruit_detection_table(folder, rows, params, out_dir):
    """fruit_detection_table.md: per detector, lighting and class, P, R and F1 as mean ± 95 % over the
    seeds, chance's beside them, and the F1 margin over chance paired by seed; a detector beats chance
    in a cell when the margin's interval lies above 0."""
    lighting_param = "grove.light.sun_azimuth_deg"
    if "seed" not in params or f"detection.shape.all.f1" not in rows[0]:
        return
    others = [p for p in params if p not in ("seed", lighting_param)]
    groups = {}
    for r in rows:
        groups.setdefault(tuple(r[p] for p in others), []).append(r)
    def fmt(m, ci):
        if m is None:
            return "—"
        text = f"{m:.3f}".replace("-0.000", "0.000")  # a sum that rounds to zero from below
        return text if ci is None else f"{text} ± {ci:.3f}"
    lines = [f"# {os.path.basename(os.path.normpath(folder))}: fruit detection, one to one, beside chance", "",
             "Mean ± 95 % Student-t interval over the seeds; chance: as many detections per frame, uniform over the image,",
             "from its own stream. Margin: the detector's F1 less chance's, paired by seed (how many seeds it is above",
             "chance). Beats chance: the margin's interval lies above 0. n visible: fruit instances summed over the seeds.", ""]
    for key, group in sorted(groups.items()):
        if others:
            lines += ["**" + ", ".join(f"{parameter_label(p)[0]} = {v}" for p, v in zip(others, key)) + "**", ""]
        lines += ["| detector | lighting | class | seeds | n visible | P | R | F1 | chance F1 | margin | above chance | beats chance |",
                  "|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for detector in ("leaf_points", "shape", "colour"):
            for lighting in ("front_lit", "backlit"):
                for cls in ("ripe", "unripe"):
                    col = f"detection.{detector}.{lighting}.{cls}"
                    chance = f"detection.chance_{detector}.{lighting}.{cls}"
                    cell = [r for r in group if number(r.get(col + ".visible", "")) is not None]
                    if not cell:
                        continue
                    get = lambda r, c: number(r.get(c, ""))
                    p, r_, f1, cf1 = ([get(x, col + ".precision") for x in cell], [get(x, col + ".recall") for x in cell],
                                      [get(x, col + ".f1") for x in cell], [get(x, chance + ".f1") for x in cell])
                    margin = [a - b for a, b in zip(f1, cf1) if a is not None and b is not None]
                    mm, mci = mean_ci(margin)
                    beats = "—" if mm is None or mci is None else ("yes" if mm - mci > 0 else "no")
                    visible = sum(int(get(x, col + ".visible") or 0) for x in cell)
                    lines.append(f"| {detector} | {lighting} | {cls} | {len(cell)} | {visible} | {fmt(*mean_ci(p))} | "
                                 f"{fmt(*mean_ci(r_))} | {fmt(*mean_ci(f1))} | {fmt(*mean_ci(cf1))} | {fmt(mm, mci)} | "
                                 f"{sum(m > 0 for m in margin)}/{len(margin)} | {beats} |")
        lines.append("")
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, "fruit_detection_table.md"), "w") as f:
        f.write("\n".join(lines))
    print(os.path.join(out_dir, "fruit_detection_table.md"))


def read_ply_points(path, with_z=False):
    """x, y (and z) and the canopy label of a PLY cloud as 'grove run' writes it (binary little-endian,
    or ASCII as earlier versions wrote it)."""
    with open(path, "rb") as f:
        names, types, fmt, count = [], [], "ascii", 0
        for raw in f:
            line = raw.decode("ascii").strip()
            if line.startswith("format"):
                fmt = line.split()[1]
            elif line.startswith("property"):
                types.append(line.split()[1])
                names.append(line.split()[-1])
            elif line == "end_header":
                break
            elif line.startswith("element vertex"):
                count = int(line.split()[-1])
        body = f.read()
    ix, iy, iz = names.index("x"), names.index("y"), names.index("z")
    ic = names.index("canopy") if "canopy" in names else -1
    if fmt == "binary_little_endian":
        row = struct.Struct("<" + "".join(PLY_TYPES[t] for t in types))
        rows = row.iter_unpack(body[:count * row.size])
    else:
        rows = ([float(x) for x in line.split()] for line in body.decode("ascii").splitlines() if line.strip())
    xs, ys, zs, cs = [], [], [], []
    for v in rows:
        xs.append(float(v[ix])), ys.append(float(v[iy])), zs.append(float(v[iz]))
        cs.append(int(v[ic]) if ic >= 0 else -1)
    return (xs, ys, zs, cs) if with_z else (xs, ys, cs)


def volumetry_figures(folder, out_dir):
    """The cloud seen from above, coloured by canopy, over the true canopies; the variability map."""
    cloud = os.path.join(folder, "ladar", "points.ply")
    truth = os.path.join(folder, "truth", "canopies.csv")
    if not os.path.exists(cloud):
        return
    xs, ys, zs, cs = read_ply_points(cloud, with_z=True)
    step = max(1, len(xs) // 60000)
    ground = [i for i in range(0, len(xs), step) if cs[i] < 0]
    labelled = [i for i in range(0, len(xs), step) if cs[i] >= 0]
    # Top view, and the side view along the cloud's longest horizontal direction.
    fig, (ax, side) = plt.subplots(2, 1, figsize=(8, 8), gridspec_kw={"height_ratios": [3, 2]})
    ax.scatter([xs[i] for i in ground], [ys[i] for i in ground], s=0.3, c="0.75", label="ground / clutter")
    ax.scatter([xs[i] for i in labelled], [ys[i] for i in labelled], s=0.3, c=[cs[i] % 10 for i in labelled],
               cmap="tab10", vmin=0, vmax=9)
    has_truth = os.path.exists(truth)
    if has_truth:
        with open(truth, newline="") as f:
            for r in csv.DictReader(f):
                ax.add_patch(plt.Circle((float(r["x_m"]), float(r["y_m"])), float(r["footprint_radius_m"]),
                                        fill=False, color="k", lw=0.8))
    ax.set_aspect("equal")
    ax.set_xlabel("x east (m)")
    ax.set_ylabel("y north (m)")
    ax.set_title("LADAR returns by canopy (colour)" + (" over the true footprints (circles)" if has_truth else
                                                       " — a real log: no truth"), fontsize=9)
    n = len(xs)
    mx, my = sum(xs) / max(n, 1), sum(ys) / max(n, 1)
    sxx = sum((x - mx) ** 2 for x in xs[::step]); syy = sum((y - my) ** 2 for y in ys[::step])
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs[::step], ys[::step]))
    angle = 0.5 * math.atan2(2 * sxy, sxx - syy)
    along = [(xs[i] - mx) * math.cos(angle) + (ys[i] - my) * math.sin(angle) for i in range(n)]
    side.scatter([along[i] for i in ground], [zs[i] for i in ground], s=0.3, c="0.75")
    side.scatter([along[i] for i in labelled], [zs[i] for i in labelled], s=0.3, c=[cs[i] % 10 for i in labelled],
                 cmap="tab10", vmin=0, vmax=9)
    side.set_aspect("equal")
    side.set_xlabel("along the cloud's longest direction (m)")
    side.set_ylabel("z up (m)")
    fig.tight_layout()
    save(fig, out_dir, "volumetry_cloud")
    for name, title in (("volume_variability", "canopy volume variability: IDW of the convex-hull volumes (m³ per canopy)"),
                        ("canopy_volume", "canopy volume per cell (m³; the hulls' columns)")):
        raster = os.path.join(folder, "volumetry", name + ".tif")
        if not os.path.exists(raster):
            continue
        from PIL import Image  # matplotlib's own dependency; reads the Float32 GeoTIFF's pixels
        image = Image.open(raster).convert("F")
        pixels = list(image.getdata())
        values = [[v if v > NODATA else math.nan for v in pixels[j * image.width:(j + 1) * image.width]]
                  for j in range(image.height)]
        fig, ax = plt.subplots(figsize=(7, 4))
        shown = ax.imshow(values, cmap="viridis")
        fig.colorbar(shown, ax=ax, label="m³")
        ax.set_title(title + "; white: no data; north up, 1 px = 1 cell", fontsize=9)
        ax.set_xticks([]), ax.set_yticks([])
        fig.tight_layout()
        save(fig, out_dir, name)


def tracking_figures(folder, out_dir):
    """Endpoint error against the frames since detection (Figs 6-4, 6-14) and the lifetimes (Fig 6-1)."""
    by_age = os.path.join(folder, "tracking", "error_by_age.csv")
    if os.path.exists(by_age):
        series = {}
        with open(by_age, newline="") as f:
            for r in csv.DictReader(f):
                series.setdefault(r["tracker"], []).append((int(r["frames_since_start"]), float(r["mean_endpoint_error_px"])))
        fig, ax = plt.subplots(figsize=(6, 4))
        for tracker, pts in series.items():
            ax.plot([k for k, _ in pts], [e for _, e in pts], label=LABELS.get(tracker, tracker))
        ax.set_xlabel("frames since the feature was detected")
        ax.set_ylabel("mean endpoint error (px)")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        save(fig, out_dir, "tracking_error_by_age")
    lifetimes = os.path.join(folder, "tracking", "lifetimes.csv")
    if os.path.exists(lifetimes):
        values = {}
        with open(lifetimes, newline="") as f:
            for r in csv.DictReader(f):
                values.setdefault(r["tracker"], []).append(int(r["lifetime_frames"]))
        fig, ax = plt.subplots(figsize=(6, 4))
        top = max(max(v) for v in values.values())
        for tracker, v in values.items():
            ax.hist(v, bins=range(1, top + 2), alpha=0.6, label=LABELS.get(tracker, tracker))
        ax.set_xlabel("lifetime (frames)")
        ax.set_ylabel("features")
        ax.legend(fontsize=8)
        fig.tight_layout()
        save(fig, out_dir, "tracking_lifetimes")


def mosaic_note(score):
    parts = []
    if "path_error_px" in score:
        parts.append(f"path error {score['path_error_px']:.1f} px")
    if "ssim" in score:
        parts.append(f"SSIM {score['ssim']:.3f}, PSNR {score['psnr_db']:.1f} dB")
    elif score.get("registration", "ok") != "ok":
        parts.append(score["registration"])
    if "seam_discord" in score:
        parts.append(f"seam discord {score['seam_discord']:.1f}")
    return " — " + "; ".join(parts) if parts else ""


def image_rows(rows, row_height, out_dir, name):
    """Images one above the other, each under its title ((title, path or None) rows)."""
    fig, axes = plt.subplots(len(rows), 1, figsize=(11, row_height * len(rows)), squeeze=False)
    for ax, (title, image) in zip(axes[:, 0], rows):
        if image:
            ax.imshow(plt.imread(image))
        ax.set_title(title, fontsize=9)
        ax.set_xticks([]), ax.set_yticks([])
    fig.tight_layout()
    save(fig, out_dir, name)


def mosaic_figures(folder, out_dir, metrics):
    """The true panorama above each method's mosaic registered onto it (Fig 7-9), the mosaics as
    made, and each method's path against the true one (Fig 7-8)."""
    truth = os.path.join(folder, "truth", "panorama.png")
    registered = [m for m in MOSAIC_METHODS if os.path.exists(os.path.join(folder, "mosaic", "registered", m + ".png"))]
    if os.path.exists(truth):
        rows = [("true panorama (pushbroom along the path)", truth)]
        rows += [(LABELS.get(m, m) + mosaic_note(metrics.get(m, {})), os.path.join(folder, "mosaic", "registered", m + ".png"))
                 for m in registered]
        rows += [(LABELS.get(m, m) + mosaic_note(metrics.get(m, {})), None)
                 for m in MOSAIC_METHODS if m in metrics and m not in registered]
        image_rows(rows, 2.0, out_dir, "mosaics_on_truth")
    shown = [m for m in MOSAIC_METHODS if os.path.exists(os.path.join(folder, "mosaic", m + ".png"))]
    if shown:
        image_rows([(LABELS.get(m, m) + mosaic_note(metrics.get(m, {})), os.path.join(folder, "mosaic", m + ".png"))
                    for m in shown], 2.4, out_dir, "mosaics")
    path_csv = os.path.join(folder, "mosaic", "path.csv")
    if os.path.exists(path_csv):
        paths = {}
        with open(path_csv, newline="") as f:
            for r in csv.DictReader(f):
                paths.setdefault(r["method"], []).append(r)
        if paths:
            fig, ax = plt.subplots(figsize=(8, 3.5))
            first = next(iter(paths.values()))
            ax.plot([float(r["true_x_px"]) for r in first], [float(r["true_y_px"]) for r in first], "k-", lw=2, label="truth")
            for m, rows in paths.items():
                ax.plot([float(r["x_px"]) for r in rows], [float(r["y_px"]) for r in rows], label=LABELS.get(m, m))
            ax.invert_yaxis()
            ax.set_xlabel("x (mosaic px)")
            ax.set_ylabel("y (mosaic px)")
            ax.set_title("camera path: each method against the true image motion", fontsize=9)
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=8)
            fig.tight_layout()
            save(fig, out_dir, "mosaic_path")


def run_figures(folder):
    with open(os.path.join(folder, "metrics.json")) as f:
        metrics = json.load(f)
    recon = metrics.get("recon", {})
    methods = [m for m in METHOD_ORDER if m in recon] + sorted(set(recon) - set(METHOD_ORDER))
    out_dir = os.path.join(folder, "figures")
    if "volumetry" in metrics:
        volumetry_figures(folder, out_dir)
    if "tracking" in metrics:
        tracking_figures(folder, out_dir)
    if "mosaic" in metrics:
        mosaic_figures(folder, out_dir, metrics["mosaic"])
    if not methods:
        return
    fig, ax = plt.subplots(figsize=(7, 4))
    width = 0.27
    for i, key in enumerate(("median_error_m", "rms_error_m", "aligned_median_error_m")):
        # null (nothing measured) draws no bar, rather than the floor an exact result gets
        ys = [max(recon[m][key], FLOOR_M) if recon[m].get(key) is not None else math.nan for m in methods]
        ax.bar([j + (i - 1) * width for j in range(len(methods))], ys, width, label=key)
    ax.set_xticks(range(len(methods)), [LABELS.get(m, m) for m in methods], rotation=20, fontsize=8)
    ax.set_yscale("log")
    ax.set_ylabel("3D error (m)")
    ax.grid(True, axis="y", which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save(fig, out_dir, "recon_errors")
    vertices = os.path.join(folder, "recon", "vertices.csv")
    if os.path.exists(vertices):
        fig, ax = plt.subplots(figsize=(6, 5))
        reconstruction_view(ax, vertices, [m for m in ("plucker", "eight_point") if m in methods] or methods[:2],
                            "reconstruction")
        fig.tight_layout()
        save(fig, out_dir, "reconstruction")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: grove_figures.py DIR")
    folder = sys.argv[1]
    if os.path.exists(os.path.join(folder, "summary.csv")):
        sweep_figures(folder)
    elif os.path.exists(os.path.join(folder, "metrics.json")):
        run_figures(folder)
    else:
        sys.exit(f"{folder}: neither a sweep folder (summary.csv) nor a run folder (metrics.json)")


if __name__ == "__main__":
    main()
