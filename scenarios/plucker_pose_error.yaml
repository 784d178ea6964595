# Where does the reported pose's error overtake the pixel noise for Plücker-line triangulation?
# Per-frame pose error bounded by 0.5 to 5 mm (uniform in a ball: no frame is off by more)
# against uniform ±h px of feature noise, on the dissertation's harvest scan at 15 in (a pixel
# there is about 0.5 mm across on the canopy: 0.38 m / 747 px). The real front end and the
# truth-correspondence control side by side. Run
#   grove sweep scenarios/plucker_pose_error.yaml && grove figures results/plucker_pose_error/sweep
# (reference: results/reference/plucker_pose_error/).
name: plucker_pose_error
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
    reported_pose_error: {noise: bounded, position_m: 0}
sensors:
  camera: {preset: dissertation_table_8_1, image_noise_sigma: 2.0}
pipeline:
  reconstruct: {enabled: true, features: per_method, truth_control: true, truth_grid_px: 12,
                pixel_noise: uniform, pixel_noise_px: 0}
sweep:
  platform.arm.reported_pose_error.position_m: [0, 0.0005, 0.001, 0.002, 0.003, 0.005]  # per frame, at most
  pipeline.reconstruct.pixel_noise_px: [0, 0.5, 1, 2, 4]                                # ± px, uniform
