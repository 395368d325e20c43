/* A small libm for the freestanding RV32 test images (test support, not library code).
 *
 * The RV32 toolchain has no C library; the suites and the harness need the usual double
 * functions for their references, and the library's freestanding build turns
 * __builtin_sqrtf & co. into calls to sqrtf, sinf, ... that the final link must provide.
 * Accuracy goal: a few ulp in double over the ranges tests use (checked against the host's
 * libm by test/target/libm_check.c); the float functions go through double and round once.
 * Method: sqrt is exact (digit by digit on integers, correctly rounded); sin/cos reduce by
 * pi/2 in three 33-bit parts (Cody-Waite, valid for |x| < 2^20 pi/2; larger arguments give a
 * bounded value in [-1, 1], not the true sine: they are first reduced exactly modulo the
 * double nearest 2 pi) and use Taylor polynomials
 * on [-pi/4, pi/4]; atan halves the angle twice and sums its series; exp and log reduce by
 * ln 2 (split in hi/lo parts). Constants: computed from pi and ln 2 to 50+ digits (they
 * equal fdlibm's). */
#include <math.h>
#include <stdint.h>

static uint64_t bits_of(double x)
{
    uint64_t u;
    __builtin_memcpy(&u, &x, sizeof u);
    return u;
}

static double from_bits(uint64_t u)
{
    double x;
    __builtin_memcpy(&x, &u, sizeof x);
    return x;
}

static const double pio2_1 = 0x1.921fb544p+0;
static const double pio2_2 = 0x1.0b4611a6p-34;
static const double pio2_3 = 0x1.3198a2ep-69;
static const double pio2_3t = 0x1.b839a252049c1p-104;
static const double pio2_hi = 0x1.921fb54442d18p+0;
static const double pio2_lo = 0x1.1a62633145c07p-54;
static const double pi_hi = 0x1.921fb54442d18p+1;
static const double pi_lo = 0x1.1a62633145c07p-53;
static const double two_over_pi = 0x1.45f306dc9c883p-1;
static const double ln2_hi = 0x1.62e42feep-1;
static const double ln2_lo = 0x1.a39ef35793c76p-33;
static const double inv_ln2 = 0x1.71547652b82fep+0;

static int is_nan(double x) { return (bits_of(x) & 0x7fffffffffffffffULL) > 0x7ff0000000000000ULL; }
static int is_zero(double x) { return (bits_of(x) << 1) == 0U; }
static double nan_value(void) { return from_bits(0x7ff8000000000000ULL); }
static double inf_value(void) { return from_bits(0x7ff0000000000000ULL); }

double fabs(double x) { return from_bits(bits_of(x) & 0x7fffffffffffffffULL); }
float fabsf(float x) { return (float)fabs((double)x); }

double copysign(double x, double y)
{
    return from_bits((bits_of(x) & 0x7fffffffffffffffULL) | (bits_of(y) & 0x8000000000000000ULL));
}
float copysignf(float x, float y) { return (float)copysign((double)x, (double)y); }

