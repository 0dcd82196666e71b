"""The paper-literal roll/pitch/yaw channels (configs/twisted_rpy.toml): generated, built, and equal to
the reference (n_q = 3 exercises the other shapes of the table); and refused on the symmetric rig."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from pmpm_codegen import check
from pmpm_codegen.bindings import Library
from pmpm_codegen.build import build
from pmpm_codegen.config import ConfigError, load_config_text
from pmpm_codegen.pipeline import generate, resolve
from pmpm_codegen.reference import Reference

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def rpy_lib(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("rpy")
    g = generate(ROOT / "configs" / "twisted_rpy.toml", tmp / "gen")
    assert g.manifest["config"]["derived"]["n_q"] == 3
    build(tmp / "gen", tmp / "b", run_tests=True, progress=lambda m: None)
    return Library.open(tmp / "gen", tmp / "b")


def test_twisted_rpy_matches_reference(rpy_lib):
    lib = rpy_lib
    rows = check.compare(lib, Reference(lib.manifest["config"]), lib.manifest["config"], 200, 3, "double-vs-reference")
    assert all(r.ok for r in rows), [r for r in rows if not r.ok]


def test_structural_zero_floor_covers_two_correct_implementations(rpy_lib):
    """J_p'[2,0] is zero by this rig's geometry up to a cancellation of terms of ~0.02: against mpmath at 60
    digits, the C double build and the numpy reference each err there by up to ~1e-15 of the output's largest
    entry. The check's floor (check.FLOOR_REL) must hold each within half its allowance, so that their
    difference passes whichever way the two roundings fall."""
    import mpmath as mp
    import numpy as np
    import sympy as sp

    from pmpm_codegen.model import kinematics as K

    lib = rpy_lib
    si = lib.manifest["config"]
    ref = Reference(si)
    mp.mp.dps = 60
    th = sp.symbols("t0:3", real=True)
    rot = sp.lambdify(th, K.rotation(sp.Matrix(th)), modules="mpmath")
    b, p = K.joint_positions(si)
    length = mp.mpf(si["muscle"]["nominal_length"]) + mp.mpf(si["muscle"]["fitting_length"])

    def x_m(i, t):
        d = mp.matrix(rot(*t).tolist()) * mp.matrix([float(v) for v in p[i]]) - mp.matrix([float(v) for v in b[i]])
        return length - mp.sqrt(sum(d[j] ** 2 for j in range(3)))

    def jp_dot(i, k, t, td):  # d/dt of dx_m[i]/dtheta_k
        t = tuple(mp.mpf(float(x)) for x in t)
        return sum(
            mp.diff(lambda a, b_, c: x_m(i, (a, b_, c)), t, tuple(int(m == k) + int(m == j) for m in range(3)))
            * mp.mpf(float(td[j]))
            for j in range(3)
        )

    rng = np.random.default_rng(5)
    gen = check.sampler(si, rng)
    fn = next(f for f in lib.manifest["functions"] if f["name"] == "pmpm_actuator")
    err_c = err_r = largest = 0.0
    for _ in range(30):
        args = [gen[q["name"]]() for q in fn["inputs"]]
        c = np.asarray(lib.call("pmpm_actuator", *args)["Jp_dot"]).reshape(-1)
        r = np.asarray(ref.actuator(*args)["Jp_dot"]).reshape(-1)
        exact = float(jp_dot(2, 0, args[0], args[1]))
        err_c, err_r = max(err_c, abs(c[6] - exact)), max(err_r, abs(r[6] - exact))
        largest = max(largest, float(np.max(np.abs(r))))
    allowed = check.TOL_DOUBLE * check.FLOOR_REL * largest
    print(f"J_p'[2,0]: C {err_c:.3g}, reference {err_r:.3g} from exact; allowed difference {allowed:.3g}")
    assert 0 < err_c <= 0.5 * allowed and err_r <= 0.5 * allowed, (err_c, err_r, allowed)


def test_rpy_refused_on_the_symmetric_rig():
    text = (ROOT / "configs" / "default.toml").read_text()
    text = text.replace('channels = "roll_pitch_pretension"', 'channels = "roll_pitch_yaw"')
    text = re.sub(r"(?m)^d_p_max = \[[^\]]*\]", "d_p_max = [3.0, 3.0, 3.0]", text)
    text = re.sub(r"(?m)^eps2 = \[[^\]]*\]", "eps2 = [1.0, 1.0, 1.0]", text)
    text = re.sub(r"(?m)^amplitude_deg = \[[^\]]*\]", "amplitude_deg = [6.0, -4.0, 2.0]", text)
    with pytest.raises(ConfigError) as e:
        resolve(cfg=load_config_text(text))
    assert e.value.field == "control.channels" and "cond" in e.value.reason


def test_twisted_rpy_firmware_within_the_budget(rpy_lib, tmp_path):
    """Issue 10: configs/twisted_rpy.toml within the default's firmware budget (tools.BUDGET: controller + model
    <= 20 KiB, RAM + stack <= 1.5 KiB, <= 3,500 instructions a step in the worst case), its replay under QEMU
    matching the host double build. Measured: 20,474 B, 628 + 856 = 1,484 B, exact worst 3,489 (of every replayed
    step, the block trace; the SysTick reading with its 40-instruction tick said at most 3,520).
    If it fails, the numbers are in the assertion (do not loosen it here)."""
    from pmpm_codegen import firmware as fw

    from .test_firmware import _need_toolchain

    _need_toolchain()
    rep = fw.run_firmware(
        rpy_lib.gen_dir, tmp_path / "m4f", host_build_dir=Path(rpy_lib.gen_dir).parent / "b", progress=lambda m: None
    )
    figures = {
        "controller_model_flash": rep["size"]["per_component"]["flash"][fw.CONTROLLER_MODEL],
        "ram_total": rep["ram_total_bytes"],
        "instructions": rep["instructions_per_step"]["worst_upper_bound"],
    }
    assert rep["ok"], rep["comparison"]
    assert all(rep["budget_met"].values()), (rep["budget_met"], figures)
