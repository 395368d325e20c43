/* host_sim: the simulated IMU module (see sim.h). */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "busload.h"
#include "filter_adapter.h"
#include "imuq/convert_f32.h"
#include "sim.h"
#include "svg.h"

#define PI 3.14159265358979323846
#define RAD2DEG (180.0 / PI)
#define DNAN ((double)NAN)

imuq_sim_config_t imuq_sim_default_config(void)
{
    imuq_sim_config_t c;
    memset(&c, 0, sizeof c);
    c.scenario = imuq_scenario_default_config();
    c.replay = NULL;
    c.filter = NULL;
    c.six_d = false;
    c.tx = imuq_can_tx_default_config();
    c.t0_us = 1700000000ULL * 1000000ULL;
    c.realtime = false;
    c.record = false;
    c.warmup_s = 2.0;
    return c;
}

void imuq_sim_result_free(imuq_sim_result_t *res)
{
    if (res != NULL) {
        free(res->rec);
        res->rec = NULL;
        res->nrec = 0U;
    }
}

static void quat_to_euler_d(const double q[4], double e[3])
{
    double n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
    double s = 2.0 * (w * y - z * x);
    s = (s > 1.0) ? 1.0 : ((s < -1.0) ? -1.0 : s);
    e[0] = atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
    e[1] = asin(s);
    e[2] = atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

/* Rotation angle between two orientations (q and -q equal), degrees. */
static double angle_between_deg(const double a[4], const double b[4])
{
    double na = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2] + a[3] * a[3]);
    double nb = sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2] + b[3] * b[3]);
    double d = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]) / (na * nb);
    double c = fabs(d);
    /* atan2 form: accurate for small angles too */
    double s = sqrt(fmax(0.0, 1.0 - c * c));
    return 2.0 * atan2(s, c) * RAD2DEG;
}

static double wrap180(double d)
{
    while (d > 180.0) {
        d -= 360.0;
    }
    while (d <= -180.0) {
        d += 360.0;
    }
    return d;
}

typedef struct err_acc {
    uint64_t n;
    double sum2;
    double max;
    double axis2[3];
} err_acc_t;

static void acc_add(err_acc_t *a, double err, const double de[3])
{
    int i;
    ++a->n;
    a->sum2 += err * err;
    a->max = (err > a->max) ? err : a->max;
    for (i = 0; i < 3; ++i) {
        a->axis2[i] += de[i] * de[i];
    }
}

static void acc_finish(const err_acc_t *a, imuq_sim_error_stats_t *s)
{
    int i;
    s->n = a->n;
    s->rms_deg = (a->n > 0U) ? sqrt(a->sum2 / (double)a->n) : 0.0;
    s->max_deg = a->max;
    for (i = 0; i < 3; ++i) {
        s->axis_rms_deg[i] = (a->n > 0U) ? sqrt(a->axis2[i] / (double)a->n) : 0.0;
    }
}

/* Creates the filter: the named one, or robust falling back to madgwick. */
static const imuq_filter_adapter_t *make_filter(const imuq_sim_config_t *cfg, double rate_hz,
                                                void **state, imuq_sim_result_t *res,
                                                char *err, size_t err_len)
{
    static const char *const defaults[] = {"robust", "madgwick", NULL};
    const char *one[2];
    const char *const *names = defaults;
    imuq_filter_options_t opt = imuq_filter_default_options();
    size_t i;
    char why[160];
    opt.six_d = cfg->six_d;
    opt.earth = IMUQ_EARTH_ENU;
    opt.rate_hz = (float)rate_hz;
    if (cfg->filter != NULL) {
        one[0] = cfg->filter;
        one[1] = NULL;
        names = one;
    }
    res->filter_note[0] = '\0';
    for (i = 0U; names[i] != NULL; ++i) {
        const imuq_filter_adapter_t *a = imuq_filter_find(names[i]);
        why[0] = '\0';
        if (a == NULL) {
            (void)snprintf(why, sizeof why, "unknown filter");
        } else {
            *state = a->create(&opt, why, sizeof why);
            if (*state != NULL) {
                (void)snprintf(res->filter, sizeof res->filter, "%s", a->name);
                return a;
            }
        }
        {
            size_t used = strlen(res->filter_note);
            (void)snprintf(res->filter_note + used, sizeof res->filter_note - used, "%s%s: %s",
                           (used > 0U) ? "; " : "", names[i], why);
        }
    }
    (void)snprintf(err, err_len, "no filter available (%s)", res->filter_note);
    return NULL;
}

