"""A sweep's table (summary.csv, or with a seed axis the means over the seeds) and what it draws:
the figure families, the dissertation figure each answers, the x axes, the series and the facets."""
import csv
import os

from .vocabulary import CATEGORICAL, METHOD_ORDER, SCENARIO_SECTIONS, number, parameter, value_label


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
    ("volume_error", [("volumetry.volume_error_pct.{}", "volume_error_pct")],
     ("volumetry.canopies_scored", "trees scored", "volumetry.trees")),
    # The block's total against the true total: every canopy counts, merged or split.
    ("total_volume_error", [("volumetry.total_volume_error_pct.{}", "total_volume_error_pct")], ("volumetry.trees", "trees")),
    ("volume_within_10pct", rows_of("volumetry.volume_errors.{}.", "within_10pct_share"),
     ("volumetry.volume_errors.{}.n", "fully seen trees")),
    ("height_error", rows_of("volumetry.", "height_error_m", "height_error_max_m"),
     ("volumetry.canopies_scored", "trees scored", "volumetry.trees")),
    ("mosaic_path_error", rows_of("mosaic.{}.", "path_error_px"), ("mosaic.{}.frames", "frames")),
    ("mosaic_drift", rows_of("mosaic.{}.", "drift_px_per_10m", "vertical_deviation_px_per_10m"), ("mosaic.{}.frames", "frames")),
    ("mosaic_quality", rows_of("mosaic.{}.", "ssim", "psnr_db", "seam_discord"), ("mosaic.{}.frames", "frames")),
)
FAMILY_TITLES = {"recon_error": "3D error, the run's front end", "recon_control_error": "3D error, truth-correspondence control",
                 "reprojection": "reprojection error, truth-correspondence control", "fruit_recall": "fruit detection rate by class",
                 "height_error": "canopy height error",
                 "total_volume_error": "the block's total canopy volume against the true total", "mosaic_drift": "mosaic vertical drift",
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
