"""`pmpm-codegen check`: the built C against the independent numpy reference, and float against double.

Every exported function is evaluated at ``n`` random states over the workspace (angles in the
declared workspace, rates, pressures between 0.02 and 4.6 bar gauge, flows, parameters inside their
bounds with some exactly on a bound, references within the limits). For each output the error is
normwise: max |C - reference| over the samples divided by max |reference| (floored at 1e-12).

The reference covers the model, the controller and the PID baseline; the simulator's plant has no
counterpart there (tests/test_plant.py checks it by identities) and is compared float against double only.

Tolerances (stated, per comparison):
  C double vs reference .............. 1e-9 relative (the same equations in double precision)
  C float vs C double ................ 2e-5 relative for the model functions, 5e-4 for the
                                       control law (its robust gains amplify float rounding);
                                       measured worst at 1000 states, per entry: 1.4e-5 (I_p)
                                       and 3.9e-5 (u_out); double vs reference 3.1e-14
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .bindings import BindingError, Library
from .errors import UserError
from .model.arc import design_vector
from .options import write_atomic
from .reference import Reference
from .sim.plant_config import load_plant_config

TOL_DOUBLE = 1e-9
TOL_FLOAT = 2e-5
TOL_FLOAT_LAW = 5e-4
#: the scale of a structurally zero entry, relative to the output's largest: with TOL_DOUBLE, C and the
#: reference must agree there to 1e-14 of the output's largest entry. Measured on J_p'[2,0] of
#: configs/twisted_rpy.toml (zero by geometry, a cancellation of terms of 0.018): against a 60-digit
#: mpmath evaluation the C double build is off by 1.65e-17 and the numpy reference by 1.60e-17 (0.9e-15
#: of the largest entry each), so the two can differ by 3e-17; 1e-6 here allowed 1.8e-17, less than
#: two correct implementations differ by (tests/test_rpy_option.py measures both against mpmath).
FLOOR_REL = 1e-5
LAW_FUNCTIONS = ("pmpm_arc_step", "pmpm_tau_d", "pmpm_adapt", "pmpm_pid_law")
#: not in the reference: the simulator's plant (checked by identities in tests/)
NO_REFERENCE = ("pmpm_plant_rhs",)


@dataclass
class Row:
    function: str
    output: str
    comparison: str
    max_abs: float
    max_rel: float
    tol: float

    @property
    def ok(self) -> bool:
        return bool(np.isfinite(self.max_rel) and self.max_rel <= self.tol)


def sampler(si: dict, rng: np.random.Generator):
    """Random inputs by port name, over the workspace and inside every bound."""
    d = si["derived"]
    nq = d["n_q"]
    ws = np.array(d["workspace"])
    L0 = si["muscle"]["nominal_length"]
    lo_e, hi_e = si["muscle"]["contraction_range"]
    plant_params = load_plant_config().params()

    design0 = np.array(design_vector(si["design"], nq))
    obs_gain0 = np.array(si["design"]["observer_gain"])

    def beta(lo, hi):
        lo, hi = np.asarray(lo), np.asarray(hi)
        b = rng.uniform(lo, hi)
        at = rng.random(lo.size)
        b = np.where(at < 0.1, lo, np.where(at > 0.9, hi, b))
        return b

    gen = {
        "theta": lambda: rng.uniform(ws[:, 0], ws[:, 1]),
        "theta_dot": lambda: rng.uniform(-0.5, 0.5, 3),
        "theta_ddot": lambda: rng.uniform(-5.0, 5.0, 3),
        "p": lambda: rng.uniform(0.02e5, 4.6e5, 3),
        "q_m": lambda: rng.uniform(-3e-3, 3e-3, 3),
        "q_prev": lambda: rng.uniform(-3e-3, 3e-3, 3),
        "adapt": lambda: np.array([float(rng.random() < 0.8)]),
        "integ": lambda: rng.uniform(-0.02, 0.02, nq),
        "design": lambda: design0 * rng.uniform(0.3, 3.0, design0.size),
        "observer_gain": lambda: obs_gain0 * rng.uniform(0.5, 1.5, 3),
        "gains": lambda: np.array([si["pid"][k] for k in ("kp", "ki", "kd", "integral_limit", "pressure_gain")]),
        "x": lambda: np.concatenate(
            [
                rng.uniform(ws[:, 0], ws[:, 1]),
                rng.uniform(-0.5, 0.5, 3),
                rng.uniform(0.02e5, 4.6e5, 3),
                rng.uniform(0.0, 1.0, 6),
                rng.uniform(-1.0, 1.0, 3),
                rng.uniform(-0.3e5, 0.3e5, 1),
            ]
        ),  # Dahl z, supply droop
        "cmd": lambda: (rng.random(6) < 0.5).astype(float),
        "d_p": lambda: rng.uniform(-1.0, 1.0, 3),
        "params": lambda: plant_params * rng.uniform(0.9, 1.1, plant_params.size),
        "x_m": lambda: rng.uniform(lo_e, hi_e, 3) * L0,
        "lambda_a": lambda: rng.uniform(1.0, 1.4, 3),
        "lambda_b": lambda: rng.uniform(1.0, 1.4, 3),
        "beta_p": lambda: beta(d["beta_p_min"], d["beta_p_max"]),
        "beta_tau": lambda: beta(d["beta_tau_min"], d["beta_tau_max"]),
        "sigma2": lambda: rng.normal(0.0, 1.0, 3 + nq),
        "sigma3": lambda: rng.normal(0.0, 1.0, 9) * np.repeat([1.0, 1.0, 1e3], 3),
        "yd": lambda: rng.uniform(ws[:nq, 0], ws[:nq, 1]),
        "yd_dot": lambda: rng.uniform(-0.5, 0.5, nq),
        "yd_ddot": lambda: rng.uniform(-5.0, 5.0, nq),
        "yd_dddot": lambda: rng.uniform(-50.0, 50.0, nq),
        "xe": lambda: np.concatenate(
            [rng.uniform(ws[:, 0], ws[:, 1]), rng.uniform(-0.5, 0.5, 3), rng.uniform(-5, 5, 3)]
        ),
        "y": lambda: rng.uniform(ws[:, 0], ws[:, 1]),
        "x3": lambda: np.array([rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(50, 400)]),
    }
    return gen


def entry_scale(scale: np.ndarray) -> np.ndarray:
    """The normaliser of each entry of an output: its own largest |reference| over the samples, so
    that a block of small entries beside large ones (lambda ~ 1 beside d_taun ~ 300 in beta_tau_next,
    theta_ddot beside p_dot in x_dot) is held to the tolerance on its own scale. Entries that are
    structurally ~0 fall back to ``FLOOR_REL`` of the output's largest entry (and 1e-12)."""
    return np.maximum(scale, max(FLOOR_REL * float(np.max(scale, initial=0.0)), 1e-12))


