"""``pmpm-codegen bench``: the generated C's speed against numpy, CasADi's VM and lambdify; ops; stage times."""

from __future__ import annotations

from .. import options as opt
from .common import JSON, add_gen_build, command, say

NAME = "bench"


def _arguments(p) -> None:
    add_gen_build(p)
    p.add_argument(
        "--n", type=opt.count(100, 10**8), default=20000, help="calls per timing of the C step (default: 20000)"
    )
    p.add_argument("--no-firmware", action="store_true", help="skip the QEMU firmware run")
    p.add_argument("--json", type=JSON, default=None, help="write the figures as JSON")
    p.add_argument(
        "--markdown", type=opt.out_file(".md"), default=None, help="write them as a Markdown page (BENCHMARKS.md)"
    )


def add_parser(sub):
    return command(
        sub,
        NAME,
        run,
        _arguments,
        help="measured speed against numpy, CasADi's VM and lambdify; ops; stage times",
        description="Time one controller step of the generated C (double, float) against the numpy reference, "
        "CasADi's virtual machine and SymPy lambdify through the same Python call path, the whole step against "
        "the bare generated code in a C loop, operation counts against lambdify and CasADi AD, generation time by "
        "stage, the simulator's real-time factor and (when the toolchain is installed) firmware instructions per "
        "step. All in one run, side by side.",
    )


def run(a) -> int:
    from ..bench import run_bench

    run_bench(
        a.gen, a.build_dir, n=a.n, json_path=a.json, markdown=a.markdown, firmware=not a.no_firmware, progress=say
    )
    return 0
