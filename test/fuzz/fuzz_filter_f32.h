/* The libFuzzer driver shared by the float32 filter targets (fuzz_madgwick_f32.c,
 * fuzz_robust_f32.c). A target is a table (fzf_f32_ops_t) and LLVMFuzzerTestOneInput.
 *
 * Input: byte 0 selects the configuration fields the target fuzzes (its config function) and
 * the earth frame / start mode; then op bytes, op % 16 mapped through the table's op[] to an
 * action (fuzz_filter.h), each followed by its arguments: samples of (gyro, acc, mag, dt)
 * floats drawn by fz_float (NaN, +-Inf, denormals, huge values, zero vectors, ...).
 *
 * Properties: update before init gives IMUQ_ERR_NOT_INIT, a NULL self IMUQ_ERR_NULL; init
 * gives IMUQ_OK or IMUQ_ERR_CONFIG (then updates give IMUQ_ERR_NOT_INIT); after every call
 * the estimate is finite with | |q| - 1 | <= 1e-5; every status is one the header documents
 * for that call; a non-finite sample gives IMUQ_ERR_NOT_FINITE and a dt outside (0, dt_max]
 * IMUQ_ERR_RANGE; a rejected sample leaves the whole state unchanged except the flags
 * (REJECTED set) and the rejection counter (+1); getters return finite values (gravity a unit
 * vector, Euler angles in range, linear acceleration finite for moderate input and zero with
 * IMUQ_ERR_NOT_FINITE for non-finite input). */
#ifndef IMUQ_FUZZ_FILTER_F32_H
#define IMUQ_FUZZ_FILTER_F32_H

#include "fuzz_filter.h"

#include "imuq/conventions.h"
#include "imuq/convert_f32.h"
#include "imuq/quat_f32.h"
#include "imuq/vec3_f32.h"

#define FZF_F32_UNIT_TOL 1e-5

typedef struct fzf_f32_ops {
    fzf_layout_t layout;
    /* init from the defaults with fuzzed fields (reads input); writes the dt_max_s in use */
    imuq_status_t (*init_fuzzed)(void *f, uint8_t b, fz_cursor_t *c, float *dt_max_s);
    imuq_status_t (*init_default)(void *f, float *dt_max_s);
    imuq_status_t (*reset)(void *f);
    imuq_status_t (*update_imu)(void *f, imuq_vec3_f32_t gyr, imuq_vec3_f32_t acc, float dt);
    imuq_status_t (*update_marg)(void *f, imuq_vec3_f32_t gyr, imuq_vec3_f32_t acc,
                                 imuq_vec3_f32_t mag, float dt);
    imuq_quat_f32_t (*get_quat)(const void *f);
    imuq_status_t (*get_euler)(const void *f, imuq_euler_f32_t *out);
    imuq_vec3_f32_t (*get_gravity)(const void *f);
    imuq_vec3_f32_t (*get_bias)(const void *f);
    uint32_t (*get_flags)(const void *f);
    /* optional (NULL: the filter has none; no input is read for it) */
    imuq_status_t (*set_quaternion)(void *f, imuq_quat_f32_t q);
    imuq_status_t (*get_linear_accel)(const void *f, imuq_vec3_f32_t acc, float g,
                                      imuq_vec3_f32_t *sensor, imuq_vec3_f32_t *earth);
    uint8_t op[16]; /* fzf_action_t per op % 16 */
} fzf_f32_ops_t;

/* Wrappers of the API every float filter has, named imuq_<pfx>_<op>_f32, and the table
 * entries for them; the target defines <pfx>_init_from_cfg(void *, const config *) (init from
 * a config) first. config_fn(imuq_<pfx>_config_f32_t *, uint8_t b, fz_cursor_t *) fuzzes the
 * target's configuration fields. */
