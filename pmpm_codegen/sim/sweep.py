"""`pmpm-codegen sweep`: the paper's sinusoid "with different frequencies", over the working envelope.

For each frequency (default: the config's [envelope], 8 from 0.05 to 2 Hz, log-spaced) a sine in the envelope's
direction (the paper's (6, -4) deg) at the largest amplitude the envelope allows there (scenarios.sine_at: faded in
from rest over one period or 1 s, then two periods), for each law (the generated designs): L2[e] and e_M per axis
over the whole run, the closed-loop gain and phase from y_d to theta at that frequency (first harmonic over the two
periods after the fade) and the samples the fault hold closed the valves; on the default plant and, over
``draws`` Monte Carlo plants, the 95th percentile of L2[e], e_M and the held samples (the gain and phase
at the median draw).
"""

from __future__ import annotations

import json
import math
import time
from pathlib import Path

import numpy as np

from ..build import ensure_built
from ..manifest import Manifest
from ..options import atomic_path, write_atomic
from .experiments import run_one
from .plant_config import load_plant_config
from .scenarios import SINE_FADE_MIN_S, envelope_frequencies, sine_at
from .workers import _simulator, dask_client

LAWS = ("arc", "drc", "pid")
AXES = ("roll", "pitch", "yaw")


def first_harmonic(t, x, f: float, t0: float):
    """Complex amplitude of x's component at f over [t0, end] (whole periods from t0)."""
    period = 1.0 / f
    n = math.floor((t[-1] - t0) / period + 1e-9)
    sel = (t >= t0) & (t < t0 + n * period - 1e-12)
    w = 2 * math.pi * f
    return 2.0 * np.mean(x[sel] * np.exp(-1j * w * t[sel][:, None]), axis=0)


def _task(gen: str, build_dir: str, f: float, law: str, plant, seed):
    sim = _simulator(gen, build_dir)
    sc = sine_at(sim.si, f)
    res, log = run_one(sim, sc, law, plant, seed=seed)
    nq = sim.si["derived"]["n_q"]
    t0 = max(1.0 / f, SINE_FADE_MIN_S)
    y = first_harmonic(log.t, log.yd, f, t0)
    th = first_harmonic(log.t, log.theta[:, :nq], f, t0)
    h = th / y
    m = res["metrics"]
    amp = np.degrees(np.max(np.abs(log.yd[log.t >= t0]), axis=0))  # the peak after the fade
    return {
        "L2_deg": [m[AXES[j]]["L2_deg"] for j in range(nq)],
        "eM_deg": [m[AXES[j]]["eM_deg"] for j in range(nq)],
        "gain": [float(abs(x)) for x in h],
        "phase_deg": [float(math.degrees(np.angle(x))) for x in h],
        "held_samples": int(m.get("held_samples", 0)),
        "amplitude_deg": [float(a) for a in amp],
    }


