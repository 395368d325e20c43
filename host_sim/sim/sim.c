/* host_sim: the simulated IMU module (see sim.h). */
#define _POSIX_C_SOURCE 200809L // NOLINT(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): POSIX feature test macro

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sim/busload.h"
#include "sim/filter_adapter.h"
#include "imuq/convert_f32.h"
#include "sim/sim.h"
#include "sim/mag_distort.h"
#include "sim/svg.h"
#include "sim/viewer.h"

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
    c.tx = imuq_can_tx_default_config;
    c.protocol = IMUQ_SIM_PROTO_IMUQ;
    c.dronecan = imuq_sim_dronecan_default_config();
    c.canopen = imuq_sim_canopen_default_config();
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
    double w = q[0] / n;
    double x = q[1] / n;
    double y = q[2] / n;
    double z = q[3] / n;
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

/* The state of one run. */
typedef struct sim_run {
    const imuq_sim_config_t *cfg;
    imuq_transport_t *const *sinks;
    size_t nsinks;
    imuq_sim_result_t *res;
    imuq_scenario_t scen;
    imuq_can_tx_t tx;
    imuq_sim_proto_t proto;
    const imuq_filter_adapter_t *ad;
    void *fstate;
    err_acc_t acc_all;
    err_acc_t acc_warm;
    uint64_t n_total;
    double prev_t;
    bool clipped; /* the current scenario sample clipped */
    uint64_t t0_us;
    struct timespec wall0;
    char *err;
    size_t err_len;
    imuq_magcal_f32_t cal; /* cfg->mag_cal */
    unsigned cal_decim;
} sim_run_t;

static imuq_vec3_f32_t vec3_of(const float a[3])
{
    imuq_vec3_f32_t v;
    v.x = a[0];
    v.y = a[1];
    v.z = a[2];
    return v;
}

static void vec3_to(imuq_vec3_f32_t v, float a[3])
{
    a[0] = v.x;
    a[1] = v.y;
    a[2] = v.z;
}

/* issue 16 front-end: mounting, magnetometer distortion and online calibration (sim.h) */
static void sim_front_end(sim_run_t *r, imuq_filter_sample_t *fs, double t)
{
    const imuq_sim_config_t *cfg = r->cfg;
    imuq_vec3_f32_t v[3];
    v[0] = vec3_of(fs->gyr);
    v[1] = vec3_of(fs->acc);
    v[2] = vec3_of(fs->mag);
    if (cfg->mount != IMUQ_ALIGN_PX_PY_PZ) { /* into the chip's frame: v_S = R^T v_B */
        imuq_quat_f32_t q = imuq_quat_conj_f32(imuq_align_to_quat_f32(cfg->mount));
        (void)imuq_align_rotate_imu_f32(q, v, 3u);
    }
    if (cfg->mag_distort && fs->has_mag) {
        float m[3] = { v[2].x, v[2].y, v[2].z };
        imuq_host_mag_distort(m, m);
        v[2].x = m[0];
        v[2].y = m[1];
        v[2].z = m[2];
    }
    /* the firmware side: align back (exact), calibrate */
    (void)imuq_align_imu_f32(cfg->mount, v, 3u);
    if (cfg->mag_cal && fs->has_mag) {
        unsigned every = (unsigned)(r->res->rate_hz / 20.0 + 0.5);
        imuq_vec3_f32_t out;
        if (every == 0u) {
            every = 1u;
        }
        if (r->cal_decim++ % every == 0u) {
            (void)imuq_magcal_add_f32(&r->cal, v[2]);
            (void)imuq_magcal_step_f32(&r->cal);
        }
        (void)imuq_magcal_get_info_f32(&r->cal, &r->res->magcal);
        if (r->res->magcal.state == IMUQ_MAGCAL_CALIBRATED) {
            if (r->res->magcal_t_s < 0.0) {
                r->res->magcal_t_s = t;
            }
            if (imuq_magcal_apply_f32(&r->cal, v[2], &out) == IMUQ_OK) {
                v[2] = out;
            }
        } else {
            fs->has_mag = false;
        }
    }
    vec3_to(v[0], fs->gyr);
    vec3_to(v[1], fs->acc);
    vec3_to(v[2], fs->mag);
}

