"""The STM32F405's facts a board file is checked against: its timers, which pins carry which timer channel with
which alternate function (AF) number, which pins are ADC1's inputs, which pins each package has.

Sources: RM0090 rev 19 (reference manual: 2.3 memory map for the base addresses, 6.3.10/6.3.13 RCC_AHB1ENR,
RCC_APB1ENR, RCC_APB2ENR for the clock-enable bits, 17/18 TIM1/TIM8 and TIM2..TIM5: their counter widths and encoder
interface mode, 13 ADC) and the STM32F405xx/F407xx datasheet DS8626 rev 9 (table 7 "pin and ball definitions" for
the ADC inputs ADC123_INx / ADC12_INx, table 9 "alternate function mapping" for TIMx_CHy and its AF number).
Only the timers the HAL supports are listed (TIM1..TIM5, TIM8: each has four capture/compare channels and an
encoder interface on CH1 + CH2) and only ports A..E (packages up to LQFP100; ports F..I of the larger packages carry
none of these timers' channels but TIM5's and TIM8's on PH10..PI7, not supported).
"""

from __future__ import annotations

from dataclasses import dataclass

#: the part the HAL is written for (templates/firmware/stm32f4/hal_stm32f4.c.j2, stm32f4_regs.h)
PART = "STM32F405"


@dataclass(frozen=True)
class Timer:
    """A timer the HAL can drive: its bus (APB1's timers run at 2 x 42 MHz, APB2's at 2 x 84 MHz on the PLL), the
    bit of its clock enable in RCC_APBxENR, its counter width, whether it is an advanced-control timer (TIM1, TIM8:
    the outputs need BDTR.MOE), its base address and the AF number of its channels' pins."""

    bus: str
    enable_bit: int
    bits: int
    advanced: bool
    base: int
    af: int


#: RM0090 2.3 (base addresses), 6.3.13/6.3.14 (enable bits), 17.1/18.1 (widths); DS8626 table 9 (AF numbers)
TIMERS: dict[str, Timer] = {
    "TIM1": Timer("APB2", 0, 16, True, 0x40010000, 1),
    "TIM2": Timer("APB1", 0, 32, False, 0x40000000, 1),
    "TIM3": Timer("APB1", 1, 16, False, 0x40000400, 2),
    "TIM4": Timer("APB1", 2, 16, False, 0x40000800, 2),
    "TIM5": Timer("APB1", 3, 32, False, 0x40000C00, 2),
    "TIM8": Timer("APB2", 1, 16, True, 0x40010400, 3),
}
#: capture/compare channels of each of these timers
TIMER_CHANNELS = 4
#: the channels the encoder interface counts (RM0090 17.3.16 / 18.3.16: TI1 and TI2)
ENCODER_CHANNELS = (1, 2)

#: (timer, channel) -> the pins carrying TIMx_CHy (DS8626 table 9; ports A..E)
TIMER_PINS: dict[tuple[str, int], tuple[str, ...]] = {
    ("TIM1", 1): ("PA8", "PE9"),
    ("TIM1", 2): ("PA9", "PE11"),
    ("TIM1", 3): ("PA10", "PE13"),
    ("TIM1", 4): ("PA11", "PE14"),
    ("TIM2", 1): ("PA0", "PA5", "PA15"),
    ("TIM2", 2): ("PA1", "PB3"),
    ("TIM2", 3): ("PA2", "PB10"),
    ("TIM2", 4): ("PA3", "PB11"),
    ("TIM3", 1): ("PA6", "PB4", "PC6"),
    ("TIM3", 2): ("PA7", "PB5", "PC7"),
    ("TIM3", 3): ("PB0", "PC8"),
    ("TIM3", 4): ("PB1", "PC9"),
    ("TIM4", 1): ("PB6", "PD12"),
    ("TIM4", 2): ("PB7", "PD13"),
    ("TIM4", 3): ("PB8", "PD14"),
    ("TIM4", 4): ("PB9", "PD15"),
    ("TIM5", 1): ("PA0",),
    ("TIM5", 2): ("PA1",),
    ("TIM5", 3): ("PA2",),
    ("TIM5", 4): ("PA3",),
    ("TIM8", 1): ("PC6",),
    ("TIM8", 2): ("PC7",),
    ("TIM8", 3): ("PC8",),
    ("TIM8", 4): ("PC9",),
}

#: ADC1's external input channel -> its pin (DS8626 table 7: ADC123_IN0..3, ADC12_IN4..9, ADC123_IN10..13,
#: ADC12_IN14..15; channels 16..18 are the temperature sensor, VREFINT and VBAT, no pin)
ADC1_PINS: dict[int, str] = {
    **{ch: f"PA{ch}" for ch in range(8)},
    8: "PB0",
    9: "PB1",
    **{10 + i: f"PC{i}" for i in range(6)},
}
#: the ADC's resolutions (ADC_CR1.RES: 0 = 12 bit ... 3 = 6 bit)
ADC_RESOLUTIONS = {12: 0, 10: 1, 8: 2, 6: 3}
#: VREF+ (= VDDA on the 64-pin package), V: DS8626 table 14 (1.8 V with the internal reset off; the HAL runs at
#: 3.3 V) .. 3.6 V
ADC_VREF_RANGE = (1.8, 3.6)

#: each package's GPIO pins of ports A..E (DS8626 table 7): LQFP64 (the Netduino Plus 2's STM32F405RGT6) has
#: PA0..15, PB0..15, PC0..15 and PD2; LQFP100 and larger all of A..E
PACKAGES: dict[str, frozenset[str]] = {
    "LQFP64": frozenset([f"P{p}{n}" for p in "ABC" for n in range(16)] + ["PD2"]),
    "LQFP100": frozenset(f"P{p}{n}" for p in "ABCDE" for n in range(16)),
}
#: GPIO ports and their base addresses (RM0090 2.3) and RCC_AHB1ENR bits (6.3.10)
PORTS = {"A": (0x40020000, 0), "B": (0x40020400, 1), "C": (0x40020800, 2), "D": (0x40020C00, 3), "E": (0x40021000, 4)}

#: pins the HAL uses whatever the board file says: the link (USART1, AF7) and the debug port (SWD)
RESERVED_PINS = {
    "PA9": "USART1_TX (the link)",
    "PA10": "USART1_RX (the link)",
    "PA13": "SWDIO (the debug port)",
    "PA14": "SWCLK (the debug port)",
}


def pin_functions(pin: str) -> list[str]:
    """What the pin can do among the functions listed here: TIMx_CHy (AFn) and ADC1_INx."""
    out = [f"{t}_CH{ch} (AF{TIMERS[t].af})" for (t, ch), pins in TIMER_PINS.items() if pin in pins]
    out += [f"ADC1_IN{ch}" for ch, p in ADC1_PINS.items() if p == pin]
    return out
