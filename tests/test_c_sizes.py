"""Every C array size and every loop bound of the templates is a named macro (issue 18 item 4).

Scanned: every C template and plain C source under templates/ (``.c``, ``.h``, ``.inc`` and their ``.j2``
templates; not the CMake, JSON, XML or linker-script ones), with comments and string literals blanked
and Jinja replaced (``{# #}`` and ``{% %}`` blanked, ``{{ ... }}`` read as the placeholder ``JINJA``), line
numbers kept.

Rules:

- an array declarator (a declaration, a struct member or a parameter: a type name before the
  identifier, or a further declarator of the same declaration after a comma) has no bare integer
  size: ``pmpm_real theta[3]`` fails, ``pmpm_real theta[PMPM_NAXES]`` passes. Nor a size that is only a
  Jinja expression (``start[{{ n_q }}]``): a generated size is rendered into a macro and used through
  it. Element accesses (``theta[0]``, ``duty[3 + i]``) are not declarations and are not checked; a
  fixed-size initialiser (``= {0}``) and an unsized ``[]`` are fine; a size that names a macro may do
  arithmetic on it (``[N_VR + 1]``, ``[4 * PMPM_NQ]``).
- a ``for`` loop's condition never compares with an integer literal (``i < 3``, ``b < 8``, ``pin <= 9u``):
  the bound names what it counts. No exception for short loops; a count-down to zero (``> 0``,
  ``>= 0``, ``!= 0``) is not a size and is allowed.

A failure names file:line.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
TEMPLATES = ROOT / "templates"
C_SUFFIXES = (".c", ".h", ".inc", ".c.j2", ".h.j2")

#: type names and qualifiers a declaration may start with (the code's own typedefs end in _t, or are
#: pmpm_real / casadi_real / fmi2*)
TYPE_WORD = (
    r"(?:unsigned|signed|char|short|int|long|float|double|void|_Bool|size_t|pmpm_real|casadi_real|casadi_int"
    r"|fmi2\w+|[A-Za-z_]\w*_t)"
)
QUALIFIER = r"(?:const|volatile|static|register|restrict|struct|enum|union)"
KEYWORDS = {
    "return",
    "case",
    "sizeof",
    "else",
    "goto",
    "if",
    "while",
    "for",
    "do",
    "switch",
    "break",
    "continue",
    "default",
    "typedef",
    "extern",
    "inline",
}
#: the start of a declaration: a type name, then the declarator (pointers and qualifiers between)
DECL_START = re.compile(
    rf"(?<![\w.>])(?:{QUALIFIER}\s+)*{TYPE_WORD}(?:\s+{TYPE_WORD})*(?:\s+|\s*\*[\s*]*)(?:(?:const|volatile|restrict)\s*\**\s*)*"
    r"(?P<name>[A-Za-z_]\w*)\s*(?=\[)"
)
IDENT = re.compile(r"[A-Za-z_]\w*")
BARE_INT = re.compile(r"^\s*(?:0[xX][0-9a-fA-F]+|\d+)[uUlL]*\s*$")
#: a for loop's condition against an integer literal; 0 allowed (a count-down)
FOR_HEADER = re.compile(r"\bfor\s*\(")
LITERAL_BOUND = re.compile(r"(?:<|<=|>|>=|!=|==)\s*\(?\s*(?P<lit>0[xX][0-9a-fA-F]+|\d+)[uUlL]*\s*\)?\s*$")
LITERAL_BOUND_LEFT = re.compile(r"^\s*\(?\s*(?P<lit>0[xX][0-9a-fA-F]+|\d+)[uUlL]*\s*\)?\s*(?:<|<=|>|>=|!=|==)")


def c_files() -> list[Path]:
    return sorted(p for p in TEMPLATES.rglob("*") if p.is_file() and p.name.endswith(C_SUFFIXES))


def _blank(m: re.Match, keep: str = "") -> str:
    """The match replaced by spaces (its newlines kept), or by keep padded to the same lines."""
    text = m.group(0)
    return keep + "\n" * text.count("\n") if keep else re.sub(r"[^\n]", " ", text)


def code_of(text: str) -> str:
    """The C of a template: Jinja, comments and string/char literals blanked, line numbers kept."""
    text = re.sub(r"\{#.*?#\}", _blank, text, flags=re.S)
    text = re.sub(r"\{%.*?%\}", _blank, text, flags=re.S)
    text = re.sub(r"\{\{.*?\}\}", lambda m: _blank(m, "JINJA"), text, flags=re.S)
    token = re.compile(r"/\*.*?\*/|//[^\n]*|\"(?:\\.|[^\"\\\n])*\"|'(?:\\.|[^'\\\n])*'", re.S)
    return token.sub(lambda m: _blank(m) if m.group(0)[0] == "/" else m.group(0)[0] * 2, text)


def _bracket(code: str, i: int) -> int:
    """The index after the bracket (or paren/brace) group opening at code[i]."""
    pairs = {"[": "]", "(": ")", "{": "}"}
    stack = [pairs[code[i]]]
    j = i + 1
    while j < len(code) and stack:
        c = code[j]
        if c in pairs:
            stack.append(pairs[c])
        elif c == stack[-1]:
            stack.pop()
        j += 1
    return j


def _sizes(code: str, i: int) -> tuple[list[tuple[int, str]], int]:
    """The [..] groups of a declarator from code[i] (at '['): (offset, content) each, and the end."""
    out = []
    while i < len(code) and code[i] == "[":
        j = _bracket(code, i)
        out.append((i, code[i + 1 : j - 1]))
        i = j
        while i < len(code) and code[i] in " \t":
            i += 1
    return out, i


def _skip_initialiser(code: str, i: int) -> int:
    """From just after '=': the index of the ',' or ';' (or closing ')') that ends the initialiser."""
    while i < len(code):
        c = code[i]
        if c in "([{":
            i = _bracket(code, i)
            continue
        if c in ",;)":
            return i
        i += 1
    return i


def declarator_sizes(code: str):
    """(offset, name, size text) of every array declarator's sizes in the code."""
    for m in DECL_START.finditer(code):
        if m.group("name") in KEYWORDS:
            continue
        name, i = m.group("name"), m.end("name")
        while True:
            while i < len(code) and code[i].isspace():
                i += 1
            sizes, i = _sizes(code, i)
            for off, size in sizes:
                yield off, name, size
            while i < len(code) and code[i].isspace():
                i += 1
            if i < len(code) and code[i] == "=":
                i = _skip_initialiser(code, i + 1)
            if i >= len(code) or code[i] != ",":
                break
            # a further declarator of the same declaration, unless a parameter list goes on with a type
            nxt = re.compile(r"\s*\**\s*(?P<name>[A-Za-z_]\w*)").match(code, i + 1)
            if not nxt or re.fullmatch(TYPE_WORD + "|" + QUALIFIER, nxt.group("name")):
                break
            after = code[nxt.end() :].lstrip()[:1]
            if after not in ("[", ",", ";", "="):
                break
            name, i = nxt.group("name"), nxt.end()