/* Input size, rate and truth availability. Returns 0 or -1 (err). */
static int sim_open_input(sim_run_t *r)
{
    const imuq_sim_config_t *cfg = r->cfg;
    if (cfg->replay != NULL) {
        const imuq_imu_data_t *d = cfg->replay;
        if (d->n < 2U) {
            (void)snprintf(r->err, r->err_len, "the replay file has fewer than 2 samples");
            return -1;
        }
        r->n_total = d->n;
        r->res->rate_hz = (double)(d->n - 1U) / (d->rows[d->n - 1U].t - d->rows[0].t);
        if (!(r->res->rate_hz > 0.0) || !isfinite(r->res->rate_hz)) {
            (void)snprintf(r->err, r->err_len, "the replay file's time column does not increase");
            return -1;
        }
        r->res->has_truth = d->has_truth;
        return 0;
    }
    if (imuq_scenario_init(&r->scen, &cfg->scenario) != 0) {
        (void)snprintf(r->err, r->err_len, "invalid scenario (rate and duration must be > 0)");
        return -1;
    }
    r->n_total = r->scen.count;
    r->res->rate_hz = cfg->scenario.rate_hz;
    r->res->has_truth = true;
    return 0;
}

/* Sample i: filter input, time and truth (NaN when unknown). */
static void sim_get_sample(sim_run_t *r, uint64_t i, imuq_filter_sample_t *fs, double *t,
                           double truth_q[4])
{
    const imuq_sim_config_t *cfg = r->cfg;
    memset(fs, 0, sizeof *fs);
    if (cfg->replay != NULL) {
        const imuq_imu_row_t *row = &cfg->replay->rows[i];
        *t = row->t - cfg->replay->rows[0].t;
        memcpy(fs->gyr, row->gyr, sizeof fs->gyr);
        memcpy(fs->acc, row->acc, sizeof fs->acc);
        memcpy(fs->mag, row->mag, sizeof fs->mag);
        fs->has_mag = cfg->replay->has_mag && !cfg->six_d;
        if (cfg->replay->has_truth && isfinite(row->truth[0])) {
            memcpy(truth_q, row->truth, 4U * sizeof truth_q[0]);
        }
    } else {
        imuq_scenario_sample_t smp;
        (void)imuq_scenario_next(&r->scen, &smp);
        *t = smp.t_s;
        memcpy(fs->gyr, smp.gyr, sizeof fs->gyr);
        memcpy(fs->acc, smp.acc, sizeof fs->acc);
        memcpy(fs->mag, smp.mag, sizeof fs->mag);
        fs->has_mag = !cfg->six_d;
        memcpy(truth_q, smp.q, 4U * sizeof truth_q[0]);
        r->res->sensor_saturated += smp.saturated;
        r->clipped = smp.saturated != 0U;
    }
    if (cfg->mount != IMUQ_ALIGN_PX_PY_PZ || cfg->mag_distort || cfg->mag_cal) {
        sim_front_end(r, fs, *t);
    }
}

