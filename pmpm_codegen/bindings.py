"""Python bindings (cffi, ABI mode) to the compiled controller libraries.

The C declarations are read from the generated headers themselves (``pmpm_model.h`` and
``pmpm_controller.h``), so the bindings cannot drift from the C: every function of the table of
exported functions (``manifest.json``) and the controller step are callable from numpy.

    lib = Library.open("generated", "build")            # double build
    out = lib.call("pmpm_kinematics", theta=[0.05, 0, 0])
    out["J_p"]                                           # (3, 3) numpy array
    ctrl = lib.controller(); duty, status = ctrl.step(theta, p, yd, yd_dot, yd_ddot, yd_dddot)
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import cffi
import numpy as np

from .manifest import Manifest

LIB_NAMES = {"double": "libpmpm_double.so", "float": "libpmpm_float.so"}


class BindingError(RuntimeError):
    """The generated code or its build is missing or inconsistent."""


def cdef_from_headers(gen_dir: Path, real: str) -> str:
    """The cffi declarations: the generated headers with the preprocessor lines removed."""
    out = [f"typedef {real} pmpm_real;"]
    for name in (
        "pmpm_model.h",
        "pmpm_controller.h",
        "pmpm_plant.h",
        "pmpm_trajectory.h",
        "pmpm_sim.h",
        "pmpm_params.h",
    ):
        if not (gen_dir / "include" / name).exists() and name in ("pmpm_sim.h", "pmpm_params.h"):
            continue  # generated before the C closed loop (the parameter block) existed
        text = (gen_dir / "include" / name).read_text()
        text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
        skip_brace = False
        for line in text.splitlines():
            s = line.strip()
            m = re.match(r"#define\s+(\w+)\s+(0x[0-9A-Fa-f]+|\d+)u?$", s)
            if m:
                out.append(f"#define {m.group(1)} {int(m.group(2), 0)}")
                continue
            if s.startswith("#"):
                skip_brace = s.startswith("#ifdef __cplusplus")
                continue
            if skip_brace and s in ('extern "C" {', "}"):
                continue
            out.append(line)
    return "\n".join(out)


@dataclass
class _Fn:
    name: str
    inputs: list
    outputs: list
    cfn: object
    bufs: list  # preallocated output buffers (numpy)


class Library:
    """One compiled precision of the generated code, opened through cffi."""

    def __init__(self, gen_dir: Path, lib_path: Path, precision: str):
        self.gen_dir = Path(gen_dir)
        self.precision = precision
        self.dtype = np.float64 if precision == "double" else np.float32
        mf = self.gen_dir / "manifest.json"
        if not mf.exists():
            raise BindingError(f"{mf} not found: run `pmpm-codegen generate` first")
        if not Path(lib_path).exists():
            raise BindingError(f"{lib_path} not found: run `pmpm-codegen build` first")
        m = Manifest.load(self.gen_dir)
        self.manifest = m.data
        self.ffi = cffi.FFI()
        self.ffi.cdef(cdef_from_headers(self.gen_dir, "double" if precision == "double" else "float"))
        self.lib = self.ffi.dlopen(str(lib_path))
        self.functions: dict[str, _Fn] = {}
        for f in m.functions:
            bufs = [np.zeros(p["size"], dtype=self.dtype) for p in f["outputs"]]
            self.functions[f["name"]] = _Fn(
                f["name"], f["inputs"], f["outputs"], getattr(self.lib, f["name"] + "_eval"), bufs
            )
        self.n_q = m.n_q

    @classmethod
    def open(cls, gen_dir="generated", build_dir="build", precision: str = "double") -> Library:
        if precision not in LIB_NAMES:
            raise BindingError(f"precision must be double or float, got {precision!r}")
        return cls(Path(gen_dir), Path(build_dir) / LIB_NAMES[precision], precision)

    def _ptr(self, a: np.ndarray):
        return self.ffi.from_buffer("pmpm_real[]", a)

    def call(self, name: str, *args, **kwargs) -> dict:
        """Evaluate one exported function; inputs by position or by port name (arrays or lists).

        Matrices are given and returned in natural (rows, cols) shape; the column-major layout of
        the C is handled here.
        """
        fn = self.functions[name]
        if args and kwargs:
            raise TypeError("give inputs either by position or by name")
        if kwargs:
            missing = [p["name"] for p in fn.inputs if p["name"] not in kwargs]
            if missing:
                raise TypeError(f"{name}: missing inputs {missing}")
            args = [kwargs[p["name"]] for p in fn.inputs]
        if len(args) != len(fn.inputs):
            raise TypeError(f"{name} takes {len(fn.inputs)} inputs, got {len(args)}")
        c_args = []
        keep = []
        for p, a in zip(fn.inputs, args):
            arr = np.asarray(a, dtype=self.dtype)
            if arr.size == 1 and p["size"] > 1:
                arr = np.full(p["size"], arr.item(), dtype=self.dtype)
            arr = np.ascontiguousarray(arr.reshape(p["rows"], p["cols"]).ravel(order="F"), dtype=self.dtype)
            keep.append(arr)
            c_args.append(self._ptr(arr))
        outs = [np.zeros(p["size"], dtype=self.dtype) for p in fn.outputs]
        rc = fn.cfn(*c_args, *[self._ptr(o) for o in outs])
        if rc != 0:
            raise RuntimeError(f"{name} returned {rc}")
        return {
            p["name"]: (o.reshape(p["cols"], p["rows"]).T if p["cols"] > 1 else o) for p, o in zip(fn.outputs, outs)
        }

    def map_output(self, name: str, output: str, rows) -> np.ndarray:
        """One vector output of a function of one vector input, evaluated at every row of ``rows``: the
        same values as ``call`` row by row, through buffers allocated once (no per-call conversions)."""
        fn = self.functions[name]
        if len(fn.inputs) != 1 or fn.inputs[0]["cols"] != 1:
            raise TypeError(f"{name}: map_output takes a function of one vector input")
        names = [p["name"] for p in fn.outputs]
        if output not in names:
            raise KeyError(f"{name} has no output {output!r} (outputs: {', '.join(names)})")
        k = names.index(output)
        if fn.outputs[k]["cols"] != 1:
            raise TypeError(f"{name}: output {output} is not a vector")
        size = fn.inputs[0]["size"]
        rows = np.asarray(rows, dtype=self.dtype).reshape(-1, size)
        arg = np.zeros(size, dtype=self.dtype)
        outs = [np.zeros(p["size"], dtype=self.dtype) for p in fn.outputs]
        ptrs = [self._ptr(arg)] + [self._ptr(o) for o in outs]
        res = np.empty((len(rows), fn.outputs[k]["size"]), dtype=self.dtype)
        for j, r in enumerate(rows):
            arg[:] = r
            rc = fn.cfn(*ptrs)
            if rc != 0:
                raise RuntimeError(f"{name} returned {rc}")
            res[j] = outs[k]
        return res

    def controller(self) -> Controller:
        return Controller(self)


class Controller:
    """The generated ``pmpm_ctrl_t`` with ``pmpm_ctrl_init`` / ``pmpm_ctrl_step``."""

    def __init__(self, lib: Library):
        self.L = lib
        ffi = lib.ffi
        self.state = ffi.new("pmpm_ctrl_t *")
        self.inp = ffi.new("pmpm_ctrl_input_t *")
        self.duty_c = ffi.new("pmpm_real[6]")
        lib.lib.pmpm_ctrl_init(self.state)

    def reset(self) -> None:
        self.L.lib.pmpm_ctrl_init(self.state)

    def step(self, theta, p, yd, yd_dot, yd_ddot, yd_dddot) -> tuple[np.ndarray, int]:
        """One sample; returns (duty[6] = u_in[3], u_out[3]; status bits)."""
        inp = self.inp
        for i in range(3):
            inp.theta[i] = theta[i]
            inp.p[i] = p[i]
        for j in range(self.L.n_q):
            inp.yd[j] = yd[j]
            inp.yd_dot[j] = yd_dot[j]
            inp.yd_ddot[j] = yd_ddot[j]
            inp.yd_dddot[j] = yd_dddot[j]
        status = self.L.lib.pmpm_ctrl_step(self.state, inp, self.duty_c)
        return np.array(self.L.ffi.unpack(self.duty_c, 6)), int(status)

    def set_design(self, design) -> None:
        """Load a design vector (layout pmpm_codegen.model.arc.DESIGN_FIELDS); ValueError if the C refuses it."""
        v = np.asarray(design, float).ravel()
        n = self.L.lib.PMPM_NDESIGN
        if v.size != n:
            raise ValueError(f"design vector has {v.size} values, the controller takes {n}")
        if self.L.lib.pmpm_ctrl_set_design(self.state, self.L.ffi.new("pmpm_real[]", v.tolist())) != 0:
            raise ValueError(
                "the controller refused the design vector (a value non-finite, negative, or a zero gain/eps)"
            )

    def apply_params(self, block: bytes) -> int:
        """pmpm_params_apply on this controller (the program checked, not kept): 0 or PMPM_STATUS_PARAMS_REJECTED."""
        ffi = self.L.ffi
        return int(
            self.L.lib.pmpm_params_apply(self.state, ffi.NULL, ffi.from_buffer("uint8_t[]", bytes(block)), len(block))
        )

    def field(self, name: str) -> np.ndarray:
        """A field of the controller state (xe, beta_p, beta_tau, q_prev, z1, z2, z3, tau_d, ...)."""
        v = getattr(self.state, name)
        try:
            return np.array(self.L.ffi.unpack(v, len(v)))
        except TypeError:
            return np.array(v)
