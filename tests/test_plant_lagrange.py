"""The simulator's rigid-body dynamics (pmpm_plant_rhs, x_dot[3:6]) against an independent Euler-Lagrange reference.

tests/test_plant.py checks the plant by a power balance, which is blind to any torque error orthogonal
to theta_dot (e.g. a Coriolis vector 1/2 M' theta' instead of the Christoffel form). This file builds
the Lagrangian from the physics alone (docs/model.md geometry, the plant's docstring, the manifest
config) and never reads or imports the SymPy model (pmpm_codegen/model/*.py): PARAMS is imported only
for the parameter names and their order. Exported model functions are not used in the dynamics.

Reference (numpy, class Rig below):
- R = Rz(yaw) Ry(pitch) Rx(roll); base joint b_i = (r_b cos phi_i, r_b sin phi_i, -h), platform joint
  R p_i with p_i = (r_p cos psi_i, r_p sin psi_i, 0); x_m,i = L0 + l_fit - |R p_i - b_i|.
- The angular velocity is derived, not taken from the docs' G: [omega]x = R' R^T (base frame), so
  omega = W(theta) theta' with the columns of W read off (dR/dtheta_k) R^T. Body rate omega_b = R^T omega.
- T(theta, theta') = 1/2 omega_b^T (inertia_scale I_b) omega_b + 1/2 sum_i (unit_mass_scale m) x_m,i'^2,
  x_m' = (dx_m/dtheta) theta' (dx_m/dtheta from dl_i = u_i . (dR/dtheta_k p_i), analytic).
- M(theta) = Hessian of T in theta' (T is quadratic in theta': polarisation, exact up to rounding).
- U = m g l_c cos(roll) cos(pitch) (destabilising: its maximum is upright).
- Euler-Lagrange residual with the plant's acceleration a:
    r = M a + M' theta' - dT/dtheta + dU/dtheta - Q,
  M' theta' = (d/ds) M(theta + s theta') theta' and dT/dtheta, both by complex step (no truncation
  error), Q = J_p^T F - W^T C_s W theta' - d_p - tau_r, tau_r = (0, 0, yaw_stiffness yaw + yaw_preload),
  F = force_scale p A_m(eps) + rubber_scale F_r(eps) - F_c tanh(x_m'/v_s) - c_v x_m' (Eq. 2 terms written
  here from docs/model.md).
- Error = max_j |r_j| / max_j S_j, S = |J_p^T F| + |W^T C_s W theta'| + |d_p| + |tau_r| + |M' theta' -
  dT/dtheta| + |dU/dtheta| (componentwise): the residual relative to the size of the torque terms.

Tolerance TOL = 1e-10. Complex-step derivatives and the polarisation have no truncation error, so the
reference is exact to rounding (~1e-15 here; M is well conditioned, smallest eigenvalue ~0.02 kg m^2);
1e-10 leaves four to five orders for rounding in the generated C. (Central differences of M with
h = 1e-5 would need ~1e-6 instead; they agree with the complex step to ~1e-12 in dM/dtheta.)

Measured on the committed generated/ (default rig), 240 states (6 parameter sets x 40):
- correct plant: worst error 8.1e-15 (median 4.7e-16);
- mutated reference, Coriolis = 1/2 M' theta': worst 6.5e-3, median 2.7e-4, smallest 4.0e-6, i.e.
  > 4e4 x TOL at every sampled state; without a Coriolis term: worst 8.2e-3, smallest 4.4e-6.
- own I_p = M(theta) agrees with pmpm_inertia to 6.6e-16 relative (50 postures); W equals
  pmpm_kinematics' G and the own J_p and x_m its J_p and x_m to 1e-14 absolute
  (test_own_kinematics_and_inertia_agree_with_exports).
- the same file run on configs/twisted_rpy.toml generated into a scratch folder (PMPM_GENERATED;
  twisted joints, yaw spring 5 N m/rad with -6 N m preload): worst 6.6e-15, mutated smallest 4.8e-6,
  so the plant does include tau_r.
The inertia_scale parameter scales the platform inertia I_b only (not the driving-unit masses, which
unit_mass_scale scales): that is the reading under which the plant agrees to 1e-14.
"""

