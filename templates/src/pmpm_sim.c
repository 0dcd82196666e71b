/* pmpm_sim.c: the simulator's closed loop (see pmpm_sim.h). Host only.
 */
#include "pmpm_sim.h"

#include <math.h>

/* the plant state x = (theta, theta_dot, p, spools) (pmpm_codegen/model/plant.py): where the pressures start */
#define X_P (2 * PMPM_NAXES)
/* a sensor row of run->sensor: the angle offsets, then the pressure offsets */
#define SENSOR_ROW (PMPM_NAXES + PMPM_NMUSCLES)

static pmpm_real quantise(pmpm_real v, pmpm_real q)
{
    /* round half to even, as numpy's round: the Python loop and this one read the same values */
    return q > PMPM_R(0.0) ? (pmpm_real)nearbyint((double)(v / q)) * q : v;
}

int pmpm_sim_run(pmpm_ctrl_t *ctrl, pmpm_real x[PMPM_PLANT_NX], const pmpm_real params[PMPM_PLANT_NP],
                 const pmpm_pwm_t *pwm, pmpm_sim_run_t *run)
{
    pmpm_real level[PMPM_NDUTY] = {PMPM_R(0.0)};
    pmpm_real applied[PMPM_NDUTY] = {PMPM_R(0.0)};
    int32_t k;
    int i;
    if (run->n < 1 || run->n_pre < 0 || run->n_pre >= run->n) {
        return 1;
    }
    run->logged = 0;
    run->aborted = 0;
    run->switches = 0;
    for (k = 0; k < run->n; ++k) {
        const pmpm_real *r = run->ref + (long)k * 4 * PMPM_NQ;
        const pmpm_real *s = run->sensor + (long)k * SENSOR_ROW;
        pmpm_ctrl_input_t in;
        pmpm_real duty[PMPM_NDUTY];
        uint32_t status;
        int sw;
        for (i = 0; i < PMPM_NAXES; ++i) { /* theta and p: PMPM_NMUSCLES == PMPM_NAXES (pmpm_model.h) */
            in.theta[i] = quantise(x[i] + s[i], run->q_theta);
            in.p[i] = quantise(x[X_P + i] + s[PMPM_NAXES + i], run->q_p);
        }
        if (!run->yaw_measured) {
            in.theta[2] = PMPM_R(0.0);
        }
        for (i = 0; i < PMPM_NQ; ++i) {
            in.yd[i] = r[i];
            in.yd_dot[i] = r[PMPM_NQ + i];
            in.yd_ddot[i] = r[2 * PMPM_NQ + i];
            in.yd_dddot[i] = r[3 * PMPM_NQ + i];
        }
        status = pmpm_ctrl_step(ctrl, &in, duty);
        if (k >= run->n_pre) {
            const long j = run->logged;
            int worst = 0;
            for (i = 0; i < PMPM_NAXES; ++i) { /* theta and p: PMPM_NMUSCLES == PMPM_NAXES */
                run->theta[PMPM_NAXES * j + i] = x[i];
                run->p[PMPM_NMUSCLES * j + i] = x[X_P + i];
                run->y[PMPM_NAXES * j + i] = in.theta[i];
            }
            for (i = 0; i < PMPM_NDUTY; ++i) {
                run->duty[PMPM_NDUTY * j + i] = duty[i];
            }
            run->status[j] = status;
            for (i = 0; i < PMPM_NBETA_P; ++i) {
                run->beta_p[PMPM_NBETA_P * j + i] = ctrl->beta_p[i];
            }
            for (i = 0; i < PMPM_NBETA_TAU; ++i) {
                run->beta_tau[PMPM_NBETA_TAU * j + i] = ctrl->beta_tau[i];
            }
            for (i = 0; i < PMPM_NQ; ++i) {
                run->z[(PMPM_NQ + PMPM_NMUSCLES) * j + i] = ctrl->z2[i];
                if (run->abort > PMPM_R(0.0) && fabs((double)(x[i] - r[i])) > (double)run->abort) {
                    worst = 1;
                }
            }
            for (i = 0; i < PMPM_NMUSCLES; ++i) {
                run->z[(PMPM_NQ + PMPM_NMUSCLES) * j + PMPM_NQ + i] = ctrl->z3[i];
            }
            run->logged++;
            if (worst) {
                run->aborted = 1;
                return 0;
            }
        }
        sw = pmpm_plant_period(x, level, applied, run->d_p + (long)k * PMPM_NAXES, params, pwm);
        if (k >= run->n_pre) {
            run->switches += sw;
        }
        for (i = 0; i < PMPM_NDUTY; ++i) {
            applied[i] = duty[i];
        }
    }
    return 0;
}
