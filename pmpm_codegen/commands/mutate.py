"""``pmpm-codegen mutate``: seeded mutation testing of the C templates against their kill suites."""

from __future__ import annotations

from .. import options as opt
from ..errors import InputError
from ..mutation import TEMPLATES
from .common import JSON, command, say

NAME = "mutate"
#: the templates a run mutates by default (mutation.py imports only the standard library: --help stays fast)
TEMPLATE_NAMES = tuple(TEMPLATES)


def _arguments(p) -> None:
    p.add_argument(
        "--c",
        action="store_true",
        help="mutate the C templates (the only kind this command runs; the Python targets: tests/mutation/run.py)",
    )
    p.add_argument(
        "--templates",
        type=opt.names(TEMPLATE_NAMES, allow_all=True),
        default="all",
        help=f"comma-separated templates or 'all' ({', '.join(TEMPLATE_NAMES)}; default: all)",
    )
    p.add_argument("--n", type=opt.count(1, 100_000), default=20, help="mutants drawn (default: 20)")
    p.add_argument("--seed", type=opt.count(0, 2**31 - 1), default=1, help="seed of the draw (default: 1)")
    p.add_argument(
        "--ids",
        default="",
        help="comma-separated mutant ids (file:line:column, as the JSON reports) to run instead of a draw",
    )
    p.add_argument(
        "--workers", type=opt.count(1, 64), default=2, help="parallel workers, each with its own copy (default: 2)"
    )
    p.add_argument(
        "--timeout",
        type=opt.real(1.0, 86_400.0, unit="s"),
        default=600.0,
        help="seconds per mutant's suite before it counts as a timeout (killed; default: 600)",
    )
    p.add_argument(
        "--work",
        type=opt.out_dir,
        default=None,
        help="folder for the workers' scratch copies (default: a temporary folder, removed after)",
    )
    p.add_argument(
        "--resume",
        type=opt.in_file,
        default=None,
        help="a --json of an interrupted run of the same draw: its results are kept, its mutants not run again",
    )
    p.add_argument("--json", type=JSON, default=None, help="write the results as JSON (rewritten after each mutant)")


def add_parser(sub):
    return command(
        sub,
        NAME,
        run,
        _arguments,
        help="mutation testing of the C templates: seeded mutants against their kill suites",
        description="Draw single-token mutants (operators, comparisons and literals swapped) of the C templates "
        "(controller, trajectory, link, parameter block) with a seed; write each into a worker's scratch copy of "
        "the source checkout, regenerate, and run the template's kill suite (pytest -x, cheapest first). Needs "
        "the source checkout (its tests/). Minutes per dozen mutants. Exit 1 when a non-equivalent mutant "
        "survives.",
    )


def run(a) -> int:
    from .. import mutation

    if not a.c:
        raise InputError("--c: choose what to mutate (only the C templates, --c, are run by this command)")
    ids = tuple(i.strip() for i in a.ids.split(",") if i.strip())
    r = mutation.run(
        templates=tuple(a.templates),
        n=a.n,
        seed=a.seed,
        ids=ids,
        workers=a.workers,
        timeout=a.timeout,
        json_path=a.json,
        work=a.work,
        resume=a.resume,
        progress=say,
    )
    for line in mutation.summary_lines(r):
        say(line)
    return 0 if r["survived"] == 0 else 1
