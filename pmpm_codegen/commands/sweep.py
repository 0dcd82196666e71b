"""``pmpm-codegen sweep``: the paper's sinusoid at frequencies over the working envelope, per law."""

from __future__ import annotations

from .. import options as opt
from .common import JSON, LAWS, PLOT, add_dask, add_gen_build, command, say

NAME = "sweep"


def _arguments(p) -> None:
    add_gen_build(p)
    p.add_argument(
        "--frequencies",
        type=opt.real_list(0.0, 10.0),
        default=None,
        help="comma-separated frequencies, Hz (default: envelope.sweep_points log-spaced over "
        "envelope.frequency_range_hz, 8 from 0.05 to 2)",
    )
    p.add_argument(
        "--controllers", type=opt.names(LAWS), default="arc,drc,pid", help="comma-separated laws (default: arc,drc,pid)"
    )
    p.add_argument(
        "--draws",
        type=opt.count(0, 10_000),
        default=20,
        help="Monte Carlo plants for the 95th percentile (default: 20)",
    )
    p.add_argument("--seed", type=opt.seed, default=1, help="seed of the draws and the sensor noise (default: 1)")
    p.add_argument("--plant", type=opt.in_file, default=None, help="plant TOML (default: configs/plant.toml)")
    add_dask(p)
    p.add_argument("--json", type=JSON, default=None, help="write the sweep as JSON")
    p.add_argument(
        "--plot", type=PLOT, default=None, help="draw L2[e] against frequency per law (log-log), the gain and the phase"
    )


def add_parser(sub):
    return command(
        sub,
        NAME,
        run,
        _arguments,
        help="the sine at frequencies over the envelope: L2[e], e_M, gain, phase, held samples per law",
        description="The paper's sinusoid at different frequencies (default: the config's [envelope], 8 from "
        "0.05 to 2 Hz): each sine in the envelope's direction (the paper's (6, -4) deg) at the largest "
        "amplitude the envelope allows there, faded in from "
        "rest, for each law (generated designs): L2[e] and e_M per axis, the closed-loop gain and phase from "
        "y_d to theta at that frequency (first harmonic), the samples the fault hold closed the valves; on the "
        "default plant and the 95th percentile over Monte Carlo draws.",
    )


def run(a) -> int:
    from ..sim.sweep import sweep

    f = tuple(sorted(set(a.frequencies))) if a.frequencies else None
    sweep(
        a.gen,
        a.build_dir,
        frequencies=f,
        laws=tuple(a.controllers),
        plant_path=a.plant,
        draws=a.draws,
        seed=a.seed,
        workers=a.workers,
        scheduler=a.scheduler,
        json_path=a.json,
        plot_path=a.plot,
        progress=say,
    )
    return 0