from __future__ import annotations

import numpy as np
import pytest

from pmpm_codegen.model.plant import PARAMS  # names and order only
from pmpm_codegen.sim.plant_config import load_plant_config

IDX = {name: i for i, (name, _, _) in enumerate(PARAMS)}
CS = [IDX["c_s0"], IDX["c_s1"], IDX["c_s2"]]
TOL = 1e-10
HC = 1e-30  # complex step
STATES_PER_SET = 40

_EX = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
_EY = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [-1.0, 0.0, 0.0]])
_EZ = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0]])


def _rx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0 * a, 0.0 * a], [0.0 * a, c, -s], [0.0 * a, s, c]])


def _ry(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0.0 * a, s], [0.0 * a, 1.0, 0.0 * a], [-s, 0.0 * a, c]])


def _rz(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0 * a], [s, c, 0.0 * a], [0.0 * a, 0.0 * a, 1.0]])


class Rig:
    """Own kinematics, kinetic energy and Lagrangian terms; complex-step safe (no abs, no conj)."""

    def __init__(self, cfg: dict):
        g, pl, mu, d = cfg["geometry"], cfg["platform"], cfg["muscle"], cfg["derived"]
        phi, psi = np.array(d["base_angles"]), np.array(d["platform_angles"])
        rb, rp, h = g["base_radius"], g["platform_radius"], g["pole_height"]
        self.b = np.stack([rb * np.cos(phi), rb * np.sin(phi), np.full(3, -h)])  # columns b_i
        self.p = np.stack([rp * np.cos(psi), rp * np.sin(psi), np.zeros(3)])  # columns p_i
        self.Ib = np.array(pl["inertia"], dtype=float)
        self.m = float(pl["unit_mass"])
        self.k_yaw = float(pl.get("yaw_stiffness", 0.0))
        self.tau0_yaw = float(pl.get("yaw_preload", 0.0))
        self.L0, self.lfit = float(mu["nominal_length"]), float(mu["fitting_length"])
        self.a, self.bf, self.k = float(mu["force_a"]), float(mu["force_b"]), float(mu["force_k"])
        self.c = [float(v) for v in mu["rubber_force"]]

    def R(self, th):
        return _rz(th[2]) @ _ry(th[1]) @ _rx(th[0])

    def dR(self, th):
        x, y, z = _rx(th[0]), _ry(th[1]), _rz(th[2])
        return [z @ y @ x @ _EX, z @ y @ _EY @ x, z @ _EZ @ y @ x]

    def x_m(self, th):
        d = self.R(th) @ self.p - self.b
        return self.L0 + self.lfit - np.sqrt(np.sum(d * d, axis=0))

    def W(self, th):
        """omega (base frame) = W theta_dot, from [omega]x = R' R^T."""
        Rt = self.R(th).T
        cols = []
        for D in self.dR(th):
            S = D @ Rt
            cols.append(np.array([S[2, 1], S[0, 2], S[1, 0]]))
        return np.stack(cols, axis=1)

    def Jp(self, th):
        """dx_m/dtheta = -u_i . (dR/dtheta_k p_i)."""
        d = self.R(th) @ self.p - self.b
        u = d / np.sqrt(np.sum(d * d, axis=0))
        return np.stack([-np.sum(u * (D @ self.p), axis=0) for D in self.dR(th)], axis=1)

    def kinetic(self, th, thd, isc, msc):
        wb = self.R(th).T @ (self.W(th) @ thd)
        xmd = self.Jp(th) @ thd
        return 0.5 * wb @ (isc * self.Ib) @ wb + 0.5 * msc * self.m * (xmd @ xmd)

    def mass(self, th, isc=1.0, msc=1.0):
        """Hessian of T in theta_dot by polarisation (exact: T is a quadratic form in theta_dot)."""
        E = np.eye(3)
        M = np.empty((3, 3), dtype=np.result_type(th, float))
        for j in range(3):
            for k in range(j, 3):
                M[j, k] = M[k, j] = (
                    self.kinetic(th, E[j] + E[k], isc, msc) - self.kinetic(th, E[j] - E[k], isc, msc)
                ) / 2
        return M

    def muscle(self, xm, p):
        """Eq. 2 pieces: A_m = dF/dp and F_r, from docs/model.md."""
        eps = xm / self.L0
        return self.a * (1 - self.k * eps) ** 2 - self.bf, self.c[0] + self.c[1] * eps + self.c[2] * eps**2

    def terms(self, th, thd, p, d_p, prm):
        """All Euler-Lagrange terms at one state (real arrays)."""
        isc, msc = prm[IDX["inertia_scale"]], prm[IDX["unit_mass_scale"]]
        M = self.mass(th, isc, msc)
        mdot_thd = self.mass(th + 1j * HC * thd, isc, msc).imag / HC @ thd  # (dM/dtheta . thd) thd
        dT_dth = np.array([self.kinetic(th + 1j * HC * e, thd, isc, msc).imag / HC for e in np.eye(3)])
        mgl = prm[IDX["gravity_moment"]]
        dU = mgl * np.array([-np.sin(th[0]) * np.cos(th[1]), -np.cos(th[0]) * np.sin(th[1]), 0.0])
        Jp, W = self.Jp(th), self.W(th)
        Am, Fr = self.muscle(self.x_m(th), p)
        xmd = Jp @ thd
        F = (
            prm[IDX["force_scale"]] * p * Am
            + prm[IDX["rubber_scale"]] * Fr
            - prm[IDX["friction_coulomb"]] * np.tanh(xmd / prm[IDX["friction_speed"]])
            - prm[IDX["friction_viscous"]] * xmd
        )
        tau_m = Jp.T @ F
        damp = W.T @ (prm[CS] * (W @ thd))
        tau_r = np.array([0.0, 0.0, self.k_yaw * th[2] + self.tau0_yaw])
        Q = tau_m - damp - d_p - tau_r
        cor = mdot_thd - dT_dth
        scale = np.abs(tau_m) + np.abs(damp) + np.abs(d_p) + np.abs(tau_r) + np.abs(cor) + np.abs(dU)
        return dict(M=M, mdot_thd=mdot_thd, cor=cor, dU=dU, Q=Q, scale=np.max(scale))


