"""What `pmpm-codegen excite` and `pmpm-codegen identify` do: an experiment to its log, logs to a config.

identify: static -> the force map (Eq. 2); flow -> the valve area (Eq. 3); rig -> inertia, damping,
friction, hysteresis, gravity, d_pn (Eq. 1), with the force map of the static fit when there is one.
The config written is the base config with each identified value replaced in place (its comment says
that it was identified, from which log, with its 95 % interval) and the projection bounds proposed
from the fits (`propose`); it is checked as `generate` checks it before anything is written.
"""

from __future__ import annotations

import json
import math
import time
from pathlib import Path

import numpy as np

from .. import options as opt
from ..config import load_config, load_config_text, replace_values
from ..design import workspace_grid
from ..errors import ConfigError, InputError
from ..export.render import MULTISINE_MAX, c_list, c_literal
from ..manifest import Manifest
from ..pipeline import default_config_path, resolve
from ..sim.plant_config import load_plant_config
from . import experiments as X
from . import fit as F
from . import logs as L
from .plots import plot_fits

KINDS = ("static", "flow", "rig")


# --- excite ------------------------------------------------------------------------------------------


def excite(
    experiment: str,
    config=None,
    plant_path=None,
    log_path=None,
    firmware_program=None,
    gen="generated",
    build_dir="build",
    controller="arc",
    duration=60.0,
    seed=1,
    json_path=None,
    progress=print,
) -> dict:
    """Run (simulate) one identification experiment and write its log; for ``rig`` optionally write the
    excitation as the firmware's reference program instead."""
    if experiment not in KINDS:
        raise InputError(f"--experiment: {experiment!r} is not one of {', '.join(KINDS)}")
    if experiment == "rig" and config is not None:
        raise InputError("--config: the rig experiment runs the generated controller; give --gen instead")
    if experiment == "rig":
        manifest = Path(gen) / "manifest.json"
        if not manifest.exists():
            raise InputError(f"--gen: {manifest} not found: run `pmpm-codegen generate --out {gen}` first")
        si = Manifest.load(gen).si
    else:
        si = resolve(config).si
    plant = load_plant_config(plant_path, si)
    rng = np.random.default_rng(seed)
    log_path = Path(log_path or f"{experiment}.csv")
    out: dict = {"experiment": experiment, "plant": plant.source, "seed": seed}
    comments = [f"pmpm-codegen excite --experiment {experiment}: simulated on {plant.source}, seed {seed}"]
    if experiment == "static":
        cols = X.static_test(si, plant, rng)
    elif experiment == "flow":
        cols = X.flow_test(si, plant, rng)
    else:
        ex = X.design_excitation(si, duration)
        Ts = si["control"]["sample_time"]
        Y = X.excitation_regressor(si, ex, 5e-3, 1e-3, Ts)
        names = [n for n, _, _ in F.idm.rig_params(si["derived"]["n_q"])]
        _keep, dropped, cond_all, cond, rank = F.identifiability(
            Y.reshape(-1, len(names)), names, list(F.RIG_PRIORITY), 1e3
        )
        out["excitation"] = ex.to_dict()
        out["regressor"] = {
            "rank": rank,
            "columns": len(names),
            "condition_number": cond_all,
            "condition_number_identifiable": cond,
            "unidentifiable": dropped,
        }
        progress(
            f"excitation: multisine, {len(ex.harmonics)} harmonics of {1 / ex.period:g} Hz up to "
            f"{ex.harmonics.max() / ex.period:g} Hz, peak "
            f"{np.degrees(np.abs(ex.reference(np.arange(0, ex.period, 1e-3))[0]).max(0)).round(2).tolist()} deg, "
            f"{duration:g} s"
        )
        progress(
            f"  regressor along the reference: rank {rank} of {len(names)}, condition {cond_all:.3g}; "
            f"without {', '.join(d['fixed'] for d in dropped) or 'nothing'}: {cond:.3g}"
        )
        for d in dropped:
            progress(f"  not separable: {d['combination']}")
        if firmware_program:
            path = write_firmware_program(si, ex, firmware_program)
            out["firmware_program"] = str(path)
            progress(f"wrote {path} (the firmware's reference program; build it into the firmware for the real rig)")
            if json_path:
                opt.write_atomic(json_path, json.dumps(out, indent=1) + "\n")
            return out
        cols, summary = X.rig_test(gen, build_dir, ex, plant, controller, seed)
        out["run"] = summary
        comments.append(f"controller {controller}, generated {gen}; excitation {json.dumps(ex.to_dict())}")
        progress(
            f"  ran on the simulated rig ({controller}): max tracking error "
            f"{summary['max_tracking_error_deg']:.3f} deg, "
            f"saturated duty {100 * summary['duty_saturated_fraction']:.1f} % of samples"
        )
    L.write(log_path, experiment, cols, comments)
    out["log"] = str(log_path)
    out["rows"] = len(next(iter(cols.values())))
    progress(f"wrote {log_path} ({out['rows']} rows)")
    if json_path:
        opt.write_atomic(json_path, json.dumps(out, indent=1) + "\n")
    return out


