/* params_random.c: seeded random harness of pmpm_params_apply (the runtime parameter block).
 *
 *   params_random <n_blocks> <seed>       (build with -DWS_LO=a,b -DWS_HI=c,d, the workspace of the config)
 *
 * Valid blocks, and mutations of them: bit flips with the CRC kept (must fail the CRC) or recomputed
 * (value-level corruption), NaN / Inf / negative / zero / huge values in one field, a wrong version, n_q
 * or length field, truncated or extended blocks, wholly random bytes. Each block goes to
 * pmpm_params_apply; an independent check here decides whether the block is valid. A violation: an
 * accepted invalid block, a rejected valid one, state changed on a reject, or an accepted block whose
 * values did not all land. Prints the counts; exits 1 on any violation.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pmpm_params.h"

static const double ws_lo[PMPM_NQ] = {WS_LO};
static const double ws_hi[PMPM_NQ] = {WS_HI};

#define NS PMPM_TRAJ_MAX_SINES
/* the block's offsets are the generated header's (PMPM_PARAMS_OFF_*, rendered from pmpm_codegen/link/params_layout.py);
 * the real values: the 4-byte slots from the design vector to the CRC, less the two u32 (kind, n_sines) */
#define N_FLOATS ((PMPM_PARAMS_OFF_CRC - PMPM_PARAMS_OFF_DESIGN) / 4u - 2u)

#include "crc16_ref.h"
#include "seeded_rng.h"

static void put_u32(uint8_t *b, uint32_t v)
{
    b[0] = (uint8_t)v;
    b[1] = (uint8_t)(v >> 8);
    b[2] = (uint8_t)(v >> 16);
    b[3] = (uint8_t)(v >> 24);
}

static uint32_t u32_at(const uint8_t *b)
{
    return (uint32_t)b[0] | ((uint32_t)b[1] << 8) | ((uint32_t)b[2] << 16) | ((uint32_t)b[3] << 24);
}

static void put_f(uint8_t *b, double x)
{
    float f = (float)x;
    uint32_t u;
    memcpy(&u, &f, 4);
    put_u32(b, u);
}

static double f_at(const uint8_t *b)
{
    uint32_t u = u32_at(b);
    float f;
    memcpy(&f, &u, 4);
    return (double)f;
}

static void seal(uint8_t *b)
{
    uint16_t c = crc16(b, PMPM_PARAMS_OFF_CRC);
    b[PMPM_PARAMS_OFF_CRC] = (uint8_t)c;
    b[PMPM_PARAMS_OFF_CRC + 1u] = (uint8_t)(c >> 8);
}

static void valid_block(uint8_t *b)
{
    int i, j, h;
    uint32_t kind = (uint32_t)(next_u64() % 4u);
    uint32_t ns = (uint32_t)(next_u64() % (NS + 1u));
    memset(b, 0, PMPM_PARAMS_SIZE);
    b[PMPM_PARAMS_OFF_VERSION] = PMPM_PARAMS_VERSION;
    b[PMPM_PARAMS_OFF_N_Q] = PMPM_NQ;
    b[PMPM_PARAMS_OFF_LENGTH] = (uint8_t)(PMPM_PARAMS_SIZE & 0xFFu);
    b[PMPM_PARAMS_OFF_LENGTH + 1u] = (uint8_t)(PMPM_PARAMS_SIZE >> 8);
    put_u32(b + PMPM_PARAMS_OFF_MODE, (uint32_t)(next_u64() % 3u));
    for (i = 0; i < PMPM_NDESIGN; ++i) {
        put_f(b + PMPM_PARAMS_OFF_DESIGN + 4 * i, uniform(1e-3, 1e4));
    }
    put_f(b + PMPM_PARAMS_OFF_DESIGN + 4 * PMPM_DESIGN_PRESSURE_FILTER, uniform(0.01, 1.0));
    for (i = 0; i < PMPM_NPID_GAINS; ++i) {
        put_f(b + PMPM_PARAMS_OFF_PID_GAINS + 4 * i, (next_u64() % 4u) == 0u ? 0.0 : uniform(0.0, 100.0));
    }
    put_u32(b + PMPM_PARAMS_OFF_KIND, kind);
    for (j = 0; j < PMPM_NQ; ++j) {
        double c = 0.5 * (ws_lo[j] + ws_hi[j]), r = 0.5 * (ws_hi[j] - ws_lo[j]);
        put_f(b + PMPM_PARAMS_OFF_START + 4 * j, c + uniform(-0.4, 0.4) * r);
        put_f(b + PMPM_PARAMS_OFF_GOAL + 4 * j, c + uniform(-0.9, 0.9) * r);
        put_f(b + PMPM_PARAMS_OFF_AMPLITUDE + 4 * j, uniform(-0.4, 0.4) * r);
        put_f(b + PMPM_PARAMS_OFF_PHASE + 4 * j, uniform(-7.0, 7.0));
        for (h = 0; h < NS; ++h) {
            put_f(b + PMPM_PARAMS_OFF_SINE_AMPLITUDE + 4 * (h * PMPM_NQ + j), ns ? uniform(-0.4, 0.4) * r / ns : 0.0);
            put_f(b + PMPM_PARAMS_OFF_SINE_PHASE + 4 * (h * PMPM_NQ + j), uniform(-7.0, 7.0));
        }
    }
    put_f(b + PMPM_PARAMS_OFF_RISE_TIME, uniform(0.01, 10.0));
    put_f(b + PMPM_PARAMS_OFF_T0, uniform(0.0, 10.0));
    put_f(b + PMPM_PARAMS_OFF_PERIOD, uniform(0.01, 100.0));
    put_f(b + PMPM_PARAMS_OFF_FADE, uniform(0.01, 10.0));
    put_u32(b + PMPM_PARAMS_OFF_N_SINES, ns);
    for (h = 0; h < NS; ++h) {
        put_f(b + PMPM_PARAMS_OFF_HARMONIC + 4 * h, (double)(h + 1));
    }
    seal(b);
}

