"""The firmware: the generated controller cross-built for the Cortex-M4F and run under QEMU.

`pmpm-codegen firmware` end to end (pmpm_codegen/firmware/): the replayed closed-loop inputs give the same commands
as the host double build within DUTY_TOL (1e-3 absolute in duty; measured 4.8e-5 with the fault detection reworked,
9.6e-5 before), the status bits that must agree do, there is no soft-double or double-libm symbol, and issue 10's
budget holds (tools.BUDGET: controller and model at most 20 KiB of flash, static RAM + worst-case stack at most 1.5
KiB, at most 3,500 instructions per pmpm_ctrl_step in the worst case measured). Skipped without arm-none-eabi-gcc,
newlib and qemu-system-arm, unless PMPM_REQUIRE_FIRMWARE=1 (CI): then it fails.

Also, on the host build: the C reference generator against pmpm_codegen/sim/trajectory.py (1e-12),
and pmpm_powf (the float build's pow) against double pow.
"""

from __future__ import annotations

import ctypes.util
import json
import math
import os
import re
import shutil
import subprocess
from pathlib import Path

import cffi
import numpy as np
import pytest

from pmpm_codegen import firmware as fw
from pmpm_codegen.cli import main
from pmpm_codegen.export.render import reference_program
from pmpm_codegen.sim.trajectory import sinusoid, smooth_step, smoothstep7

from .conftest import GENERATED  # PMPM_GENERATED honoured

ROOT = Path(__file__).resolve().parent.parent

REQUIRED = os.environ.get("PMPM_REQUIRE_FIRMWARE") == "1"


def _need_toolchain():
    missing = fw.missing_tools()
    if missing:
        msg = f"Cortex-M toolchain missing: {', '.join(missing)} ({fw.INSTALL})"
        if REQUIRED:
            pytest.fail(msg + "; PMPM_REQUIRE_FIRMWARE=1")
        pytest.skip(msg)


@pytest.fixture(scope="module")
def report(tmp_path_factory, build_dir):
    _need_toolchain()
    out = tmp_path_factory.mktemp("firmware")
    rep = fw.run_firmware(
        GENERATED, out / "m4f", host_build_dir=build_dir, json_path=out / "firmware.json", progress=lambda m: None
    )
    rep["_json"] = str(out / "firmware.json")
    return rep


# --- the firmware under QEMU -------------------------------------------------------------------------


def test_commands_match_the_host_double_build(report):
    c = report["comparison"]
    assert report["max_abs_diff"] <= fw.DUTY_TOL, (report["max_abs_diff"], c["max_abs_diff_per_segment"])
    assert c["status_mismatches"] == [], c["status_mismatches"]
    assert c["rejected_samples_safe"]
    # the limit bits may flip only rarely (a value on its limit to float precision)
    flips = sum(len(v) for v in c["status_limit_bit_flips"].values())
    assert flips <= 0.02 * report["replay"]["samples"], c["status_limit_bit_flips"]
    assert report["ok"]


def test_telemetry_is_a_rig_log(report):
    """The board's telemetry (pmpm_hal_report) reads back as a rig log: one row per sample, the readings the
    controller got (the replay's float32 inputs, exactly) and its duties."""
    from pmpm_codegen.firmware.replay import Replay
    from pmpm_codegen.ident import logs

    log = logs.read(report["telemetry_log"], "rig")
    rep = Replay.read(report["replay"]["file"], report["replay"]["params"]["bytes"])
    assert len(log) == rep.n == report["replay"]["samples"]
    np.testing.assert_array_equal(log["sample"], np.arange(rep.n))
    for col, x in (("roll", rep.theta[:, 0]), ("pitch", rep.theta[:, 1]), ("p1", rep.p[:, 0]), ("p3", rep.p[:, 2])):
        np.testing.assert_array_equal(log[col], x.astype(float))  # NaN readings included (rejected samples)
    assert np.all((log["u_in1"] >= 0) & (log["u_in1"] <= 1))
    # the runtime parameter blocks: the corrupted one flagged in its sample's status, the other not
    pa = report["replay"]["params"]
    assert sorted(rep.params) == [pa["applied_at"], pa["rejected_at"]]
    st = log["status"].astype(int)
    assert st[pa["rejected_at"]] & 0x1000 and not st[pa["applied_at"]] & 0x1000


