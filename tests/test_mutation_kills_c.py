"""Tests written to kill the C-template mutants that survived the seeded run (docs/mutation.md, "C
templates"): the design vector's range checks entry by entry, the pressure residual's fault bit when
one muscle reads high and another low, and the reference's continuity after a step, C against the
independent numpy controller over the whole return."""

from __future__ import annotations

import numpy as np
import pytest

from pmpm_codegen.export import detection
from pmpm_codegen.model.arc import design_layout, design_vector
from pmpm_codegen.reference import ReferenceController

POSITIVE = ("kc", "k2", "k3", "eps2", "eps3")  # must be > 0 (pmpm_ctrl_set_design)


def _good(si):
    return np.array(design_vector(si["design"], si["derived"]["n_q"]), float)


def _entries(si):
    """(field, index, offset) of every entry of the design vector."""
    out = []
    for name, off, size in design_layout(si["derived"]["n_q"]):
        out += [(name, i, off + i) for i in range(size)]
    return out


def test_every_design_entry_is_checked(lib, si):
    """Each entry on its own: NaN and a negative value are refused; zero is refused exactly for the gains
    and eps (every channel, not only the first), accepted for the rest; a small positive gain is accepted;
    the pressure filter is accepted at 1 and refused just above. A refusal keeps the old vector."""
    good = _good(si)
    ctrl = lib.controller()
    ctrl.set_design(good)
    for name, i, k in _entries(si):
        for value, refused in (
            (np.nan, True),
            (-0.25, True),
            (0.0, name in POSITIVE or name == "pressure_filter"),
            (0.5, False),
        ):
            v = good.copy()
            v[k] = value
            if refused:
                with pytest.raises(ValueError):
                    ctrl.set_design(v)
                assert np.array_equal(ctrl.field("design"), good), (name, i, value)
            else:
                ctrl.set_design(v)
                ctrl.set_design(good)
    (k_pf,) = [k for name, _, k in _entries(si) if name == "pressure_filter"]
    for value, refused in ((1.0, False), (1.0 + 1e-6, True)):
        v = good.copy()
        v[k_pf] = value
        if refused:
            with pytest.raises(ValueError):
                ctrl.set_design(v)
        else:
            ctrl.set_design(v)


def test_one_muscle_high_and_one_low_is_a_pressure_fault(lib, si):
    """After the arming time, muscle 0 reads 0.5 bar more and muscle 1 0.5 bar less than a moment ago with
    no flow to explain either: the Eq. 4 residual flags both, PMPM_STATUS_PRESSURE_FAULT is raised (and,
    a muscle reading high, the hold)."""
    nq = si["derived"]["n_q"]
    ctrl = lib.controller()
    p0 = np.array(si["design"]["operating_point"]["pressure_gauge"], float)
    ref = [np.zeros(nq)] * 4
    seen = 0
    for k in range(120):
        p = p0.copy()
        if k >= 80:
            p[0] += 5e4
            p[1] -= 5e4
        _, st = ctrl.step(np.zeros(3), p, *ref)
        if k < 80:
            assert st & 0x200 == 0, (k, hex(st))  # no alarm while nothing happens
        else:
            seen |= st
    assert seen & 0x200 and seen & 0x800, hex(seen)


