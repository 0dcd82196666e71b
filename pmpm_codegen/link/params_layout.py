"""The runtime parameter block's layout, the one source for C and Python (issue 18 item 3).

``FIELDS`` lists the block's fields in wire order: name, wire type, shape (a product of the dimensions of
``DIMS``: ``()`` one value, ``("max_sines", "n_q")`` a ``[max_sines][n_q]`` array, row-major) and meaning. Every
field is little-endian and unpadded: a field's offset is the sum of the sizes before it. From the table:

- pmpm_codegen/link/params.py: the ``struct`` format, ``pack``'s field order, ``unpack``'s keys and ``size``;
- pmpm_codegen/export/render.py: ``PMPM_PARAMS_SIZE`` and, through ``c_fields``, the layout comment and the
  ``PMPM_PARAMS_OFF_<FIELD>`` byte offsets of pmpm_params.h (templates/include/pmpm_params.h.j2), which
  pmpm_params.c checks at compile time against the same shapes in the C's own macros (``DIMS``);
- pmpm_codegen/csrc/params_random.c reads the generated offsets.

The reals are IEEE-754 float32 (``pmpm_real`` on the wire); the program's fields are those of ``pmpm_traj_t``
(pmpm_trajectory.h), the design vector's layout ``arc.design_layout`` (PMPM_DESIGN_*).
"""

from __future__ import annotations

import math
import operator
from dataclasses import dataclass

from ..shared import MODES

VERSION = 1
#: sines a multisine reference program holds (PMPM_TRAJ_MAX_SINES)
MAX_SINES = 12
#: reference program kinds (PMPM_TRAJ_*)
KINDS = {"hold": 0, "smooth_step": 1, "sinusoid": 2, "multisine": 3}
#: the PID gains in the block's (and pmpm_ctrl_set_pid_gains') order (PMPM_NPID_GAINS of them)
PID_KEYS = ("kp", "ki", "kd", "integral_limit", "pressure_gain")

#: wire type -> (struct code, bytes)
TYPES = {"u8": ("B", 1), "u16": ("H", 2), "u32": ("I", 4), "f32": ("f", 4)}
#: a shape's dimension -> the C macro of its size (the C side of the compile-time layout check)
DIMS = {"n_q": "PMPM_NQ", "n_design": "PMPM_NDESIGN", "n_pid": "PMPM_NPID_GAINS", "max_sines": "PMPM_TRAJ_MAX_SINES"}


@dataclass(frozen=True)
class Field:
    """One field of the block: ``name`` is unpack's key and the C's ``PMPM_PARAMS_OFF_<NAME>``."""

    name: str
    type: str
    shape: tuple[str, ...]
    meaning: str
    program: bool = False  # a field of the reference program (pmpm_traj_t), unpack's "program" dict


def _named(table: dict) -> str:
    return ", ".join(f"{k} {v}" for k, v in table.items())


FIELDS: tuple[Field, ...] = (
    Field("version", "u8", (), "layout version (PMPM_PARAMS_VERSION)"),
    Field("n_q", "u8", (), "actuated axes (PMPM_NQ)"),
    Field("length", "u16", (), "bytes of the whole block, CRC included (PMPM_PARAMS_SIZE)"),
    Field("mode", "u32", (), f"control law (PMPM_MODE_*: {_named(MODES)})"),
    Field("design", "f32", ("n_design",), "design vector (layout PMPM_DESIGN_*)"),
    Field("pid_gains", "f32", ("n_pid",), "PID gains: " + ", ".join(k.replace("_", " ") for k in PID_KEYS)),
    Field("kind", "u32", (), f"program kind (PMPM_TRAJ_*: {_named(KINDS)})", True),
    Field("start", "f32", ("n_q",), "rad: the posture held, the step's first, the sines' centre", True),
    Field("goal", "f32", ("n_q",), "rad: the step's last posture", True),
    Field("rise_time", "f32", (), "s, > 0: the step's rise time", True),
    Field("t0", "f32", (), "s: the step's start", True),
    Field("amplitude", "f32", ("n_q",), "rad: the sinusoid's amplitude", True),
    Field("period", "f32", (), "s, > 0: the sinusoid's and the multisine's period", True),
    Field("phase", "f32", ("n_q",), "rad: the sinusoid's phase", True),
    Field("fade", "f32", (), "s, > 0: the multisine's fade-in time", True),
    Field("n_sines", "u32", (), "the multisine's sines, <= PMPM_TRAJ_MAX_SINES", True),
    Field("harmonic", "f32", ("max_sines",), "the multisine's harmonics: integer multiples of 1/period", True),
    Field("sine_amplitude", "f32", ("max_sines", "n_q"), "rad: the multisine's amplitudes", True),
    Field("sine_phase", "f32", ("max_sines", "n_q"), "rad: the multisine's phases", True),
    Field("crc", "u16", (), "CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF; the link's) of the bytes before it"),
)
#: the fields the CRC covers (all but the last)
BODY = FIELDS[:-1]


