"""A corpus of broken configs: each exits 2 with one line naming the field, no traceback, and the
existing output folder untouched."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

from pmpm_codegen.cli import main

ROOT = Path(__file__).resolve().parent.parent
DEFAULT = (ROOT / "configs" / "default.toml").read_text()


def replace_key(text: str, key: str, value: str) -> str:
    out, n = re.subn(rf"(?m)^{re.escape(key)}\s*=.*$", f"{key} = {value}", text, count=1)
    assert n == 1, key
    return out


def in_section(text: str, section: str, key: str, value: str) -> str:
    head = text.index(f"[{section}]")
    nxt = text.find("\n[", head + 1)
    nxt = len(text) if nxt < 0 else nxt
    return text[:head] + replace_key(text[head:nxt], key, value) + text[nxt:]


def drop_section(text: str, section: str) -> str:
    head = text.index(f"[{section}]")
    nxt = text.find("\n[", head + 1)
    return text[:head] + text[nxt + 1 :]


def drop_key(text: str, key: str) -> str:
    return re.sub(rf"(?m)^{re.escape(key)}\s*=.*\n", "", text, count=1)


CORPUS = [
    ("missing section", drop_section(DEFAULT, "muscle"), "muscle"),
    ("missing key", drop_key(DEFAULT, "kappa"), "air.kappa"),
    ("unknown key", DEFAULT.replace("[geometry]\n", "[geometry]\nbase_radius_mm = 100\n"), "geometry.base_radius_mm"),
    ("unknown section", DEFAULT + "\n[extras]\nx = 1\n", "extras"),
    ("top-level key", "colour = 'red'\n" + DEFAULT, "colour"),
    ("string for a number", replace_key(DEFAULT, "base_radius", '"0.1"'), "geometry.base_radius"),
    ("bool for a number", replace_key(DEFAULT, "unit_mass", "true"), "platform.unit_mass"),
    ("NaN", replace_key(DEFAULT, "pole_height", "nan"), "geometry.pole_height"),
    ("infinite", in_section(DEFAULT, "muscle", "dead_volume", "inf"), "muscle.dead_volume"),
    ("negative length", replace_key(DEFAULT, "pole_height", "-0.33"), "geometry.pole_height"),
    ("zero length", replace_key(DEFAULT, "platform_radius", "0.0"), "geometry.platform_radius"),
    ("wrong vector shape", replace_key(DEFAULT, "base_angles_deg", "[90.0, 210.0]"), "geometry.base_angles_deg"),
    ("wrong matrix shape", replace_key(DEFAULT, "inertia", "[[0.03, 0.0], [0.0, 0.03]]"), "platform.inertia"),
    (
        "non-symmetric inertia",
        replace_key(DEFAULT, "inertia", "[[0.03, 0.01, 0.0], [0.0, 0.03, 0.0], [0.0, 0.0, 0.02]]"),
        "platform.inertia",
    ),
    (
        "indefinite inertia",
        replace_key(DEFAULT, "inertia", "[[0.03, 0.0, 0.0], [0.0, -0.03, 0.0], [0.0, 0.0, 0.02]]"),
        "platform.inertia",
    ),
    ("inverted bounds", in_section(DEFAULT, "bounds", "lambda_a", "[1.4, 1.0]"), "bounds.lambda_a"),
    ("nominal outside bounds", in_section(DEFAULT, "nominal", "lambda_b", "1.6"), "nominal.lambda_b"),
    ("damping outside bounds", replace_key(DEFAULT, "joint_damping", "[3.0, 0.3, 0.3]"), "platform.joint_damping[0]"),
    ("non-positive bandwidth", replace_key(DEFAULT, "tracking_bandwidth", "0.0"), "gains.tracking_bandwidth"),
    ("negative explicit gain", DEFAULT.replace("[gains]\n", "[gains]\nk2 = [-1.0, 16.0]\n"), "gains.k2"),
    ("explicit gain wrong length", DEFAULT.replace("[gains]\n", "[gains]\nkc = [8.0, 8.0, 8.0]\n"), "gains.kc"),
    ("unknown channels", replace_key(DEFAULT, "channels", '"roll_only"'), "control.channels"),
    ("sample time out of range", replace_key(DEFAULT, "sample_time", "2.0"), "control.sample_time"),
    ("duplicate joints", replace_key(DEFAULT, "base_angles_deg", "[90.0, 90.0, 330.0]"), "geometry.base_angles_deg"),
    (
        "muscles leave their stroke",
        replace_key(DEFAULT, "workspace_deg", "[[-25.0, 25.0], [-8.0, 8.0], [-3.0, 3.0]]"),
        "muscle.contraction_range",
    ),
    (
        "singular actuation map",
        in_section(
            in_section(
                in_section(
                    replace_key(DEFAULT, "channels", '"roll_pitch_yaw"'), "robust", "d_p_max", "[3.0, 3.0, 3.0]"
                ),
                "robust",
                "eps2",
                "[1.0, 1.0, 1.0]",
            ),
            "envelope",
            "amplitude_deg",
            "[6.0, -4.0, 2.0]",
        ),
        "control.channels",
    ),
    ("pretension beyond supply", replace_key(DEFAULT, "pretension", "2000.0"), "control.pretension"),
    (
        "reject range misses supply",
        replace_key(DEFAULT, "pressure_reject", "[-0.5e5, 4.0e5]"),
        "limits.pressure_reject",
    ),
    ("observer reset zero", replace_key(DEFAULT, "reset_after", "0"), "observer.reset_after"),
    (
        "envelope beyond the workspace",
        replace_key(DEFAULT, "amplitude_deg", "[9.0, -4.0]"),
        "envelope.amplitude_deg[0]",
    ),
    ("envelope amplitude zero", replace_key(DEFAULT, "amplitude_deg", "[6.0, 0.0]"), "envelope.amplitude_deg"),
    (
        "envelope too fast for the sampling",
        replace_key(DEFAULT, "frequency_range_hz", "[0.05, 20.0]"),
        "envelope.frequency_range_hz",
    ),
    ("sweep of one point", replace_key(DEFAULT, "sweep_points", "1"), "envelope.sweep_points"),
    ("truncated TOML", DEFAULT[: DEFAULT.index("effective_area") + 21], "not valid TOML"),
    ("not UTF-8", DEFAULT.encode().replace(b"# Festo DMSP-20-300", b"# Festo \xff\xfe DMSP"), "not UTF-8"),
]


@pytest.fixture()
def existing_output(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "keep.txt").write_text("previous generation")
    return out


@pytest.mark.parametrize("name,text,field", CORPUS, ids=[c[0] for c in CORPUS])
def test_broken_config(name, text, field, tmp_path, existing_output, capsys):
    cfg = tmp_path / "broken.toml"
    cfg.write_bytes(text if isinstance(text, bytes) else text.encode())
    rc = main(["generate", "--config", str(cfg), "--out", str(existing_output)])
    err = capsys.readouterr().err.strip()
    assert rc == 2
    assert len(err.splitlines()) == 1, err
    assert err.startswith("pmpm-codegen: config error:")
    assert field in err, err
    assert "Traceback" not in err
    assert sorted(p.name for p in existing_output.iterdir()) == ["keep.txt"]
    assert (existing_output / "keep.txt").read_text() == "previous generation"
    assert not [p for p in existing_output.parent.iterdir() if p.name.startswith(".out.tmp")]


def test_corpus_is_large_enough():
    assert len(CORPUS) >= 20


def test_broken_config_as_a_new_user_runs_it(tmp_path):
    """Through a real process: exit status 2, one line on stderr, no traceback."""
    cfg = tmp_path / "broken.toml"
    cfg.write_text(replace_key(DEFAULT, "pole_height", "-1.0"))
    proc = subprocess.run(
        [sys.executable, "-m", "pmpm_codegen", "generate", "--config", str(cfg), "--out", str(tmp_path / "o")],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 2
    assert proc.stderr.strip() == "pmpm-codegen: config error: geometry.pole_height: must be positive"
    assert not (tmp_path / "o").exists()


def test_missing_config_file(tmp_path, capsys):
    rc = main(["generate", "--config", str(tmp_path / "nope.toml"), "--out", str(tmp_path / "o")])
    assert rc == 2
    assert "cannot read" in capsys.readouterr().err
