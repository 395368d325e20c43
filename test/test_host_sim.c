/* host_sim simulator: the synthetic scenario is self-consistent, bus time of frames, the SVG
 * writer, and the whole sim end to end through the in-memory transport (every frame decodes,
 * 0 CRC errors, 0 lost frames, the filter tracks the truth), the viewer page writer. */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/busload.h"
#include "sim/imu_csv.h"
#include "imuq_test.h"
#include "sim/scenario.h"
#include "sim/sim.h"
#include "sim/svg.h"
#include "sim/viewer.h"
#include "transport/transport.h"

void setUp(void) {}
void tearDown(void) {}

#define PI 3.14159265358979323846

typedef struct qd {
    double w, x, y, z;
} qd_t;

static void qmul(const double a[4], const double b[4], double o[4])
{
    o[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
    o[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
    o[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
    o[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

/* ---- scenario ------------------------------------------------------------------------------ */

static void test_scenario_GyroTruthIntegratesToTheTruthOrientation(void)
{
    imuq_scenario_config_t c = imuq_scenario_default_config();
    double qi[4];
    double q[4];
    double e[3];
    double g[3];
    double a[3];
    const double h = 1e-3;
    long k;
    imuq_scenario_truth(&c, 0.0, qi, e, g, a);
    for (k = 0; k < 20000; ++k) {
        double d[4];
        double qn[4];
        double n;
        imuq_scenario_truth(&c, ((double)k + 0.5) * h, q, e, g, a); /* midpoint rate */
        n = 0.5 * h * sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
        d[0] = cos(n);
        d[1] = (n > 0.0) ? g[0] * 0.5 * h * sin(n) / n : 0.0;
        d[2] = (n > 0.0) ? g[1] * 0.5 * h * sin(n) / n : 0.0;
        d[3] = (n > 0.0) ? g[2] * 0.5 * h * sin(n) / n : 0.0;
        qmul(qi, d, qn);
        memcpy(qi, qn, sizeof qi);
    }
    imuq_scenario_truth(&c, 20.0, q, e, g, a);
    {
        const qd_t truth = {q[0], q[1], q[2], q[3]};
        const qd_t integrated = {qi[0], qi[1], qi[2], qi[3]};
        TEST_ASSERT_QUAT_WITHIN(1e-4, truth, integrated);
    }
}

static void test_scenario_SensorsAtRestSeeGravityAndTheDippedField(void)
{
    imuq_scenario_config_t c = imuq_scenario_default_config();
    imuq_scenario_t s;
    imuq_scenario_sample_t o;
    int i;
    c.gyro_noise_rad_s = 0.0;
    c.acc_noise_m_s2 = 0.0;
    c.mag_noise_ut = 0.0;
    c.translate = false;
    TEST_ASSERT_EQUAL_INT(0, imuq_scenario_init(&s, &c));
    for (i = 0; i < 1000 && imuq_scenario_next(&s, &o) == 1; ++i) {
        double an = sqrt((double)(o.acc[0] * o.acc[0] + o.acc[1] * o.acc[1] + o.acc[2] * o.acc[2]));
        double mn = sqrt((double)(o.mag[0] * o.mag[0] + o.mag[1] * o.mag[1] + o.mag[2] * o.mag[2]));
        double cosang = (double)(o.acc[0] * o.mag[0] + o.acc[1] * o.mag[1] + o.acc[2] * o.mag[2]) /
                        (an * mn);
        int k;
        TEST_ASSERT_FLOAT_WITHIN(0.01, 9.80665, an);
        TEST_ASSERT_FLOAT_WITHIN(0.3, 50.0, mn);
        /* angle between up and the field: 90 deg + 60 deg dip */
        TEST_ASSERT_FLOAT_WITHIN(0.5, 150.0, acos(cosang) * 180.0 / PI);
        for (k = 0; k < 3; ++k) {
            /* int16 quantisation: the float is exactly count * LSB; gyro carries the bias */
            TEST_ASSERT_FLOAT_WITHIN(1e-6, (double)o.raw_gyr[k] * c.gyro_lsb_rad_s, o.gyr[k]);
            TEST_ASSERT_FLOAT_WITHIN(0.5 * c.gyro_lsb_rad_s + 1e-9,
                                     o.gyr_true[k] + c.gyro_bias_rad_s[k], o.gyr[k]);
        }
        TEST_ASSERT_EQUAL_UINT(0U, o.saturated);
    }
    TEST_ASSERT_EQUAL_INT(1000, i);
}

static void test_scenario_BootsAtRestThenMovesSmoothly(void)
{
    /* the default scenario: 2 s at rest, level and facing north; then the motion fades in */
    imuq_scenario_config_t c = imuq_scenario_default_config();
    double q[4];
    double e[3];
    double g[3];
    double a[3];
    double t;
    double peak = 0.0;
    TEST_ASSERT_FLOAT_WITHIN(1e-12, 2.0, c.rest_s);
    for (t = 0.0; t < 2.0; t += 0.01) {
        int k;
        imuq_scenario_truth(&c, t, q, e, g, a);
        TEST_ASSERT_FLOAT_WITHIN(1e-12, 1.0, q[0]);
        for (k = 0; k < 3; ++k) {
            TEST_ASSERT_FLOAT_WITHIN(1e-12, 0.0, e[k]);
            TEST_ASSERT_FLOAT_WITHIN(1e-12, 0.0, g[k]);
            TEST_ASSERT_FLOAT_WITHIN(1e-12, 0.0, a[k]);
        }
    }
    /* continuous start: just after the rest the rates are still small */
    imuq_scenario_truth(&c, 2.01, q, e, g, a);
    TEST_ASSERT_TRUE(sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]) < 0.05);
    /* then the combined motion with linear acceleration of a few m/s^2 */
    for (t = 2.0; t < 20.0; t += 0.005) {
        double n;
        imuq_scenario_truth(&c, t, q, e, g, a);
        n = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        peak = n > peak ? n : peak;
    }
    TEST_ASSERT_TRUE(peak > 3.0 && peak < 7.0);
    /* rest 0, ramp 0: the motion from the first sample, as before the rest phase existed */
    c.rest_s = 0.0;
    c.ramp_s = 0.0;
    imuq_scenario_truth(&c, 0.0, q, e, g, a);
    TEST_ASSERT_FLOAT_WITHIN(1e-9, 25.0 * sin(0.6), e[1] * 180.0 / PI);
    c.rest_s = -1.0;
    {
        imuq_scenario_t s;
        TEST_ASSERT_EQUAL_INT(-1, imuq_scenario_init(&s, &c));
    }
}

static void test_scenario_DefaultIs20sAt200HzAndEndsCleanly(void)
{
    imuq_scenario_config_t c = imuq_scenario_default_config();
    imuq_scenario_t s;
    imuq_scenario_sample_t o;
    unsigned long n = 0U;
    TEST_ASSERT_EQUAL_INT(0, imuq_scenario_init(&s, &c));
    while (imuq_scenario_next(&s, &o) == 1) {
        ++n;
    }
    TEST_ASSERT_EQUAL_UINT(4000U, n);
    TEST_ASSERT_FLOAT_WITHIN(1e-9, 19.995, o.t_s);
    c.rate_hz = 0.0;
    TEST_ASSERT_EQUAL_INT(-1, imuq_scenario_init(&s, &c));
    c.rate_hz = (double)NAN;
    TEST_ASSERT_EQUAL_INT(-1, imuq_scenario_init(&s, &c));
}

/* ---- bus time ------------------------------------------------------------------------------ */

static void test_busload_WorstCaseBits_MatchTheStandardFigures(void)
{
    imuq_can_frame_t f;
    memset(&f, 0, sizeof f);
    f.len = 8U;
    TEST_ASSERT_EQUAL_UINT(135U, imuq_can_frame_bits_worst(&f)); /* 11-bit, 8 bytes */
    TEST_ASSERT_EQUAL_UINT(111U, imuq_can_frame_bits_nostuff(&f));
    f.extended = true;
    TEST_ASSERT_EQUAL_UINT(160U, imuq_can_frame_bits_worst(&f)); /* 29-bit, 8 bytes */
    f.extended = false;
    f.len = 0U;
    TEST_ASSERT_EQUAL_UINT(55U, imuq_can_frame_bits_worst(&f));
    /* FD, 11-bit, 64 bytes, one bit rate: 22 + 512 + floor(533/4) + 4 + 21 + 7 + 13 */
    f.fd = true;
    f.len = 64U;
    TEST_ASSERT_EQUAL_UINT(712U, imuq_can_frame_bits_worst(&f));
    /* FD, 11-bit, 16 bytes: 22 + 128 + floor(149/4) + 4 + 17 + 6 + 13 */
    f.len = 16U;
    TEST_ASSERT_EQUAL_UINT(227U, imuq_can_frame_bits_worst(&f));
    TEST_ASSERT_EQUAL_UINT(0U, imuq_can_frame_bits_worst(NULL));
}

/* ---- SVG ----------------------------------------------------------------------------------- */

static char *svg_to_string(const imuq_svg_plot_t *plot, int *rc)
{
    char *buf = NULL;
    size_t len = 0U;
    FILE *f = open_memstream(&buf, &len);
    TEST_ASSERT_NOT_NULL(f);
    *rc = imuq_svg_write(f, plot);
    fclose(f);
    return buf;
}

static size_t count_of(const char *s, const char *what)
{
    size_t n = 0U;
    const char *p = s;
    while ((p = strstr(p, what)) != NULL) {
        ++n;
        p += strlen(what);
    }
    return n;
}

/* Every "x,y" pair of every points="..." lies inside the canvas. */
static void assert_points_inside(const char *svg, double w, double h)
{
    const char *p = svg;
    size_t pairs = 0U;
    while ((p = strstr(p, "points=\"")) != NULL) {
        p += 8;
        while (*p != '"') {
            char *end;
            double x = strtod(p, &end);
            double y;
            TEST_ASSERT_TRUE(end != p && *end == ',');
            y = strtod(end + 1, &end);
            TEST_ASSERT_TRUE(x >= 0.0 && x <= w && y >= 0.0 && y <= h);
            ++pairs;
            p = end;
            while (*p == ' ') {
                ++p;
            }
        }
    }
    TEST_ASSERT_TRUE(pairs > 0U);
}

static void test_svg_Plot_IsWellFormedWithLinesInsideTheCanvas(void)
{
    enum { N = 5000 };
    static double t[N];
    static double y1[N];
    static double y2[N];
    imuq_svg_series_t s[2];
    imuq_svg_panel_t pan[2];
    imuq_svg_plot_t plot;
    char *svg;
    int rc;
    size_t i;
    for (i = 0U; i < N; ++i) {
        t[i] = (double)i * 0.004;
        y1[i] = 30.0 * sin(t[i]);
        /* a wrapping angle: one jump from +180 to -180 */
        y2[i] = fmod(100.0 * t[i], 360.0) - 180.0;
    }
    y1[100] = (double)NAN; /* a gap */
    memset(s, 0, sizeof s);
    s[0].label = "roll <est> & co";
    s[0].color = "#d62728";
    s[0].x = t;
    s[0].y = y1;
    s[0].n = N;
    s[1].label = "yaw";
    s[1].color = "#1f77b4";
    s[1].x = t;
    s[1].y = y2;
    s[1].n = N;
    s[1].dashed = true;
    s[1].break_jump = 180.0;
    pan[0].y_label = "roll (deg)";
    pan[0].series = &s[0];
    pan[0].nseries = 1U;
    pan[0].y_min = 0.0;
    pan[0].y_max = 0.0;
    pan[1].y_label = "yaw (deg)";
    pan[1].series = &s[1];
    pan[1].nseries = 1U;
    pan[1].y_min = -180.0;
    pan[1].y_max = 180.0;
    plot.title = "test \"plot\"";
    plot.x_label = "time (s)";
    plot.panels = pan;
    plot.npanels = 2U;
    plot.width = 800;
    plot.panel_height = 150;
    svg = svg_to_string(&plot, &rc);
    TEST_ASSERT_EQUAL_INT(0, rc);
    TEST_ASSERT_NOT_NULL(svg);
    TEST_ASSERT_TRUE(strncmp(svg, "<?xml", 5) == 0);
    TEST_ASSERT_NOT_NULL(strstr(svg, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"800\""));
    TEST_ASSERT_TRUE(strcmp(svg + strlen(svg) - 7, "</svg>\n") == 0);
    /* roll: split by the NaN gap; yaw: 20 s at 100 deg/s wraps 5 times -> 6 lines */
    TEST_ASSERT_EQUAL_UINT(2U + 6U, count_of(svg, "<polyline"));
    TEST_ASSERT_EQUAL_UINT(count_of(svg, "<g>"), count_of(svg, "</g>"));
    TEST_ASSERT_EQUAL_UINT(count_of(svg, "<text"), count_of(svg, "</text>"));
    TEST_ASSERT_NOT_NULL(strstr(svg, "roll &lt;est&gt; &amp; co"));
    TEST_ASSERT_NOT_NULL(strstr(svg, "test &quot;plot&quot;"));
    TEST_ASSERT_NULL(strstr(svg, "nan"));
    TEST_ASSERT_NULL(strstr(svg, "inf"));
    TEST_ASSERT_NOT_NULL(strstr(svg, "stroke-dasharray"));
    assert_points_inside(svg, 800.0, 40.0 + 45.0 + 2.0 * 150.0 + 18.0);
    /* thinned: far fewer points than samples */
    TEST_ASSERT_TRUE(count_of(svg, ",") < 2U * IMUQ_SVG_MAX_POINTS + 200U);
    free(svg);
}

static void test_svg_EmptyPlotOrTinySize_IsRefused(void)
{
    imuq_svg_plot_t plot;
    imuq_svg_panel_t pan;
    int rc;
    char *svg;
    memset(&plot, 0, sizeof plot);
    memset(&pan, 0, sizeof pan);
    plot.width = 800;
    plot.panel_height = 150;
    svg = svg_to_string(&plot, &rc);
    TEST_ASSERT_EQUAL_INT(-1, rc);
    free(svg);
    plot.panels = &pan;
    plot.npanels = 1U;
    plot.width = 50;
    svg = svg_to_string(&plot, &rc);
    TEST_ASSERT_EQUAL_INT(-1, rc);
    free(svg);
}

static void test_svg_NiceStep_IsOneTwoOrFiveTimesAPowerOfTen(void)
{
    TEST_ASSERT_FLOAT_WITHIN(1e-12, 1.0, imuq_svg_nice_step(10.0, 10));
    TEST_ASSERT_FLOAT_WITHIN(1e-12, 2.0, imuq_svg_nice_step(7.0, 4));
    TEST_ASSERT_FLOAT_WITHIN(1e-12, 100.0, imuq_svg_nice_step(360.0, 4));
    TEST_ASSERT_FLOAT_WITHIN(1e-12, 0.05, imuq_svg_nice_step(0.2, 4));
    TEST_ASSERT_FLOAT_WITHIN(1e-12, 1.0, imuq_svg_nice_step(0.0, 4));
    TEST_ASSERT_FLOAT_WITHIN(1e-12, 1.0, imuq_svg_nice_step((double)NAN, 4));
}

/* ---- the whole sim through the in-memory bus ---------------------------------------------- */

typedef struct decoded {
    unsigned long frames;
    unsigned long ok;
    unsigned long per_msg[IMUQ_CAN_MSG_COUNT];
    unsigned long crc;
    unsigned long lost;
    unsigned long other;
    imuq_quat_f32_t last_quat;
} decoded_t;

static decoded_t decode_all(imuq_transport_t *rxt)
{
    decoded_t d;
    imuq_can_rx_t rx;
    imuq_can_rx_config_t rc = imuq_can_rx_default_config;
    imuq_can_frame_t f;
    uint64_t ts;
    memset(&d, 0, sizeof d);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_init(&rx, &rc));
    while (imuq_transport_recv(rxt, &f, &ts, 0) == IMUQ_TR_OK) {
        imuq_can_values_t v = imuq_can_values_zero();
        imuq_can_rx_result_t r;
        imuq_status_t s = imuq_can_rx_decode(&rx, &f, &v, &r);
        ++d.frames;
        d.lost += r.lost;
        if (s == IMUQ_OK) {
            ++d.ok;
            ++d.per_msg[r.msg];
            if (r.msg == IMUQ_CAN_MSG_QUAT) {
                d.last_quat = v.quat;
            }
        } else if (s == IMUQ_ERR_CRC) {
            ++d.crc;
        } else {
            ++d.other; /* IMUQ_INFO_SEQUENCE too: a gap is not expected here */
        }
    }
    return d;
}

static void run_sim_mem(bool fd, bool still)
{
    enum { CAP = 8192 };
    static imuq_can_frame_t store[CAP];
    static uint64_t ts_store[CAP];
    imuq_mem_bus_t bus;
    imuq_transport_t tx;
    imuq_transport_t rxt;
    imuq_transport_t *sinks[1];
    imuq_sim_config_t cfg = imuq_sim_default_config();
    imuq_sim_result_t res;
    char err[IMUQ_SIM_ERR_LEN] = "";
    decoded_t d;
    size_t m;
    int rc;
    cfg.scenario.duration_s = 10.0;
    cfg.scenario.translate = !still;
    cfg.record = true;
    if (fd) {
        cfg.tx.divider[IMUQ_CAN_MSG_FD_STATE] = 1U;
    }
    imuq_mem_bus_init(&bus, store, ts_store, CAP);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_mem_open(&tx, &bus));
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_mem_open(&rxt, &bus));
    sinks[0] = &tx;
    rc = imuq_sim_run(&cfg, sinks, 1U, &res, err, sizeof err);
    if (rc != 0) {
        imuq_test_printf("imuq_sim_run: %s\n", err);
    }
    TEST_ASSERT_EQUAL_INT(0, rc);
    TEST_ASSERT_EQUAL_UINT(2000U, res.samples);
    TEST_ASSERT_EQUAL_UINT(2000U, res.nrec);
    TEST_ASSERT_EQUAL_UINT(0U, res.send_dropped);
    TEST_ASSERT_EQUAL_UINT(res.frames_total, tx.sent);
    /* defaults: quat every sample, euler/gyro/accel every 2nd, status every 20th */
    TEST_ASSERT_EQUAL_UINT(2000U, res.frames[IMUQ_CAN_MSG_QUAT]);
    TEST_ASSERT_EQUAL_UINT(1000U, res.frames[IMUQ_CAN_MSG_EULER]);
    TEST_ASSERT_EQUAL_UINT(100U, res.frames[IMUQ_CAN_MSG_STATUS]);
    TEST_ASSERT_EQUAL_UINT(fd ? 2000U : 0U, res.frames[IMUQ_CAN_MSG_FD_STATE]);

    d = decode_all(&rxt);
    TEST_ASSERT_EQUAL_UINT(res.frames_total, d.frames);
    TEST_ASSERT_EQUAL_UINT(d.frames, d.ok);
    TEST_ASSERT_EQUAL_UINT(0U, d.crc);
    TEST_ASSERT_EQUAL_UINT(0U, d.lost);
    TEST_ASSERT_EQUAL_UINT(0U, d.other);
    for (m = 0U; m < IMUQ_CAN_MSG_COUNT; ++m) {
        TEST_ASSERT_EQUAL_UINT(res.frames[m], d.per_msg[m]);
    }
    /* the last quaternion on the bus is the filter's last estimate (int16 at 2^-14) */
    {
        const imuq_sim_record_t *r = &res.rec[res.nrec - 1U];
        double e[3];
        const double dq[4] = {(double)d.last_quat.w, (double)d.last_quat.x,
                              (double)d.last_quat.y, (double)d.last_quat.z};
        e[0] = atan2(2.0 * (dq[0] * dq[1] + dq[2] * dq[3]),
                     1.0 - 2.0 * (dq[1] * dq[1] + dq[2] * dq[2]));
        e[1] = asin(2.0 * (dq[0] * dq[2] - dq[3] * dq[1]));
        e[2] = atan2(2.0 * (dq[0] * dq[3] + dq[1] * dq[2]),
                     1.0 - 2.0 * (dq[2] * dq[2] + dq[3] * dq[3]));
        TEST_ASSERT_FLOAT_WITHIN(0.05, r->est_deg[0], e[0] * 180.0 / PI);
        TEST_ASSERT_FLOAT_WITHIN(0.05, r->est_deg[1], e[1] * 180.0 / PI);
        TEST_ASSERT_FLOAT_WITHIN(0.05, r->est_deg[2], e[2] * 180.0 / PI);
    }
    /* the filter follows the truth: the default (robust) filter stays within a few degrees
     * after warm-up, rotation only and with translation (a frame or sign mismatch gives tens of
     * degrees; a field wrongly rejected under linear acceleration gave 17 deg rms) */
    TEST_ASSERT_TRUE(res.has_truth);
    TEST_ASSERT_EQUAL_UINT(2000U, res.all.n);
    TEST_ASSERT_EQUAL_UINT(1600U, res.after_warmup.n);
    imuq_test_printf("filter %s%s: error after warm-up %.2f deg rms, %.2f max\n", res.filter,
                     still ? "" : " (translation)", res.after_warmup.rms_deg,
                     res.after_warmup.max_deg);
    TEST_ASSERT_TRUE(strcmp(res.filter, "robust") == 0);
    TEST_ASSERT_TRUE(res.after_warmup.rms_deg < 5.0);
    TEST_ASSERT_TRUE(isfinite(res.after_warmup.rms_deg));
    /* bus load: frames * worst-case bits over the duration */
    TEST_ASSERT_FLOAT_WITHIN(1e-9,
                             100.0 * (double)res.bits_worst / (10.0 * 500000.0),
                             imuq_sim_bus_load_pct(&res, 500000.0));
    imuq_sim_result_free(&res);
    imuq_transport_close(&tx);
    imuq_transport_close(&rxt);
}

