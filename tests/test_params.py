"""The runtime parameter block (templates/include/pmpm_params.h.j2, templates/src/pmpm_params.c.j2,
pmpm_codegen/link/params.py).

(a) pack / unpack round trip, the CRC against crcmod, the C accepts the host's block;
(b) every kind of bad block is rejected with PMPM_STATUS_PARAMS_REJECTED and changes nothing;
(c) a closed loop whose design changes at t = 1 s by a block matches, from then on, a controller
    generated from a config with that design (the K_c of the tuned design x 0.8) to float tolerance;
(d) a seeded random fuzz of pmpm_params_apply (10^5 blocks) under ASan + UBSan.
(e) libFuzzer on pmpm_params_apply and the steps after it (fuzz_params.c), ASan + UBSan, 2 x 10^5 runs.
"""

from __future__ import annotations

import json
import math
import os
import re
import struct
import subprocess
from pathlib import Path

import crcmod.predefined
import numpy as np
import pytest

from pmpm_codegen.link import params
from pmpm_codegen.model import arc

from .conftest import GENERATED

ROOT = Path(__file__).resolve().parent.parent
REJECTED = 0x1000


def f32(xs):
    return [struct.unpack("<f", struct.pack("<f", float(x)))[0] for x in xs]


def program_step(nq, start, goal, t0):
    return {
        "kind": "smooth_step",
        "start": list(start),
        "goal": list(goal),
        "rise_time": 1.0,
        "t0": t0,
        "amplitude": [0.0] * nq,
        "period": 1.0,
        "phase": [0.0] * nq,
        "fade": 1.0,
    }


class Board:
    """A controller and a reference program of the double library, and pmpm_params_apply on them."""

    def __init__(self, lib):
        self.lib, self.ffi = lib.lib, lib.ffi
        self.ctrl = lib.controller()
        self.prog = self.ffi.new("pmpm_traj_t *")

    def apply(self, block: bytes) -> int:
        return int(
            self.lib.pmpm_params_apply(self.ctrl.state, self.prog, self.ffi.from_buffer("uint8_t[]", block), len(block))
        )

    def snapshot(self):
        return bytes(self.ffi.buffer(self.ctrl.state)), bytes(self.ffi.buffer(self.prog))

    def values(self):
        s, p = self.ctrl.state, self.prog
        return (
            list(s.design),
            list(s.pid_gains),
            int(s.mode),
            int(p.kind),
            list(p.start),
            list(p.goal),
            p.rise_time,
            p.period,
            p.fade,
            int(p.n_sines),
        )


def test_pack_unpack_round_trip_and_crc(lib, si):
    nq = si["derived"]["n_q"]
    design = arc.design_vector(si["design"], nq)
    prog = {
        "kind": "multisine",
        "start": [0.01, -0.02],
        "period": 20.0,
        "fade": 2.0,
        "n_sines": 3,
        "harmonic": [1, 3, 7],
        "sine_amplitude": [[0.01, 0.02], [0.005, 0.0], [0.0, 0.01]],
        "sine_phase": [[0.1, 0.2], [0.3, 0.4], [0.5, 0.6]],
    }
    block = params.pack(design, si["pid"], prog, "drc", nq)
    assert len(block) == params.size(nq, len(design)) == lib.lib.PMPM_PARAMS_SIZE
    assert struct.unpack("<H", block[-2:])[0] == crcmod.predefined.mkCrcFun("crc-ccitt-false")(block[:-2])
    assert crcmod.predefined.mkCrcFun("crc-ccitt-false")(b"123456789") == 0x29B1
    u = params.unpack(block, len(design))
    assert (
        u["version"] == lib.lib.PMPM_PARAMS_VERSION and u["n_q"] == nq and u["length"] == len(block) and u["mode"] == 1
    )
    assert u["design"] == f32(design) and u["pid_gains"] == f32(si["pid"][k] for k in params.PID_KEYS)
    assert u["program"]["kind"] == 3 and u["program"]["n_sines"] == 3 and u["program"]["start"] == f32([0.01, -0.02])
    assert u["program"]["sine_amplitude"][1] == f32([0.005, 0.0]) and u["program"]["harmonic"][:4] == [
        1.0,
        3.0,
        7.0,
        0.0,
    ]
    assert params.pack(u["design"], u["pid_gains"], u["program"], u["mode"], nq) == block
    with pytest.raises(ValueError, match="CRC"):
        params.unpack(block[:-1] + bytes([block[-1] ^ 1]), len(design))
    # the C takes it, every value as float32 sent
    b = Board(lib)
    assert b.apply(block) == 0
    d, g, mode, kind, start, *_, n_sines = b.values()
    assert (
        d == f32(design)
        and g == u["pid_gains"]
        and mode == 1
        and kind == 3
        and n_sines == 3
        and start == f32([0.01, -0.02])
    )
    assert list(b.prog.sine_phase[2]) == f32([0.5, 0.6])
    assert b.apply(params.from_config(si)) == 0 and b.values()[2] == 0


