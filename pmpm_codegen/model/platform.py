"""Platform dynamics (the paper's Eq. 1): I_p(theta) theta'' + B_p theta' + d_p = J_p^T F_m.

I_p = G^T (I + J^T M J) G with I(theta) = R I_b R^T (I_b: inertia about the ball joint in the
platform frame) and M = m_u 1 (one moving mass per driving unit). Because J G = J_p and
G^T R I_b R^T G = Gb^T I_b Gb with Gb = R^T G, it is built here as
I_p = Gb^T I_b Gb + m_u J_p^T J_p, the same matrix with fewer operations (the tests compare the
two forms). B_p = G^T C_s G with C_s = diag(c_s).
"""

from __future__ import annotations

import sympy as sp

from .graph import Graph
from .kinematics import Kinematics


def inertias(si: dict, inertia_scale=1, mass_scale=1):
    """I_b (inertia about the ball joint, platform frame) and m_u (one driving unit's moving mass), scaled."""
    return sp.Matrix(si["platform"]["inertia"]) * inertia_scale, si["platform"]["unit_mass"] * mass_scale


def inertia_p(g: Graph, kin: Kinematics, si: dict, inertia_scale=1, mass_scale=1) -> sp.Matrix:
    """I_p(theta) of Eq. 1, symmetric; entries named in the graph.

    The scales (inputs or numbers) give the simulator's plant its true inertia and unit mass.
    """
    Ib, mu = inertias(si, inertia_scale, mass_scale)
    Ip = kin.Gb.T * Ib * kin.Gb + mu * kin.J_p.T * kin.J_p
    upper = {(i, j): g.define(f"Ip{i}{j}", Ip[i, j]) for i in range(3) for j in range(i, 3)}
    return sp.Matrix(3, 3, lambda i, j: upper[(min(i, j), max(i, j))])


def damping_torque(kin: Kinematics, theta_dot: sp.Matrix, c_s: sp.Matrix) -> sp.Matrix:
    """B_p theta' = G^T C_s G theta' = G^T diag(G theta') c_s (linear in c_s, see Eq. 11)."""
    w = kin.G * theta_dot
    return kin.G.T * sp.Matrix([w[k] * c_s[k] for k in range(3)])


def restoring_torque(si: dict, theta: sp.Matrix) -> sp.Matrix:
    """Known torque of an optional yaw restoring element (zero on the paper's rig).

    tau_r = (0, 0, k_psi theta_z + tau_psi0) enters the left side of Eq. 1:
    I_p theta'' + B_p theta' + tau_r + d_p = tau. The preload tau_psi0 is what keeps twisted
    muscles in tension at the home posture when all three rotations are controlled.
    """
    pl = si["platform"]
    return sp.Matrix([0, 0, pl["yaw_stiffness"] * theta[2] + pl["yaw_preload"]])
