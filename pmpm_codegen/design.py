"""Workspace checks and the gain design of Sec. 3.4, evaluated on the model before generation.

`check_workspace` walks a grid over the declared workspace and refuses (ConfigError) a config whose
muscles leave their contraction range, whose actuation map T is ill conditioned (cond > limit),
whose I_p is not positive definite, or whose pretension cannot be held within the supply pressure.

`design_gains` places the poles of the quasi-stationary loops of Sec. 3.4 (c):
  z1 <- z2:  z1' = -K_c z1 + z2                       pole at -w_c           (K_c = w_c)
  z2 loop:   s^2 + (K2 + k_s2) s + Gamma_dpn / I^2    K2 = 2 w_2, Gamma_dpn = s_l I^2 w_2^2
  z3 loop:   s^2 + (K3 + k_s3) s + Gamma_dtaun        K3 = 2 w_3, Gamma_dtaun = s_l w_3^2
where k_s2, k_s3 are the gains of the smooth robust terms at rest, h^2 / (4 eps) with h from the
declared bounds (so a wider bound is a stronger robust term at the same eps), and s_l is
``lumped_rate_scale`` (1: a double pole when k_s = 0). The physical parameters (c_s, lambda_a,
lambda_b) adapt ``parameter_rate_ratio`` times slower: their loop gain Gamma phi^2 / I^2 equals
(ratio w)^2 at the reference regressor magnitude (speed ``reference_speed`` for c_s, flow
``reference_flow`` for lambda_b, the same speed for lambda_a). Without explicit eps2/eps3 (legacy
configs) eps follows from ``robust.gain_ratio`` r: k_s = r K at rest, K = 2 w / (1 + r). Explicit
gains in the config override the design; ``overrides`` are the tuner's design variables.
`transient_bound` is Eq. 27 for the design, `needed_for_bound` what a useful bound would cost.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import sympy as sp

from .config import Config, ConfigError
from .model import actuator, exact, kinematics, observer, platform
from .model.graph import Graph, mpmath_function, numpy_function, vec

#: the model blocks the checks and the design read: name -> shape (one point)
_BLOCKS = (
    ("eps", (3,)),
    ("J_p", (3, 3)),
    ("I_p", (3, 3)),
    ("T", (3, 3)),
    ("F_r", (3,)),
    ("A_m", (3,)),
    ("V", (3,)),
    ("dV_dx", (3,)),
)


class Model:
    """The model's kinematics, I_p, T and the muscle blocks at p = 0, as functions of the posture.

    ``model(theta)`` evaluates a grid theta (3, N) with numpy (the workspace checks: refusals and
    figures reported to REPORT_DIGITS significant digits); ``model.home()`` evaluates theta = 0 in
    exact arithmetic (model.exact), for the design's coefficients, which must come out the same on
    every machine.
    """

    def __init__(self, si: dict):
        g = Graph()
        th = vec("th", 3)
        kin = kinematics.kinematics(g, th, si)
        Ip = platform.inertia_p(g, kin, si)
        T = actuator.actuation_map(g, kin, si)
        mus = actuator.muscle_force(g, kin.eps, sp.zeros(3, 1), si)
        V, dV = actuator.volume(g, kin.eps, si)
        blocks = {"eps": kin.eps, "J_p": kin.J_p, "I_p": Ip, "T": T, "F_r": mus.F, "A_m": mus.A_m, "V": V, "dV_dx": dV}
        self._graph, self._inputs = g, list(th)
        self._outs = [e for name, _ in _BLOCKS for e in blocks[name]]  # row-major
        self._f = numpy_function(g, self._inputs, self._outs)
        self._home = None

    def __call__(self, theta: np.ndarray) -> dict:
        theta = np.atleast_2d(theta)
        n = theta.shape[1]
        vals = [np.broadcast_to(np.asarray(v, dtype=float), (n,)) for v in self._f(*theta)]
        it = iter(vals)
        return {
            name: np.stack([next(it) for _ in range(math.prod(shape))], axis=-1).reshape((n,) + shape)
            for name, shape in _BLOCKS
        }

    def home(self) -> dict:
        """The blocks at theta = 0 as (nested) lists of doubles, each rounded once from 113 bits."""
        if self._home is None:
            vals = iter(exact.f(v) for v in mpmath_function(self._graph, self._inputs, self._outs)(0, 0, 0))
            out = {}
            for name, shape in _BLOCKS:
                flat = [next(vals) for _ in range(math.prod(shape))]
                out[name] = flat if len(shape) == 1 else [flat[3 * i : 3 * i + 3] for i in range(3)]
            self._home = out
        return self._home


def model_at(si: dict) -> Model:
    return Model(si)


def workspace_grid(si: dict, n_rp: int = 9, n_yaw: int = 5) -> np.ndarray:
    """Grid over the workspace box (3, N) in rad, corners included."""
    ws = si["derived"]["workspace"]
    axes = [np.linspace(lo, hi, n) for (lo, hi), n in zip(ws, (n_rp, n_rp, n_yaw))]
    pts = np.array(list(itertools.product(*axes))).T
    return np.hstack([np.zeros((3, 1)), pts])


def _deg(theta) -> str:
    return "(" + ", ".join(f"{math.degrees(t):.1f}" for t in theta) + ") deg"


def _rest_load(si: dict, yaw):
    """x3 at rest: no roll/pitch torque, the third channel the yaw spring's torque or the pretension."""
    pl = si["platform"]
    return pl["yaw_stiffness"] * yaw + pl["yaw_preload"] if si["derived"]["n_q"] == 3 else si["control"]["pretension"]


