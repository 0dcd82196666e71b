"""Seeded single-token mutants of the C templates and their kill suites (``pmpm-codegen mutate --c``).

Each mutant changes one token of a template (outside Jinja tags and C comments): a comparison
flipped (< <=, > >=, == !=), an arithmetic operator swapped (+ -, * /), && ||, a numeric literal
changed (0 -> 1, n -> n + 1, x -> (x + 1)); with ``extended`` (the default) also the unsigned and
hexadecimal literals (``4u`` -> ``5u``, ``0xFFu`` -> ``0x100u``) and the bitwise operators between
spaces (<< >>, | &, ^ |) that the link and parameter templates are made of. Each mutant is written
into a *scratch copy* of the source checkout (one per worker: never the checkout itself), the copy
regenerates into a temporary folder, and the template's kill suite runs there with ``PMPM_GENERATED``
at that folder (``pytest -x``, cheapest tests first). killed: the generator or the suite fails;
timeout: the suite runs past the timeout (counted as killed); survived: the suite passes. A mutant
listed in `EQUIVALENT` (argued in docs/mutation.md) counts apart: the score is over the others.

The kill suites are the tests of the source checkout (tests/ is not in the wheel): `checkout` finds
it or raises UserError naming what is missing.
"""

from __future__ import annotations

import json
import os
import queue
import random
import re
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from .errors import InputError, UserError

#: the C build and the controller's references (docs/mutation.md, "C templates")
CONTROLLER_SUITE = (
    "tests/test_equivalence.py",
    "tests/test_controller_loop.py",
    "tests/test_mutation_kills_c.py",
    "tests/test_faults.py",
    "tests/test_fault_reference.py",  # the wait at the posture (3c) and its return from rest
    "tests/test_hold_latch.py",  # the latched hold, the rejected burst's return from rest, the workspace's edge
    "tests/test_firmware.py::test_c_trajectory_matches_python",
    "tests/test_ident.py::test_multisine_program_in_c_matches_python",
    "tests/test_campaign.py::test_set_design_refuses_bad_vectors_and_keeps_the_old",
    "tests/test_hardening.py::test_sanitized_build_ctest_and_equivalence",
    "tests/test_delay_compensation.py",  # the control.delay_compensation = "predict" branch, off by default
    "tests/test_hold_release_immediate.py",  # the control.hold_release = "immediate" branches, off by default
    "tests/test_angle_predictor.py",  # the posture predictor against its oracle and its bound
    "tests/test_shutoff.py",  # the [shutoff] branches (the supply shut-off valve), off by default
)
#: the reference generator against Python first (what a trajectory mutant breaks), then the controller's suite
TRAJECTORY_SUITE = (
    "tests/test_firmware.py::test_c_trajectory_matches_python",
    "tests/test_ident.py::test_multisine_program_in_c_matches_python",
    *(t for t in CONTROLLER_SUITE if "trajectory" not in t and "multisine" not in t),
)
#: the link code built for the host (no QEMU): COBS and CRC against the libraries, the board's session, the
#: parameter frames, the seeded random corruption, libFuzzer
LINK_SUITE = (
    "tests/test_pil.py::test_c_cobs_and_crc_equal_the_libraries",
    "tests/test_pil.py::test_c_cobs_and_frame_respect_the_capacity",
    "tests/test_pil.py::test_c_board_session",
    "tests/test_pil.py::test_c_board_params",
    "tests/test_pil.py::test_c_board_refuses_a_disturbed_block",
    "tests/test_pil.py::test_host_sends_a_block_in_pieces_and_starts_it_again_after_a_lost_reply",
    "tests/test_pil.py::test_c_board_link_status_reports_each_event_once",
    "tests/test_pil.py::test_c_board_without_a_watchdog_grants_the_asked_timeout",
    "tests/test_pil.py::test_c_board_names_each_malformed_frame_exactly",
    "tests/test_pil.py::test_c_board_rearm",
    "tests/test_pil.py::test_link_parser_seeded_random",
    "tests/test_pil.py::test_link_parser_libfuzzer",
)
#: the parameter block: the layout checks (no build) first, then the applied block on the host build, the fuzzers
PARAMS_SUITE = (
    "tests/test_params.py::test_the_layout_check_rejects_a_wrong_offset",
    "tests/test_params.py::test_every_value_is_at_its_header_offset",
    "tests/test_params.py::test_the_table_the_struct_and_the_c_agree",
    "tests/test_params.py::test_pack_unpack_round_trip_and_crc",
    "tests/test_params.py::test_bad_blocks_rejected_and_nothing_changes",
    "tests/test_params.py::test_a_program_on_the_workspace_edge_is_accepted_one_ulp_beyond_refused",
    "tests/test_params.py::test_set_mode_loads_each_laws_generated_design_vector",
    "tests/test_params.py::test_mid_run_change_matches_a_generated_controller",
    "tests/test_pil.py::test_c_board_params",
    "tests/test_params.py::test_params_fuzz_under_asan_ubsan",
    "tests/test_params.py::test_params_libfuzzer",
)

