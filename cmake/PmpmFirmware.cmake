# Firmware targets of the generated project, built when cross-compiling with
# cmake/arm-none-eabi-cortex-m4f.cmake (the generated CMakeLists.txt calls pmpm_firmware_targets()).
#
#   pmpm_controller      the controller as a static library, float, for the target (-fstack-usage)
#   pmpm_controller_link the same for the STM32F4 link images, its reference program with PMPM_LINK_BOARD_SINES
#                        multisine sines (default 0: the kept program and the parameter block without them)
#   pmpm_fw_qemu         firmware/main.c + startup_cm4.c + the replaying HAL for QEMU mps2-an386
#                        (semihosting); pmpm_fw_qemu.elf, .map, and the size after linking
#   pmpm_fw_stm32f4      firmware/main_pil.c + the serial link (pmpm_link.c) + the watchdog's rule
#                        (pmpm_watchdog.c) + the STM32F405 startup, linker script and HAL (firmware/stm32f4/):
#                        the processor-in-the-loop image, sensors and reference over USART1 (`pmpm-codegen pil`;
#                        QEMU netduinoplus2 or a board)
#   pmpm_fw_stm32f4_adc  the same with the pressures from ADC1 (PMPM_STM32_PRESSURE_ADC=1): the rig image
#
# A real board links its own HAL (pmpm_hal.h), startup and linker script with main.c and pmpm_controller.
# Run the emulated board (what `pmpm-codegen firmware` does):
#   qemu-system-arm -M mps2-an386 -cpu cortex-m4 -nographic -monitor none -serial none
#     -icount shift=0 -semihosting-config enable=on,target=native,arg=fw,arg=<replay file> -kernel pmpm_fw_qemu.elf

function(pmpm_firmware_targets)
  if(NOT PMPM_USE_FLOAT)
    message(FATAL_ERROR "the firmware is single precision: configure with -DPMPM_USE_FLOAT=1 (the toolchain file's default)")
  endif()
  set(fw "${CMAKE_CURRENT_SOURCE_DIR}/firmware")
  set(sources "${fw}/main.c" "${fw}/startup_cm4.c" "${fw}/hal_qemu_replay.c")
  pmpm_handwritten_warnings(${sources})

  # Tuned by measurement (README.md, Firmware; instructions per step under QEMU): on top of -O2,
  # partial redundancy elimination and branches instead of IT blocks for the long straight-line
  # expression code (-8 %), and -O3 (unrolled small loops) for the step's own C
  # (source properties: every controller library of this folder).
  set(PMPM_FIRMWARE_CONTROLLER_OPT "-ftree-partial-pre;-fno-if-conversion;-fno-if-conversion2" CACHE STRING
      "extra optimisation flags of the controller library in the firmware")
  # (-O3 with complete peeling of loops up to 60 insns instead of 200: measured 232 B less for 17 instructions)
  set(PMPM_FIRMWARE_STEP_OPT "-O3;--param=max-completely-peeled-insns=60" CACHE STRING
      "extra optimisation flags of src/pmpm_controller.c in the firmware")
  if(PMPM_FIRMWARE_STEP_OPT)
    set_property(SOURCE src/pmpm_controller.c APPEND PROPERTY COMPILE_OPTIONS ${PMPM_FIRMWARE_STEP_OPT})
  endif()
  # -Os for the runtime parameter block (pmpm_params_apply: on a command, never in pmpm_ctrl_step; 1,232 ->
  # 1,028 B) and pmpm_math.c (sin, cos, pow: measured 96 B smaller and no slower on the step's fast paths)
  set(PMPM_FIRMWARE_SIZE_OPT "-Os" CACHE STRING
      "extra optimisation flags of src/pmpm_params.c and src/pmpm_math.c in the firmware")
  if(PMPM_FIRMWARE_SIZE_OPT)
    set_property(SOURCE src/pmpm_params.c src/pmpm_math.c APPEND PROPERTY COMPILE_OPTIONS ${PMPM_FIRMWARE_SIZE_OPT})
  endif()

  pmpm_firmware_library(pmpm_controller)
  # the STM32F4 link images' copy (main_pil.c): the same code, its reference program holding PMPM_LINK_BOARD_SINES
  # sines of a multisine (the kept program and the parameter block shorter: the image's RAM, issue 20)
  set(PMPM_LINK_BOARD_SINES 0 CACHE STRING "sines of a multisine the STM32F4 link image's reference program holds (0..12, PMPM_TRAJ_MAX_SINES)")
  if(EXISTS "${fw}/stm32f4/hal_stm32f4.c")
    pmpm_add_controller(pmpm_controller_link STATIC 1)
    target_compile_definitions(pmpm_controller_link PUBLIC PMPM_TRAJ_MAX_SINES=${PMPM_LINK_BOARD_SINES})
    pmpm_firmware_library(pmpm_controller_link)
  endif()

  add_executable(pmpm_fw_qemu ${sources})
  set_target_properties(pmpm_fw_qemu PROPERTIES SUFFIX ".elf" C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                                                LINK_DEPENDS "${fw}/mps2_an386.ld")
  target_compile_options(pmpm_fw_qemu PRIVATE -fstack-usage)
  # another reference program (e.g. `pmpm-codegen excite --experiment rig --firmware-program F`): its absolute path
  set(PMPM_PROGRAM_FILE "" CACHE FILEPATH "C file defining pmpm_program, compiled into main.c instead of the generated program")
  if(PMPM_PROGRAM_FILE)
    set_property(SOURCE "${fw}/main.c" APPEND PROPERTY COMPILE_DEFINITIONS "PMPM_PROGRAM_FILE=\"${PMPM_PROGRAM_FILE}\"")
  endif()
  target_link_libraries(pmpm_fw_qemu PRIVATE pmpm_controller m)
  if(PMPM_FIRMWARE_LTO)
    target_link_options(pmpm_fw_qemu PRIVATE -fstack-usage)
  endif()
  target_link_options(pmpm_fw_qemu PRIVATE "-T${fw}/mps2_an386.ld" -nostartfiles --specs=nano.specs
                      "-Wl,-Map=$<TARGET_FILE_DIR:pmpm_fw_qemu>/pmpm_fw_qemu.map")
  if(PMPM_ARM_SIZE)
    add_custom_command(TARGET pmpm_fw_qemu POST_BUILD COMMAND "${PMPM_ARM_SIZE}" "$<TARGET_FILE:pmpm_fw_qemu>" VERBATIM)
  endif()
  if(EXISTS "${fw}/stm32f4/hal_stm32f4.c")
    pmpm_stm32f4_target(pmpm_fw_stm32f4 0)
    pmpm_stm32f4_target(pmpm_fw_stm32f4_adc 1)
  endif()
