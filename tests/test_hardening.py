"""Hostile inputs, sanitizers and static analysis of the generated controller.

- seeded random harness (pmpm_codegen/csrc/random_inputs.c): 10^6 hostile and valid samples through
  pmpm_ctrl_step, double and float builds; every contract of pmpm_codegen/csrc/hostile.h holds, and the
  controller accepts valid samples again after every burst;
- the same harness under AddressSanitizer + UndefinedBehaviorSanitizer (10^5 samples);
- libFuzzer (pmpm_codegen/csrc/fuzz_controller.c) with ASan+UBSan, 10^6 runs, when clang's fuzzer runtime is here;
- valgrind memcheck of the ctest unit test, cppcheck of the handwritten C, and the strict warning
  set (-Wconversion -Wdouble-promotion -Wshadow on top of -Wall -Wextra -Wpedantic) with -Werror.
Tools that are missing skip their test unless PMPM_REQUIRE_TOOLS=1 (CI sets it).
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from .conftest import GENERATED

ROOT = Path(__file__).resolve().parent.parent
GEN = GENERATED  # PMPM_GENERATED honoured (tests/conftest.py)
CDIR = ROOT / "pmpm_codegen" / "csrc"
#: the controller as the firmware links it (every generated source but the simulator's plant)
SOURCES = sorted(p for p in (GEN / "src").glob("*.c") if p.name not in ("pmpm_plant.c", "pmpm_sim.c"))
STRICT = ["-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-Wconversion", "-Wdouble-promotion", "-Wshadow"]


def need(tool: str) -> str:
    path = shutil.which(tool)
    if path is None:
        if os.environ.get("PMPM_REQUIRE_TOOLS") == "1":
            pytest.fail(f"{tool} is required (PMPM_REQUIRE_TOOLS=1) but not installed")
        pytest.skip(f"{tool} not installed")
    return path


#: clang's libFuzzer with ASan and UBSan, every finding fatal
LIBFUZZER = ["-fsanitize=fuzzer,address,undefined", "-fno-sanitize-recover=all"]


def need_libfuzzer(tmp_path: Path) -> list[str]:
    """The libFuzzer flags, after checking that clang links a fuzz target (skip, or fail under PMPM_REQUIRE_TOOLS=1)."""
    need("clang")
    probe = subprocess.run(
        ["clang", *LIBFUZZER, "-x", "c", "-", "-o", str(tmp_path / "probe")],
        input="#include <stdint.h>\n#include <stddef.h>\nint LLVMFuzzerTestOneInput(const uint8_t*d,size_t "
        "n){(void)d;(void)n;return 0;}\n",
        capture_output=True,
        text=True,
    )
    if probe.returncode != 0:
        need("clang-fuzzer-runtime-missing")
    return LIBFUZZER


def run_libfuzzer(exe: Path, corpus: Path, runs: int, max_len: int, seed: int, tmp_path: Path, timeout: float) -> None:
    """Run a fuzz target for `runs` inputs (crash artifacts into tmp_path); assert it finished them all cleanly."""
    proc = subprocess.run(
        [
            str(exe),
            f"-runs={runs}",
            f"-max_len={max_len}",
            f"-seed={seed}",
            f"-artifact_prefix={tmp_path}/",
            str(corpus),
        ],
        capture_output=True,
        text=True,
        timeout=timeout,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    m = re.search(r"Done (\d+) runs", proc.stderr)
    assert m and int(m.group(1)) >= runs


def limits() -> list[str]:
    si = json.loads((GEN / "manifest.json").read_text())["config"]
    d = si["derived"]
    lo, hi = si["limits"]["pressure_reject"]

    def arr(xs):
        return ",".join(repr(float(x)) for x in xs)

    return [
        f"-DANGLE_REJECT={d['angle_reject']!r}",
        f"-DP_REJECT_LO={lo!r}",
        f"-DP_REJECT_HI={hi!r}",
        f"-DBP_LO={arr(d['beta_p_min'])}",
        f"-DBP_HI={arr(d['beta_p_max'])}",
        f"-DBT_LO={arr(d['beta_tau_min'])}",
        f"-DBT_HI={arr(d['beta_tau_max'])}",
    ]


def compile_harness(tmp: Path, main_c: str, cc: str = "cc", extra=(), use_float: int = 0) -> Path:
    exe = tmp / f"{Path(main_c).stem}_{cc}_{use_float}_{abs(hash(tuple(extra)))}"
    cmd = [
        cc,
        "-O2",
        "-g",
        f"-DPMPM_USE_FLOAT={use_float}",
        f"-I{GEN / 'include'}",
        f"-I{CDIR}",
        *limits(),
        *extra,
        str(CDIR / main_c),
        *map(str, SOURCES),
        "-lm",
        "-o",
        str(exe),
    ]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return exe


def parse(out: str) -> dict:
    return {k: int(v) for k, v in re.findall(r"(\w+) (\d+)", out.strip().splitlines()[-1])}


@pytest.mark.parametrize("use_float", [0, 1])
def test_million_hostile_inputs(tmp_path, use_float):
    exe = compile_harness(tmp_path, "random_inputs.c", use_float=use_float)
    proc = subprocess.run([str(exe), "1000000", "12345"], capture_output=True, text=True, timeout=600)
    counts = parse(proc.stdout)
    assert proc.returncode == 0, proc.stdout[-3000:]
    assert counts["inputs"] >= 1_000_000 and counts["violations"] == 0 and counts["failed_recoveries"] == 0
    assert counts["hostile"] > 100_000 and counts["rejected"] > 50_000 and counts["recoveries"] > 1000


def test_hostile_inputs_under_asan_ubsan(tmp_path):
    san = ["-fsanitize=address,undefined", "-fno-omit-frame-pointer", "-fno-sanitize-recover=all"]
    exe = compile_harness(tmp_path, "random_inputs.c", extra=san)
    proc = subprocess.run([str(exe), "100000", "7"], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-3000:]
    assert "runtime error" not in proc.stderr and "ERROR: AddressSanitizer" not in proc.stderr


def test_libfuzzer_million_runs(tmp_path):
    exe = compile_harness(tmp_path, "fuzz_controller.c", cc="clang", extra=need_libfuzzer(tmp_path))
    corpus = tmp_path / "corpus"
    corpus.mkdir()
    run_libfuzzer(exe, corpus, 1_000_000, 4096, 1, tmp_path, 1200)


def test_valgrind_memcheck_of_the_unit_test(build_dir):
    need("valgrind")
    proc = subprocess.run(
        ["valgrind", "--error-exitcode=3", "--leak-check=full", "-q", str(build_dir / "test_controller")],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]


def test_cppcheck_handwritten_c():
    need("cppcheck")
    files = [GEN / "src" / "pmpm_controller.c", GEN / "src" / "pmpm_model.c", GEN / "src" / "pmpm_plant.c"]
    proc = subprocess.run(
        [
            "cppcheck",
            "--enable=warning,style,performance,portability",
            "--error-exitcode=1",
            "--inline-suppr",
            "--std=c99",
            "-q",
            f"-I{GEN / 'include'}",
            *map(str, files),
        ],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]


@pytest.mark.parametrize("use_float", [0, 1])
def test_handwritten_c_is_clean_under_strict_warnings(tmp_path, use_float):
    for src in ("pmpm_controller.c", "pmpm_model.c", "pmpm_plant.c"):
        proc = subprocess.run(
            [
                "cc",
                *STRICT,
                f"-DPMPM_USE_FLOAT={use_float}",
                f"-I{GEN / 'include'}",
                "-c",
                str(GEN / "src" / src),
                "-o",
                str(tmp_path / f"{src}.o"),
            ],
            capture_output=True,
            text=True,
        )
        assert proc.returncode == 0, proc.stderr[-3000:]


def test_sanitized_build_ctest_and_equivalence(tmp_path):
    """ASan + UBSan on the ctest unit test and on the C-vs-reference check (the sanitized shared
    library loaded into Python with the sanitizer runtimes preloaded)."""
    from pmpm_codegen.build import build

    out = tmp_path / "san"
    build(
        GEN,
        out,
        run_tests=True,
        progress=lambda m: None,
        extra=["-DPMPM_SANITIZE=address;undefined", "-DCMAKE_BUILD_TYPE=Debug"],
    )
    runtimes = []
    for lib in ("libasan.so", "libubsan.so"):
        path = subprocess.run(["cc", f"-print-file-name={lib}"], capture_output=True, text=True).stdout.strip()
        assert os.path.isabs(path), f"{lib} not found"
        runtimes.append(path)
    env = {
        **os.environ,
        "LD_PRELOAD": " ".join(runtimes),
        "ASAN_OPTIONS": "detect_leaks=0",
        "UBSAN_OPTIONS": "halt_on_error=1:print_stacktrace=1",
    }
    import sys

    proc = subprocess.run(
        [sys.executable, "-m", "pmpm_codegen", "check", "--gen", str(GEN), "--build-dir", str(out), "--n", "200"],
        capture_output=True,
        text=True,
        env=env,
        timeout=900,
    )
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-3000:]
    assert "check: passed" in proc.stdout
    assert "runtime error" not in proc.stderr and "AddressSanitizer" not in proc.stderr
