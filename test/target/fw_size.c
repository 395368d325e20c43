/* Minimal firmware for the flash-footprint table of `make bench-target` (test support, not
 * library code; never run). One filter (FW_FILTER: 1 Madgwick f32, 2 Madgwick Q1.30, 3 robust
 * f32, 4 robust Q1.30) and one set of calls (FW_CALLS: 1 only the MARG update, 2 init + IMU
 * update + MARG update + get_quat, 0 none: the skeleton alone). Linked -Os with --gc-sections
 * and no start files (test/target/fw_size.ld: a two-word vector table, a reset handler that
 * calls main), so the image holds exactly what the calls pull in; test/target/fw_size.sh
 * splits its bytes by origin (imuq, libgcc, libm, libc, this skeleton). Inputs come from
 * volatile memory and the result goes to volatile memory, so nothing is folded away. */
#include <stdint.h>

#include "imuq/quat_f32.h"
#include "imuq/vec3_f32.h"

#if FW_FILTER == 1
#include "imuq/madgwick_f32.h"
#elif FW_FILTER == 2
#include "imuq/madgwick_q30.h"
#elif FW_FILTER == 3
#include "imuq/robust_f32.h"
#elif FW_FILTER == 4
#include "imuq/robust_q30.h"
#endif

int main(void);
void fw_reset(void);

volatile int32_t fw_in[10];
volatile int32_t fw_out[4];

__attribute__((section(".vectors"), used)) void (*const fw_vectors[2])(void) = {
    (void (*)(void))0x20004000u, fw_reset};

void fw_reset(void)
{
    (void)main();
    for (;;) {
    }
}

#if FW_FILTER == 1 || FW_FILTER == 3
static float in_f(int i)
{
    const int32_t v = fw_in[i];
    float f;
    __builtin_memcpy(&f, &v, sizeof f);
    return f;
}
#define VEC(i) {in_f(i), in_f((i) + 1), in_f((i) + 2)}
#define DT in_f(9)
#endif

#if FW_FILTER == 1
#define F_T imuq_madgwick_f32_t
#define F_INIT(s) imuq_madgwick_init_f32((s), &imuq_madgwick_default_config_f32)
#define F_IMU imuq_madgwick_update_imu_f32
#define F_MARG imuq_madgwick_update_marg_f32
#define F_GET imuq_madgwick_get_quat_f32
#define F_Q imuq_quat_f32_t
#elif FW_FILTER == 3
#define F_T imuq_robust_f32_t
#define F_INIT(s) imuq_robust_init_f32((s), &imuq_robust_default_params_f32)
#define F_IMU imuq_robust_update_imu_f32
#define F_MARG imuq_robust_update_marg_f32
#define F_GET imuq_robust_get_quat_f32
#define F_Q imuq_quat_f32_t
#elif FW_FILTER == 2
#define F_T imuq_madgwick_q30_t
#define F_INIT(s) imuq_madgwick_init_q30((s), &imuq_madgwick_default_config_q30)
#define F_IMU imuq_madgwick_update_imu_q30
#define F_MARG imuq_madgwick_update_marg_q30
#define F_GET imuq_madgwick_get_quat_q30
#define F_Q imuq_quat_q30_t
#elif FW_FILTER == 4
#define F_T imuq_robust_q30_t
#define F_INIT(s) imuq_robust_init_q30((s), &imuq_robust_default_params_q30)
#define F_IMU imuq_robust_update_imu_q30
#define F_MARG imuq_robust_update_marg_q30
#define F_GET imuq_robust_get_quat_q30
#define F_Q imuq_quat_q30_t
#endif
#if FW_FILTER == 2 || FW_FILTER == 4
#define VEC(i) {fw_in[i], fw_in[(i) + 1], fw_in[(i) + 2]}
#define DT ((uint32_t)fw_in[9])
#endif

#if FW_FILTER != 0
static F_T g_filter;
#endif

int main(void)
{
#if FW_FILTER != 0 && FW_CALLS == 2
    (void)F_INIT(&g_filter);
#endif
    for (;;) {
#if FW_FILTER != 0 && FW_CALLS >= 1
#if FW_FILTER == 1 || FW_FILTER == 3
        const imuq_vec3_f32_t g = VEC(0);
        const imuq_vec3_f32_t a = VEC(3);
        const imuq_vec3_f32_t m = VEC(6);
#else
        const imuq_vec3_q25_t g = VEC(0);
        const imuq_vec3_q16_t a = VEC(3);
        const imuq_vec3_q16_t m = VEC(6);
#endif
#if FW_CALLS == 2
        fw_out[0] = (int32_t)F_IMU(&g_filter, g, a, DT);
#endif
        fw_out[1] = (int32_t)F_MARG(&g_filter, g, a, m, DT);
#if FW_CALLS == 2
        {
            const F_Q q = F_GET(&g_filter);
            int32_t w;
            __builtin_memcpy(&w, &q.w, sizeof w);
            fw_out[2] = w;
        }
#endif
#else
        fw_out[3] = fw_in[0];
#endif
    }
}
