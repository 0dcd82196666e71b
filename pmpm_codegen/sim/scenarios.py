"""The experiments of the paper's Sec. 4, plus a torque disturbance.

Angles are (roll, pitch); every scenario starts from rest at (0, 0) after a 2 s pre-roll in which the
controller holds the home posture (the rig settles before a test; the pre-roll is not scored).

- ``step``: smooth step from (0, 0) to (6, -4) deg with a 5 s rise time (the paper's Fig. 3),
  starting at t = 1 s, 12 s in all.
- ``sine``: roll 6 sin(2 pi t / P) deg, pitch -4 sin(2 pi t / P) deg (the step's amplitudes), period
  P = 20 s (the paper's Fig. 5) or ``--period``, two periods.
- ``dither``: hold (3, -2) deg (reached by a 2 s smooth step); from t = 6 s, for 0.5 s, the position
  transducer reads the posture plus a +-1.5 deg square dither at 10 Hz (the paper's Fig. 4), then
  recovers; 12 s.
- ``disturbance``: hold (3, -2) deg; a torque step d_p = (1.0, -0.5, 0) N m at t = 5 s; 12 s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from .trajectory import sinusoid, smooth_step

RAD = math.pi / 180.0


@dataclass(frozen=True)
class Scenario:
    name: str
    duration: float
    reference: Callable[[float], np.ndarray]  # t -> (4, 2): y_d and three derivatives
    disturbance: Callable[[float], np.ndarray] = field(default=lambda t: np.zeros(3))  # t -> d_p[3], N m
    dither: Callable[[float], np.ndarray] = field(default=lambda t: np.zeros(3))  # t -> added to the angles, rad
    dither_window: tuple[float, float] | None = None
    description: str = ""
    #: the reference as a firmware program (pmpm_traj_t fields, times of this clock), when one exists
    program: dict | None = None


HOLD = np.array([3.0, -2.0]) * RAD
STEP_GOAL = np.array([6.0, -4.0]) * RAD


def _hold(t: float) -> np.ndarray:
    return smooth_step(t, np.zeros(2), HOLD, 2.0, 0.5)


def _step_program(goal, rise_time: float, t0: float) -> dict:
    return {"kind": "smooth_step", "start": [0.0, 0.0], "goal": [float(g) for g in goal], "rise_time": rise_time, "t0": t0}


HOLD_PROGRAM = _step_program(HOLD, 2.0, 0.5)


def scenario(name: str, period: float = 20.0) -> Scenario:
    if name == "step":
        return Scenario("step", 12.0, lambda t: smooth_step(t, np.zeros(2), STEP_GOAL, 5.0, 1.0),
                        description="smooth step (0, 0) -> (6, -4) deg, rise time 5 s",
                        program=_step_program(STEP_GOAL, 5.0, 1.0))
    if name == "sine":
        amp = np.array([6.0, -4.0]) * RAD
        return Scenario("sine", 2 * period, lambda t: sinusoid(t, amp, period),
                        description=f"sinusoid, amplitudes (6, -4) deg, period {period:g} s")
    if name == "dither":
        t0, t1 = 6.0, 6.5

        def dither(t):
            if not t0 <= t < t1:
                return np.zeros(3)
            s = 1.0 if math.floor((t - t0) * 20.0) % 2 == 0 else -1.0  # 10 Hz square wave
            return np.array([1.5, -1.5, 0.0]) * RAD * s

        return Scenario("dither", 12.0, _hold, dither=dither, dither_window=(t0, t1), program=HOLD_PROGRAM,
                        description="hold (3, -2) deg; +-1.5 deg 10 Hz transducer dither for 0.5 s at 6 s")
    if name == "disturbance":
        return Scenario("disturbance", 12.0, _hold, program=HOLD_PROGRAM,
                        disturbance=lambda t: np.array([1.0, -0.5, 0.0]) if t >= 5.0 else np.zeros(3),
                        description="hold (3, -2) deg; torque step (1.0, -0.5, 0) N m at 5 s")
    raise KeyError(name)


NAMES = ("step", "sine", "dither", "disturbance")

def limit_violation(sc: Scenario, si: dict) -> str | None:
    """Where the scenario's reference leaves what the controller follows unclamped, as one phrase, or None.

    Checked at every sample of the run: each axis's y_d within control.workspace_deg and its rate,
    acceleration and jerk within limits.reference_*_max (beyond them the C controller clamps the
    reference and the run would report errors against a reference it was not given).
    """
    Ts = si["control"]["sample_time"]
    t = np.arange(int(round(sc.duration / Ts)) + 1) * Ts
    ref = np.asarray(sc.reference(t))  # (4, N, n_q)
    lim = si["limits"]
    ws = np.radians(np.array(si["control"]["workspace_deg"])[: ref.shape[2]])
    names = ("angle", "rate", "acceleration", "jerk")
    units = ("deg", "deg/s", "deg/s^2", "deg/s^3")
    bounds = [None, lim["reference_rate_max"], lim["reference_accel_max"], lim["reference_jerk_max"]]
    for order in range(4):
        x = ref[order]
        if order == 0:
            bad = (x < ws[:, 0]) | (x > ws[:, 1])
        else:
            bad = np.abs(x) > bounds[order] * (1 + 1e-12)
        if bad.any():
            k, j = np.argwhere(bad)[0]
            axis = ("roll", "pitch", "yaw")[j]
            if order == 0:
                return (f"the {axis} reference reaches {math.degrees(x[k, j]):.3g} deg at t = {t[k]:.3f} s, outside "
                        f"control.workspace_deg {si['control']['workspace_deg'][j]}")
            key = ("reference_rate_max", "reference_accel_max", "reference_jerk_max")[order - 1]
            return (f"the {axis} reference's {names[order]} reaches {math.degrees(abs(x[k, j])):.4g} {units[order]} at "
                    f"t = {t[k]:.3f} s, beyond limits.{key} = {math.degrees(bounds[order]):.4g} {units[order]} (the "
                    "controller would clamp it)")
    return None


def shortest_sine_period(si: dict) -> float:
    """The shortest period of the ``sine`` scenario within limits.reference_*_max, s."""
    amp = max(abs(a) for a in (6.0, -4.0)) * RAD
    lim = si["limits"]
    w = min(lim["reference_rate_max"] / amp, (lim["reference_accel_max"] / amp) ** 0.5, (lim["reference_jerk_max"] / amp) ** (1 / 3))
    return 2 * math.pi / w


def check_reference(name: str, period: float, si: dict) -> None:
    """InputError when the scenario's reference would be clamped by the controller (a sine too fast for its
    amplitude): the run would be scored against a reference the rig was not given."""
    from ..errors import InputError

    why = limit_violation(scenario(name, period), si)
    if why:
        hint = f"; at (6, -4) deg the shortest period is {shortest_sine_period(si):.3g} s" if name == "sine" else ""
        raise InputError(f"{name} --period {period:g}: {why}{hint}")
