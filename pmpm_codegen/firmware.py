"""``pmpm-codegen firmware``: the generated controller on a Cortex-M4F, run under QEMU, measured.

1. Build the host double library (the comparison) and cross-build the generated project with
   cmake/arm-none-eabi-cortex-m4f.cmake: libpmpm_controller.a (float) and pmpm_fw_qemu.elf (firmware
   main + startup + the replaying HAL of QEMU's mps2-an386).
2. Record the input sequence on the host (`record_replay`): samples that force the costly path
   (every inlet valve active and unchoked); the host double controller in closed loop on the nominal
   plant (the reference's plant_rhs, RK4 at Ts/10, the command one sample late) with the firmware's
   own reference program (render.reference_program) and a sensor fault (NaN, Inf, out of range:
   rejected samples); random valid readings (stress). Only the sensor readings (theta, p) and the
   sample index are stored: the firmware's C trajectory generator supplies the reference at t = k Ts.
3. Replay it under ``qemu-system-arm -M mps2-an386 -icount shift=0``; the firmware prints the six
   duties (as float bits) and the status of every sample, and SysTick counts around pmpm_ctrl_step.
4. Run the host double build on the same inputs and compare (`DUTY_TOL`).
5. Measure: flash and static RAM (arm-none-eabi-size, and per component from the link map), the
   worst-case stack (-fstack-usage frames over the call graph of the linked image, and the measured
   high-water mark of a painted stack), instructions per control step (QEMU instruction counting,
   calibrated; cross-checked by summing executed translation blocks), and the soft-double and
   double-libm symbols of the objects and the image (there should be none).
"""

from __future__ import annotations

import json
import re
import shutil
import struct
import subprocess
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import resources
from .errors import UserError

#: the tools the command needs, and the Debian packages that provide them
TOOLS = {
    "arm-none-eabi-gcc": "gcc-arm-none-eabi",
    "arm-none-eabi-size": "binutils-arm-none-eabi",
    "arm-none-eabi-nm": "binutils-arm-none-eabi",
    "arm-none-eabi-objdump": "binutils-arm-none-eabi",
    "qemu-system-arm": "qemu-system-arm",
}
INSTALL = ("apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi && "
           "apt-get install --no-install-recommends qemu-system-arm")

#: float target against the host double build, absolute, in duty (a duty is in [0, 1]); see README
DUTY_TOL = 1e-3
#: the budget of the issue
BUDGET = {"flash_bytes": 32 * 1024, "ram_total_bytes": 4 * 1024, "instructions_worst": 5000}

QEMU_MACHINE = ["-M", "mps2-an386", "-cpu", "cortex-m4", "-nographic", "-monitor", "none", "-serial", "none"]
RECORD_FMT = "<I6f"  # k, theta[3], p[3]
RECORD_BYTES = struct.calcsize(RECORD_FMT)

SOFT_DOUBLE = re.compile(r"^(__aeabi_(d[a-z0-9]+|f2d|i2d|ui2d|l2d|ul2d)|__\w+df[23]|__extendsfdf2|__truncdfsf2|__fix\w*df\w*|__float\w*df)$")
DOUBLE_LIBM = frozenset(
    "sin cos tan asin acos atan atan2 sinh cosh tanh asinh acosh atanh exp exp2 expm1 log log2 log10 log1p "
    "sqrt cbrt hypot pow fabs floor ceil trunc round lround rint lrint nearbyint fmod remainder fmin fmax "
    "fdim fma erf erfc tgamma lgamma frexp ldexp scalbn modf copysign nan".split()
)

SEGMENTS = ("forced", "closed_loop", "rejected", "stress")
#: status bits that must agree exactly with the host double build (rejections, numeric guard, observer
#: restart); the others compare a computed value with a limit and may flip where the value sits on
#: the limit to float precision (an estimate on its projection bound, a duty at 1)
STATUS_EXACT = 0x001 | 0x002 | 0x004 | 0x020 | 0x040


def _user_error(msg: str):

    return UserError(msg)


