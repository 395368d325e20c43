/* host_sim/qemu: the real SocketCAN round trip of `make test-socketcan`.
 *
 * As PID 1 of a QEMU-booted Debian kernel (static binary /init of our initramfs) it mounts
 * /proc and /dev, loads can-dev, can, can-raw and vcan with finit_module(2), creates vcan0
 * over rtnetlink, runs the round trip and reports the result through QEMU's isa-debug-exit
 * port (0xf4: QEMU exits with status 2*v+1, so 1 means pass) and powers off.
 * On a host that has AF_CAN and a vcan0 it runs the same round trip as an ordinary program
 * (exit status 0 = pass).
 *
 * The round trip, for classic CAN, CAN FD (vcan0's MTU set to 72), and once per other protocol
 * (classic: --protocol dronecan, --protocol canopen --autostart, imuq-canrx --protocol the same):
 *   candump -L vcan0 > candump.log        (if candump is present)
 *   imuq-canrx --can vcan0 --strict --timeout 3 --dump rx.log
 *   imuq-sim --can vcan0 [--fd] --duration D --realtime --log sim.log
 * then checks: imuq-sim and imuq-canrx exit 0 (--strict: every frame validated, no CRC error,
 * no lost frame), and the frames that imuq-canrx and candump saw on the bus are, in order and
 * byte for byte, the frames imuq-sim logged.
 *
 * Usage (host mode): imuq-socketcan-check [--bin DIR] [--candump PATH] [--iface IF]
 *                    [--work DIR] [--duration S] */
#define _DEFAULT_SOURCE

#include <errno.h>
#include <fcntl.h>
#include <net/if.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/mount.h>
#include <sys/reboot.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/time.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <linux/if_link.h>
#include <linux/netlink.h>
#include <linux/rtnetlink.h>

#if defined(__x86_64__) || defined(__i386__)
#include <sys/io.h>
#define HAVE_IOPORT 1
#else
#define HAVE_IOPORT 0
#endif

typedef struct check_config {
    const char *bin_dir;
    const char *candump;
    const char *iface;
    const char *work;
    const char *duration;
} check_config_t;

