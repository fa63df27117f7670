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
