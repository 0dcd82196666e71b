/* link_random.c: seeded random test of the link's parser (firmware/pmpm_link.c).
 *   ./link_random N SEED  -> one line "frames .. accepted .. corrupted .. rejected .. false_accepts .. bitflip_escapes .. resync_failures .. violations .."
 * Each round builds a random valid host->board frame (HELLO, SENSORS with random float bits, STOP, PARAMS
 * with random block bytes), then
 * either sends it intact (must be accepted with the same fields) or corrupted one of five ways: one bit
 * flipped in a data byte of the encoding (a one-bit error of the message: the CRC must catch every one),
 * any byte replaced, bytes dropped, bytes inserted, the frame cut short and run into the next one.
 * After a corrupted frame, the next intact frame must be accepted (resynchronisation at the delimiter).
 * false_accepts counts corrupted frames that were accepted (a CRC-16 collision: about 2^-16 of the
 * structural corruptions); a non-zero bitflip_escapes, resync_failures or violations fails the test.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pmpm_link.h"

static uint64_t rng_state;

static uint32_t rnd(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (uint32_t)(rng_state >> 16);
}

static uint8_t want_block[PMPM_LINK_PARAMS_BODY];

/* the same message: every field, and a PARAMS block's bytes (got's points into the receive buffer) */
static int same(const pmpm_link_msg_t *got, const pmpm_link_msg_t *want)
{
    pmpm_link_msg_t a = *got;
    if (got->type == PMPM_LINK_PARAMS && want->type == PMPM_LINK_PARAMS) {
        if (got->block == NULL || memcmp(got->block, want_block, sizeof want_block) != 0) {
            return 0;
        }
        a.block = want->block;
    }
    return memcmp(&a, want, sizeof a) == 0;
}

static size_t make_frame(uint8_t *f, size_t cap, pmpm_link_msg_t *want)
{
    uint8_t body[PMPM_LINK_MAX_MESSAGE];
    size_t n = 0, i;
    uint32_t kind = rnd() % 10u;
    memset(want, 0, sizeof *want);
    want->seq = (uint16_t)rnd();
    if (kind == 0u) {
        want->type = PMPM_LINK_HELLO;
        want->mode = (uint8_t)(rnd() % 3u);
        want->n_q = PMPM_LINK_NQ;
        want->timeout_ms = (uint16_t)rnd();
        body[0] = want->mode;
        body[1] = want->n_q;
        body[2] = (uint8_t)(want->timeout_ms & 0xFFu);
        body[3] = (uint8_t)(want->timeout_ms >> 8);
        n = 4u;
    } else if (kind == 1u) {
        want->type = PMPM_LINK_STOP;
    } else if (kind == 2u) {
        want->type = PMPM_LINK_PARAMS;
        for (i = 0; i < PMPM_LINK_PARAMS_BODY; ++i) {
            want_block[i] = rnd() % 4u == 0u ? 0u : (uint8_t)rnd();
        }
        want->block = want_block; /* compared by content (same) */
        return pmpm_link_frame(want->type, want->seq, want_block, sizeof want_block, f, cap);
    } else {
        want->type = PMPM_LINK_SENSORS;
        for (i = 0; i < PMPM_LINK_SENSORS_BODY; ++i) {
            /* mostly zeros in a third of the frames: long COBS runs and many code bytes */
            body[i] = (kind < 5u && rnd() % 3u != 0u) ? 0u : (uint8_t)rnd();
        }
        n = PMPM_LINK_SENSORS_BODY;
        memcpy(&want->sample, body, 4u);
        memcpy(want->theta, body + 4, 12u);
        memcpy(want->p, body + 16, 12u);
        memcpy(want->ref, body + 28, sizeof want->ref);
    }
    return pmpm_link_frame(want->type, want->seq, body, n, f, cap);
}

/* feed a frame; returns the last non-zero result of pmpm_link_feed (0 if none) */
static int feed(pmpm_link_rx_t *rx, const uint8_t *f, size_t n, pmpm_link_msg_t *got, long *violations)
{
    int last = 0;
    size_t i;
    for (i = 0; i < n; ++i) {
        int r = pmpm_link_feed(rx, f[i], got);
        if (r != 0) {
            if (r != 1 && (r > -1 || r < -10)) {
                ++*violations;
            }
            last = r;
        }
        if (rx->n > sizeof rx->buf) {
            ++*violations;
        }
    }
    return last;
}