/* Error statistics and the per-sample record. */
static void sim_account(sim_run_t *r, double t, const double truth_q[4], const double est_q[4])
{
    double truth_e[3] = {DNAN, DNAN, DNAN};
    double est_e[3];
    double e_deg = DNAN;
    int a;
    quat_to_euler_d(est_q, est_e);
    if (isfinite(truth_q[0])) {
        double de[3];
        quat_to_euler_d(truth_q, truth_e);
        e_deg = angle_between_deg(truth_q, est_q);
        for (a = 0; a < 3; ++a) {
            de[a] = wrap180((est_e[a] - truth_e[a]) * RAD2DEG);
        }
        acc_add(&r->acc_all, e_deg, de);
        if (t >= r->cfg->warmup_s) {
            acc_add(&r->acc_warm, e_deg, de);
        }
        r->res->final_err_deg = e_deg;
    }
    if (r->res->rec != NULL) {
        imuq_sim_record_t *rec = &r->res->rec[r->res->nrec++];
        rec->t_s = t;
        for (a = 0; a < 3; ++a) {
            rec->truth_deg[a] = truth_e[a] * RAD2DEG;
            rec->est_deg[a] = est_e[a] * RAD2DEG;
        }
        rec->err_deg = e_deg;
        memcpy(rec->est_q, est_q, sizeof rec->est_q);
        memcpy(rec->truth_q, truth_q, sizeof rec->truth_q);
        rec->flags = r->ad->flags(r->fstate);
        rec->clipped = r->clipped;
    }
}

/* Accounts frames[0..n-1] and sends them to every sink. Returns 0 or -1 (err). */
static int sim_send(sim_run_t *r, const imuq_can_frame_t *frames, size_t n, uint64_t ts_us)
{
    imuq_sim_result_t *res = r->res;
    size_t k;
    int rc = 0;
    for (k = 0U; k < n; ++k) {
        size_t s;
        ++res->frames_total;
        res->bits_worst += imuq_can_frame_bits_worst(&frames[k]);
        res->bits_nostuff += imuq_can_frame_bits_nostuff(&frames[k]);
        for (s = 0U; s < r->nsinks; ++s) {
            int sr = imuq_transport_send(r->sinks[s], &frames[k], ts_us);
            if (sr == IMUQ_TR_DROPPED) {
                ++res->send_dropped;
            } else if (sr != IMUQ_TR_OK) {
                ++res->send_errors;
                (void)snprintf(r->err, r->err_len, "%s sink: %s", r->sinks[s]->kind,
                               r->sinks[s]->err);
                rc = -1;
            }
        }
    }
    return rc;
}

/* Live sinks (SocketCAN, SLCAN) may deliver frames for the module (DroneCAN GetNodeInfo,
 * CANopen NMT / SDO): handle what is waiting, send the answers. Returns 0 or -1 (err). */
static int sim_poll(sim_run_t *r, uint64_t ts_us, uint32_t flags, uint32_t errors)
{
    size_t s;
    int rc = 0;
    if (r->cfg->protocol == IMUQ_SIM_PROTO_IMUQ) {
        return 0;
    }
    for (s = 0U; s < r->nsinks && rc == 0; ++s) {
        imuq_transport_t *t = r->sinks[s];
        imuq_can_frame_t in;
        uint64_t in_ts = 0U;
        int guard;
        if (strcmp(t->kind, "socketcan") != 0 && strcmp(t->kind, "slcan") != 0) {
            continue;
        }
        for (guard = 0; guard < 64 && rc == 0; ++guard) {
            imuq_can_frame_t out[IMUQ_SIM_PROTO_MAX_FRAMES];
            size_t n = 0U;
            if (imuq_transport_recv(t, &in, &in_ts, 0) != IMUQ_TR_OK) {
                break;
            }
            imuq_sim_proto_receive(&r->proto, &in, ts_us, flags, errors, out,
                                   IMUQ_SIM_PROTO_MAX_FRAMES, &n);
            rc = sim_send(r, out, n, ts_us);
        }
    }
    return rc;
}

