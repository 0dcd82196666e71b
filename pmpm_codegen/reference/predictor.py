"""The oracle's posture predictor: the angle one sample ahead from the measured pressures (Eq. 1, Eq. 2), written from
the equations (docs/design-notes.md, "The posture predicted from the measured pressures"), not from the C.

Eq. 1 on the task channels, I_c theta'' + c_s theta' + d = T F(theta, p): the acceleration of the platform is the
measured pressures' torque (the muscle forces of Eq. 2 at the measured pressures through the kinematics, ``x3`` of
the law) less the viscous torque and the disturbance. The disturbance's slow part is estimated as the torque
residual's baseline does it (a first-order low-pass, time constant tau_b, of x3 - c_s0 theta_dot^ - I_c0 theta_ddot^);
its fast part and the model errors are bounded by the torque band (d_p_max and the motion part E). Over two samples
the platform's second difference is

    theta_{k+1} - 2 theta_k + theta_{k-1} = integral of (Ts - |s|) theta''(t_k + s) ds over [-Ts, Ts],

the triangle's area Ts^2, so the reading y_{k+1} should lie within Ts^2 |I_c0^-1|_inf band + (rounding, noise) of
2 y_k - y_{k-1} + Ts^2 I_c0^-1 (x3 - c_s0 theta_dot^ - baseline).

The band's constants are recomputed here from the declared values (export/detection.py SENSOR, THRESHOLDS, MOTION),
in numpy: the readings' part 2 q + z sqrt(6) sigma (each of y_{k+1}, 2 y_k, y_{k-1} rounded to within half a count q,
the noise of the three readings independent), the torque band d_p + E with E the motion part (max of the saturated
line on the reference's summed acceleration and its own decay).
"""

from __future__ import annotations

import numpy as np

from ..export.detection import MOTION, SENSOR, THRESHOLDS


class PosturePredictor:
    """One sample at a time: ``step(y, x3, xe, yd_ddot, start)`` -> (parted, residual, band) of this sample."""

    def __init__(self, ref, si: dict):
        self.n_q = ref.n_q
        nq = self.n_q
        Ts = ref.Ts
        self.Ts = Ts
        I0 = ref.inertia(np.zeros(3))[:nq, :nq]
        self.I0 = I0
        self.I0_inv = np.linalg.inv(I0)
        self.c_s0 = np.asarray(ref.c_s_nominal, float)[:nq]
        self.beta = Ts / THRESHOLDS["tau_base_s"]
        self.d_p = float(max(si["design"]["d_p_max"]))
        # the motion part E of the torque band (detection.motion_band: one band, the reference's summed acceleration)
        J = ref.kinematics(np.zeros(3))["J_p"]
        v_theta = MOTION["friction_speed"] / np.max(np.abs(J[:, :nq]))
        d_f = max(0.0, max(abs(x) for x in si["bounds"]["task_disturbance"]) - self.d_p)
        self.M = self.d_p + d_f
        self.a_q = MOTION["quiet_acc"]
        self.a_f = 2.0 * v_theta / THRESHOLDS["tau_base_s"]
        q = np.radians(SENSOR["angle_resolution_deg"])
        sigma = np.radians(SENSOR["angle_noise_deg"])
        self.reading = 2.0 * q + SENSOR["noise_sigmas"] * np.sqrt(6.0) * sigma
        self.gain = Ts * Ts * np.max(np.sum(np.abs(self.I0_inv), axis=1))
        self.E = 0.0
        self.base = np.zeros(nq)
        self.pred = np.zeros(nq)
        self.y1 = np.zeros(nq)

    def band(self, torque_band: float) -> float:
        return self.gain * torque_band + self.reading

    def step(self, y, x3, xe, yd_ddot, start: bool):
        nq = self.n_q
        y = np.asarray(y, float)[:nq]
        x3 = np.asarray(x3, float)[:nq]
        w, a = np.asarray(xe, float)[3 : 3 + nq], np.asarray(xe, float)[6 : 6 + nq]
        acc = float(np.sum(np.abs(yd_ddot))) - self.a_q
        m = self.M if acc > self.a_f else self.M / self.a_f * acc
        self.E = max(m, (1.0 - self.beta) * self.E)
        e = x3 - self.c_s0 * w - self.I0 @ a
        self.base = e.copy() if start else self.base + self.beta * (e - self.base)
        band = self.band(self.d_p + self.E)
        resid = np.zeros(nq) if start else y - self.pred
        parted = bool(np.any(np.abs(resid) > band))
        accel = self.I0_inv @ (x3 - self.c_s0 * w - self.base)  # Eq. 1, the disturbance's slow part removed
        self.pred = (y if start else 2.0 * y - self.y1) + self.Ts**2 * accel
        self.y1 = y.copy()
        return parted, resid, band
