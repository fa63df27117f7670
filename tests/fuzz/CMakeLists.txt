# libFuzzer targets for every reader (issue 19, docs/reliability.md). Built
# only with clang and SRS_BUILD_FUZZERS (the `sanitize` preset: ASan + UBSan).
# ctest runs each for SRS_FUZZ_SECONDS (default 60) from its seed corpus in
# tests/fuzz/corpus/<target>; new inputs go to the build folder, never to the
# source tree. A crash leaves its input as crash-* beside them.
set(SRS_FUZZ_SECONDS 60 CACHE STRING "seconds of each fuzz target's ctest run")
set(srs_fuzz_targets scene_cell parameters manifest match_statistics_csv image database)
set(srs_fuzz_links_scene_cell srs_scene)
set(srs_fuzz_links_parameters srs_base)
set(srs_fuzz_links_manifest srs_evaluation opencv_imgcodecs)
set(srs_fuzz_links_match_statistics_csv srs_decision)
set(srs_fuzz_links_image srs_features)
set(srs_fuzz_links_database srs_database)
foreach(name ${srs_fuzz_targets})
  set(target fuzz_${name})
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ${srs_fuzz_links_${name}})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  srs_set_warnings(${target})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${name})
  file(MAKE_DIRECTORY ${work})
  add_test(NAME ${target}_short
           COMMAND ${target} -max_total_time=${SRS_FUZZ_SECONDS} -rss_limit_mb=2560 -timeout=20
                   -print_final_stats=1 -artifact_prefix=${work}/ ${work}
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(${target}_short PROPERTIES
    TIMEOUT 900 LABELS fuzz
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endforeach()
