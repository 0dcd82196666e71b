"""The SymPy -> CasADi translator against independent evaluation paths of the same expressions.

- with CSE vs without CSE (both through the translator): 1e-12 relative;
- the translator vs a numpy walk of the SymPy definitions (NumPyPrinter) and vs sympy.lambdify of
  the fully expanded expressions: 1e-11 relative;
- fewer operations than lambdify into CasADi without CSE (the measured reason to have it).
"""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest
import sympy as sp

from pmpm_codegen.check import sampler
from pmpm_codegen.export import codegen, functions
from pmpm_codegen.export.functions import flat_colmajor
from pmpm_codegen.model.graph import numpy_function


@pytest.fixture(scope="module")
def table(si):
    return {spec.name: spec for spec in functions.table(si)}


def _inputs(spec, si, rng):
    gen = sampler(si, rng)
    return [gen[p.name]() for p in spec.inputs]


def _eval_sx(f, args):
    return np.concatenate([np.asarray(v).ravel(order="F") for v in f.call([ca.DM(a) for a in args])])


@pytest.mark.parametrize(
    "name", ["pmpm_kinematics", "pmpm_inertia", "pmpm_actuator", "pmpm_tau_d", "pmpm_adapt", "pmpm_arc_step"]
)
def test_cse_and_plain_translation_agree(name, table, si):
    spec = table[name]
    with_cse = codegen.build_function(spec, si, use_cse=True).function
    plain = codegen.build_function(spec, si, use_cse=False).function
    rng = np.random.default_rng(5)
    for _ in range(50):
        args = _inputs(spec, si, rng)
        a, b = _eval_sx(with_cse, args), _eval_sx(plain, args)
        assert np.max(np.abs(a - b)) <= 1e-12 * max(1.0, np.max(np.abs(b)))


@pytest.mark.parametrize("name", ["pmpm_kinematics", "pmpm_flow_gain", "pmpm_tau_d", "pmpm_arc_step"])
def test_translator_matches_a_numpy_walk_of_the_graph(name, table, si):
    spec = table[name]
    graph, inputs, outputs = spec.build(si)
    in_syms = [s for m in inputs for s in flat_colmajor(m)]
    out_exprs = [e for m in outputs for e in flat_colmajor(m)]
    walk = numpy_function(graph, in_syms, out_exprs)
    f = codegen.build_function(spec, si).function
    rng = np.random.default_rng(6)
    for _ in range(50):
        args = _inputs(spec, si, rng)
        flat_in = np.concatenate([np.asarray(a, float).ravel(order="F") for a in args])
        b = np.array([float(v) for v in walk(*flat_in)])
        a = _eval_sx(f, args)
        assert np.max(np.abs(a - b)) <= 1e-11 * max(1.0, np.max(np.abs(b)))


def _expanded(spec, si):
    graph, inputs, outputs = spec.build(si)
    out = [e for m in outputs for e in flat_colmajor(m)]
    defs = graph.closure(out)
    sub = {}
    for s, e in defs:
        sub[s] = e.xreplace(sub)
    return [s for m in inputs for s in flat_colmajor(m)], [sp.sympify(e).xreplace(sub) for e in out]


@pytest.mark.parametrize("name", ["pmpm_kinematics", "pmpm_inertia", "pmpm_muscle_force"])
def test_translator_matches_lambdify_and_uses_fewer_operations(name, table, si):
    spec = table[name]
    syms, exprs = _expanded(spec, si)
    f_np = sp.lambdify(syms, exprs, "numpy")
    built = codegen.build_function(spec, si)
    x = ca.SX.sym("x", len(syms))
    f_ca = ca.Function(
        "l",
        [x],
        [
            ca.vertcat(
                *sp.lambdify(syms, exprs, [{"Max": ca.fmax, "Min": ca.fmin}, ca])(*[x[i] for i in range(len(syms))])
            )
        ],
    )
    rng = np.random.default_rng(7)
    for _ in range(50):
        args = _inputs(spec, si, rng)
        flat_in = np.concatenate([np.asarray(a, float).ravel(order="F") for a in args])
        want = np.array(f_np(*flat_in), dtype=float).ravel()
        got = _eval_sx(built.function, args)
        assert np.max(np.abs(got - want)) <= 1e-11 * max(1.0, np.max(np.abs(want)))
    assert built.operations < codegen.operation_count(f_ca)
