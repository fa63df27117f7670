# Reusable Qt 6 views over srs_core.
file(GLOB SRS_WIDGET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/include/srs/widgets/*.hpp)
add_library(srs_widgets STATIC ${SRS_WIDGET_SOURCES})
add_library(srs::widgets ALIAS srs_widgets)
set_target_properties(srs_widgets PROPERTIES AUTOMOC ON EXPORT_NAME widgets)
target_include_directories(srs_widgets PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(srs_widgets PUBLIC srs_core Qt6::Widgets Qt6::Concurrent Qt6::PrintSupport)
srs_set_warnings(srs_widgets)
# The 3-D Scene matrix view (docs/scene3d.md): VTK in a Qt 6 QOpenGLWidget.
# Never VTK::GUISupportQt (Qt 5 in Debian). Without VTK it is a placeholder.
target_link_libraries(srs_widgets PRIVATE Qt6::OpenGL Qt6::OpenGLWidgets)
if(SRS_WITH_VTK)
  set(SRS_WIDGET_VTK_MODULES VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore
      VTK::RenderingOpenGL2 VTK::RenderingUI VTK::InteractionStyle)
  target_link_libraries(srs_widgets PRIVATE ${SRS_WIDGET_VTK_MODULES})
  target_compile_definitions(srs_widgets PRIVATE SRS_WITH_VTK=1)
  # Registers the OpenGL2 object-factory overrides (vtkRenderer -> vtkOpenGLRenderer, ...).
  vtk_module_autoinit(TARGETS srs_widgets MODULES ${SRS_WIDGET_VTK_MODULES})
endif()
# The widgets are installed as a library and headers for the studio's builds; they are not a
# CMake package (no export set: find_package(srs) gives srs::core only).
install(TARGETS srs_widgets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/srs/widgets DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/srs)
