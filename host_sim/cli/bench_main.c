/* imuq-bench: host ns per filter update (make bench). Benchmark, not a test.
 *
 * Data: a deterministic synthetic recording (slow multi-axis rotation, 286 Hz, a gravity and
 * an inclined magnetic field rotated into the sensor frame, plus small pseudo-random noise),
 * 100,000 samples, converted once to each filter's input format. Each figure is the median of
 * 9 repetitions of 100,000 updates (CLOCK_MONOTONIC). */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "imuq/fixed_conv.h"
#include "imuq/madgwick_f32.h"
#include "imuq/madgwick_q30.h"

#define N_SAMPLES 100000
#define N_REPS 9
#define DT_S (0.0035f)

typedef struct {
    imuq_vec3_f32_t g, a, m;
    imuq_vec3_q25_t gq;
    imuq_vec3_q16_t aq, mq;
} sample_t;

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static int cmp_d(const void *a, const void *b)
{
    const double x = *(const double *)a;
    const double y = *(const double *)b;
    return (x > y) - (x < y);
}

static unsigned long rng_state = 12345u;
static float noise(void)
{
    rng_state = rng_state * 1103515245u + 12345u;
    return ((float)((rng_state >> 8) & 0xFFFFu) / 65535.0f - 0.5f);
}

static void make_data(sample_t *s)
{
    imuq_quat_f32_t q = imuq_quat_identity_f32();
    const imuq_vec3_f32_t up = {0.0f, 0.0f, 9.81f};
    const imuq_vec3_f32_t field = {0.0f, 20.0f, -40.0f}; /* ENU-like, inclined */
    int k;
    for (k = 0; k < N_SAMPLES; ++k) {
        const float t = (float)k * DT_S;
        imuq_vec3_f32_t w;
        w.x = 0.8f * sinf(0.7f * t);
        w.y = 0.6f * sinf(0.45f * t + 1.0f);
        w.z = 0.5f * cosf(0.3f * t);
        (void)imuq_quat_integrate_f32(q, w, DT_S, &q);
        s[k].g.x = w.x + 0.01f * noise();
        s[k].g.y = w.y + 0.01f * noise();
        s[k].g.z = w.z + 0.01f * noise();
        s[k].a = imuq_quat_rotate_inv_f32(q, up);
        s[k].a.x += 0.05f * noise();
        s[k].a.y += 0.05f * noise();
        s[k].a.z += 0.05f * noise();
        s[k].m = imuq_quat_rotate_inv_f32(q, field);
        s[k].m.x += 0.5f * noise();
        s[k].gq = imuq_vec3_q25_from_f32(s[k].g);
        s[k].aq = imuq_vec3_q16_from_f32(s[k].a);
        s[k].mq = imuq_vec3_q16_from_f32(s[k].m);
    }
}

enum { F32_IMU, F32_MARG, Q30_IMU, Q30_MARG, N_KIND };
static const char *const k_names[N_KIND] = {"float32 IMU", "float32 MARG", "fixed Q1.30 IMU",
                                            "fixed Q1.30 MARG"};

static double run_once(int kind, const sample_t *s, double *sink)
{
    imuq_madgwick_f32_t f;
    imuq_madgwick_q30_t x;
    imuq_madgwick_config_f32_t cf = imuq_madgwick_default_config_f32;
    imuq_madgwick_config_q30_t cx = imuq_madgwick_default_config_q30;
    const imuq_dt_q32_t dtq = imuq_dt_q32_from_f32(DT_S);
    double t0;
    double t1;
    int k;
    cf.beta = 0.12f;
    cx.beta = imuq_rate_q25_from_f32(0.12f);
    (void)imuq_madgwick_init_f32(&f, &cf);
    (void)imuq_madgwick_init_q30(&x, &cx);
    t0 = now_ns();
    switch (kind) {
    case F32_IMU:
        for (k = 0; k < N_SAMPLES; ++k) {
            (void)imuq_madgwick_update_imu_f32(&f, s[k].g, s[k].a, DT_S);
        }
        break;
    case F32_MARG:
        for (k = 0; k < N_SAMPLES; ++k) {
            (void)imuq_madgwick_update_marg_f32(&f, s[k].g, s[k].a, s[k].m, DT_S);
        }
        break;
    case Q30_IMU:
        for (k = 0; k < N_SAMPLES; ++k) {
            (void)imuq_madgwick_update_imu_q30(&x, s[k].gq, s[k].aq, dtq);
        }
        break;
    default:
        for (k = 0; k < N_SAMPLES; ++k) {
            (void)imuq_madgwick_update_marg_q30(&x, s[k].gq, s[k].aq, s[k].mq, dtq);
        }
        break;
    }
    t1 = now_ns();
    *sink += (double)f.q[0] + (double)x.q[0];
    return (t1 - t0) / N_SAMPLES;
}

int main(void)
{
    sample_t *s = malloc(sizeof(sample_t) * N_SAMPLES);
    double sink = 0.0;
    int kind;
    int r;
    if (s == NULL) {
        return 1;
    }
    make_data(s);
    printf("imuq-bench: host ns per update, median of %d x %d updates (synthetic 286 Hz data)\n\n",
           N_REPS, N_SAMPLES);
    printf("| filter | ns/update (median) | min | max |\n|---|---|---|---|\n");
    for (kind = 0; kind < N_KIND; ++kind) {
        double t[N_REPS];
        for (r = 0; r < N_REPS; ++r) {
            t[r] = run_once(kind, s, &sink);
        }
        qsort(t, N_REPS, sizeof t[0], cmp_d);
        printf("| %s | %.1f | %.1f | %.1f |\n", k_names[kind], t[N_REPS / 2], t[0], t[N_REPS - 1]);
    }
    (void)fprintf(stderr, "(checksum %g)\n", sink);
    free(s);
    return 0;
}
