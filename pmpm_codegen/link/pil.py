"""`pmpm-codegen pil`: processor in the loop. The firmware controls the simulator's plant over the link.

Per sample (the loop of pmpm_codegen/sim/runner.py, the same sensor model, reference, disturbance and
one-sample computation delay, through ``Simulator.run(step=...)``):
  1. the host reads the plant (generated C, double) through the sensor model, sends SENSORS (sample
     index, theta[3], p[3], and the reference yd with its three derivatives: the board runs no
     reference program of its own here) as float32;
  2. the board (firmware/main_pil.c + its HAL) runs pmpm_ctrl_step and answers COMMAND: six duties,
     the status bits and the SysTick count of the step (converted to instructions with the board's
     calibration, HELLO_REPLY);
  3. the host advances the plant one PWM period with the duties of the previous sample.
The same loop then runs with the host float build of the controller (``simulate --precision float``);
the indexes of both and the largest duty difference are reported.

``--params CONFIG --params-at T``: a runtime parameter block (link/params.py: the design vector, the PID
gains and the law of another config of the same structure) goes over the link as a PARAMS frame before
the sample at T s of the scored run; the board applies it between two samples and answers PARAMS_REPLY.
The host float (and double) build applies the same block at the same sample (``pmpm_params_apply``), so
the comparison still holds sample by sample; a rejected block fails the run (exit 1).

``--board-program``: the board evaluates the reference itself (HELLO flag PMPM_LINK_HELLO_BOARD_PROGRAM):
the scenario's reference as a firmware program (a smooth step: step, dither, disturbance; its start time
moved by the pre-roll) goes in a parameter block right after HELLO (and in the ``--params`` block), and
the reference fields of SENSORS are ignored; the host builds keep the simulator's reference.

Boards: ``netduinoplus2`` (default): the STM32F405 image pmpm_fw_stm32f4.elf under
``qemu-system-arm -M netduinoplus2 -icount shift=0``, its USART1 on a TCP socket the host listens on;
``--port DEV``: a real board (flashed with the same image) over pyserial at ``--baud``.
"""

from __future__ import annotations

import dataclasses
import json
import shutil
import time
from pathlib import Path

import numpy as np

from ..build import ensure_built
from ..errors import ConfigError, InputError, UserError
from ..firmware import cross_build, image_sizes
from ..firmware.tools import DUTY_TOL
from ..manifest import Manifest
from ..options import write_atomic
from ..pipeline import resolve
from ..shared import MODES
from ..sim.metrics import indexes
from ..sim.plant_config import load_plant_config
from ..sim.runner import Simulator, inputs
from ..sim.scenarios import Scenario, scenario
from . import params as PB
from . import protocol as P
from .board import QEMU_BOARD_TIMEOUT_MS, Board
from .transport import LinkError, Session

BOARDS = ("netduinoplus2",)
CONTROLLERS = MODES
ELF = "pmpm_fw_stm32f4.elf"

#: the PIL against the host float build in the same loop (measured, README "Processor in the loop").
#: Duties: absolute, over the first DUTY_WINDOW_S of the scored run; later the two closed loops part by
#: float rounding (ARM VFMA and newlib sinf/cosf against x86 and glibc) amplified by the PWM's pulse
#: quantisation, exactly as the host float and double builds part (measured: both reach 3e-2 in duty).
#: Indexes: absolute in degrees or relative, whichever is larger (the float/double spread of the same
#: loop, reported as rounding_reference, reaches 0.021 deg on the step's e_F). DUTY_TOL is the firmware replay's.
DUTY_WINDOW_S = 1.0
METRIC_TOL_DEG = 0.03
METRIC_TOL_REL = 0.10


def params_block(gen: Path, config: str, controller: str) -> bytes:
    """The runtime parameter block of another config for the firmware generated in gen: its design vector
    and PID gains, the law ``controller``; InputError/ConfigError when it does not fit that firmware."""
    path = Path(config)
    if not path.is_file():
        raise InputError(f"pil: --params {config}: no such file")
    try:
        si_b = resolve(path).si
    except ConfigError as e:  # the line names the option and the file, as the option checks do
        raise ConfigError(f"pil --params {config}: {e.field}", e.reason) from None
    si = Manifest.load(gen).si
    if si_b["derived"]["n_q"] != si["derived"]["n_q"]:
        raise InputError(
            f"pil: --params {config}: controls {si_b['derived']['n_q']} axes, the firmware"
            f" {si['derived']['n_q']}: regenerate instead"
        )
    return PB.from_config(si_b, mode=controller)


