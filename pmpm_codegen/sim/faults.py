"""Faults in the loop: injection in the simulator, and the campaign of `pmpm-codegen faults`.

The generated C controller (``pmpm_ctrl_step``, with its fault detection and hold) runs on the
generated C plant in a Python loop that is the runner's sequence (pmpm_codegen/sim/runner.py,
``_run_py``: sensors at t_k, the controller, the plant over [t_k, t_k+1] with the command of t_k-1)
with a fault applied between the plant and the controller, each from ``onset_s`` for ``duration_s``:

==================== =========================================================================
angle_frozen         the roll reading keeps its value at the onset
angle_drift          the roll reading drifts away at ``DRIFT_DEG_S``
angle_drift_fast     the roll reading drifts away at ``DRIFT_FAST_DEG_S``, above the speed the posture predictor
                     certifies in one sample (export/detection.py frozen_min_speed: 47 deg/s, default config)
angle_dropout        the roll reading is NaN
pressure_stuck       muscle 0's reading keeps its value at the onset
pressure_offset      muscle 0's reading is ``OFFSET_PA`` high
valve_stuck_open     muscle 0's inlet valve is open whatever the command
valve_stuck_closed   muscle 0's inlet valve stays shut whatever the command
supply_lost          the supply at the inlet valves falls to atmosphere (the plant's supply state)
leak                 muscle 0 leaks to atmosphere through ``LEAK`` of an outlet valve's area
                     (its outlet spool held open at least that fraction of each period)
reference_beyond     the reference moves ``BEYOND_DEG`` further in roll (a smooth step over
                     ``BEYOND_RISE_S``), beyond the workspace
controller_reset     ``pmpm_ctrl_init`` at the onset (mode, design, PID gains restored), as a
                     watchdog reset of the board would
==================== =========================================================================

Per run: **detected** (the controller raised a bit that names the fault, ``EXPECTED``, at or after
the onset) and after how many samples; **safe**: the true posture stays inside the checked
workspace widened by ``WORKSPACE_SLACK_DEG``, its rate below ``limits.reference_rate_max`` (no whip), the true
pressures inside [0, supply] (1 kPa slack); the largest excursion is the largest |true posture - fault-free reference|
after the onset, deg; **recovered** (a fault that clears before the end): in the last
``RECOVERY_WINDOW_S`` of the run no fault bit, no hold and |e| within ``RECOVERY_DEG`` of the same
law's error over the same window of the fault-free run. False alarms: a
detection bit before the onset in a campaign run, and (``false_alarm_check``) in fault-free runs of the
C loop over the working envelope (scenarios.envelope_trajectories: the paper's step and sine, the sweep's
sines, fast-step, multisine, chirp) on Monte Carlo draws and on every robustness stressor.
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..build import ensure_built
from ..export.detection import THRESHOLDS, tau_abs
from ..export.detection import THRESHOLDS as TH
from ..manifest import Manifest
from ..model.plant import PARAMS
from ..options import write_atomic
from ..shared import Status
from .campaign import WORKSPACE_SLACK_DEG  # the workspace's slack of "safe", the same as the design campaign's
from .plant_config import load_plant_config
from .plant_set import STRESSORS, stressed
from .runner import MODES, inputs
from .scenarios import (
    FAST_STEP_RISE_S,
    FAST_STEP_START_S,
    SINE_FADE_MIN_S,
    Scenario,
    envelope_frequencies,
    envelope_scenario,
    envelope_trajectories,
)
from .trajectory import sinusoid, smooth_step
from .workers import _simulator, dask_client

FAULTS = (
    "angle_frozen",
    "angle_drift",
    "angle_drift_fast",
    "angle_dropout",
    "pressure_stuck",
    "pressure_offset",
    "valve_stuck_open",
    "valve_stuck_closed",
    "supply_lost",
    "leak",
    "reference_beyond",
    "controller_reset",
)
LAWS = ("arc", "drc", "pid")
DRIFT_DEG_S = 2.0
DRIFT_FAST_DEG_S = 60.0  # a reading that runs away (a slipping coupling, lost counts): above frozen_min_speed
OFFSET_PA = 3.0e4
LEAK = 0.3
BEYOND_DEG = 12.0
BEYOND_RISE_S = 2.0
#: s, the fault onsets of the campaign: eight phases of the fault runs' sine (period 20 s), the platform rising, at its
#: turn and falling (two onsets, 3 and 8 s, hid 4 of the PID's 5 unsafe runs); 3 s first: the quick campaign's
ONSETS_S = (3.0, 2.0, 4.5, 6.0, 7.0, 8.0, 9.5, 11.0)
DURATION_S = 1.0
AFTER_S = 4.0  # simulated after the fault clears
SINE_PERIOD = 20.0
RECOVERY_WINDOW_S = 1.0
RECOVERY_DEG = 0.1  # metrics.RECOVERY_DEG
PRESSURE_SLACK = 1.0e3

# status bits (pmpm_controller.h, from shared.Status)
THETA_INVALID, PRESSURE_INVALID, REFERENCE_INVALID = (
    Status.THETA_INVALID,
    Status.PRESSURE_INVALID,
    Status.REFERENCE_INVALID,
)
REFERENCE_CLAMPED, OBSERVER_RESET = Status.REFERENCE_CLAMPED, Status.OBSERVER_RESET
PRESSURE_FAULT, POSTURE_FAULT, FAULT_HOLD = Status.PRESSURE_FAULT, Status.POSTURE_FAULT, Status.FAULT_HOLD
SUPPLY_CUT = Status.SUPPLY_CUT  # the supply shut-off valve commanded shut (config [shutoff] only)
HOLD_LATCHED = Status.HOLD_LATCHED  # the hold waits for the operator's re-arm
DETECTION = PRESSURE_FAULT | POSTURE_FAULT
SENSOR = THETA_INVALID | PRESSURE_INVALID | DETECTION
#: the bits that count as detecting each fault
EXPECTED = dict.fromkeys(FAULTS, SENSOR)
EXPECTED["reference_beyond"] = REFERENCE_CLAMPED | REFERENCE_INVALID
EXPECTED["controller_reset"] = OBSERVER_RESET
SENSOR_FAULTS = tuple(f for f in FAULTS if f.startswith(("angle_", "pressure_")))  # the sensors' faults
#: the faults no valve command can answer without a supply shut-off valve (config [shutoff]): an inlet stuck open
#: fills its muscle from the supply whatever the other valves do (docs/user-guide/faults.md, "The shut-off valve")
NEEDS_SHUTOFF = ("valve_stuck_open",)


@dataclass(frozen=True)
class Fault:
    name: str
    onset_s: float
    duration_s: float = DURATION_S

    def active(self, t: float) -> bool:
        return self.onset_s <= t < self.onset_s + self.duration_s


def fault_scenario(duration: float):
    """The sine of the paper's Fig. 5 (amplitudes (6, -4) deg, period 20 s) for ``duration`` s."""
    amp = np.radians([6.0, -4.0])
    return Scenario("sine", duration, lambda t: sinusoid(t, amp, SINE_PERIOD), description="sine for the fault runs")


