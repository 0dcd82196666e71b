"""The posture predicted from the measured pressures (control.angle_predictor, export/detection.py predictor_band; issue
20 item 3) against the numpy oracle (reference/predictor.py) and against its own computed bound.

- the band's constants from the declared bounds, recomputed in numpy (Ts^2 I_c0^-1 from the oracle's inertia, the
  readings' 2 q + z sqrt(6) sigma): 1e-12 relative;
- the C's prediction and motion band along the closed loop of test_controller_loop (the controller's own model as the
  plant, a NaN burst midway): the C's det_pred and det_env against the oracle fed with the numpy controller's x3 and
  observer: 1e-9 rad and 1e-9 N m; no angle fault on the fault-free loop;
- the physics limit: a reading frozen on a platform moving at 1.05 v_min (frozen_min_speed) is found at the first frozen
  sample; at 0.95 v_min the predictor does not part (the reading is one the declared plant can give) and no fault is
  raised within 50 ms;
- a drift faster than v_min (the campaign's angle_drift_fast) is found at its first sample in the closed loop.
"""

from __future__ import annotations

import numpy as np
import pytest

from pmpm_codegen.export import detection
from pmpm_codegen.reference import PosturePredictor, Reference, ReferenceController, plant_rk4
from pmpm_codegen.shared import Status
from pmpm_codegen.sim.trajectory import smooth_step

POSTURE_FAULT = int(Status.POSTURE_FAULT)


def test_predictor_constants_are_the_declared_bounds(si):
    ref = Reference(si)
    nq = si["derived"]["n_q"]
    Ts = si["control"]["sample_time"]
    c = detection.predictor_context(si)
    want = Ts * Ts * np.linalg.inv(ref.inertia(np.zeros(3))[:nq, :nq])
    got = np.array(c["det_pred_m"]).reshape(nq, nq)
    assert np.allclose(got, want, rtol=1e-12, atol=1e-12 * np.abs(want).max())
    assert c["det_pred_gain"] == pytest.approx(np.abs(want).sum(axis=1).max(), rel=1e-12)
    q, s = np.radians(0.0055), np.radians(0.006)
    assert c["det_pred_reading"] == pytest.approx(2 * q + 6 * np.sqrt(6) * s, rel=1e-12)
    # the physics limit: v_min = band / Ts; quiet motion (the torque band d_p_max) and full motion (d_p + D_f + d_p)
    band = c["det_pred_gain"] * max(si["design"]["d_p_max"]) + c["det_pred_reading"]
    assert detection.frozen_min_speed(si) == pytest.approx(band / Ts, rel=1e-12)
    assert 0.5 < detection.frozen_min_speed(si) < si["limits"]["reference_rate_max"]
    full = detection.tau_abs(si) + detection.context(si)["det_motion"]
    assert detection.frozen_min_speed(si, full) > si["limits"]["reference_rate_max"]


def test_c_prediction_matches_the_oracle_in_closed_loop(lib, ref):
    si = lib.manifest["config"]
    nq = si["derived"]["n_q"]
    Ts = si["control"]["sample_time"]
    c_ctrl = lib.controller()
    r_ctrl = ReferenceController(si)
    oracle = PosturePredictor(ref, si)
    p0 = np.array(si["design"]["operating_point"]["pressure_gauge"])
    x = np.concatenate([np.zeros(6), p0])
    u = np.zeros(6)
    goal = np.radians([6.0, -4.0, 0.0])[:nq]
    worst_pred = worst_env = 0.0
    start = True
    judged = 0
    for k in range(int(3.0 / Ts)):
        r = smooth_step(k * Ts, np.zeros(nq), goal, 1.0, 0.2)
        theta, p = x[0:3].copy(), x[6:9].copy()
        if 300 <= k < 304:  # a NaN burst: rejected samples, the detector restarts
            theta[0] = np.nan
        duty_c, st_c = c_ctrl.step(theta, p, *r)
        out_r = r_ctrl.step(theta, p, *r)
        assert st_c & POSTURE_FAULT == 0, (k, st_c)
        if "x3" in out_r:
            parted, _, _ = oracle.step(theta, out_r["x3"], out_r["xe"], out_r["yd_ddot_law"], start)
            judged += not start
            assert not parted, k
            start = False
            worst_pred = max(worst_pred, float(np.max(np.abs(c_ctrl.field("det_pred")[:nq] - oracle.pred))))
            worst_env = max(worst_env, abs(c_ctrl.state.det_env - oracle.E))
        else:
            start = True
        for _ in range(10):
            x = plant_rk4(ref, x, u, Ts / 10)
        u = duty_c
    assert judged > 500
    assert worst_pred < 1e-9, worst_pred
    assert worst_env < 1e-9, worst_env


