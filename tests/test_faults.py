"""Faults in the loop (pmpm_codegen/sim/faults.py) and the C controller's detection and hold.

- the detector's volume, kinematics and flow constants against the model (design.model_at) at the
  home posture, 1e-12 relative;
- the quick campaign (`faults --quick`: every fault at 3 s, ARC and PID, 5 Monte Carlo draws of
  the envelope's two fast trajectories, the 2 Hz sine and the multisine, for false alarms): no false alarm, every
  sensor fault detected within 0.8 s (the 2 deg/s drift within 1.1 s; NaN dropout and the pressure offset at once),
  safe (but the PID after the pressure offset: 1.02 rad/s) and recovered (where the hold latched, once re-armed), the
  reset and the beyond-the-workspace reference seen by their bits, the JSON keys the issue asks for;
- a leak keeps control (the bit, no hold, the reference waiting at the posture); a reference step is smoothed
  within the rate limit; a short muscle that drains (the PID's inlet open on a lost supply) is held;
- the fault runs on the envelope's fast trajectories (`--trajectories`): the false-alarm check's reference run on,
  the default onsets at the phases they name; a trajectory outside the envelope refused in one line;
- bad options: one line naming the option, exit 2 (refused where parsed).
"""

from __future__ import annotations

import argparse
import json

import numpy as np
import pytest

from pmpm_codegen.commands import faults as faults_command
from pmpm_codegen.config import HOLD_RELEASE_DEFAULT
from pmpm_codegen.sim import faults as F

from .conftest import GENERATED


def _args(*argv):
    ap = argparse.ArgumentParser()
    faults_command.add_parser(ap.add_subparsers())
    return ap.parse_args(["faults", *argv])


def test_detector_constants_are_the_model(si):
    from pmpm_codegen.design import model_at
    from pmpm_codegen.export import detection

    c = detection.context(si)
    m = model_at(si)(np.zeros((3, 1)))
    L0, Ts = si["muscle"]["nominal_length"], si["control"]["sample_time"]
    one = np.array(c["det_one0"])
    assert np.allclose(one, 1.0 - m["eps"][0], rtol=1e-12, atol=0)
    V = c["det_vk"] * one * (1.0 - one**2 * c["det_cos2"]) + c["det_vdead"]
    assert np.allclose(V, m["V"][0], rtol=1e-12, atol=0)
    # Ts lambda_a dV/dt = DET_WORK (3 one^2 cos^2 - 1) eps_dot, eps_dot = (J_p0 / L0) theta_dot
    dV_deps = c["det_work"] / (Ts * si["nominal"]["lambda_a"]) * (3.0 * one**2 * c["det_cos2"] - 1.0)
    assert np.allclose(dV_deps / L0, m["dV_dx"][0], rtol=1e-12, atol=0)
    assert np.allclose(np.array(c["det_jpl"]).reshape(3, 3) * L0, m["J_p"][0], atol=1e-15)
    air = si["air"]
    assert np.isclose(
        c["det_flow"], Ts * si["nominal"]["lambda_b"] * air["gas_constant"] * air["temperature"], rtol=1e-15
    )
    assert c["det_tau_abs"] == max(si["design"]["d_p_max"])
    assert c["det_arm"] == round(detection.THRESHOLDS["arm_s"] / Ts)


def test_the_pressure_band_is_the_declared_uncertainty(si):
    """p_rel from the declared uncertainty: (1 + 0.2/1.2)(1 + 1 ms x 200 Hz) - 1 = 0.4; the volume work's band from the
    observer's velocity error at the envelope's 2 Hz in full motion and at the quiet motion's frequency, against scipy's
    frequency response of Eq. 26's velocity estimate (3 w^2 s + w^3) / (s + w)^3 (1e-12); the controller's line between
    them reaches the full band where the torque band's motion part saturates."""
    from scipy.signal import freqs

    from pmpm_codegen.export import detection

    assert detection.p_rel(si) == pytest.approx((1 + 0.2 / 1.2) * (1 + 1e-3 * 200.0) - 1, rel=1e-14)
    w = min(si["observer"]["bandwidth"], si["pid"]["observer_bandwidth"])
    f = si["envelope"]["frequency_range_hz"][1]
    _, h = freqs([3 * w**2, w**3], np.poly([-w] * 3), worN=[2 * np.pi * f])
    want = (1 + 0.2 / 1.2) * (1 + abs(1 - h[0])) - 1
    assert detection.p_work(si) == pytest.approx(want, rel=1e-12)
    # in quiet motion: at the frequency where a sine of the envelope's amplitude accelerates at the quiet motion's a_q
    w_q = np.sqrt(detection.MOTION["quiet_acc"] / np.radians(np.abs(si["envelope"]["amplitude_deg"]).sum()))
    _, h_q = freqs([3 * w**2, w**3], np.poly([-w] * 3), worN=[w_q])
    assert detection.p_work_quiet(si) == pytest.approx((1 + 0.2 / 1.2) * (1 + abs(1 - h_q[0])) - 1, rel=1e-12)
    assert detection.p_work_quiet(si) < 0.2 < 1.0 < detection.p_work(si)
    c = detection.context(si)
    assert c["det_p_work_quiet"] == detection.p_work_quiet(si)
    assert c["det_p_work_quiet"] + c["det_p_work_gain"] * c["det_motion"] == pytest.approx(
        detection.p_work(si), rel=1e-12
    )