def corrupt(block: bytes, at: int, data: bytes, reseal: bool = True) -> bytes:
    b = bytearray(block)
    b[at : at + len(data)] = data
    if reseal:
        b[-2:] = struct.pack("<H", params.crc16(bytes(b[:-2])))
    return bytes(b)


def test_bad_blocks_rejected_and_nothing_changes(lib, si):
    nq = si["derived"]["n_q"]
    design = arc.design_vector(si["design"], nq)
    nd = len(design)
    ws = si["derived"]["workspace"]
    good_prog = program_step(nq, [0.0] * nq, [0.5 * ws[0][1], 0.5 * ws[1][0]], 0.2)
    good = params.pack([x * 0.9 for x in design], si["pid"], good_prog, "arc", nq)
    off_design, off_pid = 8, 8 + 4 * nd
    off_start = off_pid + 20 + 4
    kc = 4 * lib.lib.PMPM_DESIGN_KC
    nan = struct.pack("<f", math.nan)
    bad = {
        "wrong version": corrupt(good, 0, b"\x02"),
        "wrong n_q": corrupt(good, 1, bytes([nq + 1])),
        "wrong length field": corrupt(good, 2, struct.pack("<H", len(good) - 4)),
        "short": good[:-10],
        "long": good + b"\x00\x00",
        "empty": b"",
        "bad CRC": corrupt(good, 20, b"\x55", reseal=False),
        "CRC flipped": good[:-1] + bytes([good[-1] ^ 0x80]),
        "NaN design": corrupt(good, off_design + 4 * 5, nan),
        "Inf PID gain": corrupt(good, off_pid + 4, struct.pack("<f", math.inf)),
        "negative PID gain": corrupt(good, off_pid, struct.pack("<f", -1.0)),
        "zero K_c": corrupt(good, off_design + kc, struct.pack("<f", 0.0)),
        "negative gamma": corrupt(good, off_design + 4 * lib.lib.PMPM_DESIGN_GAMMA_P, struct.pack("<f", -1e-3)),
        "pressure filter above 1": corrupt(
            good, off_design + 4 * lib.lib.PMPM_DESIGN_PRESSURE_FILTER, struct.pack("<f", 1.5)
        ),
        "mode 3": corrupt(good, 4, struct.pack("<I", 3)),
        "kind 4": corrupt(good, off_pid + 20, struct.pack("<I", 4)),
        "NaN start": corrupt(good, off_start, nan),
        "goal outside the workspace": params.pack(
            design, si["pid"], program_step(nq, [0.0] * nq, [1.1 * ws[0][1], 0.0], 0.2), 0, nq
        ),
        "start outside the workspace": params.pack(
            design, si["pid"], {**good_prog, "kind": "hold", "start": [0.0, 1.01 * ws[1][0]]}, 0, nq
        ),
        "sinusoid leaving the workspace": params.pack(
            design,
            si["pid"],
            {**good_prog, "kind": "sinusoid", "start": [0.5 * ws[0][1], 0.0], "amplitude": [0.6 * ws[0][1], 0.0]},
            0,
            nq,
        ),
        "multisine leaving the workspace": params.pack(
            design,
            si["pid"],
            {
                "kind": "multisine",
                "period": 10.0,
                "fade": 1.0,
                "n_sines": 2,
                "harmonic": [1, 2],
                "sine_amplitude": [[0.6 * ws[0][1], 0], [0.6 * ws[0][1], 0]],
                "sine_phase": [[0, 0], [0, 0]],
            },
            0,
            nq,
        ),
        "zero rise time": params.pack(design, si["pid"], {**good_prog, "rise_time": 0.0}, 0, nq),
        "negative period": params.pack(design, si["pid"], {**good_prog, "period": -1.0}, 0, nq),
        "zero fade": params.pack(design, si["pid"], {**good_prog, "fade": 0.0}, 0, nq),
        "too many sines": params.pack(design, si["pid"], {**good_prog, "n_sines": params.MAX_SINES + 1}, 0, nq),
    }
    b = Board(lib)
    assert b.apply(good) == 0
    theta0 = np.zeros(3)
    p0 = np.array(si["design"]["operating_point"]["pressure_gauge"])
    for _ in range(20):  # some state to keep: estimates, observer, filter
        b.ctrl.step(theta0 + 0.01, p0 * 1.1, [0.01] * nq, [0.0] * nq, [0.0] * nq, [0.0] * nq)
    before, values = b.snapshot(), b.values()
    for name, block in bad.items():
        assert b.apply(block) == REJECTED, name
        assert b.snapshot() == before, name
        assert b.values() == values, name
    # the controller still runs on the previous block, and a good one is still taken
    duty, status = b.ctrl.step(theta0 + 0.01, p0 * 1.1, [0.01] * nq, [0.0] * nq, [0.0] * nq, [0.0] * nq)
    assert np.all(np.isfinite(duty)) and status & 0x007 == 0
    assert b.apply(params.pack(design, si["pid"], good_prog, "arc", nq)) == 0 and b.values()[0] == f32(design)
    # the same law keeps the estimates (bumpless); another law resets them as pmpm_ctrl_set_mode does
    beta = list(b.ctrl.state.beta_tau)
    assert b.apply(params.pack(design, si["pid"], good_prog, "arc", nq)) == 0 and list(b.ctrl.state.beta_tau) == beta
    assert b.apply(params.pack(design, si["pid"], good_prog, "drc", nq)) == 0 and int(b.ctrl.state.mode) == 1
    assert list(b.ctrl.state.beta_tau) == si["derived"]["beta_tau_nominal"] and list(b.ctrl.state.design) == f32(design)


