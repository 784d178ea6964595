# Error in the arm's reported pose, as the dissertation met it (ch. 8): a constant bias per run
# (Fig 8-23: "locally correct", each pair's reconstruction right in shape but globally offset)
# apart from per-frame jitter. The dissertation measured a maximum difference of "about 3 in"
# between samples; the sweep goes to a bias of 3 in and to per-frame jitter bounded by 1.5 in (no
# frame off by more, so two frames differ by at most 3 in). Each point scores the raw error and,
# per pair, the error after the best similarity onto the truth (aligned_*): a bias moves the
# first, not the second. The real front end and the truth-correspondence control side by side;
# the robot states its per-frame σ (the bias it does not know) to the guided matcher's gate. Run
#   grove sweep scenarios/pose_bias_vs_jitter.yaml && grove figures results/pose_bias_vs_jitter/sweep
# (reference: results/reference/pose_bias_vs_jitter/).
name: pose_bias_vs_jitter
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
    reported_pose_error: {noise: bounded, position_m: 0, bias_position_m: 0}
sensors:
  camera: {preset: dissertation_table_8_1, image_noise_sigma: 2.0}
pipeline:
  reconstruct: {enabled: true, features: per_method, truth_control: true, truth_grid_px: 12,
                pixel_noise: uniform, pixel_noise_px: 0}
sweep:
  platform.arm.reported_pose_error.bias_position_m: [0, 0.0254, 0.0508, 0.0762]  # 0, 1, 2, 3 in
  platform.arm.reported_pose_error.position_m: [0, 0.0127, 0.0254, 0.0381]       # per frame, at most 0.5 … 1.5 in
