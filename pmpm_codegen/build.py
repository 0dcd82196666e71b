"""Configure and build the generated CMake project (host), and run its ctest."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

from . import resources
from .errors import UserError


def _run(cmd: list[str], what: str) -> None:

    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if proc.returncode != 0:
        tail = "\n".join(proc.stdout.strip().splitlines()[-25:])
        raise UserError(f"{what} failed ({' '.join(cmd[:3])} ...):\n{tail}")


def build(gen: Path, build_dir: Path, run_tests: bool = True, progress=print, extra: list[str] | None = None) -> Path:
    """cmake -S gen -B build_dir; cmake --build; ctest. Returns the build folder."""

    if not (gen / "CMakeLists.txt").exists():
        raise UserError(f"{gen}/CMakeLists.txt not found: run `pmpm-codegen generate --out {gen}` first")
    if shutil.which("cmake") is None:
        raise UserError("cmake not found on PATH (install cmake >= {}.{})".format(*resources.CMAKE_MINIMUM))
    cmd = ["cmake", "-S", str(gen), "-B", str(build_dir), f"-DPMPM_CMAKE_DIR={resources.path('cmake')}"]
    if shutil.which("ninja"):
        cmd += ["-G", "Ninja"] if not (build_dir / "CMakeCache.txt").exists() else []
    cmd += extra or []
    progress(f"configure: {' '.join(cmd)}")
    _run(cmd, "cmake configure")
    progress(f"build: cmake --build {build_dir}")
    _run(["cmake", "--build", str(build_dir), "--parallel", "2"], "build")
    if run_tests:
        progress(f"test: ctest --test-dir {build_dir}")
        _run(["ctest", "--test-dir", str(build_dir), "--output-on-failure"], "ctest")
        progress("ctest: passed")
    return build_dir


def ensure_built(gen: Path, build_dir: Path, progress=print) -> None:
    """Build the host libraries if they are missing or older than the generated sources."""
    from .bindings import LIB_NAMES

    libs = [build_dir / n for n in LIB_NAMES.values()]
    newest_src = max((p.stat().st_mtime for p in gen.rglob("*") if p.is_file()), default=0.0)
    if all(p.exists() and p.stat().st_mtime >= newest_src for p in libs):
        return
    progress(f"building {gen} into {build_dir} (libraries missing or stale)")
    build(gen, build_dir, run_tests=False, progress=lambda m: None)
