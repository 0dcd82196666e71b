"""The text of an FMU: modelDescription.xml (templates/fmu/modelDescription.xml.j2) and the C wrapper (the
kind's template, templates/fmu/kind_*.c.j2, which extends the common FMI 2.0 code of templates/fmu/fmu.c.j2),
both rendered from one table of variables (:func:`pmpm_codegen.fmu.variables.variables`)."""

from __future__ import annotations

import hashlib
import html
import json
import uuid

from .. import __version__ as _version
from ..export.render import c_literal, context, environment
from .kinds import DESCRIPTIONS, GENERATED_SOURCES, IDENTIFIERS, TEMPLATES, WRAPPER
from .variables import BASE_UNITS, UNITS, Var, groups, variables


def _c_string(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def render(kind: str, manifest: dict, plant_cfg) -> tuple[str, str, list[Var]]:
    """(modelDescription.xml, wrapper C, variables) for one kind."""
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
        "kind_template": TEMPLATES[kind].removeprefix("fmu/"),
        "description": DESCRIPTIONS[kind],
        "ident": ident,
        "guid": guid,
        "variables": vs,
        "groups": groups(vs),
        "units": [(u, UNITS[u]) for u in used_units],
        "sources": [WRAPPER] + list(GENERATED_SOURCES[kind]),
        "stop_time": 10.0,
        "real_start": [c_literal(v.start) if v.type == "Real" and v.start is not None else "0.0" for v in vs],
        "int_start": [str(int(v.start)) if v.type == "Integer" and v.start is not None else "0" for v in vs],
        "outputs": [i + 1 for i, v in enumerate(vs) if v.causality == "output"],
    }
    xml = env.get_template("fmu/modelDescription.xml.j2").render(**fmu_ctx)
    c = env.get_template(TEMPLATES[kind]).render(**fmu_ctx)
    return xml, c, vs
