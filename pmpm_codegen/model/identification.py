"""Identification models: the parts of the model that are linear (or nearly) in their parameters.

The same blocks as the controller's model and the simulator's plant, with the coefficients that a
rig test measures turned into inputs, so that least squares can fit them (pmpm_codegen/ident):

- **muscle force map** (Eq. 2, static test): F = p [a (1 - k eps)^2 - b] + c0 + c1 eps + c2 eps^2,
  nonlinear only in k; the regressor is dF/d(a, b, k, c0, c1, c2), derived through the graph;
- **valve flow** (Eq. 3, flow test): q = u A_e p_u Psi(p_d/p_u) / sqrt(T), linear in A_e;
- **platform** (Eq. 1 in roll and pitch, rig test): J_p^T F_m(eps, p) = s_I I_p theta''
  + G^T diag(G theta') c_s + F_c J_p^T tanh(J_p theta' / v_s) + c_v J_p^T J_p theta'
  + F_h J_p^T z - tau_g(m g l_c) + d_pn: linear in (s_I, c_s, F_c, c_v, F_h, m g l_c, d_pn), z the
  muscles' Dahl hysteresis states (an input: the fit integrates them along the measured contractions).
  The left side is the muscle torque from the measured pressures through the force map (identified
  first). Muscle friction, hysteresis and the arm's gravity are the simulator's plant terms
  (plant.muscle_friction, plant.gravity_torque, plant.py's Dahl law); the controller's model lumps
  them into d_pn and its bound d_p_max.
"""

from __future__ import annotations

import sympy as sp

from . import actuator, kinematics, plant, platform
from .graph import Graph

#: the coefficients of Eq. 2 as the static test fits them (config: muscle.force_a, force_b, force_k, rubber_force)
FORCE_PARAMS = (
    ("force_a", "m^2", "a of Eq. 2"),
    ("force_b", "m^2", "b of Eq. 2"),
    ("force_k", "-", "k of Eq. 2 (slide effect)"),
    ("rubber_c0", "N", "F_r = c0 + c1 eps + c2 eps^2"),
    ("rubber_c1", "N", "c1 of F_r"),
    ("rubber_c2", "N", "c2 of F_r"),
)


def rig_params(n_q: int) -> tuple:
    """The parameters of the rig regression (name, unit, meaning), in the column order of its regressor."""
    out = [
        ("inertia_scale", "-", "effective I_p / nominal I_p (platform and driving units together)"),
        ("c_s0", "N m s/rad", "joint damping about x (Eq. 1)"),
        ("c_s1", "N m s/rad", "joint damping about y"),
        ("c_s2", "N m s/rad", "joint damping about z"),
        ("friction_coulomb", "N", "muscle Coulomb friction F_c (with the hysteresis band)"),
        ("friction_viscous", "N s/m", "muscle viscous friction c_v"),
        ("hysteresis_force", "N", "muscle Dahl hysteresis amplitude F_h"),
        ("gravity_moment", "N m", "m g l_c of the arm"),
    ]
    out += [(f"d_pn{j}", "N m", f"lumped task disturbance, channel {j} (Eq. 11)") for j in range(n_q)]
    return tuple(out)


def force_model(eps, p, prm):
    """Eq. 2 with its coefficients ``prm`` = (a, b, k, c0, c1, c2): the muscle force, N."""
    a, b, k, c0, c1, c2 = prm
    return p * (a * (1 - k * eps) ** 2 - b) + c0 + c1 * eps + c2 * eps**2


def force_regression(g: Graph, eps, p, prm: sp.Matrix) -> tuple[sp.Matrix, sp.Matrix]:
    """F (1x1) and its regressor dF/dprm (1x6), the partials taken through the graph."""
    F = g.define("Fid", force_model(eps, p, list(prm)))
    return sp.Matrix([[F]]), sp.Matrix([[g.diff(F, prm[j]) for j in range(len(prm))]])


def flow_regression(g: Graph, p_up, p_dn, u, si: dict) -> sp.Matrix:
    """dq/dA_e of Eq. 3 (1x1): u p_u Psi(p_d / p_u) / sqrt(T), absolute pressures, so q = A_e times it."""
    psi = actuator.flow_function(g, p_dn / p_up, si, "fid")
    return sp.Matrix([[u * p_up * psi / sp.sqrt(si["air"]["temperature"])]])


def rig_regression(g: Graph, th, thd, thdd, p, z, force_prm, v_s, si: dict):
    """The muscle torque J_p^T F_m in the task channels (n_q x 1, N m), the regressor (n_q x n) of
    Eq. 1 with friction and gravity (module docstring), columns in `rig_params` order, and the
    torque's partials with respect to the measured pressures (n_q x 3) and the force map's
    coefficients (n_q x 6): what the fit needs to carry their uncertainty into its intervals."""
    nq = si["derived"]["n_q"]
    kin = kinematics.kinematics(g, th, si)
    F = sp.Matrix([g.define(f"Fm{i}", force_model(kin.eps[i], p[i], list(force_prm))) for i in range(3)])
    tau_m = (kin.J_p.T * F)[:nq, :]
    Ip = platform.inertia_p(g, kin, si)
    xm_dot = g.define_matrix("xmd", kin.J_p * thd)
    cols = [Ip * thdd]
    for j in range(3):
        e = sp.Matrix([1 if k == j else 0 for k in range(3)])
        cols.append(platform.damping_torque(kin, thd, e))
    cols.append(kin.J_p.T * sp.Matrix([plant.muscle_friction(xm_dot[i], 1, v_s, 0) for i in range(3)]))
    cols.append(kin.J_p.T * sp.Matrix([plant.muscle_friction(xm_dot[i], 0, 1, 1) for i in range(3)]))
    cols.append(kin.J_p.T * z)
    cols.append(-plant.gravity_torque(th, 1))
    for j in range(nq):
        cols.append(sp.Matrix([1 if k == j else 0 for k in range(3)]))
    Y = sp.Matrix.hstack(*cols)[:nq, :]
    dtau_dp = sp.Matrix(nq, 3, lambda j, i: g.diff(tau_m[j], p[i]))  # for the pressure transducers' offsets
    dtau_dprm = sp.Matrix(nq, len(force_prm), lambda j, i: g.diff(tau_m[j], force_prm[i]))  # for the force map's
    return tau_m, Y, dtau_dp, dtau_dprm