static void test_sim_EndToEndThroughMemoryBus_AllFramesValidNoneLost(void)
{
    run_sim_mem(false, true);
}

static void test_sim_EndToEndWithFdAndTranslation_AllFramesValidNoneLost(void)
{
    run_sim_mem(true, false);
}

/* The printed summary of a run, as a malloc'd string (free it). */
static char *summary_of(const imuq_sim_result_t *res)
{
    char *buf = NULL;
    size_t len = 0U;
    FILE *f = open_memstream(&buf, &len);
    TEST_ASSERT_NOT_NULL(f);
    imuq_sim_print_summary(f, res);
    fclose(f);
    return buf;
}

static void test_sim_SummaryAndCsv_HoldTheFigures(void)
{
    imuq_sim_config_t cfg = imuq_sim_default_config();
    imuq_sim_result_t res;
    char err[IMUQ_SIM_ERR_LEN] = "";
    char *buf;
    FILE *f;
    char path[] = "/tmp/imuq_sim_test_XXXXXX";
    int fd;
    char line[256];
    unsigned long lines = 0U;
    cfg.scenario.duration_s = 1.0;
    cfg.record = true;
    TEST_ASSERT_EQUAL_INT(0, imuq_sim_run(&cfg, NULL, 0U, &res, err, sizeof err));
    buf = summary_of(&res);
    TEST_ASSERT_NOT_NULL(strstr(buf, "IMUQ_QUAT          200  (200.0 /s)"));
    TEST_ASSERT_NOT_NULL(strstr(buf, "at 500 kbit/s"));
    TEST_ASSERT_NOT_NULL(strstr(buf, "at 1 Mbit/s"));
    TEST_ASSERT_NOT_NULL(strstr(buf, "orientation error"));
    free(buf);
    fd = mkstemp(path);
    TEST_ASSERT_TRUE(fd >= 0);
    fclose(fdopen(fd, "w"));
    TEST_ASSERT_EQUAL_INT(0, imuq_sim_write_csv(path, &res, err, sizeof err));
    f = fopen(path, "r");
    TEST_ASSERT_NOT_NULL(f);
    TEST_ASSERT_NOT_NULL(fgets(line, sizeof line, f));
    TEST_ASSERT_TRUE(strncmp(line, "t_s,truth_roll_deg,truth_pitch_deg,truth_yaw_deg,est_roll_deg",
                             61) == 0);
    while (fgets(line, sizeof line, f) != NULL) {
        ++lines;
    }
    fclose(f);
    TEST_ASSERT_EQUAL_UINT(200U, lines);
    TEST_ASSERT_EQUAL_INT(0, imuq_sim_write_svg(path, &res, err, sizeof err));
    (void)remove(path);
    imuq_sim_result_free(&res);
}

