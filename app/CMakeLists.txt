add_library(grove_app commands.cc scenario.cc)
target_link_libraries(grove_app PUBLIC grove_core grove_scenes)

add_executable(grove main.cc)
target_link_libraries(grove PRIVATE grove_app)
