"""`pmpm-codegen bench`: speed against what a user would pick instead, every figure side by side.

One controller step = the observer update (Eq. 26) and the ARC law (Eq. 7-25) on the same inputs,
taken from a closed-loop run. Backends, all called from Python in the same loop:
  c_double, c_float ...... the generated C, pmpm_ctrl_step through cffi (ABI mode), preallocated
  numpy ................. the independent numpy reference step (ReferenceController.step)
  casadi_vm_dm .......... the same SX blocks evaluated by CasADi's virtual machine, DM inputs
  casadi_vm_numpy ....... the same, numpy inputs (what a user writes first)
  lambdify_cse .......... SymPy lambdify (numpy) of the same expressions with the definitions and
                          sympy.cse as its CSE (the strong variant)
  lambdify_no_cse ....... lambdify of the same definitions without sympy.cse (lambdify of the fully
                          expanded step, the plain variant, does not finish: the expansion alone ran
                          over 10 minutes; its operation counts are given per function below)
Each figure is the best of 5 repeats (this machine is shared); speedups are ratios from this run.
In a C loop (pmpm_codegen/csrc/bench_step.c, -O2 -fno-math-errno): the whole pmpm_ctrl_step (validation,
observer, law, projection, guards) against the bare CasADi functions of the observer and the law.
Operation counts: this pipeline against lambdify into CasADi without CSE and against CasADi's own
differentiation of tau_d and x_m. Generation time by stage; the simulator's real-time factor, and the
plant, the controller and the loop alone side by side (`plant_speed`, pmpm_codegen/csrc/bench_plant.c);
firmware instructions per step (when the Cortex-M toolchain and QEMU are installed).
"""

from __future__ import annotations

import json
import os
import platform
import subprocess
import time
from pathlib import Path

import numpy as np

from .manifest import Manifest
from .options import write_atomic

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
    from .reference import Reference, plant_rk4
    from .sim.trajectory import smooth_step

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

    from .bindings import Library
    from .export import codegen, functions
    from .export.functions import flat_colmajor
    from .reference import ReferenceController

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
    from .model.arc import design_layout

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
    src = Path(__file__).resolve().parent / "csrc" / "bench_step.c"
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


def operation_counts(si: dict, timeout_s: float = 60.0) -> dict:
    """Ops per function: this pipeline, lambdify into CasADi without CSE (where it expands), CasADi AD."""
    import casadi as ca
    import sympy as sp

    from .export import codegen, functions
    from .export.functions import flat_colmajor

    out = {}
    for spec in functions.table(si):
        built = codegen.build_function(spec, si)
        row = {"pipeline": built.operations, "lambdify_casadi_no_cse": None}
        g, ins, outs = spec.build(si)
        flat = [e for m in outs for e in flat_colmajor(m)]
        defs = g.closure(flat)
        if len(defs) <= 120:  # the expansion of the larger ones does not finish in minutes
            t0 = time.perf_counter()
            sub = {}
            for s, e in defs:
                sub[s] = e.xreplace(sub)
            expanded = [sp.sympify(e).xreplace(sub) for e in flat]
            syms = [s for m in ins for s in flat_colmajor(m)]
            x = ca.SX.sym("x", len(syms))
            try:
                f = sp.lambdify(syms, expanded, [{"Max": ca.fmax, "Min": ca.fmin}, ca])
                vals = f(*[x[i] for i in range(len(syms))])
                row["lambdify_casadi_no_cse"] = codegen.operation_count(ca.Function("l", [x], [ca.vertcat(*vals)]))
                row["lambdify_s"] = round(time.perf_counter() - t0, 3)
            except (RuntimeError, TypeError, NameError):  # Piecewise does not lambdify into CasADi
                pass
        out[spec.name] = row
    out.update(casadi_ad_counts(si))
    return out


def casadi_ad_counts(si: dict) -> dict:
    """The derivative blocks by CasADi's own AD of the translated primal, for comparison."""
    import casadi as ca

    from .export import codegen, functions
    from .export.functions import Exported, Port
    from .model import arc, kinematics
    from .model import platform as plat
    from .model.graph import Graph, vec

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

    from .build import build
    from .pipeline import generate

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


