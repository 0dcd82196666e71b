"""Regenerate docs/results.md and its plots: every scenario x controller, the paper's table, Monte Carlo,
the fair design campaign and the robustness matrix.

    python -m pmpm_codegen.sim.report [--gen generated] [--build-dir build] [--n 50] [--out docs]
    python -m pmpm_codegen.sim.report --render-only [--out docs]   # results.md from the JSON, no runs
    (the same as `pmpm-codegen report ...`; the options: pmpm_codegen/commands/report.py)

Each law runs with its design from the campaign (docs/campaign/tune_<law>.json, written by
`pmpm-codegen tune --json`) when there is one, else with the generated default; the robustness matrix
is read from docs/campaign/robustness.json (`pmpm-codegen robustness --json`), the fault campaign from
docs/faults.json (`pmpm-codegen faults --json`). docs/results.json records the sha256 of
configs/default.toml and configs/plant.toml it was made from (a test compares). ``--render-only``
(`rerender`) writes results.md again from docs/results.json and the other JSON without running anything:
after a new fault campaign, say.
"""

from __future__ import annotations

import json
import platform as host
from pathlib import Path

from ..build import ensure_built
from ..config import DESIGN_SECTIONS, sources  # noqa: F401  (where the campaign's files and tests read them)
from ..manifest import Manifest
from .designs import from_result
from .experiments import montecarlo, run_one
from .plant_config import load_plant_config
from .plots import plot_run
from .report_sections import (
    CONTROLLERS,
    PAPER,
    _fmt,
    analysis,
    campaign_section,
    envelope_faults_section,
    envelope_section,
    faults_section,
    sensitivity_section,
)
from .runner import Simulator
from .scenarios import NAMES


def load_campaign(out: Path, si) -> tuple[dict, dict, dict | None]:
    """The tuned designs ({law: Candidate}), the tune summaries and the robustness matrix, where present."""
    folder = out / "campaign"
    cands, tunes = {}, {}
    for f in sorted(folder.glob("tune_*.json")):
        t = json.loads(f.read_text())
        t.pop("history", None)
        name = f.stem[len("tune_") :]
        tunes[name] = t
        if name in CONTROLLERS:
            cands[name] = from_result(t)
    rob = folder / "robustness.json"
    sens = folder / "sensitivity.json"
    return (
        cands,
        tunes,
        (json.loads(rob.read_text()) if rob.exists() else None),
        (json.loads(sens.read_text()) if sens.exists() else None),
    )


def build_report(gen, build_dir, out: Path, n_mc: int, progress=print) -> dict:
    gen, build_dir, out = Path(gen), Path(build_dir), Path(out)
    ensure_built(gen, build_dir, progress)
    sim = Simulator(gen, build_dir)
    plant = load_plant_config(si=sim.si)
    cands, tunes, rob, sens = load_campaign(out, sim.si)
    img = out / "img"
    img.mkdir(parents=True, exist_ok=True)
    runs = {}
    for s in NAMES:
        for c in CONTROLLERS:
            kw = {"design": cands[c].design, "pid_gains": cands[c].pid_gains} if c in cands else {}
            res, log = run_one(sim, s, c, plant, **kw)
            runs[(s, c)] = res
            plot_run(log, res["metrics"], f"{s} / {c.upper()}: {res['description']}", img / f"{s}_{c}.png")
            progress(f"{s:12s} {c}: {json.dumps({ax: res['metrics'][ax] for ax in ('roll', 'pitch')})}")
    mc = montecarlo(
        gen, build_dir, n_mc, ("step", "sine"), CONTROLLERS, seed=1, progress=lambda m: None, candidates=cands
    )
    text = render(
        sim.si, plant, runs, mc, tunes, rob, sens, load_faults(out), load_sweep(out), load_envelope_faults(out)
    )
    (out / "results.md").write_text(text)
    src = sources()
    src["generated_config_sha256"] = Manifest.load(gen).config_sha256
    (out / "results.json").write_text(
        json.dumps(
            {
                "sources": src,
                "designs": {law: t["best"] for law, t in tunes.items()},
                "runs": {f"{s}/{c}": r for (s, c), r in runs.items()},
                "montecarlo": mc,
            },
            indent=1,
        )
        + "\n"
    )
    progress(f"wrote {out / 'results.md'}")
    return {"runs": runs, "montecarlo": mc}


