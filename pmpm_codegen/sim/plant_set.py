"""The campaign's plant set: the controller's own nominal model, the default plant, Monte Carlo draws and the
robustness stressors (``STRESSORS``), each applied alone to the default plant."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from .plant_config import PlantConfig

#: robustness stressors, each applied alone to the default plant: (name, description, changes)
STRESSORS = (
    (
        "no_friction",
        "no muscle friction or hysteresis",
        {"truth": {"friction_coulomb": 0.0, "friction_viscous": 0.0, "hysteresis_force": 0.0}},
    ),
    (
        "friction_x2.5",
        "muscle friction and hysteresis x 2.5",
        {"truth_scale": {"friction_coulomb": 2.5, "friction_viscous": 2.5, "hysteresis_force": 2.5}},
    ),
    ("force_-15%", "pressure term of Eq. 2 15 % below the model", {"truth": {"force_scale": 0.85}}),
    ("inertia_+60%", "platform inertia +60 %", {"truth": {"inertia_scale": 1.6}}),
    ("p_noise_x5", "pressure noise x 5", {"sensors_scale": {"pressure_noise": 5.0}}),
    ("angle_noise_x4", "angle noise x 4", {"sensors_scale": {"angle_noise_deg": 4.0}}),
    ("slow_valves", "valve spool 3x slower", {"truth_scale": {"spool_time": 3.0}}),
    ("dead_time", "valve dead time 2 ms", {"truth": {"dead_time": 2e-3}}),
)


class StressorError(ValueError):
    """A stressor name that STRESSORS does not have."""


def stressed(plant: PlantConfig, changes: dict) -> PlantConfig | None:
    """The plant with one stressor applied; None when the plant has no such parameter."""
    truth, sensors = dict(plant.truth), dict(plant.sensors)
    for k, v in changes.get("truth", {}).items():
        if k not in truth:
            return None
        truth[k] = v
    for k, f in changes.get("truth_scale", {}).items():
        truth[k] = truth[k] * f
    for k, f in changes.get("sensors_scale", {}).items():
        sensors[k] = sensors[k] * f
    return replace(plant, truth=truth, sensors=sensors)


def nominal_plant(plant: PlantConfig, si: dict) -> PlantConfig:
    """The controller's own model in the simulator: nominal parameters, no friction, gravity, noise."""
    lam_a, lam_b = si["nominal"]["lambda_a"], si["nominal"]["lambda_b"]
    truth = dict(plant.truth)
    truth.update(
        inertia_scale=1.0,
        joint_damping=list(si["platform"]["joint_damping"]),
        gravity_moment=0.0,
        friction_coulomb=0.0,
        friction_viscous=0.0,
        force_scale=1.0,
        rubber_scale=1.0,
        alpha_in=lam_b,
        alpha_out=lam_b,
        alpha_volume=lam_a,
        dead_volume=si["muscle"]["dead_volume"],
        area_scale=1.0,
        temperature=si["air"]["temperature"],
        unit_mass_scale=1.0,
    )
    for k in ("hysteresis_force", "supply_resistance", "dead_time"):
        if k in truth:
            truth[k] = 0.0
    sensors = dict(plant.sensors)
    for k in ("angle_noise_deg", "pressure_noise", "angle_offset_deg", "pressure_offset"):
        if k in sensors:
            sensors[k] = 0.0 if not isinstance(sensors[k], list) else [0.0] * len(sensors[k])
    return replace(plant, truth=truth, sensors=sensors, source=plant.source + " [nominal model]")


def plant_set(
    base: PlantConfig, si: dict, n_draws: int = 2, seed: int = 7, stressors=None
) -> list[tuple[str, PlantConfig]]:
    """The tuning plant set: nominal frictionless model, default plant, draws, stressors (names; None: all)."""
    rng = np.random.default_rng(seed)
    out = [("nominal_model", nominal_plant(base, si)), ("default", base)]
    out += [(f"draw_{i}", base.draw(rng)) for i in range(n_draws)]
    known = [n for n, _, _ in STRESSORS]
    for s in stressors or ():
        if s not in known:
            raise StressorError(f"unknown stressor {s!r} (known: {', '.join(known)})")
    for name, _, ch in STRESSORS:
        if stressors is not None and name not in stressors:
            continue
        p = stressed(base, ch)
        if p is not None:
            out.append((name, p))
    return out
