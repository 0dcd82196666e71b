"""The FMI cross-check layout (modelica/fmi-cross-check, FMI-CROSS-CHECK-RULES.md) of the three FMUs, with
reference results computed by the generated C itself (the CMake build's libpmpm_double.so), not by an importer:

    DIR/fmus/2.0/cs/linux64/pmpm-codegen/<version>/<model>/
        <model>.fmu         the FMU (zip entries dated 1980-01-01: the same sources give the same bytes)
        <model>_in.csv      every input of the FMU, one row per sample (held over the step)
        <model>_ref.csv     time, then every output, at StartTime, StartTime + StepSize, ..., StopTime
        <model>_ref.opt     StartTime, StopTime, StepSize, RelTol
        README.md           what the run is and where its reference comes from

One closed-loop experiment feeds all three (the firmware's reference program, the plant's sensor errors, a
torque step): the closed loop's reference is pmpm_sim_run (the simulator's C loop); the controller's inputs are
the readings and reference of that run, its reference pmpm_ctrl_step called directly; the plant's inputs are the
duties the loop applied and the torque, its reference pmpm_plant_period called directly.
"""

from __future__ import annotations

import math
import os
import tempfile
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from .. import __version__ as _version
from ..bindings import Library
from ..build import ensure_built
from ..errors import InputError, UserError
from ..export.render import reference_program
from ..sim.runner import MODES
from ..sim.runner import inputs as sim_inputs
from ..sim.scenarios import Scenario
from .build import _load, build_fmu
from .kinds import DESCRIPTIONS, IDENTIFIERS, KINDS
from .variables import Var, variables

XC_TOOL = "pmpm-codegen"
XC_PLATFORM = "linux64"
#: simulated time of every cross-check run, s: the reference program's step (0.2 s to 1.7 s), then the torque step
XC_STOP_TIME = 3.0
#: the comparison's relative tolerance (of each signal's largest magnitude); the FMUs and the reference
#: compile the same C, so the expected difference is none: 1e-6 leaves ~1e-7 rad on the angles, ~0.3 Pa
#: on the pressures, 1e-6 on the duties (the sensors resolve 9.6e-5 rad and 244 Pa)
XC_REL_TOL = 1e-6
#: the torque step d_p of the cross-check experiment (N m, roll, pitch, yaw) and its time (s)
XC_DISTURBANCE = (1.0, -0.5, 0.0)
XC_DISTURBANCE_TIME = 2.0


def cross_check_dir(root) -> Path:
    """The folder of the exported FMUs in a cross-check repository: fmus/2.0/cs/linux64/<tool>/<version>."""
    return Path(root) / "fmus" / "2.0" / "cs" / XC_PLATFORM / XC_TOOL / _version


@dataclass
class CrossCheckCase:
    """One FMU's cross-check run: the input and reference tables, columns in the FMU's variable order."""

    kind: str
    model: str
    step_size: float
    stop_time: float
    inputs: list[Var]
    outputs: list[Var]
    in_table: object  # (n + 1, len(inputs)) numpy array, row k at t = k step_size
    ref_table: object  # (n + 1, len(outputs))
    reference: str  # where the reference comes from (README.md)


def _fmt(v: Var, x) -> str:
    """A CSV number: shortest round-trip literal for a Real, an integer literal for an Integer."""
    if v.type == "Integer":
        return str(int(x))
    x = float(x)
    if not math.isfinite(x):
        raise AssertionError(f"{v.name} = {x}: a cross-check CSV holds finite numbers only")
    return repr(x)


def _csv(time, vs: list[Var], table) -> str:
    """The cross-check CSV rules: comma separated, quoted names on line 1 (time first), unquoted
    numbers from line 2, no trailing separator, no units or comments."""
    lines = [",".join(f'"{n}"' for n in ["time"] + [v.name for v in vs])]
    for t, row in zip(time, table):
        lines.append(",".join([repr(float(t))] + [_fmt(v, x) for v, x in zip(vs, row)]))
    return "\n".join(lines) + "\n"


def _time(case: CrossCheckCase):
    import numpy as np

    n = len(case.ref_table) - 1
    return np.round(np.arange(n + 1) * case.step_size, 12)


