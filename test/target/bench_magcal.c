/* Magnetometer-calibrator cost image for QEMU (make bench-magcal; test support, not library).
 *
 * Warm-up: 600 samples of a distorted field (hard iron (20, -35, 10) uT, soft-iron scales
 * 1.15, 0.90, 1.05, 50 uT field, directions from a fixed-seed generator over the sphere),
 * each followed by one solver step, then steps until a solution is accepted and the solver is
 * idle. Then, between imuq_bench_begin() and imuq_bench_end() (test/target/count_insns.sh):
 *   case add       IMUQ_BENCH_K sample steps (imuq_magcal_add_f32), count / K per sample;
 *   case step_N    every call of one complete solve after one new sample, one window per call
 *                  (accumulate, solve attempts, evaluate), so the sum is the full solve and the
 *                  largest window the longest call.
 * The image prints the parameter count of that solve and sizeof(imuq_magcal_f32_t). */
#include <stdint.h>
#include <stdio.h>

#include "imuq/magcal.h"
#include "target_io.h"

#ifndef IMUQ_BENCH_K
#define IMUQ_BENCH_K 16
#endif

int main(void);

volatile uint32_t imuq_bench_mark;

__attribute__((noinline, noclone, used)) void imuq_bench_begin(void);
__attribute__((noinline, noclone, used)) void imuq_bench_end(void);
void imuq_bench_begin(void)
{
    __asm volatile("" ::: "memory");
    imuq_bench_mark = 1U;
}
void imuq_bench_end(void)
{
    __asm volatile("" ::: "memory");
    imuq_bench_mark = 2U;
}

static uint32_t g_seed = 12345U;
static float urand(void) /* [-1, 1) */
{
    g_seed = g_seed * 1664525U + 1013904223U;
    return (float)(int32_t)(g_seed >> 8) * (1.0f / 8388608.0f) - 1.0f;
}

static imuq_vec3_f32_t sample(void)
{
    imuq_vec3_f32_t d;
    float n;
    do {
        d.x = urand();
        d.y = urand();
        d.z = urand();
        n = imuq_vec3_norm_f32(d);
    } while (n > 1.0f || n < 0.1f);
    d = imuq_vec3_scale_f32(d, 50.0f / n);
    d.x = 1.15f * d.x + 20.0f;
    d.y = 0.90f * d.y - 35.0f;
    d.z = 1.05f * d.z + 10.0f;
    return d;
}

static imuq_magcal_f32_t g_cal;

int main(void)
{
    char line[96];
    unsigned i;
    unsigned k;
    imuq_magcal_info_t info;
    imuq_vec3_f32_t buf[IMUQ_BENCH_K];
    uint32_t solves;
    (void)imuq_magcal_init_f32(&g_cal, &imuq_magcal_default_config_f32);
    for (i = 0u; i < 600u; i++) {
        (void)imuq_magcal_add_f32(&g_cal, sample());
        (void)imuq_magcal_step_f32(&g_cal);
    }
    for (i = 0u; i < 400u; i++) {
        (void)imuq_magcal_step_f32(&g_cal);
    }
    (void)imuq_magcal_get_info_f32(&g_cal, &info);
    (void)snprintf(line, sizeof line, "bench magcal sizeof %u bins %u params %u\n",
                   (unsigned)sizeof(imuq_magcal_f32_t), (unsigned)IMUQ_MAGCAL_BINS, (unsigned)info.params);
    imuq_target_puts(line);
    imuq_target_puts("case empty -\n");
    imuq_bench_begin();
    imuq_bench_end();
    for (k = 0u; k < IMUQ_BENCH_K; k++) {
        buf[k] = sample();
    }
    imuq_target_puts("case add -\n");
    imuq_bench_begin();
    for (k = 0u; k < IMUQ_BENCH_K; k++) {
        (void)imuq_magcal_add_f32(&g_cal, buf[k]);
    }
    imuq_bench_end();
    /* one complete solve: the new samples changed bins, so the next step starts one */
    solves = info.solves;
    (void)imuq_magcal_get_info_f32(&g_cal, &info);
    solves = info.solves;
    for (k = 0u; k < 64u; k++) {
        (void)snprintf(line, sizeof line, "case step_%u -\n", k);
        imuq_target_puts(line);
        imuq_bench_begin();
        (void)imuq_magcal_step_f32(&g_cal);
        imuq_bench_end();
        (void)imuq_magcal_get_info_f32(&g_cal, &info);
        if (info.solves != solves) {
            break;
        }
    }
    (void)snprintf(line, sizeof line, "bench magcal solve calls %u params %u try %u\n", k + 1u,
                   (unsigned)info.params, (unsigned)g_cal.try_params);
    imuq_target_puts(line);
    imuq_target_puts("bench done\n");
    imuq_target_flush();
    imuq_target_exit(0);
}
