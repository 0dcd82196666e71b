"""The fair design campaign (pmpm_codegen/sim/campaign.py) and the Eq. 27 check of the simulator.

- The runtime design vector: the C controller refuses a bad one and keeps the old; a design given at
  runtime gives exactly the duties of the generated default when it equals it, other duties when not.
- Eq. 27: the envelope solves V' = -lambda_v V + eps_v (finite differences, 1e-6), and the check
  flags a V3 that leaves it (a synthetic log) and passes one that stays inside.
- The plant set: each stressor changes only what it names; the nominal model has no friction or noise.
- A small campaign per law through the CLI (Dask, CMA-ES): same seed, same result with 1 or 2 workers;
  the JSON has the keys the issue asks for.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from pmpm_codegen.design import transient_bound, v3_envelope
from pmpm_codegen.model.arc import design_vector
from pmpm_codegen.sim import campaign, designs, plant_set
from pmpm_codegen.sim.metrics import recovery, transient_check
from pmpm_codegen.sim.plant_config import load_plant_config
from pmpm_codegen.sim.runner import Log


def test_set_design_refuses_bad_vectors_and_keeps_the_old(lib):
    si = lib.manifest["config"]  # the design the library was generated with (computed the same way)
    ctrl = lib.controller()
    good = np.array(design_vector(si["design"], si["derived"]["n_q"]))
    for bad in (np.full_like(good, np.nan), -good, np.zeros_like(good)):
        with pytest.raises(ValueError):
            ctrl.set_design(bad)
        assert np.array_equal(ctrl.field("design"), good)
    with pytest.raises(ValueError):  # a pressure filter above 1
        ctrl.set_design(np.concatenate([good[:-1], [1.5]]))
    scaled = np.concatenate([good[:-1] * 1.5, [0.5]])
    ctrl.set_design(scaled)
    assert np.allclose(ctrl.field("design"), scaled)


def test_runtime_design_equals_generated_and_changes_the_law(lib):
    si = lib.manifest["config"]  # the design the library was generated with (computed the same way)
    nq = si["derived"]["n_q"]
    good = design_vector(si["design"], nq)
    p0 = si["design"]["operating_point"]["pressure_gauge"]
    refs = [np.full(nq, 0.01), np.full(nq, 0.02), np.zeros(nq), np.zeros(nq)]
    a, b, c = lib.controller(), lib.controller(), lib.controller()
    for x in (a, b, c):  # the ramp below is not a physical motion: the fault detector would hold (report only)
        x.state.fault_hold = 0
    b.set_design(good)
    c.set_design(np.concatenate([np.array(good[:-1]) * 2.0, good[-1:]]))
    for k in range(20):
        th = np.array([0.001 * k, -0.001 * k, 0.0])
        da, _ = a.step(th, p0, *refs)
        db, _ = b.step(th, p0, *refs)
        dc, _ = c.step(th, p0, *refs)
        assert np.array_equal(da, db)
    assert np.max(np.abs(dc - da)) > 1e-3


def test_eq27_envelope_solves_its_ode():
    tb = transient_bound([20.0, 20.0], [40.0, 40.0], [70.0] * 3, [0.1, 0.1], [1.0, 1.0, 5.0])
    assert tb["lambda_v"] == 80.0 and tb["eps_v"] == pytest.approx(7.2)
    t, h = np.linspace(0.0, 0.2, 41), 1e-6
    v = v3_envelope(t, 3.0, tb)
    dv = (v3_envelope(t + h, 3.0, tb) - v3_envelope(t - h, 3.0, tb)) / (2 * h)
    assert np.max(np.abs(dv - (-tb["lambda_v"] * v + tb["eps_v"]))) < 1e-6 * np.max(np.abs(dv))
    assert v[0] == pytest.approx(3.0) and v3_envelope(100.0, 3.0, tb) == pytest.approx(tb["V3_inf"])
    # |z1| bound: |z2| <= sqrt(2 V3_inf), divided by the slowest K_c
    assert tb["bound_deg"] == pytest.approx(np.degrees(np.sqrt(2 * 7.2 / 80.0) / 20.0))


def test_eq27_weights_the_channels_the_law_couples():
    """V3 = |z2|^2/2 + sum rho_j z3_j^2/2: the paper's law cancels the steps' coupling with a unit weight on the torque
    channels; the pretension channel (rho 0 in roll-pitch control) neither adds its eps3 nor limits lambda_v with its
    K3, and a large pretension error does not count against the envelope."""
    rho = [1.0, 1.0, 0.0]
    tb = transient_bound([20.0, 20.0], [40.0, 40.0], [70.0, 70.0, 10.0], [0.1, 0.1], [1.0, 1.0, 5.0], rho)
    assert tb["lambda_v"] == 80.0 and tb["eps_v"] == pytest.approx(2.2) and tb["rho"] == rho
    assert tb["eps_share_task"] == pytest.approx(0.2 / 2.2)
    assert tb["bound_deg"] == pytest.approx(np.degrees(np.sqrt(2 * 2.2 / 80.0) / 20.0))
    unweighted = transient_bound([20.0, 20.0], [40.0, 40.0], [70.0, 70.0, 10.0], [0.1, 0.1], [1.0, 1.0, 5.0])
    assert unweighted["lambda_v"] == 20.0 and unweighted["eps_v"] == pytest.approx(7.2)
    t = np.arange(0, 1.0, 0.005)
    z = np.exp(-50.0 * t)[:, None] * np.ones(5)
    z[:, 4] += 100.0  # the pretension channel's error: outside V3
    assert not transient_check(_log(z, t), tb)["violated"]
    assert transient_check(_log(z, t), unweighted)["violated"]


def _log(z, t):
    n = len(t)
    return Log(
        t=t,
        theta=np.zeros((n, 3)),
        yd=np.zeros((n, 2)),
        y=np.zeros((n, 3)),
        p=np.zeros((n, 3)),
        x_m=np.zeros((2, 3)),
        duty=np.zeros((n, 6)),
        status=np.zeros(n, int),
        beta_p=np.zeros((n, 5)),
        beta_tau=np.zeros((n, 9)),
        z=z,
        switches=0,
        wall_s=0.0,
        sim_s=float(t[-1]),
    )


def test_eq27_check_flags_a_violation_and_passes_a_decay():
    tb = transient_bound([20.0, 20.0], [40.0, 40.0], [70.0] * 3, [1e-3, 1e-3], [1e-3] * 3)
    t = np.arange(0, 1.0, 0.005)
    decay = np.exp(-50.0 * t)[:, None] * np.ones(5)  # V3 decays at 100 1/s > lambda_v = 80: inside
    assert not transient_check(_log(decay, t), tb)["violated"]
    bump = decay.copy()
    bump[100] += 0.5  # a kick well above the envelope half way
    r = transient_check(_log(bump, t), tb)
    assert r["violated"] and r["v3_over_envelope_max"] > 10


def test_recovery_needs_the_hold_window():
    t = np.arange(0, 5.0, 0.005)
    e = np.where((t > 1.0) & (t < 1.5), 0.05, 0.5)[:, None]  # under the threshold only 0.5 s
    assert recovery(t, e, 0.5, threshold=0.1, hold=1.0) is None
    e2 = np.where(t > 2.0, 0.05, 0.5)[:, None]
    assert recovery(t, e2, 0.5, threshold=0.1, hold=1.0) == pytest.approx(1.5, abs=0.006)


def test_plant_set_and_stressors(si):
    base = load_plant_config(si=si)
    names = dict(plant_set.plant_set(base, si, n_draws=2))
    assert {"nominal_model", "default", "draw_0", "draw_1", "no_friction", "force_-15%"} <= set(names)
    nom = names["nominal_model"]
    assert nom.truth["friction_coulomb"] == 0 and nom.truth["friction_viscous"] == 0
    assert nom.sensors["angle_noise_deg"] == 0 and nom.sensors["pressure_noise"] == 0
    assert nom.truth["force_scale"] == 1.0 and nom.truth["gravity_moment"] == 0.0
    for name, _, ch in plant_set.STRESSORS:
        p = plant_set.stressed(base, ch)
        if p is None:
            continue
        changed = {k for k in base.truth if p.truth[k] != base.truth[k]} | {
            k for k in base.sensors if p.sensors[k] != base.sensors[k]
        }
        named = set(ch.get("truth", {})) | set(ch.get("truth_scale", {})) | set(ch.get("sensors_scale", {}))
        assert changed == named, name


def test_encode_decode_round_trip(si):
    for law in designs.LAWS:
        v = designs.start_values(law, si)
        back = designs.decode(law, designs.encode(law, v))
        for var in designs.LAWS[law]:
            assert back[var.name] == pytest.approx(min(max(v[var.name], var.lo), var.hi), rel=1e-12)


@pytest.mark.parametrize("law", ["arc", "pid"])
def test_small_campaign_is_deterministic_across_workers(build_dir, si, tmp_path, law):
    """The same seed gives the same campaign whatever the number of Dask workers (a CI-sized budget)."""
    from pmpm_codegen.cli import main
    from tests.conftest import GENERATED

    outs = []
    for w in (1, 2):
        js = tmp_path / f"{law}_{w}.json"
        rc = main(
            [
                "tune",
                "--gen",
                str(GENERATED),
                "--build-dir",
                str(build_dir),
                "--controller",
                law,
                "--budget",
                "3",
                "--draws",
                "0",
                "--stressors",
                "no_friction",
                "--workers",
                str(w),
                "--seed",
                "5",
                "--json",
                str(js),
            ]
        )
        assert rc == 0
        outs.append(json.loads(js.read_text()))
    a, b = outs
    assert {"controller", "evaluations", "wall_s", "workers", "best", "constraints", "per_plant"} <= set(a)
    assert {"cost", "design"} <= set(a["best"])
    assert a["workers"] == 1 and b["workers"] == 2 and a["evaluations"] == 3
    assert a["best"]["cost"] == b["best"]["cost"] and a["best"]["design"] == b["best"]["design"]
    assert [h["cost"] for h in a["history"]] == [h["cost"] for h in b["history"]]
    assert set(a["per_plant"]) == {"nominal_model", "default", "no_friction"}
    # the shipped design is evaluated first, the same way for every law
    assert a["history"][0]["values"] == pytest.approx(designs.start_values(law, si))


def test_work_units_give_evaluate_on_any_number_of_workers(build_dir, si):
    """tune's work units (one Dask task per design and plant, the plants after a design's first failure
    cancelled) give `evaluate`'s outcome exactly: cost, feasibility, plants passed and the plants run, on 1 and 2
    workers, for a feasible design and two that fail (all variables at the box's bounds)."""
    from pmpm_codegen.design import model_at
    from pmpm_codegen.sim.workers import dask_client
    from tests.conftest import GENERATED

    model = model_at(si)
    plants = plant_set.plant_set(load_plant_config(None, si), si, 1, stressors=["no_friction", "friction_x2.5"])
    n = len(designs.LAWS["arc"])
    cands = [
        designs.candidate("arc", designs.decode("arc", x), si, model)
        for x in (designs.encode("arc", designs.start_values("arc", si)), np.zeros(n), np.ones(n))
    ]
    gen, bd = str(GENERATED), str(build_dir)
    serial = [campaign.evaluate(gen, bd, c, plants, True) for c in cands]
    assert serial[0]["feasible"] and not serial[1]["feasible"] and serial[1]["passed"] < len(plants)
    for workers in (1, 2):
        with dask_client(None, workers) as client:
            units = campaign.evaluate_all(client, gen, bd, cands, plants)
        for a, b in zip(serial, units):
            assert (a["cost"], a["feasible"], a["passed"]) == (b["cost"], b["feasible"], b["passed"])
            assert list(a["per_plant"]) == list(b["per_plant"])


def test_robustness_matrix_command(build_dir, tmp_path):
    """`robustness` runs a tuned design (here: a 2-evaluation campaign's) on every stressor and draws."""
    from pmpm_codegen.cli import main
    from tests.conftest import GENERATED

    tj, rj = tmp_path / "tune.json", tmp_path / "rob.json"
    args = ["--gen", str(GENERATED), "--build-dir", str(build_dir)]
    assert (
        main(
            [
                "tune",
                *args,
                "--controller",
                "pid",
                "--budget",
                "2",
                "--draws",
                "0",
                "--stressors",
                "none",
                "--json",
                str(tj),
            ]
        )
        == 0
    )
    assert main(["robustness", *args, "--design", f"pid={tj}", "--draws", "1", "--json", str(rj)]) == 0
    r = json.loads(rj.read_text())
    names = {"nominal_model", "default"} | {n for n, _, ch in plant_set.STRESSORS}
    assert set(r["matrix"]) <= names and {"nominal_model", "default", "no_friction"} <= set(r["matrix"])
    for row in r["matrix"].values():
        assert set(campaign.ROBUSTNESS_RUNS) == set(row["pid"]["runs"])
    assert r["montecarlo"]["pid"]["n"] == 1
    # a bad --design names the option and exits 2
    assert main(["robustness", *args, "--design", "xyz=nothing.json"]) == 2


@pytest.mark.parametrize("law", ["arc", "pid"])
def test_write_config_round_trip(si, tmp_path, law):
    """--write-config: the written config loads, and its design is the one written (to 6 digits)."""
    from pmpm_codegen.config import load_config
    from pmpm_codegen.design import model_at
    from pmpm_codegen.pipeline import default_config_path

    values = {k: v * 0.7 if k != "pressure_filter" else 0.5 for k, v in designs.start_values(law, si).items()}
    cand = designs.candidate(law, values, si, model_at(si))
    out = tmp_path / "tuned.toml"
    designs.write_design_config(default_config_path(), law, cand, out)
    back = load_config(out).si
    got = designs.start_values(law, back)
    for k in values:
        if k in ("eps2_scale", "eps3_scale"):
            continue  # written as the absolute eps
        assert got[k] == pytest.approx(values[k], rel=1e-5), k
    if law == "arc":
        assert back["robust"]["eps2"] == pytest.approx(cand.design["eps2"], rel=1e-5)


def test_sensitivity_command(build_dir, tmp_path):
    """`sensitivity`: every variable of the law at each factor, on the plant set without early stops."""
    from pmpm_codegen.cli import main
    from tests.conftest import GENERATED

    tj, sj = tmp_path / "tune.json", tmp_path / "sens.json"
    args = ["--gen", str(GENERATED), "--build-dir", str(build_dir)]
    assert (
        main(
            [
                "tune",
                *args,
                "--controller",
                "pid",
                "--budget",
                "1",
                "--draws",
                "0",
                "--stressors",
                "none",
                "--json",
                str(tj),
            ]
        )
        == 0
    )
    assert (
        main(
            [
                "sensitivity",
                *args,
                "--design",
                f"pid={tj}",
                "--factors",
                "1.5",
                "--draws",
                "0",
                "--stressors",
                "none",
                "--json",
                str(sj),
            ]
        )
        == 0
    )
    rows = json.loads(sj.read_text())["table"]["pid"]
    assert rows[0]["variable"] == "tuned" and {r["variable"] for r in rows[1:]} == {v.name for v in designs.LAWS["pid"]}
    tuned = json.loads(tj.read_text())["best"]["cost"]
    assert rows[0]["cost"] == pytest.approx(tuned, rel=1e-12)  # the same design, the same plants: the same cost
    assert main(["sensitivity", *args, "--design", f"pid={tj}", "--factors", "x"]) == 2


def _numbers_close(a, b, path="", rel=1e-6):
    """The paths where two JSON trees differ (numbers beyond rel, anything else unequal)."""
    if isinstance(a, dict):
        return [
            d for k in a for d in _numbers_close(a[k], b.get(k) if isinstance(b, dict) else None, f"{path}/{k}", rel)
        ]
    if isinstance(a, list):
        if not isinstance(b, list) or len(a) != len(b):
            return [path]
        return [d for i, (x, y) in enumerate(zip(a, b)) for d in _numbers_close(x, y, f"{path}[{i}]", rel)]
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        return [] if abs(a - b) <= rel * max(1.0, abs(a)) else [f"{path}: {a} != {b}"]
    return [] if a == b else [f"{path}: {a!r} != {b!r}"]


@pytest.mark.parametrize("cell", ["nominal_model", "default", "friction_x2.5"])
def test_the_committed_robustness_matrix_reproduces(build_dir, si, cell):
    """docs/campaign/robustness.json is what the committed code computes: each law's tuned design on a cell of
    the matrix, rerun here, gives the same figures (indexes, c_u, recovery, verdict) to 1e-6. When this fails,
    rerun `pmpm-codegen robustness` as docs/user-guide/campaigns.md says (the figures in docs/results.md come from that
    file)."""
    from pathlib import Path

    docs = Path(__file__).resolve().parent.parent / "docs" / "campaign"
    rob = json.loads((docs / "robustness.json").read_text())
    base = load_plant_config(None, si)
    plant = {"nominal_model": plant_set.nominal_plant(base, si), "default": base}.get(cell)
    if plant is None:
        plant = plant_set.stressed(base, next(ch for n, _, ch in plant_set.STRESSORS if n == cell))
    gen = str(Path(__file__).resolve().parent.parent / "generated")
    for law in ("arc", "pid", "drc"):
        cand = designs.from_result(json.loads((docs / f"tune_{law}.json").read_text()))
        got = campaign.evaluate(gen, str(build_dir), cand, [(cell, plant)], False, None, campaign.ROBUSTNESS_RUNS)[
            "per_plant"
        ][cell]
        diff = _numbers_close(rob["matrix"][cell][law], got)
        assert not diff, f"{law} on {cell}: {diff[:5]}"


@pytest.mark.parametrize("law", ["arc", "pid"])
def test_the_committed_campaign_best_reproduces(build_dir, si, law):
    """The headline of docs/campaign/tune_<law>.json (the best design's worst-case cost over the campaign's
    plant set and its feasibility, which docs/user-guide/campaigns.md quotes) is what the committed code computes
    now."""
    from pathlib import Path

    root = Path(__file__).resolve().parent.parent
    r = json.loads((root / "docs" / "campaign" / f"tune_{law}.json").read_text())
    names = r["plants"]
    stressors = [n for n in names if n not in ("nominal_model", "default") and not n.startswith("draw_")]
    plants = plant_set.plant_set(
        load_plant_config(None, si), si, sum(n.startswith("draw_") for n in names), stressors=stressors
    )
    assert [n for n, _ in plants] == names
    o = campaign.evaluate(
        str(root / "generated"), str(build_dir), designs.from_result(r), plants, False, r.get("max_cu")
    )
    assert o["feasible"] == r["best"]["feasible"] and abs(o["cost"] - r["best"]["cost"]) <= 1e-6 * r["best"]["cost"], (
        o["cost"],
        r["best"]["cost"],
        [n for n, p in o["per_plant"].items() if not p["ok"]],
    )


@pytest.mark.parametrize("law", ["arc", "drc"])
def test_sensitivity_rebuilds_the_tuned_design_at_factor_one(law):
    """On the config the campaign wrote back (it holds the tuned eps), a candidate rebuilt from the tuned values
    on designs.premise_config is the tuned design: eps2 and eps3 once scaled, not twice (the sensitivity's
    eps2 was 92,217 instead of 1,181,997 before)."""
    from pmpm_codegen.design import model_at
    from pmpm_codegen.sim.designs import candidate, from_result, premise_config
    from tests.conftest import GENERATED, ROOT

    r = json.loads((ROOT / "docs" / "campaign" / f"tune_{law}.json").read_text())
    base = from_result(r)
    si = json.loads((GENERATED / "manifest.json").read_text())["config"]
    again = candidate(law, dict(base.values), premise_config(si, base), model_at(si))
    # (the DRC's adaptation rates are no design variable of it and unused with adaptation off: they follow the config)
    keys = ("eps2", "eps3", "k2", "k3", "kc", "observer_gain") + (("gamma_p", "gamma_tau") if law == "arc" else ())
    for k in keys:
        assert again.design[k] == pytest.approx(base.design[k], rel=1e-9), k


def test_the_envelope_campaign_limits_and_cost(si):
    """The fast trajectories keep the true posture in the workspace (+0.5 deg, as the fault campaign's safe)."""
    assert campaign.workspace_violation(si, [8.5, 8.0]) is None
    assert "roll reaches 8.51 deg" in campaign.workspace_violation(si, [8.51, 1.0])
    assert "pitch" in campaign.workspace_violation(si, [1.0, 8.6])
    assert set(campaign.SLOW) < set(campaign.TRAJECTORIES) and not set(campaign.HELD_OUT) & set(campaign.TRAJECTORIES)
    from pmpm_codegen.sim.scenarios import envelope_scenario, limit_violation

    for name in campaign.TRAJECTORIES + campaign.HELD_OUT:  # every trajectory is one the controller follows unclamped
        assert limit_violation(envelope_scenario(name, si), si) is None, name


def test_run_plant_costs_the_geometric_mean_and_refuses_a_false_alarm(si, monkeypatch):
    """run_plant with a stand-in for the closed loop: the cost is the geometric mean over the cost's trajectories of
    L2[e] (axes summed), a held-out trajectory is reported and not costed, and a detection bit or a held sample on a
    fault-free trajectory is a violated constraint (a false alarm)."""
    from pmpm_codegen.sim import experiments

    l2 = {"step": 0.02, "sine": 0.03, "sine@1": 0.4, "fast-step": 0.1, "multisine": 0.5, "chirp": 9.0, "dither": 0.1}
    alarm, outside = {}, set()

    def fake_run_one(sim, sc, law, plant, **kw):
        name = sc.name if sc.name in l2 else next(n for n in l2 if n.startswith(sc.name))
        counts = dict.fromkeys(("PRESSURE_FAULT", "POSTURE_FAULT", "FAULT_HOLD"), 0)
        counts.update(alarm.get(name, {}))
        ax = {"L2_deg": l2[name] / 2, "eM_deg": 0.1, "eF_deg": 0.01}
        m = {
            "roll": ax,
            "pitch": ax,
            "c_u": 0.1,
            "held_samples": counts["FAULT_HOLD"],
            "status_counts": counts,
            "aborted": False,
            "rejected_samples": 0,
            "recovery_s": 0.5,
            "recovered": True,
            "posture_max_deg": [9.0 if name in outside else 6.0, 4.0],
        }
        return {"metrics": m, "scored_s": 1.0, "sim_s": 1.0}, None

    monkeypatch.setattr(experiments, "run_one", fake_run_one)

    class Sim:
        pass

    sim = Sim()
    sim.si = si
    cand = designs.Candidate("pid", {}, {}, None)
    names = ("step", "sine", "sine@1", "fast-step", "multisine")
    # envelope_scenario names a sweep sine "sine@1" and the paper's "sine": the stand-in maps them back
    out = campaign.run_plant(sim, cand, None, names + ("chirp", "dither"))
    want = float(np.exp(np.mean(np.log([l2[n] for n in names]))))
    assert out["ok"] and out["cost"] == pytest.approx(want, rel=1e-12) and "chirp" in out["runs"]
    alarm["multisine"] = {"POSTURE_FAULT": 3, "FAULT_HOLD": 40}
    out = campaign.run_plant(sim, cand, None, names + ("dither",), abort=False)
    assert not out["ok"] and any("multisine: false alarm" in v for v in out["violations"]), out["violations"]
    alarm.clear()
    outside.add("fast-step")
    out = campaign.run_plant(sim, cand, None, names + ("dither",), abort=False)
    assert out["violations"] == ["fast-step: roll reaches 9 deg, beyond the workspace + 0.5"], out["violations"]
    outside.clear()
    outside.add("step")  # the slow two are held to |e| < 0.5 deg instead
    assert campaign.run_plant(sim, cand, None, names + ("dither",), abort=False)["ok"]
