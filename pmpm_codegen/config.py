"""Load and validate a pmpm-codegen TOML configuration.

The configuration is read strictly: an unknown section or key, a missing key, a wrong type or
shape, a non-finite number or a value outside its physical range raises `ConfigError`, whose
message names the field (``section.key``) and the reason. Nothing is written by this module.

`load_config` returns a `Config`: the validated values in the file's units (``raw``, what the
user wrote, with the fixed keys of the issue such as ``geometry.base_angles_deg``) and the
resolved SI dictionary (``si``) that the model, the manifest and the numpy reference read.
Model-dependent checks (contraction range and conditioning of the actuation map over the
workspace) and the gain design live in `pmpm_codegen.design`, after the model is built.
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from . import resources
from .errors import ConfigError
from .fields import (
    Field,
    between,
    boolean,
    choice,
    integer,
    interval,
    intervals,
    matrix,
    non_negative,
    number,
    parse_toml_text,
    parse_vector,
    positive,
    validate_keys,
    validate_tables,
    vector,
)

CHANNELS = ("roll_pitch_pretension", "roll_pitch_yaw")
ARC_VARIANTS = ("paper", "desired_compensation")
ACCELERATIONS = ("observer", "model")
DELAY_COMPENSATIONS = ("none", "predict")
#: control.hold_release: the law's command at once after a hold, or ramped up (the returning reference waiting);
#: the default where the config is silent: gradual
HOLD_RELEASES = ("immediate", "gradual")
HOLD_RELEASE_DEFAULT = "gradual"
#: control.angle_predictor: the posture predicted from the measured pressures (Eq. 1 over one sample) tested against the
#: angle reading (export/detection.py predictor_band): "report" raises POSTURE_FAULT and nothing else (no hold, no
#: freeze of the adaptation: the closed loop is the same), "hold" also starts the fault hold, "none": no predictor;
#: the default where the config is silent: report
ANGLE_PREDICTORS = ("none", "report", "hold")
ANGLE_PREDICTOR_DEFAULT = "report"
#: control.pid_anti_windup: the PID baseline's anti-windup (model/baseline.py): "conditional" (the integral clamp and
#: conditional integration: no increment that pushes a saturated muscle further), "clamp" (the clamp alone); the
#: default where the config is silent: conditional
PID_ANTI_WINDUPS = ("clamp", "conditional")
PID_ANTI_WINDUP_DEFAULT = "conditional"
#: control.fault_reference: the law's reference while one muscle is short (PRESSURE_FAULT without the hold):
#: "posture" (it waits at the posture measured when the bit rose, its derivatives zero, and returns to the commanded
#: one through the returning reference when the bit clears: templates/src/pmpm_controller.c.j2 wait_short),
#: "command" (the commanded reference, as before); the default where the config is silent: posture
FAULT_REFERENCES = ("posture", "command")
FAULT_REFERENCE_DEFAULT = "posture"
#: control.short_draining: one muscle short (PRESSURE_FAULT) whose reading also fell by more than the residual's band in
#: its window (air leaving a muscle the law feeds: its inlet open on a lost supply): "hold" starts the fault hold,
#: "report" keeps control as for any one short muscle (as before); the default where the config is silent: hold
SHORT_DRAININGS = ("hold", "report")
SHORT_DRAINING_DEFAULT = "hold"
#: control.fault_return: "guarded" (a hold called for while the law's return is under way latches until
#: pmpm_ctrl_rearm, and the returning reference waits at the workspace's edge instead of passing it:
#: templates/src/pmpm_controller.c.j2 held, continue_reference), "plain" (every hold ends by itself, the returning
#: reference may pass the edge, as before); the default where the config is silent: guarded
FAULT_RETURNS = ("guarded", "plain")
FAULT_RETURN_DEFAULT = "guarded"
#: observer.pressure_model: the pressure filter alone, or predicting with Eq. 4 before it corrects toward the reading
PRESSURE_MODELS = ("none", "eq4")


def _symmetric_pd(m):
    n = len(m)
    for i in range(n):
        for j in range(i + 1, n):
            if abs(m[i][j] - m[j][i]) > 1e-12 * max(1.0, abs(m[i][j])):
                return f"must be symmetric (entry [{i}][{j}] = {m[i][j]:g}, [{j}][{i}] = {m[j][i]:g})"
    # Cholesky by hand (3x3) to avoid importing numpy for validation
    L = [[0.0] * n for _ in range(n)]
    for i in range(n):
        for j in range(i + 1):
            s = m[i][j] - sum(L[i][k] * L[j][k] for k in range(j))
            if i == j:
                if s <= 0:
                    return "must be positive definite"
                L[i][i] = math.sqrt(s)
            else:
                L[i][j] = s / L[j][j]
    return None


def _ws_check(ranges):
    for i, (lo, hi) in enumerate(ranges):
        if not (lo >= -60.0 and hi <= 60.0):
            return f"axis {i} range [{lo:g}, {hi:g}] deg leaves the +-60 deg the kinematics supports"
    return None


SCHEMA: dict[str, dict[str, Field]] = {
    "geometry": {
        "base_radius": number("m", positive),
        "platform_radius": number("m", positive),
        "pole_height": number("m", positive),
        "base_angles_deg": vector(3, "deg"),
        "platform_angles_deg": vector(3, "deg"),
    },
    "platform": {
        "inertia": matrix(3, 3, "kg m^2", _symmetric_pd),
        "joint_damping": vector(3, "N m s/rad", positive),
        "unit_mass": number("kg", non_negative),
        "yaw_stiffness": number("N m/rad", non_negative),
        "yaw_preload": number("N m"),
    },
    "muscle": {
        "nominal_length": number("m", positive),
        "fitting_length": number("m", non_negative),
        "inner_radius": number("m", positive),
        "braid_angle_deg": number("deg", between(0.0, 90.0)),
        "force_a": number("m^2", positive),
        "force_b": number("m^2", positive),
        "force_k": number("-", positive),
        "rubber_force": vector(3, "N"),
        "contraction_range": interval("-", between(-0.5, 1.0, closed=True)),
        "dead_volume": number("m^3", non_negative),
    },
    "valve": {
        "effective_area": number("m^2", positive),
        "pwm_frequency": number("Hz", positive),
        "opening_time": number("s", non_negative),
        "flow_gain_floor": number("-", between(0.0, 1.0)),
    },
    "air": {
        "gas_constant": number("J/(kg K)", positive),
        "temperature": number("K", positive),
        "kappa": number("-", lambda x: None if x > 1.0 else "must exceed 1"),
        "supply_pressure": number("Pa gauge", positive),
        "atmospheric_pressure": number("Pa", positive),
    },
    "control": {
        "sample_time": number("s", between(0.0, 1.0)),
        "channels": choice(CHANNELS),
        "arc_variant": choice(ARC_VARIANTS, optional=True),
        "acceleration": choice(ACCELERATIONS, optional=True),
        "delay_compensation": choice(DELAY_COMPENSATIONS, optional=True),
        "hold_release": choice(HOLD_RELEASES, optional=True),
        "angle_predictor": choice(ANGLE_PREDICTORS, optional=True),
        "pid_anti_windup": choice(PID_ANTI_WINDUPS, optional=True),
        "fault_reference": choice(FAULT_REFERENCES, optional=True),
        "fault_return": choice(FAULT_RETURNS, optional=True),
        "short_draining": choice(SHORT_DRAININGS, optional=True),
        "pretension": number("N", positive),
        "workspace_deg": intervals(3, "deg", _ws_check),
        "condition_limit": number("-", lambda x: None if x > 1.0 else "must exceed 1"),
        "smooth_abs": number("-", positive),
    },
    "gains": {
        "tracking_bandwidth": number("rad/s", positive),
        "task_bandwidth": number("rad/s", positive),
        "actuator_bandwidth": number("rad/s", positive),
        "parameter_rate_ratio": number("-", positive),
        "lumped_rate_scale": number("-", positive, optional=True),
        "reference_speed": number("rad/s", positive),
        "reference_flow": number("kg/s", positive),
        "kc": vector("nq", "1/s", positive, optional=True),
        "k2": vector("nq", "1/s", positive, optional=True),
        "k3": vector("nch", "1/s", positive, optional=True),
        "gamma_p": Field(lambda f, v, nq: parse_vector(f, v, 3 + nq), "mixed", positive, optional=True),
        "gamma_tau": vector(9, "mixed", positive, optional=True),
    },
    "robust": {
        "gain_ratio": number("-", positive, optional=True),
        "d_p_max": vector("nq", "N m", non_negative),
        "d_3_max": vector("nch", "channel units/s", non_negative),
        "eps2": vector("nq", "rad^2/s^3", positive, optional=True),
        "eps3": vector("nch", "channel units^2/s", positive, optional=True),
    },
    "bounds": {
        "joint_damping": interval("N m s/rad", lambda r: None if r[0] > 0 else "lower bound must be positive"),
        "task_disturbance": interval("N m"),
        "lambda_a": interval("-", positive),
        "lambda_b": interval("-", positive),
        "muscle_disturbance": intervals(3, "channel units/s"),
    },
    "nominal": {
        "lambda_a": number("-", positive),
        "lambda_b": number("-", positive),
    },
    "observer": {
        "bandwidth": number("rad/s", positive),
        "reset_after": integer("samples", lambda x: None if x >= 1 else "must be at least 1"),
        "pressure_filter": number("-", lambda x: None if 0 < x <= 1 else "must be in (0, 1]", optional=True),
        "pressure_model": choice(PRESSURE_MODELS, optional=True),
    },
    "pid": {
        "kp": number("N m/rad", positive),
        "ki": number("N m/(rad s)", non_negative),
        "kd": number("N m s/rad", non_negative),
        "integral_limit": number("rad s", positive),
        "pressure_gain": number("1/Pa", positive),
        "observer_bandwidth": number("rad/s", positive, optional=True),
        "pressure_filter": number("-", lambda x: None if 0 < x <= 1 else "must be in (0, 1]", optional=True),
        "pressure_model": choice(PRESSURE_MODELS, optional=True),
    },
    "limits": {
        "angle_reject_deg": number("deg", between(0.0, 180.0)),
        "pressure_reject": interval("Pa gauge"),
        "reference_rate_max": number("rad/s", positive),
        "reference_accel_max": number("rad/s^2", positive),
        "reference_jerk_max": number("rad/s^3", positive),
    },
    "envelope": {
        "amplitude_deg": vector("nq", "deg", lambda x: None if all(v != 0 for v in x) else "must not be 0"),
        "frequency_range_hz": interval("Hz", positive),
        "sweep_points": integer("-", lambda x: None if 2 <= x <= 64 else "must lie in [2, 64]"),
    },
}


#: shutoff.position: where the supply shut-off valve sits; "supply": between the supply (its regulator and hose, the
#: plant's droop) and the three inlet valves, so that closing it cuts the air of every muscle
SHUTOFF_POSITIONS = ("supply",)

#: Sections a config may leave out (the feature is then absent: generated code and results as without it). A
#: present one is read as strictly as the others.
OPTIONAL_SCHEMA: dict[str, dict[str, Field]] = {
    # the supply shut-off valve (docs/design-notes.md, "The supply shut-off valve"): the controller closes it when
    # an inlet passes air it was not commanded to (a stuck-open inlet), latched until pmpm_ctrl_init
    "shutoff": {
        "position": choice(SHUTOFF_POSITIONS),
        "response_time": number("s", between(0.0, 1.0)),
        "vents": boolean(),
        "line_volume": number("m^3", positive),
        "flow_resistance": number("Pa s/kg", positive),
    },
}


@dataclass(frozen=True)
class Config:
    """A validated configuration: ``raw`` in file units, ``si`` resolved to SI, and its source."""

    raw: dict
    si: dict
    source: str

    @property
    def n_q(self) -> int:
        return self.si["derived"]["n_q"]

    @property
    def sha256(self) -> str:
        return config_hash(self.si)


def canonical_json(obj: Any) -> str:
    """JSON with sorted keys and fixed float formatting: the hashed, committed form."""
    return json.dumps(obj, sort_keys=True, indent=1, allow_nan=False)


#: the sections of the resolved dictionary that the generator computes; the rest is what the user wrote
COMPUTED_SECTIONS = ("derived", "design", "design_pid", "checks")


def user_config(si: dict) -> dict:
    """The config as written (validated, in file units): ``si`` less its computed sections."""
    return {k: v for k, v in si.items() if k not in COMPUTED_SECTIONS}


def config_hash(si: dict) -> str:
    """sha256 of the canonical JSON of what the user wrote (``user_config``): the computed sections
    are left out, so the hash names the input, whatever machine derived the design from it."""
    return hashlib.sha256(canonical_json(user_config(si)).encode()).hexdigest()


def validate(doc: dict) -> dict:
    """Check ``doc`` against `SCHEMA` and the cross-field rules; return the values in file units."""
    # the number of task channels decides the shape of several vectors: read it first
    control = doc.get("control") if isinstance(doc, dict) else None
    channels = control.get("channels") if isinstance(control, dict) else None
    n_q = 3 if channels == "roll_pitch_yaw" else 2
    if isinstance(doc, dict):
        for sec in doc:
            if sec not in SCHEMA and sec not in OPTIONAL_SCHEMA:
                raise ConfigError(sec, f"unknown section (known: {', '.join([*SCHEMA, *OPTIONAL_SCHEMA])})")
    main = {k: v for k, v in doc.items() if k not in OPTIONAL_SCHEMA} if isinstance(doc, dict) else doc
    out = validate_tables(main, SCHEMA, n_q)
    for sec, fields in OPTIONAL_SCHEMA.items():
        if sec in doc:
            if not isinstance(doc[sec], dict):
                raise ConfigError(sec, f"must be a table, got {type(doc[sec]).__name__}")
            out[sec] = validate_keys(sec, doc[sec], fields, n_q)
    _cross_checks(out)
    return out


def _cross_checks(c: dict) -> None:
    m = c["muscle"]
    g = c["geometry"]
    lo, hi = m["contraction_range"]
    if hi >= 1.0:
        raise ConfigError("muscle.contraction_range", "upper contraction must be below 1")
    # the effective area a (1 - k eps)^2 - b must stay positive over the contraction range
    for eps in (lo, hi):
        area = m["force_a"] * (1 - m["force_k"] * eps) ** 2 - m["force_b"]
        if area <= 0:
            raise ConfigError(
                "muscle.force_b",
                f"effective area a(1-k eps)^2 - b = {area:.3g} m^2 is not positive at eps = {eps:g}",
            )
    if m["nominal_length"] + m["fitting_length"] <= 0:
        raise ConfigError("muscle.nominal_length", "muscle plus fittings must have positive length")
    if len({round(a % 360.0, 9) for a in g["base_angles_deg"]}) < 3:
        raise ConfigError("geometry.base_angles_deg", "the three base joints must be distinct")
    if len({round(a % 360.0, 9) for a in g["platform_angles_deg"]}) < 3:
        raise ConfigError("geometry.platform_angles_deg", "the three platform joints must be distinct")
    b = c["bounds"]
    cs_lo, cs_hi = b["joint_damping"]
    for i, cs in enumerate(c["platform"]["joint_damping"]):
        if not cs_lo <= cs <= cs_hi:
            raise ConfigError(
                f"platform.joint_damping[{i}]",
                f"nominal {cs:g} lies outside bounds.joint_damping [{cs_lo:g}, {cs_hi:g}]",
            )
    for key in ("lambda_a", "lambda_b"):
        lo_, hi_ = b[key]
        if not lo_ <= c["nominal"][key] <= hi_:
            raise ConfigError(
                f"nominal.{key}", f"nominal {c['nominal'][key]:g} lies outside bounds.{key} [{lo_:g}, {hi_:g}]"
            )
    lo_, hi_ = b["task_disturbance"]
    if not lo_ <= 0.0 <= hi_:
        raise ConfigError("bounds.task_disturbance", "must contain the nominal value 0")
    for i, (lo_, hi_) in enumerate(b["muscle_disturbance"]):
        if not lo_ <= 0.0 <= hi_:
            raise ConfigError(f"bounds.muscle_disturbance[{i}]", "must contain the nominal value 0")
    pr_lo, pr_hi = c["limits"]["pressure_reject"]
    if not (pr_lo <= 0.0 and pr_hi >= c["air"]["supply_pressure"]):
        raise ConfigError("limits.pressure_reject", "must contain the physical range [0, supply_pressure] (Pa gauge)")
    if pr_lo <= -c["air"]["atmospheric_pressure"]:
        raise ConfigError("limits.pressure_reject", "lower limit is below vacuum")
    ws = c["control"]["workspace_deg"]
    rej = c["limits"]["angle_reject_deg"]
    if any(max(abs(lo_), abs(hi_)) >= rej for lo_, hi_ in ws):
        raise ConfigError("limits.angle_reject_deg", "must exceed every workspace limit")
    if any(not lo_ <= 0.0 <= hi_ for lo_, hi_ in ws):
        raise ConfigError("control.workspace_deg", "every range must contain the home posture 0")
    env = c["envelope"]
    for j, a in enumerate(env["amplitude_deg"]):
        lo_, hi_ = ws[j]
        if not lo_ <= a <= hi_ or not lo_ <= -a <= hi_:
            raise ConfigError(
                f"envelope.amplitude_deg[{j}]", f"+-{abs(a):g} deg leaves control.workspace_deg[{j}] [{lo_:g}, {hi_:g}]"
            )
    f_hi = env["frequency_range_hz"][1]
    nyquist = 0.5 / c["control"]["sample_time"]
    if f_hi > 0.1 * nyquist:
        raise ConfigError(
            "envelope.frequency_range_hz",
            f"upper {f_hi:g} Hz exceeds a tenth of the sampling's Nyquist "
            f"frequency ({nyquist:g} Hz at control.sample_time)",
        )


def resolve(raw: dict) -> dict:
    """The SI dictionary: file values with angles converted, plus derived quantities."""
    si = json.loads(json.dumps(raw))  # deep copy, plain types
    n_q = 3 if raw["control"]["channels"] == "roll_pitch_yaw" else 2
    rad = math.pi / 180.0
    g = raw["geometry"]
    b = raw["bounds"]
    p_atm = raw["air"]["atmospheric_pressure"]
    beta_p_min = [b["joint_damping"][0]] * 3 + [b["task_disturbance"][0]] * n_q
    beta_p_max = [b["joint_damping"][1]] * 3 + [b["task_disturbance"][1]] * n_q
    beta_p_nom = list(raw["platform"]["joint_damping"]) + [0.0] * n_q
    beta_t_min = [b["lambda_a"][0]] * 3 + [b["lambda_b"][0]] * 3 + [r[0] for r in b["muscle_disturbance"]]
    beta_t_max = [b["lambda_a"][1]] * 3 + [b["lambda_b"][1]] * 3 + [r[1] for r in b["muscle_disturbance"]]
    beta_t_nom = [raw["nominal"]["lambda_a"]] * 3 + [raw["nominal"]["lambda_b"]] * 3 + [0.0] * 3
    si["derived"] = {
        "n_q": n_q,
        "base_angles": [a * rad for a in g["base_angles_deg"]],
        "platform_angles": [a * rad for a in g["platform_angles_deg"]],
        "braid_angle": raw["muscle"]["braid_angle_deg"] * rad,
        "workspace": [[lo * rad, hi * rad] for lo, hi in raw["control"]["workspace_deg"]],
        "angle_reject": raw["limits"]["angle_reject_deg"] * rad,
        "supply_pressure_abs": raw["air"]["supply_pressure"] + p_atm,
        "beta_p_min": beta_p_min,
        "beta_p_max": beta_p_max,
        "beta_p_nominal": beta_p_nom,
        "beta_tau_min": beta_t_min,
        "beta_tau_max": beta_t_max,
        "beta_tau_nominal": beta_t_nom,
    }
    return si


def load_config(path: str | Path) -> Config:
    """Read, validate and resolve the TOML file at ``path``; raise `ConfigError` on any problem."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as e:
        raise ConfigError(str(path), f"cannot read ({e.strerror})") from None
    raw = validate(parse_toml_text(data, str(path)))
    return Config(raw=raw, si=resolve(raw), source=str(path))


