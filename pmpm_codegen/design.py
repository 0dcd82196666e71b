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
from .model import actuator, kinematics, observer, platform
from .model.graph import Graph, numpy_function, vec


def model_at(si: dict):
    """A numpy function theta(3, N) -> kinematics, I_p, T, and the muscle blocks at p = 0."""
    g = Graph()
    th = vec("th", 3)
    kin = kinematics.kinematics(g, th, si)
    Ip = platform.inertia_p(g, kin, si)
    T = actuator.actuation_map(g, kin, si)
    mus = actuator.muscle_force(g, kin.eps, sp.zeros(3, 1), si)
    V, dV = actuator.volume(g, kin.eps, si)
    outs = list(kin.eps) + list(kin.J_p) + list(Ip) + list(T) + list(mus.F) + list(mus.A_m) + list(V) + list(dV)
    f = numpy_function(g, list(th), outs)

    def evaluate(theta: np.ndarray) -> dict:
        theta = np.atleast_2d(theta)
        n = theta.shape[1]
        vals = [np.broadcast_to(np.asarray(v, dtype=float), (n,)) for v in f(*theta)]
        it = iter(vals)

        def take(k, shape):
            return np.stack([next(it) for _ in range(k)], axis=-1).reshape((n,) + shape)

        return {
            "eps": take(3, (3,)),
            "J_p": take(9, (3, 3)),
            "I_p": take(9, (3, 3)),
            "T": take(9, (3, 3)),
            "F_r": take(3, (3,)),
            "A_m": take(3, (3,)),
            "V": take(3, (3,)),
            "dV_dx": take(3, (3,)),
        }

    return evaluate


def workspace_grid(si: dict, n_rp: int = 9, n_yaw: int = 5) -> np.ndarray:
    """Grid over the workspace box (3, N) in rad, corners included."""
    ws = si["derived"]["workspace"]
    axes = [np.linspace(lo, hi, n) for (lo, hi), n in zip(ws, (n_rp, n_rp, n_yaw))]
    pts = np.array(list(itertools.product(*axes))).T
    return np.hstack([np.zeros((3, 1)), pts])


def _deg(theta) -> str:
    return "(" + ", ".join(f"{math.degrees(t):.1f}" for t in theta) + ") deg"


def equilibrium_forces(si: dict, m: dict, theta: np.ndarray) -> np.ndarray:
    """Muscle forces holding a posture at rest: x3 = (restoring torque, pretension), F = T^-1 x3."""
    nq = si["derived"]["n_q"]
    pl = si["platform"]
    x3 = np.zeros((theta.shape[1], 3))
    x3[:, 2] = pl["yaw_stiffness"] * theta[2] + pl["yaw_preload"] if nq == 3 else si["control"]["pretension"]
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
        "contraction_min": float(eps.min()),
        "contraction_max": float(eps.max()),
        "actuation_condition_max": float(cond.max()),
        "inertia_eig_min": float(eig.min()),
        "rest_pressure_min": float(p.min()),
        "rest_pressure_max": float(p.max()),
        "model": evaluate,
    }


def transient_bound(kc, k2, k3, eps2, eps3) -> dict:
    """The guarantee of Eq. 27 for a design: V3(t) <= exp(-lambda_v t) V3(0) + eps_v/lambda_v (1 - exp(-lambda_v t)).

    lambda_v = 2 min(K2, K3), eps_v = sum eps2 + sum eps3 (one robust term per channel, each
    contributing at most its eps). V3 = |z2|^2/2 + |z3|^2/2, so once V3 <= eps_v/lambda_v,
    |z2| <= sqrt(2 eps_v/lambda_v) and z1' = -K_c z1 + z2 keeps |z1| <= that / min K_c: ``bound_deg``.
    It holds while the premises hold (uncertainty inside the bounds that size h, no saturation,
    continuous time); the simulator checks V3(t) against it.
    """
    lam = 2.0 * min(min(k2), min(k3))
    eps_v = float(sum(eps2) + sum(eps3))
    v3_inf = eps_v / lam
    z2_max = math.sqrt(2.0 * v3_inf)
    return {"lambda_v": lam, "eps_v": eps_v, "V3_inf": v3_inf, "z2_max": z2_max,
            "bound_deg": math.degrees(z2_max / min(kc))}


