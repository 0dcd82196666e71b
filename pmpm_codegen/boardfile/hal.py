"""The STM32F4 HAL template's context (templates/firmware/stm32f4/hal_stm32f4.c.j2) from a checked board file,
as generated/manifest.json records it (`Board.manifest`): the pins with their AF numbers, the PWM timers with their
channels, the ADC channels and the pressures' scaling, the encoders.

The C shapes follow the HAL as it was written for the Netduino Plus 2 before the board file (so the default
board renders it to the same machine code, tests/test_board.py): a run of more than two consecutive pins of one
port with one AF is configured in a loop, the analog pins of consecutive inputs in a loop over the muscles, a
timer whose four channels all drive valves is closed in a loop over its channels.
"""

from __future__ import annotations

import math
import textwrap

from . import stm32f405 as chip
from .load import AXES, MUSCLES, VALVES, scaling, transducer

#: pins in a run before it is configured in a loop
LOOP_RUN = 3


def _float_literal(x: float) -> str:
    """A C float literal of x (its shortest double repr, suffix f)."""
    s = repr(float(x))
    return (s if ("." in s or "e" in s) else s + ".0") + "f"


def _num(x: float) -> str:
    return f"{x:.0f}" if float(x).is_integer() else f"{x:g}"


def _pin(name: str) -> tuple[str, int]:
    return name[1], int(name[2:])


def _label(valve: str) -> str:
    return valve.replace("_", " ")


def _wrap(text: str, width: int = 104) -> list[str]:
    """Comment lines of ``text``, broken between its "; "-separated items where they fit (else inside one)."""
    lines: list[str] = []
    for item in text.split("; "):
        if lines and len(lines[-1]) + 2 + len(item) <= width:
            lines[-1] += "; " + item
        else:
            if lines:
                lines[-1] += ";"
            lines += textwrap.wrap(item, width, break_on_hyphens=False)
    return lines


def _pin_steps(pins: list[tuple[str, int, int, str]]) -> list[dict]:
    """gpio_af calls for (port, pin, af, what) in order: runs of LOOP_RUN or more consecutive pins of one port and
    AF as one loop (FIRST/LAST macros named after the port and the timer), the others one call each."""
    steps: list[dict] = []
    i = 0
    while i < len(pins):
        j = i + 1
        while (
            j < len(pins)
            and pins[j][0] == pins[i][0]
            and pins[j][2] == pins[i][2]
            and pins[j][1] == pins[j - 1][1] + 1
            and pins[j][3].split()[0] == pins[i][3].split()[0]
        ):
            j += 1
        run = pins[i:j]
        port, first, af, what = run[0]
        if len(run) >= LOOP_RUN:
            timer = what.split()[0]
            last = run[-1][1]
            chs = [w.split()[1] for *_, w in run]
            steps.append(
                {
                    "loop": True,
                    "port": port,
                    "af": af,
                    "first_macro": f"P{port}_{timer}_FIRST",
                    "last_macro": f"P{port}_{timer}_LAST",
                    "first": first,
                    "last": last,
                    "what": f"{timer} {chs[0]}..{chs[-1]}",
                    "macro_doc": f"P{port}{first}..P{port}{last}: {timer} {chs[0]}..{chs[-1]}",
                }
            )
        else:
            steps += [{"loop": False, "port": p, "pin": n, "af": a, "what": w} for p, n, a, w in run]
        i = j
    return steps


