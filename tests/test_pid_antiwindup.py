"""The PID's anti-windup (pmpm_codegen/model/baseline.py; docs/model.md, "The PID baseline"): conditional integration.

- the generated pmpm_pid_law against the numpy reference (pmpm_codegen/reference/pid.py) at the check's random
  states, at check.TOL_DOUBLE per entry (the tolerance every C-against-reference comparison uses), with both
  branches of the rule taken (channels blocked and channels integrating);
- at home, the integral does not grow while the muscle its error drives is saturated in that direction (inlet fully
  open below its target), and grows by Ts e when that muscle follows, or is saturated the other way (outlet open);
- closed loop: muscle 0's inlet stuck closed from 8 s into the sine, report only (nothing frozen by the fault bits):
  the platform moves less when it frees than with the clamp alone (control.pid_anti_windup = "clamp").
"""

from __future__ import annotations

import numpy as np
import pytest

from pmpm_codegen import check
from pmpm_codegen.model.baseline import GAIN_NAMES

from .conftest import ROOT, variant_library


def _gains(si):
    return np.array([si["pid"][k] for k in GAIN_NAMES], float)


def _blocked(ref, theta, integ, yd, out):
    """The channels whose integral the rule held (integ_next = integ, with integ + Ts e != integ)."""
    e = yd - np.asarray(theta)[: ref.n_q]
    return [j for j in range(ref.n_q) if out["integ_next"][j] == integ[j] and e[j] != 0.0]


def test_c_law_matches_the_reference_on_both_branches(lib, ref, si):
    """pmpm_pid_law (C double) against Reference.pid_law at 2000 random states of check.sampler: every output
    within check.TOL_DOUBLE of its entry's largest |reference| (measured 1.8e-14), and the rule took both branches
    there (measured: of the 1000 channel samples of 500 states, 831 blocked, 169 integrating: random pressures
    mostly saturate the inner loop)."""
    fn = next(f for f in lib.manifest["functions"] if f["name"] == "pmpm_pid_law")
    rows = check.compare(lib, ref, si, 2000, 21, "double-vs-reference", functions=["pmpm_pid_law"])
    assert rows and all(r.ok and r.tol == check.TOL_DOUBLE for r in rows), [r for r in rows if not r.ok]
    rng = np.random.default_rng(21)
    gen = check.sampler(si, rng)
    blocked = free = 0
    for _ in range(500):
        args = [gen[p["name"]]() for p in fn["inputs"]]
        out = ref.pid_law(*args)
        c = lib.call("pmpm_pid_law", *args)
        assert np.array_equal(c["integ_next"] == args[5], out["integ_next"] == args[5])  # same branch per channel
        b = len(_blocked(ref, args[0], args[5], args[3], out))
        blocked, free = blocked + b, free + ref.n_q - b
    assert blocked > 50 and free > 50, (blocked, free)


def _at_home(lib, si, ref, p_of):
    """The law at home, y_d = (0.3, -0.2) deg, the integral mid-range: the columns of T^-1 and the law's outputs
    for the pressures p_of(p_target, T^-1)."""
    nq = si["derived"]["n_q"]
    theta, w = np.zeros(3), np.zeros(3)
    yd, yd_dot = np.radians([0.3, -0.2, 0.1][:nq]), np.zeros(nq)
    integ = np.full(nq, 1e-4)
    gains = _gains(si)
    p_t = lib.call("pmpm_pid_law", theta, w, np.full(3, 2e5), yd, yd_dot, integ, gains)["p_target"]
    assert np.all((p_t > 0.5e5) & (p_t < si["air"]["supply_pressure"] - 0.5e5)), p_t  # targets inside their range
    T, _ = ref.actuation_map(ref.kinematics(theta)["J_p"])
    t_inv = np.linalg.inv(T)
    p = p_of(p_t, t_inv)
    args = (theta, w, p, yd, yd_dot, integ, gains)
    out, want = lib.call("pmpm_pid_law", *args), ref.pid_law(*args)
    assert np.allclose(out["integ_next"], want["integ_next"], rtol=0, atol=1e-15)
    return out, integ + si["control"]["sample_time"] * (yd - theta[:nq]), integ, t_inv


