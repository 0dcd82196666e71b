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
from ..shared import MODES
from .plant_config import PlantConfig
from .scenarios import Scenario, no_disturbance, no_dither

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
    z: np.ndarray  # (N, n_q + 3): the controller's z2 and z3 (Eq. 9, 18), for V3 of Eq. 27
    switches: int
    wall_s: float
    sim_s: float
    aborted: bool = False  # stopped early: the error passed abort_deg
    p_meas: np.ndarray | None = None  # (N, 3) measured gauge pressures (what the controller read), Pa
    status_bits: dict | None = None  # name -> bit of the controller's status word (pmpm_controller.h)


def inputs(sc: Scenario, plant: PlantConfig, nq: int, Ts: float, seed: int | None = None):
    """Every sample's reference, sensor errors and disturbance of a run, up front, pre-roll first:
    (n_pre, ref (n, 4, n_q): y_d and three derivatives, sensor (n, 6): added to the angles (rad) and
    pressures (Pa) before quantising (offset + noise + dither), dist (n, 3): d_p in N m). The noise is
    drawn from ``seed`` (default: the plant's [sensors] seed), 3 angle then 3 pressure draws per sample.
    The simulator's loops, the FMU test and the processor-in-the-loop host all take them from here."""
    sens = plant.sensors
    rng = np.random.default_rng(sens["seed"] if seed is None else seed)
    n_pre = int(round(PREROLL_S / Ts))
    n = int(round(sc.duration / Ts)) + 1
    t_all = np.arange(-n_pre, n) * Ts
    r0 = sc.reference(0.0)
    ref = np.empty((n_pre + n, 4, nq))
    ref[:n_pre] = r0 * np.array([[1.0], [0.0], [0.0], [0.0]])
    many = np.asarray(sc.reference(t_all[n_pre:]))  # the trajectories take an array of times
    ref[n_pre:] = np.moveaxis(many, 1, 0) if many.shape == (4, n, nq) else [sc.reference(t) for t in t_all[n_pre:]]
    noise = rng.standard_normal((n_pre + n, 6))
    sensor = np.empty((n_pre + n, 6))
    off_th = np.radians(list(sens["angle_offset_deg"]) + [0.0])  # roll, pitch offsets; yaw none
    sensor[:, :3] = off_th + np.radians(sens["angle_noise_deg"]) * noise[:, :3]
    if sc.dither is not no_dither:  # (the defaults are zero: not evaluated sample by sample)
        sensor[n_pre:, :3] += [sc.dither(t) for t in t_all[n_pre:]]
    sensor[:, 3:] = np.array(sens["pressure_offset"], float) + sens["pressure_noise"] * noise[:, 3:]
    dist = np.zeros((n_pre + n, 3))
    if sc.disturbance is not no_disturbance:
        dist[n_pre:] = [sc.disturbance(t) for t in t_all[n_pre:]]
    return n_pre, ref, sensor, dist


