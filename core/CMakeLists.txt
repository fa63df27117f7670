# srs core: Qt-free. One static library per thesis stage, gathered by the
# interface target srs_core (exported as srs::core).
function(srs_core_stage name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(srs_${name} STATIC ${ARG_SOURCES})
  add_library(srs::${name} ALIAS srs_${name})
  target_include_directories(srs_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(srs_${name} PUBLIC cxx_std_20)
  target_link_libraries(srs_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(srs_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME srs_${name})
  srs_set_warnings(srs_${name})
  install(TARGETS srs_${name} EXPORT srsTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

set(SRS_OPENCV opencv_core opencv_imgproc opencv_imgcodecs)

srs_core_stage(base
  SOURCES src/error.cpp
          src/file_system.cpp
          src/open_database_files.cpp
          src/parameters/parameters.cpp
          src/parameters/saliency_parameters.cpp
          src/parameters/feature_parameters.cpp
          src/parameters/depth_parameters.cpp
          src/parameters/decision_parameters.cpp
          src/parameters/evaluation_parameters.cpp
          src/parameters/shortlist_parameters.cpp
          src/parameters/image_parameters.cpp
          src/variant.cpp
          src/worker_pool.cpp
  PRIVATE_DEPS nlohmann_json::nlohmann_json Threads::Threads)

srs_core_stage(decision
  SOURCES src/decision/rank_correlation.cpp
          src/decision/weighted_rank_correlation.cpp
          src/decision/match_statistics.cpp
          src/decision/global_configuration_coefficient.cpp
          src/decision/scene_decision.cpp
          src/decision/decision_trace.cpp
          src/decision/match_statistics_csv.cpp
          src/decision/decision_tables.cpp
          src/decision/counterfactuals.cpp
  PUBLIC_DEPS srs_base PRIVATE_DEPS nlohmann_json::nlohmann_json)

file(GLOB SRS_FEATURE_SOURCES CONFIGURE_DEPENDS src/features/*.cpp src/image/*.cpp)
if(SRS_FEATURE_SOURCES)
  srs_core_stage(features SOURCES ${SRS_FEATURE_SOURCES}
    PUBLIC_DEPS srs_base ${SRS_OPENCV} opencv_calib3d
    PRIVATE_DEPS Eigen3::Eigen Threads::Threads JPEG::JPEG)
endif()

file(GLOB SRS_SALIENCY_SOURCES CONFIGURE_DEPENDS src/saliency/*.cpp)
if(SRS_SALIENCY_SOURCES)
  srs_core_stage(saliency SOURCES ${SRS_SALIENCY_SOURCES}
    PUBLIC_DEPS srs_base ${SRS_OPENCV} PRIVATE_DEPS Threads::Threads)
endif()

file(GLOB SRS_DEPTH_SOURCES CONFIGURE_DEPENDS src/depth/*.cpp)
if(SRS_DEPTH_SOURCES)
  srs_core_stage(depth SOURCES ${SRS_DEPTH_SOURCES}
    PUBLIC_DEPS srs_base ${SRS_OPENCV} PRIVATE_DEPS opencv_video Threads::Threads)
endif()

file(GLOB SRS_SCENE_SOURCES CONFIGURE_DEPENDS src/scene/*.cpp)
srs_core_stage(scene SOURCES ${SRS_SCENE_SOURCES}
  PUBLIC_DEPS srs_base srs_decision srs_features srs_saliency srs_depth opencv_core
  PRIVATE_DEPS Eigen3::Eigen nlohmann_json::nlohmann_json)

srs_core_stage(database SOURCES src/database/reference_database.cpp
          src/database/database_hold.cpp src/database/database_recovery.cpp
          src/database/scene_import.cpp src/database/frame_pattern.cpp
          src/database/vlad_vocabulary.cpp src/database/shortlist_index.cpp
          src/database/shortlist.cpp src/database/distractors.cpp
          src/database/calibrated_query.cpp src/database/database_calibration.cpp
          src/database/database_parameters.cpp
  PUBLIC_DEPS srs_scene PRIVATE_DEPS SQLite::SQLite3 nlohmann_json::nlohmann_json Eigen3::Eigen)

file(GLOB SRS_EVALUATION_SOURCES CONFIGURE_DEPENDS src/evaluation/*.cpp)
srs_core_stage(evaluation SOURCES ${SRS_EVALUATION_SOURCES}
  PUBLIC_DEPS srs_scene srs_database PRIVATE_DEPS nlohmann_json::nlohmann_json Threads::Threads)

# The application's long tasks as Qt-free controllers (the CLI and the studio share them).
file(GLOB SRS_SESSION_SOURCES CONFIGURE_DEPENDS src/session/*.cpp)
srs_core_stage(session SOURCES ${SRS_SESSION_SOURCES}
  PUBLIC_DEPS srs_scene srs_database srs_evaluation PRIVATE_DEPS nlohmann_json::nlohmann_json)

add_library(srs_core INTERFACE)
add_library(srs::core ALIAS srs_core)
set_target_properties(srs_core PROPERTIES EXPORT_NAME core)
target_link_libraries(srs_core INTERFACE srs_base srs_decision)
foreach(stage features saliency depth scene database evaluation session)
  if(TARGET srs_${stage})
    target_link_libraries(srs_core INTERFACE srs_${stage})
  endif()
endforeach()
install(TARGETS srs_core EXPORT srsTargets)
install(DIRECTORY include/srs DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
