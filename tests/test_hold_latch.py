"""A fault that comes back as the law resumes latches the hold, and a rejected burst's return starts from rest
(templates/src/pmpm_controller.c.j2 held, restart_observer; docs/design-notes.md, "A fault that comes back latches
the hold").

- closed loop, the campaign's runner (sim/faults.py run_fault): muscle 0's pressure reading stuck for 1 s from 2 s
  into the 1 Hz sine, ARC. Before the latch the law tried again after each hold (three holds), each try driving on
  the stuck reading, and the platform left the workspace (8.5 deg; docs/faults_envelope.json of the code before).
  Now: exactly two holds, the first ending by itself, the second starting within the return's window of its end
  (DET_RESUME_RAMP + DET_RETURN_RAMP samples) and latched to the run's end (pmpm_ctrl_t.holding PMPM_HOLD_LATCHED,
  FAULT_HOLD on every later sample); the platform inside the workspace. With the operator's
  pmpm_ctrl_rearm 0.5 s after the fault cleared: the hold ends exactly DET_HOLD_CLEAR samples later, and the run
  recovers, safely (faults.assess; before the returning reference waited at the workspace's edge, it followed the
  commanded sine 12 deg above it to 11.4 deg, and the platform left the workspace);
- the same run with control.fault_return = "plain" (a built variant): every hold ends by itself, three or more, and
  the platform leaves the workspace, and pmpm_ctrl_rearm there returns 0 (nothing to end);
- the slow sine's quick campaign (tests/test_faults.py) checks that a fault gone when its hold ends does not latch;
- a rejected burst longer than observer.reset_after while the commanded reference moves slower than DET_JUMP over
  the burst: the law's reference (yd_prev) restarts at the reading exactly and returns from rest, each sample's
  change within the return's growing limit, C against the numpy controller (duties within 1e-9) on the controller's
  own model; before, it went on at the commanded reference's rate from a still platform;
- a reference step down 12 deg while the new reference rises at 0.6 rad/s: the returning reference (y_d + o, the
  offset decaying slower than the commanded reference rises) waits at the workspace's upper edge, exactly, instead
  of passing it, and returns; C against the numpy controller (duties within 1e-9);
- control.fault_return ("guarded", the default, or "plain": the code before, configs/twisted_rpy.toml for its flash
  budget) is one of FAULT_RETURNS: another value names the field and exits 2.
"""

from __future__ import annotations

import math

import numpy as np

from pmpm_codegen.export.detection import THRESHOLDS, return_ramp_samples
from pmpm_codegen.reference import ReferenceController, plant_rk4
from pmpm_codegen.shared import Status
from pmpm_codegen.sim import faults as F
from pmpm_codegen.sim.campaign import WORKSPACE_SLACK_DEG
from pmpm_codegen.sim.plant_config import load_plant_config

from .conftest import GENERATED

ONSET_S = 2.0  # on the 1 Hz sine: the stuck reading's onset whose retries left the workspace


def _stuck_run(build_dir, rearm_s=None, sim=None, inputs=None):
    """The stuck pressure reading on the 1 Hz sine, ARC: the logs, and pmpm_ctrl_t.holding after each sample (and
    each step's inputs appended to ``inputs``)."""
    sim = sim or F._simulator(str(GENERATED), str(build_dir))
    plant = load_plant_config(None, sim.si)
    make = sim.ctrl_lib.controller
    holding = []

    def controller():
        c = make()
        step = c.step

        def logged(*a):
            if inputs is not None:
                inputs.append([np.array(v, float) for v in a])
            out = step(*a)
            holding.append(int(c.state.holding))
            return out

        c.step = logged
        return c

    sim.ctrl_lib.controller = controller
    end = ONSET_S + 1.0 + F.AFTER_S
    sc = F.trajectory_scenario("sine@1", sim.si, end)
    log = F.run_fault(sim, "arc", plant, F.Fault("pressure_stuck", ONSET_S, 1.0), end, 1, scenario=sc, rearm_s=rearm_s)
    return sim, log, np.array(holding[len(holding) - len(log["t"]) :])


