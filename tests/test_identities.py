"""Identities the model must satisfy, checked on the built C (double) at 1000 random states each.

Each test names the identity and its tolerance. Derivatives are checked against central finite
differences (step h, truncation error O(h^2)), so their tolerances are looser than the algebraic
identities (which hold to rounding).
"""

from __future__ import annotations

import numpy as np
import pytest

N = 1000


@pytest.fixture()
def rng():
    return np.random.default_rng(2024)


def _theta(si, rng):
    ws = np.array(si["derived"]["workspace"])
    return rng.uniform(ws[:, 0], ws[:, 1])


def _rotation(th):
    cx, sx, cy, sy, cz, sz = np.cos(th[0]), np.sin(th[0]), np.cos(th[1]), np.sin(th[1]), np.cos(th[2]), np.sin(th[2])
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return rz @ ry @ rx


def rel(a, b, floor=1e-12):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.max(np.abs(a - b)) / max(np.max(np.abs(b)), floor))


def _design(si):
    """The generated design vector (the runtime input of the law functions)."""
    from pmpm_codegen.model.arc import design_vector

    return design_vector(si["design"], si["derived"]["n_q"])


def test_torque_is_Jp_transpose_F_and_channels(lib, si, rng):
    """x3 = T F: rows roll/pitch are (J_p^T F), the third the mean force (pretension channel); 1e-12."""
    for _ in range(N):
        th, p = _theta(si, rng), rng.uniform(0.1e5, 4.5e5, 3)
        k = lib.call("pmpm_kinematics", th)
        F = lib.call("pmpm_muscle_force", k["x_m"], p)["F_m"]
        x3 = lib.call("pmpm_actuator", th, np.zeros(3), p, np.zeros(3), np.ones(9))["x3"]
        tau = k["J_p"].T @ F
        assert rel(x3[:2], tau[:2]) < 1e-12
        if si["derived"]["n_q"] == 2:
            assert abs(x3[2] - F.mean()) < 1e-12 * abs(F.mean())
        else:
            assert rel(x3[2], tau[2]) < 1e-12


def test_power_balance(lib, si, rng):
    """tau . theta_dot = F . x_m_dot, x_m_dot by central differences of x_m(theta(t)); 1e-7."""
    h = 1e-6
    for _ in range(N):
        th, thd, p = _theta(si, rng), rng.uniform(-0.5, 0.5, 3), rng.uniform(0.1e5, 4.5e5, 3)
        k = lib.call("pmpm_kinematics", th)
        F = lib.call("pmpm_muscle_force", k["x_m"], p)["F_m"]
        xm_dot = (
            lib.call("pmpm_kinematics", th + h * thd)["x_m"] - lib.call("pmpm_kinematics", th - h * thd)["x_m"]
        ) / (2 * h)
        power_task = (k["J_p"].T @ F) @ thd
        power_muscle = F @ xm_dot
        assert abs(power_task - power_muscle) <= 1e-7 * np.abs(F).sum() * np.abs(xm_dot).max() + 1e-12


def test_Jp_is_J_G_and_dxm_dtheta(lib, si, rng):
    """J_p = J G (1e-13) and J_p = dx_m/dtheta (central differences, 1e-7)."""
    h = 1e-6
    for _ in range(N):
        th = _theta(si, rng)
        k = lib.call("pmpm_kinematics", th)
        assert rel(k["J_p"], k["J"] @ k["G"]) < 1e-13
        fd = np.column_stack(
            [
                (lib.call("pmpm_kinematics", th + h * e)["x_m"] - lib.call("pmpm_kinematics", th - h * e)["x_m"])
                / (2 * h)
                for e in np.eye(3)
            ]
        )
        assert rel(k["J_p"], fd) < 1e-7


def test_Jp_dot(lib, si, rng):
    """dJ_p/dt along theta_dot against central differences of J_p; 1e-6."""
    h = 1e-6
    for _ in range(N):
        th, thd = _theta(si, rng), rng.uniform(-0.5, 0.5, 3)
        a = lib.call("pmpm_actuator", th, thd, np.full(3, 2e5), np.zeros(3), np.ones(9))
        fd = (lib.call("pmpm_kinematics", th + h * thd)["J_p"] - lib.call("pmpm_kinematics", th - h * thd)["J_p"]) / (
            2 * h
        )
        assert rel(a["Jp_dot"], fd) < 1e-6


