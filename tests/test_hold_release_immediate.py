"""control.hold_release = "immediate" (the variant beside the default "gradual"): the generated controller's own
branches (the law's command at once after a hold, its learning rule) on a built variant, against the independent
numpy reference controller (pmpm_codegen/reference) in closed loop on the controller's own model, every duty to
1e-9 and every status exactly, as tests/test_controller_loop.py does for the default."""

from __future__ import annotations

import numpy as np
import pytest

from pmpm_codegen.reference import Reference, ReferenceController, plant_rk4
from pmpm_codegen.sim.trajectory import smooth_step

from .conftest import variant_library


@pytest.fixture(scope="module")
def lib(tmp_path_factory):
    return variant_library(tmp_path_factory, "immediate", 'hold_release = "immediate"')


def test_immediate_release_matches_the_numpy_controller(lib):
    """A 4 deg / -3 deg smooth step, fault-free (the numpy reference has no fault detector): the C and the numpy
    reference agree on every duty and status; the estimates adapted (the variant's learning rule lets a fault-free
    sample learn) and the posture reached the goal."""
    si = lib.manifest["config"]
    assert si["control"]["hold_release"] == "immediate"
    ref = Reference(si)
    nq, Ts = si["derived"]["n_q"], si["control"]["sample_time"]
    c_ctrl, r_ctrl = lib.controller(), ReferenceController(si)
    p0 = np.array(si["design"]["operating_point"]["pressure_gauge"], float)
    x = np.concatenate([np.zeros(6), p0])
    u = np.zeros(6)
    beta0 = c_ctrl.field("beta_p").copy()
    worst = 0.0
    for k in range(int(3.0 / Ts)):
        r = smooth_step(k * Ts, np.zeros(nq), np.radians([4.0, -3.0, 0.0][:nq]), 1.0, 0.2)
        theta, p = x[0:3].copy(), x[6:9].copy()
        duty_c, st_c = c_ctrl.step(theta, p, *r)
        out = r_ctrl.step(theta, p, *r)
        assert st_c == out["status"], (k, hex(st_c), hex(out["status"]))
        worst = max(worst, float(np.max(np.abs(duty_c - out["duty"]))))
        for _ in range(10):
            x = plant_rk4(ref, x, u, Ts / 10)
        u = duty_c
    assert worst < 1e-9, worst
    assert np.max(np.abs(c_ctrl.field("beta_p") - beta0)) > 0
    assert np.all(np.abs(np.degrees(x[0:nq]) - [4.0, -3.0, 0.0][:nq]) < 0.1), np.degrees(x[0:nq])