static void sleep_until(const struct timespec *start, double t_s)
{
    struct timespec ts;
    double whole = floor(t_s);
    ts.tv_sec = start->tv_sec + (time_t)whole;
    ts.tv_nsec = start->tv_nsec + (long)((t_s - whole) * 1e9);
    if (ts.tv_nsec >= 1000000000L) {
        ts.tv_nsec -= 1000000000L;
        ts.tv_sec += 1;
    }
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL) == EINTR) {
    }
}

int imuq_sim_run(const imuq_sim_config_t *cfg, imuq_transport_t *const *sinks, size_t nsinks,
                 imuq_sim_result_t *res, char *err, size_t err_len)
{
    imuq_scenario_t scen;
    imuq_can_tx_t tx;
    const imuq_filter_adapter_t *ad;
    void *fstate = NULL;
    err_acc_t acc_all;
    err_acc_t acc_warm;
    uint64_t n_total;
    uint64_t i;
    double rate_hz;
    double prev_t = 0.0;
    struct timespec wall0;
    uint64_t t0_us;
    int rc = 0;

    memset(res, 0, sizeof *res);
    memset(&acc_all, 0, sizeof acc_all);
    memset(&acc_warm, 0, sizeof acc_warm);
    if (cfg == NULL || (nsinks > 0U && sinks == NULL)) {
        (void)snprintf(err, err_len, "no configuration");
        return -1;
    }
    if (cfg->replay != NULL) {
        const imuq_imu_data_t *d = cfg->replay;
        if (d->n < 2U) {
            (void)snprintf(err, err_len, "the replay file has fewer than 2 samples");
            return -1;
        }
        n_total = d->n;
        rate_hz = (double)(d->n - 1U) / (d->rows[d->n - 1U].t - d->rows[0].t);
        if (!(rate_hz > 0.0) || !isfinite(rate_hz)) {
            (void)snprintf(err, err_len, "the replay file's time column does not increase");
            return -1;
        }
        res->has_truth = d->has_truth;
    } else {
        if (imuq_scenario_init(&scen, &cfg->scenario) != 0) {
            (void)snprintf(err, err_len, "invalid scenario (rate and duration must be > 0)");
            return -1;
        }
        n_total = scen.count;
        rate_hz = cfg->scenario.rate_hz;
        res->has_truth = true;
    }
    res->rate_hz = rate_hz;
    if (imuq_can_tx_init(&tx, &cfg->tx) != IMUQ_OK) {
        (void)snprintf(err, err_len, "invalid CAN configuration (node 0..15, IDs in range)");
        return -1;
    }
    ad = make_filter(cfg, rate_hz, &fstate, res, err, err_len);
    if (ad == NULL) {
        return -1;
    }
    if (cfg->record) {
        res->rec = calloc((size_t)n_total, sizeof *res->rec);
        if (res->rec == NULL) {
            (void)snprintf(err, err_len, "out of memory");
            ad->destroy(fstate);
            return -1;
        }
    }
    t0_us = cfg->t0_us;
    (void)clock_gettime(CLOCK_MONOTONIC, &wall0);
    if (cfg->realtime) {
        struct timespec now;
        (void)clock_gettime(CLOCK_REALTIME, &now);
        t0_us = (uint64_t)now.tv_sec * 1000000U + (uint64_t)now.tv_nsec / 1000U;
    }

    for (i = 0U; i < n_total && rc == 0; ++i) {
        imuq_filter_sample_t fs;
        double t;
        double dt;
        double truth_q[4] = {DNAN, DNAN, DNAN, DNAN};
        double est_q[4];
        double truth_e[3] = {DNAN, DNAN, DNAN};
        double est_e[3];
        double e_deg = DNAN;
        imuq_quat_f32_t q;
        imuq_can_values_t v;
        imuq_can_frame_t frames[IMUQ_CAN_MSG_COUNT];
        size_t nf = 0U;
        size_t k;
        int ust;
        imuq_status_t st;

        memset(&fs, 0, sizeof fs);
        if (cfg->replay != NULL) {
            const imuq_imu_row_t *r = &cfg->replay->rows[i];
            t = r->t - cfg->replay->rows[0].t;
            memcpy(fs.gyr, r->gyr, sizeof fs.gyr);
            memcpy(fs.acc, r->acc, sizeof fs.acc);
            memcpy(fs.mag, r->mag, sizeof fs.mag);
            fs.has_mag = cfg->replay->has_mag && !cfg->six_d;
            if (cfg->replay->has_truth && isfinite(r->truth[0])) {
                memcpy(truth_q, r->truth, sizeof truth_q);
            }
        } else {
            imuq_scenario_sample_t s;
            (void)imuq_scenario_next(&scen, &s);
            t = s.t_s;
            memcpy(fs.gyr, s.gyr, sizeof fs.gyr);
            memcpy(fs.acc, s.acc, sizeof fs.acc);
            memcpy(fs.mag, s.mag, sizeof fs.mag);
            fs.has_mag = !cfg->six_d;
            memcpy(truth_q, s.q, sizeof truth_q);
            res->sensor_saturated += s.saturated;
        }
        dt = (i == 0U) ? 1.0 / rate_hz : t - prev_t;
        prev_t = t;
        if (!(dt > 0.0)) {
            dt = 1.0 / rate_hz; /* a repeated time stamp: keep the nominal step */
        }
        if (cfg->realtime) {
            sleep_until(&wall0, t);
        }
        ust = ad->update(fstate, &fs, (float)dt);
        if (ust < 0) {
            ++res->filter_errors;
        }
        q = ad->quat(fstate);
        est_q[0] = (double)q.w;
        est_q[1] = (double)q.x;
        est_q[2] = (double)q.y;
        est_q[3] = (double)q.z;
        quat_to_euler_d(est_q, est_e);
        if (isfinite(truth_q[0])) {
            double de[3];
            int a;
            quat_to_euler_d(truth_q, truth_e);
            e_deg = angle_between_deg(truth_q, est_q);
            for (a = 0; a < 3; ++a) {
                de[a] = wrap180((est_e[a] - truth_e[a]) * RAD2DEG);
            }
            acc_add(&acc_all, e_deg, de);
            if (t >= cfg->warmup_s) {
                acc_add(&acc_warm, e_deg, de);
            }
            res->final_err_deg = e_deg;
        }
        if (res->rec != NULL) {
            imuq_sim_record_t *r = &res->rec[res->nrec++];
            int a;
            r->t_s = t;
            for (a = 0; a < 3; ++a) {
                r->truth_deg[a] = truth_e[a] * RAD2DEG;
                r->est_deg[a] = est_e[a] * RAD2DEG;
            }
            r->err_deg = e_deg;
        }

        /* the module's CAN output for this sample */
        v = imuq_can_values_zero();
        v.quat = q;
        (void)imuq_quat_to_euler_f32(q, &v.euler);
        v.gyr_rad_s.x = fs.gyr[0];
        v.gyr_rad_s.y = fs.gyr[1];
        v.gyr_rad_s.z = fs.gyr[2];
        v.acc_m_s2.x = fs.acc[0];
        v.acc_m_s2.y = fs.acc[1];
        v.acc_m_s2.z = fs.acc[2];
        v.flags = ad->flags(fstate);
        v.rejected_samples = (uint32_t)res->filter_errors;
        v.errors = (uint32_t)(res->send_errors + res->send_dropped);
        v.sample_count = (uint32_t)i;
        v.timestamp_us = (uint32_t)((uint64_t)floor(t * 1e6 + 0.5) & 0xFFFFFFFFU);
        st = imuq_can_tx_step(&tx, &v, frames, IMUQ_CAN_MSG_COUNT, &nf);
        if (st < 0 && st != IMUQ_ERR_NOT_FINITE) {
            (void)snprintf(err, err_len, "CAN encoder: %s", imuq_status_str(st));
            rc = -1;
            break;
        }
        for (k = 0U; k < nf; ++k) {
            uint64_t ts = t0_us + (uint64_t)floor(t * 1e6 + 0.5);
            size_t s;
            ++res->frames_total;
            res->bits_worst += imuq_can_frame_bits_worst(&frames[k]);
            res->bits_nostuff += imuq_can_frame_bits_nostuff(&frames[k]);
            for (s = 0U; s < nsinks; ++s) {
                int r = imuq_transport_send(sinks[s], &frames[k], ts);
                if (r == IMUQ_TR_DROPPED) {
                    ++res->send_dropped;
                } else if (r != IMUQ_TR_OK) {
                    ++res->send_errors;
                    (void)snprintf(err, err_len, "%s sink: %s", sinks[s]->kind, sinks[s]->err);
                    rc = -1;
                }
            }
        }
        ++res->samples;
    }
    for (i = 0U; i < IMUQ_CAN_MSG_COUNT; ++i) {
        res->frames[i] = tx.frames_sent[i];
    }
    res->encode_saturated = tx.saturated;
    res->encode_not_finite = tx.not_finite;
    res->duration_s = (double)res->samples / rate_hz;
    acc_finish(&acc_all, &res->all);
    acc_finish(&acc_warm, &res->after_warmup);
    ad->destroy(fstate);
    return rc;
}