#: template name -> (path in the checkout, kill suite)
TEMPLATES = {
    "controller": ("templates/src/pmpm_controller.c.j2", CONTROLLER_SUITE),
    "trajectory": ("templates/src/pmpm_trajectory.c.j2", TRAJECTORY_SUITE),
    "link": ("templates/firmware/pmpm_link.c.j2", LINK_SUITE),
    "params": ("templates/src/pmpm_params.c.j2", PARAMS_SUITE),
}

#: the templates' paths, for EQUIVALENT
_CTRL, _LINK, _TRAJ = (TEMPLATES[t][0] for t in ("controller", "link", "trajectory"))
#: mutants argued equivalent in docs/mutation.md (no input can observe them), by the line they mutate (file, its text
#: stripped, the column of the mutated token), so that lines moved by other changes keep their verdict; what they change
EQUIVALENT = {
    (
        _CTRL,
        "if (ctrl->ret_n < DET_RETURN_RAMP) {",
        20,
    ): "ret_n <= DET_RETURN_RAMP: at ret_n == DET_RETURN_RAMP the limit is DET_RETURN_RAMP x DET_RETURN_RATE_STEP, "
    "the double (float) nearest to rate_max / N times N, which rounds to rate_max in binary64 and binary32 for the "
    "configs' 100 samples and 1 rad/s: the limit the else branch gives; ret_n then stays one higher, above every test "
    "of it (the two here, held()'s latch window ret_n < DET_RETURN_RAMP)",
    (
        _LINK,
        "uint16_t watchdog_ms = (uint16_t)(wd > 0xFFFFu ? 0xFFFFu : wd);",
        41,
    ): "wd >= 0xFFFF: at wd == 0xFFFF both give 0xFFFF",
    (
        _LINK,
        "if (b->max_timeout_ms != 0u && b->timeout_ms > b->max_timeout_ms) {",
        53,
    ): "timeout >= max: at equality both leave the maximum",
    (
        _LINK,
        "if (r < 0 || b->msg.type != PMPM_LINK_PARAMS) {",
        12,
    ): "r < 1: r is 1 or negative there (0 returned before)",
    (
        _LINK,
        "if (r < 0 || b->msg.type != PMPM_LINK_PARAMS) {",
        10,
    ): "r <= 0: r is 1 or negative there (0 returned before)",
    (_LINK, "if (cap < 1u) {", 12): "cap <= 1: with cap 1 the writer has no room and 0 is returned too",
    (_LINK, "w->full = 1;", 18): "full = 2: the COBS writer's flag is read only as a truth value",
    (_CTRL, "out = 1;", 18): "out = 2: out is read only as a truth value",
    (
        _CTRL,
        "ctrl->rearmed = 1u; /* and the next hold that begins does not latch: the law's own transient as it resumes "
        "from a",
        20,
    ): "rearmed = 2: read only as a truth value (held()'s !ctrl->rearmed), by no binding or harness",
    (_CTRL, "ctrl->initialised = 1u;", 24): "initialised = 2: read only as a truth value (!ctrl->initialised, "
    "ctrl->initialised ?), by no binding or harness",
    (_CTRL, "at = 1;", 17): "at = 2: clamp_commit's result is read only as a truth value",
    (
        _TRAJ,
        "uint32_t n = traj->n_sines < PMPM_TRAJ_MAX_SINES ? traj->n_sines : PMPM_TRAJ_MAX_SINES;",
        31,
    ): "n <= MAX ? n : MAX: a minimum, the same value at equality",
    (
        _CTRL,
        "#if defined(__GNUC__) && (__GNUC__ >= 8 || defined(__clang__))",
        38,
    ): "__GNUC__ >= 9: only which compilers get the unroll pragmas",
    (
        _CTRL,
        '#define PMPM_ROLLED _Pragma("GCC unroll 1")',
        40,
    ): "GCC unroll 2, not 1: a loop's unrolling, never what it computes",
    (_CTRL, "#if defined(__GNUC__) && (__GNUC__ >= 8 || defined(__clang__))", 40): "__GNUC__ >= 8 && clang: only which "
    "compilers get the unroll pragmas",
    (
        _CTRL,
        "ctrl->det_env = m > decayed ? m : decayed;",
        22,
    ): "m >= decayed ? m : decayed: at equality both arms are the same value",
    (_CTRL, "if (ctrl->det_m[i] < -DET_P_ABS) {", 39): "det_m <= -P_ABS: differs only where the leaky sum of the "
    "readings' changes equals the band to the last bit",
    (_CTRL, "} else if (d < -DET_CUT_STEP && ctrl->cut_n > DET_CUT_STROKE) {", 21): "d <= -STEP: differs only where a "
    "reading's change equals the step to the last bit",
    (
        _CTRL,
        "if (!isfinite(nonfinite(nonfinite(nonfinite(PMPM_R(0.0), law_signal, PMPM_NMUSCLES), s->q_applied, "
        "PMPM_NMUSCLES),",
        55,
    ): "nonfinite from 1, not 0: the sum is only tested by isfinite",
}


