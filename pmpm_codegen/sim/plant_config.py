"""The simulator's plant configuration (configs/plant.toml), validated as strictly as the main config."""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from .. import resources
from ..errors import ConfigError
from ..fields import (
    Field,
    boolean,
    integer,
    interval,
    non_negative,
    number,
    parse_toml_text,
    positive,
    validate_tables,
    vector,
)
from ..model.plant import PARAMS


def _at_least_one(x):
    return None if x >= 1.0 else "must be at least 1"


SCHEMA: dict[str, dict[str, Field]] = {
    "truth": {
        "inertia_scale": number("-", positive),
        "joint_damping": vector(3, "N m s/rad", positive),
        "gravity_moment": number("N m", non_negative),
        "friction_coulomb": number("N", non_negative),
        "friction_speed": number("m/s", positive),
        "friction_viscous": number("N s/m", non_negative),
        "force_scale": number("-", positive),
        "rubber_scale": number("-", positive),
        "alpha_in": number("-", _at_least_one),
        "alpha_out": number("-", _at_least_one),
        "alpha_volume": number("-", _at_least_one),
        "dead_volume": number("m^3", positive),
        "area_scale": number("-", positive),
        "spool_time": number("s", positive),
        "temperature": number("K", positive),
        "unit_mass_scale": number("-", positive),
        "dead_time": number("s", non_negative),
        "hysteresis_force": number("N", non_negative),
        "hysteresis_length": number("m", positive),
        "supply_resistance": number("Pa s/kg", non_negative),
        "supply_time": number("s", positive),
    },
    "valves": {
        "resolution": number("s", positive),
        "min_pulse": number("s", non_negative),
        "dt_max": number("s", positive),
    },
    "sensors": {
        "angle_resolution_deg": number("deg", non_negative),
        "angle_noise_deg": number("deg", non_negative),
        "pressure_resolution": number("Pa", non_negative),
        "pressure_noise": number("Pa", non_negative),
        "angle_offset_deg": vector(2, "deg"),
        "pressure_offset": vector(3, "Pa"),
        "yaw_measured": boolean(),
        "seed": integer("-"),
    },
}
#: [montecarlo] keys: the [truth] keys drawn, then the [sensors] ones (SENSOR_DRAWN); a range takes the
#: unit and check of its key, and a vector key is drawn per component from the one range
MONTECARLO_KEYS = (
    "inertia_scale",
    "joint_damping",
    "gravity_moment",
    "friction_coulomb",
    "friction_viscous",
    "force_scale",
    "rubber_scale",
    "alpha_in",
    "alpha_out",
    "alpha_volume",
    "dead_volume",
    "area_scale",
    "unit_mass_scale",
    "spool_time",
    "dead_time",
    "hysteresis_force",
    "hysteresis_length",
    "supply_resistance",
    "supply_time",
    "angle_noise_deg",
    "pressure_noise",
    "angle_offset_deg",
    "pressure_offset",
)
SENSOR_DRAWN = ("angle_noise_deg", "pressure_noise", "angle_offset_deg", "pressure_offset")


def _range_of(f: Field) -> Field:
    """A [lower, upper] range for the key of Field f: both bounds pass f's check."""
    check = f.check
    if check is None:
        return interval(f.unit)
    return interval(
        f.unit,
        lambda r: next(
            (f"{what} bound {reason}" for what, v in zip(("lower", "upper"), r) if (reason := check(v))), None
        ),
    )


SCHEMA["montecarlo"] = {k: _range_of(SCHEMA["sensors" if k in SENSOR_DRAWN else "truth"][k]) for k in MONTECARLO_KEYS}


@dataclass(frozen=True)
class PlantConfig:
    truth: dict
    valves: dict
    sensors: dict
    montecarlo: dict
    source: str
    #: the controller's bounds.joint_damping, when loaded for a controller: draws must stay inside them
    cs_bounds: tuple | None = None

    def params(self) -> np.ndarray:
        """The plant's parameter vector in the order of pmpm_codegen.model.plant.PARAMS."""
        t = dict(self.truth)
        cs = t.pop("joint_damping")
        t.update({"c_s0": cs[0], "c_s1": cs[1], "c_s2": cs[2]})
        return np.array([float(t[name]) for name, _, _ in PARAMS])

    def with_truth(self, **changes) -> PlantConfig:
        return replace(self, truth={**self.truth, **changes})

    def with_sensors(self, **changes) -> PlantConfig:
        return replace(self, sensors={**self.sensors, **changes})

    def draw(self, rng: np.random.Generator) -> PlantConfig:
        """True parameters and sensor noise/offsets drawn uniformly from the [montecarlo] ranges (a vector
        such as c_s or the offsets per component); the sensor keys go to [sensors]. ConfigError when the
        c_s range is not inside the controller's projection bounds (the draw would be unfair to it)."""
        if self.cs_bounds is not None:
            lo, hi = self.cs_bounds
            a, b = self.montecarlo["joint_damping"]
            if a < lo or b > hi:
                raise ConfigError(
                    "montecarlo.joint_damping", f"outside the controller's bounds.joint_damping [{lo:g}, {hi:g}]"
                )
        truth, sensors = {}, {}
        for key, (lo, hi) in self.montecarlo.items():
            target, current = (sensors, self.sensors[key]) if key in SENSOR_DRAWN else (truth, self.truth[key])
            if isinstance(current, list):
                target[key] = [float(v) for v in rng.uniform(lo, hi, len(current))]
            else:
                target[key] = float(rng.uniform(lo, hi))
        return replace(self, truth={**self.truth, **truth}, sensors={**self.sensors, **sensors})


def load_plant_config(path: str | Path | None = None, si: dict | None = None) -> PlantConfig:
    """Read and validate a plant TOML (default configs/plant.toml); raise ConfigError naming the field."""
    path = Path(path) if path else resources.path("configs") / "plant.toml"
    try:
        data = path.read_bytes()
    except OSError as e:
        raise ConfigError(str(path), f"cannot read ({e.strerror})") from None
    out = validate_tables(parse_toml_text(data, str(path)), SCHEMA)
    if si is not None:
        lo, hi = si["bounds"]["joint_damping"]
        a, b = min(out["truth"]["joint_damping"]), max(out["truth"]["joint_damping"])
        if a < lo or b > hi:
            raise ConfigError("truth.joint_damping", f"outside the controller's bounds.joint_damping [{lo:g}, {hi:g}]")
        if out["valves"]["min_pulse"] >= si["control"]["sample_time"] / 2:
            raise ConfigError("valves.min_pulse", "must be below half the PWM period")
        Ts = si["control"]["sample_time"]
        for key, v in (
            ("truth.dead_time", out["truth"]["dead_time"]),
            ("montecarlo.dead_time", out["montecarlo"]["dead_time"][1]),
        ):
            if v >= Ts:
                raise ConfigError(key, f"must be below the PWM period control.sample_time = {Ts:g} s")
    dt = out["valves"]["dt_max"]
    for key, v in (
        ("truth.supply_time", out["truth"]["supply_time"]),
        ("montecarlo.supply_time", out["montecarlo"]["supply_time"][0]),
    ):
        if v < dt:
            raise ConfigError(
                key, f"must be at least valves.dt_max = {dt:g} s (the integrator's step on the supply state)"
            )
    cs = tuple(si["bounds"]["joint_damping"]) if si is not None else None
    return PlantConfig(out["truth"], out["valves"], out["sensors"], out["montecarlo"], str(path), cs)
