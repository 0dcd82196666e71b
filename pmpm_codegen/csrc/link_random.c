/* link_random.c: seeded random test of the link's parser and of the assembly of a parameter block from its
 * pieces (firmware/pmpm_link.c).
 *   ./link_random N SEED  -> one line "frames .. accepted .. corrupted .. rejected .. false_accepts .. bitflip_escapes
 *                            .. resync_failures .. violations .. blocks .. blocks_intact .. blocks_disturbed
 *                            .. disturbed_applied .. block_mismatches .. block_resync_failures .."
 * Parser: each round builds a random valid host->board frame (HELLO, SENSORS with random float bits, STOP or REARM, a
 * PARAMS piece with a random offset, length and bytes), then
 * either sends it intact (must be accepted with the same fields) or corrupted one of five ways: one bit
 * flipped in a data byte of the encoding (a one-bit error of the message: the CRC must catch every one),
 * any byte replaced, bytes dropped, bytes inserted, the frame cut short and run into the next one.
 * After a corrupted frame, the next intact frame must be accepted (resynchronisation at the delimiter).
 * false_accepts counts corrupted frames that were accepted (a CRC-16 collision: about 2^-16 of the
 * structural corruptions); a non-zero bitflip_escapes, resync_failures or violations fails the test (violations
 * also counts, in the blocks' session, an event left unanswered or a reply outside the buffer lent and the COMMAND).
 * Blocks: N / 10 random parameter blocks sent to one board session in their pieces (the host's order), either
 * intact (the PARAMS event must come at the last piece, the staged block equal to the one sent, byte for byte) or
 * disturbed one of six ways: a piece lost, a piece repeated, two pieces swapped, one bit of a piece's data flipped,
 * a piece cut short (no delimiter: it runs into the next), a SENSORS frame between two pieces. A disturbed block
 * must never complete (disturbed_applied), a completed one never differ from the one sent (block_mismatches), and
 * the next intact block must be applied (block_resync_failures); a non-zero count of any of the three fails.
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

static uint8_t want_piece[PMPM_LINK_PIECE_MAX];
static uint8_t want_sensors[PMPM_LINK_SENSORS_BODY - 4u];

/* the same message: every field, and a PARAMS piece's bytes (got's points into the receive buffer) */
static int same(const pmpm_link_msg_t *got, const pmpm_link_msg_t *want)
{
    pmpm_link_msg_t a = *got;
    if (got->type == PMPM_LINK_PARAMS && want->type == PMPM_LINK_PARAMS) {
        if (got->piece == NULL || got->piece_len != want->piece_len || memcmp(got->piece, want_piece, got->piece_len) != 0) {
            return 0;
        }
        a.piece = want->piece;
    }
    if (got->type == PMPM_LINK_SENSORS && want->type == PMPM_LINK_SENSORS) {
        unsigned k;
        if (got->sensors == NULL || memcmp(got->sensors, want_sensors, sizeof want_sensors) != 0) {
            return 0;
        }
        for (k = 0; k < PMPM_LINK_NSENSORS; ++k) { /* the accessor reads the same bits */
            float v = pmpm_link_sensor(got, k);
            if (memcmp(&v, want_sensors + 4u * k, 4u) != 0) {
                return 0;
            }
        }
        if (pmpm_link_sensor(got, PMPM_LINK_NSENSORS) != 0.0f) { /* an index out of range reads 0, not past the values */
            return 0;
        }
        a.sensors = want->sensors;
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
        want->type = (want->seq & 1u) != 0u ? PMPM_LINK_REARM : PMPM_LINK_STOP; /* both empty */
    } else if (kind == 2u) {
        want->type = PMPM_LINK_PARAMS;
        want->piece_len = (uint16_t)(1u + rnd() % PMPM_LINK_PIECE_MAX);
        want->offset = (uint16_t)(rnd() % (PMPM_LINK_PARAMS_BODY - want->piece_len + 1u));
        body[0] = (uint8_t)(want->offset & 0xFFu);
        body[1] = (uint8_t)(want->offset >> 8);
        for (i = 0; i < want->piece_len; ++i) {
            want_piece[i] = rnd() % 4u == 0u ? 0u : (uint8_t)rnd();
            body[2u + i] = want_piece[i];
        }
        want->piece = want_piece; /* compared by content (same) */
        n = 2u + want->piece_len;
    } else {
        want->type = PMPM_LINK_SENSORS;
        for (i = 0; i < PMPM_LINK_SENSORS_BODY; ++i) {
            /* mostly zeros in a third of the frames: long COBS runs and many code bytes */
            body[i] = (kind < 5u && rnd() % 3u != 0u) ? 0u : (uint8_t)rnd();
        }
        n = PMPM_LINK_SENSORS_BODY;
        memcpy(&want->sample, body, 4u);
        memcpy(want_sensors, body + 4, sizeof want_sensors);
        want->sensors = want_sensors; /* compared by content (same) */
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

/* --- blocks in pieces, through one board session ------------------------------------------------------ */

static pmpm_link_board_t board;
static uint8_t staging[PMPM_LINK_PARAMS_BODY];
static uint8_t out[PMPM_LINK_MAX_TX_ENCODED]; /* the buffer of the replies (the HAL's wait loop lends its own) */
static uint16_t board_seq;
static uint32_t board_sample;

/* feed a byte stream to the board, answering a SENSORS with a COMMAND; returns the number of PARAMS events */
static int board_feed(const uint8_t *f, size_t n, long *violations)
{
    int params = 0;
    size_t i;
    for (i = 0; i < n; ++i) {
        int ev = pmpm_link_board_byte(&board, f[i]);
        if (ev == PMPM_LINK_EV_SENSORS) {
            static const float d[PMPM_LINK_NDUTY] = { 0 };
            pmpm_link_board_command(&board, d, 0u, 0u);
            board_sample = board.msg.sample + 1u;
        } else if (ev == PMPM_LINK_EV_PARAMS) {
            ++params;
            pmpm_link_board_params_reply(&board, 0u);
        }
        if (board.block_n > PMPM_LINK_PARAMS_BODY || board.rx.n > sizeof board.rx.buf) {
            ++*violations;
        }
        /* every event is answered: a COMMAND from the session's kept frame, any other reply in the buffer lent */
        if (ev != PMPM_LINK_EV_NONE && ev != PMPM_LINK_EV_STOP &&
            (board.reply_len == 0u || board.reply_len > sizeof out || (board.reply != board.command && board.reply != out) ||
             (ev == PMPM_LINK_EV_SENSORS && board.reply != board.command))) {
            ++*violations;
        }
    }
    return params;
}

/* the frames of one block's pieces, disturbed one of six ways (how 0..5) or not (how 6), into f */
static size_t block_frames(const uint8_t *blk, uint32_t how, uint8_t *f, size_t cap)
{
    size_t starts[PMPM_LINK_PARAMS_BODY / PMPM_LINK_PIECE_MAX + 2], lens[PMPM_LINK_PARAMS_BODY / PMPM_LINK_PIECE_MAX + 2];
    uint8_t tmp[PMPM_LINK_MAX_ENCODED * (PMPM_LINK_PARAMS_BODY / PMPM_LINK_PIECE_MAX + 2)];
    size_t np = 0, t = 0, o, i, n = 0;
    typedef char at_least_three_pieces[PMPM_LINK_PARAMS_BODY > 2u * PMPM_LINK_PIECE_MAX ? 1 : -1];
    (void)sizeof(at_least_three_pieces);
    for (o = 0; o < PMPM_LINK_PARAMS_BODY; o += PMPM_LINK_PIECE_MAX) {
        uint8_t body[2u + PMPM_LINK_PIECE_MAX];
        size_t k = PMPM_LINK_PARAMS_BODY - o < PMPM_LINK_PIECE_MAX ? PMPM_LINK_PARAMS_BODY - o : PMPM_LINK_PIECE_MAX;
        body[0] = (uint8_t)(o & 0xFFu);
        body[1] = (uint8_t)(o >> 8);
        memcpy(body + 2, blk + o, k);
        starts[np] = t;
        lens[np] = pmpm_link_frame(PMPM_LINK_PARAMS, board_seq++, body, 2u + k, tmp + t, sizeof tmp - t);
        t += lens[np++];
    }
    {
        /* two different pieces. A piece repeated is neither the first (a piece at offset 0 starts the block afresh:
         * the first piece twice is the block sent twice, rightly applied) nor the last (the block is complete before
         * the repeat), and a SENSORS comes before the last piece: those disturbances leave the block intact */
        size_t a = how == 1u ? 1u + rnd() % (np - 2u) : how == 5u ? rnd() % (np - 1u) : rnd() % np;
        size_t b = (a + 1u + rnd() % (np - 1u)) % np;
        for (i = 0; i < np; ++i) {
            size_t at = i;
            if (how == 0u && i == a) {
                continue; /* lost */
            }
            if (how == 2u && (i == a || i == b)) {
                at = i == a ? b : a; /* swapped */
            }
            memcpy(f + n, tmp + starts[at], lens[at]);
            if (how == 3u && i == a) {
                /* one bit of a data byte (not a COBS code byte, not the delimiter), kept non-zero */
                size_t j, k = 0, code_at = 0;
                for (j = 0; j < 64u; ++j) {
                    k = 1u + rnd() % (lens[at] - 2u);
                    for (code_at = 0; code_at < k; code_at += f[n + code_at]) {
                    }
                    if (code_at != k) {
                        break;
                    }
                }
                if (code_at != k) {
                    uint8_t mask = (uint8_t)(1u << (rnd() % 8u));
                    f[n + k] = (uint8_t)((f[n + k] ^ mask) != 0u ? f[n + k] ^ mask : f[n + k] ^ 0x80u);
                } else {
                    f[n + 1u] ^= 0x01u; /* (a frame of code bytes only: any change breaks it) */
                }
            }
            if (how == 4u && i == a) {
                lens[at] = 1u + rnd() % (lens[at] - 1u); /* cut: no delimiter */
            }
            n += lens[at];
            if (how == 1u && i == a) {
                memcpy(f + n, tmp + starts[at], lens[at]); /* repeated */
                n += lens[at];
            }
            if (how == 5u && i == a) {
                uint8_t body[PMPM_LINK_SENSORS_BODY] = { 0 };
                body[0] = (uint8_t)(board_sample & 0xFFu);
                body[1] = (uint8_t)((board_sample >> 8) & 0xFFu);
                body[2] = (uint8_t)((board_sample >> 16) & 0xFFu);
                body[3] = (uint8_t)(board_sample >> 24);
                n += pmpm_link_frame(PMPM_LINK_SENSORS, board_seq++, body, sizeof body, f + n, cap - n);
            }
        }
    }
    return n;
}

static void blocks_test(long rounds, long *violations)
{
    long blocks = 0, intact = 0, disturbed = 0, disturbed_applied = 0, mismatches = 0, resync = 0, k;
    uint8_t blk[PMPM_LINK_PARAMS_BODY];
    static uint8_t f[PMPM_LINK_MAX_ENCODED * (PMPM_LINK_PARAMS_BODY / PMPM_LINK_PIECE_MAX + 4)];
    size_t i, n;
    uint8_t hello[4] = { 0u, (uint8_t)PMPM_LINK_NQ, 0u, 0u };
    pmpm_link_board_init(&board, PMPM_LINK_BOARD_HOST, 100u);
    pmpm_link_board_stage(&board, staging, out);
    n = pmpm_link_frame(PMPM_LINK_HELLO, board_seq++, hello, sizeof hello, f, sizeof f);
    (void)board_feed(f, n, violations);
    board_sample = 0u;
    if (!board.running) {
        ++*violations;
    }
    for (k = 0; k < rounds; ++k) {
        uint32_t how = rnd() % 12u; /* 0..5 disturbed, 6..11 intact */
        int applied;
        for (i = 0; i < sizeof blk; ++i) {
            blk[i] = rnd() % 4u == 0u ? 0u : (uint8_t)rnd();
        }
        ++blocks;
        n = block_frames(blk, how < 6u ? how : 6u, f, sizeof f);
        applied = board_feed(f, n, violations);
        if (how < 6u) {
            ++disturbed;
            disturbed_applied += applied != 0;
            /* the next intact block (a cut piece first costs the frame it ran into: here, that block's first piece,
             * so the block is sent twice; a stream that ends mid-frame is closed by a delimiter) */
            f[0] = 0u;
            (void)board_feed(f, 1u, violations);
            n = block_frames(blk, 6u, f, sizeof f);
            applied = board_feed(f, n, violations);
            resync += applied != 1;
        } else {
            ++intact;
            resync += applied != 1;
        }
        if (applied != 0 && memcmp(staging, blk, sizeof blk) != 0) {
            ++mismatches;
        }
    }
    printf(" blocks %ld blocks_intact %ld blocks_disturbed %ld disturbed_applied %ld block_mismatches %ld"
           " block_resync_failures %ld",
           blocks, intact, disturbed, disturbed_applied, mismatches, resync);
    if (disturbed_applied != 0 || mismatches != 0 || resync != 0) {
        ++*violations;
    }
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
    printf("frames %ld accepted %ld corrupted %ld rejected %ld false_accepts %ld bitflip_escapes %ld resync_failures %ld",
           frames, accepted, corrupted, rejected, false_accepts, bitflip_escapes, resync_failures);
    blocks_test(rounds / 10, &violations);
    printf(" violations %ld\n", violations);
    return (bitflip_escapes == 0 && resync_failures == 0 && violations == 0) ? 0 : 1;
}