#define FZF_F32_FILTER(pfx, config_fn)                                                        \
    static imuq_status_t pfx##_fzf_init_fuzzed(void *f, uint8_t b, fz_cursor_t *c,          \
                                               float *dt_max_s)                               \
    {                                                                                          \
        imuq_##pfx##_config_f32_t cfg = imuq_##pfx##_default_config_f32;                       \
        config_fn(&cfg, b, c);                                                                 \
        *dt_max_s = cfg.dt_max_s;                                                              \
        return pfx##_init_from_cfg(f, &cfg);                                                   \
    }                                                                                          \
    static imuq_status_t pfx##_fzf_init_default(void *f, float *dt_max_s)                     \
    {                                                                                          \
        *dt_max_s = imuq_##pfx##_default_config_f32.dt_max_s;                                  \
        return pfx##_init_from_cfg(f, &imuq_##pfx##_default_config_f32);                       \
    }                                                                                          \
    static imuq_status_t pfx##_fzf_reset(void *f) { return imuq_##pfx##_reset_f32(f); }      \
    static imuq_status_t pfx##_fzf_update_imu(void *f, imuq_vec3_f32_t g, imuq_vec3_f32_t a,  \
                                              float dt)                                       \
    {                                                                                          \
        return imuq_##pfx##_update_imu_f32(f, g, a, dt);                                       \
    }                                                                                          \
    static imuq_status_t pfx##_fzf_update_marg(void *f, imuq_vec3_f32_t g, imuq_vec3_f32_t a, \
                                               imuq_vec3_f32_t m, float dt)                   \
    {                                                                                          \
        return imuq_##pfx##_update_marg_f32(f, g, a, m, dt);                                   \
    }                                                                                          \
    static imuq_quat_f32_t pfx##_fzf_get_quat(const void *f)                                   \
    {                                                                                          \
        return imuq_##pfx##_get_quat_f32(f);                                                   \
    }                                                                                          \
    static imuq_status_t pfx##_fzf_get_euler(const void *f, imuq_euler_f32_t *e)               \
    {                                                                                          \
        return imuq_##pfx##_get_euler_f32(f, e);                                               \
    }                                                                                          \
    static imuq_vec3_f32_t pfx##_fzf_get_gravity(const void *f)                                \
    {                                                                                          \
        return imuq_##pfx##_get_gravity_f32(f);                                                \
    }                                                                                          \
    static imuq_vec3_f32_t pfx##_fzf_get_bias(const void *f)                                   \
    {                                                                                          \
        return imuq_##pfx##_get_bias_f32(f);                                                   \
    }                                                                                          \
    static uint32_t pfx##_fzf_get_flags(const void *f) { return imuq_##pfx##_get_flags_f32(f); }

