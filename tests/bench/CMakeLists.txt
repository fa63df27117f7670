find_package(benchmark REQUIRED)
# One Google Benchmark program per tests/bench/bench_*.cpp, linked to all of srs_core.
file(GLOB SRS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${SRS_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE srs_core benchmark::benchmark opencv_features2d opencv_flann)
  srs_test_definitions(${name})
  # Smoke run in ctest: the benchmark program starts and runs one short repetition.
  add_test(NAME ${name}_smoke COMMAND ${name} --benchmark_min_time=0.001 --benchmark_filter=.)
  set_tests_properties(${name}_smoke PROPERTIES TIMEOUT 300 LABELS bench)
endforeach()

# The studio at scale (bench_studio, issue 18): Qt and the studio's library, so only in a
# tree that builds the studio.
if(TARGET srs_studio_lib)
  add_executable(bench_studio ${CMAKE_CURRENT_SOURCE_DIR}/studio/bench_studio.cpp)
  target_link_libraries(bench_studio PRIVATE srs_studio_lib benchmark::benchmark)
  srs_test_definitions(bench_studio)
  add_test(NAME bench_studio_smoke
           COMMAND bench_studio --benchmark_min_time=0.001 --benchmark_filter=scenes:1000)
  set_tests_properties(bench_studio_smoke PROPERTIES TIMEOUT 300 LABELS bench
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}")
endif()
