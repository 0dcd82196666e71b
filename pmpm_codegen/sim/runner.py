"""The closed loop: generated C controller (ARC, DRC or PID) on the generated C plant.

Per controller sample (Ts = control.sample_time, one PWM carrier period):
  1. the sensors read the plant at t_k: angles quantised and noisy (yaw read as 0 when the rig does
     not measure it), pressures noisy and quantised by the ADC, the transducer dither added;
  2. ``pmpm_ctrl_step`` computes the duties from them and the reference at t_k;
  3. the plant advances over [t_k, t_k+1] with the duties computed at t_k-1 (one-sample
     computation delay), the PWM applied pulse by pulse (pmpm_plant_period).
Everything numeric runs in the generated C; Python only moves arrays and draws the sensor noise.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from ..bindings import Library
from .plant_config import PlantConfig
from .scenarios import Scenario

MODES = {"arc": 0, "drc": 1, "pid": 2}
PREROLL_S = 2.0


@dataclass
class Log:
    t: np.ndarray  # (N,)
    theta: np.ndarray  # (N, 3) true posture, rad
    yd: np.ndarray  # (N, n_q) reference, rad
    y: np.ndarray  # (N, 3) measured posture, rad
    p: np.ndarray  # (N, 3) true gauge pressures, Pa
    x_m: np.ndarray  # (N, 3) contractions, m
    duty: np.ndarray  # (N, 6) command computed at t_k
    status: np.ndarray  # (N,)
    beta_p: np.ndarray  # (N, 3 + n_q)
    beta_tau: np.ndarray  # (N, 9)
    switches: int
    wall_s: float
    sim_s: float


class Simulator:
    """The libraries (controller and plant) opened once; `run` may be called many times."""

    def __init__(self, gen_dir, build_dir, precision: str = "double"):
        self.ctrl_lib = Library.open(gen_dir, build_dir, precision)
        self.plant_lib = self.ctrl_lib if precision == "double" else Library.open(gen_dir, build_dir, "double")
        self.si = self.ctrl_lib.manifest["config"]

    def run(self, sc: Scenario, controller: str, plant: PlantConfig, seed: int | None = None, pid_gains=None) -> Log:
        si = self.si
        nq = si["derived"]["n_q"]
        Ts = si["control"]["sample_time"]
        ffi, lib = self.plant_lib.ffi, self.plant_lib.lib
        ctrl = self.ctrl_lib.controller()
        self.ctrl_lib.lib.pmpm_ctrl_set_mode(ctrl.state, MODES[controller])
        if pid_gains is not None:
            self.ctrl_lib.lib.pmpm_ctrl_set_pid_gains(ctrl.state, self.ctrl_lib.ffi.new("pmpm_real[5]", list(pid_gains)))
        sens = plant.sensors
        rng = np.random.default_rng(sens["seed"] if seed is None else seed)
        q_th = np.radians(sens["angle_resolution_deg"])
        n_th = np.radians(sens["angle_noise_deg"])
        q_p, n_p = sens["pressure_resolution"], sens["pressure_noise"]
        yaw_measured = sens["yaw_measured"]

        x = ffi.new("pmpm_real[]", 15)
        p0 = si["design"]["operating_point"]["pressure_gauge"]
        for i in range(3):
            x[6 + i] = p0[i]
        level = ffi.new("pmpm_real[6]")
        duty_applied = ffi.new("pmpm_real[6]")
        d_p = ffi.new("pmpm_real[3]")
        params = ffi.new("pmpm_real[]", list(plant.params()))
        pwm = ffi.new("pmpm_pwm_t *")
        pwm.period = Ts
        pwm.resolution = plant.valves["resolution"]
        pwm.min_pulse = plant.valves["min_pulse"]
        pwm.dt_max = plant.valves["dt_max"]

        n_pre = int(round(PREROLL_S / Ts))
        n = int(round(sc.duration / Ts)) + 1
        log = {k: [] for k in ("t", "theta", "yd", "y", "p", "duty", "status", "beta_p", "beta_tau")}
        switches = 0
        unpack = ffi.unpack
        t_wall = time.perf_counter()
        for k in range(-n_pre, n):
            t = k * Ts
            tr = max(t, 0.0)
            r = sc.reference(tr) if k >= 0 else sc.reference(0.0) * np.array([[1.0], [0.0], [0.0], [0.0]])
            theta = np.array(unpack(x, 3))
            pres = np.array(unpack(x + 6, 3))
            y = theta + rng.normal(0.0, n_th, 3)
            if k >= 0:
                y = y + sc.dither(t)
            if q_th > 0:
                y = np.round(y / q_th) * q_th
            if not yaw_measured:
                y[2] = 0.0
            pm = pres + rng.normal(0.0, n_p, 3)
            if q_p > 0:
                pm = np.round(pm / q_p) * q_p
            duty, status = ctrl.step(y, pm, r[0], r[1], r[2], r[3])
            if k >= 0:
                log["t"].append(t)
                log["theta"].append(theta)
                log["yd"].append(r[0][:nq])
                log["y"].append(y)
                log["p"].append(pres)
                log["duty"].append(duty)
                log["status"].append(status)
                log["beta_p"].append(ctrl.field("beta_p"))
                log["beta_tau"].append(ctrl.field("beta_tau"))
            dist = sc.disturbance(tr) if k >= 0 else np.zeros(3)
            for i in range(3):
                d_p[i] = dist[i]
            s = lib.pmpm_plant_period(x, level, duty_applied, d_p, params, pwm)
            if k >= 0:
                switches += s
            for i in range(6):
                duty_applied[i] = duty[i]
        wall = time.perf_counter() - t_wall
        arr = {k: np.array(v) for k, v in log.items()}
        xm = np.array([self.plant_lib.call("pmpm_kinematics", th)["x_m"] for th in arr["theta"][:: max(1, len(arr["t"]) // 400)]])
        return Log(
            t=arr["t"], theta=arr["theta"], yd=arr["yd"], y=arr["y"], p=arr["p"], x_m=xm, duty=arr["duty"],
            status=arr["status"], beta_p=arr["beta_p"], beta_tau=arr["beta_tau"], switches=switches,
            wall_s=wall, sim_s=sc.duration,
        )
