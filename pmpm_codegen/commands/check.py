"""``pmpm-codegen check``: the built C against the numpy reference, function by function."""

from __future__ import annotations

from pathlib import Path

from .. import options as opt
from .common import JSON, add_gen_build, command, say

NAME = "check"


def add_check_args(p, json_help: str = "also write the results as JSON to this file") -> None:
    """check's own options (also `all`'s)."""
    p.add_argument("--n", type=opt.count(1, 10**6), default=1000, help="random states per function (default: 1000)")
    p.add_argument("--seed", type=opt.seed, default=1, help="random seed (default: 1)")
    p.add_argument("--json", type=JSON, default=None, help=json_help)


def _arguments(p) -> None:
    add_gen_build(p)
    add_check_args(p)


def add_parser(sub):
    return command(
        sub,
        NAME,
        run,
        _arguments,
        help="numeric equivalence of the built C against the numpy reference",
        description="Evaluate every exported function of the built C (double) and the numpy reference at random "
        "states over the workspace, and the float build against the double; print the worst errors per function; "
        "exit 1 when a tolerance is missed.",
    )


def run(a) -> int:
    from ..check import run_check

    ok = run_check(Path(a.gen), Path(a.build_dir), n=a.n, seed=a.seed, progress=say, json_path=a.json)
    return 0 if ok else 1