def test_inertia_symmetric_positive_definite_and_paper_form(lib, si, rng):
    """I_p = I_p^T > 0 over the workspace, equal to G^T (R I_b R^T + J^T M J) G (paper form); 1e-13."""
    Ib = np.array(si["platform"]["inertia"])
    m = si["platform"]["unit_mass"]
    for _ in range(N):
        th = _theta(si, rng)
        Ip = lib.call("pmpm_inertia", th)["I_p"]
        k = lib.call("pmpm_kinematics", th)
        R = _rotation(th)
        assert np.allclose(Ip, Ip.T, rtol=0, atol=1e-15)
        assert np.linalg.eigvalsh(Ip).min() > 0
        paper = k["G"].T @ (R @ Ib @ R.T + m * k["J"].T @ k["J"]) @ k["G"]
        assert rel(Ip, paper) < 1e-13


def test_eq11_regressor(lib, si, rng):
    """Eq. 11: -phi2^T beta_p = S B_p x2 + d_pn with B_p = G^T C_s G; 1e-12."""
    nq = si["derived"]["n_q"]
    lo, hi = np.array(si["derived"]["beta_p_min"]), np.array(si["derived"]["beta_p_max"])
    for _ in range(N):
        th, x2, bp = _theta(si, rng), rng.uniform(-0.5, 0.5, 3), rng.uniform(lo, hi)
        r = lib.call("pmpm_tau_d", th, x2, bp, np.zeros(nq), np.zeros(nq), np.zeros(nq), np.zeros(nq), _design(si))
        G = lib.call("pmpm_kinematics", th)["G"]
        Bp = G.T @ np.diag(bp[:3]) @ G
        assert rel(-r["phi2T"] @ bp, (Bp @ x2)[:nq] + bp[3:]) < 1e-12


def test_eq19_regressor(lib, si, rng):
    """Eq. 19: f_tau + g_tau q_m + d_taun = f_tau0 + phi3^T beta_tau; 1e-12."""
    lo, hi = np.array(si["derived"]["beta_tau_min"]), np.array(si["derived"]["beta_tau_max"])
    for _ in range(N):
        th, thd, p = _theta(si, rng), rng.uniform(-0.5, 0.5, 3), rng.uniform(0.1e5, 4.5e5, 3)
        q, bt = rng.uniform(-3e-3, 3e-3, 3), rng.uniform(lo, hi)
        a = lib.call("pmpm_actuator", th, thd, p, q, bt)
        lhs = a["f_tau"] + a["g_tau"] @ q + bt[6:]
        assert rel(lhs, a["f_tau0"] + a["phi3T"] @ bt) < 1e-12


def test_eq5_is_the_derivative_of_x3(lib, si, rng):
    """Eq. 5: d/dt (T F) along theta_dot and p_dot of Eq. 4 equals f_tau + g_tau q_m; 1e-6."""
    h = 1e-6
    for _ in range(N):
        th, thd, p = _theta(si, rng), rng.uniform(-0.5, 0.5, 3), rng.uniform(0.5e5, 4e5, 3)
        q, lam = rng.uniform(-3e-3, 3e-3, 3), rng.uniform(1.0, 1.4, 6)
        bt = np.concatenate([lam, np.zeros(3)])
        pd = lib.call("pmpm_pressure_rate", th, thd, p, q, lam[:3], lam[3:])["p_dot"]
        x3 = lambda s: lib.call("pmpm_actuator", th + s * thd, thd, p + s * pd, q, bt)["x3"]  # noqa: E731, B023
        fd = (x3(h) - x3(-h)) / (2 * h)
        a = lib.call("pmpm_actuator", th, thd, p, q, bt)
        assert rel(a["f_tau"] + a["g_tau"] @ q, fd) < 1e-6


def test_pressure_inverse(lib, si, rng):
    """p = f_p(x1, x3) inverts x3 = T F(x_m(x1), p); 1e-10."""
    for _ in range(N):
        th, p = _theta(si, rng), rng.uniform(0.1e5, 4.5e5, 3)
        x3 = lib.call("pmpm_actuator", th, np.zeros(3), p, np.zeros(3), np.ones(9))["x3"]
        assert rel(lib.call("pmpm_pressure_inverse", th, x3)["p"], p) < 1e-10


