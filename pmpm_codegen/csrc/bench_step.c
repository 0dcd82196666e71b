/* bench_step.c: ns per controller step in a C loop (used by `pmpm-codegen bench`).
 *
 *   bench_step [n]
 * Times, best of 5 over n steps each, on the same 64 input vectors (a slow motion near the home
 * posture with small noise, cycled):
 *   ctrl_step_ns  the whole pmpm_ctrl_step: validation, conditioning, observer, law, guards
 *   bare_ns       the generated expression code alone: pmpm_observer_eval + pmpm_arc_step_eval
 */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "pmpm_controller.h"

#define NIN 64

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv)
{
    long n = argc > 1 ? atol(argv[1]) : 200000L;
    static pmpm_ctrl_input_t in[NIN];
    pmpm_ctrl_t c;
    pmpm_real duty[PMPM_NDUTY];
    double best_step = 1e30, best_bare = 1e30, sink = 0.0;
    int k, i, rep;
    long j;
    for (k = 0; k < NIN; ++k) {
        double t = 0.05 * k;
        for (i = 0; i < 3; ++i) {
            in[k].theta[i] = (pmpm_real)(0.02 * __builtin_sin(t + i) + 1e-4 * ((k * 7 + i) % 5));
            in[k].p[i] = (pmpm_real)(2.2e5 + 3e4 * __builtin_sin(t + 2 * i));
        }
        for (i = 0; i < PMPM_NQ; ++i) {
            in[k].yd[i] = (pmpm_real)(0.02 * __builtin_sin(t + i));
            in[k].yd_dot[i] = (pmpm_real)(0.01 * __builtin_cos(t + i));
            in[k].yd_ddot[i] = (pmpm_real)(-0.005 * __builtin_sin(t + i));
            in[k].yd_dddot[i] = (pmpm_real)(-0.0025 * __builtin_cos(t + i));
        }
    }
    pmpm_ctrl_init(&c);
    for (k = 0; k < 200; ++k) {
        (void)pmpm_ctrl_step(&c, &in[k % NIN], duty);
    }
    for (rep = 0; rep < 5; ++rep) {
        double t0 = now();
        for (j = 0; j < n; ++j) {
            (void)pmpm_ctrl_step(&c, &in[j % NIN], duty);
            sink += (double)duty[j % PMPM_NDUTY];
        }
        t0 = (now() - t0) / (double)n;
        if (t0 < best_step) {
            best_step = t0;
        }
    }
    for (rep = 0; rep < 5; ++rep) {
        pmpm_real xe[9], xe_next[9], u_in[3], u_out[3], bp[PMPM_NBETA_P], bt[PMPM_NBETA_TAU], q_md[3], q_app[3];
        pmpm_real z1[PMPM_NQ], z2[PMPM_NQ], z3[3], tau_d[3], x3[3], tdc[3], tds2[PMPM_NQ], qs2[3];
        const pmpm_real adapt[1] = {PMPM_R(1.0)};
        double t0;
        for (i = 0; i < 9; ++i) {
            xe[i] = c.xe[i];
        }
        t0 = now();
        for (j = 0; j < n; ++j) {
            const pmpm_ctrl_input_t *x = &in[j % NIN];
            (void)pmpm_observer_eval(xe, x->theta, c.design + PMPM_DESIGN_OBSERVER_GAIN, xe_next);
            (void)pmpm_arc_step_eval(x->theta, xe_next + 3, xe_next + 6, x->p, x->yd, x->yd_dot, x->yd_ddot, x->yd_dddot,
                                     c.beta_p, c.beta_tau, c.q_prev, adapt, c.design, u_in, u_out, bp, bt, q_md, q_app, z1, z2, z3,
                                     tau_d, x3, tdc, tds2, qs2);
            sink += (double)u_in[j % 3] + (double)xe_next[0];
        }
        t0 = (now() - t0) / (double)n;
        if (t0 < best_bare) {
            best_bare = t0;
        }
    }
    printf("ctrl_step_ns %.1f\nbare_ns %.1f\nchecksum %.6g\n", best_step * 1e9, best_bare * 1e9, sink);
    return 0;
}
