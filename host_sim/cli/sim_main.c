/* imuq-sim: plays an IMU module on CAN (see docs/host-sim.md). */
#define _POSIX_C_SOURCE 200809L // NOLINT(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): POSIX feature test macro

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/filter_adapter.h"
#include "sim/imu_csv.h"
#include "sim/sim.h"
#include "transport/transport.h"

#define MAX_SINKS 8

static void usage(FILE *out)
{
    (void)fprintf(out,
            "usage: imuq-sim [options]\n"
            "Plays an IMU module: samples (built-in scenario or --in FILE.csv) -> filter ->\n"
            "imuq CAN frames (docs/can-protocol.md) -> the sinks; prints a summary.\n"
            "input:\n"
            "  --duration S       built-in scenario length (default 20 s)\n"
            "  --rest S           rest (level, north) before the motion (default 2 s; 0: the\n"
            "                     motion from the first sample)\n"
            "  --ramp S           the motion fades in over S s (default 1; --rest 0 --ramp 0:\n"
            "                     a moving start, full motion from the first sample)\n"
            "  --rate HZ          built-in scenario sample rate (default 200 Hz)\n"
            "  --seed N           noise seed (default 1)\n"
            "  --still            no translation, rotation only\n"
            "  --gyro-bias D      gyro bias D deg/s on every axis (default 0.57, -0.40, 0.23;\n"
            "                     the summary compares the filter's estimate at the end)\n"
            "  --in FILE.csv      replay a CSV (t,gx,gy,gz,ax,ay,az[,mx,my,mz][,qw,qx,qy,qz,moving])\n"
            "filter:\n"
            "  --filter NAME      filter adapter (default robust, else madgwick); --list-filters\n"
            "  --six-d            ignore the magnetometer\n"
            "sensor front-end (docs/calibration.md):\n"
            "  --mount NAME       the chip is mounted as NAME (e.g. +Y-X+Z): samples go into its\n"
            "                     frame and imuq_align_imu_f32 turns them back before the filter\n"
            "  --mag-distort      hard iron (20, -35, 10) uT, soft-iron scales (1.15, 0.90, 1.05)\n"
            "                     under a 20 deg rotation, applied to the magnetometer\n"
            "  --mag-cal          online magnetometer calibrator before the filter (summary line\n"
            "                     \"magnetometer\": fit error, coverage, time of the first solution)\n"
            "CAN:\n"
            "  --protocol P       imuq (default: the imuq frame set), dronecan (a DroneCAN node:\n"
            "                     ahrs.Solution 100 Hz, RawIMU 50 Hz, MagneticFieldStrength2\n"
            "                     20 Hz, NodeStatus 1 Hz, answers GetNodeInfo on a live sink) or\n"
            "                     canopen (a CiA 301 device, docs/imuq.eds: boot-up, heartbeat\n"
            "                     1 s, TPDO1..4 at 100/50/50/10 Hz, SDO and NMT on a live sink;\n"
            "                     starts itself when no live sink can carry a master's NMT)\n"
            "  --autostart        canopen: start without a master's NMT even on a live sink\n"
            "  --node N           node ID: imuq 0..15 (default 0), dronecan 1..127 (default 42),\n"
            "                     canopen 1..127 (default 10)\n"
            "  --base-id ID       base identifier (default 0x100)\n"
            "  --extended         29-bit identifiers\n"
            "  --fd               also send IMUQ_FD_STATE (CAN FD, 64 bytes) every sample\n"
            "  --divider MSG=N    send MSG (quat, euler, gyro, accel, status, fd) every N-th\n"
            "                     sample, 0 = off (default quat=1 euler=2 gyro=2 accel=2 status=20)\n"
            "sinks (any number):\n"
            "  --can IFACE        SocketCAN interface (e.g. vcan0)\n"
            "  --slcan DEVICE     SLCAN (Lawicel) adapter, e.g. /dev/ttyACM0; pty:LINK creates a\n"
            "                     pseudo-terminal and links its other side as LINK (for tests)\n"
            "  --bitrate BPS      SLCAN bus bitrate (default 500000)\n"
            "  --log FILE         candump -L log ('-' stdout)\n"
            "  --log-iface NAME   interface name written in the log (default: --can or vcan0)\n"
            "  --pcap FILE        pcap, link type 227 (LINKTYPE_CAN_SOCKETCAN)\n"
            "  --realtime         pace the samples at their rate (wall-clock time stamps)\n"
            "outputs:\n"
            "  --csv FILE         t, truth and estimate roll/pitch/yaw (deg), error\n"
            "  --svg FILE         plot of roll/pitch/yaw, estimate and truth\n"
            "  --html FILE        orientation viewer: 3-D body, slider, plots, flags (one HTML file)\n"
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

/* Everything the command line sets. */
typedef struct sim_opts {
    imuq_sim_config_t cfg;
    const char *can_iface;
    const char *slcan_dev;
    unsigned long bitrate;
    const char *log_path;
    const char *log_iface;
    const char *pcap_path;
    const char *csv_in;
    const char *csv_out;
    const char *svg_out;
    const char *html_out;
    bool fd;
    bool quiet;
    bool autostart; /* --autostart: the CANopen device starts itself even on a live sink */
    long node; /* --node, applied once the protocol is known; -1: not given */
} sim_opts_t;

/* Options without a value. Returns true when a was one. */
static bool parse_flag(sim_opts_t *o, const char *a)
{
    const struct {
        const char *name;
        bool *target;
        bool value;
    } flags[] = {
        {"--fd", &o->fd, true},
        {"--autostart", &o->autostart, true},
        {"--quiet", &o->quiet, true},
        {"--realtime", &o->cfg.realtime, true},
        {"--six-d", &o->cfg.six_d, true},
        {"--extended", &o->cfg.tx.addr.extended, true},
        {"--still", &o->cfg.scenario.translate, false},
        {"--mag-distort", &o->cfg.mag_distort, true},
        {"--mag-cal", &o->cfg.mag_cal, true},
    };
    size_t k;
    for (k = 0U; k < sizeof flags / sizeof flags[0]; ++k) {
        if (strcmp(a, flags[k].name) == 0) {
            *flags[k].target = flags[k].value;
            return true;
        }
    }
    return false;
}

/* Options whose value is a string kept as given. Returns true when a was one. */
static bool parse_string(sim_opts_t *o, const char *a, const char *v)
{
    const struct {
        const char *name;
        const char **target;
    } strs[] = {
        {"--in", &o->csv_in},         {"--filter", &o->cfg.filter}, {"--can", &o->can_iface},
        {"--slcan", &o->slcan_dev},
        {"--log", &o->log_path},      {"--log-iface", &o->log_iface},
        {"--pcap", &o->pcap_path},    {"--csv", &o->csv_out},       {"--svg", &o->svg_out},
        {"--html", &o->html_out},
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

/* --gyro-bias D: D deg/s on every axis of the scenario's gyro. Returns NULL, or what the value
 * must be. */
static const char *parse_gyro_bias(sim_opts_t *o, const char *v)
{
    char *end = NULL;
    const double d = strtod(v, &end);
    if (end == v || *end != '\0' || !(d >= -100.0 && d <= 100.0)) {
        return "a bias in deg/s within +-100";
    }
    for (int k = 0; k < 3; ++k) {
        o->cfg.scenario.gyro_bias_rad_s[k] = d * 3.14159265358979323846 / 180.0;
    }
    return NULL;
}

/* Scenario options with a number. Returns 0 (done), -1 (bad value: message printed),
 * 1 (not one of them). */
static int parse_scenario_number(sim_opts_t *o, const char *a, const char *v)
{
    unsigned long u = 0U;
    const char *what = NULL;
    if (strcmp(a, "--duration") == 0) {
        if (parse_pos_double(v, &o->cfg.scenario.duration_s) != 0) {
            what = "a positive number of seconds";
        }
    } else if (strcmp(a, "--rest") == 0 || strcmp(a, "--ramp") == 0) {
        double *dst = strcmp(a, "--rest") == 0 ? &o->cfg.scenario.rest_s : &o->cfg.scenario.ramp_s;
        /* "0" is allowed: a moving start */
        if (strcmp(v, "0") == 0) {
            *dst = 0.0;
        } else if (parse_pos_double(v, dst) != 0 || !(*dst < 1e6)) {
            what = "0 or a positive number of seconds below 1e6";
        }
    } else if (strcmp(a, "--rate") == 0) {
        if (parse_pos_double(v, &o->cfg.scenario.rate_hz) != 0) {
            what = "a positive rate in Hz";
        }
    } else if (strcmp(a, "--gyro-bias") == 0) {
        what = parse_gyro_bias(o, v);
    } else if (strcmp(a, "--mount") == 0) {
        if (imuq_align_from_name(v, &o->cfg.mount) != IMUQ_OK) {
            what = "one of the 24 mountings such as +X+Y+Z or +Y-X+Z";
        }
    } else if (strcmp(a, "--seed") == 0) {
        if (parse_u(v, 0xFFFFFFFFUL, &u) != 0) {
            what = "an unsigned number";
        }
        o->cfg.scenario.seed = u;
    } else {
        return 1;
    }
    if (what != NULL) {
        (void)fprintf(stderr, "imuq-sim: %s needs %s\n", a, what);
        return -1;
    }
    return 0;
}

/* CAN options with a number. Same results as parse_scenario_number. */
static int parse_can_number(sim_opts_t *o, const char *a, const char *v)
{
    unsigned long u = 0U;
    const char *what = NULL;
    if (strcmp(a, "--node") == 0) {
        if (parse_u(v, IMUQ_DRONECAN_MAX_NODE_ID, &u) != 0) {
            what = "a node ID (imuq 0..15, dronecan 1..127)";
        }
        o->node = (long)u;
    } else if (strcmp(a, "--bitrate") == 0) {
        if (parse_u(v, 1000000U, &u) != 0) {
            what = "a bitrate in bit/s";
        }
        o->bitrate = u;
    } else if (strcmp(a, "--protocol") == 0) {
        if (imuq_sim_protocol_parse(v, &o->cfg.protocol) != 0) {
            what = "imuq, dronecan or canopen";
        }
    } else if (strcmp(a, "--base-id") == 0) {
        if (parse_u(v, IMUQ_CAN_MAX_EXT_ID, &u) != 0) {
            what = "an identifier";
        }
        o->cfg.tx.addr.base_id = (uint32_t)u;
    } else if (strcmp(a, "--divider") == 0) {
        if (parse_divider(v, &o->cfg.tx) != 0) {
            what = "MSG=N with MSG one of quat, euler, gyro, accel, status, fd";
        }
    } else {
        return 1;
    }
    if (what != NULL) {
        (void)fprintf(stderr, "imuq-sim: %s needs %s\n", a, what);
        return -1;
    }
    return 0;
}

static void list_filters(void)
{
    const imuq_filter_adapter_t *const *l = imuq_filter_list();
    for (; *l != NULL; ++l) {
        (void)printf("%-16s %s\n", (*l)->name, (*l)->description);
    }
}

/* --node and the protocol once every option is read. Returns 0 or 2 (message printed). */
static int apply_protocol(sim_opts_t *o)
{
    if (o->node >= 0) {
        if (o->cfg.protocol == IMUQ_SIM_PROTO_IMUQ && o->node > (long)IMUQ_CAN_MAX_NODE) {
            (void)fprintf(stderr, "imuq-sim: --node needs 0..15 with --protocol imuq\n");
            return 2;
        }
        if (o->cfg.protocol != IMUQ_SIM_PROTO_IMUQ && o->node == 0) {
            (void)fprintf(stderr, "imuq-sim: --node needs 1..127 with --protocol %s\n",
                          imuq_sim_protocol_name(o->cfg.protocol));
            return 2;
        }
        if (o->node <= (long)IMUQ_CAN_MAX_NODE) {
            o->cfg.tx.addr.node_id = (uint8_t)o->node;
        }
        o->cfg.dronecan.node.node_id = (uint8_t)o->node;
        o->cfg.canopen.dev.node_id = (uint8_t)o->node;
    }
    o->cfg.canopen.autostart = o->autostart || (o->can_iface == NULL && o->slcan_dev == NULL);
    if (o->fd && o->cfg.protocol != IMUQ_SIM_PROTO_IMUQ) {
        (void)fprintf(stderr, "imuq-sim: --fd applies to --protocol imuq only\n");
        return 2;
    }
    return 0;
}

/* Returns 0 (run), 2 (usage error, printed) or 3 (done: help or list printed). */
static int parse_args(int argc, char **argv, sim_opts_t *o)
{
    int i;
    for (i = 1; i < argc; ++i) {
        const char *a = argv[i];
        const char *v = (i + 1 < argc) ? argv[i + 1] : NULL;
        int n;
        if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            usage(stdout);
            return 3;
        }
        if (strcmp(a, "--list-filters") == 0) {
            list_filters();
            return 3;
        }
        if (parse_flag(o, a)) {
            continue;
        }
        if (v == NULL) {
            (void)fprintf(stderr, "imuq-sim: %s needs a value (or is unknown; see --help)\n", a);
            return 2;
        }
        ++i;
        if (parse_string(o, a, v)) {
            continue;
        }
        n = parse_scenario_number(o, a, v);
        if (n > 0) {
            n = parse_can_number(o, a, v);
        }
        if (n != 0) {
            if (n > 0) {
                (void)fprintf(stderr, "imuq-sim: unknown option %s (see --help)\n", a);
            }
            return 2;
        }
    }
    /* --fd sends IMUQ_FD_STATE every sample; --divider fd=N implies CAN FD */
    if (o->fd && o->cfg.tx.divider[IMUQ_CAN_MSG_FD_STATE] == 0U) {
        o->cfg.tx.divider[IMUQ_CAN_MSG_FD_STATE] = 1U;
    }
    o->fd = o->fd || o->cfg.tx.divider[IMUQ_CAN_MSG_FD_STATE] != 0U;
    o->cfg.record = (o->csv_out != NULL || o->svg_out != NULL || o->html_out != NULL);
    return apply_protocol(o);
}

/* The SLCAN sink (classic CAN only). */
static int open_slcan(const sim_opts_t *o, imuq_transport_t *t)
{
    if (o->fd) {
        memset(t, 0, sizeof *t);
        (void)snprintf(t->err, sizeof t->err, "SLCAN carries classic CAN only (no --fd)");
        return IMUQ_TR_ERROR;
    }
    return imuq_slcan_open(t, o->slcan_dev, (uint32_t)o->bitrate);
}

/* Opens the sinks asked for. Returns 0, or 1 (message printed; the opened ones closed). */
static int open_sinks(const sim_opts_t *o, imuq_transport_t *store, imuq_transport_t **sinks,
                      size_t *nsinks)
{
    int rc = IMUQ_TR_OK;
    size_t s;
    *nsinks = 0U;
    if (o->can_iface != NULL) {
        rc = imuq_socketcan_open(&store[*nsinks], o->can_iface, o->fd);
        sinks[*nsinks] = &store[*nsinks];
        *nsinks += (rc == IMUQ_TR_OK) ? 1U : 0U;
    }
    if (rc == IMUQ_TR_OK && o->slcan_dev != NULL) {
        rc = open_slcan(o, &store[*nsinks]);
        sinks[*nsinks] = &store[*nsinks];
        *nsinks += (rc == IMUQ_TR_OK) ? 1U : 0U;
    }
    if (rc == IMUQ_TR_OK && o->log_path != NULL) {
        const char *name = (o->log_iface != NULL)   ? o->log_iface
                           : (o->can_iface != NULL) ? o->can_iface
                                                    : "vcan0";
        rc = imuq_candump_open_write(&store[*nsinks], o->log_path, name);
        sinks[*nsinks] = &store[*nsinks];
        *nsinks += (rc == IMUQ_TR_OK) ? 1U : 0U;
    }
    if (rc == IMUQ_TR_OK && o->pcap_path != NULL) {
        rc = imuq_pcap_open_write(&store[*nsinks], o->pcap_path);
        sinks[*nsinks] = &store[*nsinks];
        *nsinks += (rc == IMUQ_TR_OK) ? 1U : 0U;
    }
    if (rc == IMUQ_TR_OK) {
        return 0;
    }
    (void)fprintf(stderr, "imuq-sim: %s\n", store[*nsinks].err);
    for (s = 0U; s < *nsinks; ++s) {
        imuq_transport_close(sinks[s]);
    }
    *nsinks = 0U;
    return 1;
}

static void print_report(const sim_opts_t *o, const imuq_sim_result_t *res,
                         imuq_transport_t *const *sinks, size_t nsinks)
{
    FILE *out = (o->log_path != NULL && strcmp(o->log_path, "-") == 0) ? stderr : stdout;
    size_t s;
    imuq_sim_print_summary(out, res);
    for (s = 0U; s < nsinks; ++s) {
        const imuq_transport_t *t = sinks[s];
        (void)fprintf(out, "  sink %-10s %s: %llu frames%s\n", t->kind,
                      t->path[0] != '\0' ? t->path : t->iface, (unsigned long long)t->sent,
                      t->dropped > 0U ? " (some dropped)" : "");
    }
}

/* --csv and --svg. Returns 0 or -1 (message printed). */
static int write_outputs(const sim_opts_t *o, const imuq_sim_result_t *res)
{
    char err[IMUQ_SIM_ERR_LEN];
    if (o->csv_out != NULL && imuq_sim_write_csv(o->csv_out, res, err, sizeof err) != 0) {
        (void)fprintf(stderr, "imuq-sim: %s\n", err);
        return -1;
    }
    if (o->svg_out != NULL && imuq_sim_write_svg(o->svg_out, res, err, sizeof err) != 0) {
        (void)fprintf(stderr, "imuq-sim: %s\n", err);
        return -1;
    }
    if (o->html_out != NULL) {
        char title[512];
        (void)snprintf(title, sizeof title, "imuq-sim: %s%s",
                       (o->csv_in != NULL) ? o->csv_in : "built-in scenario",
                       o->cfg.six_d ? " (6D)" : "");
        if (imuq_sim_write_html(o->html_out, res, title, err, sizeof err) != 0) {
            (void)fprintf(stderr, "imuq-sim: %s\n", err);
            return -1;
        }
        if (!o->quiet) {
            (void)printf("  wrote             %s\n", o->html_out);
        }
    }
    if (!o->quiet && (o->csv_out != NULL || o->svg_out != NULL)) {
        (void)printf("  wrote             %s%s%s\n", o->csv_out != NULL ? o->csv_out : "",
                     (o->csv_out != NULL && o->svg_out != NULL) ? ", " : "",
                     o->svg_out != NULL ? o->svg_out : "");
    }
    return 0;
}

int main(int argc, char **argv)
{
    sim_opts_t o;
    imuq_transport_t sink_store[MAX_SINKS];
    imuq_transport_t *sinks[MAX_SINKS];
    size_t nsinks = 0U;
    imuq_imu_data_t replay;
    imuq_sim_result_t res;
    char err[IMUQ_SIM_ERR_LEN];
    int rc;
    size_t s;

    memset(&o, 0, sizeof o);
    memset(&replay, 0, sizeof replay);
    o.cfg = imuq_sim_default_config();
    o.node = -1;
    o.bitrate = 500000U;
    rc = parse_args(argc, argv, &o);
    if (rc != 0) {
        return (rc == 3) ? 0 : 2;
    }
    if (o.csv_in != NULL) {
        if (imuq_imu_csv_load(o.csv_in, &replay, err, sizeof err) != 0) {
            (void)fprintf(stderr, "imuq-sim: %s\n", err);
            return 1;
        }
        o.cfg.replay = &replay;
    }
    if (open_sinks(&o, sink_store, sinks, &nsinks) != 0) {
        imuq_imu_data_free(&replay);
        return 1;
    }
    rc = imuq_sim_run(&o.cfg, sinks, nsinks, &res, err, sizeof err);
    for (s = 0U; s < nsinks; ++s) {
        imuq_transport_close(sinks[s]);
    }
    if (rc != 0) {
        (void)fprintf(stderr, "imuq-sim: %s\n", err);
    }
    if (!o.quiet && res.samples > 0U) {
        print_report(&o, &res, sinks, nsinks);
    }
    if (rc == 0) {
        rc = write_outputs(&o, &res);
    }
    imuq_sim_result_free(&res);
    imuq_imu_data_free(&replay);
    return (rc == 0) ? 0 : 1;
}
