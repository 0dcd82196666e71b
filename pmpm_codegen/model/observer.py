"""Output differential observer (the paper's Eq. 26), discretised for the sample time Ts.

Continuous form, per axis i: x_e1' = x_e2 + a1 (y - x_e1), x_e2' = x_e3 + a2 (y - x_e1),
x_e3' = a3 (y - x_e1), with all three poles at -w: a1 = 3w, a2 = 3w^2, a3 = w^3.

Discretisation (stated method): the observer's internal model, the chain of three integrators,
is discretised exactly, Phi = [[1, Ts, Ts^2/2], [0, 1, Ts], [0, 0, 1]], and the output injection
is placed so that the continuous poles map to z = exp(-w Ts) (triple). It is run as a *current*
estimator, so the sample y_k is used at once:
    predict   x- = Phi x_{k-1}
    correct   x_k = x- + L (y_k - x-_1)
with the error dynamics (I - L C) Phi having the characteristic polynomial (z - exp(-w Ts))^3.
Like Eq. 26, it reproduces a parabola without error in steady state.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from . import exact


def continuous_gains(w: float) -> tuple[float, float, float]:
    """a1, a2, a3 of Eq. 26 for a triple pole at -w."""
    return 3.0 * w, 3.0 * w**2, w**3


def discrete_gains(w: float, Ts: float) -> tuple[np.ndarray, np.ndarray]:
    """Phi (3x3) and the current-estimator gain L (3) for the triple pole exp(-w Ts).

    (I - L C) Phi = Phi - L (C Phi) is the observer form of the pair (Phi, C Phi); L follows from
    Ackermann's formula L = alpha(Phi) O^-1 e3, O = [C Phi; C Phi^2; C Phi^3], alpha(z) = (z - z0)^3.
    """
    Phi = [[1.0, Ts, Ts * Ts / 2.0], [0.0, 1.0, Ts], [0.0, 0.0, 1.0]]
    # in exact arithmetic (model.exact): L is a coefficient of the generated code
    P = exact.matrix(Phi)
    Cp = P[0, :]
    O = exact.MP.matrix(
        [[Cp[0, j] for j in range(3)], [(Cp * P)[0, j] for j in range(3)], [(Cp * P * P)[0, j] for j in range(3)]]
    )
    z0 = exact.MP.exp(-exact.mpf(w) * exact.mpf(Ts))
    A = P - z0 * exact.MP.eye(3)
    L = exact.to_list(A * A * A * exact.MP.lu_solve(O, exact.MP.matrix([0, 0, 1])))
    Phi, L = np.array(Phi), np.array(L)
    return Phi, L


def observer_update(xe: sp.Matrix, y: sp.Matrix, si: dict, L=None) -> sp.Matrix:
    """x_e,k from x_e,k-1 and y_k for the three axes; xe = (x^1[3], x^2[3], x^3[3]).

    ``L``: the gain (3 symbols, a runtime input: ``discrete_gains(w, Ts)[1]`` places the poles);
    default: the config's observer bandwidth, folded in.
    """
    Phi, L0 = discrete_gains(si["observer"]["bandwidth"], si["control"]["sample_time"])
    L = L0.tolist() if L is None else list(L)
    out = [None] * 9
    for i in range(3):
        xi = sp.Matrix([xe[i], xe[3 + i], xe[6 + i]])
        pred = sp.Matrix(Phi.tolist()) * xi
        innov = y[i] - pred[0]
        for r in range(3):
            out[3 * r + i] = pred[r] + L[r] * innov
    return sp.Matrix(out)