#: duties of the run with the block against the generated controller, from the switch on: the block carries
#: the design as float32 (relative rounding 6e-8), measured 2.8e-9
TOL_DUTY = 1e-6


def test_mid_run_change_matches_a_generated_controller(lib, si, tmp_path):
    from pmpm_codegen.bindings import Library
    from pmpm_codegen.build import build
    from pmpm_codegen.pipeline import generate, resolve
    from pmpm_codegen.reference import Reference, plant_rk4

    nq = si["derived"]["n_q"]
    Ts = si["control"]["sample_time"]
    design_a = arc.design_vector(si["design"], nq)
    # config B: the committed config with explicit K_c = 0.8 x the tuned one ([gains] kc overrides the design)
    text = (ROOT / "configs" / "default.toml").read_text()
    kc_b = [0.8 * k for k in si["design"]["kc"]]
    cfg = tmp_path / "kc08.toml"
    cfg.write_text(text.replace("[gains]\n", "[gains]\nkc = [{}]\n".format(", ".join(repr(k) for k in kc_b)), 1))
    design_b = arc.design_vector(resolve(cfg).si["design"], nq)
    changed = [i for i in range(len(design_a)) if design_a[i] != design_b[i]]
    kc0 = lib.lib.PMPM_DESIGN_KC
    assert changed == list(range(kc0, kc0 + nq))  # only K_c differs
    gen_b = generate(cfg, tmp_path / "gen_b").out
    lib_b = Library.open(gen_b, build(gen_b, tmp_path / "build_b", run_tests=False, progress=lambda m: None), "double")

    ws = si["derived"]["workspace"]
    goal1 = [0.6 * ws[0][1], 0.4 * ws[1][0]]
    goal2 = [-0.3 * ws[0][1], 0.5 * ws[1][1]]
    a = Board(lib)
    assert a.apply(params.pack(design_a, si["pid"], program_step(nq, [0.0] * nq, goal1, 0.1), "arc", nq)) == 0
    block_b = params.pack(design_b, si["pid"], program_step(nq, goal1, goal2, 1.2), "arc", nq)
    ctrl_b = lib_b.controller()
    assert list(ctrl_b.state.design) == design_b  # its own generated vector (no symbol interposition)
    unchanged = lib.controller()  # the same run without the block's design (the check is not vacuous)

    ref = Reference(si)
    p0 = np.array(si["design"]["operating_point"]["pressure_gauge"])
    x = np.concatenate([np.zeros(6), p0])
    u = np.zeros(6)
    rbuf = a.ffi.new("pmpm_real[]", 4 * nq)
    k_switch, n = int(round(1.0 / Ts)), int(round(3.0 / Ts))
    worst, worst_unchanged = 0.0, 0.0
    for k in range(n):
        t = k * Ts
        if k == k_switch:
            assert a.apply(block_b) == 0
            # B takes over A's state at the switch, with its own (generated) design vector
            own = list(ctrl_b.state.design)
            lib_b.ffi.memmove(ctrl_b.state, a.ffi.buffer(a.ctrl.state), a.ffi.sizeof("pmpm_ctrl_t"))
            for i, v in enumerate(own):
                ctrl_b.state.design[i] = v
            lib.ffi.memmove(unchanged.state, a.ffi.buffer(a.ctrl.state), a.ffi.sizeof("pmpm_ctrl_t"))
            for i, v in enumerate(design_a):
                unchanged.state.design[i] = v
        lib.lib.pmpm_traj_eval(a.prog, t, rbuf)
        r = np.array(a.ffi.unpack(rbuf, 4 * nq)).reshape(4, nq)
        theta, p = x[0:3].copy(), x[6:9].copy()
        duty, st = a.ctrl.step(theta, p, *r)
        if k >= k_switch:
            duty_b, st_b = ctrl_b.step(theta, p, *r)
            duty_u, _ = unchanged.step(theta, p, *r)
            assert st == st_b, (k, st, st_b)
            worst = max(worst, float(np.max(np.abs(duty - duty_b))))
            worst_unchanged = max(worst_unchanged, float(np.max(np.abs(duty - duty_u))))
        for _ in range(10):
            x = plant_rk4(ref, x, u, Ts / 10)
        u = duty
    print(f"max |duty - generated| from the switch: {worst:.3g}; against the unchanged design: {worst_unchanged:.3g}")
    assert worst < TOL_DUTY, worst
    assert worst_unchanged > 100 * TOL_DUTY, worst_unchanged
    assert np.all(np.abs(np.degrees(x[0:nq] - goal2)) < 0.2), np.degrees(x[0:nq])