double sqrt(double x)
{
    uint64_t u = bits_of(x);
    uint64_t m;
    uint64_t hi;
    uint64_t lo;
    uint64_t root = 0U;
    uint64_t rem = 0U;
    uint64_t mant;
    int e;
    int i;
    if (is_nan(x) || is_zero(x)) {
        return x;
    }
    if ((u >> 63) != 0U) {
        return nan_value();
    }
    e = (int)((u >> 52) & 0x7ffU);
    if (e == 0x7ff) {
        return x; /* +inf */
    }
    m = u & 0x000fffffffffffffULL;
    if (e == 0) {
        e = 1;
        while ((m & 0x0010000000000000ULL) == 0U) {
            m <<= 1;
            --e;
        }
    } else {
        m |= 0x0010000000000000ULL;
    }
    e -= 1075; /* x = m * 2^e */
    if ((e & 1) != 0) {
        m <<= 1;
        --e;
    }
    /* root = floor(sqrt(m * 2^56)), in [2^54, 2^55) */
    hi = m >> 8;
    lo = m << 56;
    for (i = 54; i >= 0; --i) {
        const unsigned sh = (unsigned)(2 * i);
        const uint64_t pair = (sh >= 64U) ? ((hi >> (sh - 64U)) & 3U) : ((lo >> sh) & 3U);
        const uint64_t t = (root << 2) | 1U;
        rem = (rem << 2) | pair;
        if (rem >= t) {
            rem -= t;
            root = (root << 1) | 1U;
        } else {
            root <<= 1;
        }
    }
    /* 53 bits, round to nearest even with the two bits below and the remainder */
    mant = root >> 2;
    {
        const uint64_t round = (root >> 1) & 1U;
        const uint64_t sticky = ((root & 1U) != 0U || rem != 0U) ? 1U : 0U;
        if (round != 0U && (sticky != 0U || (mant & 1U) != 0U)) {
            ++mant;
        }
    }
    e = e / 2 - 26; /* sqrt(x) = mant * 2^e */
    if (mant == 0x0020000000000000ULL) {
        mant >>= 1;
        ++e;
    }
    return from_bits(((uint64_t)(e + 1075) << 52) | (mant & 0x000fffffffffffffULL));
}
float sqrtf(float x) { return (float)sqrt((double)x); }

/* x rounded to the nearest integer, halfway away from zero (|x| < 2^52). */
static double round_near(double x) { return (x >= 0.0) ? floor(x + 0.5) : -floor(-x + 0.5); }

double floor(double x)
{
    const uint64_t u = bits_of(x);
    const int e = (int)((u >> 52) & 0x7ffU) - 1023;
    uint64_t frac;
    if (e >= 52) {
        return x; /* integral, inf or NaN */
    }
    if (e < 0) {
        if (is_zero(x)) {
            return x;
        }
        return ((u >> 63) != 0U) ? -1.0 : 0.0;
    }
    frac = 0x000fffffffffffffULL >> e;
    if ((u & frac) == 0U) {
        return x;
    }
    if ((u >> 63) != 0U) {
        return from_bits(u & ~frac) - 1.0;
    }
    return from_bits(u & ~frac);
}
double ceil(double x) { return -floor(-x); }
double trunc(double x) { return (x < 0.0) ? ceil(x) : floor(x); }
double round(double x)
{
    if (is_nan(x) || fabs(x) >= 0x1p52) {
        return x;
    }
    return copysign(round_near(x), x);
}
long lround(double x) { return (long)round(x); }
float floorf(float x) { return (float)floor((double)x); }
float ceilf(float x) { return (float)ceil((double)x); }
float truncf(float x) { return (float)trunc((double)x); }
float roundf(float x) { return (float)round((double)x); }
long lroundf(float x) { return (long)round((double)x); }

double ldexp(double x, int n)
{
    /* scale in steps that stay normal, so that only the last step rounds */
    while (n > 1000) {
        x *= 0x1p1000;
        n -= 1000;
    }
    while (n < -1000) {
        x *= 0x1p-1000;
        n += 1000;
        if (n < -1000 && is_zero(x)) {
            return x;
        }
    }
    if (n < -1022) {
        x *= 0x1p-60;
        n += 60;
    }
    return x * from_bits((uint64_t)(n + 1023) << 52);
}
double scalbn(double x, int n) { return ldexp(x, n); }
float ldexpf(float x, int n) { return (float)ldexp((double)x, n); }

double frexp(double x, int *e)
{
    uint64_t u = bits_of(x);
    int ex = (int)((u >> 52) & 0x7ffU);
    *e = 0;
    if (is_zero(x) || ex == 0x7ff) {
        return x;
    }
    if (ex == 0) {
        x *= 0x1p64;
        u = bits_of(x);
        ex = (int)((u >> 52) & 0x7ffU) - 64;
    }
    *e = ex - 1022;
    return from_bits((u & 0x800fffffffffffffULL) | (0x3feULL << 52));
}
float frexpf(float x, int *e) { return (float)frexp((double)x, e); }

