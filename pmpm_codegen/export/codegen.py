"""Build the exported functions as CasADi SX and write their C code.

Stages (timed separately): derive (SymPy model, block by block), translate (CSE + SymPy -> SX),
codegen (CasADi C). The C is post-processed so that one source serves float and double: every
floating literal is cast to ``pmpm_real`` and every libm call goes through a ``pmpm_`` macro that
maps to the float (``sinf``) or double (``sin``) function, chosen in ``pmpm_config.h``; ``fmin`` and
``fmax`` become plain comparisons; CasADi's null-pointer tests of the arguments and results go (the
wrappers always pass them all). Without this, CasADi's output promotes float code to double.
"""

from __future__ import annotations

import re
import time
from dataclasses import dataclass

import casadi as ca

from .functions import Exported, flat_colmajor
from .translate import translate_program

_NON_OPS = {ca.OP_INPUT, ca.OP_OUTPUT, ca.OP_CONST, ca.OP_PARAMETER}


def operation_count(f: ca.Function) -> int:
    """Arithmetic and math operations in an SX function (inputs, outputs, constants excluded)."""
    return sum(1 for k in range(f.n_instructions()) if f.instruction_id(k) not in _NON_OPS)


@dataclass
class Built:
    spec: Exported
    function: ca.Function
    operations: int
    derive_s: float
    translate_s: float  # CSE + translation
    definitions: int
    cse_s: float = 0.0


def build_function(spec: Exported, si: dict, use_cse: bool = True) -> Built:
    """Derive one table entry with SymPy and translate it to a dense CasADi SX function."""
    t0 = time.perf_counter()
    graph, inputs, outputs = spec.build(si)
    for port, m in zip(spec.inputs, inputs):
        if m.shape != port.shape:
            raise AssertionError(f"{spec.name}: input {port.name} is {m.shape}, table says {port.shape}")
    for port, m in zip(spec.outputs, outputs):
        if m.shape != port.shape:
            raise AssertionError(f"{spec.name}: output {port.name} is {m.shape}, table says {port.shape}")
    out_flat = [e for m in outputs for e in flat_colmajor(m)]
    defs = graph.closure(out_flat)
    t1 = time.perf_counter()
    sx_in = [ca.SX.sym(port.name, port.rows, port.cols) for port in spec.inputs]
    env = {}
    for m, x in zip(inputs, sx_in):
        for k, s in enumerate(flat_colmajor(m)):
            env[s] = x[k]
    timing: dict = {}
    sx_flat = translate_program(defs, out_flat, env, use_cse=use_cse, timing=timing)
    sx_out, k = [], 0
    for port in spec.outputs:
        sx_out.append(ca.densify(ca.reshape(ca.vertcat(*sx_flat[k : k + port.size]), port.rows, port.cols)))
        k += port.size
    if use_cse:
        # CasADi's own CSE on the SX graph: merges structurally equal subtrees that the SymPy pass
        # leaves apart (the same tangent built under two seeds, say): the same operations on the
        # same operands, so bit-identical results with fewer operations (measured: pmpm_arc_step
        # 1,946 -> 1,774)
        sx_out = ca.cse(sx_out)
    sx_out = register_order(sx_out)
    f = ca.Function(spec.name, sx_in, sx_out, [p.name for p in spec.inputs], [p.name for p in spec.outputs])
    t2 = time.perf_counter()
    return Built(spec, f, operation_count(f), t1 - t0, t2 - t1, len(defs), timing["cse_s"])


_COMMUTATIVE = (ca.OP_ADD, ca.OP_MUL)


def register_order(outputs: list) -> list:
    """The same SX graph with the operands of every sum and product ordered Sethi-Ullman style.

    CasADi writes the C in the depth-first order of the graph (operand 0 before operand 1). Evaluating
    first the operand that needs more registers keeps fewer values live at once; the operations and
    operands are the same (a + b = b + a and a b = b a exactly in IEEE 754), so are the results.
    Measured on pmpm_arc_step for the Cortex-M4F (-O2): 731 -> 550 spill loads and stores, a 496 ->
    424 B frame, 2,768 -> 2,576 instructions.
    """
    memo: dict = {}
    need: dict = {}

    def visit(e):
        h = e.element_hash()
        hit = memo.get(h)
        if hit is not None:
            return hit
        if e.is_symbolic() or e.is_constant():
            memo[h], need[h] = e, 1
            return e
        n = e.n_dep()
        deps = [visit(e.dep(i)) for i in range(n)]
        ns = [need[d.element_hash()] for d in deps]
        op = e.op()
        if n == 2:
            if op in _COMMUTATIVE and ns[1] > ns[0]:
                deps, ns = deps[::-1], ns[::-1]
            out = ca.SX.binary(op, deps[0], deps[1])
            k = ns[0] + 1 if ns[0] == ns[1] else max(ns)
        elif n == 1:
            out = ca.SX.unary(op, deps[0])
            k = ns[0]
        else:  # no other arity in these functions; keep the node as it is
            memo[h], need[h] = e, 1
            return e
        memo[h] = out
        need[out.element_hash()] = k
        return out

    import sys

    sys.setrecursionlimit(max(sys.getrecursionlimit(), 100000))
    return [ca.reshape(ca.vertcat(*[visit(o[k]) for k in range(o.numel())]), o.shape[0], o.shape[1]) for o in outputs]


_MATH = r"\b(sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|exp|log|sqrt|pow|fabs|floor|ceil|fmax|fmin|fmod|erf)\("
_LITERAL = re.compile(r"(?<![\w.])(\d+\.\d*(?:[eE][+-]?\d+)?|\d+[eE][+-]?\d+)(?![\w.])")


