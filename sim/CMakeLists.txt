add_library(grove_sim
  arm.cc
  arm_path.cc
  platform_options.cc
  pose_track.cc
  recorders.cc
  simulate.cc
  vehicle.cc
)
target_link_libraries(grove_sim PUBLIC grove_core grove_scenes grove_sensors PRIVATE mujoco::mujoco)
