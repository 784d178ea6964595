# libFuzzer targets, one per reader of outside data; clang only (scripts/dev.sh fuzz configures
# build-fuzz/ with GROVE_BUILD_FUZZERS=ON, which also puts every library under ASan + UBSan and
# libFuzzer's coverage). CTest label fuzz: each target for GROVE_FUZZ_SECONDS (default 20) on its
# seeds (fuzz/seeds/NAME/ and the repository files run_fuzzer.sh adds), crashes into
# build-fuzz/fuzz/crashes/NAME/; and each input a target once crashed on, kept in
# fuzz/regressions/NAME/ (label fuzz_regressions too).
set(GROVE_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs under ctest -L fuzz")
set(GROVE_FUZZ_RUNS 0 CACHE STRING "Executions each fuzz target stops after (0: only the time limit)")
add_custom_target(fuzzers)

function(grove_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name}_fuzzer ${name}_fuzzer.cc)
  target_link_libraries(${name}_fuzzer PRIVATE ${ARG_LIBS})
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzzers ${name}_fuzzer)
  add_test(NAME fuzz_${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh ${name} $<TARGET_FILE:${name}_fuzzer>
                   ${CMAKE_CURRENT_BINARY_DIR} ${GROVE_FUZZ_SECONDS} ${GROVE_FUZZ_RUNS})
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT 0)
  # Every input a fuzzer once crashed on (fuzz/regressions/NAME/), run once each.
  file(GLOB regressions CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
  if(regressions)
    add_test(NAME fuzz_${name}_regressions COMMAND ${name}_fuzzer ${regressions})
    set_tests_properties(fuzz_${name}_regressions PROPERTIES LABELS "fuzz;fuzz_regressions")
  endif()
endfunction()

grove_fuzzer(nmea LIBS grove_core)
grove_fuzzer(tum LIBS grove_core)
grove_fuzzer(png LIBS grove_core)
grove_fuzzer(recording LIBS grove_core)
grove_fuzzer(pcap LIBS grove_importers)
grove_fuzzer(sick_scans LIBS grove_importers)
grove_fuzzer(gnss_track LIBS grove_importers)
grove_fuzzer(metrics LIBS grove_eval)
grove_fuzzer(coco_results LIBS grove_eval)
grove_fuzzer(cloud LIBS grove_eval)
grove_fuzzer(outside_results LIBS grove_eval)
grove_fuzzer(summary LIBS grove_app)
grove_fuzzer(scenario LIBS grove_app)
grove_fuzzer(sweep LIBS grove_app)
grove_fuzzer(cli LIBS grove_app)
