"""Trajectories a user brings: ``pmpm-codegen simulate --reference F.csv``.

The CSV has a header line and one row per time: ``t[s]``, ``roll[deg]``, ``pitch[deg]`` (``yaw[deg]``
too for a roll_pitch_yaw config) and, optionally, each axis's first three derivatives
(``roll_dot[deg/s]``, ``roll_ddot[deg/s^2]``, ``roll_dddot[deg/s^3]``, the same for pitch). Lines
starting with ``#`` are comments. Times start at 0, increase strictly and may be spaced freely.

Where an axis's derivatives are absent they are computed from its angles by a quintic smoothing spline
(scipy's ``make_smoothing_spline`` is cubic, whose third derivative jumps; a degree-5 spline has a
continuous third derivative, which Eq. 18's tau_d' needs), with the smoothing set by the noise the data
show (a robust estimate from their third differences; exact data are interpolated). The reference is
then evaluated at the controller's sample times: given derivatives are interpolated linearly, spline
ones come from the spline.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..options import DURATION_MAX_S
from .scenarios import FAST_NAMES, RAD, Scenario, check_reference, fast_scenario, limit_violation, sine_at

AXES = ("roll", "pitch", "yaw")
DERIVS = ("", "_dot", "_ddot", "_dddot")
UNITS = ("deg", "deg/s", "deg/s^2", "deg/s^3")


@dataclass
class UserReference:
    scenario: Scenario
    derivatives: dict  # axis -> "given" | "spline (noise ... deg)"
    n_rows: int


def _columns(header: list[str], nq: int, path: str) -> dict[str, int]:
    names = {}
    for i, h in enumerate(header):
        names[h.strip()] = i
    need = ["t[s]"] + [f"{AXES[j]}[deg]" for j in range(nq)]
    missing = [n for n in need if n not in names]
    if missing:
        raise InputError(
            f"--reference {path}: missing column {', '.join(missing)} (the header needs {', '.join(need)})"
        )
    known = set(need) | {f"{AXES[j]}{d}[{u}]" for j in range(nq) for d, u in zip(DERIVS[1:], UNITS[1:])}
    unknown = [n for n in names if n not in known]
    if unknown:
        raise InputError(f"--reference {path}: unknown column {unknown[0]!r} (known: {', '.join(sorted(known))})")
    return names


def _spline(t: np.ndarray, y: np.ndarray):
    """A quintic smoothing spline of y(t) and the noise estimate it was smoothed for (deg)."""
    from scipy.interpolate import UnivariateSpline

    d3 = np.diff(y, 3)
    sigma = float(np.median(np.abs(d3 - np.median(d3))) / 0.6745 / math.sqrt(20.0)) if len(d3) else 0.0
    s = len(t) * sigma**2
    return UnivariateSpline(t, y, k=5, s=s), sigma


def load(path: str, si: dict, clamp: bool = False) -> tuple[UserReference, str]:
    """The reference of the CSV at ``path`` as a Scenario; InputError (one line) on a bad file, or on a
    reference beyond the workspace or limits.reference_*_max unless ``clamp``. Returns it and a line saying
    how its derivatives were obtained (and, with ``clamp``, how many samples were clamped)."""
    nq = si["derived"]["n_q"]
    try:
        text = Path(path).read_text()
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(f"--reference {path}: cannot read ({e})") from None
    lines = [ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    if len(lines) < 7:
        raise InputError(
            f"--reference {path}: expected a header and at least 6 rows, got {max(len(lines) - 1, 0)} rows"
        )
    rows = list(csv.reader(lines))
    cols = _columns(rows[0], nq, path)
    data = np.empty((len(rows) - 1, len(rows[0])))
    for k, row in enumerate(rows[1:]):
        if len(row) != len(rows[0]):
            raise InputError(f"--reference {path}: line {k + 2} has {len(row)} fields, the header {len(rows[0])}")
        try:
            data[k] = [float(x) for x in row]
        except ValueError:
            raise InputError(f"--reference {path}: line {k + 2}: not a number in {row!r}") from None
    if not np.all(np.isfinite(data)):
        k = int(np.argwhere(~np.isfinite(data))[0, 0])
        raise InputError(f"--reference {path}: line {k + 2}: a value is not finite")
    t = data[:, cols["t[s]"]]
    if t[0] != 0.0:
        raise InputError(f"--reference {path}: line 2: the first time must be 0, got {t[0]:g} s")
    bad = np.nonzero(np.diff(t) <= 0)[0]
    if len(bad):
        raise InputError(f"--reference {path}: line {bad[0] + 3}: times must increase strictly")
    if t[-1] > DURATION_MAX_S:
        raise InputError(f"--reference {path}: lasts {t[-1]:g} s, more than the longest run ({DURATION_MAX_S:g} s)")
    how, parts = {}, []
    for j in range(nq):
        ax = AXES[j]
        names = [f"{ax}{d}[{u}]" for d, u in zip(DERIVS, UNITS)]
        given = [n in cols for n in names[1:]]
        if all(given):
            parts.append(("given", [data[:, cols[n]] * RAD for n in names]))
            how[ax] = "given"
        elif any(given):
            raise InputError(
                f"--reference {path}: {ax} has some derivative columns but not all three "
                f"({', '.join(names[1:])}): give all or none"
            )
        else:
            sp, sigma = _spline(t, data[:, cols[names[0]]])
            parts.append(("spline", sp))
            how[ax] = f"quintic smoothing spline (noise {sigma:.2g} deg)"

    def reference(tq):
        tq = np.asarray(tq, float)
        out = np.empty((4,) + tq.shape + (nq,))
        for j, (kind, p) in enumerate(parts):
            for n in range(4):
                out[n, ..., j] = np.interp(tq, t, p[n]) if kind == "given" else p(np.clip(tq, 0.0, t[-1]), n) * RAD
        return out

    sc = Scenario(
        "reference", float(t[-1]), reference, description=f"user reference {path} ({len(t)} rows, {t[-1]:g} s)"
    )
    line = "derivatives: " + "; ".join(f"{ax} {h}" for ax, h in how.items())
    why = limit_violation(sc, si)
    if why and not clamp:
        raise InputError(f"--reference {path}: {why}; give --clamp to let the controller clamp it instead")
    if why:
        line += (
            f"; --clamp: {why.split(' (the controller')[0]}: the controller clamps it (status REFERENCE_CLAMPED "
            "counts the samples) and the indexes compare with the reference asked for"
        )
    return UserReference(sc, how, len(t)), line


def from_options(a, si: dict, say=print):
    """The scenario of the reference options (options.add_reference_arguments: `simulate`, `pil`): a name of the
    paper's, an envelope scenario, a sine of a given frequency or a user's CSV; InputError when its reference
    would be clamped (unless --clamp, for a CSV)."""
    if a.reference:
        ref, line = load(a.reference, si, clamp=a.clamp)
        say(f"reference {a.reference}: {ref.n_rows} rows, {ref.scenario.duration:g} s; {line}")
        return ref.scenario
    if a.clamp:
        raise InputError("--clamp applies to --reference F.csv (the built-in scenarios stay within the limits)")
    if a.amplitude is not None and len(a.amplitude) != si["derived"]["n_q"]:
        raise InputError(f"--amplitude: expected {si['derived']['n_q']} values (deg, one per controlled axis)")
    if a.scenario in FAST_NAMES:
        if a.frequency is not None:
            raise InputError(f"--frequency applies to the sine, not {a.scenario}")
        sc = fast_scenario(a.scenario, si, a.amplitude, a.rise)
    elif a.scenario == "sine" and a.frequency is not None:
        sc = sine_at(si, a.frequency, a.amplitude)
    else:
        if a.frequency is not None or a.amplitude is not None:
            raise InputError(f"--frequency and --amplitude apply to sine (with --frequency), {', '.join(FAST_NAMES)}")
        check_reference(a.scenario, a.period, si)
        return a.scenario
    why = limit_violation(sc, si)
    if why:
        raise InputError(f"{a.scenario}: {why}")
    return sc
