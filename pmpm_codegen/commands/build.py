"""``pmpm-codegen build``: configure and build the generated CMake project for the host, run its ctest."""

from __future__ import annotations

from pathlib import Path

from .common import add_gen_build, command, say

NAME = "build"


def _arguments(p) -> None:
    add_gen_build(p)
    p.add_argument("--no-ctest", action="store_true", help="do not run ctest after building")


def add_parser(sub):
    return command(
        sub,
        NAME,
        run,
        _arguments,
        help="configure and build the generated CMake project (host), run its ctest",
        description="Configure and build the generated CMake project for the host: static and shared libraries "
        "(double and float) and the ctest unit test, which it runs.",
    )


def run(a) -> int:
    from ..build import build

    build(Path(a.gen), Path(a.build_dir), run_tests=not a.no_ctest, progress=say)
    return 0
