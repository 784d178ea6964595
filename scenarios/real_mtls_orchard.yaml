# A real log: the LFuji-air MTLS test data (a Velodyne VLP-16 and a Leica RTK track through a Fuji
# apple orchard; data/real/mtls-apple-orchard, MIT licence; Gené-Mola et al., Data in
# Brief 29 (2020) 105248). `grove run` imports it into the run folder in place of a simulation and
# runs the volumetry on it unchanged; with no truth, the canopies are reported as measured.
# The VLP-16 rides on its side: its spin axis along the travel, its y axis up (its returns put the
# ground at y = −1.7 m), hence roll 90°, yaw 90° from the vehicle frame (x forward, y left, z up).
#   grove run scenarios/real_mtls_orchard.yaml
name: real_mtls_orchard
platform:
  type: recording
  vehicle:
    axle_height_m: 0.5
    ladar_mount: {z_m: 1.2, roll_deg: 90, yaw_deg: 90}
recording:
  format: velodyne_pcap
  pcap: ../data/real/mtls-apple-orchard/velodyne_data_20frames_sample.pcap
  gnss: ../data/real/mtls-apple-orchard/GNSS_Track_data_sample.txt
  offset_y_m: 0.30        # the authors' antenna-to-LiDAR offset (0, 0.30, 0.06), read as left and up
  offset_z_m: 0.06
  utm_zone: 31
sensors:
  ladar: {pattern: spinning_3d, max_range_m: 30}
pipeline:
  # A fruit wall, not trees to segment: its headline is per metre of row (hedgerow.*); its row
  # has canopy in 85 % of its metres, under auto's 90 %, so the key says it.
  volumetry: {enabled: true, grouping: cluster, ground: ransac, structure: hedgerow}
