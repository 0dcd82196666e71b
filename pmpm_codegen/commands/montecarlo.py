"""``pmpm-codegen montecarlo``: the scenarios over randomly drawn true parameters, percentiles of every index."""

from __future__ import annotations

from .. import options as opt
from .common import JSON, LAWS, add_dask, add_gen_build, command, say

NAME = "montecarlo"


def _arguments(p) -> None:
    from ..sim.scenarios import NAMES as SCENARIOS

    add_gen_build(p)
    p.add_argument("--n", type=opt.count(1, 100_000), default=20, help="parameter draws (default: 20)")
    p.add_argument(
        "--scenarios",
        type=opt.names(SCENARIOS),
        default="step,sine",
        help="comma-separated scenarios (default: step,sine)",
    )
    p.add_argument(
        "--controllers", type=opt.names(LAWS), default="arc", help="comma-separated controllers (default: arc)"
    )
    p.add_argument("--plant", type=opt.in_file, default=None, help="plant TOML (default: configs/plant.toml)")
    p.add_argument("--seed", type=opt.seed, default=1, help="random seed (default: 1)")
    add_dask(p)
    p.add_argument("--json", type=JSON, default=None, help="write the percentiles as JSON")


def add_parser(sub):
    return command(
        sub,
        NAME,
        run,
        _arguments,
        help="the scenarios over randomly drawn true parameters, percentiles of every index",
        description="Draw N true parameter sets from the [montecarlo] ranges of the plant config, run the "
        "scenarios on both cores, and report the 5th, 50th and 95th percentiles of every index.",
    )


def run(a) -> int:
    from ..sim.experiments import montecarlo

    montecarlo(
        a.gen,
        a.build_dir,
        n=a.n,
        scenarios=tuple(a.scenarios),
        controllers=tuple(a.controllers),
        plant_path=a.plant,
        seed=a.seed,
        workers=a.workers,
        json_path=a.json,
        progress=say,
        scheduler=a.scheduler,
    )
    return 0
