# ctest tidy_check: clang-tidy with the committed .clang-tidy over core's sources, on a
# clang compile database; fails and lists the findings when there is any.
# -DRUN=run-clang-tidy -DBUILD_DIR=<tree> -DSOURCE_DIR=<project>
execute_process(
  COMMAND ${RUN} -p ${BUILD_DIR} -j 2 -quiet "${SOURCE_DIR}/core/src/.*\\.cpp"
  WORKING_DIRECTORY ${SOURCE_DIR}
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
string(REGEX MATCHALL "[^\n]*warning:[^\n]*" findings "${out}")
list(LENGTH findings n)
if(n GREATER 0 OR NOT rc EQUAL 0)
  string(REPLACE ";" "\n" listed "${findings}")
  message(FATAL_ERROR "clang-tidy: ${n} finding(s) in core (rc ${rc}):\n${listed}\n${err}")
endif()
message(STATUS "clang-tidy: core is clean")
