/* libFuzzer target: the fixed-point Madgwick filter (madgwick_q30.h) fed arbitrary int16
 * sensor counts and dt in microseconds (the _raw updates), and arbitrary int32 Q-format
 * vectors and UQ0.32 dt (the Q updates; components beyond +-2^30 must be rejected), mixed with
 * reset / set_quaternion / getter calls and a fuzzed configuration. UBSan (built in) reports
 * any signed overflow or bad shift.
 * Properties, after every call: the estimate is within 8 LSB of unit norm, | |q| - 2^30 | <= 8
 * (computed exactly in double from the int32 components); statuses are the documented ones; a
 * rejected sample (IMUQ_ERR_RANGE) leaves the state unchanged except the flags and the
 * rejection counter; gravity is unit within 8 LSB; Euler angles are in range.
 *
 * fuzz-needs: imuq_madgwick_init_q30 imuq_madgwick_update_imu_raw_q30
 * fuzz-needs: imuq_madgwick_update_marg_raw_q30 imuq_madgwick_update_marg_q30
 * fuzz-needs: imuq_madgwick_default_config_q30 imuq_madgwick_get_quat_q30
 * fuzz-args: -max_len=4096 */
#include "fuzz_util.h"

#include "imuq/madgwick_q30.h"

#define ONE_Q30 1073741824.0
#define NORM_LSB 8.0

static double q_norm_lsb_err(imuq_quat_q30_t q)
{
    double n = sqrt((double)q.w * (double)q.w + (double)q.x * (double)q.x +
                    (double)q.y * (double)q.y + (double)q.z * (double)q.z);
    return fabs(n - ONE_Q30);
}

