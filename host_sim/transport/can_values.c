/* host_sim: "MSG SIGNAL=value ..." lines of imuq CAN frames (see can_values.h). */
#include "transport/can_values.h"

#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>

#define PI_D 3.14159265358979323846

typedef struct {
    char *buf;
    size_t len;
    size_t pos;
    bool overflow;
} line_t;

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static void add(line_t *l, const char *fmt, ...)
{
    if (l->overflow) {
        return;
    }
    va_list ap;
    va_start(ap, fmt);
    const int n = vsnprintf(l->buf + l->pos, l->len - l->pos, fmt, ap);
    va_end(ap);
    if (n < 0 || (size_t)n >= l->len - l->pos) {
        l->overflow = true;
        return;
    }
    l->pos += (size_t)n;
}

static double deg(float rad)
{
    return (double)rad * 180.0 / PI_D;
}

static unsigned long u32_le(const uint8_t *d)
{
    return (unsigned long)d[0] | ((unsigned long)d[1] << 8) | ((unsigned long)d[2] << 16) |
           ((unsigned long)d[3] << 24);
}

/* The CRC and counter signals of a protected classic message (prefix "EULER", ...). */
static void add_e2e(line_t *l, const char *prefix, const imuq_can_frame_t *f,
                    const imuq_can_rx_result_t *r)
{
    add(l, " %s_CRC=%u %s_COUNTER=%u", prefix, (unsigned)f->data[0], prefix, (unsigned)r->counter);
}

/* Three signals PREFIX_X/_Y/_Z: fixed-point with prec decimals (scaled integers) or, when
 * prec is 0, "%.9g" (float32 signals, exact round trip). */
static void add_vec3(line_t *l, const char *prefix, imuq_vec3_f32_t v, int prec)
{
    if (prec > 0) {
        add(l, " %s_X=%.*f %s_Y=%.*f %s_Z=%.*f", prefix, prec, (double)v.x, prefix, prec,
            (double)v.y, prefix, prec, (double)v.z);
    } else {
        add(l, " %s_X=%.9g %s_Y=%.9g %s_Z=%.9g", prefix, (double)v.x, prefix, (double)v.y,
            prefix, (double)v.z);
    }
}

size_t imuq_can_format_decoded(const imuq_can_frame_t *f, imuq_status_t status,
                               const imuq_can_values_t *values,
                               const imuq_can_rx_result_t *result, char *buf, size_t len)
{
    if (buf == NULL || len == 0U) {
        return 0U;
    }
    buf[0] = '\0';
    if (f == NULL || values == NULL || result == NULL) {
        return 0U;
    }
    line_t l = {buf, len, 0U, false};
    if (!result->decoded) {
        add(&l, "INVALID id=0x%03lX len=%u status=%s", (unsigned long)f->id, (unsigned)f->len,
            imuq_status_str(status));
    } else {
        const imuq_can_values_t *v = values;
        const imuq_can_rx_result_t *r = result;
        add(&l, "%s", imuq_can_msg_name(r->msg));
        switch (r->msg) {
        case IMUQ_CAN_MSG_QUAT:
            /* multiples of 2^-14 are exact in float; %.17g prints them exactly (<= 15 digits) */
            add(&l, " QW=%.17g QX=%.17g QY=%.17g QZ=%.17g", (double)r->quat_wire.w,
                (double)r->quat_wire.x, (double)r->quat_wire.y, (double)r->quat_wire.z);
            break;
        case IMUQ_CAN_MSG_EULER:
            add_e2e(&l, "EULER", f, r);
            add(&l, " ROLL=%.2f PITCH=%.2f YAW=%.2f", deg(v->euler.roll), deg(v->euler.pitch),
                deg(v->euler.yaw));
            break;
        case IMUQ_CAN_MSG_GYRO:
            add_e2e(&l, "GYRO", f, r);
            add_vec3(&l, "GYRO", v->gyr_rad_s, 3);
            break;
        case IMUQ_CAN_MSG_ACCEL:
            add_e2e(&l, "ACCEL", f, r);
            add_vec3(&l, "ACCEL", v->acc_m_s2, 2);
            break;
        case IMUQ_CAN_MSG_STATUS:
            add_e2e(&l, "STATUS", f, r);
            add(&l, " FILTER_FLAGS=%lu REJECTED_SAMPLES=%lu ERROR_COUNT=%lu SAMPLE_COUNT=%lu",
                (unsigned long)v->flags, (unsigned long)v->rejected_samples,
                (unsigned long)v->errors, (unsigned long)v->sample_count);
            break;
        case IMUQ_CAN_MSG_FD_STATE:
        default:
            add(&l, " FD_CRC=%lu FD_COUNTER=%u FD_FLAGS=%lu FD_TIMESTAMP=%lu", u32_le(f->data),
                (unsigned)r->counter, (unsigned long)v->flags, (unsigned long)v->timestamp_us);
            add(&l, " FD_QW=%.9g FD_QX=%.9g FD_QY=%.9g FD_QZ=%.9g", (double)r->quat_wire.w,
                (double)r->quat_wire.x, (double)r->quat_wire.y, (double)r->quat_wire.z);
            add(&l, " FD_ROLL=%.9g FD_PITCH=%.9g FD_YAW=%.9g", (double)v->euler.roll,
                (double)v->euler.pitch, (double)v->euler.yaw);
            add_vec3(&l, "FD_GYRO", v->gyr_rad_s, 0);
            add_vec3(&l, "FD_ACCEL", v->acc_m_s2, 0);
            break;
        }
        if (r->repeated) {
            add(&l, " REPEATED=1");
        } else if (r->lost > 0U) {
            add(&l, " LOST=%lu", (unsigned long)r->lost);
        } else {
            /* counter as expected */
        }
        if (status != IMUQ_OK && status != IMUQ_INFO_SEQUENCE) {
            add(&l, " STATUS=%s", imuq_status_str(status));
        }
    }
    if (l.overflow) {
        buf[0] = '\0';
        return 0U;
    }
    return l.pos;
}

