# Toolchain: arm-none-eabi-gcc (newlib) for a Cortex-M4F: Thumb-2, single-precision FPU, hard-float ABI.
#   cmake -S generated -B build-firmware -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi-cortex-m4f.cmake
# or `cmake --preset firmware` (generated/CMakePresets.json). The firmware is single precision end to
# end: PMPM_USE_FLOAT defaults to 1 here, and -fno-math-errno lets sqrtf become one VSQRT instruction.
# Never add -ffast-math (the controller's input checks use isfinite).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(PMPM_ARM_PREFIX "arm-none-eabi-" CACHE STRING "prefix of the cross tools")
find_program(CMAKE_C_COMPILER NAMES ${PMPM_ARM_PREFIX}gcc REQUIRED)
find_program(CMAKE_OBJCOPY NAMES ${PMPM_ARM_PREFIX}objcopy)
find_program(CMAKE_OBJDUMP NAMES ${PMPM_ARM_PREFIX}objdump)
find_program(PMPM_ARM_SIZE NAMES ${PMPM_ARM_PREFIX}size)
find_program(PMPM_ARM_NM NAMES ${PMPM_ARM_PREFIX}nm)

# no hosted executable can link without a board's startup and linker script
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(PMPM_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
# -ffp-contract=fast: a*b + c as one VFMA (one rounding; -std=c99 would otherwise keep them apart):
# measured 6 % fewer instructions per step and 1.8 KiB less code
set(CMAKE_C_FLAGS_INIT "${PMPM_CPU_FLAGS} -fno-math-errno -ffp-contract=fast -ffunction-sections -fdata-sections")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${PMPM_CPU_FLAGS} -Wl,--gc-sections")
# -O2 (measured against -Os and -O3 in README.md, Firmware); as cache values, since CMake would append
# its -O3 to a *_INIT value
set(CMAKE_C_FLAGS_RELEASE "-O2" CACHE STRING "C flags of Release builds")
set(CMAKE_C_FLAGS_MINSIZEREL "-Os" CACHE STRING "C flags of MinSizeRel builds")

set(PMPM_USE_FLOAT 1 CACHE STRING "Precision of the static library: 0 double, 1 float")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
