"""The link protocol, host side: frames, messages, a stream decoder.

Frame on the wire: ``cobs(message + crc16_le(message)) + b"\\x00"``, the CRC CRC-16/CCITT-FALSE
(poly 0x1021, init 0xFFFF, not reflected, no final xor; crcmod's ``crc-ccitt-false``); a message is
``version u8 | type u8 | seq u16 | body``, little-endian, reals float32. Message set and meaning:
templates/firmware/pmpm_link.h.j2 (the C side, the same constants). COBS from the ``cobs`` package,
the CRC from ``crcmod``: the C implementation is tested against both (tests/test_pil.py).
"""

from __future__ import annotations

import struct
from dataclasses import dataclass, field

import crcmod.predefined
from cobs import cobs

from ..shared import Status

#: 6: REARM / REARM_REPLY (the operator's re-arm of a latched hold) and the link status ST_REARMED; 5: the parameter
#: block's size in HELLO_REPLY (an image may hold fewer multisine sines: a shorter block); 4: the
#: parameter block in pieces (PARAMS: offset and data, PIECE_REPLY, error 11); 3: the reset cause, reset
#: flags and watchdog timeout added to HELLO_REPLY; 2: PARAMS / PARAMS_REPLY added (1: HELLO, SENSORS, STOP and
#: their replies)
VERSION = 6

HELLO, SENSORS, STOP, PARAMS, REARM = 0x01, 0x02, 0x03, 0x04, 0x05
HELLO_REPLY, COMMAND, STOP_REPLY, PARAMS_REPLY, PIECE_REPLY, REARM_REPLY = 0x81, 0x82, 0x83, 0x84, 0x85, 0x86
ERROR = 0xEE
TYPE_NAMES = {
    HELLO: "HELLO",
    SENSORS: "SENSORS",
    STOP: "STOP",
    PARAMS: "PARAMS",
    REARM: "REARM",
    HELLO_REPLY: "HELLO_REPLY",
    COMMAND: "COMMAND",
    STOP_REPLY: "STOP_REPLY",
    PARAMS_REPLY: "PARAMS_REPLY",
    PIECE_REPLY: "PIECE_REPLY",
    REARM_REPLY: "REARM_REPLY",
    ERROR: "ERROR",
}

ERROR_NAMES = {
    1: "CRC mismatch",
    2: "bad COBS encoding",
    3: "frame too long",
    4: "protocol version",
    5: "unknown message type",
    6: "wrong body length",
    7: "SENSORS, PARAMS or REARM before HELLO",
    8: "n_q differs from the firmware's",
    9: "unknown control law",
    10: "sample index out of order",
    11: "parameter piece out of order",
}

#: the ERROR code of a SENSORS, PARAMS or REARM before HELLO: after a HELLO, the board restarted
#: (PMPM_LINK_E_NOT_RUNNING)
E_NOT_RUNNING = 7
#: the ERROR code of a PARAMS piece neither at offset 0 nor where the block so far ends (PMPM_LINK_E_PIECE)
E_PIECE = 11
#: link status bits of COMMAND (PMPM_LINK_ST_*)
ST_TIMEOUT, ST_FRAME_ERROR, ST_RESTART, ST_CLOCK_FALLBACK, ST_ADC_TIMEOUT = 0x01, 0x02, 0x04, 0x08, 0x10
ST_PARAMS, ST_PARAMS_REJECTED, ST_REARMED = 0x20, 0x40, 0x80
#: HELLO mode flag: the board runs its own reference program (PMPM_LINK_HELLO_BOARD_PROGRAM)
HELLO_BOARD_PROGRAM = 0x80
#: PARAMS_REPLY result of a block that failed a check (PMPM_STATUS_PARAMS_REJECTED)
PARAMS_REJECTED = int(Status.PARAMS_REJECTED)
BOARDS = {0: "host", 1: "stm32f4"}
#: why the board last started (PMPM_LINK_RESET_*; the STM32F4 reads RCC_CSR: firmware/pmpm_watchdog.c)
RESET_CAUSES = {
    0: "unknown",
    1: "power-on",
    2: "pin",
    3: "brown-out",
    4: "software",
    5: "watchdog",
    6: "window watchdog",
    7: "low-power",
}