def test_the_integral_holds_while_its_muscle_cannot_follow(lib, si, ref):
    """Roll's error (e_0 > 0) asks more force of the muscle with the largest (T^-1)_i0 > 0. That muscle 1 bar below
    its target (inlet fully open): roll's integral stays; 1 bar above it (outlet open: saturated, but the increment
    asks the other way) or at its target (u = 0): it grows by Ts e_0."""
    Ts = si["control"]["sample_time"]

    def muscle(t_inv):
        return int(np.argmax(t_inv[:, 0]))

    def offset(d):
        def p_of(p_t, t_inv):
            p = p_t.copy()
            p[muscle(t_inv)] += d
            return p

        return p_of

    held, grown, _, t_inv = _at_home(lib, si, ref, offset(-1e5))
    i = muscle(t_inv)
    assert t_inv[i, 0] > 0 and held["u_in"][i] == 1.0
    assert held["integ_next"][0] == 1e-4, held["integ_next"]  # held: no growth while the inlet is saturated
    for d in (1e5, 0.0):
        out, grown, _, _ = _at_home(lib, si, ref, offset(d))
        assert out["u_in"][i] < 1.0
        assert abs(out["integ_next"][0] - grown[0]) < 1e-15 and grown[0] - 1e-4 > 0.5 * Ts * np.radians(0.3), (d, out)
    # every muscle 1 bar short: every channel with an error held; every muscle on its target: every channel grows
    out, _, integ, _ = _at_home(lib, si, ref, lambda p_t, _t: p_t - 1e5)
    assert np.array_equal(out["integ_next"], integ), out["integ_next"]
    out, grown, _, _ = _at_home(lib, si, ref, lambda p_t, _t: p_t.copy())
    assert np.allclose(out["integ_next"], grown, rtol=0, atol=1e-15)


@pytest.fixture(scope="module")
def clamp_only(tmp_path_factory):
    """The default config with control.pid_anti_windup = "clamp" (the integral clamp alone, the law before the
    conditional integration), generated and built for the host: its Library."""
    return variant_library(tmp_path_factory, "clamp_only", 'pid_anti_windup = "clamp"', section="control")


def test_a_stuck_closed_inlet_winds_the_integral_less(lib, clamp_only):
    """Muscle 0's inlet stuck closed for 1 s from 8 s into the sine under the PID, report only (fault_hold = 0:
    the fault bits freeze nothing, so the integral is the anti-windup's alone), to 11 s. Once the inlet command
    saturates, the channels it drives stop integrating; against the same run with the clamp alone the platform
    moves less when the inlet frees (measured: excursion 3.92 -> 2.41 deg, peak rate 2.26 -> 1.96 rad/s)."""
    from pmpm_codegen.sim import faults as F
    from pmpm_codegen.sim.plant_config import load_plant_config
    from pmpm_codegen.sim.runner import Simulator

    fault = F.Fault("valve_stuck_closed", 8.0, 1.0)
    rows = {}
    for name, library in (("conditional", lib), ("clamp", clamp_only)):
        s = Simulator.from_library(library)
        assert s.si["control"].get("pid_anti_windup", "conditional") == name
        log = F.run_fault(s, "pid", load_plant_config(None, s.si), fault, 11.0, hold=False)
        rows[name] = F.assess(log, fault, s.si, "pid")
    new, old = rows["conditional"], rows["clamp"]
    assert new["max_excursion_deg"] < 0.75 * old["max_excursion_deg"], (new, old)
    assert new["max_rate_rad_s"] < 0.95 * old["max_rate_rad_s"], (new, old)


def test_a_bad_anti_windup_names_the_field():
    """control.pid_anti_windup is one of PID_ANTI_WINDUPS: another value is refused with the field named."""
    from pmpm_codegen.config import ConfigError, load_config_text
    from pmpm_codegen.pipeline import resolve

    text = (
        (ROOT / "configs" / "default.toml")
        .read_text()
        .replace("[control]\n", '[control]\npid_anti_windup = "off"\n', 1)
    )
    with pytest.raises(ConfigError) as e:
        resolve(cfg=load_config_text(text))
    assert e.value.field == "control.pid_anti_windup", e.value.field
