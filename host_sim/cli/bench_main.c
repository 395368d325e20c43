/* imuq-bench: host ns per filter update (make bench). Benchmark, not a test.
 *
 * Data: a deterministic synthetic recording (slow multi-axis rotation, 286 Hz, a gravity and
 * an inclined magnetic field rotated into the sensor frame, plus small pseudo-random noise),
 * 100,000 samples, converted once to each filter's input format. Each figure is the median of
 * 9 repetitions of 100,000 updates (CLOCK_MONOTONIC), the kinds interleaved per repetition.
 * "baseline" is a plain loop in this file (not imuq code) over the same samples: one
 * quaternion product with the gyro increment and one 1/sqrtf normalisation per sample, a
 * dependent chain like a filter's. Each filter is also reported as a ratio to it, which
 * changes little from machine to machine, so a regression shows without a peer in the tree
 * (issue 20 measured Fusion's default build at 26.9 / 37.9 ns, IMU / MARG, on this machine
 * type: ratios to this baseline are in docs/performance.md). */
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

enum { BASELINE, F32_IMU, F32_MARG, Q30_IMU, Q30_MARG, N_KIND };
static const char *const k_names[N_KIND] = {"baseline loop (quaternion product + 1/sqrtf)",
                                            "float32 IMU", "float32 MARG", "fixed Q1.30 IMU",
                                            "fixed Q1.30 MARG"};

/* The baseline: q <- normalise(q (x) (1, w dt / 2)) per sample, noinline so that it is a call
 * like an update. */
static __attribute__((noinline)) void baseline_step(float q[4], imuq_vec3_f32_t w, float dt)
{
    const float h = 0.5f * dt;
    const float p1 = w.x * h;
    const float p2 = w.y * h;
    const float p3 = w.z * h;
    const float n0 = q[0] - q[1] * p1 - q[2] * p2 - q[3] * p3;
    const float n1 = q[1] + q[0] * p1 + q[2] * p3 - q[3] * p2;
    const float n2 = q[2] + q[0] * p2 - q[1] * p3 + q[3] * p1;
    const float n3 = q[3] + q[0] * p3 + q[1] * p2 - q[2] * p1;
    const float r = 1.0f / sqrtf(n0 * n0 + n1 * n1 + n2 * n2 + n3 * n3);
    q[0] = n0 * r;
    q[1] = n1 * r;
    q[2] = n2 * r;
    q[3] = n3 * r;
}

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
    cx.beta_rad_s_q25 = imuq_rate_q25_from_f32(0.12f);
    (void)imuq_madgwick_init_f32(&f, &cf);
    (void)imuq_madgwick_init_q30(&x, &cx);
    float bq[4] = {1.0f, 0.0f, 0.0f, 0.0f};
    t0 = now_ns();
    switch (kind) {
    case BASELINE:
        for (k = 0; k < N_SAMPLES; ++k) {
            baseline_step(bq, s[k].g, DT_S);
        }
        break;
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
    *sink += (double)f.q[0] + (double)x.q[0] + (double)bq[0];
    return (t1 - t0) / N_SAMPLES;
}

int main(void)
{
    sample_t *s = malloc(sizeof(sample_t) * N_SAMPLES);
    double sink = 0.0;
    if (s == NULL) {
        return 1;
    }
    make_data(s);
    printf("imuq-bench: host ns per update, median of %d x %d updates (synthetic 286 Hz data)\n\n",
           N_REPS, N_SAMPLES);
    printf("| filter | ns/update (median) | min | max | ratio to baseline |\n"
           "|---|---|---|---|---|\n");
    {
        double t[N_KIND][N_REPS];
        double base;
        int kind;
        int r;
        for (r = 0; r < N_REPS; ++r) {
            for (kind = 0; kind < N_KIND; ++kind) {
                t[kind][r] = run_once(kind, s, &sink);
            }
        }
        for (kind = 0; kind < N_KIND; ++kind) {
            qsort(t[kind], N_REPS, sizeof t[kind][0], cmp_d);
        }
        base = t[BASELINE][N_REPS / 2];
        for (kind = 0; kind < N_KIND; ++kind) {
            printf("| %s | %.1f | %.1f | %.1f | %.2f |\n", k_names[kind], t[kind][N_REPS / 2],
                   t[kind][0], t[kind][N_REPS - 1], t[kind][N_REPS / 2] / base);
        }
    }
    (void)fprintf(stderr, "(checksum %g)\n", sink);
    free(s);
    return 0;
}
