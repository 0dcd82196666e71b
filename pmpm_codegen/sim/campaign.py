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
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..config import replace_values
from ..manifest import Manifest
from ..options import write_atomic
from .plant_config import PlantConfig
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


@dataclass(frozen=True)
class Var:
    name: str
    lo: float
    hi: float
    unit: str


#: the design variables of each law, searched in log space between lo and hi (bounds wide enough that
#: no tuned value of either law sits on one: a bound that binds would weaken that law)
_BACKSTEPPING = (
    Var("tracking_bandwidth", 5.0, 80.0, "rad/s"),
    Var("task_bandwidth", 5.0, 120.0, "rad/s"),
    Var("actuator_bandwidth", 3.0, 250.0, "rad/s"),
    Var("observer_bandwidth", 10.0, 280.0, "rad/s"),
)
_ROBUST = (Var("eps2_scale", 1e-3, 1e2, "-"), Var("eps3_scale", 1e-3, 1e2, "-"), Var("pressure_filter", 0.05, 1.0, "-"))
LAWS = {
    "arc": _BACKSTEPPING
    + (Var("parameter_rate_ratio", 0.01, 1.0, "-"), Var("lumped_rate_scale", 0.05, 20.0, "-"))
    + _ROBUST,
    "drc": _BACKSTEPPING + _ROBUST,
    "pid": (
        Var("kp", 10.0, 3000.0, "N m/rad"),
        Var("ki", 10.0, 60000.0, "N m/(rad s)"),
        Var("kd", 1e-4, 30.0, "N m s/rad"),
        Var("integral_limit", 0.002, 0.5, "rad s"),
        Var("pressure_gain", 1e-6, 1e-3, "1/Pa"),
        Var("observer_bandwidth", 10.0, 280.0, "rad/s"),
        Var("pressure_filter", 0.05, 1.0, "-"),
    ),
}

#: robustness stressors, each applied alone to the default plant: (name, description, changes)
STRESSORS = (
    (
        "no_friction",
        "no muscle friction or hysteresis",
        {"truth": {"friction_coulomb": 0.0, "friction_viscous": 0.0, "hysteresis_force": 0.0}},
    ),
    (
        "friction_x2.5",
        "muscle friction and hysteresis x 2.5",
        {"truth_scale": {"friction_coulomb": 2.5, "friction_viscous": 2.5, "hysteresis_force": 2.5}},
    ),
    ("force_-15%", "pressure term of Eq. 2 15 % below the model", {"truth": {"force_scale": 0.85}}),
    ("inertia_+60%", "platform inertia +60 %", {"truth": {"inertia_scale": 1.6}}),
    ("p_noise_x5", "pressure noise x 5", {"sensors_scale": {"pressure_noise": 5.0}}),
    ("angle_noise_x4", "angle noise x 4", {"sensors_scale": {"angle_noise_deg": 4.0}}),
    ("slow_valves", "valve spool 3x slower", {"truth_scale": {"spool_time": 3.0}}),
    ("dead_time", "valve dead time 2 ms", {"truth": {"dead_time": 2e-3}}),
)


class StressorError(ValueError):
    """A stressor name that STRESSORS does not have."""


def stressed(plant: PlantConfig, changes: dict) -> PlantConfig | None:
    """The plant with one stressor applied; None when the plant has no such parameter."""
    truth, sensors = dict(plant.truth), dict(plant.sensors)
    for k, v in changes.get("truth", {}).items():
        if k not in truth:
            return None
        truth[k] = v
    for k, f in changes.get("truth_scale", {}).items():
        truth[k] = truth[k] * f
    for k, f in changes.get("sensors_scale", {}).items():
        sensors[k] = sensors[k] * f
    return replace(plant, truth=truth, sensors=sensors)


def nominal_plant(plant: PlantConfig, si: dict) -> PlantConfig:
    """The controller's own model in the simulator: nominal parameters, no friction, gravity, noise."""
    lam_a, lam_b = si["nominal"]["lambda_a"], si["nominal"]["lambda_b"]
    truth = dict(plant.truth)
    truth.update(
        inertia_scale=1.0,
        joint_damping=list(si["platform"]["joint_damping"]),
        gravity_moment=0.0,
        friction_coulomb=0.0,
        friction_viscous=0.0,
        force_scale=1.0,
        rubber_scale=1.0,
        alpha_in=lam_b,
        alpha_out=lam_b,
        alpha_volume=lam_a,
        dead_volume=si["muscle"]["dead_volume"],
        area_scale=1.0,
        temperature=si["air"]["temperature"],
        unit_mass_scale=1.0,
    )
    for k in ("hysteresis_force", "supply_resistance", "dead_time"):
        if k in truth:
            truth[k] = 0.0
    sensors = dict(plant.sensors)
    for k in ("angle_noise_deg", "pressure_noise", "angle_offset_deg", "pressure_offset"):
        if k in sensors:
            sensors[k] = 0.0 if not isinstance(sensors[k], list) else [0.0] * len(sensors[k])
    return replace(plant, truth=truth, sensors=sensors, source=plant.source + " [nominal model]")


def plant_set(
    base: PlantConfig, si: dict, n_draws: int = 2, seed: int = 7, stressors=None
) -> list[tuple[str, PlantConfig]]:
    """The tuning plant set: nominal frictionless model, default plant, draws, stressors (names; None: all)."""
    rng = np.random.default_rng(seed)
    out = [("nominal_model", nominal_plant(base, si)), ("default", base)]
    out += [(f"draw_{i}", base.draw(rng)) for i in range(n_draws)]
    known = [n for n, _, _ in STRESSORS]
    for s in stressors or ():
        if s not in known:
            raise StressorError(f"unknown stressor {s!r} (known: {', '.join(known)})")
    for name, _, ch in STRESSORS:
        if stressors is not None and name not in stressors:
            continue
        p = stressed(base, ch)
        if p is not None:
            out.append((name, p))
    return out


