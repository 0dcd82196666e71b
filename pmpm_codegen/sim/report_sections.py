"""The sections of docs/results.md that read the campaigns' JSON: the paper's indexes (``PAPER``), the design
campaign and robustness matrix, the envelope sweep, the sensitivity, the fault campaign and the analysis."""

from __future__ import annotations

from ..design import coupling_weights, transient_bound
from .campaign import E_MAX_DEG, HELD_OUT, TRAJECTORIES, _cost_of
from .faults import REARM_AFTER_S

#: the paper's experimental indexes (Sec. 4; ../shared/rig-data.md), deg
PAPER = {
    ("step", "eF_deg"): (0.0195, 0.0232),
    ("step", "eM_deg"): (0.2694, 0.4685),
    ("sine", "L2_deg"): (0.1299, 0.1012),
    ("sine", "eM_deg"): (0.3688, 0.3033),
}
CONTROLLERS = ("arc", "drc", "pid")
_YES_NO = {None: "-", True: "yes", False: "no"}  # a run's recovered (None: a fault that does not clear)


def _fmt(x: float) -> str:
    return f"{x:.4f}" if x < 10 else f"{x:.1f}"


def faults_section(f: dict | None) -> list[str]:
    """The fault campaign's table (docs/faults.json)."""
    if not f:
        return []
    mc = f.get("monte_carlo") or {}
    runs = f["runs"]
    L = [f"## Faults: every fault x onset x law ({len(runs)} runs)\n"]
    L.append(
        f"From docs/faults.json (`pmpm-codegen faults --json`): {f['what']}; each fault lasts "
        f"{f['duration_s']:g} s from its onset; the generated C controller (fault detection and hold) on the "
        "generated C plant. Safe: the true posture inside the workspace + 0.5 deg, its peak rate within "
        "limits.reference_rate_max, the pressures within [0, supply]; excursion: the largest |true posture - "
        "fault-free reference| after the onset; recovered: back within 0.1 deg of the fault-free run's error "
        "over the last second, no fault bit. Why each unsafe run is unsafe: docs/design-notes.md, 'Fault "
        "detection and the safe reaction'.\n"
    )
    latched = f.get("hold_latched", 0) + f.get("supply_latched", 0)
    L.append(
        f"**{f['unsafe']} of {len(runs)} runs unsafe**, {f['undetected']} undetected, {f['not_recovered']} not "
        f"recovered"
        + (
            f" ({latched} of them latched until the operator's re-arm; {f['recovered_after_rearm']} recovered once "
            f"re-armed {REARM_AFTER_S:g} s after the fault cleared, or when it latched if later)"
            if latched
            else ""
        )
        + f"; false alarms {f['false_alarms']}"
        + (
            f" (fault-free: {mc['false_alarms']} of {mc['runs']} runs over the envelope's "
            f"{len(mc.get('trajectories', ['step', 'sine']))} trajectories on {mc['draws']} Monte Carlo draws"
            + (f" and {len(mc['stressors'])} stressors" if mc.get("stressors") else "")
            + ")"
            if mc
            else ""
        )
        + (
            f"; sensor faults detected within {f['sensor_detect_s_max']:.3f} s"
            if f.get("sensor_detect_s_max") is not None
            else ""
        )
        + ".\n"
    )
    L.append(
        "| fault | law | onset s | detected after s | hold s | max excursion deg | peak rate rad/s | safe | recovered |"
    )
    L.append("|---|---|---|---|---|---|---|---|---|")
    for r in runs:
        det = f"{r['detect_s']:.3f}" if r["detected"] else "not detected"
        rec = _YES_NO[r["recovered"]]
        if r.get("hold_latched") or r.get("supply_latched"):  # latched until the operator's re-arm, by design
            rec = "latched; re-armed: " + _YES_NO[r["recovered_after_rearm"]]
        L.append(
            f"| {r['fault']} | {r['law']} | {r['onset_s']:g} | {det} | {r['hold_s']:.2f} | "
            f"{r['max_excursion_deg']:.2f} | {r['max_rate_rad_s']:.2f} | {'yes' if r['safe'] else '**no**'} | {rec} |"
        )
    L.append("")
    return L


