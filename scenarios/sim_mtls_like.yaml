# The simulated counterpart of scenarios/real_mtls_orchard.yaml, for judging the simulation's
# realism against the real log: a hedgerow of close-planted trees, the vehicle down the alley at
# walking pace for 2 s with a VLP-16-like spinning LiDAR on its side (16 channels over ±15°,
# 10 Hz, its spin axis along the travel, 1.7 m up) and an RTK receiver at 5 Hz; the volumetry and
# the cloud's own geometry checks (real.) exactly as on the real log, plus their errors here.
#   grove run scenarios/sim_mtls_like.yaml
name: sim_mtls_like
seed: 5
grove:
  rows: 2
  trees_per_row: 6
  tree_spacing_m: 1.2       # a fruit wall: the crowns touch
  row_spacing_m: 3.6
  # Clear trunks to 0.8–1 m, as in a trained apple orchard, so that the trunk check (real.trunks,
  # real.trunk_tilt_deg: the returns 0.2–0.8 m up) finds trunks here as it does in the real log.
  canopy: {height_m: [2.8, 3.4], radius_m: [0.7, 0.9], skirt_height_m: [0.8, 1.0]}
platform:
  type: vehicle
  vehicle:
    path: alley
    first_alley: 1          # between the two rows
    speed_mps: 0.3
    start_margin_m: 0.0     # from the row's first trunk
    duration_s: 2.0
    axle_height_m: 0.5
    ladar_mount: {z_m: 1.2, roll_deg: 90, yaw_deg: 90}
sensors:
  ladar: {pattern: spinning_3d, channels: 16, vertical_fov_deg: [-15, 15], azimuth_steps: 1800, rate_hz: 10,
          max_range_m: 30, noise: {range_sigma_m: 0.03}}
  gps: {preset: rtk, rate_hz: 5}
  camera: {fps: 0.01}
pipeline:
  volumetry: {enabled: true, grouping: cluster, ground: ransac}
