"""Tune the PID baseline on the simulator (how configs/default.toml [pid] was obtained).

    python -m pmpm_codegen.sim.tune [--gen generated] [--build-dir build]

Coordinate search in log space over (kp, ki, kd, pressure_gain) minimising the sum of the roll and
pitch L2[e] of the step and the 20 s sine, worst case over the default plant and four plants drawn
from the Monte Carlo ranges (seeded), subject to: no error above 5 deg and recovery from the
transducer dither on the default plant. A practitioner tunes with margin; tuned on the nominal plant
alone the search runs to gains that only that plant tolerates. The baseline gets the same plants,
sensors and sample time as the ARC, so the comparison is fair to it.
"""

from __future__ import annotations

import argparse

import numpy as np

from .experiments import ensure_built
from .metrics import indexes
from .plant_config import load_plant_config
from .runner import Simulator
from .scenarios import scenario


def cost(sim: Simulator, plants, gains) -> float:
    worst = 0.0
    for k, plant in enumerate(plants):
        total = 0.0
        for name in ("step", "sine"):
            m = indexes(sim.run(scenario(name), "pid", plant, pid_gains=gains), sim.si)
            if m["roll"]["eM_deg"] > 5 or m["pitch"]["eM_deg"] > 5:
                return np.inf
            total += m["roll"]["L2_deg"] + m["pitch"]["L2_deg"]
        if k == 0:
            sc = scenario("dither")
            if not indexes(sim.run(sc, "pid", plant, pid_gains=gains), sim.si, sc.dither_window)["recovered"]:
                return np.inf
        worst = max(worst, total)
    return worst


def tuning_plants(plant, n_draws: int = 4, seed: int = 7):
    rng = np.random.default_rng(seed)
    return [plant] + [plant.draw(rng) for _ in range(n_draws)]


def tune(sim: Simulator, plant, start, factors=(2.0, 1.5, 1.25, 1.1), progress=print):
    plants = tuning_plants(plant)
    gains = np.array(start, float)
    best = cost(sim, plants, gains)
    progress(f"start {gains.tolist()} cost {best:.4f}")
    for r, step in enumerate(factors):
        for k in (0, 1, 2, 4):  # kp, ki, kd, pressure gain (the integral limit stays)
            for f in (step, 1 / step):
                trial = gains.copy()
                trial[k] *= f
                c = cost(sim, plants, trial)
                if c < best:
                    best, gains = c, trial
                    progress(f"round {r}: {['kp', 'ki', 'kd', 'lim', 'kpress'][k]} x{f:.2f} -> cost {c:.4f} {gains.tolist()}")
    return gains, best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--gen", default="generated")
    ap.add_argument("--build-dir", default="build")
    a = ap.parse_args()
    from pathlib import Path

    ensure_built(Path(a.gen), Path(a.build_dir))
    sim = Simulator(a.gen, a.build_dir)
    plant = load_plant_config(si=sim.si)
    pid = sim.si["pid"]
    gains, best = tune(sim, plant, [pid[k] for k in ("kp", "ki", "kd", "integral_limit", "pressure_gain")])
    print("best", dict(zip(("kp", "ki", "kd", "integral_limit", "pressure_gain"), gains.tolist())), "cost", best)


if __name__ == "__main__":
    main()
