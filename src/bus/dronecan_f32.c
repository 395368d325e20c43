/* DroneCAN float helpers: float <-> float16 and the float convenience builders (see
 * include/imuq/dronecan.h). Kept apart from dronecan.c so that the integer-only codec stays
 * free of float code. */
#include "imuq/dronecan.h"

#include "../math/imuq_math.h"
#include "../math/imuq_mem.h"

#define F16_MAX_F 65504.0f

/* Problems met while filling one message. */
#define FILL_SATURATED 1U
#define FILL_NOT_FINITE 2U

uint16_t imuq_dronecan_f16_from_f32(float x)
{
    uint32_t bits;
    IMUQ_MEMCPY(&bits, &x, sizeof bits);
    return imuq_dronecan_f16_from_f32_bits(bits);
}

float imuq_dronecan_f16_to_f32(uint16_t h)
{
    const uint32_t sign = ((uint32_t)h & 0x8000U) << 16;
    const uint32_t exp = ((uint32_t)h >> 10) & 0x1FU;
    uint32_t man = (uint32_t)h & 0x3FFU;
    uint32_t bits;
    if (exp == 0x1FU) {
        bits = sign | 0x7F800000U | (man << 13); /* Inf, or NaN with its payload */
    } else if (exp != 0U) {
        bits = sign | ((exp + 112U) << 23) | (man << 13);
    } else if (man == 0U) {
        bits = sign;
    } else {
        /* Subnormal: normalise (man * 2^-24 with man < 2^10). */
        uint32_t e = 113U;
        while ((man & 0x400U) == 0U) {
            man <<= 1;
            e--;
        }
        bits = sign | (e << 23) | ((man & 0x3FFU) << 13);
    }
    float f;
    IMUQ_MEMCPY(&f, &bits, sizeof f);
    return f;
}

/* One float16 value: non-finite -> 0 (flagged), beyond the range -> saturated (flagged). */
static uint16_t fill_f16(float x, unsigned *problems)
{
    if (!IMUQ_ISFINITE(x)) {
        *problems |= FILL_NOT_FINITE;
        return 0U;
    }
    if (IMUQ_FABSF(x) > F16_MAX_F) {
        *problems |= FILL_SATURATED;
    }
    return imuq_dronecan_f16_from_f32(x);
}

static uint32_t fill_f32(float x, unsigned *problems)
{
    uint32_t bits = 0U;
    if (!IMUQ_ISFINITE(x)) {
        *problems |= FILL_NOT_FINITE;
        return 0U;
    }
    IMUQ_MEMCPY(&bits, &x, sizeof bits);
    return bits;
}

static void fill_vec(const imuq_vec3_f32_t *v, uint16_t out[3], unsigned *problems)
{
    out[0] = fill_f16(v->x, problems);
    out[1] = fill_f16(v->y, problems);
    out[2] = fill_f16(v->z, problems);
}

static imuq_status_t fill_status(unsigned problems)
{
    if ((problems & FILL_NOT_FINITE) != 0U) {
        return IMUQ_INFO_REPLACED; /* success: the value was replaced (status.h rule) */
    }
    return ((problems & FILL_SATURATED) != 0U) ? IMUQ_INFO_SATURATED : IMUQ_OK;
}

imuq_status_t imuq_dronecan_solution_from_f32(imuq_dronecan_solution_t *msg, uint64_t timestamp_us,
                                              const imuq_quat_f32_t *q,
                                              const imuq_vec3_f32_t *gyr_rad_s,
                                              const imuq_vec3_f32_t *acc_m_s2)
{
    if ((msg == NULL) || (q == NULL) || (gyr_rad_s == NULL) || (acc_m_s2 == NULL)) {
        return IMUQ_ERR_NULL;
    }
    unsigned problems = 0U;
    if (!IMUQ_ISFINITE(q->w) || !IMUQ_ISFINITE(q->x) || !IMUQ_ISFINITE(q->y) ||
        !IMUQ_ISFINITE(q->z)) {
        problems |= FILL_NOT_FINITE;
        msg->orientation_xyzw[0] = 0U;
        msg->orientation_xyzw[1] = 0U;
        msg->orientation_xyzw[2] = 0U;
        msg->orientation_xyzw[3] = imuq_dronecan_f16_from_f32(1.0f);
    } else {
        msg->orientation_xyzw[0] = fill_f16(q->x, &problems);
        msg->orientation_xyzw[1] = fill_f16(q->y, &problems);
        msg->orientation_xyzw[2] = fill_f16(q->z, &problems);
        msg->orientation_xyzw[3] = fill_f16(q->w, &problems);
    }
    msg->timestamp_us = timestamp_us;
    fill_vec(gyr_rad_s, msg->angular_velocity, &problems);
    fill_vec(acc_m_s2, msg->linear_acceleration, &problems);
    return fill_status(problems);
}

imuq_status_t imuq_dronecan_raw_imu_from_f32(imuq_dronecan_raw_imu_t *msg, uint64_t timestamp_us,
                                             float integration_interval_s,
                                             const imuq_vec3_f32_t *gyr_rad_s,
                                             const imuq_vec3_f32_t *acc_m_s2,
                                             const imuq_vec3_f32_t *gyr_integral_rad,
                                             const imuq_vec3_f32_t *acc_integral_m_s)
{
    if ((msg == NULL) || (gyr_rad_s == NULL) || (acc_m_s2 == NULL) || (gyr_integral_rad == NULL) ||
        (acc_integral_m_s == NULL)) {
        return IMUQ_ERR_NULL;
    }
    unsigned problems = 0U;
    msg->timestamp_us = timestamp_us;
    msg->integration_interval = fill_f32(integration_interval_s, &problems);
    fill_vec(gyr_rad_s, msg->rate_gyro_latest, &problems);
    fill_vec(acc_m_s2, msg->accelerometer_latest, &problems);
    msg->rate_gyro_integral[0] = fill_f32(gyr_integral_rad->x, &problems);
    msg->rate_gyro_integral[1] = fill_f32(gyr_integral_rad->y, &problems);
    msg->rate_gyro_integral[2] = fill_f32(gyr_integral_rad->z, &problems);
    msg->accelerometer_integral[0] = fill_f32(acc_integral_m_s->x, &problems);
    msg->accelerometer_integral[1] = fill_f32(acc_integral_m_s->y, &problems);
    msg->accelerometer_integral[2] = fill_f32(acc_integral_m_s->z, &problems);
    return fill_status(problems);
}

imuq_status_t imuq_dronecan_mag2_from_f32(imuq_dronecan_mag2_t *msg, uint8_t sensor_id,
                                          const imuq_vec3_f32_t *field_ga)
{
    if ((msg == NULL) || (field_ga == NULL)) {
        return IMUQ_ERR_NULL;
    }
    unsigned problems = 0U;
    msg->sensor_id = sensor_id;
    fill_vec(field_ga, msg->magnetic_field_ga, &problems);
    return fill_status(problems);
}
