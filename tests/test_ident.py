"""Identification (issue 9): the exported regressors against the model, the log formats and their errors,
and the round trip: logs simulated on the truth plant -> identify -> truth inside the intervals ->
generate -> the ARC on the truth plant at least as accurate as with the default config."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from pmpm_codegen.errors import InputError
from pmpm_codegen.ident import experiments as X
from pmpm_codegen.ident import fit as F
from pmpm_codegen.ident import logs as L
from pmpm_codegen.model import identification as idm
from pmpm_codegen.sim.plant_config import load_plant_config

from .conftest import GENERATED, ROOT


@pytest.fixture(scope="module")
def plant(si):
    return load_plant_config(None, si)


def _truth_force(si, plant):
    m, t = si["muscle"], plant.truth
    return [
        t["force_scale"] * m["force_a"],
        t["force_scale"] * m["force_b"],
        m["force_k"],
        *[t["rubber_scale"] * c for c in m["rubber_force"]],
    ]


# --- the regressors are the model's ---------------------------------------------------------------------


def test_force_regressor_is_eq2_and_its_partials(si, lib):
    """At the config's coefficients pmpm_id_force equals the exported pmpm_muscle_force (C, from Eq. 2),
    and dF/dprm equals central differences (tolerance 1e-7 relative)."""
    f = F.functions(si)["pmpm_id_force"]
    rng = np.random.default_rng(3)
    prm = np.array(F.base_force_params(si))
    L0 = si["muscle"]["nominal_length"]
    for _ in range(20):
        eps, p = rng.uniform(0.0, 0.25), rng.uniform(0.0, 5e5)
        Fm, dF = (np.asarray(v).ravel() for v in f(eps, p, prm))
        c = lib.call("pmpm_muscle_force", np.full(3, eps * L0), np.full(3, p))
        assert abs(Fm[0] - c["F_m"][0]) <= 1e-9 * max(1.0, abs(c["F_m"][0]))
        for j in range(6):
            h = 1e-6 * max(abs(prm[j]), 1e-3)
            e = np.zeros(6)
            e[j] = h
            fd = (float(f(eps, p, prm + e)[0]) - float(f(eps, p, prm - e)[0])) / (2 * h)
            assert abs(dF[j] - fd) <= 1e-7 * max(1.0, abs(fd)), (j, dF[j], fd)


def test_flow_regressor_is_eq3(si, lib):
    """A_e pmpm_id_flow(p_s, p, 1) is the exported inlet flow gain (where not floored), and the bench's
    numpy flow function (written independently) agrees with it to 1e-12."""
    f = F.functions(si)["pmpm_id_flow"]
    air = si["air"]
    ps = si["derived"]["supply_pressure_abs"]
    for p in np.linspace(0.0, 4.5e5, 10):
        k_in = lib.call("pmpm_flow_gain", np.full(3, p))["Kq_in"][0]
        reg = float(f(ps, p + air["atmospheric_pressure"], 1.0))
        assert abs(si["valve"]["effective_area"] * reg - k_in) <= 1e-12 * k_in
        ind = (
            ps
            * X.flow_psi((p + air["atmospheric_pressure"]) / ps, air["kappa"], air["gas_constant"])
            / math.sqrt(air["temperature"])
        )
        assert abs(ind - reg) <= 1e-12 * reg


def test_rig_regressor_columns(si, lib):
    """Columns of pmpm_id_rig against the exported model blocks: inertia = I_p theta'', damping =
    G^T diag(G theta') e_j, the measured side = J_p^T F_m(p), dtau/dp = central differences."""
    rf = F.rig_functions(si)
    rng = np.random.default_rng(5)
    names = [n for n, _, _ in idm.rig_params(2)]
    for _ in range(5):
        th = np.r_[rng.uniform(-0.1, 0.1, 2), 0.0][None, :]
        thd, thdd = rng.normal(0, 0.3, (1, 3)), rng.normal(0, 2.0, (1, 3))
        p = rng.uniform(1e5, 4e5, (1, 3))
        z = rng.uniform(-1, 1, (1, 3))
        tau, Y = rf.evaluate(th, thd, thdd, p, z, None, 5e-3)
        Ip = lib.call("pmpm_inertia", th[0])["I_p"]
        np.testing.assert_allclose(Y[0, :, names.index("inertia_scale")], (Ip @ thdd[0])[:2], rtol=1e-12, atol=1e-15)
        kin = lib.call("pmpm_kinematics", th[0])
        G, Jp = kin["G"], kin["J_p"]
        for j in range(3):
            np.testing.assert_allclose(
                Y[0, :, names.index(f"c_s{j}")], (G.T @ np.diag(G @ thd[0]) @ np.eye(3)[j])[:2], rtol=1e-12, atol=1e-15
            )
        np.testing.assert_allclose(Y[0, :, names.index("hysteresis_force")], (Jp.T @ z[0])[:2], rtol=1e-12, atol=1e-15)
        Fm = lib.call("pmpm_muscle_force", kin["x_m"], p[0])["F_m"]
        np.testing.assert_allclose(tau[0], (Jp.T @ Fm)[:2], rtol=1e-11, atol=1e-9)
        for i in range(3):
            e = np.zeros((1, 3))
            e[0, i] = 10.0
            fd = (
                rf.evaluate(th, thd, thdd, p + e, z, None, 5e-3)[0]
                - rf.evaluate(th, thd, thdd, p - e, z, None, 5e-3)[0]
            ) / 20.0
            rf.evaluate(th, thd, thdd, p, z, None, 5e-3)
            np.testing.assert_allclose(rf.dtau_dp[0, :, i], fd[0], rtol=1e-7, atol=1e-12)


def test_identifiability_names_the_collinear_pair():
    rng = np.random.default_rng(0)
    a = rng.normal(size=200)
    Y = np.column_stack([a, 2 * a + 1e-9 * rng.normal(size=200), rng.normal(size=200)])
    keep, dropped, cond_all, cond, _rank = F.identifiability(Y, ["x", "y", "w"], ["x", "w", "y"], 1e3)
    assert keep == [0, 2] and dropped[0]["fixed"] == "y" and "x" in dropped[0]["combination"]
    assert cond_all > 1e6 and cond < 10


# --- logs and their errors -------------------------------------------------------------------------------


def _write(path, text):
    path.write_text(text)
    return path


@pytest.mark.parametrize(
    "text, needle",
    [
        ("pressure[Pa],force[N]\n1,2\n", "missing column contraction[-] or length[m]"),
        ("contraction[-],pressure[bar],force[N]\n0.1,2,3\n", "column pressure is in [bar], expected [Pa]"),
        ("contraction[-],pressure[Pa],force[N]\n" + "0.1,2e5,300\n" * 30 + "0.1,nan,3\n", "line 32, column pressure"),
        ("contraction[-],pressure[Pa],force[N]\n" + "0.1,2e5,300\n" * 5, "5 rows, a static log needs at least 20"),
        ("contraction[-],pressure[Pa],force[N]\n" + "0.1,2e5,abc\n" * 30, "'abc' is not a number"),
        ("contraction,pressure[Pa],force[N]\n1,2,3\n", "is not name[unit]"),
    ],
)
def test_bad_static_log(tmp_path, text, needle):
    with pytest.raises(InputError) as e:
        L.read(_write(tmp_path / "s.csv", text), "static")
    assert needle in str(e.value) and "s.csv" in str(e.value)


def test_no_excitation_is_refused(tmp_path, si, plant):
    """One contraction only: the force regressor is rank deficient and the fit says so; a rig at rest too."""
    cols = X.static_test(si, plant, np.random.default_rng(1))
    one = np.isclose(cols["contraction"], cols["contraction"][0], atol=1e-3)
    path = L.write(tmp_path / "s.csv", "static", {k: v[one] for k, v in cols.items()})
    with pytest.raises(InputError, match=r"no excitation: the force regressor has rank"):
        F.fit_static(L.read(path, "static"), si)
    n = 2000
    rest = {k: np.zeros(n) for k, _ in L.FORMATS["rig"]["required"]}
    rest["t"] = np.arange(n) * 0.005
    rest["sample"] = np.arange(n)
    for i in (1, 2, 3):
        rest[f"p{i}"] = np.full(n, 2.5e5)
    path = L.write(tmp_path / "r.csv", "rig", rest)
    with pytest.raises(InputError, match=r"no excitation"):
        F.fit_rig(L.read(path, "rig"), si)


def test_identify_cli_bad_log_exits_2_and_writes_nothing(tmp_path):
    bad = _write(tmp_path / "flow.csv", "p_up[Pa],p_down[Pa],duty[-]\n1,2,3\n")
    out = tmp_path / "out.toml"
    out.write_text("# keep me\n")
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "pmpm_codegen",
            "identify",
            "--flow",
            str(bad),
            "--out",
            str(out),
            "--json",
            str(tmp_path / "r.json"),
        ],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and "flow.csv: missing column mass_flow[kg/s]" in proc.stderr
    assert "Traceback" not in proc.stderr
    assert out.read_text() == "# keep me\n" and not (tmp_path / "r.json").exists()


