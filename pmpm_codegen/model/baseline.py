"""The PID baseline of the comparison (not in the paper): what a practitioner would tune instead.

Cascade: a PID on the posture error per task channel gives the torque tau* (N m); the same actuation
map as the ARC allocates it, with the pretension, to muscle forces F* = T^-1 (tau*, F_pre); the muscle
model (Eq. 2) turns them into pressure targets p* = (F* - F_r) / A_m; an inner proportional loop opens
the inlet or the outlet valve, u = sat(k_p (p* - p)). The derivative uses the observer's velocity.
Anti-windup: the integral is clamped to +-integral_limit.

The gains (kp, ki, kd, integral_limit, pressure_gain) are inputs, not folded constants, so that the
baseline can be tuned on the simulator without regenerating; the controller starts from [pid].
"""

from __future__ import annotations

import sympy as sp

from . import actuator, kinematics
from .graph import Graph

GAIN_NAMES = ("kp", "ki", "kd", "integral_limit", "pressure_gain")


def pid_law(g: Graph, th, x2, p, yd, yd_dot, integ, gains, si: dict):
    """Returns (u_in[3], u_out[3], integ_next[nq], p_target[3], x3[3], q_applied[3]); gains as in GAIN_NAMES.

    x3 = T F(theta, p) and q_applied = K u_in - K u_out (Eq. 25, the active valve's gain) are not
    part of the law: the controller's fault detection reads them (the same quantities the ARC step
    outputs), so that the PID needs no separate flow-gain function."""
    pid = dict(zip(GAIN_NAMES, gains))
    nq = si["derived"]["n_q"]
    Ts = si["control"]["sample_time"]
    lim = pid["integral_limit"]
    kin = kinematics.kinematics(g, th, si)
    e = sp.Matrix([yd[j] - th[j] for j in range(nq)])
    ed = sp.Matrix([yd_dot[j] - x2[j] for j in range(nq)])
    integ_next = sp.Matrix([g.define(f"I{j}", sp.Min(sp.Max(integ[j] + Ts * e[j], -lim), lim)) for j in range(nq)])
    tau = [g.define(f"tau{j}", pid["kp"] * e[j] + pid["ki"] * integ_next[j] + pid["kd"] * ed[j]) for j in range(nq)]
    if nq == 2:
        target = sp.Matrix(tau + [si["control"]["pretension"]])
    else:
        pl = si["platform"]
        target = sp.Matrix(tau) + sp.Matrix([0, 0, pl["yaw_stiffness"] * th[2] + pl["yaw_preload"]])
    Tmap = actuator.actuation_map(g, kin, si)
    F_star = g.solve("Fs", Tmap, target)  # T^-1 target
    mus = actuator.muscle_force(g, kin.eps, sp.zeros(3, 1), si)  # F at p = 0 is F_r
    p_s = si["air"]["supply_pressure"]
    p_t = sp.Matrix([g.define(f"pt{i}", sp.Min(sp.Max((F_star[i] - mus.F[i]) / mus.A_m[i], 0), p_s)) for i in range(3)])
    k = pid["pressure_gain"]
    u_in = sp.Matrix([g.define(f"uin{i}", sp.Min(sp.Max(k * (p_t[i] - p[i]), 0), 1)) for i in range(3)])
    u_out = sp.Matrix([g.define(f"uout{i}", sp.Min(sp.Max(-k * (p_t[i] - p[i]), 0), 1)) for i in range(3)])
    x3 = sp.Matrix(
        [g.define(f"x3_{j}", sum(Tmap[j, i] * (mus.F[i] + mus.A_m[i] * p[i]) for i in range(3))) for j in range(3)]
    )
    k_act = actuator.active_valve_gains(g, p, [p_t[i] - p[i] > 0 for i in range(3)], si)
    q_app = sp.Matrix([g.define(f"qapp{i}", k_act[i] * (u_in[i] - u_out[i])) for i in range(3)])
    return u_in, u_out, integ_next, p_t, x3, q_app
