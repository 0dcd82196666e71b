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
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from .trajectory import faded, faded_multisine, sinusoid, smooth_step

RAD = math.pi / 180.0


def no_disturbance(t: float) -> np.ndarray:
    """A scenario's default disturbance: none (the runner skips evaluating it per sample)."""
    return np.zeros(3)


def no_dither(t: float) -> np.ndarray:
    """A scenario's default transducer dither: none (the runner skips evaluating it per sample)."""
    return np.zeros(3)


@dataclass(frozen=True)
class Scenario:
    name: str
    duration: float
    reference: Callable[[float], np.ndarray]  # t -> (4, 2): y_d and three derivatives
    disturbance: Callable[[float], np.ndarray] = no_disturbance  # t -> d_p[3], N m
    dither: Callable[[float], np.ndarray] = no_dither  # t -> added to the angles, rad
    dither_window: tuple[float, float] | None = None
    description: str = ""
    #: the reference as a firmware program (pmpm_traj_t fields, times of this clock), when one exists
    program: dict | None = None


HOLD = np.array([3.0, -2.0]) * RAD
#: the paper's roll and pitch amplitudes, deg (the step's goal and the sine's amplitudes)
PAPER_AMPLITUDE_DEG = (6.0, -4.0)
STEP_GOAL = np.array(PAPER_AMPLITUDE_DEG) * RAD


def _hold(t: float) -> np.ndarray:
    return smooth_step(t, np.zeros(2), HOLD, 2.0, 0.5)


def _step_program(goal, rise_time: float, t0: float) -> dict:
    return {
        "kind": "smooth_step",
        "start": [0.0, 0.0],
        "goal": [float(g) for g in goal],
        "rise_time": rise_time,
        "t0": t0,
    }


HOLD_PROGRAM = _step_program(HOLD, 2.0, 0.5)


def scenario(name: str, period: float = 20.0) -> Scenario:
    if name == "step":
        return Scenario(
            "step",
            12.0,
            lambda t: smooth_step(t, np.zeros(2), STEP_GOAL, 5.0, 1.0),
            description="smooth step (0, 0) -> (6, -4) deg, rise time 5 s",
            program=_step_program(STEP_GOAL, 5.0, 1.0),
        )
    if name == "sine":
        amp = STEP_GOAL
        return Scenario(
            "sine",
            2 * period,
            lambda t: sinusoid(t, amp, period),
            description=f"sinusoid, amplitudes (6, -4) deg, period {period:g} s",
        )
    if name == "dither":
        t0, t1 = 6.0, 6.5

        def dither(t):
            if not t0 <= t < t1:
                return np.zeros(3)
            s = 1.0 if math.floor((t - t0) * 20.0) % 2 == 0 else -1.0  # 10 Hz square wave
            return np.array([1.5, -1.5, 0.0]) * RAD * s

        return Scenario(
            "dither",
            12.0,
            _hold,
            dither=dither,
            dither_window=(t0, t1),
            program=HOLD_PROGRAM,
            description="hold (3, -2) deg; +-1.5 deg 10 Hz transducer dither for 0.5 s at 6 s",
        )
    if name == "disturbance":
        return Scenario(
            "disturbance",
            12.0,
            _hold,
            program=HOLD_PROGRAM,
            disturbance=lambda t: np.array([1.0, -0.5, 0.0]) if t >= 5.0 else np.zeros(3),
            description="hold (3, -2) deg; torque step (1.0, -0.5, 0) N m at 5 s",
        )
    raise KeyError(name)


NAMES = ("step", "sine", "dither", "disturbance")