endfunction()

# pmpm_firmware_library(<library>): the firmware build of a controller library (flags tuned by measurement)
function(pmpm_firmware_library lib)
  # a static library is position dependent on the target (no GOT); frames per function in *.su
  set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE OFF)
  target_compile_options(${lib} PRIVATE -fstack-usage)
  target_compile_options(${lib} PRIVATE ${PMPM_FIRMWARE_CONTROLLER_OPT})

  # Link-time optimisation inside the controller library only (README.md, Firmware): its functions inline
  # into one another across files (the CasADi code, the step, sin/cos/pow). The board's own code (main, HAL,
  # link, startup) is not LTO code, so pmpm_ctrl_step stays a real function that main calls and the link map
  # charges every byte of the ltrans objects to libpmpm_controller.a. Fat objects keep the per-object
  # soft-double check meaningful; -fstack-usage at the link writes the frames of the code actually linked
  # (<image>.elf.ltrans<N>.ltrans.su, read by the stack analysis).
  option(PMPM_FIRMWARE_LTO "link-time optimisation of the controller library in the firmware" ON)
  if(PMPM_FIRMWARE_LTO)
    set_property(TARGET ${lib} PROPERTY INTERPROCEDURAL_OPTIMIZATION ON)
    target_compile_options(${lib} PRIVATE -ffat-lto-objects)
  endif()
endfunction()

# pmpm_stm32f4_target(<name> <pressures from the ADC: 0|1>): an STM32F405 image (1 MiB flash, 128 KiB SRAM)
set(PMPM_STM32_BAUD 921600 CACHE STRING "USART1 baud rate of the STM32F4 link")
function(pmpm_stm32f4_target name pressure_adc)
  set(fw "${CMAKE_CURRENT_SOURCE_DIR}/firmware")
  set(sources "${fw}/main_pil.c" "${fw}/pmpm_link.c" "${fw}/pmpm_watchdog.c" "${fw}/stm32f4/startup_stm32f4.c"
              "${fw}/stm32f4/hal_stm32f4.c")
  pmpm_handwritten_warnings(${sources})
  add_executable(${name} ${sources})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                                           LINK_DEPENDS "${fw}/stm32f4/stm32f405.ld")
  target_include_directories(${name} PRIVATE "${fw}" "${fw}/stm32f4")
  target_compile_definitions(${name} PRIVATE PMPM_STM32_PRESSURE_ADC=${pressure_adc} PMPM_STM32_BAUD=${PMPM_STM32_BAUD}u)
  target_compile_options(${name} PRIVATE -fstack-usage)
  target_link_libraries(${name} PRIVATE pmpm_controller_link m)
  if(PMPM_FIRMWARE_LTO)
    target_link_options(${name} PRIVATE -fstack-usage)
  endif()
  target_link_options(${name} PRIVATE "-T${fw}/stm32f4/stm32f405.ld" -nostartfiles --specs=nano.specs
                      "-Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map")
  if(PMPM_ARM_SIZE)
    add_custom_command(TARGET ${name} POST_BUILD COMMAND "${PMPM_ARM_SIZE}" "$<TARGET_FILE:${name}>" VERBATIM)
  endif()
endfunction()
