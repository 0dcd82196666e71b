"""The field kinds of a strict TOML schema (numbers, integers, vectors, matrices, intervals, choices, strings,
booleans, sub-tables, with their units and range checks) and the strict reading of a document against a schema:
an unknown section or key, a missing key, a wrong type or shape, a non-finite number or a value outside its range
raises `ConfigError` naming the field (``section.key``, ``section.table.key``) and the reason. Used by the
controller's config (config.py), the plant's (sim/plant_config.py) and the board file (boardfile/load.py)."""

from __future__ import annotations

import math
import tomllib
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from .errors import ConfigError


def _num(field: str, v: Any) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise ConfigError(field, f"expected a number, got {type(v).__name__} {v!r}")
    x = float(v)
    if not math.isfinite(x):
        raise ConfigError(field, f"must be finite, got {v!r}")
    return x


def parse_vector(field: str, v: Any, n: int) -> list[float]:
    if not isinstance(v, list):
        raise ConfigError(field, f"expected a list of {n} numbers, got {type(v).__name__}")
    if len(v) != n:
        raise ConfigError(field, f"expected {n} values, got {len(v)}")
    return [_num(f"{field}[{i}]", x) for i, x in enumerate(v)]


def _mat(field: str, v: Any, n: int, m: int) -> list[list[float]]:
    if not isinstance(v, list) or len(v) != n:
        raise ConfigError(field, f"expected a {n}x{m} matrix (list of {n} rows)")
    return [parse_vector(f"{field}[{i}]", row, m) for i, row in enumerate(v)]


def _range(field: str, v: Any) -> list[float]:
    lo, hi = parse_vector(field, v, 2)
    if not lo < hi:
        raise ConfigError(field, f"lower bound {lo:g} must be below upper bound {hi:g}")
    return [lo, hi]


@dataclass(frozen=True)
class Field:
    """One configuration key: how to parse it, its unit, an optional check, optionality."""

    parse: Callable[[str, Any, int], Any]  # (field, value, n_q) -> parsed
    unit: str
    check: Callable[[Any], str | None] | None = None  # returns a reason when invalid
    optional: bool = False


def number(unit: str, check=None, optional=False) -> Field:
    return Field(lambda f, v, nq: _num(f, v), unit, check, optional)


def integer(unit: str, check=None) -> Field:
    def parse(f, v, nq):
        if isinstance(v, bool) or not isinstance(v, int):
            raise ConfigError(f, f"expected an integer, got {type(v).__name__} {v!r}")
        return v

    return Field(parse, unit, check)


def vector(n: int | str, unit: str, check=None, optional=False) -> Field:
    """A vector of ``n`` numbers; ``n`` may be 'nq' (number of task channels) or 'nch' (3)."""

    def parse(f, v, nq):
        size = {"nq": nq, "nch": 3}.get(n, n) if isinstance(n, str) else n
        return parse_vector(f, v, size)

    return Field(parse, unit, check, optional)


def matrix(n: int, m: int, unit: str, check=None) -> Field:
    return Field(lambda f, v, nq: _mat(f, v, n, m), unit, check)


def interval(unit: str, check=None) -> Field:
    return Field(lambda f, v, nq: _range(f, v), unit, check)


def intervals(n: int, unit: str, check=None) -> Field:
    def parse(f, v, nq):
        if not isinstance(v, list) or len(v) != n:
            raise ConfigError(f, f"expected {n} [lower, upper] pairs")
        return [_range(f"{f}[{i}]", x) for i, x in enumerate(v)]

    return Field(parse, unit, check)


def choice(options: tuple[str, ...], optional=False) -> Field:
    def parse(f, v, nq):
        if not isinstance(v, str):
            raise ConfigError(f, f"expected a string, got {type(v).__name__}")
        if v not in options:
            raise ConfigError(f, f"must be one of {', '.join(options)}, got {v!r}")
        return v

    return Field(parse, "-", optional=optional)


def positive(x):
    vals = x if isinstance(x, list) else [x]
    flat = [y for v in vals for y in (v if isinstance(v, list) else [v])]
    return None if all(y > 0 for y in flat) else "must be positive"


def non_negative(x):
    vals = x if isinstance(x, list) else [x]
    return None if all(y >= 0 for y in vals) else "must not be negative"


def between(lo: float, hi: float, *, closed: bool = False):
    def check(x):
        vals = x if isinstance(x, list) else [x]
        ok = all((lo <= y <= hi) if closed else (lo < y < hi) for y in vals)
        br = "[]" if closed else "()"
        return None if ok else f"must lie in {br[0]}{lo:g}, {hi:g}{br[1]}"

    return check


def parse_toml_text(text: bytes | str, source: str = "<config>") -> dict:
    if isinstance(text, bytes):
        try:
            text = text.decode("utf-8")
        except UnicodeDecodeError as e:
            raise ConfigError(source, f"not UTF-8 text (byte {e.start}: {e.reason})") from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise ConfigError(source, f"not valid TOML: {e}") from None


def validate_tables(doc: dict, schema: dict[str, dict[str, Field]], n_q: int = 2) -> dict:
    """Check every section and key of ``doc`` against ``schema``; return the parsed values."""
    if not isinstance(doc, dict):
        raise ConfigError("<config>", "top level must be a table")
    for sec in doc:
        if sec not in schema:
            raise ConfigError(sec, f"unknown section (known: {', '.join(schema)})")
    out: dict[str, dict] = {}
    for sec, fields in schema.items():
        if sec not in doc:
            raise ConfigError(sec, "missing section")
        table = doc[sec]
        if not isinstance(table, dict):
            raise ConfigError(sec, f"must be a table, got {type(table).__name__}")
        out[sec] = validate_keys(sec, table, fields, n_q)
    return out


def boolean(optional=False) -> Field:
    def parse(f, v, nq):
        if not isinstance(v, bool):
            raise ConfigError(f, f"expected true or false, got {v!r}")
        return v

    return Field(parse, "-", optional=optional)


def text(check=None) -> Field:
    """A string (a name); ``check`` returns a reason when it is not one the schema takes."""

    def parse(f, v, nq):
        if not isinstance(v, str) or not v.strip():
            raise ConfigError(f, f"expected a non-empty string, got {type(v).__name__} {v!r}")
        return v

    return Field(parse, "-", check)


def table(fields: dict[str, Field], optional=False) -> Field:
    """A sub-table with its own keys (``[section.name]`` in TOML), read as strictly as a section: an unknown or
    missing key, or a bad value, names ``section.name.key``."""

    def parse(f, v, nq):
        if not isinstance(v, dict):
            raise ConfigError(f, f"must be a table, got {type(v).__name__}")
        return validate_keys(f, v, fields, nq)

    return Field(parse, "table", optional=optional)


def validate_keys(name: str, table: dict, fields: dict[str, Field], n_q: int = 2) -> dict:
    """The keys of one table (named ``name``) against ``fields``; the parsed values."""
    for key in table:
        if key not in fields:
            raise ConfigError(f"{name}.{key}", f"unknown key (known: {', '.join(fields)})")
    out = {}
    for key, fld in fields.items():
        field = f"{name}.{key}"
        if key not in table:
            if fld.optional:
                continue
            raise ConfigError(field, f"missing key ({fld.unit})")
        val = fld.parse(field, table[key], n_q)
        if fld.check is not None:
            reason = fld.check(val)
            if reason:
                raise ConfigError(field, reason)
        out[key] = val
    return out
