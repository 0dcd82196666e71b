"""Kill suite for mutants of pmpm_codegen/model/ (run by tests/mutation/run.py, not by the suite).

The model, evaluated through CasADi (conftest ``lib``), against (1) the independent numpy
reference (pmpm_codegen/reference/) at random states over the workspace, with check.py's
per-entry tolerance, and (2) the identities of tests/test_identities.py, tests/test_plant.py,
tests/test_plant_lagrange.py and tests/test_ident.py, imported unchanged so that they run on this
``lib``. Ordered cheapest first; run with -x.
"""

from __future__ import annotations

import numpy as np

from pmpm_codegen.check import compare, sampler
from pmpm_codegen.reference import Reference


def test_model_matches_the_reference(lib, si):
    rows = compare(lib, Reference(si), si, 40, 11, "double-vs-reference")
    bad = [f"{r.function}.{r.output}: {r.max_rel:.3g}" for r in rows if not r.ok]
    assert not bad, bad


def test_pid_and_plant_are_finite(lib, si):
    """No reference for these two: at least they evaluate to finite values (identities below)."""
    rng = np.random.default_rng(3)
    gen = sampler(si, rng)
    for name in ("pmpm_pid_law", "pmpm_plant_rhs"):
        fn = next(f for f in lib.manifest["functions"] if f["name"] == name)
        for _ in range(20):
            out = lib.call(name, *[gen[p["name"]]() for p in fn["inputs"]])
            assert all(np.all(np.isfinite(v)) for v in out.values()), name


from tests.test_ident import (  # noqa: E402,F401
    test_flow_regressor_is_eq3,
    test_force_regressor_is_eq2_and_its_partials,
    test_identifiability_names_the_collinear_pair,
    test_rig_regressor_columns,
)
from tests.test_identities import *  # noqa: E402, F403
from tests.test_plant import (  # noqa: E402,F401
    base_params,
    test_hysteresis_force_and_state_equations,
    test_new_effects_off_reduce_the_rhs_to_the_old_plant,
    test_pressure_rate_reduces_to_eq4,
    test_rigid_body_power_balance,
)
from tests.test_plant_lagrange import *  # noqa: E402, F403