/* Designated initialisers for the entries FZF_F32_FILTER defined. */
#define FZF_F32_OPS(pfx, flag_rejected)                                                       \
    .layout = FZF_LAYOUT(imuq_##pfx##_f32_t, flag_rejected),                                  \
    .init_fuzzed = pfx##_fzf_init_fuzzed, .init_default = pfx##_fzf_init_default,             \
    .reset = pfx##_fzf_reset, .update_imu = pfx##_fzf_update_imu,                             \
    .update_marg = pfx##_fzf_update_marg, .get_quat = pfx##_fzf_get_quat,                     \
    .get_euler = pfx##_fzf_get_euler, .get_gravity = pfx##_fzf_get_gravity,                   \
    .get_bias = pfx##_fzf_get_bias, .get_flags = pfx##_fzf_get_flags

static inline imuq_vec3_f32_t fzf_f32_vec(fz_cursor_t *c)
{
    imuq_vec3_f32_t v;
    v.x = fz_float(c);
    v.y = fz_float(c);
    v.z = fz_float(c);
    return v;
}

static inline int fzf_f32_vec_finite(imuq_vec3_f32_t v)
{
    return fz_finite(v.x) && fz_finite(v.y) && fz_finite(v.z);
}

static inline double fzf_f32_quat_norm(imuq_quat_f32_t q)
{
    return sqrt((double)q.w * (double)q.w + (double)q.x * (double)q.x +
                (double)q.y * (double)q.y + (double)q.z * (double)q.z);
}

static inline void fzf_f32_check_q(const fzf_f32_ops_t *ops, const void *f, const char *after)
{
    const imuq_quat_f32_t q = ops->get_quat(f);
    FZ_CHECK(fz_finite(q.w) && fz_finite(q.x) && fz_finite(q.y) && fz_finite(q.z) &&
                 fabs(fzf_f32_quat_norm(q) - 1.0) <= FZF_F32_UNIT_TOL,
             "after %s: q = (%a %a %a %a), |q| - 1 = %g", after, (double)q.w, (double)q.x,
             (double)q.y, (double)q.z, fzf_f32_quat_norm(q) - 1.0);
}

static inline void fzf_f32_check_linear_accel(const fzf_f32_ops_t *ops, const void *f,
                                              fz_cursor_t *c)
{
    const imuq_vec3_f32_t acc = fzf_f32_vec(c);
    const float gn = fz_float(c);
    imuq_vec3_f32_t ls;
    imuq_vec3_f32_t le;
    const imuq_status_t s = ops->get_linear_accel(f, acc, gn, &ls, &le);
    if (fzf_f32_vec_finite(acc) && fz_finite(gn)) {
        FZ_CHECK(s == IMUQ_OK, "linear_accel status %d for finite input", (int)s);
        if (fz_small(acc.x, 1e30f) && fz_small(acc.y, 1e30f) && fz_small(acc.z, 1e30f) &&
            fz_small(gn, 1e30f)) {
            FZ_CHECK(fzf_f32_vec_finite(ls) && fzf_f32_vec_finite(le), "linear_accel not finite");
        }
    } else {
        FZ_CHECK(s == IMUQ_ERR_NOT_FINITE && fzf_f32_vec_finite(ls) && fzf_f32_vec_finite(le) &&
                     sqrt((double)ls.x * (double)ls.x + (double)le.x * (double)le.x) <= 0.0,
                 "linear_accel of non-finite input: %d", (int)s);
    }
    FZ_CHECK(ops->get_linear_accel(f, acc, gn, NULL, NULL) <= IMUQ_OK,
             "linear_accel NULL outputs");
}

static inline void fzf_f32_check_getters(const fzf_f32_ops_t *ops, const void *f,
                                         fz_cursor_t *c)
{
    imuq_euler_f32_t e;
    const imuq_vec3_f32_t g = ops->get_gravity(f);
    const imuq_vec3_f32_t b = ops->get_bias(f);
    const imuq_status_t s = ops->get_euler(f, &e);
    FZ_CHECK(s == IMUQ_OK || s == IMUQ_INFO_GIMBAL_LOCK, "get_euler %d", (int)s);
    FZ_CHECK(fz_small(e.roll, 3.1416f) && fz_small(e.pitch, 1.5709f) && fz_small(e.yaw, 3.1416f),
             "euler (%a %a %a)", (double)e.roll, (double)e.pitch, (double)e.yaw);
    FZ_CHECK(fzf_f32_vec_finite(g) &&
                 fabs(sqrt((double)g.x * (double)g.x + (double)g.y * (double)g.y +
                           (double)g.z * (double)g.z) - 1.0) <= 1e-5,
             "gravity (%a %a %a)", (double)g.x, (double)g.y, (double)g.z);
    FZ_CHECK(fzf_f32_vec_finite(b), "bias (%a %a %a)", (double)b.x, (double)b.y, (double)b.z);
    if (ops->get_linear_accel != NULL) {
        fzf_f32_check_linear_accel(ops, f, c);
    }
}

static inline void fzf_f32_update(const fzf_f32_ops_t *ops, const fzf_slots_t *st,
                                  fz_cursor_t *c, int marg, float dt_max)
{
    const imuq_vec3_f32_t gyr = fzf_f32_vec(c);
    const imuq_vec3_f32_t acc = fzf_f32_vec(c);
    const imuq_vec3_f32_t mag = marg ? fzf_f32_vec(c) : acc;
    const float dt = fz_float(c);
    memcpy(st->before, st->f, ops->layout.size);
    const imuq_status_t s = marg ? ops->update_marg(st->f, gyr, acc, mag, dt)
                                 : ops->update_imu(st->f, gyr, acc, dt);
    const int finite_in = fzf_f32_vec_finite(gyr) && fzf_f32_vec_finite(acc) &&
                          fzf_f32_vec_finite(mag) && fz_finite(dt);
    const char *what = marg ? "update_marg" : "update_imu";
    FZ_CHECK(s == IMUQ_OK || s == IMUQ_ERR_NOT_FINITE || s == IMUQ_ERR_RANGE,
             "update status %d", (int)s);
    /* When a sample is both non-finite and out of the dt range the header does not say which
     * error wins, so either is accepted then; NaN dt is named as IMUQ_ERR_NOT_FINITE. */
    if (isnan(dt) || (!finite_in && dt > 0.0f && dt <= dt_max)) {
        FZ_CHECK(s == IMUQ_ERR_NOT_FINITE,
                 "non-finite sample gave status %d: gyr (%a %a %a) acc (%a %a %a) mag (%a %a %a)"
                 " dt %a", (int)s, (double)gyr.x, (double)gyr.y, (double)gyr.z, (double)acc.x,
                 (double)acc.y, (double)acc.z, (double)mag.x, (double)mag.y, (double)mag.z,
                 (double)dt);
    } else if (!(dt > 0.0f) || dt > dt_max) {
        FZ_CHECK(s == IMUQ_ERR_RANGE || (!finite_in && s == IMUQ_ERR_NOT_FINITE),
                 "dt %a gave status %d", (double)dt, (int)s);
    }
    if (s != IMUQ_OK) {
        fzf_check_rejected(&ops->layout, st, ops->get_flags(st->f), s, what);
    }
    fzf_f32_check_q(ops, st->f, what);
}

static inline void fzf_f32_set_quaternion(const fzf_f32_ops_t *ops, void *f, fz_cursor_t *c)
{
    imuq_quat_f32_t q;
    FZ_CHECK(ops->set_quaternion != NULL, "op table selects set_quaternion, which is NULL");
    q.w = fz_float(c);
    q.x = fz_float(c);
    q.y = fz_float(c);
    q.z = fz_float(c);
    const imuq_status_t s = ops->set_quaternion(f, q);
    FZ_CHECK(s == IMUQ_OK || s == IMUQ_ERR_NOT_FINITE || s == IMUQ_ERR_DEGENERATE,
             "set_quaternion %d", (int)s);
    fzf_f32_check_q(ops, f, "set_quaternion");
}

/* Runs one input. three_states: room for three state structs (e.g. imuq_madgwick_f32_t[3]). */
static inline int fzf_f32_run(const fzf_f32_ops_t *ops, void *three_states, const uint8_t *data,
                              size_t size)
{
    const fzf_slots_t st = fzf_slots(three_states, ops->layout.size);
    fz_cursor_t c = fz_init(data, size);
    const imuq_vec3_f32_t z = {0.0f, 0.0f, 0.0f};
    const uint8_t b = fz_u8(&c);
    float dt_max = 0.0f;

    memset(st.f, 0, ops->layout.size);
    FZ_CHECK(ops->update_imu(st.f, z, z, 0.01f) == IMUQ_ERR_NOT_INIT, "update before init");
    FZ_CHECK(ops->update_imu(NULL, z, z, 0.01f) == IMUQ_ERR_NULL, "NULL self");
    const imuq_status_t s = ops->init_fuzzed(st.f, b, &c, &dt_max);
    if (s != IMUQ_OK) {
        FZ_CHECK(s == IMUQ_ERR_CONFIG, "init status %d", (int)s);
        FZ_CHECK(ops->update_imu(st.f, z, z, 0.01f) == IMUQ_ERR_NOT_INIT,
                 "update after failed init");
        FZ_CHECK(ops->init_default(st.f, &dt_max) == IMUQ_OK, "init with the defaults");
    }
    fzf_f32_check_q(ops, st.f, "init");
    while (fz_more(&c)) {
        const uint8_t op = fz_u8(&c);
        switch ((fzf_action_t)ops->op[op % 16U]) {
        case FZF_RESET:
            FZ_CHECK(ops->reset(st.f) == IMUQ_OK, "reset");
            fzf_f32_check_q(ops, st.f, "reset");
            break;
        case FZF_SET_QUAT:
            fzf_f32_set_quaternion(ops, st.f, &c);
            break;
        case FZF_GETTERS:
            fzf_f32_check_getters(ops, st.f, &c);
            break;
        case FZF_UPDATE:
            fzf_f32_update(ops, &st, &c, (op & 0x10U) != 0U, dt_max);
            break;
        default:
            FZ_CHECK(0, "op table entry %u is not a float action", (unsigned)ops->op[op % 16U]);
            break;
        }
    }
    return 0;
}

#endif /* IMUQ_FUZZ_FILTER_F32_H */