def _episodes(st):
    """(first, last) sample of each run of FAULT_HOLD."""
    h = (st.astype(int) & int(Status.FAULT_HOLD)) != 0
    edges = np.flatnonzero(np.diff(np.concatenate([[0], h.astype(int), [0]])))
    return list(zip(edges[::2], edges[1::2] - 1))


def test_a_fault_that_comes_back_as_the_law_resumes_latches_the_hold(build_dir):
    sim, log, holding = _stuck_run(build_dir)
    si, lib = sim.si, sim.ctrl_lib.lib
    eps = _episodes(log["status"])
    assert len(eps) == 2, eps
    (a0, a1), (b0, b1) = eps
    assert holding[a0] == 1 and holding[a1 + 1] == 0  # the first ended by itself
    ramp = max(1, round(THRESHOLDS["resume_ramp_s"] / si["control"]["sample_time"]))  # the command's, after a hold
    assert 0 < b0 - a1 <= ramp + return_ramp_samples(si) + 1, (a1, b0)
    assert b1 == len(holding) - 1 and np.all(holding[b0:] == lib.PMPM_HOLD_LATCHED), (b0, b1)
    assert log["hold_latched"]
    ws = np.asarray(si["derived"]["workspace"], float)[:2]
    th = log["theta"][:, :2]
    slack = math.radians(WORKSPACE_SLACK_DEG)
    assert np.all(th >= ws[:, 0] - slack) and np.all(th <= ws[:, 1] + slack), np.degrees(np.abs(th).max(axis=0))


def test_with_plain_returns_every_hold_ends_and_the_platform_leaves_the_workspace(tmp_path_factory):
    """control.fault_return = "plain" (configs/twisted_rpy.toml's), the same run: no hold latches, the law tries
    again after each (three or more holds), and the platform leaves the workspace, as before the latch."""
    from pmpm_codegen.sim.runner import Simulator

    from .conftest import variant_library

    lib = variant_library(tmp_path_factory, "plain", 'fault_return = "plain"', section="control")
    sim, log, holding = _stuck_run(None, sim=Simulator.from_library(lib))
    assert sim.si["control"]["fault_return"] == "plain"
    assert len(_episodes(log["status"])) >= 3 and not np.any(holding == lib.lib.PMPM_HOLD_LATCHED)
    assert not log["hold_latched"]
    ws = np.asarray(sim.si["derived"]["workspace"], float)[:2]
    assert np.any(np.abs(log["theta"][:, :2]) > ws[:, 1] + math.radians(WORKSPACE_SLACK_DEG))
    assert lib.lib.pmpm_ctrl_rearm(lib.controller().state) == 0  # nothing ever latches: a re-arm ends nothing


def test_the_operators_rearm_ends_a_latched_hold(build_dir):
    rearm_s = ONSET_S + 1.0 + F.REARM_AFTER_S
    sim, log, holding = _stuck_run(build_dir, rearm_s)
    si = sim.si
    t = log["t"]
    k = int(np.argmax(t >= rearm_s))  # the rearm's sample (called before its step)
    assert holding[k - 1] == sim.ctrl_lib.lib.PMPM_HOLD_LATCHED and holding[k] == 1
    eps = _episodes(log["status"])
    assert eps[1][1] == k + THRESHOLDS["hold_clear"] - 1, (eps, k)
    assert not log["hold_latched"]
    clean = F.run_fault(
        sim,
        "arc",
        load_plant_config(None, si),
        None,
        t[-1] + t[1] - t[0],
        1,
        scenario=F.trajectory_scenario("sine@1", si, ONSET_S + 1.0 + F.AFTER_S),
    )
    tail = t >= t[-1] - F.RECOVERY_WINDOW_S
    clean_tail = float(np.degrees(np.abs(clean["theta"][tail, :2] - clean["yd"][tail])).max())
    row = F.assess(log, F.Fault("pressure_stuck", ONSET_S, 1.0), si, "arc", clean_tail)
    assert row["recovered"] and row["safe"], row


