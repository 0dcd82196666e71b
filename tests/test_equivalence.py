"""The built C against the independent numpy reference, and the float build against the double.

1000 random states per exported function over the workspace (pmpm_codegen.check.sampler);
tolerances are the ones `pmpm-codegen check` states: 1e-9 relative (double vs reference),
2e-5 / 5e-4 relative (float vs double, model / control law).
"""

from __future__ import annotations

import pytest

from pmpm_codegen import check


def test_every_function_in_the_table_is_checked(lib):
    names = {f["name"] for f in lib.manifest["functions"]}
    assert {"pmpm_kinematics", "pmpm_inertia", "pmpm_muscle_force", "pmpm_arc_step", "pmpm_observer"} <= names


@pytest.mark.parametrize("comparison", ["double-vs-reference", "float-vs-double"])
def test_c_matches(lib, lib_float, ref, comparison):
    si = lib.manifest["config"]
    if comparison == "double-vs-reference":
        rows = check.compare(lib, ref, si, 1000, 11, comparison)
    else:
        rows = check.compare(lib_float, lib, si, 1000, 12, comparison)
    bad = [f"{r.function}.{r.output}: {r.max_rel:.3g} > {r.tol:g}" for r in rows if not r.ok]
    assert not bad, bad
    checked = {r.function for r in rows}
    expected = {f["name"] for f in lib.manifest["functions"]}
    if comparison == "double-vs-reference":
        expected -= set(check.NO_REFERENCE)
    assert checked == expected


def test_check_command_fails_on_a_wrong_reference(lib, ref, monkeypatch):
    """The check can fail: perturb the reference's muscle force by 1e-6 and it must be caught."""
    orig = ref.muscle_force

    def wrong(x_m, p):
        out = dict(orig(x_m, p))
        out["F_m"] = out["F_m"] * (1 + 1e-6)
        return out

    monkeypatch.setattr(ref, "muscle_force", wrong)
    rows = check.compare(
        lib, ref, lib.manifest["config"], 20, 3, "double-vs-reference", functions=["pmpm_muscle_force"]
    )
    assert not all(r.ok for r in rows)
