add_library(grove_app claims.cc commands.cc gis_layers.cc pipeline.cc progress.cc scan_pass.cc report.cc scenario.cc slurm.cc sweep.cc)
target_link_libraries(grove_app PUBLIC grove_core grove_scenes grove_sensors grove_sim grove_algos grove_eval grove_importers
                                PRIVATE GDAL::GDAL)
target_compile_definitions(grove_app PRIVATE GROVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(grove main.cc)
target_link_libraries(grove PRIVATE grove_app)
# The figure script travels with the binary ('grove figures' looks beside itself first).
configure_file(${PROJECT_SOURCE_DIR}/scripts/grove_figures.py ${CMAKE_CURRENT_BINARY_DIR}/grove_figures.py COPYONLY)