double fmod(double x, double y)
{
    /* exact: x - n*y with n = trunc(x/y), by long division on the binary expansion */
    double ax = fabs(x);
    const double ay = fabs(y);
    int ex;
    int ey;
    if (is_nan(x) || is_nan(y) || is_zero(y) || ax >= inf_value()) {
        return nan_value();
    }
    if (ax < ay) {
        return x;
    }
    (void)frexp(ax, &ex);
    (void)frexp(ay, &ey);
    while (ax >= ay) {
        double d = ldexp(ay, ex - ey);
        if (d > ax) {
            d = ldexp(ay, ex - ey - 1);
        }
        ax -= d; /* exact: d <= ax < 2d */
        (void)frexp(ax, &ex);
        if (is_zero(ax)) {
            break;
        }
    }
    return copysign(ax, x);
}
float fmodf(float x, float y) { return (float)fmod((double)x, (double)y); }

double fmin(double a, double b) { return (is_nan(a) || b < a) ? b : a; }
double fmax(double a, double b) { return (is_nan(a) || b > a) ? b : a; }
float fminf(float a, float b) { return (float)fmin((double)a, (double)b); }
float fmaxf(float a, float b) { return (float)fmax((double)a, (double)b); }

/* sin and cos on [-pi/4, pi/4]: Taylor series to r^17 / r^18 (truncation < 1e-18). */
static double sin_kernel(double r)
{
    const double z = r * r;
    double s = -1.0 / 355687428096000.0; /* 17! */
    s = s * z + 1.0 / 1307674368000.0;   /* 15! */
    s = s * z - 1.0 / 6227020800.0;      /* 13! */
    s = s * z + 1.0 / 39916800.0;        /* 11! */
    s = s * z - 1.0 / 362880.0;          /* 9! */
    s = s * z + 1.0 / 5040.0;            /* 7! */
    s = s * z - 1.0 / 120.0;             /* 5! */
    s = s * z + 1.0 / 6.0;               /* 3! */
    return r - r * z * s;
}

static double cos_kernel(double r)
{
    const double z = r * r;
    double c = -1.0 / 6402373705728000.0; /* 18! */
    c = c * z + 1.0 / 20922789888000.0;   /* 16! */
    c = c * z - 1.0 / 87178291200.0;      /* 14! */
    c = c * z + 1.0 / 479001600.0;        /* 12! */
    c = c * z - 1.0 / 3628800.0;          /* 10! */
    c = c * z + 1.0 / 40320.0;            /* 8! */
    c = c * z - 1.0 / 720.0;              /* 6! */
    c = c * z + 1.0 / 24.0;               /* 4! */
    return 1.0 - (0.5 * z - z * z * c);
}

/* x = n * pi/2 + r with |r| <= pi/4 (about); returns n mod 4. */
static unsigned reduce_pio2(double x, double *r)
{
    double n;
    if (fabs(x) <= 0x1.921fb54442d18p-1) {
        *r = x;
        return 0U;
    }
    if (fabs(x) >= 0x1p20 * pio2_hi) {
        /* Beyond the three-part reduction: an exact fmod by the double nearest 2 pi keeps
         * the result a sine or cosine value in [-1, 1], but not the true one (the true
         * reduction needs 2/pi to 1100 bits). Test support only; see the file comment. */
        x = fmod(x, 2.0 * pi_hi);
    }
    n = round_near(x * two_over_pi);
    *r = ((x - n * pio2_1) - n * pio2_2) - n * pio2_3 - n * pio2_3t;
    n = fmod(n, 4.0);
    return (unsigned)(int)((n < 0.0) ? n + 4.0 : n);
}

double sin(double x)
{
    double r;
    unsigned q;
    if (is_nan(x) || fabs(x) >= inf_value()) {
        return nan_value();
    }
    q = reduce_pio2(x, &r);
    switch (q) {
    case 0U: return sin_kernel(r);
    case 1U: return cos_kernel(r);
    case 2U: return -sin_kernel(r);
    default: return -cos_kernel(r);
    }
}