#: the envelope scenarios beside the paper's: fast motion the reference limits allow
FAST_NAMES = ("fast-step", "multisine", "chirp")
#: fast-step: at rest until FAST_STEP_START_S, a smooth step over its rise time (default FAST_STEP_RISE_S), then held
FAST_STEP_START_S = 1.0
FAST_STEP_RISE_S = 0.5
#: multisine: harmonics of BASE_HZ from 0.25 to 2 Hz, Schroeder phases (low crest factor), faded in over FADE_S
MULTISINE_BASE_HZ = 0.25
MULTISINE_HARMONICS = tuple(range(1, 9))
FADE_S = 0.5
#: the shortest fade-in of `sine_at`, s
SINE_FADE_MIN_S = 1.0
#: chirp: a linear sweep from CHIRP_HZ[0] to CHIRP_HZ[1] over CHIRP_S, faded in over FADE_S
CHIRP_HZ = (0.05, 2.0)
CHIRP_S = 20.0


def allowed_amplitude(si: dict, frequency_hz: float, amplitude_max_rad: float) -> float:
    """The largest amplitude of a pure sine at ``frequency_hz`` within amplitude_max and limits.reference_*_max,
    rad: min(A, rate / w, accel / w^2, jerk / w^3), w = 2 pi f."""
    lim = si["limits"]
    w = 2 * math.pi * frequency_hz
    return min(
        amplitude_max_rad,
        lim["reference_rate_max"] / w,
        lim["reference_accel_max"] / w**2,
        lim["reference_jerk_max"] / w**3,
    )


def _scale_to_limits(shape, duration: float, si: dict, amplitude_max: float) -> float:
    """The factor that brings a reference shape (t -> (4, N, n), largest |y| about 1) to amplitude_max or to
    the first of limits.reference_*_max it reaches, on a grid of a quarter sample: the envelope's largest."""
    dt = si["control"]["sample_time"] / 4.0
    t = np.arange(0.0, duration + dt / 2, dt)
    r = np.abs(np.asarray(shape(t)))
    lim = si["limits"]
    peaks = [r[n].max() for n in range(4)]
    bounds = [amplitude_max, lim["reference_rate_max"], lim["reference_accel_max"], lim["reference_jerk_max"]]
    return min(b / p for b, p in zip(bounds, peaks) if p > 0) * (1 - 1e-9)


def envelope_frequencies(si: dict) -> tuple[float, ...]:
    """The sweep's frequencies: envelope.sweep_points log-spaced over envelope.frequency_range_hz, Hz."""
    env = si["envelope"]
    lo, hi = env["frequency_range_hz"]
    return tuple(float(f) for f in np.geomspace(lo, hi, env["sweep_points"]))


def _direction(si: dict, amplitude_deg) -> np.ndarray:
    """Unit-peak direction of the axes' amplitudes (default envelope.amplitude_deg) and that peak, rad."""
    nq = si["derived"]["n_q"]
    amp = np.asarray(si["envelope"]["amplitude_deg"] if amplitude_deg is None else amplitude_deg, float)[:nq] * RAD
    peak = float(np.max(np.abs(amp)))
    return amp / peak, peak


