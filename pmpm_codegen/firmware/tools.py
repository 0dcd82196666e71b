"""The firmware toolchain: the tools, their Debian packages, the constants every step shares, one-line errors."""

from __future__ import annotations

import re
import shutil
import struct
import subprocess
from pathlib import Path

from ..errors import UserError
from ..shared import REJECTED, Status

#: the tools the command needs, and the Debian packages that provide them
TOOLS = {
    "arm-none-eabi-gcc": "gcc-arm-none-eabi",
    "arm-none-eabi-size": "binutils-arm-none-eabi",
    "arm-none-eabi-nm": "binutils-arm-none-eabi",
    "arm-none-eabi-objdump": "binutils-arm-none-eabi",
    "arm-none-eabi-readelf": "binutils-arm-none-eabi",
    "qemu-system-arm": "qemu-system-arm",
}
INSTALL = (
    "apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi && "
    "apt-get install --no-install-recommends qemu-system-arm"
)

#: float target against the host double build, absolute, in duty (a duty is in [0, 1]); see docs/user-guide/firmware.md
DUTY_TOL = 1e-3
#: the budget (issue 10): flash of the controller and model (libpmpm_controller.a, the runtime parameter
#: code included), static RAM + worst-case stack, instructions of pmpm_ctrl_step in the worst case
BUDGET = {"controller_model_flash_bytes": 20 * 1024, "ram_total_bytes": 1536, "instructions_worst": 3500}
CONTROLLER_MODEL = "controller+model (libpmpm_controller.a)"

#: the emulated boards: the image each runs and how the replay reaches it
BOARDS = {
    "mps2-an386": {
        "elf": "pmpm_fw_qemu.elf",
        "map": "pmpm_fw_qemu.map",
        "how": "semihosting file (firmware/main.c)",
        "target": "Cortex-M4F (-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard), QEMU mps2-an386",
    },
    "netduinoplus2": {
        "elf": "pmpm_fw_stm32f4.elf",
        "map": "pmpm_fw_stm32f4.map",
        "how": "the serial link, SENSORS / COMMAND frames (firmware/main_pil.c)",
        "target": "STM32F405 (Cortex-M4F, same flags), QEMU netduinoplus2, USART1 on a TCP socket",
    },
}

QEMU_MACHINE = ["-M", "mps2-an386", "-cpu", "cortex-m4", "-nographic", "-monitor", "none", "-serial", "none"]
RECORD_FMT = "<I6f"  # k, theta[3], p[3]
RECORD_BYTES = struct.calcsize(RECORD_FMT)
RECORD_PARAMS = 0x80000000  # k | RECORD_PARAMS: a runtime parameter block follows the record

SOFT_DOUBLE = re.compile(
    r"^(__aeabi_(d[a-z0-9]+|f2d|i2d|ui2d|l2d|ul2d)|__\w+df[23]|__extendsfdf2|__truncdfsf2|__fix\w*df\w*|__float\w*df)$"
)
DOUBLE_LIBM = frozenset(
    [
        "sin",
        "cos",
        "tan",
        "asin",
        "acos",
        "atan",
        "atan2",
        "sinh",
        "cosh",
        "tanh",
        "asinh",
        "acosh",
        "atanh",
        "exp",
        "exp2",
        "expm1",
        "log",
        "log2",
        "log10",
        "log1p",
        "sqrt",
        "cbrt",
        "hypot",
        "pow",
        "fabs",
        "floor",
        "ceil",
        "trunc",
        "round",
        "lround",
        "rint",
        "lrint",
        "nearbyint",
        "fmod",
        "remainder",
        "fmin",
        "fmax",
        "fdim",
        "fma",
        "erf",
        "erfc",
        "tgamma",
        "lgamma",
        "frexp",
        "ldexp",
        "scalbn",
        "modf",
        "copysign",
        "nan",
    ]
)

SEGMENTS = ("forced", "closed_loop", "rejected", "stress")
#: status bits that must agree exactly with the host double build (rejections, numeric guard, observer
#: restart); the others compare a computed value with a limit and may flip where the value sits on
#: the limit to float precision (an estimate on its projection bound, a duty at 1)
STATUS_EXACT = int(REJECTED | Status.NUMERIC | Status.OBSERVER_RESET | Status.PARAMS_REJECTED)


def _user_error(msg: str):

    return UserError(msg)


def missing_tools() -> list[str]:
    missing = [t for t in TOOLS if shutil.which(t) is None]
    if not missing:
        probe = subprocess.run(["arm-none-eabi-gcc", "-print-file-name=libc.a"], capture_output=True, text=True)
        if not Path(probe.stdout.strip()).is_absolute():
            missing.append("newlib (libnewlib-arm-none-eabi)")
    return missing


def require_tools() -> None:
    missing = missing_tools()
    if missing:
        raise _user_error(
            f"firmware: {', '.join(missing)} not found; install the Cortex-M toolchain and QEMU: {INSTALL}"
        )


def _tool(*args: str) -> str:
    proc = subprocess.run(list(args), capture_output=True, text=True)
    if proc.returncode != 0:
        raise _user_error(f"firmware: {' '.join(args[:2])} failed: {proc.stderr.strip()[:300]}")
    return proc.stdout