def equilibrium_forces(si: dict, m: dict, theta: np.ndarray) -> np.ndarray:
    """Muscle forces holding a posture at rest: x3 = (restoring torque, pretension), F = T^-1 x3."""
    x3 = np.zeros((theta.shape[1], 3))
    x3[:, 2] = _rest_load(si, theta[2])
    return np.linalg.solve(m["T"], x3[..., None])[..., 0]


def check_workspace(cfg: Config) -> dict:
    """Refuse a config the controller cannot work with; return figures for the manifest."""
    si = cfg.si
    evaluate = model_at(si)
    theta = workspace_grid(si)
    m = evaluate(theta)
    lo, hi = si["muscle"]["contraction_range"]
    eps = m["eps"]
    for bad, what in ((eps < lo, "below"), (eps > hi, "above")):
        if bad.any():
            k, i = np.argwhere(bad)[0]
            raise ConfigError(
                "muscle.contraction_range",
                f"muscle {i} contracts to eps = {eps[k, i]:.3f}, {what} [{lo:g}, {hi:g}], at {_deg(theta[:, k])}"
                " inside control.workspace_deg",
            )
    cond = np.linalg.cond(m["T"])
    cond = np.where(np.isfinite(cond), cond, np.inf)
    limit = si["control"]["condition_limit"]
    k = int(np.argmax(cond))
    if cond[k] > limit:
        which = "J_p^T" if si["derived"]["n_q"] == 3 else "[J_p^T roll, pitch rows; mean force]"
        raise ConfigError(
            "control.channels",
            f"actuation map T = {which} has cond = {cond[k]:.3g} > control.condition_limit {limit:g} at "
            f"{_deg(theta[:, k])}: g_tau cannot be inverted there",
        )
    eig = np.linalg.eigvalsh(m["I_p"])
    if (eig <= 0).any():
        k = int(np.argwhere((eig <= 0).any(axis=1))[0, 0])
        raise ConfigError("platform.inertia", f"I_p is not positive definite at {_deg(theta[:, k])}")
    F = equilibrium_forces(si, m, theta)
    p = (F - m["F_r"]) / m["A_m"]
    p_s = si["air"]["supply_pressure"]
    if (F <= 0).any():
        k, i = np.argwhere(F <= 0)[0]
        field = "control.pretension" if si["derived"]["n_q"] == 2 else "platform.yaw_preload"
        raise ConfigError(field, f"muscle {i} would go slack (F = {F[k, i]:.1f} N) at rest at {_deg(theta[:, k])}")
    if (p > p_s).any() or (p < 0).any():
        k, i = np.argwhere((p > p_s) | (p < 0))[0]
        field = "control.pretension" if si["derived"]["n_q"] == 2 else "platform.yaw_preload"
        raise ConfigError(
            field,
            f"holding muscle {i} at rest at {_deg(theta[:, k])} needs p = {p[k, i] / 1e5:.2f} bar gauge,"
            f" outside [0, {p_s / 1e5:.2f}] bar",
        )
    return {
        "grid_points": int(theta.shape[1]),
        "contraction_min": reported(eps.min()),
        "contraction_max": reported(eps.max()),
        "actuation_condition_max": reported(cond.max()),
        "inertia_eig_min": reported(eig.min()),
        "rest_pressure_min": reported(p.min()),
        "rest_pressure_max": reported(p.max()),
        "model": evaluate,
    }