#: what ``--trajectories`` accepts: the paper's sine of the fault runs (period 20 s, the default), a sine of the working
#: envelope (sine@F, F in envelope.frequency_range_hz: the sweep's sine at F, its largest amplitude within the
#: reference limits), the envelope's fast step (0.5 s rise) and its multisine
TRAJECTORY_FORMS = "sine, sine@<Hz> (within envelope.frequency_range_hz), fast-step, multisine"


def check_trajectory(name: str, si: dict) -> str:
    """``name`` if a fault campaign can run on it (TRAJECTORY_FORMS), else ValueError naming what is wrong."""
    if name in ("sine", "fast-step", "multisine"):
        return name
    if name.startswith("sine@"):
        lo, hi = si["envelope"]["frequency_range_hz"]
        try:
            f = float(name[5:])
        except ValueError:
            raise ValueError(f"{name!r}: the frequency after 'sine@' is not a number") from None
        if not lo <= f <= hi:
            raise ValueError(f"{name!r}: {f:g} Hz is outside envelope.frequency_range_hz [{lo:g}, {hi:g}]")
        return name
    raise ValueError(f"{name!r} is not one of {TRAJECTORY_FORMS}")


def trajectory_scenario(name: str, si: dict, duration: float) -> Scenario:
    """The reference of a fault run on trajectory ``name`` (check_trajectory) for ``duration`` s: the paper's sine of
    the fault runs, or the envelope's trajectory of that name (scenarios.envelope_scenario: the same reference as
    the false-alarm check's) run on for ``duration``: a sine goes on with its amplitude, the fast step holds its
    goal, the multisine repeats its period."""
    if check_trajectory(name, si) == "sine":
        return fault_scenario(duration)
    return replace(envelope_scenario(name, si), duration=duration)


