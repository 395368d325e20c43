/* imuq-canrx: receives imuq CAN frames (SocketCAN or a candump -L log), validates and decodes
 * them, prints orientation lines and a summary (see docs/host-sim.md). */
#define _POSIX_C_SOURCE 200809L // NOLINT(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): POSIX feature test macro

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "transport/can_values.h"
#include "imuq/can.h"
#include "imuq/convert_f32.h"
#include "sim/proto_rx.h"
#include "transport/transport.h"

typedef imuq_can_rx_stats_t rx_stats_t;

static void usage(FILE *out)
{
    (void)fprintf(out,
            "usage: imuq-canrx (--can IFACE | --log FILE|-) [options]\n"
            "Decodes imuq CAN frames (docs/can-protocol.md), prints orientation lines and a\n"
            "summary: frames, CRC errors, lost frames, unknown IDs.\n"
            "  --can IFACE        SocketCAN interface (--fd accepted; FD frames always read)\n"
            "  --slcan DEVICE     SLCAN (Lawicel) adapter, e.g. /dev/ttyACM0; pty:LINK creates a\n"
            "                     pseudo-terminal and links its other side as LINK\n"
            "  --bitrate BPS      SLCAN bus bitrate (default 500000)\n"
            "  --log FILE         candump -L log ('-' stdin)\n"
            "  --protocol P       imuq (default), dronecan (reassembles and checks every\n"
            "                     transfer: CRC, toggle, transfer ID; decodes the AHRS messages,\n"
            "                     NodeStatus and GetNodeInfo), canopen (TPDO1..4 with the default\n"
            "                     mapping of docs/imuq.eds, heartbeats; raw values with --values)\n"
            "  --base-id ID       base identifier (default 0x100)\n"
            "  --extended         29-bit identifiers\n"
            "  --node N           accept only node N (default: every node)\n"
            "  --strict           exit status 1 if any frame failed validation (CRC, length,\n"
            "                     counter jump or repeat, unknown ID, malformed log line)\n"
            "  --quiet            no per-frame lines, only the summary\n"
            "  --values           one line per frame with every signal, DBC names and units\n"
            "                     (MSG SIGNAL=value ...; see host_sim/transport/can_values.h)\n"
            "  --every N          print every N-th orientation line (default 1)\n"
            "  --timeout S        live input: stop after S seconds without a frame (default:\n"
            "                     run until interrupted)\n"
            "  --count N          stop after N frames\n"
            "  --dump FILE        also write every received frame as a candump -L log\n"
            "  --ready-file FILE  create FILE once listening (for scripts)\n");
}

static int parse_u(const char *s, unsigned long max, unsigned long *out)
{
    char *end = NULL;
    unsigned long v;
    if (s == NULL || *s == '\0' || *s == '-') {
        return -1;
    }
    v = strtoul(s, &end, 0);
    if (end == NULL || *end != '\0' || v > max) {
        return -1;
    }
    *out = v;
    return 0;
}

static const char *msg_short(imuq_can_msg_t m)
{
    return imuq_can_msg_name(m);
}

static void print_orientation(const imuq_can_rx_result_t *r, const imuq_can_values_t *v,
                              uint64_t ts_us)
{
    imuq_euler_f32_t e;
    (void)imuq_quat_to_euler_f32(v->quat, &e);
    (void)printf("(%llu.%06llu) node %u %-13s q = [% .4f % .4f % .4f % .4f]  rpy = [% 8.2f % 8.2f "
           "% 8.2f] deg\n",
           (unsigned long long)(ts_us / 1000000U), (unsigned long long)(ts_us % 1000000U),
           (unsigned)r->node_id, msg_short(r->msg), (double)v->quat.w, (double)v->quat.x,
           (double)v->quat.y, (double)v->quat.z, (double)e.roll * 57.29577951308232,
           (double)e.pitch * 57.29577951308232, (double)e.yaw * 57.29577951308232);
}

static void print_summary(const rx_stats_t *s, const char *source)
{
    size_t m;
    (void)printf("imuq-canrx summary (%s)\n", source);
    (void)printf("  frames            %llu (%llu valid)\n", s->frames, s->ok);
    for (m = 0U; m < IMUQ_CAN_MSG_COUNT; ++m) {
        if (s->per_msg[m] > 0U) {
            (void)printf("    %-14s  %6llu\n", imuq_can_msg_name((imuq_can_msg_t)m), s->per_msg[m]);
        }
    }
    (void)printf("  CRC errors        %llu\n", s->crc_errors);
    (void)printf("  lost frames       %llu (%llu counter jumps, %llu repeated)\n", s->lost_frames,
           s->counter_jumps, s->repeated);
    (void)printf("  unknown IDs       %llu\n", s->unknown_ids);
    (void)printf("  length errors     %llu\n", s->length_errors);
    if (s->malformed_lines > 0U) {
        (void)printf("  malformed lines   %llu\n", s->malformed_lines);
    }
    if (s->degenerate + s->not_finite > 0U) {
        (void)printf("  bad values        %llu degenerate, %llu non-finite\n", s->degenerate,
               s->not_finite);
    }
}