#: significant digits of the workspace figures in the manifest: they come from numpy over the grid,
#: whose last bits depend on the CPU's BLAS and SIMD kernels (a few ulps), so they are reported, not
#: used as coefficients
REPORT_DIGITS = 6


def reported(x) -> float:
    """A figure rounded to REPORT_DIGITS significant digits (the same on every machine)."""
    return float(f"{float(x):.{REPORT_DIGITS - 1}e}")


def sq(x: float) -> float:
    """x * x: one IEEE multiplication (Python's x ** 2 goes through the C library's pow)."""
    return x * x


def coupling_weights(n_q: int) -> list[float]:
    """V3's weights of the muscle step's channels (transient_bound): 1 on the n_q torque channels the law couples to
    z2, 0 on the pretension channel of roll-pitch control."""
    return [1.0] * n_q + [0.0] * (3 - n_q)


def _lambda_v(k2, k3, rho) -> float:
    """Eq. 27's rate, 2 min(K2, K3 of the channels V3 weighs)."""
    return 2.0 * min(list(k2) + [k for k, r in zip(k3, rho) if r > 0])


def transient_bound(kc, k2, k3, eps2, eps3, rho=None) -> dict:
    """The guarantee of Eq. 27 for a design: V3(t) <= exp(-lambda_v t) V3(0) + eps_v/lambda_v (1 - exp(-lambda_v t)).

    V3 = |z2|^2/2 + sum_j rho_j z3_j^2/2 (rad^2/s^2): z2 in rad/s, z3_j in N m (a torque channel) or N (the
    pretension), so each channel's weight rho_j is in (rad/s)^2 per its unit squared. The paper's law cancels the
    coupling of the two steps with q_md's -I_c^-T z2 (Eq. 18-20), a unit weight: rho_j = 1 (rad/s / N m)^2 on every
    channel the law couples to z2; a channel the law does not couple (the pretension of roll-pitch control, which
    enters no posture dynamics) keeps V3' <= -lambda_v V3 + eps_v for every rho_j >= 0, so the bound on the posture
    takes rho_j = 0 (``design_gains`` passes those weights; None: 1 on every channel, the paper's unweighted V3).
    Then lambda_v = 2 min(K2, K3 of the weighted channels), eps_v = sum eps2 + sum_j rho_j eps3_j (rad^2/s^3; one
    robust term per channel, each contributing at most its eps), and once V3 <= eps_v/lambda_v, |z2| <=
    sqrt(2 eps_v/lambda_v) and z1' = -K_c z1 + z2 keeps |z1| <= that / min K_c: ``bound_deg``; a weighted channel's
    |z3_j| <= sqrt(2 eps_v / (lambda_v rho_j)). ``eps_share_task`` is the task step's part of eps_v. It holds while the
    premises hold (uncertainty inside the bounds that size h, no saturation, continuous time); the simulator checks
    V3(t) against it.
    """
    rho = [1.0] * len(k3) if rho is None else [float(r) for r in rho]
    lam = _lambda_v(k2, k3, rho)
    eps_task = float(sum(eps2))
    eps_v = eps_task + float(sum(r * e for r, e in zip(rho, eps3)))
    v3_inf = eps_v / lam
    z2_max = math.sqrt(2.0 * v3_inf)
    return {
        "lambda_v": lam,
        "eps_v": eps_v,
        "V3_inf": v3_inf,
        "z2_max": z2_max,
        "bound_deg": math.degrees(z2_max / min(kc)),
        "rho": rho,
        "eps_share_task": eps_task / eps_v,
    }


