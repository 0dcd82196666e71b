/* pmpm_math.c: single-precision math of the generated controller (see pmpm_config.h).
 *
 * pmpm_powf(x, y) = 2^(y log2 x), the float build's pmpm_pow (unless PMPM_LIBM_POWF is 1). newlib's
 * powf (fdlibm, with extra-precision arithmetic) takes about 165 instructions a call on a Cortex-M4F
 * and a step makes several calls (9 with the default config: flow functions, muscle-length derivatives);
 * this one takes about 95, and about 20 for y = +-1/2 and +-3/2, done by the square root (1.5 ulp).
 * Otherwise: log2 of the mantissa m in [1/sqrt 2, sqrt 2] by an atanh series (truncation 2e-9),
 * 2^f on [-1/2, 1/2] by a degree-6 minimax polynomial (2e-9), the integer part of y log2 x split off
 * exactly; relative error about (4 |y log2 m| + 4) ulp: 1.5 ulp on the flow function's r^(1/kappa),
 * r in [P_cr, 1] (tests/test_firmware.py measures it against double pow). C99 results for zero,
 * negative, infinite, NaN and subnormal arguments.
 *
 * pmpm_sinf, pmpm_cosf: the float build's pmpm_sin, pmpm_cos (unless PMPM_LIBM_SINF is 1). newlib's sinf and
 * cosf reduce every argument through __kernel_rem_pio2f (Payne-Hanek, a 416-byte frame) and take about 3 KiB
 * of flash; here x = k pi/2 + r by a Cody-Waite reduction with pi/2 as three floats (72 bits) and one fused
 * multiply-add per part (VFMA on the M4F: each step rounds once, relative to the small remainder), then the
 * minimax polynomials of Cephes on |r| <= pi/4. Arguments: the platform angles (|x| < 1) and the reference
 * program's phases 2 pi t / T, which grow with t. Beyond |x| = 65536 the argument is first brought below by
 * subtracting whole turns (2pi as three floats). Error against double libm (tests/test_firmware.py): see
 * the README, Firmware.
 */
#include <float.h>
#include <stdint.h>
#include <string.h>

#include "pmpm_config.h"

static uint32_t bits_of(float x)
{
    uint32_t u;
    memcpy(&u, &x, sizeof u);
    return u;
}

static float float_of(uint32_t u)
{
    float x;
    memcpy(&x, &u, sizeof x);
    return x;
}

/* 2^n for n in [-126, 127] */
static float exp2_int(int32_t n)
{
    return float_of((uint32_t)(n + 127) << 23);
}

/* x rounded to an integer, |x| < 2^22: adding 1.5 2^23 rounds off the fraction (to nearest even)
 * where float arithmetic is done in float (FLT_EVAL_METHOD 0: Cortex-M4F, x86-64 SSE) */
static float round_float(float x)
{
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD == 0
    const float shift = 12582912.0f;
    return (x + shift) - shift;
#else
    return (float)(int32_t)(x >= 0.0f ? x + 0.5f : x - 0.5f);
#endif
}

/* x^y for x = (bits ux) 2^e0 > 0 with ux a positive normal float, y finite */
static float powf_core(uint32_t ux, int32_t e0, float y)
{
    int32_t e = (int32_t)((ux >> 23) & 0xFFu) - 127 + e0;
    float m = float_of((ux & 0x007FFFFFu) | 0x3F800000u); /* [1, 2) */
    float s, z, l, yh, a, t, ra, b, rb, f, p;
    int32_t n, n1;

    if (m > 1.41421356f) {
        m *= 0.5f;
        e += 1;
    }
    /* log2 m = 2 atanh(s) / ln 2, s = (m - 1) / (m + 1), |s| <= 0.1716 */
    s = (m - 1.0f) / (m + 1.0f);
    z = s * s;
    l = s * (2.88539008f + z * (0.961796694f + z * (0.577078017f + z * (0.412198583f + z * 0.320598898f))));
    /* y log2 x = a + t, a = yh e exact (yh: y to 12 significant bits, |e| <= 150) */
    yh = float_of(bits_of(y) & 0xFFFFF000u);
    a = yh * (float)e;
    t = y * l + (y - yh) * (float)e;
    if (!(a + t < 200.0f && a + t > -200.0f)) {
        return a + t > 0.0f ? float_of(0x7F800000u) : 0.0f; /* overflow, underflow */
    }
    /* here |a| < 400 (e != 0 makes |e + l| >= 1/2), |t| < 600: the integer parts are exact */
    ra = round_float(a);
    b = (a - ra) + t;
    rb = round_float(b);
    f = b - rb; /* |f| <= 1/2 */
    n = (int32_t)ra + (int32_t)rb;
    p = 1.0f + f * (0.693147182f + f * (0.240226477f + f * (0.0555033237f +
        f * (0.00961843692f + f * (0.0013398875f + f * 0.000153533605f)))));
    if (n >= -126 && n <= 127) {
        return p * exp2_int(n);
    }
    /* |n| <= 201: two exact-range scalings; overflow gives inf, a subnormal result rounds once */
    n1 = n / 2;
    return (p * exp2_int(n1)) * exp2_int(n - n1);
}

