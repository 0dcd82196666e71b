"""``pmpm-codegen firmware``: build, record, replay under QEMU, compare with the host, measure, report."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from .. import build
from ..bindings import Library
from ..build import build as host_build
from ..export.render import reference_program
from ..ident import logs as ident_logs
from ..link.protocol import reset_summary
from ..manifest import Manifest
from ..options import write_atomic
from ..shared import REJECTED, Status
from .image import image_sizes, map_breakdown, stack_analysis, symbol_check
from .qemu import qemu_command, run_link_replay, run_qemu, trace_instructions
from .replay import critical_ratio, host_commands, program_reference, record_replay
from .tools import BOARDS, BUDGET, CONTROLLER_MODEL, DUTY_TOL, SEGMENTS, STATUS_EXACT, _user_error, require_tools

# --- the command -------------------------------------------------------------------------------------


def cross_build(gen: Path, build_dir: Path, progress=print, build_type: str | None = None) -> Path:
    """The firmware images built with the generated ``firmware`` preset (build.cross_build); returns the
    mps2-an386 ELF. ``build_type``: the preset's (Release) unless given."""
    elf = build.cross_build(gen, build_dir, progress, build_type) / BOARDS["mps2-an386"]["elf"]
    if not elf.exists():
        raise _user_error(f"firmware: {elf} was not built")
    return elf


def _stats(x: np.ndarray) -> dict:
    if x.size == 0:
        return {}
    return {
        "n": int(x.size),
        "min": round(float(np.min(x))),
        "median": round(float(np.median(x))),
        "max": round(float(np.max(x))),
    }


