add_library(grove_app commands.cc scan_pass.cc scenario.cc)
target_link_libraries(grove_app PUBLIC grove_core grove_scenes grove_sensors grove_sim grove_algos grove_eval)
target_compile_definitions(grove_app PRIVATE GROVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(grove main.cc)
target_link_libraries(grove PRIVATE grove_app)
