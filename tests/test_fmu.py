"""FMI 2.0 co-simulation FMUs (pmpm_codegen/fmu/): valid, the closed loop reproduces the simulator,
the controller and plant FMUs connected by hand reproduce the closed-loop FMU, refused design values.

Tolerance: the FMUs compile the same generated C as the simulator's library (double, no -ffast-math,
no FMA contraction on the host's baseline x86-64), fed the same reference, sensor errors and
disturbance in the same order of operations, so the runs are expected bit-identical; the asserts
allow 1e-9 rad on the angles, 1e-9 on the duties and 1e-3 Pa on the pressures (orders of magnitude
below the sensor resolution: 9.6e-5 rad, 244 Pa) and demand equal status words.
"""

from __future__ import annotations

import shutil
from ctypes import byref

import numpy as np
import pytest

from .conftest import GENERATED

pytestmark = pytest.mark.skipif(shutil.which("cc") is None, reason="no host C compiler (cc)")
fmpy = pytest.importorskip("fmpy")

TS = 0.005
ANGLE_TOL, DUTY_TOL, PRESSURE_TOL = 1e-9, 1e-9, 1e-3


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    from pmpm_codegen.fmu import KINDS, build_fmu

    out = tmp_path_factory.mktemp("fmu")
    return {k: build_fmu(k, out / f"{k}.fmu", GENERATED, progress=lambda m: None) for k in KINDS}


def simulator_inputs(sim, sc, plant):
    """The per-sample reference, sensor errors and disturbance Simulator.run uses (runner.inputs)."""
    from pmpm_codegen.sim.runner import inputs

    return inputs(sc, plant, sim.si["derived"]["n_q"], TS)


def input_table(ref, sensor, dist):
    """fmpy's input signal: one row per sample at t = k Ts (the inputs are discrete: held)."""
    nq = ref.shape[2]
    cols = [("time", np.arange(len(ref)) * TS)]
    for j, g in enumerate(("yd", "yd_dot", "yd_ddot", "yd_dddot")):
        cols += [(f"ref.{g}[{i + 1}]", ref[:, j, i]) for i in range(nq)]
    cols += [(f"sensor.theta_offset[{i + 1}]", sensor[:, i]) for i in range(3)]
    cols += [(f"sensor.p_offset[{i + 1}]", sensor[:, 3 + i]) for i in range(3)]
    cols += [(f"d_p[{i + 1}]", dist[:, i]) for i in range(3)]
    table = np.zeros(len(ref), dtype=[(name, np.float64) for name, _ in cols])
    for name, col in cols:
        table[name] = col
    return table


OUT = (
    [f"theta[{i}]" for i in (1, 2, 3)]
    + [f"p[{i}]" for i in (1, 2, 3)]
    + [f"duty[{i}]" for i in range(1, 7)]
    + ["status"]
)


def run_closed_loop_fmu(path, ref, sensor, dist, mode=0):
    """simulate_fmu of the closed loop over every sample; row k: the plant at t_k (theta, p) and the
    duties/status computed at t_(k-1)."""
    n = len(ref)
    res = fmpy.simulate_fmu(
        str(path),
        start_time=0.0,
        stop_time=n * TS,
        step_size=TS,
        output_interval=TS,
        start_values={"reference_source": 0, "mode": mode},
        input=input_table(ref, sensor, dist),
        output=OUT,
    )
    assert len(res) == n + 1 and np.allclose(res["time"], np.arange(n + 1) * TS)
    return res


def test_fmus_validate(fmus):
    from fmpy.validation import validate_fmu

    for kind, path in fmus.items():
        assert validate_fmu(str(path)) == [], kind
        md = fmpy.read_model_description(str(path))
        assert md.fmiVersion == "2.0" and md.coSimulation is not None
        names = {v.name: v for v in md.modelVariables}
        units = {u.name for u in md.unitDefinitions}
        assert {"rad", "Pa", "N.m", "s", "1"} <= units and all(
            v.unit is None or v.unit in units for v in names.values()
        )
        if kind != "plant":
            assert names["duty[1]"].causality == "output" and names["status"].type == "Integer"
            assert names["design.kc[1]"].causality == "parameter" and names["design.kc[1]"].unit == "1/s"
        if kind != "controller":
            assert names["theta[1]"].unit == "rad" and names["p[1]"].unit == "Pa" and names["d_p[1]"].unit == "N.m"
            assert names["plant.inertia_scale"].start == "1.15"  # configs/plant.toml