/* The module's CAN output for one sample, to every sink. Returns 0 or -1 (err). */
static int sim_emit(sim_run_t *r, uint64_t i, double t, imuq_quat_f32_t q,
                    const imuq_filter_sample_t *fs, float dt_s)
{
    imuq_sim_result_t *res = r->res;
    imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_frame_t frames[IMUQ_SIM_PROTO_MAX_FRAMES];
    size_t nf = 0U;
    imuq_status_t st;
    uint64_t t_us = (uint64_t)floor(t * 1e6 + 0.5);
    const uint32_t flags = r->ad->flags(r->fstate);
    const uint32_t errors = (uint32_t)(res->send_errors + res->send_dropped);
    if (r->cfg->protocol != IMUQ_SIM_PROTO_IMUQ) {
        imuq_sim_proto_sample_t ps;
        size_t k;
        memset(&ps, 0, sizeof ps);
        ps.t_us = r->t0_us + t_us;
        ps.q = q;
        for (k = 0U; k < 3U; ++k) {
            ps.gyr[k] = fs->gyr[k];
            ps.acc[k] = fs->acc[k];
            ps.mag_ga[k] = fs->mag[k] / 100.0f; /* uT -> gauss */
        }
        ps.has_mag = fs->has_mag && !r->cfg->six_d;
        {
            imuq_euler_f32_t e;
            (void)imuq_quat_to_euler_f32(q, &e);
            ps.euler_rad[0] = e.roll;
            ps.euler_rad[1] = e.pitch;
            ps.euler_rad[2] = e.yaw;
        }
        ps.rejected = (uint32_t)res->filter_errors;
        ps.dt_s = dt_s;
        ps.flags = flags;
        ps.errors = errors;
        if (imuq_sim_proto_emit(&r->proto, &ps, frames, IMUQ_SIM_PROTO_MAX_FRAMES, &nf, r->err,
                                r->err_len) != 0) {
            return -1;
        }
        if (sim_send(r, frames, nf, r->t0_us + t_us) != 0) {
            return -1;
        }
        return sim_poll(r, r->t0_us + t_us, flags, errors);
    }
    v.quat = q;
    (void)imuq_quat_to_euler_f32(q, &v.euler);
    v.gyr_rad_s.x = fs->gyr[0];
    v.gyr_rad_s.y = fs->gyr[1];
    v.gyr_rad_s.z = fs->gyr[2];
    v.acc_m_s2.x = fs->acc[0];
    v.acc_m_s2.y = fs->acc[1];
    v.acc_m_s2.z = fs->acc[2];
    v.flags = flags;
    v.rejected_samples = (uint32_t)res->filter_errors;
    v.errors = errors;
    v.sample_count = (uint32_t)i;
    v.timestamp_us = (uint32_t)(t_us & 0xFFFFFFFFU);
    st = imuq_can_tx_step(&r->tx, &v, frames, IMUQ_CAN_MSG_COUNT, &nf);
    if (st < 0) {
        (void)snprintf(r->err, r->err_len, "CAN encoder: %s", imuq_status_str(st));
        return -1;
    }
    return sim_send(r, frames, nf, r->t0_us + t_us);
}

/* One sample through the filter and out. Returns 0 or -1 (err). */
static int sim_step(sim_run_t *r, uint64_t i)
{
    imuq_filter_sample_t fs;
    double t = 0.0;
    double dt;
    double truth_q[4] = {DNAN, DNAN, DNAN, DNAN};
    double est_q[4];
    imuq_quat_f32_t q;
    sim_get_sample(r, i, &fs, &t, truth_q);
    dt = (i == 0U) ? 1.0 / r->res->rate_hz : t - r->prev_t;
    r->prev_t = t;
    if (!(dt > 0.0)) {
        dt = 1.0 / r->res->rate_hz; /* a repeated time stamp: keep the nominal step */
    }
    if (r->cfg->realtime) {
        sleep_until(&r->wall0, t);
    }
    if (r->ad->update(r->fstate, &fs, (float)dt) < 0) {
        ++r->res->filter_errors;
    }
    q = r->ad->quat(r->fstate);
    est_q[0] = (double)q.w;
    est_q[1] = (double)q.x;
    est_q[2] = (double)q.y;
    est_q[3] = (double)q.z;
    sim_account(r, t, truth_q, est_q);
    ++r->res->samples;
    return sim_emit(r, i, t, q, &fs, (float)dt);
}

