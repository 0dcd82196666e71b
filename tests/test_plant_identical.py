"""The simulator's plant gives the same bits as before its speed work (issue 19, "a faster plant").

The committed campaigns (docs/campaign/*.json, docs/faults*.json, docs/results.*) sit on plants at the stability
wall, where a change in the last bit of the plant moves verdicts; so the plant's speed work (the spools' decay
computed once per step length, the stage states written once, host flags that cannot change a value: build.py's
HOST_CFLAGS) must leave every number as it was. The reference here is the plant as it was
(tests/plant/pmpm_plant_before.c: generated/src/pmpm_plant.c at 56b8be0, before the change) with today's other
generated sources, compiled as the host's Release build was then (``cc -O3 -DNDEBUG``, no other flag); it is
compared with the shipped host build (the ``lib`` fixture: CMake's host preset, the flags of today) for exact
equality (np.array_equal, no tolerance) of whole closed loops of every law on the paper's scenarios and an
envelope trajectory, and of the state after every period of a replay of random duties (every edge case of the
pulse timing: off, on, the minimum pulse, saturation). A deliberate change of the plant's numbers updates
tests/plant/pmpm_plant_before.c and says so, with the campaigns rerun.
"""

from __future__ import annotations

import shutil
import subprocess

import numpy as np
import pytest

from pmpm_codegen.bench.loop import _pwm_params
from pmpm_codegen.bindings import Library
from pmpm_codegen.sim.plant_config import load_plant_config
from pmpm_codegen.sim.runner import Simulator
from pmpm_codegen.sim.scenarios import fast_scenario, scenario

from .conftest import GENERATED, ROOT

BEFORE = ROOT / "tests" / "plant" / "pmpm_plant_before.c"
#: every array of a run's log (the controller's estimates too: they see the plant's every bit through the sensors)
FIELDS = ("t", "theta", "yd", "y", "p", "p_meas", "x_m", "duty", "status", "beta_p", "beta_tau", "z")


@pytest.fixture(scope="module")
def lib_before(tmp_path_factory):
    """Today's generated sources with the plant as it was, built as the host's Release build was (-O3 -DNDEBUG)."""
    out = tmp_path_factory.mktemp("plant_before")
    gen = out / "generated"
    shutil.copytree(GENERATED, gen)
    shutil.copyfile(BEFORE, gen / "src" / "pmpm_plant.c")
    so = out / "libpmpm_before.so"
    cmd = ["cc", "-O3", "-DNDEBUG", "-std=c99", "-fPIC", "-shared", "-DPMPM_USE_FLOAT=0", f"-I{gen / 'include'}"]
    cmd += [*map(str, sorted((gen / "src").glob("*.c"))), "-lm", "-o", str(so)]
    subprocess.run(cmd, check=True, capture_output=True)
    return Library(gen, so, "double")


def test_reference_is_the_plant_before():
    """The reference is another source than the shipped plant (else the test compares a build with itself)."""
    assert BEFORE.read_text() != (GENERATED / "src" / "pmpm_plant.c").read_text()
    assert "pmpm_exp(-h / tau)" in BEFORE.read_text()  # the decay computed at every step, as before


def _runs(si):
    for name in ("step", "sine", "dither", "disturbance"):
        yield scenario(name, period=10.0) if name == "sine" else scenario(name)
    yield fast_scenario("fast-step", si)


@pytest.mark.parametrize("law", ["arc", "drc", "pid"])
def test_closed_loops_bit_identical(lib, lib_before, law):
    """Whole closed loops (pmpm_sim_run) of ``law`` on the paper's four scenarios and the envelope's fast step:
    every logged array and the switch count exactly equal to the plant as it was."""
    new, old = Simulator.from_library(lib), Simulator.from_library(lib_before)
    plant = load_plant_config(si=new.si)
    for sc in _runs(new.si):
        a, b = new.run(sc, law, plant), old.run(sc, law, plant)
        assert a.switches == b.switches, sc.name
        assert a.aborted == b.aborted, sc.name
        for f in FIELDS:
            x, y = getattr(a, f), getattr(b, f)
            assert x.shape == y.shape and np.array_equal(x, y), f"{law} {sc.name}: {f} differs"


