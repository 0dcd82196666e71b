"""The supply shut-off valve (config ``[shutoff]``, configs/shutoff.toml; docs/design-notes.md "The supply shut-off
valve"), checked against references written apart from the generated C:

- the config: a bad ``[shutoff]`` key names ``shutoff.<key>`` and its reason; the default config has no such section
  (its code and results as before: generated/ is checked byte for byte by test_reproducible / test_generate);
- the plant: with the inlets shut the supply droop, the valve's closure and the line behind it are a 3-state ODE
  of their own, integrated by scipy's solve_ivp (DOP853, rtol 1e-11) from the equations of
  pmpm_codegen/model/plant.py and compared with pmpm_plant_period: Kutta's RK3 at a 10 us step to 1e-9 of the
  supply pressure (measured 3.8e-10), at plant.toml's 0.5 ms to 1e-4 (measured 5.5e-5) and at 1 ms (bounded to
  0.6 ms by the line) to 2e-4 (measured 7.8e-5); the line's mass balance, m_l' = q_sh - Q_in - q_ex
  with Q_in the inlets' flow of the default plant (its droop equation solved for it) at the same inlet pressure:
  1e-9 relative; the inlets see the line (the pressure rates equal the default plant's at dp_sup = dp_l): 1e-12;
- the controller: supply_guard, the cut bit and the latched vent command against the oracle
  pmpm_codegen/reference/shutoff.py fed the same readings and the C's hold state: bits equal, duties to 1e-12;
  never a NaN or a duty outside [0, 1], never an inlet open while cut;
- the closed loop: a stuck-open inlet is cut and vented safely (the campaign's run), a pressure offset (a hold
  without a moving reading) and a fault-free sine never latch the cut.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from pmpm_codegen.config import load_config_text
from pmpm_codegen.errors import ConfigError
from pmpm_codegen.model.plant import I_CLOSURE, I_CUT, I_LINE, I_SUPPLY, N_STATE, PARAMS

from .conftest import ROOT

IDX = {name: i for i, (name, _, _) in enumerate(PARAMS)}
SHUTOFF = (ROOT / "configs" / "shutoff.toml").read_text()
BOARD = ROOT / "configs" / "boards" / "netduinoplus2_shutoff.toml"
DEFAULT = (ROOT / "configs" / "default.toml").read_text()


@pytest.fixture(scope="module")
def shut(tmp_path_factory):
    """configs/shutoff.toml generated and built for the host: its Library."""
    from pmpm_codegen.bindings import Library
    from pmpm_codegen.build import build
    from pmpm_codegen.pipeline import generate

    tmp = tmp_path_factory.mktemp("shutoff")
    generate(ROOT / "configs" / "shutoff.toml", tmp / "gen", board=BOARD)
    build(tmp / "gen", tmp / "b", run_tests=True, progress=lambda m: None)
    return Library.open(tmp / "gen", tmp / "b")


def test_shutoff_toml_is_default_plus_the_section():
    assert SHUTOFF.startswith(DEFAULT)
    assert "[shutoff]" not in DEFAULT
    assert load_config_text(SHUTOFF).si["shutoff"]["vents"] is True
    assert "shutoff" not in load_config_text(DEFAULT).si


@pytest.mark.parametrize(
    "edit, field, reason",
    [
        (("response_time = 1.0e-2", "response_time = -1.0"), "shutoff.response_time", "must lie in"),
        (("response_time = 1.0e-2", "response_time = 2.0"), "shutoff.response_time", "must lie in"),
        (('position = "supply"', 'position = "inlet0"'), "shutoff.position", "must be one of supply"),
        (("vents = true", "vents = 1"), "shutoff.vents", "expected true or false"),
        (("line_volume = 2.0e-5", "line_volume = 0.0"), "shutoff.line_volume", "must be positive"),
        (("flow_resistance = 5.0e6", "flow_resistance = nan"), "shutoff.flow_resistance", "finite"),
        (("line_volume = 2.0e-5", "line_volum = 2.0e-5"), "shutoff.line_volum", "unknown key"),
        (("line_volume = 2.0e-5", ""), "shutoff.line_volume", "missing key (m^3)"),
    ],
)
def test_bad_shutoff_section_names_the_field(edit, field, reason):
    old, new = edit
    assert old in SHUTOFF
    with pytest.raises(ConfigError) as e:
        load_config_text(SHUTOFF.replace(old, new, 1))
    assert e.value.field == field, str(e.value)
    assert reason in str(e.value), str(e.value)


def test_shutoff_not_a_table():
    with pytest.raises(ConfigError) as e:
        load_config_text("shutoff = 1\n" + DEFAULT)
    assert e.value.field == "shutoff" and "must be a table" in str(e.value)


def test_unknown_section_lists_the_optional_one():
    with pytest.raises(ConfigError) as e:
        load_config_text(DEFAULT + "\n[shutof]\nposition = 1\n")
    assert e.value.field == "shutof" and "shutoff" in str(e.value)


# --- the board file ---------------------------------------------------------------------------------------------

BOARD_REFUSED = [
    ("PC6", "shutoff.pin", "PC6 is already valves.inlet_0.pin"),
    ("PA9", "shutoff.pin", "PA9 is already USART1_TX (the link)"),
    ("PD5", "shutoff.pin", "PD5 is not a pin of the LQFP64 package"),
    ("PZ1", "shutoff.pin", "'PZ1' is not a pin name"),
]


@pytest.mark.parametrize("pin, field, reason", BOARD_REFUSED)
def test_a_bad_shutoff_pin_is_refused_in_one_line(pin, field, reason, tmp_path, capsys):
    from pmpm_codegen.cli import main

    text = BOARD.read_text()
    assert 'pin = "PB0"' in text
    f = tmp_path / "bad.toml"
    f.write_text(text.replace('pin = "PB0"', f'pin = "{pin}"'))
    out = tmp_path / "out"
    out.mkdir()
    (out / "keep.txt").write_text("previous generation")
    rc = main(["generate", "--config", str(ROOT / "configs" / "shutoff.toml"), "--board", str(f), "--out", str(out)])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and len(err.splitlines()) == 1 and "Traceback" not in err, err
    assert err.startswith(f"pmpm-codegen: config error: board file {f}: {field}"), err
    assert reason in err, err
    assert sorted(p.name for p in out.iterdir()) == ["keep.txt"]


def test_a_valve_without_its_pin_is_refused(tmp_path, capsys):
    from pmpm_codegen.cli import main

    out = tmp_path / "out"
    rc = main(["generate", "--config", str(ROOT / "configs" / "shutoff.toml"), "--out", str(out)])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and len(err.splitlines()) == 1 and "Traceback" not in err, err
    assert "netduinoplus2.toml: shutoff.pin: missing: the config declares a supply shut-off valve" in err, err
    assert not out.exists()


def test_the_board_with_the_pin_is_the_default_plus_it():
    from pmpm_codegen.boardfile import default_board_path, load_board

    a, b = load_board(default_board_path()).data, load_board(BOARD).data
    assert b.pop("shutoff") == {"pin": "PB0"} and a == b


# --- the plant --------------------------------------------------------------------------------------------------


def _pwm(ffi, si, dt_max):
    pwm = ffi.new("pmpm_pwm_t *")
    pwm.period, pwm.resolution, pwm.min_pulse, pwm.dt_max = si["control"]["sample_time"], 5e-6, 2e-4, dt_max
    return pwm


def _line_ode(si, prm, vents):
    """The droop, the closure and the line with every inlet shut (Q_in = 0), from plant.py's docstring."""
    sh, air = si["shutoff"], si["air"]
    rt = air["gas_constant"] * prm[IDX["temperature"]]
    p_s, p_atm = si["derived"]["supply_pressure_abs"], air["atmospheric_pressure"]
    r_sh, v_l, tau = sh["flow_resistance"], sh["line_volume"], sh["response_time"] / 3.0
    r_sup, tau_sup = prm[IDX["supply_resistance"]], prm[IDX["supply_time"]]

    def f(t, y, u):
        dp_sup, c, dp_l = y
        p_sup, p_l = p_s - dp_sup, p_s - dp_l
        q_sh = (1.0 - c) * (p_sup - p_l) / r_sh
        q_ex = c * (p_l - p_atm) / r_sh if vents else 0.0
        return [(r_sup * q_sh - dp_sup) / tau_sup, (u - c) / tau, -rt * (q_sh - q_ex) / v_l]

    return f