/* The built-in run reports the filter's gyro bias estimate beside the scenario's bias (a
 * replay has no true bias and reports none): here rotation only from a 2 s rest, 20 s, the
 * default filter; the rest alone takes the error from 0.85 to below 0.1 deg/s. */
static void test_sim_GyroBias_ReportedAgainstTheScenario(void)
{
    imuq_sim_config_t cfg = imuq_sim_default_config();
    imuq_sim_result_t res;
    char err[IMUQ_SIM_ERR_LEN] = "";
    char *buf;
    double e2 = 0.0;
    int a;
    cfg.scenario.translate = false;
    for (a = 0; a < 3; ++a) {
        cfg.scenario.gyro_bias_rad_s[a] = 0.5 * 3.14159265358979323846 / 180.0;
    }
    TEST_ASSERT_EQUAL_INT(0, imuq_sim_run(&cfg, NULL, 0U, &res, err, sizeof err));
    TEST_ASSERT_TRUE(res.has_bias);
    for (a = 0; a < 3; ++a) {
        const double d = res.bias_est_rad_s[a] - res.bias_true_rad_s[a];
        TEST_ASSERT_FLOAT_WITHIN(1e-12, cfg.scenario.gyro_bias_rad_s[a], res.bias_true_rad_s[a]);
        e2 += d * d;
    }
    imuq_test_printf("    built-in scenario, 0.5 deg/s per axis: bias error %.4f deg/s after 20 s\n",
                     sqrt(e2) * 180.0 / 3.14159265358979323846);
    TEST_ASSERT_TRUE(sqrt(e2) * 180.0 / 3.14159265358979323846 < 0.1);
    buf = summary_of(&res);
    TEST_ASSERT_NOT_NULL(strstr(buf, "gyro bias         estimate ("));
    TEST_ASSERT_NOT_NULL(strstr(buf, "true (0.500, 0.500, 0.500)"));
    free(buf);
    imuq_sim_result_free(&res);
}

