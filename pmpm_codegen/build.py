"""The one build module: configure and build the generated CMake project through its presets, run its ctest.

The flags of a build (toolchain file, precision, build type) are defined once, in the presets that
``generate`` writes into the generated folder (templates/CMakePresets.json.j2): ``host`` (the static and
shared libraries, double and float, and the ctest unit test) and ``firmware`` (the Cortex-M4F images).
This module names the preset and adds what only the machine knows: the build folder (``-B`` overrides
the preset's binaryDir, CMake >= 3.21), where the project's CMake modules are (``-DPMPM_CMAKE_DIR``, and
the preset's toolchain file looked up there, so a generated folder anywhere builds) and Ninja when it is
installed. ``compile_object`` compiles one C file outside CMake (the FMU's binary, fmu.py).
"""

from __future__ import annotations

import functools
import json
import os
import shutil
import subprocess
from pathlib import Path

from . import resources
from .bindings import LIB_NAMES
from .errors import UserError

#: the presets file of a generated folder (rendered from templates/CMakePresets.json.j2)
PRESETS = "CMakePresets.json"

#: the flags of a C file compiled into a shared object outside CMake (the FMU's binary): C99, optimised,
#: position independent, hidden symbols, double precision (never -ffast-math: the controller's input checks
#: use isfinite); the warnings are the caller's
OBJECT_CFLAGS = ["-std=c99", "-O2", "-fPIC", "-fvisibility=hidden", "-DPMPM_USE_FLOAT=0"]

#: flags of the host's code that cannot change a value (cmake/PmpmOptions.cmake's PMPM_HOST_FLAGS, which the CMake
#: host build applies): sqrt inline without its errno branch; with GCC, the scheduling pass before register
#: allocation (off by default on x86-64). The plant's numbers are pinned bit for bit (tests/test_plant_identical.py):
#: never -ffast-math, -march=native or -ffp-contract=fast. The bench's library uses them; the FMU's objects keep
#: OBJECT_CFLAGS (the command they had: tests/test_build.py pins their bytes; no campaign runs through the FMU)
HOST_CFLAGS = ["-fno-math-errno"]
HOST_GCC_CFLAGS = ["-fschedule-insns", "-fsched-pressure"]


@functools.cache
def host_cflags(cc: str = "cc") -> tuple[str, ...]:
    """HOST_CFLAGS, and HOST_GCC_CFLAGS when ``cc`` is GCC (clang rejects -fsched-pressure): the CMake rule."""
    try:
        proc = subprocess.run([cc, "-dM", "-E", "-x", "c", os.devnull], capture_output=True, text=True)
    except OSError:  # no such compiler: the caller's own call reports it
        return tuple(HOST_CFLAGS)
    macros = proc.stdout if proc.returncode == 0 else ""
    gcc = "__GNUC__" in macros and "__clang__" not in macros and "__INTEL_COMPILER" not in macros
    return tuple(HOST_CFLAGS + (HOST_GCC_CFLAGS if gcc else []))


def run(cmd: list[str], what: str) -> None:
    """Run ``cmd``; on failure a UserError naming ``what`` with the last 25 lines of its output."""
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if proc.returncode != 0:
        tail = "\n".join(proc.stdout.strip().splitlines()[-25:])
        raise UserError(f"{what} failed ({' '.join(cmd[:3])} ...):\n{tail}")


def preset(gen: Path, name: str) -> dict:
    """The configure preset ``name`` of gen/CMakePresets.json; a UserError when the file or the preset is missing."""
    path = Path(gen) / PRESETS
    if not path.is_file():
        raise UserError(f"{path} not found: run `pmpm-codegen generate --out {gen}` first")
    try:
        presets = json.loads(path.read_text()).get("configurePresets", [])
    except (json.JSONDecodeError, AttributeError) as e:
        raise UserError(
            f"{path} is not a CMake presets file ({e}): regenerate it with `pmpm-codegen generate`"
        ) from None
    for p in presets:
        if isinstance(p, dict) and p.get("name") == name:
            return p
    names = ", ".join(str(p.get("name")) for p in presets if isinstance(p, dict)) or "none"
    raise UserError(f"{path} has no configure preset {name!r} (it has {names}): regenerate it")