def bad_size(size: str) -> str | None:
    """Why an array size is not from a named macro, or None."""
    if not size.strip():
        return None
    if BARE_INT.match(size):
        return f"bare integer size [{size.strip()}]"
    names = [w for w in IDENT.findall(size) if w != "JINJA"]
    if not names:
        return "a size rendered by Jinja alone: render it into a macro and use the macro"
    return None


def for_conditions(code: str):
    """(offset, condition text) of every for loop's condition (its second clause)."""
    for m in FOR_HEADER.finditer(code):
        end = _bracket(code, m.end() - 1)
        header = code[m.end() : end - 1]
        cuts, depth = [], 0
        for k, c in enumerate(header):
            if c in "([{":
                depth += 1
            elif c in ")]}":
                depth -= 1
            elif c == ";" and depth == 0:
                cuts.append(k)
        if len(cuts) == 2:
            yield m.end() + cuts[0] + 1, header[cuts[0] + 1 : cuts[1]]


def bad_bound(cond: str) -> str | None:
    """Why a for loop's condition is a bare integer bound, or None."""
    for clause in re.split(r"&&|\|\|", cond):
        for pat in (LITERAL_BOUND, LITERAL_BOUND_LEFT):
            m = pat.search(clause)
            if m and int(m.group("lit"), 0) != 0:
                return f"loop bound is the bare integer {m.group('lit')} ({clause.strip()})"
    return None


