/* Filter-update benchmark image for QEMU (make bench-target; test support, not library).
 *
 * For each filter that exists in this build (IMUQ_BENCH_HAVE_* from mk/target.mk), float
 * and fixed, IMU and MARG: init with the default config, WARMUP (2,500) updates on a synthetic
 * rotating-body signal (100 Hz, 0.6 rad/s about a tilted axis, gravity and an ENU magnetic
 * field with small deterministic noise), then IMUQ_BENCH_K updates between the marker
 * functions imuq_bench_begin() and imuq_bench_end(). test/target/count_insns.sh counts the
 * instructions QEMU executed between the markers (-singlestep -d exec,nochain); an empty
 * begin/end pair first gives the marker overhead. The image also prints, per case, the
 * stack an update used (stack painting below the current sp) and the state's sizeof.
 *
 * Tracing every instruction of the warm-up would take minutes on the M0, so the image saves
 * each case's state after the warm-up (filter state, sample ring, noise generator) to a host
 * file over semihosting, "<case>.state" in QEMU's working directory; count_insns.sh runs it
 * once untraced (warm-up, save) and once traced, where each case restores its state bit for
 * bit instead of warming up. Same binary, same state: the counts are those of a run with
 * the warm-up in place. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>

#include "imuq/quat_f32.h"
#include "imuq/vec3_f32.h"
#include "target_io.h"

#if IMUQ_BENCH_HAVE_MADGWICK_F32
#include "imuq/madgwick_f32.h"
#endif
#if IMUQ_BENCH_HAVE_MADGWICK_Q30
#include "imuq/madgwick_q30.h"
#endif
#if IMUQ_BENCH_HAVE_ROBUST_F32
#include "imuq/robust_f32.h"
#endif
#if IMUQ_BENCH_HAVE_ROBUST_Q30
#include "imuq/robust_q30.h"
#endif

#ifndef IMUQ_BENCH_K
#define IMUQ_BENCH_K 16
#endif
/* Samples before the counted window: past every filter's start-up, so that the counts are of
 * the steady state. The robust filter's motion bias updates start once its tilt low-pass has
 * settled (init_s + 2 tau_acc = 7 s with the defaults) and its heading bias update once the
 * heading's growing memory has reached tau_heading (2 tau_heading = 20 s); 25 s at 100 Hz is
 * past both. (With 384 samples the window fell inside the start-up and left out the three
 * Kalman updates, about a quarter of the steady-state cost.) */
#define WARMUP 2500
#define DT_S 0.01f

int main(void);

volatile uint32_t imuq_bench_mark;

/* The markers: distinct bodies so that no pass merges them; never inlined. */
__attribute__((noinline, noclone, used)) void imuq_bench_begin(void);
__attribute__((noinline, noclone, used)) void imuq_bench_end(void);
void imuq_bench_begin(void)
{
    __asm volatile("" ::: "memory"); /* no store or load moves across a marker */
    imuq_bench_mark = 1U;
}
void imuq_bench_end(void)
{
    __asm volatile("" ::: "memory");
    imuq_bench_mark = 2U;
}

typedef struct {
    imuq_vec3_f32_t g;
    imuq_vec3_f32_t a;
    imuq_vec3_f32_t m;
} sample_t;

static uint32_t g_noise = 12345U;
static float noise(float amp)
{
    g_noise = g_noise * 1664525U + 1013904223U;
    return amp * ((float)(int32_t)(g_noise >> 8) * (1.0f / 8388608.0f) - 1.0f);
}

