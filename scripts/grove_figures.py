#!/usr/bin/python3
"""Figures of a Virtual Grove run or sweep folder, drawn from its CSV and JSON files alone.

usage: grove_figures.py DIR

Writes DIR/figures/<name>.png and <name>.svg, and DIR/figures/captions.json: {"<name>": "<what is
shown, under which settings, n>"} for every figure drawn. A figure that answers a dissertation
figure or table is named after it (fig8-11_..., table9-1_...) and its title says "cf. dissertation
Fig 8-11".

A sweep folder (summary.csv): each metric against a swept parameter (each numeric one with three
or more values takes its turn on the x axis; with none, a categorical one, drawn as categories:
markers, no lines), a series for each value of a second parameter, and a panel for each method and
each combination of the rest, so that every point of the sweep is drawn. With a seed axis
(summary_by_seed.csv) a point is the mean with its 95 % Student-t interval over the seeds; without,
one run. A seeded fruit-detection sweep also gets fruit_detection_table.md; a sweep whose point
folders are at hand, its reconstruction at both ends of each parameter's range.

A run folder (metrics.json, scenario.yaml, camera/ or truth/): what the sensors saw, from the
frames and the truth alone (no metrics.json needed): the first, middle and last camera frame beside
its true depth and its ids by class (sensor_camera_frames), the LADAR's true returns from above and
from the side by what they hit (sensor_ladar_cloud); and where metrics.json scores them, the 3D
errors per method (the real front end and the truth control) and the reconstructed vertices
against the truth; the LADAR cloud by canopy and the GIS rasters with their colour bars; the
trackers' error by age and their lifetimes; the mosaics on the true panorama and as made, and
their camera paths.

Labels come from one vocabulary (PARAMETERS, CATEGORIES, METRICS); an unknown key is named by its
last dotted component. A missing value stays missing (a gap, never a zero).
"""
import csv
import json
import math
import os
import struct
import sys
import textwrap

try:
    import matplotlib
    import numpy as np
except ImportError:
    sys.exit("grove figures: matplotlib is missing for /usr/bin/python3; run scripts/install-deps.sh "
             "(Debian's python3-matplotlib)")

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

plt.rcParams["svg.hashsalt"] = "virtual-grove"  # byte-identical SVGs from the same data
NODATA = -9999.0  # the GeoTIFFs' NoData (app/gis_layers.h)
FLOOR_M = 1e-6  # errors below 1 µm (exact up to rounding) are drawn at 1 µm on the log scale
M_PER_IN = 0.0254
SCENARIO_SECTIONS = ("seed", "grove", "platform", "sensors", "scan", "pipeline")

# ---------------------------------------------------------------------------------------------
# Vocabulary: what each key means, in words and units.

# Swept (scenario) keys: (label in words, unit shown, factor from the key's own unit to it).
PARAMETERS = {
    "seed": ("seed", "", 1.0),
    "platform.type": ("platform", "", 1.0),
    "pipeline.reconstruct.pixel_noise_px": ("feature noise", "px, ± bound or σ", 1.0),
    "pipeline.reconstruct.max_matches_per_pair": ("correspondences per pair", "", 1.0),
    "platform.arm.reported_pose_error.position_m": ("per-frame pose error bound", "mm", 1000.0),
    "platform.arm.reported_pose_error.bias_position_m": ("reported-pose bias", "mm", 1000.0),
    "pipeline.tracking.dropout": ("per-frame dropout", "%", 100.0),
    "pipeline.tracking.noise_px": ("measurement noise σ", "px", 1.0),
    "pipeline.tracking.measurement": ("measurement", "", 1.0),
    "grove.occluders.spacing_m": ("swaying occluders' spacing", "m", 1.0),
    "grove.light.sun": ("sun", "", 1.0),
    "grove.light.sun_azimuth_deg": ("lighting (sun azimuth)", "°", 1.0),
    "pipeline.detection.segment_size_px": ("segment size", "px", 1.0),
    "sensors.ladar.beams": ("LADAR beams per scan", "", 1.0),
    "sensors.gps.preset": ("GPS", "", 1.0),
    "platform.vehicle.speed_mps": ("vehicle speed", "m/s", 1.0),
    "platform.vehicle.vibration.amplitude_m": ("vibration amplitude", "cm", 100.0),
    "platform.vehicle.camera_mount.y_m": ("camera offset towards the row", "m", 1.0),
    "platform.vehicle.camera_mount.roll_deg": ("camera roll", "°", 1.0),
    "platform.arm.path.shots": ("arm camera shots", "", 1.0),
    "sensors.camera.preset": ("camera", "", 1.0),
    "sensors.camera.fps": ("camera frame rate", "Hz", 1.0),
    "sensors.ladar.pattern": ("LADAR pattern", "", 1.0),
    "sensors.ladar.fov_deg": ("LADAR field of view", "°", 1.0),
    "sensors.ladar.channels": ("LADAR channels", "", 1.0),
    "sensors.ladar.azimuth_steps": ("LADAR azimuth steps per turn", "", 1.0),
    "sensors.ladar.rate_hz": ("LADAR scan rate", "Hz", 1.0),
    "sensors.ladar.max_range_m": ("LADAR range (a beam reading it: no return)", "m", 1.0),
}
# Values with a name of their own; a key listed here with CATEGORICAL is drawn as categories.
CATEGORIES = {
    "grove.light.sun_azimuth_deg": {"180": "front-lit (sun S, 180°)", "0": "backlit (sun N, 0°)"},
    "pipeline.detection.segment_size_px": {"0": "automatic"},
    "sensors.gps.preset": {"rtk": "RTK", "dgps": "DGPS", "standalone": "stand-alone"},
    "grove.occluders.spacing_m": {"0": "none"},
    "sensors.ladar.beams": {"180": "180 (1°)", "361": "361 (0.5°)"},
    "platform.vehicle.camera_mount.y_m": {"0": "near (alley centre)", "-2": "far (2 m back)"},
    "platform.vehicle.vibration.amplitude_m": {"0": "none"},
    "pipeline.reconstruct.max_matches_per_pair": {"0": "all"},
}
CATEGORICAL = {"grove.light.sun_azimuth_deg", "pipeline.detection.segment_size_px", "sensors.gps.preset",
               "pipeline.tracking.measurement", "grove.light.sun"}

# Metrics (the part of a column after its method): (label, unit shown, factor, scale), scale one
# of "log", "linear", "share" (0–100 % on a full axis) or "unit" (0–1 on a full axis).
METRICS = {
    "median_error_m": ("median 3D error", "mm", 1000.0, "log"),
    "aligned_median_error_m": ("median 3D error after per-pair alignment", "mm", 1000.0, "log"),
    "rms_error_m": ("RMS 3D error", "mm", 1000.0, "log"),
    "outlier_share": ("points off by more than 1 in", "%", 100.0, "share"),
    "reprojection_second_median_px": ("median reprojection error, second view", "px", 1.0, "log"),
    "reprojection_second_p95_px": ("95th-percentile reprojection error, second view", "px", 1.0, "log"),
    "median_error_px": ("median endpoint error", "px", 1.0, "linear"),
    "p95_error_px": ("95th-percentile endpoint error", "px", 1.0, "linear"),
    "endpoint_error_px": ("mean endpoint error", "px", 1.0, "linear"),
    "drift_px": ("error at each track's end", "px", 1.0, "linear"),
    "error_growth_px_per_frame": ("error growth with a track's age", "px/frame", 1.0, "linear"),
    "held_fraction": ("hidden frames held within 3 px", "%", 100.0, "share"),
    "mean_lifetime_frames": ("mean feature lifetime", "frames", 1.0, "linear"),
    "all.f1": ("fruit F1, one to one", "0–1", 1.0, "unit"),
    "all.precision": ("fruit precision, one to one", "%", 100.0, "share"),
    "all.recall": ("fruit recall, one to one", "%", 100.0, "share"),
    "all.ripe.recall": ("ripe fruit detected (recall)", "%", 100.0, "share"),
    "all.unripe.recall": ("unripe fruit detected (recall)", "%", 100.0, "share"),
    "volume_error_pct": ("mean |volume error| against the true shape (same definition)", "%", 1.0, "log"),
    "within_10pct_share": ("fully seen trees within ±10 % of their volume", "%", 100.0, "share"),
    "median_abs_pct": ("median |volume error|", "%", 1.0, "log"),
    "height_error_m": ("mean |height error|", "m", 1.0, "linear"),
    "height_error_max_m": ("largest |height error|", "m", 1.0, "linear"),
    "path_error_px": ("mean camera-path error", "px", 1.0, "linear"),
    "drift_px_per_10m": ("vertical drift against the truth", "px per 10 m", 1.0, "linear"),
    "vertical_deviation_px_per_10m": ("the mosaic's own vertical deviation", "px per 10 m", 1.0, "linear"),
    "ssim": ("SSIM against the true panorama (canopy)", "0–1", 1.0, "unit"),
    "psnr_db": ("PSNR against the true panorama (canopy)", "dB", 1.0, "linear"),
    "seam_discord": ("grey-level discord along the seams", "grey levels", 1.0, "linear"),
}

