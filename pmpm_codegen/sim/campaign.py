"""The fair design campaign: one optimiser, budget, plant set, constraints and cost for every law.

`pmpm-codegen tune --controller arc|drc|pid` searches each law's design variables (``LAWS``) with
CMA-ES (the ``cma`` package) in a normalised log box, the same way for every law:

- **plant set** (``plant_set``): the controller's own nominal model without friction or noise, the
  default plant of configs/plant.toml, Monte Carlo draws of its [montecarlo] ranges, and the
  robustness stressors of ``STRESSORS`` applied alone to the default plant;
- **trajectories** (``TRAJECTORIES``, over the config's [envelope]): the paper's slow step and sine and the
  envelope's fast motion, a 1 Hz sine at the largest amplitude the envelope allows, a fast step (0.5 s
  rise) and a 0.25 - 2 Hz multisine; the fault detector and its hold on, as on the rig;
- **hard constraints** on every plant: |e| < ``E_MAX_DEG`` on the step and the sine, and on the fast
  trajectories the true posture inside the checked workspace widened by ``WORKSPACE_SLACK_DEG`` (what
  the fault campaign calls safe) and |e| < ``E_ABORT_FAST_DEG`` (a loop that lost the reference; the
  run stops there) (true posture, whole run), no fault detected and no sample held on any of them (a
  false alarm), recovery from the
  transducer dither (the error back under metrics.RECOVERY_DEG and held there for
  metrics.RECOVERY_HOLD_S), no rejected sample;
- **cost**: the worst case over the plants of the geometric mean over the trajectories of L2[e] (roll +
  pitch, deg): every trajectory weighs the same relative to its own scale (a slow sine's 0.03 deg and a
  fast sine's 0.5 deg alike), whatever the units. An infeasible
  design costs ``INFEASIBLE`` + the number of plants it did not pass + the fraction of the failing
  run left when its error passed the limit (so the optimiser still sees a slope towards designs
  that hold longer), and its evaluation stops at the first violation.

An evaluation is one design on the whole plant set. The designs of a CMA-ES generation are
evaluated in parallel on a Dask cluster (a local one by default, any running one by ``--scheduler``);
the sensor noise of every run is seeded by its plant, so the same seed gives the same result
whatever the number of workers. `robustness` runs each law's tuned design on every stressor and
the Monte Carlo draws (the robustness matrix of docs/results.md).
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from ..build import ensure_built
from ..config import sources
from ..design import model_at
from ..manifest import Manifest
from ..model.arc import design_vector
from ..options import write_atomic
from ..pipeline import default_config_path
from . import experiments  # run_one through the module: a test replaces it there
from .designs import LAWS, Candidate, candidate, decode, encode, start_values, write_design_config
from .plant_config import PlantConfig, load_plant_config
from .plant_set import plant_set
from .scenarios import envelope_scenario
from .workers import _simulator, dask_client

E_MAX_DEG = 0.5
INFEASIBLE = 100.0
SINE_PERIOD = 20.0
#: the cost's trajectories (scenarios.envelope_scenario names); SLOW: the paper's, held to E_MAX_DEG
TRAJECTORIES = ("step", "sine", "sine@1", "fast-step", "multisine")
SLOW = ("step", "sine")
#: the out-of-sample trajectories of `robustness` (not in the cost): the sweep's other sines and the chirp
HELD_OUT = ("sine@0.25", "sine@0.5", "sine@2", "chirp")
ROBUSTNESS_RUNS = TRAJECTORIES + HELD_OUT + ("dither",)
#: status bits of a detected fault and of the hold (pmpm_controller.h): a false alarm on a fault-free run
ALARM_BITS = ("PRESSURE_FAULT", "POSTURE_FAULT", "FAULT_HOLD")


#: the fast trajectories: the true posture inside control.workspace_deg widened by this, deg (also the fault
#: campaign's "safe", faults.py; the slow trajectories' tracking limit E_MAX_DEG), and |e| below E_ABORT_FAST_DEG
#: (beyond it the run stops: the loop has lost the reference)
WORKSPACE_SLACK_DEG = E_MAX_DEG
E_ABORT_FAST_DEG = 10.0


def workspace_violation(si: dict, posture_max_deg) -> str | None:
    """Where the largest |true posture| per axis leaves control.workspace_deg + WORKSPACE_SLACK_DEG, or None."""
    for j, (x, (lo, hi)) in enumerate(zip(posture_max_deg, si["control"]["workspace_deg"])):
        if x > max(-lo, hi) + WORKSPACE_SLACK_DEG:
            return f"{('roll', 'pitch', 'yaw')[j]} reaches {x:.3g} deg, beyond the workspace + {WORKSPACE_SLACK_DEG:g}"
    return None


# --- evaluation (runs on the workers) ----------------------------------------------------------


def run_plant(
    sim,
    cand: Candidate,
    plant: PlantConfig,
    scenarios=TRAJECTORIES + ("dither",),
    abort=True,
    max_cu: float | None = None,
) -> dict:
    """The runs of one plant; stops at the first violated constraint when ``abort``.
    ``max_cu``: also require c[u] <= max_cu on the trajectories (duty chatter, valve wear; the campaign
    applies it to the default plant, where the rig normally runs). ``cost``: the geometric mean over the
    cost's TRAJECTORIES run of L2[e] (summed over the axes); other trajectories (HELD_OUT) are checked
    against the same constraints and reported, not costed."""
    out = {"ok": True, "cost": 0.0, "max_deg": 0.0, "survived": 1.0, "runs": {}, "violations": []}
    for s in scenarios:
        lim = E_MAX_DEG if s in SLOW else E_ABORT_FAST_DEG
        res, _ = experiments.run_one(
            sim,
            envelope_scenario(s, sim.si, SINE_PERIOD),
            cand.law,
            plant,
            design=cand.design,
            pid_gains=cand.pid_gains,
            abort_deg=lim if abort else None,
        )
        m = res["metrics"]
        nq = sim.si["derived"]["n_q"]
        axes = ("roll", "pitch", "yaw")[:nq]
        em = max(m[a]["eM_deg"] for a in axes)
        row = {a: {k: m[a][k] for k in ("L2_deg", "eM_deg", "eF_deg")} for a in axes}
        row["c_u"] = m["c_u"]
        row["held_samples"] = m["held_samples"]
        row["posture_max_deg"] = m["posture_max_deg"]
        alarms = {b: m["status_counts"][b] for b in ALARM_BITS if m["status_counts"][b]}
        if "transient_bound" in m:
            row["transient_bound"] = m["transient_bound"]
        if s == "dither":
            row["recovery_s"] = m["recovery_s"]
        out["runs"][s] = row
        bad = []
        if s != "dither" and (em >= lim or m["aborted"]):
            bad.append(f"{s}: |e| {em:.3g} deg >= {lim:g}")
            out["survived"] = min(out["survived"], res["scored_s"] / res["sim_s"])
        outside = workspace_violation(sim.si, m["posture_max_deg"]) if s not in SLOW and s != "dither" else None
        if outside:
            bad.append(f"{s}: {outside}")
            out["survived"] = min(out["survived"], res["scored_s"] / res["sim_s"])
        if s != "dither" and alarms:
            bad.append(f"{s}: false alarm ({', '.join(f'{b} {n}' for b, n in alarms.items())} samples)")
        if s == "dither" and not m["recovered"]:
            bad.append("dither: not recovered")
        if max_cu is not None and s != "dither" and m["c_u"] > max_cu:
            bad.append(f"{s}: c[u] {m['c_u']:.3g} > {max_cu:g}")
        if m["rejected_samples"]:
            bad.append(f"{s}: {m['rejected_samples']} rejected samples")
        if s != "dither":
            out["max_deg"] = max(out["max_deg"], em)
        if bad:
            out["ok"] = False
            out["violations"] += bad
            if abort:
                break
    out["cost"] = _cost_of(out["runs"], sim.si["derived"]["n_q"])
    return out


def _cost_of(runs: dict, nq: int) -> float:
    """The geometric mean over the cost's TRAJECTORIES among ``runs`` of L2[e] summed over the axes."""
    axes = ("roll", "pitch", "yaw")[:nq]
    logs = [math.log(sum(runs[s][a]["L2_deg"] for a in axes)) for s in TRAJECTORIES if s in runs]
    return math.exp(sum(logs) / len(logs)) if logs else 0.0


