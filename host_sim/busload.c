/* host_sim: CAN bus time of frames (see busload.h). */
#include "busload.h"

static uint32_t bits(const imuq_can_frame_t *f, int stuffing)
{
    uint32_t n = (f->len <= 64U) ? f->len : 64U;
    if (!f->fd) {
        uint32_t g = f->extended ? 54U : 34U;
        uint32_t body = g + 8U * ((n <= 8U) ? n : 8U);
        return body + 13U + (stuffing ? (body - 1U) / 4U : 0U);
    } else {
        uint32_t header = f->extended ? 41U : 22U;
        uint32_t body = header + 8U * n;
        uint32_t crc = (n <= 16U) ? 17U : 21U;
        uint32_t fixed_stuff = (n <= 16U) ? 6U : 7U;
        return body + (stuffing ? (body - 1U) / 4U : 0U) + 4U + crc + fixed_stuff + 13U;
    }
}

uint32_t imuq_can_frame_bits_worst(const imuq_can_frame_t *f)
{
    return (f != NULL) ? bits(f, 1) : 0U;
}

uint32_t imuq_can_frame_bits_nostuff(const imuq_can_frame_t *f)
{
    return (f != NULL) ? bits(f, 0) : 0U;
}
