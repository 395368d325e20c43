/* CANopen float helper: process data from float values (see include/imuq/canopen.h). Kept
 * apart from canopen.c so that the device itself stays integer-only. */
#include "imuq/canopen.h"

#include "../math/imuq_math.h"

#define QUAT_LSB (1.0f / 16384.0f)
#define GYRO_LSB 0.001f
#define ACCEL_LSB 0.01f
#define EULER_LSB (IMUQ_PI_F / 18000.0f) /* 0.01 deg in rad */
#define RAW_MAX 32767.0f
#define COUNT_MAX 65535U

static const int16_t QUAT_ONE = 16384;
static const int16_t QUAT_ZERO = 0;

#define FILL_SATURATED 1U
#define FILL_NOT_FINITE 2U

/* x / lsb rounded to nearest (ties away from zero), saturated at +-32767. */
static int16_t to_raw(float x, float lsb, unsigned *problems)
{
    if (!IMUQ_ISFINITE(x)) {
        *problems |= FILL_NOT_FINITE;
        return 0;
    }
    float r = x / lsb;
    if (r > RAW_MAX) {
        *problems |= FILL_SATURATED;
        return 32767;
    }
    if (r < -RAW_MAX) {
        *problems |= FILL_SATURATED;
        return -32767;
    }
    r = (r >= 0.0f) ? (r + 0.5f) : (r - 0.5f);
    return (int16_t)r; /* truncation toward zero of the shifted value */
}

static uint16_t count16(uint32_t v)
{
    return (v > COUNT_MAX) ? (uint16_t)COUNT_MAX : (uint16_t)v;
}

imuq_status_t imuq_canopen_values_from_f32(imuq_canopen_values_t *out, const float quat_wxyz[4],
                                           const float euler_rad[3], const float gyr_rad_s[3],
                                           const float acc_m_s2[3], uint32_t flags,
                                           uint32_t rejected, uint32_t errors)
{
    if ((out == NULL) || (quat_wxyz == NULL) || (euler_rad == NULL) || (gyr_rad_s == NULL) ||
        (acc_m_s2 == NULL)) {
        return IMUQ_ERR_NULL;
    }
    unsigned problems = 0U;
    bool qfinite = true;
    for (unsigned i = 0U; i < 4U; i++) {
        qfinite = qfinite && IMUQ_ISFINITE(quat_wxyz[i]);
    }
    for (unsigned i = 0U; i < 4U; i++) {
        if (qfinite) {
            out->quat[i] = to_raw(quat_wxyz[i], QUAT_LSB, &problems);
        } else if (i == 0U) {
            out->quat[i] = QUAT_ONE;
        } else {
            out->quat[i] = QUAT_ZERO;
        }
    }
    if (!qfinite) {
        problems |= FILL_NOT_FINITE;
    }
    for (unsigned i = 0U; i < 3U; i++) {
        out->gyr[i] = to_raw(gyr_rad_s[i], GYRO_LSB, &problems);
        out->acc[i] = to_raw(acc_m_s2[i], ACCEL_LSB, &problems);
        out->euler[i] = to_raw(euler_rad[i], EULER_LSB, &problems);
    }
    out->flags = (uint16_t)(flags & 0xFFFFU);
    out->rejected = count16(rejected);
    out->errors = count16(errors);
    if ((problems & FILL_NOT_FINITE) != 0U) {
        return IMUQ_INFO_REPLACED; /* success: the value was replaced (status.h rule) */
    }
    return ((problems & FILL_SATURATED) != 0U) ? IMUQ_INFO_SATURATED : IMUQ_OK;
}
