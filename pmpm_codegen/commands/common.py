"""What the commands share: their registration, the printer, the option groups several of them take.

`command` registers a command on the CLI's subparsers. On the CLI's own parser (`cli.parser(lazy=True)`,
what `main` uses) a command's options are added only when that command parses (`LazyParser`): each
command's options name the domain's constants (scenarios, stressors, boards), whose modules import numpy
and SymPy, and ``pmpm-codegen --help`` or one command should not import every other command's domain.
"""

from __future__ import annotations

from pathlib import Path

from .. import options as opt
from ..errors import InputError

JSON = opt.out_file(".json")
PLOT = opt.out_file(".png", ".pdf", ".svg")
LAWS = ("arc", "drc", "pid")


def say(msg: str) -> None:
    """The commands' printer: one line, flushed (progress shows as it happens, also through a pipe)."""
    print(msg, flush=True)


class LazyParser(opt.Parser):
    """A command's parser whose options are added the first time it parses (or `build` is called)."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._pending = []

    def defer(self, arguments) -> None:
        """Add the options with ``arguments(self)`` before the first parse."""
        self._pending.append(arguments)

    def build(self) -> LazyParser:
        while self._pending:
            self._pending.pop(0)(self)
        return self

    def parse_known_args(self, args=None, namespace=None):
        self.build()
        return super().parse_known_args(args, namespace)


def command(sub, name: str, run, arguments, **kwargs):
    """Register the command ``name`` (help, description: ``kwargs``) running ``run(args) -> int``, its options
    added by ``arguments(p)``: now, or before its first parse when ``sub`` makes a `LazyParser`."""
    p = sub.add_parser(name, **kwargs)
    p.set_defaults(fn=run)
    if isinstance(p, LazyParser):
        p.defer(arguments)
    else:
        arguments(p)
    return p


# --- option groups -------------------------------------------------------------------------------


def add_gen_build(p) -> None:
    p.add_argument("--gen", type=opt.gen_dir, default="generated", help="generated folder (default: generated)")
    p.add_argument("--build-dir", type=opt.out_dir, default="build", help="CMake build folder (default: build)")


def add_dask(p) -> None:
    p.add_argument(
        "--scheduler",
        type=opt.scheduler,
        default=None,
        help="address of a running Dask scheduler (default: a local cluster)",
    )
    p.add_argument(
        "--workers", type=opt.count(1, 256), default=2, help="local Dask workers (default: 2, the machine's cores)"
    )


def add_plant_set(p) -> None:
    """The campaign's plant set: Monte Carlo draws and stressors beside the nominal and default plants."""
    from ..sim.plant_set import STRESSORS

    p.add_argument(
        "--draws",
        type=opt.count(0, 1000),
        default=2,
        help="Monte Carlo plants in the set (default: 2, as docs/campaign)",
    )
    p.add_argument(
        "--stressors",
        type=opt.names([n for n, _, _ in STRESSORS], allow_all=True, allow_none=True),
        default="all",
        help="comma-separated stressors in the set, 'all' or 'none' (default: all)",
    )


def add_designs(p) -> None:
    p.add_argument(
        "--design",
        dest="designs",
        action="append",
        required=True,
        metavar="LAW=TUNE.json",
        help="a law and its tune --json result; repeat for each law",
    )


def tune_results(items) -> dict:
    """--design LAW=TUNE.json options: {law: tune result}; InputError naming the option when bad (a file that is
    not a `tune --json` result, or one of another law)."""
    import json

    from ..sim.designs import LAWS as DESIGNS

    designs = {}
    for item in items:
        law, _, path = item.partition("=")
        if law not in DESIGNS or not path:
            raise InputError(f"--design: expected LAW=TUNE.json with LAW in {', '.join(DESIGNS)}, got {item!r}")
        try:
            r = json.loads(Path(path).read_text())
            r["best"]["design_fields"]
            tuned_for, values = r["controller"], r["best"]["design"]
        except (OSError, ValueError, KeyError, TypeError) as e:
            raise InputError(f"--design: {path}: not a `tune --json` result ({type(e).__name__}: {e})") from None
        missing = [v.name for v in DESIGNS[law] if v.name not in values]
        if tuned_for != law or missing:
            raise InputError(
                f"--design: {item}: {path} is a design of the {str(tuned_for).upper()}, not the {law.upper()}"
                + (f" (it lacks {', '.join(missing)})" if missing else "")
            )
        if law in designs:
            raise InputError(f"--design: {law} is given twice")
        designs[law] = r
    return designs
