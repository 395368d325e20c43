/* The libFuzzer driver shared by the fixed-point filter targets (fuzz_madgwick_q30.c,
 * fuzz_robust_q30.c). A target is a table (fzf_q30_ops_t) and LLVMFuzzerTestOneInput.
 *
 * Input: byte 0 selects the configuration fields the target fuzzes (its config function) and
 * the earth frame / start mode; then op bytes, op % 16 mapped through the table's op[] to an
 * action (fuzz_filter.h), each followed by its arguments: int32 Q-format vectors (mostly
 * sensor-sized, sometimes any bit pattern or an edge value: 0, +-1, INT32_MIN/MAX, +-2^30,
 * 2^30 + 1) with a UQ0.32 dt, or int16 sensor counts with dt in microseconds (the _raw
 * updates). UBSan (built in) reports any signed overflow or bad shift.
 *
 * Properties: update before init gives IMUQ_ERR_NOT_INIT, a NULL self (or a NULL raw sample
 * array) IMUQ_ERR_NULL; init gives IMUQ_OK or IMUQ_ERR_CONFIG (then updates give
 * IMUQ_ERR_NOT_INIT); after every call the estimate is within 8 LSB of unit norm,
 * | |q| - 2^30 | <= 8 (computed exactly in double from the int32 components); statuses are the
 * documented ones (updates IMUQ_OK or IMUQ_ERR_RANGE); a rejected sample leaves the state
 * unchanged except the flags (REJECTED set) and the rejection counter (+1); where the filter
 * has them, gravity is unit within 16 LSB, Euler angles are in range and the linear
 * acceleration getter succeeds. */
#ifndef IMUQ_FUZZ_FILTER_Q30_H
#define IMUQ_FUZZ_FILTER_Q30_H

#include "fuzz_filter.h"

#include "imuq/fixed.h"
#include "imuq/quat_q30.h"

#define FZF_Q30_ONE 1073741824.0
#define FZF_Q30_NORM_LSB 8.0

typedef struct fzf_q30_ops {
    fzf_layout_t layout;
    /* init from the defaults with fuzzed fields (reads input) / with the defaults */
    imuq_status_t (*init_fuzzed)(void *f, uint8_t b, fz_cursor_t *c);
    imuq_status_t (*init_default)(void *f);
    imuq_status_t (*reset)(void *f);
    imuq_status_t (*update_imu)(void *f, imuq_vec3_q25_t gyr, imuq_vec3_q16_t acc,
                                imuq_dt_q32_t dt);
    imuq_status_t (*update_marg)(void *f, imuq_vec3_q25_t gyr, imuq_vec3_q16_t acc,
                                 imuq_vec3_q16_t mag, imuq_dt_q32_t dt);
    imuq_quat_q30_t (*get_quat)(const void *f);
    imuq_vec3_q25_t (*get_bias)(const void *f);
    uint32_t (*get_flags)(const void *f);
    uint32_t (*get_rejected)(const void *f);
    /* optional (NULL: the filter has none; no input is read for it) */
    imuq_status_t (*set_quaternion)(void *f, imuq_quat_q30_t q);
    imuq_status_t (*update_imu_raw)(void *f, const int16_t gyr[3], const int16_t acc[3],
                                    uint32_t dt_us);
    imuq_status_t (*update_marg_raw)(void *f, const int16_t gyr[3], const int16_t acc[3],
                                     const int16_t mag[3], uint32_t dt_us);
    imuq_status_t (*get_euler)(const void *f, imuq_euler_q29_t *out);
    imuq_vec3_q30_t (*get_gravity)(const void *f);
    imuq_status_t (*get_linear_accel)(const void *f, imuq_vec3_q16_t acc, int32_t g,
                                      imuq_vec3_q16_t *sensor, imuq_vec3_q16_t *earth);
    /* the status set_quaternion gives a (near) zero q: 0 means IMUQ_ERR_DEGENERATE (Madgwick);
     * the robust filter answers IMUQ_ERR_RANGE, as its float version */
    imuq_status_t set_quaternion_bad;
    uint8_t op[16]; /* fzf_action_t per op % 16 */
} fzf_q30_ops_t;

/* Wrappers of the API every fixed-point filter has, named imuq_<pfx>_<op>_q30, and the table
 * entries for them; the target defines <pfx>_init_from_cfg(void *, const config *) (init from
 * a config) first. config_fn(imuq_<pfx>_config_q30_t *, uint8_t b, fz_cursor_t *) fuzzes
 * the target's configuration fields. */