def fast_scenario(name: str, si: dict, amplitude_deg=None, rise_time: float = FAST_STEP_RISE_S) -> Scenario:
    """The envelope's scenarios, each at the largest size within ``amplitude_deg`` (default (6, -4) deg)
    and limits.reference_*_max:

    - ``fast-step``: smooth step (0, 0) -> that goal with ``rise_time`` (0.5 s), 4 s in all;
    - ``multisine``: 0.25 - 2 Hz, eight harmonics of equal amplitude with Schroeder phases, faded in over
      0.5 s, two 4 s periods;
    - ``chirp``: a linear sweep 0.05 -> 2 Hz over 20 s at one amplitude, faded in over 0.5 s.
    """
    u, peak = _direction(si, amplitude_deg)
    nq = len(u)
    if name == "fast-step":
        t0 = FAST_STEP_START_S
        duration = t0 + rise_time + 2.5
        k = _scale_to_limits(lambda t: smooth_step(t, np.zeros(nq), u, rise_time, t0), duration, si, peak)
        goal = u * k
        return Scenario(
            "fast-step",
            duration,
            lambda t: smooth_step(t, np.zeros(nq), goal, rise_time, t0),
            description=f"smooth step (0, 0) -> ({', '.join(f'{math.degrees(g):.3g}' for g in goal)}) deg, "
            f"rise time {rise_time:g} s",
            program=_step_program(goal, rise_time, t0),
        )
    if name == "multisine":
        h = np.array(MULTISINE_HARMONICS, float)
        period = 1.0 / MULTISINE_BASE_HZ
        phase = np.outer(-math.pi * h * (h - 1) / len(h), np.ones(nq))  # Schroeder: a low crest factor
        unit = np.outer(np.ones(len(h)), u)

        def shape(t, a=1.0):
            return faded_multisine(t, unit * a, period, h, phase, FADE_S)

        k = _scale_to_limits(shape, 2 * period, si, peak)
        return Scenario(
            "multisine",
            2 * period,
            lambda t: shape(t, k),
            description=f"multisine 0.25 - 2 Hz, {len(h)} harmonics of {math.degrees(k):.3g} deg (Schroeder "
            f"phases), faded in over {FADE_S:g} s, {2 * period:g} s",
        )
    if name == "chirp":
        f0, f1 = CHIRP_HZ
        rate = (f1 - f0) / CHIRP_S

        def shape(t, a=1.0):
            t = np.asarray(t, float)
            ph = (2 * math.pi * (f0 * t + 0.5 * rate * t * t))[..., None]
            p1, p2 = (2 * math.pi * (f0 + rate * t))[..., None], 2 * math.pi * rate
            s, c, A = np.sin(ph), np.cos(ph), u * a
            y = np.array([A * s, A * c * p1, A * (-s * p1**2 + c * p2), A * (-c * p1**3 - 3 * s * p1 * p2)])
            return faded(y, t, FADE_S)

        k = _scale_to_limits(shape, CHIRP_S, si, peak)
        return Scenario(
            "chirp",
            CHIRP_S,
            lambda t: shape(t, k),
            description=f"linear chirp {f0:g} -> {f1:g} Hz over "
            f"{CHIRP_S:g} s, amplitude {math.degrees(k):.3g} deg, faded in over {FADE_S:g} s",
        )
    raise KeyError(name)


def sine_at(si: dict, frequency_hz: float, amplitude_deg=None, cycles: int = 2, name: str = "sine") -> Scenario:
    """A sine of ``frequency_hz``, faded in over one period or SINE_FADE_MIN_S if longer (a start from rest
    whose fade adds little to the rate, acceleration and jerk) and then ``cycles`` periods,
    at ``amplitude_deg`` or, by default, the largest amplitude in the paper's (6, -4) deg direction that
    limits.reference_*_max allow with the fade (the sweep's sines)."""
    u, peak = _direction(si, amplitude_deg)
    period = 1.0 / frequency_hz
    fade_s = max(period, SINE_FADE_MIN_S)
    duration = fade_s + cycles * period

    def shape(t, a=1.0):
        return faded(sinusoid(t, u * a, period), t, fade_s)

    k = _scale_to_limits(shape, duration, si, peak) if amplitude_deg is None else peak
    return Scenario(
        name,
        duration,
        lambda t: shape(t, k),
        description=f"sine {frequency_hz:g} Hz, amplitudes ({', '.join(f'{math.degrees(x):.3g}' for x in u * k)}) "
        f"deg, faded in over {fade_s:g} s",
    )


#: relative tolerance of envelope.amplitude_deg: 0.0006 deg at 6 deg, a tenth of the angle sensor's resolution (a
#: smoothing spline through a sine at the full amplitude overshoots it by less)
AMPLITUDE_TOL = 1e-4


