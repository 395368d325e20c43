/* The integer entry point of the CAN codec (include/imuq/can_q30.h): the same bytes as the
 * float encoder (imuq_can_encode) for every classic message, over random fixed-point inputs
 * and at the saturation limits; bad input (NULL, FD_STATE, bad node or identifier). */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "imuq/can.h"
#include "imuq/can_q30.h"
#include "imuq_test.h"

void setUp(void) {}
void tearDown(void) {}

#define PI_D 3.14159265358979323846
#define N_RANDOM ((unsigned long)IMUQ_TEST_ITERS(20000L))
/* Exact scaled values closer than this (LSB) to a rounding tie may round either way in the
 * float encoder (its products are rounded to 24 bits): those cases are checked to 1 LSB. */
#define TIE_MARGIN 0.01

static uint64_t rng_state = 0x9E3779B97F4A7C15u;
static uint32_t rng_u32(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (uint32_t)(rng_state >> 32);
}

/* A random value with at most 24 significant bits (exact in float) in about +-2^(bits-1). */
static int32_t rnd_exact(unsigned bits)
{
    const uint32_t u = rng_u32() >> (32U - bits);
    const int32_t v = (int32_t)u - (int32_t)(1u << (bits - 1U));
    const unsigned drop = bits > 24U ? bits - 24U : 0U;
    return (int32_t)((uint32_t)v & ~((1u << drop) - 1u));
}

static float to_f(int32_t x, int frac_bits)
{
    return (float)ldexp((double)x, -frac_bits);
}

/* The float values the float encoder gets for v. */
static imuq_can_values_t as_float(const imuq_can_values_q30_t *v)
{
    imuq_can_values_t f = imuq_can_values_zero();
    f.quat.w = to_f(v->quat.w, 30);
    f.quat.x = to_f(v->quat.x, 30);
    f.quat.y = to_f(v->quat.y, 30);
    f.quat.z = to_f(v->quat.z, 30);
    f.euler.roll = to_f(v->euler.roll, 29);
    f.euler.pitch = to_f(v->euler.pitch, 29);
    f.euler.yaw = to_f(v->euler.yaw, 29);
    f.gyr_rad_s.x = to_f(v->gyr_rad_s.x, 25);
    f.gyr_rad_s.y = to_f(v->gyr_rad_s.y, 25);
    f.gyr_rad_s.z = to_f(v->gyr_rad_s.z, 25);
    f.acc_m_s2.x = to_f(v->acc_m_s2.x, 16);
    f.acc_m_s2.y = to_f(v->acc_m_s2.y, 16);
    f.acc_m_s2.z = to_f(v->acc_m_s2.z, 16);
    f.flags = v->flags;
    f.rejected_samples = v->rejected_samples;
    f.errors = v->errors;
    f.sample_count = v->sample_count;
    return f;
}

/* Distance (LSB) of the exact scaled value x * scale from the nearest rounding tie. */
static double tie_distance(int32_t x, double scale)
{
    const double s = fabs((double)x * scale);
    return fabs(s - floor(s) - 0.5);
}

static double min3(double a, double b, double c)
{
    const double m = a < b ? a : b;
    return m < c ? m : c;
}

static int near_tie(const imuq_can_values_q30_t *v, imuq_can_msg_t msg)
{
    double d = 1.0;
    const double euler = 18000.0 / PI_D / 536870912.0;
    switch (msg) {
    case IMUQ_CAN_MSG_EULER:
        d = min3(tie_distance(v->euler.roll, euler), tie_distance(v->euler.pitch, euler),
                 tie_distance(v->euler.yaw, euler));
        break;
    case IMUQ_CAN_MSG_GYRO:
        d = min3(tie_distance(v->gyr_rad_s.x, 1000.0 / 33554432.0),
                 tie_distance(v->gyr_rad_s.y, 1000.0 / 33554432.0),
                 tie_distance(v->gyr_rad_s.z, 1000.0 / 33554432.0));
        break;
    case IMUQ_CAN_MSG_ACCEL:
        d = min3(tie_distance(v->acc_m_s2.x, 100.0 / 65536.0),
                 tie_distance(v->acc_m_s2.y, 100.0 / 65536.0),
                 tie_distance(v->acc_m_s2.z, 100.0 / 65536.0));
        break;
    default: /* QUAT: a power-of-two scale, exact in float; STATUS: integers */
        break;
    }
    return d < TIE_MARGIN;
}

/* Largest difference of the int16 signals of two classic frames (bytes 2..7, or 0..7 for
 * QUAT), in LSB. */