# --- bench tests: the truth inside the intervals ------------------------------------------------------------


def test_static_and_flow_recover_the_truth(si, plant):
    rng = np.random.default_rng(11)
    st = F.fit_static(L.Log("static", "static.csv", X.static_test(si, plant, rng), []), si)
    truth = _truth_force(si, plant)
    for (name, p), t in zip(st.parameters.items(), truth):
        assert abs(p["value"] - t) <= p["ci95"], (name, p, t)
    assert st.extra["residual_rms_of_range"] <= 0.02  # the aim: 2 % RMS of the force range
    fl = F.fit_flow(L.Log("flow", "flow.csv", X.flow_test(si, plant, rng), []), si)
    a = fl.parameters["effective_area"]
    assert abs(a["value"] - plant.truth["area_scale"] * si["valve"]["effective_area"]) <= a["ci95"]
    assert 0.3 < fl.parameters["iso6358_b"]["value"] < 0.6  # Richer & Hurmuzlu's P_cr is 0.528


# --- the rig: excitation, C program, round trip ------------------------------------------------------------


def test_excitation_within_workspace_and_limits(si):
    ex = X.design_excitation(si)
    r = ex.reference(np.arange(0.0, ex.duration, 1e-3))
    ws = np.radians(np.array(si["limits"]["angle_reject_deg"]))
    half = np.min(np.abs(np.array(si["derived"]["workspace"][:2])), axis=1)
    lim = si["limits"]
    assert np.all(np.abs(r[0]).max(axis=0) <= 0.6 * half + 1e-12) and np.all(np.abs(r[0]) < ws)
    for k, key in ((1, "reference_rate_max"), (2, "reference_accel_max"), (3, "reference_jerk_max")):
        assert np.abs(r[k]).max() <= 0.6 * lim[key] * (1 + 1e-9)
    assert np.allclose(r[:, 0], 0.0)  # from rest: the fade-in
    Y = X.excitation_regressor(si, ex, 5e-3, 1e-3, si["control"]["sample_time"])
    names = [n for n, _, _ in idm.rig_params(2)]
    _keep, dropped, *_ = F.identifiability(Y.reshape(-1, len(names)), names, list(F.RIG_PRIORITY), 1e3)
    assert [d["fixed"] for d in dropped] == ["friction_viscous"]  # collinear with c_s, and named


