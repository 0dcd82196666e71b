"""Every command refuses what it cannot do: one line, exit 2, before any work, nothing written.

A property test over the whole CLI (hypothesis): for every command and every option that takes a value,
a hostile value (0, negative, NaN, inf, huge, empty, the wrong type, a missing or unwritable path, a
folder where a file is due, a file of the wrong kind) either is refused with one line on stderr and
exit 2, with nothing written, or passes the checks and reaches the command's work. The work itself is
replaced by a stub here (`Reached`), so the test measures the checks alone and stays fast; anything
else (a traceback, another exit status, a file left behind) fails it. PMPM_HYPOTHESIS_EXAMPLES sets
the number of examples (default 300 in CI; `pytest tests/test_cli_hostile.py` with 5000 covers every
pair several times).

Beside it, the rows of the issue's table, each refused as stated, and the atomic writers.
"""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from pmpm_codegen import options as opt
from pmpm_codegen.cli import main, parser

ROOT = Path(__file__).resolve().parent.parent
TUNE_ARC = ROOT / "docs" / "campaign" / "tune_arc.json"
TUNE_PID = ROOT / "docs" / "campaign" / "tune_pid.json"
EXAMPLES = int(os.environ.get("PMPM_HYPOTHESIS_EXAMPLES", "300"))


class Reached(Exception):
    """The command passed its checks and started its work."""


#: where each command's work starts (module, function): replaced by a stub that raises Reached
WORK = [
    ("pmpm_codegen.pipeline", "generate"),
    ("pmpm_codegen.build", "build"),
    ("pmpm_codegen.check", "run_check"),
    ("pmpm_codegen.sim.experiments", "simulate"),
    ("pmpm_codegen.sim.experiments", "montecarlo"),
    ("pmpm_codegen.sim.campaign", "tune"),
    ("pmpm_codegen.sim.robustness", "robustness"),
    ("pmpm_codegen.sim.robustness", "sensitivity"),
    ("pmpm_codegen.firmware", "run_firmware"),
    ("pmpm_codegen.bench", "run_bench"),
    ("pmpm_codegen.fmu", "build_fmu"),
    ("pmpm_codegen.fmu", "write_cross_check"),
    ("pmpm_codegen.ident.workflow", "excite"),
    ("pmpm_codegen.ident.workflow", "identify"),
    ("pmpm_codegen.sim.faults", "campaign"),
    ("pmpm_codegen.link.pil", "run_pil"),
    ("pmpm_codegen.sim.sweep", "sweep"),
    ("pmpm_codegen.sim.report", "build_report"),
    ("pmpm_codegen.sim.report", "rerender"),
    ("pmpm_codegen.ident.roundtrip", "measure"),
    ("pmpm_codegen.mutation", "run"),
]

#: what each command needs beside the option under test to get past argparse
REQUIRED = {
    "fmu": ["--what", "plant", "--out", "{tmp}/p.fmu"],
    "excite": ["--experiment", "static"],
    "identify": ["--out", "{tmp}/id.toml", "--static", str(ROOT / "docs" / "ident" / "roundtrip.json")],
    "robustness": ["--design", f"arc={TUNE_ARC}"],
    "sensitivity": ["--design", f"pid={TUNE_PID}"],
    "mutate": ["--c"],
}


def _options() -> list[tuple[str, str]]:
    """(command, option) for every option that takes a value."""
    ap = parser()
    sub = next(a for a in ap._actions if isinstance(a, argparse._SubParsersAction))
    out = []
    for name, p in sorted(sub.choices.items()):
        for a in p._actions:
            if a.option_strings and a.nargs != 0 and a.dest != "help":
                out.append((name, a.option_strings[0]))
    return out


OPTIONS = _options()

#: hostile values; {tmp} is a scratch folder, {dir} an existing folder, {ro} an unwritable one
HOSTILE = [
    "0",
    "-1",
    "-3",
    "1e308",
    "1e9",
    "nan",
    "inf",
    "-inf",
    "",
    " ",
    "abc",
    "3.5",
    "1,,2",
    ",",
    "all",
    "none",
    "foo,bar",
    "0x10",
    "1e-320",
    "/nonexistent/folder/x.json",
    "{tmp}/missing/x.json",
    "{dir}",
    "{ro}/x.json",
    str(ROOT / "README.md"),
    str(ROOT / "pyproject.toml"),
    "{tmp}/out.txt",
    "/dev/null",
    "tcp://",
    "tcp://h:x",
    "arc=" + str(ROOT / "README.md"),
    "pid=" + str(TUNE_ARC),
    "xyz=nothing.json",
]


@pytest.fixture
def stubbed(monkeypatch):
    import importlib

    def reached(*a, **k):
        raise Reached()

    for mod, fn in WORK:
        monkeypatch.setattr(importlib.import_module(mod), fn, reached)
    monkeypatch.chdir(ROOT)  # the default --gen generated is the committed folder


def _run(argv, capsys) -> tuple[str, int | None, str]:
    """('refused', 2, stderr) | ('reached', None, '') | ('returned', rc, stderr)."""
    try:
        rc = main(argv)
    except Reached:
        capsys.readouterr()
        return "reached", None, ""
    err = capsys.readouterr().err
    return ("refused" if rc == 2 else "returned"), rc, err