def hal_context(board: dict, shutoff: bool = False) -> dict:
    """The template's ``board`` (a board file as the manifest records it: `Board.manifest`); ``shutoff``: the config
    declares a supply shut-off valve, driven from the board file's [shutoff] pin."""
    valves = []
    for k, v in enumerate(VALVES):
        d = board["valves"][v]
        port, pin = _pin(d["pin"])
        t = chip.TIMERS[d["timer"]]
        valves.append(
            {
                "name": v,
                "duty": k,
                "timer": d["timer"],
                "base": f"{d['timer']}_BASE",
                "ch": d["channel"] - 1,
                "channel": d["channel"],
                "pin": d["pin"],
                "port": port,
                "pin_number": pin,
                "af": t.af,
            }
        )
    pwm = []
    for v in valves:
        if v["timer"] not in [t["name"] for t in pwm]:
            used = sorted(w["channel"] for w in valves if w["timer"] == v["timer"])
            timer = chip.TIMERS[v["timer"]]
            pwm.append(
                {
                    "name": v["timer"],
                    "base": v["base"],
                    "bus": timer.bus,
                    "advanced": timer.advanced,
                    # timer_pwm_init's channels: CH1 + CH2, and CH3 + CH4 as well when a valve is on either
                    "channels": chip.TIMER_CHANNELS if used[-1] > 2 else 2,
                    "all_channels": used == list(range(1, chip.TIMER_CHANNELS + 1)),
                    "valves": [(w["ch"], w["duty"]) for w in valves if w["timer"] == v["timer"]],
                }
            )
    p = board["pressure"]
    muscles = []
    for m in MUSCLES:
        port, pin = _pin(p[m]["pin"])
        muscles.append({"channel": p[m]["channel"], "pin": p[m]["pin"], "port": port, "pin_number": pin})
    c0 = muscles[0]["channel"]
    first_port, first_pin = muscles[0]["port"], muscles[0]["pin_number"]
    scales = [scaling(p, m) for m in MUSCLES]
    uniform = all(sc == scales[0] for sc in scales)
    pa_per_count, offset = scales[0]
    encoders = []
    for k, ax in enumerate(AXES):
        d = board["angles"].get(ax)
        if d is None:
            continue
        timer = chip.TIMERS[d["timer"]]
        encoders.append(
            {
                "axis": k,
                "name": ax,
                "timer": d["timer"],
                "base": f"{d['timer']}_BASE",
                "bits": timer.bits,
                "arr": "0xFFFFFFFFu" if timer.bits == 32 else "0xFFFFu",
                "count_type": f"int{timer.bits}_t",
                "rad_per_count": _float_literal(2.0 * math.pi / d["counts_per_revolution"]),
                "counts_doc": _num(d["counts_per_revolution"]),
                "invert": d["invert"],
                "pins": [d["ch1_pin"], d["ch2_pin"]],
                "af": timer.af,
            }
        )
    # the pins in AF mode, in the order they are configured: the valves', then the encoders'
    af_pins = [(v["port"], v["pin_number"], v["af"], f"{v['timer']} CH{v['channel']}") for v in valves]
    for e in encoders:
        for ch, pin in zip(chip.ENCODER_CHANNELS, e["pins"]):
            af_pins.append((*_pin(pin), e["af"], f"{e['timer']} CH{ch}"))
    cut = None
    if shutoff:
        port, pin = _pin(board["shutoff"]["pin"])
        cut = {"pin": board["shutoff"]["pin"], "port": port, "pin_number": pin}
    ports = sorted(
        {"A"} | {pt for pt, *_ in af_pins} | {m["port"] for m in muscles} | ({cut["port"]} if cut else set())
    )
    timers_on = {"APB1": [], "APB2": []}
    for name in sorted({t["name"] for t in pwm} | {e["timer"] for e in encoders}, key=lambda n: int(n[3:])):
        timers_on[chip.TIMERS[name].bus].append(f"RCC_{chip.TIMERS[name].bus}ENR_{name}")
    valve_doc = "; ".join(
        f"{_label(v['name'])}: {v['timer']} CH{v['channel']} on {v['pin']} (AF{v['af']})" for v in valves
    )
    inputs = ", ".join(f"ADC1 IN{m['channel']} on {m['pin']}" for m in muscles)
    pressure_doc = (
        f"{inputs} (muscles 0, 1, 2), 84-cycle sampling, one software-started conversion each, "
        f"{p['resolution_bits']} bit, VREF+ {p['reference_voltage']:g} V"
    )
    for k, m in enumerate(MUSCLES):
        t = transducer(p, m)[1]
        if uniform and k:
            break
        who = "the transducer" if uniform else f"muscle {k}'s transducer"
        pressure_doc += (
            f"; {who} {_num(t['range'][0])} .. {_num(t['range'][1])} Pa gauge over {t['output'][0]:g} .. "
            f"{t['output'][1]:g} V, divider {t['divider']:g}: {scales[k][0]:g} Pa per count, offset "
            f"{scales[k][1]:g} counts"
        )
    if uniform:
        pressure_doc += " (PMPM_STM32_ADC_PA_PER_COUNT, PMPM_STM32_ADC_OFFSET_COUNTS)"
    if encoders:
        angle_doc = "quadrature encoders, timers in encoder mode 3 (x4: counts on both edges of CH1 and CH2), 0 at "
        angle_doc += "init: " + "; ".join(
            f"{e['name']} {e['timer']} CH1 {e['pins'][0]}, CH2 {e['pins'][1]} (AF{e['af']}), "
            f"{e['counts_doc']} counts/rev{', inverted' if e['invert'] else ''}"
            for e in encoders
        )
        if len(encoders) < len(AXES):
            angle_doc += "; yaw not measured (0)"
        angle_doc += (
            "; used when PMPM_STM32_ANGLE_ENCODER=1 (default: PMPM_STM32_PRESSURE_ADC, the rig image), else the angles "
            "come in the SENSORS frame"
        )
    else:
        angle_doc = "from the link: the SENSORS frame's"
    return {
        "name": board["board"]["name"],
        "file": board["file"],
        "package": board["board"]["package"],
        "valves": valves,
        "pwm_timers": pwm,
        "apb2_pwm": any(t["bus"] == "APB2" for t in pwm),
        "advanced_pwm": any(t["advanced"] for t in pwm),
        "pin_steps": _pin_steps(af_pins),
        "gpio_enable": " | ".join(f"RCC_AHB1ENR_GPIO{pt}" for pt in ports),
        "apb1_enable": " | ".join(timers_on["APB1"]),
        "apb2_enable": " | ".join(timers_on["APB2"]),
        "adc": {
            "muscles": muscles,
            # consecutive pins of one port: configured in a loop over the muscles from the first
            "pins_in_a_row": all(
                m["port"] == first_port and m["pin_number"] == first_pin + i for i, m in enumerate(muscles)
            ),
            "port": first_port,
            "first_pin": first_pin,
            # consecutive channels: the muscle's channel is the first + its index
            "channels_in_a_row": all(m["channel"] == c0 + i for i, m in enumerate(muscles)),
            "first_channel": c0,
            "channels": [m["channel"] for m in muscles],
            "smpr2": " | ".join(f"(4u << {3 * m['channel']})" for m in muscles if m["channel"] < 10),
            "smpr1": " | ".join(f"(4u << {3 * (m['channel'] - 10)})" for m in muscles if m["channel"] >= 10),
            "res": chip.ADC_RESOLUTIONS[p["resolution_bits"]],
            "bits": p["resolution_bits"],
            "mask": f"0x{(1 << p['resolution_bits']) - 1:X}u",
            "pa_per_count": _float_literal(pa_per_count),
            "offset": _float_literal(offset),
            # one scaling for the three (the two macros), else one per muscle (two arrays)
            "uniform": uniform,
            "pa_per_counts": [_float_literal(k) for k, _ in scales],
            "offsets": [_float_literal(c) for _, c in scales],
        },
        "encoders": encoders,
        "shutoff": cut,
        "doc": {
            "valves": _wrap(valve_doc),
            "pressure": _wrap(pressure_doc),
            "angles": _wrap(angle_doc),
        },
    }
