"""The simulator's plant (truth model, generated C) checked by identities it must satisfy.

- Power balance of the rigid body at 1000 random states: theta'^T M theta'' + 1/2 theta'^T M' theta'
  equals the power of the applied torques (muscles, damping, gravity from U = m g l_c cos(x) cos(y),
  disturbance); M' by central differences of I_p, so 1e-6 relative. This checks the Coriolis term
  (Christoffel symbols), the gravity sign and the torque mapping together.
- With the polytropic exponents, valve area, temperature and dead volume of the controller's model,
  the plant's pressure rate equals Eq. 4 (pmpm_pressure_rate) with q_m from the flow gains; 1e-10.
- PWM driver rules (quantisation, minimum pulse) and switching counts of pmpm_plant_period.
- The shipped integrator step against a 10 us step, one period at a time along a closed loop of the 1 Hz sine: the
  posture below a fifth of the encoder's step, the pressures below half the ADC's step.
- The richer truth (valve dead time, Dahl muscle hysteresis, supply droop, sensor offsets), each
  switched off, gives the plant without it: the rhs bit for bit, the period integrator equal to a
  port of the integrator without dead time (1e-10). The dead time delays every valve edge by
  exactly t_d: spool positions against the exact lag of the delayed command (1e-12) and the whole
  state against the same plant without dead time driven by the delayed command on a finer PWM grid
  (1e-9). The hysteresis gives a closed force-contraction loop whose dissipated energy
  4 F_h (A - delta tanh(A/delta)) and mid-stroke band 2 F_h (1 - sech(A/delta)) match the Dahl
  model (1e-3), band never above 2 F_h. The droop lowers the inlet flow by the orifice formula
  evaluated at p_s - dp_sup (1e-9; to first order -dp_sup dq/dp_s by finite differences). The
  sensor offsets shift the controller's readings by exactly the offsets. Monte Carlo draws and the
  strict validation cover every new key.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from pmpm_codegen.bench.loop import _Without
from pmpm_codegen.config import ConfigError
from pmpm_codegen.model.plant import I_HYST, I_SPOOL, I_SUPPLY, N_STATE, PARAMS
from pmpm_codegen.sim.plant_config import SENSOR_DRAWN, load_plant_config

IDX = {name: i for i, (name, _, _) in enumerate(PARAMS)}


def _pad(x15):
    """A 15-entry state (theta, theta_dot, p, spools) with the later states (hysteresis, supply) at 0."""
    return np.concatenate([x15, np.zeros(N_STATE - len(x15))])


@pytest.fixture(scope="module")
def base_params(si):
    prm = load_plant_config(si=si).params().copy()
    prm[IDX["inertia_scale"]] = 1.0
    prm[IDX["unit_mass_scale"]] = 1.0
    prm[IDX["friction_coulomb"]] = 0.0
    prm[IDX["friction_viscous"]] = 0.0
    return prm


def test_rigid_body_power_balance(lib, si, base_params):
    rng = np.random.default_rng(3)
    ws = np.array(si["derived"]["workspace"])
    h = 1e-6
    worst = 0.0
    for _ in range(1000):
        th, thd = rng.uniform(ws[:, 0], ws[:, 1]), rng.uniform(-1, 1, 3)
        p, d_p = rng.uniform(0.2e5, 4.5e5, 3), rng.uniform(-1, 1, 3)
        x = _pad(np.concatenate([th, thd, p, rng.uniform(0, 1, 6)]))
        prm = base_params.copy()
        prm[IDX["gravity_moment"]] = rng.uniform(0, 0.5)
        thdd = lib.call("pmpm_plant_rhs", x, np.zeros(6), d_p, prm)["x_dot"][3:6]
        M = lib.call("pmpm_inertia", th)["I_p"]
        Mdot = (lib.call("pmpm_inertia", th + h * thd)["I_p"] - lib.call("pmpm_inertia", th - h * thd)["I_p"]) / (2 * h)
        k = lib.call("pmpm_kinematics", th)
        mus = lib.call("pmpm_muscle_force", k["x_m"], np.zeros(3))
        F = prm[IDX["force_scale"]] * p * mus["dF_dp"] + prm[IDX["rubber_scale"]] * mus["F_m"]
        G = k["G"]
        cs = prm[[IDX["c_s0"], IDX["c_s1"], IDX["c_s2"]]]
        mgl = prm[IDX["gravity_moment"]]
        tau_g = mgl * np.array([np.sin(th[0]) * np.cos(th[1]), np.cos(th[0]) * np.sin(th[1]), 0.0])
        tau = k["J_p"].T @ F - G.T @ np.diag(cs) @ G @ thd + tau_g - d_p
        lhs = thd @ M @ thdd + 0.5 * thd @ Mdot @ thd
        rhs = thd @ tau
        scale = np.abs(thd) @ (np.abs(k["J_p"].T @ F) + np.abs(tau_g) + 1.0)
        worst = max(worst, abs(lhs - rhs) / scale)
    assert worst < 1e-6, worst


def test_pressure_rate_reduces_to_eq4(lib, si, base_params):
    rng = np.random.default_rng(4)
    ws = np.array(si["derived"]["workspace"])
    prm = base_params.copy()
    lam_a, lam_b = 1.2, 1.3
    prm[IDX["alpha_in"]] = prm[IDX["alpha_out"]] = lam_b
    prm[IDX["alpha_volume"]] = lam_a
    prm[IDX["area_scale"]] = 1.0
    prm[IDX["temperature"]] = si["air"]["temperature"]
    prm[IDX["dead_volume"]] = si["muscle"]["dead_volume"]
    for _ in range(1000):
        th, thd = rng.uniform(ws[:, 0], ws[:, 1]), rng.uniform(-1, 1, 3)
        p = rng.uniform(0.2e5, 4.5e5, 3)
        s = rng.uniform(0, 1, 6)
        cmd = (rng.random(6) < 0.5).astype(float)
        xd = lib.call("pmpm_plant_rhs", _pad(np.concatenate([th, thd, p, s])), cmd, np.zeros(3), prm)["x_dot"]
        K = lib.call("pmpm_flow_gain", p)
        q = K["Kq_in"] * s[:3] - K["Kq_out"] * s[3:]
        want = lib.call("pmpm_pressure_rate", th, thd, p, q, np.full(3, lam_a), np.full(3, lam_b))["p_dot"]
        assert np.max(np.abs(xd[6:9] - want)) <= 1e-10 * max(1.0, np.max(np.abs(want)))
        assert np.allclose(xd[9:15], (cmd - s) / prm[IDX["spool_time"]], rtol=1e-12, atol=0)


def test_pwm_driver(lib):
    ffi = lib.ffi
    pwm = ffi.new("pmpm_pwm_t *")
    pwm.period, pwm.resolution, pwm.min_pulse, pwm.dt_max = 5e-3, 5e-6, 2e-4, 5e-4
    on = lambda d: lib.lib.pmpm_pwm_on_time(d, pwm)  # noqa: E731
    assert on(0.0) == 0.0 and on(-1.0) == 0.0 and on(float("nan")) == 0.0
    assert on(1.0) == pytest.approx(5e-3) and on(2.0) == pytest.approx(5e-3)
    assert on(0.5) == pytest.approx(2.5e-3)
    assert on(0.5003) == pytest.approx(2.5e-3)  # quantised to the 5 us tick
    assert on(0.03) == pytest.approx(2e-4)  # 150 us rounds up to the minimum pulse
    assert on(0.01) == 0.0  # 50 us is dropped
    assert on(0.97) == pytest.approx(5e-3 - 2e-4)  # a 150 us gap is widened to the minimum
    assert on(0.995) == pytest.approx(5e-3)  # a 25 us gap is closed


def test_plant_period_counts_switchings(lib, si, base_params):
    ffi = lib.ffi
    pwm = ffi.new("pmpm_pwm_t *")
    pwm.period, pwm.resolution, pwm.min_pulse, pwm.dt_max = si["control"]["sample_time"], 5e-6, 2e-4, 5e-4
    x = ffi.new("pmpm_real[]", [0.0] * 6 + [2e5] * 3 + [0.0] * (N_STATE - 9))
    level = ffi.new("pmpm_real[6]")
    d_p = ffi.new("pmpm_real[3]")
    prm = ffi.new("pmpm_real[]", list(base_params))
    half = ffi.new("pmpm_real[6]", [0.5, 0, 0, 0, 0, 0])
    assert lib.lib.pmpm_plant_period(x, level, ffi.new("pmpm_real[6]"), d_p, prm, pwm) == 0
    assert lib.lib.pmpm_plant_period(x, level, half, d_p, prm, pwm) == 2  # on at the start, off at mid-period
    full = ffi.new("pmpm_real[6]", [1, 0, 0, 0, 0, 0])
    assert lib.lib.pmpm_plant_period(x, level, full, d_p, prm, pwm) == 1  # opens, stays open
    assert lib.lib.pmpm_plant_period(x, level, full, d_p, prm, pwm) == 0
    p_before = x[6]
    assert lib.lib.pmpm_plant_period(x, level, half, d_p, prm, pwm) == 1  # stays on, closes at mid
    assert x[6] > p_before  # the inlet filled muscle 0


# ---------------------------------------------------------------------------------------------------
# the richer truth: valve dead time, Dahl hysteresis, supply droop, sensor offsets


def _with(prm, **kw):
    out = prm.copy()
    for k, v in kw.items():
        out[IDX[k]] = v
    return out


def _off(prm):
    """The new plant effects switched off (the sensor offsets live in the runner)."""
    return _with(prm, dead_time=0.0, hysteresis_force=0.0, supply_resistance=0.0)


def _random_state(rng, ws, p_lo=0.2e5, p_hi=4.5e5):
    return np.concatenate(
        [
            rng.uniform(ws[:, 0], ws[:, 1]),
            rng.uniform(-1, 1, 3),
            rng.uniform(p_lo, p_hi, 3),
            rng.uniform(0, 1, 6),
            rng.uniform(-1, 1, 3),
            [0.0],
        ]
    )


def test_new_effects_off_reduce_the_rhs_to_the_old_plant(lib, si, base_params):
    """F_h = 0: x_dot[0:15] does not depend on the hysteresis states (bit for bit); R_sup = 0 with
    dp_sup = 0: the supply state stays 0 exactly and the rest equals the state without it. The
    z = 0, dp_sup = 0 slice is the old plant (the power balance and Eq. 4 tests above)."""
    rng = np.random.default_rng(21)
    ws = np.array(si["derived"]["workspace"])
    prm_default = load_plant_config(si=si).params()
    for prm in (_off(base_params), _off(prm_default)):
        for _ in range(500):
            x = _random_state(rng, ws)
            cmd, d_p = (rng.random(6) < 0.5).astype(float), rng.uniform(-1, 1, 3)
            x0 = x.copy()
            x0[I_HYST : I_HYST + 3] = 0.0
            xd = lib.call("pmpm_plant_rhs", x, cmd, d_p, prm)["x_dot"]
            xd0 = lib.call("pmpm_plant_rhs", x0, cmd, d_p, prm)["x_dot"]
            assert np.array_equal(xd[:I_HYST], xd0[:I_HYST])
            assert xd[I_SUPPLY] == 0.0 and xd0[I_SUPPLY] == 0.0
            # with z = 0 the hysteresis amplitude does not matter either
            xd_h = lib.call("pmpm_plant_rhs", x0, cmd, d_p, _with(prm, hysteresis_force=7.0))["x_dot"]
            assert np.array_equal(xd_h[:I_HYST], xd0[:I_HYST])


def _pwm(ffi, period, dt_max=5e-4, min_pulse=2e-4, resolution=5e-6):
    pwm = ffi.new("pmpm_pwm_t *")
    pwm.period, pwm.resolution, pwm.min_pulse, pwm.dt_max = period, resolution, min_pulse, dt_max
    return pwm


def _periods(lib, x0, prm, pwm, duties, level0=None):
    """Run pmpm_plant_period over the duty rows; the state after each period, the levels, the switchings."""
    ffi = lib.ffi
    x = ffi.new("pmpm_real[]", list(x0))
    level = ffi.new("pmpm_real[6]", [0.0] * 6 if level0 is None else list(level0))
    d_p, p_c = ffi.new("pmpm_real[3]"), ffi.new("pmpm_real[]", list(prm))
    xs, levels, sw = [], [], []
    for u in duties:
        sw.append(lib.lib.pmpm_plant_period(x, level, ffi.new("pmpm_real[6]", list(u)), d_p, p_c, pwm))
        xs.append(np.array(ffi.unpack(x, N_STATE)))
        levels.append(np.array(ffi.unpack(level, 6)))
    return np.array(xs), np.array(levels), sw


def _old_period(lib, x, duty, prm, pwm):
    """Port of the integrator before the dead time (the PWM edges at the on-times; spools exact), with today's
    stage rule (Kutta's RK3 on theta, theta_dot, p), on pmpm_plant_rhs."""
    T, tau = pwm.period, prm[IDX["spool_time"]]
    t_on = np.array([lib.lib.pmpm_pwm_on_time(u, pwm) for u in duty])
    cmd = (t_on > 0).astype(float)

    def f(xx, s):
        y = xx.copy()
        y[I_SPOOL : I_SPOOL + 6] = s
        return lib.call("pmpm_plant_rhs", y, cmd, np.zeros(3), prm)["x_dot"][:9]

    def advance(x, dur):
        n = max(1, int(np.ceil(dur / pwm.dt_max - 1e-9)))
        h = dur / n
        for _ in range(n):
            s0 = x[I_SPOOL : I_SPOOL + 6].copy()
            s_half = cmd + (s0 - cmd) * np.exp(-0.5 * h / tau)
            s_end = cmd + (s0 - cmd) * np.exp(-h / tau)
            k1 = f(x, s0)
            t = x.copy()
            t[:9] = x[:9] + 0.5 * h * k1
            k2 = f(t, s_half)
            t = x.copy()
            t[:9] = x[:9] + h * (2.0 * k2 - k1)
            k3 = f(t, s_end)
            x[:9] += h / 6.0 * (k1 + 4.0 * k2 + k3)
            x[I_SPOOL : I_SPOOL + 6] = s_end

    t = 0.0
    while t < T:
        t_next = T
        for i in range(6):
            if cmd[i] > 0 and t < t_on[i] < t_next:
                t_next = t_on[i]
        advance(x, t_next - t)
        t = t_next
        for i in range(6):
            if cmd[i] > 0 and t_on[i] <= t and t_on[i] < T:
                cmd[i] = 0.0
    return x


def test_zero_dead_time_is_the_old_integrator(lib, si):
    """With t_d = 0 (and F_h = 0, R_sup = 0) pmpm_plant_period equals the integrator it replaced."""
    ffi = lib.ffi
    pwm = _pwm(ffi, si["control"]["sample_time"])
    prm = _off(load_plant_config(si=si).params())
    rng = np.random.default_rng(5)
    duties = [np.zeros(6), np.ones(6) * [1, 0, 0, 0, 1, 1], [0.5, 0.03, 0.97, 0.2, 0.0, 1.0]]
    duties += [rng.uniform(-0.1, 1.1, 6) for _ in range(5)]
    x0 = _pad(np.concatenate([[0.02, -0.01, 0.0, 0.1, -0.2, 0.0], [2.0e5, 2.5e5, 1.5e5], [0.0] * 6]))
    xs, _, _ = _periods(lib, x0, prm, pwm, duties)
    x = x0.copy()
    for k, u in enumerate(duties):
        x = _old_period(lib, x, u, prm, pwm)
        assert np.allclose(xs[k][:15], x[:15], rtol=1e-10, atol=1e-12), k
        assert xs[k][I_SUPPLY] == 0.0


class _PeriodSpy(_Without):
    """The library with pmpm_sim_run hidden (the runner falls back to its Python loop) and every
    pmpm_plant_period call recorded: the state, levels, duties, disturbance and parameters it started from."""

    def __init__(self, lib):
        super().__init__(lib.lib, "pmpm_sim_run")
        self._ffi, self.calls = lib.ffi, []

    def pmpm_plant_period(self, x, level, duty, d_p, params, pwm):
        ffi = self._ffi
        self.calls.append(
            [
                np.array(ffi.unpack(a, n))
                for a, n in ((x, N_STATE), (level, 6), (duty, 6), (d_p, 3), (params, len(PARAMS)))
            ]
        )
        return self._lib.pmpm_plant_period(x, level, duty, d_p, params, pwm)


@pytest.mark.parametrize("law", ["arc", "pid"])
def test_one_period_error_against_a_fine_step(lib, si, law):
    """The shipped step (plant.toml's valves.dt_max, Kutta's RK3) against a 10 us step, one period at a time from
    the states a closed loop passes through (the 1 Hz sine, the largest envelope sine: valves saturated, muscles
    filled to the supply): the posture below a fifth of the encoder's step (measured 5.0e-4 mrad on 0.096), the
    pressures below half the ADC's step (measured 7 Pa on 244; 3.7e-3 mrad and 79 Pa at a 1 ms step;
    docs/design-notes.md "The plant's integrator")."""
    from pmpm_codegen.sim.runner import Simulator
    from pmpm_codegen.sim.scenarios import envelope_scenario

    plant = load_plant_config(si=si)
    sim = Simulator.from_library(lib)
    spy = _PeriodSpy(lib)
    sim.plant_lib = SimpleNamespace(lib=spy, ffi=lib.ffi, map_output=lib.map_output)
    sim.run(envelope_scenario("sine@1", si), law, plant)
    ffi = lib.ffi
    shipped = _pwm(ffi, si["control"]["sample_time"], dt_max=plant.valves["dt_max"])
    fine = _pwm(ffi, si["control"]["sample_time"], dt_max=1e-5)
    worst = np.zeros(2)
    for x0, lv, u, dp, prm in spy.calls[::4]:
        ends = []
        for pwm in (shipped, fine):
            x, level = ffi.new("pmpm_real[]", list(x0)), ffi.new("pmpm_real[6]", list(lv))
            args = (
                ffi.new("pmpm_real[6]", list(u)),
                ffi.new("pmpm_real[3]", list(dp)),
                ffi.new("pmpm_real[]", list(prm)),
            )
            lib.lib.pmpm_plant_period(x, level, *args, pwm)
            ends.append(np.array(ffi.unpack(x, N_STATE)))
        d = np.abs(ends[0] - ends[1])
        worst = np.maximum(worst, [d[0:3].max(), d[6:9].max()])
    q_th = np.radians(plant.sensors["angle_resolution_deg"])
    print(f"one period, {law}: posture {worst[0]:.2e} rad ({worst[0] / q_th:.3f} steps), pressure {worst[1]:.1f} Pa")
    assert worst[0] < 0.2 * q_th and worst[1] < 0.5 * plant.sensors["pressure_resolution"]


def _lag_through(s0, edges, t0, t1, tau, c0):
    """Exact first-order lag from s0 at t0 to t1 following a 0/1 command that starts at c0 and toggles at edges."""
    s, t, c = s0, t0, c0
    for e in sorted(e for e in edges if t0 < e < t1):
        s = c + (s - c) * np.exp(-(e - t) / tau)
        t, c = e, 1.0 - c
    return c + (s - c) * np.exp(-(t1 - t) / tau)


def test_dead_time_shifts_every_valve_edge(lib, si, base_params):
    """Spool positions after each period equal the exact lag of the command delayed by t_d on the
    global time axis (pulses on [kT, kT + t_on,k) become [kT + t_d, kT + t_on,k + t_d)), including an
    off edge carried into the next period; the level and the switch counts follow the command."""
    ffi = lib.ffi
    T, d, tau = si["control"]["sample_time"], 0.73e-3, 1.0e-3
    pwm = _pwm(ffi, T)
    prm = _with(base_params, dead_time=d, spool_time=tau)
    u0 = [0.4, 0.9, 0.0, 1.0, 1.0, 0.5, 0.97, 0.0]  # inlet 0: partial, carried over, full, widened gap
    u4 = [0.0, 0.2, 1.0, 0.6, 0.0, 0.0, 1.0, 0.3]  # outlet 1
    duties = [[a, 0, 0, 0, b, 0] for a, b in zip(u0, u4)]
    x0 = _pad(np.concatenate([np.zeros(6), [2.0e5] * 3, np.zeros(6)]))
    xs, levels, sw = _periods(lib, x0, prm, pwm, duties)
    for valve, u in ((0, u0), (4, u4)):
        t_on = [lib.lib.pmpm_pwm_on_time(v, pwm) for v in u]
        # the delayed command on the global axis: merge touching pulses into intervals, list the edges
        spans = []
        for k, w in enumerate(t_on):
            if w <= 0:
                continue
            a, b = k * T + d, k * T + w + d
            if spans and abs(spans[-1][1] - a) < 1e-12:
                spans[-1][1] = b
            else:
                spans.append([a, b])
        edges = [e for sp in spans for e in sp]
        for k in range(len(u)):
            want = _lag_through(0.0, edges, 0.0, (k + 1) * T, tau, 0.0)
            assert xs[k][I_SPOOL + valve] == pytest.approx(want, abs=1e-12), (valve, k)
            assert levels[k][valve] == pytest.approx(t_on[k] / T, abs=1e-15)
    for v in (1, 2, 3, 5):
        assert np.all(xs[:, I_SPOOL + v] == 0.0)
    # commanded edges per period (valve 0 + valve 4: an opening unless it was on at the end of the
    # previous period, a closing for a partial pulse), unchanged by the dead time
    assert sw == [2 + 0, 2 + 2, 0 + 1, 1 + 1, 0 + 0, 1 + 0, 2 + 1, 0 + 1]


def test_dead_time_delays_the_pressure_response(lib, si, base_params):
    """The whole state under a dead time t_d equals the plant without dead time driven by the command
    delayed by t_d (emulated on a PWM grid 10 x finer that holds each valve on or off), so the
    pressures respond exactly t_d later; a delay off by one grid step does not match."""
    ffi = lib.ffi
    T, d, fine = 1.0e-3, 0.3e-3, 1.0e-4
    prm = _with(base_params, dead_time=d, hysteresis_force=4.0, supply_resistance=2.5e6)
    pwm = _pwm(ffi, T, dt_max=1e-4, min_pulse=0.0, resolution=1e-6)
    pwm_f = _pwm(ffi, fine, dt_max=1e-4, min_pulse=0.0, resolution=1e-6)
    u_in0 = [1.0, 0.9, 0.2, 0.0, 0.6, 0.0, 0.0, 0.0]
    u_out4 = [0.5, 0.0, 1.0, 0.3, 0.0, 0.0, 0.7, 0.0]
    duties = [[a, 0, 0, 0, b, 0] for a, b in zip(u_in0, u_out4)]
    x0 = _pad(np.concatenate([[0.01, 0.0, 0.0, 0.0, 0.0, 0.0], [2.0e5] * 3, np.zeros(6)]))
    xa, _, _ = _periods(lib, x0, prm, pwm, duties)

    def fine_run(shift):
        n_sub = int(round(T / fine))
        rows = []
        for j in range(n_sub * len(duties)):
            t = j * fine + 0.5 * fine - shift  # middle of the fine period, in command time
            k = int(np.floor(t / T))
            row = np.zeros(6)
            if 0 <= k < len(duties):
                for v in (0, 4):
                    row[v] = 1.0 if t - k * T < duties[k][v] * T else 0.0
            rows.append(row)
        xb, _, _ = _periods(lib, x0, _with(prm, dead_time=0.0), pwm_f, rows)
        return xb[n_sub - 1 :: n_sub]

    xb = fine_run(d)
    scale = np.maximum(np.abs(xa), 1.0)
    assert np.max(np.abs(xa - xb) / scale) < 1e-9
    # the pressures did respond (inlet 0 filled muscle 0), and one fine step less or more delay is visible
    assert xa[1][6] - x0[6] > 2e3
    for wrong in (d - fine, d + fine):
        assert np.max(np.abs(fine_run(wrong)[:, 6:9] - xa[:, 6:9])) > 100.0
    # within the dead time nothing reaches the spools: a full-on period of length t_d from closed is a closed one
    pwm_d = _pwm(ffi, d, dt_max=1e-4, min_pulse=0.0, resolution=1e-6)
    on, _, _ = _periods(lib, x0, prm, pwm_d, [[1, 1, 1, 1, 1, 1]])
    off, _, _ = _periods(lib, x0, prm, pwm_d, [[0] * 6])
    assert np.array_equal(on, off)


def test_hysteresis_force_and_state_equations(lib, si, base_params):
    """z_i' = (x_m,i' - |x_m,i'| z_i) / delta_h with x_m' = J_p theta', and the force -F_h z enters the
    torques through J_p^T: M (theta''(z) - theta''(0)) = -F_h J_p^T z."""
    rng = np.random.default_rng(8)
    ws = np.array(si["derived"]["workspace"])
    F_h, delta = 6.0, 0.8e-3
    prm = _with(base_params, hysteresis_force=F_h, hysteresis_length=delta)
    for _ in range(300):
        x = _random_state(rng, ws)
        th, thd, z = x[0:3], x[3:6], x[I_HYST : I_HYST + 3]
        k = lib.call("pmpm_kinematics", th)
        xd = lib.call("pmpm_plant_rhs", x, np.zeros(6), np.zeros(3), prm)["x_dot"]
        xmd = k["J_p"] @ thd
        assert np.allclose(xd[I_HYST : I_HYST + 3], (xmd - np.abs(xmd) * z) / delta, rtol=1e-12, atol=1e-9)
        x0 = x.copy()
        x0[I_HYST : I_HYST + 3] = 0.0
        xd0 = lib.call("pmpm_plant_rhs", x0, np.zeros(6), np.zeros(3), prm)["x_dot"]
        M = lib.call("pmpm_inertia", th)["I_p"]
        want = -F_h * k["J_p"].T @ z
        assert np.allclose(M @ (xd[3:6] - xd0[3:6]), want, rtol=1e-9, atol=1e-9 * max(1.0, np.max(np.abs(want))))


def test_hysteresis_closed_loop_under_slow_cyclic_contraction(lib, si, base_params):
    """A slow roll cycle (+-4 deg, 5 s) moves every muscle monotonically up and down; the hysteresis
    state integrated from the plant's own z' closes a loop (second cycle = first to 1e-6) whose force
    -F_h z against x_m encloses the Dahl area 4 F_h (A - delta tanh(A/delta)) > 0 (the energy
    dissipated per cycle), with the band between the extending and contracting branches positive,
    never above 2 F_h, and 2 F_h (1 - sech(A/delta)) at mid-stroke."""
    F_h, delta = 6.0, 1.0e-3
    prm = _with(base_params, hysteresis_force=F_h, hysteresis_length=delta)
    amp, w = np.radians(4.0), 2 * np.pi / 5.0
    n = 2000  # RK4 steps per cycle
    h = 2 * np.pi / w / n

    def posture(t):
        return np.array([amp * np.sin(w * t), 0.0, 0.0]), np.array([amp * w * np.cos(w * t), 0.0, 0.0])

    def zdot(t, z):
        th, thd = posture(t)
        x = np.concatenate([th, thd, [2.0e5] * 3, np.zeros(6), z, [0.0]])
        return lib.call("pmpm_plant_rhs", x, np.zeros(6), np.zeros(3), prm)["x_dot"][I_HYST : I_HYST + 3]

    z = np.zeros(3)
    Z, X = [z.copy()], [lib.call("pmpm_kinematics", posture(0.0)[0])["x_m"]]
    for k in range(2 * n):
        t = k * h
        k1 = zdot(t, z)
        k2 = zdot(t + h / 2, z + h / 2 * k1)
        k3 = zdot(t + h / 2, z + h / 2 * k2)
        k4 = zdot(t + h, z + h * k3)
        z = z + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        Z.append(z.copy())
        X.append(lib.call("pmpm_kinematics", posture(t + h)[0])["x_m"])
    Z, X = np.array(Z), np.array(X)
    assert np.max(np.abs(Z[2 * n] - Z[n])) < 1e-6  # the loop closes
    z2, x2 = Z[n:], X[n:]
    F = -F_h * z2  # the hysteresis force, through the torques as checked above
    for i in range(3):
        xm = x2[:, i]
        A = 0.5 * (xm.max() - xm.min())
        assert 2 * delta < A
        assert np.sum(np.diff(np.sign(np.diff(xm))) != 0) == 2  # one contraction, one extension
        dissipated = -np.sum(0.5 * (F[1:, i] + F[:-1, i]) * np.diff(xm))  # -closed integral of F dx_m
        want = 4 * F_h * (A - delta * np.tanh(A / delta))
        assert dissipated > 0 and dissipated == pytest.approx(want, rel=1e-3)
        # the two branches on a common contraction grid
        up = np.gradient(xm) > 0  # contracting
        grid = np.linspace(xm.min(), xm.max(), 201)[1:-1]
        f_con = np.interp(grid, *_sorted(xm[up], F[up, i]))
        f_ext = np.interp(grid, *_sorted(xm[~up], F[~up, i]))
        band = f_ext - f_con
        assert np.all(band > 0) and np.max(band) <= 2 * F_h * (1 + 1e-9)
        mid = np.interp(0.5 * (xm.min() + xm.max()), grid, band)
        assert mid == pytest.approx(2 * F_h * (1 - 1 / np.cosh(A / delta)), rel=1e-3)


def _sorted(x, y):
    o = np.argsort(x)
    return x[o], y[o]


def _orifice(si, p_hi, p_lo):
    """Signed p_u Psi(p_d/p_u) (Richer & Hurmuzlu, the rig data's formula), flow from p_hi to p_lo."""
    kappa, R = si["air"]["kappa"], si["air"]["gas_constant"]
    pcr = (2 / (kappa + 1)) ** (kappa / (kappa - 1))
    c2 = np.sqrt(2 * kappa / (R * (kappa - 1)))
    up, dn = np.maximum(p_hi, p_lo), np.minimum(p_hi, p_lo)
    s = np.clip(dn / up, pcr, 1.0)
    return np.where(p_hi >= p_lo, 1.0, -1.0) * up * c2 * s ** (1 / kappa) * np.sqrt(1 - s ** ((kappa - 1) / kappa))


def test_supply_droop_lowers_the_inlet_flow(lib, si, base_params):
    """With dp_sup the inlet valves see p_s - dp_sup: the inlet flow, read off the pressure rates, is
    q(p_s - dp_sup)/q(p_s) times the stiff-supply one (1e-9), to first order -dp_sup dq/dp_s by
    finite differences of the formula; dp_sup' = (R_sup sum q_in - dp_sup)/tau_sup with q_in from the
    formula (1e-9)."""
    rng = np.random.default_rng(13)
    ws = np.array(si["derived"]["workspace"])
    R_sup, tau = 2.5e6, 2.5e-3
    prm = _with(base_params, supply_resistance=R_sup, supply_time=tau)
    p_atm, p_s = si["air"]["atmospheric_pressure"], si["derived"]["supply_pressure_abs"]
    ae = si["valve"]["effective_area"] * prm[IDX["area_scale"]] / np.sqrt(prm[IDX["temperature"]])
    rhs = lambda x: lib.call("pmpm_plant_rhs", x, np.zeros(6), np.zeros(3), prm)["x_dot"]  # noqa: E731
    for trial in range(300):
        x = _random_state(rng, ws, 0.2e5, 4.0e5)
        x[I_SPOOL + 3 : I_SPOOL + 6] = 0.0  # outlets closed
        x[I_SPOOL : I_SPOOL + 3] = rng.uniform(0.2, 1.0, 3)
        pa = x[6:9] + p_atm
        dp = rng.uniform(0.0, 0.4e5) if trial else 500.0
        x0, x1, xc = x.copy(), x.copy(), x.copy()
        x1[I_SUPPLY] = dp
        xc[I_SPOOL : I_SPOOL + 3] = 0.0
        d0, d1, dc = rhs(x0), rhs(x1), rhs(xc)
        ratio = (d1[6:9] - d0[6:9]) / (d0[6:9] - dc[6:9])  # q_in(p_s - dp) / q_in(p_s) - 1
        want = _orifice(si, p_s - dp, pa) / _orifice(si, p_s, pa) - 1
        assert np.allclose(ratio, want, rtol=1e-9, atol=1e-12)
        if trial == 0:  # small droop: first order in dp, slope by central differences of the formula
            hh = 10.0
            slope = (_orifice(si, p_s + hh, pa) - _orifice(si, p_s - hh, pa)) / (2 * hh)
            assert np.allclose(ratio, -dp * slope / _orifice(si, p_s, pa), rtol=1e-2)
            assert np.all(ratio < 0)
        q = x[I_SPOOL : I_SPOOL + 3] * ae * _orifice(si, p_s - dp, pa)
        assert d1[I_SUPPLY] == pytest.approx((R_sup * q.sum() - dp) / tau, rel=1e-9, abs=1e-6)
    # in the integrator: an open inlet builds a droop towards R_sup q; a stiff supply keeps it at 0
    ffi = lib.ffi
    pwm = _pwm(ffi, si["control"]["sample_time"])
    x0 = _pad(np.concatenate([np.zeros(6), [1.0e5] * 3, np.zeros(6)]))
    xs, _, _ = _periods(lib, x0, prm, pwm, [[1, 0, 0, 0, 0, 0]] * 4)
    q_choked = ae * _orifice(si, p_s, np.array([p_atm + 1.5e5]))[0]
    assert 0.5 * R_sup * q_choked < xs[-1][I_SUPPLY] < 1.05 * R_sup * q_choked
    xs, _, _ = _periods(lib, x0, _with(prm, supply_resistance=0.0), pwm, [[1, 0, 0, 0, 0, 0]] * 4)
    assert np.all(xs[:, I_SUPPLY] == 0.0)


def test_sensor_offsets_shift_the_readings(build_dir, si, monkeypatch):
    """The controller reads theta + offset (roll, pitch; yaw 0 when not measured) and p + offset, exactly:
    the logged readings against the true posture for the double build (whatever runs the loop), and the
    pressures handed to the controller (seen from Python: the float controller's loop) against the true
    pressures."""
    from pmpm_codegen.bindings import Controller
    from pmpm_codegen.sim.runner import Simulator
    from pmpm_codegen.sim.scenarios import Scenario, scenario

    from .conftest import GENERATED

    quiet = load_plant_config(si=si).with_sensors(
        angle_noise_deg=0.0, pressure_noise=0.0, angle_resolution_deg=0.0, pressure_resolution=0.0
    )
    seen = []
    step = Controller.step

    def spy(self, theta, p, *rest):
        seen.append((np.array(theta, float), np.array(p, float)))
        return step(self, theta, p, *rest)

    monkeypatch.setattr(Controller, "step", spy)
    sc = Scenario("short", 0.5, scenario("step").reference)
    pressures_checked = 0
    for precision in ("double", "float"):
        sim = Simulator(GENERATED, build_dir, precision)
        for off_a, off_p in (([0.013, -0.021], [700.0, -350.0, 90.0]), ([0.0, 0.0], [0.0, 0.0, 0.0])):
            seen.clear()
            log = sim.run(sc, "arc", quiet.with_sensors(angle_offset_deg=off_a, pressure_offset=off_p))
            assert len(log.t) == 101
            assert np.allclose(log.y[:, :2] - log.theta[:, :2], np.radians(off_a), rtol=0, atol=1e-15)
            assert np.all(log.y[:, 2] == 0.0)
            if seen:  # the loop ran in Python: the readings handed to the controller
                y = np.array([s[0] for s in seen[-len(log.t) :]])
                pm = np.array([s[1] for s in seen[-len(log.t) :]])
                assert np.array_equal(y, log.y)
                assert np.allclose(pm - log.p, off_p, rtol=0, atol=1e-9)
                pressures_checked += 1
    assert pressures_checked >= 2


def test_montecarlo_draws_the_new_parameters(si):
    base = load_plant_config(si=si)
    rng = np.random.default_rng(5)
    draws = [base.draw(rng) for _ in range(40)]
    for key in ("spool_time", "dead_time", "hysteresis_force", "hysteresis_length", "supply_resistance", "supply_time"):
        lo, hi = base.montecarlo[key]
        v = np.array([d.truth[key] for d in draws])
        assert np.all((v >= lo) & (v <= hi)) and np.ptp(v) > 0.5 * (hi - lo), key
        assert all(d.params()[IDX[key]] == d.truth[key] for d in draws)
    for key in SENSOR_DRAWN:
        lo, hi = base.montecarlo[key]
        v = np.array([d.sensors[key] for d in draws])
        assert key not in draws[0].truth
        assert v.shape[1:] == np.shape(base.sensors[key]) and np.all((v >= lo) & (v <= hi)), key
        assert np.ptp(v) > 0.5 * (hi - lo), key
    assert draws[0].sensors["seed"] == base.sensors["seed"] and draws[0].valves == base.valves


@pytest.mark.parametrize(
    "old, new, field",
    [
        ("dead_time = 5.0e-4", "dead_time = -1.0e-4", "truth.dead_time"),
        ("dead_time = 5.0e-4", "dead_time = 5.0e-3", "truth.dead_time"),  # not below the PWM period
        ("hysteresis_force = 4.0", "hysteresis_force = -1.0", "truth.hysteresis_force"),
        ("hysteresis_length = 1.0e-3", "hysteresis_length = 0.0", "truth.hysteresis_length"),
        ("supply_resistance = 2.5e6", "supply_resistance = -1.0", "truth.supply_resistance"),
        ("supply_time = 2.5e-3", "supply_time = 1.0e-4", "truth.supply_time"),  # below dt_max
        ("supply_time = 2.5e-3", "", "truth.supply_time"),  # missing
        ("angle_offset_deg = [0.01, -0.01]", "angle_offset_deg = [0.01]", "sensors.angle_offset_deg"),
        (
            "pressure_offset = [500.0, -500.0, 300.0]",
            "pressure_offset = [500.0, -500.0, true]",
            "sensors.pressure_offset[2]",
        ),
        ("dead_time = [2.5e-4, 1.0e-3]", "dead_time = [2.5e-4, 6.0e-3]", "montecarlo.dead_time"),
        ("spool_time = [1.0e-4, 3.3e-4]", "spool_time = [-1.0e-4, 3.3e-4]", "montecarlo.spool_time"),
        ("supply_time = [1.5e-3, 5.0e-3]", "supply_time = [1.0e-4, 5.0e-3]", "montecarlo.supply_time"),
        ("pressure_noise = [150.0, 600.0]", "pressure_noise = [600.0, 150.0]", "montecarlo.pressure_noise"),
        ("angle_noise_deg = [0.001, 0.006]", "angle_noise_deg = [-0.001, 0.006]", "montecarlo.angle_noise_deg"),
        ("angle_offset_deg = [-0.02, 0.02]", "", "montecarlo.angle_offset_deg"),
        (
            "angle_offset_deg = [-0.02, 0.02]",
            "angle_offset_deg = [-0.02, 0.02]\nbacklash = [0.0, 1.0]",
            "montecarlo.backlash",
        ),
    ],
)
def test_plant_config_validates_the_new_keys(tmp_path, si, old, new, field):
    from pmpm_codegen import resources

    text = (resources.path("configs") / "plant.toml").read_text()
    assert text.count(old) == 1, old
    bad = tmp_path / "plant.toml"
    bad.write_text(text.replace(old, new))
    with pytest.raises(ConfigError) as e:
        load_plant_config(bad, si)
    assert e.value.field == field, str(e.value)