def load_sweep(out: Path) -> dict | None:
    """The sine sweep (docs/sweep.json, `pmpm-codegen sweep --json`), where present."""
    p = Path(out) / "sweep.json"
    return json.loads(p.read_text()) if p.exists() else None


def load_faults(out: Path) -> dict | None:
    """The fault campaign (docs/faults.json, `pmpm-codegen faults --json`), where present."""
    p = Path(out) / "faults.json"
    return json.loads(p.read_text()) if p.exists() else None


#: the fault campaign on the envelope's fast references, without and with the supply shut-off valve
ENVELOPE_FAULTS = {
    "no shut-off valve": "faults_envelope.json",
    "with the shut-off valve": "faults_envelope_shutoff.json",
}


def load_envelope_faults(out: Path) -> dict:
    """{label: JSON} of ENVELOPE_FAULTS' files present in ``out``."""
    return {k: json.loads((Path(out) / f).read_text()) for k, f in ENVELOPE_FAULTS.items() if (Path(out) / f).exists()}


def rerender(gen, out: Path) -> Path:
    """results.md again from docs/results.json (the runs and the Monte Carlo as they were measured), the
    campaign's JSON and docs/faults.json: nothing is simulated, so the sources recorded in results.json
    (and the freshness test's comparison) stay as they are."""
    gen, out = Path(gen), Path(out)
    res = json.loads((out / "results.json").read_text())
    si = Manifest.load(gen).si
    plant = load_plant_config(si=si)
    _, tunes, rob, sens = load_campaign(out, si)
    runs = {tuple(k.split("/")): v for k, v in res["runs"].items()}
    (out / "results.md").write_text(
        render(
            si,
            plant,
            runs,
            res["montecarlo"],
            tunes,
            rob,
            sens,
            load_faults(out),
            load_sweep(out),
            load_envelope_faults(out),
        )
    )
    return out / "results.md"


