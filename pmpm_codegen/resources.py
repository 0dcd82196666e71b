"""Where the project's data folders are: the source checkout, or the copy inside the package.

In a checkout (and an editable install) ``templates/``, ``cmake/`` and ``configs/`` sit at the top
of the repository; a wheel ships them under ``pmpm_codegen/data/`` (see pyproject.toml).
"""

from __future__ import annotations

from pathlib import Path

_PKG = Path(__file__).resolve().parent

#: The one CMake minimum of the project: generated CMakeLists.txt (cmake_minimum_required), the
#: presets (cmakeMinimumRequired; presets version 3, whose toolchainFile needs 3.21), build.py's
#: message and the README all say this (tests/test_package.py checks it).
CMAKE_MINIMUM = (3, 21)


def path(name: str) -> Path:
    """The folder ``name`` (templates, cmake, configs)."""
    for cand in (_PKG.parent / name, _PKG / "data" / name):
        if cand.is_dir():
            return cand
    raise FileNotFoundError(f"pmpm-codegen data folder {name!r} not found beside or inside the package")
