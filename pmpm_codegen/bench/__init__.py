"""`pmpm-codegen bench`: speed against what a user would pick instead, every figure side by side.

One controller step = the observer update (Eq. 26) and the ARC law (Eq. 7-25) on the same inputs,
taken from a closed-loop run. Backends, all called from Python in the same loop:
  c_double, c_float ...... the generated C, pmpm_ctrl_step through cffi (ABI mode), preallocated
  numpy ................. the independent numpy reference step (ReferenceController.step)
  casadi_vm_dm .......... the same SX blocks evaluated by CasADi's virtual machine, DM inputs
  casadi_vm_numpy ....... the same, numpy inputs (what a user writes first)
  lambdify_cse .......... SymPy lambdify (numpy) of the same expressions with the definitions and
                          sympy.cse as its CSE (the strong variant)
  lambdify_no_cse ....... lambdify of the same definitions without sympy.cse (lambdify of the fully
                          expanded step, the plain variant, does not finish: the expansion alone ran
                          over 10 minutes; its operation counts are given per function below)
Each figure is the best of 5 repeats (this machine is shared); speedups are ratios from this run.
In a C loop (pmpm_codegen/csrc/bench_step.c, -O2 -fno-math-errno): the whole pmpm_ctrl_step (validation,
observer, law, projection, guards) against the bare CasADi functions of the observer and the law.
Operation counts: this pipeline against lambdify into CasADi without CSE and against CasADi's own
differentiation of tau_d and x_m. Generation time by stage; the simulator's real-time factor, and the
plant, the controller and the loop alone side by side (`plant_speed`, pmpm_codegen/csrc/bench_plant.c);
firmware instructions per step (when the Cortex-M toolchain and QEMU are installed).
"""

from __future__ import annotations

import json
import os
import platform
from pathlib import Path

from .. import firmware as fwmod
from ..build import ensure_built
from ..manifest import Manifest
from ..options import write_atomic
from ..sim.campaign import TuneOptions, tune
from .loop import plant_speed, sim_speed
from .ops import generation_stages, operation_counts
from .step import c_loop, step_backends


def campaign_scaling(gen: Path, build_dir: Path, budget: int = 20) -> dict:
    """Wall time of the same small `tune` campaign (same seed, same result) on 1 and on 2 Dask workers."""
    out = {}
    for w in (1, 2):
        opts = TuneOptions(law="arc", budget=budget, seed=3, workers=w, n_draws=1)
        r = tune(gen, build_dir, opts, progress=lambda m: None)
        out[f"workers_{w}"] = {"wall_s": r["wall_s"], "best_cost": r["best"]["cost"]}
    out["speedup_2_over_1"] = round(out["workers_1"]["wall_s"] / out["workers_2"]["wall_s"], 2)
    out["same_result"] = out["workers_1"]["best_cost"] == out["workers_2"]["best_cost"]
    out["evaluations"] = budget
    return out


def run_bench(
    gen="generated", build_dir="build", n: int = 20000, json_path=None, markdown=None, firmware=True, progress=print
) -> dict:
    import tempfile

    gen, build_dir = Path(gen), Path(build_dir)
    ensure_built(gen, build_dir, progress)
    si = Manifest.load(gen).si
    progress("bench: one controller step through Python, per backend ...")
    step = step_backends(gen, build_dir, si, n)
    progress("bench: C loop ...")
    with tempfile.TemporaryDirectory() as tmp:
        loop = c_loop(gen, Path(tmp))
    progress("bench: operation counts ...")
    ops = operation_counts(si)
    progress("bench: generation stages ...")
    stages = generation_stages()
    progress("bench: simulator ...")
    sim = sim_speed(gen, build_dir)
    progress("bench: plant, controller and loop alone ...")
    with tempfile.TemporaryDirectory() as tmp:
        parts = plant_speed(gen, Path(tmp))
    progress("bench: campaign on 1 and 2 Dask workers ...")
    scaling = campaign_scaling(gen, build_dir)
    fw = None
    if firmware and not fwmod.missing_tools():
        progress("bench: firmware under QEMU ...")
        with tempfile.TemporaryDirectory() as tmp:
            r = fwmod.run_firmware(gen, Path(tmp) / "fw", build_dir, progress=lambda m: None)
        fw = {k: r[k] for k in ("instructions_per_step", "flash_bytes", "ram_bytes", "stack_bytes") if k in r}
    result = {
        "machine": {
            "cpu": platform.processor() or platform.machine(),
            "cores": os.cpu_count(),
            "python": platform.python_version(),
        },
        "step_us": {k: round(v, 3) for k, v in step.items()},
        "speedup_vs_numpy": round(step["numpy"] / step["c_double"], 1),
        "speedup_vs_casadi_vm": round(step["casadi_vm_dm"] / step["c_double"], 1),
        "speedup_vs_casadi_vm_numpy_inputs": round(step["casadi_vm_numpy"] / step["c_double"], 1),
        "speedup_vs_lambdify": round(step["lambdify_cse"] / step["c_double"], 1),
        "c_loop_ns": loop,
        "operations": ops,
        "generate_s": stages["generate_total"],
        "generation_stages_s": stages,
        "sim_realtime_factor": sim["realtime_factor"],
        "sim": sim,
        "plant_speed": parts,
        "campaign_scaling": scaling,
        "firmware": fw,
    }
    _print(result, progress)
    if json_path:
        write_atomic(json_path, json.dumps(result, indent=1) + "\n")
        progress(f"wrote {json_path}")
    if markdown:
        write_atomic(markdown, render_markdown(result))
        progress(f"wrote {markdown}")
    return result


