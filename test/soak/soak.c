/* imuq soak test (make soak, issue 8): 10^7 updates of each filter on random but physical
 * motion with sensor noise, checking the norm after every update and the error against the
 * known truth over the whole run.
 *
 * Filters: madgwick_f32 and madgwick_q30 always; robust_f32 / robust_q30 when built with
 * SOAK_ROBUST_F32 / SOAK_ROBUST_Q30 (mk/soak.mk sets them when their sources are listed).
 * The robust fixed filter reads Q-format inputs (gyro Q6.25, acc/mag Q15.16, dt UQ0.32).
 *
 * Motion: body rate = a sum of three sinusoids per axis (0.02..0.5 Hz, up to ~2.5 rad/s in
 * total), integrated exactly in double (exp map) from a random start; linear acceleration
 * 0.3 m/s^2 sinusoids. Sensors (200 Hz, ENU, sensor -> earth): gyro = rate + 0.001 rad/s bias
 * + N(0, 0.005 rad/s); acc = R^T (0, 0, 9.81) + a_lin + N(0, 0.05 m/s^2); mag = R^T (0, 20,
 * -40) uT + N(0, 0.3 uT). The fixed filter reads the same samples as int16 counts (+-2000
 * deg/s gyro, 2048 counts/g acc, 0.15 uT/count mag) and dt = 5000 us.
 *
 * Checks (exit status 1 when one fails):
 * - float filters: | |q| - 1 | <= 1e-6 after every update;
 * - fixed filter: | |q| - 2^30 | <= 8 LSB after every update;
 * - error against truth (angle of q_est (x) q_true^-1), after the first 10 s: maximum <=
 *   SOAK_MAX_ERR_DEG and RMS <= SOAK_RMS_ERR_DEG; no drift: the RMS error of the last tenth of
 *   the run is at most 1.5 x that of the first tenth + 0.2 deg.
 * Usage: soak [N_UPDATES] (default 10000000). Fixed seed: the run is reproducible. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "imuq/madgwick_f32.h"
#include "imuq/madgwick_q30.h"
#if defined(SOAK_ROBUST_F32)
#include "imuq/robust_f32.h"
#endif
#if defined(SOAK_ROBUST_Q30)
#include "imuq/robust_q30.h"
#endif

#define SOAK_RATE_HZ 200.0
#define SOAK_MAX_ERR_DEG 6.0
#define SOAK_RMS_ERR_DEG 2.5
#define SOAK_FLOAT_NORM_TOL 1e-6
#define SOAK_FIXED_NORM_LSB 8.0
#define SOAK_WARMUP_S 10.0
#define PI_D 3.14159265358979323846

/* ---- deterministic random numbers (xorshift64*, Box-Muller) ------------------------------ */
static uint64_t g_rng = 0x9E3779B97F4A7C15ULL;

