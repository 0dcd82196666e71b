"""Mutation testing of the Python model and law: mutmut's operators, our sampling and kill suites.

    python -m tests.mutation.run --target model --sample 150 --seed 11 --work /tmp/mut --work /tmp/mut2 \
        --json docs/mutation-model.json

Mutants are mutmut 2.5's (``mutmut.mutate``: arithmetic/comparison/boolean operators swapped,
numbers changed, keywords flipped, assignments set to None, lambdas, decorators), without the
string mutations (intermediate symbol names and messages). Each mutant is written into a scratch
copy of the repository (``--work``, never the checkout the tests come from: one per parallel job),
its kill suite is run there with PYTHONPATH at the copy (pytest -x), and the file is restored.
killed: the suite fails; timeout: the suite runs past --timeout (counted as killed, reported
apart); survived: the suite passes. A fixed seed samples the mutants uniformly when --sample is
given; --ids re-runs chosen mutants (by the ids the JSON reports).
"""

from __future__ import annotations

import argparse
import glob
import json
import math
import os
import random
import subprocess
import sys
import threading
import time
from pathlib import Path

import mutmut
from mutmut import Context, mutate

TYPES = {"operator", "keyword", "number", "or_test", "and_test", "lambdef", "expr_stmt", "decorator", "annassign"}

TARGETS = {
    "model": {
        "files": sorted(glob.glob("pmpm_codegen/model/*.py", root_dir=Path(__file__).resolve().parents[2])),
        "suite": ["tests/mutation/suite_model.py", "tests/test_mutation_kills.py"],
    },
    "design": {
        "files": ["pmpm_codegen/design.py"],
        "suite": ["tests/test_config.py", "tests/test_mutation_kills.py"],
    },
    "metrics": {
        "files": ["pmpm_codegen/sim/metrics.py"],
        "suite": ["tests/test_sim.py::test_indexes_on_a_known_signal", "tests/test_mutation_kills.py"],
    },
}


def config() -> mutmut.Config:
    return mutmut.Config(
        swallow_output=True,
        test_command="",
        covered_lines_by_filename=None,
        baseline_time_elapsed=0.0,
        test_time_multiplier=0.0,
        test_time_base=0.0,
        dict_synonyms=[],
        total=0,
        using_testmon=False,
        tests_dirs=[],
        hash_of_tests="",
        post_mutation="",
        pre_mutation="",
        coverage_data=None,
        paths_to_mutate=[],
        mutation_types_to_apply=set(TYPES),
        no_progress=True,
        ci=True,
        rerun_all=False,
    )


def enumerate_mutants(root: Path, files: list[str]) -> list[dict]:
    """Every mutant of the files: id (file:line:index), the line, and the mutated source."""
    out = []
    for f in files:
        src = (root / f).read_text()
        ctx = Context(source=src, filename=f, config=config())
        mutate(ctx)
        for mid in ctx.performed_mutation_ids:
            new, n = mutate(Context(source=src, mutation_id=mid, filename=f, config=config()))
            if n != 1:
                continue
            before = src.split("\n")[mid.line_number]
            after = new.split("\n")[mid.line_number] if new.count("\n") == src.count("\n") else "(lines changed)"
            out.append(
                {
                    "id": f"{f}:{mid.line_number + 1}:{mid.index}",
                    "file": f,
                    "line": mid.line_number + 1,
                    "before": before.strip(),
                    "after": after.strip(),
                    "source": new,
                }
            )
    return out


