/* Internal: float32 elementary functions of imuq's own (src/math/trig_f32.c), so that no
 * library object needs libm: sine, cosine, arc tangent of y/x, arc sine, arc cosine,
 * exponential, natural logarithm, and a correctly rounded square root for targets without a
 * square-root instruction (imuq_math.h picks the instruction where there is one).
 *
 * Method: Cody-Waite argument reduction and minimax polynomials (Cephes' single-precision
 * coefficients, S. L. Moshier), evaluated with IMUQ_FMAF. Error bounds, measured against
 * double-precision libm by `make trig-report` (test/tools/trig_report.c; re-run it after any
 * change here) and checked on committed double-precision vectors by test/test_trig_f32.c:
 *   imuq_sinf, imuq_cosf   |x| <= 10: 2 ulp; every finite x: 3 ulp or 1.2e-7 absolute,
 *                          whichever is larger (near a zero of the result); |x| > 65536 is
 *                          reduced exactly with 96 bits of 2/pi (Payne-Hanek).
 *   imuq_atan2f            2.5 ulp, every (y, x) from subnormal to FLT_MAX or Inf.
 *   imuq_asinf, imuq_acosf 3 ulp on [-1, 1].
 *   imuq_expf              1.5 ulp where the result is normal (overflow: +Inf; underflow:
 *                          subnormal results, then 0).
 *   imuq_logf              1.5 ulp for every positive x, subnormal included.
 *   imuq_sqrtf             exact (correctly rounded, IEEE 754), 32-bit integer arithmetic only.
 * Special values as C99 Annex F: NaN in, NaN out; sin/cos of +-Inf NaN; asin/acos outside
 * [-1, 1] NaN; log of a negative NaN, of +-0 -Inf; sqrt of a negative NaN, of -0 -0.
 * No function touches double, errno or any global state. */
#ifndef IMUQ_INTERNAL_TRIG_F32_H
#define IMUQ_INTERNAL_TRIG_F32_H

float imuq_sinf(float x);
float imuq_cosf(float x);
/* sin x and cos x at once, for the filters' bounded angles: for |x| <= 65536 exactly the
 * values of imuq_sinf and imuq_cosf (the same operations); beyond, the short reduction is no
 * longer exact (finite results within 1e-6 of the unit circle, not the sine of x), and
 * |x| > 2^30 gives (0, 1); NaN and +-Inf give NaN. No Payne-Hanek table (smaller firmware). */
void imuq_sincosf_small(float x, float *s, float *c);
float imuq_atan2f(float y, float x);
float imuq_asinf(float x);
float imuq_acosf(float x);
float imuq_expf(float x);
float imuq_logf(float x);
float imuq_sqrtf(float x);

#endif /* IMUQ_INTERNAL_TRIG_F32_H */