def test_multisine_program_in_c_matches_python(lib, tmp_path, si):
    """pmpm_traj_eval of a multisine equals the Python reference; the --firmware-program file compiles
    into main.c's place and evaluates to the same reference (1e-12)."""
    from pmpm_codegen.ident.workflow import write_firmware_program

    ffi, c = lib.ffi, lib.lib
    ex = X.design_excitation(si)
    traj = ffi.new("pmpm_traj_t *")
    traj.kind = c.PMPM_TRAJ_MULTISINE
    traj.period, traj.fade, traj.n_sines = ex.period, ex.fade, len(ex.harmonics)
    for h in range(len(ex.harmonics)):
        traj.harmonic[h] = float(ex.harmonics[h])
        for j in range(2):
            traj.sine_amplitude[h][j] = ex.amplitude[h, j]
            traj.sine_phase[h][j] = ex.phase[h, j]
    out = ffi.new("pmpm_real[8]")
    ts = np.linspace(0.0, 30.0, 601)
    worst = 0.0
    for t in ts:
        c.pmpm_traj_eval(traj, t, out)
        worst = max(worst, float(np.abs(np.array(ffi.unpack(out, 8)).reshape(4, 2) - ex.reference(t)).max()))
    assert worst <= 1e-12 * max(1.0, float(np.abs(ex.reference(ts)).max())), worst
    prog = write_firmware_program(si, ex, tmp_path / "excitation.c")
    main = tmp_path / "probe.c"
    main.write_text(
        '#include <stdio.h>\n#include PMPM_PROGRAM_FILE\nint main(void){pmpm_real r[8];int i;'
        'pmpm_traj_eval(&pmpm_program,(pmpm_real)7.25,r);for(i=0;i<8;++i)printf("%.17g\\n",(double)r[i]);return 0;}\n'
    )
    exe = tmp_path / "probe"
    cmd = [
        "cc",
        "-std=c99",
        "-Wall",
        "-Wextra",
        "-Werror",
        f"-I{GENERATED / 'include'}",
        f'-DPMPM_PROGRAM_FILE="{prog}"',
        str(main),
        str(GENERATED / "src" / "pmpm_trajectory.c"),
        "-o",
        str(exe),
        "-lm",
    ]
    subprocess.run(cmd, check=True)
    got = np.array(
        [float(x) for x in subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout.split()]
    )
    np.testing.assert_allclose(got.reshape(4, 2), ex.reference(7.25), rtol=1e-6, atol=1e-9)  # %.6g literals in the file