def missing_tools() -> list[str]:
    missing = [t for t in TOOLS if shutil.which(t) is None]
    if not missing:
        probe = subprocess.run(["arm-none-eabi-gcc", "-print-file-name=libc.a"], capture_output=True, text=True)
        if not Path(probe.stdout.strip()).is_absolute():
            missing.append("newlib (libnewlib-arm-none-eabi)")
    return missing


def require_tools() -> None:
    missing = missing_tools()
    if missing:
        raise _user_error(f"firmware: {', '.join(missing)} not found; install the Cortex-M toolchain and QEMU: {INSTALL}")


# --- the reference program (mirror of pmpm_traj_eval) ------------------------------------------------


def program_reference(prog: dict, t: float) -> np.ndarray:
    """(4, n_q): the reference of the firmware's program at t, as pmpm_traj_eval computes it."""
    from .sim.trajectory import faded_multisine, sinusoid, smooth_step

    start = np.asarray(prog["start"], float)
    if prog["kind"] == "smooth_step":
        return smooth_step(t, start, prog["goal"], prog["rise_time"], prog["t0"])
    r = np.zeros((4, start.size))
    if prog["kind"] == "sinusoid":
        r = sinusoid(t, prog["amplitude"], prog["period"], prog["phase"])
    elif prog["kind"] == "multisine":
        r = faded_multisine(t, prog["sine_amplitude"], prog["period"], prog["harmonic"], prog["sine_phase"], prog["fade"])
    r[0] = r[0] + start
    return r


# --- the replay --------------------------------------------------------------------------------------


@dataclass
class Replay:
    theta: np.ndarray  # (n, 3) float32, rad
    p: np.ndarray  # (n, 3) float32, Pa gauge
    segment: list[str]  # per sample, one of SEGMENTS
    notes: dict = field(default_factory=dict)

    @property
    def n(self) -> int:
        return len(self.segment)

    def write(self, path: Path) -> None:
        with open(path, "wb") as f:
            f.write(b"PMPMRPL1" + struct.pack("<II", self.n, RECORD_BYTES))
            for k in range(self.n):
                f.write(struct.pack(RECORD_FMT, k, *self.theta[k].tolist(), *self.p[k].tolist()))

    def head(self, n: int) -> "Replay":
        return Replay(self.theta[:n], self.p[:n], self.segment[:n], dict(self.notes))


def critical_ratio(si: dict) -> float:
    from .model.actuator import flow_constants

    return flow_constants(si["air"]["kappa"], si["air"]["gas_constant"])["P_cr"]


