"""The simulator's plant ("truth"): deliberately richer than the controller's model.

Differences from the model the controller is designed on (Eq. 1-5):
- full rotational dynamics, M(theta) theta'' + C(theta, theta') theta' = torques, with the
  gyroscopic/Coriolis term of M = I_p (Eq. 1 leaves it out), the Christoffel form
  C(theta, theta') theta' = M' theta' - 1/2 grad_theta(theta'^T M theta') computed Newton-Euler style
  (``coriolis_terms``): Euler's equations in the body frame, omega_b = Gb theta', and the unit masses on
  x_m' = J_p theta',
    C theta' = Gb^T (I_b Gb' theta' + omega_b x I_b omega_b) + m_u J_p^T (J_p' theta'),
  the same vector (the Euler-Lagrange force of T = 1/2 omega_b^T I_b omega_b + 1/2 m_u |x_m'|^2), and
  theta'' = M^-1 (torques - C theta') by Cramer's rule (Graph.solve);
- yaw is a state, restored only by the muscle tensions through the geometry (J_p^T F_m);
- gravity of the moving arm, centre of mass above the ball joint (destabilising);
- muscles with smooth Coulomb and viscous friction and a Dahl hysteresis force (below),
  F = p A_m + F_r - F_c tanh(x_m'/v_s) - c_v x_m' - F_h z, and force-model errors (scales on the
  pressure term and on F_r);
- pressures fed by bidirectional orifice flow (supply -> muscle, muscle -> atmosphere), with
  different polytropic exponents for charging, venting and the volume change (Richer & Hurmuzlu),
  true dead volume and valve area;
- valve spools as first-order lags of their on/off command, s' = (c(t - t_d) - s)/tau_v, behind a
  pure dead time t_d (``dead_time``): the PWM and the delayed command edges are applied by the
  integrator, templates/src/pmpm_plant.c.j2, which integrates the spools exactly between the edges;
- muscle force hysteresis with shape (Dahl), one state z_i in [-1, 1] per muscle:
    z_i' = (x_m,i' - |x_m,i'| z_i) / delta_h,    F_i -= F_h z_i,
  rate-independent; after a reversal z moves from -+1 to +-1 as 1 - 2 exp(-|dx_m| / delta_h), so
  a cycle of contraction amplitude A (x_m in [x0 - A, x0 + A]) has the steady loop
  z = +-tanh(A/delta_h) at the ends, a band of at most 2 F_h between the extending and contracting
  branches and dissipates 4 F_h (A - delta_h tanh(A/delta_h)) per cycle. With F_h = 0 the force is
  the one without hysteresis exactly (z still evolves, bounded, unused);
- supply pressure droop under flow, a first-order supply line/reservoir: the inlet valves see
  p_sup = p_s - dp_sup with
    dp_sup' = (R_sup Q_in - dp_sup) / tau_sup,   Q_in = sum_i q_in,i (kg/s, signed),
  i.e. a line of resistance R_sup (Pa s/kg, the regulator's droop line) feeding a volume V_sup,
  tau_sup = R_sup V_sup / (n R T); quasi-static it is p_sup = p_s - R_sup Q_in. With R_sup = 0 and
  dp_sup(0) = 0 the supply is stiff (dp_sup stays 0 exactly).
The state is x = (theta[3], theta_dot[3], p[3] gauge, s_in[3], s_out[3], z[3], dp_sup): the layout
of the first 15 entries is unchanged, the new states start at 0 (the runner's initial state).

With a supply shut-off valve declared (config ``[shutoff]``, position "supply": between the supply and the
three inlets; docs/design-notes.md, "The supply shut-off valve") three states follow, all 0 at the start
(valve open, line at the supply pressure): the valve's closure c_sh (0 open, 1 shut), the line's pressure
deficit dp_l = p_s - p_l behind it, and its command u_sh in {0, 1} (1: cut; an input held over the period,
x' = 0, which the loop sets after each period so that pmpm_plant_period's signature stays the same):
    c_sh' = (u_sh - c_sh) / tau_sh,                  tau_sh = response_time / 3 (95 % at the response time)
    q_sh = (1 - c_sh) (p_sup - p_l) / R_sh,          supply -> line through the open valve (kg/s)
    q_ex = c_sh (p_l - p_atm) / R_sh                 line -> exhaust (a 3/2 valve, ``vents``; else 0)
    dp_l' = -n R T (q_sh - Q_in - q_ex) / V_l        the line volume V_l, isothermal (n = 1, see below)
    dp_sup' = (R_sup q_sh - dp_sup) / tau_sup        the supply droop, now under the shut-off's flow
and the inlet valves see p_l instead of p_sup. The valve's ports are linear resistances R_sh (``flow_resistance``,
its nominal flow: the line is small and an orifice law would make it stiff at equal pressures); n = 1: the line's
air is m_l = p_l V_l / (R T), so m_l' = q_sh - Q_in - q_ex exactly (the mass balance tests/test_shutoff.py checks).
True parameters are inputs (``PARAMS``), so Monte Carlo draws need no regeneration; the geometry is
the controller's. Sensor offsets and noise are applied by the runner (pmpm_codegen/sim/runner.py).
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
    ("dead_time", "s", "valve dead time t_d before the spool responds to a command edge (integrator only)"),
    ("hysteresis_force", "N", "Dahl hysteresis amplitude F_h (half the band)"),
    ("hysteresis_length", "m", "Dahl characteristic contraction delta_h"),
    ("supply_resistance", "Pa s/kg", "supply droop R_sup per total inlet mass flow"),
    ("supply_time", "s", "supply line/reservoir time constant tau_sup"),
)
N_PARAMS = len(PARAMS)
#: state: theta[3], theta_dot[3], p[3] (gauge), spool_in[3], spool_out[3], z[3] (Dahl), dp_sup (Pa)
N_STATE = 19
#: where the states start (the C integrator reads these)
I_SPOOL, I_HYST, I_SUPPLY = 9, 15, 18
#: with a shut-off valve declared: its closure, the line's pressure deficit, its command (an input kept in the state)
I_CLOSURE, I_LINE, I_CUT = 19, 20, 21


def n_state(si: dict) -> int:
    """The state's size for a config: N_STATE, and three more with a supply shut-off valve (``[shutoff]``)."""
    return N_STATE + (3 if "shutoff" in si else 0)


