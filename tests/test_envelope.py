"""The working envelope: fast scenarios within the reference limits, a user's CSV reference, the status counts,
and a small `sweep` (3 frequencies) whose figures are checked against what a sine must give."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from pmpm_codegen.sim import scenarios as S
from pmpm_codegen.sim.references import load
from tests.conftest import GENERATED


@pytest.fixture(scope="module")
def msi():
    return json.loads((GENERATED / "manifest.json").read_text())["config"]


@pytest.mark.parametrize("name", S.FAST_NAMES)
def test_fast_scenarios_reach_a_limit_and_stay_within_all(msi, name):
    """Each is sized to the largest within the amplitude and limits.reference_*_max: within them, and at one
    of them to 1e-6 (else the envelope is not exercised)."""
    sc = S.fast_scenario(name, msi)
    assert S.limit_violation(sc, msi) is None
    t = np.arange(0.0, sc.duration, msi["control"]["sample_time"] / 4)
    r = np.abs(np.asarray(sc.reference(t)))
    lim = msi["limits"]
    ratios = [
        r[0].max() / math.radians(6.0),
        r[1].max() / lim["reference_rate_max"],
        r[2].max() / lim["reference_accel_max"],
        r[3].max() / lim["reference_jerk_max"],
    ]
    assert max(ratios) == pytest.approx(1.0, abs=1e-3) and max(ratios) <= 1.0 + 1e-9, ratios


@pytest.mark.parametrize("f", [0.05, 0.5, 1.0, 2.0])
def test_the_sweep_sine_derivatives_are_the_derivatives(msi, f):
    """sine_at's four rows against central differences of the row above (the fade's product rule included)."""
    sc = S.sine_at(msi, f)
    t = np.linspace(0.01, sc.duration - 0.01, 400)
    h = 1e-5
    r, rp, rm = (np.asarray(sc.reference(x)) for x in (t, t + h, t - h))
    for n in range(3):
        fd = (rp[n] - rm[n]) / (2 * h)
        assert np.max(np.abs(fd - r[n + 1])) <= 1e-5 * np.max(np.abs(r[n + 1])) + 1e-9
    assert S.limit_violation(sc, msi) is None


def _write_csv(path, t, ref, with_derivatives: bool):
    cols = ["t[s]", "roll[deg]", "pitch[deg]"]
    if with_derivatives:
        cols += [
            f"{ax}{d}[{u}]"
            for ax in ("roll", "pitch")
            for d, u in (("_dot", "deg/s"), ("_ddot", "deg/s^2"), ("_dddot", "deg/s^3"))
        ]
    rows = []
    for k, tk in enumerate(t):
        row = [tk, math.degrees(ref[0, k, 0]), math.degrees(ref[0, k, 1])]
        if with_derivatives:
            row += [math.degrees(ref[n, k, j]) for j in range(2) for n in (1, 2, 3)]
        rows.append(",".join(repr(float(x)) for x in row))
    path.write_text("# a sine of 1 Hz\n" + ",".join(cols) + "\n" + "\n".join(rows) + "\n")


@pytest.mark.parametrize("with_derivatives", [True, False])
def test_a_csv_reference_is_the_trajectory_it_holds(msi, tmp_path, with_derivatives):
    """A 1 Hz sine written at 1 kHz: with its derivatives they are used as given (to interpolation); without,
    the quintic spline's agree with the analytic ones to 1e-4 of each row's peak (rate) and 1e-2 (jerk)."""
    sc = S.sine_at(msi, 1.0)
    t = np.arange(0.0, sc.duration + 1e-9, 1e-3)
    _write_csv(tmp_path / "r.csv", t, np.asarray(sc.reference(t)), with_derivatives)
    ref, line = load(str(tmp_path / "r.csv"), msi)
    assert ("given" in line) == with_derivatives and ("spline" in line) != with_derivatives
    tq = np.arange(0.2, sc.duration - 0.2, msi["control"]["sample_time"])
    a, b = np.asarray(ref.scenario.reference(tq)), np.asarray(sc.reference(tq))
    for n, tol in enumerate((1e-6, 1e-4, 1e-3, 1e-2)):
        assert np.max(np.abs(a[n] - b[n])) <= tol * np.max(np.abs(b[n])), n


@pytest.mark.parametrize(
    "body,why",
    [
        ("t[s],roll[deg]\n" + "".join(f"{k * 0.1},0\n" for k in range(8)), "missing column pitch[deg]"),
        ("t[s],roll[deg],pitch[deg],yawn[deg]\n" + "".join(f"{k * 0.1},0,0,0\n" for k in range(8)), "unknown column"),
        ("t[s],roll[deg],pitch[deg]\n" + "".join(f"{k * 0.1 + 1},0,0\n" for k in range(8)), "first time must be 0"),
        (
            "t[s],roll[deg],pitch[deg]\n0,0,0\n0.1,0,0\n0.1,0,0\n" + "".join(f"{k},0,0\n" for k in range(1, 6)),
            "increase strictly",
        ),
        ("t[s],roll[deg],pitch[deg]\n" + "".join(f"{k * 0.1},x,0\n" for k in range(8)), "not a number"),
        ("t[s],roll[deg],pitch[deg]\n" + "".join(f"{k * 0.1},nan,0\n" for k in range(8)), "not finite"),
        (
            "t[s],roll[deg],pitch[deg],roll_dot[deg/s]\n" + "".join(f"{k * 0.1},0,0,0\n" for k in range(8)),
            "give all or none",
        ),
        (
            "t[s],roll[deg],pitch[deg]\n"
            + "".join(f"{k * 0.01},{5.0 * math.sin(20 * k * 0.01)},0\n" for k in range(300)),
            "beyond limits.reference_rate_max",
        ),
    ],
)
def test_a_bad_csv_reference_is_refused_in_one_line(msi, tmp_path, body, why):
    from pmpm_codegen.errors import InputError

    (tmp_path / "r.csv").write_text(body)
    with pytest.raises(InputError) as e:
        load(str(tmp_path / "r.csv"), msi)
    assert why in str(e.value) and "\n" not in str(e.value)


def test_clamp_lets_the_controller_clamp_and_scores_against_the_reference_asked_for(msi, tmp_path, build_dir):
    """A 3 Hz, 3 deg sine is beyond the acceleration limit: refused without --clamp; with it the run goes on,
    the controller clamps the reference (REFERENCE_CLAMPED counted) and the indexes compare the posture with
    the sine asked for, which the rig cannot follow (a large error, not the small one of the clamped one)."""
    from pmpm_codegen.errors import InputError
    from pmpm_codegen.sim.experiments import run_one
    from pmpm_codegen.sim.plant_config import load_plant_config
    from pmpm_codegen.sim.runner import Simulator

    t = np.arange(0.0, 3.0, 1e-3)
    (tmp_path / "r.csv").write_text(
        "t[s],roll[deg],pitch[deg]\n"
        + "".join(f"{float(x)!r},{3.0 * math.sin(2 * math.pi * 3 * x)!r},0.0\n" for x in t)
    )
    with pytest.raises(InputError, match="reference_accel_max"):
        load(str(tmp_path / "r.csv"), msi)
    ref, line = load(str(tmp_path / "r.csv"), msi, clamp=True)
    assert "--clamp" in line and "reference_accel_max" in line
    sim = Simulator(GENERATED, build_dir)
    res, log = run_one(sim, ref.scenario, "pid", load_plant_config(None, sim.si))
    m = res["metrics"]
    assert m["status_counts"]["REFERENCE_CLAMPED"] > 100
    assert np.max(np.abs(log.yd[:, 0])) == pytest.approx(math.radians(3.0), rel=1e-3)  # scored: the sine asked for
    assert m["roll"]["eM_deg"] > 1.0


def test_status_counts_name_every_bit_and_held_samples_counts_the_hold(build_dir):
    from pmpm_codegen.sim.experiments import run_one
    from pmpm_codegen.sim.plant_config import load_plant_config
    from pmpm_codegen.sim.runner import Simulator

    sim = Simulator(GENERATED, build_dir)
    res, log = run_one(sim, "step", "arc", load_plant_config(None, sim.si))
    m = res["metrics"]
    bits = sim.status_bits()
    assert (
        {"THETA_INVALID", "REFERENCE_CLAMPED", "FAULT_HOLD", "PARAM_AT_BOUND"} <= set(m["status_counts"]) == set(bits)
    )
    for name, b in bits.items():
        assert m["status_counts"][name] == int(np.sum((log.status & b) != 0))
    assert m["held_samples"] == m["status_counts"]["FAULT_HOLD"]


def test_a_small_sweep(build_dir, tmp_path):
    """Three frequencies, three laws, one draw: the JSON layout; at 0.05 Hz every law but the DRC follows with
    gain 1 +- 2 % and phase within 2 deg; the amplitudes are the envelope's (6 deg, then what the limits allow)."""
    from pmpm_codegen.cli import main

    out = tmp_path / "sweep.json"
    assert (
        main(
            [
                "sweep",
                "--gen",
                str(GENERATED),
                "--build-dir",
                str(build_dir),
                "--frequencies",
                "0.05,0.5,2",
                "--draws",
                "1",
                "--workers",
                "1",
                "--json",
                str(out),
                "--plot",
                str(tmp_path / "sweep.png"),
            ]
        )
        == 0
    )
    r = json.loads(out.read_text())
    assert r["frequencies_hz"] == [0.05, 0.5, 2.0] and r["config_sha256"]
    assert r["amplitudes_deg"][0] == pytest.approx([6.0, 4.0], rel=1e-6) and r["amplitudes_deg"][2][0] < 3.0
    # the peak of the reference after the fade (a sample at a quarter period after the fade was not one at 1.18 Hz)
    assert r["amplitudes_deg"][1] == pytest.approx([6.0, 4.0], rel=1e-3)
    for law in ("arc", "drc", "pid"):
        d = r["laws"][law]
        assert set(d) == {"L2_deg", "eM_deg", "gain", "phase_deg", "held_samples"}
        assert all(len(d[k]) == 3 for k in d) and len(d["L2_deg"][0]) == 2
        assert all(e >= l2 for em, l2s in zip(d["eM_deg"], d["L2_deg"]) for e, l2 in zip(em, l2s))
    for law in ("arc", "pid"):
        assert r["laws"][law]["gain"][0] == pytest.approx([1.0, 1.0], abs=0.02)
        assert max(abs(p) for p in r["laws"][law]["phase_deg"][0]) < 2.0
    assert r["montecarlo"]["draws"] == 1 and (tmp_path / "sweep.png").stat().st_size > 10_000


def test_the_first_harmonic_of_a_known_sine():
    from pmpm_codegen.sim.sweep import first_harmonic

    t = np.arange(0.0, 6.0, 0.005)
    x = np.stack([0.3 * np.sin(2 * np.pi * 0.5 * t - 0.4) + 0.1, 2.0 * np.cos(2 * np.pi * 0.5 * t)], axis=1)
    a = first_harmonic(t, x, 0.5, 2.0)
    assert abs(a[0]) == pytest.approx(0.3, rel=1e-9) and np.angle(a[0] / -1j) == pytest.approx(-0.4, abs=1e-9)
    assert abs(a[1]) == pytest.approx(2.0, rel=1e-9)
