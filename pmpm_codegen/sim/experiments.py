"""`pmpm-codegen simulate` and `pmpm-codegen montecarlo`."""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np

from ..build import ensure_built
from ..ident import logs
from ..manifest import Manifest
from ..model.arc import design_vector
from ..options import write_atomic
from .metrics import indexes
from .plant_config import PlantConfig, load_plant_config
from .plots import plot_run
from .runner import Simulator
from .scenarios import Scenario, scenario
from .workers import _simulator, dask_client


def run_one(
    sim,
    scen_name: str,
    controller: str,
    plant: PlantConfig,
    period: float = 20.0,
    seed=None,
    design=None,
    pid_gains=None,
    abort_deg=None,
) -> tuple[dict, object]:
    """One scenario; ``design``: a dict of design fields (design.design_gains) for the ARC/DRC and the
    observer, default the generated one; ``pid_gains`` for the PID. The ARC/DRC runs are checked against
    the Eq. 27 envelope of the design that ran."""
    sc = scen_name if isinstance(scen_name, Scenario) else scenario(scen_name, period)
    scen_name = sc.name
    des = (
        design
        if design is not None
        else sim.si.get("design_pid" if controller == "pid" else "design", sim.si["design"])
    )
    vec = design_vector(des, sim.si["derived"]["n_q"]) if design is not None else None
    log = sim.run(sc, controller, plant, seed, pid_gains=pid_gains, design=vec, abort_deg=abort_deg)
    tb = des["transient_bound"] if controller in ("arc", "drc") else None
    m = indexes(log, sim.si, sc.dither_window, tb)
    result = {
        "scenario": scen_name,
        "controller": controller,
        "description": sc.description,
        "sim_s": sc.duration,
        "scored_s": float(log.t[-1] - log.t[0]) if len(log.t) > 1 else 0.0,
        "wall_s": round(log.wall_s, 4),
        "realtime_factor": round(sc.duration / log.wall_s, 2),
        "metrics": m,
        "plant": plant.source,
    }
    return result, log


def simulate(
    gen,
    build_dir,
    scen_name,
    controller,
    plant_path=None,
    json_path=None,
    plot_path=None,
    period=20.0,
    precision="double",
    progress=print,
    log_path=None,
) -> dict:
    """One run; ``scen_name``: a scenario name (scenarios.NAMES, with ``period`` for the sine) or a Scenario."""
    gen, build_dir = Path(gen), Path(build_dir)
    ensure_built(gen, build_dir, progress)
    sim = Simulator(gen, build_dir, precision)
    plant = load_plant_config(plant_path, sim.si)
    result, log = run_one(sim, scen_name, controller, plant, period)
    scen_name = result["scenario"]
    m = result["metrics"]
    progress(
        f"{scen_name} / {controller}: {result['sim_s']:g} s simulated in {result['wall_s']:.2f} s "
        f"({result['realtime_factor']:.0f}x real time)"
    )
    progress(f"  {result['description']}")
    for ax in ("roll", "pitch", "yaw"):
        if ax in m:
            progress(
                f"  {ax:5s}  L2[e] {m[ax]['L2_deg']:.4f} deg   e_M {m[ax]['eM_deg']:.4f} deg   e_F "
                f"{m[ax]['eF_deg']:.4f} deg"
            )
    progress(
        f"  L2[u] {m['effort']['L2_u']:.4f}, c[u] {m['effort']['c_u']:.3f}, yaw excursion {m['yaw_excursion_deg']:.3f} "
        "deg,"
        f" pressures {m['pressure_bar']['min']:.2f} - {m['pressure_bar']['max']:.2f} bar, contraction"
        f" {m['contraction']['min']:.3f} - {m['contraction']['max']:.3f}, switchings {m['valve_switchings']}"
    )
    held = m.get("held_samples", 0)
    flags = ", ".join(f"{k} {v}" for k, v in m.get("status_counts", {}).items() if v)
    progress(
        f"  status (samples): {flags or 'none set'}"
        + (f"; the fault hold closed the valves for {held} samples" if held else "")
    )
    if m.get("status_counts", {}).get("REFERENCE_CLAMPED"):
        progress(
            f"  the controller clamped the reference in {m['status_counts']['REFERENCE_CLAMPED']} samples; the indexes "
            "compare the posture with the reference asked for"
        )
    if "recovery_s" in m:
        back = f"{m['recovery_s']:.2f} s after it ends" if m["recovered"] else "never (not recovered)"
        progress(
            f"  dither: e_M {m['dither_eM_deg']:.3f} deg, back within {m['recovery_threshold_deg']:.3f} deg for"
            f" {m['recovery_hold_s']:g} s: {back}"
        )
    if "transient_bound" in m:
        tb = m["transient_bound"]
        progress(
            f"  Eq. 27: guaranteed |z1| <= {tb['bound_deg']:.3g} deg after transients; max |e| {tb['max_deg']:.3g} deg;"
            f" V3 {'VIOLATED' if tb['violated'] else 'within'} its envelope (max ratio "
            f"{tb['v3_over_envelope_max']:.3g})"
        )
    if json_path:
        write_atomic(json_path, json.dumps(result, indent=1) + "\n")
        progress(f"  wrote {json_path}")
    if log_path:
        logs.write(
            log_path,
            "rig",
            logs.rig_log_columns(log),
            [
                f"pmpm-codegen simulate --scenario {scen_name} --controller {controller}: {result['description']}; "
                f"plant {plant.source}"
            ],
        )
        progress(f"  wrote {log_path} (rig log, {len(log.t)} samples)")
    if plot_path:
        plot_run(log, m, f"{scen_name} / {controller.upper()}: {result['description']}", plot_path)
        progress(f"  wrote {plot_path}")
    return result


