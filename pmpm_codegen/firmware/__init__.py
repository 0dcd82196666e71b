"""``pmpm-codegen firmware``: the generated controller on a Cortex-M4F, run under QEMU, measured.

1. Build the host double library (the comparison) and cross-build the generated project with
   cmake/arm-none-eabi-cortex-m4f.cmake: libpmpm_controller.a (float) and pmpm_fw_qemu.elf (firmware
   main + startup + the replaying HAL of QEMU's mps2-an386).
2. Record the input sequence on the host (`record_replay`): samples that force the costly path
   (every inlet valve active and unchoked); the host double controller in closed loop on the nominal
   plant (the reference's plant_rhs, RK4 at Ts/10, the command one sample late) with the firmware's
   own reference program (render.reference_program) and a sensor fault (NaN, Inf, out of range:
   rejected samples); random valid readings (stress). Only the sensor readings (theta, p) and the
   sample index are stored: the firmware's C trajectory generator supplies the reference at t = k Ts.
3. Replay it under ``qemu-system-arm -M mps2-an386 -icount shift=0``; the firmware prints the six
   duties (as float bits) and the status of every sample, and SysTick counts around pmpm_ctrl_step.
4. Run the host double build on the same inputs and compare (`DUTY_TOL`).
5. Measure: flash and static RAM (arm-none-eabi-size, and per component from the link map), the
   worst-case stack (-fstack-usage frames over the call graph of the linked image, and the measured
   high-water mark of a painted stack), instructions per control step (QEMU instruction counting,
   calibrated; cross-checked by summing executed translation blocks), and the soft-double and
   double-libm symbols of the objects and the image (there should be none).

The package, one module per job: ``tools`` (toolchain, constants), ``replay`` (the recorded inputs and
the reference program), ``qemu`` (the emulated run and its telemetry), ``image`` (sizes, symbols,
stack), ``command`` (the command and its report). The names below are re-exported for callers.
"""

from .command import cross_build, run_firmware
from .image import image_sizes, map_breakdown, stack_analysis, symbol_check
from .qemu import QemuRun, qemu_command, run_qemu, trace_instructions
from .replay import Replay, critical_ratio, host_commands, program_reference, record_replay
from .tools import (
    BUDGET,
    CONTROLLER_MODEL,
    DOUBLE_LIBM,
    DUTY_TOL,
    INSTALL,
    QEMU_MACHINE,
    RECORD_BYTES,
    RECORD_FMT,
    SEGMENTS,
    SOFT_DOUBLE,
    STATUS_EXACT,
    TOOLS,
    missing_tools,
    require_tools,
)

__all__ = [
    "BUDGET",
    "CONTROLLER_MODEL",
    "DOUBLE_LIBM",
    "DUTY_TOL",
    "INSTALL",
    "QEMU_MACHINE",
    "RECORD_BYTES",
    "RECORD_FMT",
    "SEGMENTS",
    "SOFT_DOUBLE",
    "STATUS_EXACT",
    "TOOLS",
    "QemuRun",
    "Replay",
    "critical_ratio",
    "cross_build",
    "host_commands",
    "image_sizes",
    "map_breakdown",
    "missing_tools",
    "program_reference",
    "qemu_command",
    "record_replay",
    "require_tools",
    "run_firmware",
    "run_qemu",
    "stack_analysis",
    "symbol_check",
    "trace_instructions",
]