def test_random_duty_replay_bit_identical(lib, lib_before):
    """pmpm_plant_period over 3,000 periods of random duties (a quarter off, a quarter fully on, the rest over
    [-0.1, 1.1] with the minimum pulse's neighbourhood weighted in) and disturbances: the state and the levels
    after every period exactly equal to the plant as it was."""
    rng = np.random.default_rng(19)
    si = lib.manifest["config"]
    plant = load_plant_config(si=si)
    n = 3000
    duty = rng.uniform(-0.1, 1.1, (n, 6))
    pick = rng.uniform(size=(n, 6))
    duty[pick < 0.25] = 0.0
    duty[(pick >= 0.25) & (pick < 0.5)] = 1.0
    t_min = plant.valves["min_pulse"] / si["control"]["sample_time"]
    near = (pick >= 0.5) & (pick < 0.65)
    duty[near] = t_min * rng.uniform(0.3, 1.7, near.sum())
    d_p = rng.normal(0.0, 0.3, (n, 3))
    states = []
    for L in (lib, lib_before):
        ffi = L.ffi
        x = ffi.new("pmpm_real[]", L.lib.PMPM_PLANT_NX)
        for i, v in enumerate(si["design"]["operating_point"]["pressure_gauge"]):
            x[6 + i] = v
        level = ffi.new("pmpm_real[6]")
        params, pwm = _pwm_params(L, plant, si)
        cd, cp = ffi.new("pmpm_real[6]"), ffi.new("pmpm_real[3]")
        out = np.empty((n, L.lib.PMPM_PLANT_NX + 7))
        for k in range(n):
            cd[0:6], cp[0:3] = list(duty[k]), list(d_p[k])
            sw = L.lib.pmpm_plant_period(x, level, cd, cp, params, pwm)
            out[k] = [*ffi.unpack(x, L.lib.PMPM_PLANT_NX), *ffi.unpack(level, 6), sw]
        states.append(out)
    assert np.all(np.isfinite(states[0]))
    bad = np.flatnonzero(~np.all(states[0] == states[1], axis=1))
    assert bad.size == 0, f"first period that differs: {bad[:1]}"


def _disassembly(build_dir):
    objdump = shutil.which("objdump")
    if objdump is None:
        pytest.skip("objdump not installed")
    libs = sorted(build_dir.glob("libpmpm_*.so"))
    assert libs, "no shared library in the host build"
    for so in libs:
        yield so, subprocess.run([objdump, "-d", "--no-show-raw-insn", str(so)], capture_output=True, text=True).stdout


def test_host_build_has_no_fused_multiply_add(build_dir):
    """The host libraries never contract a * b + c into one rounding (which would change the plant's numbers on
    a machine with FMA): no vfmadd/vfmsub/vfnmadd in their code."""
    for so, text in _disassembly(build_dir):
        assert "vfm" not in text and "vfnm" not in text, so.name


def test_host_build_applies_the_host_flags(build_dir):
    """CMake's host flags are build.py's (the bench's library is compiled with those), and the host build has them:
    its plant's right-hand side takes its square roots inline, with no call to libm's sqrt (the errno branch)."""
    from pmpm_codegen.build import HOST_CFLAGS, HOST_GCC_CFLAGS

    options = (ROOT / "cmake" / "PmpmOptions.cmake").read_text()
    for flag in HOST_CFLAGS + HOST_GCC_CFLAGS:
        assert flag in options, flag
    for so, text in _disassembly(build_dir):
        body = text.split("<pmpm_plant_rhs>:", 1)[1].split("\n\n", 1)[0]
        assert "sqrtsd" in body or "sqrtss" in body, so.name
        assert "sqrt@plt" not in body and "sqrtf@plt" not in body, so.name
