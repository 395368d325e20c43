/* host_sim: CAN bus time of frames (see busload.h). */
#include "sim/busload.h"

static uint32_t classic_bits(uint32_t len, bool extended, int stuffing)
{
    uint32_t body = (extended ? 54U : 34U) + 8U * len;
    return body + 13U + (stuffing ? (body - 1U) / 4U : 0U);
}

static uint32_t fd_bits(uint32_t len, bool extended, int stuffing)
{
    uint32_t body = (extended ? 41U : 22U) + 8U * len;
    uint32_t crc_field = (len <= 16U) ? (4U + 17U + 6U) : (4U + 21U + 7U);
    return body + (stuffing ? (body - 1U) / 4U : 0U) + crc_field + 13U;
}

static uint32_t bits(const imuq_can_frame_t *f, int stuffing)
{
    if (f->fd) {
        return fd_bits((f->len > 64U) ? 64U : (uint32_t)f->len, f->extended, stuffing);
    }
    return classic_bits((f->len > 8U) ? 8U : (uint32_t)f->len, f->extended, stuffing);
}

uint32_t imuq_can_frame_bits_worst(const imuq_can_frame_t *f)
{
    return (f != NULL) ? bits(f, 1) : 0U;
}

uint32_t imuq_can_frame_bits_nostuff(const imuq_can_frame_t *f)
{
    return (f != NULL) ? bits(f, 0) : 0U;
}
