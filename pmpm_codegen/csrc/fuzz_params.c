/* fuzz_params.c: libFuzzer target of pmpm_params_apply and of the law a block loads.
 *
 * The fuzz input: byte 0 is a set of flags, then the block, then samples.
 *   flag 1: write the right version, n_q and length into the block's header;
 *   flag 2: recompute the block's CRC (so that mutations reach the value checks behind it);
 *   the block: the next PMPM_PARAMS_SIZE bytes (zero-padded when the input is shorter);
 *   then every HOSTILE_SAMPLE_BYTES one sample for pmpm_ctrl_step, raw doubles as in fuzz_controller.c.
 * The controller first runs a few samples at home, so that a block meets a running state.
 * Contract, a violation aborts: the result is 0 or PMPM_STATUS_PARAMS_REJECTED; a rejected block leaves the
 * controller state byte for byte as it was; after an accepted one, every sample meets hostile.h's contract
 * (duties in [0, 1] and finite, estimates within their bounds, whatever the block and the readings).
 *   clang -fsanitize=fuzzer,address,undefined ... ; ./fuzz_params -runs=200000
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "crc16_ref.h"
#include "hostile.h"
#include "pmpm_params.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void step_home(pmpm_ctrl_t *c, int n)
{
    pmpm_ctrl_input_t in;
    pmpm_real duty[PMPM_NDUTY];
    int i, k;
    memset(&in, 0, sizeof in);
    for (i = 0; i < 3; ++i) {
        in.p[i] = PMPM_R(2.0e5);
    }
    for (k = 0; k < n; ++k) {
        (void)pmpm_ctrl_step(c, &in, duty);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static uint8_t block[PMPM_PARAMS_SIZE];
    pmpm_ctrl_t c, before;
    pmpm_traj_t prog, prog_before;
    pmpm_real duty[PMPM_NDUTY];
    size_t off, n;
    uint32_t r;
    long k = 0;
    if (size < 1u) {
        return 0;
    }
    memset(block, 0, sizeof block);
    n = size - 1u < sizeof block ? size - 1u : sizeof block;
    memcpy(block, data + 1, n);
    if (data[0] & 1u) {
        block[0] = (uint8_t)PMPM_PARAMS_VERSION;
        block[1] = (uint8_t)PMPM_NQ;
        block[2] = (uint8_t)(PMPM_PARAMS_SIZE & 0xFFu);
        block[3] = (uint8_t)(PMPM_PARAMS_SIZE >> 8);
    }
    if (data[0] & 2u) {
        uint16_t crc = crc16(block, PMPM_PARAMS_SIZE - 2u);
        block[PMPM_PARAMS_SIZE - 2u] = (uint8_t)(crc & 0xFFu);
        block[PMPM_PARAMS_SIZE - 1u] = (uint8_t)(crc >> 8);
    }
    pmpm_ctrl_init(&c);
    step_home(&c, 3);
    memset(&prog, 0x5A, sizeof prog);
    memcpy(&before, &c, sizeof c);
    memcpy(&prog_before, &prog, sizeof prog);
    r = pmpm_params_apply(&c, &prog, block, PMPM_PARAMS_SIZE);
    if (r != 0u && r != PMPM_STATUS_PARAMS_REJECTED) {
        abort();
    }
    if (r != 0u && (memcmp(&before, &c, sizeof c) != 0 || memcmp(&prog_before, &prog, sizeof prog) != 0)) {
        abort();
    }
    for (off = 1u + n; off + HOSTILE_SAMPLE_BYTES <= size; off += HOSTILE_SAMPLE_BYTES) {
        pmpm_ctrl_input_t in;
        uint32_t st;
        read_sample(data + off, &in);
        st = pmpm_ctrl_step(&c, &in, duty);
        if (check_sample(&c, &in, duty, st, k++)) {
            abort();
        }
    }
    return 0;
}
