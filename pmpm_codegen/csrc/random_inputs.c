/* random_inputs.c: seeded random harness of pmpm_ctrl_step (hostile inputs, then recovery).
 *
 *   random_inputs <n_inputs> <seed>
 *
 * Bursts of hostile samples (NaN, +-Inf, huge and denormal values, pressures below zero and above
 * supply, angles beyond the workspace, references with wild derivatives), each field independently,
 * alternate with stretches of valid samples around a reference the platform can follow; after every
 * burst the controller must accept valid samples again (no rejection bit) and keep its contract.
 * Prints the counts; exits 1 on any violation.
 */
#include <float.h>
#include <stdint.h>
#include <stdlib.h>

#include "hostile.h"

#include "seeded_rng.h"

static double hostile(double nominal, double scale)
{
    static const double special[] = {NAN, INFINITY, -INFINITY, 0.0, -0.0, DBL_MIN, -DBL_MIN, 4.9e-324, -4.9e-324,
                                     DBL_MAX, -DBL_MAX, 1e300, -1e300, 1e-300, 3.0e38, -3.0e38, 1e-45};
    switch (next_u64() % 6) {
    case 0:
        return special[next_u64() % (sizeof special / sizeof special[0])];
    case 1:
        return nominal + uniform(-1e3, 1e3) * scale; /* far out of range */
    case 2:
        return nominal * uniform(-3.0, 3.0); /* sign flips, a few times too big */
    case 3:
        return uniform(-1e9, 1e9);
    default:
        return nominal + uniform(-0.1, 0.1) * scale; /* plausible */
    }
}

int main(int argc, char **argv)
{
    long n = argc > 1 ? atol(argv[1]) : 1000000L;
    long k = 0, hostile_samples = 0, rejected = 0, recoveries = 0, failed_recoveries = 0;
    int violations = 0;
    pmpm_ctrl_t c;
    pmpm_ctrl_input_t in;
    pmpm_real duty[PMPM_NDUTY];
    rng_state = argc > 2 ? (uint64_t)strtoull(argv[2], 0, 10) * 0x9E3779B97F4A7C15ULL + 1u : 1u;
    pmpm_ctrl_init(&c);
    while (k < n) {
        long burst = (long)(next_u64() % 50) + 1;
        long calm = (long)(next_u64() % 200) + 50;
        long j;
        int i;
        for (j = 0; j < burst && k < n; ++j, ++k) {
            uint32_t st;
            for (i = 0; i < 3; ++i) {
                in.theta[i] = (pmpm_real)hostile(0.02, 0.1);
                in.p[i] = (pmpm_real)hostile(2.3e5, 2e5);
            }
            for (i = 0; i < PMPM_NQ; ++i) {
                in.yd[i] = (pmpm_real)hostile(0.02, 0.1);
                in.yd_dot[i] = (pmpm_real)hostile(0.0, 10.0);
                in.yd_ddot[i] = (pmpm_real)hostile(0.0, 100.0);
                in.yd_dddot[i] = (pmpm_real)hostile(0.0, 1000.0);
            }
            st = pmpm_ctrl_step(&c, &in, duty);
            hostile_samples++;
            rejected += (st & PMPM_STATUS_REJECTED) != 0u;
            violations += check_sample(&c, &in, duty, st, k);
        }
        /* valid samples again: a slow sine the platform would follow, measured near it */
        {
            int accepted_after = 0;
            for (j = 0; j < calm && k < n; ++j, ++k) {
                uint32_t st;
                double t = (double)j * (double)PMPM_SAMPLE_TIME;
                for (i = 0; i < 3; ++i) {
                    in.theta[i] = (pmpm_real)(0.02 * sin(0.5 * t) + uniform(-1e-3, 1e-3));
                    in.p[i] = (pmpm_real)uniform(1.5e5, 3.5e5);
                }
                for (i = 0; i < PMPM_NQ; ++i) {
                    in.yd[i] = (pmpm_real)(0.02 * sin(0.5 * t));
                    in.yd_dot[i] = (pmpm_real)(0.01 * cos(0.5 * t));
                    in.yd_ddot[i] = (pmpm_real)(-0.005 * sin(0.5 * t));
                    in.yd_dddot[i] = (pmpm_real)(-0.0025 * cos(0.5 * t));
                }
                st = pmpm_ctrl_step(&c, &in, duty);
                violations += check_sample(&c, &in, duty, st, k);
                accepted_after += (st & (PMPM_STATUS_REJECTED | PMPM_STATUS_NUMERIC)) == 0u;
            }
            recoveries++;
            if (calm > 0 && accepted_after == 0) {
                failed_recoveries++;
            }
        }
    }
    printf("inputs %ld hostile %ld rejected %ld recoveries %ld failed_recoveries %ld violations %d\n", k,
           hostile_samples, rejected, recoveries, failed_recoveries, violations);
    return (violations == 0 && failed_recoveries == 0) ? 0 : 1;
}
