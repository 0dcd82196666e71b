"""``pmpm-codegen sensitivity``: one design variable at a time around the tuned designs."""

from __future__ import annotations

from .. import options as opt
from ..errors import ConfigError
from .common import JSON, add_dask, add_designs, add_gen_build, add_plant_set, command, say, tune_results

NAME = "sensitivity"


def _arguments(p) -> None:
    add_gen_build(p)
    add_designs(p)
    p.add_argument(
        "--factors",
        type=opt.real_list(0.0, 100.0),
        default="0.67,1.5",
        help="comma-separated factors (default: 0.67,1.5)",
    )
    add_plant_set(p)
    add_dask(p)
    p.add_argument("--json", type=JSON, default=None, help="write the table as JSON")


def add_parser(sub):
    return command(
        sub,
        NAME,
        run,
        _arguments,
        help="one design variable at a time around the tuned designs: what limits each law",
        description="Multiply each design variable of each law's tuned design (from `tune --json`) by each "
        "factor, one at a time, and evaluate it on the campaign's plant set without early stops: the cost, "
        "feasibility, worst plant and the plants that break a constraint.",
    )


def run(a) -> int:
    from ..sim.plant_set import StressorError
    from ..sim.robustness import sensitivity

    try:
        sensitivity(
            a.gen,
            a.build_dir,
            results=tune_results(a.designs),
            factors=tuple(a.factors),
            n_draws=a.draws,
            workers=a.workers,
            scheduler=a.scheduler,
            json_path=a.json,
            stressors=a.stressors,
            progress=say,
        )
    except StressorError as e:
        raise ConfigError("--stressors", str(e)) from None
    return 0
