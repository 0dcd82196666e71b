"""The FMUs' variables: one table (:func:`variables`) feeds modelDescription.xml and the wrapper's value
references, names, kinds and start values, so the two cannot disagree.

Names are structured and 1-based (``theta[1]``), units SI (:data:`UNITS`, the FMI unit names the project's
unit strings map onto). Every kind lists its parameters, then its inputs, then its outputs; the entries of a
group (``design``, ``theta``, ...) are contiguous, the wrapper's VR_<GROUP> + index (:func:`groups`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..model import arc, plant

#: FMI unit name -> SI base-unit exponents (UnitDefinitions); the project's unit strings map onto them
UNITS = {
    "1": {},
    "rad": {"rad": 1},
    "rad/s": {"rad": 1, "s": -1},
    "rad/s2": {"rad": 1, "s": -2},
    "rad/s3": {"rad": 1, "s": -3},
    "Pa": {"kg": 1, "m": -1, "s": -2},
    "N.m": {"kg": 1, "m": 2, "s": -2},
    "N": {"kg": 1, "m": 1, "s": -2},
    "s": {"s": 1},
    "1/s": {"s": -1},
    "m": {"m": 1},
    "m/s": {"m": 1, "s": -1},
    "m3": {"m": 3},
    "K": {"K": 1},
    "N.s/m": {"kg": 1, "s": -1},
    "Pa.s/kg": {"m": -1, "s": -1},
    "N.m.s/rad": {"kg": 1, "m": 2, "s": -1, "rad": -1},
    "N.m/rad": {"kg": 1, "m": 2, "s": -2, "rad": -1},
    "N.m/(rad.s)": {"kg": 1, "m": 2, "s": -3, "rad": -1},
    "rad.s": {"rad": 1, "s": 1},
    "1/Pa": {"kg": -1, "m": 1, "s": 2},
    "rad.N.m/s": {"kg": 1, "m": 2, "s": -3, "rad": 1},
}
#: always defined (the units of the interface), whatever a kind uses
BASE_UNITS = ("rad", "Pa", "N.m", "s", "1")
_PROJECT_UNITS = {
    "-": "1",
    "N m": "N.m",
    "N m s/rad": "N.m.s/rad",
    "N s/m": "N.s/m",
    "m^3": "m3",
    "Pa s/kg": "Pa.s/kg",
    "rad N m/s": "rad.N.m/s",
}
ANGLES = ("roll", "pitch", "yaw")


@dataclass
class Var:
    """One scalar FMI variable; ``group`` and ``index`` tie it to the wrapper's VR_<GROUP> + index."""

    name: str
    type: str  # "Real" or "Integer"
    causality: str  # parameter, input, output
    variability: str  # fixed, tunable, discrete, continuous
    start: float | int | None
    unit: str | None
    description: str
    group: str
    index: int = 0
    vr: int = 0

    @property
    def initial(self) -> str | None:
        return "calculated" if self.causality == "output" else ("exact" if self.causality == "parameter" else None)

    @property
    def kind(self) -> str:
        """The wrapper's access class: o output, i input, f fixed parameter, t tunable parameter."""
        return {"output": "o", "input": "i"}.get(self.causality) or ("f" if self.variability == "fixed" else "t")

    @property
    def start_xml(self) -> str:
        return repr(float(self.start)) if self.type == "Real" else str(int(self.start))


def _unit(u: str) -> str | None:
    """The FMI unit for a project unit string, or None for 'mixed' and channel-dependent units."""
    u = _PROJECT_UNITS.get(u, u)
    return u if u in UNITS else None