def test_params_fuzz_under_asan_ubsan(tmp_path):
    from .test_hardening import SOURCES, need

    si = json.loads((GENERATED / "manifest.json").read_text())["config"]
    ws = si["derived"]["workspace"][: si["derived"]["n_q"]]
    lo, hi = (",".join(repr(float(w[i])) for w in ws) for i in (0, 1))
    san = ["-fsanitize=address,undefined", "-fno-omit-frame-pointer", "-fno-sanitize-recover=all"]
    probe = subprocess.run(
        ["cc", *san, "-x", "c", "-", "-o", str(tmp_path / "probe")],
        input="int main(void){return 0;}\n",
        capture_output=True,
        text=True,
    )
    if probe.returncode != 0:
        need("cc-with-sanitizers")
    exe = tmp_path / "params_random"
    cmd = [
        "cc",
        "-O1",
        "-g",
        *san,
        "-DPMPM_USE_FLOAT=0",
        f"-I{GENERATED / 'include'}",
        f"-DWS_LO={lo}",
        f"-DWS_HI={hi}",
        str(ROOT / "pmpm_codegen" / "csrc" / "params_random.c"),
        *map(str, SOURCES),
        "-lm",
        "-o",
        str(exe),
    ]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-3000:]
    env = {**os.environ, "ASAN_OPTIONS": "detect_leaks=0"}
    proc = subprocess.run([str(exe), "100000", "2024"], capture_output=True, text=True, timeout=300, env=env)
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-3000:]
    assert "runtime error" not in proc.stderr and "AddressSanitizer" not in proc.stderr
    counts = {k: int(v) for k, v in re.findall(r"(\w+) (\d+)", proc.stdout.strip().splitlines()[-1])}
    assert counts["blocks"] == 100000 and counts["violations"] == 0
    assert counts["accepted"] > 20000 and counts["rejected"] > 50000 and counts["crc_kept"] > 5000


