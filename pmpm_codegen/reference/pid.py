"""The oracle's PID baseline (not in the paper): docs/model.md, "The PID baseline (`pmpm_pid_law`)".

Written from that description, not from pmpm_codegen/model/baseline.py: the allocation is inverted with
``np.linalg.inv`` (the generated law uses Cramer's rule), the valve gains come from ``flow_gain`` (both valves
evaluated, the active one picked).
"""

from __future__ import annotations

import numpy as np

from .common import _f


class Pid:
    """Methods of :class:`pmpm_codegen.reference.Reference` (its attributes are set in model.py)."""

    def pid_law(self, theta, theta_dot, p, yd, yd_dot, integ, gains) -> dict:
        """PID per task channel -> torque -> forces ``T^-1 (tau, target)`` -> pressure targets -> duties.

        gains = (kp, ki, kd, integral_limit, pressure_gain). Anti-windup: the tentative integral
        ``I_w = clamp(I + Ts e, +-lim)`` makes the torque; the integral kept is ``I_w``, or ``I`` on a channel j
        where some muscle i with ``(T^-1)_ij e_j > 0`` cannot rise (target at the supply or inlet duty 1) or
        one with ``(T^-1)_ij e_j < 0`` cannot fall (target at 0 or outlet duty 1).
        """
        theta, theta_dot, p = _f(theta), _f(theta_dot), _f(p)
        yd, yd_dot, integ = _f(yd), _f(yd_dot), _f(integ)
        kp, ki, kd, lim, kpress = (float(x) for x in _f(gains))
        nq = self.n_q
        e = yd - theta[:nq]
        ed = yd_dot - theta_dot[:nq]
        integ_w = np.clip(integ + self.Ts * e, -lim, lim)
        tau = kp * e + ki * integ_w + kd * ed
        k = self.kinematics(theta)
        T, _ = self.actuation_map(k["J_p"])
        if nq == 2:
            target = np.array([tau[0], tau[1], self.pretension])
        else:
            target = tau + np.array([0.0, 0.0, self.yaw_stiffness * theta[2] + self.yaw_preload])
        T_inv = np.linalg.inv(T)
        F_star = T_inv @ target
        mf = self.muscle_force(k["x_m"], np.zeros(3))  # F_m at p = 0 is F_r, dF_dp = A_m
        p_t = np.clip((F_star - mf["F_m"]) / mf["dF_dp"], 0.0, self.p_supply)
        err = p_t - p
        u_in = np.clip(kpress * err, 0.0, 1.0)
        u_out = np.clip(-kpress * err, 0.0, 1.0)
        cannot_rise = (p_t >= self.p_supply) | (u_in >= 1.0)
        cannot_fall = (p_t <= 0.0) | (u_out >= 1.0)
        sat = cannot_rise.astype(float) - cannot_fall.astype(float)
        integ_next = integ_w.copy()
        conditional = self.si["control"].get("pid_anti_windup", "conditional") == "conditional"
        for j in range(nq if conditional else 0):
            # this sample's increment moves F*_i by (T^-1)_ij ki Ts e_j (ki > 0): into muscle i's saturation?
            if np.any(T_inv[:, j] * e[j] * sat > 0):
                integ_next[j] = integ[j]
        x3 = T @ (mf["F_m"] + mf["dF_dp"] * p)
        fg = self.flow_gain(p)
        k_act = np.where(err > 0, fg["Kq_in"], fg["Kq_out"])
        return {
            "u_in": u_in,
            "u_out": u_out,
            "integ_next": integ_next,
            "p_target": p_t,
            "x3": x3,
            "q_applied": k_act * (u_in - u_out),
        }