def test_tau_d_partials(lib, si, rng):
    """dtau_d/dx1, dx2, dbeta and dt against central differences of tau_d; 1e-6."""
    nq = si["derived"]["n_q"]
    d = si["derived"]
    h = 1e-6
    for _ in range(N):
        th, x2 = _theta(si, rng), rng.uniform(-0.5, 0.5, 3)
        bp = rng.uniform(d["beta_p_min"], d["beta_p_max"])
        refs = [
            rng.uniform(-0.1, 0.1, nq),
            rng.uniform(-0.5, 0.5, nq),
            rng.uniform(-5, 5, nq),
            rng.uniform(-50, 50, nq),
        ]
        r = lib.call("pmpm_tau_d", th, x2, bp, *refs, _design(si))
        f = lambda a, b, c, rr: lib.call("pmpm_tau_d", a, b, c, *rr, _design(si))["tau_d"]  # noqa: E731
        fd1 = np.column_stack(
            [(f(th + h * e, x2, bp, refs) - f(th - h * e, x2, bp, refs)) / (2 * h) for e in np.eye(3)]
        )
        fd2 = np.column_stack(
            [(f(th, x2 + h * e, bp, refs) - f(th, x2 - h * e, bp, refs)) / (2 * h) for e in np.eye(3)]
        )
        fdb = np.column_stack(
            [(f(th, x2, bp + h * e, refs) - f(th, x2, bp - h * e, refs)) / (2 * h) for e in np.eye(3 + nq)]
        )
        shift = lambda s: [refs[k] + s * refs[k + 1] for k in range(3)] + [refs[3]]  # noqa: E731, B023
        fdt = (f(th, x2, bp, shift(h)) - f(th, x2, bp, shift(-h))) / (2 * h)
        assert rel(r["dtau_dx1"], fd1) < 1e-6
        assert rel(r["dtau_dx2"], fd2) < 1e-6
        assert rel(r["dtau_dbeta"], fdb) < 1e-6
        assert rel(r["dtau_dt"], fdt) < 1e-6


def test_tau_dot_dc_composes_the_partials(lib, si, rng):
    """Eq. 18: tau_dc' of the law = dtau/dt + dtau/dx1 x2 + dtau/dx2 x2' + dtau/dbeta Proj(Gamma sigma2); 1e-10."""
    nq = si["derived"]["n_q"]
    d = si["derived"]
    for _ in range(N):
        th, x2, x2d = _theta(si, rng), rng.uniform(-0.5, 0.5, 3), rng.uniform(-5, 5, 3)
        p, bp = rng.uniform(0.5e5, 4e5, 3), rng.uniform(d["beta_p_min"], d["beta_p_max"])
        bt, q = rng.uniform(d["beta_tau_min"], d["beta_tau_max"]), rng.uniform(-1e-3, 1e-3, 3)
        refs = [
            rng.uniform(-0.1, 0.1, nq),
            rng.uniform(-0.5, 0.5, nq),
            rng.uniform(-5, 5, nq),
            rng.uniform(-50, 50, nq),
        ]
        t = lib.call("pmpm_tau_d", th, x2, bp, *refs, _design(si))
        rate = lib.call("pmpm_adapt", bp, t["sigma2"], bt, np.zeros(9), _design(si))["beta_p_rate"]
        want = t["dtau_dt"] + t["dtau_dx1"] @ x2 + t["dtau_dx2"] @ x2d + t["dtau_dbeta"] @ rate
        got = lib.call("pmpm_arc_step", th, x2, x2d, p, *refs, bp, bt, q, [1.0], _design(si))["tau_dot_dc"]
        assert rel(got, want) < 1e-10


def test_projection_P1_P2(lib, si, rng):
    """P1: the estimates never leave [beta_min, beta_max]; P2: beta~^T (Gamma^-1 Proj(Gamma sigma) - sigma) <= 0."""
    d, des = si["derived"], si["design"]
    lo_p, hi_p = np.array(d["beta_p_min"]), np.array(d["beta_p_max"])
    lo_t, hi_t = np.array(d["beta_tau_min"]), np.array(d["beta_tau_max"])
    gp, gt = np.array(des["gamma_p"]), np.array(des["gamma_tau"])
    bp, bt = np.array(d["beta_p_nominal"]), np.array(d["beta_tau_nominal"])
    for _ in range(2000):
        s2 = rng.normal(0, 1e3, bp.size) / gp
        s3 = rng.normal(0, 1e3, bt.size) / gt
        r = lib.call("pmpm_adapt", bp, s2, bt, s3, _design(si))
        for beta, lo, hi, rate, sigma, gam in (
            (bp, lo_p, hi_p, r["beta_p_rate"], s2, gp),
            (bt, lo_t, hi_t, r["beta_tau_rate"], s3, gt),
        ):
            true = rng.uniform(lo, hi)
            tilde = beta - true
            assert tilde @ (rate / gam - sigma) <= 1e-9 * (np.abs(tilde) @ np.abs(sigma))
        bp, bt = r["beta_p_next"], r["beta_tau_next"]
        assert np.all(bp >= lo_p) and np.all(bp <= hi_p)
        assert np.all(bt >= lo_t) and np.all(bt <= hi_t)
    # the random walk must have reached the bounds for the test to mean anything
    assert np.any(np.isclose(bp, lo_p) | np.isclose(bp, hi_p)) or np.any(np.isclose(bt, lo_t) | np.isclose(bt, hi_t))