def equivalence_key(m: dict) -> tuple[str, str, int]:
    """A mutant's (or a result's) key in `EQUIVALENT`: its file, the stripped line before, the column of its id."""
    return (m["file"], m["before"], int(m["id"].rsplit(":", 1)[1]))


#: what a checkout must hold for the engine and the kill suites
NEEDED = ("templates", "tests/conftest.py", "tests/test_params.py", "pyproject.toml")
#: what a scratch copy leaves out
IGNORE = shutil.ignore_patterns(
    ".git", ".venv", "venv", "build", "build-*", "__pycache__", "*.pyc", ".pytest_cache", "site"
)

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
    "<<": ">>",
    ">>": "<<",
    "|": "&",
    "&": "|",
    "^": "|",
}
#: the historical token set of tests/mutation/mutate_c.py (decimal literals, comparisons, + - * / && ||)
TOKEN = re.compile(
    r"(?P<op><=|>=|==|!=|&&|\|\||(?<![<>=!&|+\-*/])[<>](?![<>=])|(?<=\s)[+\-*/](?=\s))"
    r"|(?P<num>(?<![\w.])\d+\.\d*(?:[eE][+-]?\d+)?[fF]?|(?<![\w.])\d+(?![\w.]))"
)
#: the extended token set: also shifts and bitwise operators between spaces, unsigned and hex literals
TOKEN_EXTENDED = re.compile(
    r"(?P<op><=|>=|==|!=|&&|\|\||(?<=\s)(?:<<|>>|[|&^])(?=\s)|(?<![<>=!&|+\-*/])[<>](?![<>=])|(?<=\s)[+\-*/](?=\s))"
    r"|(?P<hex>(?<![\w.])0[xX][0-9A-Fa-f]+[uU]?(?![\w.]))"
    r"|(?P<num>(?<![\w.])\d+\.\d*(?:[eE][+-]?\d+)?[fF]?|(?<![\w.])\d+[uU]?(?![\w.]))"
)


def checkout(root: Path | None = None) -> Path:
    """The source checkout the package runs from (or ``root``); UserError naming what is missing."""
    root = Path(root) if root is not None else Path(__file__).resolve().parent.parent
    missing = [n for n in NEEDED if not (root / n).exists()]
    if missing:
        raise UserError(
            f"mutate needs a source checkout (the kill suites are its tests/, not in the wheel): "
            f"{', '.join(str(root / n) for n in missing)} not found"
        )
    return root


def _code_spans(line: str) -> str:
    """The line with Jinja tags ({{ }}, {% %}, {# #}) and C comments blanked (same length), "" for an
    #include or a comment line: only what is left can be mutated."""
    masked = re.sub(r"\{\{.*?\}\}|\{%.*?%\}|\{#.*?#\}|/\*.*?\*/|//.*$", lambda m: " " * len(m.group(0)), line)
    if masked.lstrip().startswith(("#include", "*", "/*")):
        return ""
    return masked


def _replacement(m: re.Match) -> str:
    tok = m.group(0)
    if m.group("op"):
        return SWAP[tok]
    if m.groupdict().get("hex"):
        digits, suffix = (tok[2:-1], tok[-1]) if tok[-1] in "uU" else (tok[2:], "")
        return f"0x{int(digits, 16) + 1:X}{suffix}"
    if tok in ("0", "0.0", "0.0f"):
        return "1"
    if tok.isdigit():
        return str(int(tok) + 1)
    if tok[-1] in "uU" and tok[:-1].isdigit():
        return f"{int(tok[:-1]) + 1}{tok[-1]}"
    return f"({tok} + 1)"


