add_subdirectory(cli)
if(SRS_BUILD_STUDIO)
  add_subdirectory(studio)
endif()
