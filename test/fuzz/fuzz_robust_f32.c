/* libFuzzer target: the float32 robust filter (robust_f32.h) fed arbitrary byte streams
 * turned into sequences of (gyro, acc, mag, dt) samples that include NaN, +-Inf, denormals,
 * huge values and zero vectors, mixed with reset / getter calls and a fuzzed configuration.
 * Properties, after every call: the estimate is finite with | |q| - 1 | <= 1e-5; every status
 * is one the header documents for that call; a rejected sample (IMUQ_ERR_NOT_FINITE,
 * IMUQ_ERR_RANGE) leaves the whole state unchanged except the flags and the rejection
 * counter; getters return finite values (gravity a unit vector, Euler angles in range).
 *
 * fuzz-needs: imuq_robust_init_f32 imuq_robust_update_imu_f32 imuq_robust_update_marg_f32
 * fuzz-needs: imuq_robust_get_quat_f32 imuq_robust_default_config_f32
 * fuzz-args: -max_len=4096 */
#include "fuzz_util.h"

#include "imuq/robust_f32.h"

#define UNIT_TOL 1e-5

static float g_dt_max; /* dt_max_s of the configuration in use */

static imuq_vec3_f32_t rd_vec(fz_cursor_t *c)
{
    imuq_vec3_f32_t v;
    v.x = fz_float(c);
    v.y = fz_float(c);
    v.z = fz_float(c);
    return v;
}

static int v_finite(imuq_vec3_f32_t v) { return fz_finite(v.x) && fz_finite(v.y) && fz_finite(v.z); }

static double q_norm_d(imuq_quat_f32_t q)
{
    return sqrt((double)q.w * (double)q.w + (double)q.x * (double)q.x +
                (double)q.y * (double)q.y + (double)q.z * (double)q.z);
}

static void check_q(const imuq_robust_f32_t *f, const char *after)
{
    imuq_quat_f32_t q = imuq_robust_get_quat_f32(f);
    FZ_CHECK(fz_finite(q.w) && fz_finite(q.x) && fz_finite(q.y) && fz_finite(q.z) &&
                 fabs(q_norm_d(q) - 1.0) <= UNIT_TOL,
             "after %s: q = (%a %a %a %a), |q| - 1 = %g", after, (double)q.w, (double)q.x,
             (double)q.y, (double)q.z, q_norm_d(q) - 1.0);
}

static void check_getters(const imuq_robust_f32_t *f, fz_cursor_t *c)
{
    imuq_euler_f32_t e;
    imuq_vec3_f32_t g = imuq_robust_get_gravity_f32(f);
    imuq_vec3_f32_t b = imuq_robust_get_bias_f32(f);
    imuq_status_t s = imuq_robust_get_euler_f32(f, &e);
    (void)c;
    FZ_CHECK(s == IMUQ_OK || s == IMUQ_INFO_GIMBAL_LOCK, "get_euler %d", (int)s);
    FZ_CHECK(fz_small(e.roll, 3.1416f) && fz_small(e.pitch, 1.5709f) && fz_small(e.yaw, 3.1416f),
             "euler (%a %a %a)", (double)e.roll, (double)e.pitch, (double)e.yaw);
    FZ_CHECK(v_finite(g) && fabs(sqrt((double)g.x * (double)g.x + (double)g.y * (double)g.y +
                                      (double)g.z * (double)g.z) - 1.0) <= 1e-5,
             "gravity (%a %a %a)", (double)g.x, (double)g.y, (double)g.z);
    FZ_CHECK(v_finite(b), "bias (%a %a %a)", (double)b.x, (double)b.y, (double)b.z);
}

