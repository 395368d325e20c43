/* float32 elementary functions of imuq's own: see trig_f32.h for the error bounds and the
 * special values. Coefficients: Cephes' single-precision minimax polynomials (S. L. Moshier,
 * Cephes Math Library 2.2: sinf.c, atanf.c, expf.c, logf.c), on the reduced ranges named at
 * each polynomial; reduction constants are pi/2 and ln 2 split so that k * HI is exact. */
#include "trig_f32.h"

#include <stdint.h>

#include "imuq_math.h"
#include "imuq_mem.h"

#define FMA(a, b, c) IMUQ_FMAF(a, b, c)

static uint32_t bits_of(float x)
{
    uint32_t u;
    IMUQ_MEMCPY(&u, &x, sizeof u);
    return u;
}

static float from_bits(uint32_t u)
{
    float x;
    IMUQ_MEMCPY(&x, &u, sizeof x);
    return x;
}

#define SIGN_BIT 0x80000000u
#define EXP_MASK 0x7F800000u
#define ABS_MASK 0x7FFFFFFFu

/* ---- sine and cosine -------------------------------------------------------------------- */
/* pi/2 = P1 + P2 + P3 + P4 + O(6e-17); P1, P2 and P3 have 8 significant bits each, so k * P1,
 * k * P2 and k * P3 are exact for k < 2^16 (|x| <= 65536 gives k <= 41722). */
#define TWO_OVER_PI 0.636619772367581343f
#define P1 1.5703125f
#define P2 4.825592041015625e-4f
#define P3 1.2665987014770508e-6f
#define P4 9.920935796805404e-10f
#define SIN_COS_ACCURATE_MAX 65536.0f /* beyond: reduce_large */
#define SINCOS_SMALL_MAX 1073741824.0f /* imuq_sincosf_small: kf < 2^30 fits uint32 */

/* sin r and cos r for |r| <= pi/4 (plus rounding): Cephes sinf.c / cosf.c polynomials. */
static float sin_poly(float r)
{
    const float z = r * r;
    return FMA(r * z, FMA(FMA(-1.9515295891e-4f, z, 8.3321608736e-3f), z, -1.6666654611e-1f), r);
}

static float cos_poly(float r)
{
    const float z = r * r;
    const float p = FMA(FMA(2.443315711809948e-5f, z, -1.388731625493765e-3f), z,
                        4.166664568298827e-2f);
    return FMA(z * z, p, FMA(-0.5f, z, 1.0f));
}

/* 2/pi in binary, bits 1..288 (word 0 holds bits 1..32), for the exact reduction of large
 * arguments (Payne-Hanek). */
static const uint32_t two_over_pi_bits[9] = {0xA2F9836Eu, 0x4E441529u, 0xFC2757D1u,
                                             0xF534DDC0u, 0xDB629599u, 0x3C439041u,
                                             0xFE5163ABu, 0xDEBBC561u, 0xB7246E3Au};

/* Bits pos+1 .. pos+32 of 2/pi, for -32 < pos <= 224 (bits at index <= 0 are zero). */
static uint32_t two_over_pi_word(int32_t pos)
{
    uint32_t i;
    uint32_t sh;
    if (pos < 0) {
        return two_over_pi_bits[0] >> (uint32_t)(-pos);
    }
    i = (uint32_t)pos / 32u;
    sh = (uint32_t)pos % 32u;
    return (sh == 0u) ? two_over_pi_bits[i]
                      : (two_over_pi_bits[i] << sh) | (two_over_pi_bits[i + 1u] >> (32u - sh));
}

/* For finite ax > 65536: ax (2/pi) = k + f exactly enough (62 fraction bits of a 96-bit
 * window), f in [-1/2, 1/2); returns r = f pi/2 and k mod 4 in *quadrant. ax = m 2^e with
 * m < 2^24 and e >= -7: window bits of weight >= 4 (index <= e - 2) only add multiples of 4. */
