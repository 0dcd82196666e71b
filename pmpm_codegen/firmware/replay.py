"""The replay: the input sequence recorded on the host (forced, closed loop with a sensor fault, stress), the
firmware's reference program mirrored in Python, and the host double build's commands on it."""

from __future__ import annotations

import struct
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..export.render import reference_program
from ..link import params as PB
from ..model import arc
from ..model.actuator import flow_constants
from ..reference import Reference, plant_rk4
from ..sim.trajectory import faded_multisine, sinusoid, smooth_step
from .tools import RECORD_BYTES, RECORD_FMT, RECORD_PARAMS

# --- the reference program (mirror of pmpm_traj_eval) ------------------------------------------------


def program_reference(prog: dict, t: float) -> np.ndarray:
    """(4, n_q): the reference of the firmware's program at t, as pmpm_traj_eval computes it."""
    start = np.asarray(prog["start"], float)
    if prog["kind"] == "smooth_step":
        return smooth_step(t, start, prog["goal"], prog["rise_time"], prog["t0"])
    r = np.zeros((4, start.size))
    if prog["kind"] == "sinusoid":
        r = sinusoid(t, prog["amplitude"], prog["period"], prog["phase"])
    elif prog["kind"] == "multisine":
        r = faded_multisine(
            t, prog["sine_amplitude"], prog["period"], prog["harmonic"], prog["sine_phase"], prog["fade"]
        )
    r[0] = r[0] + start
    return r


# --- the replay --------------------------------------------------------------------------------------


@dataclass
class Replay:
    theta: np.ndarray  # (n, 3) float32, rad
    p: np.ndarray  # (n, 3) float32, Pa gauge
    segment: list[str]  # per sample, one of SEGMENTS
    notes: dict = field(default_factory=dict)
    params: dict = field(default_factory=dict)  # sample -> a runtime parameter block applied before its step

    @property
    def n(self) -> int:
        return len(self.segment)

    def write(self, path: Path) -> None:
        with open(path, "wb") as f:
            f.write(b"PMPMRPL1" + struct.pack("<II", self.n, RECORD_BYTES))
            for k in range(self.n):
                block = self.params.get(k)
                f.write(
                    struct.pack(
                        RECORD_FMT, k | (RECORD_PARAMS if block else 0), *self.theta[k].tolist(), *self.p[k].tolist()
                    )
                )
                if block:
                    f.write(block)

    @classmethod
    def read(cls, path: Path, params_bytes: int) -> Replay:
        """A replay file back (segments unknown: "?"), its parameter blocks of params_bytes each."""
        raw = Path(path).read_bytes()
        n, size = struct.unpack("<II", raw[8:16])
        if raw[:8] != b"PMPMRPL1" or size != RECORD_BYTES:
            raise ValueError(f"{path}: not a replay file")
        theta, p, params, at = [], [], {}, 16
        for k in range(n):
            v = struct.unpack_from(RECORD_FMT, raw, at)
            at += size
            if (v[0] & ~RECORD_PARAMS) != k:
                raise ValueError(f"{path}: record {k} says {v[0] & ~RECORD_PARAMS}")
            if v[0] & RECORD_PARAMS:
                params[k] = raw[at : at + params_bytes]
                at += params_bytes
            theta.append(v[1:4])
            p.append(v[4:7])
        return cls(np.array(theta, np.float32), np.array(p, np.float32), ["?"] * n, {}, params)

    def head(self, n: int) -> Replay:
        return Replay(
            self.theta[:n],
            self.p[:n],
            self.segment[:n],
            dict(self.notes),
            {k: b for k, b in self.params.items() if k < n},
        )


def critical_ratio(si: dict) -> float:
    return flow_constants(si["air"]["kappa"], si["air"]["gas_constant"])["P_cr"]


def runtime_blocks(si: dict) -> tuple[bytes, bytes]:
    """The replay's two parameter blocks: K_c and K2 halved (valid: the law changes mid-run, by about 1e-2 in
    duty along the recorded loop) and the same with one CRC bit flipped (rejected: nothing may change)."""
    nq = si["derived"]["n_q"]
    design = dict(si["design"], kc=[0.5 * k for k in si["design"]["kc"]], k2=[0.5 * k for k in si["design"]["k2"]])
    good = PB.pack(arc.design_vector(design, nq), si["pid"], {"kind": "hold"}, "arc", nq)
    return good, good[:-1] + bytes([good[-1] ^ 0x01])


def record_replay(
    lib,
    si: dict,
    n_closed: int = 600,
    n_forced: int = 30,
    fault_at: int = 300,
    n_stress: int = 150,
    seed: int = 7,
    params_at: tuple[int, int] | None = (200, 250),
) -> Replay:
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
    params_at: closed-loop samples (j) before which a runtime parameter block arrives: K_c, K2 halved (applied,
    here and on the board), then a corrupted one (rejected); None for none.
    """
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
    blocks = {}
    if params_at is not None:
        good, bad = runtime_blocks(si)
        blocks = {n_forced + params_at[0]: good, n_forced + params_at[1]: bad}

    def sample(th_k, p_k, segment, k):
        if k in blocks:
            ctrl.apply_params(blocks[k])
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
    faults = [
        ("theta", 0, nan),
        ("p", 1, inf),
        ("p", 2, nan),
        ("theta", 1, angle_out),
        ("p", 0, p_out),
        ("theta", 2, -inf),
    ]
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
    notes = {
        "p_unchoked_gauge": p_unchoked,
        "p_rest_gauge": p_rest,
        "critical_ratio": critical_ratio(si),
        "reference": "the firmware's program (render.reference_program) at t = k Ts; the replay stores theta and p "
        "only",
    }
    if blocks:
        notes["params"] = {
            "applied_at": n_forced + params_at[0],
            "rejected_at": n_forced + params_at[1],
            "what": "K_c and K2 x 0.5 (pmpm_params_apply before the step), then the same block with a CRC bit flipped",
            "bytes": len(good),
        }
    return Replay(np.array(theta, np.float32), np.array(p, np.float32), seg, notes, blocks)


def host_commands(lib, si: dict, replay: Replay) -> tuple[np.ndarray, np.ndarray]:
    """The host build of ``lib`` on the replayed inputs with the same reference: duties (n, 6), status (n,)."""
    prog = reference_program(si)
    Ts = si["control"]["sample_time"]
    ctrl = lib.controller()
    duty = np.zeros((replay.n, 6))
    status = np.zeros(replay.n, dtype=np.int64)
    for k in range(replay.n):
        result = ctrl.apply_params(replay.params[k]) if k in replay.params else 0
        r = program_reference(prog, k * Ts)
        duty[k], status[k] = ctrl.step(replay.theta[k].astype(float), replay.p[k].astype(float), *r)
        status[k] |= result
    return duty, status
