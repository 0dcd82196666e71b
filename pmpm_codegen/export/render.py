"""Render the Jinja2 templates (controller C, model wrappers, CMake, unit test) into the output.

Templates are named after what they produce (``pmpm_controller.c.j2`` -> ``src/pmpm_controller.c``)
and render only from the context built here out of the manifest data, with StrictUndefined so a
missing value is an error, never an empty string in C.
"""

from __future__ import annotations

import math
from pathlib import Path

import jinja2

from .. import resources

#: template -> output path inside the generated folder
OUTPUTS = {
    "pmpm_config.h.j2": "include/pmpm_config.h",
    "pmpm_model.h.j2": "include/pmpm_model.h",
    "pmpm_model.c.j2": "src/pmpm_model.c",
    "pmpm_controller.h.j2": "include/pmpm_controller.h",
    "pmpm_controller.c.j2": "src/pmpm_controller.c",
    "test_controller.c.j2": "tests/test_controller.c",
    "CMakeLists.txt.j2": "CMakeLists.txt",
}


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


def context(manifest: dict, precision: str) -> dict:
    si = manifest["config"]
    d = si["derived"]
    nq = d["n_q"]
    ws = d["workspace"][:nq]
    return {
        "version": manifest["generator"]["version"],
        "sha256": manifest["config_sha256"],
        "precision": precision,
        "functions": manifest["functions"],
        "n_q": nq,
        "Ts": si["control"]["sample_time"],
        "angle_reject": d["angle_reject"],
        "angle_reject_deg": si["limits"]["angle_reject_deg"],
        "p_reject": si["limits"]["pressure_reject"],
        "p_supply": si["air"]["supply_pressure"],
        "p_rest": si["design"]["operating_point"]["pressure_gauge"][0],
        "ref_max": [si["limits"]["reference_rate_max"], si["limits"]["reference_accel_max"], si["limits"]["reference_jerk_max"]],
        "reset_after": si["observer"]["reset_after"],
        "ws_lo": [lo for lo, _ in ws],
        "ws_hi": [hi for _, hi in ws],
        "beta_p_nom": d["beta_p_nominal"],
        "beta_p_min": d["beta_p_min"],
        "beta_p_max": d["beta_p_max"],
        "beta_tau_nom": d["beta_tau_nominal"],
        "beta_tau_min": d["beta_tau_min"],
        "beta_tau_max": d["beta_tau_max"],
    }


def render_all(manifest: dict, precision: str, out: Path) -> list[str]:
    env = environment()
    ctx = context(manifest, precision)
    written = []
    for tpl, rel in OUTPUTS.items():
        text = env.get_template(tpl).render(**ctx)
        path = out / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
        written.append(rel)
    return written