static float reduce_large(float ax, uint32_t *quadrant)
{
    const uint32_t u = bits_of(ax);
    const uint32_t m = (u & 0x007FFFFFu) | 0x00800000u;
    const int32_t pos = (int32_t)(u >> 23) - 150 - 2;
    const uint32_t w0 = two_over_pi_word(pos);
    const uint32_t w1 = two_over_pi_word(pos + 32);
    const uint32_t w2 = two_over_pi_word(pos + 64);
    /* (m W) mod 2^96 in three words; weight of the top word's bit 31: 2 (bit 30: 1) */
    const uint64_t t2 = (uint64_t)m * w2;
    const uint64_t t1 = (uint64_t)m * w1 + (t2 >> 32);
    const uint32_t p2 = m * w0 + (uint32_t)(t1 >> 32);
    const uint32_t p1 = (uint32_t)t1;
    const uint64_t fbits = ((uint64_t)(p2 & 0x3FFFFFFFu) << 32) | p1; /* f 2^62, f in [0, 1) */
    const uint64_t half = (uint64_t)1u << 61;
    uint32_t k = p2 >> 30;
    uint64_t mag;
    float fm;
    if (fbits >= half) { /* f >= 1/2: round k up, f - 1 < 0 */
        k += 1u;
        mag = ((uint64_t)1u << 62) - fbits;
    } else {
        mag = fbits;
    }
    *quadrant = k & 3u;
    /* |f| 2^62 < 2^61 to float from two 32-bit halves (a 64-bit conversion would call a
     * libgcc helper that, on ARMv6-M, goes through double) */
    fm = FMA((float)(uint32_t)(mag >> 32), 4294967296.0f, (float)(uint32_t)mag);
    /* f pi/2 with f = +-fm 2^-62 */
    fm = fm * (1.0f / 4611686018427387904.0f) * 1.57079632679489662f;
    return (fbits >= half) ? -fm : fm;
}

/* sin (want_cos 0) or cos (1) of x: x = k pi/2 + r, then the quadrant (k + want_cos) mod 4
 * picks +-sin r or +-cos r. */
static float sin_cos(float x, uint32_t want_cos)
{
    const uint32_t sign = bits_of(x) & SIGN_BIT;
    const float ax = IMUQ_FABSF(x);
    float r;
    float v;
    uint32_t quadrant;
    if (ax <= SIN_COS_ACCURATE_MAX) {
        const float kf = (float)(uint32_t)FMA(ax, TWO_OVER_PI, 0.5f); /* nearest k >= 0 */
        r = FMA(-kf, P4, FMA(-kf, P3, FMA(-kf, P2, FMA(-kf, P1, ax))));
        quadrant = (uint32_t)kf;
    } else if (IMUQ_ISFINITE(x)) {
        r = reduce_large(ax, &quadrant);
    } else {
        return x - x; /* NaN for NaN and +-Inf */
    }
    quadrant = (quadrant + want_cos) & 3u;
    v = ((quadrant & 1u) != 0u) ? cos_poly(r) : sin_poly(r);
    if ((quadrant & 2u) != 0u) {
        v = -v;
    }
    /* sin is odd, cos even */
    return (want_cos == 0u && sign != 0u) ? -v : v;
}

float imuq_sinf(float x)
{
    return sin_cos(x, 0u);
}

float imuq_cosf(float x)
{
    return sin_cos(x, 1u);
}

/* Both at once with the short reduction only (no Payne-Hanek table: the filters' angles are
 * bounded, and a firmware then links ~400 bytes less; see trig_f32.h). */
void imuq_sincosf_small(float x, float *s, float *c)
{
    const uint32_t sign = bits_of(x) & SIGN_BIT;
    float ax = IMUQ_FABSF(x);
    float r;
    float sv;
    float cv;
    uint32_t quadrant;
    if (!IMUQ_ISFINITE(x)) {
        *s = x - x; /* NaN for NaN and +-Inf */
        *c = *s;
        return;
    }
    if (ax > SINCOS_SMALL_MAX) {
        ax = 0.0f; /* outside the documented domain: taken as 0 */
    } else if (ax > SIN_COS_ACCURATE_MAX) {
        /* a whole number of turns off, in float (inexact: a point on the circle, not the
         * sine of x), then the short reduction of a small argument */
        const float turns = (float)(uint32_t)(ax * 0.159154943f);
        ax = FMA(-turns, 6.28318548f, ax);
        if (ax < 0.0f) {
            ax = 0.0f;
        }
    } else {
        /* the exact short reduction below */
    }
    {
        /* as sin_cos for ax <= 65536 (the same operations: the same results) */
        const float kf = (float)(uint32_t)FMA(ax, TWO_OVER_PI, 0.5f);
        r = FMA(-kf, P4, FMA(-kf, P3, FMA(-kf, P2, FMA(-kf, P1, ax))));
        quadrant = (uint32_t)kf & 3u;
    }
    sv = sin_poly(r);
    cv = cos_poly(r);
    if ((quadrant & 1u) != 0u) { /* sin(r + pi/2) = cos r, cos(r + pi/2) = -sin r */
        const float t = sv;
        sv = cv;
        cv = -t;
    }
    if ((quadrant & 2u) != 0u) {
        sv = -sv;
        cv = -cv;
    }
    *s = (sign != 0u) ? -sv : sv;
    *c = cv;
}