static void test_sim_ReplayCsv_GivesTheSameEstimateAsTheBuiltInRun(void)
{
    imuq_sim_config_t cfg = imuq_sim_default_config();
    imuq_sim_result_t built_in;
    imuq_sim_result_t replayed;
    imuq_scenario_t sc;
    imuq_scenario_sample_t smp;
    imuq_imu_data_t data;
    char err[IMUQ_SIM_ERR_LEN] = "";
    char path[] = "/tmp/imuq_sim_replay_XXXXXX";
    FILE *f;
    int fd;
    size_t i;
    double worst = 0.0;
    cfg.scenario.duration_s = 5.0;
    cfg.scenario.translate = false;
    cfg.record = true;
    TEST_ASSERT_EQUAL_INT(0, imuq_sim_run(&cfg, NULL, 0U, &built_in, err, sizeof err));

    /* the same samples as a replay CSV (floats printed so that they read back exactly) */
    fd = mkstemp(path);
    TEST_ASSERT_TRUE(fd >= 0);
    f = fdopen(fd, "w");
    TEST_ASSERT_NOT_NULL(f);
    (void)fprintf(f, "t,gx,gy,gz,ax,ay,az,mx,my,mz,qw,qx,qy,qz,moving\n");
    TEST_ASSERT_EQUAL_INT(0, imuq_scenario_init(&sc, &cfg.scenario));
    while (imuq_scenario_next(&sc, &smp) == 1) {
        (void)fprintf(f, "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.17g,%.17g,%.17g,%.17g,1\n",
                      smp.t_s, (double)smp.gyr[0], (double)smp.gyr[1], (double)smp.gyr[2],
                      (double)smp.acc[0], (double)smp.acc[1], (double)smp.acc[2],
                      (double)smp.mag[0], (double)smp.mag[1], (double)smp.mag[2], smp.q[0],
                      smp.q[1], smp.q[2], smp.q[3]);
    }
    TEST_ASSERT_EQUAL_INT(0, fclose(f));
    TEST_ASSERT_EQUAL_INT(0, imuq_imu_csv_load(path, &data, err, sizeof err));
    (void)remove(path);
    TEST_ASSERT_EQUAL_UINT(1000U, data.n);
    TEST_ASSERT_TRUE(data.has_mag && data.has_truth);

    cfg.replay = &data;
    TEST_ASSERT_EQUAL_INT(0, imuq_sim_run(&cfg, NULL, 0U, &replayed, err, sizeof err));
    TEST_ASSERT_EQUAL_UINT(built_in.samples, replayed.samples);
    TEST_ASSERT_EQUAL_UINT(built_in.frames_total, replayed.frames_total);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 200.0, replayed.rate_hz);
    TEST_ASSERT_TRUE(replayed.has_truth);
    TEST_ASSERT_EQUAL_UINT(built_in.after_warmup.n, replayed.after_warmup.n);
    for (i = 0U; i < replayed.nrec; ++i) {
        int a;
        for (a = 0; a < 3; ++a) {
            double d = fabs(replayed.rec[i].est_deg[a] - built_in.rec[i].est_deg[a]);
            worst = (d > worst) ? d : worst;
        }
    }
    imuq_test_printf("replay vs built-in: largest estimate difference %.2e deg\n", worst);
    TEST_ASSERT_TRUE(worst < 1e-3);
    TEST_ASSERT_FLOAT_WITHIN(1e-3, built_in.after_warmup.rms_deg, replayed.after_warmup.rms_deg);
    TEST_ASSERT_TRUE(built_in.has_bias);
    TEST_ASSERT_FALSE(replayed.has_bias);
    imuq_sim_result_free(&built_in);
    imuq_sim_result_free(&replayed);
    imuq_imu_data_free(&data);
}