def record_replay(lib, si: dict, n_closed: int = 600, n_forced: int = 30, fault_at: int = 300, n_stress: int = 150,
                  seed: int = 7) -> Replay:
    """The input sequence the firmware replays (see the module docstring, step 2).

    forced (samples 0 .. n_forced - 1, before the reference step starts): the platform held at home
    with every pressure between the unchoked limit of the inlet (p_abs > P_cr p_supply_abs) and the
    resting pressure, a sweep of that band: the law commands air into every muscle through unchoked
    inlets, the costly path of the flow function. closed_loop: then n_closed samples of the host
    double controller in closed loop on the nominal plant (the reference's plant_rhs, RK4 at Ts/10,
    the command one sample late) from rest, with the firmware's reference program. rejected: from
    sample fault_at of the closed loop, reset_after + 2 samples of impossible readings (NaN, Inf, out
    of range), during which the valves stay shut and the plant runs on; the observer then restarts.
    stress: last, n_stress random valid readings (posture over the workspace, pressures over
    [0, supply]), a jump every sample: the data-dependent paths of the law (clamps, projection,
    saturation) for the worst-case count.
    """
    from .export.render import reference_program
    from .reference import Reference, plant_rk4

    ref = Reference(si)
    prog = reference_program(si)
    Ts = si["control"]["sample_time"]
    if (n_forced + 1) * Ts > prog["t0"]:
        raise ValueError("the forced samples must end before the reference step starts")
    ctrl = lib.controller()
    p0 = np.array(si["design"]["operating_point"]["pressure_gauge"], float)
    ps = si["air"]["supply_pressure"]
    pa = si["air"]["atmospheric_pressure"]
    p_unchoked = critical_ratio(si) * (ps + pa) - pa
    p_rest = float(np.min(p0))
    theta, p, seg = [], [], []

    def sample(th_k, p_k, segment, k):
        r = program_reference(prog, k * Ts)
        duty, _ = ctrl.step(th_k.astype(float), p_k.astype(float), *r)
        theta.append(th_k)
        p.append(p_k)
        seg.append(segment)
        return duty

    for i in range(n_forced):
        s = 0.1 + 0.8 * i / max(n_forced - 1, 1)  # sweeps the band between the unchoked limit and rest
        base = p_unchoked + s * (p_rest - p_unchoked)
        sample(np.zeros(3, np.float32), np.array([base, base * 0.998, base * 1.002], np.float32), "forced", i)
    nan, inf = np.float32("nan"), np.float32("inf")
    angle_out = np.float32(si["derived"]["angle_reject"] * 1.5)
    p_out = np.float32(si["limits"]["pressure_reject"][1] * 1.2)
    faults = [("theta", 0, nan), ("p", 1, inf), ("p", 2, nan), ("theta", 1, angle_out), ("p", 0, p_out), ("theta", 2, -inf)]
    n_rej = int(si["observer"]["reset_after"]) + 2
    x = np.concatenate([np.zeros(6), p0])
    u = np.zeros(6)
    for j in range(n_closed):
        k = n_forced + j
        th_k = x[0:3].astype(np.float32)
        p_k = x[6:9].astype(np.float32)
        if fault_at <= j < fault_at + n_rej:
            what, i, v = faults[(j - fault_at) % len(faults)]
            (th_k if what == "theta" else p_k)[i] = v
            duty = sample(th_k, p_k, "rejected", k)
        else:
            duty = sample(th_k, p_k, "closed_loop", k)
        for _ in range(10):  # the command of sample k acts from k + 1
            x = plant_rk4(ref, x, u, Ts / 10)
        u = duty
    rng = np.random.default_rng(seed)
    ws = np.asarray(si["derived"]["workspace"], float)
    for j in range(n_stress):
        th_k = rng.uniform(ws[:, 0], ws[:, 1]).astype(np.float32)
        p_k = rng.uniform(0.0, ps, 3).astype(np.float32)
        sample(th_k, p_k, "stress", n_forced + n_closed + j)
    notes = {"p_unchoked_gauge": p_unchoked, "p_rest_gauge": p_rest, "critical_ratio": critical_ratio(si),
             "reference": "the firmware's program (render.reference_program) at t = k Ts; the replay stores theta and p only"}
    return Replay(np.array(theta, np.float32), np.array(p, np.float32), seg, notes)


def host_commands(lib, si: dict, replay: Replay) -> tuple[np.ndarray, np.ndarray]:
    """The host build of ``lib`` on the replayed inputs with the same reference: duties (n, 6), status (n,)."""
    from .export.render import reference_program

    prog = reference_program(si)
    Ts = si["control"]["sample_time"]
    ctrl = lib.controller()
    duty = np.zeros((replay.n, 6))
    status = np.zeros(replay.n, dtype=np.int64)
    for k in range(replay.n):
        r = program_reference(prog, k * Ts)
        duty[k], status[k] = ctrl.step(replay.theta[k].astype(float), replay.p[k].astype(float), *r)
    return duty, status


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

    def rig_log(self, sample_time: float) -> dict:
        """The telemetry as rig-log columns (pmpm_codegen/ident/logs.py, FORMATS["rig"])."""
        return {"t": self.k * sample_time, "sample": self.k, "roll": self.sensed[:, 0], "pitch": self.sensed[:, 1],
                **{f"p{i + 1}": self.sensed[:, 3 + i] for i in range(3)},
                **{f"u_in{i + 1}": self.duty[:, i] for i in range(3)},
                **{f"u_out{i + 1}": self.duty[:, 3 + i] for i in range(3)}, "status": self.status}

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
    cmd += ["-chardev", f"file,id=pmpm_console,path={out_path}",
            "-semihosting-config", f"enable=on,target=native,chardev=pmpm_console,arg=pmpm_fw,arg={replay_path}",
            "-kernel", str(elf)]
    return cmd