def host_step(controller, mode: int, block: bytes | None, k_block: int | None):
    """A host build's controller as the ``step`` of Simulator.run, with the block applied before sample k_block."""
    controller.L.lib.pmpm_ctrl_set_mode(controller.state, mode)

    def step(k, y, pm, r):
        if k == k_block and controller.apply_params(block) != 0:
            raise UserError("pil: the host build rejected the parameter block")
        return controller.step(y, pm, *np.asarray(r).reshape(4, -1))

    return step


def missing_tools(port) -> list[str]:
    need = ["arm-none-eabi-gcc", "arm-none-eabi-size"] + ([] if port else ["qemu-system-arm"])
    return [t for t in need if shutil.which(t) is None]


def build_firmware(gen: Path, fw_dir: Path, progress=print) -> Path:
    if not (gen / "firmware" / "stm32f4" / "hal_stm32f4.c").exists():
        raise UserError(f"pil: {gen}/firmware/stm32f4/ is missing: regenerate (`pmpm-codegen generate --out {gen}`)")
    cross_build(gen, fw_dir, progress)
    elf = fw_dir / ELF
    if not elf.exists():
        raise UserError(f"pil: {elf} was not built")
    return elf


def _axes(m: dict) -> dict:
    return {ax: m[ax] for ax in ("roll", "pitch") if ax in m}


def compare_metrics(pil: dict, sil: dict) -> tuple[dict, bool]:
    diff, ok = {}, True
    for ax, idx in pil.items():
        diff[ax] = {}
        for k, v in idx.items():
            d = abs(v - sil[ax][k])
            diff[ax][k] = d
            ok &= d <= max(METRIC_TOL_DEG, METRIC_TOL_REL * abs(sil[ax][k]))
    return diff, ok


@dataclasses.dataclass(frozen=True)
class PilOptions:
    """How `run_pil` runs: the law, the board or port, the scored run, the parameter block, where the result goes.

    ``board``: an emulated board of ``BOARDS`` (QEMU), unless ``port``: a real board's serial device at ``baud``;
    ``duration``: scored seconds (None: the scenario's); ``period``: the sine scenario's, s (a scenario given by
    name); ``timeout``: the host's reply timeout per try, s; ``elf``: a built firmware image (None: built into
    the firmware folder); ``params``: (block, T s into the scored run or None for half of it, where it came
    from), sent over the link as PARAMS before that sample and applied to the host builds at the same sample;
    ``board_program``: the board runs the scenario's reference as its own program (see the module doc).
    """

    controller: str
    board: str = "netduinoplus2"
    port: str | None = None
    baud: int = 921600
    duration: float | None = None
    period: float = 20.0
    plant_path: str | Path | None = None
    timeout: float = 0.5
    json_path: str | Path | None = None
    elf: Path | None = None
    params: tuple | None = None
    board_program: bool = False