static int fin(double x) { return isfinite(x); }

/* entry i of the block's design vector */
static double design_at(const uint8_t *b, int i) { return f_at(b + PMPM_PARAMS_OFF_DESIGN + 4 * i); }

static int in_ws(const uint8_t *c, const double *r)
{
    int j;
    for (j = 0; j < PMPM_NQ; ++j) {
        double x = f_at(c + 4 * j), rj = r ? r[j] : 0.0;
        if (!(x - rj >= ws_lo[j] && x + rj <= ws_hi[j])) {
            return 0;
        }
    }
    return 1;
}

/* the independent check: 1 if the block must be accepted */
static int block_valid(const uint8_t *b, size_t len)
{
    size_t i;
    int j, h;
    uint32_t kind, ns;
    double r[PMPM_NQ];
    if (len != PMPM_PARAMS_SIZE || b[PMPM_PARAMS_OFF_VERSION] != PMPM_PARAMS_VERSION || b[PMPM_PARAMS_OFF_N_Q] != PMPM_NQ ||
        b[PMPM_PARAMS_OFF_LENGTH] != (PMPM_PARAMS_SIZE & 0xFFu) || b[PMPM_PARAMS_OFF_LENGTH + 1u] != (PMPM_PARAMS_SIZE >> 8) ||
        crc16(b, PMPM_PARAMS_OFF_CRC) != (uint16_t)(b[PMPM_PARAMS_OFF_CRC] | (b[PMPM_PARAMS_OFF_CRC + 1u] << 8))) {
        return 0;
    }
    if (u32_at(b + PMPM_PARAMS_OFF_MODE) > 2u) {
        return 0;
    }
    for (i = PMPM_PARAMS_OFF_DESIGN; i < PMPM_PARAMS_OFF_KIND; i += 4) {
        if (!fin(f_at(b + i)) || f_at(b + i) < 0.0) {
            return 0;
        }
    }
    for (j = 0; j < PMPM_NQ; ++j) {
        if (design_at(b, PMPM_DESIGN_KC + j) <= 0.0 || design_at(b, PMPM_DESIGN_K2 + j) <= 0.0 ||
            design_at(b, PMPM_DESIGN_EPS2 + j) <= 0.0) {
            return 0;
        }
    }
    for (j = 0; j < 3; ++j) {
        if (design_at(b, PMPM_DESIGN_K3 + j) <= 0.0 || design_at(b, PMPM_DESIGN_EPS3 + j) <= 0.0) {
            return 0;
        }
    }
    if (design_at(b, PMPM_DESIGN_PRESSURE_FILTER) <= 0.0 || design_at(b, PMPM_DESIGN_PRESSURE_FILTER) > 1.0) {
        return 0;
    }
    kind = u32_at(b + PMPM_PARAMS_OFF_KIND);
    ns = u32_at(b + PMPM_PARAMS_OFF_N_SINES);
    if (kind > 3u || ns > NS) {
        return 0;
    }
    for (i = PMPM_PARAMS_OFF_START; i < PMPM_PARAMS_OFF_CRC; i += 4) {
        if (i != PMPM_PARAMS_OFF_N_SINES && !fin(f_at(b + i))) {
            return 0;
        }
    }
    if (!(f_at(b + PMPM_PARAMS_OFF_RISE_TIME) > 0.0) || !(f_at(b + PMPM_PARAMS_OFF_PERIOD) > 0.0) ||
        !(f_at(b + PMPM_PARAMS_OFF_FADE) > 0.0)) {
        return 0;
    }
    if (!in_ws(b + PMPM_PARAMS_OFF_START, NULL)) {
        return 0;
    }
    if (kind == 1u) {
        return in_ws(b + PMPM_PARAMS_OFF_GOAL, NULL);
    }
    for (j = 0; j < PMPM_NQ; ++j) {
        r[j] = 0.0;
        if (kind == 2u) {
            r[j] = fabs(f_at(b + PMPM_PARAMS_OFF_AMPLITUDE + 4 * j));
        } else if (kind == 3u) {
            for (h = 0; h < (int)ns; ++h) {
                r[j] += fabs(f_at(b + PMPM_PARAMS_OFF_SINE_AMPLITUDE + 4 * (h * PMPM_NQ + j)));
            }
        }
    }
    return in_ws(b + PMPM_PARAMS_OFF_START, r);
}

