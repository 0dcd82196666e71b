"""Performance indexes (Yao 2004, as the paper uses them), per axis, in degrees.

e = theta - y_d on the TRUE posture (not the measurement), over the whole scored run:
  L2[e] = sqrt((1/T) integral e^2 dt) (RMS), e_M = max |e|, e_F = max |e| over the last 2 s;
  also max |e| from t = 2 s on (after the start transient).
Control effort with u_i = u_in,i - u_out,i (signed duty of muscle i):
  L2[u] = RMS of |u| over time (vector norm over the three muscles), c[u] = L2[delta u] / L2[u]
  (delta u the sample-to-sample change; a measure of chattering).
Also: the yaw excursion (max |theta_z|), extreme pressures (bar gauge) and contractions (-), the number
of valve switchings and, for the dither scenario, the recovery time: from the end of the dither until
the error (every task axis) falls below RECOVERY_DEG and then stays below it for RECOVERY_HOLD_S (one
threshold and hold window for every law, so that recovery is compared, not each law's own noise).
For the ARC and DRC, the Eq. 27 check: V3 = |z2|^2/2 + sum rho_j z3_j^2/2 of the controller's own z2, z3
against exp(-lambda_v t) V3(0) + eps_v/lambda_v (1 - exp(-lambda_v t)) of the design that ran.
"""

from __future__ import annotations

import numpy as np

from ..design import v3_envelope
from ..shared import REJECTED
from .runner import Log

RECOVERY_DEG = 0.1
RECOVERY_HOLD_S = 1.0

AXES = ("roll", "pitch", "yaw")


def transient_check(log: Log, tb: dict) -> dict:
    """V3(t) of the run against the Eq. 27 envelope of the design (tb = design.transient_bound)."""
    nq = log.yd.shape[1]
    # z2's weights, then z3's (a bound stored before V3 had weights, in a tune's design: the unweighted V3 it used)
    w = np.concatenate([np.ones(log.z.shape[1] - 3), tb.get("rho", np.ones(3))])
    v3 = 0.5 * (log.z**2) @ w
    env = v3_envelope(log.t - log.t[0], float(v3[0]), tb)
    ratio = v3 / np.maximum(env, 1e-300)
    e = np.degrees(np.abs(log.theta[:, :nq] - log.yd))
    return {
        "bound_deg": float(tb["bound_deg"]),
        "max_deg": float(e.max()),
        "violated": bool(np.any(v3 > env * (1.0 + 1e-9))),
        "v3_over_envelope_max": float(ratio.max()),
        "V3_inf": float(tb["V3_inf"]),
        "eps_v": float(tb["eps_v"]),
        "lambda_v": float(tb["lambda_v"]),
    }


def recovery(t, e_abs_deg, t_end: float, threshold: float = RECOVERY_DEG, hold: float = RECOVERY_HOLD_S):
    """Seconds after t_end until |e| < threshold holds for ``hold`` s; None if it never does."""
    ok = np.max(e_abs_deg, axis=1) < threshold
    dt = t[1] - t[0]
    need = int(round(hold / dt))
    run = 0
    for k in np.nonzero(t >= t_end)[0]:
        run = run + 1 if ok[k] else 0
        if run >= need:
            return float(t[k - need + 1] - t_end)
    return None


def indexes(log: Log, si: dict, dither_window=None, tb: dict | None = None) -> dict:
    nq = log.yd.shape[1]
    e = np.degrees(log.theta[:, :nq] - log.yd)
    last = log.t >= log.t[-1] - 2.0
    settled = log.t >= 2.0
    out = {}
    for j in range(nq):
        out[AXES[j]] = {
            "L2_deg": float(np.sqrt(np.mean(e[:, j] ** 2))),
            "eM_deg": float(np.max(np.abs(e[:, j]))),
            "eF_deg": float(np.max(np.abs(e[last, j]))),
        }
    out["eM_after_2s_deg"] = {AXES[j]: float(np.max(np.abs(e[settled, j]), initial=0.0)) for j in range(nq)}
    # the same indexes as the rig measures them: the sensor's reading (noise, quantisation, offset) against the
    # reference, the only posture the paper's rig had (its table's errors are its encoders'); and the sensor
    # chain's own error over e_F's window, max |y - theta|: what a law that held the reading exactly on the
    # reference would leave in the true e_F (its floor)
    e_y = np.degrees(log.y[:, :nq] - log.yd)
    e_s = np.degrees(log.y[:, :nq] - log.theta[:, :nq])
    out["measured"] = {
        AXES[j]: {
            "L2_deg": float(np.sqrt(np.mean(e_y[:, j] ** 2))),
            "eM_deg": float(np.max(np.abs(e_y[:, j]))),
            "eF_deg": float(np.max(np.abs(e_y[last, j]))),
            "eF_sensor_deg": float(np.max(np.abs(e_s[last, j]))),
        }
        for j in range(nq)
    }
    u = log.duty[:, :3] - log.duty[:, 3:]
    l2u = float(np.sqrt(np.mean(np.sum(u**2, axis=1))))
    du = np.diff(u, axis=0)
    l2du = float(np.sqrt(np.mean(np.sum(du**2, axis=1)))) if len(du) else 0.0
    L0 = si["muscle"]["nominal_length"]
    out["effort"] = {"L2_u": l2u, "c_u": l2du / l2u if l2u > 0 else 0.0}
    out["c_u"] = out["effort"]["c_u"]
    out["aborted"] = bool(log.aborted)
    out["yaw_excursion_deg"] = float(np.degrees(np.max(np.abs(log.theta[:, 2]))))
    out["posture_max_deg"] = [float(np.degrees(np.max(np.abs(log.theta[:, j])))) for j in range(nq)]
    out["pressure_bar"] = {"min": float(log.p.min() / 1e5), "max": float(log.p.max() / 1e5)}
    eps = log.x_m / L0
    lo, hi = si["muscle"]["contraction_range"]
    out["contraction"] = {"min": float(eps.min()), "max": float(eps.max()), "range": [lo, hi]}
    out["constraints_held"] = bool(
        eps.min() >= lo
        and eps.max() <= hi
        and log.p.min() >= -1e3
        and log.p.max() <= si["air"]["supply_pressure"] + 1e3
    )
    out["valve_switchings"] = int(log.switches)
    out["rejected_samples"] = int(np.sum((log.status & REJECTED) != 0))
    if log.status_bits:  # samples with each status bit set, by name; held: the fault hold closed the valves
        out["status_counts"] = {n: int(np.sum((log.status & b) != 0)) for n, b in log.status_bits.items()}
        out["held_samples"] = out["status_counts"]["FAULT_HOLD"]
    if dither_window is not None:
        _t0, t1 = dither_window
        rec = recovery(log.t, np.abs(e), t1) if not log.aborted else None
        out["recovery_threshold_deg"] = RECOVERY_DEG
        out["recovery_hold_s"] = RECOVERY_HOLD_S
        out["recovery_s"] = rec  # None: not recovered
        out["recovered"] = rec is not None
        out["dither_eM_deg"] = float(np.max(np.abs(e[(log.t >= dither_window[0])])))
    if tb is not None:
        out["transient_bound"] = transient_check(log, tb)
    return out
