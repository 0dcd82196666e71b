"""The board file: the valve board as the rig wires it (configs/boards/*.toml, `pmpm-codegen generate --board`).

The STM32F4 HAL's pins, timers and channels of the valves, the ADC channels and the transducers' scaling of the
pressures, and the angles' interface (the link, or quadrature encoders on timers in encoder mode) come from it,
rendered into firmware/stm32f4/hal_stm32f4.c. One module per job: ``stm32f405`` (the chip's facts: which pin
carries which timer channel or ADC input), ``load`` (the strict reading and the checks: a board that cannot work
is refused in one line naming the file and the field), ``hal`` (the HAL template's context).
"""

from .hal import hal_context
from .load import Board, default_board_path, load_board, scaling

__all__ = ["Board", "default_board_path", "hal_context", "load_board", "scaling"]
