"""QEMU: the emulated board's run (instruction counting with -icount and SysTick) and the block-trace
cross-check; the telemetry it prints, parsed."""

from __future__ import annotations

import dataclasses
import re
import struct
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..link.board import QEMU_BOARD_TIMEOUT_MS, Board
from ..link.transport import LinkError, Session
from .tools import QEMU_MACHINE, _user_error

# --- QEMU -------------------------------------------------------------------------------------------


@dataclass
class QemuRun:
    cal: tuple[int, int, int]  # ticks of an empty profile, of the loop, instructions of the loop
    k: np.ndarray
    status: np.ndarray
    duty: np.ndarray  # (n, 6) float32 values as float64
    ticks: np.ndarray
    stack_used: int
    stdout: str
    sensed: np.ndarray  # (n, 6): the posture (rad) and pressures (Pa) the controller read, from the telemetry
    board_info: dict | None = None  # the board's HELLO_REPLY (over the link only): reset cause, watchdog, clock

    def rig_log(self, sample_time: float) -> dict:
        """The telemetry as rig-log columns (pmpm_codegen/ident/logs.py, FORMATS["rig"])."""
        return {
            "t": self.k * sample_time,
            "sample": self.k,
            "roll": self.sensed[:, 0],
            "pitch": self.sensed[:, 1],
            **{f"p{i + 1}": self.sensed[:, 3 + i] for i in range(3)},
            **{f"u_in{i + 1}": self.duty[:, i] for i in range(3)},
            **{f"u_out{i + 1}": self.duty[:, 3 + i] for i in range(3)},
            "status": self.status,
        }

    @property
    def instructions_per_tick(self) -> float:
        _, loop, insns = self.cal
        return insns / loop

    def instructions(self) -> np.ndarray:
        """Instructions between the two SysTick reads around pmpm_ctrl_step (the step and the ~10
        instructions of the two profile calls), to one tick."""
        return self.ticks * self.instructions_per_tick


def qemu_command(elf: Path, replay_path: Path, out_path: Path, icount: bool = True) -> list[str]:
    """The emulated board: the semihosting console goes to ``out_path``, the replay file is its argument."""
    cmd = ["qemu-system-arm", *QEMU_MACHINE]
    if icount:
        cmd += ["-icount", "shift=0"]
    cmd += [
        "-chardev",
        f"file,id=pmpm_console,path={out_path}",
        "-semihosting-config",
        f"enable=on,target=native,chardev=pmpm_console,arg=pmpm_fw,arg={replay_path}",
        "-kernel",
        str(elf),
    ]
    return cmd


def run_qemu(
    elf: Path, replay_path: Path, icount: bool = True, extra: list[str] | None = None, timeout: float = 300
) -> QemuRun:
    out_path = Path(str(replay_path) + ".out")
    cmd = qemu_command(elf, replay_path, out_path, icount) + list(extra or [])
    try:
        out_path.unlink()
    except FileNotFoundError:
        pass
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        raise _user_error(f"firmware: QEMU did not finish within {timeout:.0f} s ({' '.join(cmd)})") from None
    out = out_path.read_text(errors="replace") if out_path.exists() else ""
    errors = [ln for ln in out.splitlines() if ln.startswith("E ")]
    if proc.returncode != 0 or errors or "\nEND " not in "\n" + out:
        tail = "\n".join((out + proc.stderr).strip().splitlines()[-10:])
        raise _user_error(f"firmware: the emulated board failed (exit {proc.returncode}):\n{tail}")
    cal, stack = None, None
    ks, sts, duties, ticks, sensed = [], [], [], [], []
    for ln in out.splitlines():
        w = ln.split()
        if not w:
            continue
        if w[0] == "CAL":
            cal = (int(w[1]), int(w[2]), int(w[3]))
        elif w[0] == "S":
            ks.append(int(w[1]))
            sts.append(int(w[2], 16))
            duties.append([struct.unpack("<f", struct.pack("<I", int(h, 16)))[0] for h in w[3:9]])
            ticks.append(int(w[9]))
            sensed.append([struct.unpack("<f", struct.pack("<I", int(h, 16)))[0] for h in w[10:16]])
        elif w[0] == "STACK":
            stack = int(w[1])
    if cal is None or stack is None:
        raise _user_error("firmware: the emulated board printed no calibration or stack line")
    return QemuRun(
        cal,
        np.array(ks),
        np.array(sts),
        np.array(duties, float),
        np.array(ticks),
        stack,
        out,
        np.array(sensed, float).reshape(-1, 6),
    )


