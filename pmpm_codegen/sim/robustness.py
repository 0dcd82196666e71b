"""Each law's tuned design away from the campaign's plant set: the robustness matrix (every stressor alone,
Monte Carlo draws, the held-out trajectories) and the sensitivity of the cost to each design variable."""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np

from ..build import ensure_built
from ..config import sources
from ..design import model_at
from ..manifest import Manifest
from ..options import write_atomic
from .campaign import HELD_OUT, ROBUSTNESS_RUNS, TRAJECTORIES, evaluate
from .designs import LAWS, candidate, from_result, premise_config
from .plant_config import load_plant_config
from .plant_set import STRESSORS, nominal_plant, plant_set, stressed
from .workers import dask_client


def robustness(
    gen,
    build_dir,
    results: dict,
    plant_path=None,
    n_draws: int = 20,
    seed: int = 11,
    workers: int = 2,
    scheduler=None,
    json_path=None,
    progress=print,
) -> dict:
    """Each law's design ({law: tune result}) on each stressor alone and on Monte Carlo draws (another seed than
    the campaign's), on the cost's trajectories and, out of sample, on HELD_OUT."""
    from tqdm import tqdm

    gen, build_dir = str(Path(gen).resolve()), str(Path(build_dir).resolve())
    ensure_built(Path(gen), Path(build_dir), progress)
    si = Manifest.load(gen).si
    base = load_plant_config(plant_path, si)
    cells = [("nominal_model", nominal_plant(base, si)), ("default", base)]
    cells += [(n, p) for n, _, ch in STRESSORS if (p := stressed(base, ch)) is not None]
    rng = np.random.default_rng(seed)
    draws = [(f"mc_{i}", base.draw(rng)) for i in range(n_draws)]
    cands = {law: from_result(r) for law, r in results.items()}
    designs = {law: c.values for law, c in cands.items()}
    jobs = [(law, name, p) for law in cands for name, p in cells + draws]
    t0 = time.perf_counter()
    with dask_client(scheduler, workers) as client:
        futs = [
            client.submit(evaluate, gen, build_dir, cands[law], [(name, p)], False, None, ROBUSTNESS_RUNS, pure=False)
            for law, name, p in jobs
        ]
        outs = [f.result() for f in tqdm(futs, desc="robustness", unit="plant", disable=None)]
    matrix: dict = {}
    for (law, name, _), o in zip(jobs, outs):
        matrix.setdefault(name, {})[law] = o["per_plant"][name]
    out = {
        "sources": sources(),
        "designs": designs,
        "trajectories": list(TRAJECTORIES),
        "held_out": list(HELD_OUT),
        "stressors": {n: d for n, d, _ in STRESSORS},
        "matrix": {k: v for k, v in matrix.items() if not k.startswith("mc_")},
        "montecarlo": _mc_summary({k: v for k, v in matrix.items() if k.startswith("mc_")}, list(cands)),
        "wall_s": round(time.perf_counter() - t0, 1),
        "n_draws": n_draws,
        "seed": seed,
    }
    if json_path:
        write_atomic(json_path, json.dumps(out, indent=1) + "\n")
        progress(f"wrote {json_path}")
    return out


def sensitivity(
    gen,
    build_dir,
    results: dict,
    factors=(0.67, 1.5),
    n_draws: int = 2,
    workers: int = 2,
    scheduler=None,
    json_path=None,
    stressors=None,
    progress=print,
) -> dict:
    """One design variable at a time times each factor, around each law's tuned design ({law: tune result}),
    on the campaign's plant set without early stops: which plants limit each variable, and whether
    the tuned point is a local optimum of the campaign's cost."""
    from tqdm import tqdm

    gen, build_dir = str(Path(gen).resolve()), str(Path(build_dir).resolve())
    ensure_built(Path(gen), Path(build_dir), progress)
    si = Manifest.load(gen).si
    model = model_at(si)
    plants = plant_set(load_plant_config(None, si), si, n_draws, stressors=stressors)
    jobs = []
    for law, r in results.items():
        base = from_result(r)
        jobs.append((law, "tuned", 1.0, base))
        si0 = premise_config(si, base)
        for v in LAWS[law]:
            for f in factors:
                vals = dict(base.values)
                vals[v.name] = min(max(vals[v.name] * f, v.lo), v.hi)  # inside the law's box, as the campaign
                jobs.append((law, v.name, f, candidate(law, vals, si0, model)))
    with dask_client(scheduler, workers) as client:
        futs = [client.submit(evaluate, gen, build_dir, c, plants, False, pure=False) for *_, c in jobs]
        outs = [f.result() for f in tqdm(futs, desc="sensitivity", unit="design", disable=None)]
    table: dict = {}
    for (law, name, f, _), o in zip(jobs, outs):
        worst = max(o["per_plant"], key=lambda n: o["per_plant"][n]["cost"])
        table.setdefault(law, []).append(
            {
                "variable": name,
                "factor": f,
                "cost": o["cost"],
                "feasible": o["feasible"],
                "worst_plant": worst,
                "failing": [n for n, p in o["per_plant"].items() if not p["ok"]],
            }
        )
    out = {"sources": sources(), "factors": list(factors), "plants": [n for n, _ in plants], "table": table}
    for law, rows in table.items():
        progress(f"{law}: tuned cost {rows[0]['cost']:.4f}")
        for row in rows[1:]:
            progress(
                f"  {row['variable']:22s} x{row['factor']:<5g} cost {row['cost']:9.4f}  worst {row['worst_plant']:15s}"
                + (f"  fails {', '.join(row['failing'])}" if row["failing"] else "")
            )
    if json_path:
        write_atomic(json_path, json.dumps(out, indent=1) + "\n")
        progress(f"wrote {json_path}")
    return out


def _mc_summary(runs: dict, laws) -> dict:
    out = {}
    for law in laws:
        rows = [r[law] for r in runs.values()]
        d = {"feasible": sum(r["ok"] for r in rows), "n": len(rows)}
        for s in TRAJECTORIES + HELD_OUT:
            for ax in ("roll", "pitch"):
                for k in ("L2_deg", "eM_deg", "eF_deg"):
                    v = [r["runs"][s][ax][k] for r in rows if s in r["runs"]]
                    if v:
                        d[f"{s}.{ax}.{k}"] = {f"p{q}": float(np.percentile(v, q)) for q in (50, 95)}
        out[law] = d
    return out
