"""The reference waits at the measured posture while one muscle is short (control.fault_reference = "posture", the
default; templates/src/pmpm_controller.c.j2 wait_short; docs/design-notes.md, "The reference waits while a muscle is
short").

- the stage, on the generated C controller (lib) driven sample by sample: while the last sample's status carries
  PRESSURE_FAULT (set by hand, as the detector would), the law's reference (pmpm_ctrl_t.yd_prev, the reference the
  law used) is the posture measured when the bit rose, exactly, however the reading moves on; when the bit clears
  it returns to the commanded one from rest, each sample's change within the return's limit growing from 0 to
  limits.reference_rate_max Ts (the commanded reference constant: exact bound, 1e-15 rad of rounding), and reaches
  it exactly; with fault_hold = 0 (report
  only) or POSTURE_FAULT alone it does not wait;
- closed loop: muscle 0's inlet stuck closed for 1 s from 8 s into the sine, the PID with the hold on: the platform's
  peak rate below half limits.reference_rate_max (measured 1.184 -> 0.176 rad/s; 1.136 -> 0.162 with the shut-off
  valve: the campaign's unsafe run before);
- control.fault_reference is one of FAULT_REFERENCES: another value names the field and exits 2.
"""

from __future__ import annotations

import numpy as np
import pytest

from pmpm_codegen.sim import faults as F

from .conftest import GENERATED


def _rest(si):
    return list(si["design"]["operating_point"]["pressure_gauge"])


def _run(lib, si, bit, fault_hold=1, n_wait=40, n_after=2000):
    """Samples at rest (the commanded reference 2 deg roll, -1 deg pitch, constant), the posture read drifting
    0.5 deg/s in roll; ``bit`` forced into the last status before each of n_wait samples, then n_after samples
    without it, the detector kept unjudged (det_n = 0: the stage alone, no hold). The law's reference (yd_prev) and
    the reading per sample."""
    from pmpm_codegen.shared import MODES, Status

    nq = si["derived"]["n_q"]
    Ts = si["control"]["sample_time"]
    c = lib.controller()
    lib.lib.pmpm_ctrl_set_mode(c.state, MODES["pid"])
    c.state.fault_hold = fault_hold
    yd = np.radians([2.0, -1.0, 0.0])[:nq]
    z = np.zeros(nq)
    p = _rest(si)
    refs, thetas = [], []
    theta = np.zeros(3)
    for _ in range(20):  # settle: the observer started, the reference on the commanded one
        c.state.det_n = 0
        c.step(theta, p, yd, z, z, z)
    for k in range(n_wait + n_after):
        theta = np.radians([0.5 * Ts * k, 0.2, 0.0])
        if k < n_wait:
            c.state.status |= bit
        c.state.det_n = 0  # the detector unjudged (its start-up): the readings here are not a plant's, no hold
        _, st = c.step(theta, p, yd, z, z, z)
        assert not st & int(Status.FAULT_HOLD | Status.OBSERVER_RESET), st
        refs.append([c.state.yd_prev[j] for j in range(nq)])
        thetas.append(theta[:nq])
    return np.array(refs), np.array(thetas), yd


def test_the_reference_waits_at_the_posture_and_returns_within_the_rate_limit(lib, si):
    """PRESSURE_FAULT up: the law's reference is the reading of the bit's first sample, exactly, while the reading
    drifts on (its derivatives zero: nothing moves it); cleared: it returns from rest, the j-th sample's change
    <= min(j - 1, DET_RETURN_RAMP) reference_rate_max / DET_RETURN_RAMP Ts + 1e-15 rad (the return's limit growing
    from 0, detection.return_ramp_samples), at most reference_rate_max Ts, and the commanded reference reached exactly
    by the end (10 s: the offset decays with detection.THRESHOLDS resume_tau_s and drops to 0 below 1e-7)."""
    from pmpm_codegen.export.detection import return_ramp_samples
    from pmpm_codegen.shared import Status

    Ts = si["control"]["sample_time"]
    rate = si["limits"]["reference_rate_max"]
    n_ramp = return_ramp_samples(si)
    refs, thetas, yd = _run(lib, si, int(Status.PRESSURE_FAULT))
    assert np.array_equal(refs[:40], np.broadcast_to(thetas[0], refs[:40].shape))
    assert np.abs(thetas[39] - thetas[0]).max() > 1e-4  # the reading moved meanwhile
    steps = np.abs(np.diff(refs[39:], axis=0))
    j = np.arange(len(steps))
    ramp = np.minimum(np.maximum(j - 1, 0), n_ramp) * (rate / n_ramp) * Ts
    assert np.all(steps <= ramp[:, None] + 1e-15), (steps / Ts)[:5]
    assert steps.max() <= rate * Ts + 1e-15, steps.max() / Ts
    assert steps.max() > 0.0
    assert np.array_equal(refs[-1], yd), refs[-1] - yd  # the offset below 1e-7 rad drops to 0


@pytest.mark.parametrize("case", ["report only", "posture fault"])
def test_no_wait_without_the_hold_or_on_a_posture_fault(lib, si, case):
    """fault_hold = 0 (detect and report only: the fault bits change nothing), or POSTURE_FAULT alone (the angle
    reading itself in doubt): the law's reference stays the commanded one."""
    from pmpm_codegen.shared import Status

    bit = int(Status.PRESSURE_FAULT if case == "report only" else Status.POSTURE_FAULT)
    refs, _, yd = _run(lib, si, bit, fault_hold=0 if case == "report only" else 1, n_after=0)
    assert np.abs(refs - yd).max() < 1e-12, np.abs(refs - yd).max()


def test_the_stuck_closed_inlet_stays_within_the_rate_limit(build_dir):
    """Muscle 0's inlet stuck closed for 1 s from 8 s into the sine under the PID, the hold on (the fault campaign's
    run): PRESSURE_FAULT raised, safe, the peak rate below half reference_rate_max (measured 0.176 rad/s, 1.184 with
    the commanded reference: the proportional action on the error built up while muscle 0
    could not fill)."""
    from pmpm_codegen.sim.plant_config import load_plant_config
    from pmpm_codegen.sim.workers import _simulator

    s = _simulator(str(GENERATED), str(build_dir))
    fault = F.Fault("valve_stuck_closed", 8.0, 1.0)
    log = F.run_fault(s, "pid", load_plant_config(None, s.si), fault, 11.0)
    row = F.assess(log, fault, s.si, "pid")
    assert np.any(log["status"].astype(int) & F.PRESSURE_FAULT)
    assert row["detected"] and row["safe"], row
    assert row["max_rate_rad_s"] < 0.5 * s.si["limits"]["reference_rate_max"], row


def test_a_bad_fault_reference_names_the_field(tmp_path, capsys):
    """control.fault_reference is one of FAULT_REFERENCES (both accepted): another value exits 2 with one line naming
    the field, no output written."""
    from pmpm_codegen.config import FAULT_REFERENCES

    from .conftest import check_control_choice

    check_control_choice("fault_reference", FAULT_REFERENCES, "hold", tmp_path, capsys)
