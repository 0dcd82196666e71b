"""The identification logs: CSV, one header row naming each column and its unit as ``name[unit]``.

Lines starting with ``#`` before the header are comments (what wrote the log, the plant, the seed).
Pressures are gauge (Pa above atmosphere), as everywhere in the project. Formats:

static muscle test (one muscle on a test bench, held at a length, pressurised, force measured):
    contraction[-] (or length[m], muscle length, contraction = 1 - length / L0), pressure[Pa], force[N]
valve flow test (one valve between two regulated pressures, a flow meter downstream):
    p_up[Pa], p_down[Pa], duty[-], mass_flow[kg/s]
rig log (the board's telemetry, one row per controller sample):
    t[s], sample[-], roll[rad], pitch[rad], p1[Pa], p2[Pa], p3[Pa],
    u_in1[-], u_in2[-], u_in3[-], u_out1[-], u_out2[-], u_out3[-], status[-]
    and optionally roll_ref[rad], pitch_ref[rad] (the reference)

`read` checks a log against its format and raises InputError with one line naming the file and the
column, row or reason: a missing column, a wrong unit, a non-numeric or NaN entry, too few rows. (In a
rig log, a non-finite reading is accepted in a sample whose status marks it rejected: the board saw
the sensor fault too, and the fit leaves those samples out.)
"""

from __future__ import annotations

import csv
import io
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import shared
from ..errors import InputError

#: kind -> (required columns (name, unit), alternatives {name: (unit, replaces)}, optional columns, minimum rows)
FORMATS = {
    "static": {
        "required": [("pressure", "Pa"), ("force", "N")],
        "one_of": [[("contraction", "-"), ("length", "m")]],
        "optional": [],
        "min_rows": 20,
    },
    "flow": {
        "required": [("p_up", "Pa"), ("p_down", "Pa"), ("duty", "-"), ("mass_flow", "kg/s")],
        "one_of": [],
        "optional": [],
        "min_rows": 10,
    },
    "rig": {
        "required": [
            ("t", "s"),
            ("sample", "-"),
            ("roll", "rad"),
            ("pitch", "rad"),
            ("p1", "Pa"),
            ("p2", "Pa"),
            ("p3", "Pa"),
            ("u_in1", "-"),
            ("u_in2", "-"),
            ("u_in3", "-"),
            ("u_out1", "-"),
            ("u_out2", "-"),
            ("u_out3", "-"),
            ("status", "-"),
        ],
        "one_of": [],
        "optional": [("roll_ref", "rad"), ("pitch_ref", "rad")],
        "min_rows": 400,
    },
}

#: PMPM_STATUS_REJECTED of the controller (pmpm_controller.h): the sample's readings were refused
REJECTED = shared.REJECTED

_HEAD = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_]*)\s*\[([^\]]*)\]\s*$")


@dataclass
class Log:
    kind: str
    path: str
    columns: dict[str, np.ndarray]  # name -> values (float)
    comments: list[str]

    def __getitem__(self, name: str) -> np.ndarray:
        return self.columns[name]

    def __contains__(self, name: str) -> bool:
        return name in self.columns

    def __len__(self) -> int:
        return len(next(iter(self.columns.values())))


def header(kind: str, with_optional: bool = True) -> list[str]:
    f = FORMATS[kind]
    cols = list(f["required"]) + [alts[0] for alts in f["one_of"]] + (list(f["optional"]) if with_optional else [])
    return [f"{n}[{u}]" for n, u in cols]


def write(path, kind: str, columns: dict, comments: list[str] = ()) -> Path:
    """Write a log of ``kind``: ``columns`` {name: array} in the format's order (units from FORMATS)."""
    f = FORMATS[kind]
    units = dict(f["required"] + f["optional"] + [c for alts in f["one_of"] for c in alts])
    names = [n for n in units if n in columns]
    missing = [n for n, _ in f["required"] if n not in columns]
    if missing:
        raise ValueError(f"{kind} log: missing {missing}")
    arrays = [np.asarray(columns[n], float) for n in names]
    buf = io.StringIO()
    for c in comments:
        buf.write(f"# {c}\n")
    w = csv.writer(buf, lineterminator="\n")
    w.writerow([f"{n}[{units[n]}]" for n in names])
    ints = {"sample", "status"}
    for row in zip(*arrays):
        w.writerow([str(int(v)) if n in ints else repr(float(v)) for n, v in zip(names, row)])
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(buf.getvalue())
    tmp.replace(path)
    return path


