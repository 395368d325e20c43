/* libFuzzer target: the fixed-point robust filter (robust_q30.h) fed arbitrary int32
 * Q-format vectors (gyro Q6.25, acc and mag Q15.16) and UQ0.32 dt, mixed with reset / getter
 * calls and a fuzzed configuration. UBSan (built in) reports any signed overflow or bad shift.
 * Properties, after every call: the estimate is within 8 LSB of unit norm, | |q| - 2^30 | <= 8
 * (exact in double from the int32 components; the header promises "a few LSB"); statuses are
 * the documented ones; a rejected sample (IMUQ_ERR_RANGE) leaves the state unchanged except
 * the flags and the rejection counter.
 *
 * fuzz-needs: imuq_robust_init_q30 imuq_robust_update_imu_q30 imuq_robust_update_marg_q30
 * fuzz-needs: imuq_robust_default_config_q30 imuq_robust_get_quat_q30
 * fuzz-args: -max_len=4096 */
#include "fuzz_util.h"

#include "imuq/robust_q30.h"

#define ONE_Q30 1073741824.0
#define NORM_LSB 8.0

static double q_norm_lsb_err(imuq_quat_q30_t q)
{
    double n = sqrt((double)q.w * (double)q.w + (double)q.x * (double)q.x +
                    (double)q.y * (double)q.y + (double)q.z * (double)q.z);
    return fabs(n - ONE_Q30);
}

static void check_q(const imuq_robust_q30_t *f, const char *after)
{
    imuq_quat_q30_t q = imuq_robust_get_quat_q30(f);
    double e = q_norm_lsb_err(q);
    FZ_CHECK(e <= NORM_LSB, "after %s: q = (%ld %ld %ld %ld), | |q| - 1 | = %.2f LSB", after,
             (long)q.w, (long)q.x, (long)q.y, (long)q.z, e);
}

static int32_t rd_i32(fz_cursor_t *c)
{
    /* Mostly sensor-sized values (int16 scaled), sometimes any 32-bit pattern. */
    uint8_t tag = fz_u8(c);
    if (tag < 32U) {
        static const int32_t edge[8] = {0, 1, -1, INT32_MAX, INT32_MIN, 1 << 30, -(1 << 30),
                                        (1 << 30) + 1};
        return edge[tag % 8U];
    }
    if (tag < 96U) {
        uint32_t u = fz_u32(c);
        int32_t v;
        memcpy(&v, &u, sizeof v);
        return v;
    }
    return (int32_t)fz_i16(c) * (int32_t)(1 << (tag % 15U));
}

static imuq_vec3_q16_t rd_v16(fz_cursor_t *c)
{
    imuq_vec3_q16_t v;
    v.x = rd_i32(c);
    v.y = rd_i32(c);
    v.z = rd_i32(c);
    return v;
}

static imuq_vec3_q25_t rd_v25(fz_cursor_t *c)
{
    imuq_vec3_q25_t v;
    v.x = rd_i32(c);
    v.y = rd_i32(c);
    v.z = rd_i32(c);
    return v;
}

static void after_update(imuq_robust_q30_t *f, const imuq_robust_q30_t *before,
                         imuq_status_t s, const char *what)
{
    FZ_CHECK(s == IMUQ_OK || s == IMUQ_ERR_RANGE, "%s status %d", what, (int)s);
    if (s != IMUQ_OK) {
        imuq_robust_q30_t cmp = *f;
        cmp.rejected = before->rejected;
        cmp.flags = before->flags;
        FZ_CHECK(memcmp(before, &cmp, sizeof cmp) == 0, "%s: rejected sample changed the state",
                 what);
        FZ_CHECK(f->rejected == before->rejected + 1U || before->rejected == UINT32_MAX,
                 "%s: rejection counter %u -> %u", what, (unsigned)before->rejected,
                 (unsigned)f->rejected);
        FZ_CHECK((imuq_robust_get_flags_q30(f) & IMUQ_ROBUST_FLAG_REJECTED) != 0U,
                 "%s: REJECTED flag not set", what);
    }
    check_q(f, what);
}

static void check_getters(const imuq_robust_q30_t *f)
{
    (void)imuq_robust_get_bias_q30(f);
    (void)imuq_robust_get_rejected_q30(f);
    check_q(f, "getters");
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_cursor_t c = fz_init(data, size);
    imuq_robust_q30_t f;
    imuq_robust_config_q30_t cfg = imuq_robust_default_config_q30;
    uint8_t b = fz_u8(&c);
    imuq_status_t s;
    imuq_vec3_q25_t zg = {0, 0, 0};
    imuq_vec3_q16_t za = {0, 0, 0};

    if (b & 1U) {
        cfg.dt_max_s_q16 = rd_i32(&c);
    }
    cfg.earth = (imuq_earth_frame_t)((b >> 3) % 4U);
    memset(&f, 0, sizeof f);
    FZ_CHECK(imuq_robust_update_imu_q30(&f, zg, za, 4294967U) == IMUQ_ERR_NOT_INIT,
             "update before init");
    FZ_CHECK(imuq_robust_update_imu_q30(NULL, zg, za, 4294967U) == IMUQ_ERR_NULL, "NULL self");
    s = imuq_robust_init_q30(&f, &cfg);
    if (s != IMUQ_OK) {
        FZ_CHECK(s == IMUQ_ERR_CONFIG, "init status %d", (int)s);
        cfg = imuq_robust_default_config_q30;
        FZ_CHECK(imuq_robust_init_q30(&f, &cfg) == IMUQ_OK, "init with the defaults");
    }
    check_q(&f, "init");
    while (fz_more(&c)) {
        uint8_t op = fz_u8(&c);
        imuq_robust_q30_t before = f;
        switch (op % 16U) {
        case 0:
            FZ_CHECK(imuq_robust_reset_q30(&f) == IMUQ_OK, "reset");
            check_q(&f, "reset");
            break;
        case 1:
            check_getters(&f);
            break;
        default: {
            imuq_vec3_q25_t gyr = rd_v25(&c);
            imuq_vec3_q16_t acc = rd_v16(&c);
            imuq_vec3_q16_t mag = rd_v16(&c);
            imuq_dt_q32_t dt = (fz_u8(&c) & 1U) ? fz_u32(&c) : imuq_dt_from_us_q32(fz_u16(&c));
            s = (op & 1U) ? imuq_robust_update_imu_q30(&f, gyr, acc, dt)
                      : imuq_robust_update_marg_q30(&f, gyr, acc, mag, dt);
            after_update(&f, &before, s, "update (Q formats)");
            break;
        }
        }
    }
    return 0;
}