double imuq_sim_bus_load_pct(const imuq_sim_result_t *res, double bitrate_bps)
{
    if (res == NULL || !(res->duration_s > 0.0) || !(bitrate_bps > 0.0)) {
        return 0.0;
    }
    return 100.0 * (double)res->bits_worst / (res->duration_s * bitrate_bps);
}

void imuq_sim_print_summary(FILE *out, const imuq_sim_result_t *res)
{
    size_t m;
    fprintf(out, "imuq-sim summary\n");
    fprintf(out, "  filter            %s%s%s%s\n", res->filter,
            res->filter_note[0] != '\0' ? " (" : "", res->filter_note,
            res->filter_note[0] != '\0' ? ")" : "");
    fprintf(out, "  samples           %llu at %.1f Hz (%.2f s)\n",
            (unsigned long long)res->samples, res->rate_hz, res->duration_s);
    fprintf(out, "  frames            %llu\n", (unsigned long long)res->frames_total);
    for (m = 0U; m < IMUQ_CAN_MSG_COUNT; ++m) {
        if (res->frames[m] > 0U) {
            fprintf(out, "    %-14s  %6u  (%.1f /s)\n", imuq_can_msg_name((imuq_can_msg_t)m),
                    (unsigned)res->frames[m],
                    res->duration_s > 0.0 ? (double)res->frames[m] / res->duration_s : 0.0);
        }
    }
    fprintf(out, "  bus load          %.1f %% at 500 kbit/s, %.1f %% at 1 Mbit/s "
                 "(worst-case bit stuffing; %.1f kbit/s)\n",
            imuq_sim_bus_load_pct(res, 500000.0), imuq_sim_bus_load_pct(res, 1000000.0),
            res->duration_s > 0.0 ? (double)res->bits_worst / res->duration_s / 1000.0 : 0.0);
    fprintf(out, "  send              %llu dropped, %llu errors; encoder saturated %u, "
                 "non-finite %u; filter errors %llu\n",
            (unsigned long long)res->send_dropped, (unsigned long long)res->send_errors,
            (unsigned)res->encode_saturated, (unsigned)res->encode_not_finite,
            (unsigned long long)res->filter_errors);
    if (res->has_truth && res->all.n > 0U) {
        fprintf(out, "  orientation error (vs truth, %llu samples): rms %.2f deg, max %.2f deg, "
                     "final %.2f deg\n",
                (unsigned long long)res->all.n, res->all.rms_deg, res->all.max_deg,
                res->final_err_deg);
        fprintf(out, "    after warm-up (%llu samples): rms %.2f deg, max %.2f deg; "
                     "roll %.2f, pitch %.2f, yaw %.2f deg rms\n",
                (unsigned long long)res->after_warmup.n, res->after_warmup.rms_deg,
                res->after_warmup.max_deg, res->after_warmup.axis_rms_deg[0],
                res->after_warmup.axis_rms_deg[1], res->after_warmup.axis_rms_deg[2]);
    } else {
        fprintf(out, "  orientation error n/a (the input has no truth)\n");
    }
}

