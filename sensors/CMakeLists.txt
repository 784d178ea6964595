add_library(grove_sensors
  camera.cc
  camera_lens.cc
  camera_scene.cc
  camera_shaders.cc
  camera_upload.cc
  camera_recorder.cc
  embree_caster.cc
  gl_api.cc
  gps.cc
  ladar.cc
  occluder_caster.cc
  plucker_caster.cc
  ray_geometry.cc
  sensor_options.cc
)
target_link_libraries(grove_sensors PUBLIC grove_core grove_scenes PRIVATE embree OSMesa::OSMesa)
