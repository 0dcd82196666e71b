/* hostile.h: shared by the seeded random harness and the libFuzzer target.
 *
 * Checks, after every pmpm_ctrl_step, the contract of docs/model.md ("The controller step"):
 * every duty finite and in [0, 1], never both valves of a muscle open, the estimates finite and
 * inside their bounds, a rejected sample flagged with the bit of each invalid input and answered
 * with all valves shut, and no rejection bit for a valid sample.
 * The limits come in as -D definitions (from manifest.json, see tests/test_hardening.py).
 */
#ifndef HOSTILE_H
#define HOSTILE_H

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "pmpm_controller.h"

#ifndef ANGLE_REJECT
#error "compile with -DANGLE_REJECT=... -DP_REJECT_LO=... -DP_REJECT_HI=... -DBP_LO=... (see test_hardening.py)"
#endif

static const double bp_lo[PMPM_NBETA_P] = {BP_LO};
static const double bp_hi[PMPM_NBETA_P] = {BP_HI};
static const double bt_lo[PMPM_NBETA_TAU] = {BT_LO};
static const double bt_hi[PMPM_NBETA_TAU] = {BT_HI};

/* returns the number of violations found for this sample (and prints the first few) */
static int check_sample(const pmpm_ctrl_t *c, const pmpm_ctrl_input_t *in, const pmpm_real *duty, uint32_t st,
                        long index)
{
    static int printed = 0;
    int bad = 0;
    int i;
    uint32_t expect = 0u;
    for (i = 0; i < 3; ++i) {
        if (!isfinite(in->theta[i]) || fabs((double)in->theta[i]) > ANGLE_REJECT) {
            expect |= PMPM_STATUS_THETA_INVALID;
        }
        if (!isfinite(in->p[i]) || (double)in->p[i] < P_REJECT_LO || (double)in->p[i] > P_REJECT_HI) {
            expect |= PMPM_STATUS_PRESSURE_INVALID;
        }
    }
    for (i = 0; i < PMPM_NQ; ++i) {
        if (!isfinite(in->yd[i]) || !isfinite(in->yd_dot[i]) || !isfinite(in->yd_ddot[i]) || !isfinite(in->yd_dddot[i])) {
            expect |= PMPM_STATUS_REFERENCE_INVALID;
        }
    }
#define VIOLATION(...)                                    \
    do {                                                  \
        bad++;                                            \
        if (printed < 10) {                               \
            printed++;                                    \
            printf("violation at input %ld: ", index);    \
            printf(__VA_ARGS__);                          \
            printf("\n");                                 \
        }                                                 \
    } while (0)
    for (i = 0; i < PMPM_NDUTY; ++i) {
        if (!isfinite(duty[i]) || duty[i] < 0 || duty[i] > 1) {
            VIOLATION("duty[%d] = %g", i, (double)duty[i]);
        }
    }
    for (i = 0; i < 3; ++i) {
        if (duty[i] > 0 && duty[3 + i] > 0) {
            VIOLATION("muscle %d inlet and outlet both open", i);
        }
    }
    for (i = 0; i < PMPM_NBETA_P; ++i) {
        if (!isfinite(c->beta_p[i]) || c->beta_p[i] < bp_lo[i] || c->beta_p[i] > bp_hi[i]) {
            VIOLATION("beta_p[%d] = %g outside its bounds", i, (double)c->beta_p[i]);
        }
    }
    for (i = 0; i < PMPM_NBETA_TAU; ++i) {
        if (!isfinite(c->beta_tau[i]) || c->beta_tau[i] < bt_lo[i] || c->beta_tau[i] > bt_hi[i]) {
            VIOLATION("beta_tau[%d] = %g outside its bounds", i, (double)c->beta_tau[i]);
        }
    }
    if ((st & PMPM_STATUS_REJECTED) != expect) {
        VIOLATION("status 0x%x, expected rejection bits 0x%x", (unsigned)st, (unsigned)expect);
    }
    if (expect) {
        for (i = 0; i < PMPM_NDUTY; ++i) {
            if (duty[i] != 0) {
                VIOLATION("valve %d open on a rejected sample", i);
            }
        }
    }
    return bad;
}

/* The libFuzzer targets' sample: theta[3], p[3], yd, yd_dot, yd_ddot, yd_dddot [PMPM_NQ each], as raw
 * 8-byte doubles (any bit pattern) at data; HOSTILE_SAMPLE_BYTES of them. */
#define HOSTILE_NFIELD (6 + 4 * PMPM_NQ)
#define HOSTILE_SAMPLE_BYTES (HOSTILE_NFIELD * sizeof(double))

static inline void read_sample(const uint8_t *data, pmpm_ctrl_input_t *in)
{
    double v[HOSTILE_NFIELD];
    int i;
    memcpy(v, data, sizeof v);
    for (i = 0; i < 3; ++i) {
        in->theta[i] = (pmpm_real)v[i];
        in->p[i] = (pmpm_real)v[3 + i];
    }
    for (i = 0; i < PMPM_NQ; ++i) {
        in->yd[i] = (pmpm_real)v[6 + i];
        in->yd_dot[i] = (pmpm_real)v[6 + PMPM_NQ + i];
        in->yd_ddot[i] = (pmpm_real)v[6 + 2 * PMPM_NQ + i];
        in->yd_dddot[i] = (pmpm_real)v[6 + 3 * PMPM_NQ + i];
    }
}

#endif