def run_pil(gen: Path, build_dir: Path, fw_dir: Path, scen_name, opts: PilOptions, progress=print) -> dict:
    """The scenario with the firmware in the loop, then with the host float and double builds (the module doc).

    ``scen_name``: a scenario name (scenarios.NAMES, ``opts.period`` for the sine) or a Scenario
    (sim.references.from_options)."""
    controller, board, port, duration, params = opts.controller, opts.board, opts.port, opts.duration, opts.params
    elf, board_program, json_path = opts.elf, opts.board_program, opts.json_path
    missing = missing_tools(port)
    if missing:
        raise UserError(
            f"pil: {', '.join(missing)} not found; install the Cortex-M toolchain and QEMU: apt-get install "
            "gcc-arm-none-eabi libnewlib-arm-none-eabi && apt-get install --no-install-recommends qemu-system-arm"
        )
    ensure_built(gen, build_dir, progress)
    if elf is None:
        elf = build_firmware(gen, fw_dir, progress)
    sim = Simulator(gen, build_dir, "float")
    si = sim.si
    nq = si["derived"]["n_q"]
    plant = load_plant_config(opts.plant_path, si)
    sc = scen_name if isinstance(scen_name, Scenario) else scenario(scen_name, opts.period)
    scen_name = sc.name
    if duration is not None:
        sc = dataclasses.replace(sc, duration=float(duration))
    Ts = si["control"]["sample_time"]
    n_pre = inputs(sc, plant, nq, Ts)[0]
    block = k_block = source = program = None
    n_design = int(sim.ctrl_lib.lib.PMPM_NDESIGN)
    if board_program:
        if sc.program is None:
            raise InputError(
                f"pil: --board-program: the {scen_name} scenario has no firmware program (a pre-roll"
                " hold cannot precede a sinusoid); use step, dither or disturbance"
            )
        program = dict(sc.program, t0=sc.program["t0"] + n_pre * Ts)
    if params is not None:
        block, at, source = params
        if program is not None:
            block = PB.with_program(block, program, n_design)
        at = 0.5 * sc.duration if at is None else float(at)
        if at >= sc.duration:
            raise InputError(f"pil: --params-at {at:g}: the scored run lasts {sc.duration:g} s")
        k_block = n_pre + int(round(at / Ts))
        if sim.ctrl_lib.controller().apply_params(block) != 0:
            raise InputError(f"pil: --params {source}: the parameter block fails the controller's checks")

    b = Board(elf, port, opts.baud, board)
    progress(f"pil: {b.name}" + (f" ({' '.join(b.command)})" if b.command else ""))
    ses = Session(b.transport, nq, timeout=opts.timeout)
    try:
        mode = CONTROLLERS[controller] | (P.HELLO_BOARD_PROGRAM if program is not None else 0)
        hello = ses.hello(mode, 0 if port else QEMU_BOARD_TIMEOUT_MS, si_sha(gen))
        rec = {"duty": [], "status": [], "ticks": [], "link_status": 0, "params": None}
        if program is not None:  # the program, with the generated values, before the first sample
            first = ses.params(PB.from_config(si, program, controller))
            if first["result"] != 0:
                raise LinkError(f"the board rejected the program block of the {scen_name} scenario")

        def step(k, y, pm, r):
            if k == k_block:
                rep = ses.params(block)
                rec["params"] = {
                    "sample": k,
                    "at_s": round((k - n_pre) * Ts, 9),
                    "source": str(source),
                    "bytes": len(block),
                    "result": rep["result"],
                    "applied": rep["applied"],
                }
                if rep["result"] != 0:
                    raise LinkError(f"the board rejected the parameter block of {source} (result 0x{rep['result']:x})")
            # with the board's program the frame's reference is ignored: zeros are sent, so a board that used
            # them would leave the host's loop at once
            cmd = ses.step(k, y, pm, np.zeros((4, nq)) if program is not None else np.asarray(r).reshape(4, nq))
            rec["duty"].append(cmd.duty)
            rec["status"].append(cmd.status)
            rec["ticks"].append(cmd.profile_ticks)
            rec["link_status"] |= cmd.link_status
            return np.array(cmd.duty, float), int(cmd.status)

        t0 = time.perf_counter()
        log = sim.run(sc, controller, plant, step=step)
        wall = time.perf_counter() - t0
        stop = ses.stop()
    except LinkError as e:
        raise UserError(f"pil: {e}") from None
    finally:
        b.close()

    def host_run(s):
        """The same loop with a host build (the block applied at the same sample)."""
        step = None if block is None else host_step(s.ctrl_lib.controller(), CONTROLLERS[controller], block, k_block)
        return s.run(sc, controller, plant, step=step)

    sil = host_run(sim)
    m_pil = _axes(indexes(log, si, sc.dither_window))
    m_sil = _axes(indexes(sil, si, sc.dither_window))
    diff, ok_metrics = compare_metrics(m_pil, m_sil)
    n = min(len(log.duty), len(sil.duty))
    dd = np.max(np.abs(log.duty[:n] - sil.duty[:n]), axis=1) if n else np.array([np.nan])
    duty_diff = float(dd.max())
    window = log.t[:n] < log.t[0] + DUTY_WINDOW_S
    duty_diff_window = float(dd[window].max())
    apart = np.nonzero(dd > DUTY_TOL)[0]
    lockstep_s = float(log.t[apart[0]] - log.t[0]) if len(apart) else float(log.t[n - 1] - log.t[0])
    # the same loop's sensitivity to rounding: the host double build against the host float build
    dbl = host_run(Simulator(gen, build_dir, "double"))
    m_dbl = _axes(indexes(dbl, si, sc.dither_window))
    ref_diff, _ = compare_metrics(m_dbl, m_sil)
    m = min(len(dbl.duty), len(sil.duty))
    ticks = np.array(rec["ticks"], float)
    insn = ticks * hello.instructions_per_tick
    samples = len(rec["duty"])
    link_errors = ses.link_errors + int(stop["frame_errors"])
    status_diff = int(np.sum(log.status[:n] != sil.status[:n]))
    result = {
        "board": board if not port else f"serial:{port}",
        "firmware": str(elf) if elf else None,
        "scenario": scen_name,
        "controller": controller,
        "description": sc.description,
        "metrics": m_pil,
        "sil_metrics": m_sil,
        "metric_diff": diff,
        "max_duty_diff": duty_diff,
        "max_duty_diff_window": duty_diff_window,
        "duty_lockstep_s": lockstep_s,
        "rounding_reference": {
            "what": "host double build against host float build, same loop",
            "max_duty_diff": float(np.max(np.abs(dbl.duty[:m] - sil.duty[:m]))),
            "metric_diff": ref_diff,
        },
        "tolerance": {
            "duty": DUTY_TOL,
            "duty_window_s": DUTY_WINDOW_S,
            "metric_deg": METRIC_TOL_DEG,
            "metric_rel": METRIC_TOL_REL,
        },
        "within_tolerance": bool(ok_metrics and duty_diff_window <= DUTY_TOL and not log.aborted),
        "status_samples_differing": status_diff,
        "instructions_per_step": {
            "typical": float(np.median(insn)),
            "worst": float(insn.max()),
            "min": float(insn.min()),
            "ticks_typical": float(np.median(ticks)),
            "instructions_per_tick": hello.instructions_per_tick,
        },
        "samples": samples,
        "scored_samples": len(log.t),
        "link_errors": link_errors,
        "link_events": ses.events[:20],
        "link_status_seen": rec["link_status"],
        "params": rec["params"],
        "reference": "board program" if program is not None else "host, in every SENSORS frame",
        "board_info": dataclasses.asdict(hello),
        "stack_bytes": int(stop["stack_bytes"]),
        "wall_s": round(wall, 3),
        "ms_per_sample": round(1e3 * wall / max(samples, 1), 3),
    }
    if elf is not None:
        result["image"] = image_sizes(elf)
    _summary(result, progress)
    if json_path:
        write_atomic(json_path, json.dumps(result, indent=1) + "\n")
        progress(f"  wrote {json_path}")
    return result