# a fine step; plant.toml's; a longer one, which the line bounds to 0.6 ms
@pytest.mark.parametrize("dt_max, tol", [(1e-5, 1e-9), (5e-4, 1e-4), (1e-3, 2e-4)])
def test_line_against_solve_ivp(shut, dt_max, tol):
    from scipy.integrate import solve_ivp

    from pmpm_codegen.sim.plant_config import load_plant_config

    si = shut.manifest["config"]
    ffi, lib = shut.ffi, shut.lib
    assert lib.PMPM_PLANT_NX == N_STATE + 3 and lib.PMPM_PLANT_SHUTOFF_CUT == I_CUT
    prm = load_plant_config(si=si).params()
    params = ffi.new("pmpm_real[]", list(prm))
    x = ffi.new("pmpm_real[]", lib.PMPM_PLANT_NX)
    for i in range(3):
        x[6 + i] = 2.0e5
    level, duty, d_p = ffi.new("pmpm_real[6]"), ffi.new("pmpm_real[6]"), ffi.new("pmpm_real[3]")
    pwm = _pwm(ffi, si, dt_max)
    Ts = si["control"]["sample_time"]
    f = _line_ode(si, prm, si["shutoff"]["vents"])
    y = np.zeros(3)
    worst = 0.0
    p_s = si["air"]["supply_pressure"]
    # cut for 40 ms (the line vents to atmosphere), then reopened for 40 ms (it refills from the supply)
    for k, u in enumerate([1.0] * 8 + [0.0] * 8):
        x[I_CUT] = u
        lib.pmpm_plant_period(x, level, duty, d_p, params, pwm)
        y = solve_ivp(f, (0.0, Ts), y, args=(u,), method="DOP853", rtol=1e-11, atol=1e-9).y[:, -1]
        got = np.array([x[I_SUPPLY], x[I_CLOSURE], x[I_LINE]])
        worst = max(worst, abs(got[0] - y[0]) / p_s, abs(got[1] - y[1]), abs(got[2] - y[2]) / p_s)
        if k == 7:
            assert x[I_LINE] > 0.95 * p_s  # vented: the line near atmosphere
    print(f"line vs solve_ivp at {dt_max:g} s: {worst:.2e}")
    assert worst < tol, worst
    assert abs(x[I_LINE]) < 0.05 * p_s  # refilled


