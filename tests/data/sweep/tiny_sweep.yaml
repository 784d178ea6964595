# Six cheap points (about 1.6 s each on one core): a small arm Recording per point,
# reconstructed from truth correspondences; the sweep tests' and the sweep benchmark's scenario.
name: sweep_tiny
seed: 3
grove:
  rows: 1
  trees_per_row: 1
  canopy: {height_m: [2.4, 2.4], radius_m: [1.35, 1.35]}
  leaves: {area_density_m2_per_m3: 4.0}
  fruit: {per_tree: 100}
platform:
  type: arm
  arm: {base_x_m: 0, base_y_m: -2.9, base_z_m: 0.5, base_yaw_deg: 90,
        path: {tree: 1, width_m: 0.2, height_m: 0.1, shots: 4, stop_s: 1}}
sensors:
  camera: {preset: dissertation_table_8_1}
pipeline:
  reconstruct: {enabled: true, features: truth, truth_grid_px: 32, pixel_noise: uniform}
sweep:
  pipeline.reconstruct.pixel_noise_px: [0, 0.5, 1, 2, 4, 8]
