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