@pytest.mark.parametrize("law", ["arc", "drc", "pid"])
def test_no_false_alarm_in_fast_motion_on_the_hardest_plant(build_dir, law):
    """The envelope's two fast trajectories (the 2 Hz sine, the multisine) on the stressor that raised most false alarms
    before the bands moved with the motion (friction x 2.5: held more than half of every run, for every law) and on a
    Monte Carlo draw: no detection bit, no held sample."""
    for traj in F.false_alarm_trajectories(json.loads((GENERATED / "manifest.json").read_text())["config"], "fast"):
        for plant in ("friction_x2.5", 749755650):
            r = F._mc_one(str(GENERATED), str(build_dir), None, law, traj, plant)
            assert r["bits"] == 0 and r["held_samples"] == 0, r


@pytest.fixture(scope="module")
def quick(build_dir, tmp_path_factory):
    out = tmp_path_factory.mktemp("faults") / "faults.json"
    a = _args("--gen", str(GENERATED), "--build-dir", str(build_dir), "--quick", "--workers", "1", "--json", str(out))
    opts = faults_command.workload(a)
    r = F.campaign(a.gen, a.build_dir, None, workers=1, json_path=out, progress=lambda m: None, **opts)
    return r, json.loads(out.read_text())


def test_quick_campaign_keys_and_false_alarms(quick):
    _r, js = quick
    assert {"runs", "unsafe", "false_alarms"} <= set(js)
    assert len(js["runs"]) == len(F.FAULTS) * 2  # ARC and PID, one onset
    for row in js["runs"]:
        assert {"fault", "law", "onset_s", "detected", "detect_s", "safe", "max_excursion_deg", "recovered"} <= set(row)
    assert js["monte_carlo"]["runs"] == 5 * 2 * 2
    assert js["false_alarms"] == 0, js["monte_carlo"]["alarms"]
    assert js["unsafe"] == sum(not x["safe"] for x in js["runs"])


def test_quick_campaign_sensor_faults_detected_and_safe(quick):
    r, _ = quick
    for row in r["runs"]:
        if row["fault"] in F.SENSOR_FAULTS:
            assert row["detected"], row
            # a 2 deg/s drift needs about 2 deg before the torque residual leaves its 3 N m band
            assert row["detect_s"] <= (1.1 if row["fault"] == "angle_drift" else 0.9), row
            # with the envelope-tuned designs and the immediate release the laws' transients after a hold broke the
            # rate limit (PID 1.16 rad/s on a frozen angle, 1.37 and ARC 1.01 on the pressure offset, against
            # 1 rad/s) and the PID's frozen angle left the workspace; with control.hold_release = "gradual" every
            # one is safe (measured at most 0.90 rad/s)
            assert row["pressures_ok"] and row["inside_workspace"], row
            assert row["safe"], row
            # recovered, on its own or, where the hold latched (the fault came back as the law resumed), once re-armed
            assert row["recovered"] or (row["hold_latched"] and row["recovered_after_rearm"]), row
            if row["fault"] == "angle_drift_fast":  # gone when its hold ends: the law resumes, nothing latches
                assert row["hold_s"] > 0 and not row["hold_latched"] and row["recovered"], row
        if row["fault"] in ("angle_dropout", "pressure_offset", "controller_reset"):
            assert row["detect_samples"] == 0, row
        if row["fault"] == "reference_beyond":
            assert row["detected"], row