def test_the_status_says_latched_and_a_rearm_ends_only_a_latch(build_dir):
    """PMPM_STATUS_HOLD_LATCHED (what the board's COMMAND reports) is set on exactly the samples whose hold is latched
    (pmpm_ctrl_t.holding PMPM_HOLD_LATCHED), always with FAULT_HOLD. pmpm_ctrl_rearm, replayed on the stuck run's
    inputs: while the law runs and while a hold that ends by itself is on, it returns 0 and leaves every byte of the
    controller's state as it was (the hold and the law go on: an operator's re-arm never interrupts control); on the
    latched hold it returns 1 and ends it (a hold that ends by itself: test_the_operators_rearm_ends_a_latched_hold),
    and a second re-arm returns 0."""
    inputs = []
    sim, log, holding = _stuck_run(build_dir, inputs=inputs)
    lib = sim.ctrl_lib.lib
    st = log["status"].astype(int)
    latched = (st & int(Status.HOLD_LATCHED)) != 0
    assert np.array_equal(latched, holding == lib.PMPM_HOLD_LATCHED) and latched.any()
    assert np.all(st[latched] & int(Status.FAULT_HOLD))
    (a0, _), (b0, _) = _episodes(log["status"])
    n_pre = len(inputs) - len(st)  # the pre-roll's samples, before the log's
    ctrl = sim.ctrl_lib.controller()
    ffi = sim.ctrl_lib.ffi
    for k, a in enumerate(inputs[: n_pre + b0 + 5]):
        if k - n_pre in (a0 - 50, a0 + 2):  # the law running; the first hold (it ends by itself)
            before = bytes(ffi.buffer(ctrl.state))
            assert lib.pmpm_ctrl_rearm(ctrl.state) == 0
            assert bytes(ffi.buffer(ctrl.state)) == before, k
        _, s_k = ctrl.step(*a)
        assert k < n_pre or s_k == st[k - n_pre], (k, hex(s_k), hex(st[k - n_pre]))
    assert ctrl.state.holding == lib.PMPM_HOLD_LATCHED
    assert lib.pmpm_ctrl_rearm(ctrl.state) == 1 and ctrl.state.holding == 1
    assert lib.pmpm_ctrl_rearm(ctrl.state) == 0  # once: a second re-arm finds nothing latched


def test_a_rejected_burst_returns_from_rest_at_the_posture_like_the_numpy_controller(lib, si, ref):
    nq = si["derived"]["n_q"]
    Ts = si["control"]["sample_time"]
    rate = si["limits"]["reference_rate_max"]
    n_ramp = return_ramp_samples(si)
    burst = si["observer"]["reset_after"] + 1
    speed = 0.2 * 2.0 * rate * Ts / (burst * Ts)  # rad/s: the reference moves a fifth of DET_JUMP over the burst
    c_ctrl = lib.controller()
    r_ctrl = ReferenceController(si)
    p0 = np.array(si["design"]["operating_point"]["pressure_gauge"], float)
    x = np.concatenate([np.zeros(6), p0])
    u = np.zeros(6)
    k0 = 400  # the burst's first sample, the reference moving since k = 0
    worst, refs, thetas = 0.0, [], []
    for k in range(k0 + burst + 3 * n_ramp):
        r = [np.full(nq, speed * k * Ts) * [1.0, -0.5][:nq], np.full(nq, speed) * [1.0, -0.5][:nq]]
        r += [np.zeros(nq), np.zeros(nq)]
        theta, p = x[0:3].copy(), x[6:9].copy()
        if k0 <= k < k0 + burst:
            theta[0] = np.nan
        duty_c, st_c = c_ctrl.step(theta, p, *r)
        out = r_ctrl.step(theta, p, *r)
        assert st_c & 0xE00 == 0, (k, hex(st_c))
        assert st_c == out["status"], (k, hex(st_c), hex(out["status"]))
        worst = max(worst, float(np.max(np.abs(duty_c - out["duty"]))))
        refs.append(c_ctrl.field("yd_prev")[:nq].copy())
        thetas.append(theta[:nq])
        for _ in range(10):
            x = plant_rk4(ref, x, u, Ts / 10)
        u = duty_c
    assert worst < 1e-9, worst
    refs, thetas = np.array(refs), np.array(thetas)
    k1 = k0 + burst  # the first accepted sample: the observer restarts there
    commanded = speed * k1 * Ts * np.array([1.0, -0.5][:nq])
    assert 0.0 < np.abs(thetas[k1] - commanded).max() < 2.0 * rate * Ts  # within DET_JUMP: no step in the reference
    assert np.array_equal(refs[k1], thetas[k1])  # the law's reference restarts at the reading, exactly
    steps = np.abs(np.diff(refs[k1:], axis=0)).max(axis=1)
    j = np.arange(len(steps))
    assert np.all(steps <= np.minimum(j, n_ramp) * rate / n_ramp * Ts + 1e-15), steps[:5]
    assert steps[0] == 0.0  # from rest: before, the commanded rate from its first sample


