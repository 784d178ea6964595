add_library(grove_algos
  detection/enhancement.cc
  detection/fruit_detection.cc
  features/guided_matching.cc
  features/matching.cc
  mosaic/crop_edge.cc
  mosaic/opencv_stitcher.cc
  mosaic/sequence_mosaic.cc
  recon/bundle_adjustment.cc
  recon/eight_point.cc
  recon/interest_points.cc
  recon/opencv_baselines.cc
  recon/surface_grid.cc
  recon/plucker_triangulation.cc
  recon/reconstruct_options.cc
  recon/two_view_pipeline.cc
  tracking/active_mesh.cc
  tracking/active_tree.cc
  tracking/sequence_tracking.cc
  volumetry/canopies.cc
  volumetry/gis.cc
  volumetry/gps_path.cc
  volumetry/hedgerow.cc
  volumetry/point_cloud.cc
  volumetry/volumetry.cc
)
# Only the OpenCV modules used: opencv_world-style ${OpenCV_LIBS} would pull in highgui's libGL.
target_link_libraries(grove_algos PUBLIC grove_core PRIVATE opencv_core opencv_imgproc opencv_features2d opencv_video opencv_calib3d opencv_stitching Ceres::ceres)
target_include_directories(grove_algos PRIVATE ${OpenCV_INCLUDE_DIRS})
