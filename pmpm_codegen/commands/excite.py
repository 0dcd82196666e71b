"""``pmpm-codegen excite``: an identification experiment (simulated bench or rig) and its log."""

from __future__ import annotations

import argparse

from .. import options as opt
from ..errors import InputError
from .common import command, say

NAME = "excite"


def _arguments(p) -> None:
    from ..ident.workflow import KINDS

    p.add_argument("--experiment", required=True, choices=KINDS)
    p.add_argument("--plant", type=opt.in_file, default=None, help="plant TOML (default configs/plant.toml)")
    p.add_argument("--log", type=opt.out_file(".csv"), default=None, help="log file to write (default EXPERIMENT.csv)")
    p.add_argument(
        "--firmware-program",
        type=opt.out_file(".c", ".h"),
        default=None,
        help="rig: write the excitation as a C reference program instead of running it",
    )
    p.add_argument(
        "--config",
        type=opt.in_file,
        default=None,
        help="static/flow: the config whose nominal values the bench test uses",
    )
    p.add_argument("--gen", default="generated", help="rig: the generated controller (default generated)")
    p.add_argument("--build-dir", type=opt.out_dir, default="build", help="rig: its host build (default build)")
    p.add_argument(
        "--controller", default="arc", choices=("arc", "drc", "pid"), help="rig: the law tracking the excitation"
    )
    p.add_argument("--duration", type=opt.duration, default=60.0, help="rig: seconds of excitation (default 60)")
    p.add_argument("--seed", type=opt.seed, default=1, help="noise seed (default 1)")
    p.add_argument("--json", type=opt.out_file(".json"), default=None, help="also write a JSON summary")


def add_parser(sub):
    return command(
        sub,
        NAME,
        run,
        _arguments,
        help="run an identification experiment (simulated bench or rig) and write its log",
        description="The identification experiments. static: the muscle on a force bench; flow: one valve "
        "between two regulated pressures with a flow meter; both simulated with the plant's truth "
        "(configs/plant.toml). rig: a multisine of the posture inside the workspace and the reference limits; "
        "reports the rank and condition number of the stacked rig regressor along it, then runs it in closed "
        "loop on the simulated rig (the log is the board's telemetry) or, with --firmware-program, writes it "
        "as the firmware's reference program for the real rig. Log formats: pmpm_codegen/ident/logs.py.",
    )


def run(a) -> int:
    from ..ident.workflow import excite

    if a.experiment == "rig" and a.firmware_program is None:  # only the rig run needs a generated controller
        try:
            opt.gen_dir(a.gen)
        except argparse.ArgumentTypeError as e:
            raise InputError(f"--gen: {e}") from None
    excite(
        experiment=a.experiment,
        config=a.config,
        plant_path=a.plant,
        log_path=a.log,
        firmware_program=a.firmware_program,
        gen=a.gen,
        build_dir=a.build_dir,
        controller=a.controller,
        duration=a.duration,
        seed=a.seed,
        json_path=a.json,
        progress=say,
    )
    return 0
