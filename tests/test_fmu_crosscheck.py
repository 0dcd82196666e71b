"""The FMI cross-check layout (`pmpm-codegen fmu --cross-check DIR`, pmpm_codegen/fmu/crosscheck.py): the files
follow the cross-check rules (modelica/fmi-cross-check, FMI-CROSS-CHECK-RULES.md), and two importers,
fmpy and libcosim (the Open Simulation Platform's C++ co-simulation library, FMI Library inside, through
libcosimpy), reproduce the reference results from the _in.csv with the _ref.opt settings.
 Every FMU is validated by fmpy.validation.validate_fmu (its variable-name and model-structure checks on) and fmpy's
validator of cross-check repositories. The references are computed by the generated C of the CMake build
(pmpm_sim_run for the closed loop, pmpm_ctrl_step for the controller, pmpm_plant_period for the plant), not by an
importer. Comparison of a result with its reference (:func:`problems`), on the communication grid StartTime + k
StepSize:

- strict: every Real output within RelTol (the .opt's, 1e-6) times the largest magnitude of its
  reference (~1e-7 rad on the angles, ~0.3 Pa on the pressures, 1e-6 on the duties), every Integer
  output equal. The FMUs run the same C as the reference, so the expected difference is none;
- the cross-check band (fmpy.util.validate_signal: 20 samples wide, 10 % of the signal's range high),
  on a grid that holds every reference sample: no result sample outside it (fmpy's default grid of
  1000 points cuts the one-sample duty spikes of a 601-sample run, and flags the reference itself);
- the cross-check verdict (fmpy.util.validate_result, fmpy's cross_check tool writes `passed` below
  10 % of the samples outside its band): below 10 %.

The second importer is libcosimpy (a wheel from PyPI with libcosim and libcosimc built in); without it
its test skips and says why. libcosim reads and runs the FMU (unzip, modelDescription, FMI calls);
this file only feeds it the _in.csv rows (an override manipulator, before each step) and reads the
outputs (observers), as the cross-check asks of an importer.
"""

from __future__ import annotations

import re
import shutil
import zipfile
from pathlib import Path

import numpy as np
import pytest

from .conftest import GENERATED

pytestmark = pytest.mark.skipif(shutil.which("cc") is None, reason="no host C compiler (cc)")
fmpy = pytest.importorskip("fmpy")

from fmpy.util import read_csv, read_ref_opt_file, validate_result, validate_signal  # noqa: E402

MODELS = ("pmpm_controller_fmu", "pmpm_plant_fmu", "pmpm_closed_loop_fmu")
VERDICT = 0.1  # fmpy.cross_check: `passed` when less than this fraction of the samples is outside the band
NUMBER = re.compile(r"^-?(\d+\.\d*|\d*\.\d+|\d+)([eE][-+]?\d+)?$")  # a C floating-point or integer literal


@pytest.fixture(scope="module")
def xc(tmp_path_factory, build_dir):
    from pmpm_codegen.fmu import write_cross_check

    root = tmp_path_factory.mktemp("xc")
    dirs = write_cross_check(root, GENERATED, build_dir, progress=lambda m: None)
    return root, {d.name: d for d in dirs}


def files(d: Path) -> dict:
    m = d.name
    return {"fmu": d / f"{m}.fmu", "in": d / f"{m}_in.csv", "ref": d / f"{m}_ref.csv", "opt": d / f"{m}_ref.opt"}


def model_description(d: Path):
    return fmpy.read_model_description(
        str(files(d)["fmu"]), validate=True, validate_variable_names=True, validate_model_structure=True
    )