def run_firmware(
    gen: Path,
    build_dir: Path,
    host_build_dir: Path | None = None,
    json_path=None,
    progress=print,
    n_closed: int = 600,
    n_forced: int = 30,
    board: str = "mps2-an386",
) -> dict:
    """Build, replay under QEMU, compare with the host double build, measure. Returns the report.

    board: ``mps2-an386`` (firmware/main.c, the replay by semihosting, the block-trace cross-check) or
    ``netduinoplus2`` (the STM32F405 image, the same replay over the serial link; no block trace)."""
    require_tools()
    gen, build_dir = Path(gen), Path(build_dir)
    host_build_dir = Path(host_build_dir) if host_build_dir else build_dir / "host"
    if not (gen / "firmware" / "main.c").exists():
        raise _user_error(f"{gen}/firmware/main.c not found: run `pmpm-codegen generate --out {gen}` first")
    host_build(gen, host_build_dir, run_tests=False, progress=progress)
    build_dir.mkdir(parents=True, exist_ok=True)
    elf = cross_build(gen, build_dir, progress)
    if board != "mps2-an386":
        elf = build_dir / BOARDS[board]["elf"]
        if not elf.exists():
            raise _user_error(f"firmware: {elf} was not built (is {gen}/firmware/stm32f4/ there? regenerate)")
    lib = Library.open(gen, host_build_dir, "double")
    si = lib.manifest["config"]

    progress(
        f"record: {n_forced} forced samples, {n_closed} closed-loop samples (with a sensor fault), random readings "
        "(host double build)"
    )
    replay = record_replay(lib, si, n_closed=n_closed, n_forced=n_forced)
    replay_path = build_dir / "replay.bin"
    replay.write(replay_path)
    if board == "mps2-an386":
        progress(f"run: {' '.join(qemu_command(elf, replay_path, Path(str(replay_path) + '.out')))}")
        run = run_qemu(elf, replay_path)
    else:
        prog, Ts = reference_program(si), si["control"]["sample_time"]
        progress(f"run: {elf.name} under QEMU {board}, the replay over the serial link")
        run = run_link_replay(
            elf,
            replay,
            si,
            lambda k: program_reference(prog, k * Ts),
            Manifest.load(gen).config_sha256,
        )
    if run.k.size != replay.n or not np.array_equal(run.k, np.arange(replay.n)):
        raise _user_error(f"firmware: the board reported {run.k.size} samples of {replay.n}")

    # the board's telemetry is a rig log (pmpm_codegen/ident/logs.py): what `identify --rig` reads from a real board
    telemetry = ident_logs.write(
        build_dir / "telemetry.csv",
        "rig",
        run.rig_log(si["control"]["sample_time"]),
        ["pmpm-codegen firmware: the emulated board's telemetry (pmpm_hal_report) of the replay"],
    )
    host_duty, host_status = host_commands(lib, si, replay)
    seg = np.array(replay.segment)
    diff = np.max(np.abs(run.duty - host_duty), axis=1)
    exact_mismatch = [int(k) for k in np.nonzero((run.status ^ host_status) & STATUS_EXACT)[0]]
    flips = {}
    for bit in (Status.PRESSURE_CLAMPED, Status.REFERENCE_CLAMPED, Status.DUTY_SATURATED, Status.PARAM_AT_BOUND):
        name = bit.name
        ks = np.nonzero((run.status ^ host_status) & bit)[0]
        if ks.size:
            flips[name] = [int(k) for k in ks]
    rejected = seg == "rejected"
    rejected_ok = bool(np.all(run.duty[rejected] == 0.0)) and bool(np.all((run.status[rejected] & REJECTED) != 0))
    # the forced samples: every inlet active and unchoked in the host double run
    pa, ps = si["air"]["atmospheric_pressure"], si["air"]["supply_pressure"]
    unchoked = (replay.p.astype(float) + pa) / (ps + pa) > critical_ratio(si)
    forced = seg == "forced"
    costly = forced & np.all(host_duty[:, :3] > 0, axis=1) & np.all(unchoked, axis=1)

    insns = run.instructions()
    ran_law = (run.status & REJECTED) == 0
    closed = (seg == "closed_loop") & ran_law
    typical = float(np.median(insns[closed]))
    worst_k = int(np.argmax(np.where(ran_law, insns, -1)))
    worst = float(insns[worst_k])

    # the exact count of every sample: the executed blocks summed (mps2-an386); the icount figures cross-check it
    exact, split = [], []
    if board == "mps2-an386":
        log = build_dir / "qemu_trace.log"
        try:
            exact, split = trace_instructions(elf, replay_path, log)
        finally:
            if log.exists():
                log.unlink()
        if len(exact) != replay.n:
            raise _user_error(f"firmware: the block trace counted {len(exact)} steps of {replay.n}")
    exact_arr = np.asarray(exact, float)
    agree = np.abs(exact_arr - insns) if exact else np.zeros(0)
    worst_exact_k = int(np.argmax(np.where(ran_law, exact_arr, -1))) if exact else None
    worst_split = dict(sorted(split[worst_exact_k].items(), key=lambda kv: -kv[1])) if exact else {}
    # the budget's figure: the exact worst where the trace ran, else the SysTick reading plus its resolution
    upper = float(exact_arr[worst_exact_k]) if exact else worst + run.instructions_per_tick

    sizes = image_sizes(elf)
    breakdown = map_breakdown(build_dir / BOARDS[board]["map"])
    symbols = symbol_check(build_dir, elf)
    stack = stack_analysis(build_dir, elf)
    stack_bytes = stack["Reset_Handler"]["bytes"]
    report = {
        "board": board,
        "target": BOARDS[board]["target"],
        "elf": str(elf),
        "telemetry_log": str(telemetry),
        "replay": {
            "file": str(replay_path),
            "samples": replay.n,
            "via": BOARDS[board]["how"],
            "segments": {s: int(np.sum(seg == s)) for s in SEGMENTS},
            "forced_all_inlets_active_unchoked": int(np.sum(costly)),
            **replay.notes,
        },
        "flash_bytes": sizes["flash_bytes"],
        "ram_bytes": sizes["ram_bytes"],
        "stack_bytes": stack_bytes,
        "ram_total_bytes": sizes["ram_bytes"] + stack_bytes,
        "size": {**sizes, "per_component": breakdown},
        "stack": {
            "method": "-fstack-usage frames (library functions: prologue of the disassembly) summed along the "
            "deepest path of the call graph of the linked image; measured: high-water mark of the "
            "stack painted at reset",
            "static": stack,
            "measured_high_water_bytes": run.stack_used,
        },
        "instructions_per_step": {
            "typical": round(typical),
            "worst": round(worst),
            "worst_sample": worst_k,
            "worst_segment": replay.segment[worst_k],
            "worst_upper_bound": round(upper),
            "worst_exact": round(exact_arr[worst_exact_k]) if exact else None,
            "worst_exact_sample": worst_exact_k,
            "closed_loop": _stats(insns[closed]),
            "forced": _stats(insns[forced & ran_law]),
            "forced_costly_path": _stats(insns[costly]),
            "stress": _stats(insns[(seg == "stress") & ran_law]),
            "rejected": _stats(insns[rejected]),
            "method": "QEMU -icount shift=0 (one instruction per virtual ns); SysTick on the processor clock read "
            "before and after pmpm_ctrl_step; ticks converted with a calibration loop of known length, "
            "(the count includes the ~10 instructions of the two profile calls)",
            "instructions_per_tick": run.instructions_per_tick,
            "resolution": run.instructions_per_tick,
            "upper_bound_method": (
                "the largest exact count (block trace) of a step that ran the law"
                if exact
                else "the largest SysTick reading plus one tick (its resolution)"
            ),
            "cross_check": {
                "method": "sum of executed translation blocks (QEMU -d in_asm,exec,nochain) between the "
                "profile calls, every sample of the replay"
                + ("" if exact else "; not run on this board (mps2-an386 only)"),
                "exact": [int(x) for x in exact],
                "exact_law_steps": _stats(exact_arr[ran_law]) if exact else None,
                "max_abs_difference": round(float(agree.max())) if exact else None,
                "split_of_the_costliest_traced": worst_split,
            },
        },
        "instructions_typical": round(typical),
        "instructions_worst": round(worst),
        "soft_double_symbols": sorted(set(symbols["undefined_in_objects"]) | set(symbols["linked_in_image"])),
        "symbols": symbols,
        "max_abs_diff": float(np.max(diff)),
        "comparison": {
            "against": "host double build (libpmpm_double.so) on the same inputs and reference",
            "tolerance_abs_duty": DUTY_TOL,
            "max_abs_diff_per_segment": {s: float(np.max(diff[seg == s])) for s in SEGMENTS if np.any(seg == s)},
            "worst_sample": int(np.argmax(diff)),
            "status_exact_bits": STATUS_EXACT,
            "status_mismatches": exact_mismatch,
            "status_limit_bit_flips": flips,
            "rejected_samples_safe": rejected_ok,
        },
        "budget": BUDGET,
    }
    if run.board_info is not None:  # the board's own account over the link: why it last started, its watchdog
        report["board_reset"] = {
            "reset_cause": run.board_info["reset_cause"],
            "reset_flags": run.board_info["reset_flags"],
            "watchdog_ms": run.board_info["watchdog_ms"],
            "link_timeout_ms": run.board_info["timeout_ms"],
        }
    report["budget_met"] = {
        "flash": breakdown.get("flash", {}).get(CONTROLLER_MODEL, 0) <= BUDGET["controller_model_flash_bytes"],
        "ram_total": report["ram_total_bytes"] <= BUDGET["ram_total_bytes"],
        "instructions_worst": report["instructions_per_step"]["worst_upper_bound"] <= BUDGET["instructions_worst"],
    }
    report["ok"] = (
        report["max_abs_diff"] <= DUTY_TOL and not exact_mismatch and rejected_ok and not report["soft_double_symbols"]
    )
    if json_path:
        write_atomic(json_path, json.dumps(report, indent=1, sort_keys=True) + "\n")
    _summary(report, progress)
    return report


