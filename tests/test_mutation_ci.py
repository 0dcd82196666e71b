"""CI-sized mutation test: seeded mutants of pmpm_codegen/sim/metrics.py must all be killed.

Runs tests/mutation/run.py's machinery on a scratch copy of the package (tmp_path): each mutant is
written into the copy, the metrics kill tests (tests/test_mutation_kills.py) run there in a
subprocess, and the copy is restored. A mutant that survives fails this test: the suite has lost the
strength docs/mutation.md reports. About 20 s.
"""

from __future__ import annotations

import random
import shutil
from pathlib import Path

import pytest

pytest.importorskip("mutmut")

from tests.mutation.run import enumerate_mutants, run_one

ROOT = Path(__file__).resolve().parent.parent
TARGET = "pmpm_codegen/sim/metrics.py"
#: shown equivalent in docs/mutation.md, never drawn
EQUIVALENT = {
    "pmpm_codegen/sim/metrics.py:35:1",
    "pmpm_codegen/sim/metrics.py:40:1",
}  # 1e-300 floor; > vs >= on an exact tie
SUITE = ["tests/test_mutation_kills.py", "-k", "indexes or recovery or transient or constraints or metrics"]


def test_seeded_metrics_mutants_are_killed(tmp_path):
    work = tmp_path / "copy"
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
    for d in ("pmpm_codegen", "configs", "templates", "cmake"):
        shutil.copytree(ROOT / d, work / d, ignore=ignore)
    (work / "tests").mkdir()
    for f in ("__init__.py", "conftest.py", "test_mutation_kills.py"):
        shutil.copy(ROOT / "tests" / f, work / "tests" / f)
    mutants = [m for m in enumerate_mutants(work, [TARGET]) if m["id"] not in EQUIVALENT]
    assert len(mutants) > 100
    drawn = random.Random(2024).sample(mutants, 6)
    results = [run_one(m, work, SUITE, timeout=120.0) for m in drawn]
    assert (work / TARGET).read_text() == (ROOT / TARGET).read_text()  # restored
    survived = [f"{r['id']}: {r['before']} -> {r['after']}" for r in results if r["status"] == "survived"]
    assert not survived, survived