def test_the_board_applies_the_runtime_block(report, build_dir):
    """The block (K_c, K2 halved) changed the law on the board as on the host: the duties after it agree with the
    host that applied it (the comparison passed) and differ from a host that did not by 10x the tolerance."""
    from pmpm_codegen.bindings import Library
    from pmpm_codegen.firmware.replay import Replay, host_commands

    pa = report["replay"]["params"]
    rep = Replay.read(report["replay"]["file"], pa["bytes"])
    lib = Library.open(GENERATED, build_dir, "double")
    with_block, _ = host_commands(lib, lib.manifest["config"], rep)
    without, _ = host_commands(lib, lib.manifest["config"], Replay(rep.theta, rep.p, rep.segment))
    k = pa["applied_at"]
    assert np.max(np.abs(with_block[:k] - without[:k])) == 0.0
    assert np.max(np.abs(with_block[k : k + 50] - without[k : k + 50])) > 10 * fw.DUTY_TOL
    assert report["comparison"]["max_abs_diff_per_segment"]["closed_loop"] <= fw.DUTY_TOL


def test_the_replay_covers_every_segment_and_forces_the_costly_path(report):
    segs = report["replay"]["segments"]
    assert segs["closed_loop"] >= 400 and segs["rejected"] >= 6 and segs["forced"] >= 20 and segs["stress"] >= 100
    # every inlet valve active and unchoked (host double run) in at least half of the forced samples: the
    # forced samples fall in the detector's arming time (DET_ARM), so the law runs and its command is out
    assert report["replay"]["forced_all_inlets_active_unchoked"] >= segs["forced"] // 2
    ips = report["instructions_per_step"]
    assert ips["forced_costly_path"]["n"] == report["replay"]["forced_all_inlets_active_unchoked"]
    # and those samples ran the whole step (law and detection): as costly as the closed loop's median
    assert ips["forced_costly_path"]["median"] >= 0.9 * ips["closed_loop"]["median"], ips


def test_single_precision_end_to_end(report):
    """No __aeabi_d* (software double) and no double libm call, in the objects or the image."""
    assert report["soft_double_symbols"] == []
    assert report["symbols"]["undefined_in_objects"] == [] and report["symbols"]["linked_in_image"] == []
    assert set(report["symbols"]["float_libm_used"]) <= {
        "sinf",
        "cosf",
        "sqrtf",
        "powf",
        "tanhf",
        "expf",
        "logf",
        "fabsf",
        "atan2f",
        "floorf",
        "fmodf",
    }


def test_budget(report):
    """The issue's budget (issue 10; the runtime parameter code is linked into this image: main.c applies the
    replay's blocks), met with the controller library link-time optimised (PMPM_FIRMWARE_LTO): at most 3,500
    instructions a step (the exact block-trace count of every replayed step: worst 2,810), the controller and
    model at most 20 KiB (18,338 B), RAM + stack at most 1.5 KiB (576 + 712 = 1,288 B). configs/twisted_rpy.toml:
    test_rpy_option.py.
    If it fails, the numbers are in the report (do not loosen it here); the report's budget_met says the same."""
    assert report["flash_bytes"] < 32 * 1024, report["size"]
    assert report["size"]["per_component"]["flash"][fw.CONTROLLER_MODEL] <= fw.BUDGET["controller_model_flash_bytes"], (
        report["size"]
    )
    assert report["ram_total_bytes"] <= fw.BUDGET["ram_total_bytes"], (report["ram_bytes"], report["stack_bytes"])
    ips = report["instructions_per_step"]
    assert ips["worst_upper_bound"] <= fw.BUDGET["instructions_worst"], ips
    assert all(report["budget_met"].values()), report["budget_met"]
    assert ips["typical"] <= ips["worst"]


def test_the_controller_is_link_time_optimised_and_charged_in_full(report):
    """With LTO the controller's code comes from ltrans objects: the map charges them to the controller, so
    nothing lands in "other", and pmpm_ctrl_step stays a function of its own (main, not LTO code, calls it)."""
    per = report["size"]["per_component"]["flash"]
    assert "other" not in per, per
    assert per[fw.CONTROLLER_MODEL] > 0.6 * report["flash_bytes"], per
    assert report["stack"]["static"]["pmpm_ctrl_step"]["bytes"] > 0


