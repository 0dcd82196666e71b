"""generate: committed output in sync, byte-identical and deterministic, atomic, with a manifest."""

from __future__ import annotations

import filecmp
import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from pmpm_codegen.cli import main
from pmpm_codegen.config import config_hash

ROOT = Path(__file__).resolve().parent.parent
GENERATED = ROOT / "generated"


def tree(path: Path) -> dict[str, bytes]:
    return {str(p.relative_to(path)): p.read_bytes() for p in sorted(path.rglob("*")) if p.is_file()}


def run_generate(out: Path, *extra, env=None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "pmpm_codegen", "generate", "--out", str(out), *extra],
        capture_output=True,
        text=True,
        env={**os.environ, **(env or {})},
        cwd=ROOT,
    )


@pytest.fixture(scope="module")
def fresh(tmp_path_factory):
    out = tmp_path_factory.mktemp("gen") / "g"
    proc = run_generate(out, env={"PYTHONHASHSEED": "0"})
    assert proc.returncode == 0, proc.stderr
    return out, proc.stdout


def test_generated_folder_is_in_sync_with_the_generator(fresh):
    out, _ = fresh
    a, b = tree(GENERATED), tree(out)
    assert sorted(a) == sorted(b), "file list of generated/ drifted: run `pmpm-codegen generate`"
    drifted = [k for k in a if a[k] != b[k]]
    assert not drifted, f"generated/ drifted from the generator: {drifted}; run `pmpm-codegen generate`"


def test_hash_seed_does_not_change_the_output(fresh, tmp_path):
    out, _ = fresh
    other = tmp_path / "g2"
    assert run_generate(other, env={"PYTHONHASHSEED": "4242"}).returncode == 0
    assert tree(out) == tree(other)


def test_key_order_does_not_change_the_output(fresh, tmp_path):
    """The same config with its sections (and the keys of one section) in another order."""
    out, _ = fresh
    text = (ROOT / "configs" / "default.toml").read_text()
    parts = text.split("\n[")
    head, sections = parts[0], ["[" + s for s in parts[1:]]
    geom = next(s for s in sections if s.startswith("[geometry]"))
    lines = geom.rstrip("\n").split("\n")
    reordered_geom = "\n".join([lines[0]] + lines[1:][::-1]) + "\n"
    sections = [reordered_geom if s is geom else s for s in sections][::-1]
    cfg = tmp_path / "reordered.toml"
    cfg.write_text(head + "\n" + "\n".join(s if s.endswith("\n") else s + "\n" for s in sections))
    other = tmp_path / "g3"
    proc = run_generate(other, "--config", str(cfg))
    assert proc.returncode == 0, proc.stderr
    assert tree(out) == tree(other)


def test_manifest(fresh):
    out, stdout = fresh
    m = json.loads((out / "manifest.json").read_text())
    assert m["generator"]["name"] == "pmpm-codegen"
    assert m["casadi"] and m["sympy"]
    assert m["config_sha256"] == config_hash(m["config"])
    g = m["config"]["geometry"]
    assert {"base_radius", "platform_radius", "pole_height", "base_angles_deg", "platform_angles_deg"} <= set(g)
    assert len(m["config"]["platform"]["inertia"]) == 3
    names = [f["name"] for f in m["functions"]]
    assert names[:3] == ["pmpm_kinematics", "pmpm_inertia", "pmpm_muscle_force"]
    kin = m["functions"][0]
    assert [(p["name"], p["rows"], p["cols"]) for p in kin["inputs"]] == [("theta", 3, 1)]
    assert [(p["name"], p["rows"], p["cols"]) for p in kin["outputs"]][:2] == [("x_m", 3, 1), ("J_p", 3, 3)]
    assert all(f["operations"] > 0 for f in m["functions"])
    for rel, digest in m["files"].items():
        assert hashlib.sha256((out / rel).read_bytes()).hexdigest() == digest
    assert "timestamp" not in json.dumps(m).lower()
    # the summary names every function with its operation count and the stage times
    for f in m["functions"]:
        assert f["name"] in stdout and str(f["operations"]) in stdout
    assert "derive" in stdout and "cse" in stdout and "translate" in stdout and "casadi codegen" in stdout


def test_failed_generation_leaves_the_old_output(tmp_path, monkeypatch, capsys):
    out = tmp_path / "out"
    out.mkdir()
    (out / "keep.txt").write_text("old")
    from pmpm_codegen.export import render

    def boom(*a, **k):
        raise RuntimeError("template exploded")

    monkeypatch.setattr(render, "render_all", boom)
    with pytest.raises(RuntimeError):
        main(["generate", "--out", str(out)])
    assert [p.name for p in out.iterdir()] == ["keep.txt"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_two_generations_at_once_never_mix(tmp_path):
    """Two processes generate into one folder (one float, one double): the result is one of them whole."""
    out = tmp_path / "g"
    procs = [
        subprocess.Popen(
            [sys.executable, "-m", "pmpm_codegen", "generate", "--out", str(out), "--precision", prec],
            cwd=ROOT,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE,
        )
        for prec in ("double", "float")
    ]
    for p in procs:
        assert p.wait() == 0
    m = json.loads((out / "manifest.json").read_text())
    for rel, digest in m["files"].items():
        assert hashlib.sha256((out / rel).read_bytes()).hexdigest() == digest
    hdr = (out / "include" / "pmpm_config.h").read_text()
    assert ("PMPM_USE_FLOAT 1" in hdr) == (m["precision_default"] == "float")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["g"]


def test_float_precision_changes_only_the_default(tmp_path, fresh):
    out, _ = fresh
    f = tmp_path / "gf"
    assert run_generate(f, "--precision", "float").returncode == 0
    diff = filecmp.dircmp(out, f)
    changed = set(diff.diff_files) | {f"include/{x}" for x in filecmp.dircmp(out / "include", f / "include").diff_files}
    assert changed == {"manifest.json", "include/pmpm_config.h"}
