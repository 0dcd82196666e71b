"""Independent numerical oracle (numpy only) for the pmpm-codegen controller.

This module is written from the paper (``../shared/seed-paper.txt``: Zhu, Tao et al., "Adaptive
robust posture control of a pneumatic muscles driven parallel manipulator") and from
``docs/model.md`` alone -- it does not read the SymPy/CasADi model or the generated code -- so that
the generated functions can be checked against it. Equation numbers are the paper's.

Conventions (docs/model.md):

- angles in rad, lengths in m, forces in N, torques in N m, mass flows in kg/s;
- muscle pressures ``p`` are *gauge*; ``p_abs = p + p_atm`` enters the flow function (Eq. 3) and the
  pressure dynamics (Eq. 4);
- ``S`` selects the first ``n_q`` task channels (2 for ``roll_pitch_pretension``, 3 for
  ``roll_pitch_yaw``);
- ``sabs(x) = sqrt(x^2 + s^2)`` is the smooth |x| of the robust bounds.

Derivatives (``J_p_dot`` and the partial derivatives of ``tau_d``) are computed by the complex-step
method (step 1e-30), accurate to machine precision; every function on that path is written to
accept complex arrays (no ``abs``, no ``norm``, no ``min``/``max``). The kinematic Jacobian ``J`` is
built from the cross-product formula and ``J_p = J G``; the inertia uses the paper's literal
``I_p = G^T (R I_b R^T + J^T M J) G``.

Array functions of the kinematics and of ``tau_d`` accept leading batch dimensions (``theta`` of
shape ``(..., 3)``), which is how all complex-step directions are evaluated in one call.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["STATUS", "Reference", "ReferenceController", "plant_rk4", "sabs"]

STATUS = {
    "THETA_INVALID": 1,
    "PRESSURE_INVALID": 2,
    "REFERENCE_INVALID": 4,
    "PRESSURE_CLAMPED": 8,
    "REFERENCE_CLAMPED": 16,
    "NUMERIC": 32,
    "OBSERVER_RESET": 64,
    "DUTY_SATURATED": 128,
    "PARAM_AT_BOUND": 256,
}

CS_STEP = 1e-30  # complex-step size


def sabs(x, s):
    """Smooth absolute value ``sqrt(x^2 + s^2)`` (docs/model.md, "Units and conventions"); complex-safe."""
    return np.sqrt(x * x + s * s)


def _f(x):
    return np.asarray(x, dtype=float)


def _dtype(*xs):
    return np.result_type(float, *[np.asarray(x).dtype for x in xs])


def _solve_vec(A, b):
    """Solve ``A x = b`` for a (batched) vector ``b`` (shape (..., n)); complex-safe."""
    return np.linalg.solve(A, b[..., None])[..., 0]


class Reference:
    """The model and the ARC law of the paper as specified in docs/model.md, in numpy."""

    def __init__(self, si: dict):
        self.si = si
        d = si["derived"]
        g = si["geometry"]
        pl = si["platform"]
        m = si["muscle"]
        v = si["valve"]
        a = si["air"]
        c = si["control"]
        ds = si["design"]

        self.n_q = int(d["n_q"])
        self.nbp = 3 + self.n_q
        self.channels = c["channels"]
        self.variant = c.get("arc_variant", "paper")
        self.acceleration = c.get("acceleration", "observer")
        self.pretension = float(c["pretension"])
        self.smooth = float(c["smooth_abs"])
        self.Ts = float(c["sample_time"])

        # geometry (Fig. 1)
        rb, rp, h = float(g["base_radius"]), float(g["platform_radius"]), float(g["pole_height"])
        phi = np.asarray(d["base_angles"], float)
        psi = np.asarray(d["platform_angles"], float)
        self.b = np.stack([rb * np.cos(phi), rb * np.sin(phi), -h * np.ones(3)], axis=1)  # rows = joints
        self.p_plat = np.stack([rp * np.cos(psi), rp * np.sin(psi), np.zeros(3)], axis=1)

        # platform (Eq. 1)
        self.I_b = np.asarray(pl["inertia"], float)
        self.unit_mass = float(pl["unit_mass"])
        self.c_s_nominal = np.asarray(pl["joint_damping"], float)
        self.yaw_stiffness = float(pl["yaw_stiffness"])
        self.yaw_preload = float(pl["yaw_preload"])

        # muscle (Eq. 2) and volume
        self.L0 = float(m["nominal_length"])
        self.l_fit = float(m["fitting_length"])
        self.r0 = float(m["inner_radius"])
        self.alpha0 = float(d["braid_angle"])
        self.fa, self.fb, self.fk = float(m["force_a"]), float(m["force_b"]), float(m["force_k"])
        self.c0, self.c1, self.c2 = (float(x) for x in m["rubber_force"])
        self.V_dead = float(m["dead_volume"])

        # air and valve (Eq. 3)
        self.R = float(a["gas_constant"])
        self.T_air = float(a["temperature"])
        self.kappa = float(a["kappa"])
        self.p_atm = float(a["atmospheric_pressure"])
        self.p_supply = float(a["supply_pressure"])  # gauge
        self.p_s_abs = float(d["supply_pressure_abs"])
        self.A_e = float(v["effective_area"])
        k = self.kappa
        self.C1 = math.sqrt(k / self.R * (2.0 / (k + 1.0)) ** ((k + 1.0) / (k - 1.0)))
        self.C2 = math.sqrt(2.0 * k / (self.R * (k - 1.0)))
        self.P_cr = (2.0 / (k + 1.0)) ** (k / (k - 1.0))
        self.K_floor = float(v["flow_gain_floor"]) * self.A_e * self.p_s_abs * self.C1 / math.sqrt(self.T_air)

        # parameters and their bounds
        self.beta_p_min = np.asarray(d["beta_p_min"], float)
        self.beta_p_max = np.asarray(d["beta_p_max"], float)
        self.beta_p_nominal = np.asarray(d["beta_p_nominal"], float)
        self.beta_tau_min = np.asarray(d["beta_tau_min"], float)
        self.beta_tau_max = np.asarray(d["beta_tau_max"], float)
        self.beta_tau_nominal = np.asarray(d["beta_tau_nominal"], float)

        # gains (design): the generated defaults; a call given a ``design`` vector uses that instead
        self._design_default = ds
        self._set_design(ds)

        # observer (Eq. 26)
        self.w_obs = float(si["observer"]["bandwidth"])
        self._Phi, self._L = self._observer_gains()

    # the runtime design vector, as docs/model.md lists it: field, size
    def _design_fields(self):
        nq, nbp = self.n_q, self.nbp
        return (
            ("kc", nq),
            ("k2", nq),
            ("k3", 3),
            ("gamma_p", nbp),
            ("gamma_tau", 9),
            ("eps2", nq),
            ("eps3", 3),
            ("d_p_max", nq),
            ("d_3_max", 3),
            ("observer_gain", 3),
            ("pressure_filter", 1),
        )

    def _set_design(self, ds):
        """Take the design from a dict of fields or from a flat design vector."""
        if not isinstance(ds, dict):
            v, ds, off = np.asarray(ds, float).ravel(), {}, 0
            for name, n in self._design_fields():
                ds[name] = v[off : off + n]
                off += n
        self.kc = np.asarray(ds["kc"], float)
        self.k2 = np.asarray(ds["k2"], float)
        self.k3 = np.asarray(ds["k3"], float)
        self.eps2 = np.asarray(ds["eps2"], float)
        self.eps3 = np.asarray(ds["eps3"], float)
        self.d_p_max = np.asarray(ds["d_p_max"], float)
        self.d_3_max = np.asarray(ds["d_3_max"], float)
        self.gamma_p = np.asarray(ds["gamma_p"], float)
        self.gamma_tau = np.asarray(ds["gamma_tau"], float)

    # ------------------------------------------------------------------ kinematics (Fig. 1, Eq. 1)

    @staticmethod
    def rotation(theta):
        """``R = Rz(theta_z) Ry(theta_y) Rx(theta_x)`` (docs/model.md, Kinematics); batched, complex-safe."""
        theta = np.asarray(theta)
        dt = _dtype(theta)
        cx, cy, cz = np.cos(theta[..., 0]), np.cos(theta[..., 1]), np.cos(theta[..., 2])
        sx, sy, sz = np.sin(theta[..., 0]), np.sin(theta[..., 1]), np.sin(theta[..., 2])
        shp = theta.shape[:-1] + (3, 3)
        Rx = np.zeros(shp, dt)
        Ry = np.zeros(shp, dt)
        Rz = np.zeros(shp, dt)
        Rx[..., 0, 0] = 1.0
        Rx[..., 1, 1], Rx[..., 1, 2], Rx[..., 2, 1], Rx[..., 2, 2] = cx, -sx, sx, cx
        Ry[..., 1, 1] = 1.0
        Ry[..., 0, 0], Ry[..., 0, 2], Ry[..., 2, 0], Ry[..., 2, 2] = cy, sy, -sy, cy
        Rz[..., 2, 2] = 1.0
        Rz[..., 0, 0], Rz[..., 0, 1], Rz[..., 1, 0], Rz[..., 1, 1] = cz, -sz, sz, cz
        return Rz @ Ry @ Rx

    @staticmethod
    def G_matrix(theta):
        """``G(theta)``: theta_dot -> angular velocity in the base frame, columns Rz Ry e_x, Rz e_y, e_z."""
        theta = np.asarray(theta)
        dt = _dtype(theta)
        cy, cz = np.cos(theta[..., 1]), np.cos(theta[..., 2])
        sy, sz = np.sin(theta[..., 1]), np.sin(theta[..., 2])
        G = np.zeros(theta.shape[:-1] + (3, 3), dt)
        G[..., 0, 0], G[..., 0, 1] = cz * cy, -sz
        G[..., 1, 0], G[..., 1, 1] = sz * cy, cz
        G[..., 2, 0], G[..., 2, 2] = -sy, 1.0
        return G

    def _kin(self, theta):
        """x_m, J (cross-product rows), G, J_p = J G, R, P; batched and complex-safe."""
        theta = np.asarray(theta)
        R = self.rotation(theta)
        P = np.einsum("...jk,ik->...ij", R, self.p_plat)  # P_i = R p_i, rows = joints
        dvec = P - self.b
        l = np.sqrt(np.sum(dvec * dvec, axis=-1))  # |P_i - b_i| without abs (complex-safe)
        u = dvec / l[..., None]
        J = np.cross(u, P)  # row i = (u_i x P_i)^T: dx_m/dt = J omega
        G = self.G_matrix(theta)
        x_m = self.L0 + self.l_fit - l
        return {"x_m": x_m, "J": J, "G": G, "J_p": J @ G, "R": R, "P": P, "l": l}

    def x_m(self, theta):
        """Muscle contraction ``x_m,i = L0 + l_fit - |R p_i - b_i|`` (complex-safe)."""
        return self._kin(theta)["x_m"]

    def kinematics(self, theta) -> dict:
        """x_m (3,), J_p = J G = dx_m/dtheta (Eq. 1), J (cross-product formula), G."""
        k = self._kin(_f(theta))
        return {"x_m": k["x_m"], "J_p": k["J_p"], "J": k["J"], "G": k["G"]}

    def Jp_dot(self, theta, theta_dot):
        """``J_p_dot = sum_k dJ_p/dtheta_k theta_dot_k``: complex step of J_p along theta_dot."""
        th = _f(theta) + 1j * CS_STEP * _f(theta_dot)
        return np.imag(self._kin(th)["J_p"]) / CS_STEP

    def _inertia(self, k):
        M_term = self.unit_mass * np.swapaxes(k["J"], -1, -2) @ k["J"]  # J^T M J, M = m 1_3
        I_world = k["R"] @ self.I_b @ np.swapaxes(k["R"], -1, -2)  # I(theta) = R I_b R^T
        G = k["G"]
        return np.swapaxes(G, -1, -2) @ (I_world + M_term) @ G

    def inertia(self, theta) -> np.ndarray:
        """``I_p = G^T (R I_b R^T + J^T M J) G`` (Eq. 1, the paper's literal formula)."""
        return self._inertia(self._kin(_f(theta)))

    def tau_r(self, theta):
        """Yaw restoring torque ``(0, 0, k_yaw theta_z + preload)`` (docs/model.md, Platform); batched."""
        theta = np.asarray(theta)
        out = np.zeros(theta.shape, _dtype(theta))
        out[..., 2] = self.yaw_stiffness * theta[..., 2] + self.yaw_preload
        return out

    def B_p(self, theta, c_s=None):
        """``B_p = G^T C_s G`` (Eq. 1)."""
        c_s = self.c_s_nominal if c_s is None else _f(c_s)
        G = self.G_matrix(_f(theta))
        return G.T @ np.diag(c_s) @ G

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

    # ------------------------------------------------------------------ the controller's model as a plant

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


def plant_rk4(ref: Reference, x, duty, h: float) -> np.ndarray:
    """One RK4 step of length h of the nominal plant (plant_rhs) for x = (theta, theta_dot, p), duty[6] held.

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


class ReferenceController:
    """Mirrors pmpm_ctrl_step of docs/model.md ("The controller step")."""

    def __init__(self, si: dict, adapt: bool = True, design=None):
        self.ref = Reference(si)
        self.adapt = 1.0 if adapt else 0.0
        self.design = None if design is None else _f(design)  # flat design vector; None: the generated one
        self.observer_gain = None if design is None else self.design[-4:-1]
        self.p_filter = float(si["design"]["pressure_filter"][0] if design is None else self.design[-1])
        r = self.ref
        d = si["derived"]
        lim = si["limits"]
        self.n_q = r.n_q
        self.angle_reject = float(d["angle_reject"])
        self.p_reject = (float(lim["pressure_reject"][0]), float(lim["pressure_reject"][1]))
        self.p_supply = float(si["air"]["supply_pressure"])
        ws = np.asarray(d["workspace"], float)[: self.n_q]
        self.yd_lo, self.yd_hi = ws[:, 0], ws[:, 1]
        self.rate_max = float(lim["reference_rate_max"])
        self.accel_max = float(lim["reference_accel_max"])
        self.jerk_max = float(lim["reference_jerk_max"])
        self.reset_after = int(si["observer"]["reset_after"])
        # the reference's continuity and the return to the commanded one (pmpm_codegen/export/detection.py)
        from .export.detection import THRESHOLDS

        self.Ts = float(si["control"]["sample_time"])
        self.resume_tau = float(THRESHOLDS["resume_tau_s"])
        self.resume_decay = float(np.exp(-self.Ts / self.resume_tau))
        self.jump = 2.0 * self.rate_max * self.Ts
        self.reset()

    def reset(self):
        r = self.ref
        self.beta_p = r.beta_p_nominal.copy()
        self.beta_tau = r.beta_tau_nominal.copy()
        self.q_prev = np.zeros(3)
        self.p_f = np.zeros(3)
        self.xe = np.zeros(9)
        self.duty = np.zeros(6)
        self.status = 0
        self.invalid_count = 0
        self.initialised = False
        self.resume_off = np.zeros(self.n_q)
        self.yd_prev = np.zeros(self.n_q)

    def _out(self, extra=None):
        o = {
            "duty": self.duty.copy(),
            "status": int(self.status),
            "beta_p": self.beta_p.copy(),
            "beta_tau": self.beta_tau.copy(),
            "xe": self.xe.copy(),
            "q_prev": self.q_prev.copy(),
        }
        if extra:
            o.update(extra)
        return o

    def step(self, theta, p, yd, yd_dot, yd_ddot, yd_dddot) -> dict:
        """One controller sample: validate, condition, observe, run the law, commit (docs/model.md 1-5)."""
        r = self.ref
        theta, p = _f(theta), _f(p)
        refs = [_f(yd), _f(yd_dot), _f(yd_ddot), _f(yd_dddot)]
        status = 0
        # 1. validate
        if not np.all(np.isfinite(theta)) or np.any(np.abs(theta) > self.angle_reject):
            status |= STATUS["THETA_INVALID"]
        if not np.all(np.isfinite(p)) or np.any(p < self.p_reject[0]) or np.any(p > self.p_reject[1]):
            status |= STATUS["PRESSURE_INVALID"]
        if not all(np.all(np.isfinite(x)) for x in refs):
            status |= STATUS["REFERENCE_INVALID"]
        if status:
            self.duty = np.zeros(6)
            self.q_prev = np.zeros(3)
            self.invalid_count += 1
            self.status = status
            return self._out()
        # 2. condition
        pc = np.minimum(np.maximum(p, 0.0), self.p_supply)
        if np.any(pc != p):
            status |= STATUS["PRESSURE_CLAMPED"]
        lims = [
            (self.yd_lo, self.yd_hi),
            (-self.rate_max, self.rate_max),
            (-self.accel_max, self.accel_max),
            (-self.jerk_max, self.jerk_max),
        ]
        refs_c = [np.minimum(np.maximum(x, lo), hi) for x, (lo, hi) in zip(refs, lims)]
        edge = refs_c[0] != refs[0]  # a posture held at the workspace edge: its derivatives are zero
        refs_c[1:] = [np.where(edge, 0.0, x) for x in refs_c[1:]]
        clamped = any(np.any(a != b) for a, b in zip(refs, refs_c))
        # 3. observer
        if (not self.initialised) or self.invalid_count > self.reset_after:
            # back after a rejected burst: the reference continues from the posture (below)
            self.resume_off = np.zeros(self.n_q)
            self.yd_prev = theta[: self.n_q].copy() if self.initialised else refs_c[0].copy()
            self.xe = np.concatenate([theta, np.zeros(6)])
            self.initialised = True
            status |= STATUS["OBSERVER_RESET"]
        else:
            self.xe = r.observer(self.xe, theta, self.observer_gain)
        self.invalid_count = 0
        # the pressure filter, restarted with the observer
        if status & STATUS["OBSERVER_RESET"]:
            self.p_f = pc.copy()
        else:
            self.p_f = self.p_f + self.p_filter * (pc - self.p_f)
        pc = self.p_f.copy()
        # the reference's continuity: a step beyond `jump` starts from the last reference and returns as
        # y_d + o e^(-t/tau) with its derivatives, the rate o/tau limited so that the returning reference's own,
        # y_d' - o/tau, stays within rate_max (linear there)
        o = self.resume_off.copy()
        step = np.abs(refs_c[0] + o - self.yd_prev) > self.jump
        o = np.where(step, self.yd_prev - refs_c[0], o)
        clamped = clamped or bool(np.any(step))
        w = 1.0 / self.resume_tau
        u = o * w - refs_c[1]
        lin = np.abs(u) > self.rate_max
        v = refs_c[1] + np.where(lin, np.sign(u) * self.rate_max, u)
        vi = np.where(lin, 0.0, v)
        refs_c = [refs_c[0] + o, refs_c[1] - v, refs_c[2] + vi * w, refs_c[3] - vi * w**2]
        self.resume_off = np.where(lin, o - v * self.Ts, np.where(np.abs(o) > 1e-7, o * self.resume_decay, 0.0))
        self.yd_prev = refs_c[0].copy()
        if clamped:
            status |= STATUS["REFERENCE_CLAMPED"]
        # 4. law
        try:
            with np.errstate(all="ignore"):
                law = r.arc_step(
                    theta,
                    self.xe[3:6],
                    self.xe[6:9],
                    pc,
                    *refs_c,
                    self.beta_p,
                    self.beta_tau,
                    self.q_prev,
                    self.adapt,
                    self.design,
                )
            finite = all(np.all(np.isfinite(np.asarray(v))) for v in law.values())
        except np.linalg.LinAlgError:
            law, finite = {}, False
        # 5. commit
        if not finite:
            self.duty = np.zeros(6)
            self.q_prev = np.zeros(3)
            status |= STATUS["NUMERIC"]
        else:
            self.duty = np.minimum(np.maximum(np.concatenate([law["u_in"], law["u_out"]]), 0.0), 1.0)
            self.q_prev = law["q_applied"].copy()
            self.beta_p = law["beta_p_next"].copy()
            self.beta_tau = law["beta_tau_next"].copy()
            if np.any(self.duty == 1.0):
                status |= STATUS["DUTY_SATURATED"]
            at_bound = (
                np.any(self.beta_p == r.beta_p_min)
                or np.any(self.beta_p == r.beta_p_max)
                or np.any(self.beta_tau == r.beta_tau_min)
                or np.any(self.beta_tau == r.beta_tau_max)
            )
            if at_bound:
                status |= STATUS["PARAM_AT_BOUND"]
        self.status = status
        return self._out(law)
