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
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    (whl,) = wheels.glob("pmpm_codegen-*.whl")
    names = zipfile.ZipFile(whl).namelist()
    for needed in (
        "pmpm_codegen/data/templates/src/pmpm_controller.c.j2",
        "pmpm_codegen/data/templates/src/pmpm_math.c",
        "pmpm_codegen/data/cmake/PmpmWarnings.cmake",
        "pmpm_codegen/data/configs/default.toml",
        "pmpm_codegen/data/configs/boards/netduinoplus2.toml",
        "pmpm_codegen/cli.py",
    ):
        assert needed in names
    target = tmp_path / "site"
    proc = subprocess.run(
        [sys.executable, "-m", "pip", "install", "--no-deps", "-q", "--target", str(target), str(whl)],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    work = tmp_path / "elsewhere"
    work.mkdir()
    env = {**os.environ, "PYTHONPATH": str(target)}
    code = "import pmpm_codegen, sys; print(pmpm_codegen.__file__)"
    where = subprocess.run([sys.executable, "-c", code], cwd=work, env=env, capture_output=True, text=True).stdout
    assert str(target) in where
    for cmd in (["generate", "--out", "gen"], ["build", "--gen", "gen", "--build-dir", "b"]):
        proc = subprocess.run(
            [sys.executable, "-m", "pmpm_codegen", *cmd], cwd=work, env=env, capture_output=True, text=True
        )
        assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert (work / "b" / "libpmpm_double.so").exists()
    # mutate needs the kill suites of a source checkout, which a wheel has not: one line naming what is missing
    proc = subprocess.run(
        [sys.executable, "-m", "pmpm_codegen", "mutate", "--c", "--n", "1"],
        cwd=work,
        env=env,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 1 and "source checkout" in proc.stderr and "tests" in proc.stderr, proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1, proc.stderr


def test_one_cmake_minimum_everywhere():
    """CMakeLists.txt, the presets, build.py's message and the README state the same CMake minimum."""
    import json
    import re

    from pmpm_codegen import resources

    want = "{}.{}".format(*resources.CMAKE_MINIMUM)
    gen = ROOT / "generated"
    (lists,) = re.findall(r"cmake_minimum_required\(VERSION ([0-9.]+)\)", (gen / "CMakeLists.txt").read_text())
    assert lists == want
    req = json.loads((gen / "CMakePresets.json").read_text())["cmakeMinimumRequired"]
    assert f"{req['major']}.{req['minor']}" == want
    stated = set(re.findall(r"[Cc][Mm]ake\s*>=\s*([0-9.]+)", (ROOT / "README.md").read_text()))
    assert stated == {want}, stated
    for f in (ROOT / "cmake").glob("*.cmake"):
        assert "cmake_minimum_required" not in f.read_text(), f


def test_errors_module_is_the_floor():
    """The errors live in a module that imports nothing of the package, and no lower layer imports the CLI."""
    import ast

    tree = ast.parse((ROOT / "pmpm_codegen" / "errors.py").read_text())
    assert not [n for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and (n.level or 0) > 0]
    for f in (ROOT / "pmpm_codegen").rglob("*.py"):
        if f.name in ("cli.py", "__main__.py"):
            continue
        for n in ast.walk(ast.parse(f.read_text())):
            if isinstance(n, ast.ImportFrom):
                assert not (n.module or "").endswith("cli"), f"{f} imports the CLI"


def _lock() -> dict[str, str]:
    """name -> version of requirements.lock (lines 'name==version ; markers')."""
    from packaging.utils import canonicalize_name

    out = {}
    for line in (ROOT / "requirements.lock").read_text().splitlines():
        line = line.split("#")[0].split(";")[0].strip()
        if line:
            name, _, version = line.partition("==")
            assert version, f"requirements.lock: {line!r} is not pinned with =="
            out[canonicalize_name(name)] = version
    return out


def test_the_lock_pins_every_dependency_within_pyproject():
    """requirements.lock (what ./setup.sh installs) pins each dependency of pyproject.toml, the test extras
    included, at a version its specifier allows: a stale lock fails here."""
    import tomllib

    from packaging.requirements import Requirement
    from packaging.utils import canonicalize_name

    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    lock = _lock()
    for spec in project["dependencies"] + project["optional-dependencies"]["test"]:
        req = Requirement(spec)
        name = canonicalize_name(req.name)
        assert name in lock, f"{req.name} is not in requirements.lock: run the command at its top"
        assert req.specifier.contains(lock[name], prereleases=True), (
            f"requirements.lock has {req.name}=={lock[name]}, outside {req.specifier}"
        )


def test_the_code_generators_are_the_versions_that_made_generated():
    """casadi and sympy write their version into generated/: pinned in pyproject.toml, the lock and the manifest
    alike."""
    import json

    import casadi
    import sympy

    manifest = json.loads((ROOT / "generated" / "manifest.json").read_text())
    lock = _lock()
    assert manifest["casadi"] == lock["casadi"] == casadi.__version__
    assert manifest["sympy"] == lock["sympy"] == sympy.__version__