def test_closed_loop_fmu_reproduces_the_simulator(fmus, build_dir):
    """The default plant with its sensor noise: the noise the simulator draws fed as FMU inputs."""
    from pmpm_codegen.sim.plant_config import load_plant_config
    from pmpm_codegen.sim.runner import Simulator
    from pmpm_codegen.sim.scenarios import scenario

    sim = Simulator(GENERATED, build_dir)
    plant = load_plant_config(None, sim.si)
    sc = scenario("disturbance")  # the reference step, a torque step, the sensor noise and offsets
    log = sim.run(sc, "arc", plant)
    n_pre, ref, sensor, dist = simulator_inputs(sim, sc, plant)
    res = run_closed_loop_fmu(fmus["closed-loop"], ref, sensor, dist)
    m = len(log.t)
    theta = np.stack([res[f"theta[{i}]"] for i in (1, 2, 3)], 1)[n_pre : n_pre + m]
    p = np.stack([res[f"p[{i}]"] for i in (1, 2, 3)], 1)[n_pre : n_pre + m]
    duty = np.stack([res[f"duty[{i}]"] for i in range(1, 7)], 1)[n_pre + 1 : n_pre + 1 + m]
    status = res["status"][n_pre + 1 : n_pre + 1 + m]
    assert np.max(np.abs(log.theta)) > 0.04  # it moved
    assert np.max(np.abs(theta - log.theta)) <= ANGLE_TOL
    assert np.max(np.abs(duty - log.duty)) <= DUTY_TOL
    assert np.max(np.abs(p - log.p)) <= PRESSURE_TOL
    assert np.array_equal(status, log.status)


class _Slave:
    """An FMU2Slave by variable name (fmpy's low-level API), instantiated with a logger that keeps
    the messages."""

    def __init__(self, path, name):
        from fmpy import calloc, free
        from fmpy.fmi2 import (
            FMU2Slave,
            fmi2CallbackAllocateMemoryTYPE,
            fmi2CallbackFreeMemoryTYPE,
            fmi2CallbackFunctions,
            fmi2CallbackLoggerTYPE,
        )
        from fmpy.logging import addLoggerProxy

        self.md = fmpy.read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages = []
        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(lambda env, inst, status, cat, msg: self.messages.append(msg.decode()))
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(cb))
        self.cb = cb
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=fmpy.extract(str(path)),
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate(callbacks=cb)
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()

    def start(self):
        self.fmu.exitInitializationMode()
        return self

    def set(self, names, values):
        self.fmu.setReal([self.vr[n] for n in names], list(map(float, values)))

    def get(self, names):
        return np.array(self.fmu.getReal([self.vr[n] for n in names]))

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def test_controller_and_plant_fmus_by_hand_match_the_closed_loop_fmu(fmus, build_dir):
    """A Python master: per sample the plant's outputs at t_k, read by the sensor model (offset, then
    quantised as pmpm_sim.c), go into the controller; the plant gets the controller's output from
    before its step (duty of t_(k-1): the one-sample delay); both step by Ts."""
    from pmpm_codegen.sim.plant_config import load_plant_config
    from pmpm_codegen.sim.runner import Simulator
    from pmpm_codegen.sim.scenarios import scenario

    sim = Simulator(GENERATED, build_dir)
    plant_cfg = load_plant_config(None, sim.si)
    n_pre, ref, sensor, dist = simulator_inputs(sim, scenario("step"), plant_cfg)
    n = n_pre + 600  # the pre-roll and 3 s of the step
    ref, sensor, dist = ref[:n], sensor[:n], dist[:n]
    q_th, q_p = np.radians(plant_cfg.sensors["angle_resolution_deg"]), plant_cfg.sensors["pressure_resolution"]
    nq = ref.shape[2]
    ctrl, plant = _Slave(fmus["controller"], "ctrl").start(), _Slave(fmus["plant"], "plant").start()
    theta_n, p_n, duty_n = (
        [f"theta[{i}]" for i in (1, 2, 3)],
        [f"p[{i}]" for i in (1, 2, 3)],
        [f"duty[{i}]" for i in range(1, 7)],
    )
    ref_n = [f"{g}[{i + 1}]" for g in ("yd", "yd_dot", "yd_ddot", "yd_dddot") for i in range(nq)]
    rows = []
    for k in range(n):
        theta, p = plant.get(theta_n), plant.get(p_n)
        duty_prev = ctrl.get(duty_n)
        rows.append(np.concatenate([theta, p, duty_prev, [ctrl.fmu.getInteger([ctrl.vr["status"]])[0]]]))
        y = np.round((theta + sensor[k, :3]) / q_th) * q_th
        y[2] = 0.0  # the rig does not measure yaw
        pm = np.round((p + sensor[k, 3:]) / q_p) * q_p
        ctrl.set(theta_n + p_n + ref_n, np.concatenate([y, pm, ref[k].ravel()]))
        plant.set(duty_n + [f"d_p[{i}]" for i in (1, 2, 3)], np.concatenate([duty_prev, dist[k]]))
        ctrl.fmu.doStep(k * TS, TS)
        plant.fmu.doStep(k * TS, TS)
    ctrl.close()
    plant.close()
    by_hand = np.array(rows)
    res = run_closed_loop_fmu(fmus["closed-loop"], ref, sensor, dist)
    closed = np.stack([res[name] for name in OUT], 1)[:n]
    assert np.max(np.abs(by_hand[:, :3])) > 0.01
    assert np.max(np.abs(by_hand[:, :3] - closed[:, :3])) <= ANGLE_TOL
    assert np.max(np.abs(by_hand[:, 3:6] - closed[:, 3:6])) <= PRESSURE_TOL
    # by hand row k holds the duty the plant applies over [t_k, t_k+1] (computed at t_(k-1)); so does the closed loop's
    assert np.max(np.abs(by_hand[:, 6:12] - closed[:, 6:12])) <= DUTY_TOL
    assert np.array_equal(by_hand[:, 12], closed[:, 12])