def test_reference_step_returns_like_the_numpy_controller(lib, si, ref):
    """A reference step far beyond one sample's travel, then a long hold, in closed loop on the controller's
    own model (the plant of tests/test_controller_loop.py): the C controller and the numpy reference
    controller (written from the same description) give the same duties at every sample, through the
    rate-limited part, the exponential return and its end (the offset set to zero below 1e-7 rad); the
    model plant raises no fault bit; the posture ends on the new set-point."""
    from pmpm_codegen.reference import plant_rk4

    nq = si["derived"]["n_q"]
    Ts = si["control"]["sample_time"]
    c_ctrl = lib.controller()
    r_ctrl = ReferenceController(si)
    p0 = np.array(si["design"]["operating_point"]["pressure_gauge"], float)
    x = np.concatenate([np.zeros(6), p0])
    u = np.zeros(6)
    goal = np.radians([2.0, -1.5, 0.0][:nq])
    worst, offsets = 0.0, []
    for k in range(int(8.0 / Ts)):
        r = [goal if k >= 40 else np.zeros(nq), np.zeros(nq), np.zeros(nq), np.zeros(nq)]
        theta, p = x[0:3].copy(), x[6:9].copy()
        duty_c, st_c = c_ctrl.step(theta, p, *r)
        out = r_ctrl.step(theta, p, *r)
        assert st_c & 0xE00 == 0, (k, hex(st_c))
        assert st_c == out["status"], (k, hex(st_c), hex(out["status"]))
        worst = max(worst, float(np.max(np.abs(duty_c - out["duty"]))))
        offsets.append(np.abs(c_ctrl.field("resume_off")).max())
        for _ in range(10):
            x = plant_rk4(ref, x, u, Ts / 10)
        u = duty_c
    assert worst < 1e-9, worst
    assert offsets[41] > 0.01 and offsets[-1] == 0.0, (offsets[41], offsets[-1])  # the step was smoothed, and ended
    assert np.all(np.abs(np.degrees(x[0:nq] - goal)) < 0.1), np.degrees(x[0:nq] - goal)


def test_pid_mode_wires_the_law_as_exported(lib, si, ref):
    """PID mode of pmpm_ctrl_step in closed loop on the controller's own model: every sample's duties are
    the exported pmpm_pid_law (checked on its own by the identities) evaluated on the measured posture,
    the observer's velocity estimate xe[3:6], the filtered pressures, the reference and the integral the
    step started from: the step passes the law the right arrays (1e-12)."""
    from pmpm_codegen.reference import plant_rk4
    from pmpm_codegen.sim.trajectory import smooth_step

    nq = si["derived"]["n_q"]
    Ts = si["control"]["sample_time"]
    c = lib.controller()
    lib.lib.pmpm_ctrl_set_mode(c.state, 2)
    gains = np.array([si["pid"][k] for k in ("kp", "ki", "kd", "integral_limit", "pressure_gain")], float)
    p0 = np.array(si["design"]["operating_point"]["pressure_gauge"], float)
    x = np.concatenate([np.zeros(6), p0])
    u = np.zeros(6)
    worst, moved = 0.0, 0.0
    for k in range(int(2.0 / Ts)):
        r = smooth_step(k * Ts, np.zeros(nq), np.radians([4.0, -3.0, 0.0][:nq]), 1.0, 0.3)
        theta, p = x[0:3].copy(), x[6:9].copy()
        integ = c.field("integ").copy()
        duty, st = c.step(theta, p, *r)
        assert st & 0xE07 == 0, (k, hex(st))
        law = lib.call("pmpm_pid_law", theta, c.field("xe")[3:6], c.field("p_f"), r[0], r[1], integ, gains)
        worst = max(worst, float(np.max(np.abs(duty - np.concatenate([law["u_in"], law["u_out"]])))))
        moved = max(moved, float(np.max(np.abs(c.field("xe")[3:6]))))
        for _ in range(10):
            x = plant_rk4(ref, x, u, Ts / 10)
        u = duty
    assert moved > 0.01 and worst < 1e-12, (moved, worst)