/* ---- arc tangent ------------------------------------------------------------------------- */
#define TAN_PI_8 0.414213562373095049f
#define PIO4_HI 0.785398185253143311f
#define PIO4_LO (-2.18556950009312134e-8f)
/* pi/2 and pi as float + remainder */
#define PIO2_HI 1.57079637050628662f
#define PIO2_LO (-4.37113900018624283e-8f)
#define PI_HI 3.14159274101257324f
#define PI_LO (-8.74227800037248566e-8f)

/* atan z for |z| <= tan(pi/8): Cephes atanf.c polynomial. */
static float atan_poly(float z)
{
    const float w = z * z;
    const float p = FMA(FMA(FMA(8.05374449538e-2f, w, -1.38776856032e-1f), w, 1.99777106478e-1f),
                        w, -3.33329491539e-1f);
    return FMA(z * w, p, z);
}

float imuq_atan2f(float y, float x)
{
    const uint32_t ux = bits_of(x);
    const uint32_t uy = bits_of(y);
    const float ax = IMUQ_FABSF(x);
    const float ay = IMUQ_FABSF(y);
    const uint32_t swap = (ay > ax) ? 1u : 0u;
    const float num = (swap != 0u) ? ax : ay;
    const float den = (swap != 0u) ? ay : ax;
    float a;
    if ((ux & ABS_MASK) > EXP_MASK || (uy & ABS_MASK) > EXP_MASK) {
        return x + y; /* NaN */
    }
    if ((bits_of(den) & ABS_MASK) == EXP_MASK) { /* den = Inf: atan(Inf/Inf) or atan(0) */
        a = ((bits_of(num) & ABS_MASK) == EXP_MASK) ? PIO4_HI : 0.0f;
    } else if (!(den > 0.0f)) { /* both zero */
        a = 0.0f;
    } else if (num > TAN_PI_8 * den) { /* atan t = pi/4 + atan((t - 1) / (t + 1)) */
        a = PIO4_HI + (atan_poly((num - den) / (num + den)) + PIO4_LO);
    } else {
        a = atan_poly(num / den);
    }
    if (swap != 0u) {
        a = PIO2_HI - (a - PIO2_LO);
    }
    if ((ux & SIGN_BIT) != 0u) {
        a = PI_HI - (a - PI_LO);
    }
    return ((uy & SIGN_BIT) != 0u) ? -a : a;
}

float imuq_asinf(float x)
{
    return imuq_atan2f(x, IMUQ_SQRTF((1.0f - x) * (1.0f + x)));
}

float imuq_acosf(float x)
{
    return imuq_atan2f(IMUQ_SQRTF((1.0f - x) * (1.0f + x)), x);
}

/* ---- exponential ------------------------------------------------------------------------- */
#define LOG2E_F 1.44269504088896341f
#define LN2_HI 0.693359375f /* 9 significant bits: k * LN2_HI is exact */
#define LN2_LO (-2.12194440e-4f)
#define EXP_MAX 88.7228317f  /* above: overflow */
#define EXP_MIN (-103.972084f) /* below: underflow to 0 */

/* 2^k as a float for -126 <= k <= 127 */
static float pow2i(int32_t k)
{
    return from_bits((uint32_t)(k + 127) << 23);
}

float imuq_expf(float x)
{
    float kf;
    float r;
    float p;
    int32_t k;
    if (!(x <= EXP_MAX)) {
        return (x > 0.0f) ? from_bits(EXP_MASK) : x + x; /* +Inf, or NaN */
    }
    if (x < EXP_MIN) {
        return 0.0f;
    }
    /* nearest k = round(x log2 e), |k| <= 150 */
    kf = FMA(x, LOG2E_F, (x < 0.0f) ? -0.5f : 0.5f);
    k = (int32_t)kf;
    kf = (float)k;
    r = FMA(-kf, LN2_LO, FMA(-kf, LN2_HI, x));
    /* e^r on |r| <= ln2 / 2: Cephes expf.c polynomial */
    p = FMA(FMA(FMA(FMA(FMA(1.9875691500e-4f, r, 1.3981999507e-3f), r, 8.3334519073e-3f), r,
                    4.1665795894e-2f),
                r, 1.6666665459e-1f),
            r, 5.0000001201e-1f);
    p = FMA(p, r * r, r) + 1.0f;
    if (k > 127) {
        return p * pow2i(127) * pow2i(k - 127);
    }
    if (k < -126) { /* subnormal result: scale in two exact-then-rounding steps */
        return p * pow2i(k + 100) * pow2i(-100);
    }
    return p * pow2i(k);
}

