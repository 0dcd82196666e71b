/* mps2_an386.ld: memory layout of the firmware on QEMU's mps2-an386 (Cortex-M4).
 *
 * Code and constants in SSRAM1 at 0x00000000 (the board's "flash"), data in SSRAM2/3 at 0x20000000.
 * The stack is the top PMPM_STACK_SIZE bytes of RAM (not a section: arm-none-eabi-size reports only
 * .data and .bss as static RAM); the link fails if .data + .bss would run into it.
 */
ENTRY(Reset_Handler)

MEMORY
{
    FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 4M
    RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 4M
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
