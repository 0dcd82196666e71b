"""Command line: ``pmpm-codegen <command>`` (also ``python -m pmpm_codegen``).

Exit status: 0 success, 1 a check failed or a tool failed, 2 bad input (config or arguments).
Input errors print one line naming the field and the reason, never a traceback.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

from . import options as opt
from .errors import ConfigError, InputError, UserError

JSON = opt.out_file(".json")
PLOT = opt.out_file(".png", ".pdf", ".svg")
LAWS = ("arc", "drc", "pid")


def _say(msg: str) -> None:
    print(msg, flush=True)


# --- commands ---------------------------------------------------------------------------------


def cmd_generate(a) -> int:
    from .pipeline import generate

    g = generate(a.config, a.out, a.precision, progress=_say)
    m = g.manifest
    _say(
        f"wrote {g.out}  (config sha256 {m['config_sha256'][:12]}, precision {a.precision}, casadi {m['casadi']}, sympy {m['sympy']})"
    )
    _say(f"  {'function':24s} {'ops':>6s}  {'defs':>5s}  inputs -> outputs")
    for f in m["functions"]:
        ins = ", ".join(f"{p['name']}[{p['size']}]" for p in f["inputs"])
        outs = ", ".join(f"{p['name']}[{p['size']}]" for p in f["outputs"])
        _say(f"  {f['name']:24s} {f['operations']:6d}  {f['definitions']:5d}  {ins} -> {outs}")
    t = g.timings
    _say(
        "  time: check+design {check_and_design:.2f} s, derive {derive:.2f} s, cse {cse:.2f} s, translate {translate:.2f} s,"
        " casadi codegen {casadi_codegen:.2f} s, render+write {render_write:.2f} s, total {total:.2f} s".format(**t)
    )
    d = m["config"]["design"]
    _say(f"  gains: Kc {d['kc']}, K2 {[round(x, 2) for x in d['k2']]}, K3 {[round(x, 2) for x in d['k3']]}")
    _say(f"  poles at rest: z2 {d['poles']['z2'][0]}, z3 {d['poles']['z3'][0]}, observer {d['poles']['observer']}")
    tb = d["transient_bound"]
    _say(
        f"  Eq. 27 guarantee: lambda_v {tb['lambda_v']:.1f} 1/s, eps_v {tb['eps_v']:.4g} rad^2/s^3"
        f" ({100 * tb['eps_share_task']:.4g} % the task step's; V3's weights {tb['rho']} (rad/s)^2 per channel unit^2),"
        f" V3 -> {tb['V3_inf']:.4g} rad^2/s^2: |z2| <= {tb['z2_max']:.4g} rad/s, |z1| <= {tb['bound_deg']:.3g} deg after"
        " transients (while the premises hold)"
    )
    _say(
        f"  a {tb['target_deg']:g} deg guarantee would need robust gains at rest of {tb['robust_gain_needed_task']:.3g} (task) and"
        f" {tb['robust_gain_needed_muscle']:.3g} (muscle) rad/s; the sampled loop allows about {tb['sampled_loop_limit']:.3g} rad/s"
    )
    lim, env = m["config"]["limits"], m["config"]["envelope"]
    from .sim.scenarios import allowed_amplitude, envelope_frequencies

    top = math.radians(max(abs(x) for x in env["amplitude_deg"]))
    amps = ", ".join(
        f"{f:.2g} Hz {math.degrees(allowed_amplitude(m['config'], f, top)):.3g}"
        for f in envelope_frequencies(m["config"])
    )
    _say(
        f"  envelope: amplitude {env['amplitude_deg']} deg, {env['frequency_range_hz'][0]:g} - {env['frequency_range_hz'][1]:g} Hz;"
        f" reference limits rate {lim['reference_rate_max']:g} rad/s, acceleration {lim['reference_accel_max']:g} rad/s^2,"
        f" jerk {lim['reference_jerk_max']:g} rad/s^3; the largest sine there, deg: {amps}"
    )
    for w in d["warnings"]:
        _say(f"  warning: {w}")
    return 0


def cmd_build(a) -> int:
    from .build import build

    build(Path(a.gen), Path(a.build_dir), run_tests=not a.no_ctest, progress=_say)
    return 0


def cmd_check(a) -> int:
    from .check import run_check

    ok = run_check(Path(a.gen), Path(a.build_dir), n=a.n, seed=a.seed, progress=_say, json_path=a.json)
    return 0 if ok else 1


def cmd_all(a) -> int:
    for step in (cmd_generate, cmd_build, cmd_check):
        if step is cmd_build or step is cmd_check:
            a.gen = a.out
        rc = step(a)
        if rc:
            return rc
    return 0


def _scenario_of(a):
    import json

    from .sim.references import from_options

    si = json.loads((Path(a.gen) / "manifest.json").read_text())["config"]
    return from_options(a, si, _say)


def cmd_simulate(a) -> int:
    from .sim.experiments import simulate

    sc = _scenario_of(a)
    simulate(
        a.gen,
        a.build_dir,
        sc,
        a.controller,
        a.plant,
        a.json,
        a.plot,
        a.period,
        a.precision,
        progress=_say,
        log_path=a.log,
    )
    return 0


def cmd_sweep(a) -> int:
    from .sim.sweep import sweep

    f = tuple(sorted(set(a.frequencies))) if a.frequencies else None
    sweep(
        a.gen,
        a.build_dir,
        f,
        tuple(a.controllers),
        a.plant,
        a.draws,
        a.seed,
        a.workers,
        a.scheduler,
        a.json,
        a.plot,
        progress=_say,
    )
    return 0


def cmd_montecarlo(a) -> int:
    from .sim.experiments import montecarlo

    montecarlo(
        a.gen,
        a.build_dir,
        a.n,
        tuple(a.scenarios),
        tuple(a.controllers),
        a.plant,
        a.seed,
        a.workers,
        a.json,
        progress=_say,
        scheduler=a.scheduler,
    )
    return 0


def cmd_tune(a) -> int:
    from .sim.campaign import StressorError, tune

    stressors = _stressors(a)
    try:
        r = tune(
            a.gen,
            a.build_dir,
            a.controller,
            a.budget,
            a.seed,
            a.scheduler,
            a.workers,
            a.draws,
            a.plant,
            a.json,
            a.write_config,
            a.config,
            stressors,
            a.max_cu,
            progress=_say,
        )
    except StressorError as e:
        raise ConfigError("--stressors", str(e)) from None
    return 0 if r["best"]["feasible"] or not a.require_feasible else 1


def _tune_results(items) -> dict:
    """--design LAW=TUNE.json options: {law: tune result}; InputError naming the option when bad (a file that is
    not a `tune --json` result, or one of another law)."""
    import json

    from .sim.campaign import LAWS

    designs = {}
    for item in items:
        law, _, path = item.partition("=")
        if law not in LAWS or not path:
            raise InputError(f"--design: expected LAW=TUNE.json with LAW in {', '.join(LAWS)}, got {item!r}")
        try:
            r = json.loads(Path(path).read_text())
            r["best"]["design_fields"]
            tuned_for, values = r["controller"], r["best"]["design"]
        except (OSError, ValueError, KeyError, TypeError) as e:
            raise InputError(f"--design: {path}: not a `tune --json` result ({type(e).__name__}: {e})") from None
        missing = [v.name for v in LAWS[law] if v.name not in values]
        if tuned_for != law or missing:
            raise InputError(
                f"--design: {item}: {path} is a design of the {str(tuned_for).upper()}, not the {law.upper()}"
                + (f" (it lacks {', '.join(missing)})" if missing else "")
            )
        if law in designs:
            raise InputError(f"--design: {law} is given twice")
        designs[law] = r
    return designs


def cmd_robustness(a) -> int:
    from .sim.campaign import robustness

    robustness(
        a.gen,
        a.build_dir,
        _tune_results(a.designs),
        a.plant,
        a.draws,
        a.seed,
        a.workers,
        a.scheduler,
        a.json,
        progress=_say,
    )
    return 0


def cmd_sensitivity(a) -> int:
    from .sim.campaign import sensitivity

    factors = tuple(a.factors)
    from .sim.campaign import StressorError

    stressors = _stressors(a)
    try:
        sensitivity(
            a.gen,
            a.build_dir,
            _tune_results(a.designs),
            factors,
            a.draws,
            a.workers,
            a.scheduler,
            a.json,
            stressors,
            progress=_say,
        )
    except StressorError as e:
        raise ConfigError("--stressors", str(e)) from None
    return 0


def cmd_firmware(a) -> int:
    from .firmware import run_firmware

    report = run_firmware(
        Path(a.gen),
        Path(a.build_dir),
        Path(a.host_build_dir) if a.host_build_dir else None,
        json_path=a.json,
        progress=_say,
        board=a.board,
    )
    return 0 if report["ok"] else 1


def cmd_bench(a) -> int:
    from .bench import run_bench

    run_bench(a.gen, a.build_dir, a.n, a.json, a.markdown, firmware=not a.no_firmware, progress=_say)
    return 0


def _add_dask(p) -> None:
    p.add_argument(
        "--scheduler",
        type=opt.scheduler,
        default=None,
        help="address of a running Dask scheduler (default: a local cluster)",
    )
    p.add_argument(
        "--workers", type=opt.count(1, 256), default=2, help="local Dask workers (default: 2, the machine's cores)"
    )


def _add_plant_set(p) -> None:
    """The campaign's plant set: Monte Carlo draws and stressors beside the nominal and default plants."""
    from .sim.campaign import STRESSORS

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


