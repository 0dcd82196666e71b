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

# Flags of the host libraries (the simulator's plant and closed loop, the Python bindings) that cannot change a
# value; the plant's numbers are pinned bit for bit (tests/test_plant_identical.py), so never -ffast-math,
# -march=native or -ffp-contract=fast here (C_EXTENSIONS OFF: ISO C99, in which GCC contracts nothing).
#   -fno-math-errno                   sqrt inline (sqrtsd, correctly rounded either way) without the errno branch
#   -fschedule-insns -fsched-pressure (GCC) the scheduling pass before register allocation, off by default on x86-64
# The same flags as build.HOST_CFLAGS (the bench's library). Measured on the plant alone (sine, ARC): +8 %.
set(PMPM_HOST_FLAGS -fno-math-errno)
if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
  list(APPEND PMPM_HOST_FLAGS -fschedule-insns -fsched-pressure)
endif()

function(pmpm_apply_host_flags target)
  if(NOT CMAKE_CROSSCOMPILING)
    target_compile_options(${target} PRIVATE ${PMPM_HOST_FLAGS})
  endif()
endfunction()
