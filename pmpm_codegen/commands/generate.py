"""``pmpm-codegen generate``: the model through SymPy and CasADi to the C controller, its CMake project and manifest."""

from __future__ import annotations

import math

from .. import options as opt
from .common import command, say

NAME = "generate"


def add_config_args(p) -> None:
    """--config, --board, --out, --precision (also `all`'s)."""
    p.add_argument(
        "--config", type=opt.in_file, default=None, help="TOML configuration (default: configs/default.toml)"
    )
    p.add_argument(
        "--board",
        type=opt.in_file,
        default=None,
        metavar="FILE",
        help="board file: the STM32F4 HAL's valve timers and pins, pressure ADC channels and transducer scaling, "
        "angle sensors (default: configs/boards/netduinoplus2.toml, beside the default config; "
        "docs/user-guide/firmware.md)",
    )
    p.add_argument("--out", type=opt.out_dir, default="generated", help="output folder (default: generated)")
    p.add_argument(
        "--precision",
        choices=("double", "float"),
        default="double",
        help="default precision of the C (default: double)",
    )


def add_parser(sub):
    return command(
        sub,
        NAME,
        run,
        add_config_args,
        help="regenerate the controller code from a config",
        description="Derive the model with SymPy, export it through CasADi, render the C controller and CMake "
        "project, write a manifest. Writes atomically.",
    )


def run(a) -> int:
    from ..pipeline import generate

    g = generate(config=a.config, out=a.out, precision=a.precision, progress=say, board=a.board)
    m = g.manifest
    say(
        f"wrote {g.out}  (config sha256 {m['config_sha256'][:12]}, board {m['board']['board']['name']} sha256 "
        f"{m['board']['sha256'][:12]}, precision {a.precision}, casadi {m['casadi']}, sympy {m['sympy']})"
    )
    say(f"  {'function':24s} {'ops':>6s}  {'defs':>5s}  inputs -> outputs")
    for f in m["functions"]:
        ins = ", ".join(f"{p['name']}[{p['size']}]" for p in f["inputs"])
        outs = ", ".join(f"{p['name']}[{p['size']}]" for p in f["outputs"])
        say(f"  {f['name']:24s} {f['operations']:6d}  {f['definitions']:5d}  {ins} -> {outs}")
    t = g.timings
    say(
        "  time: check+design {check_and_design:.2f} s, derive {derive:.2f} s, cse {cse:.2f} s, translate "
        "{translate:.2f} s, casadi codegen {casadi_codegen:.2f} s, render+write {render_write:.2f} s, total "
        "{total:.2f} s".format(**t)
    )
    d = m["config"]["design"]
    say(f"  gains: Kc {d['kc']}, K2 {[round(x, 2) for x in d['k2']]}, K3 {[round(x, 2) for x in d['k3']]}")
    say(f"  poles at rest: z2 {d['poles']['z2'][0]}, z3 {d['poles']['z3'][0]}, observer {d['poles']['observer']}")
    tb = d["transient_bound"]
    say(
        f"  Eq. 27 guarantee: lambda_v {tb['lambda_v']:.1f} 1/s, eps_v {tb['eps_v']:.4g} rad^2/s^3"
        f" ({100 * tb['eps_share_task']:.4g} % the task step's; V3's weights {tb['rho']} (rad/s)^2 per channel unit^2),"
        f" V3 -> {tb['V3_inf']:.4g} rad^2/s^2: |z2| <= {tb['z2_max']:.4g} rad/s, |z1| <= {tb['bound_deg']:.3g} deg"
        " after transients (while the premises hold)"
    )
    say(
        f"  a {tb['target_deg']:g} deg guarantee would need robust gains at rest of {tb['robust_gain_needed_task']:.3g}"
        f" (task) and {tb['robust_gain_needed_muscle']:.3g} (muscle) rad/s; the sampled loop allows about "
        f"{tb['sampled_loop_limit']:.3g} rad/s"
    )
    lim, env = m["config"]["limits"], m["config"]["envelope"]
    from ..sim.scenarios import allowed_amplitude, envelope_frequencies

    top = math.radians(max(abs(x) for x in env["amplitude_deg"]))
    amps = ", ".join(
        f"{f:.2g} Hz {math.degrees(allowed_amplitude(m['config'], f, top)):.3g}"
        for f in envelope_frequencies(m["config"])
    )
    say(
        f"  envelope: amplitude {env['amplitude_deg']} deg, {env['frequency_range_hz'][0]:g} - "
        f"{env['frequency_range_hz'][1]:g} Hz; reference limits rate {lim['reference_rate_max']:g} rad/s, "
        f"acceleration {lim['reference_accel_max']:g} rad/s^2, jerk {lim['reference_jerk_max']:g} rad/s^3; the "
        f"largest sine there, deg: {amps}"
    )
    for w in d["warnings"]:
        say(f"  warning: {w}")
    return 0