typedef struct rx_opts {
    const char *can_iface;
    const char *slcan_dev;
    unsigned long bitrate;
    const char *log_path;
    const char *dump_path;
    const char *ready_path;
    bool strict;
    bool quiet;
    bool values;
    unsigned long every;
    unsigned long count_limit;
    double timeout_s;
    imuq_can_rx_config_t rcfg;
    imuq_sim_protocol_t protocol;
    imuq_proto_rx_t *prx; /* protocol != imuq */
} rx_opts_t;

static bool parse_flag(rx_opts_t *o, const char *a)
{
    const struct {
        const char *name;
        bool *target;
    } flags[] = {
        {"--strict", &o->strict},
        {"--quiet", &o->quiet},
        {"--values", &o->values},
        {"--extended", &o->rcfg.extended},
    };
    size_t k;
    if (strcmp(a, "--fd") == 0) {
        return true; /* FD frames are always accepted; kept for symmetry with imuq-sim */
    }
    for (k = 0U; k < sizeof flags / sizeof flags[0]; ++k) {
        if (strcmp(a, flags[k].name) == 0) {
            *flags[k].target = true;
            return true;
        }
    }
    return false;
}

static bool parse_string(rx_opts_t *o, const char *a, const char *v)
{
    const struct {
        const char *name;
        const char **target;
    } strs[] = {
        {"--can", &o->can_iface},
        {"--slcan", &o->slcan_dev},
        {"--log", &o->log_path},
        {"--dump", &o->dump_path},
        {"--ready-file", &o->ready_path},
    };
    size_t k;
    for (k = 0U; k < sizeof strs / sizeof strs[0]; ++k) {
        if (strcmp(a, strs[k].name) == 0) {
            *strs[k].target = v;
            return true;
        }
    }
    return false;
}

/* Options with a number: true when a was one with a good value. */
static bool parse_number(rx_opts_t *o, const char *a, const char *v)
{
    unsigned long u = 0U;
    if (strcmp(a, "--bitrate") == 0 && parse_u(v, 1000000U, &u) == 0) {
        o->bitrate = u;
        return true;
    }
    if (strcmp(a, "--protocol") == 0) {
        return imuq_sim_protocol_parse(v, &o->protocol) == 0;
    }
    if (strcmp(a, "--timeout") == 0) {
        char *end = NULL;
        o->timeout_s = strtod(v, &end);
        return end != v && *end == '\0' && o->timeout_s > 0.0 && o->timeout_s <= 86400.0;
    }
    if (strcmp(a, "--base-id") == 0 && parse_u(v, IMUQ_CAN_MAX_EXT_ID, &u) == 0) {
        o->rcfg.base_id = (uint32_t)u;
        return true;
    }
    if (strcmp(a, "--node") == 0 && parse_u(v, IMUQ_CAN_MAX_NODE, &u) == 0) {
        o->rcfg.node_mask = (uint16_t)(1U << u);
        return true;
    }
    if (strcmp(a, "--every") == 0 && parse_u(v, 1000000U, &u) == 0 && u > 0U) {
        o->every = u;
        return true;
    }
    if (strcmp(a, "--count") == 0 && parse_u(v, 0xFFFFFFFFUL, &u) == 0) {
        o->count_limit = u;
        return true;
    }
    return false;
}

/* Returns 0 (run), 2 (usage error, printed) or 3 (help printed). */
static int parse_args(int argc, char **argv, rx_opts_t *o)
{
    int i;
    for (i = 1; i < argc; ++i) {
        const char *a = argv[i];
        const char *v = (i + 1 < argc) ? argv[i + 1] : NULL;
        if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            usage(stdout);
            return 3;
        }
        if (parse_flag(o, a)) {
            continue;
        }
        if (v == NULL) {
            (void)fprintf(stderr, "imuq-canrx: %s needs a value (or is unknown; see --help)\n", a);
            return 2;
        }
        ++i;
        if (!parse_string(o, a, v) && !parse_number(o, a, v)) {
            (void)fprintf(stderr, "imuq-canrx: bad option or value: %s %s (see --help)\n", a, v);
            return 2;
        }
    }
    if ((o->can_iface != NULL) + (o->log_path != NULL) + (o->slcan_dev != NULL) != 1) {
        (void)fprintf(stderr, "imuq-canrx: give exactly one of --can IFACE, --slcan DEVICE or "
                              "--log FILE\n");
        usage(stderr);
        return 2;
    }
    return 0;
}