#define FZF_Q30_FILTER(pfx, config_fn)                                                        \
    static imuq_status_t pfx##_fzf_init_fuzzed(void *f, uint8_t b, fz_cursor_t *c)           \
    {                                                                                          \
        imuq_##pfx##_config_q30_t cfg = imuq_##pfx##_default_config_q30;                       \
        config_fn(&cfg, b, c);                                                                 \
        return pfx##_init_from_cfg(f, &cfg);                                                   \
    }                                                                                          \
    static imuq_status_t pfx##_fzf_init_default(void *f)                                       \
    {                                                                                          \
        return pfx##_init_from_cfg(f, &imuq_##pfx##_default_config_q30);                       \
    }                                                                                          \
    static imuq_status_t pfx##_fzf_reset(void *f) { return imuq_##pfx##_reset_q30(f); }      \
    static imuq_status_t pfx##_fzf_update_imu(void *f, imuq_vec3_q25_t g, imuq_vec3_q16_t a,  \
                                              imuq_dt_q32_t dt)                               \
    {                                                                                          \
        return imuq_##pfx##_update_imu_q30(f, g, a, dt);                                       \
    }                                                                                          \
    static imuq_status_t pfx##_fzf_update_marg(void *f, imuq_vec3_q25_t g, imuq_vec3_q16_t a, \
                                               imuq_vec3_q16_t m, imuq_dt_q32_t dt)           \
    {                                                                                          \
        return imuq_##pfx##_update_marg_q30(f, g, a, m, dt);                                   \
    }                                                                                          \
    static imuq_quat_q30_t pfx##_fzf_get_quat(const void *f)                                   \
    {                                                                                          \
        return imuq_##pfx##_get_quat_q30(f);                                                   \
    }                                                                                          \
    static imuq_vec3_q25_t pfx##_fzf_get_bias(const void *f)                                   \
    {                                                                                          \
        return imuq_##pfx##_get_bias_q30(f);                                                   \
    }                                                                                          \
    static uint32_t pfx##_fzf_get_flags(const void *f) { return imuq_##pfx##_get_flags_q30(f); } \
    static uint32_t pfx##_fzf_get_rejected(const void *f)                                      \
    {                                                                                          \
        return imuq_##pfx##_get_rejected_q30(f);                                               \
    }

