"""``pmpm-codegen faults``: the fault campaign, every fault x onset x law: detection, safety, recovery."""

from __future__ import annotations

from .. import options as opt
from ..errors import InputError
from .common import command, say

NAME = "faults"


def _arguments(p) -> None:
    from ..sim.faults import DURATION_S, FALSE_ALARM_SETS, FAULTS, LAWS, ONSETS_S, TRAJECTORY_FORMS

    p.add_argument("--gen", type=opt.gen_dir, default="generated", help="generated folder (default: generated)")
    p.add_argument("--build-dir", type=opt.out_dir, default="build", help="CMake build folder (default: build)")
    p.add_argument("--plant", type=opt.in_file, default=None, help="plant config (default: configs/plant.toml)")
    p.add_argument(
        "--faults",
        type=opt.names(FAULTS, allow_all=True),
        default="all",
        help=f"comma-separated faults or 'all' ({', '.join(FAULTS)})",
    )
    p.add_argument(
        "--laws", type=opt.names(LAWS), default="arc,drc,pid", help="comma-separated laws (default: arc,drc,pid)"
    )
    p.add_argument(
        "--trajectories",
        type=opt.names(None),
        default="sine",
        help=f"comma-separated references the faults are injected on: {TRAJECTORY_FORMS} (default: sine, the "
        "paper's, period 20 s)",
    )
    p.add_argument(
        "--onsets",
        type=opt.real_list(0.0, opt.DURATION_MAX_S),
        default=None,
        help="comma-separated onsets, s (default: each trajectory's: on the sine "
        + ",".join(f"{o:g}" for o in ONSETS_S)
        + "; on sine@F its four quarter phases one period after the fade-in; on fast-step its start, the middle "
        "and end of its rise and 0.5 s after; on the multisine 1, 2, 3, 4 s)",
    )
    p.add_argument(
        "--duration", type=opt.duration, default=DURATION_S, help=f"fault duration, s (default: {DURATION_S:g})"
    )
    p.add_argument(
        "--draws",
        type=opt.count(0, 100_000),
        default=100,
        help="Monte Carlo draws for the false-alarm check (default: 100)",
    )
    p.add_argument(
        "--false-alarm-trajectories",
        choices=FALSE_ALARM_SETS,
        default="envelope",
        help="the false-alarm check's fault-free runs: the envelope's 13 trajectories (default), two fast "
        "ones (the top frequency's sine, the multisine) or the paper's step and sine",
    )
    p.add_argument("--no-stressors", action="store_true", help="the false-alarm check on the draws only")
    p.add_argument(
        "--quick",
        action="store_true",
        help="the CI version: ARC and PID, each trajectory's first onset (3 s on the sine), 5 draws of the two "
        "fast trajectories, no stressor",
    )
    p.add_argument("--workers", type=opt.count(1, 256), default=2, help="local Dask workers (default: 2)")
    p.add_argument(
        "--scheduler",
        type=opt.scheduler,
        default=None,
        help="address of a running Dask scheduler (default: a local cluster)",
    )
    p.add_argument("--json", type=opt.out_file(".json"), default=None, help="write the results as JSON")


def add_parser(sub):
    return command(
        sub,
        NAME,
        run,
        _arguments,
        help="fault campaign: every fault x onset x law, detection, safety, recovery",
        description="Inject each fault (angle sensor frozen, drifting, dropping out; pressure sensor stuck "
        "or offset; a valve stuck open or closed; supply lost; a leak; a reference beyond the workspace; a "
        "controller reset) at each onset into the closed loop of the generated C controller (ARC, DRC, PID) "
        "on the simulated rig; report per run whether and when it was detected, whether the outcome was safe "
        "and whether the loop recovered after the fault cleared; and count false alarms in fault-free runs over "
        "the working envelope (the paper's step and sine, the sweep's sines, fast-step, multisine, chirp) on "
        "Monte Carlo draws and every robustness stressor. Exit 1 when a run is unsafe or a false alarm occurs.",
    )


def workload(a) -> dict:
    """The campaign's workload (keywords of sim.faults.campaign) from the options, each already checked by its
    type: refused when a run would not fit (an onset plus the fault beyond what one run holds); ``--quick``
    narrowed to the CI version."""
    from ..manifest import Manifest
    from ..sim.faults import AFTER_S, check_trajectory

    faults, laws = tuple(a.faults), tuple(a.laws)
    onsets = tuple(a.onsets) if a.onsets is not None else None
    si = Manifest.load(a.gen).si
    for name in a.trajectories:
        try:
            check_trajectory(name, si)
        except ValueError as e:
            raise InputError(f"--trajectories: {e}") from None
    for o in onsets or ():
        if o + a.duration + AFTER_S > opt.DURATION_MAX_S:
            raise InputError(
                f"--onsets: {o:g} s + --duration {a.duration:g} s + {AFTER_S:g} s after it exceeds the "
                f"longest run, {opt.DURATION_MAX_S:g} s"
            )
    stress, which = not a.no_stressors, a.false_alarm_trajectories
    n_onsets = None
    if a.quick:
        laws, n_onsets, draws = tuple(law for law in laws if law in ("arc", "pid")) or ("arc",), 1, min(a.draws, 5)
        stress, which = False, "fast"
    else:
        draws = a.draws
    return {
        "faults": faults,
        "laws": laws,
        "trajectories": tuple(a.trajectories),
        "onsets": onsets,
        "n_onsets": n_onsets,
        "n_draws": draws,
        "duration": a.duration,
        "false_alarm_trajectories": which,
        "false_alarm_stressors": stress,
    }


def run(a) -> int:
    from ..sim import faults

    opts = workload(a)
    r = faults.campaign(
        a.gen,
        a.build_dir,
        plant_path=a.plant,
        workers=a.workers,
        scheduler=a.scheduler,
        json_path=a.json,
        progress=say,
        **opts,
    )
    for line in faults.summary_lines(r):
        say(line)
    return 0 if r["unsafe"] == 0 and r["false_alarms"] == 0 else 1