def _summary(r: dict, say) -> None:
    ips = r["instructions_per_step"]
    b = r["budget_met"]
    c = r["comparison"]

    def mark(ok):
        return "ok" if ok else "OVER BUDGET"

    say(f"firmware: {r['elf']} ({r['board']}, the replay by {r['replay']['via']})")
    cm = r["size"]["per_component"].get("flash", {}).get(CONTROLLER_MODEL, 0)
    say(
        f"  flash {r['flash_bytes']} B, of it controller+model {cm} B (<= {BUDGET['controller_model_flash_bytes']}: "
        f"{mark(b['flash'])}), static RAM {r['ram_bytes']} B, "
        f"stack {r['stack_bytes']} B worst case (measured {r['stack']['measured_high_water_bytes']} B), "
        f"RAM + stack {r['ram_total_bytes']} B (<= {BUDGET['ram_total_bytes']}: {mark(b['ram_total'])})"
    )
    per = r["size"]["per_component"].get("flash", {})
    if per:
        say("  flash by component: " + ", ".join(f"{k} {v}" for k, v in sorted(per.items(), key=lambda kv: -kv[1])))
    exact = ips["worst_exact"] is not None
    say(
        f"  instructions per pmpm_ctrl_step: typical {ips['typical']}, worst {ips['worst_upper_bound']} "
        + (
            f"(exact, block trace, sample {ips['worst_exact_sample']})"
            if exact
            else "(the largest SysTick reading + one tick)"
        )
        + f" <= {BUDGET['instructions_worst']}: {mark(b['instructions_worst'])}; QEMU icount + SysTick worst "
        f"{ips['worst']} "
        f"(one tick = {ips['resolution']:.0f})"
        + (
            f", within {ips['cross_check']['max_abs_difference']} of the exact counts"
            if exact
            else "; no block trace on this board"
        )
    )
    say(f"  soft-double / double-libm symbols: {', '.join(r['soft_double_symbols']) or 'none'}")
    if "board_reset" in r:
        b = r["board_reset"]
        say("  board: " + reset_summary(b["reset_cause"], b["reset_flags"], b["watchdog_ms"], b["link_timeout_ms"]))
    flips = sum(len(v) for v in c["status_limit_bit_flips"].values())
    say(
        f"  against the host double build: max |duty diff| {r['max_abs_diff']:.3g} (tolerance {DUTY_TOL:g}), "
        f"status mismatches {len(c['status_mismatches'])} (+ {flips} limit-bit flips), {r['replay']['samples']} "
        "samples "
        f"({', '.join(f'{k} {v}' for k, v in r['replay']['segments'].items())})"
    )
    say(f"  {'ok' if r['ok'] else 'FAILED'}")