def run_qemu(elf: Path, replay_path: Path, icount: bool = True, extra: list[str] | None = None, timeout: float = 300) -> QemuRun:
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
    return QemuRun(cal, np.array(ks), np.array(sts), np.array(duties, float), np.array(ticks), stack, out,
                   np.array(sensed, float).reshape(-1, 6))


def trace_instructions(elf: Path, replay_path: Path, log_path: Path, timeout: float = 300) -> tuple[list[int], list[dict]]:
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


# --- the image: sizes, symbols, stack ----------------------------------------------------------------


def _tool(*args: str) -> str:
    proc = subprocess.run(list(args), capture_output=True, text=True)
    if proc.returncode != 0:
        raise _user_error(f"firmware: {' '.join(args[:2])} failed: {proc.stderr.strip()[:300]}")
    return proc.stdout


def image_sizes(elf: Path) -> dict:
    """arm-none-eabi-size (Berkeley): flash = text + data (the .data image is stored in flash), RAM = data + bss."""
    line = _tool("arm-none-eabi-size", "-B", str(elf)).strip().splitlines()[-1].split()
    text, data, bss = int(line[0]), int(line[1]), int(line[2])
    return {"text": text, "data": data, "bss": bss, "flash_bytes": text + data, "ram_bytes": data + bss}


_MAP_LINE = re.compile(r"^\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S.*)$")


def map_breakdown(map_path: Path) -> dict:
    """Flash and RAM bytes per component, from the input sections of the link map."""
    comp_flash: dict[str, int] = {}
    comp_ram: dict[str, int] = {}
    lines = map_path.read_text(errors="replace").splitlines()
    try:
        start = next(i for i, ln in enumerate(lines) if ln.startswith("Linker script and memory map"))
    except StopIteration:
        return {}
    pending = None
    for ln in lines[start:]:
        if ln.startswith(" .") or ln.startswith(" COMMON"):
            parts = ln.split()
            pending = parts[0]
            if len(parts) >= 4:
                ln = "                " + " ".join(parts[1:])
            else:
                continue
        m = _MAP_LINE.match(ln)
        if not m or pending is None:
            continue
        addr, size, origin = int(m.group(1), 16), int(m.group(2), 16), m.group(3).strip()
        sec = pending
        pending = None
        if size == 0 or addr == 0 and not sec.startswith(".isr_vector"):
            continue
        comp = _component(origin)
        if sec.startswith((".text", ".rodata", ".isr_vector", ".ARM")):
            comp_flash[comp] = comp_flash.get(comp, 0) + size
        elif sec.startswith(".data"):
            comp_flash[comp] = comp_flash.get(comp, 0) + size
            comp_ram[comp] = comp_ram.get(comp, 0) + size
        elif sec.startswith((".bss", "COMMON")):
            comp_ram[comp] = comp_ram.get(comp, 0) + size
    return {"flash": dict(sorted(comp_flash.items())), "ram": dict(sorted(comp_ram.items()))}


def _component(origin: str) -> str:
    if "libpmpm_controller.a" in origin:
        return "controller+model (libpmpm_controller.a)"
    for lib, name in (("libm.a", "libm"), ("libc", "libc"), ("libgcc.a", "libgcc")):
        if lib in origin:
            return name
    for obj, name in (("hal_qemu_replay", "HAL (QEMU replay)"), ("startup_cm4", "startup"), ("main.c", "main")):
        if obj in origin:
            return name
    return "other"


