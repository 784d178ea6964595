# The dissertation's tracker experiment (ch. 6) on rendered frames instead of virtual point sets:
# the scouting vehicle's camera (Table 7-1, 10 fps) along a row, Lucas–Kanade with feature
# management, the active mesh and the active tree, with measurement noise and per-frame dropout on
# their inputs, and with leafy branches swaying between the camera and the row (occlusion as
# geometry: the branches move on their own and hide the canopy behind them).
# The dissertation's models as printed run beside the repaired ones on the same measurements
# (mesh_alpha, tree_noise: both). Scored against each feature's true motion (true depth and
# poses, occlusion known).
#   grove sweep scenarios/tracking_occlusion.yaml && grove figures results/tracking_occlusion/sweep
name: tracking_occlusion
seed: 5
grove:
  rows: 1
  trees_per_row: 3
  tree_spacing_m: 4.0
  row_spacing_m: 6.0
  canopy: {height_m: [2.2, 2.8], radius_m: [1.2, 1.6]}
  leaves: {area_density_m2_per_m3: 6.0}
  occluders: {spacing_m: 0, offset_m: 2.2, pivot_height_m: 2.0, length_m: 0.8, sway_amplitude_deg: 10,
              sway_period_s: 2.0}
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
             mesh_alpha: both, tree_noise: both,
             first_frame: 30}   # from where the first canopy fills the view
sweep:
  seed: [5, 6, 7, 8, 9]     # five groves and noise draws: summary_by_seed.csv gives mean ± 95 % interval
  pipeline.tracking.dropout: [0, 0.05, 0.1, 0.2, 0.3]
  pipeline.tracking.noise_px: [0, 1, 2, 4]
  grove.occluders.spacing_m: [0, 1.2]   # none, or a branch every 1.2 m on each side of the row
