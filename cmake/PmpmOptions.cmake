# Options of the generated pmpm controller build.
option(PMPM_BUILD_SHARED "Build the shared libraries used by the Python bindings (double and float)" ON)
option(PMPM_BUILD_TESTS "Build the ctest unit test of the controller" ON)
set(PMPM_USE_FLOAT 0 CACHE STRING "Precision of the static library: 0 double, 1 float")
set(PMPM_SANITIZE "" CACHE STRING "Sanitizers for host builds, e.g. address;undefined")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

function(pmpm_apply_sanitizers target)
  if(PMPM_SANITIZE AND NOT CMAKE_CROSSCOMPILING)
    list(JOIN PMPM_SANITIZE "," _san)
    target_compile_options(${target} PRIVATE -fsanitize=${_san} -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PUBLIC -fsanitize=${_san})
  endif()
endfunction()
