"""The identification round trip, measured: logs simulated on the truth plant -> identify -> the
truth against the intervals -> generate -> the ARC on the truth plant with the identified config
against the default one. ``python -m pmpm_codegen.ident.roundtrip --json F --markdown F.md`` writes
docs/ident/roundtrip.json and docs/identification.md; tests/test_ident.py asserts on the same function.

Two truths for the rig parameters:
- the plant's own numbers (configs/plant.toml), where a parameter has one;
- the model class's: the same rig fit on a noise-free run (no sensor noise, offsets or quantisation)
  with the plant's true force map. Where the class cannot hold the plant (muscle viscous friction
  merges into c_s, inertia and unit mass scale together, Coriolis and yaw are not in Eq. 1, the
  sampling is PWM-synchronous) this is what a perfect log would give; the intervals are checked
  against it, and the gap between the two truths is reported.
"""

from __future__ import annotations

import json
import tempfile
import time
from pathlib import Path

from .. import resources
from ..build import build, ensure_built
from ..manifest import Manifest
from ..model import identification as idm
from ..options import write_atomic
from ..pipeline import generate
from ..sim.experiments import run_one
from ..sim.plant_config import load_plant_config
from ..sim.runner import Simulator
from . import experiments as X
from . import fit as F
from . import logs as L
from .workflow import excite, identify

#: the rig parameters a log from `excite --experiment rig` determines (the others are named unidentifiable
#: or not determined: c_s2 acts on yaw only, friction_viscous is collinear with c_s, d_pn is not a plant value)
RIG_CHECKED = ("inertia_scale", "c_s0", "c_s1", "friction_coulomb", "hysteresis_force", "gravity_moment")


def truth_force(si: dict, plant) -> list[float]:
    m, t = si["muscle"], plant.truth
    return [
        t["force_scale"] * m["force_a"],
        t["force_scale"] * m["force_b"],
        m["force_k"],
        *[t["rubber_scale"] * c for c in m["rubber_force"]],
    ]


def plant_truth(si: dict, plant) -> dict:
    """The plant's own value of each identified parameter that has one."""
    t = plant.truth
    out = dict(zip([n for n, _, _ in idm.FORCE_PARAMS], truth_force(si, plant)))
    out["effective_area"] = t["area_scale"] * si["valve"]["effective_area"]
    out.update(
        {
            "c_s0": t["joint_damping"][0],
            "c_s1": t["joint_damping"][1],
            "c_s2": t["joint_damping"][2],
            "friction_coulomb": t["friction_coulomb"],
            "friction_viscous": t["friction_viscous"],
            "hysteresis_force": t["hysteresis_force"],
            "gravity_moment": t["gravity_moment"],
            "inertia_scale": t["inertia_scale"],
            "unit_mass_scale": t["unit_mass_scale"],
        }
    )
    return out


def arc_cost(gen, build_dir, plant_path=None) -> dict:
    """Step + sine L2[e] over roll and pitch of the ARC on the truth plant (the campaign's cost)."""
    sim = Simulator(gen, build_dir)
    plant = load_plant_config(plant_path, sim.si)
    out = {}
    for sc in ("step", "sine"):
        m = run_one(sim, sc, "arc", plant)[0]["metrics"]
        out[sc] = {"roll_L2_deg": m["roll"]["L2_deg"], "pitch_L2_deg": m["pitch"]["L2_deg"], "c_u": m["effort"]["c_u"]}
    out["cost"] = sum(v["roll_L2_deg"] + v["pitch_L2_deg"] for v in out.values())
    return out


