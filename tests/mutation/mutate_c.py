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

A thin shim over pmpm_codegen/mutation.py (what ``pmpm-codegen mutate --c`` runs, over four templates and
more operators), kept for the runs docs/mutation.md reports: the same mutants and draws as before (the
suite is the engine's controller suite, which has grown).
"""

from __future__ import annotations

import argparse
import json
import random
import sys
from pathlib import Path

from pmpm_codegen import mutation

TEMPLATES = [mutation.TEMPLATES["controller"][0], mutation.TEMPLATES["trajectory"][0]]
SUITE = list(mutation.CONTROLLER_SUITE)


def enumerate_mutants(root: Path) -> list[dict]:
    """The historical token set (mutation.TOKEN, no unsigned or hex literal, no bitwise operator) over the
    controller and trajectory templates: the ids and draws of the runs docs/mutation.md reports."""
    return mutation.enumerate_mutants(root, TEMPLATES, extended=False)


def run_one(m: dict, work: Path, timeout: float) -> dict:
    return mutation.run_one(m, work, SUITE, timeout)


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