class Simulator:
    """The libraries (controller and plant) opened once; `run` may be called many times."""

    def __init__(self, gen_dir, build_dir, precision: str = "double"):
        self.ctrl_lib = Library.open(gen_dir, build_dir, precision)
        self.plant_lib = self.ctrl_lib if precision == "double" else Library.open(gen_dir, build_dir, "double")
        self.si = self.ctrl_lib.manifest["config"]
        self._status_bits = None

    @classmethod
    def from_library(cls, lib: Library) -> Simulator:
        """A simulator on one already opened double library (controller and plant from it)."""
        if lib.precision != "double":
            raise ValueError("the plant runs in double precision")
        sim = cls.__new__(cls)
        sim.ctrl_lib = sim.plant_lib = lib
        sim.si = lib.manifest["config"]
        sim._status_bits = None
        return sim

    def run(
        self,
        sc: Scenario,
        controller: str,
        plant: PlantConfig,
        seed: int | None = None,
        pid_gains=None,
        design=None,
        abort_deg: float | None = None,
        step=None,
    ) -> Log:
        """Run one scenario; ``design``: a design vector for the ARC/DRC and the observer (default: the
        generated one); ``abort_deg``: stop once the true error passes it (a run the tuner rejects);
        ``step``: another controller in the same loop (the same sensors, reference, disturbance and
        plant), ``step(k, y, p_meas, ref_k) -> (duty[6], status)`` with ref_k = (yd, yd_dot, yd_ddot,
        yd_dddot) and k counting from the first pre-roll sample (processor in the loop: a board over the
        link); its estimates are not logged (zeros)."""
        si = self.si
        nq = si["derived"]["n_q"]
        Ts = si["control"]["sample_time"]
        ffi, lib = self.plant_lib.ffi, self.plant_lib.lib
        ctrl = self.ctrl_lib.controller()
        self.ctrl_lib.lib.pmpm_ctrl_set_mode(ctrl.state, MODES[controller])
        if pid_gains is not None:
            self.ctrl_lib.lib.pmpm_ctrl_set_pid_gains(
                ctrl.state, self.ctrl_lib.ffi.new("pmpm_real[5]", list(pid_gains))
            )
        if design is not None:
            ctrl.set_design(design)
        abort = np.inf if abort_deg is None else np.radians(abort_deg)
        sens = plant.sensors
        q_th = np.radians(sens["angle_resolution_deg"])
        q_p = sens["pressure_resolution"]
        yaw_measured = sens["yaw_measured"]
        x = ffi.new("pmpm_real[]", lib.PMPM_PLANT_NX)
        p0 = si["design"]["operating_point"]["pressure_gauge"]
        for i in range(3):
            x[6 + i] = p0[i]
        params = ffi.new("pmpm_real[]", list(plant.params()))
        pwm = ffi.new("pmpm_pwm_t *")
        pwm.period = Ts
        pwm.resolution = plant.valves["resolution"]
        pwm.min_pulse = plant.valves["min_pulse"]
        pwm.dt_max = plant.valves["dt_max"]

        n_pre, ref, sensor, dist = inputs(sc, plant, nq, Ts, seed)
        t_all = np.arange(-n_pre, len(ref) - n_pre) * Ts
        t_wall = time.perf_counter()
        if step is None and self.ctrl_lib is self.plant_lib and hasattr(lib, "pmpm_sim_run"):
            logs, switches, aborted = self._run_c(
                ctrl, x, params, pwm, ref, sensor, dist, n_pre, q_th, q_p, yaw_measured, abort
            )
        else:
            logs, switches, aborted = self._run_py(
                ctrl, x, params, pwm, ref, sensor, dist, n_pre, q_th, q_p, yaw_measured, abort, step
            )
        logs["t"] = t_all[n_pre:][: len(logs["duty"])]
        logs["yd"] = ref[n_pre:, 0, :][: len(logs["duty"])]
        wall = time.perf_counter() - t_wall
        arr = logs
        m = len(arr["t"])
        p_meas = arr["p"] + sensor[n_pre : n_pre + m, 3:]  # the controller's reading, as the loops compute it
        if q_p > 0:
            p_meas = np.round(p_meas / q_p) * q_p
        xm = self.plant_lib.map_output("pmpm_kinematics", "x_m", arr["theta"][:: max(1, len(arr["t"]) // 400)])
        return Log(
            t=arr["t"],
            theta=arr["theta"],
            yd=arr["yd"],
            y=arr["y"],
            p=arr["p"],
            p_meas=p_meas,
            x_m=xm,
            duty=arr["duty"],
            status=arr["status"],
            beta_p=arr["beta_p"],
            beta_tau=arr["beta_tau"],
            z=arr["z"],
            switches=switches,
            wall_s=wall,
            sim_s=sc.duration,
            aborted=aborted,
            status_bits=self.status_bits(),
        )

    def status_bits(self) -> dict:
        """name -> bit of every single-bit PMPM_STATUS_* of the generated controller header (read once)."""
        if self._status_bits is not None:
            return self._status_bits
        lib = self.ctrl_lib.lib
        out = {}
        for name in dir(lib):
            if name.startswith("PMPM_STATUS_"):
                v = getattr(lib, name)
                if isinstance(v, int) and v > 0 and v & (v - 1) == 0:
                    out[name[len("PMPM_STATUS_") :]] = v
        self._status_bits = dict(sorted(out.items(), key=lambda kv: kv[1]))
        return self._status_bits

    def _run_c(self, ctrl, x, params, pwm, ref, sensor, dist, n_pre, q_th, q_p, yaw_measured, abort):
        """The loop in C (pmpm_sim_run): the same sequence as _run_py."""
        ffi, lib = self.plant_lib.ffi, self.plant_lib.lib
        nq = self.si["derived"]["n_q"]
        m = len(ref) - n_pre
        out = {
            "theta": np.zeros((m, 3)),
            "p": np.zeros((m, 3)),
            "y": np.zeros((m, 3)),
            "duty": np.zeros((m, 6)),
            "status": np.zeros(m, np.uint32),
            "beta_p": np.zeros((m, 3 + nq)),
            "beta_tau": np.zeros((m, 9)),
            "z": np.zeros((m, nq + 3)),
        }
        keep = [
            np.ascontiguousarray(ref.reshape(len(ref), -1)),
            np.ascontiguousarray(sensor),
            np.ascontiguousarray(dist),
        ]
        run = ffi.new("pmpm_sim_run_t *")
        run.n, run.n_pre = len(ref), n_pre
        run.ref, run.sensor, run.d_p = (ffi.from_buffer("pmpm_real[]", a) for a in keep)
        run.q_theta, run.q_p, run.yaw_measured = q_th, q_p, int(bool(yaw_measured))
        run.abort = abort if np.isfinite(abort) else 0.0
        for k in ("theta", "p", "y", "duty", "beta_p", "beta_tau", "z"):
            setattr(run, k, ffi.from_buffer("pmpm_real[]", out[k]))
        run.status = ffi.from_buffer("uint32_t[]", out["status"])
        if lib.pmpm_sim_run(ctrl.state, x, params, pwm, run) != 0:
            raise RuntimeError("pmpm_sim_run refused the run description")
        k = run.logged
        logs = {name: a[:k] for name, a in out.items()}
        logs["status"] = logs["status"].astype(int)
        return logs, int(run.switches), bool(run.aborted)

    def _run_py(self, ctrl, x, params, pwm, ref, sensor, dist, n_pre, q_th, q_p, yaw_measured, abort, step=None):
        """The loop in Python (for a float controller on the double plant, or an external ``step``)."""
        ffi, lib = self.plant_lib.ffi, self.plant_lib.lib
        nq = self.si["derived"]["n_q"]
        level = ffi.new("pmpm_real[6]")
        duty_applied = ffi.new("pmpm_real[6]")
        d_p = ffi.new("pmpm_real[3]")
        log = {k: [] for k in ("theta", "y", "p", "duty", "status", "beta_p", "beta_tau", "z")}
        switches, aborted = 0, False
        unpack = ffi.unpack
        i_cut = getattr(lib, "PMPM_PLANT_SHUTOFF_CUT", None)  # the supply shut-off valve's command (config [shutoff])
        cut_bit = getattr(self.ctrl_lib.lib, "PMPM_STATUS_SUPPLY_CUT", 0)
        for k in range(len(ref)):
            r = ref[k]
            theta = np.array(unpack(x, 3))
            pres = np.array(unpack(x + 6, 3))
            y = theta + sensor[k, :3]
            if q_th > 0:
                y = np.round(y / q_th) * q_th
            if not yaw_measured:
                y[2] = 0.0
            pm = pres + sensor[k, 3:]
            if q_p > 0:
                pm = np.round(pm / q_p) * q_p
            if step is None:
                duty, status = ctrl.step(y, pm, r[0], r[1], r[2], r[3])
                est = (
                    ctrl.field("beta_p"),
                    ctrl.field("beta_tau"),
                    np.concatenate([ctrl.field("z2"), ctrl.field("z3")]),
                )
            else:
                duty, status = step(k, y, pm, r)
                est = (np.zeros(3 + nq), np.zeros(9), np.zeros(nq + 3))
            if k >= n_pre:
                for name, v in (
                    ("theta", theta),
                    ("y", y),
                    ("p", pres),
                    ("duty", duty),
                    ("status", status),
                    ("beta_p", est[0]),
                    ("beta_tau", est[1]),
                    ("z", est[2]),
                ):
                    log[name].append(v)
                if np.max(np.abs(theta[:nq] - r[0])) > abort:
                    aborted = True
                    break
            for i in range(3):
                d_p[i] = dist[k, i]
            s = lib.pmpm_plant_period(x, level, duty_applied, d_p, params, pwm)
            if i_cut is not None:  # this sample's shut-off command acts from the next period, as its duties do
                x[i_cut] = 1.0 if int(status) & cut_bit else 0.0
            if k >= n_pre:
                switches += s
            for i in range(6):
                duty_applied[i] = duty[i]
        return {k: np.array(v) for k, v in log.items()}, switches, aborted