def load_config_text(text: str | bytes, source: str = "<config>") -> Config:
    raw = validate(parse_toml_text(text, source))
    return Config(raw=raw, si=resolve(raw), source=source)


_TOML_VALUE = r"(\[(?:[^\[\]]|\[[^\[\]]*\])*\]|[^#\n]*?)"


def toml_literal(v) -> str:
    """A number, a list or a list of lists as a TOML literal with 6 significant digits."""
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(toml_literal(x) for x in v) + "]"
    return f"{float(v):.6g}"


def replace_values(text: str, items, comment) -> str:
    """Config text with ``items`` = [(section, key, value)] replaced in place (comments of other keys
    kept); ``comment(section, key, old_comment) -> str`` gives each replaced line's comment. A key not
    in its section is appended to it."""
    import re

    for section, key, val in items:
        lit = toml_literal(val)
        head = re.search(rf"^\[{section}\]\s*$", text, re.M)
        if head is None:
            text = text.rstrip("\n") + f"\n\n[{section}]\n"
            head = re.search(rf"^\[{section}\]\s*$", text, re.M)
        nxt = re.search(r"^\[", text[head.end() :], re.M)
        end = head.end() + (nxt.start() if nxt else len(text) - head.end())
        body = text[head.end() : end]
        line = re.compile(rf"^{key}\s*=\s*{_TOML_VALUE}(\s*#.*)?$", re.M)
        found = line.search(body)
        old = (found.group(2) or "").strip().lstrip("#").strip() if found else ""
        new = f"{key} = {lit}".ljust(44) + " # " + comment(section, key, old)
        if found:
            body = body[: found.start()] + new + body[found.end() :]
        else:
            trail = len(body) - len(body.rstrip("\n"))
            body = body.rstrip("\n") + "\n" + new + "\n" * max(trail, 1)
        text = text[: head.end()] + body + text[end:]
    return text


#: the config sections a design campaign writes (its output, not its premise)
DESIGN_SECTIONS = ("gains", "robust", "observer", "pid")


def sources() -> dict:
    """sha256 of the committed config and plant files the results come from, and of the config less
    its design sections (``premise_sha256``: what a campaign's result depends on)."""
    cfg = resources.path("configs")
    out = {
        name: hashlib.sha256((cfg / f).read_bytes()).hexdigest()
        for name, f in (("config_sha256", "default.toml"), ("plant_sha256", "plant.toml"))
    }
    raw = {k: v for k, v in load_config(cfg / "default.toml").raw.items() if k not in DESIGN_SECTIONS}
    out["premise_sha256"] = hashlib.sha256(canonical_json(raw).encode()).hexdigest()
    return out