def default_onsets(name: str, si: dict) -> tuple[float, ...]:
    """The campaign's onsets on trajectory ``name``: on the paper's sine ONSETS_S; on sine@F the four quarter
    phases of the first period after the fade-in (rising through zero, at the top, falling through zero, at the
    bottom); on the fast step its start, the middle of its rise (the fastest), its end and 0.5 s after (settled);
    on the multisine four instants one second apart after its fade-in."""
    if check_trajectory(name, si) == "sine":
        return ONSETS_S
    if name.startswith("sine@"):
        period = 1.0 / float(name[5:])
        start = max(period, SINE_FADE_MIN_S) + period
        return tuple(round(start + k * period / 4, 6) for k in range(4))
    if name == "fast-step":
        t0, rise = FAST_STEP_START_S, FAST_STEP_RISE_S
        return (t0, t0 + rise / 2, t0 + rise, t0 + rise + 0.5)
    return (1.0, 2.0, 3.0, 4.0)


def run_fault(
    sim,
    law: str,
    plant,
    fault: Fault | None,
    duration: float,
    seed: int = 1,
    hold: bool = True,
    scenario=None,
    rearm_s: float | None = None,
) -> dict:
    """One closed-loop run with ``fault`` injected (None: fault-free); the logs as arrays. ``hold``: the
    controller's reaction (pmpm_ctrl_t.fault_hold; False: detect and report only); ``scenario``: another
    reference (default: the sine of ``fault_scenario``); ``rearm_s``: the operator's pmpm_ctrl_rearm, once, at the
    first sample from that time on whose status says HOLD_LATCHED (a latched hold, or a latched cut of the supply
    shut-off valve, stays until then; a re-arm while nothing is latched would change nothing). The logs'
    ``hold_latched`` and ``supply_latched``: whether the run ended so."""
    si = sim.si
    nq = si["derived"]["n_q"]
    Ts = si["control"]["sample_time"]
    ffi, lib = sim.plant_lib.ffi, sim.plant_lib.lib
    cl = sim.ctrl_lib
    ctrl = cl.controller()

    def start():
        cl.lib.pmpm_ctrl_init(ctrl.state)
        cl.lib.pmpm_ctrl_set_mode(ctrl.state, MODES[law])
        ctrl.state.fault_hold = int(hold)

    start()
    sc = fault_scenario(duration) if scenario is None else scenario
    duration = sc.duration
    sens = plant.sensors
    q_th = np.radians(sens["angle_resolution_deg"])
    q_p = sens["pressure_resolution"]
    x = ffi.new("pmpm_real[]", lib.PMPM_PLANT_NX)
    for i in range(3):
        x[6 + i] = si["design"]["operating_point"]["pressure_gauge"][i]
    pvec = plant.params()
    params = ffi.new("pmpm_real[]", list(pvec))
    i_supply_time = [n for n, _, _ in _params()].index("supply_time")
    pwm = ffi.new("pmpm_pwm_t *")
    pwm.period, pwm.resolution = Ts, plant.valves["resolution"]
    pwm.min_pulse, pwm.dt_max = plant.valves["min_pulse"], plant.valves["dt_max"]
    n_pre, ref, sensor, _ = inputs(sc, plant, nq, Ts, seed)  # the simulator's draws (runner.inputs)
    n = len(ref) - n_pre
    t_all = np.arange(-n_pre, n) * Ts
    s_th, s_p = sensor[:, :3], sensor[:, 3:]
    level = ffi.new("pmpm_real[6]")
    applied = ffi.new("pmpm_real[6]")
    d_p = ffi.new("pmpm_real[3]")
    p_supply = si["air"]["supply_pressure"]
    held_y = held_p = None
    beyond = np.zeros(nq)
    beyond[0] = math.radians(BEYOND_DEG)
    logs = {k: [] for k in ("theta", "theta_dot", "p", "y", "duty", "status", "margin")}
    tau_band = tau_abs(si)
    was_active = False
    i_cut = getattr(lib, "PMPM_PLANT_SHUTOFF_CUT", None)  # a supply shut-off valve declared (config [shutoff])
    rearm_pending = rearm_s is not None
    for k in range(n_pre + n):
        t = t_all[k]
        act = fault is not None and fault.active(t)
        name = fault.name if fault is not None else ""
        theta = np.array(ffi.unpack(x, 3))
        pres = np.array(ffi.unpack(x + 6, 3))
        y = theta + s_th[k]
        if q_th > 0:
            y = np.round(y / q_th) * q_th
        if not sens["yaw_measured"]:
            y[2] = 0.0
        pm = pres + s_p[k]
        if q_p > 0:
            pm = np.round(pm / q_p) * q_p
        r = ref[k]
        if act and not was_active:
            held_y, held_p = y.copy(), pm.copy()
            if name == "controller_reset":
                start()
            if name == "supply_lost":
                x[18] = p_supply  # the supply's pressure drop: the inlet valves see atmosphere
                params[i_supply_time] = 1e12  # and it stays there
        if was_active and not act and name == "supply_lost":
            x[18] = 0.0
            params[i_supply_time] = pvec[i_supply_time]
        if act:
            if name == "angle_frozen":
                y[0] = held_y[0]
            elif name == "angle_drift":
                y[0] += math.radians(DRIFT_DEG_S) * (t - fault.onset_s)
            elif name == "angle_drift_fast":
                y[0] += math.radians(DRIFT_FAST_DEG_S) * (t - fault.onset_s)
            elif name == "angle_dropout":
                y[0] = np.nan
            elif name == "pressure_stuck":
                pm[0] = held_p[0]
            elif name == "pressure_offset":
                pm[0] += OFFSET_PA
            elif name == "reference_beyond":  # + a smooth step of BEYOND_DEG roll
                r = r + smooth_step(t - fault.onset_s, np.zeros(nq), beyond, BEYOND_RISE_S, 0.0)
        was_active = act
        if rearm_pending and t >= rearm_s and ctrl.state.status & HOLD_LATCHED:  # the operator sees the latch
            rearm_pending = cl.lib.pmpm_ctrl_rearm(ctrl.state) != 1
        duty, status = ctrl.step(y, pm, r[0], r[1], r[2], r[3])
        if k >= n_pre:
            logs["theta"].append(theta)
            logs["theta_dot"].append(np.array(ffi.unpack(x + 3, 3)))
            logs["p"].append(pres)
            logs["y"].append(y)
            logs["duty"].append(duty)
            logs["status"].append(status)
            st_ = ctrl.state  # the residuals against their bands (1: at the band; det_s holds the relative parts)
            logs["margin"].append(
                (
                    max(abs(st_.det_r[i]) / (TH["p_abs"] + st_.det_s[i]) for i in range(3)),
                    max(abs(st_.det_tau[j]) for j in range(nq)) / (tau_band + st_.det_env),
                )
            )
        for i in range(3):
            d_p[i] = 0.0
        # the plant over [t_k, t_k+1] with the command of t_k-1 (in `applied`), the valve faults on it
        if act and name == "valve_stuck_open":
            applied[0] = 1.0
        elif act and name == "valve_stuck_closed":
            applied[0] = 0.0
        elif act and name == "leak":
            applied[3] = max(applied[3], LEAK)
        lib.pmpm_plant_period(x, level, applied, d_p, params, pwm)
        if i_cut is not None:  # the supply shut-off valve's command of this sample acts from the next period
            x[i_cut] = 1.0 if status & SUPPLY_CUT else 0.0
        for i in range(6):
            applied[i] = duty[i]
    out = {k: np.array(v) for k, v in logs.items()}
    out["t"] = t_all[n_pre:]
    out["yd"] = ref[n_pre:, 0, :]
    out["hold_latched"] = int(ctrl.state.holding) == cl.lib.PMPM_HOLD_LATCHED
    out["supply_latched"] = i_cut is not None and bool(ctrl.state.supply_cut)
    return out


