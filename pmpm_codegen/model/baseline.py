"""The PID baseline of the comparison (not in the paper): what a practitioner would tune instead.

Cascade: a PID on the posture error per task channel gives the torque tau* (N m); the same actuation
map as the ARC allocates it, with the pretension, to muscle forces F* = T^-1 (tau*, F_pre); the muscle
model (Eq. 2) turns them into pressure targets p* = (F* - F_r) / A_m; an inner proportional loop opens
the inlet or the outlet valve, u = sat(k_p (p* - p)). The derivative uses the observer's velocity.

Anti-windup, two parts. (1) The clamp: the integral stays within +-integral_limit. (2) Conditional
integration (clamping by direction; Astrom & Hagglund, "Advanced PID Control", 2006, on integrator windup): channel j
keeps this sample's increment Ts e_j only if none of the muscles its torque drives is saturated in the
direction that increment pushes it. The increment changes the force targets by dF*_i = (T^-1)_ij ki Ts e_j;
muscle i cannot follow upwards when its pressure target is clamped at the supply or the inner loop's inlet
is fully open (k_p (p*_i - p_i) >= 1: the pressure error is beyond what the valve closes in a sample), nor
downwards when the target is clamped at 0 or the outlet is fully open. Then the posture error is not the
integrator's to remove: integrating it only stores a command the actuation cannot deliver, released as an
overshoot when the actuation recovers (docs/design-notes.md, "PID anti-windup", with what it does and does not fix).
Chosen over back-calculation because the actuation's limit here is not a torque: the pressure loop
saturates on a rate (the valve's full flow) and the allocation mixes the three muscles, so there is no
achievable torque to feed back without a model of the valve, while the saturation itself is exactly known
(the duties and targets the law has just computed); and it has no tracking gain to tune. The rule reads
only this sample's command: the torque uses the tentative integral (the unconstrained law's, as before),
the state keeps it or the previous one, so nothing is circular and the fault-free law is unchanged
wherever no muscle saturates against the integral's direction. control.pid_anti_windup = "clamp" keeps the clamp
alone (configs/twisted_rpy.toml: its board budget has no room for the rule).

The gains (kp, ki, kd, integral_limit, pressure_gain) are inputs, not folded constants, so that the
baseline can be tuned on the simulator without regenerating; the controller starts from [pid].
"""

from __future__ import annotations

import sympy as sp

from ..config import PID_ANTI_WINDUP_DEFAULT
from . import actuator, kinematics
from .graph import Graph

GAIN_NAMES = ("kp", "ki", "kd", "integral_limit", "pressure_gain")


def pid_law(g: Graph, th, x2, p, yd, yd_dot, integ, gains, si: dict):
    """Returns (u_in[3], u_out[3], integ_next[nq], p_target[3], x3[3], q_applied[3]); gains as in GAIN_NAMES.

    integ_next is integ + Ts e clamped to +-integral_limit, or, on a channel whose increment pushes a saturated
    muscle further into its saturation (the module's docstring), integ unchanged; the torque of this sample uses
    the former in either case.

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
    integ_w = [g.define(f"I{j}", sp.Min(sp.Max(integ[j] + Ts * e[j], -lim), lim)) for j in range(nq)]
    tau = [g.define(f"tau{j}", pid["kp"] * e[j] + pid["ki"] * integ_w[j] + pid["kd"] * ed[j]) for j in range(nq)]
    if nq == 2:
        target = sp.Matrix(tau + [si["control"]["pretension"]])
    else:
        pl = si["platform"]
        target = sp.Matrix(tau) + sp.Matrix([0, 0, pl["yaw_stiffness"] * th[2] + pl["yaw_preload"]])
    Tmap = actuator.actuation_map(g, kin, si)
    F_star, adj, rdet = g.solve_adjugate("Fs", Tmap, target)  # T^-1 target; T^-1 = adj / det
    mus = actuator.muscle_force(g, kin.eps, sp.zeros(3, 1), si)  # F at p = 0 is F_r
    p_s = si["air"]["supply_pressure"]
    p_t = sp.Matrix([g.define(f"pt{i}", sp.Min(sp.Max((F_star[i] - mus.F[i]) / mus.A_m[i], 0), p_s)) for i in range(3)])
    k = pid["pressure_gain"]
    u_in = sp.Matrix([g.define(f"uin{i}", sp.Min(sp.Max(k * (p_t[i] - p[i]), 0), 1)) for i in range(3)])
    u_out = sp.Matrix([g.define(f"uout{i}", sp.Min(sp.Max(-k * (p_t[i] - p[i]), 0), 1)) for i in range(3)])
    if si["control"].get("pid_anti_windup", PID_ANTI_WINDUP_DEFAULT) == "clamp":  # the clamp alone
        integ_next = integ_w
    else:
        # conditional integration: sat_i = 1 where muscle i cannot rise (p*_i at the supply, or k_p (p*_i - p_i) >= 1:
        # the inlet fully open), -1 where it cannot fall (p*_i at 0, or the outlet fully open), else 0, written as
        # p*_i >= min(p_s, p_i + 1/k_p) and p*_i <= max(0, p_i - 1/k_p); channel j's increment Ts e_j moves F*_i by
        # (T^-1)_ij ki Ts e_j = adj_ij e_j / det ki Ts: blocked where that pushes a saturated muscle further
        r = g.define("rpg", 1 / k)
        sat = [
            g.define(
                f"sat{i}",
                sp.Piecewise((1, p_t[i] >= sp.Min(p_s, p[i] + r)), (0, True))
                - sp.Piecewise((1, p_t[i] <= sp.Max(0, p[i] - r)), (0, True)),
            )
            for i in range(3)
        ]
        integ_next = []
        for j in range(nq):
            s_j = g.define(f"Isgn{j}", e[j] * rdet)
            push = g.define(f"Ipush{j}", sp.Max(*[adj[i, j] * sat[i] * s_j for i in range(3)]))
            integ_next.append(g.define(f"In{j}", sp.Piecewise((integ[j], push > 0), (integ_w[j], True))))
    integ_next = sp.Matrix(integ_next)
    x3 = sp.Matrix(
        [g.define(f"x3_{j}", sum(Tmap[j, i] * (mus.F[i] + mus.A_m[i] * p[i]) for i in range(3))) for j in range(3)]
    )
    k_act = actuator.active_valve_gains(g, p, [p_t[i] - p[i] > 0 for i in range(3)], si)
    q_app = sp.Matrix([g.define(f"qapp{i}", k_act[i] * (u_in[i] - u_out[i])) for i in range(3)])
    return u_in, u_out, integ_next, p_t, x3, q_app