def read(path, kind: str) -> Log:
    """Read and check a log of ``kind`` (static, flow, rig); InputError naming the file and the problem."""
    path = Path(path)
    name = str(path)
    f = FORMATS[kind]
    try:
        text = path.read_text()
    except OSError as e:
        raise InputError(f"{name}: cannot read the {kind} log ({e.strerror or e})") from None
    lines = text.splitlines()
    comments, k = [], 0
    while k < len(lines) and (lines[k].startswith("#") or not lines[k].strip()):
        if lines[k].startswith("#"):
            comments.append(lines[k][1:].strip())
        k += 1
    if k == len(lines):
        raise InputError(f"{name}: empty {kind} log (no header row)")
    rows = list(csv.reader(lines[k:]))
    head = rows[0]
    cols: dict[str, tuple[int, str]] = {}
    for i, h in enumerate(head):
        m = _HEAD.match(h)
        if not m:
            raise InputError(
                f"{name}: header column {i + 1} {h.strip()!r} is not name[unit] (expected e.g. {header(kind)[0]})"
            )
        cols[m.group(1)] = (i, m.group(2).strip())

    def take(col, unit):
        i, got = cols[col]
        if got != unit:
            raise InputError(f"{name}: column {col} is in [{got}], expected [{unit}]")
        return i

    index: dict[str, int] = {}
    for col, unit in f["required"]:
        if col not in cols:
            raise InputError(
                f"{name}: missing column {col}[{unit}] (a {kind} log has {', '.join(header(kind, False))})"
            )
        index[col] = take(col, unit)
    for alts in f["one_of"]:
        found = [(c, u) for c, u in alts if c in cols]
        if not found:
            raise InputError(f"{name}: missing column {' or '.join(f'{c}[{u}]' for c, u in alts)}")
        for c, u in found:
            index[c] = take(c, u)
    for col, unit in f["optional"]:
        if col in cols:
            index[col] = take(col, unit)
    data = rows[1:]
    while data and not any(x.strip() for x in data[-1]):
        data.pop()
    values = {c: np.empty(len(data)) for c in index}
    for r, row in enumerate(data):
        line = k + 2 + r
        if len(row) != len(head):
            raise InputError(f"{name}: line {line} has {len(row)} fields, the header {len(head)}")
        for c, i in index.items():
            try:
                v = float(row[i])
            except ValueError:
                raise InputError(f"{name}: line {line}, column {c}: {row[i].strip()!r} is not a number") from None
            values[c][r] = v
    if kind == "rig" and "status" in values:  # a reading the controller rejected may be non-finite (a sensor fault)
        rejected = (values["status"].astype(np.int64) & REJECTED) != 0
    else:
        rejected = np.zeros(len(data), bool)
    for c, v in values.items():
        bad = ~np.isfinite(v) & ~(rejected & (c not in ("t", "sample", "status")))
        if bad.any():
            r = int(np.argmax(bad))
            raise InputError(
                f"{name}: line {k + 2 + r}, column {c}: {data[r][index[c]].strip()} (NaN or infinite values "
                "are accepted only in a rig log's samples its status marks rejected)"
            )
    if len(data) < f["min_rows"]:
        raise InputError(f"{name}: {len(data)} rows, a {kind} log needs at least {f['min_rows']}")
    if kind == "rig":
        dt = np.diff(values["t"])
        if np.any(dt <= 0):
            raise InputError(f"{name}: column t must increase (line {k + 3 + int(np.argmax(dt <= 0))})")
        if np.max(np.abs(dt - np.median(dt))) > 0.01 * np.median(dt):
            raise InputError(f"{name}: column t is not uniformly sampled (rows must be consecutive controller samples)")
    return Log(kind, name, values, comments)


def rig_log_columns(log) -> dict:
    """The rig log (logs.FORMATS["rig"]) of a simulator run: what the board's telemetry sends per sample,
    the angles and pressures as the controller read them."""
    return {
        "t": log.t,
        "sample": np.arange(len(log.t)),
        "roll": log.y[:, 0],
        "pitch": log.y[:, 1],
        **{f"p{i + 1}": log.p_meas[:, i] for i in range(3)},
        **{f"u_in{i + 1}": log.duty[:, i] for i in range(3)},
        **{f"u_out{i + 1}": log.duty[:, 3 + i] for i in range(3)},
        "status": log.status,
        "roll_ref": log.yd[:, 0],
        "pitch_ref": log.yd[:, 1],
    }
