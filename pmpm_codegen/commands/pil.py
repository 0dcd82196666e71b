"""``pmpm-codegen pil``: processor in the loop, the STM32F4 firmware (QEMU or a board) controls the simulated
plant over the serial link."""

from __future__ import annotations

from pathlib import Path

from .. import options as opt
from ..errors import InputError
from .common import command, say

NAME = "pil"


def _arguments(p) -> None:
    from ..link.pil import BOARDS, CONTROLLERS
    from ..sim.scenarios import FAST_NAMES, NAMES

    p.add_argument("--gen", type=opt.gen_dir, default="generated", help="generated folder (default: generated)")
    p.add_argument("--build-dir", type=opt.out_dir, default="build", help="host build folder (default: build)")
    p.add_argument(
        "--firmware-dir",
        type=opt.out_dir,
        default="build-firmware",
        help="firmware build folder (default: build-firmware)",
    )
    opt.add_reference_arguments(p, NAMES + FAST_NAMES, "period of the sine scenario, s (default: 20)")
    p.add_argument("--controller", choices=CONTROLLERS, default="arc", help="control law: arc, drc, pid (default: arc)")
    p.add_argument(
        "--board",
        choices=BOARDS,
        default="netduinoplus2",
        help="emulated board (default: netduinoplus2, STM32F405 in QEMU)",
    )
    p.add_argument(
        "--port", type=opt.device, default=None, help="serial port of a real board (e.g. /dev/ttyUSB0) instead of QEMU"
    )
    p.add_argument(
        "--baud",
        type=opt.count(300, 12_000_000),
        default=921600,
        help="baud rate with --port (the firmware's PMPM_STM32_BAUD; default 921600)",
    )
    p.add_argument("--duration", type=opt.duration, default=None, help="scored seconds (default: the scenario's)")
    p.add_argument("--plant", type=opt.in_file, default=None, help="plant TOML (default: configs/plant.toml)")
    p.add_argument(
        "--timeout",
        type=opt.real(opt.DURATION_MIN_S, 60.0, lo_open=False, unit="s"),
        default=0.5,
        help="host reply timeout per try, s (default: 0.5; 3 tries)",
    )
    p.add_argument(
        "--params",
        type=opt.in_file,
        default=None,
        metavar="CONFIG",
        help="config TOML whose design, PID gains and law go to the board as a runtime parameter block",
    )
    p.add_argument(
        "--params-at",
        type=opt.real(0.0, opt.DURATION_MAX_S, lo_open=False, unit="s"),
        default=None,
        metavar="T",
        help="seconds into the scored run at which the block is sent (default with --params: half the run)",
    )
    p.add_argument(
        "--board-program",
        action="store_true",
        help="the board evaluates the reference program itself (sent in a parameter block), not the host",
    )
    p.add_argument("--json", type=opt.out_file(".json"), default=None, help="write the results as JSON")


def add_parser(sub):
    return command(
        sub,
        NAME,
        run,
        _arguments,
        help="processor in the loop: the STM32F4 firmware (QEMU or a board) controls the simulated plant",
        description="Run a scenario with the controller on the STM32F4 firmware, under QEMU netduinoplus2 (default) "
        "or on a board over a serial port, controlling the simulator's plant over the serial link (COBS + "
        "CRC-16 frames); compare its indexes and duties with the host float build in the same loop.",
    )


def run(a) -> int:
    from ..link import pil
    from .simulate import scenario_of

    if a.params_at is not None and a.params is None:
        raise InputError("pil: --params-at needs --params CONFIG")
    sc = scenario_of(a)
    block = None if a.params is None else pil.params_block(Path(a.gen), config=a.params, controller=a.controller)
    opts = pil.PilOptions(
        controller=a.controller,
        board=a.board,
        port=a.port,
        baud=a.baud,
        duration=a.duration,
        period=a.period,
        plant_path=a.plant,
        timeout=a.timeout,
        json_path=a.json,
        params=None if block is None else (block, a.params_at, a.params),
        board_program=a.board_program,
    )
    res = pil.run_pil(
        Path(a.gen), Path(a.build_dir), fw_dir=Path(a.firmware_dir), scen_name=sc, opts=opts, progress=say
    )
    return 0 if res["within_tolerance"] else 1
