"""control.delay_compensation = "predict" (issue 23, item 7): the generated controller evaluates the law one sample
ahead. Checked as an identity on a built variant: the state pmpm_ctrl_step leaves (z1, tau_d, q_md) is what the
exported law pmpm_arc_step gives at the posture and rate advanced by the observer's acceleration held over a
sample and the reference advanced by its Taylor series, to 1e-12; and not what it gives at the sample's own."""

from __future__ import annotations

import numpy as np
import pytest

from .conftest import variant_library


@pytest.fixture(scope="module")
def lib(tmp_path_factory):
    return variant_library(tmp_path_factory, "predict", 'delay_compensation = "predict"')


def test_the_law_runs_one_sample_ahead(lib):
    si = lib.manifest["config"]
    nq, Ts = si["derived"]["n_q"], si["control"]["sample_time"]
    ctrl = lib.controller()
    p = np.array([2.2e5, 2.4e5, 2.0e5])
    for k in range(40):  # a moving posture and reference: the observer's rate and acceleration are not zero
        t = k * Ts
        th = 0.02 * np.array([np.sin(3 * t), np.cos(2 * t) - 1, 0.0])
        yd = [0.03 * np.sin(4 * t), -0.02 * np.sin(4 * t)]
        yd1 = [0.12 * np.cos(4 * t), -0.08 * np.cos(4 * t)]
        yd2 = [-0.48 * np.sin(4 * t), 0.32 * np.sin(4 * t)]
        yd3 = [-1.92 * np.cos(4 * t), 1.28 * np.cos(4 * t)]
        before = {f: ctrl.field(f) for f in ("beta_p", "beta_tau", "q_prev")}
        _, status = ctrl.step(th, p, yd, yd1, yd2, yd3)
    assert status & 0x7 == 0
    xe, pf, design = ctrl.field("xe"), ctrl.field("p_f"), ctrl.field("design")
    w, a = xe[3:6], xe[6:9]
    r = [np.array(v[:nq]) for v in (yd, yd1, yd2, yd3)]
    ahead = dict(
        theta=th + Ts * (w + 0.5 * Ts * a),
        theta_dot=w + Ts * a,
        theta_ddot=a,
        p=pf,
        yd=r[0] + Ts * (r[1] + 0.5 * Ts * (r[2] + Ts * r[3] / 3.0)),
        yd_dot=r[1] + Ts * (r[2] + 0.5 * Ts * r[3]),
        yd_ddot=r[2] + Ts * r[3],
        yd_dddot=r[3],
        beta_p=before["beta_p"],
        beta_tau=before["beta_tau"],
        q_prev=before["q_prev"],
        adapt=[1.0],
        design=design,
    )
    got = lib.call("pmpm_arc_step", **ahead)
    assert np.abs(a).max() > 1e-3 and np.abs(w).max() > 1e-3
    for f in ("z1", "tau_d", "q_md"):
        assert np.allclose(ctrl.field(f), got[f].ravel()[: ctrl.field(f).size], rtol=1e-12, atol=1e-15), f
    now = lib.call("pmpm_arc_step", **dict(ahead, theta=th, theta_dot=w, yd=r[0], yd_dot=r[1], yd_ddot=r[2]))
    assert not np.allclose(ctrl.field("z1"), now["z1"].ravel(), rtol=1e-6)