def _controller_vars(si: dict, closed: bool) -> list[Var]:
    """mode, the design vector, the PID gains; then (controller only) the measured inputs."""
    nq = si["derived"]["n_q"]
    v: list[Var] = [
        Var(
            "mode",
            "Integer",
            "parameter",
            "fixed",
            0,
            None,
            "control law: 0 ARC, 1 DRC (ARC without adaptation), 2 PID; setting it loads that law's generated "
            "design vector (pmpm_ctrl_set_mode): set design.* after it",
            "mode",
        )
    ]
    dflt = arc.design_vector(si["design"], nq)
    units = {name: (unit, doc) for name, _, unit, doc in arc.DESIGN_FIELDS}
    for name, off, n in arc.design_layout(nq):
        unit, doc = units[name]
        fu = _unit(unit)
        for i in range(n):
            v.append(
                Var(
                    f"design.{name}[{i + 1}]",
                    "Real",
                    "parameter",
                    "tunable",
                    dflt[off + i],
                    fu,
                    f"{doc}, entry {i + 1} (PMPM_DESIGN_{name.upper()} + {i})" + ("" if fu else f" [{unit}]"),
                    "design",
                    off + i,
                )
            )
    pid = si["pid"]
    for i, (key, unit, doc) in enumerate(
        (
            ("kp", "N.m/rad", "PID proportional gain"),
            ("ki", "N.m/(rad.s)", "PID integral gain"),
            ("kd", "N.m.s/rad", "PID derivative gain"),
            ("integral_limit", "rad.s", "PID integral limit"),
            ("pressure_gain", "1/Pa", "PID mean-pressure (pretension) gain"),
        )
    ):
        v.append(
            Var(
                f"pid.{key}",
                "Real",
                "parameter",
                "tunable",
                pid[key],
                unit,
                doc + " (pmpm_ctrl_set_pid_gains)",
                "pid",
                i,
            )
        )
    if not closed:
        p0 = si["design"]["operating_point"]["pressure_gauge"]
        for i in range(3):
            v.append(
                Var(
                    f"theta[{i + 1}]",
                    "Real",
                    "input",
                    "discrete",
                    0.0,
                    "rad",
                    f"measured {ANGLES[i]} angle",
                    "theta",
                    i,
                )
            )
        for i in range(3):
            v.append(
                Var(
                    f"p[{i + 1}]",
                    "Real",
                    "input",
                    "discrete",
                    p0[i],
                    "Pa",
                    f"measured gauge pressure of muscle {i + 1}",
                    "p",
                    i,
                )
            )
    pre = "ref." if closed else ""
    for g, unit, what in (
        ("yd", "rad", "reference"),
        ("yd_dot", "rad/s", "reference rate"),
        ("yd_ddot", "rad/s2", "reference acceleration"),
        ("yd_dddot", "rad/s3", "reference jerk"),
    ):
        for i in range(nq):
            v.append(
                Var(
                    f"{pre}{g}[{i + 1}]",
                    "Real",
                    "input",
                    "discrete",
                    0.0,
                    unit,
                    f"{what}, {ANGLES[i]}" + (" (used when reference_source = 0)" if closed else ""),
                    g,
                    i,
                )
            )
    return v


def _plant_vars(si: dict, plant_cfg, closed: bool) -> list[Var]:
    """The plant parameter vector, the PWM driver, the initial pressures; (plant only) the duty inputs."""
    v: list[Var] = []
    values = plant_cfg.params()
    for i, (name, unit, doc) in enumerate(plant.PARAMS):
        v.append(
            Var(
                f"plant.{name}",
                "Real",
                "parameter",
                "tunable",
                float(values[i]),
                _unit(unit),
                f"{doc} (truth; plant.toml [truth])",
                "params",
                i,
            )
        )
    for i, (key, doc) in enumerate(
        (
            ("resolution", "PWM timer resolution: on-times are multiples of it"),
            ("min_pulse", "shortest pulse or gap the valve driver emits"),
            ("dt_max", "largest step of the plant integrator (Kutta's RK3)"),
        )
    ):
        v.append(Var(f"pwm.{key}", "Real", "parameter", "fixed", plant_cfg.valves[key], "s", doc, "pwm", i))
    p0 = si["design"]["operating_point"]["pressure_gauge"]
    for i in range(3):
        v.append(
            Var(
                f"p_start[{i + 1}]",
                "Real",
                "parameter",
                "fixed",
                p0[i],
                "Pa",
                f"initial gauge pressure of muscle {i + 1} (the design operating point; the rest of the state "
                "starts at 0)",
                "p_start",
                i,
            )
        )
    if not closed:
        for i in range(6):
            what = "inlet (supply -> muscle" if i < 3 else "outlet (muscle -> atmosphere"
            v.append(
                Var(
                    f"duty[{i + 1}]",
                    "Real",
                    "input",
                    "discrete",
                    0.0,
                    "1",
                    f"{what} {i % 3 + 1}) valve duty in [0, 1], held over the step",
                    "duty",
                    i,
                )
            )
    for i in range(3):
        v.append(
            Var(f"d_p[{i + 1}]", "Real", "input", "discrete", 0.0, "N.m", f"disturbance torque, {ANGLES[i]}", "d_p", i)
        )
    if not closed and "shutoff" in si:  # the supply shut-off valve's command (config [shutoff])
        v.append(
            Var(
                "supply_cut",
                "Integer",
                "input",
                "discrete",
                0,
                None,
                "supply shut-off valve: 1 shut (the controller's supply_cut output), 0 open; held over the step",
                "supply_cut",
            )
        )
    return v


