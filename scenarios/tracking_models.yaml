# The dissertation's tracker experiment (ch. 6) under its own assumptions, on rendered frames:
# each feature measured where it truly is (measurement: truth, as its virtual point sets were —
# features consistently detected, hidden ones removed), with Gaussian noise and per-frame dropout
# on that measurement, and its models as printed (eq 6-3's α; less noise on higher tree nodes)
# beside the repaired ones. The scouting vehicle's camera (Table 7-1, 10 fps) along a row, as in
# tracking_occlusion, which runs the same trackers on gated Lucas–Kanade with swaying occluders.
#   grove sweep scenarios/tracking_models.yaml && grove figures results/tracking_models/sweep
name: tracking_models
seed: 5
grove:
  rows: 1
  trees_per_row: 3
  tree_spacing_m: 4.0
  row_spacing_m: 6.0
  canopy: {height_m: [2.2, 2.8], radius_m: [1.2, 1.6]}
  leaves: {area_density_m2_per_m3: 6.0}
platform:
  type: vehicle
  vehicle:
    path: alley
    first_alley: 0
    speed_mps: 0.4
    start_margin_m: 0.0
    duration_s: 10
    camera_mount: {z_m: 1.2, yaw_deg: 90}   # looking left at the row
sensors:
  camera: {preset: dissertation_table_7_1, fps: 10, image_noise_sigma: 1.0}
pipeline:
  tracking: {enabled: true, trackers: all, features: 300, noise_px: 0, dropout: 0,
             mesh_alpha: both, tree_noise: both, measurement: truth,
             first_frame: 30}   # from where the first canopy fills the view
sweep:
  seed: [5, 6, 7, 8, 9]     # five groves and noise draws: summary_by_seed.csv gives mean ± 95 % interval
  pipeline.tracking.dropout: [0, 0.05, 0.1, 0.2, 0.3]
  pipeline.tracking.noise_px: [0, 1, 2, 4]