def symbol_check(build_dir: Path, elf: Path) -> dict:
    """Soft-double and double-libm symbols: undefined in the objects, and defined in the image."""
    objs = [str(p) for p in sorted(build_dir.glob("CMakeFiles/*/**/*.obj"))]

    def bad(name: str) -> bool:
        return bool(SOFT_DOUBLE.match(name)) or name in DOUBLE_LIBM

    undefined = set()
    for ln in _tool("arm-none-eabi-nm", "-u", *objs).splitlines():
        w = ln.split()
        if len(w) == 2 and w[0] == "U" and bad(w[1]):
            undefined.add(w[1])
    linked = set()
    for ln in _tool("arm-none-eabi-nm", str(elf)).splitlines():
        w = ln.split()
        if len(w) == 3 and bad(w[2]):
            linked.add(w[2])
    float_libm = {name + "f" for name in DOUBLE_LIBM}
    libm = sorted({w.split()[-1] for w in _tool("arm-none-eabi-nm", "-u", *objs).splitlines()
                   if w.split() and w.split()[-1] in float_libm})
    return {"undefined_in_objects": sorted(undefined), "linked_in_image": sorted(linked), "float_libm_used": libm}


_FUNC = re.compile(r"^([0-9a-f]+) <([^>]+)>:$")
_INSN = re.compile(r"^\s+([0-9a-f]+):\s+(\S+)\s*(.*)$")


def _reglist_bytes(regs: str) -> int:
    n = 0
    for part in regs.strip("{} ").split(","):
        part = part.strip()
        if not part:
            continue
        size = 8 if part.startswith("d") else 4
        if "-" in part:
            a, b = part.split("-")
            n += (int(b[1:]) - int(a[1:]) + 1) * size
        else:
            n += size
    return n


def stack_analysis(build_dir: Path, elf: Path) -> dict:
    """Worst-case stack depth over the call graph of the linked image.

    Frames: the -fstack-usage figure (*.su) for the project's functions, else the prologue of the
    disassembly (push, vpush, sub sp) for library functions. Edges: direct bl and tail-call b to a
    function's entry. An indirect call, recursion or a dynamic frame would make the result a lower
    bound: they are listed under "unresolved" ("complete" is then false).
    """
    su: dict[str, tuple[int, str]] = {}
    for path in build_dir.glob("CMakeFiles/**/*.su"):
        for ln in path.read_text().splitlines():
            parts = ln.split("\t")
            if len(parts) == 3:
                name = parts[0].rsplit(":", 1)[-1]
                size, kind = int(parts[1]), parts[2]
                if name not in su or su[name][0] < size:
                    su[name] = (size, kind)
    funcs: dict[str, dict] = {}
    starts: dict[int, str] = {}
    cur = None
    insns = []
    for ln in _tool("arm-none-eabi-objdump", "-d", "--no-show-raw-insn", str(elf)).splitlines():
        m = _FUNC.match(ln)
        if m:
            cur = {"calls": set(), "prologue": 0, "n": 0, "indirect": False}
            funcs[m.group(2)] = cur
            starts[int(m.group(1), 16)] = m.group(2)
            continue
        m = _INSN.match(ln)
        if m and cur is not None:
            insns.append((cur, m.group(2), m.group(3).split(";")[0].split("@")[0].strip()))
    conds = ("eq", "ne", "cs", "cc", "hs", "lo", "mi", "pl", "vs", "vc", "hi", "ls", "ge", "lt", "gt", "le", "al")
    for cur, op, args in insns:
        cur["n"] += 1
        base = op.split(".")[0]
        if cur["n"] <= 24:  # the prologue
            if base in ("push", "vpush") or (base == "stmdb" and args.startswith("sp!")):
                cur["prologue"] += _reglist_bytes(args[args.index("{"):] if "{" in args else "")
            elif base in ("sub", "subw") and args.replace(" ", "").startswith(("sp,#", "sp,sp,#")):
                cur["prologue"] += int(args.split("#")[-1], 0)
        target = None
        t = re.match(r"^([0-9a-f]+)(\s|$)", args)
        if t:
            target = int(t.group(1), 16)
        if base in ("bl", "blx"):
            if target is None:
                cur["indirect"] = True
            elif target in starts:
                cur["calls"].add(starts[target])
        elif base == "b" or (base.startswith("b") and base[1:] in conds) or base in ("cbz", "cbnz"):
            if target is not None and target in starts:
                cur["calls"].add(starts[target])  # a tail call
        elif base == "bx" and args != "lr":
            cur["indirect"] = True
        elif base == "mov" and args.replace(" ", "").startswith("pc,"):
            cur["indirect"] = True
    frames = {}
    for name, f in funcs.items():
        f["calls"].discard(name)  # pmpm_powf of a negative x calls itself once, for |x|
        frames[name] = su[name][0] if name in su else f["prologue"]
    memo: dict[str, tuple[int, list[str], set]] = {}

    def worst(name: str, path: tuple) -> tuple[int, list[str], set]:
        if name in memo:
            return memo[name]
        if name in path:
            return 0, [], {f"recursion through {name}"}
        f = funcs.get(name)
        if f is None:
            return 0, [], {f"{name}: not in the image"}
        best, chain = 0, []
        notes = set()
        if f["indirect"]:
            notes.add(f"{name}: indirect call")
        if name in su and su[name][1] != "static":
            notes.add(f"{name}: {su[name][1]} frame")
        for c in sorted(f["calls"]):
            d, ch, n = worst(c, path + (name,))
            notes |= n
            if d > best:
                best, chain = d, ch
        out = (frames[name] + best, [name] + chain, notes)
        memo[name] = out
        return out

    roots = {}
    for root in ("Reset_Handler", "pmpm_ctrl_step"):
        d, chain, notes = worst(root, ())
        roots[root] = {"bytes": d, "chain": [f"{c} ({frames.get(c, 0)})" for c in chain],
                       "complete": not notes, "unresolved": sorted(notes)}
    return roots