static int32_t max_signal_diff(const imuq_can_frame_t *a, const imuq_can_frame_t *b,
                               imuq_can_msg_t msg)
{
    int32_t worst = 0;
    for (unsigned p = (msg == IMUQ_CAN_MSG_QUAT) ? 0U : 2U; p < 8U; p += 2U) {
        const int32_t ua = (int32_t)((uint32_t)a->data[p] | ((uint32_t)a->data[p + 1U] << 8));
        const int32_t ub = (int32_t)((uint32_t)b->data[p] | ((uint32_t)b->data[p + 1U] << 8));
        const int32_t sa = ua >= 32768 ? ua - 65536 : ua;
        const int32_t sb = ub >= 32768 ? ub - 65536 : ub;
        const int32_t d = sa > sb ? sa - sb : sb - sa;
        worst = d > worst ? d : worst;
    }
    return worst;
}

static void random_values(imuq_can_values_q30_t *v)
{
    v->quat.w = rnd_exact(31U);
    v->quat.x = rnd_exact(31U);
    v->quat.y = rnd_exact(31U);
    v->quat.z = rnd_exact(31U);
    v->euler.roll = rnd_exact(31U);  /* +-2 rad: inside the 327.67 deg wire range */
    v->euler.pitch = rnd_exact(31U);
    v->euler.yaw = rnd_exact(31U);
    v->gyr_rad_s.x = rnd_exact(30U); /* +-16 rad/s */
    v->gyr_rad_s.y = rnd_exact(30U);
    v->gyr_rad_s.z = rnd_exact(30U);
    v->acc_m_s2.x = rnd_exact(25U);  /* +-256 m/s^2 */
    v->acc_m_s2.y = rnd_exact(25U);
    v->acc_m_s2.z = rnd_exact(25U);
    v->flags = rng_u32();
    v->rejected_samples = rng_u32() >> 23;
    v->errors = rng_u32() >> 23;
    v->sample_count = rng_u32();
}

static void test_encodeQ30_RandomValues_SameBytesAsFloatEncoder(void)
{
    const imuq_can_addr_t a = {IMUQ_CAN_DEFAULT_BASE_ID, false, 5U};
    unsigned long near = 0UL;
    unsigned long compared = 0UL;
    for (unsigned long i = 0UL; i < N_RANDOM; i++) {
        imuq_can_values_q30_t v;
        random_values(&v);
        const imuq_can_values_t vf = as_float(&v);
        for (unsigned m = 0U; m < (unsigned)IMUQ_CAN_MSG_FD_STATE; m++) {
            const imuq_can_msg_t msg = (imuq_can_msg_t)m;
            imuq_can_frame_t fi;
            imuq_can_frame_t ff;
            const uint8_t counter = (uint8_t)(i & 0xFFu);
            const imuq_status_t si = imuq_can_encode_q30(&a, msg, counter, &v, &fi);
            const imuq_status_t sf = imuq_can_encode(&a, msg, counter, &vf, &ff);
            TEST_ASSERT_EQUAL_UINT(ff.id, fi.id);
            TEST_ASSERT_EQUAL_UINT(ff.len, fi.len);
            TEST_ASSERT_TRUE(ff.extended == fi.extended && ff.fd == fi.fd);
            if (near_tie(&v, msg)) {
                near++;
                TEST_ASSERT_TRUE(max_signal_diff(&fi, &ff, msg) <= 1);
                continue;
            }
            compared++;
            TEST_ASSERT_EQUAL_INT(sf, si);
            TEST_ASSERT_EQUAL_MEMORY(ff.data, fi.data, IMUQ_CAN_MAX_DLEN);
        }
    }
    /* The tie margin leaves out about 6 % of the EULER/GYRO/ACCEL frames (3 signals, each
     * within 0.01 LSB of a tie with probability 0.02); far more would mean the byte
     * comparison tests little. */
    TEST_ASSERT_TRUE(compared > 0UL);
    TEST_ASSERT_TRUE(near * 10UL < compared);
}

static void test_encodeQ30_Ties_RoundAwayFromZeroAsFloatEncoder(void)
{
    const imuq_can_addr_t a = {IMUQ_CAN_DEFAULT_BASE_ID, false, 0U};
    imuq_can_values_q30_t v;
    memset(&v, 0, sizeof v);
    /* Exact ties (+-2.5 and +-0.5 LSB) exist only for the quaternion, whose scale is a power
     * of two (Q1.30 2.5 LSB = 5 * 2^15); both encoders round them away from zero. */
    v.quat.w = 5 * 32768;
    v.quat.x = -5 * 32768;
    v.quat.y = 32768;
    v.quat.z = -32768;
    const imuq_can_values_t vf = as_float(&v);
    imuq_can_frame_t fi;
    imuq_can_frame_t ff;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode_q30(&a, IMUQ_CAN_MSG_QUAT, 0U, &v, &fi));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_QUAT, 0U, &vf, &ff));
    TEST_ASSERT_EQUAL_MEMORY(ff.data, fi.data, IMUQ_CAN_MAX_DLEN);
    /* 3, -3, 1, -1 LSB little-endian */
    TEST_ASSERT_EQUAL_HEX(0x03u, fi.data[0]);
    TEST_ASSERT_EQUAL_HEX(0xFDu, fi.data[2]);
    TEST_ASSERT_EQUAL_HEX(0xFFu, fi.data[3]);
    TEST_ASSERT_EQUAL_HEX(0x01u, fi.data[4]);
    TEST_ASSERT_EQUAL_HEX(0xFFu, fi.data[6]);
}