def test_params_libfuzzer(tmp_path):
    """libFuzzer on pmpm_params_apply and the law a block loads (pmpm_codegen/csrc/fuzz_params.c): a rejected
    block changes nothing, an accepted one never makes the step break hostile.h's contract."""
    from .test_hardening import compile_harness, need_libfuzzer, run_libfuzzer

    exe = compile_harness(tmp_path, "fuzz_params.c", cc="clang", extra=need_libfuzzer(tmp_path))
    si = json.loads((GENERATED / "manifest.json").read_text())["config"]
    corpus = tmp_path / "corpus"
    corpus.mkdir()
    # seeds: the generated config's block (flags 0: as it is), and a PID-law block with the header and CRC rewritten
    (corpus / "arc").write_bytes(b"\x00" + params.from_config(si))
    (corpus / "pid").write_bytes(
        b"\x03" + params.from_config(si, mode="pid") + struct.pack("<14d", *([0.0] * 3 + [2e5] * 3 + [0.0] * 8))
    )
    run_libfuzzer(exe, corpus, 200_000, 1200, 5, tmp_path, 900)


def test_set_mode_loads_each_laws_generated_design_vector(lib):
    """pmpm_ctrl_set_mode: the PID mode's vector is the ARC's with its own entries (design_pid_index/_value in the
    C), the ARC and DRC modes the ARC's; entry for entry as the generator designed them (its manifest)."""
    si = lib.manifest["config"]
    nq = si["derived"]["n_q"]
    c = lib.controller()
    for mode, key in ((2, "design_pid"), (0, "design"), (1, "design"), (2, "design_pid")):
        lib.lib.pmpm_ctrl_set_mode(c.state, mode)
        np.testing.assert_array_equal(c.field("design"), arc.design_vector(si.get(key, si["design"]), nq))


# --- one table for the layout (issue 18 item 3) ------------------------------------------------------------------

#: the block's fields the C knows from its own declarations: pmpm_ctrl_t's member (float build) of the two vectors,
#: the header fields' and the CRC's C types; the program's fields are pmpm_traj_t's members of the same names
C_OWN_SIZE = {
    "version": "sizeof(uint8_t)",
    "n_q": "sizeof(uint8_t)",
    "length": "sizeof(uint16_t)",
    "mode": "sizeof(((pmpm_ctrl_t *)0)->mode)",
    "design": "sizeof(((pmpm_ctrl_t *)0)->design)",
    "pid_gains": "sizeof(((pmpm_ctrl_t *)0)->pid_gains)",
    "crc": "sizeof(uint16_t)",
}


def header_offsets() -> dict[str, int]:
    text = (GENERATED / "include" / "pmpm_params.h").read_text()
    return {m.group(1).lower(): int(m.group(2)) for m in re.finditer(r"#define PMPM_PARAMS_OFF_(\w+) (\d+)u\b", text)}