def _sensor_vars(plant_cfg) -> list[Var]:
    s = plant_cfg.sensors
    v = [
        Var(
            "sensor.q_theta",
            "Real",
            "parameter",
            "fixed",
            math.radians(s["angle_resolution_deg"]),
            "rad",
            "angle quantisation step (0: none)",
            "q_theta",
        ),
        Var(
            "sensor.q_p",
            "Real",
            "parameter",
            "fixed",
            s["pressure_resolution"],
            "Pa",
            "pressure quantisation step (0: none)",
            "q_p",
        ),
        Var(
            "sensor.yaw_measured",
            "Integer",
            "parameter",
            "fixed",
            int(bool(s["yaw_measured"])),
            None,
            "1: the controller reads the yaw angle; 0: it reads 0 (the rig)",
            "yaw_measured",
        ),
        Var(
            "reference_source",
            "Integer",
            "parameter",
            "fixed",
            1,
            None,
            "1: the firmware's reference program (pmpm_trajectory, at t = startTime + k Ts); 0: the ref.* inputs",
            "reference_source",
        ),
    ]
    for i in range(3):
        v.append(
            Var(
                f"sensor.theta_offset[{i + 1}]",
                "Real",
                "input",
                "discrete",
                0.0,
                "rad",
                f"added to the {ANGLES[i]} reading before quantising (offset + noise + dither of the sample)",
                "theta_offset",
                i,
            )
        )
    for i in range(3):
        v.append(
            Var(
                f"sensor.p_offset[{i + 1}]",
                "Real",
                "input",
                "discrete",
                0.0,
                "Pa",
                f"added to the pressure reading of muscle {i + 1} before quantising",
                "p_offset",
                i,
            )
        )
    return v


def _outputs(kind: str, nq: int, shutoff: bool = False) -> list[Var]:
    v: list[Var] = []
    if kind in ("plant", "closed-loop"):
        var = "continuous" if kind == "plant" else "discrete"
        for i in range(3):
            v.append(Var(f"theta[{i + 1}]", "Real", "output", var, None, "rad", f"true {ANGLES[i]} angle", "theta", i))
        if kind == "plant":
            for i in range(3):
                v.append(
                    Var(
                        f"theta_dot[{i + 1}]",
                        "Real",
                        "output",
                        var,
                        None,
                        "rad/s",
                        f"true {ANGLES[i]} rate",
                        "theta_dot",
                        i,
                    )
                )
        for i in range(3):
            v.append(
                Var(f"p[{i + 1}]", "Real", "output", var, None, "Pa", f"true gauge pressure of muscle {i + 1}", "p", i)
            )
        if shutoff:
            v.append(
                Var(
                    "p_line",
                    "Real",
                    "output",
                    var,
                    None,
                    "Pa",
                    "true gauge pressure of the line behind the supply shut-off valve (what the inlets see)",
                    "p_line",
                )
            )
    if kind == "closed-loop":
        for i in range(3):
            v.append(
                Var(
                    f"theta_measured[{i + 1}]",
                    "Real",
                    "output",
                    "discrete",
                    None,
                    "rad",
                    f"{ANGLES[i]} as the controller read it at the last sample",
                    "theta_measured",
                    i,
                )
            )
        for i in range(nq):
            v.append(
                Var(
                    f"yd[{i + 1}]",
                    "Real",
                    "output",
                    "discrete",
                    None,
                    "rad",
                    f"reference of the last sample, {ANGLES[i]}",
                    "yd_out",
                    i,
                )
            )
    if kind in ("controller", "closed-loop"):
        for i in range(6):
            what = "inlet (supply -> muscle" if i < 3 else "outlet (muscle -> atmosphere"
            v.append(
                Var(
                    f"duty[{i + 1}]",
                    "Real",
                    "output",
                    "discrete",
                    None,
                    "1",
                    f"{what} {i % 3 + 1}) valve duty in [0, 1] computed at the last sample",
                    "duty",
                    i,
                )
            )
        v.append(
            Var(
                "status",
                "Integer",
                "output",
                "discrete",
                None,
                None,
                "status bits of the last sample (PMPM_STATUS_*, pmpm_controller.h; 0 nominal)",
                "status",
            )
        )
        if shutoff:
            v.append(
                Var(
                    "supply_cut",
                    "Integer",
                    "output",
                    "discrete",
                    None,
                    None,
                    "supply shut-off valve commanded shut at the last sample (1; PMPM_STATUS_SUPPLY_CUT), else 0",
                    "supply_cut",
                )
            )
    return v


def variables(kind: str, si: dict, plant_cfg=None) -> list[Var]:
    """The FMU's variables in order (parameters, inputs, outputs), with value references 0, 1, ..."""
    nq = si["derived"]["n_q"]
    v: list[Var] = []
    if kind in ("controller", "closed-loop"):
        v += _controller_vars(si, closed=kind == "closed-loop")
    if kind in ("plant", "closed-loop"):
        v += _plant_vars(si, plant_cfg, closed=kind == "closed-loop")
    if kind == "closed-loop":
        v += _sensor_vars(plant_cfg)
    v += _outputs(kind, nq, "shutoff" in si)
    for i, var in enumerate(v):
        var.vr = i
    return v


def groups(vs: list[Var]) -> list[dict]:
    """VR_<GROUP> first value reference and size of each group (contiguous by construction)."""
    out: dict[str, dict] = {}
    for var in vs:
        g = out.setdefault(var.group, {"name": var.group, "first": var.vr, "size": 0})
        if var.vr != g["first"] + g["size"] or var.index != g["size"]:
            raise AssertionError(f"group {var.group} is not contiguous")
        g["size"] += 1
    return list(out.values())
