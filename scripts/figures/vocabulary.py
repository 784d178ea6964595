"""The vocabulary: what each key, metric, method and id class means, in words and units, and the
labels drawn from it (an unknown key is named by its last dotted component)."""
import math


FLOOR_M = 1e-6  # errors below 1 µm (exact up to rounding) are drawn at 1 µm on the log scale
M_PER_IN = 0.0254
SCENARIO_SECTIONS = ("seed", "grove", "platform", "sensors", "scan", "pipeline")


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
    "total_volume_error_pct": ("total volume error of the block against the true total (same definition)", "%", 1.0,
                               "linear"),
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
