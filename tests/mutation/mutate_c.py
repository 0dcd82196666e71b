"""Seeded mutations of the C templates: operators and constants swapped, one at a time.

    python -m tests.mutation.mutate_c --work /tmp/mutc --sample 6 --seed 3 --json /tmp/c.json

Each mutant changes one token of templates/src/pmpm_controller.c.j2 or templates/src/pmpm_trajectory.c.j2
in the scratch copy ``--work`` (outside Jinja tags and comments): a comparison flipped (< <=, > >=,
== !=), an arithmetic operator swapped (+ -, * /), && ||, or a numeric literal changed (0 -> 1,
x -> x + 1). The copy regenerates into a temporary folder and the kill suite runs on it
(PMPM_GENERATED): the build with ctest (tests/conftest.py build_dir), `pmpm-codegen check` against
the numpy reference (tests/test_equivalence.py), the closed loop against the reference controller
(tests/test_controller_loop.py), the fault detection and its campaign (tests/test_faults.py) and the
C reference generator against Python (the trajectory tests of test_firmware.py and test_ident.py).
A mutant that fails to render, compile or pass is killed.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

TEMPLATES = ["templates/src/pmpm_controller.c.j2", "templates/src/pmpm_trajectory.c.j2"]
SUITE = [
    "tests/test_equivalence.py",
    "tests/test_controller_loop.py",
    "tests/test_faults.py",
    "tests/test_firmware.py::test_c_trajectory_matches_python",
    "tests/test_ident.py::test_multisine_program_in_c_matches_python",
    "tests/test_campaign.py::test_set_design_refuses_bad_vectors_and_keeps_the_old",
    "tests/test_mutation_kills_c.py",
    "tests/test_hardening.py::test_sanitized_build_ctest_and_equivalence",
]
SWAP = {
    "<=": "<",
    "<": "<=",
    ">=": ">",
    ">": ">=",
    "==": "!=",
    "!=": "==",
    "&&": "||",
    "||": "&&",
    "+": "-",
    "-": "+",
    "*": "/",
    "/": "*",
}
TOKEN = re.compile(
    r"(?P<op><=|>=|==|!=|&&|\|\||(?<![<>=!&|+\-*/])[<>](?![<>=])|(?<=\s)[+\-*/](?=\s))"
    r"|(?P<num>(?<![\w.])\d+\.\d*(?:[eE][+-]?\d+)?[fF]?|(?<![\w.])\d+(?![\w.]))"
)


def _code_spans(line: str):
    """The line with Jinja tags ({{ }}, {% %}, {# #}) and C comments blanked (same length), "" for an
    #include or a comment line: only what is left can be mutated."""
    masked = re.sub(r"\{\{.*?\}\}|\{%.*?%\}|\{#.*?#\}|/\*.*?\*/|//.*$", lambda m: " " * len(m.group(0)), line)
    if masked.lstrip().startswith(("#include", "*", "/*")):
        return ""
    return masked


def enumerate_mutants(root: Path) -> list[dict]:
    out = []
    for f in TEMPLATES:
        lines = (root / f).read_text().split("\n")
        for n, line in enumerate(lines):
            code = _code_spans(line)
            for m in TOKEN.finditer(code):
                tok = m.group(0)
                if m.group("op"):
                    new = SWAP[tok]
                else:
                    new = (
                        "1" if tok in ("0", "0.0", "0.0f") else (str(int(tok) + 1) if tok.isdigit() else f"({tok} + 1)")
                    )
                mutated = line[: m.start()] + new + line[m.end() :]
                out.append(
                    {
                        "id": f"{f}:{n + 1}:{m.start()}",
                        "file": f,
                        "line": n + 1,
                        "before": line.strip(),
                        "after": mutated.strip(),
                        "lineno": n,
                        "text": mutated,
                    }
                )
    return out


def run_one(m: dict, work: Path, timeout: float) -> dict:
    path = work / m["file"]
    original = path.read_text()
    lines = original.split("\n")
    lines[m["lineno"]] = m["text"]
    t0 = time.perf_counter()
    env = dict(os.environ, PYTHONPATH=str(work), PYTHONDONTWRITEBYTECODE="1")
    try:
        path.write_text("\n".join(lines))
        with tempfile.TemporaryDirectory(prefix="pmpm-cmut-") as tmp:
            gen = Path(tmp) / "generated"
            r = subprocess.run(
                [sys.executable, "-m", "pmpm_codegen", "generate", "--out", str(gen)],
                cwd=work,
                env=env,
                capture_output=True,
                text=True,
                timeout=timeout,
            )
            if r.returncode != 0:
                status, by = "killed", "generate failed"
            else:
                try:
                    r = subprocess.run(
                        [sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", *SUITE],
                        cwd=work,
                        env=dict(env, PMPM_GENERATED=str(gen)),
                        capture_output=True,
                        text=True,
                        timeout=timeout,
                    )
                    status = "survived" if r.returncode == 0 else "killed"
                    by = next((ln for ln in r.stdout.splitlines() if ln.startswith(("FAILED", "ERROR"))), "")
                except subprocess.TimeoutExpired:
                    status, by = "timeout", ""
    finally:
        path.write_text(original)
    return {k: m[k] for k in ("id", "file", "line", "before", "after")} | {
        "status": status,
        "by": by,
        "seconds": round(time.perf_counter() - t0, 1),
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--work", required=True, help="scratch copy of the repository")
    ap.add_argument("--sample", type=int, default=6)
    ap.add_argument("--seed", type=int, default=3)
    ap.add_argument("--ids", default="")
    ap.add_argument("--timeout", type=float, default=600.0)
    ap.add_argument("--json", default="")
    a = ap.parse_args(argv)
    work = Path(a.work).resolve()
    if work == Path(__file__).resolve().parents[2]:
        raise SystemExit("--work must be a scratch copy, not this checkout")
    mutants = enumerate_mutants(work)
    total = len(mutants)
    if a.ids:
        mutants = [m for m in mutants if m["id"] in set(a.ids.split(","))]
    else:
        mutants = random.Random(a.seed).sample(mutants, min(a.sample, total))
    print(f"C templates: {total} mutants, running {len(mutants)}", flush=True)
    res = []
    for m in mutants:
        r = run_one(m, work, a.timeout)
        res.append(r)
        print(
            f"[{len(res)}/{len(mutants)}] {r['status']:8s} {r['seconds']:6.1f}s {r['id']}: {r['before']} -> "
            f"{r['after']}  {r['by']}",
            flush=True,
        )
    killed = sum(r["status"] != "survived" for r in res)
    print(f"C templates: {killed}/{len(res)} killed")
    if a.json:
        Path(a.json).write_text(
            json.dumps(
                {"mutants_total": total, "run": len(res), "killed": killed, "seed": a.seed, "results": res}, indent=1
            )
            + "\n"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
