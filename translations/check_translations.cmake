# The translation check (ctest app_translations_complete, docs/translations.md):
#   1. no translations/*.ts has an unfinished, vanished or obsolete entry, nor
#      an empty translation;
#   2. every .ts is up to date with the sources: lupdate runs over the same
#      sources into a copy, and the copy must have nothing new (a tr() string
#      without a translation comes out "unfinished") and nothing gone (a
#      string no longer in the sources comes out "vanished").
# cmake -DINPUTS=<file setting LUPDATE, TS_FILES, SOURCES, INCLUDES, WORK_DIR>
#       -P check_translations.cmake
cmake_minimum_required(VERSION 3.25)
if(NOT DEFINED INPUTS)
  message(FATAL_ERROR "check_translations: pass -DINPUTS=<inputs.cmake>")
endif()
include(${INPUTS})
if(DEFINED LUPDATE_OVERRIDE)
  set(LUPDATE ${LUPDATE_OVERRIDE})
endif()

# Prints the entries of `ts` left to do; sets `${out}` to their count.
function(srs_ts_problems ts label out)
  file(READ ${ts} text)
  # Semicolons would split the list of messages: park them.
  string(REPLACE ";" "<srs-semicolon>" text "${text}")
  string(REPLACE "</message>" "</message>;" messages "${text}")
  set(count 0)
  foreach(message IN LISTS messages)
    if(NOT message MATCHES "<source>")
      continue()
    endif()
    set(problem "")
    if(message MATCHES "type=\"(unfinished|vanished|obsolete)\"")
      set(problem ${CMAKE_MATCH_1})
    elseif(message MATCHES "<translation>[ \t\r\n]*</translation>" OR
           message MATCHES "<translation/>" OR
           message MATCHES "<numerusform>[ \t\r\n]*</numerusform>" OR
           message MATCHES "<numerusform/>")
      set(problem "empty")
    endif()
    if(problem)
      string(REGEX MATCH "<source>([^<]*)</source>" _ "${message}")
      set(source "${CMAKE_MATCH_1}")
      string(REPLACE "<srs-semicolon>" ";" source "${source}")
      message("  ${label}: ${problem}: \"${source}\"")
      math(EXPR count "${count} + 1")
    endif()
  endforeach()
  set(${out} ${count} PARENT_SCOPE)
endfunction()

if(NOT TS_FILES)
  message(FATAL_ERROR "check_translations: no translations/*.ts")
endif()
set(failures 0)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(include_args "")
foreach(dir IN LISTS INCLUDES)
  list(APPEND include_args "-I${dir}")
endforeach()
foreach(ts IN LISTS TS_FILES)
  get_filename_component(name ${ts} NAME)
  srs_ts_problems(${ts} "${name}" left)
  if(left GREATER 0)
    message("${name}: ${left} entries are not translated or are obsolete")
    math(EXPR failures "${failures} + ${left}")
  endif()

  set(copy ${WORK_DIR}/${name})
  file(COPY_FILE ${ts} ${copy})
  execute_process(COMMAND ${LUPDATE} -silent -locations none ${include_args} ${SOURCES} -ts ${copy}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message("${name}: lupdate failed (${rc}): ${out}${err}")
    math(EXPR failures "${failures} + 1")
    continue()
  endif()
  srs_ts_problems(${copy} "${name} vs the sources" stale)
  if(stale GREATER 0)
    message("${name}: ${stale} entries differ from the sources' tr() strings "
            "(build the target update_translations, then translate what is new)")
    math(EXPR failures "${failures} + ${stale}")
  endif()
endforeach()

if(failures GREATER 0)
  message(FATAL_ERROR "check_translations: ${failures} problem(s)")
endif()
list(LENGTH TS_FILES n)
message("check_translations: ${n} translation(s) complete and up to date")
