"""Self-consistency checks of the numpy oracle pmpm_codegen.reference (no generated code involved)."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

import pmpm_codegen.pipeline
from pmpm_codegen.reference import STATUS, Reference, ReferenceController

THETA = np.array([0.06, -0.045, 0.012])
THETA_DOT = np.array([0.21, -0.13, 0.04])


@pytest.fixture(scope="module")
def si():
    return pmpm_codegen.pipeline.resolve().si


@pytest.fixture(scope="module")
def ref(si):
    return Reference(si)


def _rel(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1e-300)


def _si_yaw(si):
    """A roll_pitch_yaw variant (n_q = 3, twisted platform joints) for the oracle's own checks only."""
    s = copy.deepcopy(si)
    s["control"]["channels"] = "roll_pitch_yaw"
    d, ds = s["derived"], s["design"]
    d["n_q"] = 3
    d["platform_angles"] = [a + math.radians(25.0) for a in d["platform_angles"]]
    d["beta_p_min"] = d["beta_p_min"][:3] + [-2.0] * 3
    d["beta_p_max"] = d["beta_p_max"][:3] + [2.0] * 3
    d["beta_p_nominal"] = d["beta_p_nominal"][:3] + [0.0] * 3
    ds["kc"] = [8.0] * 3
    ds["k2"] = [16.0] * 3
    ds["eps2"] = [500.0] * 3
    ds["d_p_max"] = [0.3] * 3
    ds["gamma_p"] = list(ds["gamma_p"][:3]) + [0.14] * 3
    s["platform"]["yaw_stiffness"] = 2.0
    s["platform"]["yaw_preload"] = 0.5
    return s


def test_jp_matches_finite_differences_and_J_G(ref):
    k = ref.kinematics(THETA)
    assert np.allclose(k["J_p"], k["J"] @ k["G"], rtol=0, atol=1e-15)
    h = 1e-6
    fd = np.column_stack(
        [(ref.kinematics(THETA + h * e)["x_m"] - ref.kinematics(THETA - h * e)["x_m"]) / (2 * h) for e in np.eye(3)]
    )
    assert _rel(k["J_p"], fd) < 1e-6
    # complex step of x_m: machine precision agreement with the cross-product formula
    cs = np.column_stack([np.imag(ref.x_m(THETA + 1e-30j * e)) / 1e-30 for e in np.eye(3)])
    assert _rel(k["J_p"], cs) < 1e-12


def test_jp_dot_matches_finite_differences(ref):
    h = 1e-6
    fd = (ref.kinematics(THETA + h * THETA_DOT)["J_p"] - ref.kinematics(THETA - h * THETA_DOT)["J_p"]) / (2 * h)
    assert _rel(ref.Jp_dot(THETA, THETA_DOT), fd) < 1e-6


def test_inertia_symmetric_positive_definite(ref):
    I_p = ref.inertia(THETA)
    assert np.allclose(I_p, I_p.T, atol=1e-15)
    assert np.all(np.linalg.eigvalsh(I_p) > 0)
    k = ref.kinematics(THETA)
    R = ref.rotation(THETA)
    alt = k["G"].T @ R @ ref.I_b @ R.T @ k["G"] + ref.unit_mass * k["J_p"].T @ k["J_p"]
    assert _rel(I_p, alt) < 1e-13


def test_force_and_volume_derivatives(ref):
    x = np.array([0.02, 0.03, 0.035])
    p = np.array([1.5e5, 2.5e5, 3.1e5])
    h = 1e-7
    mf = ref.muscle_force(x, p)
    fd_x = (ref.muscle_force(x + h, p)["F_m"] - ref.muscle_force(x - h, p)["F_m"]) / (2 * h)
    fd_p = (ref.muscle_force(x, p + 1.0)["F_m"] - ref.muscle_force(x, p - 1.0)["F_m"]) / 2.0
    assert _rel(mf["dF_dxm"], fd_x) < 1e-6
    assert _rel(mf["dF_dp"], fd_p) < 1e-9
    fd_v = (ref.volume(x + h)["V"] - ref.volume(x - h)["V"]) / (2 * h)
    assert _rel(ref.volume(x)["dV_dxm"], fd_v) < 1e-6


