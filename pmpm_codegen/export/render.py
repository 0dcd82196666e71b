"""Render the Jinja2 templates (controller C, model wrappers, CMake, unit test) into the output.

templates/ is laid out like the generated folder (``src/pmpm_controller.c.j2`` -> ``src/pmpm_controller.c``; a file
without ``.j2`` has nothing to render and is copied under a banner). Templates render only from the context built
here out of the manifest data, with StrictUndefined so a missing value is an error, never an empty string in C.
"""

from __future__ import annotations

import math
from pathlib import Path

import jinja2

from .. import resources
from ..boardfile.hal import hal_context
from ..config import (
    ANGLE_PREDICTOR_DEFAULT,
    FAULT_REFERENCE_DEFAULT,
    FAULT_RETURN_DEFAULT,
    HOLD_RELEASE_DEFAULT,
    SHORT_DRAINING_DEFAULT,
)
from ..link import params_layout
from ..model import arc, plant
from ..shared import MODES, Status
from . import detection

#: folders of templates/ that are not outputs: the FMU's own (pmpm_codegen/fmu/ renders them) and the macros other
#: templates import
NOT_OUTPUTS = ("fmu", "lib")
#: the banner of a template copied as it is (a file with nothing to render), by the output's suffix
COPY_BANNER = dict.fromkeys((".c", ".h", ".inc", ".ld"), "/* {what} */\n")


def outputs() -> dict[str, str]:
    """template -> output path inside the generated folder, from walking templates/ (laid out like the
    generated folder): ``X.j2`` renders to ``X``, any other file is copied to its own path under a banner."""
    root = resources.path("templates")
    out = {}
    for p in sorted(root.rglob("*")):
        rel = p.relative_to(root)
        if p.is_file() and rel.parts[0] not in NOT_OUTPUTS:
            name = rel.as_posix()
            out[name] = name.removesuffix(".j2")
    return out


def c_literal(x: float) -> str:
    """A C floating literal that round-trips the double exactly (shortest repr)."""
    x = float(x)
    if not math.isfinite(x):
        raise ValueError(f"cannot write {x} into C")
    s = repr(x)
    return s if ("." in s or "e" in s or "inf" in s) else s + ".0"


def c_list(xs) -> str:
    return ", ".join(f"PMPM_R({c_literal(x)})" for x in xs)


def environment() -> jinja2.Environment:
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(resources.path("templates"))),
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        trim_blocks=False,
        lstrip_blocks=False,
        autoescape=False,
    )
    env.filters["c"] = c_literal
    env.filters["clist"] = c_list
    return env


#: sines a multisine reference program holds (PMPM_TRAJ_MAX_SINES; the parameter block's max_sines)
MULTISINE_MAX = params_layout.MAX_SINES
#: bytes of the config's sha256 the link's HELLO_REPLY carries (PMPM_LINK_CONFIG_SHA_BYTES; the "8s" of
#: pmpm_codegen/link/protocol.py HELLO_REPLY_BODY)
LINK_CONFIG_SHA_BYTES = 8


def reference_program(si: dict) -> dict:
    """The reference program of the firmware main (firmware/main.c): a smooth step from home to a goal
    inside the workspace (3/4 of the roll range up, 1/2 of the pitch range down), the trajectory the
    firmware replay of `pmpm-codegen firmware` records. Same fields as ``pmpm_traj_t``."""
    nq = si["derived"]["n_q"]
    ws = si["derived"]["workspace"][:nq]
    goal = [0.75 * ws[0][1], 0.5 * ws[1][0]] + [0.0] * (nq - 2)
    return {
        "doc": "a smooth step from home to ({}) deg in 1.5 s from t = 0.2 s, then hold".format(
            ", ".join(f"{math.degrees(g):.3g}" for g in goal)
        ),
        "kind": "smooth_step",
        "start": [0.0] * nq,
        "goal": goal,
        "rise_time": 1.5,
        "t0": 0.2,
        "amplitude": [0.0] * nq,
        "period": 1.0,
        "phase": [0.0] * nq,
    }


def _shutoff_context(si: dict) -> dict | None:
    """The templates' view of the supply shut-off valve: its config, the plant's state indices and step bound."""
    if "shutoff" not in si:
        return None
    return {
        **si["shutoff"],
        "closure": plant.I_CLOSURE,
        "line": plant.I_LINE,
        "cut": plant.I_CUT,
        "dt_max": plant.shutoff_time_step(si),
        "cut_rise": detection.SHUTOFF_CUT_RISE,
        "cut_step": detection.SHUTOFF_CUT_STEP,
        "cut_count": detection.SHUTOFF_CUT_COUNT,
        "open_samples": detection.shutoff_open_samples(si),
        "stroke_samples": detection.shutoff_stroke_samples(si),
    }