double cos(double x)
{
    double r;
    unsigned q;
    if (is_nan(x) || fabs(x) >= inf_value()) {
        return nan_value();
    }
    q = reduce_pio2(x, &r);
    switch (q) {
    case 0U: return cos_kernel(r);
    case 1U: return -sin_kernel(r);
    case 2U: return -cos_kernel(r);
    default: return sin_kernel(r);
    }
}

double tan(double x) { return sin(x) / cos(x); }
float sinf(float x) { return (float)sin((double)x); }
float cosf(float x) { return (float)cos((double)x); }
float tanf(float x) { return (float)tan((double)x); }

/* atan on [0, 1]: two half-angle steps bring t below tan(pi/16), then the series to t^27. */
static double atan_unit(double x)
{
    double t = x / (1.0 + sqrt(1.0 + x * x));
    double z;
    double s;
    int k;
    t = t / (1.0 + sqrt(1.0 + t * t));
    z = t * t;
    s = 0.0;
    for (k = 27; k >= 3; k -= 2) {
        s = s * z + (((k / 2) % 2 == 0) ? 1.0 : -1.0) / (double)k;
    }
    return 4.0 * (t + t * z * s);
}

double atan(double x)
{
    const double ax = fabs(x);
    double a;
    if (is_nan(x)) {
        return x;
    }
    if (ax > 1.0) {
        a = pio2_hi - (atan_unit(1.0 / ax) - pio2_lo);
    } else {
        a = atan_unit(ax);
    }
    return copysign(a, x);
}

double atan2(double y, double x)
{
    const double ax = fabs(x);
    const double ay = fabs(y);
    const int x_neg = (bits_of(x) >> 63) != 0U;
    double a;
    if (is_nan(x) || is_nan(y)) {
        return nan_value();
    }
    if (is_zero(y)) {
        return x_neg ? copysign(pi_hi, y) : y;
    }
    if (is_zero(x)) {
        return copysign(pio2_hi, y);
    }
    if (ax >= inf_value()) {
        if (ay >= inf_value()) {
            a = x_neg ? 3.0 * 0x1.921fb54442d18p-1 : 0x1.921fb54442d18p-1;
        } else {
            a = x_neg ? pi_hi : 0.0;
        }
        return copysign(a, y);
    }
    if (ay >= inf_value()) {
        return copysign(pio2_hi, y);
    }
    if (ay > ax) {
        a = pio2_hi - (atan_unit(ax / ay) - pio2_lo);
    } else {
        a = atan_unit(ay / ax);
    }
    if (x_neg) {
        a = pi_hi - (a - pi_lo);
    }
    return copysign(a, y);
}

double asin(double x)
{
    if (is_nan(x) || fabs(x) > 1.0) {
        return nan_value();
    }
    return atan2(x, sqrt((1.0 - x) * (1.0 + x)));
}

double acos(double x)
{
    if (is_nan(x) || fabs(x) > 1.0) {
        return nan_value();
    }
    return atan2(sqrt((1.0 - x) * (1.0 + x)), x);
}

float atanf(float x) { return (float)atan((double)x); }
float atan2f(float y, float x) { return (float)atan2((double)y, (double)x); }
float asinf(float x) { return (float)asin((double)x); }
float acosf(float x) { return (float)acos((double)x); }

double exp(double x)
{
    double k;
    double r;
    double p;
    int i;
    if (is_nan(x)) {
        return x;
    }
    if (x > 709.782712893384) {
        return inf_value();
    }
    if (x < -745.2) {
        return 0.0;
    }
    k = round_near(x * inv_ln2);
    r = (x - k * ln2_hi) - k * ln2_lo; /* |r| <= 0.35 */
    p = 1.0;
    for (i = 14; i >= 1; --i) {
        p = 1.0 + p * r / (double)i;
    }
    return ldexp(p, (int)k);
}

