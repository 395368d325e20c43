/* libFuzzer target: the fixed-point robust filter (robust_q30.h) fed arbitrary int32
 * Q-format vectors (gyro Q6.25, acc and mag Q15.16) and UQ0.32 dt, mixed with reset / getter
 * set_quat / getter (Euler, gravity) calls and a fuzzed configuration (dt_max_s_uq32,
 * gyro_range_rad_s_q25, bias_sigma_motion_rad_s_q25, earth frame). UBSan (built in) reports any
 * signed overflow or bad shift.
 * Properties, after every call: the estimate is within 8 LSB of unit norm, | |q| - 2^30 | <= 8
 * (exact in double from the int32 components; the header promises "a few LSB"); statuses are
 * the documented ones; a rejected sample (IMUQ_ERR_RANGE) leaves the state unchanged except
 * the flags and the rejection counter. The driver and the full list: fuzz_filter_q30.h.
 *
 * fuzz-needs: imuq_robust_params_init_q30 imuq_robust_init_q30
 * fuzz-needs: imuq_robust_update_imu_q30 imuq_robust_update_marg_q30
 * fuzz-needs: imuq_robust_default_config_q30 imuq_robust_get_quat_q30 imuq_robust_set_quat_q30
 * fuzz-needs: imuq_robust_get_euler_q30 imuq_robust_get_gravity_q30
 * fuzz-args: -max_len=4096 */
#include "fuzz_filter_q30.h"

#include "imuq/robust_q30.h"
#include "../util/robust_init.h"

static void robust_config(imuq_robust_config_q30_t *cfg, uint8_t b, fz_cursor_t *c)
{
    if (b & 1U) {
        cfg->dt_max_s_uq32 = fz_u32(c);
    }
    if (b & 2U) {
        cfg->gyro_range_rad_s_q25 = fzf_q30_i32(c);
    }
    if (b & 4U) {
        cfg->bias_sigma_motion_rad_s_q25 = fzf_q30_i32(c);
    }
    cfg->earth = (imuq_earth_frame_t)((b >> 3) % 4U); /* 3 is invalid */
}

/* The filter keeps a pointer to its params: one object for the process's one filter. */
static imuq_robust_params_q30_t g_par;

static imuq_status_t robust_init_from_cfg(void *f, const imuq_robust_config_q30_t *cfg)
{
    return robust_init_cfg_q30(f, &g_par, cfg);
}

FZF_Q30_FILTER(robust, robust_config)

static imuq_status_t set_quat(void *f, imuq_quat_q30_t q) { return imuq_robust_set_quat_q30(f, q); }

static imuq_status_t get_euler(const void *f, imuq_euler_q29_t *out)
{
    return imuq_robust_get_euler_q30(f, out);
}

static imuq_vec3_q30_t get_gravity(const void *f) { return imuq_robust_get_gravity_q30(f); }

/* No raw updates or linear acceleration: op 0 resets, 1 sets the orientation, 2 reads the
 * getters, every other op is a Q update (odd: IMU, even: MARG). */
static const fzf_q30_ops_t ops = {
    FZF_Q30_OPS(robust, IMUQ_ROBUST_FLAG_REJECTED),
    .set_quaternion = set_quat,
    .get_euler = get_euler,
    .get_gravity = get_gravity,
    .set_quaternion_bad = IMUQ_ERR_RANGE,
    .op = {FZF_RESET, FZF_SET_QUAT, FZF_GETTERS, FZF_UPDATE_Q_IMU, FZF_UPDATE_Q_MARG,
           FZF_UPDATE_Q_IMU, FZF_UPDATE_Q_MARG, FZF_UPDATE_Q_IMU, FZF_UPDATE_Q_MARG,
           FZF_UPDATE_Q_IMU, FZF_UPDATE_Q_MARG, FZF_UPDATE_Q_IMU, FZF_UPDATE_Q_MARG,
           FZF_UPDATE_Q_IMU, FZF_UPDATE_Q_MARG, FZF_UPDATE_Q_IMU},
};

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    imuq_robust_q30_t states[3];
    return fzf_q30_run(&ops, states, data, size);
}