LABELS = {"plucker": "Plücker lines", "plucker_tracks": "Plücker lines, N-view tracks", "dlt": "DLT (OpenCV)",
          "eight_point": "8-point", "eight_point_ransac": "8-point + RANSAC", "opencv_5pt": "5-point (OpenCV)",
          "bundle_adjusted": "bundle adjusted",
          "crop_edge": "crop edge (ch. 7)", "crop_edge_gps": "crop edge, levelled by GPS",
          "homography_chain": "homography chain", "opencv_scans": "OpenCV Stitcher (SCANS)",
          "leaf_points": "leaf-detection points (Table 5-1)", "shape": "round leaf patches", "colour": "orange colour",
          "delaunay": "Delaunay tetrahedra (A-19)", "convex_hull": "convex hull", "alpha_shape": "alpha shape",
          "lk": "Lucas–Kanade", "lk_nodes": "Lucas–Kanade on the nodes", "active_mesh": "active mesh",
          "active_mesh_as_printed": "active mesh, α as printed (6-3)", "active_tree": "multilayered active tree",
          "active_tree_per_layer_noise": "active tree, less noise higher up",
          "active_tree_upper_layers": "active tree, upper layers",
          "active_tree_per_layer_noise_upper_layers": "active tree (less noise higher up), upper layers",
          "ripe": "ripe", "unripe": "unripe (green)"}
METHOD_ORDER = ("plucker", "plucker_tracks", "dlt", "bundle_adjusted", "eight_point", "eight_point_ransac", "opencv_5pt",
                "delaunay", "convex_hull", "alpha_shape", "lk", "lk_nodes", "active_mesh", "active_mesh_as_printed",
                "active_tree", "active_tree_per_layer_noise", "active_tree_upper_layers",
                "active_tree_per_layer_noise_upper_layers", "leaf_points", "shape", "colour",
                "crop_edge", "crop_edge_gps", "homography_chain", "opencv_scans")
# What an id names (core/ids.h: id = class·2^28 + tree·2^16 + instance): class → (words, colour).
ID_CLASSES = {0: ("nothing (sky)", "#dde9f5"), 1: ("ground", "#b39b72"), 2: ("trunk", "#5c3b1e"), 3: ("leaf", "#4f9a45"),
              4: ("fruit", "#ff7f00"), 5: ("swaying occluder", "#c51b8a")}
OTHER_CLASS = ("other (class 6–15)", "#000000")
LEAF_CLASS, FRUIT_CLASS = 3, 4
TREE_COLOURS = ("#1f77b4", "#2ca02c", "#9467bd", "#17becf", "#bcbd22", "#393b79")  # none near the classes' colours
MOSAIC_METHODS = ("crop_edge", "crop_edge_gps", "homography_chain", "opencv_scans")
FIG_8_11_M = 6.3264 * M_PER_IN  # the dissertation's 8-point error at ±4 px from 15 in


def words(key):
    """An unknown key's name: its last dotted component, underscores as spaces."""
    return key.split(".")[-1].replace("_", " ")


def parameter(key):
    return PARAMETERS.get(key, (words(key), "", 1.0))


def parameter_label(key):
    label, unit, _ = parameter(key)
    return f"{label} ({unit})" if unit else label


def metric(key):
    return METRICS.get(key, (words(key), "", 1.0, "linear"))


def metric_label(key):
    label, unit, _, _ = metric(key)
    return f"{label} ({unit})" if unit else label


def method_label(m):
    return LABELS.get(m, words(m)) if m else "all trees"


def number(text):
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    return value if math.isfinite(value) else None


def value_label(key, value):
    """A swept value as a reader reads it: its name, or the number in the unit shown."""
    x = number(value)
    named = CATEGORIES.get(key, {})
    named = named.get(value) or (named.get(f"{x:g}") if x is not None else None)
    if named:
        return named
    if x is None:
        return value
    _, unit, factor = parameter(key)
    unit = unit.split(",")[0]
    return f"{x * factor:g}" + ("" if not unit else unit if unit in ("%", "°") else f" {unit}")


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
# A sweep's table: summary.csv, or with a seed axis the means over the seeds.

class Sweep:
    """The sweep's points (or, with a seed axis, its combinations of the other keys) and its swept
    parameters in the sweep's own order."""

    def __init__(self, folder):
        with open(os.path.join(folder, "summary.csv"), newline="") as f:
            reader = csv.DictReader(f)
            self.summary_columns = reader.fieldnames or []
            self.summary = [r for r in reader if r["status"] == "done"]
        self.seeded = os.path.exists(os.path.join(folder, "summary_by_seed.csv"))
        if self.seeded:
            with open(os.path.join(folder, "summary_by_seed.csv"), newline="") as f:
                reader = csv.DictReader(f)
                self.columns = [c[:-5] for c in reader.fieldnames or [] if c.endswith(".mean")]
                self.rows = list(reader)
        else:
            self.columns, self.rows = self.summary_columns, self.summary
        keys = [c for c in self.summary_columns if c.split(".")[0] in SCENARIO_SECTIONS]
        self.keys = [k for k in keys if not (self.seeded and k == "seed")]
        self.values = {k: self.ordered_values(k) for k in self.keys}
        self.params = [k for k in self.keys if len(self.values[k]) >= 2]
        self.fixed = {k: self.values[k][0] for k in self.keys if len(self.values[k]) == 1}
        counts = [int(number(r.get("seeds")) or 0) for r in self.rows] if self.seeded else []
        self.seeds = (min(counts), max(counts)) if counts else None

    def ordered_values(self, key):
        values = list(dict.fromkeys(r[key] for r in self.rows))
        if self.numeric(key, values):
            values.sort(key=number)
        return values

    def numeric(self, key, values=None):
        values = self.values[key] if values is None else values
        return key not in CATEGORICAL and all(number(v) is not None for v in values)

    def get(self, row, column):
        """(value, 95 % half-width or None, n: the runs it averages); value None where it is missing."""
        if not self.seeded:
            value = number(row.get(column))
            return value, None, (1 if value is not None else 0)
        return (number(row.get(column + ".mean")), number(row.get(column + ".ci95")),
                int(number(row.get(column + ".n")) or 0))

    def methods(self, pattern):
        """The methods that fill a column pattern ("recon.{}.median_error_m"), in METHOD_ORDER."""
        if "{}" not in pattern:
            return [None] if pattern in self.columns else []
        prefix, suffix = pattern.split("{}")
        found = {c[len(prefix):len(c) - len(suffix)] for c in self.columns
                 if c.startswith(prefix) and c.endswith(suffix) and len(c) > len(prefix) + len(suffix)}
        found = {m for m in found if "." not in m}
        return [m for m in METHOD_ORDER if m in found] + sorted(found - set(METHOD_ORDER))

    def n_text(self):
        if self.seeded and self.seeds:
            lo, hi = self.seeds
            seeds = f"{lo}" if lo == hi else f"{lo}–{hi}"
            return (f"Each point: mean ± 95 % Student-t interval over n = {seeds} seeds "
                    f"({len(self.rows)} combinations, {len(self.summary)} runs).")
        return f"Each point: one run (n = 1, no interval; {len(self.rows)} points)."

    def fixed_text(self):
        return "; ".join(f"{parameter(k)[0]} = {value_label(k, v)}" for k, v in self.fixed.items())