int imuq_sim_run(const imuq_sim_config_t *cfg, imuq_transport_t *const *sinks, size_t nsinks,
                 imuq_sim_result_t *res, char *err, size_t err_len)
{
    sim_run_t r;
    uint64_t i;
    size_t m;
    int rc = 0;

    memset(res, 0, sizeof *res);
    memset(&r, 0, sizeof r);
    if (cfg == NULL || (nsinks > 0U && sinks == NULL)) {
        (void)snprintf(err, err_len, "no configuration");
        return -1;
    }
    r.cfg = cfg;
    r.sinks = sinks;
    r.nsinks = nsinks;
    r.res = res;
    r.err = err;
    r.err_len = err_len;
    res->magcal_t_s = -1.0;
    if (cfg->mag_cal && imuq_magcal_init_f32(&r.cal, &imuq_magcal_default_config_f32) != IMUQ_OK) {
        (void)snprintf(err, err_len, "magnetometer calibrator: bad default configuration");
        return -1;
    }
    if (sim_open_input(&r) != 0) {
        return -1;
    }
    if (imuq_can_tx_init(&r.tx, &cfg->tx) != IMUQ_OK) {
        (void)snprintf(err, err_len, "invalid CAN configuration (node 0..15, IDs in range)");
        return -1;
    }
    res->protocol = cfg->protocol;
    if (cfg->protocol != IMUQ_SIM_PROTO_IMUQ &&
        imuq_sim_proto_init(&r.proto, cfg->protocol, &cfg->dronecan, &cfg->canopen, err,
                            err_len) != 0) {
        return -1;
    }
    r.ad = make_filter(cfg, res->rate_hz, &r.fstate, res, err, err_len);
    if (r.ad == NULL) {
        return -1;
    }
    if (cfg->record) {
        res->rec = calloc((size_t)r.n_total, sizeof *res->rec);
        if (res->rec == NULL) {
            (void)snprintf(err, err_len, "out of memory");
            r.ad->destroy(r.fstate);
            return -1;
        }
    }
    r.t0_us = cfg->t0_us;
    (void)clock_gettime(CLOCK_MONOTONIC, &r.wall0);
    if (cfg->realtime) {
        struct timespec now;
        (void)clock_gettime(CLOCK_REALTIME, &now);
        r.t0_us = (uint64_t)now.tv_sec * 1000000U + (uint64_t)now.tv_nsec / 1000U;
    }
    for (i = 0U; i < r.n_total && rc == 0; ++i) {
        rc = sim_step(&r, i);
    }
    for (m = 0U; m < IMUQ_CAN_MSG_COUNT; ++m) {
        res->frames[m] = r.tx.frames_sent[m];
    }
    res->encode_saturated = r.tx.saturated;
    res->encode_not_finite = r.tx.not_finite;
    if (cfg->protocol != IMUQ_SIM_PROTO_IMUQ) {
        for (m = 0U; m < IMUQ_SIM_PROTO_MSGS; ++m) {
            res->proto_frames[m] = r.proto.frames[m];
            res->proto_transfers[m] = r.proto.transfers[m];
        }
        res->encode_saturated = r.proto.saturated;
        res->encode_not_finite = r.proto.not_finite;
        res->rx_frames = r.proto.rx_frames;
        res->rx_errors = r.proto.rx_errors;
    }
    res->duration_s = (double)res->samples / res->rate_hz;
    acc_finish(&r.acc_all, &res->all);
    acc_finish(&r.acc_warm, &res->after_warmup);
    if (cfg->replay == NULL && r.ad->bias != NULL) {
        const imuq_vec3_f32_t b = r.ad->bias(r.fstate);
        res->has_bias = true;
        res->bias_est_rad_s[0] = (double)b.x;
        res->bias_est_rad_s[1] = (double)b.y;
        res->bias_est_rad_s[2] = (double)b.z;
        for (m = 0U; m < 3U; ++m) {
            res->bias_true_rad_s[m] = cfg->scenario.gyro_bias_rad_s[m];
        }
    }
    r.ad->destroy(r.fstate);
    return rc;
}