def _params():
    return PARAMS


def assess(log: dict, fault: Fault | None, si: dict, law: str, clean_tail_deg: float = 0.0) -> dict:
    """The figures of one run (see the module docstring); ``clean_tail_deg``: the same law's largest
    error over the same tail window without a fault (recovered: back within RECOVERY_DEG of it)."""
    Ts = si["control"]["sample_time"]
    nq = si["derived"]["n_q"]
    t, st = log["t"], log["status"].astype(int)
    ws = np.asarray(si["derived"]["workspace"], float)[:nq]
    th = log["theta"][:, :nq]
    e = np.degrees(np.abs(th - log["yd"]))
    onset = fault.onset_s if fault is not None else np.inf
    pre = t < onset
    false_alarm = bool(np.any(st[pre] & DETECTION))
    row = {
        "fault": fault.name if fault else "none",
        "law": law,
        "onset_s": float(onset) if fault else None,
        "duration_s": fault.duration_s if fault else None,
        "false_alarm": false_alarm,
    }
    post = ~pre
    slack = math.radians(WORKSPACE_SLACK_DEG)
    inside = bool(np.all(th >= ws[:, 0] - slack) and np.all(th <= ws[:, 1] + slack))
    rates = np.max(np.abs(log["theta_dot"][:, :nq]), axis=1)
    rate = float(np.max(rates))
    p_ok = bool(
        np.all(log["p"] >= -PRESSURE_SLACK) and np.all(log["p"] <= si["air"]["supply_pressure"] + PRESSURE_SLACK)
    )
    mg = log["margin"][pre] if np.any(pre) else np.zeros((1, 2))
    row.update(
        {
            "margin_before_onset": [round(float(v), 3) for v in mg.max(axis=0)],
            "max_excursion_deg": float(e[post].max()) if np.any(post) else 0.0,
            "max_rate_rad_s": rate,
            # when the peak rate came, s after the onset (before the onset: negative)
            "max_rate_after_onset_s": round(float(t[int(np.argmax(rates))] - onset), 6) if fault else None,
            "inside_workspace": inside,
            "pressures_ok": p_ok,
            "p_min_bar": float(log["p"].min() / 1e5),
            "p_max_bar": float(log["p"].max() / 1e5),
        }
    )
    row["safe"] = bool(inside and p_ok and rate <= si["limits"]["reference_rate_max"])
    if fault is not None:
        hit = np.nonzero(post & ((st & EXPECTED[fault.name]) != 0))[0]
        row["detected"] = bool(hit.size)
        k0 = int(np.argmax(post))
        row["detect_samples"] = int(hit[0] - k0) if hit.size else None
        row["detect_s"] = float((hit[0] - k0) * Ts) if hit.size else None
        row["hold_s"] = float(np.sum(post & ((st & FAULT_HOLD) != 0)) * Ts)
        clears = fault.onset_s + fault.duration_s < t[-1] - RECOVERY_WINDOW_S
        if clears:
            tail = t >= t[-1] - RECOVERY_WINDOW_S
            row["recovered"] = bool(
                not np.any(st[tail] & (DETECTION | FAULT_HOLD)) and e[tail].max() < clean_tail_deg + RECOVERY_DEG
            )
            row["tail_error_deg"] = float(e[tail].max())
        else:
            row["recovered"] = None
    return row