# What a sweep draws: (base name, [(column pattern with {} for the method, metric key), ...] as
# rows of panels, and the column that counts what a point measured (n), with its words).
def rows_of(prefix, *metrics):
    return [(prefix + m, m) for m in metrics]


SWEEP_FAMILIES = (
    ("recon_error", rows_of("recon.{}.", "median_error_m", "aligned_median_error_m", "outlier_share"),
     ("recon.{}.points", "3D points")),
    ("recon_control_error", rows_of("recon_control.{}.", "median_error_m", "aligned_median_error_m", "outlier_share"),
     ("recon_control.{}.points", "3D points")),
    ("reprojection", rows_of("recon_control.{}.", "reprojection_second_median_px"), ("recon_control.{}.points", "3D points")),
    ("tracking_median", rows_of("tracking.{}.", "median_error_px"), ("tracking.{}.features", "features")),
    ("tracking_p95", rows_of("tracking.{}.", "p95_error_px"), ("tracking.{}.features", "features")),
    ("tracking_drift", rows_of("tracking.{}.", "drift_px"), ("tracking.{}.features", "features")),
    ("tracking_growth", rows_of("tracking.{}.", "error_growth_px_per_frame"), ("tracking.{}.features", "features")),
    ("tracking_held", rows_of("tracking.{}.", "held_fraction"), ("tracking.{}.occluded_frames", "hidden frames")),
    ("tracking_lifetime", rows_of("tracking.{}.", "mean_lifetime_frames"), ("tracking.{}.features", "features")),
    ("tracking_common_median", rows_of("tracking_common.{}.", "median_error_px"), ("tracking_common.{}.features", "features")),
    ("tracking_common_p95", rows_of("tracking_common.{}.", "p95_error_px"), ("tracking_common.{}.features", "features")),
    ("fruit_recall", rows_of("detection.{}.", "all.ripe.recall", "all.unripe.recall"),
     ("detection.{}.all.ripe.visible", "visible ripe fruit")),
    ("fruit_f1", rows_of("detection.{}.", "all.f1"), ("detection.{}.all.ripe.visible", "visible ripe fruit")),
    ("fruit_precision", rows_of("detection.{}.", "all.precision"), ("detection.{}.all.ripe.visible", "visible ripe fruit")),
    ("volume_error", [("volumetry.volume_error_pct.{}", "volume_error_pct")], ("volumetry.canopies_scored", "trees scored")),
    ("volume_within_10pct", rows_of("volumetry.volume_errors.{}.", "within_10pct_share"),
     ("volumetry.volume_errors.{}.n", "fully seen trees")),
    ("height_error", rows_of("volumetry.", "height_error_m", "height_error_max_m"), ("volumetry.canopies_scored", "trees scored")),
    ("mosaic_path_error", rows_of("mosaic.{}.", "path_error_px"), ("mosaic.{}.frames", "frames")),
    ("mosaic_drift", rows_of("mosaic.{}.", "drift_px_per_10m", "vertical_deviation_px_per_10m"), ("mosaic.{}.frames", "frames")),
    ("mosaic_quality", rows_of("mosaic.{}.", "ssim", "psnr_db", "seam_discord"), ("mosaic.{}.frames", "frames")),
)
FAMILY_TITLES = {"recon_error": "3D error, the run's front end", "recon_control_error": "3D error, truth-correspondence control",
                 "reprojection": "reprojection error, truth-correspondence control", "fruit_recall": "fruit detection rate by class",
                 "height_error": "canopy height error", "mosaic_drift": "mosaic vertical drift",
                 "mosaic_quality": "mosaic quality against the true panorama"}
NOISE, DROPOUT = "pipeline.tracking.noise_px", "pipeline.tracking.dropout"
PIXEL_NOISE, BIAS = "pipeline.reconstruct.pixel_noise_px", "platform.arm.reported_pose_error.bias_position_m"
# The dissertation figure or table a family answers, for any x axis (None) or for one.
DISSERTATION = {("recon_error", PIXEL_NOISE): "Fig 8-11", ("recon_control_error", PIXEL_NOISE): "Fig 8-11",
                ("recon_error", BIAS): "Fig 8-23", ("recon_control_error", BIAS): "Fig 8-23",
                ("reprojection", None): "Fig 8-16",
                ("tracking_median", DROPOUT): "Fig 6-4", ("tracking_p95", DROPOUT): "Fig 6-4",
                ("tracking_common_median", DROPOUT): "Fig 6-4", ("tracking_common_p95", DROPOUT): "Fig 6-4",
                ("tracking_held", DROPOUT): "Fig 6-4",
                ("tracking_median", NOISE): "Fig 6-14", ("tracking_p95", NOISE): "Fig 6-14",
                ("tracking_common_median", NOISE): "Fig 6-14", ("tracking_common_p95", NOISE): "Fig 6-14",
                ("tracking_lifetime", None): "Fig 6-1", ("fruit_recall", None): "Table 5-1",
                ("volume_error", None): "Table 9-1", ("volume_within_10pct", None): "Table 9-1",
                ("height_error", None): "Table 9-1", ("mosaic_path_error", None): "Fig 7-8",
                ("mosaic_drift", None): "Fig 7-13"}


def dissertation_reference(family, x):
    return DISSERTATION.get((family, x)) or DISSERTATION.get((family, None))


def x_axes(sweep):
    """Every numeric parameter with three or more values takes a turn on the x axis; with none,
    the parameter with the most values (categories where it is categorical)."""
    turns = [p for p in sweep.params if sweep.numeric(p) and len(sweep.values[p]) >= 3]
    if turns or not sweep.params:
        return turns
    return [max(sweep.params, key=lambda p: (len(sweep.values[p]), -sweep.params.index(p)))]


def layout(sweep, x):
    """The series parameter (numeric first, at most 8 values) and the facet parameters."""
    rest = [p for p in sweep.params if p != x]
    series = [p for p in rest if len(sweep.values[p]) <= 8]
    series.sort(key=lambda p: (not sweep.numeric(p), -len(sweep.values[p])))
    line = series[0] if series else None
    return line, [p for p in rest if p != line]


def facet_combinations(sweep, facets):
    combos = [{}]
    for p in facets:
        combos = [dict(c, **{p: v}) for c in combos for v in sweep.values[p]]
    return combos


def facet_text(facet):
    return ", ".join(f"{parameter(p)[0]}: {value_label(p, v)}" for p, v in facet.items())


class Panel:
    """One axes of a sweep figure: a metric row, a facet and a method (with chance beside it)."""

    def __init__(self, pattern, metric_key, facet, method, companion):
        self.pattern, self.metric, self.facet, self.method, self.companion = pattern, metric_key, facet, method, companion


def panels_of(sweep, rows, facets):
    methods = sweep.methods(rows[0][0])
    companions = {m: f"chance_{m}" for m in methods if m and f"chance_{m}" in methods}
    methods = [m for m in methods if not (m and m.startswith("chance_") and m[7:] in companions)]
    return [Panel(pattern, key, facet, m, companions.get(m)) for pattern, key in rows for facet in facets for m in methods], methods


def series_points(sweep, panel, method, x, line, v):
    """x positions (None for categories: their index), values and half-widths of one series,
    NaN where a point is missing."""
    _, _, factor, scale = metric(panel.metric)
    column = panel.pattern.format(method) if method else panel.pattern
    rows = [r for r in sweep.rows if all(r[p] == fv for p, fv in panel.facet.items()) and (line is None or r[line] == v)]
    by_x = {r[x]: sweep.get(r, column) for r in rows}
    ys, es, ns = [], [], []
    for xv in sweep.values[x]:
        y, e, n = by_x.get(xv, (None, None, 0))
        if y is not None and scale == "log":
            y = max(y, FLOOR_M)
        ys.append(math.nan if y is None else y * factor)
        es.append(math.nan if e is None or y is None else e * factor)
        ns.append(n)
    return np.array(ys), np.array(es), ns


