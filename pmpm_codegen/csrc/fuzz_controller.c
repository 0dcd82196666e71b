/* fuzz_controller.c: libFuzzer target of pmpm_ctrl_step.
 *
 * The fuzz input is read as a sequence of samples, each (theta[3], p[3], yd, yd_dot, yd_ddot,
 * yd_dddot [PMPM_NQ each]) as raw 8-byte doubles (any bit pattern: NaN payloads, denormals, Inf),
 * fed to one controller; the contract of hostile.h is checked after every sample and a violation
 * aborts (a crash for libFuzzer).
 *   clang -fsanitize=fuzzer,address,undefined ... ; ./fuzz_controller -runs=1000000
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "hostile.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pmpm_ctrl_t c;
    pmpm_real duty[PMPM_NDUTY];
    size_t off = 0;
    long k = 0;
    pmpm_ctrl_init(&c);
    while (off + HOSTILE_SAMPLE_BYTES <= size) {
        pmpm_ctrl_input_t in;
        uint32_t st;
        read_sample(data + off, &in);
        off += HOSTILE_SAMPLE_BYTES;
        st = pmpm_ctrl_step(&c, &in, duty);
        if (check_sample(&c, &in, duty, st, k++)) {
            abort();
        }
    }
    return 0;
}