# --- the command -------------------------------------------------------------------------------------


def cross_build(gen: Path, build_dir: Path, progress=print, build_type: str = "Release") -> Path:
    from .build import _run

    tc = resources.path("cmake") / "arm-none-eabi-cortex-m4f.cmake"
    cmd = ["cmake", "-S", str(gen), "-B", str(build_dir), f"-DPMPM_CMAKE_DIR={resources.path('cmake')}"]
    if not (build_dir / "CMakeCache.txt").exists():
        cmd += [f"-DCMAKE_TOOLCHAIN_FILE={tc}", f"-DCMAKE_BUILD_TYPE={build_type}", "-DPMPM_USE_FLOAT=1"]
        if shutil.which("ninja"):
            cmd += ["-G", "Ninja"]
    progress(f"configure (Cortex-M4F): {' '.join(cmd)}")
    _run(cmd, "cmake configure (firmware)")
    _run(["cmake", "--build", str(build_dir), "--parallel", "2"], "firmware build")
    elf = build_dir / "pmpm_fw_qemu.elf"
    if not elf.exists():
        raise _user_error(f"firmware: {elf} was not built")
    return elf


def _stats(x: np.ndarray) -> dict:
    if x.size == 0:
        return {}
    return {"n": int(x.size), "min": round(float(np.min(x))), "median": round(float(np.median(x))),
            "max": round(float(np.max(x)))}


