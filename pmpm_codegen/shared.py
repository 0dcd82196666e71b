"""What the C controller and the Python tools share, defined once here and rendered into the C headers
(templates/pmpm_controller.h.j2): the control laws' mode numbers of ``pmpm_ctrl_set_mode``.
tests/test_shared.py reads the generated header back and compares."""

from __future__ import annotations

#: control laws: the ARC, the same law with adaptation off (DRC), and the PID baseline (PMPM_MODE_*)
MODES = {"arc": 0, "drc": 1, "pid": 2}