/* every value of an accepted block landed */
static int landed(const pmpm_ctrl_t *c, const pmpm_traj_t *t, const uint8_t *b)
{
    int i, j, h;
    if (c->mode != u32_at(b + PMPM_PARAMS_OFF_MODE) || t->kind != u32_at(b + PMPM_PARAMS_OFF_KIND) ||
        t->n_sines != u32_at(b + PMPM_PARAMS_OFF_N_SINES)) {
        return 0;
    }
    for (i = 0; i < PMPM_NDESIGN; ++i) {
        if ((double)c->design[i] != design_at(b, i)) {
            return 0;
        }
    }
    for (i = 0; i < PMPM_NPID_GAINS; ++i) {
        if ((double)c->pid_gains[i] != f_at(b + PMPM_PARAMS_OFF_PID_GAINS + 4 * i)) {
            return 0;
        }
    }
    for (j = 0; j < PMPM_NQ; ++j) {
        if ((double)t->start[j] != f_at(b + PMPM_PARAMS_OFF_START + 4 * j) ||
            (double)t->goal[j] != f_at(b + PMPM_PARAMS_OFF_GOAL + 4 * j) ||
            (double)t->amplitude[j] != f_at(b + PMPM_PARAMS_OFF_AMPLITUDE + 4 * j) ||
            (double)t->phase[j] != f_at(b + PMPM_PARAMS_OFF_PHASE + 4 * j)) {
            return 0;
        }
        for (h = 0; h < NS; ++h) {
            if ((double)t->sine_amplitude[h][j] != f_at(b + PMPM_PARAMS_OFF_SINE_AMPLITUDE + 4 * (h * PMPM_NQ + j)) ||
                (double)t->sine_phase[h][j] != f_at(b + PMPM_PARAMS_OFF_SINE_PHASE + 4 * (h * PMPM_NQ + j))) {
                return 0;
            }
        }
    }
    for (h = 0; h < NS; ++h) {
        if ((double)t->harmonic[h] != f_at(b + PMPM_PARAMS_OFF_HARMONIC + 4 * h)) {
            return 0;
        }
    }
    return (double)t->rise_time == f_at(b + PMPM_PARAMS_OFF_RISE_TIME) && (double)t->t0 == f_at(b + PMPM_PARAMS_OFF_T0) &&
           (double)t->period == f_at(b + PMPM_PARAMS_OFF_PERIOD) && (double)t->fade == f_at(b + PMPM_PARAMS_OFF_FADE);
}

static const double special[] = {NAN, INFINITY, -INFINITY, 0.0, -0.0, -1.0, 1e-45, 3.0e38, -3.0e38, 1e30, 2.0, 0.5};

