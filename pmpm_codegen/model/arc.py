"""The adaptive robust controller (the paper's Sec. 3, Eq. 7-25).

Channels: the first n_q entries of x1 = theta (roll, pitch; and yaw when channels =
"roll_pitch_yaw") are the task channels of step 1; step 2 acts on the three channels
x3 = T F_m of `pmpm_codegen.model.actuator` (task torques, and the pretension force). With S the
selection of the task entries, I_c = S I_p S^T is the task-space inertia the law uses; the yaw
coupling it leaves out is part of the lumped disturbance d_p (yaw is passive and near zero).

Parameters: beta_p = (c_s1, c_s2, c_s3, d_pn) (3 + n_q), beta_tau = (lambda_a, lambda_b, d_taun)
(9). The projection bounds are folded in from the config; the design values (gains, adaptation
rates, eps, the uncertainty bounds d_p_max and d_3_max, the observer gain) are one runtime input
vector, ``design`` (layout: ``DESIGN_FIELDS``), so that a design can be changed on the board or by
the tuner without regenerating: the structure of the law is generated, its values are data.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from . import actuator, kinematics, platform
from .actuator import ActuatorDynamics
from .graph import Graph, sabs
from .kinematics import Kinematics
from .platform import restoring_torque

#: the runtime design vector: (name, size, unit, meaning); size "nq" = task channels, "nbp" = 3 + n_q
DESIGN_FIELDS = (
    ("kc", "nq", "1/s", "K_c of Eq. 9"),
    ("k2", "nq", "1/s", "K2 of Eq. 14"),
    ("k3", 3, "1/s", "K3 of Eq. 22"),
    ("gamma_p", "nbp", "mixed", "Gamma_2 of Eq. 8 for beta_p = (c_s, d_pn)"),
    ("gamma_tau", 9, "mixed", "Gamma_3 of Eq. 8 for beta_tau = (lambda_a, lambda_b, d_taun)"),
    ("eps2", "nq", "rad N m/s", "eps2 of Eq. 15, per task channel"),
    ("eps3", 3, "channel units^2/s", "eps3 of Eq. 23, per channel"),
    ("d_p_max", "nq", "N m", "bound of the fast task disturbance d_p~ (Sec. 3.1)"),
    ("d_3_max", 3, "channel units/s", "bound of the muscle-space uncertainty d_3~ (Sec. 3.1)"),
    ("observer_gain", 3, "-", "current-estimator gain L of the discretised Eq. 26"),
    ("pressure_filter", 1, "-", "a in (0, 1]: p_f += a (p - p_f) on the measured pressures (1: no filter)"),
)


def design_layout(nq: int) -> list[tuple[str, int, int]]:
    """(name, offset, size) of each field of the design vector."""
    out, off = [], 0
    for name, size, _, _ in DESIGN_FIELDS:
        n = {"nq": nq, "nbp": 3 + nq}.get(size, size)
        out.append((name, off, n))
        off += n
    return out


def design_size(nq: int) -> int:
    _name, off, n = design_layout(nq)[-1]
    return off + n


def design_vector(design: dict, nq: int) -> list[float]:
    """The design vector from a dict of its fields (e.g. si['design'])."""
    out = []
    for name, _, n in design_layout(nq):
        v = [float(x) for x in design[name]]
        if len(v) != n:
            raise ValueError(f"design field {name} has {len(v)} values, expected {n}")
        out += v
    return out


def design_inputs(vec, nq: int) -> dict:
    """Split a symbolic design vector into its fields (lists of symbols)."""
    return {name: [vec[off + i] for i in range(n)] for name, off, n in design_layout(nq)}


def projection(beta, x, lo, hi):
    """Eq. 7, one entry: 0 if beta is at its upper bound and x > 0, or at its lower bound and x < 0.

    'At the bound' is tested with >= and <= so that the discrete clamp below keeps P1 exactly.
    Written as x - [beta >= hi] max(x, 0) - [beta <= lo] min(x, 0): the same value for every x
    (x - x is exactly 0; a NaN x stays NaN), with two comparisons instead of the conjunctive form
    SymPy makes of the two-branch condition (four ORs, three ANDs, measured 98 logic operations in
    the ARC step, each a compare and a branch on the Cortex-M4F).
    """
    up = sp.Piecewise((sp.Max(x, 0), beta >= hi), (0, True))
    down = sp.Piecewise((sp.Min(x, 0), beta <= lo), (0, True))
    return x - up - down


def adaptation(g: Graph, name: str, beta, sigma, gamma, lo, hi, Ts, on=1):
    """Eq. 8 discretised: rate = Proj(Gamma sigma); beta_next = clamp(beta + Ts rate, lo, hi).

    Returns (rate, beta_next, step), step = beta + Ts Gamma sigma before the clamp: pmpm_arc_step hands the
    step to pmpm_ctrl_step, which clamps it where it stores the estimates and flags those on a bound in the
    same tests.

    ``on`` (an input, 1 or 0) multiplies Gamma: 0 turns adaptation off, which is the DRC of the
    paper's comparison (the same law with Gamma = 0 and the parameters at their nominal values).

    beta_next is computed as clamp(beta + Ts Gamma sigma, lo, hi), the same number for every beta and
    sigma: where Proj is active (beta >= hi with a push up, or beta <= lo with a push down) both forms
    give the bound it stands on, elsewhere Proj(x) = x - 0 - 0 = x exactly (and a NaN goes through the
    same clamp). So the projection's four comparisons are left to what needs the rate itself (beta_p's
    rate in tau_dc', Eq. 18); the tests compare both forms bit for bit.
    """
    n = len(beta)
    x = [on * gamma[i] * sigma[i] for i in range(n)]
    rate = sp.Matrix([g.define(f"{name}rate{i}", projection(beta[i], x[i], lo[i], hi[i])) for i in range(n)])
    step = sp.Matrix([g.define(f"{name}step{i}", beta[i] + Ts * x[i]) for i in range(n)])
    nxt = sp.Matrix([g.define(f"{name}next{i}", sp.Min(sp.Max(step[i], lo[i]), hi[i])) for i in range(n)])
    return rate, nxt, step


@dataclass
class TaskLaw:
    tau_d: sp.Matrix  # 3, virtual control of Eq. 12 (task rows) and the pretension (force row)
    z1: sp.Matrix  # n_q
    z2: sp.Matrix  # n_q, Eq. 9
    w: sp.Matrix  # n_q, I_c^-1 z2 (the term coupling step 2 to step 1)
    phi2T: sp.Matrix  # n_q x (3 + n_q), Eq. 11
    sigma2: sp.Matrix  # 3 + n_q, adaptation function phi2 I_c^-T z2
    tau_ds2: sp.Matrix  # n_q, the robust term of Eq. 14-15


def regressor_phi2(kin: Kinematics, x2, n_q: int) -> sp.Matrix:
    """phi2^T of Eq. 11 with B_p x2 + d_pn = -phi2^T beta_p, exact for any G:

    B_p x2 = G^T C_s G x2 = G^T diag(G x2) c_s, so phi2^T = [-S G^T diag(G x2), -1].
    (The paper writes -diag(G^T G x2), which equals this only where G is diagonal, e.g. theta = 0.)
    """
    w = kin.G * x2
    Bc = kin.G.T * sp.diag(*w)
    return (-Bc[:n_q, :]).row_join(-sp.eye(n_q))


def task_law(g: Graph, kin: Kinematics, Ip, x2, beta_p, ref, si: dict, d: dict) -> TaskLaw:
    """Step 1 (Eq. 9-15): tau_d = tau_da + tau_ds1 + tau_ds2 for the task channels.

    z1 = S x1 - y_d, z2 = z1' + K_c z1 (Eq. 9), with z1' = S x2 - y_d'.
    tau_da = I_c (y_d'' - K_c z1') + S K_psi x1 - phi2^T beta_p (Eq. 13; K_psi: optional yaw spring).
    tau_ds1 = -I_c K2 z2 (Eq. 14).
    tau_ds2,j = -(h_j^2 / (4 eps2_j)) w_j, w = I_c^-1 z2, h_j = sum_k sabs(phi2^T_jk) (beta_max -
    beta_min)_k + d_pmax,j: since |(phi2^T beta~ + d~)_j| <= h_j, each channel contributes at most
    eps2_j to z2^T I_c^-1 (tau_ds2 - phi2^T beta~ - d~), so Eq. 15 holds with eps2 = sum_j eps2_j.
    The pretension channel (roll_pitch_pretension) has tau_d = pretension, a constant.
    ``d``: the design fields (``design_inputs``).

    Variant ``control.arc_variant = "desired_compensation"`` (Yao's DCARC): the model compensation
    tau_da takes I_c, phi2 and the restoring torque on the reference (x1d = (y_d, yaw), x2d = (y_d',
    yaw rate)) instead of the measured posture and the observer's velocity, so the noisy estimates
    enter tau_d only through the feedback terms; sigma2 = phi2(x1d, x2d) I_c^-1 z2 and h2 bound
    phi2(x1d, x2d). The mismatch (phi2(x) - phi2(x_d))^T beta, of order |z|, is left to K2.
    """
    nq = si["derived"]["n_q"]
    y_d, yd1, yd2 = ref[0], ref[1], ref[2]
    x1 = kin.theta
    Ic = Ip[:nq, :nq]
    Icinv = g.inverse("Icinv", Ic)
    z1 = g.define_matrix("z1_", sp.Matrix(x1[:nq]) - y_d)
    z1d = g.define_matrix("z1d_", sp.Matrix(x2[:nq]) - yd1)
    Kc = sp.diag(*d["kc"])
    K2 = sp.diag(*d["k2"])
    z2 = g.define_matrix("z2_", z1d + Kc * z1)
    w = g.define_matrix("w_", Icinv * z2)

    # w' = I_c^-1 (z2' - I_c' w), from (I_c w)' = z2': a tangent (tau_dc', Eq. 18) that needs I_c' but not
    # the tangent of the adjugate and determinant of I_c^-1 (this and adaptation()'s clamp, measured together:
    # pmpm_arc_step 1,358 -> 1,261 operations, twisted_rpy 1,714 -> 1,547)
    def w_rate(seed, i):
        dz2 = sp.Matrix([g.tangent(z2[j], seed, tag="w") for j in range(nq)])
        dIc = sp.Matrix(nq, nq, lambda j, k: g.tangent(Ic[j, k], seed, tag="w"))
        return (Icinv * (dz2 - dIc * w))[i]

    for i in range(nq):
        if w[i] in g.defs:
            g.rules[w[i]] = lambda seed, i=i: w_rate(seed, i)
    if si["control"].get("arc_variant", "paper") == "desired_compensation":
        x1c = sp.Matrix(list(y_d) + list(x1[nq:]))
        x2c = sp.Matrix(list(yd1) + list(x2[nq:]))
        kin_c = kinematics.kinematics(g, x1c, si)
        Ic_c = platform.inertia_p(g, kin_c, si)[:nq, :nq]
    else:
        x1c, x2c, kin_c, Ic_c = x1, x2, kin, Ic
    raw_phi2T = regressor_phi2(kin_c, x2c, nq)
    phi2T = sp.Matrix(*raw_phi2T.shape, lambda j, k: g.define(f"phi2T{j}{k}", raw_phi2T[j, k]))
    dbeta = [hi - lo for lo, hi in zip(si["derived"]["beta_p_min"], si["derived"]["beta_p_max"])]
    smooth = si["control"]["smooth_abs"]
    known = restoring_torque(si, x1c)[:nq, :] - phi2T * beta_p
    if Ic_c is Ic:
        # tau_da + tau_ds1 = I_c (y_d'' - K_c z1' - K2 z2) + ...: one product with I_c (and one with its
        # tangent in tau_dc') instead of two (measured: pmpm_arc_step 1,261 -> 1,241, twisted_rpy 1,547 -> 1,499)
        inertial = Ic * g.define_matrix("acc_", yd2 - Kc * z1d - K2 * z2)
    else:
        inertial = Ic_c * (yd2 - Kc * z1d) - Ic * K2 * z2
    tau, robust = [], []
    for j in range(nq):
        h = g.define(f"h2_{j}", sum(sabs(phi2T[j, k], smooth) * dbeta[k] for k in range(len(dbeta))) + d["d_p_max"][j])
        robust.append(g.define(f"tauds2_{j}", -(h**2 / (4 * d["eps2"][j])) * w[j]))
        tau.append(g.define(f"taud{j}", inertial[j] + known[j] + robust[j]))
    if nq == 2:
        tau.append(sp.Float(si["control"]["pretension"]))
    sigma2 = g.define_matrix("sigma2_", phi2T.T * w)
    return TaskLaw(sp.Matrix(tau), z1, z2, w, phi2T, sigma2, sp.Matrix(robust))


def tau_d_partials(g: Graph, law: TaskLaw, x1, x2, beta_p, ref):
    """d tau_d / d x1, d x2, d beta_p and the explicit time derivative (Eq. 18).

    d tau_d/dt = sum_r (d tau_d / d y_d^(r)) y_d^(r+1), r = 0..2 (the reference's derivatives up
    to third order enter here).
    """
    tau = law.tau_d
    d1 = g.jacobian(tau, x1)
    d2 = g.jacobian(tau, x2)
    db = g.jacobian(tau, beta_p)
    seed = {ref[r][j]: ref[r + 1][j] for r in range(3) for j in range(ref[0].shape[0])}
    dt = sp.Matrix([g.tangent(tau[j], seed, tag="dt") for j in range(3)])
    return d1, d2, db, dt


def model_acceleration(g: Graph, kin: Kinematics, Ip, act: ActuatorDynamics, x2, beta_p, si: dict) -> sp.Matrix:
    """theta'' of Eq. 1 from the measured pressures and the estimates (``control.acceleration =
    "model"``): I_p^-1 (J_p^T F_m(p) - G^T diag(G x2) c_s^ - (d_pn^, 0) - tau_r), the calculable part
    of x2' for tau_dc' (Eq. 18), in place of the observer's acceleration estimate."""
    nq = si["derived"]["n_q"]
    w = kin.G * x2
    Bx2 = kin.G.T * sp.Matrix([w[i] * beta_p[i] for i in range(3)])
    d_pn = sp.Matrix([beta_p[3 + j] if j < nq else 0 for j in range(3)])
    torque = kin.J_p.T * act.muscle.F - Bx2 - d_pn - restoring_torque(si, kin.theta)
    Ipinv = g.inverse("Ipinv", Ip)
    return g.define_matrix("thdd_m", Ipinv * torque)


def tau_dot_dc(g: Graph, law: TaskLaw, x1, x2, x2_dot, beta_p, beta_p_rate, ref) -> sp.Matrix:
    """tau_dc' of Eq. 18 as one tangent: d/dt tau_d along x1' = x2^, x2' = x2'^, beta' = Proj(..), t.

    Equal to d tau_d/dt + (d tau_d/dx1) x2^ + (d tau_d/dx2) x2'^ + (d tau_d/d beta) beta' (the
    tests check it against the four partials), computed in one forward pass instead of four.
    """
    seed = {x1[k]: x2[k] for k in range(3)}
    seed.update({x2[k]: x2_dot[k] for k in range(3)})
    seed.update({beta_p[k]: beta_p_rate[k] for k in range(len(beta_p))})
    seed.update({ref[r][j]: ref[r + 1][j] for r in range(3) for j in range(ref[0].shape[0])})
    return sp.Matrix([g.define(f"taudc{j}", g.tangent(law.tau_d[j], seed, tag="tdc")) for j in range(3)])


@dataclass
class MuscleLaw:
    z3: sp.Matrix  # 3, Eq. 18's z3 = x3 - tau_d
    q_md: sp.Matrix  # 3, desired mass flows (Eq. 20-22), kg/s
    sigma3: sp.Matrix  # 9, adaptation function phi3 z3
    q_mds2: sp.Matrix  # 3, the robust term of Eq. 22-23 in channel-rate units (before g_tau^-1)


def muscle_law(g: Graph, act: ActuatorDynamics, law: TaskLaw, taudc, beta_tau, si: dict, d: dict) -> MuscleLaw:
    """Step 2 (Eq. 18-23): q_md = g_tau^-1 (-I_c^-T z2 - f_tau^ - d_taun^ + tau_dc' - K3 z3 + q_mds2).

    Here q_mds2 (in channel-rate units) is taken inside g_tau^-1, as required for Eq. 23 to
    hold in z3' = ... + g_tau q_m. Per channel, q_mds2,j = -(h_j^2/(4 eps3_j)) z3_j with
    h_j = sum_{k in lambda_a, d_taun} sabs(phi3^T_jk) (beta_max - beta_min)_k
        + sum_i sabs(T_ji A_m,i A_g,i q_max) (lambda_b,max - lambda_b,min)_i + d_3max,j,
    which meets both conditions of Eq. 23 with eps3 = sum_j eps3_j: the lambda_b column of phi3 is
    bounded with the largest flow a valve can pass (q_max, choked inlet at full duty) rather than
    evaluated with the last flow. (Evaluated with the last flow, the bound grows with the command
    itself: after the transducer dither the saturated flows kept the robust gain high and the loop in
    a self-sustained oscillation, measured; see docs/results.md.) g_tau^-1 v is solved through its structure
    g_tau = T diag(A_m A_g lambda_b): q_md = diag(1/(A_m A_g lambda_b)) T^-1 v.
    phi3 uses the flow applied during the last sample (``act`` built with q_m = q_prev).
    """
    nq = si["derived"]["n_q"]
    lam_a, lam_b, d_tn = beta_tau[0:3, :], beta_tau[3:6, :], beta_tau[6:9, :]
    z3 = g.define_matrix("z3_", act.x3 - law.tau_d)
    coupling = sp.Matrix(list(law.w) + [0] * (3 - nq))
    f_hat = act.f_tau0 + act.phi3T[:, 0:3] * lam_a
    dbeta = [hi - lo for lo, hi in zip(si["derived"]["beta_tau_min"], si["derived"]["beta_tau_max"])]
    smooth = si["control"]["smooth_abs"]
    q_max = actuator.max_flow(si)
    v, robust = [], []
    for j in range(3):
        h_a_d = sum(sabs(act.phi3T[j, k], smooth) * dbeta[k] for k in (0, 1, 2, 6, 7, 8))
        h_b = sum(sabs(act.T[j, i] * act.muscle.A_m[i] * act.A_g[i] * q_max, smooth) * dbeta[3 + i] for i in range(3))
        h = g.define(f"h3_{j}", h_a_d + h_b + d["d_3_max"][j])
        robust.append(g.define(f"qmds2_{j}", -(h**2 / (4 * d["eps3"][j])) * z3[j]))
        v.append(g.define(f"v{j}", -coupling[j] - f_hat[j] - d_tn[j] + taudc[j] - d["k3"][j] * z3[j] + robust[j]))
    Tinv = g.inverse("Tinv", act.T)
    Fdot = g.define_matrix("Fd_", Tinv * sp.Matrix(v))
    q_md = sp.Matrix([g.define(f"qmd{i}", Fdot[i] / (act.muscle.A_m[i] * act.A_g[i] * lam_b[i])) for i in range(3)])
    sigma3 = g.define_matrix("sigma3_", act.phi3T.T * z3)
    return MuscleLaw(z3, q_md, sigma3, sp.Matrix(robust))


def duty_cycles(g: Graph, q_md, p, si: dict):
    """Eq. 25, sign-dependent: the inlet valve realises q_md > 0, the outlet valve q_md < 0.

    u_in = sat(q_md / K_in), u_out = sat(-q_md / K_out), sat = clamp to [0, 1]: for each muscle at
    most one of the two is non-zero, so only the active valve's gain K is evaluated. Returns
    (u_in, u_out, q_applied) where q_applied = K_in u_in - K_out u_out is the flow the saturated
    command delivers (used by phi3 next sample).
    """
    charging = [q_md[i] > 0 for i in range(3)]
    k = actuator.active_valve_gains(g, p, charging, si)
    u_in = sp.Matrix([g.define(f"uin{i}", sp.Min(sp.Max(q_md[i] / k[i], 0), 1)) for i in range(3)])
    u_out = sp.Matrix([g.define(f"uout{i}", sp.Min(sp.Max(-q_md[i] / k[i], 0), 1)) for i in range(3)])
    q_app = sp.Matrix([g.define(f"qapp{i}", k[i] * (u_in[i] - u_out[i])) for i in range(3)])
    return u_in, u_out, q_app