/* Designated initialisers for the entries FZF_Q30_FILTER defined. */
#define FZF_Q30_OPS(pfx, flag_rejected)                                                       \
    .layout = FZF_LAYOUT(imuq_##pfx##_q30_t, flag_rejected),                                  \
    .init_fuzzed = pfx##_fzf_init_fuzzed, .init_default = pfx##_fzf_init_default,             \
    .reset = pfx##_fzf_reset, .update_imu = pfx##_fzf_update_imu,                             \
    .update_marg = pfx##_fzf_update_marg, .get_quat = pfx##_fzf_get_quat,                     \
    .get_bias = pfx##_fzf_get_bias, .get_flags = pfx##_fzf_get_flags,                         \
    .get_rejected = pfx##_fzf_get_rejected

/* One int32: mostly sensor-sized values (int16 scaled), sometimes any 32-bit pattern or an
 * edge value. */
static inline int32_t fzf_q30_i32(fz_cursor_t *c)
{
    const uint8_t tag = fz_u8(c);
    if (tag < 32U) {
        static const int32_t edge[8] = {0, 1, -1, INT32_MAX, INT32_MIN, 1 << 30, -(1 << 30),
                                        (1 << 30) + 1};
        return edge[tag % 8U];
    }
    if (tag < 96U) {
        const uint32_t u = fz_u32(c);
        int32_t v;
        memcpy(&v, &u, sizeof v);
        return v;
    }
    return (int32_t)fz_i16(c) * (int32_t)(1 << (tag % 15U));
}

static inline imuq_vec3_q16_t fzf_q30_v16(fz_cursor_t *c)
{
    imuq_vec3_q16_t v;
    v.x = fzf_q30_i32(c);
    v.y = fzf_q30_i32(c);
    v.z = fzf_q30_i32(c);
    return v;
}

static inline imuq_vec3_q25_t fzf_q30_v25(fz_cursor_t *c)
{
    const imuq_vec3_q16_t r = fzf_q30_v16(c); /* the same three draws, read as Q6.25 */
    imuq_vec3_q25_t v;
    v.x = r.x;
    v.y = r.y;
    v.z = r.z;
    return v;
}

static inline double fzf_q30_norm_lsb_err(imuq_quat_q30_t q)
{
    const double n = sqrt((double)q.w * (double)q.w + (double)q.x * (double)q.x +
                          (double)q.y * (double)q.y + (double)q.z * (double)q.z);
    return fabs(n - FZF_Q30_ONE);
}

static inline void fzf_q30_check_q(const fzf_q30_ops_t *ops, const void *f, const char *after)
{
    const imuq_quat_q30_t q = ops->get_quat(f);
    const double e = fzf_q30_norm_lsb_err(q);
    FZ_CHECK(e <= FZF_Q30_NORM_LSB, "after %s: q = (%ld %ld %ld %ld), | |q| - 1 | = %.2f LSB",
             after, (long)q.w, (long)q.x, (long)q.y, (long)q.z, e);
}

static inline void fzf_q30_after_update(const fzf_q30_ops_t *ops, const fzf_slots_t *st,
                                        imuq_status_t s, const char *what)
{
    FZ_CHECK(s == IMUQ_OK || s == IMUQ_ERR_RANGE, "%s status %d", what, (int)s);
    if (s != IMUQ_OK) {
        fzf_check_rejected(&ops->layout, st, ops->get_flags(st->f), s, what);
    }
    fzf_q30_check_q(ops, st->f, what);
}

static inline void fzf_q30_check_getters(const fzf_q30_ops_t *ops, const void *f,
                                         fz_cursor_t *c)
{
    if (ops->get_euler != NULL) {
        imuq_euler_q29_t e;
        const imuq_status_t s = ops->get_euler(f, &e);
        const double pi_q29 = 3.14159265358979 * 536870912.0;
        FZ_CHECK(s == IMUQ_OK || s == IMUQ_INFO_GIMBAL_LOCK, "get_euler %d", (int)s);
        FZ_CHECK(fabs((double)e.roll) <= pi_q29 + 8.0 &&
                     fabs((double)e.pitch) <= pi_q29 / 2.0 + 8.0 &&
                     fabs((double)e.yaw) <= pi_q29 + 8.0,
                 "euler (%ld %ld %ld)", (long)e.roll, (long)e.pitch, (long)e.yaw);
    }
    if (ops->get_gravity != NULL) {
        const imuq_vec3_q30_t g = ops->get_gravity(f);
        const double gn = sqrt((double)g.x * (double)g.x + (double)g.y * (double)g.y +
                               (double)g.z * (double)g.z);
        FZ_CHECK(fabs(gn - FZF_Q30_ONE) <= 16.0, "gravity (%ld %ld %ld) norm error %.1f LSB",
                 (long)g.x, (long)g.y, (long)g.z, fabs(gn - FZF_Q30_ONE));
    }
    if (ops->get_linear_accel != NULL) {
        imuq_vec3_q16_t ls;
        imuq_vec3_q16_t le;
        const imuq_vec3_q16_t acc = fzf_q30_v16(c);
        const int32_t g = fzf_q30_i32(c);
        const imuq_status_t s = ops->get_linear_accel(f, acc, g, &ls, &le);
        FZ_CHECK(s == IMUQ_OK, "linear_accel %d", (int)s);
    }
    (void)ops->get_bias(f);
    (void)ops->get_rejected(f);
    fzf_q30_check_q(ops, f, "getters");
}

static inline void fzf_q30_update_q(const fzf_q30_ops_t *ops, const fzf_slots_t *st,
                                    fz_cursor_t *c, int marg)
{
    const imuq_vec3_q25_t gyr = fzf_q30_v25(c);
    const imuq_vec3_q16_t acc = fzf_q30_v16(c);
    const imuq_vec3_q16_t mag = fzf_q30_v16(c); /* read for the IMU update too */
    const imuq_dt_q32_t dt = (fz_u8(c) & 1U) ? fz_u32(c) : imuq_dt_from_us_q32(fz_u16(c));
    const imuq_status_t s = marg ? ops->update_marg(st->f, gyr, acc, mag, dt)
                                 : ops->update_imu(st->f, gyr, acc, dt);
    fzf_q30_after_update(ops, st, s, "update (Q formats)");
}

static inline void fzf_q30_update_raw(const fzf_q30_ops_t *ops, const fzf_slots_t *st,
                                      fz_cursor_t *c, uint8_t op)
{
    int16_t gyr[3];
    int16_t acc[3];
    int16_t mag[3];
    const int marg = (op & 0x10U) != 0U;
    FZ_CHECK(ops->update_imu_raw != NULL && ops->update_marg_raw != NULL,
             "op table selects a raw update, which is NULL");
    for (unsigned i = 0U; i < 3U; ++i) {
        gyr[i] = fz_i16(c);
        acc[i] = fz_i16(c);
        mag[i] = fz_i16(c);
    }
    const uint32_t dt_us = (op & 0x20U) ? fz_u32(c) : fz_u16(c);
    const imuq_status_t s = marg ? ops->update_marg_raw(st->f, gyr, acc, mag, dt_us)
                                 : ops->update_imu_raw(st->f, gyr, acc, dt_us);
    fzf_q30_after_update(ops, st, s, marg ? "update_marg_raw" : "update_imu_raw");
}

static inline void fzf_q30_set_quaternion(const fzf_q30_ops_t *ops, void *f, fz_cursor_t *c)
{
    imuq_quat_q30_t q;
    FZ_CHECK(ops->set_quaternion != NULL, "op table selects set_quaternion, which is NULL");
    q.w = fzf_q30_i32(c);
    q.x = fzf_q30_i32(c);
    q.y = fzf_q30_i32(c);
    q.z = fzf_q30_i32(c);
    const imuq_status_t s = ops->set_quaternion(f, q);
    const imuq_status_t bad =
        ops->set_quaternion_bad == IMUQ_OK ? IMUQ_ERR_DEGENERATE : ops->set_quaternion_bad;
    FZ_CHECK(s == IMUQ_OK || s == bad, "set_quaternion %d", (int)s);
    fzf_q30_check_q(ops, f, "set_quaternion");
}

/* The not-initialised and NULL checks of every update the filter has (no input is read). */
static inline void fzf_q30_check_not_init(const fzf_q30_ops_t *ops, void *f, const char *when)
{
    const imuq_vec3_q25_t zg = {0, 0, 0};
    const imuq_vec3_q16_t za = {0, 0, 0};
    const int16_t z3[3] = {0, 0, 0};
    const imuq_dt_q32_t one_ms = 4294967U;
    FZ_CHECK(ops->update_imu(f, zg, za, one_ms) == IMUQ_ERR_NOT_INIT, "update %s", when);
    FZ_CHECK(ops->update_marg(f, zg, za, za, one_ms) == IMUQ_ERR_NOT_INIT, "update_marg %s",
             when);
    if (ops->update_imu_raw != NULL) {
        FZ_CHECK(ops->update_imu_raw(f, z3, z3, 1000U) == IMUQ_ERR_NOT_INIT, "update_imu_raw %s",
                 when);
    }
}

/* Runs one input. three_states: room for three state structs (e.g. imuq_robust_q30_t[3]). */
static inline int fzf_q30_run(const fzf_q30_ops_t *ops, void *three_states, const uint8_t *data,
                              size_t size)
{
    const fzf_slots_t st = fzf_slots(three_states, ops->layout.size);
    fz_cursor_t c = fz_init(data, size);
    const imuq_vec3_q25_t zg = {0, 0, 0};
    const imuq_vec3_q16_t za = {0, 0, 0};
    const int16_t z3[3] = {0, 0, 0};
    const uint8_t b = fz_u8(&c);

    memset(st.f, 0, ops->layout.size);
    fzf_q30_check_not_init(ops, st.f, "before init");
    FZ_CHECK(ops->update_imu(NULL, zg, za, 4294967U) == IMUQ_ERR_NULL, "NULL self");
    if (ops->update_imu_raw != NULL) {
        FZ_CHECK(ops->update_imu_raw(NULL, z3, z3, 1000U) == IMUQ_ERR_NULL, "NULL self (raw)");
    }
    const imuq_status_t s = ops->init_fuzzed(st.f, b, &c);
    if (s != IMUQ_OK) {
        FZ_CHECK(s == IMUQ_ERR_CONFIG, "init status %d", (int)s);
        fzf_q30_check_not_init(ops, st.f, "after failed init");
        FZ_CHECK(ops->init_default(st.f) == IMUQ_OK, "init with the defaults");
    }
    if (ops->update_imu_raw != NULL) {
        FZ_CHECK(ops->update_imu_raw(st.f, NULL, z3, 1000U) == IMUQ_ERR_NULL, "NULL gyro array");
    }
    fzf_q30_check_q(ops, st.f, "init");
    while (fz_more(&c)) {
        const uint8_t op = fz_u8(&c);
        memcpy(st.before, st.f, ops->layout.size);
        switch ((fzf_action_t)ops->op[op % 16U]) {
        case FZF_RESET:
            FZ_CHECK(ops->reset(st.f) == IMUQ_OK, "reset");
            fzf_q30_check_q(ops, st.f, "reset");
            break;
        case FZF_SET_QUAT:
            fzf_q30_set_quaternion(ops, st.f, &c);
            break;
        case FZF_GETTERS:
            fzf_q30_check_getters(ops, st.f, &c);
            break;
        case FZF_UPDATE_Q_IMU:
        case FZF_UPDATE_Q_MARG:
            fzf_q30_update_q(ops, &st, &c, ops->op[op % 16U] == (uint8_t)FZF_UPDATE_Q_MARG);
            break;
        case FZF_UPDATE:
        default:
            fzf_q30_update_raw(ops, &st, &c, op);
            break;
        }
    }
    return 0;
}

#endif /* IMUQ_FUZZ_FILTER_Q30_H */