def portable_c(src: str) -> str:
    """Make CasADi's C precision-neutral and self-contained (see the module docstring)."""
    src = src.replace("#include <math.h>", '#include "pmpm_config.h"')
    # helper functions CasADi defines (casadi_sq, casadi_fmax, ...) become file-local
    src = re.sub(r"^casadi_real casadi_", "static casadi_real casadi_", src, flags=re.M)
    src = re.sub(_MATH, r"pmpm_\1(", src)
    # every caller (the pmpm_<name>_eval wrappers of pmpm_model.c) passes all arguments and results:
    # CasADi's tests for null pointers go (on the Cortex-M4F: 2 KiB of flash, ~90 instructions a step)
    src = re.sub(r"\barg\[(\d+)\]\? arg\[\1\]\[(\d+)\] : 0", r"arg[\1][\2]", src)
    src = re.sub(r"\bif \(res\[(\d+)\]!=0\) (res\[\1\])", r"\2", src)
    out_lines = []
    for line in src.split("\n"):
        stripped = line.lstrip()
        if stripped.startswith(("#", "/*", "*")):
            out_lines.append(line)
        else:
            out_lines.append(_LITERAL.sub(r"PMPM_R(\1)", line))
    return "\n".join(out_lines)


_TRIG = re.compile(r"^  (a\d+)=pmpm_(sin|cos)\((a\d+)\);$")
_ASSIGN = re.compile(r"^  (a\d+)=")


def fuse_sincos(src: str) -> str:
    """``s=pmpm_sin(x); ... c=pmpm_cos(x);`` (either order, x not assigned in between) becomes one
    ``PMPM_SINCOS(x, s, t)`` and ``c=t``: on the float build one argument check and one reduction for
    both (pmpm_sincosf), on the double build sin and cos as before (pmpm_config.h)."""
    lines = src.split("\n")
    used = set()
    n = 0
    for i, line in enumerate(lines):
        m = _TRIG.match(line)
        if m is None or i in used or m.group(1) == m.group(3):
            continue
        out, fn, x = m.groups()
        other = "cos" if fn == "sin" else "sin"
        for j in range(i + 1, len(lines)):
            mj = _TRIG.match(lines[j])
            if mj is not None and mj.group(2) == other and mj.group(3) == x and j not in used:
                t = f"pmpm_sc{n}"
                n += 1
                s_var, c_var = (out, t) if fn == "sin" else (t, out)
                lines[i] = f"  casadi_real {t}; PMPM_SINCOS({x}, {s_var}, {c_var});"
                lines[j] = f"  {mj.group(1)}={t};"
                used.update((i, j))
                break
            a = _ASSIGN.match(lines[j])
            if (a is not None and a.group(1) == x) or lines[j].startswith("}"):
                break
    return "\n".join(lines)


def generate_c(built: list[Built], name: str = "pmpm_model") -> tuple[str, str]:
    """One C file and header holding every function (one copy of CasADi's helpers)."""
    opts = {
        "with_header": True,
        "casadi_int": "int",
        "casadi_real": "pmpm_real",
        "prefix": "pmpm_model_",
        "verbose": False,
    }
    cg = ca.CodeGenerator(f"{name}.c", opts)
    for b in built:
        cg.add(b.function)
    return fuse_sincos(portable_c(cg.dump())), _header(cg, name)


_READ = re.compile(r"\barg\[(\d+)\]\[(\d+)\]")
_WRITE = re.compile(r"^\s*res\[(\d+)\]\[(\d+)\]=")


def in_place(src: str, built: list[Built]) -> dict[str, list[list[str]]]:
    """Per function, the results ``X_next`` that may share memory with their argument ``X``: in the generated
    C every entry of ``X`` is read before that entry of ``X_next`` is written (so the caller may pass one
    array for both, and need not copy the state afterwards)."""
    out = {}
    for b in built:
        m = re.search(
            rf"CASADI_SYMBOL_EXPORT int {b.spec.name}\(const casadi_real\*\* arg.*?\n  return (casadi_f\d+)\(",
            src,
            re.S,
        )
        body = src[src.index(f"static int {m.group(1)}(") :] if m else ""
        body = body[: body.find("\n}\n")]
        names_in = [p.name for p in b.spec.inputs]
        pairs = []
        for k, p in enumerate(b.spec.outputs):
            if not (p.name.endswith("_next") and p.name[:-5] in names_in) or not body:
                continue
            i = names_in.index(p.name[:-5])
            if b.spec.inputs[i].size != p.size:
                continue
            written, ok = set(), True
            for line in body.split("\n"):
                for a, e in _READ.findall(line):
                    if int(a) == i and int(e) in written:
                        ok = False
                w = _WRITE.match(line)
                if w and int(w.group(1)) == k:
                    written.add(int(w.group(2)))
            if ok:
                pairs.append([p.name, names_in[i]])
        out[b.spec.name] = pairs
    return out


def _header(cg: ca.CodeGenerator, name: str) -> str:
    import os
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        cwd = os.getcwd()
        try:
            os.chdir(tmp)
            cg.generate()
            with open(f"{name}.h") as fh:
                hdr = fh.read()
        finally:
            os.chdir(cwd)
    hdr = hdr.replace("#ifdef __cplusplus\nextern", '#include "pmpm_config.h"\n\n#ifdef __cplusplus\nextern', 1)
    return hdr
