"""A non-editable install works on its own: templates, CMake modules and configs ship in the wheel."""

from __future__ import annotations

import os
import subprocess
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_wheel_install_generates_and_builds(tmp_path):
    wheels = tmp_path / "wheels"
    proc = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(wheels), str(ROOT)],
        capture_output=True, text=True,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    (whl,) = wheels.glob("pmpm_codegen-*.whl")
    names = zipfile.ZipFile(whl).namelist()
    for needed in ("pmpm_codegen/data/templates/pmpm_controller.c.j2", "pmpm_codegen/data/cmake/PmpmWarnings.cmake",
                   "pmpm_codegen/data/configs/default.toml", "pmpm_codegen/cli.py"):
        assert needed in names
    target = tmp_path / "site"
    proc = subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "-q", "--target", str(target), str(whl)],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-2000:]
    work = tmp_path / "elsewhere"
    work.mkdir()
    env = {**os.environ, "PYTHONPATH": str(target)}
    code = "import pmpm_codegen, sys; print(pmpm_codegen.__file__)"
    where = subprocess.run([sys.executable, "-c", code], cwd=work, env=env, capture_output=True, text=True).stdout
    assert str(target) in where
    for cmd in (["generate", "--out", "gen"], ["build", "--gen", "gen", "--build-dir", "b"]):
        proc = subprocess.run([sys.executable, "-m", "pmpm_codegen", *cmd], cwd=work, env=env, capture_output=True, text=True)
        assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert (work / "b" / "libpmpm_double.so").exists()