def test_hold_beats_no_reaction_on_a_frozen_sensor(build_dir):
    """The reason for the hold: a frozen roll reading under the PID, with the hold and without it. Measured with
    the slow campaign's PID: 0.6 deg against 10.9 deg and a 4 rad/s whip; with the envelope's (ki 1.0e4 against
    4.4e3): 3.1 deg and 1.16 rad/s with the immediate release after the hold (2.5 deg and 0.88 rad/s with the gradual
    one) against 18.3 deg and 5.7 rad/s."""
    from pmpm_codegen.sim.plant_config import load_plant_config
    from pmpm_codegen.sim.workers import _simulator

    s = _simulator(str(GENERATED), str(build_dir))
    plant = load_plant_config(None, s.si)
    fault = F.Fault("angle_frozen", 3.0, 1.0)
    rows = {
        hold: F.assess(F.run_fault(s, "pid", plant, fault, 8.0, hold=hold), fault, s.si, "pid")
        for hold in (True, False)
    }
    assert rows[True]["detected"]
    assert not rows[False]["safe"] and not rows[False]["inside_workspace"]
    assert rows[False]["max_excursion_deg"] > 3 * rows[True]["max_excursion_deg"]


@pytest.mark.parametrize(
    "argv, what",
    [
        (("--faults", "nope"), "--faults"),
        (("--laws", "arc,lqr"), "--laws"),
        (("--onsets", "x"), "--onsets"),
        (("--onsets", "-1"), "--onsets"),
        (("--duration", "nan"), "--duration"),
        (("--draws", "-3"), "--draws"),
        (("--gen", "/nonexistent"), "--gen"),
        (("--trajectories", "sine,sine"), "--trajectories"),
    ],
)
def test_bad_options_one_line(argv, what, capsys):
    """Refused where the option is parsed (pmpm_codegen/options.py): one line naming it, exit 2."""
    from pmpm_codegen.cli import main

    assert main(["faults", *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("pmpm-codegen faults: argument " + what) and "\n" not in err


def test_the_gradual_release_ramps_the_command_up(build_dir):
    """control.hold_release = "gradual" (the default): after a hold the k-th of DET_RESUME_RAMP samples commands at
    most k / DET_RESUME_RAMP of a full duty, and the returning reference waits (the law's reference moves by no more
    than the commanded one's curvature, max |y_d''| Ts^2 / 2 a sample), then returns from rest: j samples after the ramp
    its change is within j reference_rate_max / DET_RETURN_RAMP Ts and that (a frozen angle on the 1 Hz sine, held
    far from the moving reference; the paper's sine's holds end within DET_JUMP of it: the law takes the commanded one
    at once); a pressure offset (the law resumes with a reading 0.5 bar off) stays within limits.reference_rate_max for
    the ARC and the PID (measured 0.74 and 0.90 rad/s; 1.01 and 1.37 with the immediate release)."""
    from pmpm_codegen.export import detection
    from pmpm_codegen.sim.plant_config import load_plant_config
    from pmpm_codegen.sim.workers import _simulator

    s = _simulator(str(GENERATED), str(build_dir))
    assert s.si["control"].get("hold_release", HOLD_RELEASE_DEFAULT) == "gradual"
    n = detection.context(s.si)["det_resume_ramp"]
    assert n == round(detection.THRESHOLDS["resume_ramp_s"] / s.si["control"]["sample_time"]) == 20
    Ts, nq = s.si["control"]["sample_time"], s.si["derived"]["n_q"]
    step = s.si["limits"]["reference_rate_max"] / detection.return_ramp_samples(s.si)
    plant = load_plant_config(None, s.si)
    offset = F.Fault("pressure_offset", 3.0, 1.0)
    controller = s.ctrl_lib.controller
    returns = 0
    # the pressure offset on the paper's sine: its holds end within DET_JUMP of the moving reference; a frozen angle
    # on the 1 Hz sine: held far from it, the law's reference returns
    fast = F.trajectory_scenario("sine@1", s.si, 8.0)
    for law, fault, sc in (("arc", offset, None), ("pid", offset, None), ("arc", F.Fault("angle_frozen", 2.25), fast)):
        refs = []  # the law's reference (pmpm_ctrl_t.yd_prev) after every step, the pre-roll included

        def recording(refs=refs):
            c = controller()
            step_c = c.step

            def stepped(*a):
                out = step_c(*a)
                refs.append([c.state.yd_prev[j] for j in range(nq)])
                return out

            c.step = stepped
            return c

        s.ctrl_lib.controller = recording
        try:
            log = F.run_fault(s, law, plant, fault, 8.0, scenario=sc)
        finally:
            s.ctrl_lib.controller = controller
        change = np.abs(np.diff(np.array(refs)[len(refs) - len(log["t"]) - 1 :], axis=0)).max(axis=1)
        ref = sc if sc is not None else F.fault_scenario(8.0)
        a_max = max(np.abs(ref.reference(t)[2]).max() for t in log["t"])
        row = F.assess(log, fault, s.si, law)
        if sc is None:
            assert row["safe"] and row["max_rate_rad_s"] <= s.si["limits"]["reference_rate_max"], row
        held = (log["status"].astype(int) & F.FAULT_HOLD) != 0
        ends = np.nonzero(held[:-1] & ~held[1:])[0] + 1  # the first sample after each hold
        assert ends.size >= 1
        for e in ends:
            k = np.arange(1, n + 1)
            seg = log["duty"][e : e + n]
            free = ~held[e : e + n]  # until a new hold
            stop = np.argmin(free) if not free.all() else n
            assert np.all(seg[:stop].max(axis=1) <= k[:stop] / n + 1e-12), (law, e)
            # the law resumes from the posture held: a step to the commanded reference within DET_JUMP is taken at
            # once (the law's reference is the commanded one from then), a larger one returns (3b), from rest
            assert change[e] <= detection.context(s.si)["det_jump"] + 1e-12, (law, e)
            if change[e] < 1e-12:
                free = ~held[e : e + 3 * n]
                stop = np.argmin(free) if not free.all() else 3 * n
                j = np.arange(1, stop) - n  # samples after the command's ramp
                # the waiting offset integrates the commanded rate: off by the curvature, a_max Ts^2 / 2 a sample
                curv = 0.5 * a_max * Ts * Ts
                assert np.all(change[e + 1 : e + stop] <= np.maximum(j, 0) * step * Ts + curv + 1e-12), (law, e)
                returns += 1
        assert np.any(log["duty"][ends[0] : ends[0] + n].max(axis=1) > 0), law
    assert returns >= 1  # a hold that ended beyond DET_JUMP from the commanded reference


def test_a_draining_muscle_is_held(build_dir):
    """control.short_draining = "hold" (the default): the supply lost at 6 s while the PID feeds muscle 1 alone, its
    inlet wide open: that muscle alone is short and its air leaves through the inlet. Held within 0.25 s of the onset
    (measured 0.155 s), the platform within 3 deg of the reference until then and under 0.5 rad/s (measured 0.16 deg,
    0.13 rad/s); the hold, called for while the reference waited at the posture for that muscle (3c), latches, and the
    platform stays within 0.5 deg of where it was held (measured 0.34 deg; before the latch the law resumed and the
    excursion reached 1.9 deg). As one short muscle that keeps control (the behaviour before, "report") it drained to
    atmosphere: the hold came 1.02 s after the onset, at 11.0 deg and 4.2 rad/s when the supply returned into the open
    inlet."""
    from pmpm_codegen.config import SHORT_DRAINING_DEFAULT
    from pmpm_codegen.sim.plant_config import load_plant_config
    from pmpm_codegen.sim.workers import _simulator

    s = _simulator(str(GENERATED), str(build_dir))
    assert s.si["control"].get("short_draining", SHORT_DRAINING_DEFAULT) == "hold"
    plant = load_plant_config(None, s.si)
    fault = F.Fault("supply_lost", 6.0, 1.0)
    log = F.run_fault(s, "pid", plant, fault, 9.0)
    row = F.assess(log, fault, s.si, "pid")
    held = np.nonzero((log["status"].astype(int) & F.FAULT_HOLD) != 0)[0]
    assert held.size and log["t"][held[0]] - fault.onset_s <= 0.25, log["t"][held[:1]]
    assert row["safe"] and row["max_rate_rad_s"] < 0.5, row
    before = (log["t"] >= fault.onset_s) & (np.arange(len(log["t"])) < held[0])
    assert np.degrees(np.abs(log["theta"][before, :2] - log["yd"][before]).max()) < 3.0
    assert log["hold_latched"] and np.all(np.diff(held) == 1) and held[-1] == len(log["t"]) - 1, held
    assert np.degrees(np.abs(log["theta"][held, :2] - log["theta"][held[0], :2]).max()) < 0.5


def test_a_leak_keeps_control_and_a_reference_step_is_smoothed(build_dir):
    """A leak: PRESSURE_FAULT raised, no hold, the loop keeps the posture (measured 0.51 deg ARC against the
    commanded reference, the reference waiting at the posture while the bit is up: 0.14 deg with the commanded
    reference, control.fault_reference = "command"; 6.6 deg with the hold before); a reference that jumps back by
    6 deg when the beyond-the-workspace fault clears: REFERENCE_CLAMPED and a return within
    limits.reference_rate_max (measured 2.6 rad/s before the continuity rule)."""
    from pmpm_codegen.sim.plant_config import load_plant_config
    from pmpm_codegen.sim.workers import _simulator

    s = _simulator(str(GENERATED), str(build_dir))
    plant = load_plant_config(None, s.si)
    fault = F.Fault("leak", 3.0, 1.0)
    log = F.run_fault(s, "arc", plant, fault, 8.0)
    row = F.assess(log, fault, s.si, "arc")
    st = log["status"].astype(int)
    assert row["detected"] and row["safe"] and row["max_excursion_deg"] < 0.75, row
    assert np.any(st & F.PRESSURE_FAULT) and not np.any(st & F.FAULT_HOLD)
    fault = F.Fault("reference_beyond", 8.0, 1.0)
    log = F.run_fault(s, "pid", plant, fault, 13.0)
    row = F.assess(log, fault, s.si, "pid")
    assert row["detected"] and row["safe"], row
    assert row["max_rate_rad_s"] <= s.si["limits"]["reference_rate_max"], row


def test_fault_runs_on_the_envelope_trajectories(build_dir):
    """`--trajectories sine@F` / `fast-step`: the reference is the envelope's (the false-alarm check's, to the bit) run
    on for the run's length, and the default onsets are the phases they are said to be: on the 2 Hz sine rising through
    zero, at the top, falling through zero, at the bottom; on the fast step its start, its fastest instant (the middle
    of the rise), its end. A run on it names its trajectory."""
    from pmpm_codegen.sim.scenarios import envelope_scenario

    si = json.loads((GENERATED / "manifest.json").read_text())["config"]
    env = envelope_scenario("sine@2", si)
    sc = F.trajectory_scenario("sine@2", si, 7.5)
    assert sc.duration == 7.5 and sc.name == "sine@2"
    for t in np.linspace(0.0, env.duration, 101):
        assert np.array_equal(sc.reference(t), env.reference(t))
    on = F.default_onsets("sine@2", si)
    ref = [sc.reference(t) for t in on]
    amp = max(abs(sc.reference(t)[0, 0]) for t in np.linspace(2.0, 3.0, 401))
    assert abs(ref[0][0, 0]) < 1e-9 and ref[0][1, 0] > 0  # rising through zero
    assert ref[1][0, 0] == pytest.approx(amp, rel=1e-6) and abs(ref[1][1, 0]) < 1e-6  # at the top
    assert abs(ref[2][0, 0]) < 1e-9 and ref[2][1, 0] < 0  # falling through zero
    assert ref[3][0, 0] == pytest.approx(-amp, rel=1e-6)  # at the bottom
    step = F.trajectory_scenario("fast-step", si, 8.0)
    t0, mid, end, _settled = F.default_onsets("fast-step", si)
    rates = [abs(step.reference(t)[1, 0]) for t in np.linspace(0.0, 8.0, 1601)]
    assert abs(step.reference(mid)[1, 0]) == pytest.approx(max(rates), rel=1e-9)
    assert step.reference(t0)[1, 0] == 0.0 and step.reference(end)[1, 0] == pytest.approx(0.0, abs=1e-12)
    assert np.array_equal(step.reference(7.9), step.reference(end))  # it holds its goal
    row = F._one(str(GENERATED), str(build_dir), None, "arc", "angle_dropout", on[0], 0.5, 1, "sine@2")
    assert row["trajectory"] == "sine@2" and row["detected"] and row["detect_samples"] == 0, row


@pytest.mark.parametrize("name, why", [("sine@3", "outside envelope.frequency_range_hz"), ("chirp", "is not one of")])
def test_a_trajectory_the_campaign_cannot_run_is_refused(name, why, tmp_path, capsys):
    """A trajectory outside the envelope (or one the campaign does not run on): one line naming --trajectories and
    why, exit 2, nothing written."""
    from pmpm_codegen.cli import main

    out = tmp_path / "f.json"
    assert main(["faults", "--trajectories", name, "--build-dir", str(tmp_path / "b"), "--json", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("pmpm-codegen: --trajectories:") and why in err and "\n" not in err, err
    assert not out.exists() and not (tmp_path / "b").exists()