def x_positions(sweep, x):
    if sweep.numeric(x):
        factor = parameter(x)[2]
        return np.array([number(v) * factor for v in sweep.values[x]]), True
    return np.arange(len(sweep.values[x]), dtype=float), False


def draw_panel(ax, sweep, panel, x, line):
    """Each series of the panel: lines over a numeric x, offset markers over categories."""
    xs, numeric = x_positions(sweep, x)
    line_values = sweep.values[line] if line else [None]
    width = 0.7 / max(1, len(line_values))
    drawn = []
    for k, v in enumerate(line_values):
        label = value_label(line, v) if line else None
        shift = 0.0 if numeric else (k - (len(line_values) - 1) / 2) * width
        for method, style in ((panel.method, {}), (panel.companion, {"mfc": "none", "alpha": 0.6})):
            if method is None and style:
                continue
            ys, es, _ = series_points(sweep, panel, method, x, line, v)
            if not numeric and not style:
                for position in (xs + shift)[np.isnan(ys)]:  # a missing category says so
                    ax.annotate("n/a", (position, 0.02), xycoords=("data", "axes fraction"), ha="center", fontsize=5.5,
                                color=f"C{k}")
            if np.all(np.isnan(ys)):
                continue
            if style and not numeric:
                shift += 0.3 * width  # chance beside its detector
            kw = dict(marker="o", ms=3.5, capsize=2, lw=1, color=f"C{k}", **style)
            if style:
                kw.update(ls=":" if numeric else "none", marker="s")
            elif not numeric:
                kw.update(ls="none")
            ax.errorbar(xs + shift, ys, yerr=None if np.all(np.isnan(es)) else es,
                        label=(label if not style else None), **kw)
            drawn.extend(ys[~np.isnan(ys)])
    if not numeric:
        ax.set_xticks(xs, [value_label(x, v) for v in sweep.values[x]], fontsize=7)
        ax.set_xlim(xs[0] - 0.6, xs[-1] + 0.6)
    elif min(xs) > 0 and max(xs) >= 20 * min(xs):
        ax.set_xscale("log")
    return drawn


def finish_row_axes(axes_of_metric, metric_key, drawn):
    """The same y range across a metric's panels: full for shares, log for errors spanning decades."""
    _, _, _, scale = metric(metric_key)
    if scale == "share":
        for ax in axes_of_metric:
            ax.set_ylim(-2, 102)
        return
    if scale == "unit":
        for ax in axes_of_metric:
            ax.set_ylim(-0.02, 1.02)
        return
    if scale == "log":
        for ax in axes_of_metric:
            ax.set_yscale("log")
        if drawn and max(drawn) < 1.5 * min(drawn):  # flat: a decade each side
            for ax in axes_of_metric:
                ax.set_ylim(min(drawn) / 10, max(drawn) * 10)
            return
    lo = min(ax.get_ylim()[0] for ax in axes_of_metric)
    hi = max(ax.get_ylim()[1] for ax in axes_of_metric)
    if scale == "linear" and drawn and min(drawn) >= 0:
        lo = 0.0  # errors and counts from zero
    for ax in axes_of_metric:
        ax.set_ylim(lo, hi)


def reference_marks(ax, panel, x, sweep):
    """The dissertation's own numbers where a panel measures the same: Fig 8-11's 8-point error,
    and the bias line of Fig 8-23 (an error equal to the bias)."""
    if panel.metric != "median_error_m":
        return
    if x == PIXEL_NOISE and panel.method and panel.method.startswith("eight_point"):
        y = FIG_8_11_M * metric(panel.metric)[2]
        ax.axhline(y, color="0.3", ls="--", lw=0.8)
        ax.annotate("Fig 8-11: 6.33 in at ±4 px", (0.02, y), xycoords=("axes fraction", "data"), fontsize=6, va="bottom")
    if x == BIAS:
        xs, _ = x_positions(sweep, x)
        xs = xs[xs > 0]
        if len(xs):
            ax.plot(xs, xs, color="0.3", ls="--", lw=0.8)
            ax.annotate("error = the bias", (xs[-1], xs[-1] * 0.8), fontsize=6, ha="right", va="top")


def grid_shape(panels, methods, combos, rows):
    """Columns: the methods (four to a row beyond six), or with one method its facets, four to a row."""
    ncols = len(methods) if len(methods) > 1 else min(4, len(combos) * len(rows))
    ncols = min(ncols, 4) if len(methods) > 6 else ncols
    return math.ceil(len(panels) / ncols), ncols


def draw_panels(axes, sweep, panels, methods, rows, x, line):
    ncols = axes.shape[1]
    by_metric, drawn = {}, {}
    for index, panel in enumerate(panels):
        ax = axes.flat[index]
        drawn.setdefault(panel.metric, []).extend(draw_panel(ax, sweep, panel, x, line))
        by_metric.setdefault(panel.metric, []).append(ax)
        reference_marks(ax, panel, x, sweep)
        title = method_label(panel.method) if panel.method or len(methods) > 1 else ""
        ax.set_title("\n".join(t for t in (title, facet_text(panel.facet)) if t), fontsize=7)
        if index % ncols == 0 or len(rows) > 1 and len(methods) == 1:
            # Wrapped to the panel's height: a long label would run into the next row's.
            ax.set_ylabel("\n".join(textwrap.wrap(metric_label(panel.metric), 34)), fontsize=7)
        ax.set_xlabel(parameter_label(x) if sweep.numeric(x) else parameter(x)[0], fontsize=7)
        ax.tick_params(labelsize=6.5)
        ax.grid(True, which="both", alpha=0.3)
    for key, group in by_metric.items():
        finish_row_axes(group, key, drawn[key])


def series_legend(fig, axes, sweep, panels, line, top):
    """One legend for the figure, under its title: the series parameter's values (and chance)."""
    handles, labels = [], []
    for ax in axes.flat[:len(panels)]:
        h, lab = ax.get_legend_handles_labels()
        if len(lab) > len(labels):
            handles, labels = h, lab
    if any(p.companion for p in panels):
        handles = handles + [plt.Line2D([], [], color="0.4", marker="s", mfc="none", ls="none")]
        labels = labels + ["chance (hollow markers)"]
    if handles:
        fig.legend(handles, labels, title=parameter_label(line), loc="upper center", bbox_to_anchor=(0.5, top),
                   ncol=min(len(labels), 7), fontsize=7, title_fontsize=7, frameon=False)


def sweep_title(sweep, family, rows, x):
    reference = dissertation_reference(family, x)
    title = (FAMILY_TITLES.get(family) or ", ".join(metric(k)[0] for _, k in rows)) + f" vs {parameter(x)[0]}"
    seeds = (f"mean ± 95 % interval over n = {'–'.join(str(k) for k in sorted(set(sweep.seeds)))} seeds per point"
             if sweep.seeded and sweep.seeds else "one run per point, no interval")
    return f"{title}{cf(reference)}\n{seeds}; {len(sweep.summary)} runs"


def sweep_figure(sweep, family, rows, n_column, x, out_dir):
    line, facets = layout(sweep, x)
    combos = facet_combinations(sweep, facets)
    panels, methods = panels_of(sweep, rows, combos)
    if not panels:
        return
    nrows, ncols = grid_shape(panels, methods, combos, rows)
    band = 0.5 + (0.5 if line else 0.0)  # inches for the title and the legend above the panels
    height = 2.5 * nrows + band
    fig, axes = plt.subplots(nrows, ncols, figsize=(max(3.0 * ncols, 6.0), height), squeeze=False)
    for ax in axes.flat[len(panels):]:
        ax.set_visible(False)
    draw_panels(axes, sweep, panels, methods, rows, x, line)
    fig.tight_layout(rect=(0, 0, 1, 1 - band / height))
    fig.suptitle(sweep_title(sweep, family, rows, x), fontsize=9, y=1 - 0.04 / height, va="top")
    if line:
        series_legend(fig, axes, sweep, panels, line, 1 - 0.46 / height)
    name = figure_name(dissertation_reference(family, x), f"{family}_vs_{x.split('.')[-1]}")
    save(fig, out_dir, name, sweep_caption(sweep, rows, methods, x, line, facets, n_column, panels))


