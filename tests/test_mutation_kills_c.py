"""Tests written to kill the C-template mutants that survived the seeded run (docs/mutation.md, "C
templates"): the design vector's range checks entry by entry, the pressure residual's fault bit when
one muscle reads high and another low, and the reference's continuity after a step, C against the
independent numpy controller over the whole return."""

from __future__ import annotations

import numpy as np
import pytest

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