static void say(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;

static void say(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    printf("socketcan-check: ");
    vprintf(fmt, ap);
    printf("\n");
    (void)fflush(stdout);
    va_end(ap);
}

/* ---- PID 1 duties -------------------------------------------------------------------- */

static int load_module(const char *path)
{
    int fd = open(path, O_RDONLY | O_CLOEXEC);
    long rc;
    if (fd < 0) {
        say("cannot open %s: %s", path, strerror(errno));
        return -1;
    }
    rc = syscall(SYS_finit_module, fd, "", 0);
    close(fd);
    if (rc != 0 && errno != EEXIST) {
        say("finit_module %s: %s", path, strerror(errno));
        return -1;
    }
    return 0;
}

static void nl_put_attr(char *buf, size_t *off, unsigned short type, const void *data,
                        size_t len)
{
    struct rtattr *rta = (struct rtattr *)(void *)(buf + *off);
    rta->rta_type = type;
    rta->rta_len = (unsigned short)RTA_LENGTH(len);
    if (len > 0U) {
        memcpy(RTA_DATA(rta), data, len);
    }
    *off += RTA_ALIGN(rta->rta_len);
}

/* ip link add dev IFACE type vcan, over rtnetlink. */
static int create_vcan(const char *iface)
{
    union {
        char buf[512];
        struct nlmsghdr align;
    } u;
    struct nlmsghdr *nh = &u.align;
    struct ifinfomsg *ifi;
    struct rtattr *linkinfo;
    size_t off;
    int fd;
    ssize_t n;
    struct sockaddr_nl sa;

    memset(&u, 0, sizeof u);
    nh->nlmsg_type = RTM_NEWLINK;
    nh->nlmsg_flags = NLM_F_REQUEST | NLM_F_CREATE | NLM_F_EXCL | NLM_F_ACK;
    nh->nlmsg_seq = 1U;
    off = NLMSG_LENGTH(sizeof(struct ifinfomsg));
    ifi = (struct ifinfomsg *)NLMSG_DATA(nh);
    ifi->ifi_family = AF_UNSPEC;
    nl_put_attr(u.buf, &off, IFLA_IFNAME, iface, strlen(iface) + 1U);
    linkinfo = (struct rtattr *)(void *)(u.buf + off);
    nl_put_attr(u.buf, &off, IFLA_LINKINFO, NULL, 0U);
    nl_put_attr(u.buf, &off, IFLA_INFO_KIND, "vcan", 4U);
    linkinfo->rta_len = (unsigned short)((u.buf + off) - (char *)linkinfo);
    nh->nlmsg_len = (unsigned int)off;

    fd = socket(AF_NETLINK, SOCK_RAW | SOCK_CLOEXEC, NETLINK_ROUTE);
    if (fd < 0) {
        say("netlink socket: %s", strerror(errno));
        return -1;
    }
    memset(&sa, 0, sizeof sa);
    sa.nl_family = AF_NETLINK;
    if (sendto(fd, u.buf, off, 0, (struct sockaddr *)&sa, sizeof sa) < 0) {
        say("netlink send: %s", strerror(errno));
        close(fd);
        return -1;
    }
    n = recv(fd, u.buf, sizeof u.buf, 0);
    close(fd);
    if (n < (ssize_t)NLMSG_LENGTH(sizeof(struct nlmsgerr)) || nh->nlmsg_type != NLMSG_ERROR) {
        say("netlink: unexpected answer");
        return -1;
    }
    {
        const struct nlmsgerr *e = (const struct nlmsgerr *)NLMSG_DATA(nh);
        if (e->error != 0) {
            say("creating %s: %s", iface, strerror(-e->error));
            return -1;
        }
    }
    return 0;
}

/* ip link set IFACE [down] mtu MTU up */
static int set_link(const char *iface, int mtu)
{
    struct ifreq ifr;
    int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    int rc = 0;
    if (fd < 0) {
        say("socket(AF_INET): %s", strerror(errno));
        return -1;
    }
    memset(&ifr, 0, sizeof ifr);
    strncpy(ifr.ifr_name, iface, IFNAMSIZ - 1);
    if (ioctl(fd, SIOCGIFFLAGS, &ifr) != 0) {
        say("SIOCGIFFLAGS %s: %s", iface, strerror(errno));
        close(fd);
        return -1;
    }
    {
        /* already up with this MTU (e.g. a host's vcan0 and we are not root): nothing to do */
        struct ifreq m = ifr;
        if ((ifr.ifr_flags & IFF_UP) != 0 && ioctl(fd, SIOCGIFMTU, &m) == 0 && m.ifr_mtu == mtu) {
            close(fd);
            return 0;
        }
    }
    ifr.ifr_flags = (short)(ifr.ifr_flags & ~IFF_UP);
    if (ioctl(fd, SIOCSIFFLAGS, &ifr) != 0) {
        rc = -1;
    }
    ifr.ifr_mtu = mtu;
    if (rc == 0 && ioctl(fd, SIOCSIFMTU, &ifr) != 0) {
        say("SIOCSIFMTU %s: %s", iface, strerror(errno));
        rc = -1;
    }
    if (rc == 0 && ioctl(fd, SIOCGIFFLAGS, &ifr) == 0) {
        ifr.ifr_flags = (short)(ifr.ifr_flags | IFF_UP);
        if (ioctl(fd, SIOCSIFFLAGS, &ifr) != 0) {
            say("SIOCSIFFLAGS up %s: %s", iface, strerror(errno));
            rc = -1;
        }
    }
    close(fd);
    return rc;
}

static int pid1_setup(const char *iface)
{
    static const char *const mods[] = {
        "/lib/modules/can-dev.ko", "/lib/modules/can.ko", "/lib/modules/can-raw.ko",
        "/lib/modules/vcan.ko", NULL};
    size_t i;
    (void)mkdir("/proc", 0755);
    (void)mkdir("/dev", 0755);
    (void)mkdir("/tmp", 01777);
    (void)mount("proc", "/proc", "proc", 0, NULL);
    (void)mount("devtmpfs", "/dev", "devtmpfs", 0, NULL);
    (void)mount("tmpfs", "/tmp", "tmpfs", 0, NULL);
    for (i = 0U; mods[i] != NULL; ++i) {
        if (load_module(mods[i]) != 0) {
            return 10;
        }
    }
    say("modules loaded: can-dev, can, can-raw, vcan");
    if (create_vcan(iface) != 0) {
        return 11;
    }
    say("%s created", iface);
    return 0;
}

static void pid1_report(int code)
{
    /* QEMU's isa-debug-exit: writing v makes QEMU exit with status 2v+1. */
#if HAVE_IOPORT
    if (ioperm(0xf4, 1, 1) == 0) {
        outb((unsigned char)code, 0xf4);
    }
#endif
    sync();
    (void)reboot(RB_POWER_OFF);
    for (;;) {
        pause();
    }
}

/* ---- the round trip -------------------------------------------------------------------- */

static pid_t spawn(char *const argv[], const char *out_path)
{
    pid_t pid = fork();
    if (pid == 0) {
        if (out_path != NULL) {
            int fd = open(out_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (fd >= 0) {
                (void)dup2(fd, 1);
                close(fd);
            }
        }
        execv(argv[0], argv);
        (void)fprintf(stderr, "socketcan-check: cannot run %s: %s\n", argv[0], strerror(errno));
        _exit(127);
    }
    return pid;
}

static int wait_status(pid_t pid)
{
    int st = 0;
    while (waitpid(pid, &st, 0) < 0) {
        if (errno != EINTR) {
            return -1;
        }
    }
    if (WIFEXITED(st)) {
        return WEXITSTATUS(st);
    }
    return 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
}

static void sleep_ms(long ms)
{
    struct timespec ts;
    ts.tv_sec = ms / 1000L;
    ts.tv_nsec = (ms % 1000L) * 1000000L;
    while (nanosleep(&ts, &ts) != 0 && errno == EINTR) {
    }
}

/* Frame part ("ID#DATA") of each line of a candump -L log, appended to *buf; returns count. */
static long read_frames(const char *path, char **buf, size_t *len)
{
    FILE *f = fopen(path, "r");
    char line[512];
    long count = 0;
    size_t cap = 0U;
    *buf = NULL;
    *len = 0U;
    if (f == NULL) {
        return -1;
    }
    while (fgets(line, sizeof line, f) != NULL) {
        char *p = strchr(line, ')');
        char *frame;
        size_t n;
        if (p == NULL || p[1] == '\0') {
            continue;
        }
        p = strchr(p + 2, ' '); /* after the interface name */
        if (p == NULL) {
            continue;
        }
        frame = p + 1;
        n = strcspn(frame, " \r\n");
        if (*buf == NULL || *len + n + 2U > cap) {
            char *nb;
            cap = (cap + n + 2U) * 2U;
            nb = realloc(*buf, cap);
            if (nb == NULL) {
                (void)fclose(f);
                return -1;
            }
            *buf = nb;
        }
        memcpy(*buf + *len, frame, n);
        {
            /* CAN FD "ID##F...": since Linux 6.0 the kernel reports CANFD_FDF (0x4) in the
             * flags nibble of every FD frame; imuq-sim logs 0 (FDF is implied by "##").
             * Compare the flags without FDF. */
            char *hh = strstr(*buf + *len, "##");
            if (hh != NULL && hh < *buf + *len + n && hh[2] != '\0') {
                static const char hex[] = "0123456789ABCDEF";
                const char *d = strchr(hex, hh[2]);
                if (d != NULL && *d != '\0') {
                    hh[2] = hex[(d - hex) & ~4];
                }
            }
        }
        *len += n;
        (*buf)[(*len)++] = '\n';
        (*buf)[*len] = '\0';
        ++count;
    }
    (void)fclose(f); /* opened for reading: nothing to lose */
    return count;
}

/* The raw first candump line of an FD log (the first line for a classic one): shows the
 * kernel's flags nibble. expected is the frame list imuq-sim logged (may be NULL). */
static void show_candump_line(const char *path, const char *expected)
{
    const int fd_log = (expected != NULL && strstr(expected, "##") != NULL);
    FILE *f = fopen(path, "r");
    char line[512];
    if (f == NULL) {
        return;
    }
    while (fgets(line, sizeof line, f) != NULL) {
        if (strstr(line, "##") != NULL || !fd_log) {
            printf("  candump line: %s", line);
            break;
        }
    }
    (void)fclose(f);
}

/* The first differing line of two frame lists. */
static void show_first_difference(const char *e, size_t el, const char *a, size_t al)
{
    size_t i = 0U;
    size_t line_start = 0U;
    while (i < el && i < al && e[i] == a[i]) {
        if (e[i] == '\n') {
            line_start = i + 1U;
        }
        ++i;
    }
    printf("  expected: %.*s\n", (int)strcspn(e + line_start, "\n"), e + line_start);
    printf("  actual:   %.*s\n", (int)strcspn(a + line_start, "\n"), a + line_start);
}

static int same_frames(const char *what, const char *expected_path, const char *actual_path)
{
    char *e = NULL;
    char *a = NULL;
    size_t el = 0U;
    size_t al = 0U;
    long ne = read_frames(expected_path, &e, &el);
    long na = read_frames(actual_path, &a, &al);
    int ok = (ne > 0 && na == ne && el == al && memcmp(e, a, el) == 0);
    printf("socketcan-check: %s: %ld frames, imuq-sim logged %ld: %s\n", what, na, ne,
           ok ? "identical" : "MISMATCH");
    if (strstr(what, "candump") != NULL) {
        show_candump_line(actual_path, e);
    }
    if (!ok && e != NULL && a != NULL) {
        show_first_difference(e, el, a, al);
    }
    (void)fflush(stdout);
    free(e);
    free(a);
    return ok ? 0 : -1;
}

/* mode 0: imuq classic, 1: imuq CAN FD, 2: dronecan, 3: canopen. */
// NOLINTNEXTLINE(readability-function-cognitive-complexity): one test scenario with an error exit per system call
static int round_trip(const check_config_t *c, int run)
{
    static const char *const modes[4] = {"classic", "fd", "dronecan", "canopen"};
    const int fd_mode = (run == 1);
    const char *mode = modes[run];
    const char *protocol = (run >= 2) ? mode : NULL;
    char sim[512];
    char rx[512];
    char simlog[512];
    char rxlog[512];
    char dumplog[512];
    char rxout[512];
    char ready[512];
    char *sim_argv[20];
    char *rx_argv[20];
    pid_t rx_pid;
    pid_t cd_pid = -1;
    pid_t sim_pid;
    int rc_sim;
    int rc_rx;
    int i;
    int waited;
    struct stat st;

    (void)snprintf(sim, sizeof sim, "%s/imuq-sim", c->bin_dir);
    (void)snprintf(rx, sizeof rx, "%s/imuq-canrx", c->bin_dir);
    (void)snprintf(simlog, sizeof simlog, "%s/sim-%s.log", c->work, mode);
    (void)snprintf(rxlog, sizeof rxlog, "%s/canrx-%s.log", c->work, mode);
    (void)snprintf(dumplog, sizeof dumplog, "%s/candump-%s.log", c->work, mode);
    (void)snprintf(rxout, sizeof rxout, "%s/canrx-%s.txt", c->work, mode);
    (void)snprintf(ready, sizeof ready, "%s/canrx-%s.ready", c->work, mode);
    (void)unlink(ready);

    printf("socketcan-check: --- %s CAN%s%s%s on %s ---\n", fd_mode ? "" : "classic",
           fd_mode ? " FD" : "", protocol != NULL ? ", protocol " : "",
           protocol != NULL ? protocol : "", c->iface);
    (void)fflush(stdout);
    if (fd_mode ? set_link(c->iface, 72) : set_link(c->iface, 16)) {
        return 20;
    }

    i = 0;
    rx_argv[i++] = rx;
    rx_argv[i++] = (char *)"--can";
    rx_argv[i++] = (char *)c->iface;
    rx_argv[i++] = (char *)"--strict";
    rx_argv[i++] = (char *)"--quiet";
    rx_argv[i++] = (char *)"--timeout";
    rx_argv[i++] = (char *)"3";
    rx_argv[i++] = (char *)"--dump";
    rx_argv[i++] = rxlog;
    rx_argv[i++] = (char *)"--ready-file";
    rx_argv[i++] = ready;
    if (protocol != NULL) {
        rx_argv[i++] = (char *)"--protocol";
        rx_argv[i++] = (char *)protocol;
    }
    rx_argv[i] = NULL;
    rx_pid = spawn(rx_argv, rxout);

    if (c->candump != NULL && access(c->candump, X_OK) == 0) {
        char *cd_argv[4];
        cd_argv[0] = (char *)c->candump;
        cd_argv[1] = (char *)"-L";
        cd_argv[2] = (char *)c->iface;
        cd_argv[3] = NULL;
        cd_pid = spawn(cd_argv, dumplog);
    } else {
        say("candump not available (%s): skipping the candump cross-check",
            c->candump != NULL ? c->candump : "none");
    }
    for (waited = 0; waited < 100 && stat(ready, &st) != 0; ++waited) {
        sleep_ms(100);
    }
    if (waited >= 100) {
        say("imuq-canrx did not get ready");
    }
    sleep_ms(1000); /* candump has no ready signal: give it a moment to bind */

    i = 0;
    sim_argv[i++] = sim;
    sim_argv[i++] = (char *)"--can";
    sim_argv[i++] = (char *)c->iface;
    if (fd_mode) {
        sim_argv[i++] = (char *)"--fd";
    }
    sim_argv[i++] = (char *)"--duration";
    sim_argv[i++] = (char *)c->duration;
    sim_argv[i++] = (char *)"--realtime";
    sim_argv[i++] = (char *)"--log";
    sim_argv[i++] = simlog;
    if (protocol != NULL) {
        sim_argv[i++] = (char *)"--protocol";
        sim_argv[i++] = (char *)protocol;
        if (run == 3) {
            sim_argv[i++] = (char *)"--autostart"; /* no CANopen master on this bus */
        }
    }
    sim_argv[i] = NULL;
    sim_pid = spawn(sim_argv, NULL);
    rc_sim = wait_status(sim_pid);
    rc_rx = wait_status(rx_pid);
    if (cd_pid > 0) {
        sleep_ms(300);
        (void)kill(cd_pid, SIGINT);
        (void)wait_status(cd_pid);
    }
    {
        FILE *f = fopen(rxout, "r");
        if (f != NULL) {
            char line[512];
            while (fgets(line, sizeof line, f) != NULL) {
                printf("  canrx| %s", line);
            }
            (void)fclose(f);
        }
    }
    printf("socketcan-check: imuq-sim exit %d, imuq-canrx --strict exit %d\n", rc_sim, rc_rx);
    (void)fflush(stdout);
    if (rc_sim != 0) {
        return 21;
    }
    if (rc_rx != 0) {
        return 22;
    }
    if (same_frames("imuq-canrx received", simlog, rxlog) != 0) {
        return 23;
    }
    if (cd_pid > 0 && same_frames("candump -L captured", simlog, dumplog) != 0) {
        return 24;
    }
    return 0;
}

int main(int argc, char **argv)
{
    check_config_t c;
    int pid1 = (getpid() == 1);
    int rc = 0;
    int i;
    struct timeval t0;
    struct timeval t1;

    c.bin_dir = "/bin";
    c.candump = "/bin/candump";
    c.iface = "vcan0";
    c.work = "/tmp";
    c.duration = "4";
    for (i = 1; i < argc; ++i) {
        if (i + 1 < argc && strcmp(argv[i], "--bin") == 0) {
            c.bin_dir = argv[++i];
        } else if (i + 1 < argc && strcmp(argv[i], "--candump") == 0) {
            c.candump = argv[++i];
        } else if (i + 1 < argc && strcmp(argv[i], "--iface") == 0) {
            c.iface = argv[++i];
        } else if (i + 1 < argc && strcmp(argv[i], "--work") == 0) {
            c.work = argv[++i];
        } else if (i + 1 < argc && strcmp(argv[i], "--duration") == 0) {
            c.duration = argv[++i];
        } else if (!pid1) {
            (void)fprintf(stderr,
                          "usage: %s [--bin DIR] [--candump PATH] [--iface IF] [--work DIR] "
                          "[--duration S]\n",
                          argv[0]);
            return 2;
        }
    }
    gettimeofday(&t0, NULL);
    if (pid1) {
        rc = pid1_setup(c.iface);
    }
    if (rc == 0) {
        rc = round_trip(&c, 0);
    }
    for (i = 1; i < 4 && rc == 0; ++i) {
        rc = round_trip(&c, i);
    }
    gettimeofday(&t1, NULL);
    printf("socketcan-check: %s (code %d) after %.1f s in the %s\n", rc == 0 ? "PASS" : "FAIL",
           rc, (double)(t1.tv_sec - t0.tv_sec) + (double)(t1.tv_usec - t0.tv_usec) * 1e-6,
           pid1 ? "guest" : "host");
    (void)fflush(stdout);
    if (pid1) {
        pid1_report(rc);
    }
    return rc;
}