def count_range(sweep, n_column, methods):
    """The range of what one point measured (n), over the points and methods."""
    pattern, what = n_column
    values = []
    for m in methods:
        column = pattern.format(m) if m else pattern
        values += [v for v in (sweep.get(r, column)[0] for r in sweep.rows) if v is not None]
    if not values:
        return ""
    lo, hi = min(values), max(values)
    per = "per combination and seed (mean)" if sweep.seeded else "per run"
    return f" {what[0].upper() + what[1:]} {per}: {lo:.0f}" + (f"–{hi:.0f}." if hi > lo else ".")


def drawn_counts(sweep, panels, x, line):
    """How many values are missing of how many, and the range of the runs each drawn one averages."""
    missing = total = 0
    ns = []
    for panel in panels:
        for v in (sweep.values[line] if line else [None]):
            ys, _, n = series_points(sweep, panel, panel.method, x, line, v)
            missing += int(np.isnan(ys).sum())
            total += len(ys)
            ns += [k for k, y in zip(n, ys) if not math.isnan(y)]
    return missing, total, (min(ns), max(ns)) if ns else (0, 0)


def sweep_caption(sweep, rows, methods, x, line, facets, n_column, panels):
    what = ", ".join(metric_label(k) for _, k in rows[:-1]) + (" and " if len(rows) > 1 else "") + metric_label(rows[-1][1])
    shown = [method_label(m) for m in methods]
    text = f"{what[0].upper() + what[1:]} of {', '.join(shown)} against {parameter_label(x)} " \
           f"({', '.join(value_label(x, v) for v in sweep.values[x])})"
    if line:
        text += f", a series per {parameter(line)[0]} ({', '.join(value_label(line, v) for v in sweep.values[line])})"
    if facets:
        text += "; a panel per " + " × ".join(f"{parameter(p)[0]} ({', '.join(value_label(p, v) for v in sweep.values[p])})"
                                              for p in facets)
    if any(p.companion for p in panels):
        text += "; hollow markers: chance (as many detections, uniform over the image)"
    text += "."
    if sweep.fixed:
        text += f" Fixed: {sweep.fixed_text()}."
    missing, total, (n_lo, n_hi) = drawn_counts(sweep, panels, x, line)
    text += " " + sweep.n_text()
    if sweep.seeded and n_lo < n_hi:
        text += f" A value averages the seeds that measured it: n = {n_lo}–{n_hi} per point."
    text += count_range(sweep, n_column, methods)
    if any(metric(k)[3] == "log" and k.endswith("_m") for _, k in rows):
        text += " Log scale: errors under 1 µm (exact up to rounding) drawn at 1 µm."
    elif any(metric(k)[3] == "log" for _, k in rows):
        text += " Log scale: values under 10⁻⁶ (exact up to rounding) drawn at 10⁻⁶."
    if missing:
        text += f" {missing} of {total} values are missing (not measured) and left as gaps" + \
                (" (n/a)." if not sweep.numeric(x) else ".")
    return text


def sweep_figures(folder):
    sweep = Sweep(folder)
    if not sweep.summary:
        sys.exit(f"{folder}/summary.csv: no finished point to draw")
    out_dir = os.path.join(folder, "figures")
    fruit_detection_table(folder, sweep.summary, [c for c in sweep.summary_columns if c.split(".")[0] in SCENARIO_SECTIONS],
                          out_dir)
    for x in x_axes(sweep):
        for family, rows, n_column in SWEEP_FAMILIES:
            if sweep.methods(rows[0][0]):
                sweep_figure(sweep, family, rows, n_column, x, out_dir)
    reconstruction_ends(folder, sweep, out_dir)
    write_captions(out_dir)


# ---------------------------------------------------------------------------------------------
# Reconstructions: the vertices against the truth.

def read_vertices(path):
    """method → arrays of the estimates (n×3), the truth (n×3) and the errors (n), NaN where missing."""
    rows = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            rows.setdefault(r["method"], []).append(r)
    out = {}
    for m, rs in rows.items():
        def col(*keys):
            return np.array([[number(r[k]) if number(r[k]) is not None else math.nan for k in keys] for r in rs])
        out[m] = (col("x_m", "y_m", "z_m"), col("true_x_m", "true_y_m", "true_z_m"), col("error_m")[:, 0])
    return out


def view_axes(truth):
    """(horizontal, vertical) axes of the side view and of the view from above: the side view along
    the direction the truth spreads most in, against z; from above, x and y."""
    spread = np.nanpercentile(truth, 99, axis=0) - np.nanpercentile(truth, 1, axis=0)
    along = 0 if spread[0] >= spread[1] else 1
    return ((along, 2), (0, 1))


def robust_limits(truth, a, b):
    lo = np.nanpercentile(truth[:, [a, b]], 0.5, axis=0)
    hi = np.nanpercentile(truth[:, [a, b]], 99.5, axis=0)
    margin = 0.08 * (hi - lo).max() + 0.02
    return (lo[0] - margin, hi[0] + margin), (lo[1] - margin, hi[1] + margin)