def shutoff_time_step(si: dict) -> float:
    """Half the line's time constant behind an open shut-off valve, R_sh V_l / (2 R T) (s): the integrator's step
    bound with the valve declared. Kutta's RK3 is stable on the line's linear part up to 2.5 time constants; at
    half of one its error through a cut and a refill is 7.8e-5 of the supply pressure (40 Pa, a sixth of the ADC's
    step; 6.0e-4 at a whole time constant), tests/test_shutoff.py."""
    sh, air = si["shutoff"], si["air"]
    return 0.5 * sh["flow_resistance"] * sh["line_volume"] / (air["gas_constant"] * air["temperature"])


def _flow(g: Graph, p_hi_abs, p_lo_abs, si: dict, name: str):
    """Bidirectional orifice flow from the higher to the lower pressure, per unit area: sign * p_u Psi / sqrt(T)."""
    up = g.define(f"{name}_up", sp.Max(p_hi_abs, p_lo_abs))
    down = g.define(f"{name}_dn", sp.Min(p_hi_abs, p_lo_abs))
    psi = actuator.flow_function(g, down / up, si, name)
    sign = sp.Piecewise((1, p_hi_abs >= p_lo_abs), (-1, True))
    return g.define(f"{name}_q", sign * up * psi)


def gravity_torque(th, mgl) -> sp.Matrix:
    """Torque of the arm's weight, U = m g l_c cos(theta_x) cos(theta_y): centre of mass on the
    platform z axis, l_c above the ball joint (destabilising: it adds to J_p^T F_m)."""
    return sp.Matrix([mgl * sp.sin(th[0]) * sp.cos(th[1]), mgl * sp.cos(th[0]) * sp.sin(th[1]), 0])


def muscle_friction(xm_dot, f_c, v_s, c_v):
    """Friction force of one muscle against its contraction rate: smooth Coulomb plus viscous, N."""
    return f_c * sp.tanh(xm_dot / v_s) + c_v * xm_dot


