"""``pmpm-codegen robustness``: the tuned designs on every stressor and Monte Carlo draws, as a matrix."""

from __future__ import annotations

from .. import options as opt
from .common import JSON, add_dask, add_designs, add_gen_build, command, say, tune_results

NAME = "robustness"


def _arguments(p) -> None:
    add_gen_build(p)
    add_designs(p)
    p.add_argument("--draws", type=opt.count(0, 100_000), default=20, help="Monte Carlo draws (default: 20)")
    p.add_argument("--seed", type=opt.seed, default=11, help="seed of the draws (default: 11)")
    p.add_argument("--plant", type=opt.in_file, default=None, help="plant TOML (default: configs/plant.toml)")
    add_dask(p)
    p.add_argument("--json", type=JSON, default=None, help="write the matrix as JSON")


def add_parser(sub):
    return command(
        sub,
        NAME,
        run,
        _arguments,
        help="the robustness matrix: tuned designs on every stressor and Monte Carlo draws",
        description="Run each law's tuned design (from `tune --json`) on the default plant, the nominal "
        "frictionless model, each stressor alone and N Monte Carlo draws; write the matrix as JSON.",
    )


def run(a) -> int:
    from ..sim.robustness import robustness

    robustness(
        a.gen,
        a.build_dir,
        results=tune_results(a.designs),
        plant_path=a.plant,
        n_draws=a.draws,
        seed=a.seed,
        workers=a.workers,
        scheduler=a.scheduler,
        json_path=a.json,
        progress=say,
    )
    return 0
