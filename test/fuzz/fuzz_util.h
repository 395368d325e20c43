/* Helpers shared by the libFuzzer targets in test/fuzz/ (issue 8).
 *
 * A target reads its input through a cursor: when the bytes run out every reader returns
 * zero, so any input is a valid program. fz_float() draws either a special value (NaN, +-Inf,
 * +-0, denormals, FLT_MIN, FLT_MAX, ...), a raw IEEE-754 bit pattern, or a physically sized
 * value, so the fuzzer reaches the edge cases without having to discover their bit patterns.
 * A broken property calls FZ_CHECK's failure path, which prints the reason and aborts: that
 * is a finding (libFuzzer saves the input as a crash artifact). */
#ifndef IMUQ_FUZZ_UTIL_H
#define IMUQ_FUZZ_UTIL_H

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

typedef struct fz_cursor {
    const uint8_t *p;
    size_t n;
} fz_cursor_t;

static inline fz_cursor_t fz_init(const uint8_t *data, size_t size)
{
    fz_cursor_t c;
    c.p = data;
    c.n = size;
    return c;
}

static inline int fz_more(const fz_cursor_t *c) { return c->n > 0U; }

static inline uint8_t fz_u8(fz_cursor_t *c)
{
    uint8_t v = 0U;
    if (c->n > 0U) {
        v = c->p[0];
        c->p++;
        c->n--;
    }
    return v;
}

static inline uint16_t fz_u16(fz_cursor_t *c)
{
    uint16_t lo = fz_u8(c);
    uint16_t hi = fz_u8(c);
    return (uint16_t)(lo | (uint16_t)(hi << 8));
}

static inline uint32_t fz_u32(fz_cursor_t *c)
{
    uint32_t lo = fz_u16(c);
    uint32_t hi = fz_u16(c);
    return lo | (hi << 16);
}

static inline int16_t fz_i16(fz_cursor_t *c)
{
    uint16_t u = fz_u16(c);
    int16_t v;
    memcpy(&v, &u, sizeof v);
    return v;
}

static inline float fz_bits_to_float(uint32_t u)
{
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

/* The special values every float input is tested with. */
static inline float fz_special(uint8_t k)
{
    switch (k % 20U) {
    case 0: return NAN;
    case 1: return -NAN;
    case 2: return INFINITY;
    case 3: return -INFINITY;
    case 4: return 0.0f;
    case 5: return -0.0f;
    case 6: return fz_bits_to_float(0x00000001U); /* smallest denormal */
    case 7: return -fz_bits_to_float(0x007FFFFFU); /* largest denormal, negative */
    case 8: return FLT_MIN;
    case 9: return FLT_MAX;
    case 10: return -FLT_MAX;
    case 11: return 1.0f;
    case 12: return -1.0f;
    case 13: return 1e-20f;
    case 14: return 1e20f;
    case 15: return 3.14159265f;
    case 16: return FLT_EPSILON;
    case 17: return 1e-38f;
    case 18: return 65504.0f;
    default: return 0.5f;
    }
}

/* One float: tag byte < 64 -> special value, < 128 -> raw bits, else a physical value
 * int16 * 2^-10 (about +-32 with fine steps). */
static inline float fz_float(fz_cursor_t *c)
{
    uint8_t tag = fz_u8(c);
    if (tag < 64U) {
        return fz_special(tag);
    }
    if (tag < 128U) {
        return fz_bits_to_float(fz_u32(c));
    }
    return (float)fz_i16(c) * (1.0f / 1024.0f);
}

#define FZ_CHECK(cond, ...)                                                                   \
    do {                                                                                       \
        if (!(cond)) {                                                                         \
            fprintf(stderr, "fuzz property failed at %s:%d: %s\n  ", __FILE__, __LINE__,      \
                    #cond);                                                                    \
            fprintf(stderr, __VA_ARGS__);                                                      \
            fprintf(stderr, "\n");                                                             \
            abort();                                                                           \
        }                                                                                      \
    } while (0)

static inline int fz_finite(float x) { return isfinite(x) != 0; }

/* |x| <= lim and finite. */
static inline int fz_small(float x, float lim) { return fz_finite(x) && fabsf(x) <= lim; }

#endif /* IMUQ_FUZZ_UTIL_H */