/* Sample n of the synthetic motion: constant body rate w, q(t) = q0 (x) exp(w t / 2). */
static sample_t make_sample(unsigned n)
{
    static const imuq_vec3_f32_t w = {0.3f, -0.2f, 0.5f}; /* rad/s, |w| ~ 0.62 */
    const imuq_vec3_f32_t up = {0.0f, 0.0f, 9.80665f};
    const imuq_vec3_f32_t field = {0.0f, 20.0f, -40.0f}; /* ENU, uT */
    const float t = (float)n * DT_S;
    const float wn = 0.6164414f;
    const float h = 0.5f * wn * t;
    const float s = sinf(h) / wn;
    imuq_quat_f32_t q;
    imuq_quat_f32_t qc;
    sample_t out;
    q.w = cosf(h);
    q.x = w.x * s;
    q.y = w.y * s;
    q.z = w.z * s;
    qc.w = q.w;
    qc.x = -q.x;
    qc.y = -q.y;
    qc.z = -q.z;
    /* sensor = q* (earth) q, with q sensor -> earth */
    out.a = imuq_quat_rotate_f32(qc, up);
    out.m = imuq_quat_rotate_f32(qc, field);
    out.g.x = w.x + noise(0.002f);
    out.g.y = w.y + noise(0.002f);
    out.g.z = w.z + noise(0.002f);
    out.a.x += noise(0.05f);
    out.a.y += noise(0.05f);
    out.a.z += noise(0.05f);
    out.m.x += noise(0.3f);
    out.m.y += noise(0.3f);
    out.m.z += noise(0.3f);
    return out;
}

static sample_t g_ring[IMUQ_BENCH_K];
static sample_t g_one; /* the sample of the stack measurement */

static void fill_ring(unsigned first)
{
    unsigned i;
    for (i = 0U; i < IMUQ_BENCH_K; ++i) {
        g_ring[i] = make_sample(first + i);
    }
}

/* ---- stack use of one call: paint below sp, call, find the deepest overwritten word ---- */
#define PAINT_WORDS 768U
#define PAINT 0xC5C5C5C5u

static uintptr_t g_paint_top;

#if defined(__arm__)
#define CURRENT_SP(v) __asm volatile("mov %0, sp" : "=r"(v))
#else
#define CURRENT_SP(v) __asm volatile("mv %0, sp" : "=r"(v))
#endif

/* Paints PAINT_WORDS words below this function's own sp (free memory: no interrupts run). */
__attribute__((noinline)) static void paint_stack(void)
{
    uintptr_t sp;
    volatile uint32_t *p;
    unsigned i;
    CURRENT_SP(sp);
    p = (volatile uint32_t *)(sp & ~(uintptr_t)3U) - 1;
    g_paint_top = (uintptr_t)p;
    for (i = 0U; i < PAINT_WORDS; ++i) {
        *(p - i) = PAINT;
    }
}

/* Bytes below sp_at_call that the call wrote (its frames, deepest point). */
static unsigned painted_depth(uintptr_t sp_at_call)
{
    const volatile uint32_t *lo = (const volatile uint32_t *)g_paint_top - (PAINT_WORDS - 1U);
    unsigned k = 0U;
    while (k < PAINT_WORDS && lo[k] == PAINT) {
        ++k;
    }
    return (unsigned)(sp_at_call - (uintptr_t)(lo + k));
}

static void report(const char *name, unsigned stack, unsigned state_size)
{
    char line[128];
    (void)snprintf(line, sizeof line, "bench %s stack %u sizeof %u\n", name, stack, state_size);
    imuq_target_puts(line);
}

typedef struct {
    const char *name;
    void *state;
    unsigned size;
    void (*init)(void);
    void (*step)(unsigned n); /* warm-up update n */
    void (*window)(void);     /* the measured updates, between the markers */
    void (*one)(void);        /* one update of g_one (stack measurement) */
    void (*prepare)(void);    /* after the ring is ready (fixed point: convert it) */
} bench_case_t;

#define BLOB_MAX 2048U
static unsigned char g_blob[BLOB_MAX];

