"""The closed-loop simulator: commands, JSON, plots, indexes, Monte Carlo, and a regression guard."""

from __future__ import annotations

import json

import numpy as np
import pytest

from pmpm_codegen.cli import main
from pmpm_codegen.sim import metrics
from pmpm_codegen.sim.runner import Log
from pmpm_codegen.sim.scenarios import NAMES, scenario

from .conftest import GENERATED


def test_indexes_on_a_known_signal(si):
    t = np.arange(0, 10.0 + 1e-9, 0.005)
    yd = np.zeros((t.size, 2))
    theta = np.zeros((t.size, 3))
    theta[:, 0] = np.radians(0.1) * np.sin(2 * np.pi * t)  # roll error 0.1 deg amplitude
    theta[:, 1] = np.radians(0.02)  # constant pitch error
    theta[:, 2] = np.radians(0.3) * (t > 5)
    duty = np.zeros((t.size, 6))
    duty[:, 0] = 0.5
    L0 = si["muscle"]["nominal_length"]
    log = Log(
        t,
        theta,
        yd,
        theta,
        np.full((t.size, 3), 2e5),
        np.full((10, 3), 0.1 * L0),
        duty,
        np.zeros(t.size, int),
        np.zeros((t.size, 5)),
        np.zeros((t.size, 9)),
        np.zeros((t.size, 5)),
        7,
        0.1,
        10.0,
    )
    m = metrics.indexes(log, si)
    assert m["roll"]["L2_deg"] == pytest.approx(0.1 / np.sqrt(2), rel=1e-3)
    assert m["roll"]["eM_deg"] == pytest.approx(0.1, rel=1e-3)
    assert m["pitch"]["L2_deg"] == pytest.approx(0.02) and m["pitch"]["eF_deg"] == pytest.approx(0.02)
    assert m["effort"]["L2_u"] == pytest.approx(0.5) and m["effort"]["c_u"] == 0.0
    assert m["yaw_excursion_deg"] == pytest.approx(0.3)
    assert m["valve_switchings"] == 7 and m["constraints_held"]


@pytest.mark.parametrize("name", NAMES)
def test_scenario_references_have_consistent_derivatives(name):
    sc = scenario(name)
    h = 1e-5
    for t in np.linspace(0.3, sc.duration - 0.3, 37):
        r = sc.reference(t)
        fd = (sc.reference(t + h) - sc.reference(t - h)) / (2 * h)
        assert np.allclose(fd[:3], r[1:], rtol=1e-5, atol=1e-6)


def test_simulate_writes_json_and_plot(build_dir, tmp_path, capsys):
    js, png = tmp_path / "r.json", tmp_path / "r.png"
    rc = main(
        [
            "simulate",
            "--gen",
            str(GENERATED),
            "--build-dir",
            str(build_dir),
            "--scenario",
            "sine",
            "--controller",
            "arc",
            "--json",
            str(js),
            "--plot",
            str(png),
        ]
    )
    assert rc == 0
    r = json.loads(js.read_text())
    assert r["scenario"] == "sine" and r["controller"] == "arc" and r["sim_s"] == 40.0 and r["wall_s"] > 0
    for ax in ("roll", "pitch"):
        assert set(r["metrics"][ax]) == {"L2_deg", "eM_deg", "eF_deg"}
    assert png.stat().st_size > 20_000
    assert "L2[e]" in capsys.readouterr().out


@pytest.fixture(scope="module")
def sim(build_dir):
    from pmpm_codegen.sim.runner import Simulator

    return Simulator(GENERATED, build_dir)


def test_regression_guard_arc_tracks_and_beats_drc(sim):
    """Loose guards, far from the measured figures in docs/results.md: they catch a broken law."""
    from pmpm_codegen.sim.experiments import run_one
    from pmpm_codegen.sim.plant_config import load_plant_config

    plant = load_plant_config(si=sim.si)
    step, _ = run_one(sim, "step", "arc", plant)
    assert step["metrics"]["roll"]["eF_deg"] < 0.05 and step["metrics"]["pitch"]["eF_deg"] < 0.05
    arc, _ = run_one(sim, "sine", "arc", plant)
    drc, _ = run_one(sim, "sine", "drc", plant)
    for ax in ("roll", "pitch"):
        assert arc["metrics"][ax]["L2_deg"] < 0.5 * drc["metrics"][ax]["L2_deg"]
    dist, _ = run_one(sim, "dither", "arc", plant)
    assert dist["metrics"]["recovered"] and dist["metrics"]["constraints_held"]


def test_montecarlo_percentiles(build_dir, tmp_path, capsys):
    js = tmp_path / "mc.json"
    rc = main(
        [
            "montecarlo",
            "--gen",
            str(GENERATED),
            "--build-dir",
            str(build_dir),
            "--n",
            "2",
            "--scenarios",
            "step",
            "--json",
            str(js),
        ]
    )
    assert rc == 0
    mc = json.loads(js.read_text())
    table = mc["percentiles"]["step/arc"]
    assert {"p5", "p50", "p95"} == set(table["roll.eF_deg"])
    assert table["roll.eF_deg"]["p5"] <= table["roll.eF_deg"]["p95"]


def test_plant_config_errors_name_the_field(tmp_path, capsys, build_dir):
    from pathlib import Path

    text = (Path(__file__).resolve().parent.parent / "configs" / "plant.toml").read_text()
    bad = tmp_path / "plant.toml"
    bad.write_text(text.replace("joint_damping = [0.45, 0.40, 0.50]", "joint_damping = [1.45, 0.40, 0.50]"))
    rc = main(["simulate", "--gen", str(GENERATED), "--build-dir", str(build_dir), "--plant", str(bad)])
    assert rc == 2
    assert "truth.joint_damping" in capsys.readouterr().err


def test_map_output_is_call_row_by_row(lib):
    """The runner's contractions (Library.map_output): the values of `call`, bit for bit."""
    rng = np.random.default_rng(4)
    th = rng.uniform(-0.1, 0.1, (50, 3))
    want = np.array([lib.call("pmpm_kinematics", t)["x_m"] for t in th])
    assert np.array_equal(lib.map_output("pmpm_kinematics", "x_m", th), want)
    with pytest.raises(KeyError):
        lib.map_output("pmpm_kinematics", "y", th)
    with pytest.raises(TypeError):
        lib.map_output("pmpm_kinematics", "J_p", th)


def test_inputs_skip_only_the_zero_defaults(si):
    """inputs() does not evaluate a scenario's default (zero) dither and disturbance per sample, and the
    arrays are the ones a per-sample evaluation gives."""
    from dataclasses import replace

    from pmpm_codegen.sim.plant_config import load_plant_config
    from pmpm_codegen.sim.runner import inputs

    plant = load_plant_config(si=si)
    nq, Ts = si["derived"]["n_q"], si["control"]["sample_time"]
    sc = scenario("step")
    slow = replace(sc, dither=lambda t: np.zeros(3), disturbance=lambda t: np.zeros(3))
    for a, b in zip(inputs(sc, plant, nq, Ts), inputs(slow, plant, nq, Ts)):
        assert np.array_equal(a, b)
    dist = scenario("disturbance")
    assert np.abs(inputs(dist, plant, nq, Ts)[3]).max() == 1.0
