add_executable(grove_bench grove_bench.cc)
target_link_libraries(grove_bench PRIVATE grove_scenes benchmark::benchmark)