def test_stack_analysis_is_complete_and_bounds_the_measurement(report):
    static = report["stack"]["static"]
    assert static["Reset_Handler"]["complete"] and static["pmpm_ctrl_step"]["complete"], static
    # the step's path (main -> pmpm_ctrl_step) is one of those the worst case covers
    assert static["Reset_Handler"]["bytes"] > static["pmpm_ctrl_step"]["bytes"], static
    # the frames of the link-time optimised code are those GCC wrote at the link (.ltrans .su), not a guess
    assert static["pmpm_ctrl_step"]["frame_source"][0] == ".su", static["pmpm_ctrl_step"]
    assert 0 < report["stack"]["measured_high_water_bytes"] <= report["stack_bytes"]


def test_the_two_instruction_counts_agree(report):
    """QEMU icount + SysTick (one tick = 40 instructions) against summed translation blocks (exact)."""
    cc = report["instructions_per_step"]["cross_check"]
    assert len(cc["exact"]) >= 30
    assert cc["max_abs_difference"] <= report["instructions_per_step"]["resolution"] + 20, cc
    # the law (the CasADi step, inlined into pmpm_ctrl_step by LTO) is most of the costliest step
    split = cc["split_of_the_costliest_traced"]
    assert split.get("pmpm_ctrl_step", 0) > 0.8 * sum(split.values()), split


def test_json_report(report):
    data = json.loads(Path(report["_json"]).read_text())
    for key in (
        "flash_bytes",
        "ram_bytes",
        "stack_bytes",
        "instructions_per_step",
        "soft_double_symbols",
        "max_abs_diff",
    ):
        assert key in data
    assert isinstance(data["flash_bytes"], int) and isinstance(data["max_abs_diff"], float)
    assert {"typical", "worst", "method"} <= set(data["instructions_per_step"])


def test_cmake_presets_configure(tmp_path):
    """generated/CMakePresets.json: the host and firmware presets configure (build folders elsewhere)."""
    presets = json.loads((GENERATED / "CMakePresets.json").read_text())
    assert {p["name"] for p in presets["configurePresets"]} == {"host", "firmware"}

    def configure(name):
        gen = ["-G", "Ninja"] if shutil.which("ninja") else []
        proc = subprocess.run(
            ["cmake", "--preset", name, "-B", str(tmp_path / name), *gen], cwd=GENERATED, capture_output=True, text=True
        )
        assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
        return (tmp_path / name / "CMakeCache.txt").read_text()

    configure("host")
    _need_toolchain()
    cache = configure("firmware")
    assert "arm-none-eabi-cortex-m4f.cmake" in cache
    assert re.search(r"^PMPM_USE_FLOAT(:\w+)?=1$", cache, re.M)
    assert re.search(r"^CMAKE_C_COMPILER:\w+=.*arm-none-eabi-gcc$", cache, re.M)


def test_missing_toolchain_is_one_clear_line(monkeypatch, capsys, tmp_path):
    monkeypatch.setattr(shutil, "which", lambda name: None)
    rc = main(["firmware", "--gen", str(GENERATED), "--build-dir", str(tmp_path / "fw")])
    err = capsys.readouterr().err.strip()
    assert rc == 1
    assert len(err.splitlines()) == 1 and "gcc-arm-none-eabi" in err and "qemu-system-arm" in err


# --- host builds: the C reference generator and pmpm_powf ---------------------------------------------