def _as_dict(fn: dict, out) -> dict:
    if isinstance(out, dict):
        return out
    if isinstance(out, tuple):
        return {p["name"]: o for p, o in zip(fn["outputs"], out)}
    return {fn["outputs"][0]["name"]: out}


def compare(lib, other, si: dict, n: int, seed: int, comparison: str, functions=None) -> list[Row]:
    """Evaluate ``lib`` (bindings) against ``other`` (bindings or reference) at n random states."""
    rng = np.random.default_rng(seed)
    gen = sampler(si, rng)
    rows = []
    for fn in lib.manifest["functions"]:
        name = fn["name"]
        if functions and name not in functions:
            continue
        if comparison == "double-vs-reference":
            tol = TOL_DOUBLE
            if name in NO_REFERENCE:
                continue
            meth = getattr(other, name[len("pmpm_") :])
        else:
            tol = TOL_FLOAT_LAW if name in LAW_FUNCTIONS else TOL_FLOAT
        # per output entry: the largest error and the largest |reference| over the samples
        errs = {p["name"]: [np.zeros(p["size"]), np.zeros(p["size"])] for p in fn["outputs"]}
        for _ in range(n):
            args = [gen[p["name"]]() for p in fn["inputs"]]
            a = lib.call(name, *args)
            b = _as_dict(fn, meth(*args)) if comparison == "double-vs-reference" else other.call(name, *args)
            for p in fn["outputs"]:
                x = np.asarray(a[p["name"]], float).reshape(-1)
                y = np.asarray(b[p["name"]], float).reshape(-1)
                e = errs[p["name"]]
                diff = np.abs(x - y)
                e[0] = np.maximum(e[0], np.where(np.isfinite(diff), diff, np.inf))
                e[1] = np.maximum(e[1], np.abs(y))
        for out, (mx, scale) in errs.items():
            rel = mx / entry_scale(scale)
            rows.append(Row(name, out, comparison, float(mx.max()), float(rel.max()), tol))
    return rows


def run_check(gen: Path, build_dir: Path, n: int = 1000, seed: int = 1, progress=print, json_path=None) -> bool:
    try:
        dbl = Library.open(gen, build_dir, "double")
        flt = Library.open(gen, build_dir, "float")
    except BindingError as e:
        raise UserError(str(e)) from None
    si = dbl.manifest["config"]
    ref = Reference(si)
    progress(f"check: {n} random states per function, seed {seed}")
    rows = compare(dbl, ref, si, n, seed, "double-vs-reference")
    rows += compare(flt, dbl, si, n, seed + 1, "float-vs-double")
    ok = all(r.ok for r in rows)
    for comparison in ("double-vs-reference", "float-vs-double"):
        progress(f"\n{comparison}: worst error per function (per entry, relative to that entry's largest value)")
        progress(f"  {'function':24s} {'worst output':14s} {'max abs':>10s} {'max rel':>10s} {'tol':>8s}")
        by_fn: dict[str, Row] = {}
        for r in rows:
            if r.comparison == comparison and (r.function not in by_fn or r.max_rel > by_fn[r.function].max_rel):
                by_fn[r.function] = r
        for r in by_fn.values():
            flag = "ok" if r.ok else "FAIL"
            progress(f"  {r.function:24s} {r.output:14s} {r.max_abs:10.3g} {r.max_rel:10.3g} {r.tol:8.0e}  {flag}")
    failed = [r for r in rows if not r.ok]
    for r in failed:
        progress(f"FAIL {r.comparison} {r.function}.{r.output}: rel {r.max_rel:.3g} > {r.tol:g}")
    progress(f"\ncheck: {'passed' if ok else 'FAILED'} ({len(rows)} outputs, {len(failed)} over tolerance)")
    if json_path:
        write_atomic(
            json_path,
            json.dumps(
                {
                    "n": n,
                    "seed": seed,
                    "passed": ok,
                    "rows": [dict(r.__dict__, ok=r.ok) for r in rows],
                },
                indent=1,
            )
            + "\n",
        )
    return ok
