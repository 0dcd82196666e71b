"""FMI 2.0 co-simulation FMUs of the generated controller, the simulator's plant and the closed loop.

``pmpm-codegen fmu --what controller|plant|closed-loop --out F.fmu`` packs the generated C (the same
files the CMake build compiles) with a wrapper rendered from ``templates/fmu/fmu.c.j2`` into an FMU:

    modelDescription.xml            rendered from templates/fmu/modelDescription.xml.j2
    sources/                        the wrapper, the generated C it needs, the FMI 2.0 headers (copied
                                    from fmpy's c-code/ folder)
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
- closed-loop: the simulator's loop of templates/src/pmpm_sim.c sample for sample (sensors read the
  plant plus the offset inputs, quantised; pmpm_ctrl_step; the plant advances one period with the
  previous sample's duties), the reference from inputs or the firmware's reference program.

``pmpm-codegen fmu --cross-check DIR`` (:func:`write_cross_check`) writes the three FMUs in the layout
of the FMI cross-check repository (modelica/fmi-cross-check, FMI-CROSS-CHECK-RULES.md), with reference
results computed by the generated C itself (the CMake build's libpmpm_double.so), not by an importer:

    DIR/fmus/2.0/cs/linux64/pmpm-codegen/<version>/<model>/
        <model>.fmu         the FMU (zip entries dated 1980-01-01: the same sources give the same bytes)
        <model>_in.csv      every input of the FMU, one row per sample (held over the step)
        <model>_ref.csv     time, then every output, at StartTime, StartTime + StepSize, ..., StopTime
        <model>_ref.opt     StartTime, StopTime, StepSize, RelTol
        README.md           what the run is and where its reference comes from

One closed-loop experiment feeds all three (the firmware's reference program, the plant's sensor
errors, a torque step): the closed loop's reference is pmpm_sim_run (the simulator's C loop); the
controller's inputs are the readings and reference of that run, its reference pmpm_ctrl_step called
directly; the plant's inputs are the duties the loop applied and the torque, its reference
pmpm_plant_period called directly.
"""

from __future__ import annotations

import hashlib
import html
import json
import math
import os
import shutil
import subprocess
import tempfile
import uuid
import zipfile
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from . import __version__ as _version
from .errors import InputError, UserError
from .manifest import Manifest

KINDS = ("controller", "plant", "closed-loop")
#: model identifier (name of the shared library) of each kind
IDENTIFIERS = {"controller": "pmpm_controller_fmu", "plant": "pmpm_plant_fmu", "closed-loop": "pmpm_closed_loop_fmu"}
FMI_HEADERS = ("fmi2Functions.h", "fmi2FunctionTypes.h", "fmi2TypesPlatform.h")
#: the generated C each kind compiles (pmpm_math.c is the float build's pow; compiled for completeness)
_COMMON = ("pmpm_model_casadi.c", "pmpm_model.c", "pmpm_math.c")
GENERATED_SOURCES = {
    "controller": _COMMON + ("pmpm_controller.c",),
    "plant": _COMMON + ("pmpm_plant.c",),
    "closed-loop": _COMMON + ("pmpm_controller.c", "pmpm_plant.c", "pmpm_trajectory.c"),
}
GENERATED_HEADERS = (
    "pmpm_config.h",
    "pmpm_model.h",
    "pmpm_model_casadi.h",
    "pmpm_controller.h",
    "pmpm_plant.h",
    "pmpm_trajectory.h",
)
WRAPPER = "fmu_wrapper.c"
#: flags of every object (double precision; never -ffast-math: the controller's input checks use isfinite)
CFLAGS = ["-std=c99", "-O2", "-fPIC", "-fvisibility=hidden", "-DPMPM_USE_FLOAT=0"]
WARNINGS = {
    "wrapper": ["-Wall", "-Wextra", "-Wpedantic", "-Wshadow", "-Wconversion", "-Werror"],
    "pmpm_model_casadi.c": ["-Wall", "-Wextra", "-Wno-unused-parameter"],  # CasADi's unused iw, w, mem
    "other": ["-Wall", "-Wextra"],
}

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
DESCRIPTIONS = {
    "controller": "pmpm-codegen valve-board controller (ARC, DRC or PID, pmpm_ctrl_step), one sample per "
    "control.sample_time",
    "plant": "pmpm-codegen simulator plant (truth model, PWM applied pulse by pulse, pmpm_plant_period)",
    "closed-loop": "pmpm-codegen closed loop of pmpm-codegen simulate: sensors, controller, plant, one-sample "
    "computation delay",
}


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
    from .model import arc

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
    from .model import plant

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
            ("dt_max", "largest RK4 step of the plant integrator"),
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


