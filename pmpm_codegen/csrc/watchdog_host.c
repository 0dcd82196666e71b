/* watchdog_host.c: the generated watchdog rule (firmware/pmpm_watchdog.c) on the host, driven line by line
 * from stdin, for tests/test_watchdog.py to run the board's feed rule in virtual time against its own model
 * of the IWDG and to compare the timeout arithmetic and the reset-cause decoding with RM0090's:
 *   init US TICKS   -> "ok"                           pmpm_wdg_init (sample time us, ticks per sample)
 *   step LINK_MS    -> "ACT TIMEOUT_MS PR RLR"         pmpm_wdg_control_step (the actions, the programmed values)
 *   safe            -> "ok"                           pmpm_wdg_safe_state
 *   idle TICKS      -> "ACT"                          pmpm_wdg_idle
 *   timeout MS US   -> "MS"                           pmpm_wdg_timeout_ms
 *   max US          -> "MS"                           pmpm_wdg_max_link_timeout_ms
 *   reload MS HZ    -> "OK PR RLR"                    pmpm_wdg_reload
 *   cause CSR       -> "CAUSE"                        pmpm_wdg_reset_cause (CSR in hex)
 * Every output line ends with a newline; the program flushes after each; an unknown line is "?".
 */
#include <stdio.h>
#include <string.h>

#include "pmpm_watchdog.h"

static pmpm_wdg_t wdg;

int main(void)
{
    static char line[256];
    while (fgets(line, sizeof line, stdin)) {
        unsigned long a = 0, b = 0;
        char cmd[16] = "";
        if (sscanf(line, "%15s %lx", cmd, &a) == 2 && strcmp(cmd, "cause") == 0) {
            printf("%u\n", (unsigned)pmpm_wdg_reset_cause((uint32_t)a));
        } else if (sscanf(line, "%15s %lu %lu", cmd, &a, &b) >= 1) {
            if (strcmp(cmd, "init") == 0) {
                pmpm_wdg_init(&wdg, (uint32_t)a, (uint32_t)b);
                printf("ok\n");
            } else if (strcmp(cmd, "step") == 0) {
                uint32_t act = pmpm_wdg_control_step(&wdg, (uint32_t)a);
                printf("%u %u %u %u\n", (unsigned)act, (unsigned)wdg.timeout_ms, (unsigned)wdg.pr, (unsigned)wdg.rlr);
            } else if (strcmp(cmd, "safe") == 0) {
                pmpm_wdg_safe_state(&wdg);
                printf("ok\n");
            } else if (strcmp(cmd, "idle") == 0) {
                printf("%u\n", (unsigned)pmpm_wdg_idle(&wdg, (uint32_t)a));
            } else if (strcmp(cmd, "timeout") == 0) {
                printf("%u\n", (unsigned)pmpm_wdg_timeout_ms((uint32_t)a, (uint32_t)b));
            } else if (strcmp(cmd, "max") == 0) {
                printf("%u\n", (unsigned)pmpm_wdg_max_link_timeout_ms((uint32_t)a));
            } else if (strcmp(cmd, "reload") == 0) {
                uint32_t pr = 0, rlr = 0;
                int ok = pmpm_wdg_reload((uint32_t)a, (uint32_t)b, &pr, &rlr);
                printf("%d %u %u\n", ok, (unsigned)pr, (unsigned)rlr);
            } else {
                printf("?\n");
            }
        } else {
            printf("?\n");
        }
        fflush(stdout);
    }
    return 0;
}