def test_the_clamped_update_is_the_projected_one(lib, si, rng):
    """Eq. 8 discretised: the law computes beta_next = clamp(beta + Ts Gamma sigma) (arc.adaptation), which is
    clamp(beta + Ts Proj(Gamma sigma)) exactly: bit for bit in IEEE double over estimates inside, on and outside
    their bounds, with pushes either way; and the generated code's beta_next is that value (to 1 ulp: the C may
    fuse the multiply-add)."""
    d, des = si["derived"], si["design"]
    Ts = si["control"]["sample_time"]
    lo = np.concatenate([d["beta_p_min"], d["beta_tau_min"]])
    hi = np.concatenate([d["beta_p_max"], d["beta_tau_max"]])
    gam = np.concatenate([des["gamma_p"], des["gamma_tau"]])
    nbp = len(d["beta_p_min"])
    on_bound = outside = 0
    for _ in range(3000):
        beta = rng.uniform(lo - 0.2 * (hi - lo), hi + 0.2 * (hi - lo))
        pick = rng.integers(0, 3, beta.size)  # 0: as drawn, 1: on the lower bound, 2: on the upper bound
        beta = np.where(pick == 1, lo, np.where(pick == 2, hi, beta))
        sigma = rng.normal(0, 1, beta.size) * (hi - lo) / (gam * Ts) * rng.choice([1e-3, 1.0, 10.0])
        sigma[rng.random(beta.size) < 0.05] = 0.0
        r = lib.call("pmpm_adapt", beta[:nbp], sigma[:nbp], beta[nbp:], sigma[nbp:], _design(si))
        rate = np.concatenate([r["beta_p_rate"], r["beta_tau_rate"]])
        nxt = np.concatenate([r["beta_p_next"], r["beta_tau_next"]])
        projected = np.minimum(np.maximum(beta + Ts * rate, lo), hi)
        clamped = np.minimum(np.maximum(beta + Ts * (gam * sigma), lo), hi)
        np.testing.assert_array_equal(projected, clamped)
        np.testing.assert_allclose(nxt, projected, rtol=2.3e-16, atol=0)
        on_bound += int(np.sum((pick > 0) & (rate == 0) & (sigma != 0)))
        outside += int(np.sum((beta < lo) | (beta > hi)))
    assert on_bound > 1000 and outside > 1000  # the projection was active, and estimates stood outside


def test_duties_sign_dependent_and_saturated(lib, si, rng):
    """Eq. 25: u in [0, 1]; the inlet opens only for q_md > 0, the outlet only for q_md < 0."""
    nq = si["derived"]["n_q"]
    d = si["derived"]
    for _ in range(N):
        th, x2, x2d = _theta(si, rng), rng.uniform(-0.5, 0.5, 3), rng.uniform(-5, 5, 3)
        p = rng.uniform(0.0, si["air"]["supply_pressure"], 3)
        refs = [
            rng.uniform(-0.1, 0.1, nq),
            rng.uniform(-0.5, 0.5, nq),
            rng.uniform(-5, 5, nq),
            rng.uniform(-50, 50, nq),
        ]
        r = lib.call(
            "pmpm_arc_step",
            th,
            x2,
            x2d,
            p,
            *refs,
            rng.uniform(d["beta_p_min"], d["beta_p_max"]),
            rng.uniform(d["beta_tau_min"], d["beta_tau_max"]),
            rng.uniform(-1e-3, 1e-3, 3),
            [1.0],
            _design(si),
        )
        u_in, u_out, q = r["u_in"], r["u_out"], r["q_md"]
        assert np.all((u_in >= 0) & (u_in <= 1) & (u_out >= 0) & (u_out <= 1))
        assert np.all((u_in == 0) | (u_out == 0))
        assert np.all((u_in > 0) == (q > 0)) and np.all((u_out > 0) == (q < 0))


