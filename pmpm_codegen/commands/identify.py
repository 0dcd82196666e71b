"""``pmpm-codegen identify``: the model's parameters fitted to rig logs, written as a config."""

from __future__ import annotations

from .. import options as opt
from ..errors import InputError
from .common import command, say

NAME = "identify"


def _arguments(p) -> None:
    p.add_argument("--static", type=opt.in_file, default=None, help="static muscle test log (CSV)")
    p.add_argument("--flow", type=opt.in_file, default=None, help="valve flow test log (CSV)")
    p.add_argument("--rig", type=opt.in_file, default=None, help="rig log (CSV)")
    p.add_argument("--config", type=opt.in_file, default=None, help="base config (default configs/default.toml)")
    p.add_argument("--out", type=opt.out_file(".toml"), required=True, help="the config to write (TOML)")
    p.add_argument("--json", type=opt.out_file(".json"), default=None, help="also write the report as JSON")
    p.add_argument(
        "--plot", type=opt.out_file(".png", ".pdf", ".svg"), default=None, help="plot of data against fit (PNG)"
    )
    p.add_argument(
        "--margin", type=opt.real(0.0, 10.0), default=0.25, help="relative margin of the proposed bounds (default 0.25)"
    )
    p.add_argument(
        "--friction-speed",
        type=opt.real(0.0, 1.0, unit="m/s"),
        default=5e-3,
        help="v_s of the friction's tanh, m/s (default 5e-3, E)",
    )
    p.add_argument(
        "--hysteresis-length", type=opt.real(0.0, 1.0, unit="m"), default=1e-3, help="Dahl delta_h, m (default 1e-3, E)"
    )


def add_parser(sub):
    return command(
        sub,
        NAME,
        run,
        _arguments,
        help="fit the model's parameters to rig logs and write a config",
        description="Least squares on the regressors exported from the SymPy model: the muscle force map "
        "(Eq. 2) from a static test, the valve area (Eq. 3; and ISO 6358 C, b) from a flow test, inertia, "
        "damping, friction, hysteresis, gravity and d_pn (Eq. 1) from a rig log; 95 %% intervals; combinations "
        "the log cannot separate are named and fixed; projection and disturbance bounds proposed; the config "
        "written passes generate's checks and says per value that it was identified and from which log.",
    )


def run(a) -> int:
    from ..ident.workflow import identify

    if not (a.static or a.flow or a.rig):
        raise InputError("identify: nothing to fit: give at least one of --static, --flow, --rig")
    identify(
        static=a.static,
        flow=a.flow,
        rig=a.rig,
        config=a.config,
        out=a.out,
        json_path=a.json,
        plot_path=a.plot,
        margin=a.margin,
        v_s=a.friction_speed,
        delta_h=a.hysteresis_length,
        progress=say,
    )
    return 0