def write_firmware_program(si: dict, ex, path) -> Path:
    """The excitation as a C initialiser of the firmware's reference program (pmpm_traj_t, kind multisine)."""
    nq = si["derived"]["n_q"]
    H = len(ex.harmonics)
    if H > MULTISINE_MAX:
        raise InputError(f"the excitation has {H} sines; the firmware's multisine holds at most {MULTISINE_MAX}")
    pad = MULTISINE_MAX - H
    k = list(map(float, ex.harmonics)) + [0.0] * pad
    amp = ex.amplitude.tolist() + [[0.0] * nq] * pad
    ph = ex.phase.tolist() + [[0.0] * nq] * pad
    text = (
        "/* Identification excitation for the rig (written by `pmpm-codegen excite --experiment rig "
        "--firmware-program`):\n"
        f" * a multisine of {H} harmonics of 1/{ex.period:g} s with a {ex.fade:g} s fade-in, {ex.duration:g} s. "
        "Compile it instead of\n"
        f" * the generated program: -DPMPM_PROGRAM_FILE='\"{Path(path).name}\"' (firmware/main.c includes it; with "
        "CMake,\n"
        f""" * cmake --preset firmware -DPMPM_PROGRAM_FILE=<absolute path of this file>). */
#include "pmpm_trajectory.h"

static const pmpm_traj_t pmpm_program = {{
    .kind = PMPM_TRAJ_MULTISINE,
    .start = {{{c_list([0.0] * nq)}}},
    .period = {c_literal(ex.period)},
    .fade = {c_literal(ex.fade)},
    .n_sines = {H}u,
    .harmonic = {{{c_list(k)}}},
    .sine_amplitude = {{{', '.join('{' + c_list(a) + '}' for a in amp)}}},
    .sine_phase = {{{', '.join('{' + c_list(a) + '}' for a in ph)}}},
}};
"""
    )
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    opt.write_atomic(path, text)
    return path


# --- identify ----------------------------------------------------------------------------------------


def _workspace_lever(si: dict) -> np.ndarray:
    """max over the workspace of sum_i |J_p,ji| per task channel, m: a muscle force's largest torque."""
    grid = workspace_grid(si)  # (3, N)
    n = grid.shape[1]
    f = F.functions(si)["pmpm_kinematics"].map(n, "serial")
    Jp = np.asarray(f(grid)[1]).reshape(3, n, 3).transpose(1, 0, 2)  # (N, 3 muscles, 3 angles)
    nq = si["derived"]["n_q"]
    return np.abs(Jp[:, :, :nq]).sum(axis=1).max(axis=0)


