"""Tests written to kill the mutants that survived the first mutation run (docs/mutation.md).

Each test states expected values computed by hand from the definitions in the docstrings (not by
calling the code's own formulas again), with inputs chosen so that a boundary (>= against >), an
index (t[0] against t[1]), an axis or a constant that is changed moves the result.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from pmpm_codegen import design
from pmpm_codegen.sim import metrics
from pmpm_codegen.sim.runner import Log

# --- sim/metrics.py -------------------------------------------------------------------------------

N = 2001  # t = k / 200 s, k = 0..2000: exact binary fractions at 2.0, 8.0 and 10.0 s
T = np.arange(N) / 200.0


def _log(
    si,
    e_roll_deg,
    e_pitch_deg=None,
    *,
    yaw_deg=None,
    duty=None,
    p=None,
    x_m=None,
    status=None,
    z=None,
    t=T,
    aborted=False,
    switches=7,
):
    n = t.size
    yd = np.zeros((n, 2))
    yd[:, 0] = np.radians(1.0)  # non-zero reference: e = theta - y_d, not theta + y_d
    yd[:, 1] = np.radians(-0.5)
    theta = np.zeros((n, 3))
    theta[:, 0] = yd[:, 0] + np.radians(e_roll_deg)
    theta[:, 1] = yd[:, 1] + np.radians(np.zeros(n) if e_pitch_deg is None else e_pitch_deg)
    theta[:, 2] = np.radians(np.zeros(n) if yaw_deg is None else yaw_deg)
    L0 = si["muscle"]["nominal_length"]
    lo, hi = si["muscle"]["contraction_range"]
    if duty is None:
        duty = np.zeros((n, 6))
    if p is None:
        p = np.full((n, 3), 2e5)
    if x_m is None:
        x_m = np.full((n, 3), 0.5 * (lo + hi) * L0)
    if status is None:
        status = np.zeros(n, int)
    if z is None:
        z = np.zeros((n, 5))
    return Log(
        t,
        theta,
        yd,
        theta,
        p,
        x_m,
        duty,
        status,
        np.zeros((n, 5)),
        np.zeros((n, 9)),
        z,
        switches,
        0.1,
        float(t[-1]),
        aborted,
    )


def _roll_error():
    """|e| 1.0 before 2 s, 0.5 exactly at 2.0 s, 0.4 on [2.5, 3), 0.35 on [7, 8), 0.3 exactly at 8.0 s,
    0.2 elsewhere after 2 s; the sign alternates so that |.| matters."""
    e = np.full(N, 0.2)
    e[T < 2.0] = 1.0
    e[T == 2.0] = 0.5
    e[(T >= 2.5) & (T < 3.0)] = 0.4
    e[(T >= 7.0) & (T < 8.0)] = 0.35
    e[T == 8.0] = 0.3
    sign = np.where(np.arange(N) % 2 == 0, -1.0, 1.0)
    return e * sign, e


def test_indexes_windows_and_errors(si):
    e, mag = _roll_error()
    m = metrics.indexes(_log(si, e, np.full(N, -0.02)), si)
    assert m["roll"]["eM_deg"] == pytest.approx(1.0, rel=1e-12)
    assert m["roll"]["eF_deg"] == pytest.approx(0.3, rel=1e-9)  # last 2 s: t >= 8.0 exactly
    assert m["roll"]["L2_deg"] == pytest.approx(math.sqrt(sum(v * v for v in mag) / N), rel=1e-9)
    assert m["eM_after_2s_deg"]["roll"] == pytest.approx(0.5, rel=1e-9)  # from t = 2.0 s, included
    assert m["pitch"] == pytest.approx({"L2_deg": 0.02, "eM_deg": 0.02, "eF_deg": 0.02}, rel=1e-9)
    assert m["eM_after_2s_deg"]["pitch"] == pytest.approx(0.02, rel=1e-9)
    assert set(m["eM_after_2s_deg"]) == {"roll", "pitch"}
    assert m["aborted"] is False and "recovery_s" not in m and "transient_bound" not in m


def test_indexes_effort_pressures_contractions_status(si):
    n = N
    duty = np.zeros((n, 6))
    duty[:, 0] = 0.5  # u_0 = 0.5
    duty[:, 4] = 0.2  # u_1 = -0.2
    duty[1::2, 2] = 0.1  # u_2 alternates 0, 0.1
    p = np.full((n, 3), 2e5)
    p[10, 1], p[20, 2] = 0.5e5, 3.0e5
    L0 = si["muscle"]["nominal_length"]
    lo, hi = si["muscle"]["contraction_range"]
    x_m = np.full((n, 3), 0.5 * (lo + hi) * L0)
    x_m[5, 0], x_m[6, 2] = 0.25 * (3 * lo + hi) * L0, 0.25 * (lo + 3 * hi) * L0
    status = np.zeros(n, int)
    status[[1, 2, 3, 4, 5, 6]] = [1, 2, 4, 8, 16, 7]
    yaw = np.full(n, 0.1)
    yaw[100] = -0.3
    m = metrics.indexes(_log(si, np.zeros(n), duty=duty, p=p, x_m=x_m, status=status, yaw_deg=yaw, switches=9), si)
    l2u = math.sqrt(0.25 + 0.04 + 0.01 * 1000 / n)
    assert m["effort"]["L2_u"] == pytest.approx(l2u, rel=1e-12)
    assert m["effort"]["c_u"] == pytest.approx(0.1 / l2u, rel=1e-12) and m["c_u"] == m["effort"]["c_u"]
    assert m["pressure_bar"] == pytest.approx({"min": 0.5, "max": 3.0}, rel=1e-12)
    assert m["contraction"]["min"] == pytest.approx(0.25 * (3 * lo + hi), rel=1e-12)
    assert m["contraction"]["max"] == pytest.approx(0.25 * (lo + 3 * hi), rel=1e-12)
    assert m["contraction"]["range"] == [lo, hi]
    assert m["constraints_held"] is True
    assert m["yaw_excursion_deg"] == pytest.approx(0.3, rel=1e-12)
    assert m["valve_switchings"] == 9
    assert m["rejected_samples"] == 4  # status bits 0..2 (1, 2, 4, 7), not 8 or 16
    m0 = metrics.indexes(_log(si, np.zeros(n)), si)
    assert m0["effort"] == {"L2_u": 0.0, "c_u": 0.0}


def test_indexes_status_counts_by_name_and_held_samples(si):
    """status_counts: samples with each named bit set (a sample may count for several); held_samples those with
    FAULT_HOLD; no status_bits (a log without them): neither reported."""
    status = np.zeros(N, int)
    status[[3, 4, 9]] = [0x800 | 0x10, 0x800, 0x10]
    status[20:25] = 0x1
    log = _log(si, np.zeros(N), status=status)
    log.status_bits = {"THETA_INVALID": 0x1, "PRESSURE_INVALID": 0x2, "REFERENCE_CLAMPED": 0x10, "FAULT_HOLD": 0x800}
    m = metrics.indexes(log, si)
    assert m["status_counts"] == {"THETA_INVALID": 5, "PRESSURE_INVALID": 0, "REFERENCE_CLAMPED": 2, "FAULT_HOLD": 2}
    assert m["held_samples"] == 2
    assert "status_counts" not in metrics.indexes(_log(si, np.zeros(N), status=status), si)


def test_constraints_held_at_and_past_each_limit(si):
    L0 = si["muscle"]["nominal_length"]
    lo, hi = si["muscle"]["contraction_range"]
    p_s = si["air"]["supply_pressure"]

    def held(p_min=1e5, p_max=2e5, eps_min=None, eps_max=None):
        p = np.full((N, 3), 1.5e5)
        p[0, 0], p[1, 1] = p_min, p_max
        x_m = np.full((N, 3), 0.5 * (lo + hi) * L0)
        if eps_min is not None:
            x_m[2, 0] = eps_min * L0
        if eps_max is not None:
            x_m[3, 1] = eps_max * L0
        return metrics.indexes(_log(si, np.zeros(N), p=p, x_m=x_m), si)["constraints_held"]

    assert held(p_min=-1e3) and held(p_max=p_s + 1e3)  # the 1 kPa margins are inclusive
    assert not held(p_min=-1000.5) and not held(p_max=p_s + 1000.5)
    assert not held(p_min=-999.0 - 2.0) and not held(p_max=p_s + 1001.0)
    assert held(eps_min=lo * (1 + 1e-9) + 1e-12) and held(eps_max=hi * (1 - 1e-9) - 1e-12)
    assert not held(eps_min=lo - 1e-6) and not held(eps_max=hi + 1e-6)
    if (lo * L0) / L0 == lo and (hi * L0) / L0 == hi:
        assert held(eps_min=lo) and held(eps_max=hi)


def test_recovery_hold_threshold_and_start():
    dt = 0.005
    t = np.arange(N) * dt  # the recovery works on any uniform grid
    e = np.zeros((N, 2))
    e[t < 6.0, 0] = 1.0  # recovers from 6.0 s on axis 0 ...
    k_blip = int(round(6.5 / dt))
    e[k_blip, 1] = metrics.RECOVERY_DEG  # ... but axis 1 equals the threshold once (not below it)
    r = metrics.recovery(t, e, 5.0)
    assert r == pytest.approx(t[k_blip + 1] - 5.0, abs=1e-12)  # 1.505 s: the hold restarts after the blip
    e2 = e.copy()
    e2[k_blip, 1] = 0.0
    assert metrics.recovery(t, e2, 5.0) == pytest.approx(t[int(round(6.0 / dt))] - 5.0, abs=1e-12)
    assert metrics.recovery(t, np.ones((N, 2)), 5.0) is None
    assert metrics.recovery(t, np.zeros((N, 2)), 5.0) == pytest.approx(0.0, abs=1e-12)
    # exactly the hold: 200 samples from t_end (included) to the end of the record, and one fewer
    need = int(round(metrics.RECOVERY_HOLD_S / dt))
    assert need == 200
    t_end = t[-need]
    assert metrics.recovery(t, np.zeros((N, 2)), t_end) == pytest.approx(0.0, abs=1e-12)
    assert metrics.recovery(t, np.zeros((N, 2)), t[-need + 1]) is None
    ez = np.zeros((N, 2))
    ez[-need - 1, :] = 5.0
    assert metrics.recovery(t, ez, 9.0) == pytest.approx(t[-need] - 9.0, abs=1e-12)
    assert metrics.recovery(t, e, 5.0, threshold=0.2) == pytest.approx(1.0, abs=1e-12)  # the blip is below 0.2
    assert metrics.recovery(t, e2, 5.0, hold=0.5) == pytest.approx(1.0, abs=1e-12)
    assert metrics.RECOVERY_DEG == 0.1 and metrics.RECOVERY_HOLD_S == 1.0  # the documented figures


def test_indexes_dither_recovery(si):
    e = np.full(N, 0.05)
    e[(T >= 3.0) & (T < 4.0)] = 2.0  # the dither
    e[T == 3.0] = 2.5
    e[(T >= 4.0) & (T < 4.5)] = 0.6
    m = metrics.indexes(_log(si, e), si, dither_window=(3.0, 4.0))
    assert m["recovery_threshold_deg"] == 0.1 and m["recovery_hold_s"] == 1.0
    assert m["recovery_s"] == pytest.approx(0.5, abs=1e-9) and m["recovered"] is True
    assert m["dither_eM_deg"] == pytest.approx(2.5, rel=1e-12)  # from the dither's start, included
    e[T >= 4.5] = 0.5
    m = metrics.indexes(_log(si, e), si, dither_window=(3.0, 4.0))
    assert m["recovery_s"] is None and m["recovered"] is False
    m = metrics.indexes(_log(si, np.zeros(N), aborted=True), si, dither_window=(3.0, 4.0))
    assert m["aborted"] is True and m["recovery_s"] is None and m["recovered"] is False


def test_transient_check_against_the_envelope(si):
    tb = design.transient_bound([4.0, 4.0], [3.0, 3.0], [5.0, 5.0, 5.0], [0.01, 0.01], [0.02, 0.02, 0.02])
    lam, vinf = tb["lambda_v"], tb["V3_inf"]  # 6, 0.08 / 6
    assert lam == 6.0 and vinf == pytest.approx(0.08 / 6.0, rel=1e-15)
    t = 1.0 + np.arange(401) / 200.0  # the record starts at t = 1 s
    v0 = 2.0
    env = math.e ** (-lam * (t - 1.0)) * v0 + vinf * (1.0 - math.e ** (-lam * (t - 1.0)))

    def run(scale, e_roll=0.0):
        v3 = env * scale
        v3[0] = v0
        z = np.zeros((t.size, 5))
        z[:, 0] = np.sqrt(2.0 * 0.3 * v3)  # V3 = |z|^2 / 2 split over two entries
        z[:, 4] = -np.sqrt(2.0 * 0.7 * v3)
        return metrics.transient_check(_log(si, np.full(t.size, e_roll), t=t, z=z), tb)

    ok = run(np.where(np.arange(t.size) == 200, 1.0 + 0.5e-9, 0.5), e_roll=-0.7)
    assert ok["violated"] is False
    assert ok["v3_over_envelope_max"] == pytest.approx(1.0 + 0.5e-9, rel=1e-12)
    assert ok["max_deg"] == pytest.approx(0.7, rel=1e-12)
    assert ok["bound_deg"] == tb["bound_deg"] and ok["V3_inf"] == vinf and ok["eps_v"] == 0.08 and ok["lambda_v"] == 6.0
    bad = run(np.where(np.arange(t.size) == 200, 1.0 + 3e-9, 0.5))
    assert bad["violated"] is True
    big = run(np.where(np.arange(t.size) == 300, 1.5, 0.5))
    assert big["violated"] is True and big["v3_over_envelope_max"] == pytest.approx(1.5, rel=1e-12)


# --- design.py ------------------------------------------------------------------------------------

import copy  # noqa: E402
import itertools  # noqa: E402
from types import SimpleNamespace  # noqa: E402

from pmpm_codegen.errors import ConfigError  # noqa: E402
from pmpm_codegen.model import observer  # noqa: E402
from pmpm_codegen.reference import Reference  # noqa: E402


def _rest(si):
    """The operating point at theta = 0 from the independent numpy reference."""
    ref = Reference(si)
    z = np.zeros(3)
    k = ref.kinematics(z)
    T, _ = ref.actuation_map(k["J_p"])
    mus = ref.muscle_force(k["x_m"], np.zeros(3))
    vol = ref.volume(k["x_m"])
    F = np.linalg.solve(T, np.array([0.0, 0.0, si["control"]["pretension"]]))
    p0 = (F - mus["F_m"]) / mus["dF_dp"]
    return ref, k, T, mus, vol, p0


def test_design_gains_against_the_documented_placement(si):
    assert si["derived"]["n_q"] == 2 and "eps2" in si["robust"]  # the default config: explicit eps
    m = design.model_at(si)
    d = design.design_gains(si, m)
    ref, k, T, mus, vol, p0 = _rest(si)
    g, air = si["gains"], si["air"]
    w_c, w2, w3, rho = g["tracking_bandwidth"], g["task_bandwidth"], g["actuator_bandwidth"], g["parameter_rate_ratio"]
    lumped, v_ref, q_ref = g["lumped_rate_scale"], g["reference_speed"], g["reference_flow"]
    Ip = ref.inertia(np.zeros(3))
    I = np.diag(Ip)
    assert d["operating_point"]["pressure_gauge"] == pytest.approx(p0, rel=1e-9)
    assert d["operating_point"]["inertia_diag"] == pytest.approx(I, rel=1e-9)
    assert d["kc"] == [w_c, w_c] and d["k2"] == [2 * w2, 2 * w2] and d["k3"] == [2 * w3] * 3
    gp, gt = np.array(d["gamma_p"]), np.array(d["gamma_tau"])
    assert gp.size == 5 and gt.size == 9
    # c_s: Gamma phi^2 / I^2 = (rho w2)^2 at the reference speed; d_pn: Gamma / I^2 = lumped w2^2
    assert gp[:3] * v_ref**2 / I**2 == pytest.approx([(rho * w2) ** 2] * 3, rel=1e-9)
    assert gp[3:] / I[:2] ** 2 == pytest.approx([lumped * w2**2] * 2, rel=1e-9)
    col = np.linalg.norm(T, axis=0)
    rt = air["gas_constant"] * air["temperature"]
    phi_a = (
        col
        * mus["dF_dp"]
        * (p0 + air["atmospheric_pressure"])
        * np.abs(vol["dV_dxm"])
        * np.linalg.norm(k["J_p"], axis=1)
        * v_ref
        / vol["V"]
    )
    phi_b = col * mus["dF_dp"] * rt / vol["V"] * q_ref
    assert gt[0:3] * phi_a**2 == pytest.approx([(rho * w3) ** 2] * 3, rel=1e-9)
    assert gt[3:6] * phi_b**2 == pytest.approx([(rho * w3) ** 2] * 3, rel=1e-9)
    assert gt[6:9] == pytest.approx([lumped * w3**2] * 3, rel=1e-12)
    # robust bounds at rest: the reference's own h2 and h3 at theta = theta' = 0
    core = ref._tau_d_core(
        np.zeros(3), np.zeros(3), np.array(si["derived"]["beta_p_nominal"]), np.zeros(2), np.zeros(2), np.zeros(2)
    )
    h2 = core["h2"]
    h3 = ref.arc_step(
        np.zeros(3),
        np.zeros(3),
        np.zeros(3),
        p0,
        np.zeros(2),
        np.zeros(2),
        np.zeros(2),
        np.zeros(2),
        np.array(si["derived"]["beta_p_nominal"]),
        np.array(si["derived"]["beta_tau_nominal"]),
        np.zeros(3),
    )["h3"]
    assert d["robust_bounds"]["h2_rest"] == pytest.approx(h2, rel=1e-9)
    assert d["robust_bounds"]["h3_rest"] == pytest.approx(h3, rel=1e-9)
    assert d["eps2"] == si["robust"]["eps2"] and d["eps3"] == si["robust"]["eps3"]
    assert d["d_p_max"] == si["robust"]["d_p_max"] and d["d_3_max"] == si["robust"]["d_3_max"]
    ks2 = h2**2 / (4 * np.array(si["robust"]["eps2"]) * I[:2] ** 2)
    ks3 = h3**2 / (4 * np.array(si["robust"]["eps3"]))
    assert d["robust_gain_rest"]["task"] == pytest.approx(ks2, rel=1e-9)
    assert d["robust_gain_rest"]["muscle"] == pytest.approx(ks3, rel=1e-9)
    # poles: roots of s^2 + (K + k_s) s + Gamma_lumped (Vieta), the z1 pole at -K_c, the observer's
    for j, pr in enumerate(d["poles"]["z2"]):
        _vieta(pr, 2 * w2 + ks2[j], gp[3 + j] / I[j] ** 2)
    for j, pr in enumerate(d["poles"]["z3"]):
        _vieta(pr, 2 * w3 + ks3[j], gt[6 + j])
    assert len(d["poles"]["z3"]) == 3 and d["poles"]["z1"] == [-w_c, -w_c]
    w_o = si["observer"]["bandwidth"]
    assert d["poles"]["observer"] == -w_o and d["observer_bandwidth"] == w_o
    assert d["observer_gain"] == pytest.approx(observer.discrete_gains(w_o, si["control"]["sample_time"])[1], rel=1e-12)
    assert d["pressure_filter"] == [si["observer"]["pressure_filter"]]
    rho = design.coupling_weights(2)
    assert rho == [1.0, 1.0, 0.0]
    tb = design.transient_bound(d["kc"], d["k2"], d["k3"], d["eps2"], d["eps3"], rho)
    nb = design.needed_for_bound(d["kc"], d["k2"], d["k3"], h2, h3, I[:2], si, rho=rho)
    got, want = dict(d["transient_bound"]), tb | nb
    assert got.pop("rho") == want.pop("rho")
    assert got == pytest.approx(want, rel=1e-9)
    assert d["warnings"] == design.bandwidth_warnings(si, d["kc"], list(2 * w2 + ks2), list(2 * w3 + ks3), w_o)


def _vieta(poles, s1, s0):
    a, b = poles
    if s1 * s1 >= 4 * s0:  # two real poles
        assert a + b == pytest.approx(-s1, rel=1e-7) and a * b == pytest.approx(s0, rel=1e-6)
    else:
        assert a == pytest.approx(-s1 / 2, rel=1e-9) and b == pytest.approx(-s1 / 2, rel=1e-9)


def test_design_gains_legacy_ratio_and_overrides(si):
    m = design.model_at(si)
    base = design.design_gains(si, m)
    legacy = copy.deepcopy(si)
    del legacy["robust"]["eps2"], legacy["robust"]["eps3"]
    legacy["robust"]["gain_ratio"] = 0.5
    d = design.design_gains(legacy, m)
    w2, w3 = si["gains"]["task_bandwidth"], si["gains"]["actuator_bandwidth"]
    assert d["k2"] == pytest.approx([2 * w2 / 1.5] * 2, rel=1e-12) and d["k3"] == pytest.approx(
        [2 * w3 / 1.5] * 3, rel=1e-12
    )
    assert d["robust_gain_rest"]["task"] == pytest.approx([0.5 * k for k in d["k2"]], rel=1e-9)  # k_s = r K at rest
    assert d["robust_gain_rest"]["muscle"] == pytest.approx([0.5 * k for k in d["k3"]], rel=1e-9)
    one = copy.deepcopy(si)
    del one["robust"]["eps3"]  # eps2 alone is not explicit: the legacy rule for both
    one["robust"]["gain_ratio"] = 0.25
    assert design.design_gains(one, m)["k2"] == pytest.approx([2 * w2 / 1.25] * 2, rel=1e-12)
    d = design.design_gains(si, m, {"eps2_scale": 2.0, "eps3_scale": 3.0, "tracking_bandwidth": 50.0})
    assert d["eps2"] == pytest.approx([2 * e for e in base["eps2"]], rel=1e-12)
    assert d["eps3"] == pytest.approx([3 * e for e in base["eps3"]], rel=1e-12)
    assert d["kc"] == [50.0, 50.0] and d["k2"] == base["k2"]
    d = design.design_gains(si, m, {"eps3_scale": 3.0})
    assert d["eps2"] == base["eps2"]
    with pytest.raises(KeyError):
        design.design_gains(si, m, {"no_such_variable": 1.0})
    explicit = copy.deepcopy(si)
    explicit["gains"]["kc"] = [7.0, 8.0]
    assert design.design_gains(explicit, m)["kc"] == [7.0, 8.0]  # explicit config gains win ...
    assert design.design_gains(explicit, m, {"task_bandwidth": w2})["kc"] == base["kc"]  # ... unless overridden


def test_transient_bound_needed_for_bound_and_envelope(si):
    tb = design.transient_bound([4.0, 5.0], [3.0, 3.5], [5.0, 5.0, 6.0], [0.01, 0.02], [0.03, 0.01, 0.02])
    assert tb["lambda_v"] == 6.0 and tb["eps_v"] == pytest.approx(0.09, rel=1e-12)
    assert tb["V3_inf"] == pytest.approx(0.015, rel=1e-12) and tb["z2_max"] == pytest.approx(math.sqrt(0.03), rel=1e-12)
    assert tb["bound_deg"] == pytest.approx(math.degrees(math.sqrt(0.03) / 4.0), rel=1e-12)
    nb = design.needed_for_bound([4.0, 5.0], [3.0, 3.5], [5.0, 5.0, 6.0], [2.0, 3.0], [1.0, 2.0, 3.0], [0.5, 0.25], si)
    eps_v = 6.0 * (4.0 * math.radians(0.5)) ** 2 / 2.0
    ratio = (4.0 / (3.0 * 0.25) + 9.0 / (3.5 * 0.0625) + 1.0 / 5 + 4.0 / 5 + 9.0 / 6) / (4.0 * eps_v)
    assert nb["target_deg"] == 0.5 and nb["eps_v_needed"] == pytest.approx(eps_v, rel=1e-12)
    assert nb["robust_gain_needed_task"] == pytest.approx(ratio * 3.5, rel=1e-12)
    assert nb["robust_gain_needed_muscle"] == pytest.approx(ratio * 6.0, rel=1e-12)
    assert nb["sampled_loop_limit"] == pytest.approx(2 * math.pi / (10 * si["control"]["sample_time"]), rel=1e-12)
    env = design.v3_envelope([0.0, 0.5, 1e3], 2.0, tb)
    assert env == pytest.approx([2.0, math.exp(-3.0) * 2.0 + 0.015 * (1 - math.exp(-3.0)), 0.015], rel=1e-12)


def test_bandwidth_warnings_at_each_threshold(si):
    s = copy.deepcopy(si)
    s["control"]["sample_time"] = 0.005  # w_s / 10 = 125.7 rad/s
    s["valve"]["pwm_frequency"] = 400.0  # w_pwm / 10 = 251.3 rad/s, PWM period 2.5 ms
    s["valve"]["opening_time"] = 0.45e-3

    def w(kc=5.0, k2=10.0, k3=(60.0, 90.0, 100.0), w_o=30.0):
        return design.bandwidth_warnings(s, [kc], [k2], list(k3), w_o)

    assert w() == []
    assert w(k3=(60, 90, 120)) == []  # below 1/10 of the sample rate
    assert len(w(k3=(60, 90, 130))) == 1 and "sample rate" in w(k3=(60, 90, 130))[0]
    assert len(w(k3=(60, 90, 240))) == 1 and "PWM carrier" in w(k3=(60, 90, 260))[1]
    assert w(k2=39.0) == [] and "not well below" in w(k2=41.0)[0]
    assert w(kc=9.9) == [] and "observer bandwidth" in w(kc=10.1)[0]
    assert [x for x in w(w_o=320.0, kc=5.0) if "too fast" in x] == [
        "observer bandwidth x sample time = 1.60 > 1.5: the discrete observer is too fast for Ts"
    ]
    if 300.0 * 0.005 == 1.5:
        assert not [x for x in w(w_o=300.0) if "too fast" in x]
    s["valve"]["opening_time"] = 0.6e-3  # 5 openings = 3 ms > the 2.5 ms period
    assert len(w()) == 1 and "PWM period" in w()[0]


def _grid(si):
    ws = si["derived"]["workspace"]
    axes = [np.linspace(lo, hi, n) for (lo, hi), n in zip(ws, (9, 9, 5))]
    return [np.zeros(3)] + [np.array(p) for p in itertools.product(*axes)]


def test_check_workspace_figures_and_refusals(si):
    ref = Reference(si)
    L0 = si["muscle"]["nominal_length"]
    pts = _grid(si)
    eps, cond, eig, pr = [], [], [], []
    for th in pts:
        k = ref.kinematics(th)
        T, _ = ref.actuation_map(k["J_p"])
        mus = ref.muscle_force(k["x_m"], np.zeros(3))
        F = np.linalg.solve(T, np.array([0.0, 0.0, si["control"]["pretension"]]))
        eps.append(k["x_m"] / L0)
        cond.append(np.linalg.cond(T))
        eig.append(np.linalg.eigvalsh(ref.inertia(th)).min())
        pr.append((F - mus["F_m"]) / mus["dF_dp"])
    out = design.check_workspace(SimpleNamespace(si=si))
    assert out["grid_points"] == len(pts) == 406
    assert design.workspace_grid(si).shape == (3, 406) and not design.workspace_grid(si)[:, 0].any()
    TOL = 0.5 * 10.0 ** (1 - design.REPORT_DIGITS)  # the figures are reported to REPORT_DIGITS significant digits
    assert out["contraction_min"] == pytest.approx(np.min(eps), rel=TOL)
    assert out["contraction_max"] == pytest.approx(np.max(eps), rel=TOL)
    assert out["actuation_condition_max"] == pytest.approx(max(cond), rel=TOL)
    assert out["inertia_eig_min"] == pytest.approx(min(eig), rel=TOL)
    assert out["rest_pressure_min"] == pytest.approx(np.min(pr), rel=TOL)
    assert out["rest_pressure_max"] == pytest.approx(np.max(pr), rel=TOL)
    assert callable(out["model"])

    def refused(mutate):
        s = copy.deepcopy(si)
        mutate(s)
        with pytest.raises(ConfigError) as e:
            design.check_workspace(SimpleNamespace(si=s))
        return e.value

    e = refused(lambda s: s["control"].__setitem__("pretension", 0.0))
    assert e.field == "control.pretension" and "go slack (F = 0.0 N)" in e.reason and "(0.0, 0.0, 0.0) deg" in e.reason
    low = copy.deepcopy(si)
    low["control"]["pretension"] = 0.5  # F = 0.5 N at rest: taut, and held at a pressure within the supply
    assert design.check_workspace(SimpleNamespace(si=low))["grid_points"] == 406
    e = refused(lambda s: s["control"].__setitem__("pretension", 5000.0))  # p above the supply
    p_first = (
        np.linalg.solve(ref.actuation_map(ref.kinematics(np.zeros(3))["J_p"])[0], [0, 0, 5000.0])
        - ref.muscle_force(ref.kinematics(np.zeros(3))["x_m"], np.zeros(3))["F_m"]
    ) / ref.muscle_force(ref.kinematics(np.zeros(3))["x_m"], np.zeros(3))["dF_dp"]
    assert e.field == "control.pretension" and f"needs p = {p_first[0] / 1e5:.2f} bar gauge" in e.reason
    assert "holding muscle 0 at rest at (0.0, 0.0, 0.0) deg" in e.reason
    e = refused(lambda s: s["platform"].__setitem__("inertia", (-np.array(s["platform"]["inertia"])).tolist()))
    assert e.field == "platform.inertia" and "(0.0, 0.0, 0.0) deg" in e.reason


# --- model/observer.py ----------------------------------------------------------------------------


@pytest.mark.parametrize("w, Ts", [(38.6095, 0.005), (20.0, 0.01), (100.0, 0.002)])
def test_discrete_observer_gain_places_the_triple_pole(w, Ts):
    """(I - L C) Phi has the characteristic polynomial (z - exp(-w Ts))^3 (observer.py docstring)."""
    Phi, L = observer.discrete_gains(w, Ts)
    assert np.allclose(Phi, [[1, Ts, Ts * Ts / 2], [0, 1, Ts], [0, 0, 1]], rtol=0, atol=0)
    A = (np.eye(3) - np.outer(L, [1.0, 0.0, 0.0])) @ Phi
    z0 = math.exp(-w * Ts)
    assert np.poly(A) == pytest.approx([1.0, -3 * z0, 3 * z0**2, -(z0**3)], rel=1e-9, abs=1e-12)
    assert observer.continuous_gains(w) == pytest.approx((3 * w, 3 * w * w, w**3), rel=1e-15)


def test_metrics_second_round(si):
    """Survivors of the second run: the V3 tolerance, dt on a grid not starting at 0, u = u_in - u_out
    on one muscle, c_u of a one-sample log."""
    tb = design.transient_bound([4.0, 4.0], [3.0, 3.0], [5.0, 5.0, 5.0], [0.01, 0.01], [0.02, 0.02, 0.02])
    t = 1.0 + np.arange(201) / 200.0
    env = np.exp(-tb["lambda_v"] * (t - 1.0)) * 2.0 + tb["V3_inf"] * (1.0 - np.exp(-tb["lambda_v"] * (t - 1.0)))
    v3 = 0.5 * env
    v3[0], v3[100] = 2.0, env[100] * (1.0 + 1.5e-9)  # past the 1e-9 tolerance, inside 2e-9
    z = np.zeros((t.size, 5))
    z[:, 2] = np.sqrt(2.0 * v3)
    assert metrics.transient_check(_log(si, np.zeros(t.size), t=t, z=z), tb)["violated"] is True
    # recovery on t = 1 + k dt: dt is t[1] - t[0]
    t1 = 1.0 + np.arange(N) / 200.0
    e = np.zeros((N, 2))
    e[t1 < 7.0, 0] = 1.0
    assert metrics.recovery(t1, e, 6.0) == pytest.approx(1.0, abs=1e-9)
    ee = e.copy()
    ee[(t1 > 7.6) & (t1 < 7.7), 1] = 1.0  # a relapse 0.6 s into the 1 s hold
    assert metrics.recovery(t1, ee, 6.0) == pytest.approx(t1[t1 >= 7.7][0] - 6.0, abs=1e-9)
    duty = np.zeros((N, 6))
    duty[:, 0], duty[:, 3] = 0.5, 0.1  # muscle 0: inlet 0.5, outlet 0.1 -> u = 0.4
    assert metrics.indexes(_log(si, np.zeros(N), duty=duty), si)["effort"]["L2_u"] == pytest.approx(0.4, rel=1e-12)
    one = _log(si, np.zeros(1), t=np.array([0.0]), duty=np.full((1, 6), 0.2) * [1, 0, 0, 0, 0, 0])
    assert metrics.indexes(one, si)["effort"] == {"L2_u": pytest.approx(0.2, rel=1e-12), "c_u": 0.0}


def test_the_layer_warning_counts_the_robust_gain():
    """design.py feeds K2 + k_s2 (the task loop's whole gain, robust term included) to the layer check: with
    K2 = 2 w_2 = 4 rad/s alone well below min(K3)/1.5 = 8.7 rad/s, a tiny eps2 (a huge robust gain) must
    still raise the warning that the backstepping layers are not separated; a large eps2 must not."""
    from pmpm_codegen.config import load_config_text, replace_values
    from pmpm_codegen.pipeline import default_config_path, resolve

    base = default_config_path().read_text()

    def warnings(eps2):
        text = replace_values(
            base, [("gains", "task_bandwidth", 2.0), ("robust", "eps2", [eps2, eps2])], lambda s, k, old: "test"
        )
        return resolve(cfg=load_config_text(text, "test.toml")).si["design"]["warnings"]

    layer = "task-space gain K2 + robust is not well below the muscle-space gain"
    assert any(layer in w for w in warnings(1e2))
    assert not any(layer in w for w in warnings(1e12))


def test_indexes_as_measured_and_the_sensor_floor(si):
    """The paper's indexes as the rig measures them (the reading y against y_d) and the sensor chain's own error over
    e_F's window (max |y - theta|, the last 2 s): a reading 0.02 deg above the platform on roll, plus a 0.05 deg
    blip on the first second only, against a platform 0.01 deg off its roll reference."""
    log = _log(si, np.full(T.size, 0.01))
    y = log.theta.copy()
    y[:, 0] += np.radians(0.02)
    y[T[0] + 1.0 > T, 0] += np.radians(0.05)  # outside e_F's window (the record is longer than 3 s)
    assert T[-1] - T[0] > 3.0
    log.y = y
    m = metrics.indexes(log, si)
    assert m["roll"]["eF_deg"] == pytest.approx(0.01, rel=1e-9)
    mr = m["measured"]["roll"]
    assert mr["eF_deg"] == pytest.approx(0.03, rel=1e-9) and mr["eF_sensor_deg"] == pytest.approx(0.02, rel=1e-9)
    assert mr["eM_deg"] == pytest.approx(0.08, rel=1e-9)
    n1 = int(np.sum(T[0] + 1.0 > T))
    assert mr["L2_deg"] == pytest.approx(np.sqrt((n1 * 0.08**2 + (T.size - n1) * 0.03**2) / T.size), rel=1e-9)
    assert m["measured"]["pitch"] == {"L2_deg": 0.0, "eM_deg": 0.0, "eF_deg": 0.0, "eF_sensor_deg": 0.0}