def test_c_trajectory_matches_python(lib):
    ffi, c = lib.ffi, lib.lib
    nq = lib.n_q
    out = ffi.new(f"pmpm_real[{4 * nq}]")
    f4 = ffi.new("pmpm_real[4]")
    start, goal, amp, phase = (
        [0.01, -0.02, 0.0][:nq],
        [0.1, -0.07, 0.02][:nq],
        [0.05, 0.02, 0.01][:nq],
        [0.3, -1.0, 2.0][:nq],
    )
    worst = 0.0
    for s in np.linspace(-0.2, 1.2, 141):
        c.pmpm_traj_smoothstep7(s, f4)
        worst = max(worst, float(np.max(np.abs(np.array(ffi.unpack(f4, 4)) - smoothstep7(s)))))
    for t in np.linspace(-0.5, 4.0, 901):
        c.pmpm_traj_smooth_step(t, start, goal, 1.5, 0.2, out)
        worst = max(
            worst,
            float(
                np.max(np.abs(np.array(ffi.unpack(out, 4 * nq)).reshape(4, nq) - smooth_step(t, start, goal, 1.5, 0.2)))
            ),
        )
        c.pmpm_traj_sinusoid(t, amp, 2.5, phase, out)
        worst = max(
            worst,
            float(np.max(np.abs(np.array(ffi.unpack(out, 4 * nq)).reshape(4, nq) - sinusoid(t, amp, 2.5, phase)))),
        )
    # the programs of pmpm_traj_eval, and the firmware's own program
    prog = reference_program(lib.manifest["config"])
    for kind, code in (("smooth_step", 1), ("sinusoid", 2), ("hold", 0)):
        p = dict(prog, kind=kind, start=start, goal=goal, amplitude=amp, phase=phase, period=2.5)
        traj = ffi.new(
            "pmpm_traj_t *",
            {
                "kind": code,
                "start": start,
                "goal": goal,
                "rise_time": p["rise_time"],
                "t0": p["t0"],
                "amplitude": amp,
                "period": p["period"],
                "phase": phase,
            },
        )
        for t in np.linspace(0.0, 3.0, 301):
            c.pmpm_traj_eval(traj, t, out)
            worst = max(
                worst,
                float(np.max(np.abs(np.array(ffi.unpack(out, 4 * nq)).reshape(4, nq) - fw.program_reference(p, t)))),
            )
    assert worst <= 1e-12, worst


def _powf(build_dir):
    ffi = cffi.FFI()
    ffi.cdef("float pmpm_powf(float x, float y);")
    return ffi.dlopen(str(build_dir / "libpmpm_float.so"))


def _ulps(got: float, want: float) -> float:
    return abs(got - want) / 2.0 ** (math.floor(math.log2(abs(want))) - 23)


def test_pmpm_powf_accuracy(build_dir):
    """Against double pow: the flow function's r^(1/kappa) on [P_cr, 1] and x^(-3/2) within 3 ulp;
    (4 |y log2 m| + 4) ulp in general (m: the mantissa in [1/sqrt 2, sqrt 2])."""
    lib = _powf(build_dir)
    rng = np.random.default_rng(5)
    cases = [
        (rng.uniform(0.5, 1.0, 20000), np.full(20000, 1 / 1.4), 3.0),
        (rng.uniform(0.01, 1.0, 20000), np.full(20000, -1.5), 3.0),
        (np.exp(rng.uniform(-80, 80, 20000)), rng.uniform(-1, 1, 20000), None),
        (np.exp(rng.uniform(-4, 4, 20000)), rng.uniform(-30, 30, 20000), None),
    ]
    for xs, ys, bound in cases:
        for x, y in zip(xs.astype(np.float32).tolist(), ys.astype(np.float32).tolist()):
            want = math.pow(x, y)
            if not 1.2e-38 < want < 3.4e38:
                continue
            err = _ulps(lib.pmpm_powf(x, y), want)
            if bound is None:
                e = math.floor(math.log2(x) + 0.5)
                limit = 4 * abs(y * (math.log2(x) - e)) + 4 + 2**-12 * abs(y * e)
            else:
                limit = bound
            assert err <= limit, (x, y, err, limit)


def test_pmpm_powf_special_cases(build_dir):
    """C99 Annex F results, as the host libm's powf gives them."""
    lib = _powf(build_dir)
    ffi = cffi.FFI()
    ffi.cdef("float powf(float x, float y);")
    libm = ffi.dlopen(ctypes.util.find_library("m"))
    vals = [0.0, -0.0, 1.0, -1.0, 2.0, -2.0, 0.5, -0.5, 3.0, -3.0, 1e-40, -1e-40, 1e30, math.inf, -math.inf, math.nan]
    ys = vals + [0.3, -0.3, 2.5, -2.5, 4.0, -4.0, 1.5, -1.5]
    for x in vals:
        for y in ys:
            got = lib.pmpm_powf(x, y)
            want = libm.powf(x, y)
            if math.isnan(want):
                assert math.isnan(got), (x, y, got)
            elif want == 0.0 or math.isinf(want):
                assert got == want and math.copysign(1, got) == math.copysign(1, want), (x, y, got, want)
            else:
                assert abs(got - want) <= 3e-7 * abs(want), (x, y, got, want)


