# ctest format_check: every C++ source of the tree follows .clang-format.
# Run as: cmake -DSOURCE_DIR=... -DCLANG_FORMAT=... -P check_format.cmake
file(GLOB_RECURSE sources
     ${SOURCE_DIR}/core/*.cpp ${SOURCE_DIR}/core/*.hpp
     ${SOURCE_DIR}/app/*.cpp ${SOURCE_DIR}/app/*.hpp
     ${SOURCE_DIR}/widgets/*.cpp ${SOURCE_DIR}/widgets/*.hpp
     ${SOURCE_DIR}/tests/*.cpp ${SOURCE_DIR}/tests/*.hpp)
set(deviating "")
foreach(f ${sources})
  execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror ${f}
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    list(APPEND deviating ${f})
  endif()
endforeach()
list(LENGTH sources total)
if(deviating)
  list(LENGTH deviating n)
  string(REPLACE ";" "\n  " listed "${deviating}")
  message(FATAL_ERROR "${n} of ${total} files deviate from .clang-format (cmake --build <dir> --target format):\n  ${listed}")
endif()
message(STATUS "all ${total} files follow .clang-format")
