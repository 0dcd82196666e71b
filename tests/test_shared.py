"""What C and Python share is defined once (pmpm_codegen/shared.py, issue 18 item 3) and rendered into the C
header: the generated header's PMPM_MODE_* are shared.MODES, and every Python user reads that table."""

from __future__ import annotations

import re

from pmpm_codegen import shared
from pmpm_codegen.link import params, pil
from pmpm_codegen.sim import runner

from .conftest import GENERATED


def test_the_header_has_the_modes_of_the_table():
    text = (GENERATED / "include" / "pmpm_controller.h").read_text()
    found = {m.group(1).lower(): int(m.group(2)) for m in re.finditer(r"#define PMPM_MODE_(\w+) (\d+)u", text)}
    assert found == shared.MODES


def test_every_python_user_reads_the_one_table():
    assert runner.MODES is shared.MODES and params.MODES is shared.MODES and pil.CONTROLLERS is shared.MODES


def test_the_header_has_the_status_bits_of_the_table(build_dir):
    """Every PMPM_STATUS_* single bit of the generated header is shared.Status's, by name and value (the text and the
    compiled library as the simulator reads it), REJECTED is the three rejections, and the oracle's copy agrees. The
    bits of a feature the default config does not declare (shared.OPTIONAL_STATUS) are absent (tests/test_shutoff.py
    checks the shut-off's)."""
    from pmpm_codegen import reference
    from pmpm_codegen.bindings import Library

    text = (GENERATED / "include" / "pmpm_controller.h").read_text()
    found = {m.group(1): int(m.group(2), 16) for m in re.finditer(r"#define PMPM_STATUS_(\w+) 0x([0-9a-f]+)u", text)}
    every = {s.name: int(s) for s in shared.Status if s.name not in shared.OPTIONAL_STATUS}
    assert found == every
    assert (
        "#define PMPM_STATUS_REJECTED (PMPM_STATUS_THETA_INVALID | PMPM_STATUS_PRESSURE_INVALID | "
        "PMPM_STATUS_REFERENCE_INVALID)" in text
    )
    assert shared.REJECTED == 0x7
    sim = runner.Simulator.__new__(runner.Simulator)
    sim.ctrl_lib, sim._status_bits = Library.open(GENERATED, build_dir), None
    assert sim.status_bits() == every
    assert {k: int(shared.Status[k]) for k in reference.STATUS} == reference.STATUS
