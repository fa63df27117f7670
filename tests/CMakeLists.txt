find_package(GTest REQUIRED)
include(GoogleTest)

# Real data is optional: tests that need it skip (never fail) when it is absent.
get_filename_component(SRS_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
set(SRS_OPENCV_SAMPLES "/usr/share/doc/opencv-doc/examples/data")

function(srs_test_definitions target)
  target_compile_definitions(${target} PRIVATE
    SRS_SHARED_DATA="${SRS_SHARED_DATA}"
    SRS_OPENCV_SAMPLES="${SRS_OPENCV_SAMPLES}"
    SRS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SRS_CLI_PATH="$<TARGET_FILE:srs>")
endfunction()

# GoogleTest for core: one executable per stage, tests/core/<stage>/*.cpp.
function(srs_add_core_tests stage)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/${stage}/*.cpp)
  if(NOT sources OR NOT TARGET srs_${stage})
    return()
  endif()
  set(target test_core_${stage})
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE srs_${stage} ${ARGN} GTest::gtest_main GTest::gmock)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core)
  srs_test_definitions(${target})
  srs_set_warnings(${target})
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900 LABELS core)
endfunction()

srs_add_core_tests(base)
srs_add_core_tests(decision)
srs_add_core_tests(features)
# The matcher's and SURF's AVX2 paths once more where the CPU also has AVX-512, which the
# run above takes (cpu_features.hpp: SRS_NO_AVX512).
if(TARGET test_core_features)
  add_test(NAME features_without_avx512
           COMMAND test_core_features --gtest_filter=DescriptorMatcher.*:SurfDescriptor.*)
  set_tests_properties(features_without_avx512 PROPERTIES ENVIRONMENT SRS_NO_AVX512=1
                       TIMEOUT 900 LABELS core)
endif()
srs_add_core_tests(saliency)
srs_add_core_tests(depth opencv_features2d opencv_calib3d opencv_video srs_decision)
srs_add_core_tests(scene srs_core)
srs_add_core_tests(database srs_core SQLite::SQLite3)
srs_add_core_tests(evaluation srs_core)
srs_add_core_tests(session srs_core)

# clang-tidy over core with the committed .clang-tidy (cmake/check_tidy.cmake). It needs a
# clang compile database and Debian's clang-tidy package, which scripts/setup.sh installs:
# the test exists where both are (the sanitize tree of the test command).
find_program(SRS_RUN_CLANG_TIDY NAMES run-clang-tidy-14 run-clang-tidy)
if(SRS_RUN_CLANG_TIDY AND CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND CMAKE_EXPORT_COMPILE_COMMANDS)
  add_test(NAME tidy_check
           COMMAND ${CMAKE_COMMAND} -DRUN=${SRS_RUN_CLANG_TIDY} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_tidy.cmake)
  set_tests_properties(tidy_check PROPERTIES TIMEOUT 1800 LABELS tidy)
endif()

add_subdirectory(bad_input)
if(SRS_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(SRS_BUILD_STUDIO)
  add_subdirectory(widgets)
  add_subdirectory(app)
endif()

if(SRS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# find_package(srs) from an installed tree, by a tiny consumer project.
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND}
                 -DSRS_BINARY_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600 LABELS install)
