"""``pmpm-codegen all``: generate, build and check in one go (the module is all_: ``all`` is a builtin)."""

from __future__ import annotations

from .. import options as opt
from . import build, check, generate
from .common import command

NAME = "all"


def _arguments(p) -> None:
    generate.add_config_args(p)
    p.add_argument("--build-dir", type=opt.out_dir, default="build", help="CMake build folder (default: build)")
    p.add_argument("--no-ctest", action="store_true", help="do not run ctest after building")
    check.add_check_args(p, "also write the check results as JSON")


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
