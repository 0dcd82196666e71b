"""``pmpm-codegen all``: generate, build and check in one go (the module is all_: ``all`` is a builtin)."""

from __future__ import annotations

from .. import options as opt
from . import build, check, generate
from .common import JSON, command

NAME = "all"


def _arguments(p) -> None:
    generate.add_config_args(p)
    p.add_argument("--build-dir", type=opt.out_dir, default="build", help="CMake build folder (default: build)")
    p.add_argument("--no-ctest", action="store_true", help="do not run ctest after building")
    p.add_argument("--n", type=opt.count(1, 10**6), default=1000, help="random states per function (default: 1000)")
    p.add_argument("--seed", type=opt.seed, default=1, help="random seed (default: 1)")
    p.add_argument("--json", type=JSON, default=None, help="also write the check results as JSON")


def add_parser(sub):
    return command(
        sub,
        NAME,
        run,
        _arguments,
        help="generate, build and check in one go",
        description="generate, then build, then check, with the options of each.",
    )


def run(a) -> int:
    for step in (generate, build, check):
        if step is not generate:
            a.gen = a.out
        rc = step.run(a)
        if rc:
            return rc
    return 0
