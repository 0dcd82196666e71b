/* stm32f405.ld: memory layout of the firmware on the STM32F405 (Netduino Plus 2; QEMU netduinoplus2).
 *
 * 1 MiB flash at 0x08000000 (aliased at 0 after reset from flash: the vector table comes first),
 * 128 KiB SRAM at 0x20000000 (the 64 KiB CCM at 0x10000000 is not used). The stack is the top
 * PMPM_STACK_SIZE bytes of SRAM (not a section, so arm-none-eabi-size reports only .data + .bss as
 * static RAM); the link fails if .data + .bss would run into it.
 */
ENTRY(Reset_Handler)

MEMORY
{
    FLASH (rx) : ORIGIN = 0x08000000, LENGTH = 1024K
    RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 128K
}

PMPM_STACK_SIZE = DEFINED(PMPM_STACK_SIZE) ? PMPM_STACK_SIZE : 0x1000;
_estack = ORIGIN(RAM) + LENGTH(RAM);
_sstack = _estack - PMPM_STACK_SIZE;

SECTIONS
{
    .isr_vector : { KEEP(*(.isr_vector)) } > FLASH

    .text :
    {
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > FLASH

    .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

    _sidata = LOADADDR(.data);
    .data :
    {
        . = ALIGN(4);
        _sdata = .;
        *(.data .data.*)
        . = ALIGN(4);
        _edata = .;
    } > RAM AT > FLASH

    .bss (NOLOAD) :
    {
        . = ALIGN(4);
        _sbss = .;
        *(.bss .bss.* COMMON)
        . = ALIGN(4);
        _ebss = .;
    } > RAM

    ASSERT(_ebss <= _sstack, "static RAM runs into the stack")
}
