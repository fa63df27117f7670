find_package(CLI11 2 REQUIRED)
# One file per subcommand; each registers itself (command_registry.hpp).
file(GLOB SRS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(srs ${SRS_CLI_SOURCES})
target_link_libraries(srs PRIVATE srs_core CLI11::CLI11 nlohmann_json::nlohmann_json)
srs_set_warnings(srs)
install(TARGETS srs RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
