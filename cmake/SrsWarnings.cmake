# Warnings for the project's own targets (third-party headers are SYSTEM includes).
function(srs_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local
                                           -Wnon-virtual-dtor -Wold-style-cast
                                           # GCC 12 false positive inside std::string (PR 105329)
                                           -Wno-restrict)
endfunction()