def sim_speed(gen: Path, build_dir: Path) -> dict:
    from .sim.plant_config import load_plant_config
    from .sim.runner import Simulator
    from .sim.scenarios import scenario

    sim = Simulator(gen, build_dir)
    plant = load_plant_config(si=sim.si)
    sc = scenario("sine", period=10.0)  # 20 s of simulated time
    walls = [sim.run(sc, "arc", plant).wall_s for _ in range(3)]
    # the same runs with the loop in Python (what a float controller uses): the C loop's gain
    lib = sim.plant_lib.lib
    sim.plant_lib.lib = _Without(lib, "pmpm_sim_run")
    try:
        py = [sim.run(sc, "arc", plant).wall_s for _ in range(3)]
    finally:
        sim.plant_lib.lib = lib
    return {
        "sim_s": sc.duration,
        "wall_s": round(min(walls), 3),
        "realtime_factor": round(sc.duration / min(walls), 1),
        "python_loop_wall_s": round(min(py), 3),
        "c_loop_speedup": round(min(py) / min(walls), 2),
    }


BENCH_CDEF = """
int64_t bench_plant_replay(pmpm_real x[19], const pmpm_real *duty, const pmpm_real *d_p, int32_t n,
                           const pmpm_real params[23], const pmpm_pwm_t *pwm);
uint32_t bench_ctrl_replay(pmpm_ctrl_t *ctrl, const pmpm_ctrl_input_t *in, int32_t n, pmpm_real *duty);
"""


def bench_library(gen: Path, out_dir: Path):
    """The generated sources and csrc/bench_plant.c in one shared library, compiled with the flags of
    the CMake Release build (-O3 -DNDEBUG), opened as a bindings.Library; the two replay functions are
    in its ``bench`` attribute."""
    from .bindings import Library

    gen, out_dir = Path(gen), Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    src = Path(__file__).resolve().parent / "csrc" / "bench_plant.c"
    so = out_dir / "libpmpm_bench.so"
    cmd = ["cc", "-O3", "-DNDEBUG", "-std=c99", "-fPIC", "-shared", "-DPMPM_USE_FLOAT=0", f"-I{gen / 'include'}"]
    cmd += [str(src), *map(str, sorted((gen / "src").glob("*.c"))), "-lm", "-o", str(so)]
    subprocess.run(cmd, check=True, capture_output=True)
    lib = Library(gen, so, "double")
    if lib.lib.PMPM_PLANT_NX != 19 or lib.lib.PMPM_PLANT_NP != 23:
        raise AssertionError("bench_plant.c's declarations assume 19 states and 23 parameters")
    lib.ffi.cdef(BENCH_CDEF)
    lib.bench = lib.ffi.dlopen(str(so))
    return lib


def record_loop(lib, sc, law: str, plant, seed=None) -> dict:
    """One closed loop on ``lib``, recorded for the replays: the Python loop of the runner (the same
    sequence as pmpm_sim_run) with every sample's controller inputs, the duties the plant applied in
    every period (the previous sample's), the disturbances and the run's inputs for pmpm_sim_run."""
    from .shared import MODES
    from .sim.runner import Simulator, inputs

    sim = Simulator.from_library(lib)
    ctrl = lib.controller()
    lib.lib.pmpm_ctrl_set_mode(ctrl.state, MODES[law])
    ins, duties = [], []

    def step(k, y, pm, r):
        ins.append((np.array(y, float), np.array(pm, float), [np.array(a, float) for a in r]))
        duty, status = ctrl.step(y, pm, *r)
        duties.append(duty)
        return duty, status

    log = sim.run(sc, law, plant, seed=seed, step=step)
    nq = sim.si["derived"]["n_q"]
    Ts = sim.si["control"]["sample_time"]
    _, _, _, dist = inputs(sc, plant, nq, Ts, seed)
    applied = np.zeros((len(duties), 6))
    applied[1:] = duties[:-1]
    return {
        "law": law,
        "plant": plant,
        "sc": sc,
        "seed": seed,
        "inputs": ins,
        "applied": applied,
        "dist": np.ascontiguousarray(dist[: len(duties)]),
        "n": len(duties),
        "sim_s": len(duties) * Ts,
        "theta_end": log.theta[-1],
    }


def _pwm_params(lib, plant, si):
    ffi = lib.ffi
    params = ffi.new("pmpm_real[]", list(plant.params()))
    pwm = ffi.new("pmpm_pwm_t *")
    pwm.period = si["control"]["sample_time"]
    pwm.resolution = plant.valves["resolution"]
    pwm.min_pulse = plant.valves["min_pulse"]
    pwm.dt_max = plant.valves["dt_max"]
    return params, pwm


