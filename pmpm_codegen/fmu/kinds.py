"""The three FMU kinds: what each is called, what it says it is, which template and generated C it is made of.

- controller: the generated controller (pmpm_ctrl_step), one sample per control.sample_time;
- plant: the simulator's truth plant (pmpm_plant_period), the PWM applied pulse by pulse;
- closed-loop: the simulator's closed loop (pmpm_sim_sample: sensors, controller, plant).

The wrapper of a kind is ``templates/fmu/`` + :data:`TEMPLATES` [kind]: the kind's part, which extends the
FMI 2.0 code every kind shares (``templates/fmu/fmu.c.j2``).
"""

from __future__ import annotations

KINDS = ("controller", "plant", "closed-loop")
#: model identifier (name of the shared library) of each kind
IDENTIFIERS = {"controller": "pmpm_controller_fmu", "plant": "pmpm_plant_fmu", "closed-loop": "pmpm_closed_loop_fmu"}
#: the kind's wrapper template under templates/ (it extends fmu/fmu.c.j2, the common FMI 2.0 code)
TEMPLATES = {
    "controller": "fmu/kind_controller.c.j2",
    "plant": "fmu/kind_plant.c.j2",
    "closed-loop": "fmu/kind_closed_loop.c.j2",
}
#: the generated C each kind compiles (pmpm_math.c is the float build's pow; compiled for completeness)
_COMMON = ("pmpm_model_casadi.c", "pmpm_model.c", "pmpm_math.c")
GENERATED_SOURCES = {
    "controller": _COMMON + ("pmpm_controller.c",),
    "plant": _COMMON + ("pmpm_plant.c",),
    "closed-loop": _COMMON + ("pmpm_controller.c", "pmpm_plant.c", "pmpm_trajectory.c", "pmpm_sim.c"),
}
GENERATED_HEADERS = (
    "pmpm_config.h",
    "pmpm_model.h",
    "pmpm_model_casadi.h",
    "pmpm_controller.h",
    "pmpm_plant.h",
    "pmpm_trajectory.h",
    "pmpm_sim.h",
)
#: the rendered wrapper's file name in sources/
WRAPPER = "fmu_wrapper.c"
#: the modelDescription.xml description of each kind
DESCRIPTIONS = {
    "controller": "pmpm-codegen valve-board controller (ARC, DRC or PID, pmpm_ctrl_step), one sample per "
    "control.sample_time",
    "plant": "pmpm-codegen simulator plant (truth model, PWM applied pulse by pulse, pmpm_plant_period)",
    "closed-loop": "pmpm-codegen closed loop of pmpm-codegen simulate: sensors, controller, plant, one-sample "
    "computation delay",
}