def configure_command(gen: Path, build_dir: Path, name: str, extra: list[str] | None = None) -> list[str]:
    """``cmake -S gen -B build_dir --preset name`` with the CMake modules' folder (and the preset's toolchain file
    there), Ninja on a first configure when it is installed, then ``extra``."""
    cmake_dir = resources.path("cmake")
    cmd = ["cmake", "-S", str(gen), "-B", str(build_dir), "--preset", name, f"-DPMPM_CMAKE_DIR={cmake_dir}"]
    toolchain = preset(gen, name).get("toolchainFile")
    if toolchain:
        # the preset names the file beside the generated folder (${sourceDir}/../cmake); the modules' folder has it
        cmd.append(f"-DCMAKE_TOOLCHAIN_FILE={cmake_dir / Path(toolchain).name}")
    if shutil.which("ninja") and not (Path(build_dir) / "CMakeCache.txt").exists():
        cmd += ["-G", "Ninja"]
    return cmd + (extra or [])


def configure(
    gen: Path, build_dir: Path, name: str = "host", progress=print, extra: list[str] | None = None, label="configure"
) -> None:
    """Configure ``gen`` into ``build_dir`` with the preset ``name``; ``extra``: more cmake arguments (-D...)."""
    gen, build_dir = Path(gen), Path(build_dir)
    if not (gen / "CMakeLists.txt").exists():
        raise UserError(f"{gen}/CMakeLists.txt not found: run `pmpm-codegen generate --out {gen}` first")
    if shutil.which("cmake") is None:
        raise UserError("cmake not found on PATH (install cmake >= {}.{})".format(*resources.CMAKE_MINIMUM))
    cmd = configure_command(gen, build_dir, name, extra)
    progress(f"{label}: {' '.join(cmd)}")
    run(cmd, "cmake configure" + ("" if name == "host" else f" ({name})"))


def compile_project(build_dir: Path, what: str = "build") -> None:
    """``cmake --build build_dir`` on the machine's two cores."""
    run(["cmake", "--build", str(build_dir), "--parallel", "2"], what)


def build(gen: Path, build_dir: Path, run_tests: bool = True, progress=print, extra: list[str] | None = None) -> Path:
    """The host build: configure with the ``host`` preset, cmake --build, ctest. Returns the build folder."""
    configure(gen, build_dir, "host", progress, extra)
    progress(f"build: cmake --build {build_dir}")
    compile_project(build_dir)
    if run_tests:
        progress(f"test: ctest --test-dir {build_dir}")
        run(["ctest", "--test-dir", str(build_dir), "--output-on-failure"], "ctest")
        progress("ctest: passed")
    return build_dir


def cross_build(gen: Path, build_dir: Path, progress=print, build_type: str | None = None) -> Path:
    """The firmware build: configure with the ``firmware`` preset (arm-none-eabi-gcc, Cortex-M4F, float), cmake
    --build. ``build_type`` overrides the preset's. Returns the build folder (the images: firmware/tools.BOARDS)."""
    extra = [f"-DCMAKE_BUILD_TYPE={build_type}"] if build_type else None
    configure(gen, build_dir, "firmware", progress, extra, label="configure (Cortex-M4F)")
    compile_project(build_dir, "firmware build")
    return Path(build_dir)


def ensure_built(gen: Path, build_dir: Path, progress=print) -> None:
    """Build the host libraries if they are missing or older than the generated sources."""
    libs = [build_dir / n for n in LIB_NAMES.values()]
    newest_src = max((p.stat().st_mtime for p in gen.rglob("*") if p.is_file()), default=0.0)
    if all(p.exists() and p.stat().st_mtime >= newest_src for p in libs):
        return
    progress(f"building {gen} into {build_dir} (libraries missing or stale)")
    build(gen, build_dir, run_tests=False, progress=lambda m: None)


def compile_object(cc: str, src: Path, obj: Path, include: Path, warnings=()) -> subprocess.CompletedProcess:
    """Compile the C file ``src`` to ``obj`` with ``cc``, OBJECT_CFLAGS, ``warnings`` and ``-I include`` (the
    folder of the generated headers); the process, its output (stdout and stderr together) for the caller."""
    cmd = [cc, *OBJECT_CFLAGS, *warnings, "-I", str(include), "-c", str(src), "-o", str(obj)]
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