def plant_replay(lib, rec: dict, x0=None):
    """pmpm_plant_period over the recorded periods from the runner's initial state: (x_end, switches, wall_s)."""
    si = lib.manifest["config"]
    ffi = lib.ffi
    x = ffi.new("pmpm_real[]", lib.lib.PMPM_PLANT_NX)
    if x0 is None:
        for i, v in enumerate(si["design"]["operating_point"]["pressure_gauge"]):
            x[6 + i] = v
    else:
        for i, v in enumerate(x0):
            x[i] = v
    params, pwm = _pwm_params(lib, rec["plant"], si)
    duty = np.ascontiguousarray(rec["applied"])
    cd = ffi.from_buffer("pmpm_real[]", duty)
    cp = ffi.from_buffer("pmpm_real[]", rec["dist"])
    t0 = time.perf_counter()
    sw = lib.bench.bench_plant_replay(x, cd, cp, rec["n"], params, pwm)
    wall = time.perf_counter() - t0
    return np.array(ffi.unpack(x, lib.lib.PMPM_PLANT_NX)), int(sw), wall


def ctrl_replay(lib, rec: dict):
    """pmpm_ctrl_step over the recorded inputs from a fresh controller of the recorded law: (duty, wall_s)."""
    from .shared import MODES

    ffi = lib.ffi
    nq = lib.n_q
    n = rec["n"]
    cin = ffi.new("pmpm_ctrl_input_t[]", n)
    for k, (y, pm, r) in enumerate(rec["inputs"]):
        c = cin[k]
        for i in range(3):
            c.theta[i], c.p[i] = y[i], pm[i]
        for j in range(nq):
            c.yd[j], c.yd_dot[j], c.yd_ddot[j], c.yd_dddot[j] = r[0][j], r[1][j], r[2][j], r[3][j]
    ctrl = lib.controller()
    lib.lib.pmpm_ctrl_set_mode(ctrl.state, MODES[rec["law"]])
    duty = np.zeros((n, 6))
    t0 = time.perf_counter()
    lib.bench.bench_ctrl_replay(ctrl.state, cin, n, ffi.from_buffer("pmpm_real[]", duty))
    wall = time.perf_counter() - t0
    return duty, wall


def loop_run(lib, rec: dict):
    """The closed loop of the recording in C (pmpm_sim_run through the runner): (Log, wall_s of the C loop)."""
    from .sim.runner import Simulator

    sim = Simulator.from_library(lib)
    log = sim.run(rec["sc"], rec["law"], rec["plant"], seed=rec["seed"])
    return log, log.wall_s


def plant_speed(gen: Path, tmp: Path, repeats: int = REPEATS, scenario_name: str = "sine", law: str = "arc") -> dict:
    """Simulated seconds per wall second of the plant alone (pmpm_plant_period on the recorded duties of
    a closed-loop run), the controller alone (pmpm_ctrl_step on its recorded inputs) and the closed loop
    (pmpm_sim_run), side by side in one library (csrc/bench_plant.c), best of ``repeats`` each,
    interleaved. The simulated time counts every period run, the 2 s pre-roll included."""
    from .sim.plant_config import load_plant_config
    from .sim.scenarios import scenario

    lib = bench_library(gen, tmp)
    plant = load_plant_config(si=lib.manifest["config"])
    sc = scenario(scenario_name, period=10.0) if scenario_name == "sine" else scenario(scenario_name)
    rec = record_loop(lib, sc, law, plant)
    walls = {"plant": [], "ctrl": [], "loop": []}
    duty = log = None
    for _ in range(repeats):  # interleaved, so that a busy spell of the machine hits all three alike
        _, _, w = plant_replay(lib, rec)
        walls["plant"].append(w)
        duty, w = ctrl_replay(lib, rec)
        walls["ctrl"].append(w)
        log, w = loop_run(lib, rec)
        walls["loop"].append(w)
    recorded = rec["applied"][1:]
    out = {
        "scenario": scenario_name,
        "law": law,
        "sim_s": round(rec["sim_s"], 3),
        "periods": rec["n"],
        # the replays reproduce the loop: the same duties, the same final posture
        "replay_matches_loop": bool(
            np.array_equal(duty[:-1], recorded) and np.allclose(log.theta[-1], rec["theta_end"])
        ),
    }
    for k, v in walls.items():
        out[f"{k}_wall_s"] = round(min(v), 5)
        out[f"{k}_realtime_factor"] = round(rec["sim_s"] / min(v), 1)
        out[f"{k}_us_per_period"] = round(1e6 * min(v) / rec["n"], 3)
    return out


