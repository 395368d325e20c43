/* host_sim: filter adapters for imuq's robust filter, float32 ("robust") and fixed point
 * ("robust-fixed"). beta/zeta do not apply and are ignored; six_d selects the IMU update. The
 * fixed adapter returns its Q1.30 estimate converted to float (not renormalised). */
#include <stdio.h>
#include <stdlib.h>

#include "sim/filter_adapter.h"
#include "imuq/fixed_conv.h"
#include "imuq/robust_f32.h"
#include "imuq/robust_q30.h"

static int check_options(const imuq_filter_options_t *opt, char *err, size_t err_len)
{
    if (opt == NULL) {
        (void)snprintf(err, err_len, "no options");
        return -1;
    }
    if (opt->earth != IMUQ_EARTH_ENU && opt->earth != IMUQ_EARTH_NED &&
        opt->earth != IMUQ_EARTH_NWU) {
        (void)snprintf(err, err_len, "unknown earth frame %d", (int)opt->earth);
        return -1;
    }
    return 0;
}

static imuq_vec3_f32_t v3(const float *p)
{
    imuq_vec3_f32_t v;
    v.x = p[0];
    v.y = p[1];
    v.z = p[2];
    return v;
}

static void destroy(void *state)
{
    free(state);
}

/* ---- float ------------------------------------------------------------------------------- */
typedef struct {
    imuq_robust_f32_t f;
    imuq_robust_params_f32_t par; /* the filter keeps a pointer to these */
    bool six_d;
} robust_f32_adapter_t;

static void *create_f32(const imuq_filter_options_t *opt, char *err, size_t err_len)
{
    imuq_robust_config_f32_t cfg = imuq_robust_default_config_f32;
    robust_f32_adapter_t *a;
    imuq_status_t st;
    if (check_options(opt, err, err_len) != 0) {
        return NULL;
    }
    cfg.earth = opt->earth;
    a = malloc(sizeof *a);
    if (a == NULL) {
        (void)snprintf(err, err_len, "out of memory");
        return NULL;
    }
    st = imuq_robust_params_init_f32(&a->par, &cfg);
    if (st == IMUQ_OK) {
        st = imuq_robust_init_f32(&a->f, &a->par);
    }
    if (st != IMUQ_OK) {
        (void)snprintf(err, err_len, "robust: invalid configuration (%s)", imuq_status_str(st));
        free(a);
        return NULL;
    }
    a->six_d = opt->six_d;
    return a;
}

static int update_f32(void *state, const imuq_filter_sample_t *s, float dt_s)
{
    robust_f32_adapter_t *a = state;
    if (a->six_d || !s->has_mag) {
        return (int)imuq_robust_update_imu_f32(&a->f, v3(s->gyr), v3(s->acc), dt_s);
    }
    return (int)imuq_robust_update_marg_f32(&a->f, v3(s->gyr), v3(s->acc), v3(s->mag), dt_s);
}

static imuq_quat_f32_t quat_f32(const void *state)
{
    const robust_f32_adapter_t *a = state;
    return imuq_robust_get_quat_f32(&a->f);
}

static uint32_t flags_f32(const void *state)
{
    const robust_f32_adapter_t *a = state;
    return imuq_robust_get_flags_f32(&a->f);
}

static imuq_vec3_f32_t bias_f32(const void *state)
{
    const robust_f32_adapter_t *a = state;
    return imuq_robust_get_bias_f32(&a->f);
}

const imuq_filter_adapter_t imuq_adapter_robust = {
    "robust", "imuq robust filter, float32 (rest bias, inertial-frame tilt, robust heading)",
    create_f32, destroy, update_f32, quat_f32, flags_f32, bias_f32};

/* ---- fixed point: physical units converted to the filter's formats (gyro Q6.25 rad/s, acc
 * and mag Q15.16, dt UQ0.32 s), output converted back to float ---------------------------- */
typedef struct {
    imuq_robust_q30_t f;
    imuq_robust_params_q30_t par; /* the filter keeps a pointer to these */
    bool six_d;
} robust_q30_adapter_t;

static void *create_q30(const imuq_filter_options_t *opt, char *err, size_t err_len)
{
    imuq_robust_config_q30_t cfg = imuq_robust_default_config_q30;
    robust_q30_adapter_t *a;
    imuq_status_t st;
    if (check_options(opt, err, err_len) != 0) {
        return NULL;
    }
    cfg.earth = opt->earth;
    a = malloc(sizeof *a);
    if (a == NULL) {
        (void)snprintf(err, err_len, "out of memory");
        return NULL;
    }
    st = imuq_robust_params_init_q30(&a->par, &cfg);
    if (st == IMUQ_OK) {
        st = imuq_robust_init_q30(&a->f, &a->par);
    }
    if (st != IMUQ_OK) {
        (void)snprintf(err, err_len, "robust-fixed: invalid configuration (%s)",
                       imuq_status_str(st));
        free(a);
        return NULL;
    }
    a->six_d = opt->six_d;
    return a;
}

static int update_q30(void *state, const imuq_filter_sample_t *s, float dt_s)
{
    robust_q30_adapter_t *a = state;
    const imuq_vec3_q25_t g = imuq_vec3_q25_from_f32(v3(s->gyr));
    const imuq_vec3_q16_t acc = imuq_vec3_q16_from_f32(v3(s->acc));
    const imuq_dt_q32_t dt = imuq_dt_q32_from_f32(dt_s);
    if (a->six_d || !s->has_mag) {
        return (int)imuq_robust_update_imu_q30(&a->f, g, acc, dt);
    }
    return (int)imuq_robust_update_marg_q30(&a->f, g, acc, imuq_vec3_q16_from_f32(v3(s->mag)), dt);
}

static imuq_quat_f32_t quat_q30(const void *state)
{
    const robust_q30_adapter_t *a = state;
    return imuq_quat_q30_to_f32(imuq_robust_get_quat_q30(&a->f));
}

static uint32_t flags_q30(const void *state)
{
    const robust_q30_adapter_t *a = state;
    return imuq_robust_get_flags_q30(&a->f);
}

static imuq_vec3_f32_t bias_q30(const void *state)
{
    const robust_q30_adapter_t *a = state;
    return imuq_filter_bias_q25_to_f32(imuq_robust_get_bias_q30(&a->f));
}

const imuq_filter_adapter_t imuq_adapter_robust_fixed = {
    "robust-fixed", "imuq robust filter, integer-only fixed point (Q1.30 state)", create_q30,
    destroy, update_q30, quat_q30, flags_q30, bias_q30};