def render(si, plant, runs, mc, tunes=None, rob=None, sens=None, faults=None, sweep=None, envelope_faults=None) -> str:
    L = []
    L.append("# Results: ARC, DRC and PID on the simulated rig, beside the paper\n")
    L.append("Generated by `python -m pmpm_codegen.sim.report` (do not edit by hand). Every run has the generated C")
    L.append("controller in the loop (double build) on the generated C plant of `configs/plant.toml`, which is")
    L.append("deliberately not the controller's model: Coriolis and gravity, passive yaw, muscle Coulomb and viscous")
    L.append(
        "friction with a Dahl force hysteresis, force-model errors, charging/venting exponents, true dead volume and"
    )
    L.append("valve area, supply droop under flow, PWM applied pulse by pulse with a 0.2 ms minimum pulse, valve dead")
    L.append("time and spool lag, quantised, noisy and offset sensors, yaw not measured, and a one-sample computation")
    L.append("delay. Each law runs with its design from the fair campaign (below) where one exists. Errors are on the")
    L.append("true posture, in degrees; the 2 s pre-roll at home is")
    L.append(
        f"not scored. Sample time {si['control']['sample_time'] * 1e3:g} ms, PWM {si['valve']['pwm_frequency']:g} Hz. "
        f"Machine: {host.machine()}, Python {host.python_version()}.\n"
    )
    L.append("## Against the paper's experimental table\n")
    L.append("| test | index | axis | paper | ARC | DRC | PID | sensor floor |")
    L.append("|---|---|---|---|---|---|---|---|")
    for (s, idx), vals in PAPER.items():
        for j, ax in enumerate(("roll", "pitch")):
            row = [runs[(s, c)]["metrics"][ax][idx] for c in CONTROLLERS]
            ok = "" if row[0] <= vals[j] else " (above)"
            floor = _fmt(runs[(s, "arc")]["metrics"]["measured"][ax]["eF_sensor_deg"]) if idx == "eF_deg" else "-"
            L.append(
                f"| {s} | {idx.replace('_deg', '')} | {ax} | {vals[j]:.4f} | {_fmt(row[0])}{ok} | {_fmt(row[1])} | "
                f"{_fmt(row[2])} | {floor} |"
            )
    L.append("")
    L.append(
        "Sensor floor: the sensor chain's own error over e_F's window (the last 2 s), max |y - theta| of the ARC's run:"
        " what a law that held the reading exactly on the reference would leave in e_F on the true posture.\n"
    )
    for s in NAMES:
        L.append(f"## {s}: {runs[(s, 'arc')]['description']}\n")
        L.append(
            "| controller | roll L2 | roll e_M | roll e_F | pitch L2 | pitch e_M | pitch e_F | L2[u] | c[u] | yaw max "
            "| p min-max (bar) | eps min-max | switchings |" + (" recovery (s) |" if s == "dither" else "")
        )
        L.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|" + ("---|" if s == "dither" else ""))
        for c in CONTROLLERS:
            m = runs[(s, c)]["metrics"]
            cells = [_fmt(m[ax][k]) for ax in ("roll", "pitch") for k in ("L2_deg", "eM_deg", "eF_deg")]
            extra = (f" {m['recovery_s']:.2f} |" if m["recovered"] else " not recovered |") if s == "dither" else ""
            L.append(
                f"| {c.upper()} | "
                + " | ".join(cells)
                + f" | {m['effort']['L2_u']:.3f} | {m['effort']['c_u']:.2f} | {m['yaw_excursion_deg']:.3f}"
                f" | {m['pressure_bar']['min']:.2f}-{m['pressure_bar']['max']:.2f} | "
                f"{m['contraction']['min']:.3f}-{m['contraction']['max']:.3f}"
                f" | {m['valve_switchings']} |" + extra
            )
        L.append("")
        for c in CONTROLLERS:
            L.append(f"![{s} {c}](img/{s}_{c}.png)")
        L.append("")
    L.append(f"## Monte Carlo: {mc['n']} draws of the true parameters\n")
    L.append("Uniform draws from the `[montecarlo]` ranges of `configs/plant.toml` (c_s inside the projection bounds),")
    L.append(
        f"seed {mc['seed']}, on {mc['workers']} cores in {mc['wall_s']:.0f} s. 95th percentiles beside the paper:\n"
    )
    L.append(
        "| test | index | axis | paper | ARC p50 | ARC p95 | DRC p95 | PID p50 | PID p95 | sensor floor p50 / p95 |"
    )
    L.append("|---|---|---|---|---|---|---|---|---|---|")
    P = mc["percentiles"]
    for (s, idx), vals in PAPER.items():
        for j, ax in enumerate(("roll", "pitch")):
            k = f"{ax}.{idx}"
            a, d, p = P[f"{s}/arc"][k], P[f"{s}/drc"][k], P[f"{s}/pid"][k]
            flag = "" if a["p95"] <= vals[j] else " (above)"
            f = P[f"{s}/arc"].get(f"measured.{ax}.eF_sensor_deg") if idx == "eF_deg" else None
            floor = f"{_fmt(f['p50'])} / {_fmt(f['p95'])}" if f else "-"
            L.append(
                f"| {s} | {idx.replace('_deg', '')} | {ax} | {vals[j]:.4f} | {_fmt(a['p50'])} | "
                f"{_fmt(a['p95'])}{flag} | {_fmt(d['p95'])} | {_fmt(p['p50'])} | {_fmt(p['p95'])} | {floor} |"
            )
    L.append("")
    L += envelope_section(sweep)
    L += campaign_section(tunes or {}, rob)
    L += sensitivity_section(sens)
    L += faults_section(faults)
    L += envelope_faults_section(envelope_faults or {})
    L += analysis(si, runs, mc, tunes or {}, rob, sens, sweep)
    return "\n".join(L) + "\n"


if __name__ == "__main__":  # pragma: no cover
    import importlib
    import sys

    # `python -m pmpm_codegen.sim.report ARGS` runs `pmpm-codegen report ARGS` (one parser).
    # The CLI is imported by name: no layer below the CLI imports it (tests/test_package.py); run with -m,
    # this file is __main__, so the CLI's own import of pmpm_codegen.sim.report is a second module, no circle.
    sys.exit(importlib.import_module("pmpm_codegen.cli").main(["report", *sys.argv[1:]]))
