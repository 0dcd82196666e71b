"""The CLI's option types: every value is checked where it is parsed, before any work.

Each type is an argparse ``type=`` callable; a bad value raises ``argparse.ArgumentTypeError``, which
`Parser.error` prints as one line naming the command, the option and the reason, and the command
exits with status 2 having written nothing. Output paths are checked for a writable folder up front;
the files themselves are written atomically (`write_atomic`, `atomic_path`), so a run that fails
half-way leaves no partial output.
"""

from __future__ import annotations

import argparse
import math
import os
import stat
import tempfile
from contextlib import contextmanager
from pathlib import Path

#: the longest simulated run a command accepts, s (the loop's arrays are preallocated per sample)
DURATION_MAX_S = 3600.0
#: the largest count of anything (draws, states, calls, evaluations) a command accepts
COUNT_MAX = 10_000_000


class Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line (no usage block) with exit status 2."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: {message}\n")


def count(lo: int = 1, hi: int = COUNT_MAX):
    """An integer in [lo, hi]: a count where lo = 1 means that zero would be nothing to do."""

    def parse(text: str) -> int:
        try:
            v = int(text, 10)
        except (TypeError, ValueError):
            raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None
        if not lo <= v <= hi:
            what = f"at least {lo}" if v < lo else f"at most {hi}"
            raise argparse.ArgumentTypeError(f"must be {what}, got {v}")
        return v

    parse.__name__ = "count"
    return parse


#: a seed for numpy's and CMA-ES's generators
seed = count(0, 2**32 - 1)
seed.__name__ = "seed"


def real(lo: float | None = None, hi: float | None = None, *, lo_open: bool = True, unit: str = ""):
    """A finite number in (lo, hi] (or [lo, hi] with lo_open=False); None: unbounded on that side."""

    def parse(text: str) -> float:
        try:
            v = float(text)
        except (TypeError, ValueError):
            raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
        u = f" {unit}" if unit else ""
        if not math.isfinite(v):
            raise argparse.ArgumentTypeError(f"must be finite, got {text}")
        if lo is not None and (v <= lo if lo_open else v < lo):
            raise argparse.ArgumentTypeError(f"must be {'above' if lo_open else 'at least'} {lo:g}{u}, got {v:g}")
        if hi is not None and v > hi:
            raise argparse.ArgumentTypeError(f"must be at most {hi:g}{u}, got {v:g}")
        return v

    parse.__name__ = "number"
    return parse


#: the shortest duration a command accepts, s (below a controller sample nothing would happen)
DURATION_MIN_S = 1e-3
#: a duration of a simulated run, s
duration = real(DURATION_MIN_S, DURATION_MAX_S, lo_open=False, unit="s")


def real_list(lo: float | None = None, hi: float | None = None, *, lo_open: bool = True):
    """A non-empty comma-separated list of finite numbers, each in (lo, hi]."""
    one = real(lo, hi, lo_open=lo_open)

    def parse(text: str) -> list[float]:
        items = [s.strip() for s in str(text).split(",")]
        if not text or any(not s for s in items):
            raise argparse.ArgumentTypeError(f"expected comma-separated numbers, got {text!r}")
        return [one(s) for s in items]

    parse.__name__ = "numbers"
    return parse


def names(choices, *, allow_all: bool = False, allow_none: bool = False):
    """A non-empty comma-separated list of distinct names from ``choices`` (in the order given);
    'all' (where allowed) is every choice, 'none' (where allowed) the empty list. ``choices`` None: any names, whose
    meaning the command checks (where it needs the config)."""
    choices = tuple(choices) if choices is not None else None
    expected = f"names from {', '.join(choices)}" if choices is not None else "names"

    def parse(text: str) -> list[str]:
        t = str(text).strip()
        if allow_all and t == "all":
            return list(choices)
        if allow_none and t == "none":
            return []
        items = [s.strip() for s in t.split(",")]
        if not t or any(not s for s in items):
            raise argparse.ArgumentTypeError(f"expected comma-separated {expected}, got {text!r}")
        bad = [s for s in items if choices is not None and s not in choices]
        if bad:
            raise argparse.ArgumentTypeError(f"unknown {', '.join(map(repr, bad))} (known: {', '.join(choices)})")
        if len(set(items)) != len(items):
            raise argparse.ArgumentTypeError(f"a name is given twice in {text!r}")
        return items

    parse.__name__ = "names"
    return parse


def _writable_folder(p: Path) -> None:
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.is_dir():
        raise argparse.ArgumentTypeError(f"{str(p)!r}: folder {str(parent)!r} does not exist")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise argparse.ArgumentTypeError(f"{str(p)!r}: folder {str(parent)!r} is not writable")


def out_file(*suffixes: str):
    """A file to write: its folder exists and is writable, it is not a folder, it ends with one of ``suffixes``."""

    def parse(text: str) -> str:
        if not text:
            raise argparse.ArgumentTypeError("expected a file name, got ''")
        p = Path(text)
        if p.is_dir():
            raise argparse.ArgumentTypeError(f"{text!r} is a folder, not a file")
        if suffixes and p.suffix.lower() not in suffixes:
            raise argparse.ArgumentTypeError(f"{text!r}: expected a {' or '.join(suffixes)} file")
        _writable_folder(p)
        return text

    parse.__name__ = "output file"
    return parse