def _stressors(a):
    return a.stressors


def _add_designs(p) -> None:
    p.add_argument(
        "--design",
        dest="designs",
        action="append",
        required=True,
        metavar="LAW=TUNE.json",
        help="a law and its tune --json result; repeat for each law",
    )


def _add_gen_build(p) -> None:
    p.add_argument("--gen", type=opt.gen_dir, default="generated", help="generated folder (default: generated)")
    p.add_argument("--build-dir", type=opt.out_dir, default="build", help="CMake build folder (default: build)")


def parser() -> opt.Parser:
    ap = opt.Parser(
        prog="pmpm-codegen",
        description="Generate, build and verify the adaptive robust controller of a pneumatic-muscle parallel manipulator.",
    )
    sub = ap.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True

    def gen_args(p):
        p.add_argument(
            "--config", type=opt.in_file, default=None, help="TOML configuration (default: configs/default.toml)"
        )
        p.add_argument("--out", type=opt.out_dir, default="generated", help="output folder (default: generated)")
        p.add_argument(
            "--precision",
            choices=("double", "float"),
            default="double",
            help="default precision of the C (default: double)",
        )

    p = sub.add_parser(
        "generate",
        help="regenerate the controller code from a config",
        description="Derive the model with SymPy, export it through CasADi, render the C controller and CMake project, write a manifest. Writes atomically.",
    )
    gen_args(p)
    p.set_defaults(fn=cmd_generate)

    p = sub.add_parser(
        "build",
        help="configure and build the generated CMake project (host), run its ctest",
        description="Configure and build the generated CMake project for the host: static and shared libraries (double and float) and the ctest unit test, which it runs.",
    )
    _add_gen_build(p)
    p.add_argument("--no-ctest", action="store_true", help="do not run ctest after building")
    p.set_defaults(fn=cmd_build)

    p = sub.add_parser(
        "check",
        help="numeric equivalence of the built C against the numpy reference",
        description="Evaluate every exported function of the built C (double) and the numpy reference at random states over the workspace, and the float build against the double; print the worst errors per function; exit 1 when a tolerance is missed.",
    )
    _add_gen_build(p)
    p.add_argument("--n", type=opt.count(1, 10**6), default=1000, help="random states per function (default: 1000)")
    p.add_argument("--seed", type=opt.seed, default=1, help="random seed (default: 1)")
    p.add_argument("--json", type=JSON, default=None, help="also write the results as JSON to this file")
    p.set_defaults(fn=cmd_check)

    p = sub.add_parser(
        "all",
        help="generate, build and check in one go",
        description="generate, then build, then check, with the options of each.",
    )
    gen_args(p)
    p.add_argument("--build-dir", type=opt.out_dir, default="build", help="CMake build folder (default: build)")
    p.add_argument("--no-ctest", action="store_true", help="do not run ctest after building")
    p.add_argument("--n", type=opt.count(1, 10**6), default=1000, help="random states per function (default: 1000)")
    p.add_argument("--seed", type=opt.seed, default=1, help="random seed (default: 1)")
    p.add_argument("--json", type=JSON, default=None, help="also write the check results as JSON")
    p.set_defaults(fn=cmd_all)
    from .firmware.tools import BOARDS
    from .sim.scenarios import FAST_NAMES
    from .sim.scenarios import NAMES as SCENARIOS

    p = sub.add_parser(
        "simulate",
        help="closed-loop run of the generated C controller on the simulated rig",
        description="Run one experiment (the paper's smooth step, sinusoid, transducer dither, or a torque disturbance) with the generated C controller (ARC, DRC or PID) in the loop on the generated C plant of configs/plant.toml; print the indexes, optionally write JSON and a PNG.",
    )
    _add_gen_build(p)
    opt.add_reference_arguments(
        p,
        SCENARIOS + FAST_NAMES,
        "period of the sine scenario, s (default: 20; the shortest the envelope allows at its amplitude)",
    )
    p.add_argument("--controller", choices=("arc", "drc", "pid"), default="arc", help="control law (default: arc)")
    p.add_argument("--plant", type=opt.in_file, default=None, help="plant TOML (default: configs/plant.toml)")
    p.add_argument(
        "--precision",
        choices=("double", "float"),
        default="double",
        help="controller build in the loop (default: double)",
    )
    p.add_argument("--json", type=JSON, default=None, help="write the results as JSON")
    p.add_argument("--plot", type=PLOT, default=None, help="write a picture of the run (.png, .pdf or .svg)")
    p.add_argument(
        "--log",
        type=opt.out_file(".csv"),
        default=None,
        help="write the run as a rig log (CSV, the board's telemetry; see `identify`)",
    )
    p.set_defaults(fn=cmd_simulate)

    p = sub.add_parser(
        "sweep",
        help="the sine at frequencies over the envelope: L2[e], e_M, gain, phase, held samples per law",
        description="The paper's sinusoid at different frequencies (default: the config's [envelope], 8 from "
        "0.05 to 2 Hz): each sine in the envelope's direction (the paper's (6, -4) deg) at the largest "
        "amplitude the envelope allows there, faded in from "
        "rest, for each law (generated designs): L2[e] and e_M per axis, the closed-loop gain and phase from "
        "y_d to theta at that frequency (first harmonic), the samples the fault hold closed the valves; on the "
        "default plant and the 95th percentile over Monte Carlo draws.",
    )
    _add_gen_build(p)
    p.add_argument(
        "--frequencies",
        type=opt.real_list(0.0, 10.0),
        default=None,
        help="comma-separated frequencies, Hz (default: envelope.sweep_points log-spaced over "
        "envelope.frequency_range_hz, 8 from 0.05 to 2)",
    )
    p.add_argument(
        "--controllers", type=opt.names(LAWS), default="arc,drc,pid", help="comma-separated laws (default: arc,drc,pid)"
    )
    p.add_argument(
        "--draws",
        type=opt.count(0, 10_000),
        default=20,
        help="Monte Carlo plants for the 95th percentile (default: 20)",
    )
    p.add_argument("--seed", type=opt.seed, default=1, help="seed of the draws and the sensor noise (default: 1)")
    p.add_argument("--plant", type=opt.in_file, default=None, help="plant TOML (default: configs/plant.toml)")
    _add_dask(p)
    p.add_argument("--json", type=JSON, default=None, help="write the sweep as JSON")
    p.add_argument(
        "--plot", type=PLOT, default=None, help="draw L2[e] against frequency per law (log-log), the gain and the phase"
    )
    p.set_defaults(fn=cmd_sweep)

    p = sub.add_parser(
        "montecarlo",
        help="the scenarios over randomly drawn true parameters, percentiles of every index",
        description="Draw N true parameter sets from the [montecarlo] ranges of the plant config, run the scenarios on both cores, and report the 5th, 50th and 95th percentiles of every index.",
    )
    _add_gen_build(p)
    p.add_argument("--n", type=opt.count(1, 100_000), default=20, help="parameter draws (default: 20)")
    p.add_argument(
        "--scenarios",
        type=opt.names(SCENARIOS),
        default="step,sine",
        help="comma-separated scenarios (default: step,sine)",
    )
    p.add_argument(
        "--controllers", type=opt.names(LAWS), default="arc", help="comma-separated controllers (default: arc)"
    )
    p.add_argument("--plant", type=opt.in_file, default=None, help="plant TOML (default: configs/plant.toml)")
    p.add_argument("--seed", type=opt.seed, default=1, help="random seed (default: 1)")
    _add_dask(p)
    p.add_argument("--json", type=JSON, default=None, help="write the percentiles as JSON")
    p.set_defaults(fn=cmd_montecarlo)
    p = sub.add_parser(
        "tune",
        help="the fair design campaign: CMA-ES over a law's design on the common plant set",
        description="Search the design variables of one law (ARC: bandwidths, observer bandwidth, adaptation "
        "rates, eps scales, pressure filter; DRC: the same without adaptation; PID: gains, observer bandwidth, "
        "pressure filter) with CMA-ES, the same budget, plant set (nominal frictionless model, default plant, "
        "Monte Carlo draws, stressors), trajectories over the config's [envelope] (the paper's step and sine, a "
        "1 Hz sine, a fast step, a 0.25 - 2 Hz multisine; fault detector on), hard constraints (|e| < 0.5 deg on "
        "the slow two and inside the workspace on the fast ones, no false alarm, dither recovery held 1 s, no "
        "rejected sample, optionally c[u] on the default plant) and cost (worst case over the plants of the "
        "geometric mean over the trajectories of L2[e]) for every law. Runs on Dask.",
    )
    _add_gen_build(p)
    p.add_argument("--controller", choices=("arc", "drc", "pid"), default="arc", help="law to tune (default: arc)")
    p.add_argument(
        "--budget",
        type=opt.count(1, 100_000),
        default=200,
        help="design evaluations, each on the whole plant set (default: 200)",
    )
    p.add_argument("--seed", type=opt.seed, default=1, help="optimiser seed (default: 1)")
    _add_plant_set(p)
    p.add_argument("--plant", type=opt.in_file, default=None, help="plant TOML (default: configs/plant.toml)")
    p.add_argument(
        "--config",
        type=opt.in_file,
        default=None,
        help="config that --write-config copies (default: configs/default.toml)",
    )
    _add_dask(p)
    p.add_argument("--json", type=JSON, default=None, help="write the campaign result as JSON")
    p.add_argument(
        "--write-config",
        type=opt.out_file(".toml"),
        default=None,
        help="write a copy of the config with the tuned design",
    )
    p.add_argument(
        "--max-cu",
        type=opt.real(0.0),
        default=None,
        help="also require c[u] <= this on the default plant's step and sine (duty chatter)",
    )
    p.add_argument("--require-feasible", action="store_true", help="exit 1 when no design met every constraint")
    p.set_defaults(fn=cmd_tune)

    p = sub.add_parser(
        "robustness",
        help="the robustness matrix: tuned designs on every stressor and Monte Carlo draws",
        description="Run each law's tuned design (from `tune --json`) on the default plant, the nominal "
        "frictionless model, each stressor alone and N Monte Carlo draws; write the matrix as JSON.",
    )
    _add_gen_build(p)
    _add_designs(p)
    p.add_argument("--draws", type=opt.count(0, 100_000), default=20, help="Monte Carlo draws (default: 20)")
    p.add_argument("--seed", type=opt.seed, default=11, help="seed of the draws (default: 11)")
    p.add_argument("--plant", type=opt.in_file, default=None, help="plant TOML (default: configs/plant.toml)")
    _add_dask(p)
    p.add_argument("--json", type=JSON, default=None, help="write the matrix as JSON")
    p.set_defaults(fn=cmd_robustness)

    p = sub.add_parser(
        "sensitivity",
        help="one design variable at a time around the tuned designs: what limits each law",
        description="Multiply each design variable of each law's tuned design (from `tune --json`) by each "
        "factor, one at a time, and evaluate it on the campaign's plant set without early stops: the cost, "
        "feasibility, worst plant and the plants that break a constraint.",
    )
    _add_gen_build(p)
    _add_designs(p)
    p.add_argument(
        "--factors",
        type=opt.real_list(0.0, 100.0),
        default="0.67,1.5",
        help="comma-separated factors (default: 0.67,1.5)",
    )
    _add_plant_set(p)
    _add_dask(p)
    p.add_argument("--json", type=JSON, default=None, help="write the table as JSON")
    p.set_defaults(fn=cmd_sensitivity)

    p = sub.add_parser(
        "firmware",
        help="build for the Cortex-M4F, run under QEMU, compare with the host and measure",
        description="Cross-build the generated controller and firmware (cmake/arm-none-eabi-cortex-m4f.cmake), "
        "record a closed-loop input sequence on the host, replay it on QEMU's mps2-an386 (Cortex-M4), compare "
        "the commands with the host double build, and report flash, static RAM, worst-case stack, "
        "instructions per control step (QEMU instruction counting) and any soft-double or double-libm "
        "symbol. --board netduinoplus2 replays the same inputs over the serial link into the STM32F405 "
        "image (QEMU netduinoplus2) and measures that image. Exit 1 when the comparison fails or the "
        "toolchain is missing. Needs gcc-arm-none-eabi, libnewlib-arm-none-eabi and qemu-system-arm.",
    )
    p.add_argument("--gen", type=opt.gen_dir, default="generated", help="generated folder (default: generated)")
    p.add_argument(
        "--board",
        choices=BOARDS,
        default="mps2-an386",
        help="emulated board: mps2-an386 (replay by semihosting, default) or netduinoplus2 (STM32F405, replay "
        "over the serial link)",
    )
    p.add_argument(
        "--build-dir",
        type=opt.out_dir,
        default="build-firmware",
        help="firmware build folder (default: build-firmware)",
    )
    p.add_argument(
        "--host-build-dir",
        type=opt.out_dir,
        default=None,
        help="host build for the comparison (default: BUILD_DIR/host)",
    )
    p.add_argument("--json", type=JSON, default=None, help="also write the report as JSON to this file")
    p.set_defaults(fn=cmd_firmware)

    p = sub.add_parser(
        "bench",
        help="measured speed against numpy, CasADi's VM and lambdify; ops; stage times",
        description="Time one controller step of the generated C (double, float) against the numpy reference, CasADi's virtual machine and SymPy lambdify through the same Python call path, the whole step against the bare generated code in a C loop, operation counts against lambdify and CasADi AD, generation time by stage, the simulator's real-time factor and (when the toolchain is installed) firmware instructions per step. All in one run, side by side.",
    )
    _add_gen_build(p)
    p.add_argument(
        "--n", type=opt.count(100, 10**8), default=20000, help="calls per timing of the C step (default: 20000)"
    )
    p.add_argument("--no-firmware", action="store_true", help="skip the QEMU firmware run")
    p.add_argument("--json", type=JSON, default=None, help="write the figures as JSON")
    p.add_argument(
        "--markdown", type=opt.out_file(".md"), default=None, help="write them as a Markdown page (BENCHMARKS.md)"
    )
    p.set_defaults(fn=cmd_bench)

    from .fmu import add_parser as add_fmu_parser
    from .ident.commands import add_parsers as add_ident_parsers
    from .link.pil import add_parser as add_pil_parser
    from .sim.faults import add_parser as add_faults_parser

    add_ident_parsers(sub)
    add_fmu_parser(sub)
    add_faults_parser(sub)
    add_pil_parser(sub)
    return ap


def main(argv: list[str] | None = None) -> int:
    from .link.transport import LinkError

    try:
        args = parser().parse_args(argv)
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
