"""The identification experiments (`pmpm-codegen excite`).

- ``static``: the muscle on a force bench, simulated with the plant's truth (configs/plant.toml):
  held at contraction levels over the allowed range, approached once shortening and once
  lengthening (the Dahl hysteresis band shows as +-F_h between the two), pressurised in steps up to
  the supply, the force read by a load cell. F = s_F p A_m(eps) + s_r F_r(eps) - F_h z with the
  plant's force and rubber scales (model/plant.py); rows where the muscle would be slack are left out.
- ``flow``: one valve between two regulated pressures with a flow meter, full duty over a grid of
  upstream pressures and pressure ratios and a duty sweep; q = u_eff s_A A_e p_u Psi(p_d/p_u)/sqrt(T)
  with the plant's true area and temperature and the PWM's realised on-time (quantisation, minimum
  pulse, as templates/src/pmpm_plant.c.j2). Psi is Richer & Hurmuzlu's, reimplemented here in numpy.
- ``rig``: a multisine of the posture inside the workspace and the reference limits, tracked in
  closed loop by the generated controller on the simulated rig (the log is the board's telemetry),
  or written as the firmware's reference program for the real rig.
Noise: the plant's [sensors] for pressures and angles; the bench instruments as BENCH below.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..build import ensure_built
from ..shared import Status
from ..sim.runner import MODES, Simulator
from ..sim.scenarios import Scenario
from ..sim.trajectory import faded_multisine, multisine
from . import logs
from .fit import contractions, dahl, rig_functions

#: the bench instruments (E): load cell, length gauge, flow meter
BENCH = {
    "force_noise": 0.5,  # N RMS, load cell
    "length_noise": 2.0e-5,  # m RMS, length gauge
    "flow_noise_rel": 0.01,  # -, flow meter: 1 % of reading
    "flow_noise_abs": 2.0e-6,  # kg/s RMS, and its zero noise
    "repeats": 2,  # readings per point
}


def _noisy_pressure(rng, p, sens):
    pm = p + sens["pressure_noise"] * rng.standard_normal(np.shape(p))
    q = sens["pressure_resolution"]
    return np.round(pm / q) * q if q > 0 else pm


def static_test(si: dict, plant, rng: np.random.Generator, n_eps: int = 11, n_p: int = 11) -> dict:
    """Columns of a static muscle test log simulated on the plant (see the module docstring)."""
    m = si["muscle"]
    t = plant.truth
    L0 = m["nominal_length"]
    lo, hi = m["contraction_range"]
    a, b, k = m["force_a"], m["force_b"], m["force_k"]
    c = m["rubber_force"]
    levels = np.linspace(lo, hi, n_eps)
    pressures = np.linspace(0.0, si["air"]["supply_pressure"], n_p)
    z, x_prev = 0.0, levels[0] * L0
    rows = {"contraction": [], "pressure": [], "force": []}
    for sweep in (levels, levels[::-1]):  # shortening, then lengthening
        for e in sweep:
            x = e * L0
            dx = x - x_prev  # Dahl: z -> sign(dx) as 1 - exp(-|dx| / delta_h), rate-independent
            if dx != 0.0:
                s = math.copysign(1.0, dx)
                z = s - (s - z) * math.exp(-abs(dx) / t["hysteresis_length"])
            x_prev = x
            for p in pressures:
                f = (
                    t["force_scale"] * p * (a * (1 - k * e) ** 2 - b)
                    + t["rubber_scale"] * (c[0] + c[1] * e + c[2] * e * e)
                    - t["hysteresis_force"] * z
                )
                if f < 10.0:  # slack: the bench cannot push
                    continue
                for _ in range(BENCH["repeats"]):
                    rows["contraction"].append(e + BENCH["length_noise"] / L0 * rng.standard_normal())
                    rows["pressure"].append(float(_noisy_pressure(rng, p, plant.sensors)))
                    rows["force"].append(f + BENCH["force_noise"] * rng.standard_normal())
    return {k: np.array(v) for k, v in rows.items()}


def flow_psi(sigma, kappa: float, R: float):
    """Richer & Hurmuzlu's flow function Psi(sigma) (sigma = p_down / p_up, absolute), numpy."""
    pcr = (2.0 / (kappa + 1.0)) ** (kappa / (kappa - 1.0))
    c1 = math.sqrt(kappa / R * (2.0 / (kappa + 1.0)) ** ((kappa + 1.0) / (kappa - 1.0)))
    c2 = math.sqrt(2.0 * kappa / (R * (kappa - 1.0)))
    s = np.asarray(sigma, float)
    un = c2 * s ** (1 / kappa) * np.sqrt(np.clip(1 - s ** ((kappa - 1) / kappa), 0.0, None))
    return np.where(s <= pcr, c1, un)


