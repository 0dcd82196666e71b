"""The simulator's plant ("truth"): deliberately richer than the controller's model.

Differences from the model the controller is designed on (Eq. 1-5):
- full rotational dynamics, M(theta) theta'' + C(theta, theta') theta' = torques, with the
  gyroscopic/Coriolis term from the Christoffel symbols of M = I_p (Eq. 1 leaves it out):
  C(theta, theta') theta' = M' theta' - 1/2 grad_theta(theta'^T M theta');
- yaw is a state, restored only by the muscle tensions through the geometry (J_p^T F_m);
- gravity of the moving arm, centre of mass above the ball joint (destabilising);
- muscles with smooth Coulomb and viscous friction, F = p A_m + F_r - F_c tanh(x_m'/v_s) - c_v x_m',
  and force-model errors (scales on the pressure term and on F_r);
- pressures fed by bidirectional orifice flow (supply -> muscle, muscle -> atmosphere), with
  different polytropic exponents for charging, venting and the volume change (Richer & Hurmuzlu),
  true dead volume and valve area;
- valve spools as first-order lags of their on/off command (the PWM itself is applied by the
  integrator, templates/pmpm_plant.c.j2).
True parameters are inputs (``PARAMS``), so Monte Carlo draws need no regeneration; the geometry is
the controller's.
"""

from __future__ import annotations

import sympy as sp

from . import actuator, kinematics, platform
from .graph import Graph

#: the plant's parameter vector: (name, unit, meaning)
PARAMS = (
    ("inertia_scale", "-", "true platform inertia / nominal"),
    ("c_s0", "N m s/rad", "true joint damping, x"),
    ("c_s1", "N m s/rad", "true joint damping, y"),
    ("c_s2", "N m s/rad", "true joint damping, z"),
    ("gravity_moment", "N m", "m g l_c of the arm (centre of mass l_c above the ball joint)"),
    ("friction_coulomb", "N", "muscle Coulomb friction F_c"),
    ("friction_speed", "m/s", "smoothing speed v_s of tanh"),
    ("friction_viscous", "N s/m", "muscle viscous friction c_v"),
    ("force_scale", "-", "true / nominal pressure term of Eq. 2"),
    ("rubber_scale", "-", "true / nominal F_r"),
    ("alpha_in", "-", "polytropic exponent, charging"),
    ("alpha_out", "-", "polytropic exponent, venting"),
    ("alpha_volume", "-", "polytropic exponent, volume change"),
    ("dead_volume", "m^3", "true tubing dead volume"),
    ("area_scale", "-", "true / nominal valve effective area"),
    ("spool_time", "s", "valve spool time constant"),
    ("temperature", "K", "true air temperature"),
    ("unit_mass_scale", "-", "true / nominal driving-unit mass"),
)
N_PARAMS = len(PARAMS)
#: state: theta[3], theta_dot[3], p[3] (gauge), spool_in[3], spool_out[3]
N_STATE = 15


def _flow(g: Graph, p_hi_abs, p_lo_abs, si: dict, name: str):
    """Bidirectional orifice flow from the higher to the lower pressure, per unit area: sign * p_u Psi / sqrt(T)."""
    up = g.define(f"{name}_up", sp.Max(p_hi_abs, p_lo_abs))
    down = g.define(f"{name}_dn", sp.Min(p_hi_abs, p_lo_abs))
    psi = actuator.flow_function(g, down / up, si, name)
    sign = sp.Piecewise((1, p_hi_abs >= p_lo_abs), (-1, True))
    return g.define(f"{name}_q", sign * up * psi)


def plant_rhs(g: Graph, x: sp.Matrix, cmd: sp.Matrix, d_p: sp.Matrix, prm: sp.Matrix, si: dict) -> sp.Matrix:
    """x' of the truth model for the state x, valve commands cmd[6] in {0, 1}, torque d_p[3]."""
    P = {name: prm[i] for i, (name, _, _) in enumerate(PARAMS)}
    th, thd, p = x[0:3, :], x[3:6, :], x[6:9, :]
    s_in, s_out = x[9:12, :], x[12:15, :]
    air = si["air"]
    p_atm = air["atmospheric_pressure"]
    p_s = si["derived"]["supply_pressure_abs"]
    kin = kinematics.kinematics(g, th, si)
    # rotational dynamics: M = I_p with the true inertia and unit mass
    M = platform.inertia_p(g, kin, si, P["inertia_scale"], P["unit_mass_scale"])
    seed = {th[k]: thd[k] for k in range(3)}
    Mdot = sp.Matrix(3, 3, lambda i, j: g.tangent(M[i, j], seed, tag="Md"))
    kinetic2 = (thd.T * M * thd)[0, 0]
    grad = sp.Matrix([g.diff(g.define("T2", kinetic2), th[k]) for k in range(3)])
    coriolis = Mdot * thd - grad / 2
    # gravity: U = m g l_c cos(theta_x) cos(theta_y) for the centre of mass on the platform z axis
    mgl = P["gravity_moment"]
    tau_g = sp.Matrix([mgl * sp.sin(th[0]) * sp.cos(th[1]), mgl * sp.cos(th[0]) * sp.sin(th[1]), 0])
    # muscles: Eq. 2 with scaled pressure and rubber terms, minus friction
    xm_dot = g.define_matrix("xmd", kin.J_p * thd)
    rubber = actuator.muscle_force(g, kin.eps, sp.zeros(3, 1), si)  # at p = 0: F = F_r, and A_m
    F = []
    for i in range(3):
        fric = P["friction_coulomb"] * sp.tanh(xm_dot[i] / P["friction_speed"]) + P["friction_viscous"] * xm_dot[i]
        F.append(g.define(f"Ft{i}", P["force_scale"] * p[i] * rubber.A_m[i] + P["rubber_scale"] * rubber.F[i] - fric))
    F = sp.Matrix(F)
    c_s = sp.Matrix([P["c_s0"], P["c_s1"], P["c_s2"]])
    w = kin.G * thd
    damping = kin.G.T * sp.Matrix([w[i] * c_s[i] for i in range(3)])
    torque = kin.J_p.T * F - coriolis - damping + tau_g - d_p
    pl = si["platform"]
    torque[2] -= pl["yaw_stiffness"] * th[2] + pl["yaw_preload"]
    Minv = g.inverse("Minv", M)
    thdd = Minv * torque
    # pressures
    V, dV = actuator.volume(g, kin.eps, si, P["dead_volume"])
    ae = si["valve"]["effective_area"] * P["area_scale"]
    rt = air["gas_constant"] * P["temperature"]
    pdot = []
    for i in range(3):
        Vd = g.define(f"Vd{i}", dV[i] * xm_dot[i])
        pa = g.define(f"pabs{i}", p[i] + p_atm)
        q_in = g.define(f"qin{i}", s_in[i] * ae * _flow(g, p_s, pa, si, f"fi{i}") / sp.sqrt(P["temperature"]))
        q_out = g.define(f"qout{i}", s_out[i] * ae * _flow(g, pa, p_atm, si, f"fo{i}") / sp.sqrt(P["temperature"]))
        pdot.append((rt * (P["alpha_in"] * q_in - P["alpha_out"] * q_out) - P["alpha_volume"] * pa * Vd) / V[i])
    tv = P["spool_time"]
    sdot = [(cmd[i] - x[9 + i]) / tv for i in range(6)]
    return sp.Matrix(list(thd) + list(thdd) + pdot + sdot)