def evaluate(
    gen: str,
    build_dir: str,
    cand: Candidate,
    plants: list,
    abort=True,
    max_cu: float | None = None,
    scenarios=TRAJECTORIES + ("dither",),
) -> dict:
    """One design on the plant set: feasibility, cost, and the figures per plant."""
    sim = _simulator(gen, build_dir)
    per = {}
    for name, plant in plants:
        r = run_plant(sim, cand, plant, scenarios, abort=abort, max_cu=max_cu if name == "default" else None)
        per[name] = r
        if abort and not r["ok"]:
            break
    return _graded(per, len(plants))


def _graded(per: dict, n_plants: int) -> dict:
    """One design's outcome from its runs per plant (with early stops: up to the first plant it failed on):
    feasible when it passed all ``n_plants``, its cost then the worst plant's; else graded, ``INFEASIBLE`` + the
    plants not passed + how early the failing run broke the limit."""
    passed = sum(1 for r in per.values() if r["ok"])
    feasible = passed == n_plants
    if feasible:
        cost = max((r["cost"] for r in per.values()), default=0.0)
    else:
        failing = [r for r in per.values() if not r["ok"]]
        cost = INFEASIBLE + (n_plants - passed) + min(1.0 - r["survived"] for r in failing)
    return {"cost": float(cost), "feasible": feasible, "passed": passed, "per_plant": per}