def test_detector_pressure_residual_follows_eq4(lib, si, ref):
    """The detector's pressure residual (pmpm_controller.c detect, eq4_change) against Eq. 4 evaluated here in numpy
    with the model's constants at home (export/detection.context, each checked against the model in
    tests/test_faults.py): in closed loop on the controller's own model with a moving reference, at every sample
    after the first, from the state the step started from, R' = P_LEAK R + (p - p_prev) - pred and
    S' = P_LEAK S + P_REL |pred| + (P_WORK_QUIET + P_WORK_GAIN E) |w|, M' = P_LEAK M + (p - p_prev) (the measured
    changes' sum a short muscle's draining is judged by), where
    pred = (FLOW q_(k-2) - WORK (p_prev + p_atm)(3 c2 - 1) eps_dot) / V, eps_dot = J_p0 theta_dot^ / L0 (the
    observer's rate of this sample), c2 = (1 - eps)^2 cos^2 a0, V = VK (1 - eps)(1 - c2) + V_dead; relative 1e-9
    of the largest term. The volume work's part must matter (it reaches 10 % of the flow's)."""
    from pmpm_codegen.reference import plant_rk4
    from pmpm_codegen.sim.trajectory import smooth_step

    c = detection.context(si)
    nq = si["derived"]["n_q"]
    Ts = si["control"]["sample_time"]
    jpl = np.array(c["det_jpl"]).reshape(3, 3)
    ctrl = lib.controller()
    p0 = np.array(si["design"]["operating_point"]["pressure_gauge"], float)
    x = np.concatenate([np.zeros(6), p0])
    u = np.zeros(6)
    worst, work_max, flow_max, checked = 0.0, 0.0, 0.0, 0
    for k in range(int(1.5 / Ts)):
        r = smooth_step(k * Ts, np.zeros(nq), np.radians([4.0, -3.0, 0.0][:nq]), 0.2, 0.5)
        theta, p = x[0:3].copy(), x[6:9].copy()
        before = {f: ctrl.field(f).copy() for f in ("det_r", "det_s", "det_m", "det_q", "det_p_prev")}
        n0 = int(ctrl.state.det_n)
        duty, st = ctrl.step(theta, p, *r)
        if n0 > 0 and st & 0x7 == 0:
            one = np.array(c["det_one0"]) - jpl @ theta
            eps_dot = jpl @ ctrl.field("xe")[3:6]
            c2 = one * one * c["det_cos2"]
            v = c["det_vk"] * one * (1.0 - c2) + c["det_vdead"]
            w = c["det_work"] * (before["det_p_prev"] + c["det_patm"]) * (3.0 * c2 - 1.0) * eps_dot / v
            flow = c["det_flow"] * before["det_q"][3:6] / v
            pred = flow - w
            r_want = c["det_p_leak"] * before["det_r"] + (p - before["det_p_prev"]) - pred
            p_work = c["det_p_work_quiet"] + c["det_p_work_gain"] * float(ctrl.state.det_env)
            s_want = c["det_p_leak"] * before["det_s"] + c["det_p_rel"] * np.abs(pred) + p_work * np.abs(w)
            scale = max(1.0, np.abs(before["det_r"]).max(), np.abs(p - before["det_p_prev"]).max(), np.abs(pred).max())
            worst = max(worst, np.abs(ctrl.field("det_r") - r_want).max() / scale)
            worst = max(worst, np.abs(ctrl.field("det_s") - s_want).max() / max(1.0, np.abs(s_want).max()))
            m_want = c["det_p_leak"] * before["det_m"] + (p - before["det_p_prev"])
            worst = max(worst, np.abs(ctrl.field("det_m") - m_want).max() / max(1.0, np.abs(m_want).max()))
            work_max, flow_max = max(work_max, np.abs(w).max()), max(flow_max, np.abs(flow).max())
            checked += 1
        for _ in range(10):
            x = plant_rk4(ref, x, u, Ts / 10)
        u = duty
    assert checked > 200 and work_max > 0.1 * flow_max > 0, (checked, work_max, flow_max)
    assert worst < 1e-9, worst


def _first_pressure_fault(lib, si, readings, before_step=lambda ctrl, k: None):
    """The C controller at home (reference 0) fed ``readings(k)`` for 100 samples: no fault bit in the first 80 (the
    arming time and a quiet start), then the status of the first sample that raises PRESSURE_FAULT (None if none
    does) and the controller; ``before_step(ctrl, k)`` may write its state before each step."""
    nq = si["derived"]["n_q"]
    ctrl = lib.controller()
    ref = [np.zeros(nq)] * 4
    for k in range(100):
        before_step(ctrl, k)
        _, st = ctrl.step(np.zeros(3), readings(k), *ref)
        if k < 80:
            assert st & 0xE00 == 0, (k, hex(st))
        elif st & 0x200:
            return st, ctrl
    return None, ctrl