def coriolis_terms(g: Graph, kin, thd: sp.Matrix, xm_dot: sp.Matrix, si: dict, inertia_scale, mass_scale):
    """C(theta, theta') theta' of M = I_p = Gb^T I_b Gb + m_u J_p^T J_p, Newton-Euler style (no derivative of M).

    The kinetic energy is T = 1/2 omega_b^T I_b omega_b + 1/2 m_u |x_m'|^2 with the body rate omega_b = Gb theta'
    (kinematics.body_rate_map, R^T G: the body frame, where I_b is constant) and x_m' = J_p theta' (``xm_dot``).
    Its Euler-Lagrange force d/dt dT/dtheta' - dT/dtheta is, term by term,
      rigid body:  Gb^T (I_b omega_b' + omega_b x I_b omega_b),   omega_b' = Gb theta'' + Gb' theta',
        Euler's equations pulled back by dT/dtheta' = Gb^T I_b omega_b, through the identity of the body-rate
        map d(Gb theta')/dtheta - Gb' = [omega_b]x Gb (for the base-frame G it holds with -[omega]x, and the
        gyroscopic term would change sign: tests/test_plant_coriolis.py checks the whole vector);
      unit masses: m_u J_p^T (J_p theta'' + J_p' theta'), since d(J_p theta')/dtheta = J_p' (the mixed second
        derivatives of x_m are symmetric), so that the two terms in J_p'^T J_p theta' cancel.
    Their theta'' parts make M theta'', so
      C theta' = Gb^T (I_b Gb' theta' + omega_b x I_b omega_b) + J_p^T m_u J_p' theta',
    the same vector as the Christoffel form M' theta' - 1/2 grad_theta(theta'^T M theta'), from one tangent of
    omega_b and one of x_m' along theta -> theta' instead of the tangents of the six entries of M and the gradient
    of theta'^T M theta' (pmpm_plant_rhs 1,405 -> 820 operations).

    Returns the rigid body's torque Gb^T (...) and the units' inertial forces m_u J_p' theta' (N, along the
    muscles: the plant subtracts them from the tensions before J_p^T, one product instead of two).
    """
    Ib, mu = platform.inertias(si, inertia_scale, mass_scale)
    seed = {kin.theta[k]: thd[k] for k in range(3)}
    w_b = g.define_matrix("wb", kin.Gb * thd)
    h_b = g.define_matrix("hb", Ib * w_b)  # body angular momentum I_b omega_b
    gbd_thd = sp.Matrix([g.tangent(w_b[i], seed, tag="Gbd") for i in range(3)])  # Gb' theta'
    jpd_thd = sp.Matrix([g.tangent(xm_dot[i], seed, tag="Jpd") for i in range(3)])  # J_p' theta'
    body = g.define_matrix("cb", Ib * gbd_thd + w_b.cross(h_b))
    return kin.Gb.T * body, g.define_matrix("cm", mu * jpd_thd)


