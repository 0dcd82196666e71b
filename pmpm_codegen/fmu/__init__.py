"""FMI 2.0 co-simulation FMUs of the generated controller, the simulator's plant and the closed loop.

``pmpm-codegen fmu --what controller|plant|closed-loop --out F.fmu`` packs the generated C (the same
files the CMake build compiles) with a wrapper rendered from ``templates/fmu/`` into an FMU:

    modelDescription.xml            rendered from templates/fmu/modelDescription.xml.j2
    sources/                        the wrapper (templates/fmu/kind_<kind>.c.j2, extending the common FMI
                                    2.0 code of fmu.c.j2), the generated C it needs, the FMI 2.0 headers
                                    (copied from fmpy's c-code/ folder)
    binaries/linux64/<id>.so        those sources compiled with the host cc (double, -O2, -fPIC)

One table of variables (:func:`variables`) feeds both templates: the XML and the wrapper's value
references, names, kinds and start values cannot disagree. Every FMU is a sampled system: a doStep
advances by whole controller samples (control.sample_time), inputs held over the step.

- controller: inputs theta[3], p[3] and the reference (yd, yd_dot, yd_ddot, yd_dddot per controlled
  angle); outputs duty[6] and status of the last sample; parameters mode (0 ARC, 1 DRC, 2 PID; it
  loads that law's generated design vector, as pmpm_ctrl_set_mode does), the design vector (one
  variable per entry, refused values rejected by pmpm_ctrl_set_design) and the five PID gains.
- plant: inputs duty[6], d_p[3]; outputs theta, theta_dot, p (gauge); parameters the plant vector
  (model.plant.PARAMS, start values from configs/plant.toml), the PWM driver and the initial pressures.
- closed-loop: the simulator's loop sample for sample: each doStep sample is pmpm_sim_sample of
  templates/src/pmpm_sim.c, the function pmpm_sim_run calls (sensors read the plant plus the offset
  inputs, quantised; pmpm_ctrl_step; the plant advances one period with the previous sample's duties),
  the reference from inputs or the firmware's reference program.

``pmpm-codegen fmu --cross-check DIR`` (:func:`write_cross_check`) writes the three FMUs in the layout
of the FMI cross-check repository, with reference results computed by the generated C itself
(:mod:`.crosscheck`).

The modules, one job each: :mod:`.kinds` (the three kinds: identifiers, templates, the generated C
they compile), :mod:`.variables` (the table of variables), :mod:`.render` (modelDescription.xml and
the wrapper C), :mod:`.build` (compiling, linking, zipping: :func:`build_fmu`), :mod:`.crosscheck`
(the cross-check cases, CSV files and folders).
"""

from __future__ import annotations

from .build import FMI_HEADERS, WARNINGS, build_fmu
from .build import _load as _load  # (manifest, plant config) of a generated folder: tests read it
from .crosscheck import (
    XC_DISTURBANCE,
    XC_DISTURBANCE_TIME,
    XC_PLATFORM,
    XC_REL_TOL,
    XC_STOP_TIME,
    XC_TOOL,
    CrossCheckCase,
    cross_check_cases,
    cross_check_dir,
    cross_check_texts,
    write_cross_check,
)
from .kinds import DESCRIPTIONS, GENERATED_HEADERS, GENERATED_SOURCES, IDENTIFIERS, KINDS, TEMPLATES, WRAPPER
from .render import render
from .variables import ANGLES, BASE_UNITS, UNITS, Var, variables

__all__ = [
    "ANGLES",
    "BASE_UNITS",
    "DESCRIPTIONS",
    "FMI_HEADERS",
    "GENERATED_HEADERS",
    "GENERATED_SOURCES",
    "IDENTIFIERS",
    "KINDS",
    "TEMPLATES",
    "UNITS",
    "WARNINGS",
    "WRAPPER",
    "XC_DISTURBANCE",
    "XC_DISTURBANCE_TIME",
    "XC_PLATFORM",
    "XC_REL_TOL",
    "XC_STOP_TIME",
    "XC_TOOL",
    "CrossCheckCase",
    "Var",
    "build_fmu",
    "cross_check_cases",
    "cross_check_dir",
    "cross_check_texts",
    "render",
    "variables",
    "write_cross_check",
]