def scatter_view(ax, est, truth, err, a, b, norm, limits):
    step = max(1, len(truth) // 6000)
    names = "xyz"
    ax.scatter(truth[::step, a], truth[::step, b], s=1.5, c="0.7", lw=0, label="truth")
    shown = ax.scatter(est[::step, a], est[::step, b], s=2.5, c=np.maximum(err[::step], FLOOR_M) * 1000, cmap="plasma",
                       norm=norm, lw=0, label="estimate (colour: its 3D error)")
    (x0, x1), (y0, y1) = limits
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel(f"{names[a]} (m)", fontsize=7)
    ax.set_ylabel(f"{names[b]} (m)", fontsize=7)
    ax.tick_params(labelsize=6.5)
    return shown


def outside_count(est, truth, a, b):
    (x0, x1), (y0, y1) = robust_limits(truth, a, b)
    inside = (est[:, a] >= x0) & (est[:, a] <= x1) & (est[:, b] >= y0) & (est[:, b] <= y1)
    return int((~inside & ~np.isnan(est[:, a])).sum())


def reconstruction_columns(vertices_csv, methods, label=""):
    """(column title, estimates, truth, errors) for each of the methods that has vertices."""
    data = read_vertices(vertices_csv)
    return [((label + ": " if label else "") + method_label(m), *data[m]) for m in methods if m in data and len(data[m][1])]


def reconstruction_figure(columns, title):
    """A column per (title, estimates, truth, errors), the side view above the view from above; the
    truth grey, the estimates coloured by their 3D error. (None, "") without vertices."""
    if not columns:
        return None, ""
    truth = np.vstack([c[2] for c in columns])
    views = view_axes(truth)
    spans = [np.diff(robust_limits(truth, a, b), axis=1).ravel() for a, b in views]
    col_w = 5.2 if len(columns) <= 2 else 4.0
    heights = [max(1.2, col_w * s[1] / s[0]) for s in spans]
    errors = np.concatenate([c[3] for c in columns])
    errors = errors[~np.isnan(errors)]
    norm = LogNorm(vmin=max(FLOOR_M, np.percentile(errors, 2)) * 1000, vmax=max(np.percentile(errors, 98), 2 * FLOOR_M) * 1000)
    fig, axes = plt.subplots(2, len(columns), figsize=(col_w * len(columns) + 1.2, sum(heights) + 1.4), squeeze=False,
                             gridspec_kw={"height_ratios": heights}, layout="constrained")
    notes = []
    for j, (label, est, tru, err) in enumerate(columns):
        for i, (a, b) in enumerate(views):
            shown = scatter_view(axes[i][j], est, tru, err, a, b, norm, robust_limits(truth, a, b))
            axes[i][j].set_title(f"{label}, {'from the side' if i == 0 else 'from above'} (n = {len(est)})", fontsize=8)
        notes.append(f"{label}: {len(est)} vertices, median error {np.nanmedian(err) * 1000:.3g} mm, "
                     f"{outside_count(est, truth, *views[0])} outside the side view")
    fig.colorbar(shown, ax=axes.ravel().tolist(), label="3D error of the estimate (mm, log)", shrink=0.8)
    axes[0][0].legend(markerscale=4, fontsize=6, loc="upper right")
    fig.suptitle(title, fontsize=9)
    return fig, "; ".join(notes)


def reconstruction_methods(available):
    return [m for m in ("plucker", "eight_point") if m in available] or list(available)[:2]


def reconstruction_ends(folder, sweep, out_dir):
    """The reconstruction at both ends of each parameter's range, where the point folders are at hand
    (the other parameters at their first value)."""
    recon = sweep.methods("recon.{}.median_error_m")
    if not recon:
        return
    first = {p: sweep.values[p][0] for p in sweep.params}
    for p in sweep.params:
        line = [r for r in sweep.summary if all(r[q] == first[q] for q in sweep.params if q != p)]
        line.sort(key=lambda r: sweep.values[p].index(r[p]))
        ends = [r for r in (line[0], line[-1]) if os.path.exists(os.path.join(folder, r["point"], "recon", "vertices.csv"))]
        if len(ends) < 2:
            continue
        columns = []
        for r in ends:
            columns += reconstruction_columns(os.path.join(folder, r["point"], "recon", "vertices.csv"),
                                              reconstruction_methods(recon), value_label(p, r[p]))
        reference = "Fig 8-11" if p == PIXEL_NOISE else None
        fig, notes = reconstruction_figure(columns, f"reconstruction at both ends of {parameter(p)[0]}{cf(reference)}")
        if fig is None:
            continue
        others = ", ".join(f"{parameter(q)[0]} = {value_label(q, first[q])}" for q in sweep.params if q != p)
        save(fig, out_dir, figure_name(reference, f"reconstruction_{p.split('.')[-1]}"),
             f"Reconstructed vertices against the truth (grey) at the smallest and the largest {parameter_label(p)} "
             f"({value_label(p, ends[0][p])}, {value_label(p, ends[1][p])}; points {ends[0]['point']}, {ends[1]['point']}"
             + (f"; {others}" if others else "") + "), the side view above the view from above, coloured by each "
             f"estimate's 3D error. {notes}.")


# ---------------------------------------------------------------------------------------------
# The fruit-detection table of a seeded detection sweep.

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


def fmt_ci(m, ci):
    if m is None:
        return "—"
    text = f"{m:.3f}".replace("-0.000", "0.000")  # a sum that rounds to zero from below
    return text if ci is None else f"{text} ± {ci:.3f}"


def fruit_table_row(cell, detector, lighting, cls):
    """One line of the table: a detector's P, R, F1 in a lighting and class, beside chance's."""
    col = f"detection.{detector}.{lighting}.{cls}"
    chance = f"detection.chance_{detector}.{lighting}.{cls}"

    def get(r, c):
        return number(r.get(c, ""))
    p, r_, f1, cf1 = ([get(x, col + ".precision") for x in cell], [get(x, col + ".recall") for x in cell],
                      [get(x, col + ".f1") for x in cell], [get(x, chance + ".f1") for x in cell])
    margin = [a - b for a, b in zip(f1, cf1) if a is not None and b is not None]
    mm, mci = mean_ci(margin)
    beats = "—" if mm is None or mci is None else ("yes" if mm - mci > 0 else "no")
    visible = sum(int(get(x, col + ".visible") or 0) for x in cell)
    return (f"| {detector} | {lighting} | {cls} | {len(cell)} | {visible} | {fmt_ci(*mean_ci(p))} | "
            f"{fmt_ci(*mean_ci(r_))} | {fmt_ci(*mean_ci(f1))} | {fmt_ci(*mean_ci(cf1))} | {fmt_ci(mm, mci)} | "
            f"{sum(m > 0 for m in margin)}/{len(margin)} | {beats} |")


def fruit_detection_table(folder, rows, params, out_dir):
    """fruit_detection_table.md: per detector, lighting and class, P, R and F1 as mean ± 95 % over the
    seeds, chance's beside them, and the F1 margin over chance paired by seed; a detector beats chance
    in a cell when the margin's interval lies above 0."""
    lighting_param = "grove.light.sun_azimuth_deg"
    if "seed" not in params or "detection.shape.all.f1" not in rows[0]:
        return
    others = [p for p in params if p not in ("seed", lighting_param)]
    groups = {}
    for r in rows:
        groups.setdefault(tuple(r[p] for p in others), []).append(r)
    lines = [f"# {os.path.basename(os.path.normpath(folder))}: fruit detection, one to one, beside chance", "",
             "Mean ± 95 % Student-t interval over the seeds; chance: as many detections per frame, uniform over the image,",
             "from its own stream. Margin: the detector's F1 less chance's, paired by seed (how many seeds it is above",
             "chance). Beats chance: the margin's interval lies above 0. n visible: fruit instances summed over the seeds.", ""]
    for key, group in sorted(groups.items()):
        if others:
            lines += ["**" + ", ".join(f"{parameter(p)[0]} = {v}" for p, v in zip(others, key)) + "**", ""]
        lines += ["| detector | lighting | class | seeds | n visible | P | R | F1 | chance F1 | margin | above chance | beats chance |",
                  "|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for detector in ("leaf_points", "shape", "colour"):
            for lighting in ("front_lit", "backlit"):
                for cls in ("ripe", "unripe"):
                    cell = [r for r in group if number(r.get(f"detection.{detector}.{lighting}.{cls}.visible", "")) is not None]
                    if cell:
                        lines.append(fruit_table_row(cell, detector, lighting, cls))
        lines.append("")
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, "fruit_detection_table.md"), "w") as f:
        f.write("\n".join(lines))
    print(os.path.join(out_dir, "fruit_detection_table.md"))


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
# A run's figures.

PLY_TYPES = {"char": "b", "uchar": "B", "short": "h", "ushort": "H", "int": "i", "uint": "I", "float": "f", "double": "d",
             "int8": "b", "uint8": "B", "int16": "h", "uint16": "H", "int32": "i", "uint32": "I", "float32": "f",
             "float64": "d"}


def read_ply_points(path):
    """x, y, z and the canopy label (−1 without one) of a PLY cloud as 'grove run' writes it
    (binary little-endian, or ASCII as earlier versions wrote it), as arrays."""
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
    if fmt == "binary_little_endian":
        row = struct.Struct("<" + "".join(PLY_TYPES[t] for t in types))
        table = np.array(list(row.iter_unpack(body[:count * row.size])), dtype=float).reshape(-1, len(names))
    else:
        table = np.array([[float(x) for x in line.split()] for line in body.decode("ascii").splitlines() if line.strip()])
        table = table.reshape(-1, len(names))
    canopy = table[:, names.index("canopy")].astype(int) if "canopy" in names else np.full(len(table), -1)
    return table[:, names.index("x")], table[:, names.index("y")], table[:, names.index("z")], canopy


LADAR_SETTINGS = ("sensors.ladar.beams", "sensors.gps.preset", "platform.vehicle.speed_mps",
                  "platform.vehicle.vibration.amplitude_m")


def cloud_view(ax, h, v, canopy, ground):
    ax.scatter(h[ground], v[ground], s=1.2, c="0.75", lw=0)
    ax.scatter(h[~ground], v[~ground], s=1.2, c=canopy[~ground] % 10, cmap="tab10", vmin=0, vmax=9, lw=0)
    ax.set_aspect("equal")
    ax.tick_params(labelsize=7)