int main(int argc, char **argv)
{
    static uint8_t buf[2 * PMPM_PARAMS_SIZE];
    static pmpm_ctrl_t ctrl, ctrl_before;
    static pmpm_traj_t prog, prog_before;
    long n = argc > 1 ? atol(argv[1]) : 100000;
    long k, accepted = 0, rejected = 0, valid = 0, violations = 0, crc_kept = 0;
    rng_state = (argc > 2 ? strtoull(argv[2], NULL, 10) : 1u) * 0x9E3779B97F4A7C15ULL + 1u;
    pmpm_ctrl_init(&ctrl);
    memset(&prog, 0, sizeof prog);
    for (k = 0; k < n; ++k) {
        size_t len = PMPM_PARAMS_SIZE;
        uint32_t r, st;
        int ok;
        valid_block(buf);
        switch (next_u64() % 8u) {
        case 0: /* valid */
            break;
        case 1: /* bit flips, CRC kept */
            for (r = 1u + (uint32_t)(next_u64() % 3u); r > 0u; --r) {
                size_t at = (size_t)(next_u64() % PMPM_PARAMS_OFF_CRC);
                buf[at] ^= (uint8_t)(1u << (next_u64() % 8u));
            }
            ++crc_kept;
            break;
        case 2: /* bit flips, CRC recomputed */
            for (r = 1u + (uint32_t)(next_u64() % 3u); r > 0u; --r) {
                size_t at = (size_t)(next_u64() % PMPM_PARAMS_OFF_CRC);
                buf[at] ^= (uint8_t)(1u << (next_u64() % 8u));
            }
            seal(buf);
            break;
        case 3: /* one real field special, CRC recomputed */
            put_f(buf + PMPM_PARAMS_OFF_DESIGN + 4u * (size_t)(next_u64() % N_FLOATS),
                  special[next_u64() % (sizeof special / sizeof special[0])]);
            if (next_u64() % 4u == 0u) {
                put_u32(buf + (next_u64() % 2u ? PMPM_PARAMS_OFF_KIND : PMPM_PARAMS_OFF_N_SINES),
                        (uint32_t)(next_u64() % 16u));
            }
            if (next_u64() % 4u == 0u) {
                put_u32(buf + PMPM_PARAMS_OFF_MODE, (uint32_t)(next_u64() % 5u));
            }
            seal(buf);
            break;
        case 4: /* the header (the bytes before the mode) */
            buf[next_u64() % PMPM_PARAMS_OFF_MODE] = (uint8_t)next_u64();
            seal(buf);
            break;
        case 5: /* truncated or extended */
            len = (size_t)(next_u64() % sizeof buf);
            if (len > PMPM_PARAMS_SIZE) {
                memset(buf + PMPM_PARAMS_SIZE, (int)(next_u64() & 0xFFu), len - PMPM_PARAMS_SIZE);
            }
            break;
        case 6: /* random bytes, sometimes with a right header and CRC */
            for (r = 0; r < PMPM_PARAMS_SIZE; ++r) {
                buf[r] = (uint8_t)next_u64();
            }
            if (next_u64() % 2u) {
                buf[PMPM_PARAMS_OFF_VERSION] = PMPM_PARAMS_VERSION;
                buf[PMPM_PARAMS_OFF_N_Q] = PMPM_NQ;
                buf[PMPM_PARAMS_OFF_LENGTH] = (uint8_t)(PMPM_PARAMS_SIZE & 0xFFu);
                buf[PMPM_PARAMS_OFF_LENGTH + 1u] = (uint8_t)(PMPM_PARAMS_SIZE >> 8);
                seal(buf);
            }
            break;
        default: /* a program outside the workspace, a zero gain */
            if (next_u64() % 2u) {
                put_f(buf + PMPM_PARAMS_OFF_START + 4u * (size_t)(next_u64() % (4u * PMPM_NQ)), uniform(-1.0, 1.0));
            } else {
                put_f(buf + PMPM_PARAMS_OFF_DESIGN + 4u * (size_t)(next_u64() % PMPM_NDESIGN), 0.0);
            }
            seal(buf);
            break;
        }
        ok = block_valid(buf, len);
        valid += ok;
        ctrl_before = ctrl;
        prog_before = prog;
        st = pmpm_params_apply(&ctrl, &prog, buf, (uint32_t)len);
        if (st == 0u) {
            ++accepted;
            if (!ok || !landed(&ctrl, &prog, buf)) {
                ++violations;
                if (violations < 5) printf("violation: accepted block %ld (valid %d)\n", k, ok);
            }
        } else {
            ++rejected;
            if (st != PMPM_STATUS_PARAMS_REJECTED || ok || memcmp(&ctrl, &ctrl_before, sizeof ctrl) != 0 ||
                memcmp(&prog, &prog_before, sizeof prog) != 0) {
                ++violations;
                if (violations < 5) printf("violation: rejected block %ld (valid %d, status 0x%x)\n", k, ok, (unsigned)st);
            }
        }
    }
    printf("blocks %ld valid %ld accepted %ld rejected %ld crc_kept %ld violations %ld\n", n, valid, accepted, rejected,
           crc_kept, violations);
    return violations != 0;
}