static void test_sim_UnknownFilterOrBadConfig_IsAClearError(void)
{
    imuq_sim_config_t cfg = imuq_sim_default_config();
    imuq_sim_result_t res;
    char err[IMUQ_SIM_ERR_LEN] = "";
    cfg.filter = "no-such-filter";
    TEST_ASSERT_EQUAL_INT(-1, imuq_sim_run(&cfg, NULL, 0U, &res, err, sizeof err));
    TEST_ASSERT_NOT_NULL(strstr(err, "no filter available (no-such-filter: unknown filter)"));
    imuq_sim_result_free(&res);
    cfg = imuq_sim_default_config();
    cfg.tx.addr.node_id = 16U;
    TEST_ASSERT_EQUAL_INT(-1, imuq_sim_run(&cfg, NULL, 0U, &res, err, sizeof err));
    TEST_ASSERT_NOT_NULL(strstr(err, "invalid CAN configuration"));
    cfg = imuq_sim_default_config();
    cfg.scenario.duration_s = -1.0;
    TEST_ASSERT_EQUAL_INT(-1, imuq_sim_run(&cfg, NULL, 0U, &res, err, sizeof err));
    TEST_ASSERT_NOT_NULL(strstr(err, "invalid scenario"));
}

/* ---- the orientation viewer page (sim/viewer.h) --------------------------------------- */
#define VIEWER_TEST_N 50000U

