/* pmpm_watchdog.c: the watchdog's feed rule, timeout and the reset cause (pmpm_watchdog.h). Portable C99,
 * static memory, no register access: the board (stm32f4/hal_stm32f4.c) and the host test build it.
 */
#include "pmpm_watchdog.h"

#include "pmpm_link.h"

#define MS_US 1000u /* microseconds in a millisecond */
#define DIV_MIN_SHIFT 2u /* PMPM_WDG_DIV_MIN = 1 << DIV_MIN_SHIFT */

void pmpm_wdg_init(pmpm_wdg_t *w, uint32_t sample_us, uint32_t sample_ticks)
{
    w->started = 0;
    w->live = 0;
    w->sample_us = sample_us;
    w->sample_ticks = sample_ticks;
    w->safe_ticks = 0u;
    w->timeout_ms = 0u;
    w->pr = 0u;
    w->rlr = 0u;
}

uint32_t pmpm_wdg_timeout_ms(uint32_t link_timeout_ms, uint32_t sample_us)
{
    return link_timeout_ms + (PMPM_WDG_MARGIN_SAMPLES * sample_us + MS_US - 1u) / MS_US;
}

uint16_t pmpm_wdg_max_link_timeout_ms(uint32_t sample_us)
{
    /* the IWDG's longest wait at the fastest LSI, ms (rounded down): (4 << PR_MAX) (RELOAD_MAX + 1) / f
     * (32-bit arithmetic throughout: 1,048,576,000 < 2^32, and no 64-bit division from libgcc on the board) */
    uint32_t longest = (PMPM_WDG_DIV_MIN << PMPM_WDG_PR_MAX) * (PMPM_WDG_RELOAD_MAX + 1u) * MS_US / PMPM_WDG_LSI_MAX_HZ;
    uint32_t margin = pmpm_wdg_timeout_ms(0u, sample_us);
    uint32_t m = longest > margin ? longest - margin : 0u;
    return (uint16_t)(m > 0xFFFFu ? 0xFFFFu : m);
}

int pmpm_wdg_reload(uint32_t timeout_ms, uint32_t lsi_hz, uint32_t *pr, uint32_t *rlr)
{
    /* LSI cycles to wait (rounded up), then the counts of the smallest prescaler that fits them in the 12-bit
     * reload; a product beyond 32 bits is far beyond the IWDG's 2^20 cycles */
    if (lsi_hz != 0u && timeout_ms <= 0xFFFFFFFFu / lsi_hz) {
        uint32_t prod = timeout_ms * lsi_hz;
        uint32_t cycles = prod / MS_US + (prod % MS_US != 0u ? 1u : 0u);
        uint32_t p;
        for (p = 0u; p <= PMPM_WDG_PR_MAX; ++p) {
            uint32_t shift = p + DIV_MIN_SHIFT; /* the divider PMPM_WDG_DIV_MIN << p */
            uint32_t counts = (cycles >> shift) + ((cycles & ((1u << shift) - 1u)) != 0u ? 1u : 0u);
            if (counts <= PMPM_WDG_RELOAD_MAX + 1u) {
                *pr = p;
                *rlr = counts > 0u ? counts - 1u : 0u;
                return 1;
            }
        }
    }
    *pr = PMPM_WDG_PR_MAX;
    *rlr = PMPM_WDG_RELOAD_MAX;
    return 0;
}

uint32_t pmpm_wdg_control_step(pmpm_wdg_t *w, uint32_t link_timeout_ms)
{
    uint32_t act = PMPM_WDG_FEED;
    uint32_t t = pmpm_wdg_timeout_ms(link_timeout_ms, w->sample_us);
    w->live = 1;
    w->safe_ticks = 0u;
    if (!w->started || t != w->timeout_ms) {
        w->timeout_ms = t;
        (void)pmpm_wdg_reload(t, PMPM_WDG_LSI_MAX_HZ, &w->pr, &w->rlr);
        act |= PMPM_WDG_PROGRAM;
    }
    if (!w->started) {
        w->started = 1;
        act |= PMPM_WDG_START;
    }
    return act;
}

void pmpm_wdg_safe_state(pmpm_wdg_t *w)
{
    w->live = 0;
    w->safe_ticks = w->sample_ticks; /* the first safe step at once */
}

uint32_t pmpm_wdg_idle(pmpm_wdg_t *w, uint32_t ticks)
{
    if (w->live) {
        return PMPM_WDG_NONE; /* the valves are open: only a control step feeds the watchdog */
    }
    if (ticks < w->sample_ticks - w->safe_ticks) {
        w->safe_ticks += ticks;
        return PMPM_WDG_NONE;
    }
    w->safe_ticks = 0u;
    return PMPM_WDG_SAFE_STEP | (w->started ? PMPM_WDG_FEED : PMPM_WDG_NONE);
}

uint8_t pmpm_wdg_reset_cause(uint32_t rcc_csr)
{
    /* The flags are cleared at every start, so those set came with this reset. A watchdog, low-power or
     * software reset drives the NRST pin too (PIN set with it); a power-on reset sets POR, PIN and BOR (the
     * register's reset value 0x0E000000); a brown-out BOR and PIN: the specific cause first, the pin last. */
    if (rcc_csr & PMPM_WDG_CSR_IWDG) {
        return PMPM_LINK_RESET_WATCHDOG;
    }
    if (rcc_csr & PMPM_WDG_CSR_WWDG) {
        return PMPM_LINK_RESET_WINDOW_WATCHDOG;
    }
    if (rcc_csr & PMPM_WDG_CSR_LPWR) {
        return PMPM_LINK_RESET_LOW_POWER;
    }
    if (rcc_csr & PMPM_WDG_CSR_SFT) {
        return PMPM_LINK_RESET_SOFTWARE;
    }
    if (rcc_csr & PMPM_WDG_CSR_POR) {
        return PMPM_LINK_RESET_POWER_ON;
    }
    if (rcc_csr & PMPM_WDG_CSR_BOR) {
        return PMPM_LINK_RESET_BROWN_OUT;
    }
    if (rcc_csr & PMPM_WDG_CSR_PIN) {
        return PMPM_LINK_RESET_PIN;
    }
    return PMPM_LINK_RESET_UNKNOWN; /* no flag: QEMU (RCC not modelled), or a board that reports none */
}