/* y an integer: 0 no, 1 odd, 2 even */
static int integer_kind(float y)
{
    const float ay = y < 0.0f ? -y : y;
    int32_t i;
    if (ay >= 16777216.0f) {
        return 2; /* every float this large is an even integer */
    }
    i = (int32_t)ay;
    if ((float)i != ay) {
        return 0;
    }
    return (i & 1) ? 1 : 2;
}

/* every other x, y (cold: compiled for size, as the flow function takes the fast path of pmpm_powf) */
static PMPM_COLD float powf_general(float x, float y)
{
    uint32_t ux = bits_of(x);
    const uint32_t uy = bits_of(y) & 0x7FFFFFFFu;
    int32_t e0 = 0;
    int negate = 0;
    float ax, r;
    int kind;

    if (!(ux - 0x00800000u < 0x7F000000u && uy < 0x7F800000u)) {
        /* the C99 special cases */
        if (uy == 0u || x == 1.0f) {
            return 1.0f;
        }
        if (x != x || y != y) {
            return x + y;
        }
        ax = float_of(ux & 0x7FFFFFFFu);
        if (uy == 0x7F800000u) { /* y = +-inf */
            if (ax == 1.0f) {
                return 1.0f;
            }
            return ((ax > 1.0f) == (y > 0.0f)) ? float_of(0x7F800000u) : 0.0f;
        }
        if ((ux >> 31) != 0u) { /* x negative or -0: |x|^y, negated for an odd integer y */
            kind = integer_kind(y);
            if (kind == 0 && x != 0.0f && ax != float_of(0x7F800000u)) {
                return float_of(0x7FC00000u); /* finite negative ** non-integer: NaN */
            }
            negate = kind == 1;
            x = ax;
            ux = bits_of(ax);
        }
        if (x == 0.0f) {
            r = y > 0.0f ? 0.0f : float_of(0x7F800000u);
            return negate ? -r : r;
        }
        if (ux == 0x7F800000u) { /* x = +inf */
            r = y > 0.0f ? x : 0.0f;
            return negate ? -r : r;
        }
        if (ux < 0x00800000u) {
            ux = bits_of(x * 16777216.0f); /* x positive subnormal: x 2^24 is normal */
            e0 = -24;
        }
    }
    if (e0 == 0 && (uy == 0x3FC00000u || uy == 0x3F000000u)) { /* |y| = 3/2 or 1/2: by the square root */
        const float q = sqrtf(x);
        if (uy == 0x3F000000u) {
            r = y < 0.0f ? 1.0f / q : q;
        } else {
            r = y < 0.0f ? (1.0f / x) / q : x * q; /* (1/x)/q: no overflow of x q for a representable result */
        }
    } else {
        r = powf_core(ux, e0, y);
    }
    return negate ? -r : r;
}

float pmpm_powf(float x, float y)
{
    const uint32_t ux = bits_of(x);
    const uint32_t uy = bits_of(y) & 0x7FFFFFFFu;

    if (ux - 0x3F000000u <= 0x00800000u && uy <= 0x40800000u) {
        /* x in [1/2, 1], |y| <= 4 (the flow function's r^(1/kappa), r in [P_cr, 1]): no exponent to split
         * off, |y log2 x| <= 4, no overflow; y log2 x = y (e + l) with e = 0 or -1 by one fused multiply-add */
        float m = x;
        float e = 0.0f;
        float s, z, l, t, rt, f, p;
        if (x < 0.70710678f) {
            m = 2.0f * x;
            e = -1.0f;
        }
        s = (m - 1.0f) / (m + 1.0f);
        z = s * s;
        l = s * (2.88539008f + z * (0.961796694f + z * (0.577078017f + z * (0.412198583f + z * 0.320598898f))));
        t = fmaf(y, l, y * e);
        rt = round_float(t);
        f = t - rt;
        p = 1.0f + f * (0.693147182f + f * (0.240226477f + f * (0.0555033237f +
            f * (0.00961843692f + f * (0.0013398875f + f * 0.000153533605f)))));
        return p * exp2_int((int32_t)rt);
    }
    return powf_general(x, y);
}