@pytest.mark.parametrize("variant", ["default", "yaw"])
def test_tau_d_complex_step_against_finite_differences(si, variant):
    r = Reference(si if variant == "default" else _si_yaw(si))
    nq = r.n_q
    rng = np.random.default_rng(1)
    bp = r.beta_p_nominal + 0.1 * rng.uniform(-1, 1, r.nbp)
    yd = 0.03 * rng.uniform(-1, 1, nq)
    y1, y2, y3 = (0.2 * rng.uniform(-1, 1, nq) for _ in range(3))
    args = (THETA, THETA_DOT, bp, yd, y1, y2, y3)
    out = r.tau_d(*args)
    assert out["phi2T"].shape == (nq, r.nbp) and out["dtau_dbeta"].shape == (3, r.nbp)

    def td(x1=THETA, x2=THETA_DOT, b=bp, a0=yd, a1=y1, a2=y2):
        return r.tau_d(x1, x2, b, a0, a1, a2, y3)["tau_d"]

    h = 1e-6
    fd1 = np.column_stack([(td(x1=THETA + h * e) - td(x1=THETA - h * e)) / (2 * h) for e in np.eye(3)])
    fd2 = np.column_stack([(td(x2=THETA_DOT + h * e) - td(x2=THETA_DOT - h * e)) / (2 * h) for e in np.eye(3)])
    fdb = np.column_stack([(td(b=bp + h * e) - td(b=bp - h * e)) / (2 * h) for e in np.eye(r.nbp)])
    fdt = (td(a0=yd + h * y1, a1=y1 + h * y2, a2=y2 + h * y3) - td(a0=yd - h * y1, a1=y1 - h * y2, a2=y2 - h * y3)) / (
        2 * h
    )
    assert _rel(out["dtau_dx1"], fd1) < 1e-5
    assert _rel(out["dtau_dx2"], fd2) < 1e-5
    assert _rel(out["dtau_dbeta"], fdb) < 1e-5
    assert _rel(out["dtau_dt"], fdt) < 1e-5
    if nq == 2:  # constant pretension row
        for key in ("dtau_dx1", "dtau_dx2", "dtau_dbeta"):
            assert np.all(out[key][2] == 0.0)
        assert out["tau_d"][2] == r.pretension


def test_phi2_regressor_identity(ref):
    """-phi2^T beta_p = S B_p x2 + d_pn exactly (docs/model.md Step 1)."""
    bp = np.array([0.2, 0.5, 0.7, 0.3, -0.4])
    lhs = -ref.phi2T(THETA, THETA_DOT) @ bp
    rhs = (ref.B_p(THETA, bp[:3]) @ THETA_DOT)[:2] + bp[3:]
    assert _rel(lhs, rhs) < 1e-13


def test_flow_function_continuity_at_pcr(ref):
    assert ref.Psi(ref.P_cr) == pytest.approx(ref.C1, rel=1e-13)
    assert ref.Psi(ref.P_cr * (1 + 1e-9)) == pytest.approx(ref.C1, rel=1e-9)
    assert ref.Psi(0.1) == ref.Psi(ref.P_cr)  # choked below P_cr
    assert ref.Psi(1.0) == 0.0 and ref.Psi(1.3) == 0.0
    assert pytest.approx(0.040418, rel=1e-4) == ref.C1 and pytest.approx(0.156174, rel=1e-5) == ref.C2
    fg = ref.flow_gain(np.array([0.0, 2e5, ref.p_supply]))
    assert fg["Kq_in"][2] == ref.K_floor  # no inflow at supply pressure: floored
    assert fg["Kq_out"][0] == ref.K_floor  # no outflow at atmosphere: floored
    assert np.all(fg["Kq_in"] >= ref.K_floor) and np.all(fg["Kq_out"] >= ref.K_floor)


def test_observer_poles(ref):
    Phi, L = ref.observer_gains()
    M = (np.eye(3) - np.outer(L, [1.0, 0.0, 0.0])) @ Phi
    z0 = math.exp(-ref.w_obs * ref.Ts)
    # characteristic polynomial z^3 - tr z^2 + m2 z - det == (z - z0)^3
    m2 = 0.5 * (np.trace(M) ** 2 - np.trace(M @ M))
    assert np.trace(M) == pytest.approx(3 * z0, rel=1e-12)
    assert m2 == pytest.approx(3 * z0**2, rel=1e-12)
    assert np.linalg.det(M) == pytest.approx(z0**3, rel=1e-10)
    # eigenvalues of a triple (defective) root are only accurate to ~eps^(1/3); the nilpotency of
    # (M - z0 I) is the precise statement that every eigenvalue equals z0
    A = M - z0 * np.eye(3)
    # relative to the size of the products that cancel (the entries of A grow with w Ts)
    assert np.max(np.abs(A @ A @ A) / (np.abs(A) @ np.abs(A) @ np.abs(A))) < 1e-10
    assert np.max(np.abs(np.linalg.eigvals(M) - z0)) < 1e-4


def test_observer_tracks_parabola_exactly(ref):
    a, b, c = np.array([0.01, -0.02, 0.003]), np.array([0.3, 0.1, -0.05]), np.array([-0.7, 0.4, 0.2])
    Ts = ref.Ts
    xe = np.zeros(9)
    # long enough for the start-up transient, ~ (w t)^2 exp(-w t) of the triple pole, to be gone at any bandwidth
    # (the envelope campaign's 14.5 rad/s needs about 2.4 s; 400 samples were enough at 38.6 rad/s)
    n = max(400, int(np.ceil(45.0 / (ref.w_obs * Ts))))
    for k in range(n):
        t = k * Ts
        xe = ref.observer(xe, a + b * t + c * t * t)
    t = (n - 1) * Ts
    expect = np.concatenate([a + b * t + c * t * t, b + 2 * c * t, 2 * c])
    assert np.max(np.abs(xe - expect)) < 1e-10