static void viewer_test_get(const void *ctx, size_t i, imuq_viewer_sample_t *out)
{
    const double half_turn = 3.14159265358979 / 2.0;
    const double a = half_turn * (double)i / (double)VIEWER_TEST_N;
    (void)ctx;
    out->t_s = (double)i * 0.001;
    out->est_q[0] = cos(a);
    out->est_q[1] = 0.0;
    out->est_q[2] = 0.0;
    out->est_q[3] = sin(a);
    memcpy(out->truth_q, out->est_q, sizeof out->truth_q);
    if (i < VIEWER_TEST_N / 2U) {
        out->truth_q[0] = (double)NAN; /* truth known for the second half only */
    }
    out->flags = (i == 7U) ? ((uint32_t)1u << 7) : 1U;
}

/* The file at path (malloc'd, NUL-terminated), or NULL. */
static char *read_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    char *buf;
    long n;
    if (f == NULL) {
        return NULL;
    }
    (void)fseek(f, 0, SEEK_END);
    n = ftell(f);
    (void)fseek(f, 0, SEEK_SET);
    buf = malloc((size_t)n + 1U);
    if (buf != NULL && fread(buf, 1U, (size_t)n, f) != (size_t)n) {
        free(buf);
        buf = NULL;
    }
    if (buf != NULL) {
        buf[n] = '\0';
    }
    (void)fclose(f);
    return buf;
}

