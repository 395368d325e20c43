/* libFuzzer target: the float32 robust filter (robust_f32.h) fed arbitrary byte streams
 * turned into sequences of (gyro, acc, mag, dt) samples that include NaN, +-Inf, denormals,
 * huge values and zero vectors, mixed with reset / getter calls and a fuzzed configuration
 * (time constants, rest / jerk / magnetic timings, dt_max_s, earth frame).
 * Properties, after every call: the estimate is finite with | |q| - 1 | <= 1e-5; every status
 * is one the header documents for that call; a rejected sample (IMUQ_ERR_NOT_FINITE,
 * IMUQ_ERR_RANGE) leaves the whole state unchanged except the flags and the rejection
 * counter; getters return finite values (gravity a unit vector, Euler angles in range).
 * The driver and the full list: fuzz_filter_f32.h.
 *
 * fuzz-needs: imuq_robust_params_init_f32 imuq_robust_init_f32
 * fuzz-needs: imuq_robust_update_imu_f32 imuq_robust_update_marg_f32
 * fuzz-needs: imuq_robust_get_quat_f32 imuq_robust_default_config_f32
 * fuzz-args: -max_len=4096 */
#include "fuzz_filter_f32.h"

#include "imuq/robust_f32.h"
#include "../util/robust_init.h"

static void robust_config(imuq_robust_config_f32_t *cfg, uint8_t b, fz_cursor_t *c)
{
    if (b & 1U) {
        cfg->tau_acc_s = fz_float(c);
        cfg->tau_heading_s = fz_float(c);
        cfg->init_s = fz_float(c);
    }
    if (b & 2U) {
        cfg->rest_min_s = fz_float(c);
        cfg->jerk_hold_s = fz_float(c);
        cfg->mag_new_field_s = fz_float(c);
        cfg->mag_latency_s = fz_float(c);
    }
    if (b & 4U) {
        cfg->dt_max_s = fz_float(c);
        cfg->bias_sigma_init_rad_s = fz_float(c);
        cfg->bias_sigma_motion_rad_s = fz_float(c);
        cfg->bias_forget_s = fz_float(c);
        cfg->bias_acc_m_s2 = fz_float(c);
        cfg->jerk_m_s3 = fz_float(c);
        cfg->mag_new_field_rad = fz_float(c);
        cfg->mag_reject_max_s = fz_float(c);
        cfg->gyro_range_rad_s = fz_float(c);
        cfg->clip_recover_s = fz_float(c);
    }
    cfg->earth = (imuq_earth_frame_t)((b >> 3) % 4U); /* 3 is invalid */
}

/* The filter keeps a pointer to its params: one object for the process's one filter. */
static imuq_robust_params_f32_t g_par;

static imuq_status_t robust_init_from_cfg(void *f, const imuq_robust_config_f32_t *cfg)
{
    return robust_init_cfg_f32(f, &g_par, cfg);
}

FZF_F32_FILTER(robust, robust_config)

static imuq_status_t robust_fzf_set_quat(void *f, imuq_quat_f32_t q)
{
    return imuq_robust_set_quat_f32((imuq_robust_f32_t *)f, q);
}

static imuq_status_t robust_fzf_linear_accel(const void *f, imuq_vec3_f32_t acc, float g,
                                             imuq_vec3_f32_t *sensor, imuq_vec3_f32_t *earth)
{
    return imuq_robust_get_linear_accel_f32((const imuq_robust_f32_t *)f, acc, g, sensor, earth);
}

static const fzf_f32_ops_t ops = {
    FZF_F32_OPS(robust, IMUQ_ROBUST_FLAG_REJECTED),
    .set_quaternion = robust_fzf_set_quat,
    .get_linear_accel = robust_fzf_linear_accel,
    .op = {[0] = FZF_RESET, [1] = FZF_SET_QUAT, [2] = FZF_GETTERS}, /* others: update; getters include linear acceleration */
};

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    imuq_robust_f32_t states[3];
    return fzf_f32_run(&ops, states, data, size);
}