def context(manifest: dict, precision: str) -> dict:
    si = manifest["config"]
    d = si["derived"]
    nq = d["n_q"]
    ws = d["workspace"][:nq]
    return {
        "version": manifest["generator"]["version"],
        "cmake_minimum": resources.CMAKE_MINIMUM,
        "sha256": manifest["config_sha256"],
        "precision": precision,
        "functions": manifest["functions"],
        "observer_in_place": ["xe_next", "xe"]
        in next(f for f in manifest["functions"] if f["name"] == "pmpm_observer").get("in_place", []),
        "n_q": nq,
        "modes": MODES,
        "status": {s.name: int(s) for s in Status},
        "delay_compensation": si["control"].get("delay_compensation", "none"),
        "pressure_model": si["observer"].get("pressure_model", "none"),
        "hold_release": si["control"].get("hold_release", HOLD_RELEASE_DEFAULT),
        "fault_reference_posture": si["control"].get("fault_reference", FAULT_REFERENCE_DEFAULT) == "posture",
        "short_draining_hold": si["control"].get("short_draining", SHORT_DRAINING_DEFAULT) == "hold",
        "fault_return_guarded": si["control"].get("fault_return", FAULT_RETURN_DEFAULT) == "guarded",
        "angle_predictor": si["control"].get("angle_predictor", ANGLE_PREDICTOR_DEFAULT) != "none",
        "angle_predictor_hold": si["control"].get("angle_predictor", ANGLE_PREDICTOR_DEFAULT) == "hold",
        "Ts": si["control"]["sample_time"],
        "angle_reject": d["angle_reject"],
        "angle_reject_deg": si["limits"]["angle_reject_deg"],
        "p_reject": si["limits"]["pressure_reject"],
        "p_supply": si["air"]["supply_pressure"],
        "p_rest": si["design"]["operating_point"]["pressure_gauge"][0],
        "ref_max": [
            si["limits"]["reference_rate_max"],
            si["limits"]["reference_accel_max"],
            si["limits"]["reference_jerk_max"],
        ],
        "reset_after": si["observer"]["reset_after"],
        "n_state": plant.n_state(si),
        # the supply shut-off valve (config [shutoff]; None: not declared, the code as without it)
        "shutoff": _shutoff_context(si),
        "n_params": plant.N_PARAMS,
        "plant_index": {"spools": plant.I_SPOOL, **{name: i for i, (name, _, _) in enumerate(plant.PARAMS)}},
        "ws_lo": [lo for lo, _ in ws],
        "ws_hi": [hi for _, hi in ws],
        "pid_gains": [si["pid"][k] for k in params_layout.PID_KEYS],
        "design_layout": arc.design_layout(nq),
        "n_design": arc.design_size(nq),
        "design_default": arc.design_vector(si["design"], nq),
        # the PID law's design vector where it differs from the ARC's (its observer and pressure filter)
        "design_pid_diff": [
            (i, b)
            for i, (a, b) in enumerate(
                zip(arc.design_vector(si["design"], nq), arc.design_vector(si.get("design_pid", si["design"]), nq))
            )
            if a != b
        ],
        "beta_p_nom": d["beta_p_nominal"],
        "beta_p_min": d["beta_p_min"],
        "beta_p_max": d["beta_p_max"],
        "beta_tau_nom": d["beta_tau_nominal"],
        "beta_tau_min": d["beta_tau_min"],
        "beta_tau_max": d["beta_tau_max"],
        "program": reference_program(si),
        "multisine_max": MULTISINE_MAX,
        "link_sha_bytes": LINK_CONFIG_SHA_BYTES,
        # the runtime parameter block (pmpm_params.h), from link/params_layout.FIELDS
        "params_size": params_layout.size(nq, arc.design_size(nq), MULTISINE_MAX),
        "params_fields": params_layout.c_fields(nq, arc.design_size(nq), MULTISINE_MAX),
        # the link's block size of an image holding fewer sines (pmpm_link.h): that of none and the bytes a sine adds
        "params_size_no_sines": params_layout.size(nq, arc.design_size(nq), 0),
        "params_per_sine": params_layout.size(nq, arc.design_size(nq), 1)
        - params_layout.size(nq, arc.design_size(nq), 0),
        # the STM32F4 HAL's board (templates/firmware/stm32f4/hal_stm32f4.c.j2): the board file the manifest records
        "board": hal_context(manifest["board"], "shutoff" in si) if "board" in manifest else None,
        **detection.context(si),
        **detection.predictor_context(si),
    }


def render_all(manifest: dict, precision: str, out: Path) -> list[str]:
    env = environment()
    ctx = context(manifest, precision)
    written = []
    for tpl, rel in outputs().items():
        if tpl.endswith(".j2"):
            text = env.get_template(tpl).render(**ctx)
        else:
            what = f"Generated by pmpm-codegen {ctx['version']}: templates/{tpl} as it is; do not edit."
            text = COPY_BANNER[Path(rel).suffix].format(what=what) + (resources.path("templates") / tpl).read_text()
        path = out / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
        written.append(rel)
    return written
