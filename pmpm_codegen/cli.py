"""Command line: ``pmpm-codegen <command>`` (also ``python -m pmpm_codegen``).

The registry of the commands (pmpm_codegen/commands/, one module each) and the map from errors to exit
statuses: 0 success, 1 a check failed or a tool failed, 2 bad input (config or arguments).
Input errors print one line naming the field and the reason, never a traceback.
"""

from __future__ import annotations

import sys

from . import options as opt
from .commands import (
    all_,
    bench,
    build,
    check,
    excite,
    faults,
    firmware,
    fmu,
    generate,
    identify,
    montecarlo,
    mutate,
    pil,
    report,
    robustness,
    roundtrip,
    sensitivity,
    simulate,
    sweep,
    tune,
)
from .commands.common import LazyParser
from .errors import ConfigError, InputError, UserError
from .link.transport import LinkError

#: the commands, in the order of ``pmpm-codegen --help``
COMMANDS = (
    generate, build, check, all_,  # the pipeline
    simulate, sweep, montecarlo, tune, robustness, sensitivity,  # the closed loop and the campaigns
    firmware, bench, excite, identify, fmu, faults, pil,  # the board, speed, identification, FMUs, faults, PIL
    report, roundtrip,  # docs/results.md, docs/identification.md
    mutate,  # the C templates' mutation testing
)  # fmt: skip


def parser(lazy: bool = False) -> opt.Parser:
    """The CLI's parser; ``lazy``: each command's options are added when that command parses (what `main` uses:
    ``--help`` and one command import only what they need)."""
    ap = opt.Parser(
        prog="pmpm-codegen",
        description="Generate, build and verify the adaptive robust controller of a pneumatic-muscle parallel "
        "manipulator.",
    )
    sub = ap.add_subparsers(dest="command", metavar="COMMAND", parser_class=LazyParser if lazy else opt.Parser)
    sub.required = True
    for command in COMMANDS:
        command.add_parser(sub)
    return ap


def main(argv: list[str] | None = None) -> int:
    try:
        args = parser(lazy=True).parse_args(argv)
    except SystemExit as e:  # a refused option: one line printed, status 2 (--help exits as argparse does)
        if e.code in (0, None):
            raise
        return e.code if isinstance(e.code, int) else 2
    try:
        return args.fn(args)
    except ConfigError as e:
        print(f"pmpm-codegen: config error: {e}", file=sys.stderr)
        return 2
    except InputError as e:
        print(f"pmpm-codegen: {e}", file=sys.stderr)
        return 2
    except UserError as e:
        print(f"pmpm-codegen: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("pmpm-codegen: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into head and the like
        return 0
    except LinkError as e:  # the board stopped answering (a serial port that dropped, a QEMU that died)
        print(f"pmpm-codegen: link: {e}", file=sys.stderr)
        return 1
    except OSError as e:  # a disk that filled, a file that vanished: what failed, in one line
        where = f"{e.filename}: " if e.filename else ""
        print(f"pmpm-codegen: {where}{e.strerror or e}", file=sys.stderr)
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