# --- designs ----------------------------------------------------------------------------------


def decode(law: str, x) -> dict:
    """Normalised x in [0, 1]^n -> design variables (log scale between lo and hi)."""
    return {v.name: float(v.lo * (v.hi / v.lo) ** float(np.clip(xi, 0.0, 1.0))) for v, xi in zip(LAWS[law], x)}


def encode(law: str, values: dict) -> np.ndarray:
    return np.array([np.clip(math.log(values[v.name] / v.lo) / math.log(v.hi / v.lo), 0.0, 1.0) for v in LAWS[law]])


def start_values(law: str, si: dict) -> dict:
    """The shipped design of a law (the config's values) as the common kind of starting point."""
    g, obs = si["gains"], si["observer"]
    if law == "pid":
        pid = si["pid"]
        out = {k: pid[k] for k in ("kp", "ki", "kd", "integral_limit", "pressure_gain")}
        out["observer_bandwidth"] = pid.get("observer_bandwidth", obs["bandwidth"])
        out["pressure_filter"] = pid.get("pressure_filter", obs.get("pressure_filter", 1.0))
        return out
    out = {k: g[k] for k in ("tracking_bandwidth", "task_bandwidth", "actuator_bandwidth")}
    out.update(eps2_scale=1.0, eps3_scale=1.0)
    if law == "arc":
        out.update(parameter_rate_ratio=g["parameter_rate_ratio"], lumped_rate_scale=g.get("lumped_rate_scale", 1.0))
    out["observer_bandwidth"] = obs["bandwidth"]
    out["pressure_filter"] = obs.get("pressure_filter", 1.0)
    return out


@dataclass
class Candidate:
    """What a worker needs to run one design: the controller mode, the ARC/DRC design dict, PID gains."""

    law: str
    values: dict
    design: dict  # design.design_gains output (also for the PID: the observer gain)
    pid_gains: list | None


def from_result(result: dict) -> Candidate:
    """The best design of a `tune --json` result, as it ran (its absolute design fields)."""
    b = result["best"]
    return Candidate(result["controller"], dict(b["design"]), b["design_fields"], b.get("pid_gains"))


def premise_config(si: dict, tuned: Candidate) -> dict:
    """``si`` with the eps that the tuned design's eps2_scale and eps3_scale multiply: the tuned eps over the
    tuned scales. The scales are relative to the config a campaign starts from, and a config written back
    by that campaign (`tune --write-config`) already holds the tuned eps, so rebuilding a candidate from the
    tuned values on it would apply the scales twice; on this one it gives the tuned design back."""
    import copy

    si0 = copy.deepcopy(si)
    for k in ("eps2", "eps3"):
        scale = tuned.values.get(f"{k}_scale")
        if scale is not None and k in si0["robust"]:
            si0["robust"][k] = [e / scale for e in tuned.design[k]]
    return si0


def candidate(law: str, values: dict, si: dict, model) -> Candidate:
    from ..design import design_gains

    ov = {k: v for k, v in values.items() if k not in ("kp", "ki", "kd", "integral_limit", "pressure_gain")}
    des = design_gains(si, model, ov)
    pid = [values[k] for k in ("kp", "ki", "kd", "integral_limit", "pressure_gain")] if law == "pid" else None
    return Candidate(law, dict(values), des, pid)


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
    from .experiments import run_one
    from .scenarios import envelope_scenario

    out = {"ok": True, "cost": 0.0, "max_deg": 0.0, "survived": 1.0, "runs": {}, "violations": []}
    for s in scenarios:
        lim = E_MAX_DEG if s in SLOW else E_ABORT_FAST_DEG
        res, _ = run_one(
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

    from ..build import ensure_built
    from ..design import model_at
    from ..pipeline import default_config_path
    from .plant_config import load_plant_config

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
    from ..config import sources
    from ..model.arc import design_vector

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


def write_design_config(src, law: str, cand: Candidate, out) -> None:
    """A copy of the config with the tuned design: [gains], [robust] eps and [observer] for the ARC/DRC,
    [pid] (with its own observer bandwidth and pressure filter) for the PID. Lines are replaced in place,
    so the comments and sources of the other keys stay."""
    import re

    v = cand.values
    if law == "pid":
        items = [
            ("pid", k, v[k])
            for k in ("kp", "ki", "kd", "integral_limit", "pressure_gain", "observer_bandwidth", "pressure_filter")
        ]
    else:
        items = [("gains", k, v[k]) for k in ("tracking_bandwidth", "task_bandwidth", "actuator_bandwidth") if k in v]
        items += [("gains", k, v[k]) for k in ("parameter_rate_ratio", "lumped_rate_scale") if k in v]
        items += [
            ("robust", "eps2", cand.design["eps2"]),
            ("robust", "eps3", cand.design["eps3"]),
            ("observer", "bandwidth", v["observer_bandwidth"]),
            ("observer", "pressure_filter", v["pressure_filter"]),
        ]
    tag = f"tuned by `pmpm-codegen tune --controller {law}`"

    def comment(section, key, old):
        old = re.sub(r";? ?tuned by `pmpm-codegen tune[^`]*`", "", old).strip()
        return f"{old}; {tag}" if old else tag

    text = replace_values(Path(src).read_text(), items, comment)
    write_atomic(out, text)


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

    from ..build import ensure_built
    from .plant_config import load_plant_config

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
    from ..config import sources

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

    from ..build import ensure_built
    from ..design import model_at
    from .plant_config import load_plant_config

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
    from ..config import sources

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