def run_firmware(gen: Path, build_dir: Path, host_build_dir: Path | None = None, json_path=None, progress=print,
                 n_closed: int = 600, n_forced: int = 30, trace_samples: int = 40) -> dict:
    """Build, replay under QEMU, compare with the host double build, measure. Returns the report."""
    from .bindings import Library
    from .build import build as host_build

    require_tools()
    gen, build_dir = Path(gen), Path(build_dir)
    host_build_dir = Path(host_build_dir) if host_build_dir else build_dir / "host"
    if not (gen / "firmware" / "main.c").exists():
        raise _user_error(f"{gen}/firmware/main.c not found: run `pmpm-codegen generate --out {gen}` first")
    host_build(gen, host_build_dir, run_tests=False, progress=progress)
    build_dir.mkdir(parents=True, exist_ok=True)
    elf = cross_build(gen, build_dir, progress)
    lib = Library.open(gen, host_build_dir, "double")
    si = lib.manifest["config"]

    progress(f"record: {n_forced} forced samples, {n_closed} closed-loop samples (with a sensor fault), random readings "
             "(host double build)")
    replay = record_replay(lib, si, n_closed=n_closed, n_forced=n_forced)
    replay_path = build_dir / "replay.bin"
    replay.write(replay_path)
    progress(f"run: {' '.join(qemu_command(elf, replay_path, Path(str(replay_path) + '.out')))}")
    run = run_qemu(elf, replay_path)
    if run.k.size != replay.n or not np.array_equal(run.k, np.arange(replay.n)):
        raise _user_error(f"firmware: the board reported {run.k.size} samples of {replay.n}")

    # the board's telemetry is a rig log (pmpm_codegen/ident/logs.py): what `identify --rig` reads from a real board
    from .ident import logs as ident_logs

    telemetry = ident_logs.write(build_dir / "telemetry.csv", "rig", run.rig_log(si["control"]["sample_time"]),
                                 ["pmpm-codegen firmware: the emulated board's telemetry (pmpm_hal_report) of the replay"])
    host_duty, host_status = host_commands(lib, si, replay)
    seg = np.array(replay.segment)
    diff = np.max(np.abs(run.duty - host_duty), axis=1)
    exact_mismatch = [int(k) for k in np.nonzero((run.status ^ host_status) & STATUS_EXACT)[0]]
    flips = {}
    for bit, name in ((0x008, "PRESSURE_CLAMPED"), (0x010, "REFERENCE_CLAMPED"), (0x080, "DUTY_SATURATED"),
                      (0x100, "PARAM_AT_BOUND")):
        ks = np.nonzero((run.status ^ host_status) & bit)[0]
        if ks.size:
            flips[name] = [int(k) for k in ks]
    rejected = seg == "rejected"
    rejected_ok = bool(np.all(run.duty[rejected] == 0.0)) and bool(np.all((run.status[rejected] & 0x7) != 0))
    # the forced samples: every inlet active and unchoked in the host double run
    pa, ps = si["air"]["atmospheric_pressure"], si["air"]["supply_pressure"]
    unchoked = (replay.p.astype(float) + pa) / (ps + pa) > critical_ratio(si)
    forced = seg == "forced"
    costly = forced & np.all(host_duty[:, :3] > 0, axis=1) & np.all(unchoked, axis=1)

    insns = run.instructions()
    ran_law = (run.status & 0x7) == 0
    closed = (seg == "closed_loop") & ran_law
    typical = float(np.median(insns[closed]))
    worst_k = int(np.argmax(np.where(ran_law, insns, -1)))
    worst = float(insns[worst_k])

    # the exact count on a short replay: the forced samples and the start of the closed loop
    short = replay.head(min(trace_samples, replay.n))
    short_path = build_dir / "replay_short.bin"
    short.write(short_path)
    short_run = run_qemu(elf, short_path)
    log = build_dir / "qemu_trace.log"
    try:
        exact, split = trace_instructions(elf, short_path, log)
    finally:
        if log.exists():
            log.unlink()
    icount_short = short_run.instructions()
    agree = [abs(a - b) for a, b in zip(exact, icount_short)]
    worst_split = dict(sorted(split[int(np.argmax(exact))].items(), key=lambda kv: -kv[1])) if exact else {}

    sizes = image_sizes(elf)
    breakdown = map_breakdown(build_dir / "pmpm_fw_qemu.map")
    symbols = symbol_check(build_dir, elf)
    stack = stack_analysis(build_dir, elf)
    stack_bytes = stack["Reset_Handler"]["bytes"]
    report = {
        "target": "Cortex-M4F (-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard), QEMU mps2-an386",
        "elf": str(elf),
        "telemetry_log": str(telemetry),
        "replay": {"file": str(replay_path), "samples": replay.n,
                   "segments": {s: int(np.sum(seg == s)) for s in SEGMENTS},
                   "forced_all_inlets_active_unchoked": int(np.sum(costly)), **replay.notes},
        "flash_bytes": sizes["flash_bytes"],
        "ram_bytes": sizes["ram_bytes"],
        "stack_bytes": stack_bytes,
        "ram_total_bytes": sizes["ram_bytes"] + stack_bytes,
        "size": {**sizes, "per_component": breakdown},
        "stack": {"method": "-fstack-usage frames (library functions: prologue of the disassembly) summed along the "
                            "deepest path of the call graph of the linked image; measured: high-water mark of the "
                            "stack painted at reset", "static": stack, "measured_high_water_bytes": run.stack_used},
        "instructions_per_step": {
            "typical": round(typical), "worst": round(worst), "worst_sample": worst_k,
            "worst_segment": replay.segment[worst_k],
            "worst_upper_bound": round(worst + run.instructions_per_tick),
            "closed_loop": _stats(insns[closed]), "forced": _stats(insns[forced & ran_law]),
            "forced_costly_path": _stats(insns[costly]), "stress": _stats(insns[(seg == "stress") & ran_law]),
            "rejected": _stats(insns[rejected]),
            "method": "QEMU -icount shift=0 (one instruction per virtual ns); SysTick on the 25 MHz processor clock read "
                      "before and after pmpm_ctrl_step; ticks converted with a calibration loop of known length, "
                      "(the count includes the ~10 instructions of the two profile calls)",
            "instructions_per_tick": run.instructions_per_tick, "resolution": run.instructions_per_tick,
            "cross_check": {"method": "sum of executed translation blocks (QEMU -d in_asm,exec,nochain) between the "
                                      "profile calls, on the first samples of the replay (forced, then closed loop)",
                            "exact": exact, "icount": [round(x) for x in icount_short],
                            "max_abs_difference": round(max(agree)) if agree else None,
                            "split_of_the_costliest_traced": worst_split},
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
    report["budget_met"] = {
        "flash": report["flash_bytes"] < BUDGET["flash_bytes"],
        "ram_total": report["ram_total_bytes"] < BUDGET["ram_total_bytes"],
        "instructions_worst": report["instructions_per_step"]["worst_upper_bound"] <= BUDGET["instructions_worst"],
    }
    report["ok"] = (report["max_abs_diff"] <= DUTY_TOL and not exact_mismatch and rejected_ok
                    and not report["soft_double_symbols"])
    if json_path:
        Path(json_path).write_text(json.dumps(report, indent=1, sort_keys=True) + "\n")
    _summary(report, progress)
    return report


def _summary(r: dict, say) -> None:
    ips = r["instructions_per_step"]
    b = r["budget_met"]
    c = r["comparison"]

    def mark(ok):
        return "ok" if ok else "OVER BUDGET"

    say(f"firmware: {r['elf']}")
    say(f"  flash {r['flash_bytes']} B (< {BUDGET['flash_bytes']}: {mark(b['flash'])}), static RAM {r['ram_bytes']} B, "
        f"stack {r['stack_bytes']} B worst case (measured {r['stack']['measured_high_water_bytes']} B), "
        f"RAM + stack {r['ram_total_bytes']} B (< {BUDGET['ram_total_bytes']}: {mark(b['ram_total'])})")
    per = r["size"]["per_component"].get("flash", {})
    if per:
        say("  flash by component: " + ", ".join(f"{k} {v}" for k, v in sorted(per.items(), key=lambda kv: -kv[1])))
    say(f"  instructions per pmpm_ctrl_step: typical {ips['typical']}, worst {ips['worst']} (sample {ips['worst_sample']}, "
        f"{ips['worst_segment']}; at most {ips['worst_upper_bound']} <= {BUDGET['instructions_worst']}: "
        f"{mark(b['instructions_worst'])}); QEMU icount + SysTick, one tick = {ips['resolution']:.0f}; "
        f"exact block-trace counts within {ips['cross_check']['max_abs_difference']}")
    say(f"  soft-double / double-libm symbols: {', '.join(r['soft_double_symbols']) or 'none'}")
    flips = sum(len(v) for v in c["status_limit_bit_flips"].values())
    say(f"  against the host double build: max |duty diff| {r['max_abs_diff']:.3g} (tolerance {DUTY_TOL:g}), "
        f"status mismatches {len(c['status_mismatches'])} (+ {flips} limit-bit flips), {r['replay']['samples']} samples "
        f"({', '.join(f'{k} {v}' for k, v in r['replay']['segments'].items())})")
    say(f"  {'ok' if r['ok'] else 'FAILED'}")
