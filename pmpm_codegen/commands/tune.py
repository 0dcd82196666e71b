"""``pmpm-codegen tune``: the fair design campaign, CMA-ES over one law's design on the common plant set."""

from __future__ import annotations

from .. import options as opt
from ..errors import ConfigError
from .common import JSON, add_dask, add_gen_build, add_plant_set, command, say

NAME = "tune"


def _arguments(p) -> None:
    add_gen_build(p)
    p.add_argument("--controller", choices=("arc", "drc", "pid"), default="arc", help="law to tune (default: arc)")
    p.add_argument(
        "--budget",
        type=opt.count(1, 100_000),
        default=200,
        help="design evaluations, each on the whole plant set (default: 200)",
    )
    p.add_argument("--seed", type=opt.seed, default=1, help="optimiser seed (default: 1)")
    add_plant_set(p)
    p.add_argument("--plant", type=opt.in_file, default=None, help="plant TOML (default: configs/plant.toml)")
    p.add_argument(
        "--config",
        type=opt.in_file,
        default=None,
        help="config that --write-config copies (default: configs/default.toml)",
    )
    add_dask(p)
    p.add_argument("--json", type=JSON, default=None, help="write the campaign result as JSON")
    p.add_argument(
        "--write-config",
        type=opt.out_file(".toml"),
        default=None,
        help="write a copy of the config with the tuned design",
    )
    p.add_argument(
        "--max-cu",
        type=opt.real(0.0),
        default=None,
        help="also require c[u] <= this on the default plant's step and sine (duty chatter)",
    )
    p.add_argument("--require-feasible", action="store_true", help="exit 1 when no design met every constraint")


def add_parser(sub):
    return command(
        sub,
        NAME,
        run,
        _arguments,
        help="the fair design campaign: CMA-ES over a law's design on the common plant set",
        description="Search the design variables of one law (ARC: bandwidths, observer bandwidth, adaptation "
        "rates, eps scales, pressure filter; DRC: the same without adaptation; PID: gains, observer bandwidth, "
        "pressure filter) with CMA-ES, the same budget, plant set (nominal frictionless model, default plant, "
        "Monte Carlo draws, stressors), trajectories over the config's [envelope] (the paper's step and sine, a "
        "1 Hz sine, a fast step, a 0.25 - 2 Hz multisine; fault detector on), hard constraints (|e| < 0.5 deg on "
        "the slow two and inside the workspace on the fast ones, no false alarm, dither recovery held 1 s, no "
        "rejected sample, optionally c[u] on the default plant) and cost (worst case over the plants of the "
        "geometric mean over the trajectories of L2[e]) for every law. Runs on Dask.",
    )


def run(a) -> int:
    from ..sim.campaign import TuneOptions, tune
    from ..sim.plant_set import StressorError

    opts = TuneOptions(
        law=a.controller,
        budget=a.budget,
        seed=a.seed,
        scheduler=a.scheduler,
        workers=a.workers,
        n_draws=a.draws,
        plant_path=a.plant,
        json_path=a.json,
        write_config=a.write_config,
        config_path=a.config,
        stressors=a.stressors,
        max_cu=a.max_cu,
    )
    try:
        r = tune(a.gen, a.build_dir, opts=opts, progress=say)
    except StressorError as e:
        raise ConfigError("--stressors", str(e)) from None
    return 0 if r["best"]["feasible"] or not a.require_feasible else 1