def problems(result, reference, opt, md) -> list[str]:
    """What keeps ``result`` (structured array, time first) from matching ``reference``; [] when it matches."""
    out = []
    t_ref = reference["time"]
    if len(result) != len(t_ref) or np.max(np.abs(result["time"] - t_ref)) > 1e-9 * opt["StepSize"]:
        return [f"time grid: {len(result)} points, expected {len(t_ref)} from {opt['StartTime']} to {opt['StopTime']}"]
    types = {v.name: v.type for v in md.modelVariables}
    for name in reference.dtype.names[1:]:
        y, y_ref = np.asarray(result[name], float), np.asarray(reference[name], float)
        err = np.abs(y - y_ref)
        if types[name] == "Integer":
            if np.any(err != 0):
                out.append(f"{name}: differs at {np.count_nonzero(err)} points, first t = {t_ref[np.argmax(err != 0)]}")
            continue
        tol = opt["RelTol"] * np.max(np.abs(y_ref))
        if not np.all(np.isfinite(y)) or np.max(err) > tol:
            k = int(np.nanargmax(err))
            out.append(f"{name}: |error| {err[k]:.3g} at t = {t_ref[k]} > {tol:.3g} (RelTol x max |ref|)")
        _, _, _, outside = validate_signal(
            t=result["time"].copy(), y=y, t_ref=t_ref.copy(), y_ref=y_ref.copy(), num=2 * len(t_ref) - 1
        )
        if np.any(outside):
            out.append(f"{name}: {np.count_nonzero(outside)} samples outside the cross-check band")
    rel_out = validate_result(result, reference, stop_time=opt["StopTime"])
    if rel_out >= VERDICT:
        out.append(
            f"cross-check verdict: {100 * rel_out:.1f} % of the samples outside the band (fmpy.util.validate_result)"
        )
    return out


def run_fmpy(d: Path, use_input=True):
    f, opt = files(d), read_ref_opt_file(files(d)["opt"])
    ref = read_csv(f["ref"])
    return fmpy.simulate_fmu(
        str(f["fmu"]),
        start_time=opt["StartTime"],
        stop_time=opt["StopTime"],
        step_size=opt["StepSize"],
        output_interval=opt["StepSize"],
        relative_tolerance=opt["RelTol"],
        input=read_csv(f["in"]) if use_input and f["in"].exists() else None,
        output=list(ref.dtype.names[1:]),
    )