@pytest.mark.parametrize("short", [(0,), (0, 1), (0, 1, 2)])
def test_short_muscles_are_held_when_more_than_one_or_draining(lib, si, short):
    """After the arming time, the muscles of ``short`` read 0.5 bar less than a moment ago with no flow to explain it:
    on the first sample that raises PMPM_STATUS_PRESSURE_FAULT (before the torque residual's count can raise the
    posture fault), the hold (PMPM_STATUS_FAULT_HOLD) is set: by detect's rule "more than one muscle short" for two
    and three, and for one alone because its reading fell by more than P_ABS in the residual's window (it drains;
    control.short_draining = "hold"). One muscle short that keeps its pressure (the law feeds a leak, a blocked inlet)
    keeps control: tests/test_faults.py, the leak."""
    p0 = np.array(si["design"]["operating_point"]["pressure_gauge"], float)

    def readings(k):
        p = p0.copy()
        if k >= 80:
            p[list(short)] -= 5e4
        return p

    first, ctrl = _first_pressure_fault(lib, si, readings)
    assert first is not None and first & 0x400 == 0, hex(first or 0)
    assert first & 0x800, (short, hex(first))
    assert (len(short) > 1) or ctrl.field("det_m")[short[0]] < -detection.THRESHOLDS["p_abs"], ctrl.field("det_m")


@pytest.mark.parametrize("short", [(0,), (0, 1)])
def test_short_muscles_that_keep_their_pressure_hold_when_more_than_one(lib, si, short):
    """Blocked inlets: after the arming time the flow history says the muscles of ``short`` were fed (det_q written
    before each step: Eq. 4 predicts a 30 kPa rise a sample) while their readings stay where they were, so they are
    short of the prediction and not draining (det_m stays 0): detect's hold comes from its count alone, exactly when
    more than one muscle is short; one alone keeps control (PRESSURE_FAULT without FAULT_HOLD)."""
    c = detection.context(si)
    p0 = np.array(si["design"]["operating_point"]["pressure_gauge"], float)
    one = np.array(c["det_one0"])
    c2 = one * one * c["det_cos2"]
    v = c["det_vk"] * one * (1.0 - c2) + c["det_vdead"]
    q = 3.0e4 * v / c["det_flow"]  # kg/s: the flow Eq. 4 turns into a 30 kPa rise over a sample, at home

    def feed(ctrl, k):
        if k >= 80:
            for i in short:
                ctrl.state.det_q[i] = ctrl.state.det_q[3 + i] = q[i]

    first, ctrl = _first_pressure_fault(lib, si, lambda k: p0, feed)
    assert first is not None and first & 0x400 == 0, hex(first or 0)
    assert np.all(np.abs(ctrl.field("det_m")) < detection.THRESHOLDS["p_abs"]), ctrl.field("det_m")
    assert bool(first & 0x800) == (len(short) > 1), (short, hex(first))


def test_observer_restarts_after_more_than_reset_after_rejected_samples(lib, si):
    """observer.reset_after N: after N rejected samples in a row (a NaN angle) the observer runs on; after N + 1 it
    restarts from the measurement (PMPM_STATUS_OBSERVER_RESET, 0x040, on the next accepted sample). invalid_count
    (pmpm_ctrl_t: consecutive rejected samples) counts them and an accepted sample sets it back to 0."""
    nq = si["derived"]["n_q"]
    n_reset = si["observer"]["reset_after"]
    ref = [np.zeros(nq)] * 4
    p0 = np.array(si["design"]["operating_point"]["pressure_gauge"], float)
    for burst, restarts in ((n_reset, False), (n_reset + 1, True)):
        ctrl = lib.controller()
        for _ in range(10):
            _, st = ctrl.step(np.zeros(3), p0, *ref)
        assert st & 0x040 == 0 and int(ctrl.state.invalid_count) == 0
        for k in range(burst):
            _, st = ctrl.step(np.array([np.nan, 0.0, 0.0]), p0, *ref)
            assert int(ctrl.state.invalid_count) == k + 1
        _, st = ctrl.step(np.zeros(3), p0, *ref)
        assert bool(st & 0x040) == restarts, (burst, hex(st))
        assert int(ctrl.state.invalid_count) == 0


