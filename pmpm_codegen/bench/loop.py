"""The simulator's speed: the closed loop in C against the Python loop, and the plant, the controller and the
loop alone, side by side in one library (pmpm_codegen/csrc/bench_plant.c)."""

from __future__ import annotations

import subprocess
import time
from pathlib import Path

import numpy as np

from ..bindings import Library
from ..build import host_cflags
from ..shared import MODES
from ..sim.plant_config import load_plant_config
from ..sim.runner import Simulator, inputs
from ..sim.scenarios import scenario
from .step import REPEATS


def sim_speed(gen: Path, build_dir: Path) -> dict:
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
    the CMake Release host build (-O3 -DNDEBUG and build.host_cflags), opened as a bindings.Library; the two
    replay functions are in its ``bench`` attribute."""
    gen, out_dir = Path(gen), Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    src = Path(__file__).resolve().parent.parent / "csrc" / "bench_plant.c"
    so = out_dir / "libpmpm_bench.so"
    cmd = ["cc", "-O3", "-DNDEBUG", *host_cflags("cc"), "-std=c99", "-fPIC", "-shared", "-DPMPM_USE_FLOAT=0"]
    cmd.append(f"-I{gen / 'include'}")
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
    sim = Simulator.from_library(lib)
    log = sim.run(rec["sc"], rec["law"], rec["plant"], seed=rec["seed"])
    return log, log.wall_s


def plant_speed(gen: Path, tmp: Path, repeats: int = REPEATS, scenario_name: str = "sine", law: str = "arc") -> dict:
    """Simulated seconds per wall second of the plant alone (pmpm_plant_period on the recorded duties of
    a closed-loop run), the controller alone (pmpm_ctrl_step on its recorded inputs) and the closed loop
    (pmpm_sim_run), side by side in one library (csrc/bench_plant.c), best of ``repeats`` each,
    interleaved. The simulated time counts every period run, the 2 s pre-roll included."""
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
