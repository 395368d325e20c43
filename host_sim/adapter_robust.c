/* host_sim: filter adapters for imuq's robust filter, float32 ("robust") and fixed point
 * ("robust-fixed"). beta/zeta do not apply and are ignored; six_d selects the IMU update. */
#include <stdio.h>
#include <stdlib.h>

#include "filter_adapter.h"
#include "imuq/robust_f32.h"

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
    st = imuq_robust_init_f32(&a->f, &cfg);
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

const imuq_filter_adapter_t imuq_adapter_robust = {
    "robust", "imuq robust filter, float32 (rest bias, inertial-frame tilt, robust heading)",
    create_f32, destroy, update_f32, quat_f32, flags_f32};

/* ---- fixed point (not built yet) --------------------------------------------------------- */
static void *create_unavailable(const imuq_filter_options_t *opt, char *err, size_t err_len)
{
    (void)opt;
    (void)snprintf(err, err_len, "robust-fixed: this filter is not built yet");
    return NULL;
}

const imuq_filter_adapter_t imuq_adapter_robust_fixed = {
    "robust-fixed", "(not built yet)", create_unavailable, NULL, NULL, NULL, NULL};
