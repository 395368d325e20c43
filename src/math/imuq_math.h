/* Internal: the only place the library touches <math.h> (fabsf and isfinite only: both
 * compile to bit operations). The elementary functions are imuq's own (trig_f32.c), so
 * no library object references libm (`make cross` checks). Only float functions are
 * exposed, so nothing here can promote to double. */
#ifndef IMUQ_INTERNAL_MATH_H
#define IMUQ_INTERNAL_MATH_H

#include "trig_f32.h"

/* Trigonometry, exp and log are imuq's own (trig_f32.c: documented error bounds, no
 * libm), on every build, so that host and target compute the same functions. */
#define IMUQ_SINF(x) imuq_sinf(x)
#define IMUQ_COSF(x) imuq_cosf(x)
#define IMUQ_ATAN2F(y, x) imuq_atan2f((y), (x))
#define IMUQ_ASINF(x) imuq_asinf(x)
#define IMUQ_ACOSF(x) imuq_acosf(x)
#define IMUQ_LOGF(x) imuq_logf(x)
#define IMUQ_EXPF(x) imuq_expf(x)

/* The square root is correctly rounded everywhere (IEEE 754): the instruction where the
 * target has one (Cortex-M4F/M7 VSQRT.F32 with -fno-math-errno, x86 SSE, AArch64, RISC-V F),
 * imuq_sqrtf (integer arithmetic) elsewhere, so a soft-float firmware links no libm. */
#if defined(__GNUC__) &&                                                                       \
    ((defined(__ARM_FP) && (__ARM_FP & 4) && !defined(__SOFTFP__)) || defined(__SSE_MATH__) ||  \
     defined(__aarch64__) || defined(__riscv_flen))
#define IMUQ_SQRTF(x) __builtin_sqrtf(x)
#else
#define IMUQ_SQRTF(x) imuq_sqrtf(x)
#endif

#if __STDC_HOSTED__
#include <math.h>
#define IMUQ_FABSF(x) fabsf(x)
#define IMUQ_ISFINITE(x) isfinite(x)
#else
#define IMUQ_FABSF(x) __builtin_fabsf(x)
#define IMUQ_ISFINITE(x) __builtin_isfinite(x)
#endif

/* IMUQ_FMAF(a, b, c) = a * b + c, fused (one rounding) where the target has a single-precision
 * fused multiply-add instruction (Cortex-M4F/M7 vfma: __ARM_FEATURE_FMA with a single-precision
 * FPU; x86 with -mfma and other targets that define __FP_FAST_FMAF), plain elsewhere (no call
 * to a software fmaf). ISO C mode turns off contraction, so the fusion is spelled out. The two
 * forms differ only by float rounding. */
#if defined(__GNUC__) && !defined(__SOFTFP__) &&                                               \
    (defined(__FP_FAST_FMAF) ||                                                                 \
     (defined(__ARM_FEATURE_FMA) && defined(__ARM_FP) && (__ARM_FP & 4)))
#define IMUQ_FMAF(a, b, c) __builtin_fmaf((a), (b), (c))
#else
#define IMUQ_FMAF(a, b, c) ((a) * (b) + (c))
#endif

#define IMUQ_PI_F 3.14159265358979323846f
#define IMUQ_HALF_PI_F 1.57079632679489661923f

#endif /* IMUQ_INTERNAL_MATH_H */