static void update(imuq_robust_f32_t *f, fz_cursor_t *c, int marg)
{
    imuq_vec3_f32_t gyr = rd_vec(c);
    imuq_vec3_f32_t acc = rd_vec(c);
    imuq_vec3_f32_t mag = marg ? rd_vec(c) : acc;
    float dt = fz_float(c);
    imuq_robust_f32_t before = *f;
    imuq_status_t s = marg ? imuq_robust_update_marg_f32(f, gyr, acc, mag, dt)
                           : imuq_robust_update_imu_f32(f, gyr, acc, dt);
    int finite_in = v_finite(gyr) && v_finite(acc) && v_finite(mag) && fz_finite(dt);
    FZ_CHECK(s == IMUQ_OK || s == IMUQ_ERR_NOT_FINITE || s == IMUQ_ERR_RANGE,
             "update status %d", (int)s);
    /* When a sample is both non-finite and out of the dt range the header does not say which
     * error wins, so either is accepted then; NaN dt is named as IMUQ_ERR_NOT_FINITE. */
    if (isnan(dt) || (!finite_in && dt > 0.0f && dt <= g_dt_max)) {
        FZ_CHECK(s == IMUQ_ERR_NOT_FINITE,
                 "non-finite sample gave status %d: gyr (%a %a %a) acc (%a %a %a) mag (%a %a %a)"
                 " dt %a", (int)s, (double)gyr.x, (double)gyr.y, (double)gyr.z, (double)acc.x,
                 (double)acc.y, (double)acc.z, (double)mag.x, (double)mag.y, (double)mag.z,
                 (double)dt);
    } else if (!(dt > 0.0f) || dt > g_dt_max) {
        FZ_CHECK(s == IMUQ_ERR_RANGE || (!finite_in && s == IMUQ_ERR_NOT_FINITE),
                 "dt %a gave status %d", (double)dt, (int)s);
    }
    if (s != IMUQ_OK) {
        {
            /* State unchanged except the rejection counter and the flags word. */
            imuq_robust_f32_t cmp = *f;
            cmp.rejected = before.rejected;
            cmp.flags = before.flags;
            FZ_CHECK(memcmp(&before, &cmp, sizeof cmp) == 0,
                     "rejected sample (status %d) changed the state", (int)s);
        }
        FZ_CHECK(f->rejected == before.rejected + 1U || before.rejected == UINT32_MAX,
                 "rejection counter %u -> %u", (unsigned)before.rejected, (unsigned)f->rejected);
        FZ_CHECK((imuq_robust_get_flags_f32(f) & IMUQ_ROBUST_FLAG_REJECTED) != 0U,
                 "REJECTED flag not set");
    }
    check_q(f, marg ? "update_marg" : "update_imu");
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_cursor_t c = fz_init(data, size);
    imuq_robust_f32_t f;
    imuq_robust_config_f32_t cfg = imuq_robust_default_config_f32;
    uint8_t b = fz_u8(&c);
    imuq_status_t s;
    imuq_vec3_f32_t z = {0.0f, 0.0f, 0.0f};

    if (b & 1U) {
        cfg.tau_acc_s = fz_float(&c);
        cfg.tau_heading_s = fz_float(&c);
        cfg.init_s = fz_float(&c);
    }
    if (b & 2U) {
        cfg.rest_min_s = fz_float(&c);
        cfg.jerk_hold_s = fz_float(&c);
        cfg.mag_new_field_s = fz_float(&c);
        cfg.mag_latency_s = fz_float(&c);
    }
    if (b & 4U) {
        cfg.dt_max_s = fz_float(&c);
    }
    cfg.earth = (imuq_earth_frame_t)((b >> 3) % 4U); /* 3 is invalid */
    memset(&f, 0, sizeof f);
    FZ_CHECK(imuq_robust_update_imu_f32(&f, z, z, 0.01f) == IMUQ_ERR_NOT_INIT,
             "update before init");
    FZ_CHECK(imuq_robust_update_imu_f32(NULL, z, z, 0.01f) == IMUQ_ERR_NULL, "NULL self");
    s = imuq_robust_init_f32(&f, &cfg);
    if (s != IMUQ_OK) {
        FZ_CHECK(s == IMUQ_ERR_CONFIG, "init status %d", (int)s);
        FZ_CHECK(imuq_robust_update_imu_f32(&f, z, z, 0.01f) == IMUQ_ERR_NOT_INIT,
                 "update after failed init");
        cfg = imuq_robust_default_config_f32;
        FZ_CHECK(imuq_robust_init_f32(&f, &cfg) == IMUQ_OK, "init with the defaults");
    }
    g_dt_max = cfg.dt_max_s;
    check_q(&f, "init");
    while (fz_more(&c)) {
        uint8_t op = fz_u8(&c);
        switch (op % 16U) {
        case 0:
            FZ_CHECK(imuq_robust_reset_f32(&f) == IMUQ_OK, "reset");
            check_q(&f, "reset");
            break;
        case 2:
            check_getters(&f, &c);
            break;
        default:
            update(&f, &c, (op & 0x10U) != 0U);
            break;
        }
    }
    return 0;
}
