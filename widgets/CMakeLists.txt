# Reusable Qt 6 views over srs_core.
file(GLOB SRS_WIDGET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/include/srs/widgets/*.hpp)
add_library(srs_widgets STATIC ${SRS_WIDGET_SOURCES})
add_library(srs::widgets ALIAS srs_widgets)
set_target_properties(srs_widgets PROPERTIES AUTOMOC ON EXPORT_NAME widgets)
target_include_directories(srs_widgets PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(srs_widgets PUBLIC srs_core Qt6::Widgets Qt6::Concurrent)
srs_set_warnings(srs_widgets)
install(TARGETS srs_widgets EXPORT srsWidgetsTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/srs/widgets DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/srs)