def si_sha(gen: Path) -> str:
    return Manifest.load(gen).config_sha256


def _summary(r: dict, say) -> None:
    say(
        f"{r['scenario']} / {r['controller']} on {r['board']}: {r['samples']} samples over the link in "
        f"{r['wall_s']:.1f} s ({r['ms_per_sample']:.2f} ms a sample), {r['link_errors']} link errors"
    )
    for ax in r["metrics"]:
        a, s = r["metrics"][ax], r["sil_metrics"][ax]
        say(
            f"  {ax:5s}  L2[e] {a['L2_deg']:.4f} (SIL {s['L2_deg']:.4f})   e_M {a['eM_deg']:.4f} ({s['eM_deg']:.4f})"
            f"   e_F {a['eF_deg']:.4f} ({s['eF_deg']:.4f}) deg"
        )
    if r.get("params"):
        pb = r["params"]
        say(
            f"  parameter block ({pb['bytes']} B, {pb['source']}) sent before sample {pb['sample']} ({pb['at_s']:g} s):"
            f" {'applied' if pb['result'] == 0 else 'REJECTED'} on the board and on the host builds"
        )
    ips = r["instructions_per_step"]
    say(
        f"  max |duty - SIL float| {r['max_duty_diff_window']:.2e} over the first {r['tolerance']['duty_window_s']:g} s"
        f" (tolerance {r['tolerance']['duty']:g}), within it for {r['duty_lockstep_s']:.2f} s, "
        f"{r['max_duty_diff']:.2e} over the run (host double against float: "
        f"{r['rounding_reference']['max_duty_diff']:.2e});"
        f" instructions per step typical {ips['typical']:.0f}, worst {ips['worst']:.0f}; stack {r['stack_bytes']} B"
    )
    bi = r["board_info"]
    say("  board: " + P.reset_summary(bi["reset_cause"], bi["reset_flags"], bi["watchdog_ms"], bi["timeout_ms"]))
    if "image" in r:
        say(f"  image: flash {r['image']['flash_bytes']} B, static RAM {r['image']['ram_bytes']} B")
    say("  within tolerance" if r["within_tolerance"] else "  OUTSIDE the tolerance")