double imuq_sim_bus_load_pct(const imuq_sim_result_t *res, double bitrate_bps)
{
    if (res == NULL || !(res->duration_s > 0.0) || !(bitrate_bps > 0.0)) {
        return 0.0;
    }
    return 100.0 * (double)res->bits_worst / (res->duration_s * bitrate_bps);
}

/* The summary's gyro bias line (a built-in run: the estimate against the scenario's bias). */
static void print_bias(FILE *out, const imuq_sim_result_t *res)
{
    if (!res->has_bias) {
        return;
    }
    double e[3];
    double n2 = 0.0;
    double mx = 0.0;
    for (int a = 0; a < 3; ++a) {
        e[a] = (res->bias_est_rad_s[a] - res->bias_true_rad_s[a]) * RAD2DEG;
        n2 += e[a] * e[a];
        mx = fabs(e[a]) > mx ? fabs(e[a]) : mx;
    }
    (void)fprintf(out, "  gyro bias         estimate (%.3f, %.3f, %.3f) deg/s, true (%.3f, %.3f, %.3f); "
                 "error %.3f deg/s (largest axis %.3f)\n",
            res->bias_est_rad_s[0] * RAD2DEG, res->bias_est_rad_s[1] * RAD2DEG,
            res->bias_est_rad_s[2] * RAD2DEG, res->bias_true_rad_s[0] * RAD2DEG,
            res->bias_true_rad_s[1] * RAD2DEG, res->bias_true_rad_s[2] * RAD2DEG, sqrt(n2), mx);
}