def limit_violation(sc: Scenario, si: dict) -> str | None:
    """Where the scenario's reference leaves what the controller follows unclamped, as one phrase, or None.

    Checked at every sample of the run: each axis's y_d within control.workspace_deg and within
    envelope.amplitude_deg, and its rate, acceleration and jerk within limits.reference_*_max (beyond them
    the C controller clamps the reference and the run would report errors against a reference it was not
    given).
    """
    Ts = si["control"]["sample_time"]
    t = np.arange(int(round(sc.duration / Ts)) + 1) * Ts
    ref = np.asarray(sc.reference(t))  # (4, N, n_q)
    lim = si["limits"]
    ws = np.radians(np.array(si["control"]["workspace_deg"])[: ref.shape[2]])
    amp = np.radians(np.abs(np.array(si["envelope"]["amplitude_deg"], float)))[: ref.shape[2]]
    names = ("angle", "rate", "acceleration", "jerk")
    units = ("deg", "deg/s", "deg/s^2", "deg/s^3")
    bounds = [None, lim["reference_rate_max"], lim["reference_accel_max"], lim["reference_jerk_max"]]
    big = np.abs(ref[0]) > amp * (1 + AMPLITUDE_TOL)
    if big.any():
        k, j = np.argwhere(big)[0]
        return (
            f"the {('roll', 'pitch', 'yaw')[j]} reference reaches {math.degrees(ref[0][k, j]):.3g} deg at sample {k} "
            f"(t = {t[k]:.3f} s), beyond envelope.amplitude_deg = {math.degrees(amp[j]):.3g} deg"
        )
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
                return (
                    f"the {axis} reference reaches {math.degrees(x[k, j]):.3g} deg at sample {k} (t = {t[k]:.3f} s), "
                    "outside "
                    f"control.workspace_deg {si['control']['workspace_deg'][j]}"
                )
            key = ("reference_rate_max", "reference_accel_max", "reference_jerk_max")[order - 1]
            return (
                f"the {axis} reference's {names[order]} reaches {math.degrees(abs(x[k, j])):.4g} {units[order]} at "
                f"sample {k} (t = {t[k]:.3f} s), beyond limits.{key} = {math.degrees(bounds[order]):.4g} "
                f"{units[order]} (the "
                "controller would clamp it)"
            )
    return None


def shortest_sine_period(si: dict) -> float:
    """The shortest period of the ``sine`` scenario within limits.reference_*_max, s."""
    amp = max(abs(a) for a in PAPER_AMPLITUDE_DEG) * RAD
    lim = si["limits"]
    w = min(
        lim["reference_rate_max"] / amp,
        (lim["reference_accel_max"] / amp) ** 0.5,
        (lim["reference_jerk_max"] / amp) ** (1 / 3),
    )
    return 2 * math.pi / w


def check_reference(name: str, period: float, si: dict) -> None:
    """InputError when the scenario's reference would be clamped by the controller (a sine too fast for its
    amplitude): the run would be scored against a reference the rig was not given."""
    why = limit_violation(scenario(name, period), si)
    if why:
        hint = f"; at (6, -4) deg the shortest period is {shortest_sine_period(si):.3g} s" if name == "sine" else ""
        raise InputError(f"{name} --period {period:g}: {why}{hint}")


def envelope_trajectories(si: dict) -> tuple[str, ...]:
    """Names of the envelope's fault-free trajectories (``envelope_scenario``): the paper's step and sine, the
    sweep's sines (``sine@F``, F in Hz, at the largest amplitude the envelope allows), fast-step, multisine
    and chirp."""
    return ("step", "sine") + tuple(f"sine@{f:.4g}" for f in envelope_frequencies(si)) + FAST_NAMES


def envelope_scenario(name: str, si: dict, period: float = 20.0) -> Scenario:
    """One of ``envelope_trajectories`` (or a paper scenario of NAMES, with ``period`` for its sine)."""
    if name.startswith("sine@"):
        return sine_at(si, float(name[5:]), name=name)
    if name in FAST_NAMES:
        return fast_scenario(name, si)
    return scenario(name, period)