def test_line_mass_balance_and_inlets_see_the_line(shut, lib):
    """The shut-off plant's rhs against the default plant's (``lib``) at the same inlet pressure: the pressure rates
    equal, the line's m_l' = V_l p_l' / (R T) = q_sh - Q_in - q_ex with Q_in from the default droop equation."""
    from pmpm_codegen.sim.plant_config import load_plant_config

    si = shut.manifest["config"]
    sh, air = si["shutoff"], si["air"]
    prm = load_plant_config(si=si).params()
    rt = air["gas_constant"] * prm[IDX["temperature"]]
    p_s, p_atm = si["derived"]["supply_pressure_abs"], air["atmospheric_pressure"]
    rng = np.random.default_rng(5)
    worst_p = worst_m = 0.0
    for _ in range(200):
        x = np.zeros(N_STATE + 3)
        x[0:2] = rng.uniform(-0.1, 0.1, 2)
        x[3:6] = rng.uniform(-0.5, 0.5, 3)
        x[6:9] = rng.uniform(0.5e5, 4.0e5, 3)
        x[9:15] = rng.uniform(0, 1, 6)
        x[I_SUPPLY] = rng.uniform(0, 0.3e5)
        x[I_CLOSURE] = rng.uniform(0, 1)
        x[I_LINE] = rng.uniform(0, 0.8e5)
        x[I_CUT] = rng.integers(0, 2)
        cmd = rng.integers(0, 2, 6).astype(float)
        dx = shut.call("pmpm_plant_rhs", x, cmd, np.zeros(3), prm)["x_dot"]
        x0 = x[:N_STATE].copy()
        x0[I_SUPPLY] = x[I_LINE]  # the default plant's inlets see p_s - dp_sup: put the line's pressure there
        dx0 = lib.call("pmpm_plant_rhs", x0, cmd, np.zeros(3), prm)["x_dot"]
        worst_p = max(worst_p, float(np.max(np.abs(dx[6:9] - dx0[6:9]) / (np.abs(dx0[6:9]) + 1e3))))
        q_in = (dx0[I_SUPPLY] * prm[IDX["supply_time"]] + x0[I_SUPPLY]) / prm[IDX["supply_resistance"]]
        p_sup, p_l = p_s - x[I_SUPPLY], p_s - x[I_LINE]
        q_sh = (1 - x[I_CLOSURE]) * (p_sup - p_l) / sh["flow_resistance"]
        q_ex = x[I_CLOSURE] * (p_l - p_atm) / sh["flow_resistance"] if sh["vents"] else 0.0
        m_dot = sh["line_volume"] * (-dx[I_LINE]) / rt
        worst_m = max(worst_m, abs(m_dot - (q_sh - q_in - q_ex)) / (abs(q_sh) + abs(q_in) + abs(q_ex) + 1e-9))
        assert dx[I_CUT] == 0.0
        assert dx[I_SUPPLY] == pytest.approx(
            (prm[IDX["supply_resistance"]] * q_sh - x[I_SUPPLY]) / prm[IDX["supply_time"]]
        )
    print(f"pressure rates {worst_p:.2e}, mass balance {worst_m:.2e}")
    assert worst_p < 1e-12, worst_p
    assert worst_m < 1e-9, worst_m