def run_libcosim(d: Path):
    """libcosim's fixed-step execution of the FMU alone: the _in.csv row of t_k set (override
    manipulator) before the step from t_k, the outputs read after it (last-value observer); the outputs
    at StartTime from the time-series observer's initialisation sample."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    f, opt = files(d), read_ref_opt_file(files(d)["opt"])
    assert opt["StartTime"] == 0.0  # a libcosim execution starts at 0
    ref, inp = read_csv(f["ref"]), read_csv(f["in"])
    log_output_level(CosimLogLevel.ERROR)
    step_ns = round(opt["StepSize"] * 1e9)
    n = round((opt["StopTime"] - opt["StartTime"]) / opt["StepSize"])
    ex = CosimExecution.from_step_size(step_size=step_ns)
    idx = ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=str(f["fmu"]), instance_name="xc"))
    desc = {v.name.decode(): v for v in ex.slave_variables(idx)}
    assert all(desc[name].type == CosimVariableType.REAL.value for name in inp.dtype.names[1:])
    in_names, in_vr = list(inp.dtype.names[1:]), [desc[name].reference for name in inp.dtype.names[1:]]
    outs = list(ref.dtype.names[1:])
    real = [name for name in outs if desc[name].type == CosimVariableType.REAL.value]
    integer = [name for name in outs if desc[name].type == CosimVariableType.INTEGER.value]
    last, series = CosimObserver.create_last_value(), CosimObserver.create_time_series()
    override = CosimManipulator.create_override()
    ex.add_observer(observer=last)
    ex.add_observer(observer=series)
    ex.add_manipulator(manipulator=override)
    for name in outs:
        series.start_time_series(idx, desc[name].reference, CosimVariableType(desc[name].type))
    result = np.zeros(n + 1, dtype=[("time", float)] + [(name, float) for name in outs])
    for k in range(n):
        assert override.slave_real_values(idx, in_vr, [float(inp[name][k]) for name in in_names])
        assert ex.step(), f"libcosim: step {k} failed"
        assert ex.status().current_time == (k + 1) * step_ns
        result["time"][k + 1] = (k + 1) * step_ns * 1e-9
        for names, get in ((real, last.last_real_values), (integer, last.last_integer_values)):
            if names:  # libcosimpy refuses an empty list
                for name, v in zip(names, get(idx, [desc[name].reference for name in names])):
                    result[name][k + 1] = v
        if k == 0:  # the initialisation sample (step 0, t = 0) is in the time series after the first step
            for name in outs:
                get = series.time_series_real_samples if name in real else series.time_series_integer_samples
                times, steps, values = get(idx, desc[name].reference, 0, 2)
                assert times[0] == 0 and steps[0] == 0, (name, times, steps)
                result[name][0] = values[0]
    return result


# --- the layout --------------------------------------------------------------------------------------


def test_layout_follows_the_cross_check_rules(xc):
    """fmus/2.0/cs/linux64/pmpm-codegen/<version>/<model>/ with the files the rules name; fmpy's
    validator of cross-check repositories finds no problem; each FMU validates with the variable-name
    and model-structure checks on; the CSVs are of the rules' format, their names those of the
    modelDescription (all inputs in _in.csv, all outputs in _ref.csv, in its order), the .opt complete."""
    from fmpy.cross_check.validate_vendor_repo import validate_repo
    from fmpy.validation import validate_fmu

    from pmpm_codegen import __version__

    root, dirs = xc
    assert sorted(dirs) == sorted(MODELS)
    for d in dirs.values():
        assert d.parent == root / "fmus" / "2.0" / "cs" / "linux64" / "pmpm-codegen" / __version__
    assert validate_repo(str(root)) == (3, 0, [])
    for m, d in dirs.items():
        f = files(d)
        assert sorted(p.name for p in d.iterdir()) == sorted(
            [f[k].name for k in ("fmu", "in", "ref", "opt")] + ["README.md"]
        )
        assert validate_fmu(str(f["fmu"])) == [], m
        md = model_description(d)
        assert md.fmiVersion == "2.0" and md.coSimulation is not None and md.coSimulation.modelIdentifier == m
        inputs = [v.name for v in md.modelVariables if v.causality == "input"]
        outputs = [v.name for v in md.modelVariables if v.causality == "output"]
        assert [u.variable.name for u in md.outputs] == outputs  # ModelStructure/Outputs lists every output
        opt = read_ref_opt_file(f["opt"])
        assert f["opt"].read_text().splitlines() == [
            f"StartTime, {opt['StartTime']!r}",
            f"StopTime, {opt['StopTime']!r}",
            f"StepSize, {opt['StepSize']!r}",
            f"RelTol, {opt['RelTol']!r}",
        ]
        assert opt["StartTime"] == 0.0 and 2.0 <= opt["StopTime"] <= 5.0 and opt["StepSize"] == 0.005
        n = round(opt["StopTime"] / opt["StepSize"])
        for key, names in (("in", inputs), ("ref", outputs)):
            text = f[key].read_text()
            assert f[key].stat().st_size < 1_000_000 and text.endswith("\n") and "\r" not in text
            lines = text.splitlines()
            assert lines[0] == ",".join(f'"{x}"' for x in ["time"] + names), (m, key)
            assert len(lines) == n + 1 + 1
            for line in lines[1:]:
                cells = line.split(",")
                assert len(cells) == len(names) + 1 and all(NUMBER.match(c) for c in cells), line
            table = read_csv(f[key])
            assert list(table.dtype.names) == ["time"] + names
            assert np.allclose(table["time"], np.arange(n + 1) * opt["StepSize"], rtol=0, atol=1e-12)
            assert table["time"][0] == opt["StartTime"] and table["time"][-1] == opt["StopTime"]
            assert np.all(np.diff(table["time"]) > 0)
            assert all(np.all(np.isfinite(table[x])) for x in names)
        status = read_csv(f["ref"])["status"] if "status" in outputs else np.zeros(1)
        assert np.array_equal(status, np.round(status))


def test_output_is_deterministic(xc, build_dir):
    """The text files again from the same build: the same bytes; no date in them; the FMU's zip entries
    carry the fixed date 1980-01-01."""
    from pmpm_codegen.bindings import Library
    from pmpm_codegen.fmu import _load, cross_check_cases, cross_check_texts

    _, dirs = xc
    manifest, plant_cfg = _load(GENERATED, None)
    cases = cross_check_cases(manifest, plant_cfg, Library.open(GENERATED, build_dir, "double"))
    for case in cases.values():
        d = dirs[case.model]
        for name, text in cross_check_texts(case).items():
            assert (d / name).read_text() == text, name
            assert not re.search(r"20\d\d-\d\d-\d\d|\d\d:\d\d:\d\d", text), name
        with zipfile.ZipFile(files(d)["fmu"]) as zf:
            assert {i.date_time for i in zf.infolist()} == {(1980, 1, 1, 0, 0, 0)}


def test_references_agree_with_each_other(xc):
    """Three C entry points, one experiment: the controller's reference (pmpm_ctrl_step on the closed
    loop's readings) gives the closed loop's duties and status, the plant's (pmpm_plant_period on the
    applied duties) its angles and pressures; and the run does something (the posture moves, the torque
    step is in the inputs, the valves work)."""
    _, dirs = xc
    ctrl, plant, loop = (read_csv(files(dirs[m])["ref"]) for m in MODELS)
    ctrl_in, plant_in, loop_in = (read_csv(files(dirs[m])["in"]) for m in MODELS)
    for name in [f"duty[{i}]" for i in range(1, 7)] + ["status"]:
        assert np.array_equal(ctrl[name], loop[name]), name
        if name != "status":
            assert np.array_equal(plant_in[name], loop[name]), name  # row k: applied over [t_k, t_k+1]
    for name in [f"theta[{i}]" for i in (1, 2, 3)] + [f"p[{i}]" for i in (1, 2, 3)]:
        assert np.max(np.abs(plant[name] - loop[name])) <= 1e-12 * max(1.0, np.max(np.abs(loop[name]))), name
    for i in (1, 2, 3):
        assert np.array_equal(ctrl_in[f"theta[{i}]"][:-1], loop[f"theta_measured[{i}]"][1:])
    assert np.max(np.abs(loop["theta[1]"])) > np.radians(3) and np.max(np.abs(loop["yd[1]"])) > np.radians(3)
    assert np.max(np.abs(loop_in["d_p[1]"])) == 1.0 and np.max(np.abs(loop_in["sensor.p_offset[1]"])) > 0
    assert 0.0 < np.mean(loop["duty[1]"] > 0) < 1.0


# --- the importers ---------------------------------------------------------------------------------


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_reproduces_the_reference(xc, model):
    d = xc[1][model]
    opt, ref = read_ref_opt_file(files(d)["opt"]), read_csv(files(d)["ref"])
    assert problems(run_fmpy(d), ref, opt, model_description(d)) == []


@pytest.mark.parametrize("model", MODELS)
def test_libcosim_reproduces_the_reference(xc, model):
    pytest.importorskip(
        "libcosimpy",
        reason="libcosimpy (the second FMI importer, libcosim) is not installed: "
        "pip install 'libcosimpy>=0.0.6,<0.1' (a manylinux x86_64 wheel, "
        "Python 3.11 to 3.14)",
    )
    d = xc[1][model]
    opt, ref = read_ref_opt_file(files(d)["opt"]), read_csv(files(d)["ref"])
    assert problems(run_libcosim(d), ref, opt, model_description(d)) == []


def test_the_comparison_can_fail(xc):
    """A result off by 20 x the tolerance at one sample fails the strict check; one off by a quarter of
    its range over 0.5 s fails the band and the verdict; the plant run without its _in.csv (valves
    closed, no torque) fails; an Integer output one off fails."""
    d = xc[1]["pmpm_closed_loop_fmu"]
    opt, ref, md = read_ref_opt_file(files(d)["opt"]), read_csv(files(d)["ref"]), model_description(d)
    res = run_fmpy(d)
    assert problems(res, ref, opt, md) == []
    one = res.copy()
    one["theta[1]"][300] += 20 * opt["RelTol"] * np.max(np.abs(ref["theta[1]"]))
    assert [p.split(":")[0] for p in problems(one, ref, opt, md)] == ["theta[1]"]
    wide = res.copy()
    span = np.ptp(ref["p[2]"])
    wide["p[2]"][200:300] += 0.25 * span
    found = problems(wide, ref, opt, md)
    assert any(p.startswith("p[2]:") and "outside the cross-check band" in p for p in found), found
    assert any(p.startswith("cross-check verdict") for p in found), found  # 100 of 601 samples: 17 % > 10 %
    status = res.copy()
    status["status"][10] += 1
    assert [p.split(":")[0] for p in problems(status, ref, opt, md)] == ["status"]
    p = xc[1]["pmpm_plant_fmu"]
    found = problems(
        run_fmpy(p, use_input=False),
        read_csv(files(p)["ref"]),
        read_ref_opt_file(files(p)["opt"]),
        model_description(p),
    )
    assert any(x.startswith("theta[1]:") for x in found) and any(x.startswith("p[1]:") for x in found), found


def test_cross_check_command(xc, tmp_path, capsys, build_dir):
    """`fmu --cross-check DIR --what plant` writes the plant's folder alone, the same text files as the
    full run, and prints one line; --out with --cross-check, or neither --what/--out nor --cross-check,
    is an InputError that writes nothing."""
    import argparse

    from pmpm_codegen.commands.fmu import add_parser
    from pmpm_codegen.errors import InputError

    ap = argparse.ArgumentParser(prog="pmpm-codegen")
    add_parser(ap.add_subparsers(dest="command", required=True))
    for argv in (
        ["fmu", "--cross-check", str(tmp_path), "--out", str(tmp_path / "x.fmu")],
        ["fmu"],
        ["fmu", "--what", "plant"],
    ):
        args = ap.parse_args(argv + ["--gen", str(GENERATED)])
        with pytest.raises(InputError):
            args.fn(args)
    assert list(tmp_path.iterdir()) == []
    args = ap.parse_args(
        [
            "fmu",
            "--cross-check",
            str(tmp_path),
            "--what",
            "plant",
            "--gen",
            str(GENERATED),
            "--build-dir",
            str(build_dir),
        ]
    )
    assert args.fn(args) == 0
    line = capsys.readouterr().out.strip()
    (d,) = [p for p in tmp_path.rglob("pmpm_plant_fmu") if p.is_dir()]
    assert "\n" not in line and line.startswith(f"wrote {d} (") and "pmpm_plant_fmu_ref.csv" in line
    assert [p.name for p in (tmp_path / "fmus/2.0/cs/linux64/pmpm-codegen").glob("*/*")] == ["pmpm_plant_fmu"]
    ref = xc[1]["pmpm_plant_fmu"]
    for name in ("pmpm_plant_fmu_in.csv", "pmpm_plant_fmu_ref.csv", "pmpm_plant_fmu_ref.opt", "README.md"):
        assert (d / name).read_bytes() == (ref / name).read_bytes(), name
    assert (d / "pmpm_plant_fmu.fmu").read_bytes() == files(ref)["fmu"].read_bytes()  # the same sources, the same bytes