def _frozen_on_a_ramp(ref, si, speed: float, n_freeze: int = 60, n_after: int = 10):
    """The oracle's predictor on a platform moving at ``speed`` (rad/s, roll) as Eq. 1 says it does, x3 = c_s0 v plus a
    constant load, the observer on it, the reading rounded to the encoder's counts (no noise) and frozen from sample
    ``n_freeze`` on: per sample after the freeze, |y - prediction| / band; and the largest ratio before."""
    nq = si["derived"]["n_q"]
    Ts = si["control"]["sample_time"]
    q = np.radians(detection.SENSOR["angle_resolution_deg"])
    pred = PosturePredictor(ref, si)
    w = np.zeros(nq)
    w[0] = speed
    x3 = np.zeros(3)
    x3[:nq] = pred.c_s0 * w + np.array([0.4, -0.3])[:nq]
    out, before, held = [], 0.0, None
    for k in range(n_freeze + n_after):
        th = np.zeros(3)
        th[0] = -0.13 + speed * Ts * k
        y = np.round(th / q) * q
        if k == n_freeze:
            held = y[0]
        if held is not None:
            y[0] = held
        xe = np.concatenate([th, np.concatenate([w, [0.0] * (3 - nq)]), np.zeros(3)])
        parted, resid, band = pred.step(y, x3, xe, np.zeros(nq), k == 0)
        ratio = float(np.max(np.abs(resid))) / band
        if k > n_freeze:
            out.append((parted, ratio))
        elif k > 1:
            before = max(before, ratio)
    return out, before


@pytest.mark.parametrize("ratio", [1.05, 0.95])
def test_a_frozen_reading_is_found_at_once_above_the_limit_and_not_below(ref, si, ratio):
    """The physics limit, the band computed by detection.py, on the oracle (which the C matches, above): a frozen
    reading's second difference is -v Ts, its last step undone; above v_min = band / Ts it parts from the prediction at
    the first frozen sample, below it the reading is one the declared plant can produce (the platform stopped within one
    sample by the friction bound), and nothing parts within 50 ms."""
    v_min = detection.frozen_min_speed(si)
    Ts = si["control"]["sample_time"]
    after, before = _frozen_on_a_ramp(ref, si, ratio * v_min)
    assert before < 0.1, before  # the ramp is what the model predicts (the counts' rounding only)
    if ratio > 1:
        assert after[0][0] and after[0][1] > 1.0, after[:3]
    else:
        assert not any(p for p, _ in after[: int(0.05 / Ts)]), after
        assert after[0][1] == pytest.approx(ratio * v_min * Ts / pred_band(si), abs=0.05)


def pred_band(si):
    return detection.predictor_band(si, detection.tau_abs(si))


def test_a_fast_drift_is_found_at_its_first_sample(build_dir):
    """angle_drift_fast (faults.DRIFT_FAST_DEG_S, above v_min) in the closed loop of the fault campaign: found at its
    first sample (5 ms) by every law; the torque residual alone took 6 - 7 samples (measured), the 2 deg/s drift
    0.76 - 1.01 s."""
    from pmpm_codegen.sim import faults as F
    from pmpm_codegen.sim.plant_config import load_plant_config
    from pmpm_codegen.sim.workers import _simulator

    from .conftest import GENERATED

    s = _simulator(str(GENERATED), str(build_dir))
    assert np.radians(F.DRIFT_FAST_DEG_S) > detection.frozen_min_speed(s.si)
    plant = load_plant_config(None, s.si)
    fault = F.Fault("angle_drift_fast", 3.0, 1.0)
    for law in ("arc", "drc", "pid"):
        row = F.assess(F.run_fault(s, law, plant, fault, 5.0), fault, s.si, law)
        assert row["detected"] and row["detect_samples"] <= 1, row
        assert not row["false_alarm"] and row["safe"], row


def test_report_raises_the_bit_alone_and_hold_holds_at_once(build_dir, tmp_path_factory):
    """control.angle_predictor: "report" (the default) raises POSTURE_FAULT at the fast drift's first sample and leaves
    the command to the other residuals (no FAULT_HOLD there); "hold" (the default config with the option set, generated
    and built here) also starts the hold at that sample."""
    from pmpm_codegen.build import ensure_built
    from pmpm_codegen.config import ANGLE_PREDICTOR_DEFAULT
    from pmpm_codegen.pipeline import generate
    from pmpm_codegen.sim import faults as F
    from pmpm_codegen.sim.plant_config import load_plant_config
    from pmpm_codegen.sim.runner import Simulator
    from pmpm_codegen.sim.workers import _simulator

    from .conftest import GENERATED, ROOT

    assert ANGLE_PREDICTOR_DEFAULT == "report"
    tmp = tmp_path_factory.mktemp("hold")
    text = (
        (ROOT / "configs" / "default.toml").read_text().replace("[control]\n", '[control]\nangle_predictor = "hold"\n')
    )
    (tmp / "hold.toml").write_text(text)
    generate(tmp / "hold.toml", tmp / "gen")
    ensure_built(tmp / "gen", tmp / "b", lambda m: None)
    fault = F.Fault("angle_drift_fast", 3.0, 1.0)
    for sim, hold in (
        (_simulator(str(GENERATED), str(build_dir)), False),
        (Simulator(str(tmp / "gen"), str(tmp / "b")), True),
    ):
        plant = load_plant_config(None, sim.si)
        log = F.run_fault(sim, "arc", plant, fault, 4.5)
        k = int(np.argmax(log["t"] >= fault.onset_s)) + 1  # the first drifting sample
        st = int(log["status"][k])
        assert st & POSTURE_FAULT, hex(st)
        assert bool(st & F.FAULT_HOLD) == hold, hex(st)