def test_rhs_equals_the_lagrangian_formulation(shut, monkeypatch):
    """All 22 derivatives of the shut-off plant's rhs against its old Lagrangian formulation (the Christoffel form
    through M's tangents, tests/test_plant_coriolis.py) at 200 random states: 1e-12 of each derivative's scale."""
    from .test_plant_coriolis import TOL_OLD, compare_with_lagrangian, random_states

    si = shut.manifest["config"]
    rng = np.random.default_rng(22)
    states = random_states(N_STATE + 3, np.array(si["derived"]["workspace"]), rng)
    for x, _, _ in states:
        x[I_CLOSURE], x[I_LINE], x[I_CUT] = rng.uniform(0, 1), rng.uniform(0, 0.8e5), rng.integers(0, 2)
    err = compare_with_lagrangian(shut, si, monkeypatch, states)
    assert err.shape[1] == N_STATE + 3
    print(f"shut-off rhs against the Lagrangian form: worst {err.max():.2e}")
    assert err.max() < TOL_OLD, np.array2string(err.max(axis=0), precision=2)


# --- the controller ---------------------------------------------------------------------------------------------


def _drive(shut, readings, p_op):
    """The C controller at home (reference 0) fed the pressure readings ``readings`` (n x 3); with the oracle fed the
    same conditioned readings and the C's hold state: per sample (C status, C duties, oracle bit, oracle duties)."""
    from pmpm_codegen.reference.shutoff import ReferenceShutoff

    si = shut.manifest["config"]
    nq = si["derived"]["n_q"]
    ctrl = shut.controller()
    orc = ReferenceShutoff(si)
    cut_bit = shut.lib.PMPM_STATUS_SUPPLY_CUT
    hold_bit = shut.lib.PMPM_STATUS_FAULT_HOLD
    p_sup = si["air"]["supply_pressure"]
    z = np.zeros(nq)
    out = []
    for p in readings:
        was_cut = orc.cut
        duty, st = ctrl.step(np.zeros(3), p, z, z, z, z)
        rejected = not np.all(np.isfinite(p))
        if was_cut:
            od, ob = orc.command(p, rejected), True
        elif st & hold_bit and not rejected:
            orc.guard(np.clip(p, 0.0, p_sup))
            ob = orc.cut_bit(bool(ctrl.state.holding), int(ctrl.state.hold_clear))
            od = np.zeros(6)
        else:
            if not st & hold_bit:
                orc.not_holding()
            ob = orc.cut_bit(bool(ctrl.state.holding), int(ctrl.state.hold_clear)) if st & hold_bit else False
            od = None
        out.append((st, duty, ob, od))
        assert np.all(np.isfinite(duty)) and np.all((duty >= 0) & (duty <= 1)), duty
        assert not np.any((duty[:3] > 0) & (duty[3:] > 0))
        if st & cut_bit:
            assert st & hold_bit and np.all(duty[:3] == 0.0)
    return out


def _check(shut, out):
    cut_bit = shut.lib.PMPM_STATUS_SUPPLY_CUT
    for k, (st, duty, ob, od) in enumerate(out):
        assert bool(st & cut_bit) == ob, (k, hex(st))
        if od is not None:
            assert np.max(np.abs(duty - od)) <= 1e-12, (k, duty, od)


