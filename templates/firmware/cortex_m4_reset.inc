/* cortex_m4_reset.inc: the Cortex-M4F reset shared by every board's startup (#included by
 * firmware/startup_cm4.c and firmware/stm32f4/startup_stm32f4.c): FPU on, .data copied, .bss cleared,
 * the unused stack painted, main; the stack high-water mark; the weak fault handler.
 */
#include <stdint.h>

#define PMPM_STACK_PATTERN 0xA5A5A5A5u
#define PMPM_CORE_VECTORS 16 /* a vector table's Cortex-M entries: initial SP, reset, 14 exceptions (the IRQs follow) */

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _sstack, _estack;
extern int main(void);

typedef void (*pmpm_vector_t)(void);

void Reset_Handler(void);
void Default_Handler(void);
void pmpm_fault_handler(void);
uint32_t pmpm_stack_high_water(void);

void Reset_Handler(void)
{
    volatile uint32_t *const cpacr = (volatile uint32_t *)0xE000ED88u;
    uint32_t *dst;
    const uint32_t *src;
    uint32_t sp;

    *cpacr |= (0xFu << 20);
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    for (src = &_sidata, dst = &_sdata; dst < &_edata;) {
        *dst++ = *src++;
    }
    for (dst = &_sbss; dst < &_ebss;) {
        *dst++ = 0u;
    }
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    for (dst = &_sstack; (uint32_t)(uintptr_t)dst < sp - 64u;) {
        *dst++ = PMPM_STACK_PATTERN;
    }
    (void)main();
    for (;;) {
    }
}

/* Stack bytes ever used (from the top of the stack to the deepest word that lost the pattern). */
uint32_t pmpm_stack_high_water(void)
{
    const uint32_t *p = &_sstack;
    while (p < &_estack && *p == PMPM_STACK_PATTERN) {
        ++p;
    }
    return (uint32_t)((uintptr_t)&_estack - (uintptr_t)p);
}

__attribute__((weak)) void pmpm_fault_handler(void)
{
    for (;;) {
    }
}
