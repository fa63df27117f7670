# Qt Test for widgets: one executable per test_*.cpp, headless (offscreen).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${sources})
  get_filename_component(name ${source} NAME_WE)
  set(target widgets_${name})
  add_executable(${target} ${source})
  set_target_properties(${target} PROPERTIES AUTOMOC ON)
  target_link_libraries(${target} PRIVATE srs_widgets Qt6::Test)
  srs_test_definitions(${target})
  add_test(NAME ${target} COMMAND ${target})
  set_tests_properties(${target} PROPERTIES TIMEOUT 300 LABELS widgets
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/xdg;SRS_TEST_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}")
endforeach()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/xdg)

# The 3-D view's studio test drives app/studio/scene3d_view.*.
if(TARGET widgets_test_scene_cloud_view_studio AND TARGET srs_studio_lib)
  target_link_libraries(widgets_test_scene_cloud_view_studio PRIVATE srs_studio_lib)
endif()
# The 3-D view needs real GL: the same executables again under Xvfb (xcb,
# Mesa llvmpipe); SRS_REQUIRE_GL makes a missing GL a failure, not a skip.
if(SRS_WITH_VTK)
  find_program(SRS_XVFB_RUN xvfb-run)
  if(NOT SRS_XVFB_RUN)
    message(STATUS "xvfb-run not found: the GL runs of the 3-D view tests (*_xvfb) are not added")
  endif()
  foreach(target widgets_test_scene_cloud_view widgets_test_scene_cloud_view_studio)
    if(SRS_XVFB_RUN AND TARGET ${target})
      add_test(NAME ${target}_xvfb
               COMMAND ${SRS_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:${target}>)
      set_tests_properties(${target}_xvfb PROPERTIES TIMEOUT 300 LABELS "widgets;gl"
        ENVIRONMENT "QT_QPA_PLATFORM=xcb;SRS_REQUIRE_GL=1;XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/xdg;SRS_TEST_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}")
    endif()
  endforeach()
endif()
