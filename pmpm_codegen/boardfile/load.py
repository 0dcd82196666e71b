"""The board file read strictly (pmpm_codegen/fields.py's kinds) and checked against the STM32F405's facts
(stm32f405.py): a board that cannot work raises `ConfigError` whose one line names the board file, the field and
the reason. Reference of the format: docs/user-guide/firmware.md, "The board file"."""

from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

from .. import resources
from ..errors import ConfigError
from ..fields import (
    Field,
    between,
    boolean,
    choice,
    integer,
    interval,
    number,
    parse_toml_text,
    positive,
    table,
    text,
    validate_keys,
)
from . import stm32f405 as chip

#: the valves in the order of the duties (pmpm_hal.h: duty[0..2] inlet, duty[3..5] outlet of muscle 0..2)
VALVES = ("inlet_0", "inlet_1", "inlet_2", "outlet_0", "outlet_1", "outlet_2")
#: the muscles, in the order of the pressures
MUSCLES = ("muscle_0", "muscle_1", "muscle_2")
#: the posture's axes, in the order of theta (roll and pitch measured; yaw optional: 0 when not measured)
AXES = ("roll", "pitch", "yaw")
INTERFACES = ("link", "encoder")
_PIN = re.compile(r"^P([A-E])(1[0-5]|[0-9])$")


def _pin(x: str) -> str | None:
    return None if _PIN.match(x) else f"{x!r} is not a pin name of ports A..E (PA0 .. PE15)"


def _timer(x: str) -> str | None:
    return None if x in chip.TIMERS else f"{x!r} is not a timer the HAL drives ({', '.join(chip.TIMERS)})"


def _channel(x: int) -> str | None:
    return None if 1 <= x <= chip.TIMER_CHANNELS else f"must be a channel 1 .. {chip.TIMER_CHANNELS}, got {x}"


def _adc_channel(x: int) -> str | None:
    return None if x in chip.ADC1_PINS else f"must be an external ADC1 channel 0 .. {max(chip.ADC1_PINS)}, got {x}"


def _resolution(x: int) -> str | None:
    ok = ", ".join(str(b) for b in chip.ADC_RESOLUTIONS)
    return None if x in chip.ADC_RESOLUTIONS else f"must be one of the ADC's resolutions {ok} bits, got {x}"


TRANSDUCER = {
    "range": interval("Pa gauge"),
    "output": interval("V"),
    "divider": number("-", lambda x: None if 0.0 < x <= 1.0 else "must lie in (0, 1] (a resistive divider)"),
}
VALVE = {"timer": text(_timer), "channel": integer("-", _channel), "pin": text(_pin)}
ENCODER = {
    "timer": text(_timer),
    "ch1_pin": text(_pin),
    "ch2_pin": text(_pin),
    "counts_per_revolution": number("counts/rev", positive),
    "invert": boolean(),
}
SCHEMA: dict[str, dict[str, Field]] = {
    "board": {"name": text(), "part": choice((chip.PART,)), "package": choice(tuple(chip.PACKAGES))},
    "valves": {v: table(VALVE) for v in VALVES},
    "pressure": {
        "reference_voltage": number("V", between(*chip.ADC_VREF_RANGE, closed=True)),
        "resolution_bits": integer("bit", _resolution),
        "transducer": table(TRANSDUCER),
        # a muscle's own transducer, when it is not [pressure.transducer]
        **{
            m: table({"channel": integer("-", _adc_channel), "pin": text(_pin), "transducer": table(TRANSDUCER, True)})
            for m in MUSCLES
        },
    },
    # [angles]: interface, then per axis a table when the interface is "encoder" (yaw optional)
    "angles": {"interface": choice(INTERFACES)},
}
ENCODER_AXES = {"roll": table(ENCODER), "pitch": table(ENCODER), "yaw": table(ENCODER, optional=True)}
#: sections a board file may leave out: [shutoff], the GPIO output that drives the supply shut-off valve (config
#: [shutoff]): high energises a normally closed valve (supply open), low (and an undriven pin, from reset to init)
#: shuts it
OPTIONAL_SCHEMA: dict[str, dict[str, Field]] = {"shutoff": {"pin": text(_pin)}}