def volumetry_cloud_figure(folder, out_dir, scenario):
    """The cloud from above, coloured by canopy, over the true footprints, and from the side."""
    xs, ys, zs, cs = read_ply_points(os.path.join(folder, "ladar", "points.ply"))
    step = max(1, len(xs) // 60000)
    xs, ys, zs, cs = xs[::step], ys[::step], zs[::step], cs[::step]
    ground = cs < 0
    fig, ax, side, along, _ = above_and_side(xs, ys, zs)
    cloud_view(ax, xs, ys, cs, ground)
    truth = os.path.join(folder, "truth", "canopies.csv")
    trees = 0
    if os.path.exists(truth):
        with open(truth, newline="") as f:
            for r in csv.DictReader(f):
                ax.add_patch(plt.Circle((float(r["x_m"]), float(r["y_m"])), float(r["footprint_radius_m"]),
                                        fill=False, color="k", lw=0.8))
                trees += 1
    ax.set_title("from above" + (": true footprints as circles" if trees else " (a real log: no truth)"), fontsize=8)
    cloud_view(side, along, zs, cs, ground)
    side.set_ylim(bottom=min(0.0, float(zs.min())) if len(zs) else 0.0)
    handles = [plt.Line2D([], [], marker="o", ls="none", color="0.75", label="ground / clutter"),
               plt.Line2D([], [], marker="o", ls="none", color="C0", label="canopy returns (a colour per canopy)")]
    if trees:
        handles.append(plt.Line2D([], [], color="k", lw=0.8, label="true footprint"))
    ax.legend(handles=handles, fontsize=7, loc="upper right")
    fig.suptitle("LADAR returns by canopy (cf. dissertation Fig 9-14)", fontsize=9)
    fig.tight_layout()
    canopies = len(set(cs[~ground].tolist()))
    save(fig, out_dir, "fig9-14_volumetry_cloud",
         f"The LADAR cloud ({len(xs) * step} returns" + (f", every {ordinal(step)} drawn)" if step > 1 else ")") + f" from above and from the side, each return "
         f"coloured by the canopy it was assigned to ({canopies} canopies; grey: ground and clutter)"
         + (f", over the {trees} true canopy footprints" if trees else "") + ". " + settings_text(scenario, LADAR_SETTINGS))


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


def read_raster(path):
    """The Float32 GeoTIFF's cells (NaN for NoData) and its cell size in metres (None if untagged)."""
    from PIL import Image  # matplotlib's own dependency; reads the GeoTIFF's pixels and tags
    image = Image.open(path)
    scale = image.tag_v2.get(33550) if hasattr(image, "tag_v2") else None  # ModelPixelScaleTag
    values = np.array(image.convert("F"), dtype=float)
    values[values <= NODATA] = math.nan
    return values, (float(scale[0]) if scale else None)


RASTERS = (("volume_variability", "Fig 9-17", "canopy volume variability: inverse-distance interpolation of the "
            "convex-hull volumes", "m³ per canopy"),
           ("canopy_volume", None, "canopy volume per cell (the hulls' columns)", "m³ per cell"))


def raster_figure(folder, out_dir, name, reference, what, unit, scenario):
    values, cell = read_raster(os.path.join(folder, "volumetry", name + ".tif"))
    h, w = values.shape
    extent = (0, w * cell, 0, h * cell) if cell else None
    cmap = matplotlib.colormaps["viridis"].copy()
    cmap.set_bad("0.85")
    fig, ax = plt.subplots(figsize=(8, max(2.5, 8 * h / max(w, 1)) + 0.8))
    shown = ax.imshow(values, cmap=cmap, extent=extent, origin="upper", interpolation="nearest")
    fig.colorbar(shown, ax=ax, label=unit, fraction=0.035, pad=0.02)
    nodata = int(np.isnan(values).sum())
    ax.set_xlabel("east from the raster's west edge (m)" if cell else "cell (east)", fontsize=8)
    ax.set_ylabel("north from the raster's south edge (m)" if cell else "cell (north)", fontsize=8)
    ax.tick_params(labelsize=7)
    fig.suptitle(what + (" (light grey: no data)" if nodata else "") + (f"\n{cf(reference).strip(' ()')}" if reference else ""), fontsize=9)
    fig.tight_layout()
    valid = values[~np.isnan(values)]
    save(fig, out_dir, figure_name(reference, name),
         f"{what[0].upper() + what[1:]}, in {unit}, north up, {w}×{h} cells" + (f" of {cell:g} m" if cell else "")
         + (f", {nodata} without data (light grey)" if nodata else ", every cell with data")
         + (f"; range {valid.min():.3g}–{valid.max():.3g} {unit.split()[0]}" if len(valid) else "") + ". "
         + settings_text(scenario, LADAR_SETTINGS))


def volumetry_figures(folder, out_dir, scenario):
    if os.path.exists(os.path.join(folder, "ladar", "points.ply")):
        volumetry_cloud_figure(folder, out_dir, scenario)
    for name, reference, what, unit in RASTERS:
        if os.path.exists(os.path.join(folder, "volumetry", name + ".tif")):
            raster_figure(folder, out_dir, name, reference, what, unit, scenario)


# ---------------------------------------------------------------------------------------------
# What the sensors saw: camera frames beside their true depth and ids, the LADAR's true returns.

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
    beyond) has no return. And the number of beams."""
    with open(path) as f:
        header = f.readline().strip().split(",")
        table = np.loadtxt(f, delimiter=",", ndmin=2)
    if not len(table):
        return np.zeros((0, 3)), np.zeros(0, np.int64), np.zeros(0), 0
    col = {name: table[:, k] for k, name in enumerate(header)}
    max_range = max_range if max_range is not None else col["range_m"].max()
    hit = col["range_m"] < max_range - 1e-6
    o = np.column_stack([col["ox_m"], col["oy_m"], col["oz_m"]])[hit]
    d = np.column_stack([col["dx"], col["dy"], col["dz"]])[hit]
    return o + col["range_m"][hit, None] * d, col["id"][hit].astype(np.int64), col["scan"][hit], len(table)


def sensor_ladar_figure(folder, out_dir, scenario):
    """The true returns from above and from the side, coloured by what they hit: each class in its
    colour, the leaves a colour per tree."""
    points, ids, scans, beams = read_ladar_returns(os.path.join(folder, "truth", "ladar_clean.csv"),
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
         f"{beams} beams over {len(set(scans.tolist()))} scans; a beam at the maximum range has no return and is left "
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


TRACKING_SETTINGS = ("pipeline.tracking.noise_px", "pipeline.tracking.dropout", "grove.occluders.spacing_m",
                     "platform.vehicle.speed_mps")


def read_by_tracker(path, *columns):
    series = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            series.setdefault(r["tracker"], []).append(tuple(number(r.get(c)) for c in columns))
    return series


def tracker_order(names):
    return [t for t in METHOD_ORDER if t in names] + sorted(set(names) - set(METHOD_ORDER))


FEW = 10  # features: a mean over fewer is drawn dotted


def tracking_error_by_age_figure(folder, out_dir, scenario):
    """Mean endpoint error against the frames since detection, and how many features it averages."""
    series = read_by_tracker(os.path.join(folder, "tracking", "error_by_age.csv"),
                             "frames_since_start", "mean_endpoint_error_px", "samples")
    fig, (ax, counts) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True, gridspec_kw={"height_ratios": [3, 1.6]})
    top = int(max(a for pts in series.values() for a, _, _ in pts if a is not None))
    ages = np.arange(1, top + 1)
    for k, tracker in enumerate(tracker_order(series)):
        error = {int(a): e for a, e, n in series[tracker] if a is not None and e is not None and n}
        samples = {int(a): n for a, _, n in series[tracker] if a is not None and n}
        ys = np.array([error.get(a, math.nan) for a in ages])  # an age nobody reached is missing
        ns = np.array([samples.get(a, math.nan) for a in ages])
        style = dict(color=f"C{k % 10}", ls="-" if k < 10 else "--", lw=1.2)
        ax.plot(ages, np.where(ns >= FEW, ys, math.nan), label=method_label(tracker), **style)
        ax.plot(ages, ys, **dict(style, ls=":", lw=0.8))  # means over fewer than FEW features, dotted
        counts.plot(ages, ns, **style)
    ax.set_ylabel("mean endpoint error (px)", fontsize=8)
    ax.set_ylim(bottom=0)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, ncol=2, loc="upper left")
    counts.axhline(FEW, color="0.4", lw=0.6, ls="--")
    counts.set_yscale("log")
    counts.set_ylabel("features averaged\n(log)", fontsize=8)
    counts.set_xlabel("frames since the feature was detected", fontsize=8)
    counts.grid(True, which="both", alpha=0.3)
    fig.suptitle("tracking error against a feature's age", fontsize=9)
    fig.tight_layout()
    save(fig, out_dir, "tracking_error_by_age",
         "Each tracker's mean endpoint error (px, against each feature's true motion) by the frames since the feature was "
         f"detected (top; dotted where it averages fewer than {FEW} features), and how many features each mean averages "
         "(bottom, log); an age no feature reached is left blank, not drawn as 0. " + settings_text(scenario, TRACKING_SETTINGS))


def tracking_lifetimes_figure(folder, out_dir, scenario):
    """A histogram of the features' lifetimes per tracker, each on its own scale."""
    values = {t: [v for (v,) in pts if v is not None]
              for t, pts in read_by_tracker(os.path.join(folder, "tracking", "lifetimes.csv"), "lifetime_frames").items()}
    trackers = [t for t in tracker_order(values) if values[t]]
    if not trackers:
        return
    ncols = min(4, len(trackers))
    nrows = math.ceil(len(trackers) / ncols)
    top = int(max(max(v) for v in values.values() if v))
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.2 * ncols, 2.4 * nrows + 0.8), squeeze=False, sharex=True)
    for ax in axes.flat[len(trackers):]:
        ax.set_visible(False)
    for k, (ax, t) in enumerate(zip(axes.flat, trackers)):
        v = np.array(values[t])
        ax.hist(v, bins=np.arange(0.5, top + 1.5), color=f"C{k % 10}")
        ax.set_title(f"{method_label(t)}\nn = {len(v)}, median {np.median(v):g} frames", fontsize=7)
        ax.tick_params(labelsize=6.5)
        ax.grid(True, alpha=0.3)
        if k % ncols == 0:
            ax.set_ylabel("features", fontsize=7)
        if k + ncols >= len(trackers):
            ax.set_xlabel("lifetime (frames)", fontsize=7)
            ax.xaxis.set_tick_params(labelbottom=True)
    fig.suptitle("feature lifetimes per tracker, each panel on its own count scale (cf. dissertation Fig 6-1)", fontsize=9)
    fig.tight_layout()
    save(fig, out_dir, "fig6-1_tracking_lifetimes",
         "How many frames each feature lived, a histogram per tracker (n features and the median in each title; the "
         "count axes differ: Lucas–Kanade re-detects many short-lived features). "
         + settings_text(scenario, TRACKING_SETTINGS))