def _tree(path: Path) -> list[str]:
    return sorted(str(p.relative_to(path)) for p in path.rglob("*"))


@settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(case=st.sampled_from(OPTIONS), value=st.sampled_from(HOSTILE))
def test_every_option_refuses_a_hostile_value_in_one_line_or_runs(stubbed, tmp_path_factory, capsys, case, value):
    cmd, option = case
    tmp = tmp_path_factory.mktemp("hostile")
    ro = tmp / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    (tmp / "dir").mkdir()
    fill = {"{tmp}": str(tmp), "{dir}": str(tmp / "dir"), "{ro}": str(ro)}
    for k, v in fill.items():
        value = value.replace(k, v)
    extra = [x.replace("{tmp}", str(tmp)) for x in REQUIRED.get(cmd, [])]
    if option in extra:  # the option under test replaces the required one
        i = extra.index(option)
        del extra[i : i + 2]
    before = _tree(tmp)
    what, rc, err = _run([cmd, *extra, option, value], capsys)
    if what == "refused":
        lines = err.strip().splitlines()
        assert len(lines) == 1 and "Traceback" not in err, f"{cmd} {option} {value!r}: {err}"
        assert any(x in lines[0] for x in (option, option.lstrip("-"), cmd, value)), lines[0]
        assert _tree(tmp) == before, f"{cmd} {option} {value!r} was refused but wrote {set(_tree(tmp)) - set(before)}"
    else:
        assert what == "reached", f"{cmd} {option} {value!r}: exit {rc} without starting its work: {err}"
    ro.chmod(0o755)


# --- the issue's table, row by row ------------------------------------------------------------------

TABLE = [
    (["simulate", "--scenario", "sine", "--period", "0"], "--period"),
    (["simulate", "--scenario", "sine", "--period", "-1"], "--period"),
    (["simulate", "--scenario", "sine", "--period", "nan"], "--period"),
    (["simulate", "--scenario", "sine", "--period", "0.01"], "reference_rate_max"),
    (["simulate", "--json", "/missing/folder/x.json"], "--json"),
    (["check", "--n", "0"], "--n"),
    (["check", "--n", "-3"], "--n"),
    (["bench", "--n", "0", "--no-firmware"], "--n"),
    (["montecarlo", "--n", "0"], "--n"),
    (["montecarlo", "--n", "-5"], "--n"),
    (["montecarlo", "--n", "2", "--scenarios", "foo"], "--scenarios"),
    (["sensitivity", "--design", f"pid={TUNE_ARC}"], "--design"),
    (["faults", "--duration", "1e9"], "--duration"),
    (["tune", "--draws", "-1"], "--draws"),
    (["pil", "--port", "/dev/nonexistent"], "--port"),
    (["faults", "--faults", ""], "--faults"),
    (["faults", "--laws", ","], "--laws"),
    (["identify", "--out", "x.toml"], "nothing to fit"),
    (["robustness", "--design", f"arc={ROOT / 'README.md'}"], "--design"),
    (["simulate", "--plot", "run.jpg"], "--plot"),
    (["tune", "--workers", "0"], "--workers"),
]


@pytest.mark.parametrize("argv,names", TABLE, ids=lambda x: " ".join(x) if isinstance(x, list) else None)
def test_the_issue_table_is_refused_in_one_line(stubbed, capsys, argv, names):
    what, rc, err = _run(argv, capsys)
    assert what == "refused", f"{argv}: {what} {rc}"
    assert len(err.strip().splitlines()) == 1 and names in err, err


def test_a_legal_value_runs(stubbed, capsys):
    assert _run(["simulate", "--scenario", "sine", "--period", "1.0"], capsys)[0] == "reached"
    assert _run(["check", "--n", "1"], capsys)[0] == "reached"
    assert _run(["tune", "--draws", "0", "--stressors", "none"], capsys)[0] == "reached"


# --- atomic output ------------------------------------------------------------------------------------


def test_a_writer_that_fails_half_way_leaves_no_file(tmp_path):
    target = tmp_path / "r.json"
    with pytest.raises(RuntimeError), opt.atomic_path(target) as tmp:
        tmp.write_text('{"half":')
        raise RuntimeError("the disk filled")
    assert list(tmp_path.iterdir()) == []
    opt.write_atomic(target, json.dumps({"ok": 1}))
    assert json.loads(target.read_text()) == {"ok": 1} and list(tmp_path.iterdir()) == [target]
    assert oct(target.stat().st_mode & 0o777) == oct(0o666 & ~opt._UMASK)


def test_a_run_time_os_error_is_one_line_and_exit_1(monkeypatch, capsys, tmp_path):
    import pmpm_codegen.check as check

    def full(*a, **k):
        raise OSError(28, "No space left on device", str(tmp_path / "c.json"))

    monkeypatch.setattr(check, "run_check", full)
    monkeypatch.chdir(ROOT)
    assert main(["check", "--json", str(tmp_path / "c.json")]) == 1
    err = capsys.readouterr().err
    assert err.strip() == f"pmpm-codegen: {tmp_path / 'c.json'}: No space left on device"