#if !PMPM_LIBM_SINF
/* pi/2 = PIO2_1 + PIO2_2 + PIO2_3 (+ 1e-23), 2 pi = TWOPI_1 + TWOPI_2 + TWOPI_3 (+ 4e-23): each the float
 * nearest to what is left */
#define PIO2_1 1.57079637050628662109375f
#define PIO2_2 -4.37113882867379300296306610107421875e-8f
#define PIO2_3 -1.71512451000588187049562417209106587e-15f
#define TWOPI_1 6.2831854820251464843750f
#define TWOPI_2 -1.74845553146951715683e-7f
#define TWOPI_3 -6.86049804002352750198e-15f
#define TWO_OVER_PI 0.636619746685028076171875f
#define ONE_OVER_TWOPI 0.15915493667125701904296875f

/* r = x - k pi/2, |r| <= pi/4 (to a few ulp), for |x| <= 65536; returns k mod 4 */
static uint32_t reduce_pio2(float x, float *r)
{
    float k;
    if (!(x <= 65536.0f && x >= -65536.0f)) {
        if (x - x != 0.0f) { /* NaN or infinite: NaN */
            *r = x - x;
            return 0u;
        }
        /* whole turns off: after each pass |x| shrinks by about 2^22 (at most 5 passes for a float) */
        while (!(x <= 65536.0f && x >= -65536.0f)) {
            float m = x * ONE_OVER_TWOPI;
            if (m < 8388608.0f && m > -8388608.0f) {
                m = (float)(int32_t)m; /* below 2^23 truncate; above, every float is an integer */
            }
            x = fmaf(-m, TWOPI_1, x);
            x = fmaf(-m, TWOPI_2, x);
            x = fmaf(-m, TWOPI_3, x);
        }
    }
    k = round_float(x * TWO_OVER_PI);
    x = fmaf(-k, PIO2_1, x);
    x = fmaf(-k, PIO2_2, x);
    *r = fmaf(-k, PIO2_3, x);
    return (uint32_t)(int32_t)k & 3u;
}

/* Cephes sinf, cosf on |r| <= pi/4, z = r^2 */
static float sin_kernel(float r, float z)
{
    return r + r * z * (-1.6666654611e-1f + z * (8.3321608736e-3f + z * -1.9515295891e-4f));
}

static float cos_kernel(float z)
{
    return (1.0f - 0.5f * z) + z * z * (4.166664568298827e-2f + z * (-1.388731625493765e-3f + z * 2.443315711809948e-5f));
}

/* sin x and cos x: |x| <= pi/4 (the platform angles) needs no reduction */
pmpm_sincos_t pmpm_sincosf(float x)
{
    pmpm_sincos_t out;
    float r;
    uint32_t q;
    float z, sn, cs;
    if (x <= 0.785398163f && x >= -0.785398163f) {
        z = x * x;
        out.s = sin_kernel(x, z);
        out.c = cos_kernel(z);
        return out;
    }
    q = reduce_pio2(x, &r);
    z = r * r;
    sn = sin_kernel(r, z);
    cs = cos_kernel(z);
    out.s = (q & 1u) != 0u ? cs : sn; /* sin(r + q pi/2) */
    out.c = (q & 1u) != 0u ? -sn : cs; /* cos(r + q pi/2) */
    if ((q & 2u) != 0u) {
        out.s = -out.s;
        out.c = -out.c;
    }
    return out;
}

/* one implementation for the three (the generated law calls pmpm_sincosf) */
float pmpm_sinf(float x)
{
    return pmpm_sincosf(x).s;
}

float pmpm_cosf(float x)
{
    return pmpm_sincosf(x).c;
}
#endif