static unsigned pack(const bench_case_t *c, int out)
{
    const unsigned n_ring = (unsigned)sizeof g_ring;
    const unsigned total = c->size + n_ring + (unsigned)sizeof g_noise;
    if (total > BLOB_MAX) {
        imuq_target_puts("bench: state too large for the blob\n");
        imuq_target_exit(3);
    }
    if (out) {
        __builtin_memcpy(g_blob, c->state, c->size);
        __builtin_memcpy(g_blob + c->size, g_ring, n_ring);
        __builtin_memcpy(g_blob + c->size + n_ring, &g_noise, sizeof g_noise);
    } else {
        __builtin_memcpy(c->state, g_blob, c->size);
        __builtin_memcpy(g_ring, g_blob + c->size, n_ring);
        __builtin_memcpy(&g_noise, g_blob + c->size + n_ring, sizeof g_noise);
    }
    return total;
}

static void run_case(const bench_case_t *c)
{
    char path[48];
    char line[80];
    uintptr_t sp;
    const unsigned total = pack(c, 1);
    int restored;
    (void)snprintf(path, sizeof path, "%s.state", c->name);
    restored = imuq_target_file_read(path, g_blob, total) == 0;
    if (restored) {
        (void)pack(c, 0);
    } else {
        unsigned n;
        c->init();
        for (n = 0U; n < WARMUP; ++n) {
            c->step(n);
        }
        fill_ring(WARMUP);
        (void)pack(c, 1);
        if (imuq_target_file_write(path, g_blob, total) != 0) {
            imuq_target_puts("bench: cannot save the warm-up state\n");
        }
    }
    if (c->prepare != NULL) {
        c->prepare();
    }
    (void)snprintf(line, sizeof line, "case %s %s\n", c->name, restored ? "restored" : "warmed-up");
    imuq_target_puts(line);
    c->window();
    g_one = make_sample(WARMUP + IMUQ_BENCH_K);
    paint_stack();
    CURRENT_SP(sp);
    c->one();
    report(c->name, painted_depth(sp), c->size);
}

static void empty_window(void)
{
    imuq_bench_begin();
    imuq_bench_end();
}

#define WINDOW(call)                                                                           \
    do {                                                                                       \
        unsigned i_;                                                                           \
        imuq_bench_begin();                                                                    \
        for (i_ = 0U; i_ < IMUQ_BENCH_K; ++i_) {                                               \
            (void)(call);                                                                      \
        }                                                                                      \
        imuq_bench_end();                                                                      \
    } while (0)

#if IMUQ_BENCH_HAVE_MADGWICK_F32
static imuq_madgwick_f32_t g_mf;
static void mf_init(void) { (void)imuq_madgwick_init_f32(&g_mf, &imuq_madgwick_default_config_f32); }
static void mf_step_imu(unsigned n)
{
    const sample_t s = make_sample(n);
    (void)imuq_madgwick_update_imu_f32(&g_mf, s.g, s.a, DT_S);
}
static void mf_step_marg(unsigned n)
{
    const sample_t s = make_sample(n);
    (void)imuq_madgwick_update_marg_f32(&g_mf, s.g, s.a, s.m, DT_S);
}
static void mf_window_imu(void) { WINDOW(imuq_madgwick_update_imu_f32(&g_mf, g_ring[i_].g, g_ring[i_].a, DT_S)); }
static void mf_window_marg(void)
{
    WINDOW(imuq_madgwick_update_marg_f32(&g_mf, g_ring[i_].g, g_ring[i_].a, g_ring[i_].m, DT_S));
}
static void mf_one_imu(void) { (void)imuq_madgwick_update_imu_f32(&g_mf, g_one.g, g_one.a, DT_S); }
static void mf_one_marg(void)
{
    (void)imuq_madgwick_update_marg_f32(&g_mf, g_one.g, g_one.a, g_one.m, DT_S);
}
#endif

#if IMUQ_BENCH_HAVE_MADGWICK_Q30 || IMUQ_BENCH_HAVE_ROBUST_Q30
typedef struct {
    imuq_vec3_q25_t g;
    imuq_vec3_q16_t a;
    imuq_vec3_q16_t m;
} sample_q_t;

