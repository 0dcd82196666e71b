"""The linter (issue 18): `ruff check` and `ruff format --check` over the package and the tests are clean under
the configuration in pyproject.toml ([tool.ruff]). ruff is pinned in the test extras (its rules change between
releases); without it the test skips, unless PMPM_REQUIRE_TOOLS=1 (CI), where it fails."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
TARGETS = ["pmpm_codegen", "tests"]


def _ruff() -> list[str]:
    exe = Path(sys.executable).with_name("ruff")
    found = str(exe) if exe.exists() else shutil.which("ruff")
    if found is None:
        if os.environ.get("PMPM_REQUIRE_TOOLS") == "1":
            pytest.fail("ruff is required (PMPM_REQUIRE_TOOLS=1) but not installed")
        pytest.skip("ruff not installed (pip install -e '.[test]')")
    return [found]


@pytest.mark.parametrize("args", [["check"], ["format", "--check"]], ids=["check", "format"])
def test_ruff_is_clean(args):
    proc = subprocess.run(
        [*_ruff(), *args, *TARGETS], cwd=ROOT, capture_output=True, text=True, timeout=300, check=False
    )
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-4000:]