int main(int argc, char **argv)
{
    long rounds = argc > 1 ? atol(argv[1]) : 100000;
    long frames = 0, accepted = 0, corrupted = 0, rejected = 0, false_accepts = 0, bitflip_escapes = 0;
    long resync_failures = 0, violations = 0;
    pmpm_link_rx_t rx;
    long k;
    rng_state = 0x9E3779B97F4A7C15ull ^ (uint64_t)(argc > 2 ? atol(argv[2]) : 1);
    pmpm_link_rx_init(&rx);
    for (k = 0; k < rounds; ++k) {
        uint8_t f[PMPM_LINK_MAX_ENCODED * 2];
        pmpm_link_msg_t want, got;
        size_t n = make_frame(f, sizeof f, &want);
        int r;
        ++frames;
        if (n == 0u) {
            ++violations;
            continue;
        }
        if (rnd() % 2u == 0u) {
            r = feed(&rx, f, n, &got, &violations);
            if (r == 1 && same(&got, &want)) {
                ++accepted;
            } else {
                ++violations;
            }
            continue;
        }
        ++corrupted;
        {
            uint32_t how = rnd() % 5u;
            size_t pos = rnd() % (n - 1u);
            int bitflip = 0;
            if (how == 0u) {
                /* a data byte: not a COBS code byte; flip one bit, keeping it non-zero */
                size_t at = 0, i;
                uint8_t mask = (uint8_t)(1u << (rnd() % 8u));
                int is_code[PMPM_LINK_MAX_ENCODED * 2] = { 0 };
                for (i = 0; i < n - 1u; i += f[i]) {
                    is_code[i] = 1;
                }
                for (i = 0; i < n - 1u; ++i) {
                    at = (pos + i) % (n - 1u);
                    if (!is_code[at] && (f[at] ^ mask) != 0u) {
                        break;
                    }
                }
                if (!is_code[at] && (f[at] ^ mask) != 0u) {
                    f[at] = (uint8_t)(f[at] ^ mask);
                    bitflip = 1;
                } else {
                    f[pos] = (uint8_t)(f[pos] ^ 0x40u);
                }
            } else if (how == 1u) {
                uint8_t v = (uint8_t)rnd();
                f[pos] = (uint8_t)(v == f[pos] ? v + 1u : v);
            } else if (how == 2u) {
                size_t drop = 1u + rnd() % 4u;
                if (pos + drop > n - 1u) {
                    drop = n - 1u - pos;
                }
                memmove(f + pos, f + pos + drop, n - pos - drop);
                n -= drop;
            } else if (how == 3u) {
                size_t add = 1u + rnd() % 4u, i;
                memmove(f + pos + add, f + pos, n - pos);
                for (i = 0; i < add; ++i) {
                    f[pos + i] = (uint8_t)rnd();
                }
                n += add;
            } else {
                n = pos + 1u; /* cut: no delimiter; the next frame's bytes run into it */
                if (f[n - 1u] == 0u) {
                    f[n - 1u] = 1u;
                }
            }
            r = feed(&rx, f, n, &got, &violations);
            if (r == 1 && same(&got, &want) && how != 4u) {
                ++false_accepts; /* the corruption left a valid frame with the same content (e.g. a junk byte that became a delimiter) */
            } else if (r == 1 && how != 4u) {
                ++false_accepts;
                bitflip_escapes += bitflip;
            } else {
                ++rejected;
            }
            /* the next intact frame resynchronises (a cut frame first costs that next frame) */
            n = make_frame(f, sizeof f, &want);
            r = feed(&rx, f, n, &got, &violations);
            if (how == 4u) {
                n = make_frame(f, sizeof f, &want);
                r = feed(&rx, f, n, &got, &violations);
            }
            if (!(r == 1 && same(&got, &want))) {
                ++resync_failures;
            }
        }
    }
    printf("frames %ld accepted %ld corrupted %ld rejected %ld false_accepts %ld bitflip_escapes %ld resync_failures %ld violations %ld\n",
           frames, accepted, corrupted, rejected, false_accepts, bitflip_escapes, resync_failures, violations);
    return (bitflip_escapes == 0 && resync_failures == 0 && violations == 0) ? 0 : 1;
}
