"""One PNG per run, laid out like the paper's figures: posture, error, estimates (Fig. 6), pressures, duties."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..options import atomic_path
from .runner import Log


def plot_run(log: Log, m: dict, title: str, path: str | Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    nq = log.yd.shape[1]
    t = log.t
    deg = np.degrees
    fig, ax = plt.subplots(3, 2, figsize=(12, 9), sharex=True)
    names = ("roll", "pitch", "yaw")
    colors = ("C0", "C1", "C2")
    a = ax[0, 0]
    for j in range(nq):
        a.plot(t, deg(log.yd[:, j]), "--", color=colors[j], lw=1, label=f"{names[j]} desired")
        a.plot(t, deg(log.theta[:, j]), color=colors[j], lw=1.2, label=f"{names[j]} actual")
    a.plot(t, deg(log.theta[:, 2]), color="C2", lw=0.8, label="yaw (passive)")
    a.set_ylabel("posture (deg)")
    a.legend(fontsize=7, ncol=3)
    a = ax[0, 1]
    for j in range(nq):
        e = deg(log.theta[:, j] - log.yd[:, j])
        a.plot(
            t,
            e,
            color=colors[j],
            lw=1,
            label=f"{names[j]}: L2 {m[names[j]]['L2_deg']:.4f}, eM {m[names[j]]['eM_deg']:.3f}, eF "
            f"{m[names[j]]['eF_deg']:.4f} deg",
        )
    a.axhline(0, color="k", lw=0.5)
    a.set_ylabel("tracking error (deg)")
    a.legend(fontsize=7)
    a = ax[1, 0]
    for j in range(nq):
        a.plot(t, log.beta_p[:, 3 + j], color=colors[j], label=f"d_pn^ {names[j]} (N m)")
    a.set_ylabel("estimated task-space\nuncertainty d_pn^ (N m)")
    a.set_title("as the paper's Fig. 6", fontsize=8)
    a.legend(fontsize=7)
    a = ax[1, 1]
    for k in range(3):
        a.plot(t, log.beta_p[:, k], color=f"C{k}", label=f"c_s^ {k} (N m s/rad)")
    a.set_ylabel("c_s^ (N m s/rad)")
    b = a.twinx()
    for k in range(3):
        b.plot(t, log.beta_tau[:, k], "--", lw=0.8, color=f"C{k}", label=f"lambda_a^ {k}")
        b.plot(t, log.beta_tau[:, 3 + k], ":", lw=0.8, color=f"C{k}", label=f"lambda_b^ {k}")
    b.set_ylabel("lambda_a^ (--), lambda_b^ (:)", fontsize=8)
    a.legend(fontsize=7, loc="lower left")
    a = ax[2, 0]
    for k in range(3):
        a.plot(t, log.p[:, k] / 1e5, color=f"C{k}", label=f"muscle {k}")
    a.set_ylabel("pressure (bar gauge)")
    a.set_xlabel("t (s)")
    a.legend(fontsize=7)
    a = ax[2, 1]
    u = log.duty[:, :3] - log.duty[:, 3:]
    for k in range(3):
        a.plot(t, u[:, k], color=f"C{k}", lw=0.6, label=f"muscle {k}")
    a.set_ylabel("duty: inlet + / outlet -")
    a.set_xlabel("t (s)")
    lim = max(0.05, 1.15 * float(np.max(np.abs(u))))
    a.set_ylim(-min(lim, 1.05), min(lim, 1.05))
    a.legend(fontsize=7)
    fig.suptitle(
        f"{title}   (valve switchings {m['valve_switchings']}, yaw excursion {m['yaw_excursion_deg']:.3f} deg)"
    )
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=90)
    plt.close(fig)
    return path