def enumerate_mutants(root: Path, files, extended: bool = True) -> list[dict]:
    """Every mutant of the template files (paths in ``root``): id (file:line:column), the line before and
    after, and the mutated line (``text``, at 0-based ``lineno``)."""
    token = TOKEN_EXTENDED if extended else TOKEN
    out = []
    for f in files:
        lines = (Path(root) / f).read_text().split("\n")
        for n, line in enumerate(lines):
            for m in token.finditer(_code_spans(line)):
                mutated = line[: m.start()] + _replacement(m) + line[m.end() :]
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


def draw(mutants: list[dict], n: int | None, seed: int, ids=()) -> list[dict]:
    """The mutants to run: those of ``ids`` (InputError naming an unknown one), else ``n`` drawn with ``seed``
    (all when ``n`` is None or larger than the set)."""
    if ids:
        by_id = {m["id"]: m for m in mutants}
        unknown = [i for i in ids if i not in by_id]
        if unknown:
            raise InputError(f"--ids: unknown mutant {', '.join(unknown)} (ids are file:line:column)")
        return [by_id[i] for i in ids]
    if n is None or n >= len(mutants):
        return list(mutants)
    return random.Random(seed).sample(mutants, n)


def scratch_copy(root: Path, dest: Path) -> Path:
    """A copy of the checkout's sources at ``dest`` (no .git, no build folders, no caches)."""
    dest = Path(dest)
    if dest.exists():
        shutil.rmtree(dest)
    shutil.copytree(root, dest, ignore=IGNORE, symlinks=True)
    return dest


def suite_of(file: str) -> tuple[str, ...]:
    for path, suite in TEMPLATES.values():
        if path == file:
            return suite
    raise InputError(f"no kill suite for {file}")


def run_one(m: dict, work: Path, suite=None, timeout: float = 600.0, basetemp: Path | None = None) -> dict:
    """Write mutant ``m`` into the scratch copy ``work``, regenerate into a temporary folder, run the kill suite
    (default: its template's) with PMPM_GENERATED there, restore the file: the result (status, the first
    failing test, seconds)."""
    work = Path(work)
    suite = list(suite or suite_of(m["file"]))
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
            bt = Path(basetemp) if basetemp is not None else Path(tmp) / "pytest"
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
                        [
                            sys.executable,
                            "-m",
                            "pytest",
                            "-x",
                            "-q",
                            "-p",
                            "no:cacheprovider",
                            f"--basetemp={bt}",
                            *suite,
                        ],
                        cwd=work,
                        env=dict(env, PMPM_GENERATED=str(gen)),
                        capture_output=True,
                        text=True,
                        timeout=timeout,
                    )
                    status = "survived" if r.returncode == 0 else "killed"
                    by = next((ln for ln in r.stdout.splitlines() if ln.startswith(("FAILED", "ERROR"))), "")
                    if status == "killed" and not by:
                        by = f"pytest exit {r.returncode}"
                except subprocess.TimeoutExpired:
                    status, by = "timeout", ""
    finally:
        path.write_text(original)
    out = {k: m[k] for k in ("id", "file", "line", "before", "after")}
    return out | {
        "status": status,
        "equivalent": status == "survived" and equivalence_key(m) in EQUIVALENT,
        "by": by,
        "seconds": round(time.perf_counter() - t0, 1),
    }


def summary(results: list[dict]) -> dict:
    """Counts: run, killed (timeouts included), timeouts, survived, equivalent, and the score over the
    non-equivalent mutants, per template file and in all."""

    def count(rs):
        killed = sum(r["status"] != "survived" for r in rs)
        equivalent = sum(bool(r.get("equivalent")) for r in rs)
        judged = len(rs) - equivalent
        return {
            "run": len(rs),
            "killed": killed,
            "timeouts": sum(r["status"] == "timeout" for r in rs),
            "survived": len(rs) - killed - equivalent,
            "equivalent": equivalent,
            "score_non_equivalent": round(killed / judged, 4) if judged else None,
        }

    files = sorted({r["file"] for r in results})
    return count(results) | {"by_file": {f: count([r for r in results if r["file"] == f]) for f in files}}