def test_pressure_inverse_roundtrip(ref):
    p = np.array([1.7e5, 2.6e5, 2.2e5])
    act = ref.actuator(THETA, THETA_DOT, p, np.zeros(3), ref.beta_tau_nominal)
    assert _rel(ref.pressure_inverse(THETA, act["x3"]), p) < 1e-12


def test_actuator_dynamics_eq5_consistent_with_eq4(ref):
    """d/dt (T F) along a motion with p_dot from Eq. 4 equals f_tau + g_tau q_m; Eq. 19 identity."""
    p = np.array([1.7e5, 2.6e5, 2.2e5])
    q = np.array([2e-4, -1e-4, 5e-5])
    bt = np.array([1.1, 1.25, 1.3, 1.05, 1.2, 1.35, 0.5, -1.0, 3.0])
    act = ref.actuator(THETA, THETA_DOT, p, q, bt)
    p_dot = ref.pressure_rate(THETA, THETA_DOT, p, q, bt[:3], bt[3:6])
    h = 1e-6

    def x3(s):
        return ref.actuator(THETA + s * THETA_DOT, THETA_DOT, p + s * p_dot, q, bt)["x3"]

    fd = (x3(h) - x3(-h)) / (2 * h)
    assert _rel(act["f_tau"] + act["g_tau"] @ q, fd) < 1e-6
    lhs = act["f_tau"] + act["g_tau"] @ q + bt[6:]
    assert _rel(lhs, act["f_tau0"] + act["phi3T"] @ bt) < 1e-13


def test_projection_and_clamp(ref):
    bp = ref.beta_p_max.copy()
    bt = ref.beta_tau_min.copy()
    out = ref.adapt(bp, np.ones(ref.nbp) * 1e3, bt, -np.ones(9) * 1e3)
    assert np.all(out["beta_p_rate"] == 0) and np.all(out["beta_tau_rate"] == 0)
    out = ref.adapt(ref.beta_p_nominal, np.ones(ref.nbp) * 1e9, ref.beta_tau_nominal, np.zeros(9))
    assert np.all(out["beta_p_next"] == ref.beta_p_max)


def test_controller_rejects_nan(si):
    c = ReferenceController(si)
    p = np.array(si["design"]["operating_point"]["pressure_gauge"])
    z = np.zeros(2)
    ok = c.step([0.0, 0.0, 0.0], p, z, z, z, z)
    assert ok["status"] & STATUS["OBSERVER_RESET"]
    beta_p, beta_tau, xe = ok["beta_p"], ok["beta_tau"], ok["xe"]
    out = c.step([float("nan"), 0.0, 0.0], p, z, z, z, z)
    assert np.all(out["duty"] == 0.0)
    assert out["status"] & STATUS["THETA_INVALID"]
    assert np.all(out["q_prev"] == 0.0)
    assert np.array_equal(out["beta_p"], beta_p) and np.array_equal(out["beta_tau"], beta_tau)
    assert np.array_equal(out["xe"], xe)
    out = c.step([0.0, 0.0, 0.0], [np.inf, 0.0, 0.0], z, z, [np.nan, 0.0], z)
    assert out["status"] == STATUS["PRESSURE_INVALID"] | STATUS["REFERENCE_INVALID"]
    assert np.all(out["duty"] == 0.0)
    # after more than reset_after rejected samples in a row the observer restarts
    for _ in range(si["observer"]["reset_after"]):
        c.step([1.0, 0.0, 0.0], p, z, z, z, z)  # |theta| beyond the reject angle
    out = c.step([0.01, 0.0, 0.0], p, z, z, z, z)
    assert out["status"] & STATUS["OBSERVER_RESET"]
    assert np.array_equal(out["xe"], [0.01, 0, 0, 0, 0, 0, 0, 0, 0])


def test_controller_conditions_inputs(si):
    c = ReferenceController(si)
    z = np.zeros(2)
    out = c.step([0.0, 0.0, 0.0], [-1e4, 2e5, 6e5], [1.0, 0.0], [5.0, 0.0], z, z)
    assert out["status"] & STATUS["PRESSURE_CLAMPED"]
    assert out["status"] & STATUS["REFERENCE_CLAMPED"]
    assert np.all((out["duty"] >= 0) & (out["duty"] <= 1))
    d = out["duty"]
    assert np.all(d[:3] * d[3:] == 0.0)  # never inlet and outlet together