static void test_encodeQ30_Limits_SaturateAsFloatEncoder(void)
{
    const imuq_can_addr_t a = {IMUQ_CAN_DEFAULT_BASE_ID, false, 1U};
    imuq_can_values_q30_t v;
    memset(&v, 0, sizeof v);
    v.quat.w = INT32_MAX;
    v.quat.x = INT32_MIN;
    v.euler.roll = INT32_MAX; /* 4 rad = 229 deg: inside the wire range */
    v.gyr_rad_s.x = INT32_MAX; /* 64 rad/s > 32.767 */
    v.gyr_rad_s.y = INT32_MIN;
    v.acc_m_s2.x = INT32_MAX; /* 32768 m/s^2 > 327.67 */
    v.acc_m_s2.z = INT32_MIN;
    v.rejected_samples = 1000U;
    v.errors = UINT32_MAX;
    v.flags = 0xFFFFFFFFu;
    v.sample_count = 0x12345u;
    const imuq_can_values_t vf = as_float(&v);
    for (unsigned m = 0U; m < (unsigned)IMUQ_CAN_MSG_FD_STATE; m++) {
        const imuq_can_msg_t msg = (imuq_can_msg_t)m;
        imuq_can_frame_t fi;
        imuq_can_frame_t ff;
        const imuq_status_t si = imuq_can_encode_q30(&a, msg, 17U, &v, &fi);
        const imuq_status_t sf = imuq_can_encode(&a, msg, 17U, &vf, &ff);
        TEST_ASSERT_EQUAL_INT(sf, si);
        TEST_ASSERT_EQUAL_MEMORY(ff.data, fi.data, IMUQ_CAN_MAX_DLEN);
    }
    imuq_can_frame_t f;
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SATURATED, imuq_can_encode_q30(&a, IMUQ_CAN_MSG_GYRO, 0U, &v, &f));
    TEST_ASSERT_EQUAL_HEX(0xFFu, f.data[2]); /* +32767 */
    TEST_ASSERT_EQUAL_HEX(0x7Fu, f.data[3]);
    TEST_ASSERT_EQUAL_HEX(0x01u, f.data[4]); /* -32767 */
    TEST_ASSERT_EQUAL_HEX(0x80u, f.data[5]);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode_q30(&a, IMUQ_CAN_MSG_EULER, 0U, &v, &f));
}

static void test_encodeQ30_BadInput_ClearAnswerOutputUntouched(void)
{
    imuq_can_addr_t a = {IMUQ_CAN_DEFAULT_BASE_ID, false, 0U};
    imuq_can_values_q30_t v;
    memset(&v, 0, sizeof v);
    imuq_can_frame_t f;
    memset(&f, 0xAB, sizeof f);
    const imuq_can_frame_t before = f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_encode_q30(NULL, IMUQ_CAN_MSG_QUAT, 0U, &v, &f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_encode_q30(&a, IMUQ_CAN_MSG_QUAT, 0U, NULL, &f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_encode_q30(&a, IMUQ_CAN_MSG_QUAT, 0U, &v, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_can_encode_q30(&a, IMUQ_CAN_MSG_FD_STATE, 0U, &v, &f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_can_encode_q30(&a, IMUQ_CAN_MSG_COUNT, 0U, &v, &f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_can_encode_q30(&a, (imuq_can_msg_t)-1, 0U, &v, &f));
    a.node_id = 16U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_can_encode_q30(&a, IMUQ_CAN_MSG_QUAT, 0U, &v, &f));
    a.node_id = 0U;
    a.base_id = 0x7F0U; /* ACCEL (offset 0x30) would be past 0x7FF */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_can_encode_q30(&a, IMUQ_CAN_MSG_ACCEL, 0U, &v, &f));
    a.base_id = 0x800U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_can_encode_q30(&a, IMUQ_CAN_MSG_QUAT, 0U, &v, &f));
    TEST_ASSERT_EQUAL_MEMORY(&before, &f, sizeof f);
    a.base_id = 0x800U;
    a.extended = true; /* fits 29 bits */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode_q30(&a, IMUQ_CAN_MSG_QUAT, 0U, &v, &f));
    TEST_ASSERT_EQUAL_UINT(0x800u, f.id);
    TEST_ASSERT_TRUE(f.extended);
}

int main(void)
{
    imuq_test_begin("test_can_q30");
    RUN_TEST(test_encodeQ30_RandomValues_SameBytesAsFloatEncoder);
    RUN_TEST(test_encodeQ30_Ties_RoundAwayFromZeroAsFloatEncoder);
    RUN_TEST(test_encodeQ30_Limits_SaturateAsFloatEncoder);
    RUN_TEST(test_encodeQ30_BadInput_ClearAnswerOutputUntouched);
    return imuq_test_end();
}
