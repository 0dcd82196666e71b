"""Kinematics of the three-muscle parallel manipulator (the paper's Fig. 1, Sec. 2).

Frame: origin at the ball-joint centre, z along the pole. theta = (roll theta_x, pitch theta_y,
yaw theta_z), R = Rz(theta_z) Ry(theta_y) Rx(theta_x). Base joint i at b_i = (r_b cos phi_i,
r_b sin phi_i, -h); platform joint i at P_i = R p_i, p_i = (r_p cos psi_i, r_p sin psi_i, 0).

Muscle i spans l_i = |P_i - b_i| joint to joint, of which ``fitting_length`` is not muscle; its
contraction is x_m,i = L0 + l_fit - l_i (positive when shorter than nominal), eps_i = x_m,i / L0.
A muscle pulls its two joints together with tension F_m,i >= 0, so the power it delivers is
F_m,i dx_m,i/dt and the task-space torque is tau = J_p^T F_m with J_p = dx_m/dtheta (Eq. 1).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .exact import cos, sin
from .graph import Graph


def rotation(theta) -> sp.Matrix:
    """R = Rz(theta_z) Ry(theta_y) Rx(theta_x) as an explicit matrix of theta."""
    tx, ty, tz = theta
    rx = sp.Matrix([[1, 0, 0], [0, sp.cos(tx), -sp.sin(tx)], [0, sp.sin(tx), sp.cos(tx)]])
    ry = sp.Matrix([[sp.cos(ty), 0, sp.sin(ty)], [0, 1, 0], [-sp.sin(ty), 0, sp.cos(ty)]])
    rz = sp.Matrix([[sp.cos(tz), -sp.sin(tz), 0], [sp.sin(tz), sp.cos(tz), 0], [0, 0, 1]])
    return rz * ry * rx


def angular_velocity_map(theta) -> sp.Matrix:
    """G(theta): omega = G theta_dot, omega in the base frame (the paper's G).

    omega = theta_z' e_z + theta_y' Rz e_y + theta_x' Rz Ry e_x, so the columns of G are
    Rz Ry e_x, Rz e_y and e_z.
    """
    _tx, ty, tz = theta
    cy, sy, cz, sz = sp.cos(ty), sp.sin(ty), sp.cos(tz), sp.sin(tz)
    return sp.Matrix([[cz * cy, -sz, 0], [sz * cy, cz, 0], [-sy, 0, 1]])


def body_rate_map(theta) -> sp.Matrix:
    """Gb(theta) = R^T G: omega_body = Gb theta_dot, in closed form.

    The columns of G are Rz Ry e_x, Rz e_y and e_z, and R^T = Rx^T Ry^T Rz^T, so the columns of R^T G
    are Rx^T e_x, Rx^T Ry^T e_y and Rx^T Ry^T e_z: the ZYX body-rate map below, the same matrix as the
    product R^T G (tests/test_identities.py compares the inertia built from it with the paper's
    G^T R I_b R^T G). Written out, its entries and their tangents cost a few operations instead of the
    product of two trigonometric matrices (measured: pmpm_arc_step 1,513 -> 1,386 operations).
    """
    tx, ty, _ = theta
    cx, sx, cy, sy = sp.cos(tx), sp.sin(tx), sp.cos(ty), sp.sin(ty)
    return sp.Matrix([[1, 0, -sy], [0, cx, sx * cy], [0, -sx, cx * cy]])


def joint_positions(si: dict):
    """Base joints b_i (base frame) and platform joints p_i (platform frame), 3-vectors."""
    g = si["geometry"]
    rb, rp, h = g["base_radius"], g["platform_radius"], g["pole_height"]
    phi = si["derived"]["base_angles"]
    psi = si["derived"]["platform_angles"]
    b = [sp.Matrix([rb * cos(a), rb * sin(a), -h]) for a in phi]
    p = [sp.Matrix([rp * cos(a), rp * sin(a), 0.0]) for a in psi]
    return b, p


@dataclass
class Kinematics:
    theta: sp.Matrix  # 3 input symbols (or expressions)
    R: sp.Matrix  # 3x3 rotation
    G: sp.Matrix  # 3x3, omega = G theta_dot
    Gb: sp.Matrix  # 3x3, body angular velocity map R^T G
    l: sp.Matrix  # 3 joint-to-joint lengths, m
    x_m: sp.Matrix  # 3 contractions, m
    eps: sp.Matrix  # 3 relative contractions x_m / L0
    J: sp.Matrix  # 3x3, dx_m/dt = J omega (first-order influence coefficients)
    J_p: sp.Matrix  # 3x3, J_p = J G = dx_m / dtheta


def kinematics(g: Graph, theta: sp.Matrix, si: dict) -> Kinematics:
    """Contractions x_m(theta), J and J_p = dx_m/dtheta (the paper's J, J_p of Eq. 1).

    J_p is obtained by the chain rule through the definition graph (l_i^2 is linear in the
    entries of R); J comes from the geometry, J_i = (u_i x P_i)^T with u_i the unit vector from
    the base joint to the platform joint, so that J_p = J G is an identity the tests check.
    """
    m = si["muscle"]
    L0, lfit = m["nominal_length"], m["fitting_length"]
    R = g.define_matrix("R", rotation(theta))
    G = g.define_matrix("G", angular_velocity_map(theta))
    Gb = g.define_matrix("Gb", body_rate_map(theta))
    b, p = joint_positions(si)
    P, l, x_m, eps = [], [], [], []

    def omega(seed):
        """omega = G theta' for the theta' of a seed (the seed's rates of theta; 0 where it has none)."""
        return G * sp.Matrix([seed.get(theta[k], 0) for k in range(3)])

    for i in range(3):
        Pi = g.define_matrix(f"P{i}_", R * p[i])
        # d(R p_i) = omega x (R p_i): dR/dtheta_k = [G e_k]x R, an identity of the rotation; a tangent
        # of P_i by it costs a cross product instead of the tangents of R's trigonometric products
        for a in range(3):
            if Pi[a] in g.defs:
                g.rules[Pi[a]] = lambda seed, a=a, Pi=Pi: omega(seed).cross(Pi)[a]
        # l_i^2 = |P_i - b_i|^2 = |p_i|^2 + |b_i|^2 - 2 P_i . b_i, since |P_i| = |R p_i| = |p_i|
        c = float(p[i].dot(p[i]) + b[i].dot(b[i]))
        li = g.define(f"l{i}", sp.sqrt(c - 2 * Pi.dot(b[i])))
        xi = g.define(f"xm{i}", L0 + lfit - li)
        P.append(Pi)
        l.append(li)
        x_m.append(xi)
        eps.append(g.define(f"eps{i}", xi / L0))
    x_m = sp.Matrix(x_m)
    # J_i = (u_i x P_i)^T with u_i = (P_i - b_i) / l_i, = (P_i x b_i)^T / l_i since P_i x P_i = 0
    inv_l = [g.define(f"rl{i}", 1 / l[i]) for i in range(3)]
    J = g.define_matrix("J", sp.Matrix([list(P[i].cross(b[i]).T * inv_l[i]) for i in range(3)]))
    # J_p = dx_m/dtheta = J G (dx_m/dt = J omega, omega = G theta'): the same matrix as the chain rule
    # through l_i = |R p_i - b_i| (the tests compare the two), and its tangents (J_p' of Eq. 5, the
    # inertia's in Eq. 18) go through omega x P_i instead of the second derivatives of R
    J_p = g.define_matrix("Jp", J * G)
    return Kinematics(theta, R, G, Gb, sp.Matrix(l), x_m, sp.Matrix(eps), J, J_p)


def jacobian_rate(g: Graph, kin: Kinematics, theta_dot: sp.Matrix) -> sp.Matrix:
    """dJ_p/dt = sum_k (dJ_p/dtheta_k) theta_dot_k, by a tangent through the graph (for Eq. 5)."""
    seed = {kin.theta[k]: theta_dot[k] for k in range(3)}
    return sp.Matrix(3, 3, lambda i, j: g.tangent(kin.J_p[i, j], seed, tag="rate"))