def test_the_returning_reference_waits_at_the_workspace_edge_like_the_numpy_controller(lib, si, ref):
    nq = si["derived"]["n_q"]
    Ts = si["control"]["sample_time"]
    hi = np.asarray(si["derived"]["workspace"], float)[:nq, 1]
    c_ctrl = lib.controller()
    r_ctrl = ReferenceController(si)
    p0 = np.array(si["design"]["operating_point"]["pressure_gauge"], float)
    x = np.concatenate([np.zeros(6), p0])
    u = np.zeros(6)
    top, k0, rise = math.radians(6.0), 600, 0.6  # rad, sample of the step, rad/s
    worst, refs = 0.0, []
    for k in range(k0 + 2000):
        r = [np.zeros(nq) for _ in range(4)]
        if k < k0:  # up to 6 deg roll, smoothly, and held there
            r[0][0] = top * min(1.0, k * Ts / 2.0) ** 2 * (3.0 - 2.0 * min(1.0, k * Ts / 2.0))
        else:  # the new program: from -6 deg rising at 0.6 rad/s to 6 deg, held there
            r[0][0] = min(-top + rise * (k - k0) * Ts, top)
            r[1][0] = rise if r[0][0] < top else 0.0
        theta, p = x[0:3].copy(), x[6:9].copy()
        duty_c, st_c = c_ctrl.step(theta, p, *r)
        out = r_ctrl.step(theta, p, *r)
        assert st_c == out["status"], (k, hex(st_c), hex(out["status"]))
        worst = max(worst, float(np.max(np.abs(duty_c - out["duty"]))))
        refs.append(c_ctrl.field("yd_prev")[:nq].copy())
        for _ in range(10):
            x = plant_rk4(ref, x, u, Ts / 10)
        u = duty_c
    assert worst < 1e-9, worst
    refs = np.array(refs)
    assert np.all(refs <= hi), np.degrees(refs.max(axis=0))
    waited = np.flatnonzero(refs[:, 0] == hi[0])
    assert waited.size > 10 and waited[0] > k0, waited[:3]  # it reached the edge after the step, and waited there
    assert refs[-1, 0] == top  # and returned to the commanded reference (the offset dropped to 0 below 1e-7)


def test_a_bad_fault_return_names_the_field(tmp_path, capsys):
    """control.fault_return is one of FAULT_RETURNS (both accepted; configs/twisted_rpy.toml builds "plain"): another
    value exits 2 with one line naming the field, no output written."""
    from pmpm_codegen.config import FAULT_RETURNS

    from .conftest import check_control_choice

    check_control_choice("fault_return", FAULT_RETURNS, "latch", tmp_path, capsys)
