/* host_sim: one interface over every imuq orientation filter, so that imuq-replay,
 * imuq-sim and imuq-bench select a filter by name. Host code only (may allocate). */
#ifndef IMUQ_HOST_FILTER_ADAPTER_H
#define IMUQ_HOST_FILTER_ADAPTER_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "imuq/conventions.h"
#include "imuq/fixed_conv.h"
#include "imuq/quat_f32.h"
#include "imuq/vec3_f32.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Options common to all filters; a filter ignores what does not apply to it. */
typedef struct imuq_filter_options {
    float beta;               /* Madgwick gain (rad/s); < 0: the filter's default */
    float zeta;               /* Madgwick bias gain (rad/s^2); < 0: the filter's default */
    bool six_d;               /* true: ignore the magnetometer (IMU / 6D mode) */
    imuq_earth_frame_t earth; /* output frame */
    float rate_hz;            /* nominal sample rate, Hz (> 0), used for fixed-rate configs */
} imuq_filter_options_t;

/* One sample in physical units: gyro rad/s, acc m/s^2, mag uT (has_mag false: no mag). */
typedef struct imuq_filter_sample {
    float gyr[3];
    float acc[3];
    float mag[3];
    bool has_mag;
} imuq_filter_sample_t;

typedef struct imuq_filter_adapter {
    const char *name;        /* "madgwick", "madgwick-fixed", "robust", "robust-fixed" */
    const char *description; /* one line for --help */
    /* Returns a new filter state, or NULL with a message in err. */
    void *(*create)(const imuq_filter_options_t *opt, char *err, size_t err_len);
    void (*destroy)(void *state);
    /* One sample; dt_s > 0. Returns the imuq_status_t of the update (as int). */
    int (*update)(void *state, const imuq_filter_sample_t *s, float dt_s);
    /* Current estimate, sensor -> earth in opt->earth, unit quaternion. */
    imuq_quat_f32_t (*quat)(const void *state);
    /* The filter's flags word (filter-specific bits). */
    uint32_t (*flags)(const void *state);
    /* The filter's gyro bias estimate, rad/s, sensor frame. */
    imuq_vec3_f32_t (*bias)(const void *state);
} imuq_filter_adapter_t;

/* A fixed-point filter's Q6.25 rad/s bias as float rad/s (the adapters' bias callbacks). */
static inline imuq_vec3_f32_t imuq_filter_bias_q25_to_f32(imuq_vec3_q25_t b)
{
    imuq_vec3_f32_t v;
    v.x = imuq_rate_q25_to_f32(b.x);
    v.y = imuq_rate_q25_to_f32(b.y);
    v.z = imuq_rate_q25_to_f32(b.z);
    return v;
}

/* The adapter called name, or NULL. */
const imuq_filter_adapter_t *imuq_filter_find(const char *name);
/* All adapters, NULL-terminated. */
const imuq_filter_adapter_t *const *imuq_filter_list(void);
/* Defaults: beta/zeta -1 (filter default), 9D, ENU, 100 Hz. */
imuq_filter_options_t imuq_filter_default_options(void);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_HOST_FILTER_ADAPTER_H */