def _outputs(kind: str, nq: int) -> list[Var]:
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
    v += _outputs(kind, nq)
    for i, var in enumerate(v):
        var.vr = i
    return v


def _groups(vs: list[Var]) -> list[dict]:
    """VR_<GROUP> first value reference and size of each group (contiguous by construction)."""
    out: dict[str, dict] = {}
    for var in vs:
        g = out.setdefault(var.group, {"name": var.group, "first": var.vr, "size": 0})
        if var.vr != g["first"] + g["size"] or var.index != g["size"]:
            raise AssertionError(f"group {var.group} is not contiguous")
        g["size"] += 1
    return list(out.values())


def _c_string(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def render(kind: str, manifest: dict, plant_cfg) -> tuple[str, str, list[Var]]:
    """(modelDescription.xml, wrapper C, variables) for one kind."""
    from .export.render import c_literal, context, environment

    si = manifest["config"]
    ctx = context(manifest, "double")
    vs = variables(kind, si, plant_cfg)
    ident = IDENTIFIERS[kind]
    digest = hashlib.sha256(json.dumps(manifest, sort_keys=True).encode()).hexdigest()
    guid = f"{{{uuid.uuid5(uuid.NAMESPACE_URL, f'pmpm-codegen-fmu:{kind}:{_version}:{digest}')}}}"
    used_units = sorted({v.unit for v in vs if v.unit} | set(BASE_UNITS))
    env = environment()
    env.filters["cstr"] = _c_string
    env.filters["x"] = lambda t: html.escape(str(t), quote=True)
    fmu_ctx = {
        **ctx,
        "kind": kind,
        "description": DESCRIPTIONS[kind],
        "ident": ident,
        "guid": guid,
        "variables": vs,
        "groups": _groups(vs),
        "units": [(u, UNITS[u]) for u in used_units],
        "sources": [WRAPPER] + list(GENERATED_SOURCES[kind]),
        "has_controller": kind in ("controller", "closed-loop"),
        "has_plant": kind in ("plant", "closed-loop"),
        "closed": kind == "closed-loop",
        "stop_time": 10.0,
        "real_start": [c_literal(v.start) if v.type == "Real" and v.start is not None else "0.0" for v in vs],
        "int_start": [str(int(v.start)) if v.type == "Integer" and v.start is not None else "0" for v in vs],
        "outputs": [i + 1 for i, v in enumerate(vs) if v.causality == "output"],
    }
    xml = env.get_template("fmu/modelDescription.xml.j2").render(**fmu_ctx)
    c = env.get_template("fmu/fmu.c.j2").render(**fmu_ctx)
    return xml, c, vs


def _compile(cc: str, src: Path, obj: Path, inc: Path) -> tuple[Path, subprocess.CompletedProcess]:
    warn = WARNINGS["wrapper"] if src.name == WRAPPER else WARNINGS.get(src.name, WARNINGS["other"])
    cmd = [cc, *CFLAGS, *warn, "-I", str(inc), "-c", str(src), "-o", str(obj)]
    return src, subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def _first_error(text: str) -> str:
    lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
    for ln in lines:
        if "error" in ln:
            return ln
    return lines[0] if lines else "no output"


def _zip_add(zf: zipfile.ZipFile, path: Path, name: str, mode: int = 0o644) -> None:
    """Add a file with a fixed date (1980-01-01) and mode: no build time in the FMU."""
    info = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
    info.compress_type = zipfile.ZIP_DEFLATED
    info.external_attr = (0o100000 | mode) << 16
    zf.writestr(info, path.read_bytes())


def _load(gen: Path, plant_config) -> tuple[dict, object]:
    """(manifest, plant config) of a generated folder; UserError when the manifest is missing."""
    from .config import ConfigError
    from .sim.plant_config import load_plant_config

    mf = gen / "manifest.json"
    if not mf.is_file():
        raise UserError(f"{mf} not found: run `pmpm-codegen generate --out {gen}` first")
    manifest = Manifest.load(gen).data
    try:
        return manifest, load_plant_config(plant_config, manifest["config"])
    except ConfigError as e:
        raise UserError(f"plant config: {e}") from None


def build_fmu(what: str, out: Path, gen_dir="generated", work_dir=None, progress=print, plant_config=None) -> Path:
    """Write the FMI 2.0 co-simulation FMU ``what`` (controller, plant, closed-loop) to ``out``.

    Renders modelDescription.xml and the wrapper, copies the generated C and the FMI headers (from
    fmpy's c-code/ folder) into sources/, compiles them with the host cc into
    binaries/linux64/<id>.so and zips the tree. The tree is built in ``work_dir`` (kept) or a temporary
    folder; the zip is written beside ``out`` and renamed onto it, so a failure leaves nothing at out.
    ``plant_config``: plant TOML for the plant's start values (default configs/plant.toml).
    """
    if what not in KINDS:
        raise InputError(f"--what: expected one of {', '.join(KINDS)}, got {what!r}")
    gen, out = Path(gen_dir), Path(out)
    mf = gen / "manifest.json"
    if not mf.is_file():
        raise UserError(f"{mf} not found: run `pmpm-codegen generate --out {gen}` first")
    missing = [f"src/{s}" for s in GENERATED_SOURCES[what] if not (gen / "src" / s).is_file()]
    missing += [f"include/{h}" for h in GENERATED_HEADERS if not (gen / "include" / h).is_file()]
    if missing:
        raise UserError(f"{gen} lacks {', '.join(missing)}: regenerate it with `pmpm-codegen generate --out {gen}`")
    cc = shutil.which("cc")
    if cc is None:
        raise UserError(
            "cc not found on PATH: the FMU's binary is compiled with the host C compiler (apt-get install gcc)"
        )
    try:
        import fmpy
    except ImportError:
        raise UserError("fmpy is not installed (pip install fmpy): the FMI 2.0 headers are copied from it") from None
    headers = Path(fmpy.__file__).parent / "c-code"
    if not all((headers / h).is_file() for h in FMI_HEADERS):
        raise UserError(f"{headers} lacks the FMI 2.0 headers {', '.join(FMI_HEADERS)}")
    if not out.parent.is_dir():
        raise InputError(f"--out: folder {out.parent} does not exist")

    manifest, plant_cfg = _load(gen, plant_config)
    xml, wrapper, vs = render(what, manifest, plant_cfg)
    ident = IDENTIFIERS[what]

    with tempfile.TemporaryDirectory(prefix="pmpm-fmu-") as tmp:
        root = Path(work_dir) / ident if work_dir else Path(tmp) / ident
        if root.exists():
            shutil.rmtree(root)
        src, obj, binary = root / "sources", root / "obj", root / "binaries" / "linux64"
        for d in (src, obj, binary):
            d.mkdir(parents=True)
        (root / "modelDescription.xml").write_text(xml)
        (src / WRAPPER).write_text(wrapper)
        for h in FMI_HEADERS:
            shutil.copyfile(headers / h, src / h)
        for h in GENERATED_HEADERS:
            shutil.copyfile(gen / "include" / h, src / h)
        for s in GENERATED_SOURCES[what]:
            shutil.copyfile(gen / "src" / s, src / s)
        progress(f"fmu {what}: compiling {1 + len(GENERATED_SOURCES[what])} sources with {cc}")
        sources = [src / WRAPPER] + [src / s for s in GENERATED_SOURCES[what]]
        with ThreadPoolExecutor(max_workers=max(1, min(4, os.cpu_count() or 1))) as pool:
            results = list(pool.map(lambda s: _compile(cc, s, obj / (s.stem + ".o"), src), sources))
        for s, proc in results:
            if proc.returncode != 0:
                raise UserError(f"compiling {s.name} for the {what} FMU failed: {_first_error(proc.stdout)}")
            if proc.stdout.strip() and s.name != "pmpm_model_casadi.c":
                progress(f"  warnings in {s.name}:\n{proc.stdout.rstrip()}")
        so = binary / f"{ident}.so"
        link = [
            cc,
            "-shared",
            "-o",
            str(so),
            *(str(obj / (s.stem + ".o")) for s in sources),
            "-lm",
            "-Wl,--no-undefined",
        ]
        proc = subprocess.run(link, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if proc.returncode != 0:
            raise UserError(f"linking {so.name} failed: {_first_error(proc.stdout)}")
        fd, part = tempfile.mkstemp(prefix=f".{out.name}.", suffix=".part", dir=out.parent)
        os.close(fd)
        try:
            with zipfile.ZipFile(part, "w", zipfile.ZIP_DEFLATED) as zf:
                _zip_add(zf, root / "modelDescription.xml", "modelDescription.xml")
                for f in sorted(src.iterdir()):
                    _zip_add(zf, f, f"sources/{f.name}")
                _zip_add(zf, so, f"binaries/linux64/{so.name}", 0o755)
            os.replace(part, out)
        except BaseException:
            Path(part).unlink(missing_ok=True)
            raise
    progress(f"fmu {what}: {len(vs)} variables, {out.stat().st_size:,} B")
    return out


# --- FMI cross-check layout -------------------------------------------------------------------------

XC_TOOL = "pmpm-codegen"
XC_PLATFORM = "linux64"
#: simulated time of every cross-check run, s: the reference program's step (0.2 s to 1.7 s), then the torque step
XC_STOP_TIME = 3.0
#: the comparison's relative tolerance (of each signal's largest magnitude); the FMUs and the reference
#: compile the same C, so the expected difference is none: 1e-6 leaves ~1e-7 rad on the angles, ~0.3 Pa
#: on the pressures, 1e-6 on the duties (the sensors resolve 9.6e-5 rad and 244 Pa)
XC_REL_TOL = 1e-6
#: the torque step d_p of the cross-check experiment (N m, roll, pitch, yaw) and its time (s)
XC_DISTURBANCE = (1.0, -0.5, 0.0)
XC_DISTURBANCE_TIME = 2.0


def cross_check_dir(root) -> Path:
    """The folder of the exported FMUs in a cross-check repository: fmus/2.0/cs/linux64/<tool>/<version>."""
    return Path(root) / "fmus" / "2.0" / "cs" / XC_PLATFORM / XC_TOOL / _version


@dataclass
class CrossCheckCase:
    """One FMU's cross-check run: the input and reference tables, columns in the FMU's variable order."""

    kind: str
    model: str
    step_size: float
    stop_time: float
    inputs: list[Var]
    outputs: list[Var]
    in_table: object  # (n + 1, len(inputs)) numpy array, row k at t = k step_size
    ref_table: object  # (n + 1, len(outputs))
    reference: str  # where the reference comes from (README.md)


def _fmt(v: Var, x) -> str:
    """A CSV number: shortest round-trip literal for a Real, an integer literal for an Integer."""
    if v.type == "Integer":
        return str(int(x))
    x = float(x)
    if not math.isfinite(x):
        raise AssertionError(f"{v.name} = {x}: a cross-check CSV holds finite numbers only")
    return repr(x)


def _csv(time, vs: list[Var], table) -> str:
    """The cross-check CSV rules: comma separated, quoted names on line 1 (time first), unquoted
    numbers from line 2, no trailing separator, no units or comments."""
    lines = [",".join(f'"{n}"' for n in ["time"] + [v.name for v in vs])]
    for t, row in zip(time, table):
        lines.append(",".join([repr(float(t))] + [_fmt(v, x) for v, x in zip(vs, row)]))
    return "\n".join(lines) + "\n"


def _time(case: CrossCheckCase):
    import numpy as np

    n = len(case.ref_table) - 1
    return np.round(np.arange(n + 1) * case.step_size, 12)


def cross_check_texts(case: CrossCheckCase) -> dict[str, str]:
    """The text files of one model folder (file name -> content); no dates, fixed number formats."""
    t = _time(case)
    files = {f"{case.model}_ref.csv": _csv(t, case.outputs, case.ref_table)}
    if case.inputs:
        files[f"{case.model}_in.csv"] = _csv(t, case.inputs, case.in_table)
    files[f"{case.model}_ref.opt"] = (
        f"StartTime, {0.0!r}\nStopTime, {case.stop_time!r}\nStepSize, {case.step_size!r}\nRelTol, {XC_REL_TOL!r}\n"
    )
    files["README.md"] = (
        f"# {case.model}\n\n{DESCRIPTIONS[case.kind]}.\n\n"
        f"FMI 2.0 co-simulation, exported by pmpm-codegen {_version} (`pmpm-codegen fmu --cross-check`). Every "
        f"parameter keeps its start value. The FMU advances by whole samples of {case.step_size!r} s: simulate with "
        f"StepSize as the communication step; the inputs of `{case.model}_in.csv` are sampled values, held over "
        f"each step (row k is applied over [t_k, t_k+1]).\n\n"
        f"Reference (`{case.model}_ref.csv`): {case.reference}. A result matches it when every Real output is within "
        f"RelTol times the output's largest magnitude of the reference at every communication point and every "
        f"Integer output is equal.\n"
    )
    return files


def cross_check_cases(manifest: dict, plant_cfg, lib, stop_time: float = XC_STOP_TIME) -> dict[str, CrossCheckCase]:
    """The three cross-check runs of one experiment, the references computed by the generated C of
    ``lib`` (a :class:`pmpm_codegen.bindings.Library` of the double build):

    - closed-loop: pmpm_sim_run (the simulator's C loop) with the FMU's start values: ARC, the plant of
      the plant config, the firmware's reference program (pmpm_traj_eval at t_k = k Ts, as the FMU with
      reference_source = 1), the plant config's sensor offsets and noise (drawn as the simulator does,
      sim.runner.inputs, seeded) and a torque step;
    - controller: the readings (quantised, yaw 0) and the reference of that run as inputs,
      pmpm_ctrl_step called on them;
    - plant: the duties the loop applied (computed one sample before) and the torque as inputs,
      pmpm_plant_period called on them.

    Row k of a reference is what the FMU shows at t_k: the plant after k periods, the duties, status,
    readings and reference of sample k - 1 (zero at t_0)."""
    import numpy as np

    from .export.render import reference_program
    from .sim.runner import MODES
    from .sim.runner import inputs as sim_inputs
    from .sim.scenarios import Scenario

    si = manifest["config"]
    nq = si["derived"]["n_q"]
    Ts = si["control"]["sample_time"]
    ffi, c = lib.ffi, lib.lib
    n = int(round(stop_time / Ts))
    if n < 2 or abs(n * Ts - stop_time) > 1e-9 * stop_time:
        raise InputError(f"cross-check stop time {stop_time} s: expected a whole number (>= 2) of samples of {Ts} s")
    m = n + 1  # samples run: the last one only to log the plant at t_n

    # the reference program, evaluated by the generated C at t_k = 0.0 + k Ts (the closed-loop FMU's clock)
    prog = reference_program(si)
    if prog["kind"] != "smooth_step":
        raise AssertionError(f"reference program of kind {prog['kind']}: only smooth_step is replayed")
    traj = ffi.new("pmpm_traj_t *")
    traj.kind = c.PMPM_TRAJ_SMOOTH_STEP
    for i in range(nq):
        traj.start[i], traj.goal[i] = prog["start"][i], prog["goal"][i]
        traj.amplitude[i], traj.phase[i] = prog["amplitude"][i], prog["phase"][i]
    traj.rise_time, traj.t0, traj.period, traj.fade, traj.n_sines = (
        prog["rise_time"],
        prog["t0"],
        prog["period"],
        1.0,
        0,
    )
    buf = ffi.new("pmpm_real[]", 4 * nq)
    ref = np.empty((m, 4, nq))
    for k in range(m):
        c.pmpm_traj_eval(traj, 0.0 + float(k) * Ts, buf)
        ref[k] = np.array(ffi.unpack(buf, 4 * nq)).reshape(4, nq)

    # sensor errors as the simulator draws them (its pre-roll rows dropped) and the torque step
    sc = Scenario(
        "cross-check",
        stop_time,
        lambda t: np.zeros((4, nq)),
        disturbance=lambda t: np.array(XC_DISTURBANCE if t >= XC_DISTURBANCE_TIME else (0.0, 0.0, 0.0)),
    )
    n_pre, _, sensor, dist = sim_inputs(sc, plant_cfg, nq, Ts)
    sensor, dist = np.ascontiguousarray(sensor[n_pre : n_pre + m]), np.ascontiguousarray(dist[n_pre : n_pre + m])
    assert len(sensor) == m

    sens = plant_cfg.sensors
    q_th, q_p = math.radians(sens["angle_resolution_deg"]), sens["pressure_resolution"]
    p0 = si["design"]["operating_point"]["pressure_gauge"]
    params = ffi.new("pmpm_real[]", [float(v) for v in plant_cfg.params()])

    def plant_start():
        x = ffi.new("pmpm_real[]", c.PMPM_PLANT_NX)
        for i in range(3):
            x[6 + i] = p0[i]
        pwm = ffi.new("pmpm_pwm_t *")
        pwm.period, pwm.resolution = Ts, plant_cfg.valves["resolution"]
        pwm.min_pulse, pwm.dt_max = plant_cfg.valves["min_pulse"], plant_cfg.valves["dt_max"]
        return x, pwm

    # closed loop: pmpm_sim_run, no pre-roll
    ctrl = lib.controller()
    c.pmpm_ctrl_set_mode(ctrl.state, MODES["arc"])
    x, pwm = plant_start()
    log = {
        k: np.zeros((m, w))
        for k, w in (
            ("theta", 3),
            ("p", 3),
            ("y", 3),
            ("duty", 6),
            ("beta_p", c.PMPM_NBETA_P),
            ("beta_tau", c.PMPM_NBETA_TAU),
            ("z", nq + 3),
        )
    }
    log["status"] = np.zeros(m, np.uint32)
    keep = [np.ascontiguousarray(ref.reshape(m, -1)), sensor, dist]
    run = ffi.new("pmpm_sim_run_t *")
    run.n, run.n_pre = m, 0
    run.ref, run.sensor, run.d_p = (ffi.from_buffer("pmpm_real[]", a) for a in keep)
    run.q_theta, run.q_p, run.yaw_measured, run.abort = q_th, q_p, int(bool(sens["yaw_measured"])), 0.0
    for k in ("theta", "p", "y", "duty", "beta_p", "beta_tau", "z"):
        setattr(run, k, ffi.from_buffer("pmpm_real[]", log[k]))
    run.status = ffi.from_buffer("uint32_t[]", log["status"])
    if c.pmpm_sim_run(ctrl.state, x, params, pwm, run) != 0 or run.logged != m:
        raise UserError("pmpm_sim_run refused the cross-check run")
    p_meas = log["p"] + sensor[:, 3:]
    if q_p > 0:
        p_meas = np.round(p_meas / q_p) * q_p  # the loop's reading (round half to even, as nearbyint)

    def delayed(a):
        """What the FMU shows at t_k of a value computed at sample k - 1: zero first, the last sample dropped."""
        a = np.asarray(a, float).reshape(m, -1)
        return np.vstack([np.zeros((1, a.shape[1])), a[:-1]])

    # controller: pmpm_ctrl_step on the loop's readings and reference
    ctrl2 = lib.controller()
    c.pmpm_ctrl_set_mode(ctrl2.state, MODES["arc"])
    steps = [ctrl2.step(log["y"][k], p_meas[k], ref[k, 0], ref[k, 1], ref[k, 2], ref[k, 3]) for k in range(n)]
    ctrl_duty = np.vstack([np.zeros(6)] + [d for d, _ in steps])  # row k: computed at sample k - 1
    ctrl_status = np.array([0] + [s for _, s in steps], float)

    # plant: pmpm_plant_period on the duties the loop applied and the torque
    applied = delayed(log["duty"])
    x, pwm = plant_start()
    level = ffi.new("pmpm_real[6]")
    states = [np.array(ffi.unpack(x, 9))]
    for k in range(n):
        c.pmpm_plant_period(
            x, level, ffi.new("pmpm_real[6]", list(applied[k])), ffi.new("pmpm_real[3]", list(dist[k])), params, pwm
        )
        states.append(np.array(ffi.unpack(x, 9)))
    states = np.array(states)

    columns = {
        "controller": (
            {**_cols("theta", log["y"]), **_cols("p", p_meas), **_ref_cols("", ref)},
            {**_cols("duty", ctrl_duty), "status": ctrl_status},
            "pmpm_ctrl_step (the generated controller, ARC with its generated design) called directly on the inputs, "
            "one call per sample; the inputs are the readings and the reference of the closed-loop run "
            "(pmpm_closed_loop_fmu)",
        ),
        "plant": (
            {**_cols("duty", applied), **_cols("d_p", dist)},
            {**_cols("theta", states[:, 0:3]), **_cols("theta_dot", states[:, 3:6]), **_cols("p", states[:, 6:9])},
            "pmpm_plant_period (the generated truth plant, PWM applied pulse by pulse) called directly, one call "
            "per sample, from rest at the initial pressures; the inputs are the duties the closed-loop run applied "
            "and its torque step",
        ),
        "closed-loop": (
            {
                **_ref_cols("ref.", ref),
                **_cols("sensor.theta_offset", sensor[:, :3]),
                **_cols("sensor.p_offset", sensor[:, 3:]),
                **_cols("d_p", dist),
            },
            {
                **_cols("theta", log["theta"]),
                **_cols("p", log["p"]),
                **_cols("theta_measured", delayed(log["y"])),
                **_cols("yd", delayed(ref[:, 0, :])),
                **_cols("duty", delayed(log["duty"])),
                "status": delayed(log["status"].astype(float))[:, 0],
            },
            "pmpm_sim_run (the simulator's closed loop in C, templates/src/pmpm_sim.c) with the FMU's start values: "
            f"ARC, the plant and sensors of the plant config, the firmware's reference program; the inputs are the "
            f"sensor offsets and noise the simulator draws for that plant and a torque step d_p = {XC_DISTURBANCE} "
            "N m at "
            f"t = {XC_DISTURBANCE_TIME} s (the ref.* inputs, unused with reference_source = 1, hold the same program)",
        ),
    }
    cases = {}
    for kind, (ins, outs, where) in columns.items():
        vs = variables(kind, si, plant_cfg)
        vin = [v for v in vs if v.causality == "input"]
        vout = [v for v in vs if v.causality == "output"]
        if set(ins) != {v.name for v in vin} or set(outs) != {v.name for v in vout}:
            raise AssertionError(f"{kind}: the cross-check columns do not match the FMU's inputs and outputs")
        cases[kind] = CrossCheckCase(
            kind,
            IDENTIFIERS[kind],
            Ts,
            round(n * Ts, 12),
            vin,
            vout,
            np.column_stack([ins[v.name] for v in vin]),
            np.column_stack([outs[v.name] for v in vout]),
            where,
        )
    return cases


def _cols(name: str, a) -> dict:
    """name[1], name[2], ... -> the columns of a (m, w) array."""
    import numpy as np

    a = np.asarray(a, float)
    return {f"{name}[{i + 1}]": a[:, i] for i in range(a.shape[1])}


def _ref_cols(prefix: str, ref) -> dict:
    """The reference inputs (yd, yd_dot, yd_ddot, yd_dddot per channel) of a (m, 4, n_q) array."""
    out = {}
    for j, g in enumerate(("yd", "yd_dot", "yd_ddot", "yd_dddot")):
        out.update(_cols(prefix + g, ref[:, j, :]))
    return out


def write_cross_check(
    root, gen_dir="generated", build_dir=None, kinds=KINDS, plant_config=None, progress=print
) -> list[Path]:
    """Write the FMUs ``kinds`` in the FMI cross-check layout under ``root`` (see the module docstring);
    returns the model folders. The reference results come from ``build_dir``'s libpmpm_double.so
    (built there when missing or stale; None: a temporary build)."""
    from .bindings import Library
    from .build import ensure_built

    gen, root = Path(gen_dir), Path(root)
    kinds = list(kinds)
    bad = [k for k in kinds if k not in KINDS]
    if bad:
        raise InputError(f"--what: expected one of {', '.join(KINDS)}, got {bad[0]!r}")
    if root.exists() and not root.is_dir():
        raise InputError(f"--cross-check: {root} exists and is not a folder")
    manifest, plant_cfg = _load(gen, plant_config)
    with tempfile.TemporaryDirectory(prefix="pmpm-xc-") as tmp:
        b = Path(build_dir) if build_dir is not None else Path(tmp) / "build"
        ensure_built(gen, b, progress=progress)
        cases = cross_check_cases(manifest, plant_cfg, Library.open(gen, b, "double"))
    base = cross_check_dir(root)
    dirs = {k: base / IDENTIFIERS[k] for k in kinds}
    for d in dirs.values():
        d.mkdir(parents=True, exist_ok=True)
    # the three builds in parallel: each is mostly the one long compile of pmpm_model_casadi.c
    with ThreadPoolExecutor(max_workers=max(1, min(len(kinds), os.cpu_count() or 1))) as pool:
        fmus = list(
            pool.map(
                lambda k: build_fmu(
                    k, dirs[k] / f"{IDENTIFIERS[k]}.fmu", gen, progress=progress, plant_config=plant_config
                ),
                kinds,
            )
        )
    for k, f in zip(kinds, fmus):
        f.chmod(0o644)  # build_fmu's temporary file is private; a cross-check folder is for others to read
        files = cross_check_texts(cases[k])
        if f"{IDENTIFIERS[k]}_in.csv" not in files:
            (dirs[k] / f"{IDENTIFIERS[k]}_in.csv").unlink(missing_ok=True)
        for name, text in files.items():
            (dirs[k] / name).write_text(text)
        progress(f"cross-check {k}: {dirs[k]}")
    return [dirs[k] for k in kinds]
