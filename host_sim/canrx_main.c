/* imuq-canrx: receives imuq CAN frames (SocketCAN or a candump -L log), validates and decodes
 * them, prints orientation lines and a summary (see docs/host-sim.md). */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "can_values.h"
#include "imuq/can.h"
#include "imuq/convert_f32.h"
#include "transport.h"

typedef struct rx_stats {
    unsigned long long frames;
    unsigned long long ok;
    unsigned long long per_msg[IMUQ_CAN_MSG_COUNT];
    unsigned long long crc_errors;
    unsigned long long length_errors;
    unsigned long long unknown_ids;
    unsigned long long sequence_errors;
    unsigned long long lost_frames;
    unsigned long long repeated;
    unsigned long long degenerate;
    unsigned long long not_finite;
    unsigned long long malformed_lines;
} rx_stats_t;

static void usage(FILE *out)
{
    fprintf(out,
            "usage: imuq-canrx (--can IFACE | --log FILE|-) [options]\n"
            "Decodes imuq CAN frames (docs/can-protocol.md), prints orientation lines and a\n"
            "summary: frames, CRC errors, lost frames, unknown IDs.\n"
            "  --can IFACE        SocketCAN interface (--fd accepted; FD frames always read)\n"
            "  --log FILE         candump -L log ('-' stdin)\n"
            "  --base-id ID       base identifier (default 0x100)\n"
            "  --extended         29-bit identifiers\n"
            "  --node N           accept only node N (default: every node)\n"
            "  --strict           exit status 1 if any frame failed validation (CRC, length,\n"
            "                     counter jump, unknown ID, malformed log line)\n"
            "  --quiet            no per-frame lines, only the summary\n"
            "  --values           one line per frame with every signal, DBC names and units\n"
            "                     (MSG SIGNAL=value ...; see host_sim/can_values.h)\n"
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
    printf("(%llu.%06llu) node %u %-13s q = [% .4f % .4f % .4f % .4f]  rpy = [% 8.2f % 8.2f "
           "% 8.2f] deg\n",
           (unsigned long long)(ts_us / 1000000U), (unsigned long long)(ts_us % 1000000U),
           (unsigned)r->node_id, msg_short(r->msg), (double)v->quat.w, (double)v->quat.x,
           (double)v->quat.y, (double)v->quat.z, (double)e.roll * 57.29577951308232,
           (double)e.pitch * 57.29577951308232, (double)e.yaw * 57.29577951308232);
}

static void print_summary(const rx_stats_t *s, const char *source)
{
    size_t m;
    printf("imuq-canrx summary (%s)\n", source);
    printf("  frames            %llu (%llu valid)\n", s->frames, s->ok);
    for (m = 0U; m < IMUQ_CAN_MSG_COUNT; ++m) {
        if (s->per_msg[m] > 0U) {
            printf("    %-14s  %6llu\n", imuq_can_msg_name((imuq_can_msg_t)m), s->per_msg[m]);
        }
    }
    printf("  CRC errors        %llu\n", s->crc_errors);
    printf("  lost frames       %llu (%llu counter jumps, %llu repeated)\n", s->lost_frames,
           s->sequence_errors, s->repeated);
    printf("  unknown IDs       %llu\n", s->unknown_ids);
    printf("  length errors     %llu\n", s->length_errors);
    if (s->malformed_lines > 0U) {
        printf("  malformed lines   %llu\n", s->malformed_lines);
    }
    if (s->degenerate + s->not_finite > 0U) {
        printf("  bad values        %llu degenerate, %llu non-finite\n", s->degenerate,
               s->not_finite);
    }
}

int main(int argc, char **argv)
{
    const char *can_iface = NULL;
    const char *log_path = NULL;
    const char *dump_path = NULL;
    const char *ready_path = NULL;
    bool strict = false;
    bool quiet = false;
    bool values = false;
    unsigned long every = 1U;
    unsigned long count_limit = 0U;
    double timeout_s = -1.0;
    imuq_can_rx_config_t rcfg = imuq_can_rx_default_config();
    imuq_can_rx_t rx;
    imuq_transport_t in;
    imuq_transport_t dump;
    bool have_dump = false;
    rx_stats_t st;
    unsigned long long printed = 0U;
    int timeout_ms;
    int i;
    bool failed;

    memset(&st, 0, sizeof st);
    for (i = 1; i < argc; ++i) {
        const char *a = argv[i];
        const char *v = (i + 1 < argc) ? argv[i + 1] : NULL;
        unsigned long u;
        if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            usage(stdout);
            return 0;
        } else if (strcmp(a, "--strict") == 0) {
            strict = true;
        } else if (strcmp(a, "--quiet") == 0) {
            quiet = true;
        } else if (strcmp(a, "--values") == 0) {
            values = true;
        } else if (strcmp(a, "--fd") == 0) {
            /* FD frames are always accepted; kept for symmetry with imuq-sim */
        } else if (strcmp(a, "--extended") == 0) {
            rcfg.extended = true;
        } else if (v == NULL) {
            fprintf(stderr, "imuq-canrx: %s needs a value (or is unknown; see --help)\n", a);
            return 2;
        } else {
            ++i;
            if (strcmp(a, "--can") == 0) {
                can_iface = v;
            } else if (strcmp(a, "--log") == 0) {
                log_path = v;
            } else if (strcmp(a, "--dump") == 0) {
                dump_path = v;
            } else if (strcmp(a, "--ready-file") == 0) {
                ready_path = v;
            } else if (strcmp(a, "--base-id") == 0 && parse_u(v, IMUQ_CAN_MAX_EXT_ID, &u) == 0) {
                rcfg.base_id = (uint32_t)u;
            } else if (strcmp(a, "--node") == 0 && parse_u(v, IMUQ_CAN_MAX_NODE, &u) == 0) {
                rcfg.node_mask = (uint16_t)(1U << u);
            } else if (strcmp(a, "--every") == 0 && parse_u(v, 1000000U, &u) == 0 && u > 0U) {
                every = u;
            } else if (strcmp(a, "--count") == 0 && parse_u(v, 0xFFFFFFFFUL, &u) == 0) {
                count_limit = u;
            } else if (strcmp(a, "--timeout") == 0) {
                char *end = NULL;
                timeout_s = strtod(v, &end);
                if (end == v || *end != '\0' || !(timeout_s > 0.0) || timeout_s > 86400.0) {
                    fprintf(stderr, "imuq-canrx: --timeout needs a positive number of seconds\n");
                    return 2;
                }
            } else {
                fprintf(stderr, "imuq-canrx: bad option or value: %s %s (see --help)\n", a, v);
                return 2;
            }
        }
    }
    if ((can_iface == NULL) == (log_path == NULL)) {
        fprintf(stderr, "imuq-canrx: give exactly one of --can IFACE or --log FILE\n");
        usage(stderr);
        return 2;
    }
    if (imuq_can_rx_init(&rx, &rcfg) != IMUQ_OK) {
        fprintf(stderr, "imuq-canrx: invalid base ID for the chosen ID format\n");
        return 2;
    }
    if (can_iface != NULL) {
        if (imuq_socketcan_open(&in, can_iface, true) != IMUQ_TR_OK) {
            /* an interface without FD (MTU 16) still carries the classic messages */
            char first[IMUQ_TR_ERR_LEN];
            (void)snprintf(first, sizeof first, "%s", in.err);
            if (strstr(first, "not CAN FD capable") == NULL ||
                imuq_socketcan_open(&in, can_iface, false) != IMUQ_TR_OK) {
                fprintf(stderr, "imuq-canrx: %s\n", in.err);
                return 1;
            }
        }
    } else if (imuq_candump_open_read(&in, log_path) != IMUQ_TR_OK) {
        fprintf(stderr, "imuq-canrx: %s\n", in.err);
        return 1;
    }
    if (dump_path != NULL) {
        if (imuq_candump_open_write(&dump, dump_path, can_iface != NULL ? can_iface : "vcan0") !=
            IMUQ_TR_OK) {
            fprintf(stderr, "imuq-canrx: %s\n", dump.err);
            imuq_transport_close(&in);
            return 1;
        }
        have_dump = true;
    }
    if (ready_path != NULL) {
        FILE *f = fopen(ready_path, "w");
        if (f != NULL) {
            (void)fclose(f);
        }
    }
    timeout_ms = (timeout_s > 0.0) ? (int)(timeout_s * 1000.0) : -1;

    for (;;) {
        imuq_can_frame_t f;
        imuq_can_values_t v = imuq_can_values_zero();
        imuq_can_rx_result_t r;
        uint64_t ts = 0U;
        imuq_status_t s;
        int rc = imuq_transport_recv(&in, &f, &ts, timeout_ms);
        if (rc == IMUQ_TR_END || rc == IMUQ_TR_TIMEOUT) {
            break;
        }
        if (rc == IMUQ_TR_MALFORMED) {
            ++st.malformed_lines;
            fprintf(stderr, "imuq-canrx: %s\n", in.err);
            continue;
        }
        if (rc != IMUQ_TR_OK) {
            fprintf(stderr, "imuq-canrx: %s\n", in.err);
            break;
        }
        ++st.frames;
        if (have_dump) {
            (void)imuq_transport_send(&dump, &f, ts);
        }
        memset(&r, 0, sizeof r);
        s = imuq_can_rx_decode(&rx, &f, &v, &r);
        switch (s) {
        case IMUQ_OK:
            ++st.ok;
            break;
        case IMUQ_ERR_SEQUENCE:
            ++st.sequence_errors;
            st.lost_frames += r.lost;
            st.repeated += r.repeated ? 1U : 0U;
            break;
        case IMUQ_ERR_CRC:
            ++st.crc_errors;
            break;
        case IMUQ_ERR_LENGTH:
            ++st.length_errors;
            break;
        case IMUQ_ERR_UNKNOWN_ID:
            ++st.unknown_ids;
            break;
        case IMUQ_ERR_DEGENERATE:
            ++st.degenerate;
            break;
        case IMUQ_ERR_NOT_FINITE:
            ++st.not_finite;
            break;
        default:
            ++st.length_errors;
            break;
        }
        if (values) {
            char line[IMUQ_CAN_VALUES_LINE_MAX];
            if (imuq_can_format_decoded(&f, s, &v, &r, line, sizeof line) > 0U) {
                printf("%s\n", line);
            }
        }
        if (s == IMUQ_OK || s == IMUQ_ERR_SEQUENCE || s == IMUQ_ERR_DEGENERATE ||
            s == IMUQ_ERR_NOT_FINITE) {
            ++st.per_msg[r.msg];
            if (!quiet && !values && (r.msg == IMUQ_CAN_MSG_QUAT || r.msg == IMUQ_CAN_MSG_FD_STATE)) {
                if (printed % every == 0U) {
                    print_orientation(&r, &v, ts);
                }
                ++printed;
            }
        }
        if (!quiet && s != IMUQ_OK) {
            fprintf(stderr, "imuq-canrx: frame %llu (ID 0x%lX): %s", st.frames,
                    (unsigned long)f.id, imuq_status_str(s));
            if (s == IMUQ_ERR_SEQUENCE) {
                fprintf(stderr, " (%lu lost%s)", (unsigned long)r.lost,
                        r.repeated ? ", repeated" : "");
            }
            fputc('\n', stderr);
        }
        if (count_limit > 0U && st.frames >= count_limit) {
            break;
        }
    }
    print_summary(&st, can_iface != NULL ? can_iface : (strcmp(log_path, "-") == 0 ? "stdin" : log_path));
    imuq_transport_close(&in);
    if (have_dump) {
        imuq_transport_close(&dump);
    }
    failed = (st.frames != st.ok) || st.malformed_lines > 0U;
    if (strict && failed) {
        printf("imuq-canrx: --strict: %llu of %llu frames failed validation\n",
               st.frames - st.ok + st.malformed_lines, st.frames);
        return 1;
    }
    if (strict && st.frames == 0U) {
        printf("imuq-canrx: --strict: no frames received\n");
        return 1;
    }
    return 0;
}
