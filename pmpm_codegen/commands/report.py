"""``pmpm-codegen report`` (also ``python -m pmpm_codegen.sim.report``): docs/results.md and its plots, from the
runs or (``--render-only``) from the JSON already written."""

from __future__ import annotations

from pathlib import Path

from .common import command, say

NAME = "report"


def _arguments(p) -> None:
    from ..sim import report

    p.description = report.__doc__.splitlines()[0]
    p.add_argument("--gen", default="generated")
    p.add_argument("--build-dir", default="build")
    p.add_argument("--n", type=int, default=50)
    p.add_argument("--out", default="docs")
    p.add_argument(
        "--render-only",
        action="store_true",
        help="write results.md from results.json, the campaign's JSON and faults.json; run nothing",
    )


def add_parser(sub):
    return command(
        sub,
        NAME,
        run,
        _arguments,
        help="regenerate docs/results.md and its plots: every scenario x law, Monte Carlo, the campaigns",
    )


def run(a) -> int:
    from ..sim import report

    if a.render_only:
        say(f"wrote {report.rerender(a.gen, out=Path(a.out))}")
    else:
        report.build_report(a.gen, a.build_dir, out=Path(a.out), n_mc=a.n, progress=say)
    return 0