def _rest(shut, n):
    p_op = np.asarray(shut.manifest["config"]["design"]["operating_point"]["pressure_gauge"], float)
    return np.tile(p_op, (n, 1)), p_op


def test_stuck_open_signature_latches_and_vents_as_the_oracle(shut):
    readings, p_op = _rest(shut, 200)
    # muscle 0 fed by an inlet stuck open from sample 60 (20 kPa a sample) until the cut acts, then emptying into
    # the vented line (12 kPa a sample) to atmosphere; then a NaN reading while latched
    p0 = readings[:, 0]
    p0[60:64] = p_op[0] + 2.0e4 * np.arange(1, 5)
    p0[64:] = np.maximum(p0[63] - 1.2e4 * np.arange(1, 137), 0.0)
    readings[150:, 1:] *= np.linspace(1.0, 0.2, 50)[:, None]  # the others vented by the controller
    readings[170, 2] = math.nan
    out = _drive(shut, readings, p_op)
    _check(shut, out)
    cut = shut.lib.PMPM_STATUS_SUPPLY_CUT
    bits = [bool(st & cut) for st, *_ in out]
    assert not any(bits[:60]) and all(bits[61:])  # cut from the detection's sample, latched
    assert out[-1][0] & shut.lib.PMPM_STATUS_FAULT_HOLD
    d170 = out[170][1]
    assert np.all(d170[3:] == 1.0) and np.all(d170[:3] == 0.0)  # a rejected reading: every outlet open
    assert max(out[k][1][4] for k in range(100, 150)) > 0.0  # the others vent toward the emptiest one's fraction


def test_sensor_jump_holds_cuts_and_reopens_without_latching(shut):
    readings, p_op = _rest(shut, 400)
    # a pressure offset: a jump, then steady; it clears at 90 (a jump back), within the hold (one that outlasts the
    # hold latches it: tests/test_hold_latch.py, and test_closed_loop_stuck_open_is_cut_and_safe below)
    readings[60:90, 0] += 3.0e4
    out = _drive(shut, readings, p_op)
    _check(shut, out)
    cut, hold = shut.lib.PMPM_STATUS_SUPPLY_CUT, shut.lib.PMPM_STATUS_FAULT_HOLD
    bits = np.array([bool(st & cut) for st, *_ in out])
    held = np.array([bool(st & hold) for st, *_ in out])
    assert held[60] and bits[60]  # the hold cuts the supply at once
    assert not bits[-1] and not held[-1]  # not latched: reopened, the law runs again
    ends = np.nonzero(held[:-1] & ~held[1:])[0]
    assert ends.size, "the hold never ended"
    for e in ends:  # reopened DET_CUT_OPEN samples before each hold's end
        assert not bits[e - 2 : e + 1].any() and bits[e - 20]


def test_a_reading_moving_in_bursts_of_two_does_not_latch(shut):
    """The latch needs DET_CUT_COUNT (3) moves in a row: a reading rising 10 kPa twice, then still, again and again
    in a hold (a jumpy sensor, 60 kPa in all) holds and cuts, and reopens once it clears; it does not latch."""
    readings, p_op = _rest(shut, 400)
    readings[60:100, 0] += 3.0e4  # a jump: the hold and its cut
    for k in range(64, 82, 3):  # then bursts of two moves
        readings[k:100, 0] += 1.0e4
        readings[k + 1 : 100, 0] += 1.0e4
    out = _drive(shut, readings, p_op)
    _check(shut, out)
    cut, hold = shut.lib.PMPM_STATUS_SUPPLY_CUT, shut.lib.PMPM_STATUS_FAULT_HOLD
    assert out[60][0] & cut and out[80][0] & hold
    assert not out[-1][0] & cut and not out[-1][0] & hold  # not latched: reopened, the law runs again


def test_a_run_starts_from_the_reading_before_its_first_move(shut):
    """A rise that follows a fall counts from the bottom (the reading before its first move), not from where the
    fall began: in a hold, 2 falls of 10 kPa then 3 rises of 6 kPa (18 kPa > DET_CUT_RISE from the bottom, 2 kPa
    from before the fall) latch the cut."""
    readings, p_op = _rest(shut, 160)
    readings[60:, 0] += 3.0e4  # a jump: the hold and its cut
    for k, d in ((70, -1.0e4), (71, -1.0e4), (72, 6.0e3), (73, 6.0e3), (74, 6.0e3)):
        readings[k:, 0] += d
    out = _drive(shut, readings, p_op)
    _check(shut, out)
    cut = shut.lib.PMPM_STATUS_SUPPLY_CUT
    assert all(st & cut for st, *_ in out[60:])
    # held (every valve shut) until the third rise; latched from it: the outlets vent
    assert not any(duty.any() for _, duty, *_ in out[60:75]) and any(duty[3:].any() for _, duty, *_ in out[75:])


