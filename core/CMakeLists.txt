configure_file(version.h.in ${CMAKE_BINARY_DIR}/generated/core/version.h @ONLY)

add_library(grove_core
  camera_model.cc
  config.cc
  config_yaml.cc
  config_writer.cc
  csv.cc
  data_dir.cc
  error.cc
  file_io.cc
  geodesy.cc
  geoid.cc
  hull.cc
  memory.cc
  nmea.cc
  panorama.cc
  parallel.cc
  plucker.cc
  ply.cc
  png.cc
  pose.cc
  recording.cc
  recording_ladar.cc
  recording_truth.cc
  rng.cc
  tum.cc
)
target_include_directories(grove_core PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(grove_core PUBLIC Eigen3::Eigen yaml-cpp Threads::Threads
                                 PRIVATE PNG::PNG GeographicLib::GeographicLib Qhull::qhull_r)
