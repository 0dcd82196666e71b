/* pmpm_sim.h: the simulator's closed loop in C (host only, never in the firmware).
 *
 * One call runs a whole experiment: per controller sample k the sensors read the plant (the caller's
 * precomputed offsets, noise and dither added, then quantised; yaw read as 0 when not measured),
 * pmpm_ctrl_step computes the duties from them and the reference, and the plant advances one carrier
 * period with the duties of sample k-1 (the one-sample computation delay). The same sequence as
 * pmpm_codegen/sim/runner.py's Python loop, without its per-sample call overhead. One sample of it is
 * pmpm_sim_sample, which the closed-loop FMU (templates/fmu/kind_closed_loop.c.j2) calls too.
 */
#ifndef PMPM_SIM_H
#define PMPM_SIM_H

#include <stdint.h>

#include "pmpm_controller.h"
#include "pmpm_plant.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct pmpm_sim_run {
    int32_t n;                 /* samples in all, the pre-roll included */
    int32_t n_pre;             /* pre-roll samples (run, not logged) */
    const pmpm_real *ref;      /* [n][4 PMPM_NQ]: y_d, y_d', y_d'', y_d''' of each sample */
    const pmpm_real *sensor;   /* [n][PMPM_NAXES + PMPM_NMUSCLES]: added to the angles (rad) and pressures (Pa) before quantising */
    const pmpm_real *d_p;      /* [n][PMPM_NAXES]: disturbance torque, N m */
    pmpm_real q_theta;         /* rad, angle quantisation step (0: none) */
    pmpm_real q_p;             /* Pa, pressure quantisation step (0: none) */
    int32_t yaw_measured;      /* 0: the controller reads yaw = 0 */
    pmpm_real abort;           /* rad: stop once a task error passes it (<= 0: never) */
    /* logs of the scored samples, [n - n_pre][...] */
    pmpm_real *theta;          /* [PMPM_NAXES] true posture */
    pmpm_real *p;              /* [PMPM_NMUSCLES] true pressures */
    pmpm_real *y;              /* [PMPM_NAXES] measured posture */
    pmpm_real *duty;           /* [PMPM_NDUTY] */
    uint32_t *status;          /* [1] */
    pmpm_real *beta_p;         /* [PMPM_NBETA_P] */
    pmpm_real *beta_tau;       /* [PMPM_NBETA_TAU] */
    pmpm_real *z;              /* [PMPM_NQ + PMPM_NMUSCLES] the controller's z2, z3 */
    /* results */
    int32_t logged;            /* scored samples written */
    int32_t aborted;           /* 1: stopped by abort */
    int64_t switches;          /* valve switchings over the scored samples */
} pmpm_sim_run_t;

/* The closed loop between samples, the controller aside: the plant, its sensors and the duties in flight. Plain
 * values (no pointers): a copy is a copy of the loop (the FMU's fmi2GetFMUstate). */
typedef struct pmpm_sim_loop {
    /* set by the caller */
    pmpm_real params[PMPM_PLANT_NP]; /* the truth plant's parameter vector (pmpm_plant.h) */
    pmpm_pwm_t pwm;                  /* the valve driver: carrier period = the sample time */
    pmpm_real q_theta;               /* rad, angle quantisation step (0: none) */
    pmpm_real q_p;                   /* Pa, pressure quantisation step (0: none) */
    int32_t yaw_measured;            /* 0: the controller reads yaw = 0 */
    /* carried from sample to sample (the caller starts them) */
    pmpm_real x[PMPM_PLANT_NX];      /* plant state (theta, theta_dot, p, spools) */
    pmpm_real level[PMPM_NDUTY];     /* the previous period's realised on-times / period (pmpm_plant_period) */
    pmpm_real applied[PMPM_NDUTY];   /* the duties of the previous sample: what the plant applies in this one */
} pmpm_sim_loop_t;

/* One controller sample of the closed loop, the sequence of pmpm_sim_run: the sensors read the plant
 * (in->theta = loop->x's angles + theta_offset, in->p = its pressures + p_offset, quantised by q_theta and
 * q_p, round half to even; in->theta[2] = 0 unless yaw_measured); pmpm_ctrl_step computes duty from them and
 * the reference the caller put in in->yd .. in->yd_dddot, its status in *status; the plant advances one
 * carrier period with loop->applied (the duties of the sample before: the one-sample computation delay) and
 * d_p held; then loop->applied = duty. Returns the valve switchings of the period (pmpm_plant_period). */
int pmpm_sim_sample(pmpm_ctrl_t *ctrl, pmpm_sim_loop_t *loop, const pmpm_real theta_offset[PMPM_NAXES],
                    const pmpm_real p_offset[PMPM_NMUSCLES], const pmpm_real d_p[PMPM_NAXES], pmpm_ctrl_input_t *in,
                    pmpm_real duty[PMPM_NDUTY], uint32_t *status);

/* Run the experiment, pmpm_sim_sample per sample, from the plant state x (updated: the plant after the
 * last sample, or at the sample that aborted) with ctrl as set up by the caller (mode, design). Returns 0,
 * or 1 for an invalid run description. */
int pmpm_sim_run(pmpm_ctrl_t *ctrl, pmpm_real x[PMPM_PLANT_NX], const pmpm_real params[PMPM_PLANT_NP],
                 const pmpm_pwm_t *pwm, pmpm_sim_run_t *run);

#ifdef __cplusplus
}
#endif

#endif /* PMPM_SIM_H */
