# The simulated counterpart of scenarios/real_protolidar_row.yaml: a vine-like hedge of narrow,
# close-planted canopies, scanned from 0.8 m by a LMS-200-like line scanner (180° from straight
# down to straight up in 0.5° steps, 5 mm σ, 8 m range) 0.6 m above the ground, a scan every
# 0.2 m along 5.8 m of row; the volumetry and the real. checks as on the real log, plus their
# errors here.
#   grove run scenarios/sim_protolidar_like.yaml
name: sim_protolidar_like
seed: 3
grove:
  rows: 1
  trees_per_row: 11
  tree_spacing_m: 0.6
  row_spacing_m: 2.2        # the alley's centre 1.1 m from the trunks
  canopy: {height_m: [1.4, 1.6], radius_m: [0.3, 0.35]}
platform:
  type: vehicle
  vehicle:
    path: alley
    first_alley: 0
    speed_mps: 1.0
    start_margin_m: 0.0
    duration_s: 5.8
    vibration: {amplitude_m: 0.0}
    axle_height_m: 0.5
    ladar_mount: {z_m: 0.1}
sensors:
  ladar: {pattern: line_2d, fov_deg: 180, start_angle_deg: -90, beams: 361, rate_hz: 5, max_range_m: 8.0,
          noise: {range_sigma_m: 0.005}}
  gps: {preset: rtk, rate_hz: 1}
  camera: {fps: 0.01}
pipeline:
  volumetry: {enabled: true, grouping: cluster, ground: ransac, min_points: 20}