def run_one(m: dict, work: Path, suite: list[str], timeout: float) -> dict:
    path = work / m["file"]
    original = path.read_text()
    t0 = time.perf_counter()
    try:
        path.write_text(m["source"])
        env = dict(os.environ, PYTHONPATH=str(work), PYTHONDONTWRITEBYTECODE="1")
        cmd = [sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", "--no-header", *suite]
        try:
            r = subprocess.run(cmd, cwd=work, env=env, capture_output=True, text=True, timeout=timeout)
            status = "survived" if r.returncode == 0 else "killed"
            if r.returncode not in (0, 1):
                status = "killed"  # collection/import error: the mutant breaks the module
            tail = [ln for ln in r.stdout.splitlines() if ln.startswith(("FAILED", "ERROR"))][:1]
        except subprocess.TimeoutExpired:
            status, tail = "timeout", []
    finally:
        path.write_text(original)
    return {k: m[k] for k in ("id", "file", "line", "before", "after")} | {
        "status": status,
        "seconds": round(time.perf_counter() - t0, 2),
        "by": tail[0] if tail else "",
    }


def wilson(k: int, n: int, z: float = 1.96) -> tuple[float, float]:
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    c = (p + z * z / (2 * n)) / (1 + z * z / n)
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return (c - h, c + h)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--target", choices=sorted(TARGETS), required=True)
    ap.add_argument("--work", action="append", required=True, help="scratch copy of the repository (one per job)")
    ap.add_argument("--sample", type=int, default=0, help="mutants drawn uniformly (0: all)")
    ap.add_argument("--seed", type=int, default=11)
    ap.add_argument("--ids", default="", help="comma-separated mutant ids to run (instead of sampling)")
    ap.add_argument("--timeout", type=float, default=120.0)
    ap.add_argument("--json", default="")
    a = ap.parse_args(argv)
    tgt = TARGETS[a.target]
    works = [Path(w).resolve() for w in a.work]
    repo = Path(__file__).resolve().parents[2]
    for w in works:
        if w == repo:
            raise SystemExit("--work must be a scratch copy, not this checkout")
    mutants = enumerate_mutants(works[0], tgt["files"])
    total = len(mutants)
    if a.ids:
        want = set(a.ids.split(","))
        mutants = [m for m in mutants if m["id"] in want]
    elif a.sample and a.sample < total:
        mutants = random.Random(a.seed).sample(mutants, a.sample)
    print(f"{a.target}: {total} mutants, running {len(mutants)} on {len(works)} job(s)", flush=True)
    results: list[dict] = []
    lock = threading.Lock()
    t0 = time.perf_counter()

    def worker(j: int):
        for m in mutants[j :: len(works)]:
            r = run_one(m, works[j], tgt["suite"], a.timeout)
            with lock:
                results.append(r)
                print(
                    f"[{len(results)}/{len(mutants)}] {r['status']:8s} {r['seconds']:6.1f}s {r['id']}  {r['after']}",
                    flush=True,
                )

    th = [threading.Thread(target=worker, args=(j,)) for j in range(len(works))]
    for t in th:
        t.start()
    for t in th:
        t.join()
    results.sort(key=lambda r: (r["file"], r["line"], r["id"]))
    killed = sum(r["status"] != "survived" for r in results)
    n = len(results)
    lo, hi = wilson(killed, n)
    summary = {
        "target": a.target,
        "files": tgt["files"],
        "suite": tgt["suite"],
        "types": sorted(TYPES),
        "mutants_total": total,
        "run": n,
        "seed": a.seed if a.sample and not a.ids else None,
        "killed": sum(r["status"] == "killed" for r in results),
        "timeout": sum(r["status"] == "timeout" for r in results),
        "survived": n - killed,
        "score": killed / n if n else None,
        "ci95": [lo, hi],
        "wall_s": round(time.perf_counter() - t0, 1),
        "results": results,
    }
    print(
        f"{a.target}: {killed}/{n} killed ({100 * killed / max(n, 1):.1f} %, 95 % CI {100 * lo:.1f}-{100 * hi:.1f} %),"
        f" {summary['timeout']} by timeout; {summary['wall_s']} s"
    )
    for r in results:
        if r["status"] == "survived":
            print(f"  SURVIVED {r['id']}: {r['before']}  ->  {r['after']}")
    if a.json:
        Path(a.json).write_text(json.dumps(summary, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
