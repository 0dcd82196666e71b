"""The oracle's kinematics and platform dynamics (Fig. 1, Eq. 1): R, G, J, J_p, J_p_dot, I_p, tau_r, B_p."""

from __future__ import annotations

import numpy as np

from .common import CS_STEP, _dtype, _f


class Kinematics:
    """Methods of :class:`pmpm_codegen.reference.Reference` (its attributes are set in model.py)."""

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