def test_traj_to_input_is_the_programs_four_rows(lib):
    """pmpm_traj_to_input fills the controller input's yd, yd_dot, yd_ddot, yd_dddot with the four rows of
    pmpm_traj_eval (itself checked against Python in tests/test_firmware.py), channel by channel, exactly, on a
    sinusoid whose channels differ in every derivative."""
    ffi, c = lib.ffi, lib.lib
    nq = lib.n_q
    traj = ffi.new(
        "pmpm_traj_t *",
        {
            "kind": 2,
            "start": [0.01, -0.02, 0.03][:nq],
            "amplitude": [0.05, 0.02, 0.01][:nq],
            "period": 2.5,
            "phase": [0.3, -1.0, 2.0][:nq],
            "rise_time": 1.0,
        },
    )
    ref = ffi.new(f"pmpm_real[{4 * nq}]")
    inp = ffi.new("pmpm_ctrl_input_t *")
    for t in np.linspace(0.0, 3.0, 31):
        c.pmpm_traj_eval(traj, t, ref)
        c.pmpm_traj_to_input(traj, t, inp)
        rows = np.array(ffi.unpack(ref, 4 * nq)).reshape(4, nq)
        got = np.array([ffi.unpack(getattr(inp, f), nq) for f in ("yd", "yd_dot", "yd_ddot", "yd_dddot")])
        assert np.array_equal(got, rows), (t, got, rows)
        assert len({float(x) for x in rows.ravel()}) == rows.size  # every entry distinct: a wrong index shows


def test_detector_torque_residual_is_the_measured_minus_the_models(lib, si, ref):
    """The detector's torque residual (detect, Eq. 1 at home): per task channel e = x3 - c_s0 theta_dot^ -
    I_c0 theta_ddot^ (the law's x3, the observer's rate and acceleration of this sample; I_c0 and c_s0 from
    export/detection.context, checked against the model in tests/test_faults.py), its slow baseline
    b' = b + TAU_BETA (e - b) (b = e at a (re)start) and det_tau = e - b', in numpy from the state the step started
    from, in closed loop on a moving reference with three samples of a wrong angle reading; relative 1e-9 of the largest
    term; and det_tau_n, the count of consecutive samples out of band, by its rule (exact)."""
    from pmpm_codegen.reference import plant_rk4
    from pmpm_codegen.sim.trajectory import smooth_step

    c = detection.context(si)
    nq = si["derived"]["n_q"]
    Ts = si["control"]["sample_time"]
    count = c["det_tau_count"]
    ic0 = np.array(c["det_ic0"]).reshape(nq, nq)
    cs0 = np.array(c["det_cs0"])[:nq]
    ctrl = lib.controller()
    p0 = np.array(si["design"]["operating_point"]["pressure_gauge"], float)
    x = np.concatenate([np.zeros(6), p0])
    u = np.zeros(6)
    worst, rate_part, checked, outs = 0.0, 0.0, 0, set()
    for k in range(int(1.5 / Ts)):
        r = smooth_step(k * Ts, np.zeros(nq), np.radians([4.0, -3.0, 0.0][:nq]), 0.2, 0.5)
        base = ctrl.field("det_base").copy()
        n0, tau_n0 = int(ctrl.state.det_n), int(ctrl.state.det_tau_n)
        theta = x[0:3].copy()
        if 150 <= k < 153:  # three samples of a measured angle 3 deg off: the torque residual leaves its band
            theta[0] += 0.05
        duty, st = ctrl.step(theta, x[6:9].copy(), *r)
        if st & 0x7 == 0:
            # det_tau_n: consecutive samples with a channel out of band (TAU_ABS + the motion part det_env), capped
            out = bool(np.any(np.abs(ctrl.field("det_tau")[:nq]) > c["det_tau_abs"] + float(ctrl.state.det_env)))
            assert int(ctrl.state.det_tau_n) == (min(tau_n0 + 1, count) if out else 0), (k, tau_n0, out)
            outs.add(out)
            xe = ctrl.field("xe")
            e = ctrl.field("x3")[:nq] - cs0 * xe[3 : 3 + nq] - ic0 @ xe[6 : 6 + nq]
            b = e if n0 == 0 else base[:nq] + c["det_tau_beta"] * (e - base[:nq])
            scale = max(1e-3, np.abs(ctrl.field("x3")[:nq]).max(), np.abs(e).max())
            worst = max(worst, np.abs(ctrl.field("det_base")[:nq] - b).max() / scale)
            worst = max(worst, np.abs(ctrl.field("det_tau")[:nq] - (e - b)).max() / scale)
            rate_part = max(rate_part, np.abs(cs0 * xe[3 : 3 + nq]).max() / scale)
            checked += 1
        for _ in range(10):
            x = plant_rk4(ref, x, u, Ts / 10)
        u = duty
    assert checked > 200 and rate_part > 1e-3 and outs == {False, True}, (checked, rate_part, outs)
    assert worst < 1e-9, worst


