"""The one table of exported functions.

Every generated C function is declared here once: its name, the equations it implements, its
inputs and outputs (names, shapes, units) and how to build it from the SymPy model. The CasADi
export, the generated header, the manifest, the C controller template and the Python bindings all
read this table. Layout is CasADi's: every port dense, matrices column-major.

`identification_table` holds the identification regressors (pmpm_codegen/model/identification.py):
built the same way, as CasADi functions that `pmpm-codegen identify` evaluates in Python; they are
not written to C (nothing on the board fits parameters).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import sympy as sp

from ..model import actuator, arc, baseline, identification, kinematics, observer, plant, platform
from ..model.graph import Graph, vec


@dataclass(frozen=True)
class Port:
    name: str
    rows: int
    cols: int = 1
    doc: str = ""

    @property
    def size(self) -> int:
        return self.rows * self.cols

    @property
    def shape(self) -> tuple[int, int]:
        return (self.rows, self.cols)


@dataclass(frozen=True)
class Exported:
    name: str
    doc: str
    inputs: tuple[Port, ...]
    outputs: tuple[Port, ...]
    build: Callable[[dict], tuple[Graph, list, list]]
    #: "controller": used by pmpm_ctrl_step (linked into the firmware); "model": checks and tools;
    #: "plant": the simulator; "ident": identification regressors (Python only, no C)
    group: str = "model"


def _ports(si: dict):
    nq = si["derived"]["n_q"]
    return nq, 3 + nq


# --- builders: (si) -> (graph, [input matrices], [output matrices]) ---------------------------


def _kinematics(si):
    g = Graph()
    th = vec("theta", 3)
    kin = kinematics.kinematics(g, th, si)
    return g, [th], [kin.x_m, kin.J_p, kin.J, kin.G]


def _inertia(si):
    g = Graph()
    th = vec("theta", 3)
    kin = kinematics.kinematics(g, th, si)
    return g, [th], [platform.inertia_p(g, kin, si)]


def _muscle_force(si):
    g = Graph()
    xm, p = vec("x_m", 3), vec("p", 3)
    eps = xm / si["muscle"]["nominal_length"]
    mus = actuator.muscle_force(g, eps, p, si)
    return g, [xm, p], [mus.F, mus.dF_dx, mus.A_m]


def _volume(si):
    g = Graph()
    xm = vec("x_m", 3)
    V, dV = actuator.volume(g, xm / si["muscle"]["nominal_length"], si)
    return g, [xm], [V, dV]


def _flow_gain(si):
    g = Graph()
    p = vec("p", 3)
    k_in, k_out = actuator.flow_gains(g, p, si)
    return g, [p], [k_in, k_out]


def _actuator_common(g, si, th, thd, p, q):
    kin = kinematics.kinematics(g, th, si)
    Jpd = kinematics.jacobian_rate(g, kin, thd)
    return kin, Jpd, actuator.actuator_dynamics(g, kin, Jpd, thd, p, q, si)


def _actuator(si):
    g = Graph()
    th, thd, p, q, bt = vec("theta", 3), vec("theta_dot", 3), vec("p", 3), vec("q_m", 3), vec("beta_tau", 9)
    _kin, Jpd, act = _actuator_common(g, si, th, thd, p, q)
    f_tau = act.f_tau0 + act.phi3T[:, 0:3] * bt[0:3, :]
    return g, [th, thd, p, q, bt], [act.x3, f_tau, actuator.g_tau(act, bt[3:6, :]), act.f_tau0, act.phi3T, act.T, Jpd]


def _pressure_rate(si):
    g = Graph()
    th, thd, p, q = vec("theta", 3), vec("theta_dot", 3), vec("p", 3), vec("q_m", 3)
    la, lb = vec("lambda_a", 3), vec("lambda_b", 3)
    _kin, _Jpd, act = _actuator_common(g, si, th, thd, p, q)
    return g, [th, thd, p, q, la, lb], [actuator.pressure_rate(p, act.V, act.V_dot, q, la, lb, si)]


def _pressure_inverse(si):
    g = Graph()
    th, x3 = vec("theta", 3), vec("x3", 3)
    kin = kinematics.kinematics(g, th, si)
    return g, [th, x3], [actuator.pressure_from_channels(g, kin, x3, si)]


def _refs(nq):
    return [vec("yd", nq), vec("yd_dot", nq), vec("yd_ddot", nq), vec("yd_dddot", nq)]


def _design(nq):
    """The runtime design vector (arc.DESIGN_FIELDS) and its fields."""
    dv = vec("design", arc.design_size(nq))
    return dv, arc.design_inputs(dv, nq)


def _tau_d(si):
    g = Graph()
    nq, nbp = _ports(si)
    th, x2, bp = vec("theta", 3), vec("theta_dot", 3), vec("beta_p", nbp)
    ref = _refs(nq)
    dv, des = _design(nq)
    kin = kinematics.kinematics(g, th, si)
    Ip = platform.inertia_p(g, kin, si)
    law = arc.task_law(g, kin, Ip, x2, bp, ref, si, des)
    d1, d2, db, dt = arc.tau_d_partials(g, law, th, x2, bp, ref)
    return g, [th, x2, bp] + ref + [dv], [law.tau_d, d1, d2, db, dt, law.z2, law.sigma2, law.phi2T]


def _bounds(si):
    d = si["derived"]
    return d["beta_p_min"], d["beta_p_max"], d["beta_tau_min"], d["beta_tau_max"]


def _adapt(si):
    g = Graph()
    nq, nbp = _ports(si)
    bp, s2, bt, s3 = vec("beta_p", nbp), vec("sigma2", nbp), vec("beta_tau", 9), vec("sigma3", 9)
    dv, des = _design(nq)
    lo_p, hi_p, lo_t, hi_t = _bounds(si)
    Ts = si["control"]["sample_time"]
    rp, np_, _ = arc.adaptation(g, "bp", bp, s2, des["gamma_p"], lo_p, hi_p, Ts)
    rt, nt, _ = arc.adaptation(g, "bt", bt, s3, des["gamma_tau"], lo_t, hi_t, Ts)
    return g, [bp, s2, bt, s3, dv], [rp, np_, rt, nt]


def _observer(si):
    g = Graph()
    xe, y, L = vec("xe", 9), vec("y", 3), vec("observer_gain", 3)
    return g, [xe, y, L], [observer.observer_update(xe, y, si, L)]


def _arc_step(si):
    """The whole control law of one sample (the observer aside), one CasADi function for CSE."""
    g = Graph()
    nq, nbp = _ports(si)
    th, x2, x2d, p = vec("theta", 3), vec("theta_dot", 3), vec("theta_ddot", 3), vec("p", 3)
    ref = _refs(nq)
    bp, bt, qprev, on = vec("beta_p", nbp), vec("beta_tau", 9), vec("q_prev", 3), vec("adapt", 1)
    dv, des = _design(nq)
    lo_p, hi_p, lo_t, hi_t = _bounds(si)
    Ts = si["control"]["sample_time"]
    kin = kinematics.kinematics(g, th, si)
    Ip = platform.inertia_p(g, kin, si)
    law = arc.task_law(g, kin, Ip, x2, bp, ref, si, des)
    rate_p, _, step_p = arc.adaptation(g, "bp", bp, law.sigma2, des["gamma_p"], lo_p, hi_p, Ts, on[0])
    Jpd = kinematics.jacobian_rate(g, kin, x2)
    act = actuator.actuator_dynamics(g, kin, Jpd, x2, p, qprev, si)
    # x2' in tau_dc': the observer's estimate (the paper), or Eq. 1 from the pressures (control.acceleration)
    acc = arc.model_acceleration(g, kin, Ip, act, x2, bp, si) if si["control"].get("acceleration") == "model" else x2d
    taudc = arc.tau_dot_dc(g, law, th, x2, acc, bp, rate_p, ref)
    mlaw = arc.muscle_law(g, act, law, taudc, bt, si, des)
    _, _, step_t = arc.adaptation(g, "bt", bt, mlaw.sigma3, des["gamma_tau"], lo_t, hi_t, Ts, on[0])
    u_in, u_out, q_app = arc.duty_cycles(g, mlaw.q_md, p, si)
    outs = [
        u_in,
        u_out,
        step_p,
        step_t,
        mlaw.q_md,
        q_app,
        law.z1,
        law.z2,
        mlaw.z3,
        law.tau_d,
        act.x3,
        taudc,
        law.tau_ds2,
        mlaw.q_mds2,
    ]
    return g, [th, x2, x2d, p] + ref + [bp, bt, qprev, on, dv], outs


def _pid_law(si):
    g = Graph()
    nq, _ = _ports(si)
    th, x2, p = vec("theta", 3), vec("theta_dot", 3), vec("p", 3)
    yd, ydd, integ, gains = vec("yd", nq), vec("yd_dot", nq), vec("integ", nq), vec("gains", len(baseline.GAIN_NAMES))
    return g, [th, x2, p, yd, ydd, integ, gains], list(baseline.pid_law(g, th, x2, p, yd, ydd, integ, gains, si))


def _plant_rhs(si):
    g = Graph()
    x, cmd, d_p, prm = vec("x", plant.n_state(si)), vec("cmd", 6), vec("d_p", 3), vec("params", plant.N_PARAMS)
    return g, [x, cmd, d_p, prm], [plant.plant_rhs(g, x, cmd, d_p, prm, si)]


def table(si: dict) -> list[Exported]:
    """The exported functions for a resolved config (shapes depend on the number of task channels)."""
    nq, nbp = _ports(si)
    P = Port
    design = P(
        "design", arc.design_size(nq), 1, "runtime design vector, layout arc.DESIGN_FIELDS (PMPM_DESIGN_* offsets)"
    )
    theta = P("theta", 3, 1, "rad, (roll, pitch, yaw)")
    theta_dot = P("theta_dot", 3, 1, "rad/s")
    p = P("p", 3, 1, "Pa gauge, muscle pressures")
    refs = (
        P("yd", nq, 1, "rad, reference y_d"),
        P("yd_dot", nq, 1, "rad/s"),
        P("yd_ddot", nq, 1, "rad/s^2"),
        P("yd_dddot", nq, 1, "rad/s^3"),
    )
    return [
        Exported(
            "pmpm_kinematics",
            "Muscle contractions and influence coefficients (Fig. 1, Eq. 1): x_m, J_p = dx_m/dtheta, J, G",
            (theta,),
            (P("x_m", 3, 1, "m"), P("J_p", 3, 3, "m/rad"), P("J", 3, 3, "m/rad"), P("G", 3, 3, "-")),
            _kinematics,
        ),
        Exported("pmpm_inertia", "I_p = G^T (I + J^T M J) G of Eq. 1", (theta,), (P("I_p", 3, 3, "kg m^2"),), _inertia),
        Exported(
            "pmpm_muscle_force",
            "Eq. 2: F_m = p (a (1 - k eps)^2 - b) + F_r(eps), and its partials",
            (P("x_m", 3, 1, "m"), p),
            (P("F_m", 3, 1, "N"), P("dF_dxm", 3, 1, "N/m"), P("dF_dp", 3, 1, "m^2")),
            _muscle_force,
        ),
        Exported(
            "pmpm_volume",
            "Muscle inner volume plus dead volume, and dV/dx_m (Eq. 4)",
            (P("x_m", 3, 1, "m"),),
            (P("V", 3, 1, "m^3"), P("dV_dxm", 3, 1, "m^2")),
            _volume,
        ),
        Exported(
            "pmpm_flow_gain",
            "Eq. 3: mass flow per unit duty, inlet from the supply and outlet to atmosphere (floored)",
            (p,),
            (P("Kq_in", 3, 1, "kg/s"), P("Kq_out", 3, 1, "kg/s")),
            _flow_gain,
        ),
        Exported(
            "pmpm_pressure_rate",
            "Eq. 4: p' = lambda_b R T q_m / V - lambda_a p_abs V' / V",
            (theta, theta_dot, p, P("q_m", 3, 1, "kg/s"), P("lambda_a", 3, 1, "-"), P("lambda_b", 3, 1, "-")),
            (P("p_dot", 3, 1, "Pa/s"),),
            _pressure_rate,
        ),
        Exported(
            "pmpm_actuator",
            "Eq. 5 and Eq. 19 in the channels x3 = T F_m: f_tau, g_tau, f_tau0, phi3^T",
            (theta, theta_dot, p, P("q_m", 3, 1, "kg/s"), P("beta_tau", 9, 1, "(lambda_a, lambda_b, d_taun)")),
            (
                P("x3", 3, 1, "channel units (N m, N m, N or N m)"),
                P("f_tau", 3, 1, "channel units/s"),
                P("g_tau", 3, 3, "channel units/kg"),
                P("f_tau0", 3, 1, "channel units/s"),
                P("phi3T", 3, 9, "mixed"),
                P("T", 3, 3, "m or -"),
                P("Jp_dot", 3, 3, "m/s"),
            ),
            _actuator,
        ),
        Exported(
            "pmpm_pressure_inverse",
            "p = f_p(x1, x3), the inverse of x3 = T F_m(x_m, p)",
            (theta, P("x3", 3, 1, "channel units")),
            (P("p", 3, 1, "Pa gauge"),),
            _pressure_inverse,
        ),
        Exported(
            "pmpm_tau_d",
            "Step 1 (Eq. 9-15): tau_d and its partial derivatives (Eq. 18), z2, sigma2, phi2^T (Eq. 11)",
            (theta, theta_dot, P("beta_p", nbp, 1, "(c_s, d_pn)")) + refs + (design,),
            (
                P("tau_d", 3, 1, "channel units"),
                P("dtau_dx1", 3, 3),
                P("dtau_dx2", 3, 3),
                P("dtau_dbeta", 3, nbp),
                P("dtau_dt", 3, 1),
                P("z2", nq, 1, "rad/s"),
                P("sigma2", nbp, 1),
                P("phi2T", nq, nbp),
            ),
            _tau_d,
        ),
        Exported(
            "pmpm_adapt",
            "Eq. 7-8: projected adaptation rates and the clamped discrete update",
            (P("beta_p", nbp), P("sigma2", nbp), P("beta_tau", 9), P("sigma3", 9), design),
            (P("beta_p_rate", nbp), P("beta_p_next", nbp), P("beta_tau_rate", 9), P("beta_tau_next", 9)),
            _adapt,
        ),
        Exported(
            "pmpm_observer",
            "Eq. 26 discretised (current estimator): xe = (theta^, theta_dot^, theta_ddot^)",
            (
                P("xe", 9, 1, "rad, rad/s, rad/s^2"),
                P("y", 3, 1, "rad, measured posture"),
                P("observer_gain", 3, 1, "-, current-estimator gain L (design vector field)"),
            ),
            (P("xe_next", 9, 1),),
            _observer,
            group="controller",
        ),
        Exported(
            "pmpm_arc_step",
            "One sample of the ARC law (Eq. 7-25): duties, adaptation, and the internal signals",
            (theta, theta_dot, P("theta_ddot", 3, 1, "rad/s^2"), p)
            + refs
            + (
                P("beta_p", nbp),
                P("beta_tau", 9),
                P("q_prev", 3, 1, "kg/s, flow applied last sample"),
                P("adapt", 1, 1, "1: ARC, 0: adaptation off (DRC)"),
                design,
            ),
            (
                P("u_in", 3, 1, "inlet duties [0, 1]"),
                P("u_out", 3, 1, "outlet duties [0, 1]"),
                P(
                    "beta_p_step",
                    nbp,
                    1,
                    "beta_p + Ts Gamma sigma2 (Eq. 8), before the clamp to the bounds that "
                    "pmpm_ctrl_step applies; clamped, it is the projected update",
                ),
                P("beta_tau_step", 9, 1, "beta_tau + Ts Gamma sigma3, likewise"),
                P("q_md", 3, 1, "kg/s"),
                P("q_applied", 3, 1, "kg/s"),
                P("z1", nq, 1, "rad"),
                P("z2", nq, 1, "rad/s"),
                P("z3", 3, 1, "channel units"),
                P("tau_d", 3, 1, "channel units"),
                P("x3", 3, 1, "channel units"),
                P("tau_dot_dc", 3, 1, "channel units/s"),
                P("tau_ds2", nq, 1, "N m, robust term of Eq. 14-15"),
                P("q_mds2", 3, 1, "channel units/s, robust term of Eq. 22-23 (before g_tau^-1)"),
            ),
            _arc_step,
            group="controller",
        ),
        Exported(
            "pmpm_pid_law",
            "PID baseline: posture PID -> force allocation T^-1 -> pressure targets -> proportional valve duties",
            (
                theta,
                theta_dot,
                p,
                refs[0],
                refs[1],
                P("integ", nq, 1, "rad s, integral of the error"),
                P(
                    "gains",
                    len(baseline.GAIN_NAMES),
                    1,
                    "kp N m/rad, ki N m/(rad s), kd N m s/rad, integral limit rad s, pressure gain 1/Pa",
                ),
            ),
            (
                P("u_in", 3, 1, "inlet duties [0, 1]"),
                P("u_out", 3, 1, "outlet duties [0, 1]"),
                P("integ_next", nq, 1, "rad s"),
                P("p_target", 3, 1, "Pa gauge"),
                P("x3", 3, 1, "channel units, T F(theta, p) (for the fault detection)"),
                P("q_applied", 3, 1, "kg/s, K u_in - K u_out of the active valve (for the fault detection)"),
            ),
            _pid_law,
            group="controller",
        ),
        Exported(
            "pmpm_plant_rhs",
            "Simulator truth: rigid body with Coriolis and gravity, muscle friction, bidirectional flow, spool lags",
            (
                P("x", plant.n_state(si), 1, "theta[3], theta_dot[3], p[3] gauge, spool_in[3], spool_out[3]"),
                P("cmd", 6, 1, "valve commands in {0, 1}: inlet[3], outlet[3]"),
                P("d_p", 3, 1, "N m, external disturbance torque (opposes tau)"),
                P("params", plant.N_PARAMS, 1, "true parameters, see pmpm_codegen.model.plant.PARAMS"),
            ),
            (P("x_dot", plant.n_state(si), 1),),
            _plant_rhs,
            group="plant",
        ),
    ]


def _id_force(si):
    g = Graph()
    eps, p, prm = vec("eps", 1), vec("p", 1), vec("prm", len(identification.FORCE_PARAMS))
    F, dF = identification.force_regression(g, eps[0], p[0], prm)
    return g, [eps, p, prm], [F, dF]


def _id_flow(si):
    g = Graph()
    up, dn, u = vec("p_up", 1), vec("p_dn", 1), vec("u", 1)
    return g, [up, dn, u], [identification.flow_regression(g, up[0], dn[0], u[0], si)]


def _id_rig(si):
    g = Graph()
    th, thd, thdd, p, z = vec("theta", 3), vec("theta_dot", 3), vec("theta_ddot", 3), vec("p", 3), vec("z", 3)
    prm, vs = vec("force_prm", len(identification.FORCE_PARAMS)), vec("v_s", 1)
    tau_m, Y, dtau_dp, dtau_dprm = identification.rig_regression(g, th, thd, thdd, p, z, prm, vs[0], si)
    return g, [th, thd, thdd, p, z, prm, vs], [tau_m, Y, dtau_dp, dtau_dprm]


def identification_table(si: dict) -> list[Exported]:
    """The identification regressors (model/identification.py), CasADi functions for Python only."""
    nq, _ = _ports(si)
    P = Port
    nf, nr = len(identification.FORCE_PARAMS), len(identification.rig_params(nq))
    return [
        Exported(
            "pmpm_id_force",
            "Eq. 2 with its coefficients as inputs: F and dF/d(a, b, k, c0, c1, c2)",
            (P("eps", 1, 1, "-, contraction x_m / L0"), P("p", 1, 1, "Pa gauge"), P("prm", nf, 1, "FORCE_PARAMS")),
            (P("F", 1, 1, "N"), P("dF_dprm", 1, nf, "mixed")),
            _id_force,
            group="ident",
        ),
        Exported(
            "pmpm_id_flow",
            "Eq. 3: dq/dA_e = u p_u Psi(p_d / p_u) / sqrt(T) (q = A_e times it)",
            (P("p_up", 1, 1, "Pa absolute"), P("p_dn", 1, 1, "Pa absolute"), P("u", 1, 1, "duty [0, 1]")),
            (P("dq_dAe", 1, 1, "kg/(s m^2)"),),
            _id_flow,
            group="ident",
        ),
        Exported(
            "pmpm_id_rig",
            "Eq. 1 with friction and gravity: muscle torque J_p^T F_m and its regressor",
            (
                P("theta", 3, 1, "rad"),
                P("theta_dot", 3, 1, "rad/s"),
                P("theta_ddot", 3, 1, "rad/s^2"),
                P("p", 3, 1, "Pa gauge"),
                P("z", 3, 1, "-, Dahl hysteresis states in [-1, 1]"),
                P("force_prm", nf, 1, "FORCE_PARAMS"),
                P("v_s", 1, 1, "m/s, friction speed"),
            ),
            (
                P("tau_m", nq, 1, "N m"),
                P("Y", nq, nr, "rig_params columns"),
                P("dtau_dp", nq, 3, "N m/Pa"),
                P("dtau_dprm", nq, nf, "mixed"),
            ),
            _id_rig,
            group="ident",
        ),
    ]


def flat_colmajor(m) -> list:
    """Entries of a SymPy matrix in CasADi's (column-major) order."""
    m = sp.Matrix(m)
    return [m[i, j] for j in range(m.shape[1]) for i in range(m.shape[0])]