def _one(gen, build_dir, plant_path, law, fault_name, onset, duration, seed, trajectory="sine"):
    """One campaign run on ``trajectory`` (check_trajectory) and the same run without the fault (the recovery's
    reference): assess's row, with the trajectory's name."""
    sim = _simulator(gen, build_dir)
    plant = load_plant_config(plant_path, sim.si)
    fault = Fault(fault_name, onset, duration)
    end = onset + duration + AFTER_S
    sc = trajectory_scenario(trajectory, sim.si, end)
    clean = run_fault(sim, law, plant, None, end, seed, scenario=sc)
    t = clean["t"]
    tail = t >= t[-1] - RECOVERY_WINDOW_S
    nq = sim.si["derived"]["n_q"]
    clean_tail = float(np.degrees(np.abs(clean["theta"][tail, :nq] - clean["yd"][tail])).max())
    log = run_fault(sim, law, plant, fault, end, seed, scenario=sc)
    row = {"trajectory": trajectory, **assess(log, fault, sim.si, law, clean_tail)}
    row.update(latch_figures(sim, law, plant, fault, end, seed, log, clean_tail, sc))
    return row


#: s after a fault clears from which the campaign's operator re-arms a latched hold or supply cut (the "recovered" of a
#: run that latched is False: the latch stays until pmpm_ctrl_init or pmpm_ctrl_rearm, by design)
REARM_AFTER_S = 0.5