def test_smoothstep7_writes_every_order_outside_its_ramp(lib):
    """pmpm_traj_smoothstep7 before and after its ramp (s <= 0, s >= 1) writes all four orders, whatever the
    buffer held (filled with NaN before each call): 0, 0, 0, 0 and 1, 0, 0, 0 as sim.trajectory.smoothstep7 gives,
    exactly; inside the ramp, the Python reference to 1e-12."""
    from pmpm_codegen.sim.trajectory import smoothstep7

    ffi, c = lib.ffi, lib.lib
    f = ffi.new("pmpm_real[4]")
    for s in (-1.0, -0.2, 0.0, 0.3, 0.5, 0.9, 1.0, 1.5):
        for i in range(4):
            f[i] = float("nan")
        c.pmpm_traj_smoothstep7(s, f)
        got, want = np.array(ffi.unpack(f, 4)), np.asarray(smoothstep7(s), float).ravel()
        if 0.0 < s < 1.0:
            assert np.allclose(got, want, rtol=1e-12, atol=1e-12), (s, got, want)
        else:
            assert np.array_equal(got, want), (s, got, want)


def test_the_detector_starts_from_zero_sums(lib, si):
    """At a (re)start (the first accepted sample, and the first after a rejected one) the detector's leaky sums R,
    S and M are 0 (pmpm_controller.c detect: the residuals run from there) and its baseline is the residual itself."""
    nq = si["derived"]["n_q"]
    ref = [np.zeros(nq)] * 4
    p0 = np.array(si["design"]["operating_point"]["pressure_gauge"], float)
    ctrl = lib.controller()
    for k in range(12):
        theta = np.array([np.nan, 0.0, 0.0]) if k == 6 else np.array([0.001 * k, 0.0, 0.0])
        ctrl.step(theta, p0 + 1e3 * k, *ref)
        if k in (0, 7):
            assert np.array_equal(ctrl.field("det_r"), np.zeros(3)), (k, ctrl.field("det_r"))
            assert np.array_equal(ctrl.field("det_s"), np.zeros(3)), (k, ctrl.field("det_s"))
            assert np.array_equal(ctrl.field("det_m"), np.zeros(3)), (k, ctrl.field("det_m"))
            assert np.array_equal(ctrl.field("det_tau")[:nq], np.zeros(nq)), (k, ctrl.field("det_tau"))
        elif k != 6:
            assert np.any(ctrl.field("det_r") != 0.0), k  # the sums do move once running


def test_pid_mode_reports_an_estimate_on_its_bound_only_then(lib, si):
    """In PID mode the ARC's estimates are kept, not learnt, and PMPM_STATUS_PARAM_AT_BOUND (0x100) says whether one
    of them sits on its projection bound: clear with the nominal estimates (inside their bounds), set when one
    beta_p or beta_tau entry is put beyond its upper or its lower bound (1e30, -1e30)."""
    nq = si["derived"]["n_q"]
    ref = [np.zeros(nq)] * 4
    p0 = np.array(si["design"]["operating_point"]["pressure_gauge"], float)
    for field, value in ((None, None), ("beta_p", 1e30), ("beta_p", -1e30), ("beta_tau", 1e30), ("beta_tau", -1e30)):
        ctrl = lib.controller()
        lib.lib.pmpm_ctrl_set_mode(ctrl.state, 2)
        if field:
            getattr(ctrl.state, field)[0] = value
        for _ in range(3):
            _, st = ctrl.step(np.zeros(3), p0, *ref)
        assert bool(st & 0x100) == (field is not None), (field, value, hex(st))