def test_round_trip(tmp_path, build_dir):
    """Logs simulated on the truth plant (noise on) -> identify -> every identifiable parameter within its
    95 % interval of the truth -> generate -> the ARC on the truth plant at least as accurate (step + sine
    L2[e] over roll and pitch, the campaign's cost) as with the default config.

    The truth of the rig parameters is the model class's (pmpm_codegen/ident/roundtrip.py): the same fit
    on a noise-free run with the plant's true force map; the static and flow truths are the plant's own.
    """
    from pmpm_codegen.ident.roundtrip import RIG_CHECKED, round_trip

    r = round_trip(GENERATED, build_dir, tmp_path, progress=lambda m: None)
    rep = r["identify"]
    for key in ("parameters", "residual_rms", "condition_number", "config"):
        assert key in rep
    assert json.loads((tmp_path / "identify.json").read_text())["config"] == str(tmp_path / "identified.toml")
    rows = {x["name"]: x for x in r["parameters"]}
    for name in [n for n, _, _ in idm.FORCE_PARAMS] + ["effective_area", *RIG_CHECKED]:
        assert rows[name]["checked"] and rows[name]["within_ci95"], rows[name]
    assert rep["parameters"]["friction_viscous"].get("fixed")
    assert any(u["fixed"] == "friction_viscous" for u in rep["unidentifiable"])
    assert "I: identified from static.csv" in (tmp_path / "identified.toml").read_text()
    assert r["arc_cost"]["ratio"] <= 1.0, r["arc_cost"]


def test_simulate_writes_a_rig_log(tmp_path, build_dir):
    path = tmp_path / "run.csv"
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "pmpm_codegen",
            "simulate",
            "--gen",
            str(GENERATED),
            "--build-dir",
            str(build_dir),
            "--scenario",
            "step",
            "--log",
            str(path),
        ],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert proc.returncode == 0, proc.stderr
    log = L.read(path, "rig")
    assert len(log) == round(12.0 / 0.005) + 1 and np.max(np.abs(log["roll"])) > np.radians(5.0)


def test_identification_docs_are_fresh():
    """docs/identification.md and docs/ident/roundtrip.json were made from this config and this plant
    (rerun `python -m pmpm_codegen.ident.roundtrip --json docs/ident/roundtrip.json --markdown
    docs/identification.md --plot docs/img/identify.png` when this fails)."""
    from pmpm_codegen.ident.roundtrip import markdown, sources

    r = json.loads((ROOT / "docs" / "ident" / "roundtrip.json").read_text())
    assert r["sources"] == sources(GENERATED), "docs/ident/roundtrip.json is stale"
    assert (ROOT / "docs" / "identification.md").read_text() == markdown(r)