def envelope_faults_section(campaigns: dict) -> list[str]:
    """The fault campaign on the envelope's fast references (docs/faults_envelope.json, and with the supply shut-off
    valve docs/faults_envelope_shutoff.json; ``campaigns``: {label: its JSON}): unsafe runs per trajectory and law."""
    if not campaigns:
        return []
    first = next(iter(campaigns.values()))
    trajectories, laws = first["trajectories"], first["laws"]
    n = {tr: sum(1 for r in first["runs"] if r["trajectory"] == tr and r["law"] == laws[0]) for tr in trajectories}
    L = [f"## Faults in fast motion ({len(first['runs'])} runs a config)\n"]
    L.append(
        "From docs/faults_envelope.json"
        + (" and docs/faults_envelope_shutoff.json" if len(campaigns) > 1 else "")
        + " (`pmpm-codegen faults --trajectories sine@0.5,sine@1,sine@2,fast-step --draws 0`): every fault at four "
        "onsets of each of the envelope's fast references (a sine's four quarter phases, the step's start, fastest "
        "instant, end and settled), the same criterion of safe as above. Unsafe runs per trajectory and law, "
        + " / ".join(campaigns)
        + "; why, and what is left: docs/design-notes.md, 'Faults over the working envelope' and 'A fault that comes "
        "back latches the hold'.\n"
    )
    L.append("| trajectory | runs a law | " + " | ".join(law.upper() for law in laws) + " |")
    L.append("|---|---|" + "---|" * len(laws))

    def unsafe(doc, tr, law):
        return sum(not r["safe"] for r in doc["runs"] if (tr is None or r["trajectory"] == tr) and r["law"] == law)

    for tr in [*trajectories, None]:
        cells = [" / ".join(str(unsafe(doc, tr, law)) for doc in campaigns.values()) for law in laws]
        name, runs = ("**all**", sum(n.values())) if tr is None else (tr, n[tr])
        L.append(f"| {name} | {runs} | " + " | ".join(cells) + " |")
    L.append("")
    return L


def _sum_l2(row: dict, s: str) -> float:
    """L2[e] of trajectory ``s`` summed over roll and pitch, deg."""
    return sum(row[s][ax]["L2_deg"] for ax in ("roll", "pitch"))


def _cost(row: dict) -> float:
    """The campaign's cost of one plant's runs: the geometric mean over the cost's trajectories (campaign._cost_of)."""

    return _cost_of(row, 2)


