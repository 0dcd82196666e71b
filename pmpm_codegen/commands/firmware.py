"""``pmpm-codegen firmware``: cross-build for the Cortex-M4F, replay under QEMU, compare with the host, measure."""

from __future__ import annotations

from pathlib import Path

from .. import options as opt
from .common import JSON, command, say

NAME = "firmware"


def _arguments(p) -> None:
    from ..firmware.tools import BOARDS

    p.add_argument("--gen", type=opt.gen_dir, default="generated", help="generated folder (default: generated)")
    p.add_argument(
        "--board",
        choices=BOARDS,
        default="mps2-an386",
        help="emulated board: mps2-an386 (replay by semihosting, default) or netduinoplus2 (STM32F405, replay "
        "over the serial link)",
    )
    p.add_argument(
        "--build-dir",
        type=opt.out_dir,
        default="build-firmware",
        help="firmware build folder (default: build-firmware)",
    )
    p.add_argument(
        "--host-build-dir",
        type=opt.out_dir,
        default=None,
        help="host build for the comparison (default: BUILD_DIR/host)",
    )
    p.add_argument("--json", type=JSON, default=None, help="also write the report as JSON to this file")


def add_parser(sub):
    return command(
        sub,
        NAME,
        run,
        _arguments,
        help="build for the Cortex-M4F, run under QEMU, compare with the host and measure",
        description="Cross-build the generated controller and firmware (cmake/arm-none-eabi-cortex-m4f.cmake), "
        "record a closed-loop input sequence on the host, replay it on QEMU's mps2-an386 (Cortex-M4), compare "
        "the commands with the host double build, and report flash, static RAM, worst-case stack, "
        "instructions per control step (QEMU instruction counting) and any soft-double or double-libm "
        "symbol. --board netduinoplus2 replays the same inputs over the serial link into the STM32F405 "
        "image (QEMU netduinoplus2) and measures that image. Exit 1 when the comparison fails or the "
        "toolchain is missing. Needs gcc-arm-none-eabi, libnewlib-arm-none-eabi and qemu-system-arm.",
    )


def run(a) -> int:
    from ..firmware import run_firmware

    report = run_firmware(
        Path(a.gen),
        Path(a.build_dir),
        host_build_dir=Path(a.host_build_dir) if a.host_build_dir else None,
        json_path=a.json,
        progress=say,
        board=a.board,
    )
    return 0 if report["ok"] else 1
