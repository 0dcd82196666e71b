"""Performance indexes (Yao 2004, as the paper uses them), per axis, in degrees.

e = theta - y_d on the TRUE posture (not the measurement), over the whole scored run:
  L2[e] = sqrt((1/T) integral e^2 dt) (RMS), e_M = max |e|, e_F = max |e| over the last 2 s;
  also max |e| from t = 2 s on (after the start transient).
Control effort with u_i = u_in,i - u_out,i (signed duty of muscle i):
  L2[u] = RMS of |u| over time (vector norm over the three muscles), c[u] = L2[delta u] / L2[u]
  (delta u the sample-to-sample change; a measure of chattering).
Also: the yaw excursion (max |theta_z|), extreme pressures (bar gauge) and contractions (-), the number
of valve switchings and, for the dither scenario, the recovery time: after the dither ends, until the
error stays below max(0.05 deg, 1.5 x its largest value in the second before the dither).
"""

from __future__ import annotations

import numpy as np

from .runner import Log

AXES = ("roll", "pitch", "yaw")


def indexes(log: Log, si: dict, dither_window=None) -> dict:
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
    out["eM_after_2s_deg"] = {AXES[j]: float(np.max(np.abs(e[settled, j]))) for j in range(nq)}
    u = log.duty[:, :3] - log.duty[:, 3:]
    l2u = float(np.sqrt(np.mean(np.sum(u**2, axis=1))))
    du = np.diff(u, axis=0)
    l2du = float(np.sqrt(np.mean(np.sum(du**2, axis=1)))) if len(du) else 0.0
    L0 = si["muscle"]["nominal_length"]
    out["effort"] = {"L2_u": l2u, "c_u": l2du / l2u if l2u > 0 else 0.0}
    out["yaw_excursion_deg"] = float(np.degrees(np.max(np.abs(log.theta[:, 2]))))
    out["pressure_bar"] = {"min": float(log.p.min() / 1e5), "max": float(log.p.max() / 1e5)}
    eps = log.x_m / L0
    lo, hi = si["muscle"]["contraction_range"]
    out["contraction"] = {"min": float(eps.min()), "max": float(eps.max()), "range": [lo, hi]}
    out["constraints_held"] = bool(
        eps.min() >= lo and eps.max() <= hi and log.p.min() >= -1e3 and log.p.max() <= si["air"]["supply_pressure"] + 1e3
    )
    out["valve_switchings"] = int(log.switches)
    out["rejected_samples"] = int(np.sum((log.status & 0x7) != 0))
    if dither_window is not None:
        t0, t1 = dither_window
        before = (log.t >= t0 - 1.0) & (log.t < t0)
        threshold = max(0.05, 1.5 * float(np.max(np.abs(e[before]))))  # back to how it tracked before
        out["recovery_threshold_deg"] = threshold
        big = np.max(np.abs(e), axis=1) > threshold
        after = log.t >= t1
        bad = np.nonzero(after & big)[0]
        out["recovery_s"] = float(log.t[bad[-1]] - t1 + (log.t[1] - log.t[0])) if len(bad) else 0.0
        out["recovered"] = bool(not len(bad) or bad[-1] < len(log.t) - 1)
        out["dither_eM_deg"] = float(np.max(np.abs(e[(log.t >= dither_window[0])])))
    return out
