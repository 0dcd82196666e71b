"""control.hold_release = "immediate" (the variant beside the default "gradual"): the generated controller's own
branches (the law's command at once after a hold, its learning rule) on a built variant, against the independent
numpy reference controller (pmpm_codegen/reference) in closed loop on the controller's own model, every duty to
1e-9 and every status exactly, as tests/test_controller_loop.py does for the default; and the latched hold's window
(control.fault_return = "guarded"), which without the command's ramp opens at the release itself: a hold beginning
DET_RETURN_RAMP - 1 samples after it latches, one beginning DET_RETURN_RAMP samples after does not."""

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


def test_the_latch_window_starts_at_the_release(lib):
    """control.fault_return = "guarded" with the immediate release (no command ramp to hold the window open): a hold
    that begins j samples after the sample a hold ends latches exactly when j < DET_RETURN_RAMP (the window opens at
    the release: ret_n = 0 there, counted up a sample by the reference's continuity). Readings at rest (the posture
    on the reference, the pressures at the operating point: the law asks for nothing), a pressure reading 30 kPa high
    for 30 samples starting each hold (the detector's "high": a hold at its first sample)."""
    from pmpm_codegen.export.detection import return_ramp_samples

    si = lib.manifest["config"]
    nq = si["derived"]["n_q"]
    n_ramp = return_ramp_samples(si)
    p0 = np.array(si["design"]["operating_point"]["pressure_gauge"], float)
    z = np.zeros(nq)
    for j, latched in ((n_ramp - 1, True), (n_ramp, False)):
        c = lib.controller()
        holding, second, k, release = [], None, 0, None
        while k < 700:
            p = p0.copy()
            if 60 <= k < 90 or (second is not None and second <= k < second + 30):
                p[0] += 3.0e4
            c.step(np.zeros(3), p, z, z, z, z)
            holding.append(int(c.state.holding))
            if release is None and k > 60 and holding[-2] and not holding[-1]:
                release = k  # the hold's last sample (held() ends it there, and holds it once more)
                second = release + j
            k += 1
        assert release is not None and not any(holding[release + 1 : second]), (release, second)
        assert holding[second] == (lib.lib.PMPM_HOLD_LATCHED if latched else 1), (j, holding[second - 1 : second + 2])
        assert (holding[-1] == lib.lib.PMPM_HOLD_LATCHED) == latched, holding[-1]