def trace_instructions(
    elf: Path, replay_path: Path, log_path: Path, timeout: float = 300
) -> tuple[list[int], list[dict]]:
    """Exact instructions per pmpm_ctrl_step by summing executed translation blocks.

    QEMU ``-d in_asm,exec,nochain`` logs every block it translates (with its instructions) and every
    execution of a block (no chaining, so each one); the instructions of the blocks executed between
    entering pmpm_hal_profile_begin and pmpm_hal_profile_end are summed (the few instructions of the two
    profile calls included). Returns the count per sample and the per-function split.
    """
    run_qemu(elf, replay_path, icount=False, extra=["-d", "in_asm,exec,nochain", "-D", str(log_path)], timeout=timeout)
    sizes: dict[int, int] = {}
    counts: list[int] = []
    split: list[dict] = []
    inside = False
    block_pc, block_n = None, 0
    cur: dict[str, int] = {}
    trace = re.compile(r"Trace \d+: 0x[0-9a-f]+ \[[0-9a-f]+/([0-9a-f]+)/[0-9a-f]+/[0-9a-f]+\] ?(\S*)")
    insn = re.compile(r"0x([0-9a-f]+):")
    with open(log_path, errors="replace") as f:
        for line in f:
            if line.startswith("IN:"):
                block_pc, block_n = -1, 0
                continue
            if block_pc is not None:
                m = insn.match(line)
                if m:
                    if block_pc == -1:
                        block_pc = int(m.group(1), 16)
                    block_n += 1
                    continue
                if block_pc != -1:
                    sizes[block_pc] = block_n
                block_pc = None
            m = trace.match(line)
            if not m:
                continue
            sym = m.group(2)
            if sym == "pmpm_hal_profile_begin":
                inside, cur = True, {}
                continue
            if sym == "pmpm_hal_profile_end" and inside:
                inside = False
                counts.append(sum(cur.values()))
                split.append(cur)
                continue
            if inside:
                cur[sym] = cur.get(sym, 0) + sizes[int(m.group(1), 16)]
    return counts, split


def run_link_replay(elf: Path, replay, si: dict, reference, config_sha: str | None = None) -> QemuRun:
    """The replay over the serial link into the STM32F405 image under QEMU netduinoplus2 (firmware/main_pil.c):
    sample k goes as a SENSORS frame with the replay's readings and ``reference(k)`` (4, n_q) (after a PARAMS
    frame when the replay has a parameter block there, its result ORed into the sample's status), the COMMAND
    brings the duties, the status and the SysTick count of the step; the count is converted with the board's
    calibration loop (HELLO_REPLY), the stack is the high-water mark STOP_REPLY reports."""
    nq = si["derived"]["n_q"]
    try:
        b = Board(elf)
    except LinkError as e:
        raise _user_error(f"firmware: {e}") from None
    try:
        ses = Session(b.transport, nq, timeout=2.0)
        hello = ses.hello(0, QEMU_BOARD_TIMEOUT_MS, config_sha)
        ks, sts, duties, ticks = [], [], [], []
        for k in range(replay.n):
            result = ses.params(replay.params[k])["result"] if k in replay.params else 0
            c = ses.step(k, replay.theta[k], replay.p[k], reference(k))
            ks.append(c.sample)
            sts.append(c.status | result)
            duties.append(c.duty)
            ticks.append(c.profile_ticks)
        stop = ses.stop()
    except LinkError as e:
        raise _user_error(f"firmware: the link to the emulated board failed: {e}") from None
    finally:
        b.close()
    if ses.link_errors:
        raise _user_error(f"firmware: {ses.link_errors} link errors on the replay ({'; '.join(ses.events[:3])})")
    sensed = np.hstack([np.asarray(replay.theta, np.float32), np.asarray(replay.p, np.float32)]).astype(float)
    return QemuRun(
        (0, hello.cal_ticks, hello.cal_instructions),
        np.array(ks),
        np.array(sts),
        np.array(duties, float),
        np.array(ticks),
        int(stop["stack_bytes"]),
        "",
        sensed,
        dataclasses.asdict(hello),
    )
