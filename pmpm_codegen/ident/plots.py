"""Data against fit, one panel per log (`pmpm-codegen identify --plot`)."""

from __future__ import annotations

import numpy as np

from ..options import atomic_path


def plot_fits(fits: dict, path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    kinds = [k for k in ("static", "flow", "rig") if k in fits]
    fig, axes = plt.subplots(1, len(kinds), figsize=(5.5 * len(kinds), 4.2), squeeze=False)
    for ax, kind in zip(axes[0], kinds):
        d = fits[kind].extra["_data"]
        if kind == "static":
            sc = ax.scatter(d["p"] / 1e5, d["F"], c=d["eps"], s=8, cmap="viridis", label="measured")
            order = np.lexsort((d["p"], np.round(d["eps"], 3)))
            ax.plot(d["p"][order] / 1e5, d["F_fit"][order], ".", ms=2, color="k", label="fit (Eq. 2)")
            fig.colorbar(sc, ax=ax, label="contraction")
            ax.set(
                xlabel="pressure, bar (gauge)",
                ylabel="force, N",
                title=f"static: residual {fits[kind].residual_rms:.2f} N RMS",
            )
        elif kind == "flow":
            full = d["u"] >= 0.999
            ax.plot(d["sigma"][full], d["q"][full] * 1e3, "o", ms=3, label="measured (full duty)")
            ax.plot(d["sigma"][full], d["q_fit"][full] * 1e3, ".", ms=3, color="k", label="fit (Eq. 3)")
            ax.set(
                xlabel="p_down / p_up (absolute)",
                ylabel="mass flow, g/s",
                title=f"flow: residual {fits[kind].residual_rms * 1e3:.3f} g/s RMS",
            )
        else:
            t = d["t"]
            k = slice(0, min(len(t), int(10.0 / d["Ts"])))
            for j, name in enumerate(("roll", "pitch")):
                ax.plot(t[k], d["tau"][k, j], lw=1, label=f"{name}: J_p^T F_m from the pressures")
                ax.plot(t[k], d["tau_fit"][k, j], "--", lw=1, label=f"{name}: Eq. 1 fit")
            ax.set(
                xlabel="t, s",
                ylabel="torque, N m",
                title=f"rig: residual {fits[kind].residual_rms:.3f} N m RMS (10 s shown)",
            )
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110)
    plt.close(fig)
