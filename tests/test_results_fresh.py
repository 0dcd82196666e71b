"""The committed results are not stale: docs/results.json and the campaign's JSON record the sha256 of
configs/default.toml and configs/plant.toml they were produced from, and these must be the committed files.

When this fails, rerun what produced them (docs/user-guide/campaigns.md): the campaign (`pmpm-codegen tune` per law,
`pmpm-codegen robustness`) and `python -m pmpm_codegen.sim.report`.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from pmpm_codegen.sim.report import sources

DOCS = Path(__file__).resolve().parent.parent / "docs"
RESULTS = [DOCS / "results.json"] + sorted((DOCS / "campaign").glob("*.json"))


@pytest.mark.parametrize("path", RESULTS, ids=lambda p: p.name)
def test_committed_results_match_the_committed_config_and_plant(path):
    """docs/results.json: the whole config and the plant. The campaign's files: the plant and the config
    less its design sections (the campaign's output is written back into those)."""
    rec = json.loads(path.read_text()).get("sources")
    assert rec is not None, f"{path} records no sources (sha256 of config and plant)"
    now = sources()
    keys = ("config_sha256", "plant_sha256") if path.name == "results.json" else ("premise_sha256", "plant_sha256")
    for k in keys:
        assert rec[k] == now[k], (
            f"{path.relative_to(DOCS.parent)}: {k} differs: produced from another config or plant; rerun it"
        )


def test_results_come_from_the_committed_generated_code():
    """docs/results.json names the config sha256 of generated/manifest.json (the code that ran)."""
    manifest = json.loads((DOCS.parent / "generated" / "manifest.json").read_text())
    rec = json.loads((DOCS / "results.json").read_text())["sources"]
    assert rec.get("generated_config_sha256") == manifest["config_sha256"]


def test_the_campaign_results_exist_for_every_law():
    names = {p.name for p in RESULTS}
    assert {"tune_arc.json", "tune_pid.json", "tune_drc.json", "robustness.json"} <= names
