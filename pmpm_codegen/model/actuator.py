"""Driving units: muscle force, inner volume, valve flow, pressure dynamics (the paper's Eq. 2-5).

Pressures: p is the GAUGE pressure of each muscle (Pa); the flow function and Eq. 4 use the
absolute pressure p + p_atm. Mass flows are in kg/s, positive into the muscle.

The control channels. The paper's tau-space design inverts g_tau = T ... with T = J_p^T; on the
rig's symmetric geometry the yaw column of J_p vanishes at yaw = 0, so that T is singular where
the rig works. With ``channels = "roll_pitch_pretension"`` (default) the third channel is the mean
muscle force instead, x3 = T F_m with T = [rows roll, pitch of J_p^T; (1/3)(1, 1, 1)]: roll and
pitch torques (N m) and the common-mode force (N) regulated to a pretension, yaw being passive.
With ``channels = "roll_pitch_yaw"`` T = J_p^T (the paper literally), which needs a geometry whose
J_p is invertible (twisted muscles) and, for the muscles to stay in tension, a yaw restoring
element. `pmpm_codegen.design` checks cond(T) over the workspace either way.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from . import exact
from .graph import Graph
from .kinematics import Kinematics


def flow_constants(kappa: float, R: float) -> dict:
    """C1, C2, P_cr of the orifice flow (Richer & Hurmuzlu 2000)."""
    pcr = exact.power(2.0 / (kappa + 1.0), kappa / (kappa - 1.0))
    c1 = exact.sqrt(kappa / R * exact.power(2.0 / (kappa + 1.0), (kappa + 1.0) / (kappa - 1.0)))
    c2 = exact.sqrt(2.0 * kappa / (R * (kappa - 1.0)))
    return {"C1": c1, "C2": c2, "P_cr": pcr}


@dataclass
class Muscle:
    F: sp.Matrix  # F_m bar (Eq. 2 without delta_F), N
    A_m: sp.Matrix  # dF/dp = a (1 - k eps)^2 - b, m^2
    dF_dx: sp.Matrix  # dF/dx_m, N/m


def muscle_force(g: Graph, eps: sp.Matrix, p: sp.Matrix, si: dict) -> Muscle:
    """Eq. 2: F_m,i = p_i [a (1 - k eps_i)^2 - b] + F_r(eps_i), F_r = c0 + c1 eps + c2 eps^2.

    Returns the calculable part F_m bar and its partials (diagonal, as vectors):
    dF/dp = a (1 - k eps)^2 - b and dF/dx_m = (p dA/deps + dF_r/deps) / L0.
    """
    m = si["muscle"]
    a, b, k, L0 = m["force_a"], m["force_b"], m["force_k"], m["nominal_length"]
    c0, c1, c2 = m["rubber_force"]
    F, A, dF = [], [], []
    for i in range(3):
        e = eps[i]
        one_ke = g.define(f"omke{i}", 1 - k * e)
        Ai = g.define(f"Am{i}", a * one_ke**2 - b)
        F.append(g.define(f"F{i}", p[i] * Ai + c0 + c1 * e + c2 * e**2))
        A.append(Ai)
        dF.append(g.define(f"dFdx{i}", (p[i] * (-2 * a * k * one_ke) + c1 + 2 * c2 * e) / L0))
    return Muscle(sp.Matrix(F), sp.Matrix(A), sp.Matrix(dF))


def volume(g: Graph, eps: sp.Matrix, si: dict, dead_volume=None) -> tuple[sp.Matrix, sp.Matrix]:
    """Inner volume V(eps) = pi r0^2 L0 (1-eps)[1 - (1-eps)^2 cos^2 a0]/sin^2 a0 + V_dead, and dV/dx_m.

    ``dead_volume`` (an input or a number) replaces the config's for the simulator's plant.
    """
    m = si["muscle"]
    L0 = m["nominal_length"]
    v0, c2 = volume_constants(si)
    V, dV = [], []
    for i in range(3):
        s = g.define(f"ome{i}", 1 - eps[i])
        vd = m["dead_volume"] if dead_volume is None else dead_volume
        V.append(g.define(f"V{i}", v0 * s * (1 - c2 * s**2) + vd))
        dV.append(g.define(f"dVdx{i}", v0 * (3 * c2 * s**2 - 1) / L0))
    return sp.Matrix(V), sp.Matrix(dV)


def volume_constants(si: dict) -> tuple[float, float]:
    """pi r0^2 L0 / sin^2 a0 and cos^2 a0 of the volume formula (in exact arithmetic: coefficients)."""
    m = si["muscle"]
    a0 = si["derived"]["braid_angle"]
    return (
        exact.f(exact.MP.pi * exact.mpf(m["inner_radius"]) ** 2 * m["nominal_length"] / exact.MP.sin(a0) ** 2),
        exact.f(exact.MP.cos(a0) ** 2),
    )


def flow_function(g: Graph, sigma, si: dict, name: str):
    """Psi(sigma), sigma = p_down / p_up (absolute), so that q = u A_e p_up Psi / sqrt(T) (Eq. 3).

    Dimensionally consistent form of Eq. 3: q = u A_e p_u/(R T_u) f with f = R sqrt(T_u) Psi.
    Psi = C2 s^(1/kappa) sqrt(1 - s^((kappa-1)/kappa)) with s = min(max(sigma, P_cr), 1): the
    unchoked formula evaluated at P_cr equals the choked value C1 exactly, so the clamp gives the
    piecewise function (choked for sigma <= P_cr) without a branch, and one power per evaluation
    (s^((kappa-1)/kappa) = s / s^(1/kappa)).
    """
    kappa = si["air"]["kappa"]
    c = flow_constants(kappa, si["air"]["gas_constant"])
    s = g.define(f"{name}_s", sp.Min(sp.Max(sigma, c["P_cr"]), 1))
    r = g.define(f"{name}_r", s ** (1.0 / kappa))
    return g.define(f"{name}_psi", c["C2"] * r * sp.sqrt(1 - s / r))


def max_flow(si: dict) -> float:
    """The largest mass flow a valve passes, kg/s: choked inlet from the supply at full duty."""
    air = si["air"]
    c = flow_constants(air["kappa"], air["gas_constant"])
    return (
        si["valve"]["effective_area"] * si["derived"]["supply_pressure_abs"] * c["C1"] / exact.sqrt(air["temperature"])
    )


def _valve_gain(g: Graph, p_up, p_dn, si: dict, name: str):
    """max(A_e p_up Psi(p_dn / p_up) / sqrt(T), floor): one valve's mass flow per unit duty."""
    air, valve = si["air"], si["valve"]
    psi = flow_function(g, p_dn / p_up, si, name)
    floor = valve["flow_gain_floor"] * max_flow(si)
    return sp.Max(valve["effective_area"] / exact.sqrt(air["temperature"]) * p_up * psi, floor)


