"""CI-sized C mutation test: a seeded sample of `pmpm-codegen mutate`'s engine (pmpm_codegen/mutation.py) on the
link and parameter templates must all be killed; and the command's options and its refusals.

The sample (3 mutants drawn with `SEED` from every mutant of the two templates, those argued equivalent in
docs/mutation.md left out) is written, one at a time, into a scratch copy of the checkout (tmp_path), which
regenerates and runs the template's kill suite (mutation.TEMPLATES) with PMPM_GENERATED there; the copy's
template is restored after each. A survivor fails: the suite lost the strength docs/mutation.md reports.
About 40 s (each mutant: a regeneration, ~4 s, and the suite up to its first failure).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from pmpm_codegen import mutation
from pmpm_codegen.cli import main
from pmpm_codegen.errors import UserError

ROOT = Path(__file__).resolve().parent.parent
SEED = 7
TEMPLATES = ("link", "params")


def test_seeded_link_and_params_mutants_are_killed(tmp_path):
    work = mutation.scratch_copy(ROOT, tmp_path / "copy")
    files = [mutation.TEMPLATES[t][0] for t in TEMPLATES]
    mutants = mutation.enumerate_mutants(work, files)
    assert len(mutants) > 300
    drawn = [m for m in mutation.draw(mutants, 3, SEED) if mutation.equivalence_key(m) not in mutation.EQUIVALENT]
    assert len(drawn) == 3  # the seed draws none of the equivalent ones
    results = [mutation.run_one(m, work, timeout=300.0, basetemp=tmp_path / "pytest") for m in drawn]
    for f in files:
        assert (work / f).read_text() == (ROOT / f).read_text()  # restored
    survived = [f"{r['id']}: {r['before']} -> {r['after']}" for r in results if r["status"] == "survived"]
    assert not survived, survived
    s = mutation.summary(results)
    assert s["run"] == 3 and s["killed"] == 3 and s["score_non_equivalent"] == 1.0


def test_mutate_help_and_bad_options(capsys):
    with pytest.raises(SystemExit) as e:
        main(["mutate", "--help"])
    assert e.value.code == 0 and "--templates" in capsys.readouterr().out
    for argv, says in (
        (["mutate"], "--c"),
        (["mutate", "--c", "--n", "0"], "--n"),
        (["mutate", "--c", "--templates", "fmu"], "--templates"),
        (["mutate", "--c", "--workers", "0"], "--workers"),
        (["mutate", "--c", "--timeout", "-1"], "--timeout"),
        (["mutate", "--c", "--templates", "params", "--ids", "templates/src/pmpm_params.c.j2:1:0"], "unknown mutant"),
    ):
        assert main(argv) == 2, argv
        err = capsys.readouterr().err
        assert says in err and len(err.strip().splitlines()) == 1, (argv, err)


def test_outside_a_source_checkout_one_clear_error(tmp_path):
    (tmp_path / "templates").mkdir()
    with pytest.raises(UserError, match=r"source checkout.*tests/conftest\.py"):
        mutation.checkout(tmp_path)
    assert mutation.checkout(ROOT) == ROOT


def test_the_operators_on_known_lines():
    """Each operator of the extended set on a line of its own, against the hand-written mutant; Jinja tags,
    comments and #include lines are not mutated; the historical set leaves unsigned and hex literals alone."""
    import re

    def mutants(line, extended=True):
        token = mutation.TOKEN_EXTENDED if extended else mutation.TOKEN
        code = mutation._code_spans(line)
        return [line[: m.start()] + mutation._replacement(m) + line[m.end() :] for m in token.finditer(code)]

    assert mutants("x = a << 8u;") == ["x = a >> 8u;", "x = a << 9u;"]
    assert mutants("x = a | b & 0xFFu;") == ["x = a & b & 0xFFu;", "x = a | b | 0xFFu;", "x = a | b & 0x100u;"]
    assert mutants("if (i <= n && p != 0.5f) {") == [
        "if (i < n && p != 0.5f) {",
        "if (i <= n || p != 0.5f) {",
        "if (i <= n && p == 0.5f) {",
        "if (i <= n && p != (0.5f + 1)) {",
    ]
    assert mutants("y = {{ k }} + 2; /* 3 * 4 */") == ["y = {{ k }} - 2; /* 3 * 4 */", "y = {{ k }} + 3; /* 3 * 4 */"]
    assert mutants('#include "a1.h"') == [] and mutants(" * 2 + 3 comment") == []
    assert mutants("x = a << 8u;", extended=False) == []
    assert not re.search(r"\d", mutation._code_spans("{# 1 + 2 #}"))


def test_merge_folds_reruns_in_and_judges_the_equivalents():
    """merge: a rerun replaces its mutant's first result (kept as when_drawn); a survivor listed in EQUIVALENT counts
    apart; the score is killed / (run - equivalent). Counted by hand on four made-up results."""
    eq_file, eq_before, eq_col = next(iter(mutation.EQUIVALENT))

    def res(i, status, file="f", before=""):
        return {
            "id": i,
            "file": file,
            "line": 1,
            "before": before,
            "after": "",
            "status": status,
            "by": "",
            "seconds": 1,
        }

    eq = res(f"{eq_file}:1:{eq_col}", "survived", eq_file, eq_before)  # on any line: its text and column name it
    first = {"seed": 1, "results": [res("a:1:0", "killed"), res("b:1:0", "survived"), res("c:1:0", "survived"), eq]}
    doc = mutation.merge(first, {"results": [res("b:1:0", "killed")]})
    assert (doc["run"], doc["killed"], doc["equivalent"], doc["survived"]) == (4, 2, 1, 1)
    assert doc["killed_when_drawn"] == 1 and doc["score_non_equivalent"] == round(2 / 3, 4)
    b = next(r for r in doc["results"] if r["id"] == "b:1:0")
    assert b["status"] == "killed" and b["when_drawn"]["status"] == "survived"
    with pytest.raises(mutation.InputError, match="not in the first run"):
        mutation.merge(first, {"results": [res("z:1:0", "killed")]})


def test_every_equivalent_mutant_is_one_of_todays():
    """Each entry of EQUIVALENT (file, the stripped line, the mutated token's column) names at least one mutant of
    today's templates: a line whose text changed must be argued again (docs/mutation.md), not silently dropped. Moving
    lines does not unkey them (the ids' line numbers did: 7 of 17 named other mutants or none before this key)."""
    files = sorted({f for f, _, _ in mutation.EQUIVALENT})
    keys = {mutation.equivalence_key(m) for m in mutation.enumerate_mutants(ROOT, files)}
    missing = [k for k in mutation.EQUIVALENT if k not in keys]
    assert not missing, missing