def _print(r: dict, say) -> None:
    say("\none controller step from Python (best of 5), us:")
    for k, v in r["step_us"].items():
        say(f"  {k:18s} {v:10.2f}   ({v / r['step_us']['c_double']:.0f}x c_double)")
    for prec, v in r["c_loop_ns"].items():
        say(
            f"C loop ({prec}): pmpm_ctrl_step {v['ctrl_step_ns']:.0f} ns, bare observer+law {v['bare_law_ns']:.0f} "
            f"ns, ratio {v['ratio']:.2f}"
        )
    say(
        f"generate: {r['generate_s']:.2f} s; simulator: {r['sim']['sim_s']:g} s in {r['sim']['wall_s']:.2f} s"
        f" ({r['sim_realtime_factor']:.0f}x real time; the C loop {r['sim']['c_loop_speedup']:g}x the Python loop)"
    )
    ps = r.get("plant_speed")
    if ps:
        say(
            f"simulated s per wall s ({ps['scenario']}, {ps['law']}, {ps['sim_s']:g} s): plant alone"
            f" {ps['plant_realtime_factor']:g}x ({ps['plant_us_per_period']:.2f} us per period), controller alone"
            f" {ps['ctrl_realtime_factor']:g}x ({ps['ctrl_us_per_period']:.2f} us per step), loop"
            f" {ps['loop_realtime_factor']:g}x ({ps['loop_us_per_period']:.2f} us per period)"
        )
    cs = r["campaign_scaling"]
    say(
        f"campaign ({cs['evaluations']} evaluations): 1 worker {cs['workers_1']['wall_s']:.1f} s, 2 workers"
        f" {cs['workers_2']['wall_s']:.1f} s: {cs['speedup_2_over_1']:g}x, same result: {cs['same_result']}"
    )
    if r["firmware"]:
        f = r["firmware"]
        ips = f["instructions_per_step"]
        say(
            f"firmware: {ips['typical']} instructions per step typical, {ips['worst']} worst; flash "
            f"{f['flash_bytes']} B,"
            f" static RAM {f['ram_bytes']} B, stack {f['stack_bytes']} B"
        )


