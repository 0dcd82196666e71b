/* pmpm_sim.c: the simulator's closed loop (see pmpm_sim.h). Host only.
 */
#include "pmpm_sim.h"

#include <math.h>
#include <string.h>

/* the plant state x = (theta, theta_dot, p, spools) (pmpm_codegen/model/plant.py): where the pressures start */
#define X_P (2 * PMPM_NAXES)
/* a sensor row of run->sensor: the angle offsets, then the pressure offsets */
#define SENSOR_ROW (PMPM_NAXES + PMPM_NMUSCLES)

static pmpm_real quantise(pmpm_real v, pmpm_real q)
{
    /* round half to even, as numpy's round: the Python loop and this one read the same values */
    return q > PMPM_R(0.0) ? (pmpm_real)nearbyint((double)(v / q)) * q : v;
}

/* The sample of the loop (pmpm_sim_sample, pmpm_sim.h). pmpm_sim_run calls it here, not through
 * pmpm_sim_sample: a call to an exported function inside a shared library goes through the library's PLT,
 * whose extra entry shifts the plant's code behind it (measured: the loop about 8 % slower with
 * pmpm_plant_rhs 16 bytes further on). */
static int sample(pmpm_ctrl_t *ctrl, pmpm_sim_loop_t *loop, const pmpm_real theta_offset[PMPM_NAXES],
                  const pmpm_real p_offset[PMPM_NMUSCLES], const pmpm_real d_p[PMPM_NAXES], pmpm_ctrl_input_t *in,
                  pmpm_real duty[PMPM_NDUTY], uint32_t *status)
{
    int i, sw;
    for (i = 0; i < PMPM_NAXES; ++i) { /* theta and p: PMPM_NMUSCLES == PMPM_NAXES (pmpm_model.h) */
        in->theta[i] = quantise(loop->x[i] + theta_offset[i], loop->q_theta);
        in->p[i] = quantise(loop->x[X_P + i] + p_offset[i], loop->q_p);
    }
    if (!loop->yaw_measured) {
        in->theta[2] = PMPM_R(0.0);
    }
    *status = pmpm_ctrl_step(ctrl, in, duty);
    sw = pmpm_plant_period(loop->x, loop->level, loop->applied, d_p, loop->params, &loop->pwm);
    for (i = 0; i < PMPM_NDUTY; ++i) {
        loop->applied[i] = duty[i];
    }
#ifdef PMPM_PLANT_SHUTOFF_CUT
    /* the supply shut-off valve (config [shutoff]): this sample's command acts from the next period, as its duties do */
    loop->x[PMPM_PLANT_SHUTOFF_CUT] = (*status & PMPM_STATUS_SUPPLY_CUT) != 0u ? PMPM_R(1.0) : PMPM_R(0.0);
#endif
    return sw;
}

int pmpm_sim_sample(pmpm_ctrl_t *ctrl, pmpm_sim_loop_t *loop, const pmpm_real theta_offset[PMPM_NAXES],
                    const pmpm_real p_offset[PMPM_NMUSCLES], const pmpm_real d_p[PMPM_NAXES], pmpm_ctrl_input_t *in,
                    pmpm_real duty[PMPM_NDUTY], uint32_t *status)
{
    return sample(ctrl, loop, theta_offset, p_offset, d_p, in, duty, status);
}

int pmpm_sim_run(pmpm_ctrl_t *ctrl, pmpm_real x[PMPM_PLANT_NX], const pmpm_real params[PMPM_PLANT_NP],
                 const pmpm_pwm_t *pwm, pmpm_sim_run_t *run)
{
    pmpm_sim_loop_t loop;
    int32_t k;
    int i;
    if (run->n < 1 || run->n_pre < 0 || run->n_pre >= run->n) {
        return 1;
    }
    memcpy(loop.params, params, sizeof loop.params);
    loop.pwm = *pwm;
    loop.q_theta = run->q_theta;
    loop.q_p = run->q_p;
    loop.yaw_measured = run->yaw_measured;
    memcpy(loop.x, x, sizeof loop.x);
    memset(loop.level, 0, sizeof loop.level);
    memset(loop.applied, 0, sizeof loop.applied);
    run->logged = 0;
    run->aborted = 0;
    run->switches = 0;
    for (k = 0; k < run->n; ++k) {
        const pmpm_real *r = run->ref + (long)k * 4 * PMPM_NQ;
        const pmpm_real *s = run->sensor + (long)k * SENSOR_ROW;
        const long j = run->logged;
        const int scored = k >= run->n_pre;
        pmpm_ctrl_input_t in;
        pmpm_real duty[PMPM_NDUTY];
        uint32_t status;
        int sw;
        int worst = 0;
        for (i = 0; i < PMPM_NQ; ++i) {
            in.yd[i] = r[i];
            in.yd_dot[i] = r[PMPM_NQ + i];
            in.yd_ddot[i] = r[2 * PMPM_NQ + i];
            in.yd_dddot[i] = r[3 * PMPM_NQ + i];
        }
        if (scored) { /* the plant at sample k, before the sample advances it */
            for (i = 0; i < PMPM_NAXES; ++i) { /* theta and p: PMPM_NMUSCLES == PMPM_NAXES */
                run->theta[PMPM_NAXES * j + i] = loop.x[i];
                run->p[PMPM_NMUSCLES * j + i] = loop.x[X_P + i];
            }
            for (i = 0; i < PMPM_NQ; ++i) {
                if (run->abort > PMPM_R(0.0) && fabs((double)(loop.x[i] - r[i])) > (double)run->abort) {
                    worst = 1;
                }
            }
        }
        sw = sample(ctrl, &loop, s, s + PMPM_NAXES, run->d_p + (long)k * PMPM_NAXES, &in, duty, &status);
        if (scored) {
            for (i = 0; i < PMPM_NAXES; ++i) {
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
            }
            for (i = 0; i < PMPM_NMUSCLES; ++i) {
                run->z[(PMPM_NQ + PMPM_NMUSCLES) * j + PMPM_NQ + i] = ctrl->z3[i];
            }
            run->logged++;
            if (worst) { /* stopped at sample k: x stays the plant at it (the sample's period is not kept) */
                run->aborted = 1;
                return 0;
            }
            run->switches += sw;
        }
        memcpy(x, loop.x, sizeof loop.x);
    }
    return 0;
}
