# Which GPS a LADAR canopy survey needs (ch. 9): the scouting vehicle down every alley of two rows
# with RTK, DGPS or a standalone receiver, three groves each. Per tree, only the canopies that
# are fully seen and held one to one by a tree are scored, and a poor GPS merges or splits them,
# so its per-tree error can be undefined (0 of n scored) or drawn from the few trees it kept: the
# block's total volume against the true total (volumetry.total_volume_error_pct) ranks the
# receivers by what a grower would get.
#   grove sweep scenarios/gps_presets.yaml     9 points, about 1 CPU-min; results/reference/gps_presets
name: gps_presets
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
                           # the hulls of the sparser slices run 6–10 % low: see scenarios/ladar_volume.yaml's sweep)
    start_margin_m: 2.0
    vibration: {amplitude_m: 0.01, frequency_hz: 2.0}
    ladar_mount: {z_m: -0.25}   # low on the frame, 0.25 m above the ground: it sees the crowns' skirts
sensors:
  camera: {preset: dissertation_table_7_1, fps: 0.05}   # a frame now and then; the LADAR is the sensor here
  # 361 beams: the LMS-200's 0.5° mode (the shipped vineyard log's); the dissertation's 1° (180
  # beams) leaves the crown tops up to 0.115 m short over the five seeds: see scenarios/ladar_volume.yaml's sweep.
  ladar: {pattern: line_2d, fov_deg: 180, beams: 361, rate_hz: 5, max_range_m: 81}
  gps: {preset: rtk, rate_hz: 1}
pipeline:
  volumetry: {enabled: true, grouping: cluster}
sweep:
  seed: [11, 12, 13]   # three groves and noise draws
  sensors.gps.preset: [rtk, dgps, standalone]