double log(double x)
{
    int e;
    double m;
    double s;
    double z;
    double t;
    int k;
    if (is_nan(x)) {
        return x;
    }
    if (is_zero(x)) {
        return -inf_value();
    }
    if (x < 0.0) {
        return nan_value();
    }
    if (x >= inf_value()) {
        return x;
    }
    m = frexp(x, &e); /* x = m * 2^e, m in [0.5, 1) */
    if (m < 0x1.6a09e667f3bcdp-1) {
        m *= 2.0;
        --e;
    }
    s = (m - 1.0) / (m + 1.0); /* |s| <= 0.1716 */
    z = s * s;
    t = 0.0;
    for (k = 25; k >= 3; k -= 2) {
        t = t * z + 1.0 / (double)k;
    }
    t = 2.0 * s + 2.0 * s * z * t;
    return (double)e * ln2_hi + (t + (double)e * ln2_lo);
}

double log10(double x) { return log(x) * 0x1.bcb7b1526e50ep-2; }
double log2(double x) { return log(x) * inv_ln2; }
double exp2(double x) { return exp(x * 0x1.62e42fefa39efp-1); }

static double pow_int(double x, unsigned long long n)
{
    double r = 1.0;
    while (n != 0U) {
        if ((n & 1U) != 0U) {
            r *= x;
        }
        x *= x;
        n >>= 1;
    }
    return r;
}

double pow(double x, double y)
{
    const int y_int = !is_nan(y) && fabs(y) < 0x1p53 && !(floor(y) < y) && !(floor(y) > y);
    double r;
    if (is_zero(y)) {
        return 1.0;
    }
    if (!(x < 1.0) && !(x > 1.0)) {
        return 1.0;
    }
    if (is_nan(x) || is_nan(y)) {
        return nan_value();
    }
    if (y_int && fabs(y) <= 64.0) {
        r = pow_int(x, (unsigned long long)fabs(y));
        return (y < 0.0) ? 1.0 / r : r;
    }
    if (x < 0.0) {
        if (!y_int) {
            return nan_value();
        }
        r = exp(y * log(-x));
        return (fmod(y, 2.0) < 0.0 || fmod(y, 2.0) > 0.0) ? -r : r;
    }
    if (is_zero(x)) {
        return (y < 0.0) ? inf_value() : 0.0;
    }
    return exp(y * log(x));
}

double hypot(double x, double y)
{
    double ax = fabs(x);
    double ay = fabs(y);
    double t;
    if (ax >= inf_value() || ay >= inf_value()) {
        return inf_value();
    }
    if (ay > ax) {
        t = ax;
        ax = ay;
        ay = t;
    }
    if (is_zero(ax)) {
        return 0.0;
    }
    t = ay / ax;
    return ax * sqrt(1.0 + t * t);
}

double cbrt(double x)
{
    double y;
    int i;
    if (is_nan(x) || is_zero(x) || fabs(x) >= inf_value()) {
        return x;
    }
    y = copysign(exp(log(fabs(x)) / 3.0), x);
    for (i = 0; i < 2; ++i) {
        y = y - (y * y * y - x) / (3.0 * y * y);
    }
    return y;
}

double sinh(double x) { return (exp(x) - exp(-x)) * 0.5; }
double cosh(double x) { return (exp(x) + exp(-x)) * 0.5; }
double tanh(double x)
{
    double e;
    if (fabs(x) > 20.0) {
        return copysign(1.0, x);
    }
    e = exp(2.0 * x);
    return (e - 1.0) / (e + 1.0);
}

float expf(float x) { return (float)exp((double)x); }
float logf(float x) { return (float)log((double)x); }
float log10f(float x) { return (float)log10((double)x); }
float log2f(float x) { return (float)log2((double)x); }
float exp2f(float x) { return (float)exp2((double)x); }
float powf(float x, float y) { return (float)pow((double)x, (double)y); }
float hypotf(float x, float y) { return (float)hypot((double)x, (double)y); }
float cbrtf(float x) { return (float)cbrt((double)x); }
float sinhf(float x) { return (float)sinh((double)x); }
float coshf(float x) { return (float)cosh((double)x); }
float tanhf(float x) { return (float)tanh((double)x); }
