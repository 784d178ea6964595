# The quickstart: a small grove, built end to end in seconds.
name: quickstart
seed: 7
grove:
  rows: 1
  trees_per_row: 3
  tree_spacing_m: 4.0
  row_spacing_m: 4.0
  origin: {lat_deg: 29.64, lon_deg: -82.35, alt_m: 30}
  canopy: {model: gaussian_crown, height_m: [1.5, 3.0], radius_m: [1.0, 1.8], bumps: [3, 8]}
  leaves: {area_density_m2_per_m3: 4.0, leaf_length_m: 0.07, shell_depth_m: 0.3}
  fruit: {per_tree: 60, ripe_fraction: 0.7, radius_m: [0.035, 0.045]}
  light: {sun_elevation_deg: 50, sun_azimuth_deg: 135, shadows: true}