def test_the_table_the_struct_and_the_c_agree(tmp_path):
    """params_layout.FIELDS, the struct layout of link/params.py, the generated header's PMPM_PARAMS_SIZE and
    PMPM_PARAMS_OFF_* and the C's own declarations agree, exactly (integers): a C program (the float build, where
    pmpm_real is the wire's float32) prints, for every field, the header's offset and the field's size from the
    C's own types (pmpm_ctrl_t's design and pid_gains, pmpm_traj_t's members for the program, whose offsets
    relative to kind are the block's too); the fields tile the block without a gap."""
    from pmpm_codegen.export import render
    from pmpm_codegen.link import params_layout as L

    si = json.loads((GENERATED / "manifest.json").read_text())["config"]
    nq = si["derived"]["n_q"]
    nd = arc.design_size(nq)
    table = L.offsets(nq, nd)
    size = table.pop("size")
    header = (GENERATED / "include" / "pmpm_params.h").read_text()
    assert header_offsets() == table
    assert int(re.search(r"#define PMPM_PARAMS_SIZE (\d+)u", header).group(1)) == size == params.size(nq, nd)
    assert params.layout(nq, nd).size + 2 == size and render.MULTISINE_MAX == L.MAX_SINES == params.MAX_SINES
    u = params.unpack(params.pack([0.0] * nd, [0.0] * 5, {}), nd)
    assert list(u) == [f.name for f in L.BODY if not f.program] + ["program"]
    assert list(u["program"]) == [f.name for f in L.BODY if f.program] and L.FIELDS[-1].name == "crc"

    lines = []
    for f in L.FIELDS:
        own = C_OWN_SIZE.get(f.name, f"sizeof(((pmpm_traj_t *)0)->{f.name})")
        rel = f"offsetof(pmpm_traj_t, {f.name}) - offsetof(pmpm_traj_t, kind)" if f.program else "0"
        macro = "PMPM_PARAMS_OFF_" + f.name.upper()
        lines.append(f'    printf("{f.name} %u %u %u\\n", (unsigned){macro}, (unsigned)({own}), (unsigned)({rel}));')
    src = tmp_path / "layout.c"
    src.write_text(
        '#include <stddef.h>\n#include <stdio.h>\n#include "pmpm_params.h"\n\nint main(void)\n{\n'
        + "\n".join(lines)
        + '\n    printf("size %u\\n", (unsigned)PMPM_PARAMS_SIZE);\n    return 0;\n}\n'
    )
    exe = tmp_path / "layout"
    proc = subprocess.run(
        [
            "cc",
            "-std=c99",
            "-Wall",
            "-Werror",
            "-DPMPM_USE_FLOAT=1",
            f"-I{GENERATED / 'include'}",
            str(src),
            "-o",
            str(exe),
        ],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    rows = [
        ln.split() for ln in subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout.splitlines()
    ]
    assert rows[-1] == ["size", str(size)]
    c = {name: tuple(map(int, rest)) for name, *rest in rows[:-1]}
    assert list(c) == [f.name for f in L.FIELDS]
    ends = [off + own for off, own, _ in c.values()]
    assert [off for off, _, _ in c.values()] == [0] + ends[:-1] and ends[-1] == size  # no gap, no overlap
    assert {name: off for name, (off, _, _) in c.items()} == table
    for f in L.FIELDS:
        if f.program:
            assert c[f.name][0] - c["kind"][0] == c[f.name][2], f.name


def test_every_value_is_at_its_header_offset(si):
    """A block with a distinct value in every slot: each field read at the generated header's offset (its own
    wire type) is unpack's value of that name, bit for bit."""
    from pmpm_codegen.link import params_layout as L

    nq = si["derived"]["n_q"]
    nd = arc.design_size(nq)
    ms = params.MAX_SINES
    prog = {
        "kind": "multisine",
        "n_sines": 7,
        "start": [1.5, 2.5],
        "goal": [3.5, 4.5],
        "rise_time": 5.5,
        "t0": 6.5,
        "amplitude": [7.5, 8.5],
        "period": 9.5,
        "phase": [10.5, 11.5],
        "fade": 12.5,
        "harmonic": [100.0 + h for h in range(ms)],
        "sine_amplitude": [[200.0 + 2 * h + j for j in range(nq)] for h in range(ms)],
        "sine_phase": [[400.0 + 2 * h + j for j in range(nq)] for h in range(ms)],
    }
    block = params.pack([1000.0 + i for i in range(nd)], [2000.0 + i for i in range(5)], prog, "pid", nq)
    u = params.unpack(block, nd)
    off = header_offsets()
    d = L.dims(nq, nd)
    for f in L.FIELDS:
        n = L.count(f, d)
        got = list(struct.unpack_from(f"<{n}{L.TYPES[f.type][0]}", block, off[f.name]))
        if f.name == "crc":
            assert got == [params.crc16(block[: off["crc"]])]
            continue
        want = (u["program"] if f.program else u)[f.name]
        flat = [x for row in want for x in row] if len(f.shape) > 1 else want if f.shape else [want]
        assert got == flat, f.name
    assert u["mode"] == 2 and u["program"]["kind"] == 3 and u["program"]["n_sines"] == 7


def test_the_layout_check_rejects_a_wrong_offset(tmp_path):
    """pmpm_params.c's compile-time check: a header whose offset of one field disagrees with the size of the
    field before it (in the C's own macros) does not compile; the generated one does."""
    header = (GENERATED / "include" / "pmpm_params.h").read_text()
    src = GENERATED / "src" / "pmpm_params.c"
    for name, shift in (("", 0), ("GOAL", 4), ("SINE_PHASE", -4), ("CRC", 4)):
        inc = tmp_path / f"inc{name}"
        inc.mkdir()
        text = header
        if name:
            m = re.search(rf"#define PMPM_PARAMS_OFF_{name} (\d+)u", header)
            text = header.replace(m.group(0), f"#define PMPM_PARAMS_OFF_{name} {int(m.group(1)) + shift}u")
            assert text != header
        (inc / "pmpm_params.h").write_text(text)
        proc = subprocess.run(
            ["cc", "-std=c99", "-fsyntax-only", f"-I{inc}", f"-I{GENERATED / 'include'}", str(src)],
            capture_output=True,
            text=True,
        )
        if name:
            assert proc.returncode != 0 and "params_layout_check" in proc.stderr, name
        else:
            assert proc.returncode == 0, proc.stderr[-2000:]


def test_a_program_on_the_workspace_edge_is_accepted_one_ulp_beyond_refused(lib_float, si):
    """The workspace check of the block's program (pmpm_params.c inside: lo <= c - r and c + r <= hi) at its edges,
    in the float build (pmpm_real is the wire's float32, so a value can sit exactly on the edge): a smooth step from
    the lower corner to the upper corner (float32 of the generated workspace) is applied; one float32 step beyond
    either corner, on either channel, is refused."""
    nq = si["derived"]["n_q"]
    ws = lib_float.manifest["config"]["derived"]["workspace"][:nq]
    lo = np.array([w[0] for w in ws], np.float32)
    hi = np.array([w[1] for w in ws], np.float32)
    design = arc.design_vector(si["design"], nq)
    board = Board(lib_float)

    def result(start, goal):
        block = params.pack(
            design, si["pid"], program_step(nq, [float(x) for x in start], [float(x) for x in goal], 0.2), 0, nq
        )
        return board.apply(block)

    assert result(lo, hi) == 0 and result(hi, lo) == 0
    for j in range(nq):
        below, above = lo.copy(), hi.copy()
        below[j] = np.nextafter(lo[j], np.float32(-np.inf))
        above[j] = np.nextafter(hi[j], np.float32(np.inf))
        assert result(below, hi) == REJECTED and result(lo, above) == REJECTED, j


def test_a_block_for_a_board_holding_fewer_sines(si):
    """params.for_board (the host's block in the layout a board declares in HELLO_REPLY, e.g. the STM32F4 link image
    without the multisine's sines): equal, byte for byte, to the block packed in that layout; a CRC fault and a
    wrong length field carried over; a multisine of more sines than the board holds refused."""
    nq = si["derived"]["n_q"]
    design = arc.design_vector(si["design"], nq)
    prog = {"kind": "smooth_step", "start": [0.0, 0.0], "goal": [0.02, -0.01], "rise_time": 2.0, "t0": 1.0}
    full = params.pack(design, si["pid"], prog, "drc", nq)
    for s in (0, 3, params.MAX_SINES):
        want = params.pack(design, si["pid"], prog, "drc", nq, max_sines=s)
        assert params.board_sines(nq, len(design), len(want)) == s
        assert params.for_board(full, len(want)) == want
        bad = full[:-1] + bytes([full[-1] ^ 0x01])  # a CRC bit flipped: still one bit off in the board's layout
        got = params.for_board(bad, len(want))
        assert got[:-2] == want[:-2] and struct.unpack("<H", got[-2:])[0] ^ struct.unpack("<H", want[-2:])[0] == 0x0100
    off = bytearray(full)
    struct.pack_into("<H", off, 2, 1234)  # a wrong length field stays wrong
    assert struct.unpack_from("<H", params.for_board(bytes(off), params.size(nq, len(design), 0)), 2)[0] == 1234
    ms = {"kind": "multisine", "period": 20.0, "fade": 2.0, "n_sines": 1, "harmonic": [1]}
    ms.update(sine_amplitude=[[0.01, 0.0]], sine_phase=[[0.0, 0.0]])
    block = params.pack(design, si["pid"], ms, "arc", nq)
    with pytest.raises(ValueError, match="at most 0 sines"):
        params.for_board(block, params.size(nq, len(design), 0))
    assert params.for_board(block, params.size(nq, len(design), 1)) == params.pack(
        design, si["pid"], ms, "arc", nq, max_sines=1
    )
    with pytest.raises(ValueError, match="fits no multisine"):
        params.for_board(block, params.size(nq, len(design), 0) + 1)