void imuq_sim_print_summary(FILE *out, const imuq_sim_result_t *res)
{
    size_t m;
    (void)fprintf(out, "imuq-sim summary\n");
    (void)fprintf(out, "  filter            %s%s%s%s\n", res->filter,
            res->filter_note[0] != '\0' ? " (" : "", res->filter_note,
            res->filter_note[0] != '\0' ? ")" : "");
    (void)fprintf(out, "  samples           %llu at %.1f Hz (%.2f s)\n",
            (unsigned long long)res->samples, res->rate_hz, res->duration_s);
    (void)fprintf(out, "  protocol          %s\n", imuq_sim_protocol_name(res->protocol));
    (void)fprintf(out, "  frames            %llu\n", (unsigned long long)res->frames_total);
    for (m = 0U; res->protocol != IMUQ_SIM_PROTO_IMUQ && m < IMUQ_SIM_PROTO_MSGS; ++m) {
        if (res->proto_frames[m] > 0U) {
            (void)fprintf(out, "    %-22s  %6u frames, %6u transfers  (%.1f /s)\n",
                          imuq_sim_proto_msg_name(res->protocol, m), (unsigned)res->proto_frames[m],
                          (unsigned)res->proto_transfers[m],
                          res->duration_s > 0.0 ? (double)res->proto_transfers[m] / res->duration_s
                                                : 0.0);
        }
    }
    if (res->rx_frames > 0U) {
        (void)fprintf(out, "  received          %llu frames (%llu rejected)\n",
                      (unsigned long long)res->rx_frames, (unsigned long long)res->rx_errors);
    }
    for (m = 0U; m < IMUQ_CAN_MSG_COUNT; ++m) {
        if (res->frames[m] > 0U) {
            (void)fprintf(out, "    %-14s  %6u  (%.1f /s)\n", imuq_can_msg_name((imuq_can_msg_t)m),
                    (unsigned)res->frames[m],
                    res->duration_s > 0.0 ? (double)res->frames[m] / res->duration_s : 0.0);
        }
    }
    (void)fprintf(out, "  bus load          %.1f %% at 500 kbit/s, %.1f %% at 1 Mbit/s "
                 "(worst-case bit stuffing; %.1f kbit/s)\n",
            imuq_sim_bus_load_pct(res, 500000.0), imuq_sim_bus_load_pct(res, 1000000.0),
            res->duration_s > 0.0 ? (double)res->bits_worst / res->duration_s / 1000.0 : 0.0);
    (void)fprintf(out, "  send              %llu dropped, %llu errors; encoder saturated %u, "
                 "non-finite %u; filter errors %llu\n",
            (unsigned long long)res->send_dropped, (unsigned long long)res->send_errors,
            (unsigned)res->encode_saturated, (unsigned)res->encode_not_finite,
            (unsigned long long)res->filter_errors);
    if (res->has_truth && res->all.n > 0U) {
        (void)fprintf(out, "  orientation error (vs truth, %llu samples): rms %.2f deg, max %.2f deg, "
                     "final %.2f deg\n",
                (unsigned long long)res->all.n, res->all.rms_deg, res->all.max_deg,
                res->final_err_deg);
        (void)fprintf(out, "    after warm-up (%llu samples): rms %.2f deg, max %.2f deg; "
                     "roll %.2f, pitch %.2f, yaw %.2f deg rms\n",
                (unsigned long long)res->after_warmup.n, res->after_warmup.rms_deg,
                res->after_warmup.max_deg, res->after_warmup.axis_rms_deg[0],
                res->after_warmup.axis_rms_deg[1], res->after_warmup.axis_rms_deg[2]);
    } else {
        (void)fprintf(out, "  orientation error n/a (the input has no truth)\n");
    }
    print_bias(out, res);
    if (res->magcal.samples > 0U || res->magcal_t_s >= 0.0) {
        (void)fprintf(out, "  magnetometer      %s: %u parameters, fit error %.2f %%, coverage %.0f %%, "
                     "field %.1f uT, first solution at %.1f s\n",
                (res->magcal.state == IMUQ_MAGCAL_CALIBRATED) ? "calibrated" : "keep rotating",
                (unsigned)res->magcal.params, (double)res->magcal.fit_error_pct,
                (double)res->magcal.coverage_pct, (double)res->magcal.field_ut, res->magcal_t_s);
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
    (void)fprintf(f, "t_s,truth_roll_deg,truth_pitch_deg,truth_yaw_deg,est_roll_deg,est_pitch_deg,"
               "est_yaw_deg,err_deg\n");
    for (i = 0U; i < res->nrec; ++i) {
        const imuq_sim_record_t *r = &res->rec[i];
        (void)fprintf(f, "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n", r->t_s, r->truth_deg[0],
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

static void viewer_get(const void *ctx, size_t i, imuq_viewer_sample_t *out)
{
    const imuq_sim_record_t *rec = &((const imuq_sim_result_t *)ctx)->rec[i];
    out->t_s = rec->t_s;
    memcpy(out->est_q, rec->est_q, sizeof out->est_q);
    memcpy(out->truth_q, rec->truth_q, sizeof out->truth_q);
    out->flags = rec->flags | (rec->clipped ? IMUQ_VIEWER_FLAG_CLIPPED : 0U);
}

int imuq_sim_write_html(const char *path, const imuq_sim_result_t *res, const char *title,
                        char *err, size_t err_len)
{
    imuq_viewer_input_t in;
    if (res == NULL || res->rec == NULL) {
        (void)snprintf(err, err_len, "%s: nothing recorded", path);
        return -1;
    }
    in.title = title;
    in.filter = res->filter;
    in.earth = "enu"; /* the simulator's filters run in ENU */
    in.n = res->nrec;
    in.get = viewer_get;
    in.ctx = res;
    in.max_points = 0U;
    return imuq_viewer_write_html(path, &in, err, err_len);
}
