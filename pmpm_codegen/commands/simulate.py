"""``pmpm-codegen simulate``: one closed-loop run of the generated C controller on the simulated rig."""

from __future__ import annotations

from .. import options as opt
from ..manifest import Manifest
from .common import JSON, PLOT, add_gen_build, command, say

NAME = "simulate"


def scenario_of(a):
    """The run's reference from the reference options (sim.references.from_options) and the generated config."""
    from pathlib import Path

    from ..sim.references import from_options

    si = Manifest.load(Path(a.gen)).si
    return from_options(a, si=si, say=say)


def _arguments(p) -> None:
    from ..sim.scenarios import FAST_NAMES
    from ..sim.scenarios import NAMES as SCENARIOS

    add_gen_build(p)
    opt.add_reference_arguments(
        p,
        SCENARIOS + FAST_NAMES,
        "period of the sine scenario, s (default: 20; the shortest the envelope allows at its amplitude)",
    )
    p.add_argument("--controller", choices=("arc", "drc", "pid"), default="arc", help="control law (default: arc)")
    p.add_argument("--plant", type=opt.in_file, default=None, help="plant TOML (default: configs/plant.toml)")
    p.add_argument(
        "--precision",
        choices=("double", "float"),
        default="double",
        help="controller build in the loop (default: double)",
    )
    p.add_argument("--json", type=JSON, default=None, help="write the results as JSON")
    p.add_argument("--plot", type=PLOT, default=None, help="write a picture of the run (.png, .pdf or .svg)")
    p.add_argument(
        "--log",
        type=opt.out_file(".csv"),
        default=None,
        help="write the run as a rig log (CSV, the board's telemetry; see `identify`)",
    )


def add_parser(sub):
    return command(
        sub,
        NAME,
        run,
        _arguments,
        help="closed-loop run of the generated C controller on the simulated rig",
        description="Run one experiment (the paper's smooth step, sinusoid, transducer dither, or a torque "
        "disturbance) with the generated C controller (ARC, DRC or PID) in the loop on the generated C plant of "
        "configs/plant.toml; print the indexes, optionally write JSON and a PNG.",
    )


def run(a) -> int:
    from ..sim.experiments import simulate

    sc = scenario_of(a)
    simulate(
        a.gen,
        a.build_dir,
        scen_name=sc,
        controller=a.controller,
        plant_path=a.plant,
        json_path=a.json,
        plot_path=a.plot,
        period=a.period,
        precision=a.precision,
        progress=say,
        log_path=a.log,
    )
    return 0