def needed_for_bound(kc, k2, k3, h2, h3, I_task, si, target_deg: float = 0.5, rho=None) -> dict:
    """What a useful Eq. 27 guarantee would cost: for |z1| <= target_deg after transients, eps_v <=
    lambda_v (min K_c target)^2 / 2; with eps_v split over the channels in proportion to h_j^2 / K_j
    (equal robust-to-linear gain ratios; a muscle channel's share weighted by V3's rho_j, transient_bound),
    the robust gain at rest of each layer, against the sampled-loop limit 2 pi / (10 Ts) of
    design.bandwidth_warnings."""
    rho = [1.0] * 3 if rho is None else rho
    lam = _lambda_v(k2, k3, rho)
    eps_v = lam * sq(min(kc) * math.radians(target_deg)) / 2.0
    w2 = [sq(h2[j]) / (k2[j] * sq(I_task[j])) for j in range(len(k2))]
    w3 = [rho[j] * sq(h3[j]) / k3[j] for j in range(3)]
    ratio = (sum(w2) + sum(w3)) / (4.0 * eps_v)  # k_s / K, the same in every channel
    return {
        "target_deg": target_deg,
        "eps_v_needed": eps_v,
        "robust_gain_needed_task": float(ratio * max(k2)),
        "robust_gain_needed_muscle": float(ratio * max(k3)),
        "sampled_loop_limit": 2 * math.pi / (10 * si["control"]["sample_time"]),
    }


def v3_envelope(t, v3_0: float, tb: dict):
    """The right-hand side of Eq. 27 at times t (s) from V3(0)."""
    lam, v_inf = tb["lambda_v"], tb["V3_inf"]
    e = np.exp(-lam * np.asarray(t, float))
    return e * v3_0 + v_inf * (1.0 - e)


