# COLMAP beside the built-in reconstruction methods in half a minute (docs/tasks.md, "Score your
# own algorithm"): harvest_zigzag's arm and canopy, its zigzag cut to 12 shots over a 0.3 m × 0.2 m
# patch, for scripts/colmap_peer.sh with the sequential matcher. The full comparison, 75 shots
# and exhaustive matching, is scripts/colmap_reference.sh's (results/reference/colmap_peer/).
name: colmap_peer_short
seed: 7
grove:
  rows: 1
  trees_per_row: 3
  tree_spacing_m: 4.0
  row_spacing_m: 6.0
  canopy: {height_m: [2.2, 2.8], radius_m: [1.2, 1.5]}
platform:
  type: arm
  arm:
    base_x_m: 4.0         # facing tree 2, south of it …
    base_y_m: -3.0
    reach_m: 0.6          # … parked 0.6 m short of the patch's centre (the arm's working distance),
                          # whatever the size of the canopy that the seed grows
    base_z_m: 0.5         # the arm's plate on the trailer deck
    base_yaw_deg: 90
    camera_mount: {x_m: 0.0, y_m: 0.05, z_m: 0.04}   # beside the flange centre
    path: {tree: 2, width_m: 0.3, height_m: 0.2, shots: 12, standoff_m: 0.38, stop_s: 3,
           max_step_in: 10, joint_speed_rad_s: 0.6}
    reported_pose_error: {position_m: 0.0, rotation_deg: 0.0}
sensors:
  camera: {preset: dissertation_table_8_1, image_noise_sigma: 2.0}
pipeline:
  # The real front end: guided matching for the methods given the arm's reported motion, unguided
  # for those that recover it; and every method again on the truth correspondences (the control).
  reconstruct: {enabled: true, features: per_method, truth_control: true, tracks: true}