def flow_gains(g: Graph, p: sp.Matrix, si: dict) -> tuple[sp.Matrix, sp.Matrix]:
    """K_q of Eq. 3/25 per unit duty (kg/s): inlet from the supply, outlet to the atmosphere.

    K_in,i = A_e p_s Psi(p_i/p_s)/sqrt(T), K_out,i = A_e p_i Psi(p_atm/p_i)/sqrt(T) (absolute
    pressures), each floored at ``flow_gain_floor`` x the choked inlet gain so that the duty
    u = q / K_q of Eq. 25 stays finite where a valve has no pressure difference across it.
    """
    p_atm = si["air"]["atmospheric_pressure"]
    p_s = si["derived"]["supply_pressure_abs"]
    k_in, k_out = [], []
    for i in range(3):
        pa = g.define(f"pabs{i}", p[i] + p_atm)
        k_in.append(g.define(f"Kin{i}", _valve_gain(g, p_s, pa, si, f"fin{i}")))
        k_out.append(g.define(f"Kout{i}", _valve_gain(g, pa, p_atm, si, f"fout{i}")))
    return sp.Matrix(k_in), sp.Matrix(k_out)


def active_valve_gains(g: Graph, p: sp.Matrix, charging, si: dict) -> sp.Matrix:
    """The gain of the valve that acts (Eq. 25): K_in,i where charging[i], else K_out,i.

    The same values as `flow_gains`, with one flow-function evaluation (one power) per muscle
    instead of two: the pressures across the active valve are chosen first.
    """
    p_atm = si["air"]["atmospheric_pressure"]
    p_s = si["derived"]["supply_pressure_abs"]
    k = []
    for i in range(3):
        pa = g.define(f"pabs{i}", p[i] + p_atm)
        up = g.define(f"pup{i}", sp.Piecewise((p_s, charging[i]), (pa, True)))
        dn = g.define(f"pdn{i}", sp.Piecewise((pa, charging[i]), (p_atm, True)))
        k.append(g.define(f"Kact{i}", _valve_gain(g, up, dn, si, f"fact{i}")))
    return sp.Matrix(k)


def pressure_rate(p, V, V_dot, q_m, lam_a, lam_b, si: dict) -> sp.Matrix:
    """Eq. 4: p_i' = lambda_b,i R T q_m,i / V_i - lambda_a,i p_abs,i V_i' / V_i."""
    air = si["air"]
    rt = air["gas_constant"] * air["temperature"]
    p_atm = air["atmospheric_pressure"]
    return sp.Matrix([(lam_b[i] * rt * q_m[i] - lam_a[i] * (p[i] + p_atm) * V_dot[i]) / V[i] for i in range(3)])