static int32_t to_fixed(float v, float scale)
{
    return (int32_t)(v * scale + ((v < 0.0f) ? -0.5f : 0.5f));
}

static sample_q_t to_q(sample_t s)
{
    sample_q_t q;
    q.g.x = to_fixed(s.g.x, 33554432.0f); /* Q6.25 rad/s */
    q.g.y = to_fixed(s.g.y, 33554432.0f);
    q.g.z = to_fixed(s.g.z, 33554432.0f);
    q.a.x = to_fixed(s.a.x, 65536.0f); /* Q15.16 */
    q.a.y = to_fixed(s.a.y, 65536.0f);
    q.a.z = to_fixed(s.a.z, 65536.0f);
    q.m.x = to_fixed(s.m.x, 65536.0f);
    q.m.y = to_fixed(s.m.y, 65536.0f);
    q.m.z = to_fixed(s.m.z, 65536.0f);
    return q;
}

static sample_q_t g_ring_q[IMUQ_BENCH_K];
static sample_q_t g_one_q;
#define DT_Q32 42949673u /* 0.01 s in UQ0.32 */

static void ring_to_q(void)
{
    unsigned i;
    for (i = 0U; i < IMUQ_BENCH_K; ++i) {
        g_ring_q[i] = to_q(g_ring[i]);
    }
    g_one_q = to_q(make_sample(WARMUP + IMUQ_BENCH_K));
}
#endif

#if IMUQ_BENCH_HAVE_MADGWICK_Q30
static imuq_madgwick_q30_t g_mq;
static void mq_init(void) { (void)imuq_madgwick_init_q30(&g_mq, &imuq_madgwick_default_config_q30); }
static void mq_step_imu(unsigned n)
{
    const sample_q_t s = to_q(make_sample(n));
    (void)imuq_madgwick_update_imu_q30(&g_mq, s.g, s.a, DT_Q32);
}
static void mq_step_marg(unsigned n)
{
    const sample_q_t s = to_q(make_sample(n));
    (void)imuq_madgwick_update_marg_q30(&g_mq, s.g, s.a, s.m, DT_Q32);
}
static void mq_window_imu(void)
{
    WINDOW(imuq_madgwick_update_imu_q30(&g_mq, g_ring_q[i_].g, g_ring_q[i_].a, DT_Q32));
}
static void mq_window_marg(void)
{
    WINDOW(imuq_madgwick_update_marg_q30(&g_mq, g_ring_q[i_].g, g_ring_q[i_].a, g_ring_q[i_].m,
                                         DT_Q32));
}
static void mq_one_imu(void) { (void)imuq_madgwick_update_imu_q30(&g_mq, g_one_q.g, g_one_q.a, DT_Q32); }
static void mq_one_marg(void)
{
    (void)imuq_madgwick_update_marg_q30(&g_mq, g_one_q.g, g_one_q.a, g_one_q.m, DT_Q32);
}
#endif

#if IMUQ_BENCH_HAVE_ROBUST_F32
static imuq_robust_f32_t g_rf;
static void rf_init(void) { (void)imuq_robust_init_f32(&g_rf, &imuq_robust_default_params_f32); }
static void rf_step_imu(unsigned n)
{
    const sample_t s = make_sample(n);
    (void)imuq_robust_update_imu_f32(&g_rf, s.g, s.a, DT_S);
}
static void rf_step_marg(unsigned n)
{
    const sample_t s = make_sample(n);
    (void)imuq_robust_update_marg_f32(&g_rf, s.g, s.a, s.m, DT_S);
}
static void rf_window_imu(void) { WINDOW(imuq_robust_update_imu_f32(&g_rf, g_ring[i_].g, g_ring[i_].a, DT_S)); }
static void rf_window_marg(void)
{
    WINDOW(imuq_robust_update_marg_f32(&g_rf, g_ring[i_].g, g_ring[i_].a, g_ring[i_].m, DT_S));
}
static void rf_one_imu(void) { (void)imuq_robust_update_imu_f32(&g_rf, g_one.g, g_one.a, DT_S); }
static void rf_one_marg(void)
{
    (void)imuq_robust_update_marg_f32(&g_rf, g_one.g, g_one.a, g_one.m, DT_S);
}
#endif

