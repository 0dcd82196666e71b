"""The serial link and processor in the loop (pmpm_codegen/link/, firmware/pmpm_link.c, the STM32F4 image).

- the Python protocol against the libraries it names (cobs, crcmod) and its own checks;
- the generated C link code built for the host (pmpm_codegen/csrc/link_host.c): COBS and CRC equal to
  the libraries' on random data, the board's session answering HELLO, SENSORS, repeats, STOP, PARAMS, and
  rejecting corrupted, reordered and premature frames with the right ERROR;
- the seeded random corruption test (link_random.c) and libFuzzer on the parser and session (fuzz_link.c);
- under QEMU netduinoplus2: a 2 s step in the loop whose duties match the host float build, the same
  with a parameter block sent mid-run (and applied to the host build at the same sample), a bad block
  rejected while the controller runs on, the board's link timeout, the host's reply timeout.
The QEMU tests skip without qemu-system-arm / arm-none-eabi-gcc unless PMPM_REQUIRE_FIRMWARE=1; the
fuzz test skips without clang's libFuzzer unless PMPM_REQUIRE_TOOLS=1.
"""

from __future__ import annotations

import os
import random
import re
import socket
import struct
import subprocess
import time
from pathlib import Path

import crcmod.predefined
import numpy as np
import pytest
from cobs import cobs

from pmpm_codegen.errors import InputError
from pmpm_codegen.link import pil
from pmpm_codegen.link import protocol as P
from pmpm_codegen.link.transport import LinkError, Session, TcpTransport

from .conftest import GENERATED

ROOT = Path(__file__).resolve().parent.parent
CDIR = ROOT / "pmpm_codegen" / "csrc"
REQUIRE_FW = os.environ.get("PMPM_REQUIRE_FIRMWARE") == "1"


