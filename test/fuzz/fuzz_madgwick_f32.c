/* libFuzzer target: the float32 Madgwick filter (madgwick_f32.h) fed arbitrary byte streams
 * turned into sequences of (gyro, acc, mag, dt) samples that include NaN, +-Inf, denormals,
 * huge values and zero vectors, mixed with reset / set_quaternion / getter calls and a fuzzed
 * configuration (beta, zeta, dt_max_s, earth frame, start mode).
 * Properties, after every call: the estimate is finite with | |q| - 1 | <= 1e-5; every status
 * is one the header documents for that call; a rejected sample (IMUQ_ERR_NOT_FINITE,
 * IMUQ_ERR_RANGE) leaves the whole state unchanged except the flags and the rejection
 * counter; getters return finite values (gravity a unit vector, Euler angles in range,
 * linear acceleration as documented). The driver and the full list: fuzz_filter_f32.h.
 *
 * fuzz-needs: imuq_madgwick_init_f32 imuq_madgwick_update_imu_f32 imuq_madgwick_update_marg_f32
 * fuzz-needs: imuq_madgwick_get_quat_f32 imuq_madgwick_default_config_f32
 * fuzz-args: -max_len=4096 */
#include "fuzz_filter_f32.h"

#include "imuq/madgwick_f32.h"

static void madgwick_config(imuq_madgwick_config_f32_t *cfg, uint8_t b, fz_cursor_t *c)
{
    if (b & 1U) {
        cfg->beta = fz_float(c);
    }
    if (b & 2U) {
        cfg->zeta = fz_float(c);
    }
    if (b & 4U) {
        cfg->dt_max_s = fz_float(c);
    }
    cfg->earth = (imuq_earth_frame_t)((b >> 3) % 4U);    /* 3 is invalid */
    cfg->start = (imuq_madgwick_start_t)((b >> 5) % 3U); /* 2 is invalid */
}

static imuq_status_t madgwick_init_from_cfg(void *f, const imuq_madgwick_config_f32_t *cfg)
{
    return imuq_madgwick_init_f32(f, cfg);
}

FZF_F32_FILTER(madgwick, madgwick_config)

static imuq_status_t set_quaternion(void *f, imuq_quat_f32_t q)
{
    return imuq_madgwick_set_quat_f32(f, q);
}

static imuq_status_t get_linear_accel(const void *f, imuq_vec3_f32_t acc, float g,
                                      imuq_vec3_f32_t *sensor, imuq_vec3_f32_t *earth)
{
    return imuq_madgwick_get_linear_accel_f32(f, acc, g, sensor, earth);
}

static const fzf_f32_ops_t ops = {
    FZF_F32_OPS(madgwick, IMUQ_MADGWICK_FLAG_REJECTED),
    .set_quaternion = set_quaternion,
    .get_linear_accel = get_linear_accel,
    .op = {[0] = FZF_RESET, [1] = FZF_SET_QUAT, [2] = FZF_GETTERS}, /* others: update */
};

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    imuq_madgwick_f32_t states[3];
    return fzf_f32_run(&ops, states, data, size);
}