def _mc_task(gen: str, build_dir: str, args):
    """One Monte Carlo run on a Dask worker (the worker keeps its Simulator)."""
    scen_name, controller, plant, seed, cand = args
    kw = {} if cand is None else {"design": cand.design, "pid_gains": cand.pid_gains}
    res, _ = run_one(_simulator(gen, build_dir), scen_name, controller, plant, seed=seed, **kw)
    return scen_name, controller, res["metrics"]


def _flatten(d: dict, prefix: str = "") -> dict:
    out = {}
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict):
            out.update(_flatten(v, key + "."))
        elif (isinstance(v, (int, float)) and not isinstance(v, bool)) or key.endswith("transient_bound.violated"):
            out[key] = float(v)
    return out


def montecarlo(
    gen,
    build_dir,
    n: int,
    scenarios=("step", "sine"),
    controllers=("arc",),
    plant_path=None,
    seed: int = 1,
    workers: int = 2,
    json_path=None,
    progress=print,
    candidates=None,
    scheduler=None,
) -> dict:
    """Draw n true parameter sets from the plant's [montecarlo] ranges; run every scenario x controller.

    ``candidates``: {controller: designs.Candidate} designs to run instead of the generated ones."""
    from tqdm import tqdm

    gen, build_dir = Path(gen).resolve(), Path(build_dir).resolve()
    ensure_built(gen, build_dir, progress)
    si = Manifest.load(gen).si
    base = load_plant_config(plant_path, si)
    rng = np.random.default_rng(seed)
    draws = [base.draw(rng) for _ in range(n)]
    cands = candidates or {}
    tasks = [(s, c, d, seed + i, cands.get(c)) for i, d in enumerate(draws) for s in scenarios for c in controllers]
    results: dict[tuple, list] = {}
    t0 = time.perf_counter()
    with dask_client(scheduler, workers) as client:
        futs = [client.submit(_mc_task, str(gen), str(build_dir), t, pure=False) for t in tasks]
        for f in tqdm(futs, desc="montecarlo", unit="run", disable=None):  # in submission order: deterministic
            s, c, m = f.result()
            results.setdefault((s, c), []).append(_flatten(m))
    summary = {
        "n": n,
        "seed": seed,
        "workers": workers,
        "wall_s": round(time.perf_counter() - t0, 2),
        "plant": base.source,
        "ranges": base.montecarlo,
        "percentiles": {},
    }
    summary["eq27_violations"] = {}
    for (s, c), rows in sorted(results.items()):
        keys = [k for k in rows[0] if k != "transient_bound.violated"]
        summary["percentiles"][f"{s}/{c}"] = {
            k: {f"p{q}": float(np.percentile([r[k] for r in rows], q)) for q in (5, 50, 95)} for k in keys
        }
        if "transient_bound.violated" in rows[0]:  # runs whose V3 left the Eq. 27 envelope
            summary["eq27_violations"][f"{s}/{c}"] = int(sum(r["transient_bound.violated"] for r in rows))
    for name, table in summary["percentiles"].items():
        progress(f"\n{name}: percentiles over {n} draws (p5 / p50 / p95)")
        for k, v in table.items():
            progress(f"  {k:28s} {v['p5']:10.4f} {v['p50']:10.4f} {v['p95']:10.4f}")
    if json_path:
        write_atomic(json_path, json.dumps(summary, indent=1) + "\n")
        progress(f"wrote {json_path}")
    return summary
