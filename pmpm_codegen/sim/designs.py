"""The design variables of every law (``LAWS``), their normalised log encoding for the optimiser, and a
design as a worker runs it (``Candidate``: the ARC/DRC design fields, the PID gains); a tuned design written
back into a config (``write_design_config``)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..config import replace_values
from ..design import design_gains
from ..options import write_atomic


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
    ov = {k: v for k, v in values.items() if k not in ("kp", "ki", "kd", "integral_limit", "pressure_gain")}
    des = design_gains(si, model, ov)
    pid = [values[k] for k in ("kp", "ki", "kd", "integral_limit", "pressure_gain")] if law == "pid" else None
    return Candidate(law, dict(values), des, pid)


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
