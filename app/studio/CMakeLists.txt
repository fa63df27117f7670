file(GLOB SRS_STUDIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
list(FILTER SRS_STUDIO_SOURCES EXCLUDE REGEX "/main\\.cpp$")
# The studio's windows as a library, so that Qt Tests drive the same code.
add_library(srs_studio_lib STATIC ${SRS_STUDIO_SOURCES} ${PROJECT_SOURCE_DIR}/resources/srs.qrc)
set_target_properties(srs_studio_lib PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(srs_studio_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(srs_studio_lib PUBLIC srs_widgets Qt6::Widgets Qt6::PrintSupport)
srs_set_warnings(srs_studio_lib)

# ---- translations (docs/translations.md) ----
# lupdate reads the studio's and the widgets' sources (main.cpp's command line
# stays English); lrelease compiles translations/srs_<code>.ts into .qm files
# embedded under :/srs/i18n. On a static library Qt makes the resources an
# object library linked into every executable, so no Q_INIT_RESOURCE is needed.
# `cmake --build build/release --target update_translations` refreshes the .ts
# after string changes (without line numbers, so the .ts only changes with
# the texts); the ctest app_translations_complete fails on what is left to do.
file(GLOB SRS_WIDGET_TRANSLATION_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/widgets/src/*.cpp ${PROJECT_SOURCE_DIR}/widgets/include/srs/widgets/*.hpp)
set(SRS_TRANSLATION_SOURCES ${SRS_STUDIO_SOURCES} ${SRS_WIDGET_TRANSLATION_SOURCES})
file(GLOB SRS_TS_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/translations/srs_*.ts)
set(SRS_LUPDATE_OPTIONS -locations none -no-obsolete)
qt_add_translations(srs_studio_lib
  TS_FILES ${SRS_TS_FILES}
  SOURCES ${SRS_TRANSLATION_SOURCES}
  INCLUDE_DIRECTORIES ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/widgets/include
                      ${PROJECT_SOURCE_DIR}/core/include
  RESOURCE_PREFIX /srs/i18n
  LUPDATE_OPTIONS ${SRS_LUPDATE_OPTIONS})
# For the completeness check (tests/app/CMakeLists.txt).
set_property(GLOBAL PROPERTY SRS_TRANSLATION_SOURCES ${SRS_TRANSLATION_SOURCES})
set_property(GLOBAL PROPERTY SRS_TRANSLATION_INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}
             ${PROJECT_SOURCE_DIR}/widgets/include ${PROJECT_SOURCE_DIR}/core/include)
set_property(GLOBAL PROPERTY SRS_TS_FILES ${SRS_TS_FILES})

add_executable(srs-studio main.cpp)
target_link_libraries(srs-studio PRIVATE srs_studio_lib)
target_compile_definitions(srs-studio PRIVATE SRS_VERSION="${PROJECT_VERSION}")
srs_set_warnings(srs-studio)
install(TARGETS srs-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
