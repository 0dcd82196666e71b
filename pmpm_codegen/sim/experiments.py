"""`pmpm-codegen simulate` and `pmpm-codegen montecarlo`."""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np

from .metrics import indexes
from .plant_config import PlantConfig, load_plant_config
from .scenarios import scenario

_WORKER: dict = {}


def ensure_built(gen: Path, build_dir: Path, progress=print) -> None:
    """Build the host libraries if they are missing or older than the generated sources."""
    from ..bindings import LIB_NAMES
    from ..build import build

    libs = [build_dir / n for n in LIB_NAMES.values()]
    newest_src = max((p.stat().st_mtime for p in gen.rglob("*") if p.is_file()), default=0.0)
    if all(p.exists() and p.stat().st_mtime >= newest_src for p in libs):
        return
    progress(f"building {gen} into {build_dir} (libraries missing or stale)")
    build(gen, build_dir, run_tests=False, progress=lambda m: None)


def run_one(sim, scen_name: str, controller: str, plant: PlantConfig, period: float = 20.0, seed=None) -> tuple[dict, object]:
    sc = scenario(scen_name, period)
    log = sim.run(sc, controller, plant, seed)
    m = indexes(log, sim.si, sc.dither_window)
    result = {
        "scenario": scen_name,
        "controller": controller,
        "description": sc.description,
        "sim_s": sc.duration,
        "wall_s": round(log.wall_s, 4),
        "realtime_factor": round(sc.duration / log.wall_s, 2),
        "metrics": m,
        "plant": plant.source,
    }
    return result, log


def simulate(gen, build_dir, scen_name, controller, plant_path=None, json_path=None, plot_path=None,
             period=20.0, precision="double", progress=print) -> dict:
    from .runner import Simulator

    gen, build_dir = Path(gen), Path(build_dir)
    ensure_built(gen, build_dir, progress)
    sim = Simulator(gen, build_dir, precision)
    plant = load_plant_config(plant_path, sim.si)
    result, log = run_one(sim, scen_name, controller, plant, period)
    m = result["metrics"]
    progress(f"{scen_name} / {controller}: {result['sim_s']:g} s simulated in {result['wall_s']:.2f} s ({result['realtime_factor']:.0f}x real time)")
    for ax in ("roll", "pitch", "yaw"):
        if ax in m:
            progress(f"  {ax:5s}  L2[e] {m[ax]['L2_deg']:.4f} deg   e_M {m[ax]['eM_deg']:.4f} deg   e_F {m[ax]['eF_deg']:.4f} deg")
    progress(f"  L2[u] {m['effort']['L2_u']:.4f}, c[u] {m['effort']['c_u']:.3f}, yaw excursion {m['yaw_excursion_deg']:.3f} deg,"
             f" pressures {m['pressure_bar']['min']:.2f} - {m['pressure_bar']['max']:.2f} bar, contraction"
             f" {m['contraction']['min']:.3f} - {m['contraction']['max']:.3f}, switchings {m['valve_switchings']}")
    if "recovery_s" in m:
        progress(f"  dither: e_M {m['dither_eM_deg']:.3f} deg, back within {m['recovery_threshold_deg']:.3f} deg"
                 f" {m['recovery_s']:.2f} s after it ends" + ("" if m["recovered"] else " (not recovered)"))
    if json_path:
        Path(json_path).write_text(json.dumps(result, indent=1) + "\n")
        progress(f"  wrote {json_path}")
    if plot_path:
        from .plots import plot_run

        plot_run(log, m, f"{scen_name} / {controller.upper()}: {result['description']}", plot_path)
        progress(f"  wrote {plot_path}")
    return result


def _init_worker(gen, build_dir):
    from .runner import Simulator

    _WORKER["sim"] = Simulator(gen, build_dir)


def _mc_task(args):
    scen_name, controller, plant, seed = args
    res, _ = run_one(_WORKER["sim"], scen_name, controller, plant, seed=seed)
    return scen_name, controller, res["metrics"]


def _flatten(d: dict, prefix: str = "") -> dict:
    out = {}
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict):
            out.update(_flatten(v, key + "."))
        elif isinstance(v, (int, float)) and not isinstance(v, bool):
            out[key] = float(v)
    return out


def montecarlo(gen, build_dir, n: int, scenarios=("step", "sine"), controllers=("arc",), plant_path=None,
               seed: int = 1, workers: int = 2, json_path=None, progress=print) -> dict:
    """Draw n true parameter sets from the plant's [montecarlo] ranges; run every scenario x controller."""
    from multiprocessing import get_context

    from .runner import Simulator

    gen, build_dir = Path(gen), Path(build_dir)
    ensure_built(gen, build_dir, progress)
    si = Simulator(gen, build_dir).si
    base = load_plant_config(plant_path, si)
    rng = np.random.default_rng(seed)
    draws = [base.draw(rng) for _ in range(n)]
    tasks = [(s, c, d, seed + i) for i, d in enumerate(draws) for s in scenarios for c in controllers]
    results: dict[tuple, list] = {}
    t0 = time.perf_counter()
    with get_context("fork").Pool(workers, initializer=_init_worker, initargs=(gen, build_dir)) as pool:
        for k, (s, c, m) in enumerate(pool.imap_unordered(_mc_task, tasks), 1):
            results.setdefault((s, c), []).append(_flatten(m))
            _progress_bar(k, len(tasks), time.perf_counter() - t0)
    if sys.stderr.isatty():
        sys.stderr.write("\n")
    summary = {"n": n, "seed": seed, "workers": workers, "wall_s": round(time.perf_counter() - t0, 2), "plant": base.source,
               "ranges": base.montecarlo, "percentiles": {}}
    for (s, c), rows in sorted(results.items()):
        keys = rows[0].keys()
        summary["percentiles"][f"{s}/{c}"] = {
            k: {f"p{q}": float(np.percentile([r[k] for r in rows], q)) for q in (5, 50, 95)} for k in keys
        }
    for name, table in summary["percentiles"].items():
        progress(f"\n{name}: percentiles over {n} draws (p5 / p50 / p95)")
        for k, v in table.items():
            progress(f"  {k:28s} {v['p5']:10.4f} {v['p50']:10.4f} {v['p95']:10.4f}")
    if json_path:
        Path(json_path).write_text(json.dumps(summary, indent=1) + "\n")
        progress(f"wrote {json_path}")
    return summary


_LAST_BAR = [0.0]


def _progress_bar(done: int, total: int, elapsed: float) -> None:
    """One updating line on a terminal; on a pipe, a line every 10 %."""
    if sys.stderr.isatty():
        if done < total and elapsed - _LAST_BAR[0] < 0.2:
            return
        _LAST_BAR[0] = elapsed
        start, end = "\r", ""
    else:
        if done < total and done % max(1, total // 10):
            return
        start, end = "", "\n"
    width = 30
    frac = done / total
    eta = elapsed / done * (total - done) if done else 0.0
    bar = "#" * int(width * frac) + "." * (width - int(width * frac))
    sys.stderr.write(f"{start}  [{bar}] {done}/{total} runs, {elapsed:.0f} s elapsed, ~{eta:.0f} s left " + end)
    sys.stderr.flush()