def design_gains(cfg, model, overrides: dict | None = None) -> dict:
    """K_c, K2, K3, Gamma_p, Gamma_tau, eps2, eps3 (explicit config values win), poles, warnings.

    ``overrides``: the tuner's design variables (sim/campaign.py LAWS), replacing the config's:
    tracking_bandwidth, task_bandwidth, actuator_bandwidth, parameter_rate_ratio, lumped_rate_scale,
    eps2_scale and eps3_scale (factors on the config's eps), observer_bandwidth, pressure_filter;
    explicit gains in the config then lose.
    """
    si = cfg.si if isinstance(cfg, Config) else cfg
    ov = dict(overrides or {})
    gcfg = dict(si["gains"])
    rob = si["robust"]
    w_obs = ov.pop("observer_bandwidth", si["observer"]["bandwidth"])
    p_filter = ov.pop("pressure_filter", si["observer"].get("pressure_filter", 1.0))
    lumped = ov.pop("lumped_rate_scale", gcfg.get("lumped_rate_scale", 1.0))
    eps_scale = (ov.pop("eps2_scale", 1.0), ov.pop("eps3_scale", 1.0))
    for k, v in ov.items():
        if k not in ("tracking_bandwidth", "task_bandwidth", "actuator_bandwidth", "parameter_rate_ratio"):
            raise KeyError(f"unknown design variable {k!r}")
        gcfg[k] = v
    if overrides:
        for e in ("kc", "k2", "k3", "gamma_p", "gamma_tau"):
            gcfg.pop(e, None)
    nq = si["derived"]["n_q"]
    air = si["air"]
    # the home posture in exact arithmetic; below, only float + - * / and model.exact (no numpy kernels)
    m = model.home()
    Ip, T, J_p = m["I_p"], m["T"], m["J_p"]
    F = exact.solve(T, [0.0, 0.0, _rest_load(si, 0.0)])
    p0 = [(F[i] - m["F_r"][i]) / m["A_m"][i] for i in range(3)]
    A_m, V, dV = m["A_m"], m["V"], m["dV_dx"]
    w_c, w_2, w_3 = gcfg["tracking_bandwidth"], gcfg["task_bandwidth"], gcfg["actuator_bandwidth"]
    rho, v_ref, q_ref = gcfg["parameter_rate_ratio"], gcfg["reference_speed"], gcfg["reference_flow"]
    I_diag = [Ip[k][k] for k in range(3)]
    I_task = I_diag[:nq]
    kc = gcfg.get("kc", [w_c] * nq)
    # eps given: K = 2 w and the robust terms add h^2/(4 eps) on top (sized by the declared bounds);
    # else (legacy) eps from robust.gain_ratio r: k_s = r K at rest whatever h
    explicit = "eps2" in rob and "eps3" in rob
    r = 0.0 if explicit else rob["gain_ratio"]
    k2 = gcfg.get("k2", [2.0 * w_2 / (1.0 + r)] * nq)
    k3 = gcfg.get("k3", [2.0 * w_3 / (1.0 + r)] * 3)
    g_cs = [sq(rho * w_2 * I_diag[k] / v_ref) for k in range(3)]
    g_dp = [lumped * sq(I_task[j] * w_2) for j in range(nq)]
    rt = air["gas_constant"] * air["temperature"]
    col = [exact.norm(c) for c in exact.columns(T)]  # |T e_i|: how muscle i's force reaches the channels
    xm_dot = [exact.norm(row) * v_ref for row in J_p]
    phi_a = [col[i] * A_m[i] * (p0[i] + air["atmospheric_pressure"]) * abs(dV[i]) * xm_dot[i] / V[i] for i in range(3)]
    phi_b = [col[i] * A_m[i] * (rt / V[i]) * q_ref for i in range(3)]
    g_la = [sq(rho * w_3 / phi_a[i]) for i in range(3)]
    g_lb = [sq(rho * w_3 / phi_b[i]) for i in range(3)]
    g_dt = [lumped * sq(w_3)] * 3
    gamma_p = gcfg.get("gamma_p", g_cs + g_dp)
    gamma_tau = gcfg.get("gamma_tau", g_la + g_lb + g_dt)
    smooth = si["control"]["smooth_abs"]
    d = si["derived"]
    dbp = [hi - lo for lo, hi in zip(d["beta_p_min"], d["beta_p_max"])]
    dbt = [hi - lo for lo, hi in zip(d["beta_tau_min"], d["beta_tau_max"])]
    sab = lambda x: exact.sqrt(exact.mpf(x) ** 2 + exact.mpf(smooth) ** 2)  # noqa: E731
    # at rest the regressors are phi2 = [0 | -I] (the d_pn columns) and phi3 = [0 | I] for lambda_a and
    # d_taun, the lambda_b columns bounded with the largest flow q_max
    phi2_rest = [[0.0] * 3 + [-1.0 if k == j else 0.0 for k in range(nq)] for j in range(nq)]
    phi3_rest = [[0.0] * 3 + [1.0 if k == j else 0.0 for k in range(3)] for j in range(3)]
    dbt_ad = dbt[0:3] + dbt[6:9]
    q_max = actuator.max_flow(si)
    col_b = [[abs(T[j][i] * (A_m[i] * rt / V[i] * q_max)) for i in range(3)] for j in range(3)]
    h2 = [exact.dot([sab(x) for x in phi2_rest[j]], dbp) + rob["d_p_max"][j] for j in range(nq)]
    h3 = [
        exact.dot([sab(x) for x in phi3_rest[j]], dbt_ad)
        + exact.dot([sab(x) for x in col_b[j]], dbt[3:6])
        + rob["d_3_max"][j]
        for j in range(3)
    ]
    if explicit:
        eps2 = [float(e) * eps_scale[0] for e in rob["eps2"]]
        eps3 = [float(e) * eps_scale[1] for e in rob["eps3"]]
    else:
        eps2 = [float(sq(h2[j]) / (4 * r * k2[j] * sq(I_task[j]))) * eps_scale[0] for j in range(nq)]
        eps3 = [float(sq(h3[j]) / (4 * r * k3[j])) * eps_scale[1] for j in range(3)]
    # resulting poles at rest: z2 loop s^2 + K2 (1 + r2) s + Gamma_dpn / I^2, z3 loop likewise
    ks2 = [sq(h2[j]) / (4 * eps2[j] * sq(I_task[j])) for j in range(nq)]
    ks3 = [sq(h3[j]) / (4 * eps3[j]) for j in range(3)]
    poles = {
        "z1": [-kc[j] for j in range(nq)],
        "z2": [exact.quadratic_roots_real(k2[j] + ks2[j], gamma_p[3 + j] / sq(I_task[j])) for j in range(nq)],
        "z3": [exact.quadratic_roots_real(k3[j] + ks3[j], gamma_tau[6 + j]) for j in range(3)],
        "observer": -w_obs,
    }
    warnings = bandwidth_warnings(
        si, kc, [k2[j] + ks2[j] for j in range(nq)], [k3[j] + ks3[j] for j in range(3)], w_obs
    )
    _, L = observer.discrete_gains(w_obs, si["control"]["sample_time"])
    return {
        "observer_bandwidth": float(w_obs),
        "observer_gain": [float(x) for x in L],
        "pressure_filter": [float(p_filter)],
        "kc": [float(x) for x in kc],
        "k2": [float(x) for x in k2],
        "k3": [float(x) for x in k3],
        "gamma_p": [float(x) for x in gamma_p],
        "gamma_tau": [float(x) for x in gamma_tau],
        "eps2": [float(x) for x in eps2],
        "eps3": [float(x) for x in eps3],
        "d_p_max": [float(x) for x in rob["d_p_max"]],
        "d_3_max": [float(x) for x in rob["d_3_max"]],
        "robust_gain_rest": {"task": [float(x) for x in ks2], "muscle": [float(x) for x in ks3]},
        "operating_point": {"pressure_gauge": p0, "inertia_diag": I_diag},
        "poles": poles,
        "transient_bound": transient_bound(kc, k2, k3, eps2, eps3, coupling_weights(nq))
        | needed_for_bound(kc, k2, k3, h2, h3, I_task, si, rho=coupling_weights(nq)),
        "robust_bounds": {"h2_rest": [float(x) for x in h2], "h3_rest": [float(x) for x in h3]},
        "warnings": warnings,
    }


