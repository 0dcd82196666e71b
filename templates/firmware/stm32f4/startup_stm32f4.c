/* startup_stm32f4.c: reset and vector table of the STM32F405 firmware (linker script stm32f405.ld).
 *
 * Reset: enable the FPU (CPACR: CP10, CP11 full access) before any floating-point instruction, copy
 * .data from flash, clear .bss, fill the unused stack with a pattern (for the high-water mark), call
 * main. The table has the 16 system entries and the STM32F405's 82 interrupt lines (RM0090 12.2); the
 * firmware polls its peripherals and enables no interrupt, so every line goes to Default_Handler,
 * which ends in pmpm_fault_handler (the HAL closes every valve there).
 */
#include "../cortex_m4_reset.inc"
#define PMPM_STM32F4_IRQ_LINES 82

void Default_Handler(void)
{
    pmpm_fault_handler();
}

#define D Default_Handler
__attribute__((section(".isr_vector"), used)) static const pmpm_vector_t vectors[PMPM_CORE_VECTORS + PMPM_STM32F4_IRQ_LINES] = {
    (pmpm_vector_t)(uintptr_t)&_estack, /* initial stack pointer */
    Reset_Handler,
    D, /* NMI */
    D, /* HardFault */
    D, /* MemManage */
    D, /* BusFault */
    D, /* UsageFault */
    0, 0, 0, 0,
    D, /* SVCall */
    D, /* DebugMonitor */
    0,
    D, /* PendSV */
    D, /* SysTick */
    /* IRQ 0..81: WWDG ... FPU */
    D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D,
    D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D, D,
};
#undef D
