file(GLOB SRS_STUDIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
list(FILTER SRS_STUDIO_SOURCES EXCLUDE REGEX "/main\\.cpp$")
# The studio's windows as a library, so that Qt Tests drive the same code.
add_library(srs_studio_lib STATIC ${SRS_STUDIO_SOURCES} ${PROJECT_SOURCE_DIR}/resources/srs.qrc)
set_target_properties(srs_studio_lib PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(srs_studio_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(srs_studio_lib PUBLIC srs_widgets Qt6::Widgets Qt6::PrintSupport)
srs_set_warnings(srs_studio_lib)

add_executable(srs-studio main.cpp)
target_link_libraries(srs-studio PRIVATE srs_studio_lib)
srs_set_warnings(srs-studio)
install(TARGETS srs-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