#if IMUQ_BENCH_HAVE_ROBUST_Q30
static imuq_robust_q30_t g_rq;
static void rq_init(void) { (void)imuq_robust_init_q30(&g_rq, &imuq_robust_default_params_q30); }
static void rq_step_imu(unsigned n)
{
    const sample_q_t s = to_q(make_sample(n));
    (void)imuq_robust_update_imu_q30(&g_rq, s.g, s.a, DT_Q32);
}
static void rq_step_marg(unsigned n)
{
    const sample_q_t s = to_q(make_sample(n));
    (void)imuq_robust_update_marg_q30(&g_rq, s.g, s.a, s.m, DT_Q32);
}
static void rq_window_imu(void)
{
    WINDOW(imuq_robust_update_imu_q30(&g_rq, g_ring_q[i_].g, g_ring_q[i_].a, DT_Q32));
}
static void rq_window_marg(void)
{
    WINDOW(imuq_robust_update_marg_q30(&g_rq, g_ring_q[i_].g, g_ring_q[i_].a, g_ring_q[i_].m,
                                       DT_Q32));
}
static void rq_one_imu(void) { (void)imuq_robust_update_imu_q30(&g_rq, g_one_q.g, g_one_q.a, DT_Q32); }
static void rq_one_marg(void)
{
    (void)imuq_robust_update_marg_q30(&g_rq, g_one_q.g, g_one_q.a, g_one_q.m, DT_Q32);
}
#endif

/* Null updates: the same signatures as the filters' updates, returning at once. Their
 * windows measure the loop, the argument loads and the call and return, which the report
 * subtracts to give the instructions of the update call alone (as the issue-20 peers were
 * measured). */
typedef struct {
    uint32_t word;
} null_state_t;
static null_state_t g_null;
__attribute__((noinline, noclone)) static int null_update_imu_f32(null_state_t *s, imuq_vec3_f32_t g,
                                                                 imuq_vec3_f32_t a, float dt)
{
    __asm volatile("" : : "r"(s), "r"(&g), "r"(&a), "r"(&dt) : "memory");
    return 0;
}
__attribute__((noinline, noclone)) static int null_update_marg_f32(null_state_t *s,
                                                                  imuq_vec3_f32_t g,
                                                                  imuq_vec3_f32_t a,
                                                                  imuq_vec3_f32_t m, float dt)
{
    __asm volatile("" : : "r"(s), "r"(&g), "r"(&a), "r"(&m), "r"(&dt) : "memory");
    return 0;
}
static void null_init(void) { g_null.word = 0U; }
static void null_step(unsigned n) { (void)n; }
static void null_window_imu_f32(void) { WINDOW(null_update_imu_f32(&g_null, g_ring[i_].g, g_ring[i_].a, DT_S)); }
static void null_window_marg_f32(void)
{
    WINDOW(null_update_marg_f32(&g_null, g_ring[i_].g, g_ring[i_].a, g_ring[i_].m, DT_S));
}
static void null_one(void) {}
#if IMUQ_BENCH_HAVE_MADGWICK_Q30 || IMUQ_BENCH_HAVE_ROBUST_Q30
__attribute__((noinline, noclone)) static int null_update_imu_q30(null_state_t *s, imuq_vec3_q25_t g,
                                                                 imuq_vec3_q16_t a, uint32_t dt)
{
    __asm volatile("" : : "r"(s), "r"(&g), "r"(&a), "r"(dt) : "memory");
    return 0;
}
__attribute__((noinline, noclone)) static int null_update_marg_q30(null_state_t *s,
                                                                  imuq_vec3_q25_t g,
                                                                  imuq_vec3_q16_t a,
                                                                  imuq_vec3_q16_t m, uint32_t dt)
{
    __asm volatile("" : : "r"(s), "r"(&g), "r"(&a), "r"(&m), "r"(dt) : "memory");
    return 0;
}
static void null_window_imu_q30(void)
{
    WINDOW(null_update_imu_q30(&g_null, g_ring_q[i_].g, g_ring_q[i_].a, DT_Q32));
}
static void null_window_marg_q30(void)
{
    WINDOW(null_update_marg_q30(&g_null, g_ring_q[i_].g, g_ring_q[i_].a, g_ring_q[i_].m, DT_Q32));
}
#endif

