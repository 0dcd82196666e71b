"""Reference trajectories with the derivatives the controller needs (up to third order).

The same formulas are implemented in C for the firmware (templates/src/pmpm_trajectory.c.j2); the tests
compare the two.
"""

from __future__ import annotations

import math

import numpy as np


def smoothstep7(s):
    """35 s^4 - 84 s^5 + 70 s^6 - 20 s^7 on [0, 1] and its first three derivatives in s (s a number
    or an array; held at 0 and 1 outside, where the formulas give exactly those values).

    Zero velocity, acceleration and jerk at both ends: the reference of Eq. 18 has a continuous third
    derivative, as tau_d's time derivative needs.
    """
    s = np.clip(s, 0.0, 1.0)
    s2, s3 = s * s, s * s * s
    f = s3 * s * (35 - 84 * s + 70 * s2 - 20 * s3)
    f1 = 140 * s3 * (1 - s) ** 3
    f2 = 420 * s2 * (1 - s) ** 2 * (1 - 2 * s)
    f3 = 840 * s * (1 - s) * (1 - 5 * s + 5 * s2)
    return f, f1, f2, f3


def smooth_step(t, start, goal, rise_time: float, t0: float = 0.0) -> np.ndarray:
    """(4, n) array: y_d, y_d', y_d'', y_d''' of a smooth step from ``start`` to ``goal``;
    (4, N, n) for an array of N times."""
    start, goal = np.asarray(start, float), np.asarray(goal, float)
    f, f1, f2, f3 = smoothstep7((np.asarray(t, float)[..., None] - t0) / rise_time)
    d = goal - start
    return np.array([start + d * f, d * f1 / rise_time, d * f2 / rise_time**2, d * f3 / rise_time**3])


def sinusoid(t, amplitude, period: float, phase=None) -> np.ndarray:
    """(4, n): y_d = A sin(w t + phase) and three derivatives; (4, N, n) for N times."""
    a = np.asarray(amplitude, float)
    ph = np.zeros_like(a) if phase is None else np.asarray(phase, float)
    w = 2 * math.pi / period
    x = w * np.asarray(t, float)[..., None] + ph
    s, c = np.sin(x), np.cos(x)
    return np.array([a * s, a * w * c, -a * w * w * s, -a * w**3 * c])


def multisine(t, amplitude, period: float, harmonics, phase) -> np.ndarray:
    """(4, n): sum_h A_hj sin(2 pi k_h t / period + phi_hj) and three derivatives; (4, N, n) for N times.

    ``amplitude`` and ``phase`` are (H, n) arrays (rad, rad), ``harmonics`` the H integers k_h: the
    signal repeats with ``period``, so a whole number of periods has a line spectrum.
    """
    a = np.asarray(amplitude, float)
    ph = np.asarray(phase, float)
    w = 2 * math.pi * np.asarray(harmonics, float) / period  # (H,)
    tt = np.asarray(t, float)
    x = w[:, None] * tt[..., None, None] + ph if tt.ndim else w[:, None] * tt + ph  # (..., H, n)
    s, c = np.sin(x), np.cos(x)
    wc = w[:, None]
    out = [(a * s).sum(-2), (a * wc * c).sum(-2), (-a * wc**2 * s).sum(-2), (-a * wc**3 * c).sum(-2)]
    return np.array(out)


def faded(y, t, fade: float) -> np.ndarray:
    """A reference y(t) ((4, n), or (4, N, n) for N times: y_d and three derivatives) times
    w(t) = smoothstep7(t / fade), with the product rule for the derivatives: it starts from rest."""
    f = np.array(smoothstep7(np.asarray(t, float) / fade))
    f = f / np.array([1.0, fade, fade**2, fade**3]).reshape((4,) + (1,) * (f.ndim - 1))
    f = f[..., None]  # over the channels
    return np.array(
        [
            f[0] * y[0],
            f[1] * y[0] + f[0] * y[1],
            f[2] * y[0] + 2 * f[1] * y[1] + f[0] * y[2],
            f[3] * y[0] + 3 * f[2] * y[1] + 3 * f[1] * y[2] + f[0] * y[3],
        ]
    )


def faded_multisine(t, amplitude, period: float, harmonics, phase, fade: float) -> np.ndarray:
    """multisine(...) faded in over ``fade`` (`faded`); the same as pmpm_traj_multisine in C."""
    return faded(multisine(t, amplitude, period, harmonics, phase), t, fade)