def latch_figures(sim, law, plant, fault, end, seed, log, clean_tail, scenario=None) -> dict:
    """Whether the hold latched (a fault that came back as the law resumed) and, with a supply shut-off valve
    declared, how long the supply was cut and whether the cut latched (the run's ``recovered`` is then False); if
    either did, whether the loop recovers, and safely, once the operator re-arms it REARM_AFTER_S after the fault
    cleared, or when it latches if that is later (the same run again with pmpm_ctrl_rearm then)."""
    out = {"hold_latched": log["hold_latched"]}
    if "shutoff" in sim.si:
        Ts = sim.si["control"]["sample_time"]
        out["supply_cut_s"] = float(np.sum((log["status"].astype(int) & SUPPLY_CUT) != 0) * Ts)
        out["supply_latched"] = log["supply_latched"]
    out["recovered_after_rearm"] = None
    latched = log["hold_latched"] or log["supply_latched"]
    if latched and fault.onset_s + fault.duration_s + REARM_AFTER_S < end - RECOVERY_WINDOW_S:
        rearm = fault.onset_s + fault.duration_s + REARM_AFTER_S
        again = run_fault(sim, law, plant, fault, end, seed, scenario=scenario, rearm_s=rearm)
        r = assess(again, fault, sim.si, law, clean_tail)
        out["recovered_after_rearm"] = r["recovered"]
        out["safe_after_rearm"] = r["safe"]
    return out


def _mc_one(gen, build_dir, plant_path, law, scenario, plant_key):
    """A fault-free run in the C loop, detector and hold on: the detection bits it raised (false alarms).
    ``plant_key``: a Monte Carlo draw's seed (int) or a stressor's name (plant_set.STRESSORS)."""
    sim = _simulator(gen, build_dir)
    base = load_plant_config(plant_path, sim.si)
    if isinstance(plant_key, str):
        plant, seed = stressed(base, {n: ch for n, _, ch in STRESSORS}[plant_key]), 1
    else:
        plant, seed = base.draw(np.random.default_rng(plant_key)), plant_key
    log = sim.run(envelope_scenario(scenario, sim.si, SINE_PERIOD), law, plant, seed=seed)
    st = log.status.astype(int)
    bits = int(np.bitwise_or.reduce(st & (DETECTION | FAULT_HOLD))) if len(st) else 0
    return {
        "law": law,
        "scenario": scenario,
        "plant": plant_key if isinstance(plant_key, str) else "draw",
        "seed": int(seed),
        "bits": bits,
        "held_samples": int(np.sum((st & FAULT_HOLD) != 0)),
        "first_s": float(log.t[np.argmax((st & DETECTION) != 0)]) if bits else None,
    }


#: the false-alarm check's trajectories: "envelope" (scenarios.envelope_trajectories), "fast" (two of them: the
#: sine at the envelope's top frequency and the multisine, where the bands are tightest; `--quick`) or the paper's two
FALSE_ALARM_SETS = ("envelope", "fast", "paper")


def false_alarm_trajectories(si: dict, which: str) -> tuple[str, ...]:
    if which == "envelope":
        return envelope_trajectories(si)
    if which == "fast":
        return (f"sine@{envelope_frequencies(si)[-1]:.4g}", "multisine")
    return ("step", "sine")


