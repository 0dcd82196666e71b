/* seeded_rng.h: the host harnesses' seeded generator (xorshift64*), one copy for random_inputs.c and
 * params_random.c. Set rng_state (non-zero) before the first draw. Host tests only. */
#ifndef PMPM_SEEDED_RNG_H
#define PMPM_SEEDED_RNG_H

#include <stdint.h>

static uint64_t rng_state;

static uint64_t next_u64(void)
{
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return rng_state * 2685821657736338717ULL;
}

/* uniform in [lo, hi) from the top 53 bits */
static double uniform(double lo, double hi)
{
    return lo + (hi - lo) * ((double)(next_u64() >> 11) * (1.0 / 9007199254740992.0));
}

#endif /* PMPM_SEEDED_RNG_H */