class _Without:
    """A library proxy that hides one symbol (to time the fallback path)."""

    def __init__(self, lib, name):
        self._lib, self._name = lib, name

    def __getattr__(self, k):
        if k == self._name:
            raise AttributeError(k)
        return getattr(self._lib, k)


def campaign_scaling(gen: Path, build_dir: Path, budget: int = 20) -> dict:
    """Wall time of the same small `tune` campaign (same seed, same result) on 1 and on 2 Dask workers."""
    from .sim.campaign import TuneOptions, tune

    out = {}
    for w in (1, 2):
        opts = TuneOptions(law="arc", budget=budget, seed=3, workers=w, n_draws=1)
        r = tune(gen, build_dir, opts, progress=lambda m: None)
        out[f"workers_{w}"] = {"wall_s": r["wall_s"], "best_cost": r["best"]["cost"]}
    out["speedup_2_over_1"] = round(out["workers_1"]["wall_s"] / out["workers_2"]["wall_s"], 2)
    out["same_result"] = out["workers_1"]["best_cost"] == out["workers_2"]["best_cost"]
    out["evaluations"] = budget
    return out


def run_bench(
    gen="generated", build_dir="build", n: int = 20000, json_path=None, markdown=None, firmware=True, progress=print
) -> dict:
    import tempfile

    from .build import ensure_built

    gen, build_dir = Path(gen), Path(build_dir)
    ensure_built(gen, build_dir, progress)
    si = Manifest.load(gen).si
    progress("bench: one controller step through Python, per backend ...")
    step = step_backends(gen, build_dir, si, n)
    progress("bench: C loop ...")
    with tempfile.TemporaryDirectory() as tmp:
        loop = c_loop(gen, Path(tmp))
    progress("bench: operation counts ...")
    ops = operation_counts(si)
    progress("bench: generation stages ...")
    stages = generation_stages()
    progress("bench: simulator ...")
    sim = sim_speed(gen, build_dir)
    progress("bench: plant, controller and loop alone ...")
    with tempfile.TemporaryDirectory() as tmp:
        parts = plant_speed(gen, Path(tmp))
    progress("bench: campaign on 1 and 2 Dask workers ...")
    scaling = campaign_scaling(gen, build_dir)
    fw = None
    if firmware:
        from . import firmware as fwmod

        if not fwmod.missing_tools():
            progress("bench: firmware under QEMU ...")
            with tempfile.TemporaryDirectory() as tmp:
                r = fwmod.run_firmware(gen, Path(tmp) / "fw", build_dir, progress=lambda m: None)
            fw = {k: r[k] for k in ("instructions_per_step", "flash_bytes", "ram_bytes", "stack_bytes") if k in r}
    result = {
        "machine": {
            "cpu": platform.processor() or platform.machine(),
            "cores": os.cpu_count(),
            "python": platform.python_version(),
        },
        "step_us": {k: round(v, 3) for k, v in step.items()},
        "speedup_vs_numpy": round(step["numpy"] / step["c_double"], 1),
        "speedup_vs_casadi_vm": round(step["casadi_vm_dm"] / step["c_double"], 1),
        "speedup_vs_casadi_vm_numpy_inputs": round(step["casadi_vm_numpy"] / step["c_double"], 1),
        "speedup_vs_lambdify": round(step["lambdify_cse"] / step["c_double"], 1),
        "c_loop_ns": loop,
        "operations": ops,
        "generate_s": stages["generate_total"],
        "generation_stages_s": stages,
        "sim_realtime_factor": sim["realtime_factor"],
        "sim": sim,
        "plant_speed": parts,
        "campaign_scaling": scaling,
        "firmware": fw,
    }
    _print(result, progress)
    if json_path:
        write_atomic(json_path, json.dumps(result, indent=1) + "\n")
        progress(f"wrote {json_path}")
    if markdown:
        write_atomic(markdown, render_markdown(result))
        progress(f"wrote {markdown}")
    return result


