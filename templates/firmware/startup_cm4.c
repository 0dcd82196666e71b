/* startup_cm4.c: reset and vector table of the Cortex-M4F firmware (linker script mps2_an386.ld).
 *
 * Reset: enable the FPU (CPACR: CP10, CP11 full access) before any floating-point instruction, copy
 * .data, clear .bss, fill the unused stack with a pattern (so the high-water mark can be measured),
 * call main. Faults end up in pmpm_fault_handler, which a board may define (weak default: spin).
 */
#include "cortex_m4_reset.inc"
void Default_Handler(void)
{
    pmpm_fault_handler();
}

__attribute__((section(".isr_vector"), used)) static const pmpm_vector_t vectors[PMPM_CORE_VECTORS] = {
    (pmpm_vector_t)(uintptr_t)&_estack, /* initial stack pointer */
    Reset_Handler,
    Default_Handler, /* NMI */
    Default_Handler, /* HardFault */
    Default_Handler, /* MemManage */
    Default_Handler, /* BusFault */
    Default_Handler, /* UsageFault */
    0, 0, 0, 0,
    Default_Handler, /* SVCall */
    Default_Handler, /* DebugMonitor */
    0,
    Default_Handler, /* PendSV */
    Default_Handler, /* SysTick */
};