def cross_check_texts(case: CrossCheckCase) -> dict[str, str]:
    """The text files of one model folder (file name -> content); no dates, fixed number formats."""
    t = _time(case)
    files = {f"{case.model}_ref.csv": _csv(t, case.outputs, case.ref_table)}
    if case.inputs:
        files[f"{case.model}_in.csv"] = _csv(t, case.inputs, case.in_table)
    files[f"{case.model}_ref.opt"] = (
        f"StartTime, {0.0!r}\nStopTime, {case.stop_time!r}\nStepSize, {case.step_size!r}\nRelTol, {XC_REL_TOL!r}\n"
    )
    files["README.md"] = (
        f"# {case.model}\n\n{DESCRIPTIONS[case.kind]}.\n\n"
        f"FMI 2.0 co-simulation, exported by pmpm-codegen {_version} (`pmpm-codegen fmu --cross-check`). Every "
        f"parameter keeps its start value. The FMU advances by whole samples of {case.step_size!r} s: simulate with "
        f"StepSize as the communication step; the inputs of `{case.model}_in.csv` are sampled values, held over "
        f"each step (row k is applied over [t_k, t_k+1]).\n\n"
        f"Reference (`{case.model}_ref.csv`): {case.reference}. A result matches it when every Real output is within "
        f"RelTol times the output's largest magnitude of the reference at every communication point and every "
        f"Integer output is equal.\n"
    )
    return files


