# Sequential image mosaicing (ch. 7): the scouting vehicle's camera (Table 7-1: 320×240, 460 px,
# 10 fps) along a row, mosaicked by the crop-edge method (tiles of Table 7-1's 640×480), by plain
# homography chaining and by OpenCV's Stitcher (SCANS), each path scored against the true image
# motion. The sweep: vehicle vibration, the camera's distance to the canopy (near: the alley's
# centre, 1.6 m from the canopy; far: 2 m further back) and the camera's roll against the travel
# direction (the dissertation's gradual vertical deviation, Fig 7-13).
#   grove sweep scenarios/mosaic_row.yaml && grove figures results/mosaic_row/sweep
name: mosaic_row
seed: 11
grove:
  rows: 1
  trees_per_row: 4
  tree_spacing_m: 4.0
  row_spacing_m: 6.0
  canopy: {height_m: [2.2, 2.8], radius_m: [1.2, 1.6]}
platform:
  type: vehicle
  vehicle:
    path: alley
    first_alley: 0
    speed_mps: 0.4
    start_margin_m: 0.0
    duration_s: 16
    vibration: {amplitude_m: 0.01, frequency_hz: 2.0, roll_amplitude_deg: 0.0, yaw_amplitude_deg: 0.0}
    camera_mount: {y_m: 0.0, z_m: 1.4, roll_deg: 0, yaw_deg: 90}
sensors:
  camera: {preset: dissertation_table_7_1, fps: 10, image_noise_sigma: 1.0}
pipeline:
  mosaic: {enabled: true, methods: all, first_frame: 10}
sweep:
  platform.vehicle.vibration.amplitude_m: [0, 0.01, 0.03]
  platform.vehicle.camera_mount.y_m: [0, -2]      # near, far (the mount's y points at the row)
  platform.vehicle.camera_mount.roll_deg: [0, 2]
