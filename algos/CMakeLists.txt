add_library(grove_algos
  recon/eight_point.cc
  recon/plucker_triangulation.cc
)
target_link_libraries(grove_algos PUBLIC grove_core)
