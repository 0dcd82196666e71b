"""The runtime parameter block, host side: pack / unpack (checks: templates/include/pmpm_params.h.j2).

The layout is params_layout.FIELDS, the one table the C's PMPM_PARAMS_SIZE and PMPM_PARAMS_OFF_* are rendered
from: ``pack(...)`` gives the bytes ``pmpm_params_apply`` takes: version u8, n_q u8, length u16, mode u32,
design f32[n_design], PID gains f32[5], the reference program (``pmpm_traj_t`` fields) and a
CRC-16/CCITT-FALSE (crcmod's ``crc-ccitt-false``, the link's CRC) of everything before it, little-endian.
"""

from __future__ import annotations

import math
import struct

from ..model import arc
from ..shared import MODES
from .params_layout import BODY, FIELDS, KINDS, MAX_SINES, PID_KEYS, VERSION, Field, count, dims, struct_format
from .params_layout import offsets as params_layout_offsets
from .protocol import crc16

__all__ = [
    "FIELDS",
    "KINDS",
    "MAX_SINES",
    "MODES",
    "PID_KEYS",
    "VERSION",
    "board_sines",
    "crc16",
    "for_board",
    "from_config",
    "layout",
    "pack",
    "size",
    "unpack",
    "with_program",
]

#: a program field's value when the program dict has none (any other: zeros; n_sines: the harmonics given)
PROGRAM_DEFAULTS = {"kind": "hold", "rise_time": 1.0, "period": 1.0, "fade": 1.0}


def layout(nq: int, n_design: int, max_sines: int = MAX_SINES) -> struct.Struct:
    """The block without its CRC (params_layout.struct_format)."""
    return struct.Struct(struct_format(nq, n_design, max_sines))


def size(nq: int, n_design: int, max_sines: int = MAX_SINES) -> int:
    """Bytes of the block, CRC included (PMPM_PARAMS_SIZE)."""
    return layout(nq, n_design, max_sines).size + 2


def _zeros(shape: tuple[int, ...]):
    return 0.0 if not shape else [_zeros(shape[1:]) for _ in range(shape[0])]


def _flat(f: Field, value, d: dict[str, int]) -> list:
    """A field's values in wire order (row-major), float32 fields as floats; ValueError on a wrong shape."""
    shape = [d[s] for s in f.shape]

    def walk(v, depth):
        if depth == len(shape):
            return [float(v) if f.type == "f32" else v]
        v = list(v)
        if len(v) != shape[depth]:
            raise ValueError(
                f"parameter block field {f.name!r}: {len(v)} values where {shape[depth]} go "
                f"(shape {' x '.join(f.shape)} = {' x '.join(map(str, shape))})"
            )
        return [x for row in v for x in walk(row, depth + 1)]

    return walk(value, 0)


def _program_values(program: dict, d: dict[str, int]) -> dict:
    """The program fields of a program dict, defaults filled in and the max_sines-long ones padded with zeros."""
    out = {}
    for f in FIELDS:
        if not f.program:
            continue
        shape = [d[s] for s in f.shape]
        if f.name in program:
            v = program[f.name]
        elif f.name in PROGRAM_DEFAULTS:
            v = PROGRAM_DEFAULTS[f.name]
        else:
            v = [] if f.shape[:1] == ("max_sines",) else _zeros(tuple(shape))
        if f.shape[:1] == ("max_sines",):
            v = [list(r) if len(shape) > 1 else r for r in v] + [_zeros(tuple(shape[1:]))] * (shape[0] - len(v))
        out[f.name] = v
    kind = out["kind"]
    out["kind"] = KINDS[kind] if isinstance(kind, str) else int(kind)
    out["n_sines"] = int(program.get("n_sines", len(program.get("harmonic", []))))
    return out


def pack(
    design,
    pid_gains,
    program: dict,
    mode: int | str = 0,
    nq: int = 2,
    max_sines: int = MAX_SINES,
    version: int = VERSION,
) -> bytes:
    """The block of a design vector, the five PID gains (a sequence, or a dict with PID_KEYS), a program
    dict (pmpm_traj_t fields; kind a name of KINDS or its number) and a law (0..2 or a name of MODES)."""
    design = [float(x) for x in design]
    if isinstance(pid_gains, dict):
        pid_gains = [pid_gains[k] for k in PID_KEYS]
    mode = MODES[mode] if isinstance(mode, str) else int(mode)
    d = dims(nq, len(design), max_sines)
    s = layout(nq, len(design), max_sines)
    values = {
        "version": version,
        "n_q": nq,
        "length": s.size + 2,
        "mode": mode,
        "design": design,
        "pid_gains": pid_gains,
        **_program_values(program, d),
    }
    body = s.pack(*(x for f in BODY for x in _flat(f, values[f.name], d)))
    return body + struct.pack("<H", crc16(body))


