"""The oracle's ARC law: tau_d (Eq. 9-17), the projection adaptation (Eq. 7-8), the observer (Eq. 26) and
the law's step (Eq. 18-25)."""

from __future__ import annotations

import math

import numpy as np

from .common import CS_STEP, _dtype, _f, _solve_vec, sabs


class Law:
    """Methods of :class:`pmpm_codegen.reference.Reference` (its attributes are set in model.py)."""

    # ------------------------------------------------------------------ step 1: tau_d (Eq. 9-17)

    def phi2T(self, x1, x2):
        """Regressor ``phi2^T = [-S G^T diag(G x2), -1_{n_q}]`` (Eq. 11 as corrected in docs/model.md)."""
        x1, x2 = np.asarray(x1), np.asarray(x2)
        nq = self.n_q
        G = self.G_matrix(x1)
        Gx2 = np.einsum("...ij,...j->...i", G, x2)
        M = np.swapaxes(G, -1, -2) * Gx2[..., None, :]  # G^T diag(G x2)
        dt = _dtype(x1, x2)
        eye = np.broadcast_to(-np.eye(nq, dtype=dt), M.shape[:-2] + (nq, nq))
        return np.concatenate([-M[..., :nq, :], eye], axis=-1)

    def _tau_d_core(self, x1, x2, beta_p, yd, yd1, yd2):
        """Virtual control ``tau_d = tau_da + tau_ds1 + tau_ds2`` (Eq. 12-15); batched and complex-safe."""
        nq = self.n_q
        x1, x2, beta_p = np.asarray(x1), np.asarray(x2), np.asarray(beta_p)
        yd, yd1, yd2 = np.asarray(yd), np.asarray(yd1), np.asarray(yd2)
        dt = _dtype(x1, x2, beta_p, yd, yd1, yd2)
        kin = self._kin(x1)
        I_p = self._inertia(kin)
        I_c = I_p[..., :nq, :nq]  # S I_p S^T
        z1 = x1[..., :nq] - yd
        z1d = x2[..., :nq] - yd1
        z2 = z1d + self.kc * z1  # Eq. 9
        if self.variant == "desired_compensation":  # compensation on the reference (docs/model.md, step 1)
            x1c = np.concatenate([yd + 0 * x1[..., :nq], x1[..., nq:]], axis=-1)
            x2c = np.concatenate([yd1 + 0 * x2[..., :nq], x2[..., nq:]], axis=-1)
            I_cc = self._inertia(self._kin(x1c))[..., :nq, :nq]
        else:
            x1c, x2c, I_cc = x1, x2, I_c
        phi2T = self.phi2T(x1c, x2c)
        tr = self.tau_r(x1c)[..., :nq]
        mv = lambda A, v: np.einsum("...ij,...j->...i", A, v)  # noqa: E731
        tau_da = mv(I_cc, yd2 - self.kc * z1d) + tr - mv(phi2T, beta_p)  # Eq. 13
        tau_ds1 = -mv(I_c, self.k2 * z2)  # Eq. 14
        w = _solve_vec(I_c, z2)  # I_c^-1 z2
        h2 = np.sum(sabs(phi2T, self.smooth) * (self.beta_p_max - self.beta_p_min), axis=-1) + self.d_p_max
        tau_ds2 = -(h2 * h2 / (4.0 * self.eps2)) * w  # per-channel Eq. 15
        tq = tau_da + tau_ds1 + tau_ds2
        if nq < 3:
            pad = np.full(tq.shape[:-1] + (3 - nq,), self.pretension, dtype=dt)
            tau = np.concatenate([tq, pad], axis=-1)
        else:
            tau = tq
        sigma2 = np.einsum("...ji,...j->...i", phi2T, w)  # phi2 I_c^-1 z2
        return {
            "tau_d": tau,
            "z1": z1,
            "z1_dot": z1d,
            "z2": z2,
            "w": w,
            "phi2T": phi2T,
            "sigma2": sigma2,
            "tau_ds2": tau_ds2,
            "h2": h2,
            "I_c": I_c,
            "tau_da": tau_da,
            "tau_ds1": tau_ds1,
        }

    def tau_d(self, theta, theta_dot, beta_p, yd, yd_dot, yd_ddot, yd_dddot, design=None) -> dict:
        """tau_d (Eq. 12-15) and its partial derivatives, all by complex step (h = 1e-30).

        ``dtau_dt = sum_r dtau_d/dy_d^(r) y_d^(r+1)`` is the directional complex step along
        ``(y_d', y_d'', y_d''')``.
        """
        self._set_design(self._design_default if design is None else design)
        x1, x2, bp = _f(theta), _f(theta_dot), _f(beta_p)
        yd, yd1, yd2, yd3 = _f(yd), _f(yd_dot), _f(yd_ddot), _f(yd_dddot)
        nbp = self.nbp
        base = self._tau_d_core(x1, x2, bp, yd, yd1, yd2)
        # batch of complex perturbations: 3 for x1, 3 for x2, nbp for beta_p, 1 for time
        N = 3 + 3 + nbp + 1
        h = CS_STEP
        X1 = np.tile(x1.astype(complex), (N, 1))
        X2 = np.tile(x2.astype(complex), (N, 1))
        B = np.tile(bp.astype(complex), (N, 1))
        Y0 = np.tile(yd.astype(complex), (N, 1))
        Y1 = np.tile(yd1.astype(complex), (N, 1))
        Y2 = np.tile(yd2.astype(complex), (N, 1))
        for i in range(3):
            X1[i, i] += 1j * h
            X2[3 + i, i] += 1j * h
        for i in range(nbp):
            B[6 + i, i] += 1j * h
        Y0[N - 1] += 1j * h * yd1
        Y1[N - 1] += 1j * h * yd2
        Y2[N - 1] += 1j * h * yd3
        out = self._tau_d_core(X1, X2, B, Y0, Y1, Y2)["tau_d"]  # (N, 3)
        D = np.imag(out) / h
        res = {k: np.real_if_close(v) for k, v in base.items()}
        res.update(
            {
                "dtau_dx1": D[0:3].T.copy(),
                "dtau_dx2": D[3:6].T.copy(),
                "dtau_dbeta": D[6 : 6 + nbp].T.copy(),
                "dtau_dt": D[N - 1].copy(),
            }
        )
        return res

    # ------------------------------------------------------------------ adaptation (Eq. 7-8)

    @staticmethod
    def proj(beta, x, beta_min, beta_max):
        """Discontinuous projection (Eq. 7), with >= / <= for the discrete-time bounds."""
        x = np.array(x, dtype=float)
        x[(beta >= beta_max) & (x > 0)] = 0.0
        x[(beta <= beta_min) & (x < 0)] = 0.0
        return x

    def adapt(self, beta_p, sigma2, beta_tau, sigma3, design=None, adapt=1.0) -> dict:
        """``rate = Proj(Gamma sigma)`` (Eq. 8); ``beta_next = clamp(beta + Ts rate, beta_min, beta_max)``.

        ``adapt`` = 0 sets Gamma to zero (the DRC comparison controller)."""
        self._set_design(self._design_default if design is None else design)
        bp, bt = _f(beta_p), _f(beta_tau)
        rp = self.proj(bp, adapt * self.gamma_p * _f(sigma2), self.beta_p_min, self.beta_p_max)
        rt = self.proj(bt, adapt * self.gamma_tau * _f(sigma3), self.beta_tau_min, self.beta_tau_max)
        return {
            "beta_p_rate": rp,
            "beta_p_next": np.minimum(np.maximum(bp + self.Ts * rp, self.beta_p_min), self.beta_p_max),
            "beta_tau_rate": rt,
            "beta_tau_next": np.minimum(np.maximum(bt + self.Ts * rt, self.beta_tau_min), self.beta_tau_max),
        }

    # ------------------------------------------------------------------ observer (Eq. 26), discrete

    def _observer_gains(self):
        Ts, w = self.Ts, self.w_obs
        Phi = np.array([[1.0, Ts, Ts * Ts / 2.0], [0.0, 1.0, Ts], [0.0, 0.0, 1.0]])
        C = np.array([[1.0, 0.0, 0.0]])
        z0 = math.exp(-w * Ts)
        # current estimator: error e_k = (I - L C) Phi e_{k-1} = (Phi - L (C Phi)) e_{k-1}.
        # Ackermann for the pair (Phi, C Phi): L = alpha(Phi) O^-1 e_3, O = [C Phi; C Phi^2; C Phi^3],
        # alpha(z) = (z - z0)^3.
        O = np.vstack([C @ Phi, C @ Phi @ Phi, C @ Phi @ Phi @ Phi])
        A = Phi - z0 * np.eye(3)
        alpha = A @ A @ A
        L = alpha @ np.linalg.solve(O, np.array([0.0, 0.0, 1.0]))
        return Phi, L

    def observer_gains(self) -> tuple:
        """``(Phi, L)``: ``(I - L C) Phi`` has characteristic polynomial ``(z - exp(-w Ts))^3`` (Ackermann)."""
        return self._Phi.copy(), self._L.copy()

    def observer(self, xe, y, observer_gain=None) -> np.ndarray:
        """One step of the discrete output differential observer (Eq. 26), three axes.

        Per axis, state (angle, rate, acceleration): ``x- = Phi x``, ``x = x- + L (y - x-_1)``.
        Layout ``xe = (theta^[3], theta_dot^[3], theta_ddot^[3])``.
        """
        X = _f(xe).reshape(3, 3)  # rows: order (angle, rate, accel); columns: axis
        Xm = self._Phi @ X
        innov = _f(y) - Xm[0]
        L = self._L if observer_gain is None else _f(observer_gain)
        Xn = Xm + np.outer(L, innov)
        return Xn.reshape(9)

    # ------------------------------------------------------------------ the law (Eq. 18-25)

    def arc_step(
        self,
        theta,
        theta_dot,
        theta_ddot,
        p,
        yd,
        yd_dot,
        yd_ddot,
        yd_dddot,
        beta_p,
        beta_tau,
        q_prev,
        adapt=1.0,
        design=None,
    ) -> dict:
        """One evaluation of the ARC law: steps 1-3 of Sec. 3.2 (Eq. 9-25) as in docs/model.md."""
        design = self._design_default if design is None else design
        self._set_design(design)
        x1, x2, x2d, p = _f(theta), _f(theta_dot), _f(theta_ddot), _f(p)
        bp, bt, q_prev = _f(beta_p), _f(beta_tau), _f(q_prev)
        nq = self.n_q
        # step 1
        td = self.tau_d(x1, x2, bp, yd, yd_dot, yd_ddot, yd_dddot, design)
        adapt = float(np.asarray(adapt).ravel()[0])
        rp = self.proj(bp, adapt * self.gamma_p * td["sigma2"], self.beta_p_min, self.beta_p_max)
        if self.acceleration == "model":  # Eq. 1 from the measured pressures and the estimates
            kin = self.kinematics(x1)
            F = self.muscle_force(kin["x_m"], p)["F_m"]
            G = kin["G"]
            d_pn = np.zeros(3)
            d_pn[:nq] = bp[3:]
            torque = kin["J_p"].T @ F - G.T @ (bp[:3] * (G @ x2)) - d_pn - self.tau_r(x1)
            x2d = np.linalg.solve(self.inertia(x1), torque)
        tau_dot_dc = td["dtau_dt"] + td["dtau_dx1"] @ x2 + td["dtau_dx2"] @ x2d + td["dtau_dbeta"] @ rp  # Eq. 18
        # step 2
        act = self.actuator(x1, x2, p, q_prev, bt)
        z3 = act["x3"] - td["tau_d"]
        lam_a, lam_b, d_taun = bt[0:3], bt[3:6], bt[6:9]
        T = act["T"]
        f_hat = act["f_tau0"] - T @ (act["A_m"] * act["A_f"] * lam_a)
        phi3T = act["phi3T"]
        # docs/model.md: the lambda_b column is bounded with the largest valve flow q_max (choked
        # inlet, full duty), the lambda_a and d_taun columns use phi3 itself
        dbt = self.beta_tau_max - self.beta_tau_min
        q_max = self.A_e * self.p_s_abs * self.C1 / math.sqrt(self.T_air)
        col_b = T * (act["A_m"] * act["A_g"] * q_max)[None, :]
        h3 = (
            sabs(phi3T[:, 0:3], self.smooth) @ dbt[0:3]
            + sabs(col_b, self.smooth) @ dbt[3:6]
            + sabs(phi3T[:, 6:9], self.smooth) @ dbt[6:9]
            + self.d_3_max
        )
        c = np.zeros(3)
        c[:nq] = td["w"]
        q_mds2 = -(h3 * h3 / (4.0 * self.eps3)) * z3  # Eq. 22-23, per channel
        v = -c - f_hat - d_taun + tau_dot_dc - self.k3 * z3 + q_mds2  # Eq. 21-22
        q_md = np.linalg.solve(T, v) / (act["A_m"] * act["A_g"] * lam_b)  # g_hat^-1 v
        sigma3 = phi3T.T @ z3
        ad = self.adapt(bp, td["sigma2"], bt, sigma3, design, adapt)
        # step 3 (Eq. 25)
        fg = self.flow_gain(p)
        K_in, K_out = fg["Kq_in"], fg["Kq_out"]
        u_in = np.minimum(np.maximum(q_md / K_in, 0.0), 1.0)
        u_out = np.minimum(np.maximum(-q_md / K_out, 0.0), 1.0)
        q_applied = K_in * u_in - K_out * u_out
        return {
            "u_in": u_in,
            "u_out": u_out,
            # the Euler step of Eq. 8 before the clamp (the controller clamps it: beta_p_next below)
            "beta_p_step": bp + self.Ts * (adapt * self.gamma_p * td["sigma2"]),
            "beta_tau_step": bt + self.Ts * (adapt * self.gamma_tau * sigma3),
            "q_md": q_md,
            "q_applied": q_applied,
            "z1": td["z1"],
            "z2": td["z2"],
            "z3": z3,
            "tau_d": td["tau_d"],
            "x3": act["x3"],
            "tau_dot_dc": tau_dot_dc,
            "tau_ds2": td["tau_ds2"],
            "q_mds2": q_mds2,
            # extras
            "beta_p_next": ad["beta_p_next"],
            "beta_tau_next": ad["beta_tau_next"],
            "beta_p_rate": ad["beta_p_rate"],
            "beta_tau_rate": ad["beta_tau_rate"],
            "sigma2": td["sigma2"],
            "sigma3": sigma3,
            "h3": h3,
            "v": v,
            "f_hat": f_hat,
        }
