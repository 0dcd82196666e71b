"""What every part of the oracle shares: the status bits (the oracle's own copy, on purpose: tests/test_shared.py
checks it against pmpm_codegen.shared), the complex-step size, the smooth |x| and complex-safe helpers."""

from __future__ import annotations

import numpy as np

STATUS = {
    "THETA_INVALID": 1,
    "PRESSURE_INVALID": 2,
    "REFERENCE_INVALID": 4,
    "PRESSURE_CLAMPED": 8,
    "REFERENCE_CLAMPED": 16,
    "NUMERIC": 32,
    "OBSERVER_RESET": 64,
    "DUTY_SATURATED": 128,
    "PARAM_AT_BOUND": 256,
}

CS_STEP = 1e-30  # complex-step size


def sabs(x, s):
    """Smooth absolute value ``sqrt(x^2 + s^2)`` (docs/model.md, "Units and conventions"); complex-safe."""
    return np.sqrt(x * x + s * s)


def _f(x):
    return np.asarray(x, dtype=float)


def _dtype(*xs):
    return np.result_type(float, *[np.asarray(x).dtype for x in xs])


def _solve_vec(A, b):
    """Solve ``A x = b`` for a (batched) vector ``b`` (shape (..., n)); complex-safe."""
    return np.linalg.solve(A, b[..., None])[..., 0]
