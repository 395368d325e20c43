/* libFuzzer target: the fixed-point Madgwick filter (madgwick_q30.h) fed arbitrary int16
 * sensor counts and dt in microseconds (the _raw updates), and arbitrary int32 Q-format
 * vectors and UQ0.32 dt (the Q updates; components beyond +-2^30 must be rejected), mixed with
 * reset / set_quaternion / getter calls and a fuzzed configuration (beta, zeta, dt_max,
 * gyro_lsb_q37, earth frame, start mode). UBSan (built in) reports any signed overflow or bad
 * shift.
 * Properties, after every call: the estimate is within 8 LSB of unit norm, | |q| - 2^30 | <= 8
 * (computed exactly in double from the int32 components); statuses are the documented ones; a
 * rejected sample (IMUQ_ERR_RANGE) leaves the state unchanged except the flags and the
 * rejection counter; gravity is unit within 16 LSB; Euler angles are in range. The driver and
 * the full list: fuzz_filter_q30.h.
 *
 * fuzz-needs: imuq_madgwick_init_q30 imuq_madgwick_update_imu_raw_q30
 * fuzz-needs: imuq_madgwick_update_marg_raw_q30 imuq_madgwick_update_marg_q30
 * fuzz-needs: imuq_madgwick_default_config_q30 imuq_madgwick_get_quat_q30
 * fuzz-args: -max_len=4096 */
#include "fuzz_filter_q30.h"

#include "imuq/madgwick_q30.h"

static void madgwick_config(imuq_madgwick_config_q30_t *cfg, uint8_t b, fz_cursor_t *c)
{
    if (b & 1U) {
        cfg->beta_rad_s_q25 = fzf_q30_i32(c);
    }
    if (b & 2U) {
        cfg->zeta_rad_s2_q25 = fzf_q30_i32(c);
    }
    if (b & 4U) {
        cfg->dt_max_s_uq32 = fz_u32(c);
        cfg->gyro_lsb_q37 = fzf_q30_i32(c);
    }
    cfg->earth = (imuq_earth_frame_t)((b >> 3) % 4U);    /* 3 is invalid */
    cfg->start = (imuq_madgwick_start_t)((b >> 5) % 3U); /* 2 is invalid */
}

static imuq_status_t madgwick_init_from_cfg(void *f, const imuq_madgwick_config_q30_t *cfg)
{
    return imuq_madgwick_init_q30(f, cfg);
}

FZF_Q30_FILTER(madgwick, madgwick_config)

static imuq_status_t set_quaternion(void *f, imuq_quat_q30_t q)
{
    return imuq_madgwick_set_quat_q30(f, q);
}

static imuq_status_t update_imu_raw(void *f, const int16_t gyr[3], const int16_t acc[3],
                                    uint32_t dt_us)
{
    return imuq_madgwick_update_imu_raw_q30(f, gyr, acc, dt_us);
}

static imuq_status_t update_marg_raw(void *f, const int16_t gyr[3], const int16_t acc[3],
                                     const int16_t mag[3], uint32_t dt_us)
{
    return imuq_madgwick_update_marg_raw_q30(f, gyr, acc, mag, dt_us);
}

static imuq_status_t get_euler(const void *f, imuq_euler_q29_t *out)
{
    return imuq_madgwick_get_euler_q30(f, out);
}

static imuq_vec3_q30_t get_gravity(const void *f) { return imuq_madgwick_get_gravity_q30(f); }

static imuq_status_t get_linear_accel(const void *f, imuq_vec3_q16_t acc, int32_t g,
                                      imuq_vec3_q16_t *sensor, imuq_vec3_q16_t *earth)
{
    return imuq_madgwick_get_linear_accel_q30(f, acc, g, sensor, earth);
}

static const fzf_q30_ops_t ops = {
    FZF_Q30_OPS(madgwick, IMUQ_MADGWICK_FLAG_REJECTED),
    .set_quaternion = set_quaternion,
    .update_imu_raw = update_imu_raw,
    .update_marg_raw = update_marg_raw,
    .get_euler = get_euler,
    .get_gravity = get_gravity,
    .get_linear_accel = get_linear_accel,
    .op = {[0] = FZF_RESET, [1] = FZF_SET_QUAT, [2] = FZF_GETTERS, [3] = FZF_UPDATE_Q_IMU,
           [4] = FZF_UPDATE_Q_MARG}, /* others: the _raw updates */
};

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    imuq_madgwick_q30_t states[3];
    return fzf_q30_run(&ops, states, data, size);
}
