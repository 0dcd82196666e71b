"""Operation counts (this pipeline, lambdify into CasADi without CSE, CasADi's own differentiation) and the
generation's time by stage."""

from __future__ import annotations

import signal
import time
from pathlib import Path

from ..build import build
from ..export import codegen, functions
from ..export.functions import Exported, Port, flat_colmajor
from ..model import arc, kinematics
from ..model import platform as plat
from ..model.graph import Graph, vec
from ..pipeline import generate


class _OutOfTime(Exception):
    """An expansion that ran past operation_counts' timeout."""


def _out_of_time(signum, frame):
    raise _OutOfTime


def operation_counts(si: dict, timeout_s: float = 60.0) -> dict:
    """Ops per function: this pipeline, lambdify into CasADi without CSE (where it expands), CasADi AD."""
    import casadi as ca
    import sympy as sp

    out = {}
    for spec in functions.table(si):
        built = codegen.build_function(spec, si)
        row = {"pipeline": built.operations, "lambdify_casadi_no_cse": None}
        g, ins, outs = spec.build(si)
        flat = [e for m in outs for e in flat_colmajor(m)]
        defs = g.closure(flat)
        if len(defs) <= 120:  # the expansion of the larger ones does not finish in minutes
            t0 = time.perf_counter()
            previous = signal.signal(signal.SIGALRM, _out_of_time)
            signal.alarm(max(1, int(timeout_s)))  # nor does every smaller one (the PID's nested saturations)
            try:
                sub = {}
                for s, e in defs:
                    sub[s] = e.xreplace(sub)
                expanded = [sp.sympify(e).xreplace(sub) for e in flat]
                syms = [s for m in ins for s in flat_colmajor(m)]
                x = ca.SX.sym("x", len(syms))
                f = sp.lambdify(syms, expanded, [{"Max": ca.fmax, "Min": ca.fmin}, ca])
                vals = f(*[x[i] for i in range(len(syms))])
                row["lambdify_casadi_no_cse"] = codegen.operation_count(ca.Function("l", [x], [ca.vertcat(*vals)]))
                row["lambdify_s"] = round(time.perf_counter() - t0, 3)
            except (RuntimeError, TypeError, NameError):  # Piecewise does not lambdify into CasADi
                pass
            except _OutOfTime:
                row["lambdify_s"] = f"over {timeout_s:g} s"
            finally:
                signal.alarm(0)
                signal.signal(signal.SIGALRM, previous)
        out[spec.name] = row
    out.update(casadi_ad_counts(si))
    return out


def casadi_ad_counts(si: dict) -> dict:
    """The derivative blocks by CasADi's own AD of the translated primal, for comparison."""
    import casadi as ca

    nq = si["derived"]["n_q"]

    def primal_tau(s):
        g = Graph()
        th, x2, bp = vec("theta", 3), vec("theta_dot", 3), vec("beta_p", 3 + nq)
        refs = [vec("yd", nq), vec("yd_dot", nq), vec("yd_ddot", nq), vec("yd_dddot", nq)]
        dv = vec("design", arc.design_size(nq))
        kin = kinematics.kinematics(g, th, s)
        law = arc.task_law(g, kin, plat.inertia_p(g, kin, s), x2, bp, refs, s, arc.design_inputs(dv, nq))
        return g, [th, x2, bp] + refs + [dv], [law.tau_d]

    def primal_xm(s):
        g = Graph()
        th = vec("theta", 3)
        return g, [th], [kinematics.kinematics(g, th, s).x_m]

    def pipeline_xm_jp(s):
        g = Graph()
        th = vec("theta", 3)
        kin = kinematics.kinematics(g, th, s)
        return g, [th], [kin.x_m, kin.J_p]

    out = {}
    tau_spec = Exported(
        "tau_primal",
        "",
        (Port("theta", 3), Port("theta_dot", 3), Port("beta_p", 3 + nq))
        + tuple(Port(n, nq) for n in ("yd", "yd_dot", "yd_ddot", "yd_dddot"))
        + (Port("design", arc.design_size(nq)),),
        (Port("tau_d", 3),),
        primal_tau,
    )
    f = codegen.build_function(tau_spec, si).function
    a = [f.sx_in(i) for i in range(f.n_in())]
    tau = f(*a)
    dt = ca.jtimes(tau, ca.vertcat(a[3], a[4], a[5]), ca.vertcat(a[4], a[5], a[6]))
    fad = ca.Function("ad", a, [tau, ca.jacobian(tau, a[0]), ca.jacobian(tau, a[1]), ca.jacobian(tau, a[2]), dt])
    ours = codegen.build_function({s.name: s for s in functions.table(si)}["pmpm_tau_d"], si).operations
    out["pmpm_tau_d (AD)"] = {"casadi_ad": codegen.operation_count(fad), "pipeline_full_function": ours}
    xm_spec = Exported("xm_primal", "", (Port("theta", 3),), (Port("x_m", 3),), primal_xm)
    f = codegen.build_function(xm_spec, si).function
    th = f.sx_in(0)
    xm = f(th)
    fad = ca.Function("ad", [th], [xm, ca.jacobian(xm, th)])
    ours = Exported("xm_jp", "", (Port("theta", 3),), (Port("x_m", 3), Port("J_p", 3, 3)), pipeline_xm_jp)
    out["kinematics_xm_Jp"] = {
        "casadi_ad": codegen.operation_count(fad),
        "pipeline": codegen.build_function(ours, si).operations,
    }
    return out


def generation_stages(config=None) -> dict:
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        g = generate(config, Path(tmp) / "gen")
        total = time.perf_counter() - t0
        t1 = time.perf_counter()
        build(Path(tmp) / "gen", Path(tmp) / "b", run_tests=False, progress=lambda m: None)
        compile_s = time.perf_counter() - t1
    st = {k: round(v, 3) for k, v in g.timings.items()}
    st["compile_host_cmake"] = round(compile_s, 2)
    st["generate_total"] = round(total, 3)
    return st
