# The scouting vehicle down one 40 m row (ch. 7 and 9): the mosaicing camera (Table 7-1) at
# 10 fps, the 2D LADAR at 5 Hz and the GPS at 1 Hz.
name: scouting_row
seed: 7
grove:
  rows: 2
  trees_per_row: 10
  tree_spacing_m: 4.0
  row_spacing_m: 6.0
platform:
  type: vehicle
  vehicle:
    path: alley
    first_alley: 1        # between the two rows: the LADAR sees both
    speed_mps: 0.4
    start_margin_m: 2.0
    vibration: {amplitude_m: 0.01, frequency_hz: 2.0, roll_amplitude_deg: 0.5, yaw_amplitude_deg: 0.5}
    camera_mount: {z_m: 1.0, yaw_deg: 90}
sensors:
  camera: {preset: dissertation_table_7_1, fps: 10, image_noise_sigma: 2.0}
  ladar: {pattern: line_2d, fov_deg: 180, beams: 180, rate_hz: 5, max_range_m: 81}
  gps: {preset: rtk, rate_hz: 1}