size_t imuq_can_format_values(const imuq_can_frame_t *f, const imuq_can_rx_config_t *cfg,
                              char *buf, size_t len, imuq_status_t *status)
{
    imuq_can_rx_t rx;
    const imuq_can_rx_config_t def = imuq_can_rx_default_config;
    imuq_status_t s = imuq_can_rx_init(&rx, cfg != NULL ? cfg : &def);
    imuq_can_values_t v = imuq_can_values_zero();
    /* zeroed: r is read only after a decode, but it must not be indeterminate on any path */
    imuq_can_rx_result_t r = {0};
    if (s == IMUQ_OK) {
        s = (f != NULL) ? imuq_can_rx_decode(&rx, f, &v, &r) : IMUQ_ERR_NULL;
    }
    if (status != NULL) {
        *status = s;
    }
    if (s == IMUQ_ERR_NULL || s == IMUQ_ERR_CONFIG) {
        if (buf != NULL && len > 0U) {
            buf[0] = '\0';
        }
        return 0U;
    }
    return imuq_can_format_decoded(f, s, &v, &r, buf, len);
}

void imuq_can_rx_stats_add(imuq_can_rx_stats_t *st, imuq_status_t status,
                           const imuq_can_rx_result_t *result)
{
    ++st->frames;
    /* the counter check of every decoded frame, whatever the status: a repeat is not a jump */
    if (result->decoded) {
        ++st->per_msg[result->msg];
        if (result->repeated) {
            ++st->repeated;
        } else if (result->lost > 0U) {
            ++st->counter_jumps;
            st->lost_frames += result->lost;
        } else {
            /* counter as expected */
        }
    }
    switch (status) {
    case IMUQ_OK:
    case IMUQ_INFO_SEQUENCE: /* valid frame; the counter was counted above */
        ++st->ok;
        break;
    case IMUQ_ERR_CRC:
        ++st->crc_errors;
        break;
    case IMUQ_ERR_UNKNOWN_ID:
        ++st->unknown_ids;
        break;
    case IMUQ_ERR_DEGENERATE:
        ++st->degenerate;
        break;
    case IMUQ_ERR_NOT_FINITE:
        ++st->not_finite;
        break;
    default: /* IMUQ_ERR_LENGTH and anything unexpected */
        ++st->length_errors;
        break;
    }
}