def test_a_fall_before_the_valve_has_moved_does_not_count(shut):
    """A falling reading counts toward the latch only from DET_CUT_STROKE held samples in (the valve's response time:
    the line is vented from then): in a hold from sample 60, falls of 10 kPa at its samples 2, 3 and 4 are a run of two
    (the first is before the stroke), so nothing latches; the hold ends and the law runs again."""
    from pmpm_codegen.export.detection import SHUTOFF_CUT_COUNT, shutoff_stroke_samples

    stroke = shutoff_stroke_samples(shut.manifest["config"])
    readings, p_op = _rest(shut, 300)
    readings[60:, 0] += 3.0e4  # a jump: the hold and its cut
    for k in range(SHUTOFF_CUT_COUNT):
        readings[60 + stroke + k :, 0] -= 1.0e4
    out = _drive(shut, readings, p_op)
    _check(shut, out)
    cut, hold = shut.lib.PMPM_STATUS_SUPPLY_CUT, shut.lib.PMPM_STATUS_FAULT_HOLD
    assert out[60][0] & hold and out[60][0] & cut
    assert not out[-1][0] & cut and not out[-1][0] & hold  # not latched: reopened, the law runs again


def test_rearm_reopens_and_restarts(shut):
    readings, p_op = _rest(shut, 120)
    readings[60:, 0] = p_op[0] + 2.0e4 * np.arange(1, 61)
    out = _drive(shut, readings, p_op)
    ctrl = shut.controller()
    z = np.zeros(shut.manifest["config"]["derived"]["n_q"])
    for p in readings:
        ctrl.step(np.zeros(3), p, z, z, z, z)
    assert ctrl.state.supply_cut == 1 and out[-1][0] & shut.lib.PMPM_STATUS_SUPPLY_CUT
    shut.lib.pmpm_ctrl_rearm(ctrl.state)
    assert ctrl.state.supply_cut == 0
    bits = []
    for k in range(60):
        _, st = ctrl.step(np.zeros(3), p_op, z, z, z, z)
        if k == 0:
            assert st & shut.lib.PMPM_STATUS_OBSERVER_RESET
        bits.append((bool(st & shut.lib.PMPM_STATUS_SUPPLY_CUT), bool(st & shut.lib.PMPM_STATUS_FAULT_HOLD)))
    from pmpm_codegen.export.detection import THRESHOLDS, shutoff_open_samples

    # a hold's end: cut while its clean samples (hold_clear, 1 on the first sample after the re-arm) + DET_CUT_OPEN
    # are below DET_HOLD_CLEAR, then open; the law runs after it
    n_open = THRESHOLDS["hold_clear"] - shutoff_open_samples(shut.manifest["config"]) - 1
    assert [c for c, _ in bits[:n_open]] == [True] * n_open and not any(c for c, _ in bits[n_open:])
    assert all(h for _, h in bits[:n_open]) and not any(h for _, h in bits[45:])


# --- the closed loop --------------------------------------------------------------------------------------------


def test_the_header_has_every_status_bit(shut):
    from pmpm_codegen import shared
    from pmpm_codegen.sim.runner import Simulator

    assert Simulator.from_library(shut).status_bits() == {s.name: int(s) for s in shared.Status}


def test_closed_loop_stuck_open_is_cut_and_safe(shut):
    from pmpm_codegen.sim import faults as F
    from pmpm_codegen.sim.plant_config import load_plant_config
    from pmpm_codegen.sim.runner import Simulator

    sim = Simulator.from_library(shut)
    plant = load_plant_config(si=sim.si)
    si = sim.si
    for name, latched in (("valve_stuck_open", True), ("pressure_offset", False), (None, False)):
        fault = F.Fault(name, 3.0, 1.0) if name else None
        log = F.run_fault(sim, "arc", plant, fault, 8.0, 1)
        st = log["status"].astype(int)
        row = F.assess(log, fault, si, "arc")
        assert row["safe"], (name, row)
        assert log["supply_latched"] == latched, name
        # the offset reading looks right while held: the law resumed into it, the hold came back and latched
        assert log["hold_latched"] == (name == "pressure_offset"), name
        if name is None:
            assert not np.any(st & (F.SUPPLY_CUT | F.DETECTION | F.FAULT_HOLD))


