"""A definition graph for structured SymPy derivations.

The model is built block by block: every block output (an entry of R, J_p, I_p, F_m, ...) is an
*intermediate symbol* defined by a small expression of inputs and earlier intermediates. Derivatives
are taken through the graph by the chain rule (forward mode): the tangent of an intermediate along a
seed (rates of the inputs) is itself a new intermediate, defined from the tangents of the symbols it
uses. Nothing is ever substituted into one big tree, so each definition stays small and the exported
expressions keep the structure of the paper's equations (measured: expanding the whole step into one
tree took minutes, see the issue). Deliberately no ``simplify``: CSE at export does the sharing.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field

import numpy as np
import sympy as sp

from .exact import MP


@dataclass
class Graph:
    """Ordered definitions ``symbol := expression`` with chain-rule tangents through them."""

    defs: dict[sp.Symbol, sp.Expr] = field(default_factory=dict)
    #: the input (non-intermediate) symbols each intermediate depends on, transitively
    deps: dict[sp.Symbol, frozenset] = field(default_factory=dict)
    _tangents: dict[tuple, sp.Expr] = field(default_factory=dict)
    #: intermediate -> rule(seed) giving its tangent directly (an identity cheaper than the chain rule)
    rules: dict[sp.Symbol, object] = field(default_factory=dict)
    _names: dict[str, int] = field(default_factory=dict)

    # -- definitions ---------------------------------------------------------------------------
    def _fresh(self, name: str) -> sp.Symbol:
        k = self._names.get(name, 0)
        self._names[name] = k + 1
        return sp.Symbol(name if k == 0 else f"{name}__{k}", real=True)

    def inputs_of(self, expr: sp.Expr) -> frozenset:
        out: set = set()
        for s in expr.free_symbols:
            out |= self.deps[s] if s in self.defs else {s}
        return frozenset(out)

    def define(self, name: str, expr) -> sp.Expr:
        """Name ``expr``; numbers and bare symbols are returned as they are (nothing to share)."""
        expr = sp.sympify(expr)
        if expr.is_Number or expr.is_Symbol:
            return expr
        s = self._fresh(name)
        self.defs[s] = expr
        self.deps[s] = self.inputs_of(expr)
        return s

    def define_matrix(self, name: str, m: sp.Matrix) -> sp.Matrix:
        rows, cols = m.shape
        if cols == 1:
            return sp.Matrix([self.define(f"{name}{i}", m[i, 0]) for i in range(rows)])
        return sp.Matrix(rows, cols, lambda i, j: self.define(f"{name}{i}{j}", m[i, j]))

    # -- derivatives ---------------------------------------------------------------------------
    def tangent(self, expr, seed: Mapping[sp.Symbol, sp.Expr], tag: str = "t") -> sp.Expr:
        """Directional derivative of ``expr`` along ``seed`` (input symbol -> rate).

        d expr = sum_v (d expr / d v) seed[v] over inputs v, plus sum_s (d expr / d s) d s over the
        intermediates s that expr uses, where d s is the (memoised) tangent of s's definition.
        """
        expr = sp.sympify(expr)
        key_seed = tuple(sorted(((str(k), k, v) for k, v in seed.items()), key=lambda t: t[0]))
        seed_vars = frozenset(seed)
        return self._tangent(expr, seed, key_seed, seed_vars, tag)

    def _tangent(self, expr, seed, key_seed, seed_vars, tag):
        total = sp.Integer(0)
        # sorted by name: the definition order (and so the generated code) must not depend on
        # the hash seed that orders Python sets
        for s in sorted(expr.free_symbols, key=lambda t: t.name):
            if s in self.defs:
                if not (self.deps[s] & seed_vars):
                    continue
                ds = self._tangent_of(s, seed, key_seed, seed_vars, tag)
            elif s in seed:
                ds = seed[s]
            else:
                continue
            if ds == 0:
                continue
            total += sp.diff(expr, s) * ds
        return total

    def _tangent_of(self, s, seed, key_seed, seed_vars, tag):
        # keyed by the seed entries s depends on: the tangent of J_p along theta' is the same whether
        # the seed also moves theta', beta or the reference (Eq. 5's J_p' and Eq. 18's tau_dc' share it)
        deps = self.deps[s]
        key = (s, tuple(t for t in key_seed if t[1] in deps))
        if key not in self._tangents:
            rule = self.rules.get(s)
            d = rule(seed) if rule is not None else self._tangent(self.defs[s], seed, key_seed, seed_vars, tag)
            self._tangents[key] = self.define(f"{tag}_{s.name}", d)
        return self._tangents[key]

    def diff(self, expr, var: sp.Symbol) -> sp.Expr:
        """Partial derivative of ``expr`` with respect to the input symbol ``var``."""
        return self.tangent(expr, {var: sp.Integer(1)}, tag=f"d{var.name}")

    def jacobian(self, exprs: sp.Matrix, variables: Iterable[sp.Symbol]) -> sp.Matrix:
        variables = list(variables)
        flat = list(exprs)
        return sp.Matrix(len(flat), len(variables), lambda i, j: self.diff(flat[i], variables[j]))

    # -- linear algebra on intermediates -------------------------------------------------------
    def _adjugate(self, name: str, m: sp.Matrix):
        """adj(m) and the named 1 / det(m) (det by the first row's cofactors)."""
        cof = m.adjugate()
        det = self.define(f"{name}_det", sum(m[0, j] * cof[j, 0] for j in range(m.shape[0])))
        return cof, self.define(f"{name}_rdet", 1 / det)

    def inverse(self, name: str, m: sp.Matrix) -> sp.Matrix:
        """Inverse of a small (2x2 or 3x3) matrix by adjugate / determinant, named entries."""
        n = m.shape[0]
        if n == 1:
            return sp.Matrix([[self.define(f"{name}00", 1 / m[0, 0])]])
        cof, inv_det = self._adjugate(name, m)
        return sp.Matrix(n, n, lambda i, j: self.define(f"{name}{i}{j}", cof[i, j] * inv_det))

    def solve(self, name: str, m: sp.Matrix, rhs: sp.Matrix) -> sp.Matrix:
        """m^-1 rhs for a small matrix: adj(m) rhs / det(m), named entries (Cramer's rule).

        The same vector as ``inverse(m) * rhs`` with the division applied once per entry of the
        result instead of once per entry of the inverse.
        """
        if m.shape[0] == 1:
            return sp.Matrix([self.define(f"{name}0", rhs[0] / m[0, 0])])
        return self.solve_adjugate(name, m, rhs)[0]

    def solve_adjugate(self, name: str, m: sp.Matrix, rhs: sp.Matrix):
        """``solve`` and the parts of m^-1 it used (n >= 2): (m^-1 rhs, adj(m), 1 / det(m)), so that a caller
        can read entries of m^-1 = adj(m) / det(m) (their signs, say) without a second inversion."""
        n = m.shape[0]
        cof, inv_det = self._adjugate(name, m)
        x = sp.Matrix(
            [self.define(f"{name}{i}", sum(cof[i, j] * rhs[j] for j in range(n)) * inv_det) for i in range(n)]
        )
        return x, cof, inv_det

    # -- export --------------------------------------------------------------------------------
    def closure(self, outputs: Iterable[sp.Expr]) -> list[tuple[sp.Symbol, sp.Expr]]:
        """The definitions the outputs need, in definition (hence dependency) order."""
        need: set = set()
        stack = [s for e in outputs for s in sp.sympify(e).free_symbols if s in self.defs]
        # (the result is in definition order, so the set order above does not matter)
        while stack:
            s = stack.pop()
            if s in need:
                continue
            need.add(s)
            stack.extend(t for t in self.defs[s].free_symbols if t in self.defs and t not in need)
        return [(s, e) for s, e in self.defs.items() if s in need]


def numpy_function(g: Graph, inputs: list[sp.Symbol], outputs: list[sp.Expr]):
    """A numpy function of the inputs computing the outputs by walking the definitions in order.

    Used at generation time for the workspace checks (vectorised over a grid). Each definition is
    printed once, so nothing is expanded.
    """
    from sympy.printing.numpy import NumPyPrinter

    printer = NumPyPrinter({"fully_qualified_modules": True, "allow_unknown_functions": False})
    return _compile(g, inputs, outputs, printer, {"numpy": np})


def mpmath_function(g: Graph, inputs: list[sp.Symbol], outputs: list[sp.Expr]):
    """The same walk evaluated in mpmath (model.exact's context): the design's point evaluations,
    whose results must not depend on the machine's vector kernels or libm."""
    from sympy.printing.pycode import MpmathPrinter

    printer = MpmathPrinter({"fully_qualified_modules": True, "allow_unknown_functions": False})
    return _compile(g, inputs, outputs, printer, {"mpmath": MP})


def _compile(g: Graph, inputs, outputs, printer, env: dict):
    names = {s: f"_v{i}" for i, s in enumerate(inputs)}
    lines = []
    for k, (s, _) in enumerate(g.closure(outputs)):
        names[s] = f"_d{k}"
    rename = {s: sp.Symbol(n) for s, n in names.items()}
    for s, e in g.closure(outputs):
        lines.append(f"    {names[s]} = {printer.doprint(e.xreplace(rename))}")
    outs = ", ".join(printer.doprint(sp.sympify(o).xreplace(rename)) for o in outputs)
    src = "def _f({}):\n{}\n    return ({},)\n".format(", ".join(names[s] for s in inputs), "\n".join(lines), outs)
    import functools

    env = dict(env, functools=functools)
    exec(compile(src, "<pmpm-graph>", "exec"), env)
    return env["_f"]


def sabs(x, smooth):
    """Smooth upper bound of |x|: sqrt(x^2 + s^2) >= |x|, differentiable everywhere."""
    return sp.sqrt(x**2 + smooth**2)


def vec(name: str, n: int) -> sp.Matrix:
    """A column of fresh input symbols name0 .. name{n-1}."""
    return sp.Matrix([sp.Symbol(f"{name}{i}", real=True) for i in range(n)])