def pwm_fraction(u, plant, Ts: float):
    """The realised on-time / period of the PWM driver for duties u (templates/src/pmpm_plant.c.j2)."""
    v = plant.valves
    res, mp = v["resolution"], v["min_pulse"]
    d = np.clip(np.asarray(u, float), 0.0, 1.0)
    on = np.floor(d * Ts / res + 0.5) * res
    on = np.where(on < mp, np.where(on >= 0.5 * mp, mp, 0.0), on)
    on = np.where(Ts - on < mp, np.where(Ts - on >= 0.5 * mp, Ts - mp, Ts), on)
    return np.where(d > 0, on / Ts, 0.0)


def flow_test(si: dict, plant, rng: np.random.Generator) -> dict:
    """Columns of a valve flow test log simulated on the plant (module docstring)."""
    air = si["air"]
    t = plant.truth
    p_atm = air["atmospheric_pressure"]
    Ts = si["control"]["sample_time"]
    area = t["area_scale"] * si["valve"]["effective_area"]
    ups = np.linspace(1.0e5, si["air"]["supply_pressure"], 5)  # gauge
    rows = {"p_up": [], "p_down": [], "duty": [], "mass_flow": []}

    def add(pu, pd, u):
        sigma = (pd + p_atm) / (pu + p_atm)
        q = (
            pwm_fraction(u, plant, Ts)
            * area
            * (pu + p_atm)
            * flow_psi(sigma, air["kappa"], air["gas_constant"])
            / math.sqrt(t["temperature"])
        )
        for _ in range(BENCH["repeats"]):
            rows["p_up"].append(float(_noisy_pressure(rng, pu, plant.sensors)))
            rows["p_down"].append(float(_noisy_pressure(rng, pd, plant.sensors)))
            rows["duty"].append(u)
            rows["mass_flow"].append(
                float(
                    q * (1 + BENCH["flow_noise_rel"] * rng.standard_normal())
                    + BENCH["flow_noise_abs"] * rng.standard_normal()
                )
            )

    for pu in ups:
        for ratio in np.linspace(0.2, 0.97, 12):  # absolute pressure ratio, choked to nearly closed
            pd = ratio * (pu + p_atm) - p_atm
            if pd >= 0.0:
                add(pu, pd, 1.0)
    for u in (0.1, 0.25, 0.5, 0.75, 0.9):  # the duty sweep, into the atmosphere from the highest pressure
        add(ups[-1], 0.0, u)
    return {k: np.array(v) for k, v in rows.items()}


# --- the rig excitation -----------------------------------------------------------------------------


@dataclass(frozen=True)
class Excitation:
    """A multisine per task channel with a smooth fade-in: y_d = w(t) sum_h A_hj sin(2 pi k_hj t / P + phi_hj)."""

    period: float  # s, P: the signal repeats with it (after the fade)
    harmonics: np.ndarray  # (H,) integer harmonics of 1/P
    amplitude: np.ndarray  # (H, n_q) rad (zero where a harmonic is not used by a channel)
    phase: np.ndarray  # (H, n_q) rad
    fade: float  # s, fade-in time (smoothstep7)
    duration: float  # s

    def reference(self, t) -> np.ndarray:
        """(4, n_q) or (4, N, n_q): y_d and three derivatives."""
        return faded_multisine(t, self.amplitude, self.period, self.harmonics, self.phase, self.fade)

    def to_dict(self) -> dict:
        return {
            "kind": "multisine",
            "period_s": self.period,
            "harmonics": self.harmonics.tolist(),
            "amplitude_rad": self.amplitude.tolist(),
            "phase_rad": self.phase.tolist(),
            "fade_s": self.fade,
            "duration_s": self.duration,
        }