HEADER = struct.Struct("<BBH")
HELLO_BODY = struct.Struct("<BBH")  # mode, n_q, timeout ms
#: n_q, board, timeout ms, clock Hz, cal ticks, cal insns, Ts us, sha, reset cause, reset flags, watchdog ms,
#: parameter block bytes (PMPM_LINK_PARAMS_BODY)
HELLO_REPLY_BODY = struct.Struct("<BBHIIII8sBBHH")
COMMAND_BODY = struct.Struct("<I6fIIII")  # sample, duty[6], status, link status, profile ticks, frame errors
STOP_REPLY_BODY = struct.Struct("<II")  # frame errors, stack bytes
ERROR_BODY = struct.Struct("<BBH")  # code, offending type, offending seq
PARAMS_REPLY_BODY = struct.Struct("<II")  # result (0 or PARAMS_REJECTED), blocks applied since HELLO
PIECE_REPLY_BODY = struct.Struct("<HH")  # bytes of the block received so far, bytes of the block
REARM_REPLY_BODY = struct.Struct("<I")  # result: 1 a latched hold ended, 0 nothing was latched (nothing changed)
PIECE_OFFSET = struct.Struct("<H")  # PARAMS: the piece's offset in the block, then its bytes

crc16 = crcmod.predefined.mkCrcFun("crc-ccitt-false")


def sensors_body(n_q: int) -> struct.Struct:
    """sample u32, theta[3], p[3], yd[n_q], yd_dot[n_q], yd_ddot[n_q], yd_dddot[n_q] (float32)."""
    return struct.Struct(f"<I{6 + 4 * n_q}f")


def piece_max(n_q: int) -> int:
    """The most block bytes in one PARAMS frame (PMPM_LINK_PIECE_MAX): its frame no longer than a SENSORS frame."""
    return sensors_body(n_q).size - PIECE_OFFSET.size


def pieces(block: bytes, n_q: int) -> list[tuple[int, bytes]]:
    """The (offset, bytes) pieces a block is sent in, in order, each of at most piece_max(n_q) bytes."""
    k = piece_max(n_q)
    return [(o, bytes(block[o : o + k])) for o in range(0, len(block), k)]


class FrameError(ValueError):
    """A frame that fails COBS, CRC, version, type or length checks."""


def frame(msg_type: int, seq: int, body: bytes = b"", version: int = VERSION) -> bytes:
    """One frame, delimiter included."""
    m = HEADER.pack(version, msg_type, seq & 0xFFFF) + body
    return cobs.encode(m + struct.pack("<H", crc16(m))) + b"\x00"


def unframe(data: bytes) -> tuple[int, int, bytes]:
    """(type, seq, body) of one frame (with or without its delimiter); FrameError when it fails a check."""
    if data.endswith(b"\x00"):
        data = data[:-1]
    try:
        m = cobs.decode(data)
    except cobs.DecodeError as e:
        raise FrameError(f"bad COBS encoding ({e})") from None
    if len(m) < HEADER.size + 2:
        raise FrameError(f"frame of {len(m)} bytes is shorter than a header and CRC")
    if struct.unpack("<H", m[-2:])[0] != crc16(m[:-2]):
        raise FrameError("CRC mismatch")
    version, msg_type, seq = HEADER.unpack_from(m)
    if version != VERSION:
        raise FrameError(f"protocol version {version}, this host speaks {VERSION}")
    return msg_type, seq, m[HEADER.size : -2]


@dataclass
class HelloReply:
    n_q: int
    board: str
    timeout_ms: int
    clock_hz: int
    cal_ticks: int
    cal_instructions: int
    sample_us: int
    config_sha: str
    reset_cause: str = "unknown"  #: why the board last started (RESET_CAUSES)
    reset_flags: int = 0  #: the board's own reset flags (STM32F4: RCC_CSR bits 31..24 at start)
    watchdog_ms: int = 0  #: the board's watchdog timeout in this session (0: none)
    params_bytes: int = 0  #: the bytes of the parameter block the board takes (link/params.py for_board)

    @property
    def instructions_per_tick(self) -> float:
        return self.cal_instructions / self.cal_ticks if self.cal_ticks else 0.0


@dataclass
class Command:
    sample: int
    duty: tuple
    status: int
    link_status: int
    profile_ticks: int
    frame_errors: int


