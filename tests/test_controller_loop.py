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