/* ---- natural logarithm ------------------------------------------------------------------- */
#define SQRT2_F 1.41421356237309505f

float imuq_logf(float x)
{
    uint32_t u = bits_of(x);
    int32_t e;
    float m;
    float f;
    float z;
    float y;
    float fe;
    if ((u & ABS_MASK) > EXP_MASK) {
        return x + x; /* NaN */
    }
    if ((u & ABS_MASK) == 0u) {
        return -from_bits(EXP_MASK); /* log(+-0) = -Inf */
    }
    if ((u & SIGN_BIT) != 0u) {
        /* cppcheck-suppress duplicateExpression ; 0/0 is the quiet NaN, raised as IEEE asks */
        return (x - x) / (x - x); /* negative: NaN */
    }
    if (u == EXP_MASK) {
        return x; /* +Inf */
    }
    e = 0;
    if (u < 0x00800000u) { /* subnormal: scale by 2^25 */
        u = bits_of(x * 33554432.0f);
        e = -25;
    }
    e += (int32_t)(u >> 23) - 127;
    m = from_bits((u & 0x007FFFFFu) | 0x3F800000u); /* [1, 2) */
    if (m > SQRT2_F) {
        m *= 0.5f;
        e += 1;
    }
    f = m - 1.0f; /* exact: m in [sqrt 0.5, sqrt 2] */
    z = f * f;
    /* log(1 + f) = f - f^2 / 2 + f^3 P(f) on |f| <= sqrt2 - 1: Cephes logf.c polynomial */
    y = FMA(FMA(FMA(FMA(FMA(FMA(FMA(FMA(7.0376836292e-2f, f, -1.1514610310e-1f), f,
                                    1.1676998740e-1f),
                                f, -1.2420140846e-1f),
                            f, 1.4249322787e-1f),
                        f, -1.6668057665e-1f),
                    f, 2.0000714765e-1f),
                f, -2.4999993993e-1f),
            f, 3.3333331174e-1f) *
        (f * z);
    fe = (float)e;
    y = FMA(fe, LN2_LO, y);
    y = FMA(-0.5f, z, y);
    return FMA(fe, LN2_HI, f + y);
}

/* ---- square root ------------------------------------------------------------------------- */
/* Correctly rounded, digit by digit in 32-bit integers (cheap on a Cortex-M0): x = m 2^(2k)
 * with m in [1, 4) as a 25-bit fixed-point number, the root's 25 bits (24 and one rounding
 * bit) are produced one per step from the remainder; round to nearest: add the rounding bit
 * when a remainder is left or the root is odd (a tie cannot occur: sqrt of a float is never
 * exactly half-way). */
float imuq_sqrtf(float x)
{
    const uint32_t u = bits_of(x);
    uint32_t m;
    int32_t e;
    uint32_t rem;
    uint32_t root;
    uint32_t s;
    uint32_t bit;
    if (u >= SIGN_BIT) {
        /* cppcheck-suppress duplicateExpression ; 0/0 is the quiet NaN, raised as IEEE asks */
        return (u == SIGN_BIT) ? x : (x - x) / (x - x); /* -0, or NaN (negative, -NaN) */
    }
    if (u >= EXP_MASK || u == 0u) {
        return x; /* +Inf, NaN, +0 */
    }
    e = (int32_t)(u >> 23);
    m = u & 0x007FFFFFu;
    if (e == 0) { /* subnormal: normalise */
        e = 1;
        while ((m & 0x00800000u) == 0u) {
            m <<= 1;
            e -= 1;
        }
    }
    m |= 0x00800000u;
    e -= 127; /* x = (m / 2^23) 2^e */
    if ((e % 2) != 0) { /* make the exponent even: m in [2^24, 2^25) */
        m <<= 1;
        e -= 1;
    }
    e /= 2; /* exact: e is even */
    rem = m << 1;
    root = 0u;
    s = 0u;
    bit = 0x01000000u;
    while (bit != 0u) {
        const uint32_t t = s + bit;
        if (t <= rem) {
            s = t + bit;
            rem -= t;
            root += bit;
        }
        rem <<= 1;
        bit >>= 1;
    }
    if (rem != 0u) {
        root += root & 1u;
    }
    /* root / 2 has its leading bit at 2^23: the exponent field is e + 127 */
    return from_bits((root >> 1) + 0x3F000000u + ((uint32_t)e << 23));
}