def decode(msg_type: int, body: bytes, n_q: int):
    """The message object of a board->host body; FrameError on a wrong length or type."""
    try:
        if msg_type == HELLO_REPLY:
            v = HELLO_REPLY_BODY.unpack(body)
            board, cause = BOARDS.get(v[1], f"board {v[1]}"), RESET_CAUSES.get(v[8], f"cause {v[8]}")
            return HelloReply(v[0], board, v[2], v[3], v[4], v[5], v[6], v[7].hex(), cause, v[9], v[10], v[11])
        if msg_type == COMMAND:
            v = COMMAND_BODY.unpack(body)
            return Command(v[0], tuple(v[1:7]), v[7], v[8], v[9], v[10])
        if msg_type == STOP_REPLY:
            return dict(zip(("frame_errors", "stack_bytes"), STOP_REPLY_BODY.unpack(body)))
        if msg_type == PARAMS_REPLY:
            return dict(zip(("result", "applied"), PARAMS_REPLY_BODY.unpack(body)))
        if msg_type == PIECE_REPLY:
            return dict(zip(("received", "size"), PIECE_REPLY_BODY.unpack(body)))
        if msg_type == REARM_REPLY:
            return {"result": REARM_REPLY_BODY.unpack(body)[0]}
        if msg_type == ERROR:
            code, t, s = ERROR_BODY.unpack(body)
            return {"code": code, "reason": ERROR_NAMES.get(code, f"error {code}"), "type": t, "seq": s}
    except struct.error:
        raise FrameError(f"{TYPE_NAMES.get(msg_type, hex(msg_type))} body of {len(body)} bytes") from None
    raise FrameError(f"unexpected message type 0x{msg_type:02x}")


def reset_summary(cause: str, flags: int, watchdog_ms: int, timeout_ms: int) -> str:
    """A HELLO_REPLY's reset cause and watchdog in one line (the pil and firmware reports)."""
    dog = f"watchdog {watchdog_ms} ms (link timeout {timeout_ms} ms)" if watchdog_ms else "no watchdog"
    return f"reset cause {cause}" + (f" (flags 0x{flags:02x})" if flags else "") + f", {dog}"


def hello(seq: int, mode: int, n_q: int, timeout_ms: int = 0) -> bytes:
    return frame(HELLO, seq, HELLO_BODY.pack(mode, n_q, timeout_ms))


def sensors(seq: int, sample: int, theta, p, ref) -> bytes:
    """ref: (4, n_q) = yd, yd_dot, yd_ddot, yd_dddot."""
    flat = [float(x) for row in ref for x in row]
    return frame(SENSORS, seq, sensors_body(len(ref[0])).pack(sample, *map(float, theta), *map(float, p), *flat))


def stop(seq: int) -> bytes:
    return frame(STOP, seq)


def rearm(seq: int) -> bytes:
    """A REARM frame: the operator's re-arm of a latched hold (pmpm_ctrl_rearm on the board)."""
    return frame(REARM, seq)


def params(seq: int, offset: int, data: bytes) -> bytes:
    """A PARAMS frame: a piece of the runtime parameter block (pmpm_codegen.link.params.pack), its offset and bytes."""
    return frame(PARAMS, seq, PIECE_OFFSET.pack(offset) + bytes(data))


def params_frames(seq: int, block: bytes, n_q: int) -> bytes:
    """Every PARAMS frame of a block, back to back, sequence numbers from seq (the C tests' byte streams)."""
    return b"".join(params(seq + i, o, d) for i, (o, d) in enumerate(pieces(block, n_q)))


@dataclass
class StreamDecoder:
    """Splits a byte stream into frames at the 0x00 delimiters (a partial frame stays buffered)."""

    max_len: int = 512
    buf: bytearray = field(default_factory=bytearray)

    def feed(self, data: bytes) -> list[bytes]:
        out = []
        self.buf += data
        while True:
            i = self.buf.find(b"\x00")
            if i < 0:
                if len(self.buf) > self.max_len:
                    self.buf.clear()
                    out.append(b"")  # an over-long run of bytes: reported as an empty (bad) frame
                return out
            f = bytes(self.buf[:i])
            del self.buf[: i + 1]
            if f:
                out.append(f)
