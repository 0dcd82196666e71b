"""The oracle's muscles and valves: force and volume (Eq. 2), flow (Eq. 3), pressure dynamics (Eq. 4), the
actuation map (Eq. 5, 19) and its inverse."""

from __future__ import annotations

import math

import numpy as np

from .common import _dtype, _f


class Actuator:
    """Methods of :class:`pmpm_codegen.reference.Reference` (its attributes are set in model.py)."""

    # ------------------------------------------------------------------ muscle (Eq. 2), volume

    def eps(self, x_m):
        return np.asarray(x_m) / self.L0

    def muscle_force(self, x_m, p) -> dict:
        """Eq. 2 without delta_F: ``F = p (a (1 - k eps)^2 - b) + F_r(eps)``, p gauge.

        ``dF_dp = A_m = a (1 - k eps)^2 - b``; ``dF_dxm = (-2 a k p (1 - k eps) + c1 + 2 c2 eps) / L0``.
        """
        x_m = np.asarray(x_m)
        p = np.asarray(p)
        e = self.eps(x_m)
        one = 1.0 - self.fk * e
        A_m = self.fa * one * one - self.fb
        F_r = self.c0 + self.c1 * e + self.c2 * e * e
        F = p * A_m + F_r
        dF_dxm = (p * (-2.0 * self.fa * self.fk * one) + self.c1 + 2.0 * self.c2 * e) / self.L0
        return {"F_m": F, "dF_dxm": dF_dxm, "dF_dp": A_m, "F_r": F_r}

    def volume(self, x_m) -> dict:
        """``V(eps) = pi r0^2 L0 (1-eps)(1 - (1-eps)^2 cos^2 a0) / sin^2 a0 + V_dead``; dV/dx_m = dV/deps / L0."""
        e = self.eps(x_m)
        s2 = math.sin(self.alpha0) ** 2
        c2 = math.cos(self.alpha0) ** 2
        k0 = math.pi * self.r0**2 * self.L0 / s2
        one = 1.0 - e
        V = k0 * one * (1.0 - one * one * c2) + self.V_dead
        dV_deps = k0 * (-1.0 + 3.0 * one * one * c2)
        return {"V": V, "dV_dxm": dV_deps / self.L0}

    # ------------------------------------------------------------------ valve flow (Eq. 3)

    def Psi(self, sigma):
        """Flow function ``C2 s^(1/kappa) sqrt(1 - s^((kappa-1)/kappa))``, ``s = min(max(sigma, P_cr), 1)``.

        Dimensionally consistent form of Eq. 3: mass flow per unit duty = ``A_e p_u Psi(p_d/p_u) / sqrt(T)``
        (p absolute). At ``s = P_cr`` it equals the choked value C1.
        """
        k = self.kappa
        s = np.minimum(np.maximum(_f(sigma), self.P_cr), 1.0)
        return self.C2 * s ** (1.0 / k) * np.sqrt(np.maximum(1.0 - s ** ((k - 1.0) / k), 0.0))

    def flow_gain(self, p) -> dict:
        """``K_in = A_e p_s,abs Psi(p_abs/p_s,abs)/sqrt(T)``, ``K_out = A_e p_abs Psi(p_atm/p_abs)/sqrt(T)``,
        each floored at ``flow_gain_floor * A_e p_s,abs C1 / sqrt(T)`` (kg/s at duty 1; Eq. 3, 25)."""
        p_abs = _f(p) + self.p_atm
        sq = math.sqrt(self.T_air)
        K_in = self.A_e * self.p_s_abs * self.Psi(p_abs / self.p_s_abs) / sq
        K_out = self.A_e * p_abs * self.Psi(self.p_atm / p_abs) / sq
        return {
            "Kq_in": np.maximum(K_in, self.K_floor),
            "Kq_out": np.maximum(K_out, self.K_floor),
            "Kq_in_raw": K_in,
            "Kq_out_raw": K_out,
        }

    # ------------------------------------------------------------------ pressure dynamics (Eq. 4)

    def pressure_rate(self, theta, theta_dot, p, q_m, lambda_a, lambda_b) -> np.ndarray:
        """Eq. 4: ``p_dot = lambda_b R T q_m / V - lambda_a p_abs V_dot / V``, ``V_dot = dV/dx_m J_p theta_dot``."""
        k = self.kinematics(theta)
        vol = self.volume(k["x_m"])
        x_m_dot = k["J_p"] @ _f(theta_dot)
        V_dot = vol["dV_dxm"] * x_m_dot
        p_abs = _f(p) + self.p_atm
        V = vol["V"]
        return _f(lambda_b) * self.R * self.T_air * _f(q_m) / V - _f(lambda_a) * p_abs * V_dot / V

    # ------------------------------------------------------------------ actuation map and Eq. 5, 19

    def actuation_map(self, J_p, Jp_dot=None):
        """``T`` (and ``T_dot``): rows of J_p^T for the torque channels, (1/3, 1/3, 1/3) for pretension."""
        T = np.array(J_p.T, dtype=_dtype(J_p))
        T_dot = None if Jp_dot is None else np.array(Jp_dot.T, dtype=_dtype(Jp_dot))
        if self.channels == "roll_pitch_pretension":
            T[2, :] = 1.0 / 3.0
            if T_dot is not None:
                T_dot[2, :] = 0.0
        return T, T_dot

    def actuator(self, theta, theta_dot, p, q_m, beta_tau) -> dict:
        """Channel outputs ``x3 = T F`` and the actuator dynamics Eq. 5 with the regressor of Eq. 19.

        ``f_tau0 = T_dot F + T F_x x_m_dot``; ``f_tau = f_tau0 - T F_p A_f lambda_a``;
        ``g_tau = T F_p A_g diag(lambda_b)``; ``phi3^T = [-T F_p A_f, T F_p A_g diag(q_m), 1_3]``.
        """
        theta, theta_dot, p, q_m = _f(theta), _f(theta_dot), _f(p), _f(q_m)
        beta_tau = _f(beta_tau)
        k = self.kinematics(theta)
        Jpd = self.Jp_dot(theta, theta_dot)
        T, T_dot = self.actuation_map(k["J_p"], Jpd)
        mf = self.muscle_force(k["x_m"], p)
        vol = self.volume(k["x_m"])
        x_m_dot = k["J_p"] @ theta_dot
        V = vol["V"]
        V_dot = vol["dV_dxm"] * x_m_dot
        p_abs = p + self.p_atm
        A_f = np.diag(p_abs * V_dot / V)
        A_g = np.diag(self.R * self.T_air / V)
        F_p = np.diag(mf["dF_dp"])
        F_x = np.diag(mf["dF_dxm"])
        F = mf["F_m"]
        lam_a, lam_b = beta_tau[0:3], beta_tau[3:6]
        f_tau0 = T_dot @ F + T @ F_x @ x_m_dot
        TFA_f = T @ F_p @ A_f
        TFA_g = T @ F_p @ A_g
        f_tau = f_tau0 - TFA_f @ lam_a
        g_tau = TFA_g @ np.diag(lam_b)
        phi3T = np.hstack([-TFA_f, TFA_g @ np.diag(q_m), np.eye(3)])
        return {
            "x3": T @ F,
            "f_tau": f_tau,
            "g_tau": g_tau,
            "f_tau0": f_tau0,
            "phi3T": phi3T,
            "T": T,
            "T_dot": T_dot,
            "Jp_dot": Jpd,
            "J_p": k["J_p"],
            "x_m": k["x_m"],
            "x_m_dot": x_m_dot,
            "F_m": F,
            "A_m": mf["dF_dp"],
            "A_f": np.diag(A_f).copy(),
            "A_g": np.diag(A_g).copy(),
            "V": V,
            "V_dot": V_dot,
        }

    def pressure_inverse(self, theta, x3) -> np.ndarray:
        """``p = f_p(theta, x3)``: ``F = T^-1 x3``, ``p_i = (F_i - F_r(eps_i)) / A_m,i`` (Sec. 2, after Eq. 6)."""
        k = self.kinematics(theta)
        T, _ = self.actuation_map(k["J_p"])
        F = np.linalg.solve(T, _f(x3))
        mf = self.muscle_force(k["x_m"], np.zeros(3))
        return (F - mf["F_r"]) / mf["dF_dp"]
