"""The one build module (pmpm_codegen/build.py): configure through the generated presets, build anywhere.

The flags of a build live in generated/CMakePresets.json alone: the commands build.py runs name the preset and
add only the build folder, the CMake modules' folder (and the preset's toolchain file there) and the generator;
a configure lands in the folder asked for, with the preset's cache variables (read from the presets file, the
independent reference). The FMU's object compile (build.compile_object) gives byte-identical objects to the
command fmu.py runs today (exact: the same compiler on the same input). Bad input: one clear UserError.
"""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from pmpm_codegen import build, resources
from pmpm_codegen.errors import UserError

from .conftest import GENERATED

#: cache variables a configure command may set itself: the machine's, not the build's flags
MACHINE = {"PMPM_CMAKE_DIR", "CMAKE_TOOLCHAIN_FILE"}


def _presets() -> dict:
    return {p["name"]: p for p in json.loads((GENERATED / "CMakePresets.json").read_text())["configurePresets"]}


@pytest.mark.parametrize("name", ["host", "firmware"])
def test_the_command_names_the_preset_and_no_flag(name, tmp_path):
    cmd = build.configure_command(GENERATED, tmp_path / "b", name)
    assert cmd[:6] == ["cmake", "-S", str(GENERATED), "-B", str(tmp_path / "b"), "--preset"] and cmd[6] == name
    defined = {a[2:].split("=")[0].split(":")[0] for a in cmd if a.startswith("-D")}
    assert defined <= MACHINE, defined - MACHINE
    assert not defined & set(_presets()[name].get("cacheVariables", {}))
    tc = [a.split("=", 1)[1] for a in cmd if a.startswith("-DCMAKE_TOOLCHAIN_FILE=")]
    want = _presets()[name].get("toolchainFile")
    assert tc == ([str(resources.path("cmake") / Path(want).name)] if want else [])
    assert all(Path(t).is_file() for t in tc)


def test_extra_arguments_come_last_and_override(tmp_path):
    cmd = build.configure_command(GENERATED, tmp_path, "host", ["-DCMAKE_BUILD_TYPE=Debug"])
    assert cmd[-1] == "-DCMAKE_BUILD_TYPE=Debug"


def test_the_host_build_lands_where_asked_with_the_presets_cache(build_dir):
    """conftest's build (build.build into a temporary folder): the host preset's cache variables, not its binaryDir."""
    cache = (build_dir / "CMakeCache.txt").read_text()
    for var, value in _presets()["host"]["cacheVariables"].items():
        assert re.search(rf"^{var}(:\w+)?={re.escape(value)}$", cache, re.M), var
    assert re.search(rf"^CMAKE_HOME_DIRECTORY:\w+={re.escape(str(GENERATED))}$", cache, re.M)
    assert re.search(rf"^PMPM_CMAKE_DIR:\w+={re.escape(str(resources.path('cmake')))}$", cache, re.M)


def test_the_firmware_preset_configures_a_folder_anywhere(tmp_path):
    """A generated folder with no cmake/ beside it: the preset's toolchain file found in the modules' folder."""
    from .test_firmware import _need_toolchain

    _need_toolchain()
    gen = tmp_path / "elsewhere" / "gen"
    shutil.copytree(GENERATED, gen)
    assert not (gen.parent / "cmake").exists()
    build.configure(gen, tmp_path / "fw", "firmware", progress=lambda m: None)
    cache = (tmp_path / "fw" / "CMakeCache.txt").read_text()
    for var, value in _presets()["firmware"]["cacheVariables"].items():
        assert re.search(rf"^{var}(:\w+)?={re.escape(value)}$", cache, re.M), var
    assert re.search(r"^CMAKE_C_COMPILER:\w+=.*arm-none-eabi-gcc$", cache, re.M)
    assert not (gen.parent / "build-firmware").exists()


def test_missing_presets_file_is_a_clear_error(tmp_path):
    (tmp_path / "CMakeLists.txt").write_text("")
    with pytest.raises(UserError, match=r"CMakePresets.json not found: run `pmpm-codegen generate --out"):
        build.configure(tmp_path, tmp_path / "b", "host", progress=lambda m: None)


def test_unknown_preset_is_a_clear_error(tmp_path):
    with pytest.raises(UserError, match=r"has no configure preset 'nope' \(it has host, firmware\)"):
        build.configure(GENERATED, tmp_path / "b", "nope", progress=lambda m: None)


def test_missing_cmakelists_and_cmake_keep_their_messages(tmp_path, monkeypatch):
    with pytest.raises(UserError, match=r"CMakeLists.txt not found: run `pmpm-codegen generate --out"):
        build.build(tmp_path, tmp_path / "b", progress=lambda m: None)
    monkeypatch.setattr(shutil, "which", lambda name: None)
    with pytest.raises(UserError, match=r"^cmake not found on PATH \(install cmake >= 3\.21\)$"):
        build.build(GENERATED, tmp_path / "b", progress=lambda m: None)


def test_run_reports_the_tail_of_a_failure():
    with pytest.raises(UserError, match=r"^probe failed \(sh -c echo .*\):\nboom$"):
        build.run(["sh", "-c", "echo boom; exit 3"], "probe")


def test_compile_object_is_the_fmu_compile(tmp_path):
    """build.compile_object against the command fmu.py:_compile ran before it (its CFLAGS and its warnings of a
    generated source, spelled out here): the same bytes."""
    cc = shutil.which("cc")
    if cc is None:
        pytest.skip("no host cc")
    src = GENERATED / "src" / "pmpm_controller.c"
    warn = ["-Wall", "-Wextra"]
    flags = ["-std=c99", "-O2", "-fPIC", "-fvisibility=hidden", "-DPMPM_USE_FLOAT=0"]
    ref = tmp_path / "ref.o"
    cmd = [cc, *flags, *warn, "-I", str(GENERATED / "include"), "-c", str(src), "-o", str(ref)]
    assert subprocess.run(cmd, capture_output=True).returncode == 0
    proc = build.compile_object(cc, src, tmp_path / "new.o", GENERATED / "include", warn)
    assert proc.returncode == 0, proc.stdout
    assert (tmp_path / "new.o").read_bytes() == ref.read_bytes()
