# Fruit detection (dissertation ch. 5) on a sample large enough to mean something: the harvest
# arm scans a 1.0 m × 0.8 m patch of a fruit-laden canopy (1000 fruit, half of them green) from
# 0.5 m in 80 stop-and-shoot frames, once front-lit (sun behind the camera, south) and once
# backlit (sun behind the tree, north). Every detector is scored one to one against the fruit
# each frame truly shows (≥ 30 % of its projected disk) and beside chance: as many detections per
# frame, uniform over the image. Detectors: leaf_points (every leaf-detection point, Table 5-1's
# colour-blind fruit detection), shape (those of round patches), colour (orange blobs). The
# Table 5-1-sized case (about 15 fruit a class) is scenarios/leaf_detection.yaml. Run with
#   grove sweep scenarios/fruit_detection.yaml && grove figures results/fruit_detection/sweep
# (20 points, ~3 CPU-min each; reference: results/reference/fruit_detection/, its table.md the
# figures' fruit_detection_table.md).
name: fruit_detection
seed: 9
grove:
  rows: 1
  trees_per_row: 1
  canopy: {height_m: [2.4, 2.4], radius_m: [1.35, 1.35]}
  leaves: {area_density_m2_per_m3: 8.0}
  fruit: {per_tree: 1000, ripe_fraction: 0.5}
  light: {sun_elevation_deg: 45, sun_azimuth_deg: 180}
platform:
  type: arm
  arm:
    base_x_m: 0.0
    base_y_m: -2.9
    base_z_m: 0.5
    reach_m: 0.6
    base_yaw_deg: 90
    path: {tree: 1, width_m: 1.0, height_m: 0.8, shots: 80, standoff_m: 0.5, stop_s: 2}
sensors:
  camera: {preset: dissertation_table_8_1, image_noise_sigma: 2.0}
pipeline:
  detection: {enabled: true, segment_size_px: 0}
sweep:
  seed: [9, 10, 11, 12, 13]     # five groves, paths and noise draws: summary_by_seed.csv gives mean ± 95 % interval
  grove.light.sun_azimuth_deg: [180, 0]   # front-lit (south, behind the camera), backlit (north)
  pipeline.detection.segment_size_px: [0, 8]   # AutoSegmentSize, and the 8-px disk of the printed code