def _print(r: dict, say) -> None:
    say("\none controller step from Python (best of 5), us:")
    for k, v in r["step_us"].items():
        say(f"  {k:18s} {v:10.2f}   ({v / r['step_us']['c_double']:.0f}x c_double)")
    for prec, v in r["c_loop_ns"].items():
        say(
            f"C loop ({prec}): pmpm_ctrl_step {v['ctrl_step_ns']:.0f} ns, bare observer+law {v['bare_law_ns']:.0f} "
            f"ns, ratio {v['ratio']:.2f}"
        )
    say(
        f"generate: {r['generate_s']:.2f} s; simulator: {r['sim']['sim_s']:g} s in {r['sim']['wall_s']:.2f} s"
        f" ({r['sim_realtime_factor']:.0f}x real time; the C loop {r['sim']['c_loop_speedup']:g}x the Python loop)"
    )
    ps = r.get("plant_speed")
    if ps:
        say(
            f"simulated s per wall s ({ps['scenario']}, {ps['law']}, {ps['sim_s']:g} s): plant alone"
            f" {ps['plant_realtime_factor']:g}x ({ps['plant_us_per_period']:.2f} us per period), controller alone"
            f" {ps['ctrl_realtime_factor']:g}x ({ps['ctrl_us_per_period']:.2f} us per step), loop"
            f" {ps['loop_realtime_factor']:g}x ({ps['loop_us_per_period']:.2f} us per period)"
        )
    cs = r["campaign_scaling"]
    say(
        f"campaign ({cs['evaluations']} evaluations): 1 worker {cs['workers_1']['wall_s']:.1f} s, 2 workers"
        f" {cs['workers_2']['wall_s']:.1f} s: {cs['speedup_2_over_1']:g}x, same result: {cs['same_result']}"
    )
    if r["firmware"]:
        f = r["firmware"]
        ips = f["instructions_per_step"]
        say(
            f"firmware: {ips['typical']} instructions per step typical, {ips['worst']} worst; flash "
            f"{f['flash_bytes']} B,"
            f" static RAM {f['ram_bytes']} B, stack {f['stack_bytes']} B"
        )


