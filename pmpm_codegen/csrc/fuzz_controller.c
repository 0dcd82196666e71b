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

#define NFIELD (6 + 4 * PMPM_NQ)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pmpm_ctrl_t c;
    pmpm_real duty[PMPM_NDUTY];
    size_t off = 0;
    long k = 0;
    pmpm_ctrl_init(&c);
    while (off + NFIELD * sizeof(double) <= size) {
        double v[NFIELD];
        pmpm_ctrl_input_t in;
        uint32_t st;
        int i;
        memcpy(v, data + off, sizeof v);
        off += sizeof v;
        for (i = 0; i < 3; ++i) {
            in.theta[i] = (pmpm_real)v[i];
            in.p[i] = (pmpm_real)v[3 + i];
        }
        for (i = 0; i < PMPM_NQ; ++i) {
            in.yd[i] = (pmpm_real)v[6 + i];
            in.yd_dot[i] = (pmpm_real)v[6 + PMPM_NQ + i];
            in.yd_ddot[i] = (pmpm_real)v[6 + 2 * PMPM_NQ + i];
            in.yd_dddot[i] = (pmpm_real)v[6 + 3 * PMPM_NQ + i];
        }
        st = pmpm_ctrl_step(&c, &in, duty);
        if (check_sample(&c, &in, duty, st, k++)) {
            abort();
        }
    }
    return 0;
}
