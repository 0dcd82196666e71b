"""Least squares on the model's own regressors (`pmpm-codegen identify`).

Every model comes from export.functions.identification_table (SymPy -> CasADi, evaluated over a
whole log with ``Function.map``), none is re-derived here:

- static: Eq. 2's (a, b, k, c0, c1, c2) by bounded nonlinear least squares (scipy ``least_squares``,
  Jacobian = the exported dF/dprm), a > 0, b >= 0, 0 <= k <= 1/eps_max; covariance s^2 (J^T J)^-1;
- flow: A_e of Eq. 3 by weighted least squares on the exported dq/dA_e (weights: the flow meter's
  accuracy), and ISO 6358's sonic conductance C and critical pressure ratio b fitted to the same data
  for comparison with a catalogue (the model's own flow function has P_cr fixed by kappa);
- rig: Eq. 1 with friction and gravity (model/identification.py), linear, bounded where physics
  bounds it (scipy ``lsq_linear``): theta', theta'' from the measured angles by a Savitzky-Golay
  filter, the muscle torque from the measured pressures through the force map, both sides filtered
  alike; covariance by Newey-West (HAC), since filtered residuals are correlated in time.

Identifiability: each regressor is scaled to unit columns; while its condition number exceeds
``cond_limit`` the weakest direction (smallest singular value) is named and the parameter of lowest
priority in it is fixed (to the base config's value, or 0 for a term the controller's model does not
have), so that no combination is fitted silently. 95 % intervals are 1.96 sigma.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..config import config_hash
from ..errors import InputError
from ..export import codegen
from ..export.functions import identification_table, table
from ..model import identification as idm
from ..shared import REJECTED

Z95 = 1.959964
#: ISO 8778 standard reference atmosphere for ISO 6358 (ANR): density kg/m^3 and temperature K
ISO_RHO0, ISO_T0 = 1.185, 293.15
#: rig parameters in the order they are kept when the regressor is ill-conditioned (first: kept longest)
RIG_PRIORITY = (
    "d_pn0",
    "d_pn1",
    "d_pn2",
    "inertia_scale",
    "c_s0",
    "c_s1",
    "friction_coulomb",
    "hysteresis_force",
    "gravity_moment",
    "friction_viscous",
    "c_s2",
)


@dataclass
class Fit:
    """One fitted model: parameters {name: {value, ci95, unit}} and its diagnostics."""

    parameters: dict
    residual_rms: float
    condition_number: float
    rank: int
    n: int
    unidentifiable: list = field(default_factory=list)
    extra: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return {
            "parameters": self.parameters,
            "residual_rms": self.residual_rms,
            "condition_number": self.condition_number,
            "rank": self.rank,
            "samples": self.n,
            "unidentifiable": self.unidentifiable,
            **self.extra,
        }


# --- the exported regressors --------------------------------------------------------------------------

_CACHE: dict = {}


def functions(si: dict) -> dict:
    """{name: casadi.Function} of the identification table for this config (built once per config)."""
    key = config_hash({k: v for k, v in si.items() if k not in ("design", "design_pid", "checks")})
    if key not in _CACHE:
        specs = identification_table(si) + [s for s in table(si) if s.name == "pmpm_kinematics"]
        _CACHE[key] = {s.name: codegen.build_function(s, si).function for s in specs}
    return _CACHE[key]


class rig_functions:
    """pmpm_id_rig over many samples: arrays (N, 3) in, tau_m (N, n_q) and Y (N, n_q, n) out."""

    def __init__(self, si: dict):
        self.si = si
        self.f = functions(si)["pmpm_id_rig"]
        self.nq = si["derived"]["n_q"]

    def evaluate(self, th, thd, thdd, p, z, force_prm, v_s):
        if force_prm is None:
            force_prm = base_force_params(self.si)
        n = len(th)
        fm = self.f.map(n, "serial")
        tau, Y, dp, dprm = fm(
            th.T, thd.T, thdd.T, p.T, z.T, np.repeat(np.asarray(force_prm, float)[:, None], n, 1), np.full((1, n), v_s)
        )
        tau = np.asarray(tau).T  # (N, nq)
        npar = len(idm.rig_params(self.nq))
        Y = np.asarray(Y).reshape(self.nq, n, npar).transpose(1, 0, 2)  # map: the samples' blocks side by side
        self.dtau_dp = np.asarray(dp).reshape(self.nq, n, 3).transpose(1, 0, 2)  # (N, nq, 3)
        self.dtau_dprm = np.asarray(dprm).reshape(self.nq, n, -1).transpose(1, 0, 2)  # (N, nq, 6)
        return tau, Y


def base_force_params(si: dict) -> list[float]:
    m = si["muscle"]
    return [m["force_a"], m["force_b"], m["force_k"], *m["rubber_force"]]


# --- identifiability ---------------------------------------------------------------------------------


def identifiability(Y: np.ndarray, names: list[str], priority: list[str], cond_limit: float):
    """Which columns of Y (rows x n) to keep: (kept indices, [{fixed, combination, singular_ratio}],
    condition number of all columns, condition number of the kept ones, rank)."""
    norms = np.linalg.norm(Y, axis=0)
    keep = [j for j in range(Y.shape[1]) if norms[j] > 0]
    dropped = [
        {
            "fixed": names[j],
            "combination": f"{names[j]} (its regressor column is zero over the log)",
            "singular_ratio": 0.0,
        }
        for j in range(Y.shape[1])
        if norms[j] == 0
    ]
    s_all = np.linalg.svd(Y[:, keep] / norms[keep], compute_uv=False) if keep else np.array([1.0])
    cond_all = float(s_all[0] / s_all[-1]) if s_all[-1] > 0 else math.inf
    rank = int(np.sum(s_all > s_all[0] * 1e-10)) if keep else 0
    while keep:
        Yn = Y[:, keep] / norms[keep]
        _, s, vt = np.linalg.svd(Yn, full_matrices=False)
        cond = s[0] / s[-1] if s[-1] > 0 else math.inf
        if cond <= cond_limit:
            return keep, dropped, cond_all, float(cond), rank
        v = vt[-1]
        big = [i for i in np.argsort(-np.abs(v)) if abs(v[i]) > 0.1]
        rankp = {n: k for k, n in enumerate(priority)}
        victim = max(big, key=lambda i: rankp.get(names[keep[i]], len(priority)))
        v = v / v[victim]
        comb = " + ".join(f"{v[i]:.2g} {names[keep[i]]}" for i in big if abs(v[i]) > 0.05)
        dropped.append(
            {
                "fixed": names[keep[victim]],
                "combination": f"{comb} (scaled columns)",
                "singular_ratio": float(s[-1] / s[0]),
            }
        )
        keep = [k for i, k in enumerate(keep) if i != victim]
    return keep, dropped, cond_all, math.inf, rank


# --- the static muscle test --------------------------------------------------------------------------


def fit_static(log, si: dict, cond_limit: float = 1e8) -> Fit:
    """Eq. 2's coefficients; InputError when the data cannot separate them (a numerically rank-deficient
    regressor: e.g. one contraction only). a and b are strongly correlated by nature (condition ~1e3
    on a full test): their joint covariance is what the rig fit carries."""
    from scipy.optimize import least_squares

    m = si["muscle"]
    eps = log["contraction"] if "contraction" in log else 1.0 - log["length"] / m["nominal_length"]
    p, F = log["pressure"], log["force"]
    n = len(F)
    names = [n_ for n_, _, _ in idm.FORCE_PARAMS]
    f = functions(si)["pmpm_id_force"].map(n, "serial")

    def model(x):
        out, jac = f(eps[None, :], p[None, :], np.repeat(x[:, None], n, 1))
        return np.asarray(out).ravel(), np.asarray(jac).reshape(n, len(x))  # map: 1 x 6 blocks side by side

    x0 = np.array(base_force_params(si), float)
    _, J0 = model(x0)
    _keep, dropped, cond_all, cond, rank = identifiability(J0, names, names, cond_limit)
    if dropped:
        what = "; ".join(d["combination"] for d in dropped)
        raise InputError(
            f"{log.path}: no excitation: the force regressor has rank {rank} of {len(names)} "
            f"(condition {cond_all:.3g}; not separable: {what}); vary both contraction and pressure"
        )
    eps_max = m["contraction_range"][1]
    lo = np.array([1e-6, 0.0, 0.0, -np.inf, -np.inf, -np.inf])
    hi = np.array([np.inf, np.inf, 1.0 / eps_max, np.inf, np.inf, np.inf])
    x0 = np.clip(x0, lo + 1e-12, hi - 1e-12)
    sol = least_squares(
        lambda x: model(x)[0] - F,
        x0,
        jac=lambda x: model(x)[1],
        bounds=(lo, hi),
        x_scale="jac",
        xtol=1e-12,
        ftol=1e-12,
        gtol=1e-12,
    )
    r = sol.fun
    J = model(sol.x)[1]
    dof = max(n - len(names), 1)
    s2 = float(r @ r) / dof
    cov = s2 * np.linalg.inv(J.T @ J)
    units = {n_: u for n_, u, _ in idm.FORCE_PARAMS}
    params = {
        nm: {"value": float(sol.x[i]), "ci95": float(Z95 * math.sqrt(cov[i, i])), "unit": units[nm]}
        for i, nm in enumerate(names)
    }
    rms = float(np.sqrt(np.mean(r * r)))
    span = float(np.ptp(F))
    return Fit(
        params,
        rms,
        float(cond),
        rank,
        n,
        [],
        {
            "residual_rms_of_range": rms / span if span > 0 else math.inf,
            "force_range_N": [float(F.min()), float(F.max())],
            "covariance": cov.tolist(),
            "correlation_max": float(
                np.max(np.abs((cov / np.sqrt(np.outer(np.diag(cov), np.diag(cov))))[~np.eye(len(names), dtype=bool)]))
            ),
            "_data": {"eps": eps, "p": p, "F": F, "F_fit": model(sol.x)[0]},
        },
    )


# --- the valve flow test -----------------------------------------------------------------------------


def iso6358_flow(p_up_abs, p_dn_abs, C, b, T):
    """ISO 6358 mass flow: C rho0 p_u sqrt(T0/T) [1 if sigma <= b else sqrt(1 - ((sigma - b)/(1 - b))^2)]."""
    sigma = np.clip(p_dn_abs / p_up_abs, 0.0, 1.0)
    sub = np.sqrt(np.clip(1.0 - ((sigma - b) / (1.0 - b)) ** 2, 0.0, None))
    return C * ISO_RHO0 * p_up_abs * math.sqrt(ISO_T0 / T) * np.where(sigma <= b, 1.0, sub)


def fit_flow(log, si: dict, rel_accuracy: float = 0.01, abs_accuracy: float = 2e-6) -> Fit:
    from scipy.optimize import least_squares

    air = si["air"]
    p_atm = air["atmospheric_pressure"]
    pu, pd = log["p_up"] + p_atm, log["p_down"] + p_atm
    u, q = log["duty"], log["mass_flow"]
    n = len(q)
    if np.any(pu <= 0) or np.any(pd <= 0):
        raise InputError(f"{log.path}: column p_up or p_down below vacuum (gauge pressures in Pa expected)")
    reg = np.asarray(functions(si)["pmpm_id_flow"].map(n, "serial")(pu[None, :], pd[None, :], u[None, :])).ravel()
    if not np.any(reg > 0):
        raise InputError(
            f"{log.path}: no excitation: no flow is possible in any row (duty 0 or no pressure difference)"
        )
    w = 1.0 / (rel_accuracy * np.abs(q) + abs_accuracy)
    a = w * reg
    A = float(a @ (w * q) / (a @ a))
    r = q - A * reg
    s2 = float(np.sum((w * r) ** 2)) / max(n - 1, 1)
    ci = Z95 * math.sqrt(s2 / float(a @ a))
    # ISO 6358 (C, b), full duty rows only
    full = u >= 0.999
    T = air["temperature"]
    if np.sum(full) >= 4:

        def res(x):
            return w[full] * (iso6358_flow(pu[full], pd[full], x[0], x[1], T) - q[full])

        c0 = float(np.max(q[full] / (ISO_RHO0 * pu[full])))
        iso = least_squares(res, [c0, 0.4], bounds=([1e-15, 0.0], [np.inf, 0.99]), x_scale=[c0, 0.1])
        sc = np.array([iso.x[0], 1.0])  # C is ~1e-9, b ~0.5: invert in scaled variables
        Js = iso.jac * sc
        s2i = float(iso.fun @ iso.fun) / max(np.sum(full) - 2, 1)
        cov = s2i * np.linalg.inv(Js.T @ Js) * np.outer(sc, sc)
        iso_out = {
            "iso6358_C": {"value": float(iso.x[0]), "ci95": float(Z95 * math.sqrt(cov[0, 0])), "unit": "m^3/(s Pa)"},
            "iso6358_b": {"value": float(iso.x[1]), "ci95": float(Z95 * math.sqrt(cov[1, 1])), "unit": "-"},
        }
        iso_rms = float(np.sqrt(np.mean((iso.fun / w[full]) ** 2)))
    else:
        iso_out, iso_rms = {}, math.nan
    params = {"effective_area": {"value": A, "ci95": ci, "unit": "m^2"}, **iso_out}
    return Fit(
        params,
        float(np.sqrt(np.mean(r * r))),
        1.0,
        1,
        n,
        [],
        {
            "iso6358_residual_rms": iso_rms,
            "note": "the model's flow function (Eq. 3, Richer & Hurmuzlu) has P_cr fixed by kappa; ISO 6358 C and b "
            "are reported for comparison with a catalogue, not written to the config",
            "_data": {"sigma": pd / pu, "q": q, "q_fit": A * reg, "u": u},
        },
    )


# --- the rig log ---------------------------------------------------------------------------------------


def derivatives(y: np.ndarray, Ts: float, window_s: float):
    """Savitzky-Golay (cubic) value, first and second derivative of each column, and the window."""
    from scipy.signal import savgol_filter

    w = max(5, int(round(window_s / Ts)) | 1)
    return ([savgol_filter(y, w, 3, deriv=d, delta=Ts, axis=0) for d in range(3)], w)


def dahl(x_m: np.ndarray, delta_h: float) -> np.ndarray:
    """The Dahl hysteresis states along contractions x_m (N, 3), from z = 0: plant.py's law, which is
    rate-independent, z' = (x_m' - |x_m'| z) / delta_h, integrated exactly between samples."""
    z = np.zeros_like(x_m)
    for k in range(1, len(x_m)):
        dx = x_m[k] - x_m[k - 1]
        s = np.sign(dx)
        z[k] = s - (s - z[k - 1]) * np.exp(-np.abs(dx) / delta_h)
    return z


