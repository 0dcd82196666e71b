/* main_pil.c: the valve-board firmware of a board with a link (pmpm_link.h): the controller at the
 * host's pace, the reference from the SENSORS frame.
 *
 * Processor in the loop (`pmpm-codegen pil`) and a rig driven from a PC: every SENSORS frame is one
 * sample (pmpm_hal_wait_tick returns when it arrives); the frame carries the readings and the
 * reference with its three derivatives (so the board runs no reference program of its own), the
 * COMMAND reply the six duties, the status and the profile count of the step. A HELLO restarts the
 * controller with the law it names. The PARAMS pieces of a block between two samples load a runtime parameter block
 * (pmpm_params.h: the design vector, the PID gains, the law) through pmpm_link_params below, which the
 * HAL's link loop calls; a block that fails a check changes nothing. The reference comes with every
 * SENSORS frame, unless the HELLO set PMPM_LINK_HELLO_BOARD_PROGRAM: then the board evaluates its own
 * program at t = sample * Ts (hold at home until a block brings another; a block's program is kept either
 * way). A REARM frame between two samples is the operator's re-arm of a latched hold (pmpm_link_rearm below, which the
 * HAL's link loop calls). The HAL (e.g. stm32f4/hal_stm32f4.c) provides pmpm_hal.h and the two link accessors below.
 */
#include "pmpm_controller.h"
#include "pmpm_hal.h"
#include "pmpm_link.h"
#include "pmpm_params.h"
#include "pmpm_trajectory.h"

#include <stddef.h>
#include <stdint.h>

int pmpm_hal_link_restart(uint8_t *mode);
const pmpm_link_msg_t *pmpm_hal_link_message(void);
uint32_t pmpm_link_params(const uint8_t *block, uint32_t len);
uint32_t pmpm_link_rearm(void);

static pmpm_ctrl_t controller;
static pmpm_traj_t program; /* zero: PMPM_TRAJ_HOLD at home */
static int board_program;

/* a HELLO since the last sample: start the controller afresh with its law */
static void take_restart(void)
{
    uint8_t mode;
    if (pmpm_hal_link_restart(&mode)) {
        pmpm_ctrl_init(&controller);
        pmpm_ctrl_set_mode(&controller, (uint32_t)(mode & (uint8_t)~PMPM_LINK_HELLO_BOARD_PROGRAM));
        board_program = (mode & PMPM_LINK_HELLO_BOARD_PROGRAM) != 0u;
    }
}

/* Called by the HAL between samples for a PARAMS frame: 0 (applied) or PMPM_STATUS_PARAMS_REJECTED. A
 * HELLO not yet taken is taken first, so that a block sent right after HELLO survives the restart. */
uint32_t pmpm_link_params(const uint8_t *block, uint32_t len)
{
    take_restart();
    return pmpm_params_apply(&controller, &program, block, len);
}

/* Called by the HAL between samples for a REARM frame: pmpm_ctrl_rearm's result, 1 (a latch ended) or 0 (nothing
 * latched, nothing changed). A HELLO not yet taken is taken first (a fresh controller: nothing latched). */
uint32_t pmpm_link_rearm(void)
{
    take_restart();
    return pmpm_ctrl_rearm(&controller);
}

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ && PMPM_USE_FLOAT
/* the SENSORS frame's values (theta, p, then the reference by order) are a pmpm_ctrl_input_t as they lie in the
 * receive buffer (float32, little-endian, 4-byte aligned after the header and the sample): the sample reads
 * them there, with no copy on its stack (the image's RAM, issue 20). Read and written only between the
 * frame and the next byte fed (the HAL's readings and the board's program overwrite their fields). */
#define PMPM_INPUT_IN_FRAME 1
struct pmpm_link_board_align { char c; pmpm_link_board_t b; }; /* the receive buffer's alignment, C99 */
typedef char pmpm_input_in_frame_check[(sizeof(pmpm_ctrl_input_t) == 4u * PMPM_LINK_NSENSORS && sizeof(pmpm_real) == 4u &&
                                        offsetof(pmpm_ctrl_input_t, p) == 4u * PMPM_LINK_SENSOR_P(0) &&
                                        offsetof(pmpm_ctrl_input_t, yd) == 4u * PMPM_LINK_SENSOR_REF(0, 0) &&
                                        offsetof(pmpm_ctrl_input_t, yd_dddot) == 4u * PMPM_LINK_SENSOR_REF(3, 0) &&
                                        offsetof(struct pmpm_link_board_align, b) % 4u == 0u &&
                                        offsetof(pmpm_link_board_t, rx.buf) % 4u == 0u &&
                                        (PMPM_LINK_HEADER + 4u) % 4u == 0u) ? 1 : -1];
#else
#define PMPM_INPUT_IN_FRAME 0
#endif

#if defined(__GNUC__)
__attribute__((noinline)) /* the duties (and without PMPM_INPUT_IN_FRAME the input) live on the stack only during the
                           * sample, not under the wait for the next one (pmpm_hal_wait_tick's frame holds a parameter
                           * block's staging buffer and the reply buffer) */
#endif
static void run_sample(void)
{
    const pmpm_link_msg_t *m = pmpm_hal_link_message();
#if PMPM_INPUT_IN_FRAME
    pmpm_ctrl_input_t *in = (pmpm_ctrl_input_t *)(void *)(uintptr_t)m->sensors;
#else
    pmpm_ctrl_input_t input;
    pmpm_ctrl_input_t *in = &input;
    int j;
#endif
    pmpm_real duty[PMPM_NDUTY];
    uint32_t status;
    uint32_t profile;
    take_restart();
    pmpm_hal_read_posture(in->theta);
    pmpm_hal_read_pressures(in->p);
    if (board_program) {
        pmpm_traj_to_input(&program, (pmpm_real)m->sample * PMPM_SAMPLE_TIME, in);
    }
#if !PMPM_INPUT_IN_FRAME
    else {
        for (j = 0; j < PMPM_NQ; ++j) {
            in->yd[j] = (pmpm_real)pmpm_link_sensor(m, PMPM_LINK_SENSOR_REF(0u, (unsigned)j));
            in->yd_dot[j] = (pmpm_real)pmpm_link_sensor(m, PMPM_LINK_SENSOR_REF(1u, (unsigned)j));
            in->yd_ddot[j] = (pmpm_real)pmpm_link_sensor(m, PMPM_LINK_SENSOR_REF(2u, (unsigned)j));
            in->yd_dddot[j] = (pmpm_real)pmpm_link_sensor(m, PMPM_LINK_SENSOR_REF(3u, (unsigned)j));
        }
    }
#endif
    pmpm_hal_profile_begin();
    status = pmpm_ctrl_step(&controller, in, duty);
    profile = pmpm_hal_profile_end();
    pmpm_hal_write_duties(duty);
    pmpm_hal_report(m->sample, in->theta, in->p, duty, status, profile);
}

int main(void)
{
    pmpm_hal_init();
    pmpm_ctrl_init(&controller);
    while (pmpm_hal_wait_tick()) {
        run_sample();
    }
    pmpm_hal_stop();
    return 0;
}