static double urand(void)
{
    g_rng ^= g_rng >> 12;
    g_rng ^= g_rng << 25;
    g_rng ^= g_rng >> 27;
    return (double)((g_rng * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}

static double g_spare;
static int g_have_spare;

static double nrand(void)
{
    double u;
    double v;
    double r;
    if (g_have_spare) {
        g_have_spare = 0;
        return g_spare;
    }
    u = urand() + 1e-300;
    v = urand();
    r = sqrt(-2.0 * log(u));
    g_spare = r * sin(2.0 * PI_D * v);
    g_have_spare = 1;
    return r * cos(2.0 * PI_D * v);
}

/* ---- double quaternion helpers (truth) --------------------------------------------------- */
typedef struct dq {
    double w, x, y, z;
} dq_t;

static dq_t dq_mul(dq_t a, dq_t b)
{
    dq_t r;
    r.w = a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z;
    r.x = a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y;
    r.y = a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x;
    r.z = a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w;
    return r;
}

static dq_t dq_normalize(dq_t q)
{
    double n = sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    q.w /= n;
    q.x /= n;
    q.y /= n;
    q.z /= n;
    return q;
}

/* v_S = R(q)^T v_E (earth -> sensor). */
static void dq_rotate_inv(dq_t q, const double v[3], double out[3])
{
    dq_t p = {0.0, v[0], v[1], v[2]};
    dq_t c = {q.w, -q.x, -q.y, -q.z};
    dq_t r = dq_mul(dq_mul(c, p), q);
    out[0] = r.x;
    out[1] = r.y;
    out[2] = r.z;
}

/* Angle in degrees between two rotations (q and -q equal). */
static double angle_deg(dq_t a, dq_t b)
{
    double d = fabs(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z);
    double na = sqrt(a.w * a.w + a.x * a.x + a.y * a.y + a.z * a.z);
    double nb = sqrt(b.w * b.w + b.x * b.x + b.y * b.y + b.z * b.z);
    d /= na * nb;
    if (d > 1.0) {
        d = 1.0;
    }
    return 2.0 * acos(d) * 180.0 / PI_D;
}

/* ---- one filter's statistics ---------------------------------------------------------- */
typedef struct stats {
    const char *name;
    double max_norm_err; /* float: | |q| - 1 |; fixed: in LSB */
    double norm_tol;
    double max_err;
    double sum_sq;
    long n;
    double first_sq, last_sq;
    long first_n, last_n;
    long rejected;
} stats_t;

static void stats_err(stats_t *s, double err_deg, long i, long n_total, double t)
{
    if (t < SOAK_WARMUP_S) {
        return;
    }
    if (err_deg > s->max_err) {
        s->max_err = err_deg;
    }
    s->sum_sq += err_deg * err_deg;
    s->n++;
    if (i < n_total / 10) {
        s->first_sq += err_deg * err_deg;
        s->first_n++;
    } else if (i >= n_total - n_total / 10) {
        s->last_sq += err_deg * err_deg;
        s->last_n++;
    }
}

static int stats_report(const stats_t *s, int fixed)
{
    double rms = s->n > 0 ? sqrt(s->sum_sq / (double)s->n) : 0.0;
    double rf = s->first_n > 0 ? sqrt(s->first_sq / (double)s->first_n) : 0.0;
    double rl = s->last_n > 0 ? sqrt(s->last_sq / (double)s->last_n) : 0.0;
    int ok_norm = s->max_norm_err <= s->norm_tol;
    int ok_err = s->max_err <= SOAK_MAX_ERR_DEG && rms <= SOAK_RMS_ERR_DEG;
    int ok_drift = rl <= 1.5 * rf + 0.2;
    int ok = ok_norm && ok_err && ok_drift && s->rejected == 0;
    printf("%-14s max norm err %-12.3g%s err max %6.3f deg, RMS %6.3f (first 10%% %6.3f, "
           "last 10%% %6.3f) rejected %ld  %s\n",
           s->name, s->max_norm_err, fixed ? " LSB" : "    ", s->max_err, rms, rf, rl,
           s->rejected, ok ? "ok" : "FAIL");
    if (!ok_norm) {
        printf("  norm bound %.3g%s exceeded\n", s->norm_tol, fixed ? " LSB" : "");
    }
    if (!ok_err) {
        printf("  error bound (max %.1f deg, RMS %.1f deg) exceeded\n", SOAK_MAX_ERR_DEG,
               SOAK_RMS_ERR_DEG);
    }
    if (!ok_drift) {
        printf("  drift: last-tenth RMS above 1.5 x first-tenth RMS + 0.2 deg\n");
    }
    return ok;
}

static int16_t to_i16(double v)
{
    double r = floor(v + 0.5);
    if (r > 32767.0) {
        r = 32767.0;
    }
    if (r < -32768.0) {
        r = -32768.0;
    }
    return (int16_t)r;
}

int main(int argc, char **argv)
{
    long n_total = (argc > 1) ? atol(argv[1]) : 10000000L;
    const double dt = 1.0 / SOAK_RATE_HZ;
    const double g_e[3] = {0.0, 0.0, 9.81};
    const double m_e[3] = {0.0, 20.0, -40.0};
    const double gyro_lsb = 146413717.0 / 137438953472.0; /* default gyro_lsb_q37 / 2^37 */
    const double acc_lsb = 9.81 / 2048.0;
    const double mag_lsb = 0.15;
    double amp[3][3], freq[3][3], phase[3][3], lin_amp[3], lin_f[3];
    dq_t truth;
    imuq_madgwick_f32_t mf;
    imuq_madgwick_q30_t mq;
    stats_t s_mf = {"madgwick_f32", 0, SOAK_FLOAT_NORM_TOL, 0, 0, 0, 0, 0, 0, 0, 0};
    stats_t s_mq = {"madgwick_q30", 0, SOAK_FIXED_NORM_LSB, 0, 0, 0, 0, 0, 0, 0, 0};
#if defined(SOAK_ROBUST_F32)
    imuq_robust_f32_t rf;
    stats_t s_rf = {"robust_f32", 0, SOAK_FLOAT_NORM_TOL, 0, 0, 0, 0, 0, 0, 0, 0};
#endif
#if defined(SOAK_ROBUST_Q30)
    imuq_robust_q30_t rq;
    stats_t s_rq = {"robust_q30", 0, SOAK_FIXED_NORM_LSB, 0, 0, 0, 0, 0, 0, 0, 0};
#endif
    int ok = 1;
    long i;
    int a;
    int k;
    clock_t c0 = clock();

    if (n_total < 10) {
        fprintf(stderr, "usage: soak [N_UPDATES >= 10]\n");
        return 2;
    }
    for (a = 0; a < 3; ++a) {
        for (k = 0; k < 3; ++k) {
            amp[a][k] = 0.2 + 0.6 * urand();
            freq[a][k] = 0.02 + 0.48 * urand();
            phase[a][k] = 2.0 * PI_D * urand();
        }
        lin_amp[a] = 0.3 * urand();
        lin_f[a] = 0.1 + 0.9 * urand();
    }
    truth.w = nrand();
    truth.x = nrand();
    truth.y = nrand();
    truth.z = nrand();
    truth = dq_normalize(truth);

    if (imuq_madgwick_init_f32(&mf, &imuq_madgwick_default_config_f32) != IMUQ_OK ||
        imuq_madgwick_init_q30(&mq, &imuq_madgwick_default_config_q30) != IMUQ_OK) {
        fprintf(stderr, "soak: filter init failed\n");
        return 2;
    }
#if defined(SOAK_ROBUST_F32)
    if (imuq_robust_init_f32(&rf, &imuq_robust_default_params_f32) != IMUQ_OK) {
        fprintf(stderr, "soak: robust init failed\n");
        return 2;
    }
#endif
#if defined(SOAK_ROBUST_Q30)
    if (imuq_robust_init_q30(&rq, &imuq_robust_default_params_q30) != IMUQ_OK) {
        fprintf(stderr, "soak: robust_q30 init failed\n");
        return 2;
    }
#endif
    for (i = 0; i < n_total; ++i) {
        double t = (double)i * dt;
        double w[3], acc[3], mag[3];
        double wn;
        int judge = (i % 16) == 0; /* the error is evaluated every 16th sample (acos is costly) */
        /* Body rate at mid-step, truth integrated exactly over dt. */
        for (a = 0; a < 3; ++a) {
            w[a] = 0.0;
            for (k = 0; k < 3; ++k) {
                w[a] += amp[a][k] * sin(2.0 * PI_D * freq[a][k] * (t + 0.5 * dt) + phase[a][k]);
            }
        }
        wn = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
        {
            double half = 0.5 * wn * dt;
            double s = (wn > 1e-12) ? sin(half) / wn : 0.5 * dt;
            dq_t e = {cos(half), w[0] * s, w[1] * s, w[2] * s};
            truth = dq_normalize(dq_mul(truth, e));
        }
        dq_rotate_inv(truth, g_e, acc);
        dq_rotate_inv(truth, m_e, mag);
        for (a = 0; a < 3; ++a) {
            w[a] += 0.001 + 0.005 * nrand();
            acc[a] += lin_amp[a] * sin(2.0 * PI_D * lin_f[a] * t) + 0.05 * nrand();
            mag[a] += 0.3 * nrand();
        }
        {
            imuq_vec3_f32_t g = {(float)w[0], (float)w[1], (float)w[2]};
            imuq_vec3_f32_t ac = {(float)acc[0], (float)acc[1], (float)acc[2]};
            imuq_vec3_f32_t mg = {(float)mag[0], (float)mag[1], (float)mag[2]};
            imuq_quat_f32_t q;
            double nerr;
            if (imuq_madgwick_update_marg_f32(&mf, g, ac, mg, (float)dt) != IMUQ_OK) {
                s_mf.rejected++;
            }
            q = imuq_madgwick_get_quat_f32(&mf);
            nerr = fabs(sqrt((double)q.w * (double)q.w + (double)q.x * (double)q.x +
                             (double)q.y * (double)q.y + (double)q.z * (double)q.z) - 1.0);
            if (nerr > s_mf.max_norm_err || isnan(nerr)) {
                s_mf.max_norm_err = isnan(nerr) ? 1e9 : nerr;
            }
            if (judge) {
                dq_t e = {(double)q.w, (double)q.x, (double)q.y, (double)q.z};
                stats_err(&s_mf, angle_deg(e, truth), i, n_total, t);
            }
#if defined(SOAK_ROBUST_F32)
            if (imuq_robust_update_marg_f32(&rf, g, ac, mg, (float)dt) != IMUQ_OK) {
                s_rf.rejected++;
            }
            q = imuq_robust_get_quat_f32(&rf);
            nerr = fabs(sqrt((double)q.w * (double)q.w + (double)q.x * (double)q.x +
                             (double)q.y * (double)q.y + (double)q.z * (double)q.z) - 1.0);
            if (nerr > s_rf.max_norm_err || isnan(nerr)) {
                s_rf.max_norm_err = isnan(nerr) ? 1e9 : nerr;
            }
            if (judge) {
                dq_t e = {(double)q.w, (double)q.x, (double)q.y, (double)q.z};
                stats_err(&s_rf, angle_deg(e, truth), i, n_total, t);
            }
#endif
        }
        {
            int16_t gc[3], ac[3], mc[3];
            imuq_quat_q30_t q;
            double nerr;
            for (a = 0; a < 3; ++a) {
                gc[a] = to_i16(w[a] / gyro_lsb);
                ac[a] = to_i16(acc[a] / acc_lsb);
                mc[a] = to_i16(mag[a] / mag_lsb);
            }
            if (imuq_madgwick_update_marg_raw_q30(&mq, gc, ac, mc, 5000U) != IMUQ_OK) {
                s_mq.rejected++;
            }
            q = imuq_madgwick_get_quat_q30(&mq);
            nerr = fabs(sqrt((double)q.w * (double)q.w + (double)q.x * (double)q.x +
                             (double)q.y * (double)q.y + (double)q.z * (double)q.z) -
                        1073741824.0);
            if (nerr > s_mq.max_norm_err) {
                s_mq.max_norm_err = nerr;
            }
            if (judge) {
                dq_t e = {(double)q.w, (double)q.x, (double)q.y, (double)q.z};
                stats_err(&s_mq, angle_deg(e, truth), i, n_total, t);
            }
#if defined(SOAK_ROBUST_Q30)
            {
                /* Q formats: gyro Q6.25 rad/s, acc and mag Q15.16, dt UQ0.32 s. */
                imuq_vec3_q25_t g25 = {(int32_t)lrint(w[0] * 33554432.0),
                                       (int32_t)lrint(w[1] * 33554432.0),
                                       (int32_t)lrint(w[2] * 33554432.0)};
                imuq_vec3_q16_t a16 = {(int32_t)lrint(acc[0] * 65536.0),
                                       (int32_t)lrint(acc[1] * 65536.0),
                                       (int32_t)lrint(acc[2] * 65536.0)};
                imuq_vec3_q16_t m16 = {(int32_t)lrint(mag[0] * 65536.0),
                                       (int32_t)lrint(mag[1] * 65536.0),
                                       (int32_t)lrint(mag[2] * 65536.0)};
                if (imuq_robust_update_marg_q30(&rq, g25, a16, m16, imuq_dt_from_us_q32(5000U)) !=
                    IMUQ_OK) {
                    s_rq.rejected++;
                }
                q = imuq_robust_get_quat_q30(&rq);
                nerr = fabs(sqrt((double)q.w * (double)q.w + (double)q.x * (double)q.x +
                                 (double)q.y * (double)q.y + (double)q.z * (double)q.z) -
                            1073741824.0);
                if (nerr > s_rq.max_norm_err) {
                    s_rq.max_norm_err = nerr;
                }
                if (judge) {
                    dq_t e = {(double)q.w, (double)q.x, (double)q.y, (double)q.z};
                    stats_err(&s_rq, angle_deg(e, truth), i, n_total, t);
                }
            }
#endif
        }
    }
    printf("soak: %ld updates per filter (%.0f s of motion at %.0f Hz) in %.1f s CPU\n", n_total,
           (double)n_total * dt, SOAK_RATE_HZ, (double)(clock() - c0) / (double)CLOCKS_PER_SEC);
    printf("bounds: float | |q|-1 | <= %.0e, fixed <= %.0f LSB; error after %.0f s: max <= %.1f deg,"
           " RMS <= %.1f deg; last-tenth RMS <= 1.5 x first-tenth + 0.2 deg\n",
           SOAK_FLOAT_NORM_TOL, SOAK_FIXED_NORM_LSB, SOAK_WARMUP_S, SOAK_MAX_ERR_DEG,
           SOAK_RMS_ERR_DEG);
    ok &= stats_report(&s_mf, 0);
#if defined(SOAK_ROBUST_F32)
    ok &= stats_report(&s_rf, 0);
#else
    printf("robust_f32     not built yet (no robust sources in sources.mk)\n");
#endif
    ok &= stats_report(&s_mq, 1);
#if defined(SOAK_ROBUST_Q30)
    ok &= stats_report(&s_rq, 1);
#else
    printf("robust_q30     not built yet (no fixed robust sources in sources.mk)\n");
#endif
    printf("soak: %s\n", ok ? "PASS" : "FAIL");
    return ok ? 0 : 1;
}
