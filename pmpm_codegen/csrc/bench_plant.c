/* bench_plant.c: the simulator's plant and controller replayed alone (used by `pmpm-codegen bench`).
 *
 * Compiled with the generated sources into one shared library (the flags of the CMake Release
 * build) and called once per timed run through cffi, so the figures carry no per-sample Python cost:
 *   bench_plant_replay  pmpm_plant_period over n periods on recorded (applied) duties and disturbances
 *   bench_ctrl_replay   pmpm_ctrl_step over n samples on recorded inputs
 * The closed loop itself is timed on the same library through pmpm_sim_run.
 */
#include "pmpm_plant.h"
#include "pmpm_sim.h"

int64_t bench_plant_replay(pmpm_real x[PMPM_PLANT_NX], const pmpm_real *duty, const pmpm_real *d_p, int32_t n,
                           const pmpm_real params[PMPM_PLANT_NP], const pmpm_pwm_t *pwm);
uint32_t bench_ctrl_replay(pmpm_ctrl_t *ctrl, const pmpm_ctrl_input_t *in, int32_t n, pmpm_real *duty);

int64_t bench_plant_replay(pmpm_real x[PMPM_PLANT_NX], const pmpm_real *duty, const pmpm_real *d_p, int32_t n,
                           const pmpm_real params[PMPM_PLANT_NP], const pmpm_pwm_t *pwm)
{
    pmpm_real level[6] = {PMPM_R(0.0)};
    int64_t switches = 0;
    int32_t k;
    for (k = 0; k < n; ++k) {
        switches += pmpm_plant_period(x, level, duty + (long)k * 6, d_p + (long)k * 3, params, pwm);
    }
    return switches;
}

uint32_t bench_ctrl_replay(pmpm_ctrl_t *ctrl, const pmpm_ctrl_input_t *in, int32_t n, pmpm_real *duty)
{
    uint32_t status = 0;
    int32_t k;
    for (k = 0; k < n; ++k) {
        status |= pmpm_ctrl_step(ctrl, in + k, duty + (long)k * PMPM_NDUTY);
    }
    return status;
}
