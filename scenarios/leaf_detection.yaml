# The dissertation's leaf and fruit detection (ch. 5) on the harvest arm's frames: leaf detection's
# patches (sharpen, large opening, watershed, the brightest quarter, small opening) with fruit
# among them by shape — so green fruit count too — against an orange-colour detector, scored by
# the fruit each frame truly shows (≥ 30 % of the projected disk). Half the fruit is unripe. Also
# the corners each enhancement (none, equalize, hsv_value, sharpen, emboss) yields, front-lit and
# backlit. This is the Table 5-1-sized case (about 7 ripe and 14 unripe visible instances over
# 10 frames); scenarios/fruit_detection.yaml scores a sample of ~900.
name: leaf_detection
seed: 9
grove:
  rows: 1
  trees_per_row: 1
  canopy: {height_m: [2.4, 2.4], radius_m: [1.35, 1.35]}
  leaves: {area_density_m2_per_m3: 8.0}
  fruit: {per_tree: 250, ripe_fraction: 0.5}
platform:
  type: arm
  arm:
    base_x_m: 0.0
    base_y_m: -2.9
    base_z_m: 0.5
    base_yaw_deg: 90
    path: {tree: 1, width_m: 0.6, height_m: 0.4, shots: 12, standoff_m: 0.38, stop_s: 2}
sensors:
  camera: {preset: dissertation_table_8_1, image_noise_sigma: 2.0}
pipeline:
  detection: {enabled: true, segment_size_px: 0}
sweep:
  pipeline.detection.segment_size_px: [0, 3, 5, 7, 10, 14]
  grove.light.sun_azimuth_deg: [180, 0]   # behind the camera (south), and backlit (north, behind the tree)
