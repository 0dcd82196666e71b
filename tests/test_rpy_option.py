"""The paper-literal roll/pitch/yaw channels (configs/twisted_rpy.toml): generated, built, and equal to
the reference (n_q = 3 exercises the other shapes of the table); and refused on the symmetric rig."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from pmpm_codegen import check
from pmpm_codegen.bindings import Library
from pmpm_codegen.build import build
from pmpm_codegen.config import ConfigError, load_config_text
from pmpm_codegen.pipeline import generate, resolve
from pmpm_codegen.reference import Reference
ROOT = Path(__file__).resolve().parent.parent

def test_twisted_rpy_matches_reference(tmp_path):
    g = generate(ROOT / "configs" / "twisted_rpy.toml", tmp_path / "gen")
    assert g.manifest["config"]["derived"]["n_q"] == 3
    build(tmp_path / "gen", tmp_path / "b", run_tests=True, progress=lambda m: None)
    lib = Library.open(tmp_path / "gen", tmp_path / "b")
    rows = check.compare(lib, Reference(lib.manifest["config"]), lib.manifest["config"], 200, 3, "double-vs-reference")
    assert all(r.ok for r in rows), [r for r in rows if not r.ok]

def test_rpy_refused_on_the_symmetric_rig():
    text = (ROOT / "configs" / "default.toml").read_text()
    text = text.replace('channels = "roll_pitch_pretension"', 'channels = "roll_pitch_yaw"')
    text = re.sub(r"(?m)^d_p_max = \[[^\]]*\]", "d_p_max = [3.0, 3.0, 3.0]", text)
    text = re.sub(r"(?m)^eps2 = \[[^\]]*\]", "eps2 = [1.0, 1.0, 1.0]", text)
    with pytest.raises(ConfigError) as e:
        resolve(cfg=load_config_text(text))
    assert e.value.field == "control.channels" and "cond" in e.value.reason