def cross_check_cases(manifest: dict, plant_cfg, lib, stop_time: float = XC_STOP_TIME) -> dict[str, CrossCheckCase]:
    """The three cross-check runs of one experiment, the references computed by the generated C of
    ``lib`` (a :class:`pmpm_codegen.bindings.Library` of the double build):

    - closed-loop: pmpm_sim_run (the simulator's C loop) with the FMU's start values: ARC, the plant of
      the plant config, the firmware's reference program (pmpm_traj_eval at t_k = k Ts, as the FMU with
      reference_source = 1), the plant config's sensor offsets and noise (drawn as the simulator does,
      sim.runner.inputs, seeded) and a torque step;
    - controller: the readings (quantised, yaw 0) and the reference of that run as inputs,
      pmpm_ctrl_step called on them;
    - plant: the duties the loop applied (computed one sample before) and the torque as inputs,
      pmpm_plant_period called on them.

    Row k of a reference is what the FMU shows at t_k: the plant after k periods, the duties, status,
    readings and reference of sample k - 1 (zero at t_0)."""
    import numpy as np

    si = manifest["config"]
    if "shutoff" in si:  # its plant reference does not feed the plant FMU's supply_cut input
        raise InputError(
            "the cross-check's references cover a config without a supply shut-off valve ([shutoff]); the FMUs of one "
            "with it are checked against the simulator in tests/test_shutoff.py"
        )
    nq = si["derived"]["n_q"]
    Ts = si["control"]["sample_time"]
    ffi, c = lib.ffi, lib.lib
    n = int(round(stop_time / Ts))
    if n < 2 or abs(n * Ts - stop_time) > 1e-9 * stop_time:
        raise InputError(f"cross-check stop time {stop_time} s: expected a whole number (>= 2) of samples of {Ts} s")
    m = n + 1  # samples run: the last one only to log the plant at t_n

    # the reference program, evaluated by the generated C at t_k = 0.0 + k Ts (the closed-loop FMU's clock)
    prog = reference_program(si)
    if prog["kind"] != "smooth_step":
        raise AssertionError(f"reference program of kind {prog['kind']}: only smooth_step is replayed")
    traj = ffi.new("pmpm_traj_t *")
    traj.kind = c.PMPM_TRAJ_SMOOTH_STEP
    for i in range(nq):
        traj.start[i], traj.goal[i] = prog["start"][i], prog["goal"][i]
        traj.amplitude[i], traj.phase[i] = prog["amplitude"][i], prog["phase"][i]
    traj.rise_time, traj.t0, traj.period, traj.fade, traj.n_sines = (
        prog["rise_time"],
        prog["t0"],
        prog["period"],
        1.0,
        0,
    )
    buf = ffi.new("pmpm_real[]", 4 * nq)
    ref = np.empty((m, 4, nq))
    for k in range(m):
        c.pmpm_traj_eval(traj, 0.0 + float(k) * Ts, buf)
        ref[k] = np.array(ffi.unpack(buf, 4 * nq)).reshape(4, nq)

    # sensor errors as the simulator draws them (its pre-roll rows dropped) and the torque step
    sc = Scenario(
        "cross-check",
        stop_time,
        lambda t: np.zeros((4, nq)),
        disturbance=lambda t: np.array(XC_DISTURBANCE if t >= XC_DISTURBANCE_TIME else (0.0, 0.0, 0.0)),
    )
    n_pre, _, sensor, dist = sim_inputs(sc, plant_cfg, nq, Ts)
    sensor, dist = np.ascontiguousarray(sensor[n_pre : n_pre + m]), np.ascontiguousarray(dist[n_pre : n_pre + m])
    assert len(sensor) == m

    sens = plant_cfg.sensors
    q_th, q_p = math.radians(sens["angle_resolution_deg"]), sens["pressure_resolution"]
    p0 = si["design"]["operating_point"]["pressure_gauge"]
    params = ffi.new("pmpm_real[]", [float(v) for v in plant_cfg.params()])

    def plant_start():
        x = ffi.new("pmpm_real[]", c.PMPM_PLANT_NX)
        for i in range(3):
            x[6 + i] = p0[i]
        pwm = ffi.new("pmpm_pwm_t *")
        pwm.period, pwm.resolution = Ts, plant_cfg.valves["resolution"]
        pwm.min_pulse, pwm.dt_max = plant_cfg.valves["min_pulse"], plant_cfg.valves["dt_max"]
        return x, pwm

    # closed loop: pmpm_sim_run, no pre-roll
    ctrl = lib.controller()
    c.pmpm_ctrl_set_mode(ctrl.state, MODES["arc"])
    x, pwm = plant_start()
    log = {
        k: np.zeros((m, w))
        for k, w in (
            ("theta", 3),
            ("p", 3),
            ("y", 3),
            ("duty", 6),
            ("beta_p", c.PMPM_NBETA_P),
            ("beta_tau", c.PMPM_NBETA_TAU),
            ("z", nq + 3),
        )
    }
    log["status"] = np.zeros(m, np.uint32)
    keep = [np.ascontiguousarray(ref.reshape(m, -1)), sensor, dist]
    run = ffi.new("pmpm_sim_run_t *")
    run.n, run.n_pre = m, 0
    run.ref, run.sensor, run.d_p = (ffi.from_buffer("pmpm_real[]", a) for a in keep)
    run.q_theta, run.q_p, run.yaw_measured, run.abort = q_th, q_p, int(bool(sens["yaw_measured"])), 0.0
    for k in ("theta", "p", "y", "duty", "beta_p", "beta_tau", "z"):
        setattr(run, k, ffi.from_buffer("pmpm_real[]", log[k]))
    run.status = ffi.from_buffer("uint32_t[]", log["status"])
    if c.pmpm_sim_run(ctrl.state, x, params, pwm, run) != 0 or run.logged != m:
        raise UserError("pmpm_sim_run refused the cross-check run")
    p_meas = log["p"] + sensor[:, 3:]
    if q_p > 0:
        p_meas = np.round(p_meas / q_p) * q_p  # the loop's reading (round half to even, as nearbyint)

    def delayed(a):
        """What the FMU shows at t_k of a value computed at sample k - 1: zero first, the last sample dropped."""
        a = np.asarray(a, float).reshape(m, -1)
        return np.vstack([np.zeros((1, a.shape[1])), a[:-1]])

    # controller: pmpm_ctrl_step on the loop's readings and reference
    ctrl2 = lib.controller()
    c.pmpm_ctrl_set_mode(ctrl2.state, MODES["arc"])
    steps = [ctrl2.step(log["y"][k], p_meas[k], ref[k, 0], ref[k, 1], ref[k, 2], ref[k, 3]) for k in range(n)]
    ctrl_duty = np.vstack([np.zeros(6)] + [d for d, _ in steps])  # row k: computed at sample k - 1
    ctrl_status = np.array([0] + [s for _, s in steps], float)

    # plant: pmpm_plant_period on the duties the loop applied and the torque
    applied = delayed(log["duty"])
    x, pwm = plant_start()
    level = ffi.new("pmpm_real[6]")
    states = [np.array(ffi.unpack(x, 9))]
    for k in range(n):
        c.pmpm_plant_period(
            x, level, ffi.new("pmpm_real[6]", list(applied[k])), ffi.new("pmpm_real[3]", list(dist[k])), params, pwm
        )
        states.append(np.array(ffi.unpack(x, 9)))
    states = np.array(states)

    columns = {
        "controller": (
            {**_cols("theta", log["y"]), **_cols("p", p_meas), **_ref_cols("", ref)},
            {**_cols("duty", ctrl_duty), "status": ctrl_status},
            "pmpm_ctrl_step (the generated controller, ARC with its generated design) called directly on the inputs, "
            "one call per sample; the inputs are the readings and the reference of the closed-loop run "
            "(pmpm_closed_loop_fmu)",
        ),
        "plant": (
            {**_cols("duty", applied), **_cols("d_p", dist)},
            {**_cols("theta", states[:, 0:3]), **_cols("theta_dot", states[:, 3:6]), **_cols("p", states[:, 6:9])},
            "pmpm_plant_period (the generated truth plant, PWM applied pulse by pulse) called directly, one call "
            "per sample, from rest at the initial pressures; the inputs are the duties the closed-loop run applied "
            "and its torque step",
        ),
        "closed-loop": (
            {
                **_ref_cols("ref.", ref),
                **_cols("sensor.theta_offset", sensor[:, :3]),
                **_cols("sensor.p_offset", sensor[:, 3:]),
                **_cols("d_p", dist),
            },
            {
                **_cols("theta", log["theta"]),
                **_cols("p", log["p"]),
                **_cols("theta_measured", delayed(log["y"])),
                **_cols("yd", delayed(ref[:, 0, :])),
                **_cols("duty", delayed(log["duty"])),
                "status": delayed(log["status"].astype(float))[:, 0],
            },
            "pmpm_sim_run (the simulator's closed loop in C, templates/src/pmpm_sim.c) with the FMU's start values: "
            f"ARC, the plant and sensors of the plant config, the firmware's reference program; the inputs are the "
            f"sensor offsets and noise the simulator draws for that plant and a torque step d_p = {XC_DISTURBANCE} "
            "N m at "
            f"t = {XC_DISTURBANCE_TIME} s (the ref.* inputs, unused with reference_source = 1, hold the same program)",
        ),
    }
    cases = {}
    for kind, (ins, outs, where) in columns.items():
        vs = variables(kind, si, plant_cfg)
        vin = [v for v in vs if v.causality == "input"]
        vout = [v for v in vs if v.causality == "output"]
        if set(ins) != {v.name for v in vin} or set(outs) != {v.name for v in vout}:
            raise AssertionError(f"{kind}: the cross-check columns do not match the FMU's inputs and outputs")
        cases[kind] = CrossCheckCase(
            kind,
            IDENTIFIERS[kind],
            Ts,
            round(n * Ts, 12),
            vin,
            vout,
            np.column_stack([ins[v.name] for v in vin]),
            np.column_stack([outs[v.name] for v in vout]),
            where,
        )
    return cases