# --- the FMUs ---------------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def shut_fmus(shut, tmp_path_factory):
    pytest.importorskip("fmpy")
    from pmpm_codegen.fmu import KINDS, build_fmu

    out = tmp_path_factory.mktemp("shutoff_fmu")
    return {k: build_fmu(k, out / f"{k}.fmu", shut.gen_dir, progress=lambda m: None) for k in KINDS}


def test_fmus_carry_the_valve(shut_fmus):
    import fmpy
    from fmpy.validation import validate_fmu

    want = {
        "controller": {"supply_cut": ("output", "Integer")},
        "plant": {"supply_cut": ("input", "Integer"), "p_line": ("output", "Real")},
        "closed-loop": {"supply_cut": ("output", "Integer"), "p_line": ("output", "Real")},
    }
    for kind, path in shut_fmus.items():
        assert validate_fmu(str(path)) == [], kind
        names = {v.name: v for v in fmpy.read_model_description(str(path)).modelVariables}
        for name, (causality, typ) in want[kind].items():
            assert names[name].causality == causality and names[name].type == typ, (kind, name)


def test_plant_fmu_line_and_controller_fmu_cut_match_the_c(shut, shut_fmus):
    """The plant FMU cut then reopened against pmpm_plant_period with the same command (bit for bit expected,
    1e-6 Pa allowed); the controller FMU fed a stuck-open inlet's readings against pmpm_ctrl_step (equal)."""
    from pmpm_codegen.sim.plant_config import load_plant_config

    from .test_fmu import TS, _Slave

    si = shut.manifest["config"]
    ffi, lib = shut.ffi, shut.lib
    plant = _Slave(shut_fmus["plant"], "plant")
    vr_cut = plant.vr["supply_cut"]
    plant.start()
    with pytest.raises(Exception, match="fmi2SetInteger"):
        plant.fmu.setInteger([vr_cut], [2])
    assert any("supply_cut = 2: expected 0 (open) or 1 (shut)" in m for m in plant.messages), plant.messages
    cfg = load_plant_config(si=si)
    params = ffi.new("pmpm_real[]", list(cfg.params()))
    x = ffi.new("pmpm_real[]", lib.PMPM_PLANT_NX)
    for i in range(3):
        x[6 + i] = si["design"]["operating_point"]["pressure_gauge"][i]
    pwm = _pwm(ffi, si, cfg.valves["dt_max"])
    pwm.resolution, pwm.min_pulse = cfg.valves["resolution"], cfg.valves["min_pulse"]
    level, duty, d_p = ffi.new("pmpm_real[6]"), ffi.new("pmpm_real[6]"), ffi.new("pmpm_real[3]")
    worst, lines = 0.0, []
    for k, u in enumerate([0] * 5 + [1] * 10 + [0] * 10):
        plant.fmu.setInteger([vr_cut], [u])
        plant.fmu.doStep(k * TS, TS)
        x[I_CUT] = float(u)
        lib.pmpm_plant_period(x, level, duty, d_p, params, pwm)
        want = si["air"]["supply_pressure"] - x[I_LINE]
        got = plant.get(["p_line"])[0]
        lines.append(got)
        worst = max(worst, abs(got - want))
    plant.close()
    assert worst <= 1e-6, worst
    assert min(lines) < 0.05 * si["air"]["supply_pressure"] and lines[-1] > 0.95 * si["air"]["supply_pressure"]

    ctrl = _Slave(shut_fmus["controller"], "ctrl").start()
    c = shut.controller()
    nq = si["derived"]["n_q"]
    z = np.zeros(nq)
    readings, p_op = _rest(shut, 90)
    readings[60:, 0] = p_op[0] + 2.0e4 * np.arange(1, 31)
    names = [f"theta[{i}]" for i in (1, 2, 3)] + [f"p[{i}]" for i in (1, 2, 3)]
    cuts = []
    for k, p in enumerate(readings):
        ctrl.set(names, np.concatenate([np.zeros(3), p]))
        ctrl.fmu.doStep(k * TS, TS)
        _, st = c.step(np.zeros(3), p, z, z, z, z)
        got = ctrl.fmu.getInteger([ctrl.vr["supply_cut"], ctrl.vr["status"]])
        assert got[1] == st and got[0] == int(bool(st & lib.PMPM_STATUS_SUPPLY_CUT)), k
        cuts.append(got[0])
    ctrl.close()
    assert cuts[-1] == 1 and cuts[59] == 0


