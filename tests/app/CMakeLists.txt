# Qt Test for the applications: the srs command line through QProcess, and the
# studio's windows. One executable per test_*.cpp, headless (offscreen).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${sources})
  get_filename_component(name ${source} NAME_WE)
  set(target app_${name})
  add_executable(${target} ${source})
  set_target_properties(${target} PROPERTIES AUTOMOC ON)
  target_link_libraries(${target} PRIVATE srs_studio_lib Qt6::Test nlohmann_json::nlohmann_json)
  add_dependencies(${target} srs srs-studio)
  srs_test_definitions(${target})
  target_compile_definitions(${target} PRIVATE SRS_STUDIO_PATH="$<TARGET_FILE:srs-studio>")
  if(name STREQUAL "test_studio_database_hold")  # reads integrity_check itself
    target_link_libraries(${target} PRIVATE SQLite::SQLite3)
  endif()
  add_test(NAME ${target} COMMAND ${target})
  set_tests_properties(${target} PROPERTIES TIMEOUT 600 LABELS app
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/xdg;SRS_TEST_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}")
endforeach()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/xdg)

# The translations are complete and up to date with the sources' tr() strings
# (translations/check_translations.cmake, docs/translations.md).
get_property(srs_tr_sources GLOBAL PROPERTY SRS_TRANSLATION_SOURCES)
get_property(srs_tr_includes GLOBAL PROPERTY SRS_TRANSLATION_INCLUDES)
get_property(srs_tr_ts GLOBAL PROPERTY SRS_TS_FILES)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/translation_check_inputs.cmake CONTENT
"set(LUPDATE \"$<TARGET_FILE:Qt6::lupdate>\")
set(TS_FILES \"${srs_tr_ts}\")
set(SOURCES \"${srs_tr_sources}\")
set(INCLUDES \"${srs_tr_includes}\")
set(WORK_DIR \"${CMAKE_CURRENT_BINARY_DIR}/translation_check\")
")
add_test(NAME app_translations_complete
         COMMAND ${CMAKE_COMMAND} -DINPUTS=${CMAKE_CURRENT_BINARY_DIR}/translation_check_inputs.cmake
                 -P ${PROJECT_SOURCE_DIR}/translations/check_translations.cmake)
set_tests_properties(app_translations_complete PROPERTIES TIMEOUT 120 LABELS app)

# Issue 19: without any display the studio prints its help and takes screenshots
# (offscreen, chosen by itself) instead of aborting, and refuses a window by name.
set(srs_no_display env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/xdg)
add_test(NAME app_studio_help_without_display COMMAND ${srs_no_display} $<TARGET_FILE:srs-studio> --help)
set_tests_properties(app_studio_help_without_display PROPERTIES TIMEOUT 60 LABELS app
  PASS_REGULAR_EXPRESSION "Usage: .*srs-studio.*--screenshot")
add_test(NAME app_studio_version_without_display COMMAND ${srs_no_display} $<TARGET_FILE:srs-studio> --version)
set_tests_properties(app_studio_version_without_display PROPERTIES TIMEOUT 60 LABELS app
  PASS_REGULAR_EXPRESSION "srs-studio ${PROJECT_VERSION}")
add_test(NAME app_studio_screenshot_without_display
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY --unset=QT_QPA_PLATFORM
                 XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/xdg
                 $<TARGET_FILE:srs-studio> --demo c1 --view decision
                 --screenshot ${CMAKE_CURRENT_BINARY_DIR}/no_display_decision.png)
set_tests_properties(app_studio_screenshot_without_display PROPERTIES TIMEOUT 120 LABELS app)
add_test(NAME app_studio_window_without_display COMMAND ${srs_no_display} $<TARGET_FILE:srs-studio> --demo c1)
set_tests_properties(app_studio_window_without_display PROPERTIES TIMEOUT 60 LABELS app WILL_FAIL TRUE)
add_test(NAME app_studio_window_without_display_says_why COMMAND ${srs_no_display} $<TARGET_FILE:srs-studio> --demo c1)
set_tests_properties(app_studio_window_without_display_says_why PROPERTIES TIMEOUT 60 LABELS app
  PASS_REGULAR_EXPRESSION "no display .*xvfb-run")


# Issue 33: DISPLAY and QT_QPA_PLATFORM set but empty count as unset (Qt aborted on them).
add_test(NAME app_studio_help_with_empty_display
         COMMAND env DISPLAY= QT_QPA_PLATFORM= WAYLAND_DISPLAY= XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/xdg
                 $<TARGET_FILE:srs-studio> --help)
set_tests_properties(app_studio_help_with_empty_display PROPERTIES TIMEOUT 60 LABELS app
  PASS_REGULAR_EXPRESSION "Usage: .*srs-studio.*--screenshot")
add_test(NAME app_studio_screenshot_with_empty_display
         COMMAND env DISPLAY= QT_QPA_PLATFORM= WAYLAND_DISPLAY= XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/xdg
                 $<TARGET_FILE:srs-studio> --demo c1 --view decision
                 --screenshot ${CMAKE_CURRENT_BINARY_DIR}/empty_display_decision.png)
set_tests_properties(app_studio_screenshot_with_empty_display PROPERTIES TIMEOUT 120 LABELS app)
