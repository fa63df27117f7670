# Warnings for the project's own targets (third-party headers are SYSTEM includes).
# SRS_WERROR (ON in the release preset that CI builds) makes every one an error.
option(SRS_WERROR "Treat the project's compiler warnings as errors" OFF)
function(srs_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wnon-virtual-dtor
                                           -Wold-style-cast)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 false positive inside std::string (PR 105329); -Wshadow=local is GCC's spelling
    target_compile_options(${target} PRIVATE -Wshadow=local -Wno-restrict)
  endif()
  if(SRS_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
