"""SymPy -> CasADi SX: a small memoised expression translator, run after ``sympy.cse``.

Measured on this project (see the issue): faster to convert, and fewer operations, than
``lambdify`` into the CasADi namespace. Every SymPy node is translated once (memo keyed by the
node), so shared subtrees become shared SX nodes.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Iterable

import casadi as ca
import sympy as sp

_UNARY = {
    sp.sin: ca.sin,
    sp.cos: ca.cos,
    sp.tan: ca.tan,
    sp.exp: ca.exp,
    sp.log: ca.log,
    sp.tanh: ca.tanh,
    sp.atan: ca.atan,
    sp.asin: ca.asin,
    sp.acos: ca.acos,
    sp.Abs: ca.fabs,
    sp.sign: ca.sign,
}


class Translator:
    """Translate SymPy expressions to SX given an environment symbol -> SX."""

    def __init__(self, env: dict, pending: dict | None = None):
        self.memo: dict = dict(env)
        #: symbol -> expression, translated on first use (definitions and CSE replacements)
        self.pending: dict = pending or {}

    def __call__(self, e):
        memo = self.memo
        hit = memo.get(e)
        if hit is not None:
            return hit
        out = self._node(e)
        memo[e] = out
        return out

    def _node(self, e):
        if e.is_Number:
            return ca.SX(float(e))
        if e is sp.true:
            return ca.SX(1.0)
        if e is sp.false:
            return ca.SX(0.0)
        if e.is_Symbol:
            if e in self.pending:
                return self(self.pending[e])
            raise KeyError(f"symbol {e} has no value (not an input or definition)")
        if e.is_Add:
            args = [self(a) for a in e.args]
            acc = args[0]
            for a in args[1:]:
                acc = acc + a
            return acc
        if e.is_Mul:
            return self._mul(e)
        if e.is_Pow:
            return self._pow(e.base, e.exp)
        f = e.func
        if f in _UNARY:
            return _UNARY[f](self(e.args[0]))
        if f is sp.Max or f is sp.Min:
            op = ca.fmax if f is sp.Max else ca.fmin
            args = [self(a) for a in e.args]
            acc = args[0]
            for a in args[1:]:
                acc = op(acc, a)
            return acc
        if f is sp.Piecewise:
            # evaluate from the last branch backwards: if c1 then e1 elif c2 then e2 ... else en
            (last_e, _last_c), *_ = reversed(e.args)
            acc = self(last_e)
            for expr_i, cond_i in reversed(e.args[:-1]):
                acc = ca.if_else(self(cond_i), self(expr_i), acc)
            return acc
        if isinstance(e, sp.And):
            acc = self(e.args[0])
            for a in e.args[1:]:
                acc = ca.logic_and(acc, self(a))
            return acc
        if isinstance(e, sp.Or):
            acc = self(e.args[0])
            for a in e.args[1:]:
                acc = ca.logic_or(acc, self(a))
            return acc
        if isinstance(e, sp.Not):
            return ca.logic_not(self(e.args[0]))
        if isinstance(e, sp.StrictGreaterThan):
            return self(e.lhs) > self(e.rhs)
        if isinstance(e, sp.GreaterThan):
            return self(e.lhs) >= self(e.rhs)
        if isinstance(e, sp.StrictLessThan):
            return self(e.lhs) < self(e.rhs)
        if isinstance(e, sp.LessThan):
            return self(e.lhs) <= self(e.rhs)
        raise NotImplementedError(f"no CasADi translation for {f.__name__}: {e}")

    def _mul(self, e):
        # x * y**-1 becomes a division, and -1 * x a negation, as CasADi would write them
        num, den = [], []
        sign = 1.0
        for a in e.args:
            if a.is_Number and a == -1:
                sign = -sign
            elif a.is_Pow and a.exp.is_Number and a.exp < 0:
                den.append(self._pow(a.base, -a.exp))
            else:
                num.append(self(a))
        acc = num[0] if num else ca.SX(1.0)
        for a in num[1:]:
            acc = acc * a
        for d in den:
            acc = acc / d
        return -acc if sign < 0 else acc

    def _pow(self, base, ex):
        b = self(base)
        if ex.is_Integer:
            n = int(ex)
            if n < 0:
                return 1 / self._pow(base, -ex)
            if n == 1:
                return b
            if n == 2:
                return b**2  # CasADi's sq
            if n == 3:
                return b**2 * b
            if n == 4:
                return (b**2) ** 2
            return b**n
        if ex.is_Rational and ex.q == 2:
            # half-integer powers by the square root (one VSQRT on the Cortex-M4F, no pow call):
            # b^(n/2) = b^((n-1)/2) sqrt(b), and 1 / that for n < 0
            n = int(ex.p)
            if n < 0:
                return 1 / self._pow(base, -ex)
            r = ca.sqrt(b)
            return r if n == 1 else self._pow(base, sp.Integer((n - 1) // 2)) * r
        return b ** float(ex)


def translate_program(
    definitions: Iterable[tuple[sp.Symbol, sp.Expr]],
    outputs: list[sp.Expr],
    env: dict,
    use_cse: bool = True,
    timing: dict | None = None,
) -> list:
    """Translate ``definitions`` and then ``outputs`` to SX, CSE first when asked.

    CSE may share a subexpression across definitions, so symbols are resolved on first use
    rather than in the order given.
    """
    sys.setrecursionlimit(max(sys.getrecursionlimit(), 20000))
    definitions = list(definitions)
    exprs = [e for _, e in definitions] + [sp.sympify(o) for o in outputs]
    t0 = time.perf_counter()
    if use_cse:
        repl, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("cse", real=True), order="none")
    else:
        repl, reduced = [], exprs
    t1 = time.perf_counter()
    nd = len(definitions)
    pending = dict(repl)
    pending.update({s: e for (s, _), e in zip(definitions, reduced[:nd])})
    tr = Translator(env, pending)
    out = [tr(e) for e in reduced[nd:]]
    if timing is not None:
        timing["cse_s"] = t1 - t0
        timing["translate_s"] = time.perf_counter() - t1
    return out