@pytest.fixture(scope="module")
def gen(tmp_path_factory):
    """The generated folder of tests/conftest.py (the committed generated/, or PMPM_GENERATED's) when it has the
    link code, else the templates rendered afresh."""
    if (GENERATED / "firmware" / "stm32f4" / "hal_stm32f4.c").exists():
        return GENERATED
    out = tmp_path_factory.mktemp("gen")
    proc = subprocess.run(["pmpm-codegen", "generate", "--out", str(out)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return out


@pytest.fixture(scope="module")
def nq(gen):
    import json

    return json.loads((gen / "manifest.json").read_text())["config"]["derived"]["n_q"]


def cc_build(tmp: Path, gen: Path, main_c: str, cc: str = "cc", extra=()) -> Path:
    exe = tmp / f"{Path(main_c).stem}_{cc}"
    cmd = [
        cc,
        "-O2",
        "-g",
        "-std=c99",
        "-Wall",
        "-Wextra",
        "-Werror",
        f"-I{gen / 'firmware'}",
        *extra,
        str(CDIR / main_c),
        str(gen / "firmware" / "pmpm_link.c"),
        "-o",
        str(exe),
    ]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return exe


class LinkHost:
    """link_host.c as a coprocess: one request line, one (or, for board, several) reply lines."""

    def __init__(self, exe: Path):
        self.p = subprocess.Popen([str(exe)], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)

    def ask(self, cmd: str, data: bytes) -> str:
        self.p.stdin.write(f"{cmd} {data.hex()}\n")
        self.p.stdin.flush()
        return self.p.stdout.readline().strip()

    def board(self, data: bytes) -> list[tuple[int, bytes]]:
        self.p.stdin.write(f"board {data.hex()}\n")
        self.p.stdin.flush()
        out = []
        while (line := self.p.stdout.readline().strip()) != "END":
            _, ev, hexs = (line.split(" ") + [""])[:3]
            out.append((int(ev), bytes.fromhex(hexs)))
        return out

    def close(self):
        self.p.stdin.close()
        self.p.wait(5)


@pytest.fixture(scope="module")
def params_size(gen):
    return int(re.search(r"#define PMPM_PARAMS_SIZE (\d+)u", (gen / "include" / "pmpm_params.h").read_text()).group(1))


@pytest.fixture(scope="module")
def host(tmp_path_factory, gen):
    h = LinkHost(cc_build(tmp_path_factory.mktemp("link"), gen, "link_host.c"))
    yield h
    h.close()


# --- Python protocol ------------------------------------------------------------------------------


def test_crc_is_ccitt_false_and_frames_round_trip(nq):
    assert P.crc16(b"123456789") == 0x29B1 == crcmod.predefined.mkCrcFun("crc-ccitt-false")(b"123456789")
    ref = [[0.1 * i + j for j in range(nq)] for i in range(4)]
    f = P.sensors(7, 42, [0.01, -0.02, 0.0], [2e5, 2.1e5, 1.9e5], ref)
    assert f.endswith(b"\x00") and b"\x00" not in f[:-1]
    typ, seq, body = P.unframe(f)
    assert (typ, seq) == (P.SENSORS, 7)
    v = P.sensors_body(nq).unpack(body)
    assert v[0] == 42 and v[1:4] == struct.unpack("<3f", struct.pack("<3f", 0.01, -0.02, 0.0))
    assert list(v[7:]) == pytest.approx([x for row in ref for x in row], rel=1e-7)
    cmd = P.frame(P.COMMAND, 9, P.COMMAND_BODY.pack(42, *[0.5] * 6, 3, 0, 4700, 0))
    typ, seq, body = P.unframe(cmd)
    c = P.decode(typ, body, nq)
    assert (c.sample, c.duty, c.status, c.profile_ticks) == (42, (0.5,) * 6, 3, 4700)
    # a StreamDecoder splits a stream cut anywhere
    dec = P.StreamDecoder()
    stream = f + cmd + f
    got = [x for i in range(0, len(stream), 5) for x in dec.feed(stream[i : i + 5])]
    assert [P.unframe(g)[0] for g in got] == [P.SENSORS, P.COMMAND, P.SENSORS]


def test_python_rejects_corrupted_frames(nq):
    f = bytearray(P.hello(3, 0, nq))
    for i in range(len(f) - 1):
        for bit in range(8):
            g = bytearray(f)
            g[i] ^= 1 << bit
            if 0 in g[:-1]:
                continue  # a new delimiter: two frames, each rejected on length or CRC by the stream
            with pytest.raises(P.FrameError):
                P.unframe(bytes(g))
    with pytest.raises(P.FrameError, match="version"):
        P.unframe(
            P.frame(P.HELLO, 1, b"\x00\x02\x00\x00", version=P.VERSION - 1)
        )  # a host or board of the previous version
    with pytest.raises(P.FrameError, match="shorter"):
        P.unframe(cobs.encode(b"\x01\x02") + b"\x00")
    with pytest.raises(P.FrameError):
        P.decode(P.COMMAND, b"\x00" * 10, nq)


# --- the C link code on the host -----------------------------------------------------------------


def test_c_cobs_and_crc_equal_the_libraries(host):
    rnd = random.Random(5)
    cases = [
        b"",
        b"\x00",
        b"\x00\x00",
        b"\x01" * 253,
        b"\x01" * 254,
        b"\x01" * 255,
        b"\x01" * 254 + b"\x00",
        b"\x01" * 600,
        bytes(300),
    ]
    for _ in range(300):
        n = rnd.choice([1, 2, 5, 30, 66, 253, 254, 255, 256, 508, 700])
        zeros = rnd.random()
        cases.append(bytes(0 if rnd.random() < zeros else rnd.randrange(1, 256) for _ in range(n)))
    for data in cases:
        enc = cobs.encode(data)
        assert host.ask("cobs", data) == enc.hex(), data[:20]
        assert host.ask("uncobs", enc) == data.hex()
        assert int(host.ask("crc", data), 16) == P.crc16(data)
    # invalid encodings: a zero inside, a code running past the end
    assert host.ask("uncobs", b"\x03\x01\x00\x01") == "ERR"
    assert host.ask("uncobs", b"\x05\x01\x02") == "ERR"


#: a harness of the link's encoders with an output buffer of exactly the capacity it is given (malloc'd, under ASan:
#: one byte written past it is an error): "enc CAP HEX", "dec CAP HEX", "frame CAP TYPE SEQ HEX" -> HEX | "0" | "ERR"
CAPACITY_C = r"""
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "pmpm_link.h"
#define LINE_MAX_CHARS 8192
#define OP_CHARS 8
int main(void)
{
    char *line = malloc(LINE_MAX_CHARS), *hex = malloc(LINE_MAX_CHARS);
    uint8_t *in = malloc(LINE_MAX_CHARS);
    char op[OP_CHARS];
    unsigned long cap, type, seq;
    while (fgets(line, LINE_MAX_CHARS, stdin)) {
        size_t n = 0, i;
        uint8_t *out;
        long r;
        hex[0] = 0;
        type = seq = 0;
        if (sscanf(line, "%7s %lu", op, &cap) != 2) return 2;
        if (strcmp(op, "frame") == 0) sscanf(line, "%*s %*u %lu %lu %8000s", &type, &seq, hex);
        else sscanf(line, "%*s %*u %8000s", hex);
        for (; hex[2 * n] && hex[2 * n + 1]; ++n) { unsigned v; sscanf(hex + 2 * n, "%2x", &v); in[n] = (uint8_t)v; }
        out = malloc(cap ? cap : 1u);
        if (strcmp(op, "enc") == 0) r = (long)pmpm_cobs_encode(in, n, out, cap);
        else if (strcmp(op, "dec") == 0) r = pmpm_cobs_decode(in, n, out, cap);
        else r = (long)pmpm_link_frame((uint8_t)type, (uint16_t)seq, in, n, out, cap);
        if (r < 0) printf("ERR");
        else if (r == 0 && strcmp(op, "dec") != 0) printf("0");
        for (i = 0; r > 0 && i < (size_t)r; ++i) printf("%02x", out[i]);
        printf("\n");
        fflush(stdout);
        free(out);
    }
    return 0;
}
"""


def test_c_cobs_and_frame_respect_the_capacity(tmp_path, gen):
    """pmpm_cobs_encode, pmpm_cobs_decode and pmpm_link_frame given an output of exactly CAP bytes (ASan + UBSan:
    nothing written past it), CAP from below to above what the output needs: the libraries' bytes (cobs,
    protocol.frame) when it fits, else 0 (encoders) or an error (decoder); exact, on zero-free runs across the
    254-byte block boundary too."""
    if subprocess.run(
        ["cc", "-fsanitize=address,undefined", "-x", "c", "-", "-o", str(tmp_path / "probe")],
        input="int main(void){return 0;}\n",
        capture_output=True,
        text=True,
    ).returncode:
        pytest.skip("cc without sanitizers")
    (tmp_path / "capacity.c").write_text(CAPACITY_C)
    exe = tmp_path / "capacity"
    cmd = [
        "cc",
        "-O1",
        "-g",
        "-std=c99",
        "-fsanitize=address,undefined",
        "-fno-sanitize-recover=all",
        f"-I{gen / 'firmware'}",
        str(tmp_path / "capacity.c"),
        str(gen / "firmware" / "pmpm_link.c"),
        "-o",
        str(exe),
    ]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-3000:]
    rnd = random.Random(9)
    datas = [b"", b"\x00", b"\x11\x00\x22", b"\x01" * 253, b"\x01" * 254, b"\x01" * 255, b"\x01" * 254 + b"\x00"]
    datas += [bytes(rnd.choice([0, rnd.randrange(1, 256)]) for _ in range(rnd.choice([3, 40, 300]))) for _ in range(12)]
    lines, want = [], []
    for d in datas:
        enc = cobs.encode(d)
        for cap in sorted({0, max(len(enc) - 1, 0), len(enc), len(enc) + 1}):
            lines.append(f"enc {cap} {d.hex()}")
            want.append(enc.hex() if cap >= len(enc) else "0")
        for cap in sorted({max(len(d) - 1, 0), len(d), len(d) + 1}):
            lines.append(f"dec {cap} {enc.hex()}")
            want.append(d.hex() if cap >= len(d) else "ERR")
        if len(d) <= 300:
            fr = P.frame(0x82, 0x1234, d)
            for cap in sorted({0, len(fr) - 2, len(fr) - 1, len(fr), len(fr) + 1}):
                lines.append(f"frame {cap} {0x82} {0x1234} {d.hex()}")
                want.append(fr.hex() if cap >= len(fr) else "0")
    env = {**os.environ, "ASAN_OPTIONS": "detect_leaks=0"}
    proc = subprocess.run(
        [str(exe)], input="\n".join(lines) + "\n", capture_output=True, text=True, env=env, timeout=60
    )
    assert proc.returncode == 0 and "runtime error" not in proc.stderr, proc.stderr[-3000:]
    got = proc.stdout.splitlines()
    bad = [(q, g[:40], w[:40]) for q, g, w in zip(lines, got, want) if g != w]
    assert len(got) == len(want) and not bad, bad[:5]


#: a board as pmpm_link_board_init leaves it (no watchdog: max_timeout_ms and watchdog_margin_ms 0; argv[2]: a
#: watchdog margin), fed the frame bytes of argv[1] (hex), its replies in a buffer lent (no staging buffer): the hex
#: of every reply
BARE_BOARD_C = r"""
#include <stdio.h>
#include <stdlib.h>
#include "pmpm_link.h"
static pmpm_link_board_t board;
static uint8_t out[PMPM_LINK_MAX_TX_ENCODED];
int main(int argc, char **argv)
{
    const char *s = argc > 1 ? argv[1] : "";
    size_t i;
    pmpm_link_board_init(&board, 7u, 100u);
    pmpm_link_board_stage(&board, NULL, out);
    if (argc > 2) {
        board.watchdog_margin_ms = (uint16_t)atoi(argv[2]); /* a watchdog, but no longest timeout */
    }
    for (; s[0] && s[1]; s += 2) {
        unsigned v;
        sscanf(s, "%2x", &v);
        if (pmpm_link_board_byte(&board, (uint8_t)v) == PMPM_LINK_EV_REPLY) {
            for (i = 0; i < board.reply_len; ++i) printf("%02x", board.reply[i]);
            printf("\n");
        }
    }
    return 0;
}
"""


def test_c_board_without_a_watchdog_grants_the_asked_timeout(tmp_path, gen, nq):
    """A board with no watchdog (max_timeout_ms 0: no longest timeout, as pmpm_link_board_init leaves it) grants
    the link timeout HELLO asks for, whatever it is (250 ms, 60 s), or its default (100 ms) for 0, and reports no
    watchdog (0); with a watchdog margin (20 ms) the watchdog timeout it reports is the link's + 20 ms, saturated
    at 65,535 ms (also for 65,536: the mutant `wd > 0x10000u` would report 0, "no watchdog"); exact values of the
    HELLO_REPLY decoded by the Python protocol."""
    (tmp_path / "bare.c").write_text(BARE_BOARD_C)
    exe = tmp_path / "bare"
    cmd = [
        "cc",
        "-std=c99",
        "-O1",
        f"-I{gen / 'firmware'}",
        str(tmp_path / "bare.c"),
        str(gen / "firmware" / "pmpm_link.c"),
    ]
    proc = subprocess.run([*cmd, "-o", str(exe)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-3000:]
    for asked, granted in ((250, 250), (60000, 60000), (0, 100)):
        out = subprocess.run([str(exe), P.hello(1, 0, nq, asked).hex()], capture_output=True, text=True, timeout=10)
        (line,) = out.stdout.split()
        typ, _, body = P.unframe(bytes.fromhex(line))
        r = P.decode(typ, body, nq)
        assert typ == P.HELLO_REPLY and (r.timeout_ms, r.watchdog_ms, r.n_q) == (granted, 0, nq), (asked, r)
    # with a watchdog margin and no longest timeout: the watchdog's timeout, link timeout + margin, saturates at the
    # u16 field's 65535 ms (at 65536 too: not the 0 of "no watchdog"); exact values
    for asked, watchdog in ((60000, 60020), (65515, 65535), (65516, 65535), (65535, 65535)):
        out = subprocess.run(
            [str(exe), P.hello(1, 0, nq, asked).hex(), "20"], capture_output=True, text=True, timeout=10
        )
        (line,) = out.stdout.split()
        typ, _, body = P.unframe(bytes.fromhex(line))
        r = P.decode(typ, body, nq)
        assert typ == P.HELLO_REPLY and (r.timeout_ms, r.watchdog_ms) == (asked, watchdog), (asked, r)


def _replies(events, nq):
    out = []
    for ev, raw in events:
        typ, seq, body = P.unframe(raw)
        out.append((ev, typ, seq, P.decode(typ, body, nq)))
    return out


def _link_status(host, nq, seq, sample):
    """The link status of the COMMAND that answers a SENSORS frame of ``sample`` (at rest, zero reference)."""
    (r,) = _replies(host.board(P.sensors(seq, sample, [0, 0, 0], [0, 0, 0], [[0.0] * nq] * 4)), nq)
    assert r[1] == P.COMMAND and r[3].sample == sample, r
    return r[3].link_status


def test_c_board_session(host, nq):
    ref = [[0.0] * nq] * 4
    # SENSORS before HELLO: ERROR "SENSORS before HELLO"
    (r,) = _replies(host.board(P.sensors(1, 0, [0, 0, 0], [0, 0, 0], ref)), nq)
    assert r[1] == P.ERROR and r[3]["code"] == 7 and r[2] == 1
    # HELLO with a wrong n_q, an unknown law; then a good one
    assert _replies(host.board(P.hello(2, 0, nq + 1)), nq)[0][3]["code"] == 8
    assert _replies(host.board(P.hello(3, 7, nq)), nq)[0][3]["code"] == 9
    (r,) = _replies(host.board(P.hello(4, 2, nq, 250)), nq)
    assert r[1] == P.HELLO_REPLY and r[3].n_q == nq and r[3].timeout_ms == 250 and r[3].sample_us == 5000
    assert (r[3].reset_cause, r[3].reset_flags, r[3].watchdog_ms) == ("power-on", 0x0E, 270)  # link_host.c's
    # a longer timeout than the board's watchdog outlasts: the board grants its longest, and says so
    (r2,) = _replies(host.board(P.hello(4, 2, nq, 60000)), nq)
    assert (r2[3].timeout_ms, r2[3].watchdog_ms) == (30000, 30020)
    (r,) = _replies(host.board(P.hello(4, 2, nq, 250)), nq)
    # samples 0, 1: COMMAND with the frame's values (link_host.c echoes theta, p / 1e6)
    (r,) = _replies(host.board(P.sensors(5, 0, [0.01, 0.02, 0.03], [1e5, 2e5, 3e5], ref)), nq)
    assert r[1] == P.COMMAND and r[2] == 5 and r[3].sample == 0 and r[3].profile_ticks == 1000
    assert r[3].duty == pytest.approx((0.01, 0.02, 0.03, 0.1, 0.2, 0.3), rel=1e-6)
    assert r[3].link_status & P.ST_RESTART
    first = host.board(P.sensors(6, 1, [0.04, 0, 0], [0, 0, 0], ref))
    # a repeat of sample 1 (the host retrying): the same COMMAND bytes, no second step
    again = host.board(P.sensors(6, 1, [0.04, 0, 0], [0, 0, 0], ref))
    assert first[0][0] == 2 and again[0][0] == 1 and again[0][1] == first[0][1]
    # out of order
    assert _replies(host.board(P.sensors(7, 5, [0, 0, 0], [0, 0, 0], ref)), nq)[0][3]["code"] == 10
    # corrupted: one bit of a data byte, a truncated frame, garbage, an over-long frame
    good = bytearray(P.sensors(8, 2, [0.05, 0, 0], [0, 0, 0], ref))
    bad = bytearray(good)
    bad[10] ^= 0x04 if bad[10] ^ 0x04 else 0x08
    (r,) = _replies(host.board(bytes(bad)), nq)
    assert r[1] == P.ERROR and r[3]["code"] in (1, 2, 6)
    (r,) = _replies(host.board(bytes(good[:20]) + b"\x00"), nq)
    assert r[1] == P.ERROR and r[3]["code"] in (1, 2, 6)
    (r,) = _replies(host.board(b"\x07" * 2000 + b"\x00"), nq)
    assert r[1] == P.ERROR and r[3]["code"] == 3
    (r,) = _replies(host.board(P.frame(0x42, 9, b"")), nq)
    assert r[3]["code"] == 5
    (r,) = _replies(host.board(P.frame(P.STOP, 9, b"x")), nq)
    assert r[3]["code"] == 6
    # the good frame after the bad ones: accepted, and the COMMAND reports the rejected frames
    (r,) = _replies(host.board(bytes(good)), nq)
    assert r[1] == P.COMMAND and r[3].sample == 2 and r[3].link_status & P.ST_FRAME_ERROR and r[3].frame_errors == 5
    (r,) = _replies(host.board(P.stop(10)), nq)
    assert r[1] == P.STOP_REPLY and r[3] == {"frame_errors": 5, "stack_bytes": 42}


def test_c_board_params(host, nq, params_size):
    """A block in pieces (protocol v4): each piece but the last answered by PIECE_REPLY with the bytes so far, the
    last by PARAMS_REPLY; the board's staging buffer then holds exactly the block sent (byte for byte)."""
    ref = [[0.0] * nq] * 4
    block = struct.pack("<I", 0) + bytes(i % 251 for i in range(params_size - 4))  # zeros too: COBS runs
    assert len(block) == params_size
    parts = P.pieces(block, nq)
    assert (
        len(parts) > 2 and all(len(d) <= P.piece_max(nq) for _, d in parts) and b"".join(d for _, d in parts) == block
    )
    # a piece's frame is no longer than a SENSORS frame: the receive buffer holds one SENSORS frame
    assert max(len(P.params(0xFFFF, o, d)) for o, d in parts) <= len(P.sensors(0xFFFF, 0, [1, 1, 1], [1, 1, 1], ref))
    host.board(P.stop(1))  # a fresh session: not running
    (r,) = _replies(host.board(P.params(2, 0, parts[0][1])), nq)
    assert r[1] == P.ERROR and r[3]["code"] == 7  # PARAMS before HELLO
    assert _replies(host.board(P.hello(3, 0, nq)), nq)[0][1] == P.HELLO_REPLY
    # link_host.c answers with result = the block's first u32: 0 (applied), then 0x1000 (rejected)
    replies = _replies(host.board(P.params_frames(4, block, nq)), nq)
    assert [r[1] for r in replies] == [P.PIECE_REPLY] * (len(parts) - 1) + [P.PARAMS_REPLY]
    assert [r[3]["received"] for r in replies[:-1]] == [o + len(d) for o, d in parts[:-1]]
    assert all(r[3]["size"] == params_size for r in replies[:-1])
    assert (replies[-1][0], replies[-1][2], replies[-1][3]) == (4, 4 + len(parts) - 1, {"result": 0, "applied": 1})
    assert bytes.fromhex(host.ask("staged", b"")) == block
    (r,) = _replies(host.board(P.sensors(20, 0, [0, 0, 0], [0, 0, 0], ref)), nq)
    assert r[3].link_status & P.ST_PARAMS and not r[3].link_status & P.ST_PARAMS_REJECTED
    rejected = struct.pack("<I", P.PARAMS_REJECTED) + block[4:]
    replies = _replies(host.board(P.params_frames(21, rejected, nq)), nq)
    assert replies[-1][1] == P.PARAMS_REPLY and replies[-1][3] == {"result": P.PARAMS_REJECTED, "applied": 1}
    (r,) = _replies(host.board(P.sensors(40, 1, [0, 0, 0], [0, 0, 0], ref)), nq)
    assert r[3].link_status & P.ST_PARAMS_REJECTED and not r[3].link_status & P.ST_PARAMS
    # the same block again: applied again (a host retry after a lost PARAMS_REPLY)
    assert _replies(host.board(P.params_frames(41, block, nq)), nq)[-1][3] == {"result": 0, "applied": 2}
    host.board(P.stop(60))


def test_c_board_refuses_a_disturbed_block(host, nq, params_size):
    """A block whose pieces are not consecutive valid frames is never completed (no PARAMS event: nothing applied):
    a piece lost, repeated or out of order (E_PIECE 11, the partial block dropped), a piece corrupted or cut (a
    frame error, the partial dropped: the pieces after it are out of order), any other frame between two pieces
    (a SENSORS: answered, the partial dropped); a piece empty, too long or past the block's end (E_LENGTH 6).
    After each, the whole block sent again from offset 0 is applied, and staged byte for byte."""
    ref = [[0.0] * nq] * 4
    block = struct.pack("<I", 0) + bytes((7 * i + 3) % 256 for i in range(params_size - 4))
    parts = P.pieces(block, nq)
    frames = [P.params(10 + i, o, d) for i, (o, d) in enumerate(parts)]
    host.board(P.stop(1))
    assert _replies(host.board(P.hello(2, 0, nq)), nq)[0][1] == P.HELLO_REPLY
    flipped = bytearray(frames[1])
    flipped[5] ^= 0x10 if flipped[5] ^ 0x10 else 0x20
    disturbed = {
        "lost": frames[:1] + frames[2:],
        "repeated": frames[:2] + frames[1:],
        "swapped": frames[:1] + [frames[2], frames[1]] + frames[3:],
        "last first": frames[-1:] + frames[:-1][:1] + frames[2:],
        "corrupted": frames[:1] + [bytes(flipped)] + frames[1:],
        "cut": frames[:1] + [frames[1][:9] + b"\x00"] + frames[1:],
        "sensors between": frames[:2] + [P.sensors(90, 0, [0, 0, 0], [0, 0, 0], ref)] + frames[2:],
        "hello between": frames[:2] + [P.hello(91, 0, nq)] + frames[2:],
    }
    applied = 0
    for what, stream in disturbed.items():
        events = host.board(b"".join(stream))
        replies = _replies(events, nq)
        assert P.PARAMS_REPLY not in [r[1] for r in replies] and 4 not in [e for e, _ in events], what
        assert any(r[1] == P.ERROR and r[3]["code"] in (P.E_PIECE, 1, 2, 6) for r in replies), what
        if what == "hello between":
            applied = 0  # HELLO restarts the count of applied blocks
        replies = _replies(host.board(P.params_frames(30, block, nq)), nq)
        applied += 1
        assert replies[-1][1] == P.PARAMS_REPLY and replies[-1][3] == {"result": 0, "applied": applied}, what
        assert bytes.fromhex(host.ask("staged", b"")) == block, what
    o_last = parts[-1][0]
    for offset, data in ((0, b""), (0, bytes(P.piece_max(nq) + 1)), (params_size - 1, b"\x01\x02"), (0xFFFF, b"\x01")):
        (r,) = _replies(host.board(P.params(50, offset, data)), nq)
        assert r[1] == P.ERROR and r[3]["code"] == 6, (offset, len(data))
    # a piece neither at 0 nor where the block so far ends: E_PIECE, nothing staged counts
    (r,) = _replies(host.board(P.params(51, o_last, parts[-1][1])), nq)
    assert r[1] == P.ERROR and r[3]["code"] == P.E_PIECE
    # the buffer lent again (the HAL's wait loop, at each sample) holds no block: a block's second piece is refused
    host.board(P.params_frames(60, block, nq)[: len(P.params(60, *parts[0]))])  # the first piece: taken
    assert host.ask("stage", b"") == "OK"
    (r,) = _replies(host.board(P.params(62, *parts[1])), nq)
    assert r[1] == P.ERROR and r[3]["code"] == P.E_PIECE
    assert host.ask("stage", b"") == "OK"  # and none of a byte: a piece at offset 1 is refused too
    (r,) = _replies(host.board(P.params(63, 1, parts[0][1][1:])), nq)
    assert r[1] == P.ERROR and r[3]["code"] == P.E_PIECE
    host.board(P.stop(52))


def test_c_board_link_status_reports_each_event_once(host, nq, params_size):
    """COMMAND's link status (protocol.ST_*, pmpm_link.h) names what happened since the COMMAND before, once
    (exact bit sets, no tolerance): ST_RESTART on the first sample after HELLO and on no later one, a rejected
    frame's ST_FRAME_ERROR and an applied block's ST_PARAMS on the next COMMAND only; nothing else set."""

    def status(seq, sample):
        return _link_status(host, nq, seq, sample)

    host.board(P.stop(1))
    assert _replies(host.board(P.hello(2, 0, nq, 250)), nq)[0][1] == P.HELLO_REPLY
    assert status(3, 0) == P.ST_RESTART
    assert status(4, 1) == 0
    assert status(5, 2) == 0
    (r,) = _replies(host.board(P.frame(0x42, 6, b"")), nq)  # an unknown type: rejected
    assert r[1] == P.ERROR
    assert status(7, 3) == P.ST_FRAME_ERROR
    assert status(8, 4) == 0
    block = struct.pack("<I", 0) + bytes(params_size - 4)  # link_host.c applies a block whose first u32 is 0
    r = _replies(host.board(P.params_frames(9, block, nq)), nq)[-1]
    assert r[1] == P.PARAMS_REPLY and r[3]["result"] == 0
    assert status(30, 5) == P.ST_PARAMS
    assert status(31, 6) == 0
    host.board(P.stop(32))


def test_c_board_rearm(host, nq):
    """REARM (protocol v6): refused before HELLO (E_NOT_RUNNING, naming the frame) and with a body (E_LENGTH); in a
    session answered by REARM_REPLY with the HAL's result (link_host.c: the frame's sequence number's low bit), and
    ST_REARMED on the next COMMAND only when a latch ended (result 1), once; a REARM that ended nothing sets nothing."""

    def status(seq, sample):
        return _link_status(host, nq, seq, sample)

    host.board(P.stop(1))
    (r,) = _replies(host.board(P.rearm(3)), nq)
    assert r[1] == P.ERROR and (r[3]["code"], r[3]["type"], r[3]["seq"]) == (P.E_NOT_RUNNING, P.REARM, 3)
    assert _replies(host.board(P.hello(4, 0, nq)), nq)[0][1] == P.HELLO_REPLY
    (r,) = _replies(host.board(P.frame(P.REARM, 5, b"x")), nq)
    assert r[1] == P.ERROR and (r[3]["code"], r[3]["type"]) == (6, P.REARM)
    assert status(6, 0) == P.ST_RESTART | P.ST_FRAME_ERROR
    events = host.board(P.rearm(7))
    assert [e for e, _ in events] == [5] and _replies(events, nq)[0][1:] == (P.REARM_REPLY, 7, {"result": 1})
    assert status(8, 1) == P.ST_REARMED
    assert status(9, 2) == 0
    (r,) = _replies(host.board(P.rearm(10)), nq)
    assert (r[1], r[3]) == (P.REARM_REPLY, {"result": 0})
    assert status(11, 3) == 0
    host.board(P.stop(12))


def test_c_board_names_each_malformed_frame_exactly(host, nq):
    """The parser's error code (pmpm_link.h PMPM_LINK_E_*) for each way a frame can be malformed, exactly: a zero
    inside a COBS block (E_COBS 2), frames that decode to 0, 1 and header + 1 bytes (E_LENGTH 6: shorter than a
    header and CRC), a whole frame with its CRC off by one (E_CRC 1); and a frame whose CRC holds but whose type or
    body does not (E_TYPE 5, E_LENGTH): the ERROR carries that frame's type and sequence number."""
    host.board(P.stop(1))
    good = P.frame(P.STOP, 9, b"")
    m = cobs.decode(good[:-1])
    cases = [
        (b"\x03\x01\x00", 2),  # a code byte promising two data bytes, the delimiter after one
        (cobs.encode(b"") + b"\x00", 6),
        (cobs.encode(b"\x01") + b"\x00", 6),
        (cobs.encode(m[:5]) + b"\x00", 6),
        (cobs.encode(m[:-2] + struct.pack("<H", (P.crc16(m[:-2]) + 1) & 0xFFFF)) + b"\x00", 1),
    ]
    for data, code in cases:
        (r,) = _replies(host.board(data), nq)
        assert r[1] == P.ERROR and r[3]["code"] == code, (data.hex(), r)
    # a frame that passes its CRC but not its type's checks: the ERROR names the frame's own type and sequence number
    for typ, seq, body, code in ((P.STOP, 0x1234, b"x", 6), (0x42, 0x0A0B, b"", 5), (P.HELLO, 0xBEEF, b"", 6)):
        (r,) = _replies(host.board(P.frame(typ, seq, body)), nq)
        assert r[1] == P.ERROR and (r[3]["code"], r[3]["type"], r[3]["seq"]) == (code, typ, seq), r
    assert _replies(host.board(good), nq)[0][1] == P.STOP_REPLY


def test_link_parser_seeded_random(tmp_path, gen):
    exe = cc_build(tmp_path, gen, "link_random.c")
    proc = subprocess.run([str(exe), "300000", "11"], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout
    c = {k: int(v) for k, v in re.findall(r"(\w+) (\d+)", proc.stdout)}
    assert c["frames"] == 300000 and c["violations"] == 0 and c["resync_failures"] == 0 and c["bitflip_escapes"] == 0
    assert c["accepted"] > 140000 and c["rejected"] > 140000
    assert c["false_accepts"] < 0.001 * c["corrupted"]  # CRC-16: about 2^-16 of the structural corruptions
    # a parameter block in pieces: 30,000 blocks, about half disturbed (a piece lost, repeated, swapped, one bit
    # flipped, cut, a SENSORS between two pieces): none of those completes, every completed block is the one sent
    assert c["blocks"] == 30000 and c["blocks_intact"] > 14000 and c["blocks_disturbed"] > 14000
    assert c["disturbed_applied"] == 0 and c["block_mismatches"] == 0 and c["block_resync_failures"] == 0


def test_link_parser_libfuzzer(tmp_path, gen, params_size):
    from .test_hardening import need_libfuzzer, run_libfuzzer

    exe = cc_build(tmp_path, gen, "fuzz_link.c", cc="clang", extra=need_libfuzzer(tmp_path))
    corpus = tmp_path / "corpus"
    corpus.mkdir()
    (corpus / "seed").write_bytes(P.hello(1, 0, 2) + P.sensors(2, 0, [0, 0, 0], [0, 0, 0], [[0, 0]] * 4) + P.stop(3))
    (corpus / "params").write_bytes(
        P.hello(1, 0, 2)
        + P.params_frames(2, bytes(params_size), 2)
        + P.sensors(30, 0, [0, 0, 0], [0, 0, 0], [[0, 0]] * 4)
    )
    (corpus / "rearm").write_bytes(
        P.rearm(1) + P.hello(2, 0, 2) + P.rearm(3) + P.rearm(4) + P.sensors(5, 0, [0, 0, 0], [0, 0, 0], [[0, 0]] * 4)
    )
    run_libfuzzer(exe, corpus, 300_000, 1200, 3, tmp_path, 300)


# --- host timeout and options ----------------------------------------------------------------------


def test_host_times_out_with_a_clear_error():
    srv = TcpTransport.listen()
    client = socket.create_connection(srv.getsockname())  # a "board" that never answers
    tr = TcpTransport.accept(srv, 2.0)
    ses = Session(tr, 2, timeout=0.05, retries=3)
    t0 = time.monotonic()
    with pytest.raises(LinkError, match="sample 0: no valid reply from the board after 3 tries"):
        ses.step(0, [0, 0, 0], [0, 0, 0], [[0, 0]] * 4)
    assert 0.14 < time.monotonic() - t0 < 1.0 and ses.link_errors == 3
    client.sendall(b"\x05garbage\x00")  # garbage is counted, not fatal
    with pytest.raises(LinkError):
        ses.step(0, [0, 0, 0], [0, 0, 0], [[0, 0]] * 4)
    assert ses.link_errors >= 4
    client.close()
    tr.close()
    srv.close()


class _LossyBoard:
    """A transport into link_host.c's board session that loses the board's replies whose index is in ``lose``."""

    def __init__(self, host, lose=()):
        self.host, self.lose, self.n, self.inbox = host, set(lose), 0, b""

    def write(self, data: bytes) -> None:
        for _, raw in self.host.board(data):
            if self.n not in self.lose:
                self.inbox += raw
            self.n += 1

    def read(self, timeout: float) -> bytes:
        out, self.inbox = self.inbox, b""
        return out


def test_host_sends_a_block_in_pieces_and_starts_it_again_after_a_lost_reply(host, nq, params_size):
    """Session.params over link_host.c's board: the block in its pieces, each answered; when the answer to a piece is
    lost, the host sends the whole block again from offset 0 (the board took that piece: a repeat of it would be out
    of order) and the block is applied once, staged byte for byte; a board that never completes it is a LinkError."""
    block = struct.pack("<I", 0) + bytes((5 * i + 1) % 256 for i in range(params_size - 4))
    host.board(P.stop(1))
    tr = _LossyBoard(host, lose={3})  # 0: HELLO_REPLY, 1 and 2: the first two pieces, 3: the third's answer
    ses = Session(tr, nq, timeout=0.01, retries=3)
    assert ses.hello(0).n_q == nq
    assert ses.params(block) == {"result": 0, "applied": 1}
    assert ses.link_errors >= 1 and any("sent again" in e for e in ses.events)
    assert tr.n == 1 + 3 + len(P.pieces(block, nq))  # HELLO, three pieces, then the whole block again
    assert bytes.fromhex(host.ask("staged", b"")) == block
    tr.lose = set(range(tr.n, tr.n + 100))  # from now on every answer is lost
    with pytest.raises(LinkError, match="PARAMS: no valid reply from the board after 3 tries"):
        ses.params(block)
    host.board(P.stop(2))


def test_a_board_that_restarted_mid_session_is_named():
    """A board that answers a sample with "SENSORS before HELLO" after the handshake lost its session (a
    watchdog reset, a power cut): the error says so and where to read the cause."""
    srv = TcpTransport.listen()
    client = socket.create_connection(srv.getsockname())
    tr = TcpTransport.accept(srv, 2.0)
    ses = Session(tr, 2, timeout=0.2, retries=2)
    ses.in_session = True  # as after a HELLO
    client.sendall(P.frame(P.ERROR, 1, P.ERROR_BODY.pack(P.E_NOT_RUNNING, P.SENSORS, 1)) * 2)  # both tries
    with pytest.raises(LinkError, match=re.escape("sample 0: the board restarted since HELLO and lost the session")):
        ses.step(0, [0, 0, 0], [0, 0, 0], [[0, 0]] * 4)
    client.close()
    tr.close()
    srv.close()


@pytest.mark.parametrize(
    "opt,value",
    [
        ("scenario", "jump"),
        ("controller", "lqr"),
        ("board", "uno"),
        ("duration", "-1"),
        ("timeout", "x"),
        ("port", "/dev/nonexistent"),
        ("baud", "0"),
        ("period", "0.01"),
    ],
)
def test_bad_option_is_refused_in_one_line(opt, value, capsys):
    """Refused before any work: one line naming the option, exit 2 (the period: a sine too fast for the
    reference limits)."""
    from pmpm_codegen.cli import main

    assert main(["pil", "--gen", str(ROOT / "generated"), "--scenario", "sine", f"--{opt}", value]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and (f"--{opt}" in err or "reference_rate_max" in err), err


@pytest.mark.parametrize(
    "args,match",
    [
        (["--params-at", "1"], "--params-at needs --params"),
        (["--params", "no/such.toml"], "--params: 'no/such.toml': cannot read"),
        (["--params", "configs/default.toml", "--params-at", "-2"], "--params-at"),
    ],
)
def test_bad_params_option_is_refused_in_one_line(args, match, capsys):
    from pmpm_codegen.cli import main

    assert main(["pil", "--gen", str(ROOT / "generated"), *args]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and match in err, err


# --- under QEMU --------------------------------------------------------------------------------------


def need_firmware_tools():
    missing = pil.missing_tools(None)
    if missing:
        if REQUIRE_FW:
            pytest.fail(f"{', '.join(missing)} required (PMPM_REQUIRE_FIRMWARE=1)")
        pytest.skip(f"{', '.join(missing)} not installed")


@pytest.fixture(scope="module")
def fw_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("fw")


@pytest.fixture(scope="module")
def stm32_elf(fw_dir, gen):
    need_firmware_tools()
    return pil.build_firmware(gen, fw_dir, progress=lambda m: None)


@pytest.fixture(scope="module")
def host_build(gen, request, tmp_path_factory):
    """The session's build of generated/, or a build of the freshly rendered folder."""
    if gen == ROOT / "generated":
        return request.getfixturevalue("build_dir")
    from pmpm_codegen.build import build

    return build(gen, tmp_path_factory.mktemp("host"), run_tests=False, progress=lambda m: None)


def test_pil_step_matches_the_float_sil(stm32_elf, gen, host_build, tmp_path):
    r = pil.run_pil(
        gen,
        host_build,
        None,
        "step",
        pil.PilOptions("arc", duration=2.0, elf=stm32_elf, json_path=tmp_path / "pil.json"),
        progress=lambda m: None,
    )
    assert r["samples"] == 801 and r["scored_samples"] == 401  # 2 s pre-roll + 2 s + 1
    assert r["link_errors"] == 0 and r["within_tolerance"], r
    assert r["max_duty_diff"] <= pil.DUTY_TOL
    for ax in ("roll", "pitch"):
        for k in ("L2_deg", "eM_deg", "eF_deg"):
            assert abs(r["metrics"][ax][k] - r["sil_metrics"][ax][k]) <= pil.METRIC_TOL_DEG
    ips = r["instructions_per_step"]
    assert 1000 < ips["typical"] <= ips["worst"] < 20000
    assert r["board_info"]["board"] == "stm32f4" and 0 < r["stack_bytes"] < 4096
    assert r["image"]["flash_bytes"] < 64 * 1024
    assert set(r) >= {
        "board",
        "metrics",
        "sil_metrics",
        "max_duty_diff",
        "instructions_per_step",
        "samples",
        "link_errors",
    }


def test_board_timeout_closes_the_valves(stm32_elf, nq):
    b = pil.Board(stm32_elf)
    try:
        ses = Session(b.transport, nq, timeout=1.0)
        ses.hello(0, 20)  # 20 ms of the board's clock
        ref = [[0.0] * nq] * 4
        c0 = ses.step(0, [0, 0, 0], [2e5, 2e5, 2e5], ref)
        assert not c0.link_status & P.ST_TIMEOUT
        time.sleep(1.0)
        c1 = ses.step(1, [0, 0, 0], [2e5, 2e5, 2e5], ref)
        assert c1.link_status & P.ST_TIMEOUT
        c2 = ses.step(2, [0, 0, 0], [2e5, 2e5, 2e5], ref)
        assert not c2.link_status & P.ST_TIMEOUT  # sticky until reported once
        assert ses.stop()["frame_errors"] == 0
    finally:
        b.close()


def test_board_reports_its_reset_cause_and_drives_the_watchdog(stm32_elf, nq, tmp_path):
    """The image runs with its watchdog and says why it started: QEMU 7.2 models neither the RCC (RCC_CSR
    reads 0: no flag, cause "unknown") nor the IWDG (never bites; the rule is tested on the host,
    tests/test_watchdog.py). QEMU logs the accesses to what it does not model (``-d unimp``; the IWDG's address
    is its "I2S2ext" there): the reset flags read and cleared first, no watchdog before the first step, then
    start, program (2,020 ms for the 2,000 ms link timeout asked under QEMU: /32, reload 2966), feed; a HELLO
    asking a longer timeout than the watchdog outlasts gets the longest (22,290 ms) and the next step programs
    22,310 ms (/256, reload 4095)."""
    log = tmp_path / "unimp.log"
    b = pil.Board(stm32_elf, extra=["-d", "unimp", "-D", str(log)])
    try:
        ses = Session(b.transport, nq, timeout=2.0)
        h = ses.hello(0, 0)
        assert (h.reset_cause, h.reset_flags, h.timeout_ms, h.watchdog_ms) == ("unknown", 0, 50, 70)
        assert ses.hello(0, 2000).watchdog_ms == 2020  # QEMU's board clock is 10.5x fast: a 2 s link timeout
        ref = [[0.0] * nq] * 4
        before = log.read_text() if log.exists() else ""
        for k in range(3):
            ses.step(k, [0, 0, 0], [2e5, 2e5, 2e5], ref)
        h2 = ses.hello(0, 60000)
        assert (h2.reset_cause, h2.timeout_ms, h2.watchdog_ms) == ("unknown", 22290, 22310)
        ses.step(0, [0, 0, 0], [2e5, 2e5, 2e5], ref)
        assert ses.stop()["frame_errors"] == 0
    finally:
        b.close()
    text = log.read_text()
    rcc = re.findall(
        r"^RCC: unimplemented device (read|write) +\(size 4, offset 0x(\w+)(?:, value 0x(\w+))?\)", text, re.M
    )
    assert rcc[:2] == [("read", "074", ""), ("write", "074", "01000000")]  # RCC_CSR read, then RMVF
    iwdg = r"^(?:IWDG|I2S2ext): unimplemented device write \(size 4, offset 0x(\w+), value 0x(\w+)\)"
    assert not re.search(iwdg, before, re.M)  # not started before the first step
    w = [(int(o, 16), int(v, 16)) for o, v in re.findall(iwdg, text, re.M)]
    kr, pr, rlr = 0x0, 0x4, 0x8
    assert w[:6] == [(kr, 0xCCCC), (kr, 0xAAAA), (kr, 0x5555), (pr, 3), (rlr, 2966), (kr, 0xAAAA)]
    assert w[6:8] == [(kr, 0xAAAA), (kr, 0xAAAA)]  # steps 1 and 2: fed
    assert w[8:12] == [(kr, 0xAAAA), (kr, 0x5555), (pr, 6), (rlr, 4095)]  # the new session's first step
    assert set(w[12:]) == {(kr, 0xAAAA)}  # then fed only: the step, and after STOP the safe steps


def scaled_kc_block(gen, factor: float) -> bytes:
    """The parameter block of the generated config with K_c scaled (everything else as generated)."""
    import json

    from pmpm_codegen.link import params as PB
    from pmpm_codegen.model import arc

    si = json.loads((gen / "manifest.json").read_text())["config"]
    nq = si["derived"]["n_q"]
    design = dict(si["design"], kc=[factor * k for k in si["design"]["kc"]])
    return PB.pack(arc.design_vector(design, nq), si["pid"], {"kind": "hold"}, "arc", nq)


def test_pil_params_mid_run_match_the_host_build(stm32_elf, gen, host_build):
    """A block (K_c x 0.8) sent over the link at 0.5 s: the board and the host float build that applied the
    same block at the same sample stay within the duty tolerance; without the block the loop differs."""
    from pmpm_codegen.sim.metrics import indexes
    from pmpm_codegen.sim.plant_config import load_plant_config
    from pmpm_codegen.sim.runner import Simulator
    from pmpm_codegen.sim.scenarios import scenario

    block = scaled_kc_block(gen, 0.8)
    r = pil.run_pil(
        gen,
        host_build,
        None,
        "step",
        pil.PilOptions("arc", duration=2.0, elf=stm32_elf, params=(block, 0.5, "K_c x 0.8")),
        progress=lambda m: None,
    )
    assert r["params"]["result"] == 0 and r["params"]["applied"] == 1 and r["params"]["sample"] == 400 + 100
    assert r["link_status_seen"] & P.ST_PARAMS and r["link_errors"] == 0
    assert r["within_tolerance"] and r["max_duty_diff_window"] <= pil.DUTY_TOL, r["metric_diff"]
    # the block mattered: the same loop without it ends elsewhere
    import dataclasses

    sim = Simulator(gen, host_build, "float")
    sc = dataclasses.replace(scenario("step"), duration=2.0)
    plain = indexes(sim.run(sc, "arc", load_plant_config(None, sim.si)), sim.si, sc.dither_window)
    assert max(abs(plain[ax]["L2_deg"] - r["sil_metrics"][ax]["L2_deg"]) for ax in ("roll", "pitch")) > 1e-3


def test_board_rejects_a_bad_block_and_runs_on(stm32_elf, gen, host_build, nq):
    """A block with a bad CRC and one with a negative gain are rejected (PARAMS_REPLY and the link status
    say so); the board's duties stay those of the unchanged host float controller; a good one then applies."""
    from pmpm_codegen.bindings import Library

    good = scaled_kc_block(gen, 0.8)
    bad_crc = good[:-1] + bytes([good[-1] ^ 0x01])
    neg = bytearray(good)
    neg[8:12] = struct.pack("<f", -1.0)  # the first design value
    neg[-2:] = struct.pack("<H", P.crc16(bytes(neg[:-2])))
    host_ctrl = Library.open(gen, host_build, "float").controller()
    b = pil.Board(stm32_elf)
    try:
        ses = Session(b.transport, nq, timeout=1.0)
        ses.hello(0, 0)
        ref = [[0.01 * (i == 0)] * nq for i in range(4)]
        y, p = [0.002, -0.001, 0.0], [2.1e5, 1.9e5, 2.0e5]
        worst = 0.0
        for k, blk in enumerate([None, bad_crc, bytes(neg), None]):
            if blk is not None:
                rep = ses.params(blk)
                assert rep == {"result": P.PARAMS_REJECTED, "applied": 0}
            c = ses.step(k, y, p, ref)
            assert bool(c.link_status & P.ST_PARAMS_REJECTED) == (blk is not None)
            d, st = host_ctrl.step(y, p, *ref)
            assert c.status == st
            worst = max(worst, float(np.max(np.abs(np.array(c.duty) - d))))
        assert worst <= pil.DUTY_TOL, worst
        assert ses.params(good) == {"result": 0, "applied": 1}
        assert ses.step(4, y, p, ref).link_status & P.ST_PARAMS
        assert ses.stop()["frame_errors"] == 0
    finally:
        b.close()


def test_board_rearms_a_latched_hold_over_the_link(stm32_elf, gen, host_build, nq):
    """The stuck pressure reading on the 1 Hz sine that latches the hold (tests/test_hold_latch.py), its controller
    inputs replayed to the board (SENSORS) and to the host float build side by side, with the same statuses on every
    sample and duties within the tolerance: the board's COMMAND says HOLD_LATCHED (with FAULT_HOLD, every duty 0)
    from the host's latched sample on; a REARM between two samples (Session.rearm) ends it, True, and the next
    COMMAND has ST_REARMED and no HOLD_LATCHED, as the host's after pmpm_ctrl_rearm; a second REARM is False and
    changes nothing (the host re-armed once). REARM before HELLO is refused (E_NOT_RUNNING)."""
    from pmpm_codegen.bindings import Library
    from pmpm_codegen.shared import Status

    from .test_hold_latch import _stuck_run

    inputs = []
    _stuck_run(host_build, inputs=inputs)
    lib = Library.open(gen, host_build, "float")
    host_ctrl = lib.controller()
    latched, hold = int(Status.HOLD_LATCHED), int(Status.FAULT_HOLD)
    b = pil.Board(stm32_elf)
    try:
        ses = Session(b.transport, nq, timeout=2.0)
        with pytest.raises(LinkError, match="REARM"):
            Session(b.transport, nq, timeout=0.5, retries=1).rearm()
        ses.hello(0, 0)
        worst, k_latch, k = 0.0, None, 0
        for k, (theta, p, *ref) in enumerate(inputs):
            c = ses.step(k, theta, p, [r[:nq] for r in ref])
            d, st = host_ctrl.step(theta, p, *ref)
            assert c.status == st, (k, hex(c.status), hex(st))
            worst = max(worst, float(np.max(np.abs(np.array(c.duty) - d))))
            if st & latched:
                assert st & hold and not any(c.duty)
                k_latch = k if k_latch is None else k_latch
                if k >= k_latch + 20:
                    break
        assert k_latch is not None, "the host float build did not latch on these inputs"
        assert ses.rearm() is True and lib.lib.pmpm_ctrl_rearm(host_ctrl.state) == 1
        assert ses.rearm() is False
        for j, (theta, p, *ref) in enumerate(inputs[k + 1 : k + 40], start=k + 1):
            c = ses.step(j, theta, p, [r[:nq] for r in ref])
            d, st = host_ctrl.step(theta, p, *ref)
            assert c.status == st and not st & latched, (j, hex(c.status), hex(st))
            assert bool(c.link_status & P.ST_REARMED) == (j == k + 1)
            worst = max(worst, float(np.max(np.abs(np.array(c.duty) - d))))
        assert worst <= pil.DUTY_TOL, worst
        assert ses.stop()["frame_errors"] == 0
    finally:
        b.close()


def test_firmware_replay_over_the_link_on_netduinoplus2(stm32_elf, fw_dir, gen, host_build):
    """`firmware --board netduinoplus2`: the replay (forced, closed loop with a sensor fault, rejected and
    stress samples) over the serial link into the STM32F405 image matches the host double build."""
    from pmpm_codegen.firmware import run_firmware
    from pmpm_codegen.firmware.tools import DUTY_TOL

    r = run_firmware(gen, fw_dir, host_build, progress=lambda m: None, n_closed=320, n_forced=10, board="netduinoplus2")
    assert r["ok"] and r["board"] == "netduinoplus2" and r["elf"].endswith("pmpm_fw_stm32f4.elf")
    assert r["max_abs_diff"] <= DUTY_TOL and r["comparison"]["rejected_samples_safe"]
    assert r["replay"]["segments"]["rejected"] > 0 and r["replay"]["segments"]["stress"] > 0
    assert {"link", "HAL (STM32F4)", "controller+model (libpmpm_controller.a)"} <= set(
        r["size"]["per_component"]["flash"]
    )
    ips = r["instructions_per_step"]
    # the static bound is an upper bound of the measured high water; it is reached exactly where the replay runs the
    # deepest path (the observer's restart after a rejected burst, out of line: 644 of 644 B)
    assert 1000 < ips["typical"] <= ips["worst"] < 20000
    assert r["stack_bytes"] >= r["stack"]["measured_high_water_bytes"] > 0


def test_pil_board_program_matches_the_host_reference(stm32_elf, gen, host_build):
    """--board-program: the step's reference as the board's own program (a block after HELLO, its t0 moved by
    the pre-roll); the board ignores the frames' reference and the loop still matches the host float build."""
    # 3 s: the step starts at 1 s and reaches 1.7 deg by 3 s, so a board that used the frames' zeros would fail the
    # indexes
    r = pil.run_pil(
        gen,
        host_build,
        None,
        "step",
        pil.PilOptions("arc", duration=3.0, elf=stm32_elf, board_program=True),
        progress=lambda m: None,
    )
    assert r["reference"] == "board program" and r["link_status_seen"] & P.ST_PARAMS
    assert r["within_tolerance"] and r["max_duty_diff_window"] <= pil.DUTY_TOL and r["link_errors"] == 0
    with pytest.raises(InputError, match="no firmware program"):
        pil.run_pil(
            gen,
            host_build,
            None,
            "sine",
            pil.PilOptions("arc", duration=1.0, elf=stm32_elf, board_program=True),
            progress=lambda m: None,
        )
