# The quickstart: a small grove, the scouting vehicle down the alley beside it with its camera,
# LADAR and GPS, into one run folder; then every reconstruction method on its frame pairs and the
# LADAR volumetry of the row's south side, scored against the truth into metrics.json — about 40 s
# on 2 cores (41 s measured on the 2-core development machine, nothing else running).
name: quickstart
seed: 7
grove:
  rows: 1
  trees_per_row: 3
  tree_spacing_m: 4.0
  row_spacing_m: 6.0       # alleys 6 m apart: the vehicle drives 3 m from the trunks
  origin: {lat_deg: 29.64, lon_deg: -82.35, alt_m: 30}
  canopy: {model: gaussian_crown, height_m: [1.5, 3.0], radius_m: [1.0, 1.8], bumps: [3, 8]}
  leaves: {area_density_m2_per_m3: 4.0, leaf_length_m: 0.07, shell_depth_m: 0.3}
  fruit: {per_tree: 435, ripe_fraction: 0.7, radius_m: [0.029, 0.037]}   # a mature orange tree (NASS)
  light: {sun_elevation_deg: 50, sun_azimuth_deg: 135, shadows: true}
platform:
  type: vehicle
  vehicle:
    path: alley
    first_alley: 0        # south of the row, y = −3 m
    speed_mps: 0.8
    start_margin_m: 1.0
    duration_s: 15
    vibration: {amplitude_m: 0.01, frequency_hz: 2.0}
    camera_mount: {z_m: 0.8, yaw_deg: 90}   # looking left, at the row
sensors:
  camera: {preset: dissertation_table_8_1, image_noise_sigma: 2.0, fps: 4}
  ladar: {pattern: line_2d, fov_deg: 180, beams: 180, rate_hz: 5, max_range_m: 81,
          noise: {range_sigma_m: 0.01}}
  gps: {preset: rtk, rate_hz: 1}
pipeline:
  # the real front end (guided matching for the methods given the reported motion, unguided for
  # those that recover it) beside the truth-correspondence control; the guided matches also
  # chained into tracks, each triangulated from all its views (plucker_tracks)
  reconstruct: {enabled: true, features: per_method, truth_control: true, tracks: true,
                guided: {near_m: 1.0, far_m: 20.0}}   # the row seen from the alley
  volumetry: {enabled: true}   # one side of the row only: the hull misses the far half