def from_config(si: dict, program: dict | None = None, mode: int | str = 0) -> bytes:
    """The block of a resolved config (si): its design vector (the PID law's own, ``design_pid``, for mode
    pid) and PID gains, and a program (default: hold home)."""
    nq = si["derived"]["n_q"]
    mode = MODES[mode] if isinstance(mode, str) else int(mode)
    design = si.get("design_pid", si["design"]) if mode == MODES["pid"] else si["design"]
    return pack(arc.design_vector(design, nq), si["pid"], program or {"kind": "hold"}, mode, nq)


def _nest(values: list, shape: list[int]):
    """Flat wire values as the field's shape: a scalar, a list, a list of rows."""
    if not shape:
        return values[0]
    if len(shape) == 1:
        return values
    n = math.prod(shape[1:])
    return [_nest(values[i * n : (i + 1) * n], shape[1:]) for i in range(shape[0])]


def unpack(block: bytes, n_design: int, max_sines: int = MAX_SINES) -> dict:
    """The fields of a block (no range checks), by params_layout.FIELDS' names, the program's under "program";
    ValueError on a wrong length or CRC."""
    if len(block) < 4:
        raise ValueError(f"parameter block of {len(block)} bytes")
    nq = block[1]
    s = layout(nq, n_design, max_sines)
    if len(block) != s.size + 2:
        raise ValueError(f"parameter block of {len(block)} bytes, expected {s.size + 2}")
    if struct.unpack_from("<H", block, s.size)[0] != crc16(block[: s.size]):
        raise ValueError("parameter block CRC mismatch")
    d = dims(nq, n_design, max_sines)
    v = s.unpack_from(block)
    out, prog, i = {}, {}, 0
    for f in BODY:
        n = count(f, d)
        (prog if f.program else out)[f.name] = _nest(list(v[i : i + n]), [d[x] for x in f.shape])
        i += n
    out["program"] = prog
    return out


def with_program(block: bytes, program: dict, n_design: int, max_sines: int = MAX_SINES) -> bytes:
    """The same block with another reference program (re-sealed)."""
    u = unpack(block, n_design, max_sines)
    return pack(u["design"], u["pid_gains"], program, u["mode"], u["n_q"], max_sines, u["version"])


def board_sines(nq: int, n_design: int, board_bytes: int) -> int | None:
    """The multisine sines of a board whose parameter block is ``board_bytes`` (HELLO_REPLY params_bytes), None
    when no count up to MAX_SINES gives that size."""
    return next((s for s in range(MAX_SINES + 1) if size(nq, n_design, s) == board_bytes), None)


def for_board(block: bytes, board_bytes: int) -> bytes:
    """A block of this layout (MAX_SINES sines) in the layout of a board whose block is ``board_bytes`` (an image
    holding fewer sines: pmpm_trajectory.h PMPM_TRAJ_MAX_SINES, the STM32F4 link image none): the same fields, the
    sines' arrays cut to the board's rows, the length field and the CRC rewritten. Every fault of the block is
    kept (so the board rejects what the host build rejects): a length field that was wrong stays as it was, a
    CRC that did not match misses by the same bits. A block of another size than this layout's goes unchanged.
    ValueError when a value cut is not zero (a multisine of more sines than the board holds) or the board's size
    fits no sine count."""
    if len(block) < 4 or len(block) == board_bytes:
        return bytes(block)
    nq = block[1]
    n_design = next((n for n in range(256) if size(nq, n, MAX_SINES) == len(block)), None)
    if n_design is None:
        return bytes(block)
    s = board_sines(nq, n_design, board_bytes)
    if s is None:
        raise ValueError(
            f"the board's parameter block of {board_bytes} bytes fits no multisine of 0..{MAX_SINES} sines"
        )
    src, dst = params_layout_offsets(nq, n_design, MAX_SINES), params_layout_offsets(nq, n_design, s)
    out, at = bytearray(block[: src["harmonic"]]), src["harmonic"]
    for name, row in (("harmonic", 4), ("sine_amplitude", 4 * nq), ("sine_phase", 4 * nq)):
        kept, cut = block[at : at + row * s], block[at + row * s : at + row * MAX_SINES]
        if any(cut):
            raise ValueError(
                f"the board holds a multisine of at most {s} sines: this block's {name} has values past them"
            )
        out += kept
        at += row * MAX_SINES
    old_len = struct.unpack_from("<H", block, 2)[0]
    if old_len == len(block):
        struct.pack_into("<H", out, 2, dst["size"])
    miss = crc16(block[: src["crc"]]) ^ struct.unpack_from("<H", block, src["crc"])[0]
    return bytes(out) + struct.pack("<H", crc16(bytes(out)) ^ miss)