/* Numbers in the JSON array that follows key ("\"t\": [" ...). */
static size_t array_len(const char *text, const char *key)
{
    const char *p = strstr(text, key);
    size_t n = 1U;
    if (p == NULL) {
        return 0U;
    }
    for (p += strlen(key); *p != ']' && *p != '\0'; ++p) {
        n += (*p == ',') ? 1U : 0U;
    }
    return n;
}

static void test_viewer_Page_EmbedsTheDataAndDecimatesLongRuns(void)
{
    char path[] = "/tmp/imuq_viewer_XXXXXX";
    char err[256];
    imuq_viewer_input_t in;
    char *html;
    const int fd = mkstemp(path);
    TEST_ASSERT_TRUE(fd >= 0);
    (void)fclose(fdopen(fd, "w"));
    in.title = "run </script> \"quoted\"";
    in.filter = "robust";
    in.earth = "ned";
    in.n = VIEWER_TEST_N;
    in.get = viewer_test_get;
    in.ctx = NULL;
    in.max_points = 0U;
    TEST_ASSERT_EQUAL_INT(0, imuq_viewer_write_html(path, &in, err, sizeof err));
    html = read_text(path);
    (void)remove(path);
    TEST_ASSERT_NOT_NULL(html);
    TEST_ASSERT_TRUE(strncmp(html, "<!DOCTYPE html>", 15) == 0);
    TEST_ASSERT_TRUE(strcmp(html + strlen(html) - 8, "</html>\n") == 0);
    TEST_ASSERT_NULL(strstr(html, "/*IMUQ_DATA*/"));
    TEST_ASSERT_NOT_NULL(strstr(html, "const IMUQ = {\"title\": \"run \\u003c/script> \\\"quoted\\\"\""));
    TEST_ASSERT_EQUAL_UINT(1U, count_of(html, "</script>")); /* the template's own only */
    TEST_ASSERT_NOT_NULL(strstr(html, "\"earth\": \"ned\""));
    /* 50,000 samples, 20,000 points at most: every 3rd sample, 16,667 points */
    TEST_ASSERT_NOT_NULL(strstr(html, "\"n_total\": 50000, \"stride\": 3,"));
    TEST_ASSERT_EQUAL_UINT(16667U, array_len(html, "\"t\": ["));
    TEST_ASSERT_EQUAL_UINT(4U * 16667U, array_len(html, "\"q\": ["));
    TEST_ASSERT_EQUAL_UINT(4U * 16667U, array_len(html, "\"qt\": ["));
    TEST_ASSERT_EQUAL_UINT(16667U, array_len(html, "\"f\": ["));
    /* flags OR-ed over each point's samples: bit 7 of sample 7 shows in point 2 (samples 6-8) */
    TEST_ASSERT_NOT_NULL(strstr(html, "\"f\": [1,1,129,1,"));
    TEST_ASSERT_NOT_NULL(strstr(html, "\"qt\": [null,null,null,null,"));
    TEST_ASSERT_NOT_NULL(strstr(html, "\"mag_rejected\""));
    TEST_ASSERT_NOT_NULL(strstr(html, "\"clipping\""));
    TEST_ASSERT_NULL(strstr(html, "nan"));
    TEST_ASSERT_NULL(strstr(html, "http://"));
    TEST_ASSERT_NULL(strstr(html, "https://"));
    free(html);
}