def contractions(si: dict, th: np.ndarray) -> np.ndarray:
    """x_m (N, 3) of postures th (N, 3): the exported pmpm_kinematics."""
    f = functions(si)["pmpm_kinematics"].map(len(th), "serial")
    return np.asarray(f(th.T)[0]).T


def fit_rig(
    log,
    si: dict,
    force_prm=None,
    v_s: float = 5e-3,
    delta_h: float = 1e-3,
    window_s: float = 0.2,
    diff_window_s: float = 0.05,
    cond_limit: float = 1e3,
    base_c_s=None,
    pressure_offset: float = 500.0,
    force_cov=None,
) -> Fit:
    from scipy.optimize import lsq_linear
    from scipy.signal import savgol_filter

    nq = si["derived"]["n_q"]
    if nq != 2:
        raise InputError(f"{log.path}: rig identification is written for the roll/pitch channels (n_q = 2)")
    t = log["t"]
    Ts = float(np.median(np.diff(t)))
    ok = (log["status"].astype(np.int64) & REJECTED) == 0  # a rejected sample is not data
    ang = _fill(np.column_stack([log["roll"], log["pitch"]]), ok)
    pres = _fill(np.column_stack([log["p1"], log["p2"], log["p3"]]), ok)
    # theta', theta'' by a short Savitzky-Golay filter; then both sides of the linear equation, the
    # muscle torque and every regressor column, by the same longer one: the nonlinear columns (the
    # friction's tanh, the hysteresis) see the posture as the torque does
    (th2, thd2, thdd2), w1 = derivatives(ang, Ts, diff_window_s)
    w = max(5, int(round(window_s / Ts)) | 1)
    n = len(t)
    use = ok.copy()
    use[: w + w1] = use[-(w + w1) :] = False
    bad = np.convolve(~ok, np.ones(w + w1), "same") > 0  # a rejected sample spoils the windows around it
    use &= ~bad
    if use.sum() < 10 * w:
        raise InputError(
            f"{log.path}: {int(use.sum())} usable samples of {n} (rejected samples and filter edges removed); "
            f"the rig fit needs at least {10 * w}"
        )
    th = np.zeros((n, 3))
    thd = np.zeros((n, 3))
    thdd = np.zeros((n, 3))
    th[:, :2], thd[:, :2], thdd[:, :2] = th2, thd2, thdd2
    prm = base_force_params(si) if force_prm is None else list(force_prm)
    z = dahl(contractions(si, th), delta_h)  # along the smoothed posture: noise would make false reversals
    rf = rig_functions(si)
    tau_raw, Y = rf.evaluate(th, thd, thdd, pres, z, prm, v_s)
    Y = savgol_filter(Y, w, 3, axis=0)[use]
    names = [nm for nm, _, _ in idm.rig_params(nq)]
    units = {nm: u for nm, u, _ in idm.rig_params(nq)}
    rows_Y = Y.reshape(-1, len(names))
    keep, dropped, cond_all, cond, rank = identifiability(rows_Y, names, list(RIG_PRIORITY), cond_limit)
    fixed = {}
    base_cs = list(si["platform"]["joint_damping"]) if base_c_s is None else list(base_c_s)
    for d in dropped:
        nm = d["fixed"]
        fixed[nm] = base_cs[int(nm[-1])] if nm.startswith("c_s") else (1.0 if nm == "inertia_scale" else 0.0)
        d["fixed_to"] = fixed[nm]
    if not any(names[j].startswith(("inertia", "c_s")) for j in keep):
        raise InputError(
            f"{log.path}: no excitation: the rig regressor has rank {rank} of {len(names)} "
            f"(condition {cond_all:.3g}); the posture must move (use `pmpm-codegen excite --experiment rig`)"
        )
    known = sum((rows_Y[:, names.index(nm)] * v for nm, v in fixed.items()), np.zeros(len(rows_Y)))
    X = rows_Y[:, keep]
    lo = np.array(
        [
            0.05
            if names[j] == "inertia_scale"
            else (0.0 if names[j].startswith(("c_s", "friction", "hyst")) else -np.inf)
            for j in keep
        ]
    )
    hi = np.array([20.0 if names[j] == "inertia_scale" else np.inf for j in keep])
    scale = np.linalg.norm(X, axis=0)
    k_all = np.arange(n, dtype=float)

    def solve(delta, tau_raw=tau_raw):
        """Bounded least squares with the torque side read delta samples later (linear interpolation)."""
        shifted = np.column_stack([np.interp(k_all + delta, k_all, tau_raw[:, j]) for j in range(nq)])
        b = savgol_filter(shifted, w, 3, axis=0)[use].reshape(-1) - known
        sol = lsq_linear(X / scale, b, bounds=(lo * scale, hi * scale), method="bvls")
        beta = sol.x / scale
        r = b - X @ beta
        return float(r @ r), beta, r, b

    # the sampling alignment: pressures sampled at the PWM period's start lead or lag the acceleration the
    # force explains; profile least squares over delta (samples), the 95 % interval where the residual
    # sum grows by chi2(1) = 3.84 sigma^2
    coarse = np.linspace(-1.0, 1.0, 21)
    c_ssr = np.array([solve(d)[0] for d in coarse])
    best = coarse[int(np.argmin(c_ssr))]
    grid = np.linspace(best - 0.2, best + 0.2, 21)  # then finer around the best
    ssr = np.array([solve(d)[0] for d in grid])
    delta = grid[int(np.argmin(ssr))]
    ssr_best, beta, r, b = solve(delta)
    sigma2 = ssr_best / max(len(r) - len(keep) - 1, 1)
    inside = grid[ssr <= ssr_best + 3.84 * sigma2 * _hac_inflation(r.reshape(-1, nq), 2 * w)]
    delta_ci = [float(min(inside.min(), delta)), float(max(inside.max(), delta))] if len(inside) else [delta, delta]
    rows_tau = b + known
    tau = rows_tau.reshape(-1, nq)
    cov = _hac_covariance(X.reshape(len(tau), nq, -1), r.reshape(len(tau), nq), lag=2 * w)
    # calibration: each pressure transducer's offset (+-pressure_offset, a type B uncertainty) moves the
    # estimates by the fit of its torque; added in quadrature to the statistical interval
    bias2 = np.zeros(len(keep))
    for i in range(3):
        bias2 += (solve(delta, tau_raw + pressure_offset * rf.dtau_dp[:, :, i])[1] - beta) ** 2
    # the force map's uncertainty (the static fit's covariance), carried through the fit's linear response
    var_map = np.zeros(len(keep))
    if force_cov is not None:
        h = np.sqrt(np.diag(force_cov))
        S = np.column_stack(
            [
                (solve(delta, tau_raw + h[j] * rf.dtau_dprm[:, :, j])[1] - beta) / h[j]
                if h[j] > 0
                else np.zeros(len(keep))
                for j in range(len(h))
            ]
        )
        var_map = np.einsum("ij,jk,ik->i", S, force_cov, S)
    params = {}
    for i, j in enumerate(keep):
        stat = Z95 * math.sqrt(max(cov[i, i], 0.0))
        fmap = Z95 * math.sqrt(max(var_map[i], 0.0))
        params[names[j]] = {
            "value": float(beta[i]),
            "ci95": float(math.sqrt(stat**2 + bias2[i] + fmap**2)),
            "unit": units[names[j]],
            "ci95_statistical": float(stat),
            "calibration": float(math.sqrt(bias2[i])),
            "ci95_force_map": float(fmap),
        }
    for nm, v in fixed.items():
        params[nm] = {"value": float(v), "ci95": None, "unit": units[nm], "fixed": True}
    params = {nm: params[nm] for nm in names}
    params["sample_alignment"] = {
        "value": float(delta * Ts),
        "ci95": float(0.5 * (delta_ci[1] - delta_ci[0]) * Ts),
        "unit": "s",
        "interval": [x * Ts for x in delta_ci],
    }
    # the controller's view: what Eq. 1 with (s_I, c_s) leaves is its lumped task disturbance d_p
    cols_model = [names.index(nm) for nm in names if nm in ("inertia_scale", "c_s0", "c_s1", "c_s2")]
    full = np.array([params[nm]["value"] for nm in names])
    d_model = (rows_tau - rows_Y[:, cols_model] @ full[cols_model]).reshape(len(tau), nq)
    return Fit(
        params,
        float(np.sqrt(np.mean(r * r))),
        float(cond),
        rank,
        int(use.sum()),
        dropped,
        {
            "condition_number_all": cond_all,
            "sample_time_s": Ts,
            "filter_window": w,
            "friction_speed_m_s": v_s,
            "torque_rms_N_m": float(np.sqrt(np.mean(rows_tau**2))),
            "_data": {
                "t": t[use],
                "tau": tau,
                "tau_fit": (X @ beta + known).reshape(len(tau), nq),
                "d_model": d_model,
                "Ts": Ts,
            },
        },
    )


