/* pmpm_watchdog.h: when the valve board's watchdog is fed, how long it waits, and why the board last reset.
 * Board independent, no register access: the STM32F4 HAL (stm32f4/hal_stm32f4.c) does what these functions
 * decide with the independent watchdog (IWDG) and RCC_CSR; tests/test_watchdog.py runs them on the host.
 *
 * The watchdog is for a hung firmware; the link's timeout (pmpm_link.h) is for a silent host. It is fed only
 * by a completed step, of one of two kinds:
 *   - a control step: pmpm_ctrl_step ran, its duties are on the valves and its COMMAND was sent
 *     (pmpm_wdg_control_step); from then on the valves are live;
 *   - a safe step: the valves are in the safe state (every valve closed; the link's timeout or a STOP closed
 *     them, pmpm_wdg_safe_state), and the link's wait loop writes that safe command to them again, once a
 *     sample period (pmpm_wdg_idle says when).
 * While the valves are live only a control step feeds it, so a firmware hung anywhere with a valve open (in
 * the step, in a send, in the fault handler, in a stray loop) is reset; a firmware that is alive but gets no
 * SENSORS frame closes every valve at the link's timeout and feeds the watchdog from its safe steps, so a
 * host that pauses, stops or goes away causes no reset (the "fed only by a completed control step",
 * read with the link's timeout path as a completed step of the safe command). The IWDG cannot be stopped
 * once started; it is started by the first control step: before it no valve was ever opened (the HAL closes
 * them at init), so there is nothing to guard, and a board waiting for its first session is never reset.
 *
 * Timeout: the session's link timeout plus PMPM_WDG_MARGIN_SAMPLES sample periods (the longest gap between two
 * completed steps of a live firmware is the link's timeout: the last control step, the timeout, the first
 * safe step at once; the margin covers the step, the COMMAND's transmission and the polling), reached at the
 * fastest LSI clock of the datasheet (PMPM_WDG_LSI_MAX_HZ), so it is never shorter on any part; at the
 * slowest (PMPM_WDG_LSI_MIN_HZ) it is 47/17 = 2.8 times longer. Default config (Ts 5 ms, link timeout 50 ms):
 * 70 ms, prescaler /4, reload 822: 70.0 ms at 47 kHz, 103 ms at 32 kHz, 194 ms at 17 kHz. The IWDG reaches at
 * most 4096 x 256 / 47 kHz = 22.3 s, so the link accepts a session timeout up to that minus the margin
 * (pmpm_wdg_max_link_timeout_ms; HELLO_REPLY reports the timeout granted).
 */
#ifndef PMPM_WATCHDOG_H
#define PMPM_WATCHDOG_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PMPM_WDG_MARGIN_SAMPLES 4u  /* sample periods of the timeout beyond the link's timeout */
#define PMPM_WDG_LSI_MAX_HZ 47000u  /* the IWDG's clock, the LSI RC: 17 .. 47 kHz (STM32F405 datasheet) */
#define PMPM_WDG_LSI_MIN_HZ 17000u
#define PMPM_WDG_DIV_MIN 4u         /* the prescaler: 4 << PR, PR 0 .. PMPM_WDG_PR_MAX (RM0090 IWDG_PR) */
#define PMPM_WDG_PR_MAX 6u
#define PMPM_WDG_RELOAD_MAX 4095u   /* the 12-bit reload (IWDG_RLR); the timeout is (4 << PR) (RLR + 1) / f_LSI */

/* what the HAL does, in this order (pmpm_wdg_control_step, pmpm_wdg_idle) */
#define PMPM_WDG_NONE 0u
#define PMPM_WDG_START 1u     /* start the watchdog (it runs until the next reset) */
#define PMPM_WDG_PROGRAM 2u   /* write the prescaler and reload pmpm_wdg_t.pr, .rlr */
#define PMPM_WDG_FEED 4u      /* reload the counter */
#define PMPM_WDG_SAFE_STEP 8u /* write the safe command (every valve closed) again: a safe step */

/* RCC_CSR reset flags (RM0090 7.3.21), bits 31..25; RMVF (bit 24) clears them */
#define PMPM_WDG_CSR_LPWR (1u << 31)
#define PMPM_WDG_CSR_WWDG (1u << 30)
#define PMPM_WDG_CSR_IWDG (1u << 29)
#define PMPM_WDG_CSR_SFT (1u << 28)
#define PMPM_WDG_CSR_POR (1u << 27)
#define PMPM_WDG_CSR_PIN (1u << 26)
#define PMPM_WDG_CSR_BOR (1u << 25)
#define PMPM_WDG_CSR_FLAGS 0xFE000000u

typedef struct pmpm_wdg {
    uint32_t sample_us;    /* the sample time */
    uint32_t sample_ticks; /* ticks of the wait loop's clock in a sample period */
    uint32_t safe_ticks;   /* ticks since the last safe step */
    uint32_t timeout_ms;   /* the timeout programmed (0: none yet) */
    uint32_t pr, rlr;      /* its prescaler and reload */
    uint8_t started;       /* the watchdog runs (a control step started it) */
    uint8_t live;          /* the valves carry a control step's duties, not the safe command */
} pmpm_wdg_t;

void pmpm_wdg_init(pmpm_wdg_t *w, uint32_t sample_us, uint32_t sample_ticks);
/* the watchdog's timeout for a session's link timeout: link_timeout_ms + PMPM_WDG_MARGIN_SAMPLES samples, in ms (rounded up) */
uint32_t pmpm_wdg_timeout_ms(uint32_t link_timeout_ms, uint32_t sample_us);
/* the longest link timeout whose watchdog timeout the IWDG reaches at PMPM_WDG_LSI_MAX_HZ */
uint16_t pmpm_wdg_max_link_timeout_ms(uint32_t sample_us);
/* the prescaler PR (the smallest) and reload RLR whose timeout is at least timeout_ms at lsi_hz; 1, or 0 when
 * the IWDG cannot wait that long (then its longest: PMPM_WDG_PR_MAX, PMPM_WDG_RELOAD_MAX) */
int pmpm_wdg_reload(uint32_t timeout_ms, uint32_t lsi_hz, uint32_t *pr, uint32_t *rlr);
/* a control step completed (its COMMAND sent) in a session of link_timeout_ms: FEED, with START and PROGRAM at
 * the first, PROGRAM when the session's timeout changed (a HELLO asked another) */
uint32_t pmpm_wdg_control_step(pmpm_wdg_t *w, uint32_t link_timeout_ms);
/* every valve was closed (the link's timeout, a STOP): the valves are in the safe state, a safe step is due */
void pmpm_wdg_safe_state(pmpm_wdg_t *w);
/* the link's wait loop, `ticks` since its last call: SAFE_STEP once a sample period in the safe state, with
 * FEED once the watchdog runs; NONE while the valves are live (only a control step feeds it then) */
uint32_t pmpm_wdg_idle(pmpm_wdg_t *w, uint32_t ticks);
/* the cause of the last reset (PMPM_LINK_RESET_*, pmpm_link.h) from the RCC_CSR read at init */
uint8_t pmpm_wdg_reset_cause(uint32_t rcc_csr);

#ifdef __cplusplus
}
#endif

#endif /* PMPM_WATCHDOG_H */
