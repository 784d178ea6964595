add_library(grove_sensors
  embree_caster.cc
  gps.cc
  ladar.cc
  plucker_caster.cc
  ray_geometry.cc
)
target_link_libraries(grove_sensors PUBLIC grove_core grove_scenes PRIVATE embree)
