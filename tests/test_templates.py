"""templates/ is laid out like the generated folder, and a template shows what varies.

The output list is the tree (render.outputs): every generated file but CasADi's two and the manifest comes from the
template at its own path; a file without ``.j2`` is copied under a banner and holds no Jinja syntax; a ``.j2`` file
renders something beyond the banner's version (otherwise it should be a plain file).
"""

from __future__ import annotations

import re
from pathlib import Path

from pmpm_codegen import resources
from pmpm_codegen.export import render

ROOT = Path(__file__).resolve().parent.parent
GENERATED = ROOT / "generated"
#: written by the pipeline itself, not from a template
NOT_FROM_TEMPLATES = {"src/pmpm_model_casadi.c", "include/pmpm_model_casadi.h", "manifest.json"}
JINJA = re.compile(r"\{\{|\{%|\{#")


def test_the_output_list_is_the_template_tree():
    produced = set(render.outputs().values())
    generated = {p.relative_to(GENERATED).as_posix() for p in GENERATED.rglob("*") if p.is_file()}
    assert generated - NOT_FROM_TEMPLATES == produced


def test_plain_files_hold_no_template_syntax_and_templates_render_something():
    root = resources.path("templates")
    for tpl in render.outputs():
        text = (root / tpl).read_text()
        if tpl.endswith(".j2"):
            varying = [ln for ln in text.splitlines() if JINJA.search(ln) and "{{ version }}" not in ln]
            assert varying, f"templates/{tpl} renders only its banner: make it a plain file"
        else:
            assert not JINJA.search(text), f"templates/{tpl} has Jinja syntax but no .j2 suffix"
            assert Path(tpl).suffix in render.COPY_BANNER, f"templates/{tpl}: no banner for its suffix"


def test_a_copied_file_is_its_template_under_a_banner():
    copied = [t for t in render.outputs() if not t.endswith(".j2")]
    assert copied
    for tpl in copied:
        out = (GENERATED / tpl).read_text()
        banner, rest = out.split("\n", 1)
        assert f"templates/{tpl}" in banner and "do not edit" in banner
        assert rest == (resources.path("templates") / tpl).read_text()