def test_robust_terms_meet_eq15_and_eq23(lib, ref, si, rng):
    """Eq. 15 and 23 for the robust terms the generated law computes (pmpm_arc_step's tau_ds2, q_mds2).

    At random states, for the worst beta~ and d~ inside the bounds (each entry at the end of its
    range that makes the term largest): z2^T I_c^-1 (tau_ds2 - phi2^T beta~ - d~) <= eps2 and
    z3^T (q_mds2 - phi3^T beta~ + d~) <= eps3 (eps = sum over the channels), and z3^T q_mds2 <= 0.
    The lambda_b column of phi3 takes the flow the last sample applied (q_prev), which the bound
    covers with the largest valve flow. 1e-9 relative slack for rounding.
    """
    d, des = si["derived"], si["design"]
    nq = d["n_q"]
    dbp = np.subtract(d["beta_p_max"], d["beta_p_min"])
    dbt = np.subtract(d["beta_tau_max"], d["beta_tau_min"])
    eps2, eps3 = sum(des["eps2"]), sum(des["eps3"])
    worst2 = worst3 = -np.inf
    for _ in range(N):
        th, x2, x2d = _theta(si, rng), rng.uniform(-0.5, 0.5, 3), rng.uniform(-5, 5, 3)
        p = rng.uniform(0.1e5, 4.5e5, 3)
        refs = [
            rng.uniform(-0.1, 0.1, nq),
            rng.uniform(-0.5, 0.5, nq),
            rng.uniform(-5, 5, nq),
            rng.uniform(-50, 50, nq),
        ]
        bp, bt = rng.uniform(d["beta_p_min"], d["beta_p_max"]), rng.uniform(d["beta_tau_min"], d["beta_tau_max"])
        q = rng.uniform(-3e-3, 3e-3, 3)
        r = lib.call("pmpm_arc_step", th, x2, x2d, p, *refs, bp, bt, q, [1.0], _design(si))
        phi2T = ref.tau_d(th, x2, bp, *refs)["phi2T"]
        w = np.linalg.solve(ref.inertia(th)[:nq, :nq], r["z2"])
        # the adversary: beta~ and d~ at the ends of their ranges that oppose the robust term
        bt_ = -np.sign(w @ phi2T) * dbp
        dt_ = -np.sign(w) * np.array(des["d_p_max"])
        worst2 = max(worst2, (w @ (r["tau_ds2"] - phi2T @ bt_ - dt_)) / eps2)
        phi3T = ref.actuator(th, x2, p, q, bt)["phi3T"]
        z3 = r["z3"]
        btt = np.sign(z3 @ phi3T) * dbt * -1.0
        d3 = np.sign(z3) * np.array(des["d_3_max"])
        worst3 = max(worst3, (z3 @ (r["q_mds2"] - phi3T @ btt + d3)) / eps3)
        assert z3 @ r["q_mds2"] <= 0
    assert worst2 <= 1 + 1e-9 and worst3 <= 1 + 1e-9, (worst2, worst3)


def test_the_observer_runs_in_place(lib, si, rng):
    """The step passes one array for the observer's xe and xe_next (manifest "in_place", checked in the generated C
    by codegen.in_place): the same result as with two arrays, bit for bit; and the check refuses a body that
    writes an entry before it reads it."""
    from pmpm_codegen.export import codegen, functions
    from pmpm_codegen.model import arc

    fn = next(f for f in lib.manifest["functions"] if f["name"] == "pmpm_observer")
    assert ["xe_next", "xe"] in fn["in_place"]
    off = {name: o for name, o, _ in arc.design_layout(si["derived"]["n_q"])}["observer_gain"]
    L = np.array(_design(si)[off : off + 3])
    f = lib.functions["pmpm_observer"].cfn
    for _ in range(50):
        xe, y = rng.normal(0, 0.1, 9), rng.normal(0, 0.1, 3)
        want = lib.call("pmpm_observer", xe, y, L)["xe_next"]
        buf = np.ascontiguousarray(xe, dtype=float)
        assert (
            f(
                lib._ptr(buf),
                lib._ptr(np.ascontiguousarray(y)),
                lib._ptr(np.ascontiguousarray(L, dtype=float)),
                lib._ptr(buf),
            )
            == 0
        )
        np.testing.assert_array_equal(buf, want)

    class _Spec:
        name = "f"
        inputs = [functions.Port("x", 2)]  # noqa: RUF012
        outputs = [functions.Port("x_next", 2)]  # noqa: RUF012

    class _Built:
        spec = _Spec()

    good = (
        "CASADI_SYMBOL_EXPORT int f(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, "
        "int mem){\n  return casadi_f0(arg, res, iw, w, mem);\n}\n"
    )
    body = (
        "static int casadi_f0(const casadi_real** arg) {\n  a0=arg[0][0];\n  a1=arg[0][1];\n"
        "  res[0][0]=a1;\n  res[0][1]=a0;\n}\n"
    )
    bad = body.replace("  a1=arg[0][1];\n  res[0][0]=a1;\n", "  res[0][1]=a0;\n  a1=arg[0][1];\n")
    assert codegen.in_place(body + good, [_Built()]) == {"f": [["x_next", "x"]]}
    assert codegen.in_place(bad + good, [_Built()]) == {"f": []}