def problems(path: Path, root: Path = TEMPLATES) -> list[str]:
    """file:line: what, for every array size and loop bound of path not from a named macro."""
    text = path.read_text()
    code = code_of(text)
    assert code.count("\n") == text.count("\n"), path  # the blanking keeps line numbers
    rel = path.relative_to(root).as_posix()

    def line(off: int) -> int:
        return code.count("\n", 0, off) + 1

    out = []
    for off, name, size in declarator_sizes(code):
        why = bad_size(size)
        if why:
            out.append(f"templates/{rel}:{line(off)}: {name}: {why}")
    for off, cond in for_conditions(code):
        why = bad_bound(cond)
        if why:
            out.append(f"templates/{rel}:{line(off)}: {why}")
    return out


def test_the_scan_sees_the_c_templates():
    names = {p.relative_to(TEMPLATES).as_posix() for p in c_files()}
    for must in (
        "src/pmpm_controller.c.j2",
        "include/pmpm_model.h.j2",
        "fmu/fmu.c.j2",
        "src/pmpm_sim.c",
        "firmware/hal_qemu_replay.c",
        "firmware/cortex_m4_reset.inc",
        "lib/eval_wrapper.c.j2",
    ):
        assert must in names, must
    assert not [n for n in names if n.endswith((".txt.j2", ".json.j2", ".xml.j2", ".ld"))]


@pytest.mark.parametrize(
    "snippet, found",
    [
        ("pmpm_real theta[3];", 1),
        ("static const pmpm_real det_one0[3] = { 1.0, 2.0, 3.0 };", 1),
        ("void f(const pmpm_real s[6], pmpm_real level[PMPM_NDUTY], const pmpm_real *p)", 1),
        ("pmpm_real t_on[6], e_prev[PMPM_NDUTY], e_off[6];", 2),
        ("pmpm_real duty[PMPM_NDUTY], d_p[3], params[PMPM_PLANT_NP];", 1),
        ("float ref[4][PMPM_LINK_NQ];", 1),
        ("const char *const vr_name[N_VR] = { \"a[3]\" };", 0),
        ("uint8_t header[16];", 1),
        ("pmpm_real level[PMPM_NDUTY] = {PMPM_R(0.0)};", 0),
        ("x = d * f[0] + b[3]; return b[0]; y = (uint32_t)b[1] << 8;", 0),
        ("ref[PMPM_NQ + j] = d * f[1] / rise_time;", 0),
        ("/* pmpm_real theta[3] */ char s[] = \"x\";", 0),
        ("void g(pmpm_real ref[{{ 4 * n_q }}]);", 1),
        ("int {{ f.name }}_eval(const pmpm_real {{ p.name }}[{{ f.name|upper }}_{{ p.name|upper }}_SIZE]);", 0),
        ("const pmpm_real *arg[{{ f.name }}_SZ_ARG + 1];", 0),
        ("for (i = 0; i < 3; ++i) {", 1),
        ("for (i = 0u; i < 5u; ++i) {", 1),
        ("for (pin = 6u; pin <= 9u; ++pin) {", 1),
        ("for (i = 0; i < PMPM_NAXES; ++i) {", 0),
        ("for (i = digits - 1; i >= 0; --i) {", 0),
        ("for (i = 0; i < ADC_WAIT && (ADC_SR(ADC1_BASE) & ADC_SR_EOC) == 0u; ++i) {", 0),
        ("for (;;) {", 0),
        ("for (src = &_sidata, dst = &_sdata; dst < &_edata;) {", 0),
    ],
)
def test_the_rules_on_snippets(tmp_path, snippet, found):
    f = tmp_path / "t.c"
    f.write_text(snippet + "\n")
    got = problems(f, root=tmp_path)
    assert len(got) == found, got


def test_every_c_array_size_and_loop_bound_is_a_named_macro():
    found = [msg for p in c_files() for msg in problems(p)]
    assert not found, f"{len(found)} C sizes or loop bounds not from a named macro:\n" + "\n".join(found)