@dataclass(frozen=True)
class Board:
    """A checked board file: its parsed tables (``data``), where it came from and the sha256 of its bytes."""

    data: dict
    source: str
    sha256: str

    @property
    def name(self) -> str:
        return self.data["board"]["name"]

    def manifest(self) -> dict:
        """What generated/manifest.json records of it (the file's name, not its path: the same on every machine)."""
        return {"file": Path(self.source).name, "sha256": self.sha256, **self.data}


def default_board_path() -> Path:
    """configs/boards/netduinoplus2.toml beside the default config (a checkout's, else the package's copy)."""
    return resources.path("configs") / "boards" / "netduinoplus2.toml"


def load_board(path: str | Path | None = None) -> Board:
    """Read and check the board file ``path`` (default: `default_board_path`); ConfigError naming the file."""
    path = Path(path) if path is not None else default_board_path()
    raw = path.read_bytes()
    try:
        data = check(parse_board(parse_toml_text(raw, "<board>")))
    except ConfigError as e:
        raise ConfigError(f"board file {path}: {e.field}", e.reason) from None
    return Board(data, str(path), hashlib.sha256(raw).hexdigest())


def parse_board(doc: dict) -> dict:
    """The document's tables, each key of the kind the schema says (ConfigError naming ``section.key``)."""
    if not isinstance(doc, dict):
        raise ConfigError("<board>", "top level must be a table")
    for sec in doc:
        if sec not in SCHEMA and sec not in OPTIONAL_SCHEMA:
            raise ConfigError(sec, f"unknown section (known: {', '.join([*SCHEMA, *OPTIONAL_SCHEMA])})")
    for sec in SCHEMA:
        if sec not in doc:
            raise ConfigError(sec, "missing section")
        if not isinstance(doc[sec], dict):
            raise ConfigError(sec, f"must be a table, got {type(doc[sec]).__name__}")
    out = {sec: validate_keys(sec, doc[sec], SCHEMA[sec]) for sec in ("board", "valves", "pressure")}
    angles = doc["angles"]
    iface = validate_keys("angles", {k: v for k, v in angles.items() if k == "interface"}, SCHEMA["angles"])
    fields = {**SCHEMA["angles"], **(ENCODER_AXES if iface["interface"] == "encoder" else {})}
    out["angles"] = validate_keys("angles", angles, fields)
    for sec, keys in OPTIONAL_SCHEMA.items():
        if sec in doc:
            if not isinstance(doc[sec], dict):
                raise ConfigError(sec, f"must be a table, got {type(doc[sec]).__name__}")
            out[sec] = validate_keys(sec, doc[sec], keys)
    return out


def _function(pin: str) -> str:
    f = chip.pin_functions(pin)
    return f"{pin} carries {', '.join(f)}" if f else f"{pin} carries none of these timers' channels nor an ADC input"


def check(b: dict) -> dict:
    """The board against the chip: every pin in the package and able to do what it is given, no pin, timer channel
    or ADC channel used twice, no encoder on a timer that drives valves, the transducer's output inside the ADC's
    range. ConfigError naming the field; returns ``b``."""
    package = b["board"]["package"]
    owner: dict[str, str] = dict(chip.RESERVED_PINS)  # pin -> what uses it
    channels: dict[tuple[str, int], str] = {}  # (timer, channel) -> the field that uses it

    def take_pin(field: str, pin: str) -> None:
        if pin not in chip.PACKAGES[package]:
            raise ConfigError(field, f"{pin} is not a pin of the {package} package (board.package)")
        if pin in owner:
            raise ConfigError(field, f"{pin} is already {owner[pin]}")
        owner[pin] = field

    def take_channel(field: str, unit: str, ch: int) -> None:
        if (unit, ch) in channels:
            what = f"{unit} IN{ch}" if unit == "ADC1" else f"{unit} CH{ch}"
            raise ConfigError(field, f"{what} is already {channels[(unit, ch)]}")
        channels[(unit, ch)] = field

    def timer_pin(field: str, timer: str, ch: int, pin: str) -> None:
        if pin not in chip.TIMER_PINS[(timer, ch)]:
            on = ", ".join(chip.TIMER_PINS[(timer, ch)])
            raise ConfigError(field, f"{_function(pin)}, not {timer}_CH{ch} (which is on {on})")
        take_pin(field, pin)

    for v in VALVES:
        d = b["valves"][v]
        take_channel(f"valves.{v}.channel", d["timer"], d["channel"])
        timer_pin(f"valves.{v}.pin", d["timer"], d["channel"], d["pin"])
    pwm = {b["valves"][v]["timer"]: f"valves.{v}" for v in reversed(VALVES)}
    for m in MUSCLES:
        d = b["pressure"][m]
        if chip.ADC1_PINS[d["channel"]] != d["pin"]:
            raise ConfigError(
                f"pressure.{m}.pin",
                f"{_function(d['pin'])}, not ADC1_IN{d['channel']} (which is on {chip.ADC1_PINS[d['channel']]})",
            )
        take_channel(f"pressure.{m}.channel", "ADC1", d["channel"])
        take_pin(f"pressure.{m}.pin", d["pin"])
        _check_transducer(b["pressure"], m)
    for ax in AXES:
        d = b["angles"].get(ax)
        if d is None:
            continue
        t = d["timer"]
        if t in pwm:
            raise ConfigError(
                f"angles.{ax}.timer", f"{t} drives {pwm[t]} (PWM): its counter cannot also count an encoder"
            )
        for ch in chip.ENCODER_CHANNELS:
            take_channel(f"angles.{ax}.timer", t, ch)
            timer_pin(f"angles.{ax}.ch{ch}_pin", t, ch, d[f"ch{ch}_pin"])
        most = 2 ** (chip.TIMERS[t].bits - 1)
        if chip.TIMERS[t].bits < 32 and d["counts_per_revolution"] > 2 * most:
            raise ConfigError(
                f"angles.{ax}.counts_per_revolution",
                f"{d['counts_per_revolution']:g} counts per revolution overflow {t}'s 16-bit counter within half "
                f"a turn (read as a signed count: at most {2 * most})",
            )
    if "shutoff" in b:  # a GPIO output: any free pin of the package
        take_pin("shutoff.pin", b["shutoff"]["pin"])
    return b