def design_excitation(
    si: dict, duration: float = 60.0, period: float = 20.0, n_sines: int = 6, fraction: float = 0.6, f_max: float = 2.0
) -> Excitation:
    """A multisine inside the workspace and the reference limits.

    Each channel gets its own harmonics of 1/period (interleaved, so the channels are uncorrelated
    over a period), logarithmically spaced up to f_max, amplitudes falling as 1/sqrt(k) and Schroeder
    phases (low crest factor), scaled so that over a period |y_d| stays within ``fraction`` of the
    workspace and y_d', y_d'', y_d''' within ``fraction`` of limits.reference_rate_max,
    reference_accel_max and reference_jerk_max (the controller clamps beyond them).
    """
    nq = si["derived"]["n_q"]
    ws = np.array(si["derived"]["workspace"][:nq])
    half = np.min(np.abs(ws), axis=1)
    lim = si["limits"]
    k_max = max(int(f_max * period), 2 * n_sines * nq)
    grid = np.unique(np.round(np.geomspace(1, k_max, 4 * n_sines * nq)).astype(int))
    while len(grid) < n_sines * nq:
        grid = np.arange(1, n_sines * nq + 1)
    pick = np.round(np.linspace(0, len(grid) - 1, n_sines * nq)).astype(int)
    ks = grid[pick]
    H = len(ks)
    amp = np.zeros((H, nq))
    ph = np.zeros((H, nq))
    for j in range(nq):
        rows = np.arange(j, H, nq)  # interleaved: channel j takes every nq-th harmonic
        amp[rows, j] = 1.0 / np.sqrt(ks[rows])
        m = len(rows)
        ph[rows, j] = -np.pi * np.arange(1, m + 1) * np.arange(m) / m
    t = np.linspace(0.0, period, int(period / 1e-3), endpoint=False)
    r = multisine(t, amp, period, ks, ph)  # (4, N, nq)
    peaks = np.abs(r).max(axis=1)  # (4, nq)
    limits = np.array(
        [
            half,
            np.full(nq, lim["reference_rate_max"]),
            np.full(nq, lim["reference_accel_max"]),
            np.full(nq, lim["reference_jerk_max"]),
        ]
    )
    scale = fraction * np.min(limits / peaks, axis=0)  # per channel
    fade = min(2.0, 0.1 * duration)
    return Excitation(period, ks, amp * scale, ph, fade, duration)


def excitation_regressor(si: dict, ex: Excitation, v_s: float, delta_h: float, Ts: float) -> np.ndarray:
    """The rig regressor (stacked, rows = samples x channels) along the excitation's reference."""
    t = np.arange(0.0, ex.duration, Ts)
    r = ex.reference(t)  # (4, N, nq)
    nq = si["derived"]["n_q"]
    th = np.zeros((len(t), 3))
    thd = np.zeros((len(t), 3))
    thdd = np.zeros((len(t), 3))
    th[:, :nq], thd[:, :nq], thdd[:, :nq] = r[0], r[1], r[2]
    p = np.full((len(t), 3), si["design"]["operating_point"]["pressure_gauge"][0])
    _, Y = rig_functions(si).evaluate(th, thd, thdd, p, dahl(contractions(si, th), delta_h), None, v_s)
    return Y


def rig_test(
    gen, build_dir, ex: Excitation, plant, controller: str = "arc", seed: int | None = None
) -> tuple[dict, dict]:
    """Run the excitation in closed loop on the simulated rig: (rig log columns, run summary)."""
    from pathlib import Path

    if controller not in MODES:
        raise ValueError(controller)
    ensure_built(Path(gen), Path(build_dir))
    sim = Simulator(gen, build_dir)
    sc = Scenario("excitation", ex.duration, ex.reference, description="identification multisine")
    log = sim.run(sc, controller, plant, seed=seed)
    Ts = sim.si["control"]["sample_time"]
    cols = logs.rig_log_columns(log)
    err = np.degrees(np.abs(log.theta[:, :2] - log.yd))
    saturated = float(np.mean((log.status & Status.DUTY_SATURATED) != 0))
    return cols, {
        "samples": len(log.t),
        "sample_time_s": Ts,
        "max_tracking_error_deg": float(err.max()),
        "duty_saturated_fraction": saturated,
        "aborted": log.aborted,
        "max_angle_deg": float(np.degrees(np.abs(log.theta[:, :2])).max()),
    }