def _parameter_sets(base: np.ndarray) -> list[np.ndarray]:
    """The plant.toml truth and variations of the terms the rigid body depends on."""

    def variant(**kw):
        prm = base.copy()
        for name, v in kw.items():
            if name == "c_s":
                prm[CS] = v
            else:
                prm[IDX[name]] = v
        return prm

    no_friction = dict(friction_coulomb=0.0, friction_viscous=0.0)
    return [
        base.copy(),  # configs/plant.toml as is (friction on)
        variant(inertia_scale=1.0, unit_mass_scale=1.0, gravity_moment=0.0, **no_friction),
        variant(inertia_scale=0.85, unit_mass_scale=0.8, gravity_moment=0.5, c_s=[0.1, 0.9, 0.5], **no_friction),
        variant(inertia_scale=1.25, unit_mass_scale=3.0, gravity_moment=0.1, c_s=[0.9, 0.1, 0.05]),
        variant(inertia_scale=0.5, unit_mass_scale=10.0, gravity_moment=0.3, c_s=[0.05, 0.05, 1.0], **no_friction),
        variant(c_s=[1.0, 1.0, 1.0], gravity_moment=0.25, friction_coulomb=15.0, friction_viscous=80.0),
    ]


@pytest.fixture(scope="module")
def rig(lib):
    return Rig(lib.manifest["config"])


