# Your own detector beside the built-in ones (docs/tasks.md, "Score your own algorithm"): the quickstart's
# row seen from its alley, every built-in fruit detector run and scored into metrics.json; export
# the frames (grove export RUN --format coco), run yours on them, and `grove score` puts its
# score beside theirs, on the same frames and the same truth; and score the reported camera
# trajectory (camera/poses.tum) against the true one, as evo would.
name: outside_detector
seed: 7
grove:
  rows: 1
  trees_per_row: 3
  tree_spacing_m: 4.0
  row_spacing_m: 6.0
  origin: {lat_deg: 29.64, lon_deg: -82.35, alt_m: 30}
  canopy: {model: gaussian_crown, height_m: [1.5, 3.0], radius_m: [1.0, 1.8], bumps: [3, 8]}
  leaves: {area_density_m2_per_m3: 4.0, leaf_length_m: 0.07, shell_depth_m: 0.3}
  fruit: {per_tree: 435, ripe_fraction: 0.7, radius_m: [0.029, 0.037]}   # a mature orange tree (NASS)
  light: {sun_elevation_deg: 50, sun_azimuth_deg: 135, shadows: true}
platform:
  type: vehicle
  vehicle:
    path: alley
    first_alley: 0
    speed_mps: 0.8
    start_margin_m: 1.0
    duration_s: 15
    camera_mount: {z_m: 0.8, yaw_deg: 90}
    # what the robot reports of its camera's pose: 5 mm and 0.2° of noise a frame on a 2 cm bias,
    # for the trajectory score of the example (docs/tasks.md)
    reported_pose_error: {position_m: 0.005, rotation_deg: 0.2, bias_position_m: 0.02}
sensors:
  camera: {preset: dissertation_table_8_1, image_noise_sigma: 2.0, fps: 2}
pipeline:
  detection: {enabled: true}
