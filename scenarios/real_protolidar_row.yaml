# A real log: SICK LMS-200 scans along a vineyard row (the PROTOLIDAR package's LIDAR_data;
# data/real/protolidar-vineyard-2d, GPL; Llorens, Gil, Llop, Escolà, Sensors 11 (2011)
# 2177–2194). The scans are a line_2d LADAR looking at the row on its left, its positions along the
# row logged instead of GPS; `grove run` imports them and runs the volumetry unchanged.
#   grove run scenarios/real_protolidar_row.yaml
name: real_protolidar_row
platform:
  type: recording
recording:
  format: sick_scans
  csv: ../data/real/protolidar-vineyard-2d/scans.csv
  # row_spacing_m: M would put the scanner at the alley's centre (the row's line at y = 0) and drop
  # the returns past the far alley's centre; the log does not give its rows' spacing.
sensors:
  ladar: {pattern: line_2d, max_range_m: 8.0}
pipeline:
  volumetry: {enabled: true, grouping: cluster, ground: ransac, min_points: 20}