def dims(nq: int, n_design: int, max_sines: int = MAX_SINES) -> dict[str, int]:
    """The sizes of ``DIMS`` for a block of nq axes and a design vector of n_design entries."""
    out = {}
    for name, v in (("n_q", nq), ("n_design", n_design), ("max_sines", max_sines)):
        try:
            out[name] = operator.index(v)  # an integer (numpy's too), never a float or a string
        except TypeError:
            out[name] = -1
        if isinstance(v, bool) or out[name] < 0:
            raise ValueError(f"parameter block: {name} = {v!r}, expected an integer >= 0")
    return {**out, "n_pid": len(PID_KEYS)}


def count(field: Field, d: dict[str, int]) -> int:
    """Values of a field: the product of its shape's dimensions."""
    return math.prod(d[s] for s in field.shape)


def offsets(nq: int, n_design: int, max_sines: int = MAX_SINES) -> dict[str, int]:
    """Byte offset of every field, and the block's size under the key ``"size"``."""
    d = dims(nq, n_design, max_sines)
    out, off = {}, 0
    for f in FIELDS:
        out[f.name] = off
        off += TYPES[f.type][1] * count(f, d)
    out["size"] = off
    return out


def size(nq: int, n_design: int, max_sines: int = MAX_SINES) -> int:
    """Bytes of the block, CRC included (PMPM_PARAMS_SIZE)."""
    return offsets(nq, n_design, max_sines)["size"]


def struct_format(nq: int, n_design: int, max_sines: int = MAX_SINES) -> str:
    """The ``struct`` format of the block without its CRC (little-endian, no padding)."""
    d = dims(nq, n_design, max_sines)
    return "<" + "".join(f"{count(f, d)}{TYPES[f.type][0]}" for f in BODY)


def c_fields(nq: int, n_design: int, max_sines: int = MAX_SINES) -> list[dict]:
    """The fields as the templates render them (pmpm_params.h's comment and offsets, pmpm_params.c's check):
    ``macro`` (PMPM_PARAMS_OFF_<NAME>), ``offset`` (this block's), ``size`` (the C expression of the field's
    bytes in ``DIMS``' macros, e.g. ``4u * PMPM_TRAJ_MAX_SINES * PMPM_NQ``), ``decl`` (its type, e.g.
    ``f32[PMPM_TRAJ_MAX_SINES][PMPM_NQ]``), ``meaning``, ``by_sines`` (past a field sized by max_sines: its offset
    depends on the image's PMPM_TRAJ_MAX_SINES) and ``expr`` (the C of its offset: the number, or with ``by_sines``
    the offset and size of the field before it in the macros)."""
    off = offsets(nq, n_design, max_sines)
    out = []
    for f in FIELDS:
        c = {
            "name": f.name,
            "macro": "PMPM_PARAMS_OFF_" + f.name.upper(),
            "offset": off[f.name],
            "size": " * ".join([f"{TYPES[f.type][1]}u", *(DIMS[s] for s in f.shape)]),
            "decl": f.type + "".join(f"[{DIMS[s]}]" for s in f.shape),
            "meaning": f.meaning,
        }
        # past a field sized by max_sines, an offset is the C expression of the one before (an image may hold
        # fewer sines: PMPM_TRAJ_MAX_SINES); before it, the number
        prev = out[-1] if out else None
        sized = any("max_sines" in g.shape for g in FIELDS[: len(out)])
        c["by_sines"] = sized
        c["expr"] = f"({prev['macro']} + {prev['size']})" if sized else f"{off[f.name]}u"
        out.append(c)
    return out