def render_markdown(r: dict) -> str:
    m = r["machine"]
    L = [
        "# Benchmarks\n",
        "Produced by `pmpm-codegen bench --json bench.json --markdown BENCHMARKS.md`; every figure below"
        " comes from one run on one machine, side by side, so the ratios are meaningful even when the machine is"
        f" shared and noisy. Machine: {m['cpu']}, {m['cores']} cores, Python {m['python']}.\n",
        "## One controller step, called from Python\n",
        "The observer update and the ARC law on the same closed-loop inputs; best of 5 repeats.\n",
        "| backend | us per step | x the generated C (double) |",
        "|---|---|---|",
    ]
    for k, v in r["step_us"].items():
        L.append(f"| {k} | {v:.2f} | {v / r['step_us']['c_double']:.1f} |")
    L += [
        "",
        f"Speedups of the generated C (double): {r['speedup_vs_numpy']:g}x the numpy reference,"
        f" {r['speedup_vs_casadi_vm']:g}x CasADi's VM with DM inputs ({r['speedup_vs_casadi_vm_numpy_inputs']:g}x "
        "with numpy"
        f" inputs), {r['speedup_vs_lambdify']:g}x SymPy lambdify with CSE. (Aims: 20x the VM, 200x lambdify.)",
        "",
    ]
    L += [
        "## In a C loop\n",
        "`pmpm_codegen/csrc/bench_step.c`, `-O2 -fno-math-errno`, the same recorded inputs:"
        " the whole `pmpm_ctrl_step` (validation, observer, law, projection, saturation, guards) against"
        " the bare CasADi functions of the observer and the law. (Aim: within 2x.)\n",
        "| precision | pmpm_ctrl_step (ns) | bare observer + law (ns) | ratio |",
        "|---|---|---|---|",
    ]
    for prec, v in r["c_loop_ns"].items():
        L.append(f"| {prec} | {v['ctrl_step_ns']:.0f} | {v['bare_law_ns']:.0f} | {v['ratio']:.2f} |")
    L += [
        "",
        "## Operations per exported function\n",
        "This pipeline (block-wise SymPy, chain rule through definitions, sympy.cse, memoised translation)"
        " against lambdify into CasADi of the expanded expressions without CSE (only where the expansion"
        " finishes; the rest do not in minutes) and CasADi's own AD of the translated primal.\n",
        "| function | pipeline | lambdify -> CasADi, no CSE | CasADi AD |",
        "|---|---|---|---|",
    ]
    for k, v in r["operations"].items():
        lam = v.get("lambdify_casadi_no_cse")
        L.append(
            f"| {k} | {v.get('pipeline', v.get('pipeline_full_function', ''))} | {lam if lam is not None else 'n/a'} "
            f"| {v.get('casadi_ad', '-')} |"
        )
    st = r["generation_stages_s"]
    L += [
        "",
        "`pmpm_tau_d (AD)` row: CasADi's AD of tau_d gives tau_d and its four partials (x1, x2, beta, t);"
        " the pipeline's function also outputs z2, sigma2 and phi2^T. `kinematics_xm_Jp`: x_m and J_p by AD.",
        "",
        "## Generation time by stage\n",
        "| stage | s |",
        "|---|---|",
    ]
    for k, v in st.items():
        L.append(f"| {k} | {v} |")
    L += [
        "",
        f"`generate` in all: {r['generate_s']:.2f} s (aim: under 10 s on this 2-core machine).",
        "",
        "## Simulator\n",
        f"20 s of simulated time (sine, ARC, the full plant with PWM) in {r['sim']['wall_s']:.2f} s of wall"
        f" time: {r['sim_realtime_factor']:g}x real time (best of 3), the loop in generated C (`pmpm_sim_run`);"
        f" the same runs with the loop in Python: {r['sim']['python_loop_wall_s']:.2f} s"
        f" ({r['sim']['c_loop_speedup']:g}x slower).",
        "",
    ]
    ps = r.get("plant_speed")
    if ps:
        L += [
            "Where the loop's time goes: simulated seconds per wall second of the plant alone (`pmpm_plant_period`"
            " replayed on the duties a closed loop applied), the controller alone (`pmpm_ctrl_step` replayed on"
            " that loop's inputs) and the loop (`pmpm_sim_run`), one library (`pmpm_codegen/csrc/bench_plant.c`,"
            f" the Release flags), best of 5, interleaved; {ps['scenario']}, {ps['law'].upper()},"
            f" {ps['sim_s']:g} s simulated (the 2 s pre-roll counted), {ps['periods']} periods; the replays"
            f" reproduce the loop: {ps['replay_matches_loop']}.\n",
            "| part | x real time | us per period |",
            "|---|---|---|",
            f"| plant alone | {ps['plant_realtime_factor']:g} | {ps['plant_us_per_period']:.2f} |",
            f"| controller alone | {ps['ctrl_realtime_factor']:g} | {ps['ctrl_us_per_period']:.2f} |",
            f"| closed loop | {ps['loop_realtime_factor']:g} | {ps['loop_us_per_period']:.2f} |",
            "",
        ]
    cs = r["campaign_scaling"]
    L += [
        "## Design campaign on Dask\n",
        f"`tune --controller arc --budget {cs['evaluations']} --draws 1 --seed 3` (each evaluation: one design on the"
        " 11-plant set x step, sine, dither) on a local Dask cluster of 1 and of 2 workers:\n",
        "| workers | wall (s) | best cost |",
        "|---|---|---|",
        f"| 1 | {cs['workers_1']['wall_s']:.1f} | {cs['workers_1']['best_cost']:.5f} |",
        f"| 2 | {cs['workers_2']['wall_s']:.1f} | {cs['workers_2']['best_cost']:.5f} |",
        "",
        f"2 workers: {cs['speedup_2_over_1']:g}x one (aim >= 1.8x); the same result: {cs['same_result']}.",
        "",
    ]
    if r["firmware"]:
        f = r["firmware"]
        ips = f["instructions_per_step"]
        L += [
            "## Firmware (Cortex-M4F under QEMU)\n",
            f"Instructions per `pmpm_ctrl_step`: {ips['typical']} typical,"
            f" {ips['worst']} worst (QEMU `-icount shift=0` with SysTick, cross-checked by block traces); flash"
            f" {f['flash_bytes']} B, static RAM {f['ram_bytes']} B, stack {f['stack_bytes']} B worst case"
            " (method: docs/user-guide/firmware.md).",
            "",
        ]
    return "\n".join(L) + "\n"