def test_bad_design_value_is_refused_and_the_old_one_kept(fmus):
    from fmpy.fmi1 import FMICallException  # fmpy raises it for a status >= fmi2Error

    c = _Slave(fmus["controller"], "ctrl")
    kc = c.get(["design.kc[1]"])[0]
    with pytest.raises(FMICallException):
        c.set(["design.kc[1]"], [-1.0])
    assert c.get(["design.kc[1]"])[0] == kc
    assert any("design.kc[1]" in m and "refused" in m for m in c.messages), c.messages
    with pytest.raises(FMICallException):
        c.set(["design.pressure_filter[1]"], [1.5])
    c.set(["design.kc[1]"], [2 * kc])  # a valid value goes through
    assert c.get(["design.kc[1]"])[0] == 2 * kc
    c.start()
    with pytest.raises(FMICallException):  # a step that is not a whole number of samples
        c.fmu.doStep(0.0, 0.7 * TS)
    assert any("not a positive whole multiple" in m for m in c.messages)
    c.fmu.doStep(0.0, 2 * TS)
    assert np.all(np.isfinite(c.get([f"duty[{i}]" for i in range(1, 7)])))
    c.set(["theta[1]"], [float("nan")])  # an impossible reading: every valve closed, the status says why
    c.fmu.doStep(2 * TS, TS)
    assert np.all(c.get([f"duty[{i}]" for i in range(1, 7)]) == 0.0)
    assert c.fmu.getInteger([c.vr["status"]])[0] & 0x001  # PMPM_STATUS_THETA_INVALID
    c.close()


def test_mode_loads_the_laws_design(fmus):
    """mode = 2 (PID) loads the PID's generated design vector (its observer and pressure filter)."""
    from fmpy.fmi1 import FMICallException

    from pmpm_codegen.model import arc

    c = _Slave(fmus["controller"], "ctrl")
    si = __import__("json").loads((GENERATED / "manifest.json").read_text())["config"]
    nq = si["derived"]["n_q"]
    assert c.get(["design.pressure_filter[1]"])[0] == arc.design_vector(si["design"], nq)[-1]
    c.fmu.setInteger([c.vr["mode"]], [2])
    assert c.get(["design.pressure_filter[1]"])[0] == arc.design_vector(si["design_pid"], nq)[-1]
    c.start()
    with pytest.raises(FMICallException):  # fixed after initialisation
        c.fmu.setInteger([c.vr["mode"]], [0])
    c.close()


def test_fmu_errors(tmp_path, monkeypatch):
    """Bad kind: InputError; no generated folder, no cc, a compile failure: one-line UserError, and
    nothing left at --out (nor a partial file beside it)."""
    from pmpm_codegen.errors import InputError, UserError
    from pmpm_codegen.fmu import build_fmu

    out = tmp_path / "out"
    out.mkdir()
    with pytest.raises(InputError):
        build_fmu("nonsense", out / "x.fmu", GENERATED)
    with pytest.raises(UserError, match=r"manifest\.json not found"):
        build_fmu("plant", out / "x.fmu", tmp_path / "nowhere")
    broken = tmp_path / "gen"
    shutil.copytree(GENERATED, broken)
    (broken / "src" / "pmpm_plant.c").write_text("this is not C;\n")
    with pytest.raises(UserError, match=r"compiling pmpm_plant\.c for the plant FMU failed") as e:
        build_fmu("plant", out / "x.fmu", broken, progress=lambda m: None)
    assert "\n" not in str(e.value)
    with monkeypatch.context() as m:
        m.setattr(shutil, "which", lambda name: None)
        with pytest.raises(UserError, match="cc not found"):
            build_fmu("plant", out / "x.fmu", GENERATED)
    assert list(out.iterdir()) == []


def test_fmu_command(tmp_path, capsys):
    """add_parser registers `fmu` on a subparsers object; the command prints one line."""
    import argparse
    import re

    from pmpm_codegen.commands.fmu import add_parser

    ap = argparse.ArgumentParser(prog="pmpm-codegen")
    add_parser(ap.add_subparsers(dest="command", required=True))
    args = ap.parse_args(["fmu", "--what", "controller", "--out", str(tmp_path / "c.fmu"), "--gen", str(GENERATED)])
    assert args.fn(args) == 0
    line = capsys.readouterr().out.strip()
    assert "\n" not in line and str(tmp_path / "c.fmu") in line and re.search(r"\d+ variables\)$", line)
