"""The command line: help on every subcommand, python -m, clear errors for missing builds."""

from __future__ import annotations

import subprocess
import sys

import pytest

from pmpm_codegen.cli import main, parser

COMMANDS = sorted(parser()._subparsers._group_actions[0].choices)


@pytest.mark.parametrize("cmd", COMMANDS)
def test_help(cmd, capsys):
    with pytest.raises(SystemExit) as e:
        main([cmd, "--help"])
    assert e.value.code == 0
    assert "usage: pmpm-codegen " + cmd in capsys.readouterr().out


def test_required_commands_exist():
    assert {"generate", "build", "check", "all"} <= set(COMMANDS)


def test_python_m():
    proc = subprocess.run([sys.executable, "-m", "pmpm_codegen", "--help"], capture_output=True, text=True)
    assert proc.returncode == 0 and "generate" in proc.stdout


def test_check_without_build_says_what_to_do(tmp_path, capsys):
    rc = main(["check", "--gen", "generated", "--build-dir", str(tmp_path / "nobuild")])
    assert rc == 1
    assert "run `pmpm-codegen build` first" in capsys.readouterr().err


def test_build_without_generate_says_what_to_do(tmp_path, capsys):
    rc = main(["build", "--gen", str(tmp_path / "nogen"), "--build-dir", str(tmp_path / "b")])
    assert rc == 2  # a --gen that is no generated folder is refused where it is parsed
    assert "pmpm-codegen generate" in capsys.readouterr().err