def propose(si: dict, rig: F.Fit, margin: float) -> dict:
    """Projection bounds and disturbance bounds from the rig fit (a margin on top of the 95 % intervals).

    - bounds.joint_damping: the identified c_s (muscle viscous friction merged when not separable; a joint
      not determined keeps the base value) x (1 -+ margin);
    - robust.d_p_max (fast part of d_p): the friction and hysteresis that flip with the motion,
      (F_c + F_h) upper 95 % x max sum_i |J_p,ji| over the workspace x (1 + margin);
    - bounds.task_disturbance (d_pn): that friction torque, the arm's gravity over the workspace and the
      identified offset d_pn, x (1 + margin), symmetric about zero (the estimate starts at 0).
    """
    P = rig.parameters
    nq = si["derived"]["n_q"]

    def up(name):
        p = P[name]
        return p["value"] + (p["ci95"] or 0.0)

    cs = [
        P[f"c_s{j}"]["value"]
        if not P[f"c_s{j}"].get("fixed") and _determined(P[f"c_s{j}"])
        else si["platform"]["joint_damping"][j]
        for j in range(3)
    ]  # what the config will hold: its bounds must contain them
    lever = _workspace_lever(si)
    fric = (up("friction_coulomb") + up("hysteresis_force")) * lever
    th_max = np.radians(np.max(np.abs(np.array(si["derived"]["workspace"][:nq])), axis=1).max())
    grav = abs(up("gravity_moment")) * math.sin(th_max)
    offset = max(abs(P[f"d_pn{j}"]["value"]) + (P[f"d_pn{j}"]["ci95"] or 0.0) for j in range(nq))
    out = {
        "robust.d_p_max": [float((1 + margin) * f) for f in fric],
        "bounds.task_disturbance": [
            -float((1 + margin) * (fric.max() + grav + offset)),
            float((1 + margin) * (fric.max() + grav + offset)),
        ],
    }
    if cs:
        out["bounds.joint_damping"] = [float(max(0.01, (1 - margin) * min(cs))), float((1 + margin) * max(cs))]
    out["_why"] = {
        "lever_m": lever.tolist(),
        "friction_torque_N_m": fric.tolist(),
        "gravity_torque_N_m": grav,
        "offset_N_m": offset,
        "margin": margin,
    }
    return out


def _determined(p: dict) -> bool:
    """A rig value is written only when its 95 % interval is within half its magnitude."""
    return p.get("ci95") is not None and p["ci95"] <= 0.5 * abs(p["value"])