/* Opens the input (and the dump). Returns 0 or 1 (message printed). */
static int open_io(const rx_opts_t *o, imuq_transport_t *in, imuq_transport_t *dump,
                   bool *have_dump)
{
    *have_dump = false;
    if (o->slcan_dev != NULL) {
        if (imuq_slcan_open(in, o->slcan_dev, (uint32_t)o->bitrate) != IMUQ_TR_OK) {
            (void)fprintf(stderr, "imuq-canrx: %s\n", in->err);
            return 1;
        }
    } else if (o->can_iface != NULL) {
        /* FD first; an interface without FD (MTU 16) still carries the classic messages */
        if (imuq_socketcan_open(in, o->can_iface, true) != IMUQ_TR_OK &&
            (strstr(in->err, "not CAN FD capable") == NULL ||
             imuq_socketcan_open(in, o->can_iface, false) != IMUQ_TR_OK)) {
            (void)fprintf(stderr, "imuq-canrx: %s\n", in->err);
            return 1;
        }
    } else if (imuq_candump_open_read(in, o->log_path) != IMUQ_TR_OK) {
        (void)fprintf(stderr, "imuq-canrx: %s\n", in->err);
        return 1;
    }
    if (o->dump_path != NULL) {
        if (imuq_candump_open_write(dump, o->dump_path,
                                    o->can_iface != NULL ? o->can_iface : "vcan0") != IMUQ_TR_OK) {
            (void)fprintf(stderr, "imuq-canrx: %s\n", dump->err);
            imuq_transport_close(in);
            return 1;
        }
        *have_dump = true;
    }
    if (o->ready_path != NULL) {
        FILE *f = fopen(o->ready_path, "w");
        if (f != NULL) {
            (void)fclose(f);
        }
    }
    return 0;
}

static void report_bad_frame(const rx_stats_t *st, const imuq_can_frame_t *f, imuq_status_t s,
                             const imuq_can_rx_result_t *r)
{
    (void)fprintf(stderr, "imuq-canrx: frame %llu (ID 0x%lX): %s", st->frames,
                  (unsigned long)f->id, imuq_status_str(s));
    if (r->repeated) {
        (void)fprintf(stderr, " (repeated)");
    } else if (r->lost > 0U) {
        (void)fprintf(stderr, " (%lu lost)", (unsigned long)r->lost);
    } else {
        /* counter as expected */
    }
    (void)fputc('\n', stderr);
}

/* Decodes, counts and prints one frame. */
static void handle_frame(const rx_opts_t *o, imuq_can_rx_t *rx, rx_stats_t *st,
                         unsigned long long *printed, const imuq_can_frame_t *f, uint64_t ts)
{
    imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_rx_result_t r;
    imuq_status_t s;
    memset(&r, 0, sizeof r);
    s = imuq_can_rx_decode(rx, f, &v, &r);
    imuq_can_rx_stats_add(st, s, &r);
    if (o->values) {
        char line[IMUQ_CAN_VALUES_LINE_MAX];
        if (imuq_can_format_decoded(f, s, &v, &r, line, sizeof line) > 0U) {
            (void)printf("%s\n", line);
        }
    }
    if (r.decoded && !o->quiet && !o->values &&
        (r.msg == IMUQ_CAN_MSG_QUAT || r.msg == IMUQ_CAN_MSG_FD_STATE)) {
        if (*printed % o->every == 0U) {
            print_orientation(&r, &v, ts);
        }
        ++*printed;
    }
    if (!o->quiet && s != IMUQ_OK) {
        report_bad_frame(st, f, s, &r);
    }
}