def needed_for_bound(kc, k2, k3, h2, h3, I_task, si, target_deg: float = 0.5) -> dict:
    """What a useful Eq. 27 guarantee would cost: for |z1| <= target_deg after transients, eps_v <=
    lambda_v (min K_c target)^2 / 2; with eps_v split over the channels in proportion to h_j^2 / K_j
    (equal robust-to-linear gain ratios), the robust gain at rest of each layer, against the
    sampled-loop limit 2 pi / (10 Ts) of design.bandwidth_warnings."""
    lam = 2.0 * min(min(k2), min(k3))
    eps_v = lam * (min(kc) * math.radians(target_deg)) ** 2 / 2.0
    w2 = [h2[j] ** 2 / (k2[j] * I_task[j] ** 2) for j in range(len(k2))]
    w3 = [h3[j] ** 2 / k3[j] for j in range(3)]
    ratio = (sum(w2) + sum(w3)) / (4.0 * eps_v)  # k_s / K, the same in every channel
    return {"target_deg": target_deg, "eps_v_needed": eps_v,
            "robust_gain_needed_task": float(ratio * max(k2)), "robust_gain_needed_muscle": float(ratio * max(k3)),
            "sampled_loop_limit": 2 * math.pi / (10 * si["control"]["sample_time"])}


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
    m = model(np.zeros((3, 1)))
    Ip = m["I_p"][0]
    T = m["T"][0]
    J_p = m["J_p"][0]
    F = equilibrium_forces(si, m, np.zeros((3, 1)))[0]
    p0 = (F - m["F_r"][0]) / m["A_m"][0]
    A_m, V, dV = m["A_m"][0], m["V"][0], m["dV_dx"][0]
    w_c, w_2, w_3 = gcfg["tracking_bandwidth"], gcfg["task_bandwidth"], gcfg["actuator_bandwidth"]
    rho, v_ref, q_ref = gcfg["parameter_rate_ratio"], gcfg["reference_speed"], gcfg["reference_flow"]
    I_task = np.diag(Ip)[:nq]
    kc = gcfg.get("kc", [w_c] * nq)
    # eps given: K = 2 w and the robust terms add h^2/(4 eps) on top (sized by the declared bounds);
    # else (legacy) eps from robust.gain_ratio r: k_s = r K at rest whatever h
    explicit = "eps2" in rob and "eps3" in rob
    r = 0.0 if explicit else rob["gain_ratio"]
    k2 = gcfg.get("k2", [2.0 * w_2 / (1.0 + r)] * nq)
    k3 = gcfg.get("k3", [2.0 * w_3 / (1.0 + r)] * 3)
    g_cs = [(rho * w_2 * Ip[k, k] / v_ref) ** 2 for k in range(3)]
    g_dp = [lumped * (I_task[j] * w_2) ** 2 for j in range(nq)]
    rt = air["gas_constant"] * air["temperature"]
    p_abs = p0 + air["atmospheric_pressure"]
    col = np.linalg.norm(T, axis=0)  # |T e_i|: how muscle i's force reaches the channels
    xm_dot = np.linalg.norm(J_p, axis=1) * v_ref
    phi_a = col * A_m * p_abs * np.abs(dV) * xm_dot / V
    phi_b = col * A_m * (rt / V) * q_ref
    g_la = [(rho * w_3 / phi_a[i]) ** 2 for i in range(3)]
    g_lb = [(rho * w_3 / phi_b[i]) ** 2 for i in range(3)]
    g_dt = [lumped * w_3**2] * 3
    gamma_p = gcfg.get("gamma_p", g_cs + g_dp)
    gamma_tau = gcfg.get("gamma_tau", g_la + g_lb + g_dt)
    smooth = si["control"]["smooth_abs"]
    d = si["derived"]
    dbp = np.subtract(d["beta_p_max"], d["beta_p_min"])
    dbt = np.subtract(d["beta_tau_max"], d["beta_tau_min"])
    sab = lambda x: np.sqrt(np.asarray(x, float) ** 2 + smooth**2)  # noqa: E731
    phi2_rest = np.hstack([np.zeros((nq, 3)), -np.eye(nq)])
    phi3_rest = np.hstack([np.zeros((3, 3)), np.eye(3)])  # lambda_a and d_taun columns at rest
    dbt_ad = np.concatenate([dbt[0:3], dbt[6:9]])
    col_b = np.abs(T * (A_m * rt / V * actuator.max_flow(si)))  # lambda_b column bounded with q_max
    h2 = sab(phi2_rest) @ dbp + np.asarray(rob["d_p_max"])
    h3 = sab(phi3_rest) @ dbt_ad + sab(col_b) @ dbt[3:6] + np.asarray(rob["d_3_max"])
    if explicit:
        eps2 = [float(e) * eps_scale[0] for e in rob["eps2"]]
        eps3 = [float(e) * eps_scale[1] for e in rob["eps3"]]
    else:
        eps2 = [float(h2[j] ** 2 / (4 * r * k2[j] * I_task[j] ** 2)) * eps_scale[0] for j in range(nq)]
        eps3 = [float(h3[j] ** 2 / (4 * r * k3[j])) * eps_scale[1] for j in range(3)]
    # resulting poles at rest: z2 loop s^2 + K2 (1 + r2) s + Gamma_dpn / I^2, z3 loop likewise
    ks2 = [h2[j] ** 2 / (4 * eps2[j] * I_task[j] ** 2) for j in range(nq)]
    ks3 = [h3[j] ** 2 / (4 * eps3[j]) for j in range(3)]
    poles = {
        "z1": [-kc[j] for j in range(nq)],
        "z2": [sorted(np.roots([1.0, k2[j] + ks2[j], gamma_p[3 + j] / I_task[j] ** 2]).real.tolist()) for j in range(nq)],
        "z3": [sorted(np.roots([1.0, k3[j] + ks3[j], gamma_tau[6 + j]]).real.tolist()) for j in range(3)],
        "observer": -w_obs,
    }
    warnings = bandwidth_warnings(si, kc, [k2[j] + ks2[j] for j in range(nq)], [k3[j] + ks3[j] for j in range(3)], w_obs)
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
        "operating_point": {"pressure_gauge": p0.tolist(), "inertia_diag": np.diag(Ip).tolist()},
        "poles": poles,
        "transient_bound": transient_bound(kc, k2, k3, eps2, eps3) | needed_for_bound(kc, k2, k3, h2, h3, I_task, si),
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
        out.append(f"muscle-space gain K3 + robust = {max(k3_eff):.1f} rad/s exceeds 1/10 of the sample rate ({w_s / 10:.1f} rad/s)")
    if max(k3_eff) > w_pwm / 10:
        out.append(f"muscle-space gain {max(k3_eff):.1f} rad/s exceeds 1/10 of the PWM carrier ({w_pwm / 10:.1f} rad/s)")
    if max(k2_eff) > min(k3_eff) / 1.5:
        out.append("task-space gain K2 + robust is not well below the muscle-space gain: the backstepping layers are not separated")
    if max(kc) > w_o / 3:
        out.append(f"K_c = {max(kc):.1f} rad/s is above 1/3 of the observer bandwidth {w_o:.1f} rad/s")
    if w_o * Ts > 1.5:
        out.append(f"observer bandwidth x sample time = {w_o * Ts:.2f} > 1.5: the discrete observer is too fast for Ts")
    if 1.0 / si["valve"]["pwm_frequency"] < 5 * si["valve"]["opening_time"]:
        out.append("PWM period is below 5 valve opening times: short pulses will not open the valve fully")
    return out
