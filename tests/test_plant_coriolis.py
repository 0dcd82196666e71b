"""The plant's Newton-Euler Coriolis term (pmpm_codegen/model/plant.py ``coriolis_terms``) against the Lagrangian.

pmpm_plant_rhs computes C(theta, theta') theta' as Gb^T (I_b Gb' theta' + omega_b x I_b omega_b) + J_p^T m_u J_p'
theta' and solves M theta'' = torques by Cramer's rule. Two references:

- the old formulation, kept here (``christoffel``): the Christoffel form M' theta' - 1/2 grad_theta(theta'^T M
  theta') from the tangents of the six entries of M = I_p through the model's graph, the whole rhs printed to numpy
  (model.graph.numpy_function) with ``coriolis_terms`` swapped for it; every derivative of the generated C (19,
  and 22 with configs/shutoff.toml in tests/test_shutoff.py) against it at 200 random states across the workspace,
  rates up to 3 rad/s, pressures, spools, Dahl states and supply deficits over their ranges, five parameter sets.
  Error: |C - old| / (max over the samples of |old| of that derivative, the derivative's own scale).
  Measured on the default rig: worst 5.0e-15 (theta'' 2.4e-15; the old generated C against the same numpy
  function: 5.0e-15, the new C against the old C directly 4.4e-16); with the shut-off valve 2.8e-15. TOL_OLD = 1e-12.
- an independent numpy reference: M(theta) from tests/test_plant_lagrange.py's Rig (own kinematics, the Hessian
  of the kinetic energy; it never reads the SymPy model), its derivatives by central differences (h = 1e-5), and
  C theta' = sum_k theta'_k (dM/dtheta_k) theta' - 1/2 (theta'^T dM/dtheta_k theta')_k. The C's own vector is
  C theta' = -M (theta''(theta') - theta''(0)) with damping, friction and hysteresis off (then theta' enters the
  torques only through C). Error: max_j |diff_j| / max_j |C theta'_j|, 200 states (five parameter sets x 40).
  Measured: worst 5.5e-10, median 3.8e-11 (h = 1e-4: 8.9e-9, h = 1e-3: 8.9e-7); TOL_FD = 1e-7. With the
  gyroscopic term's sign flipped (the base-frame form) the smallest error is 1.8e-2, median 0.50
  (test_fd_check_can_fail).
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from pmpm_codegen.export import functions
from pmpm_codegen.model import plant, platform
from pmpm_codegen.model.graph import numpy_function
from pmpm_codegen.model.plant import I_HYST, I_SPOOL, I_SUPPLY, PARAMS
from pmpm_codegen.sim.plant_config import load_plant_config

from .test_plant_lagrange import Rig

IDX = {name: i for i, (name, _, _) in enumerate(PARAMS)}
TOL_OLD = 1e-12
TOL_FD = 1e-7
N_STATES = 200
H_FD = 1e-5


def christoffel(g, kin, thd, xm_dot, si, inertia_scale, mass_scale):
    """The Lagrangian formulation the plant had before (the Christoffel form through M's tangents), in the
    return convention of plant.coriolis_terms: (the whole C theta', no force along the muscles)."""
    M = platform.inertia_p(g, kin, si, inertia_scale, mass_scale)
    seed = {kin.theta[k]: thd[k] for k in range(3)}
    Mdot = sp.Matrix(3, 3, lambda i, j: g.tangent(M[i, j], seed, tag="Md"))
    kinetic2 = g.define("T2", (thd.T * M * thd)[0, 0])
    grad = sp.Matrix([g.diff(kinetic2, kin.theta[k]) for k in range(3)])
    return Mdot * thd - grad / 2, sp.zeros(3, 1)


def lagrangian_rhs(si: dict, monkeypatch):
    """x' of the plant with the old Coriolis term, as a numpy function f(x, cmd, d_p, prm) -> x'."""
    with monkeypatch.context() as m:
        m.setattr(plant, "coriolis_terms", christoffel)
        g, ins, outs = functions._plant_rhs(si)
    f = numpy_function(g, [s for v in ins for s in v], list(outs[0]))
    return lambda x, cmd, d_p, prm: np.array(f(*x, *cmd, *d_p, *prm), dtype=float)


def parameter_sets(base: np.ndarray) -> list[np.ndarray]:
    """configs/plant.toml's truth and variations of the inertias, hysteresis and supply droop."""
    out = [base.copy()]
    for kw in (
        dict(inertia_scale=1.0, unit_mass_scale=1.0),
        dict(inertia_scale=0.6, unit_mass_scale=8.0, hysteresis_force=6.0),
        dict(inertia_scale=1.4, unit_mass_scale=0.3, supply_resistance=2e8),
        dict(inertia_scale=0.9, unit_mass_scale=3.0, gravity_moment=0.4, dead_time=0.0),
    ):
        prm = base.copy()
        for name, v in kw.items():
            prm[IDX[name]] = v
        out.append(prm)
    return out


def random_states(n_x: int, workspace: np.ndarray, rng, n: int = N_STATES):
    """(x, cmd, d_p) across the workspace, rates up to 3 rad/s; later states (shut-off) drawn by the caller."""
    out = []
    for _ in range(n):
        x = np.zeros(n_x)
        x[0:3] = rng.uniform(workspace[:, 0], workspace[:, 1])
        x[3:6] = rng.uniform(-3.0, 3.0, 3)
        x[6:9] = rng.uniform(0.0, 5.0e5, 3)
        x[I_SPOOL : I_SPOOL + 6] = rng.uniform(0.0, 1.0, 6)
        x[I_HYST : I_HYST + 3] = rng.uniform(-1.0, 1.0, 3)
        x[I_SUPPLY] = rng.uniform(0.0, 0.5e5)
        out.append((x, rng.integers(0, 2, 6).astype(float), rng.uniform(-1.0, 1.0, 3)))
    return out


def compare_with_lagrangian(lib, si, monkeypatch, states) -> np.ndarray:
    """|C - old| / scale per derivative (scale: max |old| of that derivative over the samples), per sample."""
    old = lagrangian_rhs(si, monkeypatch)
    prms = parameter_sets(load_plant_config(si=si).params())
    got, want = [], []
    for k, (x, cmd, d_p) in enumerate(states):
        prm = prms[k % len(prms)]
        got.append(lib.call("pmpm_plant_rhs", x, cmd, d_p, prm)["x_dot"])
        want.append(old(x, cmd, d_p, prm))
    got, want = np.array(got), np.array(want)
    assert np.all(np.isfinite(got)) and np.all(np.isfinite(want))
    scale = np.max(np.abs(want), axis=0)
    scale[scale == 0] = 1.0
    return np.abs(got - want) / scale


def test_rhs_equals_the_lagrangian_formulation(lib, monkeypatch):
    si = lib.manifest["config"]  # the generated folder's own config (PMPM_GENERATED may point at another)
    ws = np.array(lib.manifest["config"]["derived"]["workspace"])
    states = random_states(plant.N_STATE, ws, np.random.default_rng(20261225))
    err = compare_with_lagrangian(lib, si, monkeypatch, states)
    worst = err.max(axis=0)
    assert worst.max() < TOL_OLD, f"worst per derivative against the Lagrangian form: {np.array2string(worst)}"


@pytest.fixture(scope="module")
def coriolis_samples(lib):
    """(Rig's M, C's C theta', Rig's finite-difference C theta') at random states, damping/friction/hysteresis off."""
    cfg = lib.manifest["config"]
    rig = Rig(cfg)
    ws = np.array(cfg["derived"]["workspace"])
    rng = np.random.default_rng(19)
    out = []
    for prm in parameter_sets(load_plant_config(si=cfg).params()):
        prm = prm.copy()
        for name in ("c_s0", "c_s1", "c_s2", "friction_coulomb", "friction_viscous", "hysteresis_force"):
            prm[IDX[name]] = 0.0
        isc, msc = prm[IDX["inertia_scale"]], prm[IDX["unit_mass_scale"]]
        for _ in range(40):
            th, thd = rng.uniform(ws[:, 0], ws[:, 1]), rng.uniform(-3.0, 3.0, 3)
            x = np.zeros(plant.N_STATE)
            x[0:3], x[6:9] = th, rng.uniform(0.5e5, 4.0e5, 3)
            d_p = rng.uniform(-1.0, 1.0, 3)
            a0 = lib.call("pmpm_plant_rhs", x, np.zeros(6), d_p, prm)["x_dot"][3:6]
            x[3:6] = thd
            a = lib.call("pmpm_plant_rhs", x, np.zeros(6), d_p, prm)["x_dot"][3:6]
            M = rig.mass(th, isc, msc)
            dM = [
                (rig.mass(th + H_FD * e, isc, msc) - rig.mass(th - H_FD * e, isc, msc)) / (2 * H_FD) for e in np.eye(3)
            ]
            fd = sum(thd[k] * dM[k] for k in range(3)) @ thd - 0.5 * np.array([thd @ dM[k] @ thd for k in range(3)])
            out.append(dict(M=M, c=-M @ (a - a0), fd=fd, thd=thd, th=th, isc=isc))
    return out


def _fd_errors(samples, c_of=lambda s: s["c"]):
    return np.array([np.max(np.abs(c_of(s) - s["fd"])) / np.max(np.abs(s["fd"])) for s in samples])


def test_coriolis_against_finite_differences_of_M(coriolis_samples):
    err = _fd_errors(coriolis_samples)
    assert len(err) == 200
    assert err.max() < TOL_FD, f"worst {err.max():.3g} (median {np.median(err):.3g}) against central differences"


def test_fd_check_can_fail(lib, coriolis_samples):
    """The same comparison with the gyroscopic term's sign flipped (omega_b x I_b omega_b of the base-frame map)
    fails at every sample: the check sees the frame of Gb."""
    Ib = np.array(lib.manifest["config"]["platform"]["inertia"], dtype=float)

    def flipped(s):
        tx, ty = s["th"][0], s["th"][1]
        gb = np.array(
            [[1, 0, -np.sin(ty)], [0, np.cos(tx), np.sin(tx) * np.cos(ty)], [0, -np.sin(tx), np.cos(tx) * np.cos(ty)]]
        )
        w = gb @ s["thd"]
        return s["c"] - 2 * gb.T @ np.cross(w, s["isc"] * Ib @ w)

    err = _fd_errors(coriolis_samples, flipped)
    assert err.min() > 1e4 * TOL_FD, f"smallest disagreement {err.min():.3g}"
