"""The documentation: a README a newcomer reads in five minutes, and the rest a site that builds cleanly.

README.md stays short and its relative links resolve; `mkdocs build --strict` of mkdocs.yml passes with no
warning (mkdocs.yml turns every link, anchor and nav check into a warning, so a dead link or a page left out
of the nav fails here). The site test needs mkdocs and mkdocs-material: without them it skips unless
PMPM_REQUIRE_TOOLS=1 (CI sets it), as the tool-dependent tests of tests/test_hardening.py do.
"""

from __future__ import annotations

import importlib.util
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
README = ROOT / "README.md"
DOCS = ROOT / "docs"

#: README.md is the five-minute read; the rest lives in docs/
README_MAX_LINES = 250


def need_mkdocs() -> None:
    """Skip (or fail under PMPM_REQUIRE_TOOLS=1) when mkdocs or the material theme is not importable."""
    missing = [
        name
        for name, module in (("mkdocs", "mkdocs"), ("mkdocs-material", "material"))
        if importlib.util.find_spec(module) is None
    ]
    if missing:
        what = " and ".join(missing)
        if os.environ.get("PMPM_REQUIRE_TOOLS") == "1":
            pytest.fail(f"{what} is required (PMPM_REQUIRE_TOOLS=1) but not installed")
        pytest.skip(f"{what} not installed (pip install mkdocs-material)")


def test_site_builds_strict_without_warnings(tmp_path):
    need_mkdocs()
    site = tmp_path / "site"
    # NO_MKDOCS_2_WARNING: mkdocs-material (9.8.2 when written) prints an end-of-life banner under mkdocs, whose
    # last line names this variable (and so contains "WARNING"); it is a notice, not a build warning.
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1", "NO_COLOR": "1"}
    proc = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(site)],
        check=False,
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out[-4000:]
    warnings = [line for line in out.splitlines() if "WARNING" in line]
    assert not warnings, "\n".join(warnings)
    assert (site / "index.html").is_file()


def _nav_pages(node) -> list[str]:
    """Every page path of an mkdocs nav (a list of 'path' or {title: path-or-list})."""
    if isinstance(node, str):
        return [node]
    if isinstance(node, list):
        return [p for item in node for p in _nav_pages(item)]
    if isinstance(node, dict):
        return [p for value in node.values() for p in _nav_pages(value)]
    return []


def test_nav_covers_every_docs_page():
    """mkdocs.yml's nav lists each .md page under docs/ exactly once, and nothing else (no mkdocs needed)."""
    import yaml

    config = yaml.safe_load((ROOT / "mkdocs.yml").read_text())
    assert config["docs_dir"] == "docs" and config["site_dir"] == "site" and config["theme"]["name"] == "material"
    nav = _nav_pages(config["nav"])
    assert len(nav) == len(set(nav)), "a page is in the nav twice"
    pages = sorted(p.relative_to(DOCS).as_posix() for p in DOCS.rglob("*.md"))
    assert sorted(nav) == pages


def test_readme_is_short():
    lines = len(README.read_text().splitlines())
    assert lines < README_MAX_LINES, f"README.md has {lines} lines: move the detail into docs/"


def test_readme_links_resolve():
    """Every relative markdown link of README.md, `](path)`, names a file of the repository (anchors aside)."""
    text = README.read_text()
    targets = re.findall(r"\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)", text)
    assert targets, "README.md links nowhere"
    dead = []
    for target in targets:
        if re.match(r"[a-z][a-z0-9+.-]*:", target, re.IGNORECASE) or target.startswith("#"):
            continue  # http(s), mailto, ... and anchors within the README
        path = target.split("#", 1)[0]
        if not (ROOT / path).exists():
            dead.append(target)
    assert not dead, f"README.md links to missing files: {dead}"


def test_readme_states_the_ci_test_command():
    """CI (.ci/run) runs `python -m pytest`, and the README says so in a code block."""
    blocks = re.findall(r"^```[a-z]*\n(.*?)^```", README.read_text(), re.DOTALL | re.MULTILINE)
    assert any(line.strip() == "python -m pytest" for block in blocks for line in block.splitlines())
    assert "python -m pytest" in (ROOT / ".ci" / "run").read_text().splitlines()