def test_pmpm_sincosf_accuracy(build_dir):
    """Against double sin and cos at the float argument (absolute error, units of 2^-24): the platform
    angles and the reference program's phases 2 pi t / T up to 65536 rad within 2 (measured 1.55), larger
    arguments (whole turns taken off first) within 8 (measured 5.9 up to 1e8); NaN and +-inf give NaN."""
    ffi = cffi.FFI()
    ffi.cdef(
        "typedef struct { float s; float c; } pmpm_sincos_t; pmpm_sincos_t pmpm_sincosf(float x);"
        "float pmpm_sinf(float x); float pmpm_cosf(float x);"
    )
    lib = ffi.dlopen(str(build_dir / "libpmpm_float.so"))
    rng = np.random.default_rng(7)
    for lo, hi, bound in (
        (-0.8, 0.8, 2.0),
        (-20.0, 20.0, 2.0),
        (0.0, 65536.0, 2.0),
        (-65536.0, 0.0, 2.0),
        (65536.0, 1e6, 8.0),
        (1e6, 1e8, 8.0),
        (-1e8, -1e6, 8.0),
    ):
        for x in rng.uniform(lo, hi, 20000).astype(np.float32).tolist():
            r = lib.pmpm_sincosf(x)
            err = max(abs(r.s - math.sin(x)), abs(r.c - math.cos(x))) / 2.0**-24
            assert err <= bound, (x, r.s, r.c, err)
            assert lib.pmpm_sinf(x) == r.s and lib.pmpm_cosf(x) == r.c
    for x in (math.nan, math.inf, -math.inf):
        r = lib.pmpm_sincosf(x)
        assert math.isnan(r.s) and math.isnan(r.c), x
    assert lib.pmpm_sinf(0.0) == 0.0 and lib.pmpm_cosf(0.0) == 1.0


def test_firmware_sources_are_generated():
    for rel in (
        "firmware/main.c",
        "firmware/hal_qemu_replay.c",
        "firmware/startup_cm4.c",
        "firmware/mps2_an386.ld",
        "include/pmpm_hal.h",
        "include/pmpm_trajectory.h",
        "src/pmpm_trajectory.c",
        "src/pmpm_math.c",
        "CMakePresets.json",
    ):
        assert (GENERATED / rel).is_file(), rel
    assert (ROOT / "cmake" / "arm-none-eabi-cortex-m4f.cmake").is_file()
    tc = (ROOT / "cmake" / "arm-none-eabi-cortex-m4f.cmake").read_text()
    assert "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard" in tc


def test_the_soft_double_check_reads_the_code_of_fat_lto_objects(tmp_path):
    """The per-object check reads the machine code (readelf), so a double multiplication in a fat LTO object
    is caught, and the IR's builtin references (fmaf of -ffp-contract) are not mistaken for calls."""
    _need_toolchain()
    from pmpm_codegen.firmware.image import _undefined_in_objects

    src = tmp_path / "d.c"
    src.write_text(
        "double twice(double x);\ndouble twice(double x) { return 1.5 * x; }\n"
        "float fused(float a, float b, float c);\nfloat fused(float a, float b, float c) { return a * b + c; }\n"
    )
    obj = tmp_path / "d.c.obj"
    subprocess.run(
        [
            "arm-none-eabi-gcc",
            "-mcpu=cortex-m4",
            "-mthumb",
            "-mfpu=fpv4-sp-d16",
            "-mfloat-abi=hard",
            "-O2",
            "-ffp-contract=fast",
            "-flto",
            "-ffat-lto-objects",
            "-c",
            str(src),
            "-o",
            str(obj),
        ],
        check=True,
    )
    und = _undefined_in_objects([str(obj)])
    assert "__aeabi_dmul" in und and "fmaf" not in und, und