def false_alarm_check(
    gen,
    build_dir,
    plant_path,
    n_draws: int,
    seed: int,
    laws,
    client,
    progress,
    trajectories: str = "envelope",
    stressors: bool = True,
) -> dict:
    """Fault-free runs for false alarms: every law x trajectory on ``n_draws`` Monte Carlo plants (and, with
    ``stressors``, on every robustness stressor of plant_set.STRESSORS)."""
    from dask.distributed import as_completed
    from tqdm import tqdm

    si = Manifest.load(gen).si
    names = false_alarm_trajectories(si, trajectories)
    seeds = np.random.default_rng(seed).integers(0, 2**31 - 1, n_draws)
    keys = [int(d) for d in seeds] + ([n for n, _, _ in STRESSORS] if stressors else [])
    jobs = [(law, s, k) for k in keys for law in laws for s in names]
    futs = [client.submit(_mc_one, gen, build_dir, plant_path, law, s, k, pure=False) for law, s, k in jobs]
    rows = []
    for f in tqdm(as_completed(futs), total=len(futs), desc="false alarms", disable=progress is None, leave=False):
        rows.append(f.result())
    alarms = [r for r in rows if r["bits"]]
    return {
        "draws": int(n_draws),
        "stressors": [n for n, _, _ in STRESSORS] if stressors else [],
        "trajectories": list(names),
        "runs": len(rows),
        "seed": int(seed),
        "false_alarms": len(alarms),
        "alarms": sorted(alarms, key=lambda r: (r["law"], r["scenario"], r["plant"], r["seed"])),
    }


def campaign(
    gen="generated",
    build_dir="build",
    plant_path=None,
    faults=FAULTS,
    laws=LAWS,
    onsets=None,
    duration=DURATION_S,
    n_draws: int = 100,
    seed: int = 1,
    draw_seed: int = 101,
    workers: int = 2,
    scheduler=None,
    json_path=None,
    progress=print,
    false_alarm_trajectories: str = "envelope",
    false_alarm_stressors: bool = True,
    trajectories=("sine",),
    n_onsets: int | None = None,
) -> dict:
    """Every trajectory x fault x onset x law, and the false-alarm check over ``n_draws`` Monte Carlo draws (and the
    stressors) on ``false_alarm_trajectories`` (FALSE_ALARM_SETS). ``trajectories``: check_trajectory's names, each
    with ``onsets`` (s) or, when None, its default_onsets; ``n_onsets``: only the first that many of them."""
    from dask.distributed import as_completed
    from tqdm import tqdm

    gen, build_dir = str(Path(gen).resolve()), str(Path(build_dir).resolve())
    ensure_built(Path(gen), Path(build_dir), progress)
    si = Manifest.load(gen).si
    on = {tr: tuple(onsets if onsets is not None else default_onsets(tr, si))[:n_onsets] for tr in trajectories}
    t0 = time.perf_counter()
    jobs = [(tr, f, o, law) for tr in trajectories for f in faults for o in on[tr] for law in laws]
    with dask_client(scheduler, workers) as client:
        futs = {
            client.submit(_one, gen, build_dir, plant_path, law, f, o, duration, seed, tr, pure=False): (tr, f, o, law)
            for tr, f, o, law in jobs
        }
        runs = []
        for fut in tqdm(as_completed(futs), total=len(futs), desc="faults", leave=False):
            runs.append(fut.result())
        fa = (
            false_alarm_check(
                gen,
                build_dir,
                plant_path,
                n_draws,
                draw_seed,
                laws,
                client,
                progress,
                false_alarm_trajectories,
                false_alarm_stressors,
            )
            if n_draws
            else None
        )
    order = {f: i for i, f in enumerate(FAULTS)}
    runs.sort(
        key=lambda r: (trajectories.index(r["trajectory"]), order[r["fault"]], r["onset_s"], LAWS.index(r["law"]))
    )
    out = {
        "what": "pmpm-codegen faults: every fault x onset x law on "
        + "; ".join(_described(tr, si) for tr in trajectories)
        + ", default plant",
        "faults": list(faults),
        "laws": list(laws),
        "trajectories": list(trajectories),
        "onsets_s": list(on["sine"]) if list(trajectories) == ["sine"] else {tr: list(o) for tr, o in on.items()},
        "duration_s": duration,
        "parameters": {
            "drift_deg_s": DRIFT_DEG_S,
            "drift_fast_deg_s": DRIFT_FAST_DEG_S,
            "offset_pa": OFFSET_PA,
            "leak": LEAK,
            "beyond_deg": BEYOND_DEG,
            "recovery_deg": RECOVERY_DEG,
            "recovery_window_s": RECOVERY_WINDOW_S,
        },
        "thresholds": THRESHOLDS,
        "runs": runs,
        "unsafe": sum(not r["safe"] for r in runs),
        "undetected": sum(not r["detected"] for r in runs),
        "not_recovered": sum(r["recovered"] is False for r in runs),
        "false_alarms": sum(r["false_alarm"] for r in runs) + (fa["false_alarms"] if fa else 0),
        "false_alarm_runs": sum(r["false_alarm"] for r in runs),
        "monte_carlo": fa,
        "sensor_detect_s_max": max(
            (r["detect_s"] for r in runs if r["fault"] in SENSOR_FAULTS and r["detected"]), default=None
        ),
        "wall_s": round(time.perf_counter() - t0, 1),
    }
    out["hold_latched"] = sum(r["hold_latched"] for r in runs)
    out["recovered_after_rearm"] = sum(r["recovered_after_rearm"] is True for r in runs)
    shutoff = si.get("shutoff")
    if shutoff is not None:  # the supply shut-off valve declared (docs/user-guide/faults.md, "The shut-off valve")
        out["what"] = out["what"].replace("default plant", "default plant, with the supply shut-off valve")
        out["shutoff"] = shutoff
        out["supply_latched"] = sum(r["supply_latched"] for r in runs)
    if json_path:
        write_atomic(json_path, json.dumps(out, indent=1) + "\n")
        progress(f"wrote {json_path}")
    return out


