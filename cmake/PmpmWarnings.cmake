# Warning sets. Handwritten C (controller, wrappers, tests, firmware) is held to the strict set;
# CasADi's generated expression code, kept in its own file, only needs its unused work-array
# parameters (iw, w, mem) excused.
set(PMPM_STRICT_WARNINGS
    -Wall -Wextra -Wpedantic -Werror
    -Wconversion -Wdouble-promotion -Wshadow -Wstrict-prototypes -Wmissing-prototypes)
set(PMPM_GENERATED_WARNINGS -Wall -Wextra -Werror -Wno-unused-parameter -Wdouble-promotion)

function(pmpm_handwritten_warnings)
  set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS "${PMPM_STRICT_WARNINGS}")
endfunction()

function(pmpm_generated_warnings)
  set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS "${PMPM_GENERATED_WARNINGS}")
endfunction()
