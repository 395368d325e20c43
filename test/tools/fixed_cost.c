/* Cortex-M0 instruction counts of the fixed-point operations (`make fixed-cost`).
 *
 * A bare-metal image for QEMU's micro:bit (built with the test/target support objects). Each
 * case calls one operation once between the noinline markers fx_cost_begin / fx_cost_end;
 * test/tools/fixed_cost.sh traces the run (-singlestep -d exec,nochain) and counts the instructions
 * executed from entering fx_cost_begin to entering fx_cost_end (the marker's own return and
 * the call sequence add a few instructions, stated in the output). The inputs are typical
 * filter values (nearly unit quaternions, 2000 deg/s-range rates, 1 kHz steps). */
#include <stdint.h>

#include "imuq/fixed.h"
#include "imuq/quat_q30.h"
#include "target_io.h"

void fx_cost_begin(void) __attribute__((noinline));
void fx_cost_end(void) __attribute__((noinline));
void fx_cost_begin(void) { __asm__ volatile(""); }
void fx_cost_end(void) { __asm__ volatile(""); }

/* volatile sinks and sources keep the compiler from folding the calls away */
static volatile int32_t g_sink;
static volatile int32_t g_src = 0x12345678;

static void sink_q(imuq_quat_q30_t q) { g_sink = q.w ^ q.x ^ q.y ^ q.z; }
static void sink_v(imuq_vec3_q30_t v) { g_sink = v.x ^ v.y ^ v.z; }

#define CASE(name, stmt)                                                                       \
    do {                                                                                       \
        imuq_target_puts("case " name "\n");                                                   \
        fx_cost_begin();                                                                       \
        stmt;                                                                                  \
        fx_cost_end();                                                                         \
    } while (0)

int main(void)
{
    const int32_t s = g_src & 0xFF;
    imuq_quat_q30_t a = {750718954 + s, 428982259, -343185808, 536227824}; /* unit + s LSB */
    imuq_quat_q30_t b = {1066476104, -53862429 + s, 32317458, 107724859};
    imuq_quat_q30_t o;
    imuq_vec3_q30_t v = {0, 0, IMUQ_Q30_ONE - s};
    imuq_vec3_q16_t acc = {12345 + s, -23456, 642688};
    imuq_vec3_q25_t w = {8388608 + s, -16777216, 33554432}; /* 0.25, -0.5, 1 rad/s */
    imuq_dt_q32_t dt = imuq_dt_from_us_q32(1000u);
    imuq_euler_q29_t e;
    imuq_mat3_q30_t m;
    int32_t x;
    int32_t y;
    CASE("empty", (void)0);
    CASE("imuq_mul_q30", g_sink = imuq_mul_q30(a.w, b.w));
    CASE("imuq_add_sat_i32", g_sink = imuq_add_sat_i32(a.w, b.w));
    CASE("imuq_quat_mul_q30", sink_q(imuq_quat_mul_q30(a, b)));
    CASE("imuq_quat_normalize_q30 (nearly unit)", (void)imuq_quat_normalize_q30(a, &o); sink_q(o));
    b.w /= 2; /* |b| ~ 0.87: the general path */
    CASE("imuq_quat_normalize_q30 (general)", (void)imuq_quat_normalize_q30(b, &o); sink_q(o));
    b.w *= 2;
    CASE("imuq_vec3_direction_q16", (void)imuq_vec3_direction_q16(acc, &v); sink_v(v));
    CASE("imuq_quat_rotate_q30", sink_v(imuq_quat_rotate_q30(a, v)));
    CASE("imuq_quat_integrate_q30 (1 kHz)", (void)imuq_quat_integrate_q30(a, w, dt, &o); sink_q(o));
    CASE("imuq_rsqrt_q30", g_sink = imuq_rsqrt_q30(a.w));
    CASE("imuq_sqrt_q30", g_sink = imuq_sqrt_q30(a.w));
    CASE("imuq_sincos_q30", imuq_sincos_q30(a.x, &x, &y); g_sink = x ^ y);
    CASE("imuq_atan2_q29", g_sink = imuq_atan2_q29(a.x, a.w));
    CASE("imuq_asin_q29", g_sink = imuq_asin_q29(a.y));
    CASE("imuq_quat_to_euler_q30", (void)imuq_quat_to_euler_q30(a, &e); g_sink = e.yaw);
    CASE("imuq_quat_to_mat3_q30", (void)imuq_quat_to_mat3_q30(a, &m); g_sink = m.m[4]);
    CASE("imuq_quat_from_two_vectors_q30", (void)imuq_quat_from_two_vectors_q30(v, v, &o); sink_q(o));
    CASE("imuq_quat_slerp_q30", (void)imuq_quat_slerp_q30(a, b, IMUQ_Q30_ONE / 3, &o); sink_q(o));
    imuq_target_puts("done\n");
    imuq_target_exit(0);
}