def tracking_figures(folder, out_dir, scenario):
    if os.path.exists(os.path.join(folder, "tracking", "error_by_age.csv")):
        tracking_error_by_age_figure(folder, out_dir, scenario)
    if os.path.exists(os.path.join(folder, "tracking", "lifetimes.csv")):
        tracking_lifetimes_figure(folder, out_dir, scenario)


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


RECON_SETTINGS = ("platform.type", "pipeline.reconstruct.pixel_noise_px", "pipeline.reconstruct.max_matches_per_pair",
                  "platform.arm.reported_pose_error.position_m", "platform.arm.reported_pose_error.bias_position_m")
RECON_BARS = (("median_error_m", "median"), ("rms_error_m", "RMS"), ("aligned_median_error_m", "median after alignment"))


def recon_bars(ax, section, title):
    methods = [m for m in METHOD_ORDER if m in section] + sorted(set(section) - set(METHOD_ORDER))
    width = 0.8 / len(RECON_BARS)
    for i, (key, label) in enumerate(RECON_BARS):
        # null (nothing measured) draws no bar, rather than the floor an exact result gets
        ys = [max(section[m][key], FLOOR_M) * 1000 if number(section[m].get(key)) is not None else math.nan for m in methods]
        ax.plot([j + (i - 1) * width for j in range(len(methods))], ys, ls="none", marker="os^"[i], ms=6, label=label,
                color=f"C{i}")
    ticks = [f"{method_label(m)}\nn = {int(section[m]['points'])}" if number(section[m].get("points")) is not None
             else f"{method_label(m)}\nn/a" for m in methods]
    ax.set_xticks(range(len(methods)), ticks, rotation=25, fontsize=7, ha="right")
    ax.set_xlim(-0.6, len(methods) - 0.4)
    ax.set_yscale("log")
    ax.set_ylabel("3D error (mm, log)", fontsize=8)
    ax.set_title(title, fontsize=8)
    ax.grid(True, axis="y", which="both", alpha=0.3)
    return methods


def recon_errors_figure(metrics, out_dir, scenario):
    sections = [(s, t) for s, t in (("recon", "the run's front end"), ("recon_control", "truth-correspondence control"))
                if metrics.get(s)]
    fig, axes = plt.subplots(1, len(sections), figsize=(6.5 * len(sections), 4.6), squeeze=False, sharey=True)
    for ax, (s, t) in zip(axes[0], sections):
        recon_bars(ax, metrics[s], t)
    axes[0][0].legend(fontsize=7)
    fig.suptitle("3D reconstruction error per method (no marker: not measured; under 1 µm drawn at 1 µm)", fontsize=9)
    fig.tight_layout()
    save(fig, out_dir, "recon_errors",
         "Median, RMS and per-pair-aligned median 3D error (mm, log) of each method's reconstructed points, "
         + " and ".join(t for _, t in sections) + "; n: points scored per method; a missing marker: not measured; "
         "under 1 µm (exact up to rounding) drawn at 1 µm. "
         + settings_text(scenario, RECON_SETTINGS))


def run_figures(folder):
    """Whatever the run's files allow: the sensor figures from its frames and truth alone, the
    scores' figures where metrics.json has them."""
    metrics = {}
    if os.path.exists(os.path.join(folder, "metrics.json")):
        with open(os.path.join(folder, "metrics.json")) as f:
            metrics = json.load(f)
    scenario = read_scenario(folder)
    out_dir = os.path.join(folder, "figures")
    sensor_figures(folder, out_dir, scenario)
    if "volumetry" in metrics:
        volumetry_figures(folder, out_dir, scenario)
    if "tracking" in metrics:
        tracking_figures(folder, out_dir, scenario)
    if "mosaic" in metrics:
        mosaic_figures(folder, out_dir, metrics["mosaic"], scenario)
    recon = metrics.get("recon", {})
    if recon:
        recon_errors_figure(metrics, out_dir, scenario)
        vertices = os.path.join(folder, "recon", "vertices.csv")
        if os.path.exists(vertices):
            fig, notes = reconstruction_figure(reconstruction_columns(vertices, reconstruction_methods(recon)),
                                               "reconstructed vertices against the truth (cf. dissertation Fig 8-25)")
            if fig is not None:
                save(fig, out_dir, "fig8-25_reconstruction",
                     "Reconstructed vertices against the truth (grey): a column per method (Plücker lines beside the "
                     "8-point algorithm, as Fig 8-25 compares them), the side view above the view from above, each "
                     f"estimate coloured by its 3D error (log). {notes}. " + settings_text(scenario, RECON_SETTINGS))
    write_captions(out_dir)


RUN_FILES = ("metrics.json", "scenario.yaml", "camera", "truth")  # any of them: a run folder (metrics.json optional)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: grove_figures.py DIR")
    folder = sys.argv[1]
    if os.path.exists(os.path.join(folder, "summary.csv")):
        sweep_figures(folder)
    elif any(os.path.exists(os.path.join(folder, f)) for f in RUN_FILES):
        run_figures(folder)
    else:
        sys.exit(f"{folder}: neither a sweep folder (summary.csv) nor a run folder (metrics.json, scenario.yaml, camera/ or truth/)")


if __name__ == "__main__":
    main()
