"""``pmpm-codegen roundtrip`` (also ``python -m pmpm_codegen.ident.roundtrip``): the identification round trip,
measured; exit 1 when a checked parameter misses its interval or the identified config tracks worse."""

from __future__ import annotations

from .common import command, say

NAME = "roundtrip"


def _arguments(p) -> None:
    from ..ident import roundtrip

    p.description = roundtrip.__doc__.split("\n\n")[0]
    p.add_argument("--gen", default="generated")
    p.add_argument("--build-dir", default="build")
    p.add_argument("--seed", type=int, default=3)
    p.add_argument("--duration", type=float, default=60.0)
    p.add_argument("--json", default=None)
    p.add_argument("--markdown", default=None, help="also write the page (docs/identification.md)")
    p.add_argument("--plot", default=None, help="copy the fit plot here (docs/img/identify.png)")
    p.add_argument(
        "--speed-minutes", type=float, default=10.0, help="rig log length of the speed measurement (0: skip)"
    )


def add_parser(sub):
    return command(
        sub,
        NAME,
        run,
        _arguments,
        help="the identification round trip, measured: docs/ident/roundtrip.json and docs/identification.md",
    )


def run(a) -> int:
    from ..ident import roundtrip

    r = roundtrip.measure(
        a.gen,
        a.build_dir,
        seed=a.seed,
        duration=a.duration,
        speed_minutes=a.speed_minutes,
        json_path=a.json,
        markdown_path=a.markdown,
        plot_path=a.plot,
        progress=say,
    )
    return 0 if roundtrip.passed(r) else 1
