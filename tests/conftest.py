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


def variant_library(tmp_path_factory, name: str, setting: str, section: str | None = None):
    """The default config with one of its commented-out settings switched on (``setting``, e.g.
    ``'hold_release = "immediate"'``: the line ``# setting`` in configs/default.toml), or, with ``section``, the
    setting added at the top of that section (a key the file does not mention), generated and built for the host;
    its Library. For the variants whose branches the default config does not render."""
    from pmpm_codegen.bindings import Library
    from pmpm_codegen.build import build
    from pmpm_codegen.pipeline import generate

    tmp = tmp_path_factory.mktemp(name)
    text = (ROOT / "configs" / "default.toml").read_text()
    if section is None:
        text = text.replace(f"# {setting}", setting)
    else:
        text = text.replace(f"[{section}]\n", f"[{section}]\n{setting}\n", 1)
    assert setting in text
    (tmp / f"{name}.toml").write_text(text)
    generate(tmp / f"{name}.toml", tmp / "gen")
    build(tmp / "gen", tmp / "b", run_tests=False, progress=lambda m: None)
    return Library.open(tmp / "gen", tmp / "b")


def check_control_choice(field: str, choices, bad: str, tmp_path, capsys) -> None:
    """control.``field`` accepts each of ``choices``; ``bad`` makes `generate` exit 2 with one line naming the field
    and the choices, no traceback, no output written."""
    from pmpm_codegen.cli import main
    from pmpm_codegen.config import load_config_text

    text = (ROOT / "configs" / "default.toml").read_text()
    for v in choices:
        cfg = load_config_text(text.replace("[control]\n", f'[control]\n{field} = "{v}"\n', 1))
        assert cfg.si["control"][field] == v
    conf = tmp_path / "bad.toml"
    conf.write_text(text.replace("[control]\n", f'[control]\n{field} = "{bad}"\n', 1))
    rc = main(["generate", "--config", str(conf), "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and len(err.splitlines()) == 1 and "Traceback" not in err, err
    assert err.startswith(f"pmpm-codegen: config error: control.{field}: must be one of {', '.join(choices)}"), err
    assert not (tmp_path / "o").exists()
