"""What the C controller and the Python tools share, defined once here and rendered into the C headers
(templates/include/pmpm_controller.h.j2): the control laws' mode numbers of ``pmpm_ctrl_set_mode`` and the bits of the
status word ``pmpm_ctrl_step`` returns. tests/test_shared.py reads the generated header back and compares; the
numpy oracle (reference/) keeps its own copy of the status bits on purpose, and the same test checks they agree."""

from __future__ import annotations

import enum

#: control laws: the ARC, the same law with adaptation off (DRC), and the PID baseline (PMPM_MODE_*)
MODES = {"arc": 0, "drc": 1, "pid": 2}


class Status(enum.IntFlag):
    """The controller's status word (PMPM_STATUS_*; the header's comments say when each is set)."""

    THETA_INVALID = 0x001  # a reading rejected the sample ...
    PRESSURE_INVALID = 0x002
    REFERENCE_INVALID = 0x004
    PRESSURE_CLAMPED = 0x008
    REFERENCE_CLAMPED = 0x010
    NUMERIC = 0x020
    OBSERVER_RESET = 0x040
    DUTY_SATURATED = 0x080
    PARAM_AT_BOUND = 0x100
    PRESSURE_FAULT = 0x200  # fault detection
    POSTURE_FAULT = 0x400
    FAULT_HOLD = 0x800
    PARAMS_REJECTED = 0x1000  # returned by pmpm_params_apply, never by pmpm_ctrl_step
    SUPPLY_CUT = 0x2000  # the supply shut-off valve is commanded shut (config [shutoff] only)
    HOLD_LATCHED = 0x4000  # the hold waits for the operator's re-arm (pmpm_ctrl_rearm; the link's REARM)


#: the status bits a header has only when the config declares their feature (its section): the default header lacks them
OPTIONAL_STATUS = {"SUPPLY_CUT": "shutoff"}

#: PMPM_STATUS_REJECTED: the sample's readings were refused (safe command, nothing learnt)
REJECTED = Status.THETA_INVALID | Status.PRESSURE_INVALID | Status.REFERENCE_INVALID
