"""The runtime parameter block, host side: pack / unpack (layout and checks: templates/include/pmpm_params.h.j2).

``pack(...)`` gives the bytes ``pmpm_params_apply`` takes: version u8, n_q u8, length u16, mode u32,
design f32[n_design], PID gains f32[5], the reference program (``pmpm_traj_t`` fields) and a
CRC-16/CCITT-FALSE (crcmod's ``crc-ccitt-false``, the link's CRC) of everything before it, little-endian.
"""

from __future__ import annotations

import struct

from ..shared import MODES
from .protocol import crc16

VERSION = 1
MAX_SINES = 12  # PMPM_TRAJ_MAX_SINES (pmpm_codegen.export.render.MULTISINE_MAX)
KINDS = {"hold": 0, "smooth_step": 1, "sinusoid": 2, "multisine": 3}
PID_KEYS = ("kp", "ki", "kd", "integral_limit", "pressure_gain")


def layout(nq: int, n_design: int, max_sines: int = MAX_SINES) -> struct.Struct:
    """The block without its CRC."""
    return struct.Struct(f"<BBHI{n_design}f5fI{2 * nq}f2f{nq}ff{nq}ffI{max_sines * (1 + 2 * nq)}f")


def size(nq: int, n_design: int, max_sines: int = MAX_SINES) -> int:
    return layout(nq, n_design, max_sines).size + 2


def _program_fields(program: dict, nq: int, max_sines: int) -> list:
    zeros = [0.0] * nq
    kind = program.get("kind", "hold")
    kind = KINDS[kind] if isinstance(kind, str) else int(kind)
    n_sines = int(program.get("n_sines", len(program.get("harmonic", []))))
    harm = list(program.get("harmonic", [])) + [0.0] * (max_sines - len(program.get("harmonic", [])))
    amp = [list(r) for r in program.get("sine_amplitude", [])] + [zeros] * (
        max_sines - len(program.get("sine_amplitude", []))
    )
    ph = [list(r) for r in program.get("sine_phase", [])] + [zeros] * (max_sines - len(program.get("sine_phase", [])))
    return [
        kind,
        *map(float, program.get("start", zeros)),
        *map(float, program.get("goal", zeros)),
        float(program.get("rise_time", 1.0)),
        float(program.get("t0", 0.0)),
        *map(float, program.get("amplitude", zeros)),
        float(program.get("period", 1.0)),
        *map(float, program.get("phase", zeros)),
        float(program.get("fade", 1.0)),
        n_sines,
        *map(float, harm),
        *(float(x) for r in amp for x in r),
        *(float(x) for r in ph for x in r),
    ]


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
    s = layout(nq, len(design), max_sines)
    body = s.pack(
        version, nq, s.size + 2, mode, *design, *map(float, pid_gains), *_program_fields(program, nq, max_sines)
    )
    return body + struct.pack("<H", crc16(body))


def from_config(si: dict, program: dict | None = None, mode: int | str = 0) -> bytes:
    """The block of a resolved config (si): its design vector (the PID law's own, ``design_pid``, for mode
    pid) and PID gains, and a program (default: hold home)."""
    from ..model import arc

    nq = si["derived"]["n_q"]
    mode = MODES[mode] if isinstance(mode, str) else int(mode)
    design = si.get("design_pid", si["design"]) if mode == MODES["pid"] else si["design"]
    return pack(arc.design_vector(design, nq), si["pid"], program or {"kind": "hold"}, mode, nq)


def unpack(block: bytes, n_design: int, max_sines: int = MAX_SINES) -> dict:
    """The fields of a block (no range checks); ValueError on a wrong length or CRC."""
    if len(block) < 4:
        raise ValueError(f"parameter block of {len(block)} bytes")
    nq = block[1]
    s = layout(nq, n_design, max_sines)
    if len(block) != s.size + 2:
        raise ValueError(f"parameter block of {len(block)} bytes, expected {s.size + 2}")
    if struct.unpack_from("<H", block, s.size)[0] != crc16(block[: s.size]):
        raise ValueError("parameter block CRC mismatch")
    v = list(s.unpack_from(block))
    out = {"version": v[0], "n_q": nq, "length": v[2], "mode": v[3]}
    i = 4
    out["design"] = v[i : i + n_design]
    i += n_design
    out["pid_gains"] = v[i : i + 5]
    i += 5

    def take(n):
        nonlocal i
        r = v[i : i + n]
        i += n
        return r

    prog = {
        "kind": take(1)[0],
        "start": take(nq),
        "goal": take(nq),
        "rise_time": take(1)[0],
        "t0": take(1)[0],
        "amplitude": take(nq),
        "period": take(1)[0],
        "phase": take(nq),
        "fade": take(1)[0],
        "n_sines": take(1)[0],
        "harmonic": take(max_sines),
    }
    prog["sine_amplitude"] = [take(nq) for _ in range(max_sines)]
    prog["sine_phase"] = [take(nq) for _ in range(max_sines)]
    out["program"] = prog
    return out


def with_program(block: bytes, program: dict, n_design: int, max_sines: int = MAX_SINES) -> bytes:
    """The same block with another reference program (re-sealed)."""
    u = unpack(block, n_design, max_sines)
    return pack(u["design"], u["pid_gains"], program, u["mode"], u["n_q"], max_sines, u["version"])