def round_trip(
    gen, build_dir, work: Path, seed: int = 3, duration: float = 60.0, plant_path=None, progress=print
) -> dict:
    quiet = lambda m: None  # noqa: E731
    work = Path(work)
    si = Manifest.load(gen).si
    plant = load_plant_config(plant_path, si)
    t0 = time.perf_counter()
    logs = {}
    for kind in ("static", "flow", "rig"):
        logs[kind] = work / f"{kind}.csv"
        excite(
            kind,
            plant_path=plant_path,
            log_path=logs[kind],
            gen=gen,
            build_dir=build_dir,
            duration=duration,
            seed=seed,
            progress=quiet,
        )
    progress(f"round trip: logs simulated ({time.perf_counter() - t0:.1f} s)")
    out = work / "identified.toml"
    rep = identify(
        logs["static"],
        logs["flow"],
        logs["rig"],
        None,
        out,
        work / "identify.json",
        work / "identify.png",
        progress=quiet,
    )
    P = rep["parameters"]
    clean = plant.with_sensors(
        angle_resolution_deg=0.0,
        angle_noise_deg=0.0,
        pressure_resolution=0.0,
        pressure_noise=0.0,
        angle_offset_deg=[0.0, 0.0],
        pressure_offset=[0.0, 0.0, 0.0],
    )
    cols, _ = X.rig_test(gen, build_dir, X.design_excitation(si, duration), clean, seed=seed)
    klass = F.fit_rig(L.Log("rig", "noise-free run", cols, []), si, truth_force(si, plant)).parameters
    own = plant_truth(si, plant)
    rows = []
    for name, p in P.items():
        if p.get("fixed") or p.get("ci95") is None:
            continue
        rig = name in klass
        ref = klass[name]["value"] if rig else own.get(name)
        if ref is None:
            continue
        checked = (not rig) or name in RIG_CHECKED
        why = (
            None
            if checked
            else (
                "not a plant value"
                if name.startswith("d_pn") or name == "sample_alignment"
                else "not determined by this log (interval wider than the value)"
            )
        )
        rows.append(
            {
                "why_not_checked": why,
                "name": name,
                "value": p["value"],
                "ci95": p["ci95"],
                "unit": p["unit"],
                "truth": ref,
                "truth_kind": "model class (noise-free fit)" if rig else "plant",
                "plant_value": own.get(name),
                "within_ci95": abs(p["value"] - ref) <= p["ci95"],
                "sigmas": abs(p["value"] - ref) / (p["ci95"] / F.Z95),
                "checked": checked,
            }
        )
    progress(
        f"round trip: identified; {sum(r['within_ci95'] for r in rows if r['checked'])} of "
        f"{sum(r['checked'] for r in rows)} checked parameters within their 95 % interval"
    )
    gen2, b2 = work / "generated", work / "build"
    generate(out, gen2)
    build(gen2, b2, run_tests=False, progress=quiet)
    default, identified = arc_cost(gen, build_dir, plant_path), arc_cost(gen2, b2, plant_path)
    progress(
        f"round trip: ARC step + sine L2[e] on the truth plant: default config {default['cost']:.4f} deg, "
        f"identified {identified['cost']:.4f} deg"
    )
    return {
        "seed": seed,
        "duration_s": duration,
        "parameters": rows,
        "identify": rep,
        "arc_cost": {
            "default_config": default,
            "identified_config": identified,
            "ratio": identified["cost"] / default["cost"],
        },
        "wall_s": time.perf_counter() - t0,
    }


def speed(gen, build_dir, work: Path, minutes: float = 10.0, seed: int = 5) -> dict:
    """Wall time of `identify --rig` on a rig log of ``minutes`` at the controller's rate (read + fit)."""
    quiet = lambda m: None  # noqa: E731
    log = work / "long_rig.csv"
    t0 = time.perf_counter()
    excite("rig", log_path=log, gen=gen, build_dir=build_dir, duration=60.0 * minutes, seed=seed, progress=quiet)
    sim_s = time.perf_counter() - t0
    F.functions(Manifest.load(gen).si)  # built once per process, not timed
    t1 = time.perf_counter()
    rep = identify(rig=log, out=work / "long.toml", progress=quiet)
    return {
        "log_minutes": minutes,
        "samples": rep["fits"]["rig"]["samples"],
        "identify_wall_s": time.perf_counter() - t1,
        "timings_s": rep["timings_s"],
        "simulate_wall_s": sim_s,
    }


