"""observer.pressure_model = "eq4" (issue 23, item 7): the pressure filter predicts each muscle's change over the last
sample with Eq. 4 before it corrects toward the reading, p_f = p_f^- + a (p - p_f^-), p_f^- = p_f + Ts p_dot. Checked on
a built variant against Eq. 4 evaluated here in numpy from the model's volume and the valve's flow (the detector's
constants: the kinematics linearised at home), to 1e-9 relative; and the default build's filter is the plain one."""

from __future__ import annotations

import numpy as np
import pytest

from pmpm_codegen.bindings import Library
from pmpm_codegen.pipeline import resolve

from .conftest import ROOT, variant_library


@pytest.fixture(scope="module")
def lib(tmp_path_factory):
    return variant_library(tmp_path_factory, "eq4", 'pressure_model = "eq4"')


def _eq4_change(si, c, theta, theta_dot, p_prev, q):
    """Ts p_dot of Eq. 4 per muscle: (Ts lambda_b R T q - Ts lambda_a p_abs V') / V, V = VK (1 - eps)(1 - (1 - eps)^2
    cos^2 a0) + V_dead, eps = eps0 + J_p0 theta / L0 (the detector's linearised kinematics)."""
    Ts = si["control"]["sample_time"]
    lam_a, lam_b = si["nominal"]["lambda_a"], si["nominal"]["lambda_b"]
    R, T = si["air"]["gas_constant"], si["air"]["temperature"]
    jpl = np.array(c["det_jpl"]).reshape(3, 3)
    one = np.array(c["det_one0"]) - jpl @ theta
    eps_dot = jpl @ theta_dot
    vk, cos2 = c["det_vk"], c["det_cos2"]
    V = vk * one * (1 - one**2 * cos2) + c["det_vdead"]
    dV_deps = -vk * (1 - 3 * one**2 * cos2)  # d/d eps of VK (1 - eps)(1 - (1 - eps)^2 cos2)
    p_abs = p_prev + si["air"]["atmospheric_pressure"]
    return (Ts * lam_b * R * T * q - Ts * lam_a * p_abs * dV_deps * eps_dot) / V


def test_the_filter_predicts_with_eq4(lib):
    from pmpm_codegen.export import detection

    si = lib.manifest["config"]
    c = detection.context(resolve(ROOT / "configs" / "default.toml").si)
    nq, Ts = si["derived"]["n_q"], si["control"]["sample_time"]
    a = si["observer"]["pressure_filter"]
    ctrl = lib.controller()
    rng = np.random.default_rng(3)
    checked = 0
    for k in range(60):
        t = k * Ts
        th = 0.03 * np.array([np.sin(3 * t), np.cos(2 * t) - 1, 0.0])
        p = np.array([2.2e5, 2.4e5, 2.0e5]) + 2e4 * np.sin(5 * t + np.arange(3)) + rng.normal(0, 300, 3)
        yd = [0.03 * np.sin(4 * t), -0.02 * np.sin(4 * t)]
        yd1 = [0.12 * np.cos(4 * t), -0.08 * np.cos(4 * t)]
        before = {f: ctrl.field(f).copy() for f in ("p_f", "det_q", "det_p_prev")}
        _, status = ctrl.step(th, p, yd, yd1, [0.0] * nq, [0.0] * nq)
        assert status & 0x7 == 0
        if k < 3 or status & 0x40:  # the filter restarts with the observer
            continue
        xe = ctrl.field("xe")  # the observer's rate of this sample (updated before the filter)
        pred = _eq4_change(si, c, th, xe[3:6], before["det_p_prev"], before["det_q"][3:6])
        want = before["p_f"] + pred
        want = want + a * (p - want)
        assert np.allclose(ctrl.field("p_f"), want, rtol=1e-9, atol=1e-6), k
        assert np.abs(pred).max() > 10.0  # the prediction is not nothing (Pa)
        checked += 1
    assert checked > 50


def test_the_default_filter_does_not_predict(build_dir):

    lib = Library.open(ROOT / "generated", build_dir)
    si = lib.manifest["config"]
    assert si["observer"].get("pressure_model", "none") == "none"
    nq = si["derived"]["n_q"]
    a = si["observer"]["pressure_filter"]
    ctrl = lib.controller()
    th = np.zeros(3)
    for k in range(10):
        p = np.array([2.2e5, 2.4e5, 2.0e5]) + 1e3 * k
        before = ctrl.field("p_f").copy()
        _, status = ctrl.step(th, p, [0.0] * nq, [0.0] * nq, [0.0] * nq, [0.0] * nq)
        if k > 2 and not status & 0x40:
            assert np.allclose(ctrl.field("p_f"), before + a * (p - before), rtol=1e-12)
