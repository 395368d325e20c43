/* host_sim: the generic transport calls, frame helpers and the in-memory bus. */
#include <stdio.h>
#include <string.h>

#include "transport/transport.h"

int imuq_transport_send(imuq_transport_t *t, const imuq_can_frame_t *f, uint64_t ts_us)
{
    if (t == NULL || t->ops == NULL || t->ops->send == NULL) {
        if (t != NULL) {
            (void)snprintf(t->err, sizeof t->err, "transport is closed or cannot send");
        }
        return IMUQ_TR_ERROR;
    }
    if (f == NULL || !imuq_can_frame_valid(f)) {
        (void)snprintf(t->err, sizeof t->err, "invalid frame (id, extended flag or length)");
        return IMUQ_TR_ERROR;
    }
    return t->ops->send(t, f, ts_us);
}

int imuq_transport_recv(imuq_transport_t *t, imuq_can_frame_t *f, uint64_t *ts_us,
                        int timeout_ms)
{
    uint64_t ts_dummy = 0U;
    if (t == NULL || t->ops == NULL || t->ops->recv == NULL || f == NULL) {
        if (t != NULL) {
            (void)snprintf(t->err, sizeof t->err, "transport is closed or cannot receive");
        }
        return IMUQ_TR_ERROR;
    }
    return t->ops->recv(t, f, (ts_us != NULL) ? ts_us : &ts_dummy, timeout_ms);
}

void imuq_transport_close(imuq_transport_t *t)
{
    if (t == NULL) {
        return;
    }
    if (t->ops != NULL && t->ops->close != NULL) {
        t->ops->close(t);
    }
    t->ops = NULL;
}

uint8_t imuq_can_len_to_dlc(uint8_t len)
{
    static const uint8_t fd_lens[7] = {12U, 16U, 20U, 24U, 32U, 48U, 64U};
    uint8_t i;
    if (len <= 8U) {
        return len;
    }
    for (i = 0U; i < 7U; ++i) {
        if (len <= fd_lens[i]) {
            return (uint8_t)(9U + i);
        }
    }
    return 15U;
}

uint8_t imuq_can_dlc_to_len(uint8_t dlc)
{
    static const uint8_t lens[16] = {0U, 1U, 2U, 3U, 4U, 5U, 6U, 7U,
                                     8U, 12U, 16U, 20U, 24U, 32U, 48U, 64U};
    return lens[dlc & 15U];
}

bool imuq_can_frame_valid(const imuq_can_frame_t *f)
{
    if (f == NULL) {
        return false;
    }
    if (f->id > (f->extended ? 0x1FFFFFFFUL : 0x7FFUL)) {
        return false;
    }
    if (!f->fd) {
        return f->len <= 8U;
    }
    return f->len <= 64U && imuq_can_dlc_to_len(imuq_can_len_to_dlc(f->len)) == f->len;
}

/* ---- in-memory bus ---------------------------------------------------------------------- */

void imuq_mem_bus_init(imuq_mem_bus_t *bus, imuq_can_frame_t *frames, uint64_t *ts_us,
                       size_t capacity)
{
    bus->frames = frames;
    bus->ts_us = ts_us;
    bus->capacity = (frames != NULL && ts_us != NULL) ? capacity : 0U;
    bus->head = 0U;
    bus->count = 0U;
}

static int mem_send(imuq_transport_t *t, const imuq_can_frame_t *f, uint64_t ts_us)
{
    imuq_mem_bus_t *b = t->bus;
    size_t slot;
    if (b->count >= b->capacity) {
        ++t->dropped;
        (void)snprintf(t->err, sizeof t->err, "memory bus full (%zu frames)", b->capacity);
        return IMUQ_TR_DROPPED;
    }
    slot = (b->head + b->count) % b->capacity;
    b->frames[slot] = *f;
    b->ts_us[slot] = ts_us;
    ++b->count;
    ++t->sent;
    return IMUQ_TR_OK;
}

static int mem_recv(imuq_transport_t *t, imuq_can_frame_t *f, uint64_t *ts_us, int timeout_ms)
{
    imuq_mem_bus_t *b = t->bus;
    (void)timeout_ms;
    if (b->count == 0U) {
        return IMUQ_TR_END;
    }
    *f = b->frames[b->head];
    *ts_us = b->ts_us[b->head];
    b->head = (b->head + 1U) % b->capacity;
    --b->count;
    ++t->received;
    return IMUQ_TR_OK;
}

static const imuq_transport_ops_t k_mem_ops = {mem_send, mem_recv, NULL};

int imuq_mem_open(imuq_transport_t *t, imuq_mem_bus_t *bus)
{
    memset(t, 0, sizeof *t);
    t->fd = -1;
    t->kind = "mem";
    if (bus == NULL || bus->capacity == 0U) {
        (void)snprintf(t->err, sizeof t->err, "memory bus has no storage");
        return IMUQ_TR_ERROR;
    }
    t->bus = bus;
    t->ops = &k_mem_ops;
    return IMUQ_TR_OK;
}