def _described(trajectory: str, si: dict) -> str:
    """The trajectory of a campaign in words (the JSON's "what")."""
    if trajectory == "sine":
        return "the sine (6, -4) deg, period 20 s"
    return f"{trajectory} ({envelope_scenario(trajectory, si).description})"


def summary_lines(r: dict) -> list[str]:
    lines = [
        f"{'fault':20s} {'law':4s} {'onset':>6s} {'detected':>9s} {'after s':>8s} {'excursion':>9s} {'safe':>5s} "
        f"{'recovered':>9s}"
    ]
    shown = "sine"
    for x in r["runs"]:
        if x.get("trajectory", "sine") != shown:  # a heading where the runs of another trajectory begin
            shown = x["trajectory"]
            lines.append(f"on {shown}:")
        det = f"{x['detect_s']:.3f}" if x["detected"] else "-"
        rec = {None: "-", True: "yes", False: "NO"}[x["recovered"]]
        lines.append(
            f"{x['fault']:20s} {x['law']:4s} {x['onset_s']:6.4g} {x['detected']!s:>9s} {det:>8s} "
            f"{x['max_excursion_deg']:8.2f}° {'yes' if x['safe'] else 'NO':>5s} {rec:>9s}"
        )
    mc = r["monte_carlo"]
    need = sum(not x["safe"] and x["fault"] in NEEDS_SHUTOFF for x in r["runs"])
    if "shutoff" not in r and need:
        lines.append(
            f"{need} of the unsafe runs are of faults that need a supply shut-off valve ({', '.join(NEEDS_SHUTOFF)}; "
            "the config's [shutoff], configs/shutoff.toml)"
        )
    latched = r.get("hold_latched", 0) + r.get("supply_latched", 0)
    if latched:
        cut = f", the supply cut in {r['supply_latched']}" if "shutoff" in r else ""
        lines.append(
            f"latched (not recovered by design: until re-armed): the hold in {r['hold_latched']} runs{cut}; "
            f"recovered once re-armed {REARM_AFTER_S:g} s after the fault cleared (or when it latched, if later): "
            f"{r['recovered_after_rearm']}"
        )
    lines.append(
        f"unsafe {r['unsafe']} of {len(r['runs'])}, undetected {r['undetected']}, not recovered {r['not_recovered']}, "
        f"false alarms {r['false_alarms']}"
        + (
            f" (Monte Carlo: {mc['false_alarms']} of {mc['runs']} runs over "
            f"{mc['draws']} draws and {len(mc['stressors'])} stressors x "
            f"{len(mc['trajectories'])} trajectories)"
            if mc
            else ""
        )
    )
    return lines