static void test_viewer_BadArgumentsOrPath_AreAClearError(void)
{
    char err[256];
    imuq_viewer_input_t in;
    memset(&in, 0, sizeof in);
    in.earth = "enu";
    in.n = 10U;
    err[0] = '\0';
    TEST_ASSERT_EQUAL_INT(-1, imuq_viewer_write_html("/tmp/x.html", &in, err, sizeof err)); /* no get */
    TEST_ASSERT_TRUE(err[0] != '\0');
    in.get = viewer_test_get;
    TEST_ASSERT_EQUAL_INT(-1, imuq_viewer_write_html(NULL, &in, err, sizeof err));
    TEST_ASSERT_EQUAL_INT(-1, imuq_viewer_write_html("/tmp/x.html", NULL, err, sizeof err));
    err[0] = '\0';
    TEST_ASSERT_EQUAL_INT(-1, imuq_viewer_write_html("/nonexistent-dir/x.html", &in, err, sizeof err));
    TEST_ASSERT_NOT_NULL(strstr(err, "/nonexistent-dir/x.html"));
}

int main(void)
{
    imuq_test_begin("test_host_sim");
    RUN_TEST(test_scenario_GyroTruthIntegratesToTheTruthOrientation);
    RUN_TEST(test_scenario_SensorsAtRestSeeGravityAndTheDippedField);
    RUN_TEST(test_scenario_BootsAtRestThenMovesSmoothly);
    RUN_TEST(test_scenario_DefaultIs20sAt200HzAndEndsCleanly);
    RUN_TEST(test_busload_WorstCaseBits_MatchTheStandardFigures);
    RUN_TEST(test_svg_Plot_IsWellFormedWithLinesInsideTheCanvas);
    RUN_TEST(test_svg_EmptyPlotOrTinySize_IsRefused);
    RUN_TEST(test_svg_NiceStep_IsOneTwoOrFiveTimesAPowerOfTen);
    RUN_TEST(test_sim_EndToEndThroughMemoryBus_AllFramesValidNoneLost);
    RUN_TEST(test_sim_EndToEndWithFdAndTranslation_AllFramesValidNoneLost);
    RUN_TEST(test_sim_SummaryAndCsv_HoldTheFigures);
    RUN_TEST(test_sim_GyroBias_ReportedAgainstTheScenario);
    RUN_TEST(test_sim_ReplayCsv_GivesTheSameEstimateAsTheBuiltInRun);
    RUN_TEST(test_sim_UnknownFilterOrBadConfig_IsAClearError);
    RUN_TEST(test_viewer_Page_EmbedsTheDataAndDecimatesLongRuns);
    RUN_TEST(test_viewer_BadArgumentsOrPath_AreAClearError);
    return imuq_test_end();
}