def actuation_map(g: Graph, kin: Kinematics, si: dict) -> sp.Matrix:
    """T(theta): x3 = T F_m, the channels the muscle-space step controls (see module docstring)."""
    JpT = kin.J_p.T
    if si["control"]["channels"] == "roll_pitch_yaw":
        return JpT
    third = sp.Rational(1, 3)
    return sp.Matrix([list(JpT.row(0)), list(JpT.row(1)), [third, third, third]])


def actuation_map_rate(si: dict, Jp_dot: sp.Matrix) -> sp.Matrix:
    """dT/dt from dJ_p/dt: the pretension row of T is constant."""
    JdT = Jp_dot.T
    if si["control"]["channels"] == "roll_pitch_yaw":
        return JdT
    return sp.Matrix([list(JdT.row(0)), list(JdT.row(1)), [0, 0, 0]])


@dataclass
class ActuatorDynamics:
    T: sp.Matrix  # actuation map, 3x3
    x3: sp.Matrix  # T F_m: the measured channel outputs
    f_tau0: sp.Matrix  # parameter-free part of f_tau: T' F + T dF/dx_m x_m'
    phi3T: sp.Matrix  # 3x9 regressor transposed (Eq. 19)
    A_f: sp.Matrix  # diag entries p_abs V'/V, 1/s x Pa
    A_g: sp.Matrix  # diag entries R T / V, J/(kg m^3)
    muscle: Muscle
    V: sp.Matrix
    V_dot: sp.Matrix


def actuator_dynamics(g, kin: Kinematics, Jp_dot, theta_dot, p, q_m, si) -> ActuatorDynamics:
    """Eq. 5 and Eq. 19 in the channels x3 = T F_m.

    x3' = f_tau + g_tau q_m + d_tau with
      f_tau = T' F + T (dF/dx_m) x_m' - T (dF/dp) A_f lambda_a,  x_m' = J_p theta',
      g_tau = T (dF/dp) A_g diag(lambda_b),  A_f = diag(p_abs V'/V),  A_g = diag(R T / V).
    Eq. 19 then reads f_tau + g_tau q_m + d_taun = f_tau0 + phi3^T beta_tau with
      phi3^T = [-T (dF/dp) A_f, T (dF/dp) A_g diag(q_m), 1],  beta_tau = (lambda_a, lambda_b, d_taun),
    where f_tau0 = T' F + T (dF/dx_m) x_m' is the part of f_tau that carries no parameter (the
    paper's Eq. 19 leaves it implicit).
    """
    air = si["air"]
    rt = air["gas_constant"] * air["temperature"]
    p_atm = air["atmospheric_pressure"]
    mus = muscle_force(g, kin.eps, p, si)
    V, dV = volume(g, kin.eps, si)
    T = actuation_map(g, kin, si)
    Tdot = actuation_map_rate(si, Jp_dot)
    xm_dot = g.define_matrix("xmd", kin.J_p * theta_dot)
    V_dot = sp.Matrix([g.define(f"Vd{i}", dV[i] * xm_dot[i]) for i in range(3)])
    A_f = sp.Matrix([g.define(f"Af{i}", (p[i] + p_atm) * V_dot[i] / V[i]) for i in range(3)])
    A_g = sp.Matrix([g.define(f"Ag{i}", rt / V[i]) for i in range(3)])
    x3 = g.define_matrix("x3_", T * mus.F)
    f0 = Tdot * mus.F + T * sp.Matrix([mus.dF_dx[i] * xm_dot[i] for i in range(3)])
    f_tau0 = g.define_matrix("ft0_", f0)
    col_a = sp.Matrix(3, 3, lambda j, i: g.define(f"phia{j}{i}", -T[j, i] * mus.A_m[i] * A_f[i]))
    col_b = sp.Matrix(3, 3, lambda j, i: g.define(f"phib{j}{i}", T[j, i] * mus.A_m[i] * A_g[i] * q_m[i]))
    phi3T = col_a.row_join(col_b).row_join(sp.eye(3))
    return ActuatorDynamics(T, x3, f_tau0, phi3T, A_f, A_g, mus, V, V_dot)


def g_tau(act: ActuatorDynamics, lam_b) -> sp.Matrix:
    """g_tau = T (dF/dp) A_g diag(lambda_b) of Eq. 5."""
    return sp.Matrix(3, 3, lambda j, i: act.T[j, i] * act.muscle.A_m[i] * act.A_g[i] * lam_b[i])


def pressure_from_channels(g: Graph, kin: Kinematics, x3, si: dict) -> sp.Matrix:
    """p = f_p(x1, x3): F_m = T^-1 x3, then p_i = (F_m,i - F_r(eps_i)) / (a (1 - k eps_i)^2 - b)."""
    zero = sp.zeros(3, 1)
    mus = muscle_force(g, kin.eps, zero, si)  # with p = 0: F = F_r, A_m unchanged
    Tinv = g.inverse("Tinv", actuation_map(g, kin, si))
    F = Tinv * x3
    return sp.Matrix([(F[i] - mus.F[i]) / mus.A_m[i] for i in range(3)])
