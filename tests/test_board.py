"""The board file (pmpm_codegen/boardfile/, configs/boards/*.toml, `generate --board`).

- the default board file renders the STM32F4 HAL to the same machine code as the hand-written HAL it replaced
  (tests/boards/hal_stm32f4_before.c, the file as it was at the commit before): arm-none-eabi-gcc with the firmware
  build's flags, `objdump -d` of the two objects equal, for the PIL image and the rig image;
- boards with the encoder interface, remapped valves (TIM1, TIM2, TIM8, TIM4 CH3/CH4), ADC inputs not in a row or
  past IN9 and another resolution render a HAL that cross-compiles under the strict warnings;
- the pressures' scaling against the transducer's line evaluated independently (at its two ends, 1e-9 relative);
- every board that cannot work is refused by `generate` in one line naming the board file, the field and the
  reason, exit 2, the output folder untouched;
- under QEMU netduinoplus2, the image of the remapped board: the session and the step run (the duties are the
  controller's, equal to the default image's host float build within the PIL tolerance), and QEMU's log of the
  GPIO registers it does not model shows each pin in the mode and AF the board file gives it. QEMU models neither
  the GPIO nor TIM1/TIM8 nor an encoder: the run proves the rendered HAL boots, configures what the board file says
  and runs the loop, not that a valve moves or an encoder counts.
The cross-compiling tests skip without the Cortex-M toolchain unless PMPM_REQUIRE_FIRMWARE=1 (then they fail).
"""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from pmpm_codegen.boardfile import default_board_path, load_board, scaling
from pmpm_codegen.cli import main
from pmpm_codegen.errors import ConfigError
from pmpm_codegen.export import render

from .conftest import GENERATED

ROOT = Path(__file__).resolve().parent.parent
BOARDS = ROOT / "tests" / "boards"
DEFAULT = default_board_path().read_text()
REQUIRED = os.environ.get("PMPM_REQUIRE_FIRMWARE") == "1"
HAL = "firmware/stm32f4/hal_stm32f4.c"
#: the firmware build's compile flags for the HAL (cmake/arm-none-eabi-cortex-m4f.cmake, Release, and
#: cmake/PmpmWarnings.cmake's strict set)
CFLAGS = [
    "-mcpu=cortex-m4",
    "-mthumb",
    "-mfpu=fpv4-sp-d16",
    "-mfloat-abi=hard",
    "-fno-math-errno",
    "-ffp-contract=fast",
    "-ffunction-sections",
    "-fdata-sections",
    "-O2",
    "-std=c99",
    "-Wall",
    "-Wextra",
    "-Wpedantic",
    "-Werror",
    "-Wconversion",
    "-Wdouble-promotion",
    "-Wshadow",
    "-Wstrict-prototypes",
    "-Wmissing-prototypes",
    "-DPMPM_USE_FLOAT=1",
]


def need_cross_compiler():
    if shutil.which("arm-none-eabi-gcc") is None or shutil.which("arm-none-eabi-objdump") is None:
        if REQUIRED:
            pytest.fail("arm-none-eabi-gcc required (PMPM_REQUIRE_FIRMWARE=1)")
        pytest.skip("arm-none-eabi-gcc not installed")