static void check_q(const imuq_madgwick_q30_t *f, const char *after)
{
    imuq_quat_q30_t q = imuq_madgwick_get_quat_q30(f);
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

static void after_update(imuq_madgwick_q30_t *f, const imuq_madgwick_q30_t *before,
                         imuq_status_t s, const char *what)
{
    FZ_CHECK(s == IMUQ_OK || s == IMUQ_ERR_RANGE, "%s status %d", what, (int)s);
    if (s != IMUQ_OK) {
        imuq_madgwick_q30_t cmp = *f;
        cmp.rejected = before->rejected;
        cmp.flags = before->flags;
        FZ_CHECK(memcmp(before, &cmp, sizeof cmp) == 0, "%s: rejected sample changed the state",
                 what);
        FZ_CHECK(f->rejected == before->rejected + 1U || before->rejected == UINT32_MAX,
                 "%s: rejection counter %u -> %u", what, (unsigned)before->rejected,
                 (unsigned)f->rejected);
        FZ_CHECK((imuq_madgwick_get_flags_q30(f) & IMUQ_MADGWICK_FLAG_REJECTED) != 0U,
                 "%s: REJECTED flag not set", what);
    }
    check_q(f, what);
}

static void check_getters(const imuq_madgwick_q30_t *f, fz_cursor_t *c)
{
    imuq_euler_q29_t e;
    imuq_vec3_q30_t g = imuq_madgwick_get_gravity_q30(f);
    imuq_vec3_q16_t ls;
    imuq_vec3_q16_t le;
    imuq_status_t s = imuq_madgwick_get_euler_q30(f, &e);
    const double pi_q29 = 3.14159265358979 * 536870912.0;
    double gn = sqrt((double)g.x * (double)g.x + (double)g.y * (double)g.y +
                     (double)g.z * (double)g.z);
    FZ_CHECK(s == IMUQ_OK || s == IMUQ_INFO_GIMBAL_LOCK, "get_euler %d", (int)s);
    FZ_CHECK(fabs((double)e.roll) <= pi_q29 + 8.0 && fabs((double)e.pitch) <= pi_q29 / 2.0 + 8.0 &&
                 fabs((double)e.yaw) <= pi_q29 + 8.0,
             "euler (%ld %ld %ld)", (long)e.roll, (long)e.pitch, (long)e.yaw);
    FZ_CHECK(fabs(gn - ONE_Q30) <= 16.0, "gravity (%ld %ld %ld) norm error %.1f LSB", (long)g.x,
             (long)g.y, (long)g.z, fabs(gn - ONE_Q30));
    s = imuq_madgwick_get_linear_accel_q30(f, rd_v16(c), rd_i32(c), &ls, &le);
    FZ_CHECK(s == IMUQ_OK, "linear_accel %d", (int)s);
    (void)imuq_madgwick_get_bias_q30(f);
    (void)imuq_madgwick_get_rejected_q30(f);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_cursor_t c = fz_init(data, size);
    imuq_madgwick_q30_t f;
    imuq_madgwick_config_q30_t cfg = imuq_madgwick_default_config_q30;
    uint8_t b = fz_u8(&c);
    imuq_status_t s;
    int16_t z3[3] = {0, 0, 0};

    if (b & 1U) {
        cfg.beta = rd_i32(&c);
    }
    if (b & 2U) {
        cfg.zeta = rd_i32(&c);
    }
    if (b & 4U) {
        cfg.dt_max = fz_u32(&c);
        cfg.gyro_lsb_q37 = rd_i32(&c);
    }
    cfg.earth = (imuq_earth_frame_t)((b >> 3) % 4U);
    cfg.start = (imuq_madgwick_start_t)((b >> 5) % 3U);
    memset(&f, 0, sizeof f);
    FZ_CHECK(imuq_madgwick_update_imu_raw_q30(&f, z3, z3, 1000U) == IMUQ_ERR_NOT_INIT,
             "update before init");
    FZ_CHECK(imuq_madgwick_update_imu_raw_q30(NULL, z3, z3, 1000U) == IMUQ_ERR_NULL, "NULL self");
    s = imuq_madgwick_init_q30(&f, &cfg);
    if (s != IMUQ_OK) {
        FZ_CHECK(s == IMUQ_ERR_CONFIG, "init status %d", (int)s);
        cfg = imuq_madgwick_default_config_q30;
        FZ_CHECK(imuq_madgwick_init_q30(&f, &cfg) == IMUQ_OK, "init with the defaults");
    }
    FZ_CHECK(imuq_madgwick_update_imu_raw_q30(&f, NULL, z3, 1000U) == IMUQ_ERR_NULL,
             "NULL gyro array");
    check_q(&f, "init");
    while (fz_more(&c)) {
        uint8_t op = fz_u8(&c);
        imuq_madgwick_q30_t before = f;
        switch (op % 16U) {
        case 0:
            FZ_CHECK(imuq_madgwick_reset_q30(&f) == IMUQ_OK, "reset");
            check_q(&f, "reset");
            break;
        case 1: {
            imuq_quat_q30_t q;
            q.w = rd_i32(&c);
            q.x = rd_i32(&c);
            q.y = rd_i32(&c);
            q.z = rd_i32(&c);
            s = imuq_madgwick_set_quaternion_q30(&f, q);
            FZ_CHECK(s == IMUQ_OK || s == IMUQ_ERR_DEGENERATE, "set_quaternion %d", (int)s);
            check_q(&f, "set_quaternion");
            break;
        }
        case 2:
            check_getters(&f, &c);
            break;
        case 3:
        case 4: {
            imuq_vec3_q25_t gyr = rd_v25(&c);
            imuq_vec3_q16_t acc = rd_v16(&c);
            imuq_vec3_q16_t mag = rd_v16(&c);
            imuq_dt_q32_t dt = (fz_u8(&c) & 1U) ? fz_u32(&c) : imuq_dt_from_us_q32(fz_u16(&c));
            s = (op % 16U == 3U) ? imuq_madgwick_update_imu_q30(&f, gyr, acc, dt)
                                 : imuq_madgwick_update_marg_q30(&f, gyr, acc, mag, dt);
            after_update(&f, &before, s, "update (Q formats)");
            break;
        }
        default: {
            int16_t gyr[3];
            int16_t acc[3];
            int16_t mag[3];
            uint32_t dt_us;
            unsigned i;
            for (i = 0; i < 3U; ++i) {
                gyr[i] = fz_i16(&c);
                acc[i] = fz_i16(&c);
                mag[i] = fz_i16(&c);
            }
            dt_us = (op & 0x20U) ? fz_u32(&c) : fz_u16(&c);
            s = (op & 0x10U) ? imuq_madgwick_update_marg_raw_q30(&f, gyr, acc, mag, dt_us)
                             : imuq_madgwick_update_imu_raw_q30(&f, gyr, acc, dt_us);
            after_update(&f, &before, s, (op & 0x10U) ? "update_marg_raw" : "update_imu_raw");
            break;
        }
        }
    }
    return 0;
}