def plant_rhs(g: Graph, x: sp.Matrix, cmd: sp.Matrix, d_p: sp.Matrix, prm: sp.Matrix, si: dict) -> sp.Matrix:
    """x' of the truth model for the state x, valve commands cmd[6] in {0, 1}, torque d_p[3]."""
    P = {name: prm[i] for i, (name, _, _) in enumerate(PARAMS)}
    th, thd, p = x[0:3, :], x[3:6, :], x[6:9, :]
    s_in, s_out = x[I_SPOOL : I_SPOOL + 3, :], x[I_SPOOL + 3 : I_SPOOL + 6, :]
    air = si["air"]
    p_atm = air["atmospheric_pressure"]
    p_s = si["derived"]["supply_pressure_abs"]
    kin = kinematics.kinematics(g, th, si)
    # rotational dynamics: M = I_p with the true inertia and unit mass, the contraction rates x_m' = J_p theta'
    # shared by the Coriolis term, the friction and the volume change
    M = platform.inertia_p(g, kin, si, P["inertia_scale"], P["unit_mass_scale"])
    xm_dot = g.define_matrix("xmd", kin.J_p * thd)
    cor_b, cor_m = coriolis_terms(g, kin, thd, xm_dot, si, P["inertia_scale"], P["unit_mass_scale"])
    # gravity: U = m g l_c cos(theta_x) cos(theta_y) for the centre of mass on the platform z axis
    tau_g = gravity_torque(th, P["gravity_moment"])
    # muscles: Eq. 2 with scaled pressure and rubber terms, minus friction
    rubber = actuator.muscle_force(g, kin.eps, sp.zeros(3, 1), si)  # at p = 0: F = F_r, and A_m
    F = []
    z = x[I_HYST : I_HYST + 3, :]
    zdot = []
    for i in range(3):
        fric = muscle_friction(xm_dot[i], P["friction_coulomb"], P["friction_speed"], P["friction_viscous"])
        fric = fric + P["hysteresis_force"] * z[i]
        F.append(g.define(f"Ft{i}", P["force_scale"] * p[i] * rubber.A_m[i] + P["rubber_scale"] * rubber.F[i] - fric))
        zdot.append((xm_dot[i] - sp.Abs(xm_dot[i]) * z[i]) / P["hysteresis_length"])
    F = sp.Matrix(F)
    c_s = sp.Matrix([P["c_s0"], P["c_s1"], P["c_s2"]])
    w = kin.G * thd
    damping = kin.G.T * sp.Matrix([w[i] * c_s[i] for i in range(3)])
    torque = kin.J_p.T * (F - cor_m) - cor_b - damping + tau_g - d_p
    pl = si["platform"]
    torque[2] -= pl["yaw_stiffness"] * th[2] + pl["yaw_preload"]
    thdd = g.solve("thdd", M, torque)
    # pressures
    V, dV = actuator.volume(g, kin.eps, si, P["dead_volume"])
    ae = si["valve"]["effective_area"] * P["area_scale"]
    rt = air["gas_constant"] * P["temperature"]
    dp_sup = x[I_SUPPLY]
    p_sup = g.define("psup", p_s - dp_sup)  # absolute supply pressure at the inlet valves
    shutoff = si.get("shutoff")
    if shutoff is not None:  # the inlets see the line behind the shut-off valve
        p_line = g.define("pline", p_s - x[I_LINE])
        p_feed = p_sup
        p_sup = p_line
    pdot, q_ins = [], []
    for i in range(3):
        Vd = g.define(f"Vd{i}", dV[i] * xm_dot[i])
        pa = g.define(f"pabs{i}", p[i] + p_atm)
        q_in = g.define(f"qin{i}", s_in[i] * ae * _flow(g, p_sup, pa, si, f"fi{i}") / sp.sqrt(P["temperature"]))
        q_out = g.define(f"qout{i}", s_out[i] * ae * _flow(g, pa, p_atm, si, f"fo{i}") / sp.sqrt(P["temperature"]))
        pdot.append((rt * (P["alpha_in"] * q_in - P["alpha_out"] * q_out) - P["alpha_volume"] * pa * Vd) / V[i])
        q_ins.append(q_in)
    tv = P["spool_time"]
    sdot = [(cmd[i] - x[I_SPOOL + i]) / tv for i in range(6)]
    q_total = q_ins[0] + q_ins[1] + q_ins[2]
    if shutoff is None:
        supply_dot = (P["supply_resistance"] * q_total - dp_sup) / P["supply_time"]
        return sp.Matrix(list(thd) + list(thdd) + pdot + sdot + zdot + [supply_dot])
    closure, cut = x[I_CLOSURE], x[I_CUT]
    r_sh = shutoff["flow_resistance"]
    q_sh = g.define("qsh", (1 - closure) * (p_feed - p_line) / r_sh)
    q_ex = g.define("qex", closure * (p_line - p_atm) / r_sh) if shutoff["vents"] else 0
    supply_dot = (P["supply_resistance"] * q_sh - dp_sup) / P["supply_time"]
    closure_dot = (cut - closure) / (shutoff["response_time"] / 3)
    line_dot = -rt * (q_sh - q_total - q_ex) / shutoff["line_volume"]
    return sp.Matrix(list(thd) + list(thdd) + pdot + sdot + zdot + [supply_dot, closure_dot, line_dot, 0])