def run(
    templates=tuple(TEMPLATES),
    n: int | None = 20,
    seed: int = 1,
    ids=(),
    workers: int = 2,
    timeout: float = 600.0,
    json_path=None,
    work=None,
    root=None,
    extended: bool = True,
    resume=None,
    progress=print,
) -> dict:
    """Run the drawn mutants of ``templates`` (names of `TEMPLATES`) on ``workers`` scratch copies of the
    checkout (under ``work``, default a temporary folder, removed after), in parallel; ``progress`` gets one
    line per mutant; ``json_path`` is rewritten after each one (a run cut short keeps what it did); ``resume``: a
    JSON of an earlier run of the same draw whose results are kept and whose mutants are not run again."""
    root = checkout(root)
    files = [TEMPLATES[t][0] for t in templates]
    mutants = enumerate_mutants(root, files, extended)
    drawn = draw(mutants, n, seed, ids)
    results: list[dict] = []
    if resume:
        try:
            results = list(json.loads(Path(resume).read_text())["results"])
        except (OSError, ValueError, KeyError) as e:
            raise InputError(f"--resume: {resume}: not a mutate --json result ({e})") from None
        wanted = {m["id"] for m in drawn}
        if not {r["id"] for r in results} <= wanted:
            raise InputError(f"--resume: {resume} holds mutants this draw does not (another seed, --n or --templates)")
        done = {r["id"] for r in results}
        drawn = [m for m in drawn if m["id"] not in done]
    progress(f"C templates ({', '.join(templates)}): {len(mutants)} mutants, running {len(drawn)} on {workers} workers")
    base = Path(work) if work else Path(tempfile.mkdtemp(prefix="pmpm-mutate-"))
    base.mkdir(parents=True, exist_ok=True)
    copies: queue.Queue = queue.Queue()
    for w in range(min(workers, max(len(drawn), 1))):
        copies.put((scratch_copy(root, base / f"copy{w}"), base / f"pytest{w}"))
    lock = threading.Lock()
    first = len(results)
    head = {
        "mutants_total": len(mutants),
        "by_file_total": {f: sum(m["file"] == f for m in mutants) for f in files},
        "templates": list(templates),
        "seed": seed,
        "n": n,
        "extended": extended,
        "workers": workers,
    }

    def write():
        if json_path:
            doc = head | summary(results) | {"results": sorted(results, key=lambda r: r["id"])}
            Path(json_path).write_text(json.dumps(doc, indent=1) + "\n")

    def one(m):
        copy, bt = copies.get()
        try:
            r = run_one(m, copy, timeout=timeout, basetemp=bt)
        finally:
            copies.put((copy, bt))
        with lock:
            results.append(r)
            write()
            progress(
                f"[{len(results)}/{first + len(drawn)}] {r['status']:8s} {r['seconds']:6.1f}s {r['id']}: "
                f"{r['before']} -> {r['after']}  {r['by']}"
            )
        return r

    try:
        with ThreadPoolExecutor(max_workers=workers) as ex:
            list(ex.map(one, drawn))
    finally:
        if not work:
            shutil.rmtree(base, ignore_errors=True)
    write()
    return head | summary(results) | {"results": sorted(results, key=lambda r: r["id"])}


def merge(first: dict, *reruns: dict) -> dict:
    """A run's JSON with mutants run again (``--ids``, after new kill tests) folded in: each rerun result replaces
    the first one of its id, which is kept as ``when_drawn`` (status, first failing test, seconds); the equivalents
    are judged again by today's `EQUIVALENT`; the counts recomputed, with ``killed_when_drawn`` beside them."""
    by_id = {r["id"]: dict(r) for r in first["results"]}
    for r in by_id.values():
        r.setdefault("when_drawn", {"status": r["status"], "by": r["by"], "seconds": r["seconds"]})
    for doc in reruns:
        for r in doc["results"]:
            if r["id"] not in by_id:
                raise InputError(f"merge: {r['id']} was not in the first run")
            by_id[r["id"]] = dict(r, when_drawn=by_id[r["id"]]["when_drawn"])
    results = sorted(by_id.values(), key=lambda r: r["id"])
    for r in results:
        r["equivalent"] = r["status"] == "survived" and equivalence_key(r) in EQUIVALENT
        if r["equivalent"]:
            r["why_equivalent"] = EQUIVALENT[equivalence_key(r)]
    head = {k: v for k, v in first.items() if k not in ("results", "by_file") and k not in summary([])}
    drawn_killed = sum(r["when_drawn"]["status"] != "survived" for r in results)
    return head | summary(results) | {"killed_when_drawn": drawn_killed, "results": results}


def summary_lines(r: dict) -> list[str]:
    out = []
    for f, c in r["by_file"].items():
        out.append(f"{f}: {c['killed']}/{c['run']} killed, {c['equivalent']} equivalent, {c['survived']} survived")
    score = r["score_non_equivalent"]
    out.append(
        f"C templates: {r['killed']}/{r['run']} killed ({r['timeouts']} by timeout), {r['equivalent']} equivalent, "
        f"{r['survived']} survived; score over non-equivalent: "
        + (f"{100 * score:.1f} %" if score is not None else "n/a")
    )
    return out
