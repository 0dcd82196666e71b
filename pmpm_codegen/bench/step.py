"""One controller step by every backend side by side (called from Python), and pmpm_ctrl_step against the bare
CasADi functions in a C loop."""

from __future__ import annotations

import subprocess
import time
from pathlib import Path

import numpy as np

from ..bindings import Library
from ..export import codegen, functions
from ..export.functions import flat_colmajor
from ..model.arc import design_layout
from ..reference import Reference, ReferenceController, plant_rk4
from ..sim.trajectory import smooth_step

REPEATS = 5


def _best(fn, n: int) -> float:
    """Best-of-REPEATS mean time per call, microseconds."""
    best = np.inf
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        for _ in range(n):
            fn()
        best = min(best, (time.perf_counter() - t0) / n)
    return best * 1e6


def _samples(lib, si, n: int = 200):
    """Controller inputs along a closed loop (the reference's plant), for every backend alike."""
    ref = Reference(si)
    nq = si["derived"]["n_q"]
    Ts = si["control"]["sample_time"]
    ctrl = lib.controller()
    x = np.concatenate([np.zeros(6), si["design"]["operating_point"]["pressure_gauge"]])
    u = np.zeros(6)
    out = []
    for k in range(n):
        r = smooth_step(k * Ts, np.zeros(nq), np.radians([6.0, -4.0, 0.0])[:nq], 0.5)
        out.append((x[0:3].copy(), x[6:9].copy(), r))
        duty, _ = ctrl.step(x[0:3], x[6:9], *r)
        for _ in range(5):
            x = plant_rk4(ref, x, u, Ts / 5)
        u = duty
    return out


def _program(graph, outputs):
    """The definitions the outputs need and sympy.cse on top, in dependency order (for lambdify)."""
    import sympy as sp

    defs = graph.closure(outputs)
    repl, red = sp.cse([e for _, e in defs] + list(outputs), order="none")
    assigns = dict(repl)
    assigns.update({s: e for (s, _), e in zip(defs, red[: len(defs)])})
    order, seen = [], set()

    def visit(s):
        if s in seen or s not in assigns:
            return
        seen.add(s)
        for t in sorted(assigns[s].free_symbols, key=lambda v: v.name):
            visit(t)
        order.append((s, assigns[s]))

    for e in red[len(defs) :]:
        for s in sorted(e.free_symbols, key=lambda v: v.name):
            visit(s)
    return order, red[len(defs) :]


def step_backends(gen: Path, build_dir: Path, si: dict, n: int) -> dict:
    import casadi as ca
    import sympy as sp

    lib = Library.open(gen, build_dir, "double")
    flt = Library.open(gen, build_dir, "float")
    samples = _samples(lib, si)
    theta, p, r = samples[len(samples) // 2]
    res = {}
    for name, L in (("c_double", lib), ("c_float", flt)):
        c = L.controller()
        for th, pp, rr in samples[:50]:
            c.step(th, pp, *rr)
        inp = c.inp
        for i in range(3):
            inp.theta[i], inp.p[i] = theta[i], p[i]
        for j in range(si["derived"]["n_q"]):
            inp.yd[j], inp.yd_dot[j], inp.yd_ddot[j], inp.yd_dddot[j] = r[0][j], r[1][j], r[2][j], r[3][j]
        f, st, duty = L.lib.pmpm_ctrl_step, c.state, c.duty_c
        res[name] = _best(lambda: f(st, inp, duty), n)  # noqa: B023  (called here, in this iteration)
    rc = ReferenceController(si)
    for th, pp, rr in samples[:50]:
        rc.step(th, pp, *rr)
    res["numpy"] = _best(lambda: rc.step(theta, p, *r), max(50, n // 200))
    # the same SX blocks in CasADi's virtual machine
    table = {s.name: s for s in functions.table(si)}
    obs = codegen.build_function(table["pmpm_observer"], si).function
    law = codegen.build_function(table["pmpm_arc_step"], si).function
    c = lib.controller()
    for th, pp, rr in samples[:50]:
        c.step(th, pp, *rr)
    xe = c.field("xe")
    nbp = 3 + si["derived"]["n_q"]
    des = c.field("design")
    off = {name: (o, n) for name, o, n in design_layout(si["derived"]["n_q"])}["observer_gain"]
    obs_gain = des[off[0] : off[0] + off[1]]
    law_in = [theta, xe[3:6], xe[6:9], p, *r, c.field("beta_p"), c.field("beta_tau"), c.field("q_prev"), [1.0], des]
    law_dm = [ca.DM(np.asarray(a, float)) for a in law_in]
    obs_dm = [ca.DM(xe), ca.DM(theta), ca.DM(obs_gain)]
    law_np = [np.asarray(a, float) for a in law_in]
    obs_np = [xe, np.asarray(theta, float), obs_gain]
    res["casadi_vm_dm"] = _best(lambda: (obs.call(obs_dm), law.call(law_dm)), max(100, n // 20))
    res["casadi_vm_numpy"] = _best(lambda: (obs(*obs_np), law(*law_np)), max(100, n // 20))
    assert nbp == len(law_in[8])
    # lambdify of the same expressions: the definitions with sympy.cse on top, and without it
    fns, plain = [], []
    for name in ("pmpm_observer", "pmpm_arc_step"):
        g, ins, outs = table[name].build(si)
        out = [e for m in outs for e in flat_colmajor(m)]
        syms = [s for m in ins for s in flat_colmajor(m)]
        order, red = _program(g, out)
        fns.append(sp.lambdify(syms, red, "numpy", cse=lambda exprs, order=order: (order, exprs)))
        defs = g.closure(out)
        plain.append(sp.lambdify(syms, out, "numpy", cse=lambda exprs, defs=defs: (defs, exprs)))
    obs_flat = np.concatenate([np.ravel(a) for a in obs_np]).tolist()
    law_flat = np.concatenate([np.ravel(a) for a in law_np]).tolist()
    res["lambdify_cse"] = _best(lambda: (fns[0](*obs_flat), fns[1](*law_flat)), max(50, n // 200))
    res["lambdify_no_cse"] = _best(lambda: (plain[0](*obs_flat), plain[1](*law_flat)), max(50, n // 200))
    return res


def c_loop(gen: Path, tmp: Path, n: int = 200000) -> dict:
    """ns per step in a C loop: pmpm_ctrl_step against the bare generated observer + law."""
    src = Path(__file__).resolve().parent.parent / "csrc" / "bench_step.c"
    sources = sorted(p for p in (gen / "src").glob("*.c") if p.name not in ("pmpm_plant.c", "pmpm_sim.c"))
    out = {}
    for prec, flag in (("double", "0"), ("float", "1")):
        exe = tmp / f"bench_step_{prec}"
        cmd = [
            "cc",
            "-O2",
            "-fno-math-errno",
            f"-DPMPM_USE_FLOAT={flag}",
            f"-I{gen / 'include'}",
            str(src),
            *map(str, sources),
            "-lm",
            "-o",
            str(exe),
        ]
        subprocess.run(cmd, check=True, capture_output=True)
        txt = subprocess.run([str(exe), str(n)], check=True, capture_output=True, text=True).stdout
        vals = dict(line.split() for line in txt.strip().splitlines())
        out[prec] = {
            "ctrl_step_ns": float(vals["ctrl_step_ns"]),
            "bare_law_ns": float(vals["bare_ns"]),
            "ratio": float(vals["ctrl_step_ns"]) / float(vals["bare_ns"]),
        }
    return out