def sources(gen, plant_path=None) -> dict:
    """What the figures depend on: the generated config and the plant file (tests/test_ident.py checks them)."""
    import hashlib

    plant = Path(plant_path) if plant_path else resources.path("configs") / "plant.toml"
    return {
        "generated_config_sha256": Manifest.load(gen).config_sha256,
        "plant_sha256": hashlib.sha256(plant.read_bytes()).hexdigest(),
    }


def markdown(r: dict) -> str:
    """docs/identification.md from the round trip's JSON."""
    rep = r["identify"]
    L = [
        "# Identification: the round trip on the simulated rig\n",
        "Generated by `python -m pmpm_codegen.ident.roundtrip --json docs/ident/roundtrip.json --markdown "
        "docs/identification.md --plot docs/img/identify.png` from the default generated controller and "
        f"configs/plant.toml (seed {r['seed']}, rig excitation {r['duration_s']:g} s). Logs simulated on the truth "
        "plant "
        "with its sensor noise, quantisation and offsets -> `pmpm-codegen identify` -> the values against the truth -> "
        "`generate` from the identified config -> the ARC on the truth plant.\n",
        "## Parameters\n",
        "Truth: the plant's own value for the force map and the valve; for the rig parameters the model class's, i.e. "
        "the same fit on a noise-free run with the true force map (pmpm_codegen/ident/roundtrip.py). The plant's own "
        "value "
        "is given beside it; the gap is what Eq. 1 with friction, hysteresis and gravity cannot hold (muscle viscous "
        "friction merges into c_s; inertia and unit mass scale together; no Coriolis, no yaw).\n",
        "| parameter | identified | 95 % interval | truth | kind | plant's own | within | sigmas |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for x in r["parameters"]:
        own = "" if x["plant_value"] is None else f"{x['plant_value']:.5g}"
        mark = ("yes" if x["within_ci95"] else "**no**") if x["checked"] else f"({x['why_not_checked']})"
        L.append(
            f"| {x['name']} | {x['value']:.5g} {x['unit']} | +-{x['ci95']:.3g} | {x['truth']:.5g} | {x['truth_kind']} "
            "| "
            f"{own} | {mark} | {x['sigmas']:.2f} |"
        )
    unid = rep["unidentifiable"]
    L += [
        "",
        "Not separable from these logs (named by the fit, fixed, not fitted): "
        + ("; ".join(f"{u['combination']} -> {u['fixed']} fixed to {u.get('fixed_to')}" for u in unid) or "none")
        + ".",
        "",
    ]
    st = rep["fits"]["static"]
    L += ["## Fits\n", "| log | samples | residual RMS | condition number |", "|---|---|---|---|"]
    for k, f in rep["fits"].items():
        L.append(
            f"| {k} | {f['samples']} | {rep['residual_rms'][k]:.4g} {rep['residual_units'][k]} | "
            f"{f['condition_number']:.3g} |"
        )
    L += [
        "",
        f"Static force map: residual {100 * st['residual_rms_of_range']:.2f} % RMS of the force range "
        f"({st['force_range_N'][0]:.0f} - {st['force_range_N'][1]:.0f} N; aim <= 2 %). Its coefficients are strongly "
        f"correlated (largest correlation {st['correlation_max']:.3f}): a, b and k are wide one by one while the map "
        "is tight; "
        "the rig fit carries their covariance into its intervals. Rig intervals: Newey-West (filtered residuals are "
        "correlated), plus the pressure transducers' offsets (+-500 Pa) and the force map, in quadrature.",
        "",
    ]
    pb = rep["proposed_bounds"]
    L += ["## Proposed bounds\n", "| config key | proposed |", "|---|---|"]
    for k, v in pb.items():
        L.append(f"| {k} | {', '.join(f'{x:.4g}' for x in v)} |")
    a = r["arc_cost"]
    L += [
        "",
        "## The ARC with the identified config\n",
        "Step + sine L2[e] over roll and pitch on the truth plant (the campaign's cost), the same design values:\n",
        "| config | step roll | step pitch | sine roll | sine pitch | cost | c[u] sine |",
        "|---|---|---|---|---|---|---|",
    ]
    for name, key in (("default", "default_config"), ("identified", "identified_config")):
        c = a[key]
        L.append(
            f"| {name} | {c['step']['roll_L2_deg']:.4f} | {c['step']['pitch_L2_deg']:.4f} | "
            f"{c['sine']['roll_L2_deg']:.4f} | "
            f"{c['sine']['pitch_L2_deg']:.4f} | {c['cost']:.4f} | {c['sine']['c_u']:.3f} |"
        )
    L += ["", f"Identified / default: {a['ratio']:.3f}.", ""]
    if "speed" in r:
        sp = r["speed"]
        L += [
            "## Speed\n",
            f"`identify --rig` on {sp['log_minutes']:g} minutes of 200 Hz log ({sp['samples']} samples used): "
            f"{sp['identify_wall_s']:.2f} s wall (read {sp['timings_s']['read_s']:.2f} s, fit "
            f"{sp['timings_s']['rig_s']:.2f} s; "
            "aim <= 10 s), on the machine of this run.",
            "",
        ]
    return "\n".join(L) + "\n"


def measure(
    gen,
    build_dir,
    seed: int = 3,
    duration: float = 60.0,
    speed_minutes: float = 10.0,
    json_path=None,
    markdown_path=None,
    plot_path=None,
    progress=print,
) -> dict:
    """The round trip (`round_trip`) and, unless ``speed_minutes`` is 0, the speed of `identify` on that many
    minutes of rig log (`speed`), with the sources; written as JSON (docs/ident/roundtrip.json), as the page
    (docs/identification.md) and the fit plot (docs/img/identify.png) where asked (``pmpm-codegen roundtrip``)."""
    import shutil

    ensure_built(Path(gen), Path(build_dir), progress)
    with tempfile.TemporaryDirectory() as tmp:
        r = round_trip(gen, build_dir, Path(tmp), seed=seed, duration=duration, progress=progress)
        if speed_minutes > 0:
            r["speed"] = speed(gen, build_dir, Path(tmp), minutes=speed_minutes)
            progress(f"speed: {speed_minutes:g} min of rig log identified in {r['speed']['identify_wall_s']:.2f} s")
        if plot_path:
            Path(plot_path).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy(Path(tmp) / "identify.png", plot_path)
    r["sources"] = sources(gen)
    if markdown_path:
        write_atomic(markdown_path, markdown(r))
        progress(f"wrote {markdown_path}")
    if json_path:
        Path(json_path).parent.mkdir(parents=True, exist_ok=True)
        write_atomic(
            json_path, json.dumps(r, indent=1, default=lambda o: o.item() if hasattr(o, "item") else None) + "\n"
        )
        progress(f"wrote {json_path}")
    return r


def passed(r: dict) -> bool:
    """Every checked parameter within its 95 % interval, and the ARC no worse with the identified config."""
    return all(x["within_ci95"] for x in r["parameters"] if x["checked"]) and r["arc_cost"]["ratio"] <= 1.0


if __name__ == "__main__":  # pragma: no cover
    import importlib
    import sys

    # `python -m pmpm_codegen.ident.roundtrip ARGS` runs `pmpm-codegen roundtrip ARGS` (one parser).
    # The CLI is imported by name: no layer below the CLI imports it (tests/test_package.py); run with -m,
    # this file is __main__, so the CLI's own import of pmpm_codegen.ident.roundtrip is a second module, no circle.
    sys.exit(importlib.import_module("pmpm_codegen.cli").main(["roundtrip", *sys.argv[1:]]))
