"""The C controller step against the numpy reference step along a closed-loop trajectory.

Plant: the controller's own model (Eq. 1 and 4 with nominal parameters, the reference's
plant_rhs) integrated by RK4 at Ts/10, the command applied one sample late (computation delay).
Both controllers get the same samples (the plant driven by the C command); at every sample the
duties must agree to 1e-9 and the status bits exactly. A sensor fault is injected midway to take
both through rejection and recovery.
"""

from __future__ import annotations

import numpy as np

from pmpm_codegen.reference import ReferenceController, plant_rk4
from pmpm_codegen.sim.trajectory import smooth_step


def test_c_step_matches_reference_step_in_closed_loop(lib, ref):
    si = lib.manifest["config"]
    nq = si["derived"]["n_q"]
    Ts = si["control"]["sample_time"]
    c_ctrl = lib.controller()
    r_ctrl = ReferenceController(si)
    p0 = np.array(si["design"]["operating_point"]["pressure_gauge"])
    x = np.concatenate([np.zeros(6), p0])
    u = np.zeros(6)
    goal = np.radians([6.0, -4.0, 0.0])[:nq]
    worst = 0.0
    n = int(4.0 / Ts)
    for k in range(n):
        t = k * Ts
        r = smooth_step(t, np.zeros(nq), goal, 2.0, 0.2)
        theta, p = x[0:3].copy(), x[6:9].copy()
        if 150 <= k < 158:  # a sensor fault: NaN angle, then an impossible pressure
            theta[0] = np.nan if k < 154 else theta[0]
            p[1] = 9e5 if k >= 154 else p[1]
        duty_c, st_c = c_ctrl.step(theta, p, *r)
        out_r = r_ctrl.step(theta, p, *r)
        assert st_c == out_r["status"], (k, st_c, out_r["status"])
        worst = max(worst, float(np.max(np.abs(duty_c - out_r["duty"]))))
        for _ in range(10):  # the command of sample k acts from k+1 (one-sample delay)
            x = plant_rk4(ref, x, u, Ts / 10)
        u = duty_c
    assert worst < 1e-9, worst
    # and the loop did what a controller should: it tracked the step
    err = np.degrees(x[0:nq] - goal)
    assert np.all(np.abs(err) < 0.1), err


def test_a_reference_jump_returns_from_rest_in_c_and_in_numpy(lib, ref):
    """The reference's continuity (step 3b): a constant reference jumps by 0.08 rad. The law's reference stays where
    it was and returns from rest: j samples after the jump its change over the last sample is within the return's
    rate limit, which grows by limits.reference_rate_max / DET_RETURN_RAMP a sample from 0 at the jump ((j - 1) of
    those steps, exactly, while the exponential return, 0.08 rad / resume_tau = 0.16 rad/s, would be faster), and it
    moves towards the commanded reference; the C and the numpy reference agree on every duty (1e-9) and status.
    Inside the workspace and before the detector arms (0.2 s)."""
    from pmpm_codegen.export.detection import return_ramp_samples

    si = lib.manifest["config"]
    nq = si["derived"]["n_q"]
    Ts = si["control"]["sample_time"]
    step = si["limits"]["reference_rate_max"] / return_ramp_samples(si)
    c_ctrl = lib.controller()
    r_ctrl = ReferenceController(si)
    p = np.array(si["design"]["operating_point"]["pressure_gauge"])
    theta = np.zeros(3)
    sign = np.array([1.0, -1.0, 1.0])[:nq]
    worst, clamped, prev, binding = 0.0, 0, None, 0
    for k in range(38):
        yd = sign * (0.01 + (0.08 if k >= 2 else 0.0))
        r = (yd, np.zeros(nq), np.zeros(nq), np.zeros(nq))
        duty_c, st_c = c_ctrl.step(theta, p, *r)
        out_r = r_ctrl.step(theta, p, *r)
        assert st_c == out_r["status"], (k, st_c, out_r["status"])
        worst = max(worst, float(np.max(np.abs(duty_c - out_r["duty"]))))
        clamped += bool(st_c & 0x10)
        law_ref = c_ctrl.field("yd_prev")[:nq].copy()  # the reference the law got (the returning one)
        if k >= 2:
            j = k - 2  # samples since the jump
            change = (law_ref - prev) * sign  # towards the commanded reference: positive
            assert np.all(change >= -1e-15) and np.all(change <= max(j - 1, 0) * step * Ts + 1e-15), (j, change)
            if (j - 1) * step < 0.12:  # the ramp binds: the limit itself
                assert np.all(np.abs(change - max(j - 1, 0) * step * Ts) <= 1e-12), (j, change)
                binding += 1
        prev = law_ref
    assert worst < 1e-9, worst
    assert clamped >= 1  # the jump (REFERENCE_CLAMPED)
    assert binding >= 10
