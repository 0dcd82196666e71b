"""Generation-time arithmetic whose result does not depend on the machine.

Every number the generator writes into ``generated/`` (the design vector, the observer gain, the
detector's constants, the model's geometry constants) is computed here or with Python's own float
``+ - * /`` (IEEE 754, correctly rounded, no fused operations in CPython). Transcendental functions
and the small matrix work (solve, norms, dot products, quadratic roots) are
evaluated by mpmath, which is pure Python integer arithmetic, at 113 bits and rounded once to a
double. numpy's BLAS/LAPACK kernels and SIMD loops (which OpenBLAS and numpy pick by CPU, and which
give results that differ in their last bits) and the C library's libm (whose vectorised/FMA variants
are picked by CPU as well) are not used on this path; ``tests/test_reproducible.py`` perturbs them
by one ulp and requires the same bytes.
"""

from __future__ import annotations

import mpmath

#: a private context (SymPy uses the global mpmath.mp; its precision is left alone)
MP = mpmath.MPContext()
MP.prec = 113  # IEEE quadruple: a double's 53 bits plus a margin for the rounding of each step


def mpf(x):
    return MP.mpf(x)


def f(x) -> float:
    """One rounding to the nearest double."""
    return float(MP.mpf(x))


def sin(x) -> float:
    return f(MP.sin(x))


def cos(x) -> float:
    return f(MP.cos(x))


def exp(x) -> float:
    return f(MP.exp(x))


def sqrt(x) -> float:
    return f(MP.sqrt(x))


def power(x, y) -> float:
    return f(MP.power(MP.mpf(x), MP.mpf(y)))


def matrix(a) -> mpmath.matrix:
    return MP.matrix([[MP.mpf(v) for v in row] for row in a])


def to_list(m) -> list:
    """A mpmath matrix as nested lists of doubles (a column vector as a flat list)."""
    if m.cols == 1:
        return [f(m[i, 0]) for i in range(m.rows)]
    return [[f(m[i, j]) for j in range(m.cols)] for i in range(m.rows)]


def solve(a, b) -> list[float]:
    """a^-1 b for a small square ``a`` (nested lists) and vector ``b``, by LU with partial pivoting."""
    return to_list(MP.lu_solve(matrix(a), MP.matrix([MP.mpf(v) for v in b])))


def norm(v) -> float:
    """Euclidean norm of a vector."""
    return f(MP.sqrt(MP.fsum(MP.mpf(x) ** 2 for x in v)))


def columns(a) -> list[list]:
    return [[row[j] for row in a] for j in range(len(a[0]))]


def dot(u, v) -> float:
    return f(MP.fsum(MP.mpf(x) * MP.mpf(y) for x, y in zip(u, v)))


def quadratic_roots_real(b, c) -> list[float]:
    """Real parts of the roots of s^2 + b s + c, ascending."""
    b, c = MP.mpf(b), MP.mpf(c)
    disc = b * b - 4 * c
    if disc >= 0:
        r = MP.sqrt(disc)
        return sorted([f((-b - r) / 2), f((-b + r) / 2)])
    return [f(-b / 2)] * 2
