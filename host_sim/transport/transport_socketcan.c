/* host_sim: Linux SocketCAN transport (PF_CAN, SOCK_RAW, CAN_RAW). */
#define _DEFAULT_SOURCE // NOLINT(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): POSIX feature test macro

#include <errno.h>
#include <net/if.h>
#include <poll.h>
#include <stdio.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <linux/can.h>
#include <linux/can/raw.h>

#include "transport/transport.h"

#define K_NO_AF_CAN "SocketCAN unavailable: this kernel has no AF_CAN support"

bool imuq_socketcan_available(char *reason, size_t reason_len)
{
    int s = socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
    if (s < 0) {
        if (reason != NULL && reason_len > 0U) {
            if (errno == EAFNOSUPPORT || errno == EPROTONOSUPPORT) {
                (void)snprintf(reason, reason_len, "%s", K_NO_AF_CAN);
            } else {
                (void)snprintf(reason, reason_len, "SocketCAN unavailable: socket(PF_CAN): %s",
                               strerror(errno));
            }
        }
        return false;
    }
    (void)close(s);
    return true;
}

static uint64_t now_us(void)
{
    struct timespec ts;
    (void)clock_gettime(CLOCK_REALTIME, &ts);
    return (uint64_t)ts.tv_sec * 1000000U + (uint64_t)ts.tv_nsec / 1000U;
}

static int sc_send(imuq_transport_t *t, const imuq_can_frame_t *f, uint64_t ts_us)
{
    struct canfd_frame fr;
    size_t mtu;
    int attempt;
    (void)ts_us;
    if (f->fd && !t->fd_frames) {
        (void)snprintf(t->err, sizeof t->err, "%s: CAN FD frame on a socket opened without FD",
                       t->iface);
        return IMUQ_TR_ERROR;
    }
    memset(&fr, 0, sizeof fr);
    fr.can_id = f->id | (f->extended ? CAN_EFF_FLAG : 0U);
    fr.len = f->len;
    memcpy(fr.data, f->data, f->len);
    mtu = f->fd ? CANFD_MTU : CAN_MTU; /* classic: struct can_frame is the prefix */
    for (attempt = 0; attempt <= IMUQ_SOCKETCAN_RETRIES; ++attempt) {
        ssize_t n = write(t->fd, &fr, mtu);
        if (n == (ssize_t)mtu) {
            ++t->sent;
            return IMUQ_TR_OK;
        }
        if (n >= 0) {
            (void)snprintf(t->err, sizeof t->err, "%s: short write: %zd of %zu bytes", t->iface,
                           n, mtu);
            return IMUQ_TR_ERROR;
        }
        if (errno == EINTR) {
            continue;
        }
        if (errno != ENOBUFS && errno != EAGAIN) {
            (void)snprintf(t->err, sizeof t->err, "%s: write: %s", t->iface, strerror(errno));
            return IMUQ_TR_ERROR;
        }
        /* The interface queue is full: wait for room, then retry (bounded). */
        {
            struct pollfd p;
            p.fd = t->fd;
            p.events = POLLOUT;
            p.revents = 0;
            (void)poll(&p, 1U, 10);
        }
        ++t->retries;
    }
    ++t->dropped;
    (void)snprintf(t->err, sizeof t->err, "%s: frame dropped: no buffer space after %d retries",
                   t->iface, IMUQ_SOCKETCAN_RETRIES);
    return IMUQ_TR_DROPPED;
}

/* Waits until the socket is readable: 1 readable, 0 timeout, -1 error (message in t->err). */
static int wait_readable(imuq_transport_t *t, int timeout_ms)
{
    for (;;) {
        struct pollfd p;
        int pr;
        p.fd = t->fd;
        p.events = POLLIN;
        p.revents = 0;
        pr = poll(&p, 1U, timeout_ms);
        if (pr >= 0) {
            return (pr > 0) ? 1 : 0;
        }
        if (errno != EINTR) {
            (void)snprintf(t->err, sizeof t->err, "%s: poll: %s", t->iface, strerror(errno));
            return -1;
        }
    }
}

static void from_kernel_frame(const struct canfd_frame *fr, bool fd, imuq_can_frame_t *f)
{
    uint8_t max = fd ? 64U : 8U;
    memset(f, 0, sizeof *f);
    f->extended = (fr->can_id & CAN_EFF_FLAG) != 0U;
    f->id = fr->can_id & (f->extended ? CAN_EFF_MASK : CAN_SFF_MASK);
    f->fd = fd;
    f->len = (fr->len <= max) ? fr->len : max;
    memcpy(f->data, fr->data, f->len);
}