def _cols(name: str, a) -> dict:
    """name[1], name[2], ... -> the columns of a (m, w) array."""
    import numpy as np

    a = np.asarray(a, float)
    return {f"{name}[{i + 1}]": a[:, i] for i in range(a.shape[1])}


def _ref_cols(prefix: str, ref) -> dict:
    """The reference inputs (yd, yd_dot, yd_ddot, yd_dddot per channel) of a (m, 4, n_q) array."""
    out = {}
    for j, g in enumerate(("yd", "yd_dot", "yd_ddot", "yd_dddot")):
        out.update(_cols(prefix + g, ref[:, j, :]))
    return out


def write_cross_check(
    root, gen_dir="generated", build_dir=None, kinds=KINDS, plant_config=None, progress=print
) -> list[Path]:
    """Write the FMUs ``kinds`` in the FMI cross-check layout under ``root`` (see the module docstring);
    returns the model folders. The reference results come from ``build_dir``'s libpmpm_double.so
    (built there when missing or stale; None: a temporary build)."""
    gen, root = Path(gen_dir), Path(root)
    kinds = list(kinds)
    bad = [k for k in kinds if k not in KINDS]
    if bad:
        raise InputError(f"--what: expected one of {', '.join(KINDS)}, got {bad[0]!r}")
    if root.exists() and not root.is_dir():
        raise InputError(f"--cross-check: {root} exists and is not a folder")
    manifest, plant_cfg = _load(gen, plant_config)
    with tempfile.TemporaryDirectory(prefix="pmpm-xc-") as tmp:
        b = Path(build_dir) if build_dir is not None else Path(tmp) / "build"
        ensure_built(gen, b, progress=progress)
        cases = cross_check_cases(manifest, plant_cfg, Library.open(gen, b, "double"))
    base = cross_check_dir(root)
    dirs = {k: base / IDENTIFIERS[k] for k in kinds}
    for d in dirs.values():
        d.mkdir(parents=True, exist_ok=True)
    # the three builds in parallel: each is mostly the one long compile of pmpm_model_casadi.c
    with ThreadPoolExecutor(max_workers=max(1, min(len(kinds), os.cpu_count() or 1))) as pool:
        fmus = list(
            pool.map(
                lambda k: build_fmu(
                    k, dirs[k] / f"{IDENTIFIERS[k]}.fmu", gen, progress=progress, plant_config=plant_config
                ),
                kinds,
            )
        )
    for k, f in zip(kinds, fmus):
        f.chmod(0o644)  # build_fmu's temporary file is private; a cross-check folder is for others to read
        files = cross_check_texts(cases[k])
        if f"{IDENTIFIERS[k]}_in.csv" not in files:
            (dirs[k] / f"{IDENTIFIERS[k]}_in.csv").unlink(missing_ok=True)
        for name, text in files.items():
            (dirs[k] / name).write_text(text)
        progress(f"cross-check {k}: {dirs[k]}")
    return [dirs[k] for k in kinds]
