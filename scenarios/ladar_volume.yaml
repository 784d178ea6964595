# The dissertation's LADAR volumetry (ch. 9): the scouting vehicle drives every alley of two rows
# (serpentine) with the 2D LADAR on its rear axle (180°, 5 Hz, 81 m; 361 beams, the dissertation's
# 180 in the sweep) and the GPS
# antenna on the LADAR; each canopy's volume and height come from the returns, grouped
# automatically, and are scored against the true canopies.
#   grove run scenarios/ladar_volume.yaml                  one run (rtk)
#   grove sweep scenarios/ladar_volume.yaml                the GPS presets, beams, speeds and vibration,
#                                                          5 seeds (120 points, ~8 CPU-min; results/reference/ladar_volume)
name: ladar_volume
seed: 11
grove:
  rows: 2
  trees_per_row: 4
  tree_spacing_m: 4.0     # the dissertation's 4 m pitch
  row_spacing_m: 6.0
  canopy: {height_m: [1.8, 2.8], radius_m: [1.0, 1.5]}
platform:
  type: vehicle
  vehicle:
    path: serpentine
    first_alley: 0
    alleys: 3
    alley_step: 1         # every alley: each row is seen from both sides
    speed_mps: 0.4         # 8 cm between scans at 5 Hz: every tree within ±10 % (at 0.8 m/s, 16 cm,
                           # the hulls of the sparser slices run 6–10 % low: see the sweep)
    start_margin_m: 2.0
    vibration: {amplitude_m: 0.01, frequency_hz: 2.0}
    ladar_mount: {z_m: -0.25}   # low on the frame, 0.25 m above the ground: it sees the crowns' skirts
sensors:
  camera: {preset: dissertation_table_7_1, fps: 0.05}   # a frame now and then; the LADAR is the sensor here
  # 361 beams: the LMS-200's 0.5° mode (the shipped vineyard log's); the dissertation's 1° (180
  # beams) leaves the crown tops up to 0.115 m short over the five seeds: see the sweep.
  ladar: {pattern: line_2d, fov_deg: 180, beams: 361, rate_hz: 5, max_range_m: 81}
  gps: {preset: rtk, rate_hz: 1}
pipeline:
  volumetry: {enabled: true, grouping: cluster}
sweep:
  seed: [11, 12, 13, 14, 15]   # five groves and noise draws
  sensors.ladar.beams: [180, 361]   # the dissertation's 1°, and the LMS-200's 0.5°
  sensors.gps.preset: [rtk, dgps, standalone]
  platform.vehicle.speed_mps: [0.4, 0.8]
  platform.vehicle.vibration.amplitude_m: [0.0, 0.03]