static int sc_recv(imuq_transport_t *t, imuq_can_frame_t *f, uint64_t *ts_us, int timeout_ms)
{
    for (;;) {
        struct canfd_frame fr;
        ssize_t n;
        int w = wait_readable(t, timeout_ms);
        if (w <= 0) {
            return (w == 0) ? IMUQ_TR_TIMEOUT : IMUQ_TR_ERROR;
        }
        n = read(t->fd, &fr, sizeof fr);
        if (n < 0 && (errno == EINTR || errno == EAGAIN)) {
            continue;
        }
        if (n < 0) {
            (void)snprintf(t->err, sizeof t->err, "%s: read: %s", t->iface, strerror(errno));
            return IMUQ_TR_ERROR;
        }
        if (n != (ssize_t)CAN_MTU && n != (ssize_t)CANFD_MTU) {
            (void)snprintf(t->err, sizeof t->err, "%s: read %zd bytes, not a CAN frame",
                           t->iface, n);
            return IMUQ_TR_ERROR;
        }
        if ((fr.can_id & (CAN_ERR_FLAG | CAN_RTR_FLAG)) != 0U) {
            continue; /* error and remote frames carry no imuq message */
        }
        from_kernel_frame(&fr, n == (ssize_t)CANFD_MTU, f);
        *ts_us = now_us();
        ++t->received;
        return IMUQ_TR_OK;
    }
}

static void sc_close(imuq_transport_t *t)
{
    if (t->fd >= 0) {
        (void)close(t->fd);
        t->fd = -1;
    }
}

static const imuq_transport_ops_t k_sc_ops = {sc_send, sc_recv, sc_close};

int imuq_socketcan_open(imuq_transport_t *t, const char *iface, bool fd_frames)
{
    struct sockaddr_can addr;
    struct ifreq ifr;
    unsigned int index;
    int s;
    int rcvbuf = 4 * 1024 * 1024;

    memset(t, 0, sizeof *t);
    t->fd = -1;
    t->kind = "socketcan";
    if (iface == NULL || iface[0] == '\0' || strlen(iface) >= IFNAMSIZ) {
        (void)snprintf(t->err, sizeof t->err, "bad interface name");
        return IMUQ_TR_ERROR;
    }
    (void)snprintf(t->iface, sizeof t->iface, "%s", iface);
    s = socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
    if (s < 0) {
        if (errno == EAFNOSUPPORT || errno == EPROTONOSUPPORT) {
            (void)snprintf(t->err, sizeof t->err, "%s", K_NO_AF_CAN);
        } else {
            (void)snprintf(t->err, sizeof t->err, "SocketCAN: socket(PF_CAN): %s",
                           strerror(errno));
        }
        return IMUQ_TR_ERROR;
    }
    index = if_nametoindex(iface);
    if (index == 0U) {
        (void)snprintf(t->err, sizeof t->err,
                       "interface %s not found \xE2\x80\x94 create it with: ip link add dev %s "
                       "type vcan && ip link set up %s",
                       iface, iface, iface);
        (void)close(s);
        return IMUQ_TR_ERROR;
    }
    if (fd_frames) {
        int on = 1;
        memset(&ifr, 0, sizeof ifr);
        (void)snprintf(ifr.ifr_name, sizeof ifr.ifr_name, "%s", iface);
        if (ioctl(s, SIOCGIFMTU, &ifr) != 0) {
            (void)snprintf(t->err, sizeof t->err, "%s: SIOCGIFMTU: %s", iface, strerror(errno));
            (void)close(s);
            return IMUQ_TR_ERROR;
        }
        if (ifr.ifr_mtu != (int)CANFD_MTU) {
            (void)snprintf(t->err, sizeof t->err,
                           "interface %s is not CAN FD capable (MTU %d) \xE2\x80\x94 set it with: "
                           "ip link set %s mtu 72",
                           iface, ifr.ifr_mtu, iface);
            (void)close(s);
            return IMUQ_TR_ERROR;
        }
        if (setsockopt(s, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) != 0) {
            (void)snprintf(t->err, sizeof t->err, "%s: CAN_RAW_FD_FRAMES: %s", iface,
                           strerror(errno));
            (void)close(s);
            return IMUQ_TR_ERROR;
        }
        t->fd_frames = true;
    }
    (void)setsockopt(s, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
    memset(&addr, 0, sizeof addr);
    addr.can_family = AF_CAN;
    addr.can_ifindex = (int)index;
    if (bind(s, (struct sockaddr *)&addr, sizeof addr) != 0) {
        (void)snprintf(t->err, sizeof t->err, "%s: bind: %s", iface, strerror(errno));
        (void)close(s);
        return IMUQ_TR_ERROR;
    }
    t->fd = s;
    t->ops = &k_sc_ops;
    return IMUQ_TR_OK;
}