def cross_compile(src: Path, gen: Path, obj: Path, *defines: str) -> str:
    """The object's disassembly (objdump -d, without the line naming the file)."""
    inc = [f"-I{gen / d}" for d in ("include", "firmware", "firmware/stm32f4")]
    proc = subprocess.run(
        ["arm-none-eabi-gcc", *CFLAGS, *(f"-D{d}" for d in defines), *inc, "-c", str(src), "-o", str(obj)],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    dis = subprocess.run(["arm-none-eabi-objdump", "-d", str(obj)], capture_output=True, text=True, check=True).stdout
    return "\n".join(ln for ln in dis.splitlines() if "file format" not in ln)


def rendered_folder(tmp: Path, board: Path) -> Path:
    """generated/ with its HAL rendered for ``board`` (what `generate --board` writes there; the rest does not
    depend on the board)."""
    out = tmp / "gen"
    shutil.copytree(GENERATED, out)
    manifest = json.loads((GENERATED / "manifest.json").read_text())
    manifest["board"] = load_board(board).manifest()
    text = render.environment().get_template(HAL + ".j2").render(**render.context(manifest, "double"))
    (out / HAL).write_text(text)
    return out


# --- the default board -------------------------------------------------------------------------------


def test_the_manifest_records_the_default_board_file():
    import hashlib

    m = json.loads((GENERATED / "manifest.json").read_text())
    assert m["board"]["file"] == "netduinoplus2.toml"
    assert m["board"]["sha256"] == hashlib.sha256(default_board_path().read_bytes()).hexdigest()
    assert m["board"]["valves"]["inlet_0"] == {"timer": "TIM3", "channel": 1, "pin": "PC6"}


@pytest.mark.parametrize("pressure_adc", ["0", "1"])
def test_the_default_board_renders_the_same_machine_code(tmp_path, pressure_adc):
    """generated/'s HAL and the hand-written one it replaced compile to the same instructions (objdump -d)."""
    need_cross_compiler()
    d = f"PMPM_STM32_PRESSURE_ADC={pressure_adc}"
    before = cross_compile(BOARDS / "hal_stm32f4_before.c", GENERATED, tmp_path / "before.o", d)
    now = cross_compile(GENERATED / HAL, GENERATED, tmp_path / "now.o", d)
    assert "<pmpm_hal_write_duties>:" in now and "<timer_pwm_init>:" in now
    assert now == before


# --- other boards --------------------------------------------------------------------------------------


@pytest.mark.parametrize("board", ["remapped", "scattered"])
def test_an_encoder_board_renders_a_hal_that_cross_compiles(tmp_path, board):
    need_cross_compiler()
    gen = rendered_folder(tmp_path, BOARDS / f"{board}.toml")
    text = (gen / HAL).read_text()
    b = load_board(BOARDS / f"{board}.toml").data
    for ax, axis in (("roll", 0), ("pitch", 1), ("yaw", 2)):
        if ax in b["angles"]:
            t = b["angles"][ax]["timer"]
            assert f"theta[{axis}] = (pmpm_real)(int" in text and f"TIM_CNT({t}_BASE)" in text
            assert f"timer_encoder_init({t}_BASE" in text
            lit = re.search(rf"#define ENC_{ax.upper()}_RAD_PER_COUNT (\S+)f", text).group(1)
            assert math.isclose(float(lit), 2 * math.pi / b["angles"][ax]["counts_per_revolution"], rel_tol=1e-15)
    for v, duty in zip(b["valves"].values(), range(6)):
        assert f"TIM_CCR({v['timer']}_BASE, {v['channel'] - 1}) = counts(duty[{duty}]);" in text
    if board == "scattered":  # muscle 2's own transducer: a scaling per muscle
        assert (
            "static const float ADC_PA_PER_COUNT[PMPM_NMUSCLES]" in text and "PMPM_STM32_ADC_PA_PER_COUNT" not in text
        )
        assert "static const uint8_t ADC_CHANNEL[PMPM_NMUSCLES] = {3u, 8u, 13u};" in text
    else:
        assert "#define PMPM_STM32_ADC_PA_PER_COUNT" in text
    for defines in (["PMPM_STM32_PRESSURE_ADC=0"], ["PMPM_STM32_PRESSURE_ADC=1"], ["PMPM_STM32_ANGLE_ENCODER=0"]):
        dis = cross_compile(gen / HAL, gen, tmp_path / "hal.o", *defines)
        assert "<pmpm_hal_read_posture>:" in dis


def test_scaling_against_the_transducer_line():
    """p = (counts - offset) * Pa per count against the transducer's own line at its two ends: the ADC counts its
    output through the divider (counts = V r 2^bits / VREF+)."""
    for board in (default_board_path(), BOARDS / "remapped.toml", BOARDS / "scattered.toml"):
        p = load_board(board).data["pressure"]
        for m in ("muscle_0", "muscle_1", "muscle_2"):
            t = p[m].get("transducer", p["transducer"])
            k, c0 = scaling(p, m)
            for v, want in zip(t["output"], t["range"]):
                counts = v * t["divider"] * 2 ** p["resolution_bits"] / p["reference_voltage"]
                assert math.isclose((counts - c0) * k, want, rel_tol=1e-9, abs_tol=1e-6), (board, m, v)
    assert scaling(load_board().data["pressure"]) == (244.140625, 0.0)  # 0 .. 10 bar over the 12-bit range


# --- refusals --------------------------------------------------------------------------------------------


def _sub(old: str, new: str, text: str = DEFAULT) -> str:
    assert text.count(old) == 1, old
    return text.replace(old, new)


ENCODERS = _sub(
    'interface = "link"\n',
    'interface = "encoder"\n\n[angles.roll]\ntimer = "TIM2"\nch1_pin = "PA15"\nch2_pin = "PB3"\n'
    "counts_per_revolution = 16384\ninvert = false\n\n"
    '[angles.pitch]\ntimer = "TIM5"\nch1_pin = "PA0"\nch2_pin = "PA1"\ncounts_per_revolution = 16384\n'
    "invert = false\n",
)
# the pressures moved off PA0/PA1 for the encoder examples
ENCODERS = _sub('channel = 1\npin = "PA1"', 'channel = 11\npin = "PC1"', ENCODERS)
ENCODERS = _sub('channel = 0\npin = "PA0"', 'channel = 10\npin = "PC0"', ENCODERS)
ENCODERS = _sub('channel = 2\npin = "PA2"', 'channel = 12\npin = "PC2"', ENCODERS)

#: (what, board file text, the field named, the reason's words)
REFUSED = [
    ("a timer channel used twice", _sub('channel = 2\npin = "PC7"', 'channel = 1\npin = "PC7"'),
     "valves.inlet_1.channel", "TIM3 CH1 is already valves.inlet_0.channel"),
    ("a pin used twice", _sub('timer = "TIM4"\nchannel = 2\npin = "PB7"', 'timer = "TIM8"\nchannel = 1\npin = "PC6"'),
     "valves.outlet_2.pin", "PC6 is already valves.inlet_0.pin"),
    ("a pin without that function", _sub('channel = 3\npin = "PC8"', 'channel = 3\npin = "PC7"'),
     "valves.inlet_2.pin", "PC7 carries TIM3_CH2 (AF2), TIM8_CH2 (AF3), not TIM3_CH3 (which is on PB0, PC8)"),
    ("a pin with no timer at all", _sub('channel = 1\npin = "PB6"', 'channel = 1\npin = "PC13"'),
     "valves.outlet_1.pin", "PC13 carries none of these timers' channels nor an ADC input, not TIM4_CH1"),
    ("the link's pin", _sub('timer = "TIM3"\nchannel = 1\npin = "PC6"', 'timer = "TIM1"\nchannel = 2\npin = "PA9"'),
     "valves.inlet_0.pin", "PA9 is already USART1_TX (the link)"),
    ("a pin the package lacks", _sub('channel = 1\npin = "PB6"', 'channel = 1\npin = "PD12"'),
     "valves.outlet_1.pin", "PD12 is not a pin of the LQFP64 package"),
    ("an unsupported timer", _sub('timer = "TIM4"\nchannel = 1', 'timer = "TIM9"\nchannel = 1'),
     "valves.outlet_1.timer", "'TIM9' is not a timer the HAL drives"),
    ("a channel 5", _sub('channel = 4\npin = "PC9"', 'channel = 5\npin = "PC9"'),
     "valves.outlet_0.channel", "must be a channel 1 .. 4"),
    ("an ADC channel on another pin", _sub('channel = 2\npin = "PA2"', 'channel = 2\npin = "PA3"'),
     "pressure.muscle_2.pin", "PA3 carries TIM2_CH4 (AF1), TIM5_CH4 (AF2), ADC1_IN3, not ADC1_IN2 (which is on PA2)"),
    ("an ADC channel used twice", _sub('channel = 2\npin = "PA2"', 'channel = 1\npin = "PA1"'),
     "pressure.muscle_2.channel", "ADC1 IN1 is already pressure.muscle_1.channel"),
    ("a transducer beyond the ADC's range", _sub("output = [0.0, 3.3]", "output = [0.5, 4.5]"),
     "pressure.transducer.output",
     "0.5 .. 4.5 V x divider 1 = 0.5 .. 4.5 V at the ADC: outside its input range 0 .. 3.3 V"),
    ("a muscle's own transducer beyond the ADC's range",
     _sub('channel = 2\npin = "PA2"\n', 'channel = 2\npin = "PA2"\n\n[pressure.muscle_2.transducer]\n'
          'range = [0.0, 1.0e6]\noutput = [1.0, 5.0]\ndivider = 0.7\n'),
     "pressure.muscle_2.transducer.output", "1 .. 5 V x divider 0.7 = 0.7 .. 3.5 V at the ADC"),
    ("a transducer below 0 V", _sub("output = [0.0, 3.3]", "output = [-1.0, 3.0]"),
     "pressure.transducer.output", "outside its input range 0 .. 3.3 V"),
    ("a resolution the ADC lacks", _sub("resolution_bits = 12", "resolution_bits = 16"),
     "pressure.resolution_bits", "must be one of the ADC's resolutions 12, 10, 8, 6 bits"),
    ("a reference beyond VDDA", _sub("reference_voltage = 3.3", "reference_voltage = 5.0"),
     "pressure.reference_voltage", "must lie in [1.8, 3.6]"),
    ("a divider that amplifies", _sub("divider = 1.0", "divider = 1.5"),
     "pressure.transducer.divider", "must lie in (0, 1]"),
    ("an empty pressure range", _sub("range = [0.0, 1.0e6]", "range = [1.0e6, 0.0]"),
     "pressure.transducer.range", "lower bound 1e+06 must be below upper bound 0"),
    ("an encoder on a PWM timer", _sub('timer = "TIM5"', 'timer = "TIM4"', ENCODERS),
     "angles.pitch.timer", "TIM4 drives valves.outlet_1 (PWM): its counter cannot also count an encoder"),
    ("an encoder pin without its channel", _sub('ch2_pin = "PB3"', 'ch2_pin = "PB4"', ENCODERS),
     "angles.roll.ch2_pin", "PB4 carries TIM3_CH1 (AF2), not TIM2_CH2 (which is on PA1, PB3)"),
    ("an encoder timer twice", _sub('timer = "TIM5"\nch1_pin = "PA0"\nch2_pin = "PA1"',
                                    'timer = "TIM2"\nch1_pin = "PA0"\nch2_pin = "PA1"', ENCODERS),
     "angles.pitch.timer", "TIM2 CH1 is already angles.roll.timer"),
    ("an encoder on a pressure pin", _sub('channel = 10\npin = "PC0"', 'channel = 0\npin = "PA0"', ENCODERS),
     "angles.pitch.ch1_pin", "PA0 is already pressure.muscle_0.pin"),
    ("an encoder without its pins", _sub('ch1_pin = "PA15"\n', "", ENCODERS),
     "angles.roll.ch1_pin", "missing key"),
    ("encoder keys with the link", DEFAULT + '\n[angles.roll]\ntimer = "TIM2"\n',
     "angles.roll", "unknown key (known: interface)"),
    ("an unknown interface", _sub('interface = "link"', 'interface = "spi"'),
     "angles.interface", "must be one of link, encoder"),
    ("an unknown key", _sub('pin = "PC6"', 'pin = "PC6"\nspeed = "high"'),
     "valves.inlet_0.speed", "unknown key"),
    ("a missing valve", _sub('[valves.outlet_2]\ntimer = "TIM4"\nchannel = 2\npin = "PB7"\n', ""),
     "valves.outlet_2", "missing key"),
    ("a missing section", DEFAULT[: DEFAULT.index("[angles]")], "angles", "missing section"),
    ("a pin of no port", _sub('pin = "PC6"', 'pin = "PZ6"'), "valves.inlet_0.pin", "'PZ6' is not a pin name"),
    ("a string channel", _sub('channel = 4\n', 'channel = "4"\n'), "valves.outlet_0.channel", "expected an integer"),
    ("another part", _sub('part = "STM32F405"', 'part = "STM32F103"'), "board.part", "must be one of STM32F405"),
    ("not TOML", DEFAULT + "\n[valves\n", "<board>", "not valid TOML"),
]  # fmt: skip


def test_the_encoder_example_itself_is_accepted(tmp_path):
    f = tmp_path / "enc.toml"
    f.write_text(ENCODERS)
    assert load_board(f).data["angles"]["pitch"]["timer"] == "TIM5"


@pytest.mark.parametrize("what,text,field,reason", REFUSED, ids=[r[0] for r in REFUSED])
def test_a_board_that_cannot_work_is_refused_in_one_line(what, text, field, reason, tmp_path, capsys):
    f = tmp_path / "bad.toml"
    f.write_text(text)
    out = tmp_path / "out"
    out.mkdir()
    (out / "keep.txt").write_text("previous generation")
    rc = main(["generate", "--board", str(f), "--out", str(out)])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and len(err.splitlines()) == 1 and "Traceback" not in err, err
    assert err.startswith(f"pmpm-codegen: config error: board file {f}: {field}"), err
    if reason:
        assert reason in err, err
    assert sorted(p.name for p in out.iterdir()) == ["keep.txt"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.toml", "out"]


def test_a_16_bit_encoder_counter_is_refused_past_half_a_turn(tmp_path):
    text = _sub('timer = "TIM5"', 'timer = "TIM8"', ENCODERS)
    text = _sub('ch1_pin = "PA0"\nch2_pin = "PA1"', 'ch1_pin = "PC6"\nch2_pin = "PC7"', text)
    text = text.replace('timer = "TIM3"\nchannel = 1\npin = "PC6"', 'timer = "TIM3"\nchannel = 1\npin = "PA6"')
    text = text.replace('timer = "TIM3"\nchannel = 2\npin = "PC7"', 'timer = "TIM3"\nchannel = 2\npin = "PA7"')
    f = tmp_path / "b.toml"
    f.write_text(text)
    assert load_board(f).data["angles"]["pitch"]["timer"] == "TIM8"
    f.write_text(
        text.replace(
            "counts_per_revolution = 16384\ninvert = false\n", "counts_per_revolution = 70000\ninvert = false\n", 2
        )
    )
    with pytest.raises(
        ConfigError,
        match=r"angles\.pitch\.counts_per_revolution: 70000 counts per revolution overflow "
        r"TIM8's 16-bit counter",
    ):
        load_board(f)


def test_generate_help_documents_the_board_option(capsys):
    with pytest.raises(SystemExit):
        main(["generate", "--help"])
    out = " ".join(capsys.readouterr().out.split())
    assert "--board FILE" in out and "configs/boards/netduinoplus2.toml" in out


def test_a_missing_board_file_is_refused_in_one_line(tmp_path, capsys):
    rc = main(["generate", "--board", str(tmp_path / "nope.toml"), "--out", str(tmp_path / "o")])
    assert rc == 2 and "cannot read" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


# --- the remapped board under QEMU ---------------------------------------------------------------------------


def _gpio_writes(log: str) -> dict[tuple[str, int], int]:
    """(port, register offset) -> the OR of every value written (QEMU's unimplemented GPIO reads 0, so each write
    of a read-modify-write carries only the bits it sets)."""
    out: dict[tuple[str, int], int] = {}
    for port, off, val in re.findall(
        r"^GPIO([A-I]): unimplemented device write \(size \d, offset 0x(\w+), value 0x(\w+)\)", log, re.M
    ):
        key = (port, int(off, 16))
        out[key] = out.get(key, 0) | int(val, 16)
    return out


def _expected_gpio(board: dict) -> dict[tuple[str, int], int]:
    """MODER (0x00) and AFRL/AFRH (0x20/0x24) bits of the board's pins: AF mode (2) and the AF number for the link,
    valve and encoder pins, analog mode (3) for the pressure inputs."""
    from pmpm_codegen.boardfile.stm32f405 import TIMERS

    exp: dict[tuple[str, int], int] = {}

    def put(pin: str, mode: int, af: int | None) -> None:
        port, n = pin[1], int(pin[2:])
        exp[(port, 0x00)] = exp.get((port, 0x00), 0) | mode << (2 * n)
        if af is not None:
            reg = 0x20 if n < 8 else 0x24
            exp[(port, reg)] = exp.get((port, reg), 0) | af << (4 * (n % 8))

    put("PA9", 2, 7)
    put("PA10", 2, 7)
    for v in board["valves"].values():
        put(v["pin"], 2, TIMERS[v["timer"]].af)
    for ax in ("roll", "pitch", "yaw"):
        if ax in board["angles"]:
            e = board["angles"][ax]
            for pin in (e["ch1_pin"], e["ch2_pin"]):
                put(pin, 2, TIMERS[e["timer"]].af)
    for m in ("muscle_0", "muscle_1", "muscle_2"):
        put(board["pressure"][m]["pin"], 3, None)
    return exp


def test_the_remapped_board_runs_under_qemu(tmp_path):
    """`generate --board tests/boards/remapped.toml`, the STM32F405 image built from it, run on QEMU
    netduinoplus2: the PIL step matches the host float build (the controller is the config's, the board only moves
    pins), and the GPIO registers QEMU logs hold exactly the board file's modes and AF numbers."""
    from pmpm_codegen.link import pil
    from pmpm_codegen.link.transport import Session

    missing = pil.missing_tools(None)
    if missing:
        if REQUIRED:
            pytest.fail(f"{', '.join(missing)} required (PMPM_REQUIRE_FIRMWARE=1)")
        pytest.skip(f"{', '.join(missing)} not installed")
    gen = tmp_path / "gen"
    assert main(["generate", "--board", str(BOARDS / "remapped.toml"), "--out", str(gen)]) == 0
    elf = pil.build_firmware(gen, tmp_path / "fw", progress=lambda m: None)
    r = pil.run_pil(
        gen, tmp_path / "host", None, "step", pil.PilOptions("arc", duration=0.5, elf=elf), progress=lambda m: None
    )
    assert r["link_errors"] == 0 and r["within_tolerance"] and r["max_duty_diff"] <= pil.DUTY_TOL, r
    log = tmp_path / "unimp.log"
    b = pil.Board(elf, extra=["-d", "unimp", "-D", str(log)])
    try:
        nq = json.loads((gen / "manifest.json").read_text())["config"]["derived"]["n_q"]
        ses = Session(b.transport, nq, timeout=2.0)
        ses.hello(0, 0)
        ses.step(0, [0, 0, 0], [2e5, 2e5, 2e5], [[0.0] * nq] * 4)
        assert ses.stop()["frame_errors"] == 0
    finally:
        b.close()
    text = log.read_text()
    # TIM8 (outlets 0..2; not modelled by QEMU, "timer[8]" there): timer_pwm_init on the 16 MHz HSI (QEMU has no
    # RCC: the clock falls back), PSC 15 for 1 us steps, ARR PWM_STEPS - 1, PWM mode 1 on CH1..CH4, every compare 0
    # (closed), the outputs enabled and, an advanced-control timer's, BDTR.MOE; then only compare registers
    tim8 = [
        (int(o, 16), int(v, 16))
        for o, v in re.findall(
            r"^timer\[8\]: unimplemented device write \(size 4, offset 0x(\w+), value 0x(\w+)\)", text, re.M
        )
    ]
    ccr = (0x34, 0x38, 0x3C, 0x40)
    start = [(0x00, 0), (0x28, 15), (0x2C, 4999), (0x18, 0x6868), (0x1C, 0x6868)] + [(o, 0) for o in ccr]
    start += [(0x20, 0x1111), (0x14, 1), (0x44, 0x8000), (0x00, 0x81)]
    assert tim8[: len(start)] == start, tim8[:16]
    assert {o for o, _ in tim8[len(start) :]} <= set(ccr[:3])  # outlets 0..2 on CH1..CH3
    got = _gpio_writes(text)
    assert {p for p, _ in got} == {"A", "B", "C"}, got
    want = _expected_gpio(load_board(BOARDS / "remapped.toml").data)
    for key in set(got) | set(want):
        if key[1] in (0x00, 0x20, 0x24):
            assert got.get(key, 0) == want.get(key, 0), (key, hex(got.get(key, 0)), hex(want.get(key, 0)))
