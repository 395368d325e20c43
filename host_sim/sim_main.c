/* imuq-sim: plays an IMU module on CAN (see docs/host-sim.md). */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "filter_adapter.h"
#include "imu_csv.h"
#include "sim.h"
#include "transport.h"

#define MAX_SINKS 8

static void usage(FILE *out)
{
    fprintf(out,
            "usage: imuq-sim [options]\n"
            "Plays an IMU module: samples (built-in scenario or --in FILE.csv) -> filter ->\n"
            "imuq CAN frames (docs/can-protocol.md) -> the sinks; prints a summary.\n"
            "input:\n"
            "  --duration S       built-in scenario length (default 20 s)\n"
            "  --rate HZ          built-in scenario sample rate (default 200 Hz)\n"
            "  --seed N           noise seed (default 1)\n"
            "  --still            no translation, rotation only\n"
            "  --in FILE.csv      replay a CSV (t,gx,gy,gz,ax,ay,az[,mx,my,mz][,qw,qx,qy,qz,moving])\n"
            "filter:\n"
            "  --filter NAME      filter adapter (default robust, else madgwick); --list-filters\n"
            "  --six-d            ignore the magnetometer\n"
            "CAN:\n"
            "  --node N           node ID 0..15 (default 0)\n"
            "  --base-id ID       base identifier (default 0x100)\n"
            "  --extended         29-bit identifiers\n"
            "  --fd               also send IMUQ_FD_STATE (CAN FD, 64 bytes) every sample\n"
            "  --divider MSG=N    send MSG (quat, euler, gyro, accel, status, fd) every N-th\n"
            "                     sample, 0 = off (default quat=1 euler=2 gyro=2 accel=2 status=20)\n"
            "sinks (any number):\n"
            "  --can IFACE        SocketCAN interface (e.g. vcan0)\n"
            "  --log FILE         candump -L log ('-' stdout)\n"
            "  --log-iface NAME   interface name written in the log (default: --can or vcan0)\n"
            "  --pcap FILE        pcap, link type 227 (LINKTYPE_CAN_SOCKETCAN)\n"
            "  --realtime         pace the samples at their rate (wall-clock time stamps)\n"
            "outputs:\n"
            "  --csv FILE         t, truth and estimate roll/pitch/yaw (deg), error\n"
            "  --svg FILE         plot of roll/pitch/yaw, estimate and truth\n"
            "  --quiet            no summary\n");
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

static int parse_pos_double(const char *s, double *out)
{
    char *end = NULL;
    double v;
    if (s == NULL) {
        return -1;
    }
    v = strtod(s, &end);
    if (end == s || *end != '\0' || !(v > 0.0) || v > 1e7) {
        return -1;
    }
    *out = v;
    return 0;
}

static int parse_divider(const char *s, imuq_can_tx_config_t *tx)
{
    static const char *const names[IMUQ_CAN_MSG_COUNT] = {"quat", "euler", "gyro",
                                                          "accel", "status", "fd"};
    const char *eq = strchr(s, '=');
    unsigned long v;
    size_t m;
    if (eq == NULL || parse_u(eq + 1, 65535U, &v) != 0) {
        return -1;
    }
    for (m = 0U; m < IMUQ_CAN_MSG_COUNT; ++m) {
        if (strlen(names[m]) == (size_t)(eq - s) && strncmp(names[m], s, (size_t)(eq - s)) == 0) {
            tx->divider[m] = (uint16_t)v;
            return 0;
        }
    }
    return -1;
}

int main(int argc, char **argv)
{
    imuq_sim_config_t cfg = imuq_sim_default_config();
    const char *can_iface = NULL;
    const char *log_path = NULL;
    const char *log_iface = NULL;
    const char *pcap_path = NULL;
    const char *csv_in = NULL;
    const char *csv_out = NULL;
    const char *svg_out = NULL;
    bool fd = false;
    bool quiet = false;
    imuq_transport_t sink_store[MAX_SINKS];
    imuq_transport_t *sinks[MAX_SINKS];
    size_t nsinks = 0U;
    imuq_imu_data_t replay;
    imuq_sim_result_t res;
    char err[IMUQ_SIM_ERR_LEN];
    int rc;
    int i;
    size_t s;

    memset(&replay, 0, sizeof replay);
    for (i = 1; i < argc; ++i) {
        const char *a = argv[i];
        const char *v = (i + 1 < argc) ? argv[i + 1] : NULL;
        unsigned long u;
        int used = 1; /* options with a value */
        if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            usage(stdout);
            return 0;
        } else if (strcmp(a, "--list-filters") == 0) {
            const imuq_filter_adapter_t *const *l = imuq_filter_list();
            for (; *l != NULL; ++l) {
                printf("%-16s %s\n", (*l)->name, (*l)->description);
            }
            return 0;
        } else if (strcmp(a, "--fd") == 0) {
            fd = true;
            used = 0;
        } else if (strcmp(a, "--realtime") == 0) {
            cfg.realtime = true;
            used = 0;
        } else if (strcmp(a, "--extended") == 0) {
            cfg.tx.addr.extended = true;
            used = 0;
        } else if (strcmp(a, "--six-d") == 0) {
            cfg.six_d = true;
            used = 0;
        } else if (strcmp(a, "--still") == 0) {
            cfg.scenario.translate = false;
            used = 0;
        } else if (strcmp(a, "--quiet") == 0) {
            quiet = true;
            used = 0;
        } else if (v == NULL) {
            fprintf(stderr, "imuq-sim: %s needs a value (or is unknown; see --help)\n", a);
            return 2;
        } else if (strcmp(a, "--duration") == 0) {
            if (parse_pos_double(v, &cfg.scenario.duration_s) != 0) {
                fprintf(stderr, "imuq-sim: --duration needs a positive number of seconds\n");
                return 2;
            }
        } else if (strcmp(a, "--rate") == 0) {
            if (parse_pos_double(v, &cfg.scenario.rate_hz) != 0) {
                fprintf(stderr, "imuq-sim: --rate needs a positive rate in Hz\n");
                return 2;
            }
        } else if (strcmp(a, "--seed") == 0) {
            if (parse_u(v, 0xFFFFFFFFUL, &u) != 0) {
                fprintf(stderr, "imuq-sim: --seed needs an unsigned number\n");
                return 2;
            }
            cfg.scenario.seed = u;
        } else if (strcmp(a, "--node") == 0) {
            if (parse_u(v, IMUQ_CAN_MAX_NODE, &u) != 0) {
                fprintf(stderr, "imuq-sim: --node needs 0..15\n");
                return 2;
            }
            cfg.tx.addr.node_id = (uint8_t)u;
        } else if (strcmp(a, "--base-id") == 0) {
            if (parse_u(v, IMUQ_CAN_MAX_EXT_ID, &u) != 0) {
                fprintf(stderr, "imuq-sim: --base-id needs an identifier\n");
                return 2;
            }
            cfg.tx.addr.base_id = (uint32_t)u;
        } else if (strcmp(a, "--divider") == 0) {
            if (parse_divider(v, &cfg.tx) != 0) {
                fprintf(stderr, "imuq-sim: --divider needs MSG=N with MSG one of quat, euler, "
                                "gyro, accel, status, fd\n");
                return 2;
            }
        } else if (strcmp(a, "--in") == 0) {
            csv_in = v;
        } else if (strcmp(a, "--filter") == 0) {
            cfg.filter = v;
        } else if (strcmp(a, "--can") == 0) {
            can_iface = v;
        } else if (strcmp(a, "--log") == 0) {
            log_path = v;
        } else if (strcmp(a, "--log-iface") == 0) {
            log_iface = v;
        } else if (strcmp(a, "--pcap") == 0) {
            pcap_path = v;
        } else if (strcmp(a, "--csv") == 0) {
            csv_out = v;
        } else if (strcmp(a, "--svg") == 0) {
            svg_out = v;
        } else {
            fprintf(stderr, "imuq-sim: unknown option %s (see --help)\n", a);
            return 2;
        }
        i += used;
    }
    if (fd && cfg.tx.divider[IMUQ_CAN_MSG_FD_STATE] == 0U) {
        cfg.tx.divider[IMUQ_CAN_MSG_FD_STATE] = 1U;
    }
    if (!fd && cfg.tx.divider[IMUQ_CAN_MSG_FD_STATE] != 0U) {
        fd = true; /* --divider fd=N implies CAN FD */
    }
    cfg.record = (csv_out != NULL || svg_out != NULL);

    if (csv_in != NULL) {
        if (imuq_imu_csv_load(csv_in, &replay, err, sizeof err) != 0) {
            fprintf(stderr, "imuq-sim: %s\n", err);
            return 1;
        }
        cfg.replay = &replay;
    }

    /* sinks */
    rc = 0;
    if (can_iface != NULL) {
        if (imuq_socketcan_open(&sink_store[nsinks], can_iface, fd) != IMUQ_TR_OK) {
            fprintf(stderr, "imuq-sim: %s\n", sink_store[nsinks].err);
            rc = 1;
        } else {
            sinks[nsinks] = &sink_store[nsinks];
            ++nsinks;
        }
    }
    if (rc == 0 && log_path != NULL) {
        const char *name = (log_iface != NULL) ? log_iface : (can_iface != NULL ? can_iface : "vcan0");
        if (imuq_candump_open_write(&sink_store[nsinks], log_path, name) != IMUQ_TR_OK) {
            fprintf(stderr, "imuq-sim: %s\n", sink_store[nsinks].err);
            rc = 1;
        } else {
            sinks[nsinks] = &sink_store[nsinks];
            ++nsinks;
        }
    }
    if (rc == 0 && pcap_path != NULL) {
        if (imuq_pcap_open_write(&sink_store[nsinks], pcap_path) != IMUQ_TR_OK) {
            fprintf(stderr, "imuq-sim: %s\n", sink_store[nsinks].err);
            rc = 1;
        } else {
            sinks[nsinks] = &sink_store[nsinks];
            ++nsinks;
        }
    }
    if (rc != 0) {
        for (s = 0U; s < nsinks; ++s) {
            imuq_transport_close(sinks[s]);
        }
        imuq_imu_data_free(&replay);
        return rc;
    }

    rc = imuq_sim_run(&cfg, sinks, nsinks, &res, err, sizeof err);
    for (s = 0U; s < nsinks; ++s) {
        imuq_transport_close(sinks[s]);
    }
    if (rc != 0) {
        fprintf(stderr, "imuq-sim: %s\n", err);
    }
    if (!quiet && res.samples > 0U) {
        FILE *out = (log_path != NULL && strcmp(log_path, "-") == 0) ? stderr : stdout;
        imuq_sim_print_summary(out, &res);
        for (s = 0U; s < nsinks; ++s) {
            fprintf(out, "  sink %-10s %s%s%llu frames%s\n", sinks[s]->kind,
                    sinks[s]->path[0] != '\0' ? sinks[s]->path : sinks[s]->iface,
                    (sinks[s]->path[0] != '\0' || sinks[s]->iface[0] != '\0') ? ": " : "",
                    (unsigned long long)sinks[s]->sent,
                    sinks[s]->dropped > 0U ? " (some dropped)" : "");
        }
    }
    if (rc == 0 && csv_out != NULL && imuq_sim_write_csv(csv_out, &res, err, sizeof err) != 0) {
        fprintf(stderr, "imuq-sim: %s\n", err);
        rc = -1;
    }
    if (rc == 0 && svg_out != NULL && imuq_sim_write_svg(svg_out, &res, err, sizeof err) != 0) {
        fprintf(stderr, "imuq-sim: %s\n", err);
        rc = -1;
    }
    if (rc == 0 && !quiet && (csv_out != NULL || svg_out != NULL)) {
        printf("  wrote             %s%s%s\n", csv_out != NULL ? csv_out : "",
               (csv_out != NULL && svg_out != NULL) ? ", " : "", svg_out != NULL ? svg_out : "");
    }
    imuq_sim_result_free(&res);
    imuq_imu_data_free(&replay);
    return (rc == 0) ? 0 : 1;
}