int imuq_sim_write_csv(const char *path, const imuq_sim_result_t *res, char *err,
                       size_t err_len)
{
    FILE *f = fopen(path, "w");
    size_t i;
    int rc = 0;
    if (f == NULL) {
        (void)snprintf(err, err_len, "%s: cannot create: %s", path, strerror(errno));
        return -1;
    }
    fprintf(f, "t_s,truth_roll_deg,truth_pitch_deg,truth_yaw_deg,est_roll_deg,est_pitch_deg,"
               "est_yaw_deg,err_deg\n");
    for (i = 0U; i < res->nrec; ++i) {
        const imuq_sim_record_t *r = &res->rec[i];
        fprintf(f, "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n", r->t_s, r->truth_deg[0],
                r->truth_deg[1], r->truth_deg[2], r->est_deg[0], r->est_deg[1], r->est_deg[2],
                r->err_deg);
    }
    if (ferror(f)) {
        rc = -1;
    }
    if (fclose(f) != 0) {
        rc = -1;
    }
    if (rc != 0) {
        (void)snprintf(err, err_len, "%s: write failed", path);
    }
    return rc;
}

int imuq_sim_write_svg(const char *path, const imuq_sim_result_t *res, char *err,
                       size_t err_len)
{
    static const char *const names[3] = {"roll (deg)", "pitch (deg)", "yaw (deg)"};
    double *buf;
    double *t;
    imuq_svg_series_t series[3][2];
    imuq_svg_panel_t panels[3];
    imuq_svg_plot_t plot;
    char title[160];
    size_t n = res->nrec;
    size_t i;
    int a;
    int rc;
    if (n == 0U) {
        (void)snprintf(err, err_len, "%s: no samples to plot", path);
        return -1;
    }
    buf = malloc(7U * n * sizeof *buf);
    if (buf == NULL) {
        (void)snprintf(err, err_len, "out of memory");
        return -1;
    }
    t = buf;
    for (i = 0U; i < n; ++i) {
        t[i] = res->rec[i].t_s;
        for (a = 0; a < 3; ++a) {
            buf[(size_t)(1 + a) * n + i] = res->rec[i].truth_deg[a];
            buf[(size_t)(4 + a) * n + i] = res->rec[i].est_deg[a];
        }
    }
    for (a = 0; a < 3; ++a) {
        imuq_svg_series_t *tr = &series[a][0];
        imuq_svg_series_t *es = &series[a][1];
        memset(series[a], 0, sizeof series[a]);
        tr->label = "truth";
        tr->color = "#444444";
        tr->x = t;
        tr->y = buf + (size_t)(1 + a) * n;
        tr->n = n;
        tr->dashed = true;
        es->label = "estimate";
        es->color = (a == 0) ? "#d62728" : ((a == 1) ? "#2ca02c" : "#1f77b4");
        es->x = t;
        es->y = buf + (size_t)(4 + a) * n;
        es->n = n;
        tr->break_jump = es->break_jump = 180.0; /* angle wrap at +-180 deg */
        panels[a].y_label = names[a];
        panels[a].series = series[a];
        panels[a].nseries = res->has_truth ? 2U : 1U;
        if (!res->has_truth) {
            panels[a].series = es;
        }
        panels[a].y_min = (a == 2) ? -180.0 : 0.0;
        panels[a].y_max = (a == 2) ? 180.0 : 0.0;
    }
    if (res->has_truth && res->all.n > 0U) {
        (void)snprintf(title, sizeof title,
                       "imuq-sim: %s filter, orientation error %.2f deg rms after warm-up",
                       res->filter, res->after_warmup.rms_deg);
    } else {
        (void)snprintf(title, sizeof title, "imuq-sim: %s filter", res->filter);
    }
    plot.title = title;
    plot.x_label = "time (s)";
    plot.panels = panels;
    plot.npanels = 3U;
    plot.width = 900;
    plot.panel_height = 170;
    rc = imuq_svg_write_file(path, &plot, err, err_len);
    free(buf);
    return rc;
}
