cmake_minimum_required(VERSION 3.25)
# C is required: VTK's InteractionStyle pulls MPI::MPI_C (PLATFORM.md).
project(srs VERSION 0.1.0 DESCRIPTION "Scene Recognition Strategy workbench" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SRS_BUILD_STUDIO "Build the Qt 6 widgets and srs-studio" ON)
option(SRS_BUILD_TESTS "Build the test suite" ON)
option(SRS_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SRS_WITH_VTK "Build the VTK 3-D Scene matrix view" ON)
option(SRS_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
set(SRS_SANITIZE "" CACHE STRING
    "sanitizers for every target, e.g. address,undefined (the sanitize preset) or thread (tsan)")

# ---- sanitizers and fuzzing instrumentation, for every target of the project ----
if(SRS_SANITIZE)
  add_compile_options(-fsanitize=${SRS_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${SRS_SANITIZE})
  if(SRS_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)  # undefined behaviour fails the test
  endif()
endif()
if(SRS_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SRS_BUILD_FUZZERS needs clang (libFuzzer): cmake --preset sanitize")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for libFuzzer in the whole library
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SrsWarnings)

# ---- third-party (Debian 12 packages, see scripts/setup.sh) ----
# OpenCV: list the modules; never ${OpenCV_LIBS} (it drags highgui/cvv and Qt 5 in).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d features2d flann video)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SQLite3 REQUIRED)
find_package(JPEG REQUIRED)  # libjpeg-turbo: the strict check of JPEG data (image/jpeg_integrity)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(core)

if(SRS_BUILD_STUDIO)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui Widgets Concurrent OpenGL OpenGLWidgets
               PrintSupport LinguistTools Test)
  if(SRS_WITH_VTK)
    # Explicit components; never VTK::GUISupportQt (Qt 5 in Debian).
    find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel CommonColor FiltersSources
                 RenderingCore RenderingOpenGL2 RenderingUI InteractionStyle RenderingFreeType)
  endif()
  add_subdirectory(widgets)
endif()

add_subdirectory(app)

# ---- formatting: `cmake --build <dir> --target format`; ctest format_check ----
find_program(SRS_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(SRS_CLANG_FORMAT)
  file(GLOB_RECURSE SRS_FORMAT_SOURCES CONFIGURE_DEPENDS
       core/*.cpp core/*.hpp app/*.cpp app/*.hpp widgets/*.cpp widgets/*.hpp
       tests/*.cpp tests/*.hpp)
  add_custom_target(format COMMAND ${SRS_CLANG_FORMAT} -i ${SRS_FORMAT_SOURCES}
                    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                    COMMENT "clang-format -i over the tree (.clang-format)")
endif()

if(SRS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(SRS_CLANG_FORMAT)
    add_test(NAME format_check
             COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                     -DCLANG_FORMAT=${SRS_CLANG_FORMAT} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_format.cmake)
    set_tests_properties(format_check PROPERTIES TIMEOUT 300 LABELS style)
  else()
    message(STATUS "clang-format not found: no format target, no format_check test")
  endif()
endif()

# ---- install: libraries, headers, executables, CMake package srs::core ----
install(EXPORT srsTargets NAMESPACE srs:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/srs)
configure_package_config_file(cmake/srsConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/srsConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/srs)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/srsConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/srsConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/srsConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/srs)