def plant_task(gen: str, build_dir: str, cand: Candidate, plant: PlantConfig, max_cu: float | None) -> dict:
    """A work unit of `tune`: one design on one plant, stopping at its first violated constraint."""
    return run_plant(_simulator(gen, build_dir), cand, plant, abort=True, max_cu=max_cu)


def evaluate_all(client, gen: str, build_dir: str, cands: list, plants: list, max_cu: float | None = None) -> list:
    """``evaluate(gen, build_dir, c, plants, abort=True, max_cu)`` of every candidate, as one Dask task per
    (candidate, plant), so that a generation's designs (0.1 to 6 s each) keep every worker busy to its end. A
    design that failed on a plant needs no plant after it (its graded cost counts the plants before the first
    failure): those tasks are cancelled, or their results set aside when they had started. The outcome is
    evaluate's, on any number of workers. Submitted plant by plant, so that failures show before later plants."""
    from dask.distributed import as_completed

    futs = {}
    for k, (name, plant) in enumerate(plants):
        cu = max_cu if name == "default" else None
        for i, c in enumerate(cands):
            futs[client.submit(plant_task, gen, build_dir, c, plant, cu, pure=False, priority=-k)] = (i, k)
    runs = [{} for _ in cands]
    first_failure = [len(plants)] * len(cands)
    for fut in as_completed(list(futs)):
        i, k = futs[fut]
        if fut.cancelled():
            continue
        runs[i][k] = r = fut.result()
        if not r["ok"] and k < first_failure[i]:
            first_failure[i] = k
            client.cancel([f for f, (j, m) in futs.items() if j == i and m > k and not f.done()])
    return [
        _graded({plants[k][0]: runs[i][k] for k in range(min(first_failure[i] + 1, len(plants)))}, len(plants))
        for i in range(len(cands))
    ]


# --- the campaign -------------------------------------------------------------------------------


@dataclass(frozen=True)
class TuneOptions:
    """What `tune` runs: the law and the evaluation budget, the optimiser's seed, the Dask cluster (``scheduler``,
    else ``workers`` local ones), the plant set (``n_draws`` Monte Carlo plants, ``stressors`` by name, None:
    all; around the plant config ``plant_path``), the optional c[u] constraint ``max_cu``, and where the result
    goes: ``json_path``, and ``write_config``, a copy of ``config_path`` (default configs/default.toml) with the
    tuned design."""

    law: str
    budget: int = 200
    seed: int = 1
    scheduler: str | None = None
    workers: int = 2
    n_draws: int = 2
    plant_path: str | Path | None = None
    json_path: str | Path | None = None
    write_config: str | Path | None = None
    config_path: str | Path | None = None
    stressors: Sequence[str] | None = None
    max_cu: float | None = None


def tune(gen, build_dir, opts: TuneOptions, progress=print) -> dict:
    """The fair design campaign for ``opts.law`` (module doc): CMA-ES over the law's design on the plant set."""
    import cma
    from tqdm import tqdm

    law, budget, seed, max_cu = opts.law, opts.budget, opts.seed, opts.max_cu
    if law not in LAWS:
        raise ValueError(f"--controller must be one of {', '.join(LAWS)}, got {law!r}")
    gen, build_dir = str(Path(gen).resolve()), str(Path(build_dir).resolve())
    ensure_built(Path(gen), Path(build_dir), progress)
    si = Manifest.load(gen).si
    model = model_at(si)
    base = load_plant_config(opts.plant_path, si)
    plants = plant_set(base, si, opts.n_draws, stressors=opts.stressors)
    x0 = encode(law, start_values(law, si))
    es = cma.CMAEvolutionStrategy(
        x0.tolist(), 0.2, {"bounds": [0.0, 1.0], "seed": seed, "verbose": -9, "maxfevals": budget}
    )
    history, best = [], None
    with (
        dask_client(opts.scheduler, opts.workers) as client,
        tqdm(total=budget, desc=f"tune {law}", unit="eval", disable=None) as bar,
    ):
        n_workers = len(client.scheduler_info()["workers"])
        progress(
            f"tune {law}: CMA-ES over {len(LAWS[law])} variables, budget {budget} evaluations, {len(plants)} plants"
            f" x ({', '.join(TRAJECTORIES)}, dither), {n_workers} Dask workers"
        )
        t0 = time.perf_counter()
        first = True
        while not es.stop() and len(history) < budget:
            xs = es.ask()
            if first:  # the shipped design is the first candidate of every law's campaign
                xs[0], first = x0.copy(), False
            xs = xs[: budget - len(history)]
            cands = [candidate(law, decode(law, x), si, model) for x in xs]
            outs = evaluate_all(client, gen, build_dir, cands, plants, max_cu)
            for _x, c, o in zip(xs, cands, outs):
                history.append(
                    {"values": c.values, "cost": o["cost"], "feasible": o["feasible"], "passed": o["passed"]}
                )
                if best is None or o["cost"] < best[1]["cost"]:
                    best = (c, o)
            bar.update(len(xs))
            bar.set_postfix(best=f"{best[1]['cost']:.4g}", feasible=sum(h["feasible"] for h in history))
            if len(xs) == es.popsize:
                es.tell(xs, [o["cost"] for o in outs])
        wall = time.perf_counter() - t0
    c, o = best
    # the best design once more on every plant without stopping early: the full per-plant record
    full = evaluate(gen, build_dir, c, plants, abort=False, max_cu=max_cu)
    result = summary(law, c, full, si, len(history), wall, n_workers, seed, budget, plants)
    result["max_cu"] = max_cu
    result["history"] = history
    _report(result, progress)
    if opts.json_path:
        write_atomic(opts.json_path, json.dumps(result, indent=1) + "\n")
        progress(f"wrote {opts.json_path}")
    if opts.write_config:
        write_design_config(opts.config_path or default_config_path(), law, c, opts.write_config)
        progress(f"wrote {opts.write_config} (the config with the tuned {law} design)")
    return result