def identify(
    static=None,
    flow=None,
    rig=None,
    config=None,
    out=None,
    json_path=None,
    plot_path=None,
    margin=0.25,
    v_s=5e-3,
    delta_h=1e-3,
    progress=print,
) -> dict:
    """Fit what the logs allow, propose bounds, write the config (module docstring)."""
    if not (static or flow or rig):
        raise InputError("identify: give at least one log (--static, --flow or --rig)")
    if out is None:
        raise InputError("--out: the config file to write is required")
    base_path = Path(config) if config else default_config_path()
    base = load_config(base_path)
    si = resolve(cfg=base).si
    t0 = time.perf_counter()
    logs = {k: L.read(p, k) for k, p in (("static", static), ("flow", flow), ("rig", rig)) if p}
    t_read = time.perf_counter() - t0
    fits: dict[str, F.Fit] = {}
    timings = {"read_s": t_read}
    if "static" in logs:
        t = time.perf_counter()
        fits["static"] = F.fit_static(logs["static"], si)
        timings["static_s"] = time.perf_counter() - t
    if "flow" in logs:
        t = time.perf_counter()
        fits["flow"] = F.fit_flow(logs["flow"], si)
        timings["flow_s"] = time.perf_counter() - t
    if "rig" in logs:
        t = time.perf_counter()
        prm = [p["value"] for p in fits["static"].parameters.values()] if "static" in fits else None
        cov = np.array(fits["static"].extra["covariance"]) if "static" in fits else None
        fits["rig"] = F.fit_rig(logs["rig"], si, prm, v_s=v_s, delta_h=delta_h, force_cov=cov)
        timings["rig_s"] = time.perf_counter() - t

    # what goes into the config: (section, key, value, [parameter names], log)
    items = []
    written: dict[str, str] = {}
    if "static" in fits:
        P = fits["static"].parameters
        src = logs["static"].path
        items += [
            ("muscle", "force_a", P["force_a"]["value"], ["force_a"], src),
            ("muscle", "force_b", P["force_b"]["value"], ["force_b"], src),
            ("muscle", "force_k", P["force_k"]["value"], ["force_k"], src),
            (
                "muscle",
                "rubber_force",
                [P[f"rubber_c{j}"]["value"] for j in range(3)],
                [f"rubber_c{j}" for j in range(3)],
                src,
            ),
        ]
    if "flow" in fits:
        items.append(
            (
                "valve",
                "effective_area",
                fits["flow"].parameters["effective_area"]["value"],
                ["effective_area"],
                logs["flow"].path,
            )
        )
    proposal = None
    if "rig" in fits:
        P = fits["rig"].parameters
        src = logs["rig"].path
        pl = si["platform"]
        if _determined(P["inertia_scale"]):
            s = P["inertia_scale"]["value"]
            items += [
                ("platform", "inertia", [[s * x for x in row] for row in pl["inertia"]], ["inertia_scale"], src),
                ("platform", "unit_mass", s * pl["unit_mass"], ["inertia_scale"], src),
            ]
        cs = [
            P[f"c_s{j}"]["value"]
            if not P[f"c_s{j}"].get("fixed") and _determined(P[f"c_s{j}"])
            else pl["joint_damping"][j]
            for j in range(3)
        ]
        names = [f"c_s{j}" for j in range(3) if not P[f"c_s{j}"].get("fixed") and _determined(P[f"c_s{j}"])]
        if names:
            items.append(("platform", "joint_damping", cs, names, src))
        proposal = propose(si, fits["rig"], margin)
        for key, val in proposal.items():
            if not key.startswith("_"):
                sec, k = key.split(".")
                items.append((sec, k, val, [], src))

    def comment(section, key, old):
        item = next(i for i in items if i[0] == section and i[1] == key)
        names, src = item[3], item[4]
        was = f"; was: {old}" if old else ""
        if names:
            P = {k: v for f in fits.values() for k, v in f.parameters.items()}
            cis = ", ".join(f"{n} +-{P[n]['ci95']:.3g}" for n in names if P[n].get("ci95") is not None)
            return f"I: identified from {Path(src).name} by `pmpm-codegen identify` (95 % CI {cis}){was}"
        return f"I: proposed from the fit of {Path(src).name} by `pmpm-codegen identify` (margin {margin:g}){was}"

    text = base_path.read_text()
    header = (
        f"# Identified by `pmpm-codegen identify` from {', '.join(str(l.path) for l in logs.values())} on the base "
        f"config {base_path.name}.\n# Status I = identified from a log (the line says which and its 95 % interval).\n"
    )
    new_text = header + replace_values(text, [(s, k, v) for s, k, v, _, _ in items], comment)
    # the config must pass what generate checks, before anything is written
    try:
        resolve(cfg=load_config_text(new_text, str(out)))
    except ConfigError as e:
        raise InputError(f"identify: the identified config is rejected ({e}); nothing written") from None
    for s, k, _v, names, _src in items:
        for n in names:
            written[n] = f"{written[n]}, {s}.{k}" if n in written else f"{s}.{k}"
    report = {
        "parameters": {
            n: {**p, "log": logs[kind].path, "written": written.get(n)}
            for kind, f in fits.items()
            for n, p in f.parameters.items()
        },
        "residual_rms": {k: f.residual_rms for k, f in fits.items()},
        "residual_units": {"static": "N", "flow": "kg/s", "rig": "N m"},
        "condition_number": {k: f.condition_number for k, f in fits.items()},
        "unidentifiable": [{**d, "log": logs[k].path} for k, f in fits.items() for d in f.unidentifiable],
        "proposed_bounds": {k: v for k, v in (proposal or {}).items() if not k.startswith("_")},
        "proposal_basis": (proposal or {}).get("_why"),
        "fits": {
            k: {kk: vv for kk, vv in f.to_dict().items() if kk not in ("parameters", "_data")} for k, f in fits.items()
        },
        "config": str(out),
        "base_config": str(base_path),
        "timings_s": timings,
    }
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    opt.write_atomic(out, new_text)
    _say_report(report, fits, progress)
    progress(f"wrote {out}")
    if json_path:
        opt.write_atomic(json_path, json.dumps(report, indent=1, default=_json_default) + "\n")
        progress(f"wrote {json_path}")
    if plot_path:
        plot_fits(fits, plot_path)
        progress(f"wrote {plot_path}")
    return report


def _json_default(o):
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    if isinstance(o, float) and not math.isfinite(o):
        return None
    raise TypeError(type(o))


def _say_report(report: dict, fits: dict, progress) -> None:
    for kind, f in fits.items():
        unit = report["residual_units"][kind]
        progress(f"{kind}: {f.n} samples, residual RMS {f.residual_rms:.4g} {unit}, condition {f.condition_number:.3g}")
        for n, p in f.parameters.items():
            ci = (
                "fixed (not separable)"
                if p.get("fixed")
                else (f"+- {p['ci95']:.3g}" if p.get("ci95") is not None else "")
            )
            dest = report["parameters"][n]["written"]
            progress(f"  {n:18s} {p['value']:12.5g} {ci:22s} {p['unit']:10s} {'-> ' + dest if dest else ''}")
        for d in f.unidentifiable:
            progress(f"  not separable: {d['combination']}; {d['fixed']} fixed to {d.get('fixed_to')}")
    for k, v in report["proposed_bounds"].items():
        progress(f"  proposed {k} = {np.round(v, 4).tolist()}")