def test_drc_mode_reports_an_estimate_sitting_on_its_bound(lib, si):
    """In DRC mode the estimates are not adapted (their Euler step is zero) but still pass the commit's clamp: an
    estimate put exactly on its lower or upper bound (derived beta_p_min / _max, beta_tau_min / _max) stays there
    and PMPM_STATUS_PARAM_AT_BOUND (0x100) is raised on every sample; with the nominal estimates it is not."""
    nq = si["derived"]["n_q"]
    d = si["derived"]
    ref = [np.zeros(nq)] * 4
    p0 = np.array(si["design"]["operating_point"]["pressure_gauge"], float)
    cases = [(None, 0, None)]
    for field in ("beta_p", "beta_tau"):
        cases += [(field, 0, d[f"{field}_min"][0]), (field, 0, d[f"{field}_max"][0])]
    for field, i, value in cases:
        ctrl = lib.controller()
        lib.lib.pmpm_ctrl_set_mode(ctrl.state, 1)
        if field:
            getattr(ctrl.state, field)[i] = value
        for _ in range(3):
            _, st = ctrl.step(np.zeros(3), p0, *ref)
            assert bool(st & 0x100) == (field is not None), (field, value, hex(st))
        if field:
            assert ctrl.field(field)[i] == value


def _settled_at_home(lib, si):
    """A controller after 5 samples at home (reference 0, the operating point's pressures): (ctrl, p0, ref)."""
    nq = si["derived"]["n_q"]
    ref = [np.zeros(nq)] * 4
    p0 = np.array(si["design"]["operating_point"]["pressure_gauge"], float)
    ctrl = lib.controller()
    for _ in range(5):
        ctrl.step(np.zeros(3), p0, *ref)
    return ctrl, p0, ref


@pytest.mark.parametrize("field", ["beta_p", "beta_tau"])
def test_a_non_finite_law_alone_gives_the_safe_command(lib, si, field):
    """An estimate made NaN (the observer's state still finite): the law's signal is not finite, so the step returns
    the safe command (every duty 0) with PMPM_STATUS_NUMERIC (0x020), and restarts the detector (det_n 0), though
    nothing else is wrong (command_finite: the law's signal, the flows or x3, or the observer's state)."""
    ctrl, p0, ref = _settled_at_home(lib, si)
    getattr(ctrl.state, field)[0] = float("nan")
    duty, st = ctrl.step(np.zeros(3), p0, *ref)
    assert np.all(np.isfinite(ctrl.field("xe")))
    assert st & 0x020 and np.array_equal(duty, np.zeros(6)) and int(ctrl.state.det_n) == 0, (hex(st), duty)


def test_a_non_finite_observer_restarts_from_the_next_measurement(lib, si):
    """The observer's state made NaN: that sample gives the safe command with PMPM_STATUS_NUMERIC, and the next one
    restarts the observer from the measurement (PMPM_STATUS_OBSERVER_RESET 0x040, xe finite again, no NUMERIC)."""
    ctrl, p0, ref = _settled_at_home(lib, si)
    ctrl.state.xe[3] = float("nan")
    duty, st = ctrl.step(np.zeros(3), p0, *ref)
    assert st & 0x020 and np.array_equal(duty, np.zeros(6)), hex(st)
    _, st = ctrl.step(np.array([0.01, 0.0, 0.0]), p0, *ref)
    assert st & 0x040 and not st & 0x020 and np.all(np.isfinite(ctrl.field("xe"))), hex(st)
    assert ctrl.field("xe")[0] == 0.01