@pytest.fixture(scope="module")
def samples(lib, si, rig):
    """Plant accelerations and reference terms at STATES_PER_SET random states per parameter set."""
    fn = next(f for f in lib.manifest["functions"] if f["name"] == "pmpm_plant_rhs")
    sizes = {p["name"]: p["size"] for p in fn["inputs"]}
    base = load_plant_config(si=si).params()
    assert len(base) == sizes["params"] == len(PARAMS)
    ws = np.array(lib.manifest["config"]["derived"]["workspace"])
    rng = np.random.default_rng(20240611)
    out = []
    for prm in _parameter_sets(base):
        for _ in range(STATES_PER_SET):
            th, thd = rng.uniform(ws[:, 0], ws[:, 1]), rng.uniform(-1.0, 1.0, 3)
            p, d_p = rng.uniform(0.2e5, 4.5e5, 3), rng.uniform(-1.0, 1.0, 3)
            x = np.zeros(sizes["x"])  # theta, theta_dot, p, spool_in, spool_out, then any later states at 0
            x[0:3], x[3:6], x[6:9], x[9:15] = th, thd, p, rng.uniform(0.0, 1.0, 6)
            xd = lib.call("pmpm_plant_rhs", x, np.zeros(sizes["cmd"]), d_p, prm)["x_dot"]
            assert np.array_equal(xd[0:3], thd)
            out.append((rig.terms(th, thd, p, d_p, prm), xd[3:6].copy()))
    return out


def _errors(samples, coriolis):
    """max_j |M a + c + dU/dtheta - Q|_j / scale at each sample, a = plant's theta_dd."""
    return np.array([np.max(np.abs(t["M"] @ a + coriolis(t) + t["dU"] - t["Q"])) / t["scale"] for t, a in samples])


def test_own_kinematics_and_inertia_agree_with_exports(lib, rig):
    """Sanity only (the dynamics test does not use these exports): own W = G, J_p, x_m, I_p = M, Eq. 2."""
    rng = np.random.default_rng(7)
    ws = np.array(lib.manifest["config"]["derived"]["workspace"])
    worst = 0.0
    for _ in range(50):
        th = rng.uniform(ws[:, 0], ws[:, 1])
        k = lib.call("pmpm_kinematics", th)
        assert np.allclose(rig.W(th), k["G"], rtol=0, atol=1e-14)
        assert np.allclose(rig.Jp(th), k["J_p"], rtol=0, atol=1e-14)
        assert np.allclose(rig.x_m(th), k["x_m"], rtol=0, atol=1e-14)
        Ip = lib.call("pmpm_inertia", th)["I_p"]
        worst = max(worst, np.max(np.abs(rig.mass(th) - Ip)) / np.max(np.abs(Ip)))
        p = rng.uniform(0.2e5, 4.5e5, 3)
        Am, Fr = rig.muscle(k["x_m"], p)
        mus = lib.call("pmpm_muscle_force", k["x_m"], p)
        assert np.allclose(mus["dF_dp"], Am, rtol=1e-12, atol=0)
        assert np.allclose(mus["F_m"], p * Am + Fr, rtol=1e-12, atol=1e-9)
    assert worst < 1e-10, f"own I_p vs pmpm_inertia: {worst:.3g} relative"


def test_theta_dd_satisfies_euler_lagrange(samples):
    err = _errors(samples, lambda t: t["cor"])
    assert len(err) >= 200
    assert err.max() < TOL, (
        f"worst Euler-Lagrange residual {err.max():.3g} (median {np.median(err):.3g}) relative to the torques"
    )


@pytest.mark.parametrize("variant", ["half_mdot", "no_coriolis"])
def test_the_check_can_fail(samples, variant):
    """The same comparison with a wrong Coriolis vector in the reference fails at every sampled state.

    half_mdot: c = 1/2 M' theta' (differs from the Christoffel form only orthogonally to theta', so the
    power balance of test_plant.py cannot see it); no_coriolis: c = 0 (Eq. 1 of the paper).
    """
    wrong = {"half_mdot": lambda t: 0.5 * t["mdot_thd"], "no_coriolis": lambda t: np.zeros(3)}[variant]
    err = _errors(samples, wrong)
    assert err.min() > 100 * TOL, f"{variant}: smallest disagreement {err.min():.3g}, worst {err.max():.3g}"