def check_against_config(board: Board, si: dict) -> None:
    """A config that declares a supply shut-off valve ([shutoff]) needs the board file's pin for it; ConfigError
    naming the board file's field. (A board file's pin without the config's valve is left undriven.)"""
    if "shutoff" in si and "shutoff" not in board.data:
        raise ConfigError(
            f"board file {board.source}: shutoff.pin",
            "missing: the config declares a supply shut-off valve ([shutoff]); the board file must name the GPIO "
            "pin that drives it ([shutoff] pin = ..., e.g. configs/boards/netduinoplus2_shutoff.toml)",
        )


def transducer(p: dict, muscle: str) -> tuple[str, dict]:
    """(its field, the transducer) of a muscle: its own [pressure.muscle_N.transducer], else [pressure.transducer]."""
    if "transducer" in p[muscle]:
        return f"pressure.{muscle}.transducer", p[muscle]["transducer"]
    return "pressure.transducer", p["transducer"]


def _check_transducer(p: dict, muscle: str) -> None:
    """The muscle's transducer's output range through the divider inside the ADC's input range 0 .. VREF+."""
    field, t = transducer(p, muscle)
    vref = p["reference_voltage"]
    lo, hi = (v * t["divider"] for v in t["output"])
    if lo < 0.0 or hi > vref:
        raise ConfigError(
            f"{field}.output",
            f"{t['output'][0]:g} .. {t['output'][1]:g} V x divider {t['divider']:g} = {lo:g} .. {hi:g} V at the "
            f"ADC: outside its input range 0 .. {vref:g} V (pressure.reference_voltage)",
        )


def scaling(p: dict, muscle: str = MUSCLES[0]) -> tuple[float, float]:
    """(Pa per count, offset in counts) of a muscle's pressure: p = (counts - offset) * Pa per count, from the
    transducer's line p = p_lo + (v - v_lo) (p_hi - p_lo) / (v_hi - v_lo) at v = counts * VREF+ / (2^bits divider)
    (the ADC's ideal transfer, RM0090 13.3.2: 1 LSB = VREF+ / 2^bits); exact (fractions), one rounding each."""
    t = transducer(p, muscle)[1]
    (p_lo, p_hi), (v_lo, v_hi) = (map(Fraction, t["range"]), map(Fraction, t["output"]))
    volts_per_count = Fraction(p["reference_voltage"]) / (2 ** p["resolution_bits"] * Fraction(t["divider"]))
    pa_per_volt = (p_hi - p_lo) / (v_hi - v_lo)
    pa_per_count = pa_per_volt * volts_per_count
    offset = (v_lo * pa_per_volt - p_lo) / pa_per_count
    return float(pa_per_count), float(offset)