/* Receives until the end of the input, a timeout, an error or --count. */
static void receive_all(const rx_opts_t *o, imuq_can_rx_t *rx, imuq_transport_t *in,
                        imuq_transport_t *dump, rx_stats_t *st)
{
    unsigned long long printed = 0U;
    int timeout_ms = (o->timeout_s > 0.0) ? (int)(o->timeout_s * 1000.0) : -1;
    for (;;) {
        imuq_can_frame_t f;
        uint64_t ts = 0U;
        int rc = imuq_transport_recv(in, &f, &ts, timeout_ms);
        if (rc == IMUQ_TR_MALFORMED) {
            ++st->malformed_lines;
            (void)fprintf(stderr, "imuq-canrx: %s\n", in->err);
            continue;
        }
        if (rc != IMUQ_TR_OK) {
            if (rc == IMUQ_TR_ERROR) {
                (void)fprintf(stderr, "imuq-canrx: %s\n", in->err);
            }
            return; /* end of input, timeout or error */
        }
        if (dump != NULL) {
            (void)imuq_transport_send(dump, &f, ts);
        }
        if (o->prx != NULL) {
            imuq_status_t ps = imuq_proto_rx_frame(o->prx, &f, ts, o->values, stdout);
            ++st->frames;
            st->ok += (ps >= 0) ? 1U : 0U;
            if (!o->quiet && ps < 0 && ps != IMUQ_ERR_UNKNOWN_ID) {
                (void)fprintf(stderr, "imuq-canrx: frame %08X: %s\n", (unsigned)f.id,
                              imuq_status_str(ps));
            }
        } else {
            handle_frame(o, rx, st, &printed, &f, ts);
        }
        if (o->count_limit > 0U && st->frames >= o->count_limit) {
            return;
        }
    }
}

/* --strict: 1 when any frame failed validation, a counter jumped or repeated, or none
 * arrived. */
static int strict_verdict(const rx_opts_t *o, const rx_stats_t *st)
{
    if (!o->strict) {
        return 0;
    }
    if (st->frames != st->ok || st->malformed_lines > 0U ||
        st->counter_jumps + st->repeated > 0U) {
        (void)printf("imuq-canrx: --strict: %llu of %llu frames failed validation, %llu "
                     "malformed lines, %llu counter jumps, %llu repeated\n",
                     st->frames - st->ok, st->frames, st->malformed_lines, st->counter_jumps,
                     st->repeated);
        return 1;
    }
    if (st->frames == 0U) {
        (void)printf("imuq-canrx: --strict: no frames received\n");
        return 1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    rx_opts_t o;
    imuq_can_rx_t rx;
    imuq_transport_t in;
    imuq_transport_t dump;
    bool have_dump = false;
    rx_stats_t st;
    int rc;

    memset(&st, 0, sizeof st);
    memset(&o, 0, sizeof o);
    o.every = 1U;
    o.bitrate = 500000U;
    o.timeout_s = -1.0;
    o.rcfg = imuq_can_rx_default_config;
    rc = parse_args(argc, argv, &o);
    if (rc != 0) {
        return (rc == 3) ? 0 : 2;
    }
    if (imuq_can_rx_init(&rx, &o.rcfg) != IMUQ_OK) {
        (void)fprintf(stderr, "imuq-canrx: invalid base ID for the chosen ID format\n");
        return 2;
    }
    static imuq_proto_rx_t prx;
    if (o.protocol != IMUQ_SIM_PROTO_IMUQ) {
        if (imuq_proto_rx_init(&prx, o.protocol) != 0) {
            (void)fprintf(stderr, "imuq-canrx: --protocol %s has no receive side in this build\n",
                          imuq_sim_protocol_name(o.protocol));
            return 2;
        }
        o.prx = &prx;
    }
    if (open_io(&o, &in, &dump, &have_dump) != 0) {
        return 1;
    }
    receive_all(&o, &rx, &in, have_dump ? &dump : NULL, &st);
    if (o.prx != NULL) {
        const unsigned long long bad = imuq_proto_rx_summary(o.prx, stdout);
        imuq_transport_close(&in);
        if (have_dump) {
            imuq_transport_close(&dump);
        }
        const bool none = (o.protocol == IMUQ_SIM_PROTO_CANOPEN) ? (o.prx->co_frames[0] == 0U)
                                                                 : (o.prx->dc.stats.transfers == 0U);
        if (o.strict && (bad > 0U || st.malformed_lines > 0U || none)) {
            (void)printf("imuq-canrx: --strict: %llu failures, %llu malformed lines\n", bad,
                         st.malformed_lines);
            return 1;
        }
        return 0;
    }
    if (o.slcan_dev != NULL) {
        print_summary(&st, o.slcan_dev);
    } else if (o.can_iface != NULL) {
        print_summary(&st, o.can_iface);
    } else {
        print_summary(&st, strcmp(o.log_path, "-") == 0 ? "stdin" : o.log_path);
    }
    imuq_transport_close(&in);
    if (have_dump) {
        imuq_transport_close(&dump);
    }
    return strict_verdict(&o, &st);
}
