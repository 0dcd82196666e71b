"""The typed manifest (pmpm_codegen/manifest.py): what it reads is the generated folder's manifest.json, and a
folder without one (or with a broken one) is a one-line error naming the file."""

from __future__ import annotations

import json

import pytest

from pmpm_codegen.errors import UserError
from pmpm_codegen.manifest import Manifest
from tests.conftest import GENERATED


def test_fields_are_the_manifest_json():
    raw = json.loads((GENERATED / "manifest.json").read_text())
    m = Manifest.load(GENERATED)
    assert m.data == raw and m.si == raw["config"]
    assert m.n_q == raw["config"]["derived"]["n_q"] == 2
    assert m.sample_time == raw["config"]["control"]["sample_time"]
    assert m.config_sha256 == raw["config_sha256"] and len(m.config_sha256) == 64
    assert [f["name"] for f in m.functions] == [f["name"] for f in raw["functions"]]
    assert m.function("pmpm_observer")["name"] == "pmpm_observer"
    assert m.board == raw["board"] and m.board["file"] == "netduinoplus2.toml"


def test_a_missing_or_broken_manifest_names_the_file(tmp_path):
    with pytest.raises(UserError, match=r"manifest\.json not found: run `pmpm-codegen generate"):
        Manifest.load(tmp_path)
    (tmp_path / "manifest.json").write_text('{"config": ')
    with pytest.raises(UserError, match=r"manifest\.json: unreadable"):
        Manifest.load(tmp_path)
