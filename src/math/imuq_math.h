/* Internal: the only place the library touches <math.h>.
 *
 * Hosted builds use the C library's float functions. Freestanding builds (RV32 with no libc,
 * -ffreestanding sets __STDC_HOSTED__ to 0) use the compiler builtins, which become
 * instructions where the target has them and calls to sqrtf/sinf/... that the final link
 * must provide otherwise. Only float (f-suffixed) functions are exposed, so nothing here can
 * promote to double. */
#ifndef IMUQ_INTERNAL_MATH_H
#define IMUQ_INTERNAL_MATH_H

#if __STDC_HOSTED__
#include <math.h>
#define IMUQ_SQRTF(x) sqrtf(x)
#define IMUQ_SINF(x) sinf(x)
#define IMUQ_COSF(x) cosf(x)
#define IMUQ_ATAN2F(y, x) atan2f((y), (x))
#define IMUQ_ASINF(x) asinf(x)
#define IMUQ_ACOSF(x) acosf(x)
#define IMUQ_LOGF(x) logf(x)
#define IMUQ_EXPF(x) expf(x)
#define IMUQ_FABSF(x) fabsf(x)
#define IMUQ_ISFINITE(x) isfinite(x)
#else
#define IMUQ_SQRTF(x) __builtin_sqrtf(x)
#define IMUQ_SINF(x) __builtin_sinf(x)
#define IMUQ_COSF(x) __builtin_cosf(x)
#define IMUQ_ATAN2F(y, x) __builtin_atan2f((y), (x))
#define IMUQ_ASINF(x) __builtin_asinf(x)
#define IMUQ_ACOSF(x) __builtin_acosf(x)
#define IMUQ_LOGF(x) __builtin_logf(x)
#define IMUQ_EXPF(x) __builtin_expf(x)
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