def bandwidth_warnings(si: dict, kc, k2_eff, k3_eff, w_o) -> list[str]:
    """Sec. 3.4: bandwidths are bounded by the sample rate and the valve PWM (rules of thumb)."""
    Ts = si["control"]["sample_time"]
    w_s = 2 * math.pi / Ts
    w_pwm = 2 * math.pi * si["valve"]["pwm_frequency"]
    out = []
    if max(k3_eff) > w_s / 10:
        out.append(
            f"muscle-space gain K3 + robust = {max(k3_eff):.1f} rad/s exceeds 1/10 of the sample rate ({w_s / 10:.1f} "
            "rad/s)"
        )
    if max(k3_eff) > w_pwm / 10:
        out.append(
            f"muscle-space gain {max(k3_eff):.1f} rad/s exceeds 1/10 of the PWM carrier ({w_pwm / 10:.1f} rad/s)"
        )
    if max(k2_eff) > min(k3_eff) / 1.5:
        out.append(
            "task-space gain K2 + robust is not well below the muscle-space gain: the backstepping layers are not "
            "separated"
        )
    if max(kc) > w_o / 3:
        out.append(f"K_c = {max(kc):.1f} rad/s is above 1/3 of the observer bandwidth {w_o:.1f} rad/s")
    if w_o * Ts > 1.5:
        out.append(f"observer bandwidth x sample time = {w_o * Ts:.2f} > 1.5: the discrete observer is too fast for Ts")
    if 1.0 / si["valve"]["pwm_frequency"] < 5 * si["valve"]["opening_time"]:
        out.append("PWM period is below 5 valve opening times: short pulses will not open the valve fully")
    return out
