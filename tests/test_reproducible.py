"""Same bytes on every machine: generation does not depend on numpy's BLAS, LAPACK or SIMD kernels.

The last bits of what those kernels return depend on the CPU (OpenBLAS picks its kernel by core type;
numpy its SIMD loops), so a design computed with them differs from one machine to the next. No test
may change the kernel (OPENBLAS_CORETYPE is set on some machines for correctness), so the property
is tested instead: every numpy/scipy function that can reach a BLAS/LAPACK or SIMD transcendental
kernel is wrapped to return its result moved by one ulp, and generation must still write exactly the
committed generated/ (and resolve the same design for the other shipped configs).
"""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np
import pytest

from pmpm_codegen import pipeline
from pmpm_codegen.export import detection
from tests.test_generate import GENERATED, ROOT, tree

_LINALG = (
    "solve",
    "inv",
    "pinv",
    "lstsq",
    "det",
    "slogdet",
    "eig",
    "eigh",
    "eigvals",
    "eigvalsh",
    "svd",
    "cond",
    "norm",
    "qr",
    "cholesky",
    "matrix_power",
    "multi_dot",
)
_NUMPY = (
    "dot",
    "matmul",
    "vdot",
    "inner",
    "outer",
    "einsum",
    "tensordot",
    "roots",
    "polyval",
    "convolve",
    "sum",
    "prod",
    "mean",
    "cumsum",
    "sin",
    "cos",
    "tan",
    "arcsin",
    "arccos",
    "arctan",
    "arctan2",
    "sinh",
    "cosh",
    "tanh",
    "exp",
    "expm1",
    "log",
    "log1p",
    "log10",
    "sqrt",
    "cbrt",
    "power",
    "hypot",
)
_SCIPY_LINALG = (
    "solve",
    "inv",
    "eig",
    "eigh",
    "eigvals",
    "eigvalsh",
    "svd",
    "norm",
    "expm",
    "lu_factor",
    "lu_solve",
    "solve_continuous_are",
    "solve_discrete_are",
)

_up = np.nextafter  # kept before patching


def _bump(x):
    """x moved one ulp towards +inf (floating arrays and scalars; anything else as it is)."""
    if isinstance(x, tuple):
        return type(x)(*map(_bump, x)) if hasattr(x, "_fields") else tuple(map(_bump, x))
    if isinstance(x, np.ndarray) and np.issubdtype(x.dtype, np.floating):
        return _up(x, np.inf)
    if isinstance(x, np.ndarray) and np.issubdtype(x.dtype, np.complexfloating):
        return _up(x.real, np.inf) + 1j * _up(x.imag, np.inf)
    if isinstance(x, (float, np.floating)):
        return type(x)(_up(x, np.inf))
    return x


def _perturbed(fn):
    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        return _bump(fn(*args, **kwargs))

    wrapper.perturbed = True
    return wrapper


@pytest.fixture
def kernels_off_by_one_ulp(monkeypatch):
    """Every listed kernel entry point returns its result moved by one ulp; yields how many are wrapped."""
    yield _perturb(monkeypatch)


def _perturb(monkeypatch) -> int:
    import scipy.linalg

    n = 0
    for mod, names in ((np.linalg, _LINALG), (np, _NUMPY), (scipy.linalg, _SCIPY_LINALG)):
        for name in names:
            if hasattr(mod, name):
                monkeypatch.setattr(mod, name, _perturbed(getattr(mod, name)))
                n += 1
    return n


def test_the_perturbation_reaches_what_it_wraps(kernels_off_by_one_ulp):
    """The wrappers are in place and move results (else the test below would prove nothing)."""
    assert kernels_off_by_one_ulp >= 50
    a = np.array([[2.0, 1.0], [1.0, 3.0]])
    assert np.linalg.solve(a, np.array([1.0, 2.0]))[0] == _up(0.2, np.inf)
    assert np.sqrt(np.array([4.0]))[0] == _up(2.0, np.inf)
    assert np.linalg.norm(np.array([3.0, 4.0])) == _up(5.0, np.inf)


def test_generation_is_byte_identical_with_the_kernels_perturbed(kernels_off_by_one_ulp, tmp_path):
    out = pipeline.generate(out=tmp_path / "g").out
    a, b = tree(GENERATED), tree(out)
    assert sorted(a) == sorted(b)
    drifted = [k for k in a if a[k] != b[k]]
    assert not drifted, f"generation depends on numpy's BLAS/LAPACK/SIMD kernels: {drifted} differ"


def _computed(path: Path) -> dict:
    res = pipeline.resolve(path)
    return {
        "design": res.si["design"],
        "design_pid": res.si["design_pid"],
        "checks": res.si["checks"],
        "detection": detection.context(res.si),
    }


def test_twisted_rpy_designs_the_same_with_the_kernels_perturbed(monkeypatch):
    path = ROOT / "configs" / "twisted_rpy.toml"
    plain = _computed(path)
    _perturb(monkeypatch)
    assert _computed(path) == plain


def _plain_types(x, where="design"):
    """Only Python floats, ints, strings, lists and dicts: a numpy scalar (np.float64 is a float
    subclass) would mean a numpy kernel computed the value."""
    if isinstance(x, dict):
        for k, v in x.items():
            _plain_types(v, f"{where}.{k}")
    elif isinstance(x, list):
        for i, v in enumerate(x):
            _plain_types(v, f"{where}[{i}]")
    else:
        assert type(x) in (float, int, str, bool), f"{where} is a {type(x).__name__}"


@pytest.mark.parametrize("name", ["default.toml", "twisted_rpy.toml"])
def test_design_values_are_plain_python_numbers(name):
    c = _computed(ROOT / "configs" / name)
    for key in ("design", "design_pid", "detection"):
        _plain_types(c[key], key)