def out_dir(text: str) -> str:
    """A folder to write (made if missing): not a file; its nearest existing ancestor is a writable folder."""
    if not text:
        raise argparse.ArgumentTypeError("expected a folder name, got ''")
    p = Path(text)
    if p.exists() and not p.is_dir():
        raise argparse.ArgumentTypeError(f"{text!r} is a file, not a folder")
    q = p.resolve()
    while not q.exists():
        q = q.parent
    if not q.is_dir() or not os.access(q, os.W_OK | os.X_OK):
        raise argparse.ArgumentTypeError(f"{text!r}: folder {str(q)!r} is not writable")
    return text


def in_file(text: str) -> str:
    """A file to read: it exists, is a file and is readable."""
    p = Path(text)
    if not text or not p.exists():
        raise argparse.ArgumentTypeError(f"{text!r}: cannot read (no such file)")
    if not p.is_file():
        raise argparse.ArgumentTypeError(f"{text!r}: cannot read (a folder, not a file)")
    if not os.access(p, os.R_OK):
        raise argparse.ArgumentTypeError(f"{text!r}: cannot read (permission denied)")
    return text


def gen_dir(text: str) -> str:
    """A generated folder (``pmpm-codegen generate --out``): it holds a manifest.json."""
    p = Path(text)
    if not text or not p.is_dir():
        raise argparse.ArgumentTypeError(
            f"{text!r} is not a folder (make one with `pmpm-codegen generate --out {text or 'DIR'}`)"
        )
    if not (p / "manifest.json").is_file():
        raise argparse.ArgumentTypeError(
            f"{text!r} holds no manifest.json: not a generated folder (`pmpm-codegen generate --out`)"
        )
    return text


def device(text: str) -> str:
    """A serial device (or pseudo-terminal) that exists and may be opened for reading and writing."""
    p = Path(text)
    if not text or not p.exists():
        raise argparse.ArgumentTypeError(f"{text!r} does not exist")
    if not stat.S_ISCHR(p.stat().st_mode):
        raise argparse.ArgumentTypeError(f"{text!r} is not a serial device (a character device such as /dev/ttyUSB0)")
    if not os.access(p, os.R_OK | os.W_OK):
        raise argparse.ArgumentTypeError(f"{text!r} cannot be opened for reading and writing")
    return text


def scheduler(text: str) -> str:
    """A Dask scheduler address, ``tcp://HOST:PORT`` (or another of Dask's protocols)."""
    proto, sep, rest = str(text).partition("://")
    host, _, port = rest.rpartition(":")
    if (
        not sep
        or proto not in ("tcp", "tls", "inproc", "ws", "wss", "ucx")
        or (proto != "inproc" and not (host and port.isdigit()))
    ):
        raise argparse.ArgumentTypeError(f"expected a scheduler address such as tcp://127.0.0.1:8786, got {text!r}")
    return text


# --- atomic output ------------------------------------------------------------------------------

_UMASK = os.umask(0)
os.umask(_UMASK)


@contextmanager
def atomic_path(path):
    """Yield a temporary path beside ``path``; on success it is renamed onto ``path``, on failure removed.

    The temporary name keeps the suffix, so writers that pick a format by it (matplotlib) still do.
    """
    path = Path(path)
    fd, tmp = tempfile.mkstemp(
        prefix=f".{path.name}.", suffix=path.suffix, dir=path.parent if str(path.parent) else "."
    )
    os.close(fd)
    try:
        yield Path(tmp)
        os.chmod(tmp, 0o666 & ~_UMASK)  # as a plain open() would have made it (mkstemp makes 0600)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


def write_atomic(path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file and a rename: never a partial file."""
    with atomic_path(path) as tmp:
        tmp.write_text(text)


def add_reference_arguments(p, scenarios: tuple[str, ...], period_help: str) -> None:
    """The reference options of `simulate` and `pil` (read by sim.references.from_options): a scenario of the
    paper's or the envelope's (``scenarios``), a sine of any frequency and amplitude, a fast step's rise, a user's
    CSV."""
    p.add_argument(
        "--scenario",
        choices=scenarios,
        default="step",
        help="experiment: the paper's (step, sine, dither, disturbance) or the envelope's fast motion "
        "(fast-step, multisine 0.25 - 2 Hz, chirp 0.05 - 2 Hz) (default: step)",
    )
    p.add_argument("--period", type=real(0.0, DURATION_MAX_S / 2, unit="s"), default=20.0, help=period_help)
    p.add_argument(
        "--frequency",
        type=real(0.0, 50.0, unit="Hz"),
        default=None,
        help="sine of this frequency, faded in from rest, at --amplitude or the largest the envelope allows",
    )
    p.add_argument(
        "--amplitude",
        type=real_list(-60.0, 60.0),
        default=None,
        metavar="ROLL,PITCH",
        help="amplitudes of --frequency's sine or the goal of fast-step, deg (default: envelope.amplitude_deg)",
    )
    p.add_argument(
        "--rise", type=real(0.01, 60.0, unit="s"), default=0.5, help="rise time of fast-step, s (default: 0.5)"
    )
    p.add_argument(
        "--reference",
        type=in_file,
        default=None,
        metavar="F.csv",
        help="a trajectory of your own: CSV with t[s], roll[deg], pitch[deg] and optionally roll_dot[deg/s], "
        "roll_ddot[deg/s^2], roll_dddot[deg/s^3] (the same for pitch); derivatives left out are computed "
        "by a quintic smoothing spline",
    )
    p.add_argument(
        "--clamp",
        action="store_true",
        help="clamp a --reference beyond the workspace or the envelope instead of refusing it "
        "(the indexes still compare with the reference asked for)",
    )
