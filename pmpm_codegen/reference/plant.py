"""The controller's model as a plant: its right-hand side (Eq. 1, 4) and one RK4 step of it."""

from __future__ import annotations

import numpy as np

from .common import _f


class Plant:
    """Methods of :class:`pmpm_codegen.reference.Reference` (its attributes are set in model.py)."""

    def plant_rhs(self, theta, theta_dot, p, u_in, u_out, d_p=None, beta_p=None, beta_tau=None) -> tuple:
        """``(theta_dot, theta_ddot, p_dot)`` of the nominal model.

        Eq. 1: ``theta_ddot = I_p^-1 (J_p^T F - B_p theta_dot - tau_r - d_p)``, c_s = beta_p[:3] if given
        (else nominal); Eq. 4 with ``q_m = K_in u_in - K_out u_out`` and lambda_a = beta_tau[0:3],
        lambda_b = beta_tau[3:6] if given (else nominal). d_pn of beta_p and d_taun of beta_tau are not used.
        """
        theta, theta_dot, p = _f(theta), _f(theta_dot), _f(p)
        c_s = self.c_s_nominal if beta_p is None else _f(beta_p)[:3]
        bt = self.beta_tau_nominal if beta_tau is None else _f(beta_tau)
        d_p = np.zeros(3) if d_p is None else _f(d_p)
        kin = self._kin(theta)
        I_p = self._inertia(kin)
        F = self.muscle_force(kin["x_m"], p)["F_m"]
        G = kin["G"]
        B_p = G.T @ np.diag(c_s) @ G
        theta_ddot = np.linalg.solve(I_p, kin["J_p"].T @ F - B_p @ theta_dot - self.tau_r(theta) - d_p)
        fg = self.flow_gain(p)
        q_m = fg["Kq_in"] * _f(u_in) - fg["Kq_out"] * _f(u_out)
        p_dot = self.pressure_rate(theta, theta_dot, p, q_m, bt[0:3], bt[3:6])
        return theta_dot.copy(), theta_ddot, p_dot


def plant_rk4(ref, x, duty, h: float) -> np.ndarray:
    """One RK4 step of length h of the nominal plant (``ref.plant_rhs``, ref a Reference) for
    x = (theta, theta_dot, p), duty[6] held.

    Used by the closed-loop tests, the firmware's recorded input sequence and the benchmark.
    """
    x, duty = _f(x), _f(duty)

    def f(s):
        a, b, c = ref.plant_rhs(s[0:3], s[3:6], s[6:9], duty[:3], duty[3:])
        return np.concatenate([a, b, c])

    k1 = f(x)
    k2 = f(x + h / 2 * k1)
    k3 = f(x + h / 2 * k2)
    k4 = f(x + h * k3)
    return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