def sweep(
    gen,
    build_dir,
    frequencies=None,
    laws=LAWS,
    plant_path=None,
    draws: int = 20,
    seed: int = 1,
    workers: int = 2,
    scheduler=None,
    json_path=None,
    plot_path=None,
    progress=print,
) -> dict:
    from tqdm import tqdm

    gen, build_dir = Path(gen).resolve(), Path(build_dir).resolve()
    ensure_built(gen, build_dir, progress)
    manifest = Manifest.load(gen)
    si = manifest.si
    frequencies = envelope_frequencies(si) if frequencies is None else tuple(frequencies)
    base = load_plant_config(plant_path, si)
    rng = np.random.default_rng(seed)
    plants = [("default", base)] + [(f"draw_{i}", base.draw(rng)) for i in range(draws)]
    # the sensor noise seeded per plant: every law and frequency on a plant sees the same noise, and the
    # default plant's figures do not depend on --draws
    tasks = [(f, law, name, p, seed + i) for f in frequencies for law in laws for i, (name, p) in enumerate(plants)]
    t_start = time.perf_counter()
    out: dict = {}
    # the longest runs (the lowest frequencies: up to 60 s simulated) first, so that no worker idles at the end
    order = sorted(range(len(tasks)), key=lambda k: tasks[k][0])
    with dask_client(scheduler, workers) as client:
        futs = {
            k: client.submit(_task, str(gen), str(build_dir), *(tasks[k][i] for i in (0, 1, 3, 4)), pure=False)
            for k in order
        }
        for k in tqdm(order, desc="sweep", unit="run", disable=None):
            f, law, name, _, _ = tasks[k]
            out[(f, law, name)] = futs[k].result()
    wall = time.perf_counter() - t_start
    keys = ("L2_deg", "eM_deg", "gain", "phase_deg", "held_samples")
    res = {
        "what": "sine sweep over the envelope: envelope.amplitude_deg's direction (the paper's (6, -4) deg) at the "
        "largest amplitude the envelope allows (amplitude, limits.reference_*_max), faded in from rest; "
        "generated designs",
        "frequencies_hz": list(frequencies),
        "amplitudes_deg": [out[(f, laws[0], "default")]["amplitude_deg"] for f in frequencies],
        "laws": {law: {k: [out[(f, law, "default")][k] for f in frequencies] for k in keys} for law in laws},
        "plant": base.source,
        "config_sha256": manifest.config_sha256,
        "montecarlo": None,
        "wall_s": round(wall, 2),
        "workers": workers,
    }
    if draws:
        names = [n for n, _ in plants if n != "default"]
        mc = {}
        for law in laws:
            row = {}
            for k in ("L2_deg", "eM_deg", "held_samples"):
                row[k + "_p95"] = [
                    np.percentile([out[(f, law, n)][k] for n in names], 95, axis=0).tolist() for f in frequencies
                ]
            mc[law] = row
        res["montecarlo"] = {"draws": draws, "seed": seed, "laws": mc}
    _say_table(res, progress)
    if json_path:
        write_atomic(json_path, json.dumps(res, indent=1) + "\n")
        progress(f"wrote {json_path}")
    if plot_path:
        plot(res, plot_path)
        progress(f"wrote {plot_path}")
    return res


def _say_table(r: dict, progress) -> None:
    laws = list(r["laws"])
    progress(
        f"{'f Hz':>6s} {'amp deg':>12s} "
        + " ".join(f"{law.upper() + ' L2 deg':>15s} {'gain':>5s} {'phase':>6s} {'held':>4s}" for law in laws)
    )
    for i, f in enumerate(r["frequencies_hz"]):
        amp = "/".join(f"{a:.2f}" for a in r["amplitudes_deg"][i])
        cells = []
        for law in laws:
            d = r["laws"][law]
            cells.append(
                f"{'/'.join(f'{x:.3f}' for x in d['L2_deg'][i]):>15s} {d['gain'][i][0]:5.2f} "
                f"{d['phase_deg'][i][0]:6.1f} {d['held_samples'][i]:4d}"
            )
        progress(f"{f:6.3f} {amp:>12s} " + " ".join(cells))
    progress(
        f"(roll/pitch L2[e]; gain and phase of roll; held: samples the fault hold closed the valves) "
        f"{r['wall_s']:g} s on {r['workers']} workers"
    )


def plot(r: dict, path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    f = np.array(r["frequencies_hz"])
    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    for k, (law, d) in enumerate(r["laws"].items()):
        c = f"C{k}"  # one colour per law in every panel
        l2 = np.array(d["L2_deg"])
        ax[0].loglog(f, l2.sum(axis=1), "o-", color=c, label=f"{law.upper()} default plant")
        held = np.array(d["held_samples"]) > 0
        if held.any():
            ax[0].loglog(
                f[held],
                l2.sum(axis=1)[held],
                "x",
                color="red",
                ms=11,
                mew=2,
                label=f"{law.upper()}: fault hold active (a false alarm)",
            )
        if r["montecarlo"]:
            p95 = np.array(r["montecarlo"]["laws"][law]["L2_deg_p95"])
            ax[0].loglog(f, p95.sum(axis=1), "--", color=c, alpha=0.6, label=f"{law.upper()} Monte Carlo p95")
        g, ph = np.array(d["gain"]), np.array(d["phase_deg"])
        ax[1].semilogx(f, g[:, 0], "o-", color=c, label=f"{law.upper()} roll")
        ax[2].semilogx(f, ph[:, 0], "o-", color=c, label=f"{law.upper()} roll")
    ax[0].set(xlabel="frequency, Hz", ylabel="L2[e] roll + pitch, deg", title="tracking error")
    ax[1].set(xlabel="frequency, Hz", ylabel="|theta / y_d|", title="closed-loop gain")
    ax[2].set(xlabel="frequency, Hz", ylabel="deg", title="closed-loop phase")
    for a in ax:
        a.grid(True, which="both", alpha=0.3)
        a.legend(fontsize=7)
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=90)
    plt.close(fig)
