# The dissertation's comparison (ch. 8): the 8-point algorithm, which recovers the motion from the
# images, against Plücker-line triangulation from the arm's reported poses, with noise on the
# feature coordinates and a limit on the correspondences each pair gives the methods. The harvest
# arm scans a 0.4 m × 0.3 m canopy patch from 15 in (0.38 m) in 20 stop-and-shoot images 10 cm apart.
#
# Where is the 8-point algorithm "hypersensitive" (Fig 8-11: ±4 px gave a 6.33-in error at 15 in)?
# Every point runs the real front end (guided matching for Plücker, DLT and bundle adjustment;
# unguided for the 8-point and 5-point) and, beside it, the truth-correspondence control: a pixel
# grid matched by the true geometry, so that recon_control's errors are the method's alone. The
# noise is uniform ±h px on each coordinate (±0.5 px is the size of integer round-off). The 8-point
# algorithm runs as the dissertation ran it, without the model selection (GRIC) that by default
# refuses pairs a homography explains as well. Run with
#   grove sweep scenarios/eight_point_vs_plucker.yaml && grove figures results/eight_point_vs_plucker/sweep
# (reference: results/reference/eight_point_vs_plucker/).
name: eight_point_vs_plucker
seed: 7
grove:
  rows: 1
  trees_per_row: 1
  canopy: {height_m: [2.4, 2.4], radius_m: [1.35, 1.35]}
  leaves: {area_density_m2_per_m3: 8.0, shell_depth_m: 0.3}   # a closed outer canopy at 15 in
platform:
  type: arm
  arm:
    base_x_m: 0.0
    base_y_m: -2.9
    base_z_m: 0.5
    base_yaw_deg: 90
    camera_mount: {x_m: 0.0, y_m: 0.05, z_m: 0.04}
    path: {tree: 1, width_m: 0.4, height_m: 0.3, shots: 20, standoff_m: 0.38, stop_s: 3,
           max_step_in: 10, joint_speed_rad_s: 0.6}
sensors:
  camera: {preset: dissertation_table_8_1, image_noise_sigma: 2.0}
pipeline:
  reconstruct: {enabled: true, features: per_method, truth_control: true, truth_grid_px: 12,
                pixel_noise: uniform, pixel_noise_px: 0, max_matches_per_pair: 0,
                eight_point_model_selection: false}
sweep:
  pipeline.reconstruct.pixel_noise_px: [0, 0.5, 1, 2, 4]                  # ± px, uniform
  pipeline.reconstruct.max_matches_per_pair: [8, 12, 20, 50, 100, 1000]   # correspondences per pair