static const bench_case_t g_cases[] = {
    {"null_f32_imu", &g_null, sizeof g_null, null_init, null_step, null_window_imu_f32, null_one,
     NULL},
    {"null_f32_marg", &g_null, sizeof g_null, null_init, null_step, null_window_marg_f32,
     null_one, NULL},
#if IMUQ_BENCH_HAVE_MADGWICK_Q30 || IMUQ_BENCH_HAVE_ROBUST_Q30
    {"null_q30_imu", &g_null, sizeof g_null, null_init, null_step, null_window_imu_q30, null_one,
     ring_to_q},
    {"null_q30_marg", &g_null, sizeof g_null, null_init, null_step, null_window_marg_q30,
     null_one, ring_to_q},
#endif
#if IMUQ_BENCH_HAVE_MADGWICK_F32
    {"madgwick_f32_imu", &g_mf, sizeof g_mf, mf_init, mf_step_imu, mf_window_imu, mf_one_imu, NULL},
    {"madgwick_f32_marg", &g_mf, sizeof g_mf, mf_init, mf_step_marg, mf_window_marg, mf_one_marg,
     NULL},
#endif
#if IMUQ_BENCH_HAVE_MADGWICK_Q30
    {"madgwick_q30_imu", &g_mq, sizeof g_mq, mq_init, mq_step_imu, mq_window_imu, mq_one_imu,
     ring_to_q},
    {"madgwick_q30_marg", &g_mq, sizeof g_mq, mq_init, mq_step_marg, mq_window_marg, mq_one_marg,
     ring_to_q},
#endif
#if IMUQ_BENCH_HAVE_ROBUST_F32
    {"robust_f32_imu", &g_rf, sizeof g_rf, rf_init, rf_step_imu, rf_window_imu, rf_one_imu, NULL},
    {"robust_f32_marg", &g_rf, sizeof g_rf, rf_init, rf_step_marg, rf_window_marg, rf_one_marg,
     NULL},
#endif
#if IMUQ_BENCH_HAVE_ROBUST_Q30
    {"robust_q30_imu", &g_rq, sizeof g_rq, rq_init, rq_step_imu, rq_window_imu, rq_one_imu,
     ring_to_q},
    {"robust_q30_marg", &g_rq, sizeof g_rq, rq_init, rq_step_marg, rq_window_marg, rq_one_marg,
     ring_to_q},
#endif
    {NULL, NULL, 0U, NULL, NULL, NULL, NULL, NULL}};

int main(void)
{
    char line[96];
    unsigned i;
    (void)snprintf(line, sizeof line, "bench K %u warmup %u\n", (unsigned)IMUQ_BENCH_K,
                   (unsigned)WARMUP);
    imuq_target_puts(line);
    imuq_target_puts("case empty -\n");
    empty_window();
    for (i = 0U; g_cases[i].name != NULL; ++i) {
        run_case(&g_cases[i]);
    }
    imuq_target_puts("bench done\n");
    return 0;
}