def _fill(y: np.ndarray, ok: np.ndarray) -> np.ndarray:
    """Columns of y with the samples not ok (rejected, possibly NaN) interpolated from their neighbours: the
    filters and the hysteresis state run through them; the fit leaves them and their windows out."""
    if ok.all() or not ok.any():
        return y
    k = np.arange(len(y))
    return np.column_stack([np.interp(k, k[ok], y[ok, j]) for j in range(y.shape[1])])


def _hac_inflation(r: np.ndarray, lag: int) -> float:
    """Long-run variance / variance of residuals r (N, rows): how much fewer independent samples there are."""
    e = r.sum(axis=1)
    v = float(e @ e)
    lr = v + 2 * sum((1.0 - l / (lag + 1.0)) * float(e[l:] @ e[:-l]) for l in range(1, min(lag, len(e) - 1) + 1))
    return max(lr / v, 1.0) if v > 0 else 1.0


def _hac_covariance(X: np.ndarray, r: np.ndarray, lag: int) -> np.ndarray:
    """Newey-West covariance of least squares over time samples t (X: (N, rows, p), r: (N, rows))."""
    N, _, p = X.shape
    A = X.reshape(-1, p)
    g = np.einsum("tcp,tc->tp", X, r)  # score per time sample
    S = g.T @ g
    for l in range(1, min(lag, N - 1) + 1):
        G = g[l:].T @ g[:-l]
        S += (1.0 - l / (lag + 1.0)) * (G + G.T)
    Ainv = np.linalg.inv(A.T @ A)
    return Ainv @ S @ Ainv
