/* libFuzzer target: float <-> fixed-point conversions (fixed_conv.h) on arbitrary floats
 * (NaN, +-Inf, denormals, huge) and int32 values. UBSan (built in, with float-cast-overflow)
 * reports any out-of-range float -> integer conversion, which C leaves undefined.
 * Properties, from the header: NaN -> 0; values outside the format's range saturate to the
 * int32 limits; in-range values convert within 0.5 LSB (+ float rounding); dt: <= 0 or NaN
 * -> 0, >= 1 s -> UINT32_MAX; fixed -> float is finite and the exact value within float
 * rounding.
 *
 * fuzz-needs: imuq_fixed_from_f32 imuq_fixed_to_f32 imuq_q30_from_f32 imuq_q16_from_f32
 * fuzz-needs: imuq_angle_q29_from_f32 imuq_rate_q25_from_f32 imuq_dt_q32_from_f32
 * fuzz-args: -max_len=1024 */
#include "fuzz_util.h"

#include "imuq/fixed_conv.h"

static void check_conv(float x, int32_t got, unsigned frac, const char *what)
{
    double scaled = (double)x * ldexp(1.0, (int)frac);
    if (isnan(x)) {
        FZ_CHECK(got == 0, "%s(NaN) = %ld", what, (long)got);
    } else if (scaled >= 2147483647.0) {
        FZ_CHECK(got == INT32_MAX || (double)got >= scaled - 1.0, "%s(%a) = %ld, not saturated",
                 what, (double)x, (long)got);
    } else if (scaled <= -2147483648.0) {
        FZ_CHECK(got == INT32_MIN, "%s(%a) = %ld, not saturated", what, (double)x, (long)got);
    } else {
        FZ_CHECK(fabs((double)got - scaled) <= 0.5 + 1e-9 * fabs(scaled),
                 "%s(%a) = %ld, exact %.3f", what, (double)x, (long)got, scaled);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_cursor_t c = fz_init(data, size);
    while (fz_more(&c)) {
        float x = fz_float(&c);
        unsigned frac = fz_u8(&c) % 63U;
        uint32_t u = fz_u32(&c);
        int32_t i;
        float back;
        memcpy(&i, &u, sizeof i);
        check_conv(x, imuq_fixed_from_f32(x, frac), frac, "fixed_from_f32");
        check_conv(x, imuq_q30_from_f32(x), 30U, "q30_from_f32");
        check_conv(x, imuq_q16_from_f32(x), 16U, "q16_from_f32");
        check_conv(x, imuq_angle_q29_from_f32(x), 29U, "angle_q29_from_f32");
        check_conv(x, imuq_rate_q25_from_f32(x), 25U, "rate_q25_from_f32");
        {
            imuq_dt_q32_t dt = imuq_dt_q32_from_f32(x);
            if (isnan(x) || !(x > 0.0f)) {
                FZ_CHECK(dt == 0U, "dt_q32_from_f32(%a) = %lu", (double)x, (unsigned long)dt);
            } else if (!(x < 1.0f)) {
                FZ_CHECK(dt == UINT32_MAX, "dt_q32_from_f32(%a) = %lu", (double)x,
                         (unsigned long)dt);
            } else {
                FZ_CHECK(fabs((double)dt - (double)x * 4294967296.0) <= 0.5 + 1e-9 * 4294967296.0,
                         "dt_q32_from_f32(%a) = %lu", (double)x, (unsigned long)dt);
            }
        }
        back = imuq_fixed_to_f32(i, frac);
        FZ_CHECK(fz_finite(back) &&
                     fabs((double)back - (double)i * ldexp(1.0, -(int)frac)) <=
                         6e-8 * fabs((double)i * ldexp(1.0, -(int)frac)) + 1e-45,
                 "fixed_to_f32(%ld, %u) = %a", (long)i, frac, (double)back);
        (void)imuq_q30_to_f32(i);
        (void)imuq_q16_to_f32(i);
        (void)imuq_angle_q29_to_f32(i);
        (void)imuq_rate_q25_to_f32(i);
        (void)imuq_dt_q32_to_f32(u);
        {
            imuq_quat_f32_t q;
            imuq_quat_q30_t qq;
            q.w = x;
            q.x = fz_float(&c);
            q.y = fz_float(&c);
            q.z = fz_float(&c);
            qq = imuq_quat_q30_from_f32(q);
            (void)imuq_quat_q30_to_f32(qq);
        }
    }
    return 0;
}