def test_closed_loop_fmu_reproduces_the_simulator_with_the_valve(shut, shut_fmus):
    """The closed-loop FMU (pmpm_sim_sample, then the valve's command) against the simulator's loop with the valve
    (sim/runner.py's Python loop), the tolerances of tests/test_fmu.py; fault-free: the supply never cut."""
    from pmpm_codegen.sim.plant_config import load_plant_config
    from pmpm_codegen.sim.runner import Simulator, inputs
    from pmpm_codegen.sim.scenarios import scenario

    from .test_fmu import ANGLE_TOL, DUTY_TOL, PRESSURE_TOL, TS, run_closed_loop_fmu

    sim = Simulator.from_library(shut)
    plant = load_plant_config(None, sim.si)
    sc = scenario("disturbance")
    log = sim.run(sc, "arc", plant)
    n_pre, ref, sensor, dist = inputs(sc, plant, sim.si["derived"]["n_q"], TS)
    res = run_closed_loop_fmu(shut_fmus["closed-loop"], ref, sensor, dist)
    m = len(log.t)
    theta = np.stack([res[f"theta[{i}]"] for i in (1, 2, 3)], 1)[n_pre : n_pre + m]
    p = np.stack([res[f"p[{i}]"] for i in (1, 2, 3)], 1)[n_pre : n_pre + m]
    duty = np.stack([res[f"duty[{i}]"] for i in range(1, 7)], 1)[n_pre + 1 : n_pre + 1 + m]
    assert np.max(np.abs(log.theta)) > 0.04
    assert np.max(np.abs(theta - log.theta)) <= ANGLE_TOL
    assert np.max(np.abs(duty - log.duty)) <= DUTY_TOL
    assert np.max(np.abs(p - log.p)) <= PRESSURE_TOL
    assert np.array_equal(res["status"][n_pre + 1 : n_pre + 1 + m], log.status)
    assert not np.any(log.status & shut.lib.PMPM_STATUS_SUPPLY_CUT)


def test_the_c_loop_drives_the_valve_as_the_python_loop(shut, monkeypatch):
    """pmpm_sim.c's sample sets the valve's command from the sample's status after its period, as sim/runner.py's
    Python loop does: with a pressure reading 30 kPa high on muscle 0 for 1 s (a hold, so a cut) the C loop and the
    Python loop (the same controller driven through ``step``) give the same logs bit for bit."""
    from pmpm_codegen.sim import runner
    from pmpm_codegen.sim.plant_config import load_plant_config
    from pmpm_codegen.sim.scenarios import scenario

    real_inputs = runner.inputs

    def offset_inputs(sc, plant, nq, Ts, seed=None):
        n_pre, ref, sensor, dist = real_inputs(sc, plant, nq, Ts, seed)
        sensor = sensor.copy()
        k0 = n_pre + int(round(3.0 / Ts))
        sensor[k0 : k0 + int(round(1.0 / Ts)), 3] += 3.0e4
        return n_pre, ref, sensor, dist

    monkeypatch.setattr(runner, "inputs", offset_inputs)
    sim = runner.Simulator.from_library(shut)
    plant = load_plant_config(None, sim.si)
    sc = scenario("sine")
    log_c = sim.run(sc, "arc", plant)
    ctrl = sim.ctrl_lib.controller()
    sim.ctrl_lib.lib.pmpm_ctrl_set_mode(ctrl.state, runner.MODES["arc"])
    log_py = sim.run(sc, "arc", plant, step=lambda k, y, p, r: ctrl.step(y, p, r[0], r[1], r[2], r[3]))
    cut = shut.lib.PMPM_STATUS_SUPPLY_CUT
    assert np.any(log_c.status.astype(int) & cut)
    for name in ("theta", "p", "duty", "status"):
        assert np.array_equal(getattr(log_c, name), getattr(log_py, name)), name