def constraints_of(full: dict, si: dict) -> dict:
    per = full["per_plant"]

    def held(word):
        return all(not any(word in v for v in p["violations"]) for p in per.values())

    slow = all(
        r[a]["eM_deg"] < E_MAX_DEG
        for p in per.values()
        for s, r in p["runs"].items()
        if s in SLOW
        for a in r
        if a in ("roll", "pitch", "yaw")
    )
    rec = all(p["runs"].get("dither", {}).get("recovery_s") is not None for p in per.values())
    out = {
        f"error_below_{E_MAX_DEG}_deg_slow": bool(slow),
        "workspace_fast": held("beyond the workspace"),
        f"error_below_{E_ABORT_FAST_DEG:g}_deg_fast": all(
            not any(f"{s}: |e|" in v for s in TRAJECTORIES + HELD_OUT if s not in SLOW for v in p["violations"])
            for p in per.values()
        ),
        "no_false_alarm": held("false alarm"),
        "dither_recovered": bool(rec),
        "no_rejected_sample": held("rejected"),
    }
    if any("c[u]" in v for p in per.values() for v in p["violations"]):
        out["c_u_limit"] = False
    return out


def summary(law, c: Candidate, full: dict, si, evaluations, wall, workers, seed, budget, plants) -> dict:
    return {
        "controller": law,
        "sources": sources(),
        "evaluations": evaluations,
        "budget": budget,
        "seed": seed,
        "wall_s": round(wall, 2),
        "workers": workers,
        "plants": [n for n, _ in plants],
        "optimiser": "CMA-ES (cma), normalised log box, sigma0 0.2",
        "best": {
            "cost": full["cost"],
            "feasible": full["feasible"],
            "design": c.values,
            "design_vector": design_vector(c.design, si["derived"]["n_q"]),
            "design_fields": c.design,
            "pid_gains": c.pid_gains,
            "transient_bound_deg": c.design["transient_bound"]["bound_deg"] if law != "pid" else None,
        },
        "constraints": constraints_of(full, si),
        "trajectories": list(TRAJECTORIES),
        "cost": "worst case over the plants of the geometric mean over the trajectories of L2[e] (axes summed, deg)",
        "per_plant": full["per_plant"],
    }


def _report(r: dict, progress) -> None:
    b = r["best"]
    progress(
        f"{r['controller']}: {r['evaluations']} evaluations in {r['wall_s']:.0f} s on {r['workers']} workers;"
        f" best cost {b['cost']:.4f} ({'feasible' if b['feasible'] else 'INFEASIBLE'})"
    )
    progress("  design: " + ", ".join(f"{k} {v:.4g}" for k, v in b["design"].items()))
    for k, v in r["constraints"].items():
        progress(f"  constraint {k}: {'held' if v else 'VIOLATED'}")
    for name, p in r["per_plant"].items():
        cells = [
            f"{s} {sum(row[a]['L2_deg'] for a in ('roll', 'pitch', 'yaw') if a in row):.4g}"
            for s, row in p["runs"].items()
            if s != "dither"
        ]
        rec = p["runs"].get("dither", {}).get("recovery_s")
        cells.append("dither " + (f"back in {rec:.2f} s" if rec is not None else "NOT recovered"))
        progress(
            f"  {name:16s} cost {p['cost']:.4g}: L2 "
            + ", ".join(cells)
            + ("" if p["ok"] else "   <- " + "; ".join(p["violations"]))
        )