def _non_finite_reaches(lib, name, draw, absorbed, guarded, draws=20):
    """NaN and +-inf into each input entry of law ``name`` in turn, at ``draws`` states from ``draw()``: whenever
    one shows in an output not in ``absorbed``, it must show in one of ``guarded``. Returns (cases, seen)."""
    fn = lib.functions[name]
    total = seen = 0
    for _ in range(draws):
        args = draw()
        assert [p["size"] for p in fn.inputs] == [a.size for a in args]
        for k, a in enumerate(args):
            for j in range(a.size):
                for bad in (np.nan, np.inf, -np.inf):
                    x = [b.astype(float).copy() for b in args]
                    x[k][j] = bad
                    r = lib.call(name, *x)
                    if all(np.all(np.isfinite(v)) for n, v in r.items() if n not in absorbed):
                        continue  # absorbed (a saturation, a clamp): nothing to guard
                    total += 1
                    ok = not all(np.all(np.isfinite(r[n])) for n in guarded)
                    assert ok, (
                        fn.inputs[k]["name"],
                        j,
                        bad,
                        {n: v for n, v in r.items() if not np.all(np.isfinite(v))},
                    )
                    seen += 1
    return total, seen


def test_a_nan_in_the_law_reaches_what_the_guard_reads(lib, si, rng):
    """pmpm_ctrl_step's NaN guard reads q_md, q_applied and x3 of the law, not its saturated duties nor the
    estimates' step (which the commit clamps onto the bounds: a NaN or an infinite step is absorbed there). So a
    non-finite value entering the law anywhere must show in one of those three whenever it shows in any output
    but the steps: NaN and +-inf put into each input entry of pmpm_arc_step in turn, at random states."""
    d = si["derived"]
    nq = d["n_q"]

    def arc_state():
        return [
            _theta(si, rng),
            rng.uniform(-0.5, 0.5, 3),
            rng.uniform(-5, 5, 3),
            rng.uniform(0.5e5, 4e5, 3),
            rng.uniform(-0.1, 0.1, nq),
            rng.uniform(-0.5, 0.5, nq),
            rng.uniform(-5, 5, nq),
            rng.uniform(-50, 50, nq),
            rng.uniform(d["beta_p_min"], d["beta_p_max"]),
            rng.uniform(d["beta_tau_min"], d["beta_tau_max"]),
            rng.uniform(-1e-3, 1e-3, 3),
            np.ones(1),
            np.array(_design(si)),
        ]

    total, tripped = _non_finite_reaches(
        lib, "pmpm_arc_step", arc_state, {"beta_p_step", "beta_tau_step"}, ("q_md", "q_applied", "x3")
    )
    assert total > 500 and tripped == total

    # the PID law: the guard reads its pressure targets, q_applied and x3 (a non-finite integral is replaced)
    def pid_state():
        return [
            _theta(si, rng),
            rng.uniform(-0.5, 0.5, 3),
            rng.uniform(0.5e5, 4e5, 3),
            rng.uniform(-0.1, 0.1, nq),
            rng.uniform(-0.5, 0.5, nq),
            rng.uniform(-0.01, 0.01, nq),
            np.array([si["pid"][g] for g in ("kp", "ki", "kd", "integral_limit", "pressure_gain")]),
        ]

    total, _ = _non_finite_reaches(lib, "pmpm_pid_law", pid_state, {"integ_next"}, ("p_target", "q_applied", "x3"))
    assert total > 100
