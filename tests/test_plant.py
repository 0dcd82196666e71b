"""The simulator's plant (truth model, generated C) checked by identities it must satisfy.

- Power balance of the rigid body at 1000 random states: theta'^T M theta'' + 1/2 theta'^T M' theta'
  equals the power of the applied torques (muscles, damping, gravity from U = m g l_c cos(x) cos(y),
  disturbance); M' by central differences of I_p, so 1e-6 relative. This checks the Coriolis term
  (Christoffel symbols), the gravity sign and the torque mapping together.
- With the polytropic exponents, valve area, temperature and dead volume of the controller's model,
  the plant's pressure rate equals Eq. 4 (pmpm_pressure_rate) with q_m from the flow gains; 1e-10.
- PWM driver rules (quantisation, minimum pulse) and switching counts of pmpm_plant_period.
"""

from __future__ import annotations

import numpy as np
import pytest

from pmpm_codegen.model.plant import PARAMS
from pmpm_codegen.sim.plant_config import load_plant_config

IDX = {name: i for i, (name, _, _) in enumerate(PARAMS)}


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
        x = np.concatenate([th, thd, p, rng.uniform(0, 1, 6)])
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
        xd = lib.call("pmpm_plant_rhs", np.concatenate([th, thd, p, s]), cmd, np.zeros(3), prm)["x_dot"]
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
    x = ffi.new("pmpm_real[]", [0.0] * 6 + [2e5] * 3 + [0.0] * 6)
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