def render_markdown(r: dict) -> str:
    m = r["machine"]
    L = [
        "# Benchmarks\n",
        "Produced by `pmpm-codegen bench --json bench.json --markdown BENCHMARKS.md`; every figure below"
        " comes from one run on one machine, side by side, so the ratios are meaningful even when the machine is"
        f" shared and noisy. Machine: {m['cpu']}, {m['cores']} cores, Python {m['python']}.\n",
        "## One controller step, called from Python\n",
        "The observer update and the ARC law on the same closed-loop inputs; best of 5 repeats.\n",
        "| backend | us per step | x the generated C (double) |",
        "|---|---|---|",
    ]
    for k, v in r["step_us"].items():
        L.append(f"| {k} | {v:.2f} | {v / r['step_us']['c_double']:.1f} |")
    L += [
        "",
        f"Speedups of the generated C (double): {r['speedup_vs_numpy']:g}x the numpy reference,"
        f" {r['speedup_vs_casadi_vm']:g}x CasADi's VM with DM inputs ({r['speedup_vs_casadi_vm_numpy_inputs']:g}x "
        "with numpy"
        f" inputs), {r['speedup_vs_lambdify']:g}x SymPy lambdify with CSE. (Aims: 20x the VM, 200x lambdify.)",
        "",
    ]
    L += [
        "## In a C loop\n",
        "`pmpm_codegen/csrc/bench_step.c`, `-O2 -fno-math-errno`, the same recorded inputs:"
        " the whole `pmpm_ctrl_step` (validation, observer, law, projection, saturation, guards) against"
        " the bare CasADi functions of the observer and the law. (Aim: within 2x.)\n",
        "| precision | pmpm_ctrl_step (ns) | bare observer + law (ns) | ratio |",
        "|---|---|---|---|",
    ]
    for prec, v in r["c_loop_ns"].items():
        L.append(f"| {prec} | {v['ctrl_step_ns']:.0f} | {v['bare_law_ns']:.0f} | {v['ratio']:.2f} |")
    L += [
        "",
        "## Operations per exported function\n",
        "This pipeline (block-wise SymPy, chain rule through definitions, sympy.cse, memoised translation)"
        " against lambdify into CasADi of the expanded expressions without CSE (only where the expansion"
        " finishes; the rest do not in minutes) and CasADi's own AD of the translated primal.\n",
        "| function | pipeline | lambdify -> CasADi, no CSE | CasADi AD |",
        "|---|---|---|---|",
    ]
    for k, v in r["operations"].items():
        lam = v.get("lambdify_casadi_no_cse")
        L.append(
            f"| {k} | {v.get('pipeline', v.get('pipeline_full_function', ''))} | {lam if lam is not None else 'n/a'} "
            f"| {v.get('casadi_ad', '-')} |"
        )
    st = r["generation_stages_s"]
    L += [
        "",
        "`pmpm_tau_d (AD)` row: CasADi's AD of tau_d gives tau_d and its four partials (x1, x2, beta, t);"
        " the pipeline's function also outputs z2, sigma2 and phi2^T. `kinematics_xm_Jp`: x_m and J_p by AD.",
        "",
        "## Generation time by stage\n",
        "| stage | s |",
        "|---|---|",
    ]
    for k, v in st.items():
        L.append(f"| {k} | {v} |")
    L += [
        "",
        f"`generate` in all: {r['generate_s']:.2f} s (aim: under 10 s on this 2-core machine).",
        "",
        "## Simulator\n",
        f"20 s of simulated time (sine, ARC, the full plant with PWM) in {r['sim']['wall_s']:.2f} s of wall"
        f" time: {r['sim_realtime_factor']:g}x real time (best of 3), the loop in generated C (`pmpm_sim_run`);"
        f" the same runs with the loop in Python: {r['sim']['python_loop_wall_s']:.2f} s"
        f" ({r['sim']['c_loop_speedup']:g}x slower).",
        "",
    ]
    ps = r.get("plant_speed")
    if ps:
        L += [
            "Where the loop's time goes: simulated seconds per wall second of the plant alone (`pmpm_plant_period`"
            " replayed on the duties a closed loop applied), the controller alone (`pmpm_ctrl_step` replayed on"
            " that loop's inputs) and the loop (`pmpm_sim_run`), one library (`pmpm_codegen/csrc/bench_plant.c`,"
            f" the Release flags), best of 5, interleaved; {ps['scenario']}, {ps['law'].upper()},"
            f" {ps['sim_s']:g} s simulated (the 2 s pre-roll counted), {ps['periods']} periods; the replays"
            f" reproduce the loop: {ps['replay_matches_loop']}.\n",
            "| part | x real time | us per period |",
            "|---|---|---|",
            f"| plant alone | {ps['plant_realtime_factor']:g} | {ps['plant_us_per_period']:.2f} |",
            f"| controller alone | {ps['ctrl_realtime_factor']:g} | {ps['ctrl_us_per_period']:.2f} |",
            f"| closed loop | {ps['loop_realtime_factor']:g} | {ps['loop_us_per_period']:.2f} |",
            "",
        ]
    cs = r["campaign_scaling"]
    L += [
        "## Design campaign on Dask\n",
        f"`tune --controller arc --budget {cs['evaluations']} --draws 1 --seed 3` (each evaluation: one design on the"
        " 11-plant set x step, sine, dither) on a local Dask cluster of 1 and of 2 workers:\n",
        "| workers | wall (s) | best cost |",
        "|---|---|---|",
        f"| 1 | {cs['workers_1']['wall_s']:.1f} | {cs['workers_1']['best_cost']:.5f} |",
        f"| 2 | {cs['workers_2']['wall_s']:.1f} | {cs['workers_2']['best_cost']:.5f} |",
        "",
        f"2 workers: {cs['speedup_2_over_1']:g}x one (aim >= 1.8x); the same result: {cs['same_result']}.",
        "",
    ]
    if r["firmware"]:
        f = r["firmware"]
        ips = f["instructions_per_step"]
        L += [
            "## Firmware (Cortex-M4F under QEMU)\n",
            f"Instructions per `pmpm_ctrl_step`: {ips['typical']} typical,"
            f" {ips['worst']} worst (QEMU `-icount shift=0` with SysTick, cross-checked by block traces); flash"
            f" {f['flash_bytes']} B, static RAM {f['ram_bytes']} B, stack {f['stack_bytes']} B worst case"
            " (method: docs/user-guide/firmware.md).",
            "",
        ]
    return "\n".join(L) + "\n"
