/* host_sim: pcap writer, link type 227 (LINKTYPE_CAN_SOCKETCAN).
 * Layout of each packet: the SocketCAN can_frame / canfd_frame with the CAN ID in network
 * (big-endian) byte order, as libpcap defines the link type (a little-endian ID would read as
 * error frames). */
#define _POSIX_C_SOURCE 200809L // NOLINT(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): POSIX feature test macro

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "transport/transport.h"

static void put_le32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v & 0xFFU);
    p[1] = (uint8_t)((v >> 8) & 0xFFU);
    p[2] = (uint8_t)((v >> 16) & 0xFFU);
    p[3] = (uint8_t)((v >> 24) & 0xFFU);
}

static void put_le16(uint8_t *p, uint16_t v)
{
    p[0] = (uint8_t)(v & 0xFFU);
    p[1] = (uint8_t)((v >> 8) & 0xFFU);
}

static void put_be32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)((v >> 24) & 0xFFU);
    p[1] = (uint8_t)((v >> 16) & 0xFFU);
    p[2] = (uint8_t)((v >> 8) & 0xFFU);
    p[3] = (uint8_t)(v & 0xFFU);
}

void imuq_pcap_global_header(uint8_t out[IMUQ_PCAP_GLOBAL_HEADER_LEN])
{
    put_le32(out, 0xA1B2C3D4U); /* microsecond timestamps */
    put_le16(out + 4, 2U);
    put_le16(out + 6, 4U);
    put_le32(out + 8, 0U);  /* thiszone */
    put_le32(out + 12, 0U); /* sigfigs */
    put_le32(out + 16, 65535U);
    put_le32(out + 20, IMUQ_PCAP_LINKTYPE_CAN_SOCKETCAN);
}

size_t imuq_pcap_record(uint8_t *out, size_t out_len, const imuq_can_frame_t *f,
                        uint64_t ts_us)
{
    size_t frame_len;
    size_t total;
    uint32_t id;
    if (out == NULL || f == NULL || !imuq_can_frame_valid(f)) {
        return 0U;
    }
    frame_len = f->fd ? 72U : 16U;
    total = IMUQ_PCAP_RECORD_HEADER_LEN + frame_len;
    if (out_len < total) {
        return 0U;
    }
    memset(out, 0, total);
    put_le32(out, (uint32_t)(ts_us / 1000000U));
    put_le32(out + 4, (uint32_t)(ts_us % 1000000U));
    put_le32(out + 8, (uint32_t)frame_len);
    put_le32(out + 12, (uint32_t)frame_len);
    id = f->id | (f->extended ? 0x80000000U : 0U);
    put_be32(out + 16, id);
    out[20] = f->len;
    out[21] = f->fd ? 0x04U : 0x00U; /* CANFD_FDF */
    memcpy(out + 24, f->data, f->len);
    return total;
}

static int pcap_send(imuq_transport_t *t, const imuq_can_frame_t *f, uint64_t ts_us)
{
    uint8_t rec[IMUQ_PCAP_RECORD_HEADER_LEN + 72U];
    size_t n = imuq_pcap_record(rec, sizeof rec, f, ts_us);
    if (n == 0U) {
        (void)snprintf(t->err, sizeof t->err, "cannot encode frame");
        return IMUQ_TR_ERROR;
    }
    if (fwrite(rec, 1U, n, t->file) != n) {
        (void)snprintf(t->err, sizeof t->err, "%s: write failed: %s", t->path, strerror(errno));
        return IMUQ_TR_ERROR;
    }
    ++t->sent;
    return IMUQ_TR_OK;
}

static void pcap_close(imuq_transport_t *t)
{
    if (t->file != NULL) {
        (void)fclose(t->file);
        t->file = NULL;
    }
}

static const imuq_transport_ops_t k_pcap_ops = {pcap_send, NULL, pcap_close};

int imuq_pcap_open_write(imuq_transport_t *t, const char *path)
{
    uint8_t hdr[IMUQ_PCAP_GLOBAL_HEADER_LEN];
    memset(t, 0, sizeof *t);
    t->fd = -1;
    t->kind = "pcap";
    if (path == NULL) {
        (void)snprintf(t->err, sizeof t->err, "no pcap file name");
        return IMUQ_TR_ERROR;
    }
    (void)snprintf(t->path, sizeof t->path, "%s", path);
    t->file = fopen(path, "wb");
    if (t->file == NULL) {
        (void)snprintf(t->err, sizeof t->err, "%s: cannot create: %s", path, strerror(errno));
        return IMUQ_TR_ERROR;
    }
    t->own_file = true;
    imuq_pcap_global_header(hdr);
    if (fwrite(hdr, 1U, sizeof hdr, t->file) != sizeof hdr) {
        (void)snprintf(t->err, sizeof t->err, "%s: write failed: %s", path, strerror(errno));
        (void)fclose(t->file);
        t->file = NULL;
        return IMUQ_TR_ERROR;
    }
    t->ops = &k_pcap_ops;
    return IMUQ_TR_OK;
}
