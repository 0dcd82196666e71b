"""Shared fixtures: the committed generated/ folder, built once per session in a temporary folder.

PMPM_GENERATED=DIR points the tests at another generated folder (a scratch regeneration).
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
GENERATED = Path(os.environ.get("PMPM_GENERATED", ROOT / "generated")).resolve()


@pytest.fixture(scope="session")
def si():
    from pmpm_codegen.pipeline import resolve

    return resolve().si


@pytest.fixture(scope="session")
def build_dir(tmp_path_factory):
    """generated/ configured and built for the host (static, shared double and float, ctest run)."""
    from pmpm_codegen.build import build

    out = tmp_path_factory.mktemp("build")
    build(GENERATED, out, run_tests=True, progress=lambda m: None)
    return out


@pytest.fixture(scope="session")
def lib(build_dir):
    from pmpm_codegen.bindings import Library

    return Library.open(GENERATED, build_dir, "double")


@pytest.fixture(scope="session")
def lib_float(build_dir):
    from pmpm_codegen.bindings import Library

    return Library.open(GENERATED, build_dir, "float")


@pytest.fixture(scope="session")
def ref(lib):
    from pmpm_codegen.reference import Reference

    return Reference(lib.manifest["config"])