def campaign_section(tunes: dict, rob: dict | None) -> list[str]:
    """The fair campaign's outcome per law and the robustness matrix, from their JSON."""

    if not tunes:
        return []
    t0 = next(iter(tunes.values()))
    traj = t0.get("trajectories", list(TRAJECTORIES))
    L = [
        "## The fair design campaign, over the working envelope\n",
        "`pmpm-codegen tune --controller LAW --budget 300 --seed S --max-cu 0.5 --json docs/campaign/tune_LAW.json` "
        "for",
        "every law: CMA-ES over the law's design variables in a normalised log box, starting from the law's design of",
        "the slow campaign before (docs/campaign/round*/), the same budget, plant set (the controller's own nominal "
        "model",
        "without friction or noise, the default plant, 2 Monte Carlo draws and every stressor below), trajectories",
        f"({', '.join(traj)}: the paper's slow step and sine, a 1 Hz sine at the envelope's amplitude, a step with a",
        "0.5 s rise, a 0.25 - 2 Hz multisine; the fault detector and its hold on), hard constraints (|e| <",
        f"{E_MAX_DEG:g} deg on the slow two, the posture inside the workspace on the fast ones, no false alarm, dither",
        "recovery to 0.1 deg held for 1 s, no rejected sample, c[u] <= 0.5 on the default plant) and cost (worst case",
        "over the plants of the geometric mean over the trajectories of L2[e], roll + pitch: each trajectory weighs "
        "the",
        "same relative to its own scale). Earlier rounds on the slow step and sine only: docs/campaign/round*/ and",
        "docs/design-notes.md, \"The fair design campaign\".\n",
        "| law | seed | evaluations | wall (s) | best cost | feasible | constraints held | Eq. 27 bound (deg) | "
        "design |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for law, t in tunes.items():
        b = t["best"]
        held = ", ".join(k for k, v in t["constraints"].items() if v) or "none"
        tb = f"{_eq27_bound_deg(b['design_fields']):.3g}" if b.get("transient_bound_deg") is not None else "-"
        des = ", ".join(f"{k} {v:.3g}" for k, v in b["design"].items())
        L.append(
            f"| {law.upper()} | {t['seed']} | {t['evaluations']} | {t['wall_s']:.0f} | {b['cost']:.4f} | "
            f"{'yes' if b['feasible'] else 'no'} | {held} | {tb} | {des} |"
        )
    L.append("")
    L.append(
        "Per plant, the best design of each law (the plant's cost: the geometric mean over the trajectories of L2[e],"
        " deg; `x` marks a violated constraint):\n"
    )
    laws = list(tunes)
    plants = list(t0["per_plant"])
    L.append("| plant | " + " | ".join(law.upper() for law in laws) + " |")
    L.append("|---|" + "---|" * len(laws))
    for p in plants:
        cells = []
        for law in laws:
            r = tunes[law]["per_plant"].get(p)
            cells.append("-" if r is None else f"{r['cost']:.4f}{'' if r['ok'] else ' x'}")
        L.append(f"| {p} | " + " | ".join(cells) + " |")
    L.append("")
    if rob:
        cols = rob.get("trajectories", traj) + rob.get("held_out", list(HELD_OUT))
        held = set(rob.get("held_out", []))
        L += [
            "## Robustness matrix: every plant, every trajectory\n",
            "`pmpm-codegen robustness --design arc=... --design pid=... --design drc=... --draws 20 --json "
            "docs/campaign/robustness.json`:",
            "each law's tuned design on each stressor alone (applied to the default plant), on the campaign's "
            "trajectories",
            "and, out of sample (marked *), on trajectories that are not in the cost: the sweep's 0.25, 0.5 and 2 Hz "
            "sines",
            "and the chirp. Per cell: ARC/PID of L2[e] (roll + pitch; below 1 the ARC tracks better); `x` after a "
            "law's",
            "name: that law broke a constraint on that plant (which, in the JSON).\n",
            "| plant | " + " | ".join(f"{c}{' *' if c in held else ''}" for c in cols) + " | verdicts |",
            "|---|" + "---|" * (len(cols) + 1),
        ]
        for name, row in rob["matrix"].items():
            if "arc" not in row or "pid" not in row:
                continue
            a, p = row["arc"]["runs"], row["pid"]["runs"]
            cells = [f"{_sum_l2(a, c) / _sum_l2(p, c):.2f}" if c in a and c in p else "-" for c in cols]
            verdict = ", ".join(f"{law.upper()}{'' if r['ok'] else ' x'}" for law, r in row.items())
            L.append(f"| {name} | " + " | ".join(cells) + f" | {verdict} |")
        L.append("")
        mc = rob["montecarlo"]
        L.append(
            f"Monte Carlo, {rob['n_draws']} draws (seed {rob['seed']}, not the campaign's): plants on which every "
            "constraint held, on every trajectory: "
            + ", ".join(f"{law.upper()} {mc[law]['feasible']}/{mc[law]['n']}" for law in mc)
            + ". 95th percentile "
            "of L2[e] (deg, roll/pitch):\n"
        )
        L.append("| trajectory | " + " | ".join(law.upper() for law in mc) + " | ARC/PID |")
        L.append("|---|" + "---|" * (len(mc) + 1))
        for c in cols:
            vals = {law: [mc[law].get(f"{c}.{ax}.L2_deg", {}).get("p95") for ax in ("roll", "pitch")] for law in mc}
            if any(v is None for law in vals for v in vals[law]):
                continue
            ratio = sum(vals["arc"]) / sum(vals["pid"]) if "arc" in vals and "pid" in vals else float("nan")
            L.append(
                f"| {c}{' *' if c in held else ''} | "
                + " | ".join(f"{v[0]:.4f}/{v[1]:.4f}" for v in vals.values())
                + f" | {ratio:.2f} |"
            )
        L.append("")
    return L


def envelope_section(sweep: dict | None) -> list[str]:
    """The sine sweep over the envelope (docs/sweep.json, `pmpm-codegen sweep --json`) and its plot."""
    if not sweep:
        return []
    laws = list(sweep["laws"])
    L = [
        "## The sine over the envelope: `pmpm-codegen sweep`\n",
        f"{sweep['what']}. From docs/sweep.json (`pmpm-codegen sweep --json docs/sweep.json --plot "
        "docs/img/sweep.png`);",
        "L2[e] roll + pitch (deg), the roll gain from y_d to theta at the sine's frequency, the samples the fault hold",
        "closed the valves; default plant"
        + (
            f", and the 95th percentile of L2[e] over {sweep['montecarlo']['draws']} Monte Carlo draws"
            if sweep.get("montecarlo")
            else ""
        )
        + ".\n",
        "| f (Hz) | amplitude (deg) | "
        + " | ".join(f"{law.upper()} L2" for law in laws)
        + " | ARC/PID | "
        + " | ".join(f"{law.upper()} gain" for law in laws)
        + " | held | ARC/PID p95 |",
        "|---|---|" + "---|" * (2 * len(laws) + 3),
    ]
    mc = (sweep.get("montecarlo") or {}).get("laws")
    for i, f in enumerate(sweep["frequencies_hz"]):
        l2 = {law: sum(sweep["laws"][law]["L2_deg"][i]) for law in laws}
        amp = "/".join(f"{abs(a):.2f}" for a in sweep["amplitudes_deg"][i])
        gains = [f"{sweep['laws'][law]['gain'][i][0]:.3f}" for law in laws]
        held = sum(sweep["laws"][law]["held_samples"][i] for law in laws)
        p95 = f"{sum(mc['arc']['L2_deg_p95'][i]) / sum(mc['pid']['L2_deg_p95'][i]):.2f}" if mc else "-"
        L.append(
            f"| {f:.3g} | {amp} | "
            + " | ".join(f"{l2[law]:.4f}" for law in laws)
            + f" | {l2['arc'] / l2['pid']:.2f} | "
            + " | ".join(gains)
            + f" | {held} | {p95} |"
        )
    L += ["", "![sweep](img/sweep.png)", ""]
    return L


def sensitivity_section(sens: dict | None) -> list[str]:
    """One variable at a time around each tuned design (`pmpm-codegen sensitivity --json`)."""
    if not sens:
        return []
    f = sens["factors"]
    L = [
        "## What limits each law: one variable at a time\n",
        "`pmpm-codegen sensitivity --design arc=... --design pid=... --json docs/campaign/sensitivity.json`: each "
        "design",
        f"variable of the tuned design times {' and '.join(f'{x:g}' for x in f)}, the rest held, on the campaign's "
        "plant set",
        "without early stops. Cost as in the campaign (100 + plants failed when infeasible); the plants that broke a",
        "constraint in brackets.\n",
        "| law | variable | " + " | ".join(f"x {x:g}" for x in f) + " |",
        "|---|---|" + "---|" * len(f),
    ]
    for law, rows in sens["table"].items():
        L.append(f"| {law.upper()} | tuned | " + " | ".join(f"{rows[0]['cost']:.4f}" for _ in f) + " |")
        by = {}
        for r in rows[1:]:
            by.setdefault(r["variable"], {})[r["factor"]] = r
        for var, cells in by.items():
            txt = [
                f"{cells[x]['cost']:.4f}" + (f" ({', '.join(cells[x]['failing'])})" if cells[x]["failing"] else "")
                for x in f
            ]
            L.append(f"| {law.upper()} | {var} | " + " | ".join(txt) + " |")
    L.append("")
    return L


def _eq27_bound_deg(d: dict) -> float:
    """Eq. 27's bound of a tuned design, computed by today's code (design.transient_bound with the law's V3 weights)
    from the design's fields, not the figure the tune recorded."""
    return transient_bound(d["kc"], d["k2"], d["k3"], d["eps2"], d["eps3"], coupling_weights(len(d["kc"])))["bound_deg"]


def analysis(si, runs, mc, tunes, rob, sens=None, sweep=None) -> list[str]:
    """What the tables say; the figures quoted are read from this run."""
    P = mc["percentiles"]
    a_sine = runs[("sine", "arc")]["metrics"]
    d_sine = runs[("sine", "drc")]["metrics"]
    p_sine = runs[("sine", "pid")]["metrics"]
    ratio = max(a_sine[ax]["L2_deg"] / d_sine[ax]["L2_deg"] for ax in ("roll", "pitch"))
    dit = {c: runs[("dither", c)]["metrics"] for c in CONTROLLERS}
    L = ["## What the figures say\n"]
    settle = max(a_sine["eM_after_2s_deg"][ax] / a_sine[ax]["eM_deg"] for ax in ("roll", "pitch"))
    missed = [
        f"{s} {idx.replace('_deg', '')} {ax}"
        for (s, idx), vals in PAPER.items()
        for j, ax in enumerate(("roll", "pitch"))
        if runs[(s, "arc")]["metrics"][ax][idx] > vals[j]
    ]
    missed95 = [
        f"{s} {idx.replace('_deg', '')} {ax}"
        for (s, idx), vals in PAPER.items()
        for j, ax in enumerate(("roll", "pitch"))
        if P[f"{s}/arc"][f"{ax}.{idx}"]["p95"] > vals[j]
    ]
    a_step = runs[("step", "arc")]["metrics"]
    pair = lambda f: f"{f('roll'):.4f} / {f('pitch'):.4f}"  # noqa: E731
    floor_default = pair(lambda ax: a_step["measured"][ax]["eF_sensor_deg"])
    ef_default = pair(lambda ax: a_step[ax]["eF_deg"])
    floor_p50 = pair(lambda ax: P["step/arc"][f"measured.{ax}.eF_sensor_deg"]["p50"])
    floor_p95 = pair(lambda ax: P["step/arc"][f"measured.{ax}.eF_sensor_deg"]["p95"])
    L.append(
        "- **ARC against the paper.** On the default plant the ARC meets "
        + (
            "every index of the paper's table"
            if not missed
            else f"every index of the paper's table but {', '.join(missed)}"
        )
        + "; at the Monte Carlo 95th percentile "
        + ("all are met too" if not missed95 else f"all but {', '.join(missed95)}")
        + "."
        " e_F, the largest error over the last 2 s of the step, sits at the level of the simulated sensor chain"
        f" (noise, quantisation and an offset that no law can see): a law that held its reading exactly on the"
        f" reference would leave {floor_default} deg (roll, pitch) on the default plant against the ARC's {ef_default};"
        f" over the Monte Carlo draws that floor's median is {floor_p50} and its 95th percentile {floor_p95} deg, "
        "against"
        f" the paper's {PAPER[('step', 'eF_deg')][0]:g} / {PAPER[('step', 'eF_deg')][1]:g}: with the declared sensor "
        "ranges"
        " ([montecarlo] of configs/plant.toml) the paper's step e_F is out of reach at the 95th percentile for any law."
        f" The sine's e_M occurs in the first half second: the reference starts at (0, 0) with its full"
        f" velocity while the platform is at rest; from t = 2 s on the error stays below {settle:.2f} of it."
    )
    L.append(
        f"- **ARC against DRC.** ARC's L2[e] on the sine is {ratio:.2f} of DRC's (the aim was at most half)."
        " DRC is the same law with Gamma = 0 and the parameters at nominal: it has no integral action, so"
        " the force-model errors of the plant (5 % on the pressure term, 10 % on the rubber force) leave it"
        " a standing error of about a degree, which the ARC removes by adapting d_pn."
    )
    rec = lambda c: f"{dit[c]['recovery_s']:.2f} s" if dit[c]["recovered"] else "never"  # noqa: E731
    L.append(
        f"- **The transducer dither.** Back under {dit['arc']['recovery_threshold_deg']:g} deg and held there for"
        f" {dit['arc']['recovery_hold_s']:g} s after the dither ends: ARC {rec('arc')}, DRC {rec('drc')}, PID "
        f"{rec('pid')}."
    )
    r_ax = {ax: a_sine[ax]["L2_deg"] / p_sine[ax]["L2_deg"] for ax in ("roll", "pitch")}
    L.append(
        "- **ARC against PID on the paper's slow sine (0.05 Hz), default plant**, both with the designs of the same"
        f" campaign: ARC/PID L2[e] {r_ax['roll']:.2f} (roll), {r_ax['pitch']:.2f} (pitch); below 1 the ARC tracks "
        "better."
    )
    if sweep and "arc" in sweep["laws"] and "pid" in sweep["laws"]:
        fr = sweep["frequencies_hz"]
        rs = [sum(sweep["laws"]["arc"]["L2_deg"][i]) / sum(sweep["laws"]["pid"]["L2_deg"][i]) for i in range(len(fr))]
        wins = [f for f, r in zip(fr, rs) if r <= 1.0]
        L.append(
            "- **ARC against PID over the envelope's sines** (`sweep`, default plant, each at the largest amplitude the"
            " envelope allows): ARC/PID L2[e] "
            + ", ".join(f"{r:.2f} at {f:.2g} Hz" for f, r in zip(fr, rs))
            + (
                f"; the ARC tracks better at {', '.join(f'{f:.2g}' for f in wins)} Hz"
                if wins
                else "; the PID tracks better at every frequency"
            )
            + (
                f", the PID at {', '.join(f'{f:.2g}' for f, r in zip(fr, rs) if r > 1.0)} Hz"
                if wins and len(wins) < len(fr)
                else ""
            )
            + "."
        )
    if tunes:
        cost = {law: t["best"]["cost"] for law, t in tunes.items()}
        feas = {law: t["best"]["feasible"] for law, t in tunes.items()}
        L.append(
            "- **The fair campaign's verdict (worst-case cost over the plant set):** "
            + ", ".join(f"{law.upper()} {cost[law]:.4f}{'' if feas[law] else ' (infeasible)'}" for law in cost)
            + (f"; ARC/PID = {cost['arc'] / cost['pid']:.2f}." if "arc" in cost and "pid" in cost else ".")
        )
    if rob:
        rows = {n: r for n, r in rob["matrix"].items() if "arc" in r and "pid" in r}
        ratios = {n: _cost(r["arc"]["runs"]) / _cost(r["pid"]["runs"]) for n, r in rows.items()}
        wins = [n for n, v in ratios.items() if v <= 1.0]
        L.append(
            f"- **Robustness matrix, the campaign's cost per plant** (geometric mean over {', '.join(TRAJECTORIES)}):"
            f" ARC/PID <= 1 on {len(wins)} of {len(ratios)} plants"
            + (f" ({', '.join(wins)})" if 0 < len(wins) < len(ratios) else "")
            + f", from {min(ratios.values()):.2f} to {max(ratios.values()):.2f}."
        )
        for s_ in TRAJECTORIES + HELD_OUT:
            rr = [
                _sum_l2(r["arc"]["runs"], s_) / _sum_l2(r["pid"]["runs"], s_)
                for r in rows.values()
                if s_ in r["arc"]["runs"] and s_ in r["pid"]["runs"]
            ]
            if rr:
                n_w = sum(x <= 1.0 for x in rr)
                L.append(
                    f"  - {s_}{' (out of sample)' if s_ in HELD_OUT else ''}: ARC/PID {min(rr):.2f} - {max(rr):.2f},"
                    f" the ARC better on {n_w} of {len(rr)} plants"
                )
    if sens:
        parts = []
        for law, rows in sens["table"].items():
            lim = [f"{r['variable']} x{r['factor']:g} ({', '.join(r['failing'])})" for r in rows[1:] if r["failing"]]
            better = [r for r in rows[1:] if r["feasible"] and r["cost"] < rows[0]["cost"]]
            best = min(better, key=lambda r: r["cost"]) if better else None
            parts.append(
                f"{law.upper()}: "
                + ("; ".join(lim) if lim else "no single change breaks a constraint")
                + (
                    f"; {best['variable']} x{best['factor']:g} lowers the cost to {best['cost']:.4f}"
                    f" ({best['cost'] / rows[0]['cost'] - 1:+.1%})"
                    if best
                    else "; no single change lowers the cost"
                )
            )
        L.append("- **What limits each law** (one variable at a time, table above): " + " | ".join(parts) + ".")
    tb = runs[("sine", "arc")]["metrics"].get("transient_bound")
    dtb = si["design"]["transient_bound"]
    if tb:
        viol = mc.get("eq27_violations", {})
        n_viol = sum(v for k, v in viol.items() if k.endswith("/arc"))
        n_runs = mc["n"] * sum(1 for k in viol if k.endswith("/arc"))
        L.append(
            f"- **Eq. 27 with the ARC's design:** the guaranteed final bound on |z1| is {tb['bound_deg']:.3g} deg"
            f" (eps_v / lambda_v = {tb['V3_inf']:.3g}); the largest error on the sine was {tb['max_deg']:.3g} deg and "
            "V3"
            f" {'left' if tb['violated'] else 'stayed inside'} its envelope; over the Monte Carlo draws V3 left it in"
            f" {n_viol} of {n_runs} ARC runs. The bound holds but is far from the errors: with h sized by the declared"
            f" uncertainty (d_pn over +-6 N m, friction, force-model error) the robust gains h^2/(4 eps) stay"
            f" within what the 5 ms loop tolerates only for eps_v = {tb['eps_v']:.3g} rad^2/s^3"
            f" ({100 * dtb['eps_share_task']:.4g} % of it the task step's; V3's weights {dtb['rho']}, docs/model.md);"
            f" a {dtb['target_deg']:g} deg bound would need robust gains of {dtb['robust_gain_needed_task']:.2g} "
            "rad/s where"
            f" the sampled loop allows about {dtb['sampled_loop_limit']:.3g} rad/s (`generate` prints both)."
        )
    L.append(
        "- **The gains are a search result**, for every law: the ARC's bandwidths, adaptation rates, eps and pressure "
        "filter"
        " come from the same CMA-ES campaign as the PID's gains (the pole placement of Sec. 3.4 maps the searched"
        " bandwidths to gains)."
    )
    L.append("")
    return L
