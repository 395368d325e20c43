/* Madgwick's gradient-descent orientation filter, float32 (see madgwick_f32.h and
 * docs/filter.md). The update runs in Madgwick's native earth frame, NWU (gravity reference
 * (0, 0, 1), magnetic reference (b_x, 0, b_z)); outputs are rotated into the configured
 * frame. The objective is invariant under a constant rotation of the earth frame about the
 * vertical (ENU) and equivariant under a half turn about north (NED), so the filter behaves
 * the same in every frame. The update is written out by hand for speed: the usual sample
 * (initialised, dt and norms in range) is recognised by integer compares of the float bits
 * and runs straight through; everything else (start-up, gyro-only, IMU-only, rejection) takes
 * the out-of-line full path. Every function is its own section (-ffunction-sections), so a
 * firmware linked with --gc-sections keeps only what it calls: the rarely used API
 * (set_quat, Euler, gravity, linear acceleration, residual) costs nothing unless called, and
 * the start-up from the first sample is a small closed-form function (no trigonometry).
 *
 * Cost on the dependency chain (docs/performance.md counts them per update): IMU 3 square
 * roots and 1 division, MARG 4 square roots and 2 divisions. The gradient enters the step only
 * as a direction, so the vectors are not normalised: acc is used at its own scale |a| and
 * the magnetometer terms, quadratic in m, are weighted by |a| / |m|^2 (one division); the
 * step's norm |(r, u)| multiplies the gyro part instead of dividing the gradient, and the
 * final quaternion takes one 1/sqrt. */
#include "imuq/madgwick_f32.h"

#include <stddef.h>

#include "../math/imuq_math.h"
#include "../math/imuq_mem.h"

#define READY_MARK 1u
/* |v|^2 bounds (in the caller's unit squared) for acc and mag: below MIN a vector is "zero",
 * above MAX (or non-finite) the sample is rejected, so that squaring cannot overflow. */
#define NORM_SQ_MIN 1e-30f
#define NORM_SQ_MAX 1e30f
/* The MARG step weights the magnetometer terms by |a| / |m|^2: |m|^2 in (MARG_MN_MIN,
 * MARG_MN_MAX) keeps that weight within 1e-35..1e35 (no overflow); a magnetometer outside
 * (components below 1e-10 or above 1e10 in the caller's unit) is normalised first. */
#define MARG_MN_MIN 1e-20f
#define MARG_MN_MAX 1e20f
/* (sin 0.57 deg)^2: a magnetometer with a smaller horizontal part is "parallel to gravity". */
#define MAG_HORIZ_SQ_MIN 1e-4f
#define SQRT_HALF_F 0.70710678118654752f
/* The same bounds as IEEE-754 binary32 bit patterns, for unsigned compares (positive floats
 * order like their bits; NaN and negative values lie above +Inf's bits): 1e-30f, 1e30f,
 * 1e-20f, 1e20f. The step accepts |p|^2 in (1e-6, 1e6) for the increment p of unit q
 * (anything else means a non-finite or overflowed input), tested as 1 / |p| in (1e-3, 1e3):
 * 1e-3f, 1e3f. test_madgwick_f32 pins the bounds through the contract. */
#define BITS_NORM_SQ_MIN 0x0DA24260u
#define BITS_NORM_SQ_MAX 0x7149F2CAu
#define BITS_MARG_MN_MIN 0x1E3CE508u
#define BITS_MARG_MN_MAX 0x60AD78ECu
#define BITS_RP_MIN 0x3A83126Fu
#define BITS_RP_MAX 0x447A0000u
#define BITS_MAG_HORIZ_SQ_MIN 0x38D1B717u /* 1e-4f */
#define BITS_EXP_MASK 0x7F800000u
#define BITS_SIGN 0x80000000u
/* Added to |(r, u)|^2 so that a zero gradient needs no branch (see step). */
#define GRAD_SQ_EPS 1e-37f

#define FMA(a, b, c) IMUQ_FMAF(a, b, c)

/* Inline the step into each update at -O2 (the instruction-count build); at -Os the compiler
 * keeps one shared copy. Rare paths are out of line. */
#if defined(__GNUC__) && !defined(__OPTIMIZE_SIZE__)
#define HOT_INLINE inline __attribute__((always_inline))
#else
#define HOT_INLINE
#endif
#if defined(__GNUC__)
#define COLD __attribute__((noinline, cold))
#else
#define COLD
#endif

/* c with q_frame = c (x) q_NWU, indexed by imuq_earth_frame_t (earth is validated by init):
 * ENU +90 deg about up (north (x) -> y), NED half turn about north, NWU identity. */
static const imuq_quat_f32_t frame_c[3] = {{SQRT_HALF_F, 0.0f, 0.0f, SQRT_HALF_F},
                                           {0.0f, 1.0f, 0.0f, 0.0f},
                                           {1.0f, 0.0f, 0.0f, 0.0f}};

static imuq_quat_f32_t frame_from_nwu(uint8_t earth)
{
    return frame_c[earth <= (uint8_t)IMUQ_EARTH_NWU ? earth : (uint8_t)IMUQ_EARTH_NWU];
}

static imuq_quat_f32_t nwu_quat(const imuq_madgwick_f32_t *self)
{
    imuq_quat_f32_t q;
    q.w = self->q[0];
    q.x = self->q[1];
    q.y = self->q[2];
    q.z = self->q[3];
    return q;
}

static void store_quat(imuq_madgwick_f32_t *self, imuq_quat_f32_t q)
{
    self->q[0] = q.w;
    self->q[1] = q.x;
    self->q[2] = q.y;
    self->q[3] = q.z;
}

const imuq_madgwick_config_f32_t imuq_madgwick_default_config_f32 = {
    0.1f, 0.0f, 0.5f, IMUQ_EARTH_ENU, IMUQ_MADGWICK_START_FIRST_SAMPLE};

static uint32_t f32_bits(float x)
{
    uint32_t u;
    IMUQ_MEMCPY(&u, &x, sizeof u);
    return u;
}

/* lo < x < hi for the float x with bits u and positive finite bounds with bits lo < hi:
 * negative values and NaN fail. */
static bool bits_between(uint32_t u, uint32_t lo, uint32_t hi)
{
    return u - lo - 1u < hi - lo - 1u;
}

/* isfinite by the bits (integer only: no float compare helper on a soft-float target) */
static bool finite_bits(float x)
{
    return (f32_bits(x) & BITS_EXP_MASK) != BITS_EXP_MASK;
}

static bool is_ready(const imuq_madgwick_f32_t *self)
{
    return self->ready == READY_MARK;
}

static void first_sample(imuq_madgwick_f32_t *self, const float am[6], uint8_t use_mag);

#define BITS_GAIN_MAX 0x49742400u /* 1e6f */
#define BITS_TEN 0x41200000u      /* 10.0f */

static bool gain_in_range(float g)
{
    const uint32_t u = f32_bits(g);
    return u <= BITS_GAIN_MAX || u == BITS_SIGN; /* [+0, 1e6], or -0 */
}

static void restart(imuq_madgwick_f32_t *self)
{
    /* the identity in the configured frame: q_NWU = c* (frame_c), written out */
    self->q[0] = 1.0f;
    self->q[1] = 0.0f;
    self->q[2] = 0.0f;
    self->q[3] = 0.0f;
    if (self->earth == (uint8_t)IMUQ_EARTH_ENU) {
        self->q[0] = SQRT_HALF_F;
        self->q[3] = -SQRT_HALF_F;
    } else if (self->earth == (uint8_t)IMUQ_EARTH_NED) {
        self->q[0] = 0.0f;
        self->q[1] = -1.0f;
    } else {
        /* NWU: the identity */
    }
    self->bias[0] = 0.0f;
    self->bias[1] = 0.0f;
    self->bias[2] = 0.0f;
    self->rejected = 0u;
    self->flags = (self->start == (uint8_t)IMUQ_MADGWICK_START_IDENTITY)
                      ? IMUQ_MADGWICK_FLAG_INITIALISED
                      : 0u;
}

imuq_status_t imuq_madgwick_init_f32(imuq_madgwick_f32_t *self,
                                     const imuq_madgwick_config_f32_t *cfg)
{
    if (self == NULL || cfg == NULL) {
        return IMUQ_ERR_NULL;
    }
    self->ready = 0u;
    self->reserved = 0u;
    /* On the bits (no float compare helper on a soft-float target): +-0 <= gain <= 1e6 and
     * 0 < dt_max_s <= 10; NaN and negative values fail. */
    if (!gain_in_range(cfg->beta) || !gain_in_range(cfg->zeta) ||
        !(f32_bits(cfg->dt_max_s) - 1u < BITS_TEN)) {
        return IMUQ_ERR_CONFIG;
    }
    if (cfg->earth != IMUQ_EARTH_ENU && cfg->earth != IMUQ_EARTH_NED &&
        cfg->earth != IMUQ_EARTH_NWU) {
        return IMUQ_ERR_CONFIG;
    }
    if (cfg->start != IMUQ_MADGWICK_START_FIRST_SAMPLE &&
        cfg->start != IMUQ_MADGWICK_START_IDENTITY) {
        return IMUQ_ERR_CONFIG;
    }
    self->beta = cfg->beta;
    self->zeta = cfg->zeta;
    self->dt_max_s = cfg->dt_max_s;
    self->earth = (uint8_t)cfg->earth;
    self->start = (uint8_t)cfg->start;
    self->startup = (cfg->start == IMUQ_MADGWICK_START_FIRST_SAMPLE) ? first_sample : NULL;
    restart(self);
    self->ready = READY_MARK;
    return IMUQ_OK;
}

imuq_status_t imuq_madgwick_reset_f32(imuq_madgwick_f32_t *self)
{
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!is_ready(self)) {
        return IMUQ_ERR_NOT_INIT;
    }
    restart(self);
    return IMUQ_OK;
}

/* Rejects the current sample: state unchanged except the counter and the flags. */
static imuq_status_t reject(imuq_madgwick_f32_t *self, imuq_status_t st)
{
    if (self->rejected != UINT32_MAX) {
        self->rejected++;
    }
    self->flags = (self->flags & IMUQ_MADGWICK_FLAG_INITIALISED) | IMUQ_MADGWICK_FLAG_REJECTED;
    return st;
}

/* The step failed (|q'|^2 out of range): acc, mag and dt were validated, so the culprit is a
 * non-finite gyro (IMUQ_ERR_NOT_FINITE) or one so large that the step overflowed
 * (IMUQ_ERR_RANGE). Out of line: the hot path only passes the gyro. */
static COLD imuq_status_t reject_step(imuq_madgwick_f32_t *self, float gx, float gy, float gz)
{
    /* x - x is 0 for finite x and NaN for +-Inf and NaN */
    return reject(self, finite_bits((gx - gx) + (gy - gy) + (gz - gz)) ? IMUQ_ERR_RANGE
                                                                        : IMUQ_ERR_NOT_FINITE);
}

/* The step shared by every update. Madgwick's update q' = q + dt (q (x) (0, w - b) / 2 -
 * beta s / |s|) with his gradient s = J^T f written in closed form: for unit q,
 * J^T f = 2 q (x) (r, u) with u = sum_d (v_d x s_d) (v_d = R(q)^T d the predicted and s_d the
 * measured direction of reference d) and r the radial part J q . f / 2 that his polynomial
 * objective adds (the identity is checked numerically in test_madgwick_f32.c). So
 * q' = q (x) p with p = (1 - k r, (w - b) dt / 2 - k u), k = beta dt / |(r, u)|, and the bias
 * rate of his eq. (47) is w_e = 2 q* (x) s_hat = 2 u / |(r, u)|. q' is normalised, so p may
 * carry any positive factor: the step uses |(r, u)| p = (g - beta dt r, g (w - b) dt / 2 -
 * beta dt u), g = |(r, u)|, one square root and no division (bias tracking adds one), then
 * one 1/sqrt for q'. Commits q and the bias when the result is usable, else rejects the
 * sample with the state untouched (reject_step). (r, u) may carry any positive common factor
 * (the updates pass |acc| (r, u)).
 * r = u = 0 (gyro only, or an exact fit): g is taken of r^2 + |u|^2 + GRAD_SQ_EPS, so it stays
 * positive and the correction vanishes, without a branch. GRAD_SQ_EPS = 1e-37 is negligible
 * against any resolved gradient: |acc| (r, u) with |acc|^2 >= 1e-30 and a residual of 1e-3
 * rad already gives 1e-36, and realistic units give >= 1e-20 (g changes by < 1e-16
 * relative). Usable: |p|^2 in (1e-6, 1e6), tested as g / |g p| in (1e-3, 1e3). */
static HOT_INLINE imuq_status_t step(imuq_madgwick_f32_t *self, float gx, float gy, float gz,
                                     float dt, float r, float ux, float uy, float uz,
                                     uint32_t flags)
{
    const float q0 = self->q[0];
    const float q1 = self->q[1];
    const float q2 = self->q[2];
    const float q3 = self->q[3];
    const float gg = FMA(uz, uz, FMA(uy, uy, FMA(ux, ux, FMA(r, r, GRAD_SQ_EPS))));
    const float g = IMUQ_SQRTF(gg);
    const float bdt = self->beta * dt;
    const float hdt = 0.5f * dt * g;
    float bx = self->bias[0];
    float by = self->bias[1];
    float bz = self->bias[2];
    float p0;
    float p1;
    float p2;
    float p3;
    float n0;
    float n1;
    float n2;
    float n3;
    float rn;
    if (f32_bits(self->zeta) != 0u) { /* zeta >= 0 (init): any set bit means bias tracking */
        const float kz = 2.0f * self->zeta * dt / g;
        bx = FMA(kz, ux, bx);
        by = FMA(kz, uy, by);
        bz = FMA(kz, uz, bz);
    }
    p0 = FMA(-bdt, r, g);
    p1 = FMA(-bdt, ux, (gx - bx) * hdt);
    p2 = FMA(-bdt, uy, (gy - by) * hdt);
    p3 = FMA(-bdt, uz, (gz - bz) * hdt);
    n0 = FMA(-q3, p3, FMA(-q2, p2, FMA(-q1, p1, q0 * p0)));
    n1 = FMA(-q3, p2, FMA(q2, p3, FMA(q1, p0, q0 * p1)));
    n2 = FMA(q3, p1, FMA(q2, p0, FMA(-q1, p3, q0 * p2)));
    n3 = FMA(q3, p0, FMA(-q2, p1, FMA(q1, p2, q0 * p3)));
    rn = 1.0f / IMUQ_SQRTF(FMA(n3, n3, FMA(n2, n2, FMA(n1, n1, n0 * n0))));
    /* catches every NaN/Inf that reached the arithmetic, and overflow of huge finite input:
     * 1e-3 < g rn < 1e3 as one unsigned compare of the bits */
    if (!bits_between(f32_bits(g * rn), BITS_RP_MIN, BITS_RP_MAX)) {
        return reject_step(self, gx, gy, gz);
    }
    self->q[0] = n0 * rn;
    self->q[1] = n1 * rn;
    self->q[2] = n2 * rn;
    self->q[3] = n3 * rn;
    self->bias[0] = bx;
    self->bias[1] = by;
    self->bias[2] = bz;
    self->flags = flags;
    return IMUQ_OK;
}

/* IMU correction with acc a of length la (any unit; la = |a| > 0): v = R^T (0, 0, 1) =
 * (R20, R21, R22) (Madgwick's f_g prediction), and, for the unit acc a / la, u = v x a / la,
 * r = |v|^2 - v . a / la - (v_z - a_z / la) with |v|^2 = 1. The gradient enters the step only
 * as the direction (r, u) / |(r, u)|, so the common factor 1 / la is left out: la (r, u) =
 * (la (1 - v_z) - v . a + a_z, v x a), no division for the acc. */
static HOT_INLINE imuq_status_t imu_step(imuq_madgwick_f32_t *self, float gx, float gy, float gz,
                                         float ax, float ay, float az, float la, float dt,
                                         uint32_t flags)
{
    const float q0 = self->q[0];
    const float q1 = self->q[1];
    const float q2 = self->q[2];
    const float q3 = self->q[3];
    const float vx = 2.0f * FMA(q1, q3, -q0 * q2);
    const float vy = 2.0f * FMA(q2, q3, q0 * q1);
    const float vz = FMA(-2.0f, FMA(q2, q2, q1 * q1), 1.0f);
    const float r = FMA(-la, vz, la) - FMA(vz, az, FMA(vy, ay, vx * ax)) + az;
    return step(self, gx, gy, gz, dt, r, FMA(vy, az, -vz * ay), FMA(vz, ax, -vx * az),
                FMA(vx, ay, -vy * ax), flags);
}

/* The usual sample, tested with integer compares of the float bits: initialised and started,
 * 0 < dt <= dt_max, NORM_SQ_MIN < |acc|^2 < NORM_SQ_MAX (NaN and Inf fail every test).
 * Anything else takes the full path (update_slow). */
#if !defined(__OPTIMIZE_SIZE__)
static bool usual_sample(const imuq_madgwick_f32_t *self, float an, float dt)
{
    return is_ready(self) && (self->flags & IMUQ_MADGWICK_FLAG_INITIALISED) != 0u &&
           f32_bits(dt) - 1u < f32_bits(self->dt_max_s) &&
           bits_between(f32_bits(an), BITS_NORM_SQ_MIN, BITS_NORM_SQ_MAX);
}
#endif

/* MARG correction with acc a of length la and mag m with rmn = 1 / |m|^2 (both in any unit;
 * Madgwick's polynomial R(q)). With unit vectors â = a / la, m^ = m / |m|, the gradient is
 * (r, u) = (r_a, u_a)(â) + (r_m, u_m)(m^); the acc part is linear in â and the mag part
 * quadratic in m^, so la (r, u) = (r_a, u_a)(a) + la rmn (r_m, u_m)(m) (see imu_step for
 * the la in r_a): one division (rmn) instead of two normalisations. Falls back to the IMU
 * correction (IMU_ONLY) when the field is (nearly) vertical. */
static HOT_INLINE imuq_status_t marg_step(imuq_madgwick_f32_t *self, float gx, float gy,
                                          float gz, float ax, float ay, float az, float la,
                                          float mx, float my, float mz, float rmn, float dt)
{
    const float q0 = self->q[0];
    const float q1 = self->q[1];
    const float q2 = self->q[2];
    const float q3 = self->q[3];
    const float x2 = q1 + q1;
    const float y2 = q2 + q2;
    const float z2 = q3 + q3;
    const float wx = q0 * x2;
    const float wy = q0 * y2;
    const float wz = q0 * z2;
    const float xx = q1 * x2;
    const float xy = q1 * y2;
    const float xz = q1 * z2;
    const float yy = q2 * y2;
    const float yz = q2 * z2;
    const float zz = q3 * z2;
    /* R(q) with Madgwick's polynomial diagonal (1 - 2 (..)) */
    const float r00 = 1.0f - (yy + zz);
    const float r01 = xy - wz;
    const float r02 = xz + wy;
    const float r10 = xy + wz;
    const float r11 = 1.0f - (xx + zz);
    const float r12 = yz - wx;
    const float r20 = xz - wy;
    const float r21 = yz + wx;
    const float r22 = 1.0f - (xx + yy);
    /* h = R m: the measured field in the earth frame */
    const float hx = FMA(r02, mz, FMA(r01, my, r00 * mx));
    const float hy = FMA(r12, mz, FMA(r11, my, r10 * mx));
    const float hz = FMA(r22, mz, FMA(r21, my, r20 * mx));
    const float hxy = FMA(hy, hy, hx * hx);
    float w;
    float bx;
    float bz;
    float v0;
    float v1;
    float v2;
    float rm;
    if (f32_bits(hxy * rmn) < BITS_MAG_HORIZ_SQ_MIN) { /* field (nearly) vertical: no heading information */
        return imu_step(self, gx, gy, gz, ax, ay, az, la, dt,
                        IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_IMU_ONLY);
    }
    /* The reference b = (b_x, 0, b_z), b_x = sqrt(h_x^2 + h_y^2), b_z = h_z (the classic C
     * code takes sqrt(h_x^2 + h_y^2) for 2 b_x: the bug this fixes). v = R^T b. */
    bx = IMUQ_SQRTF(hxy);
    bz = hz;
    v0 = FMA(bz, r20, bx * r00);
    v1 = FMA(bz, r21, bx * r01);
    v2 = FMA(bz, r22, bx * r02);
    /* r = (|a| (1 - g_z) - g.a + a_z) + w (|b|^2 - v.m - b_x (v_x - m_x) - b_z (v_z - m_z)),
     * g = (r20, r21, r22) the predicted gravity, w = |a| / |m|^2; u = g x a + w v x m */
    w = la * rmn;
    rm = FMA(hz, hz, hxy) - FMA(v2, mz, FMA(v1, my, v0 * mx)) - FMA(bz, v2 - mz, bx * (v0 - mx));
    return step(self, gx, gy, gz, dt,
                FMA(w, rm, FMA(-la, r22, la) - FMA(r22, az, FMA(r21, ay, r20 * ax)) + az),
                FMA(w, FMA(-v2, my, v1 * mz), FMA(-r22, ay, r21 * az)),
                FMA(w, FMA(-v0, mz, v2 * mx), FMA(-r20, az, r22 * ax)),
                FMA(w, FMA(-v1, mx, v0 * my), FMA(-r21, ax, r20 * ay)),
                IMUQ_MADGWICK_FLAG_INITIALISED);
}

/* Start-up from the first valid sample (acc a usable, finite; m finite): the orientation
 * that maps a to up and, when use_mag and the field has a horizontal part, the horizontal
 * field to north, in closed form (no trigonometry): tilt as imuq_quat_from_gravity_f32 (yaw
 * 0: q = qy(pitch) (x) qx(roll)), then a turn about up by minus the heading. Each half-angle
 * rotation (cos t/2, sin t/2) comes from len (cos t, sin t) = (c, s) as the direction of
 * (len + c, s) or, when c < 0, of (s, len - c) (the same or the opposite pair: the same
 * rotation), so no vanishing norm is divided by. */
static COLD void half_angle(float c, float s, float len, float *hc, float *hs)
{
    const bool c_neg = (f32_bits(c) & BITS_SIGN) != 0u;
    float x = c_neg ? s : len + c;
    float y = c_neg ? len - c : s;
    const float n2 = FMA(y, y, x * x);
    float k;
    if (f32_bits(n2) <= BITS_NORM_SQ_MIN) { /* len = 0: angle 0 */
        x = 1.0f;
        y = 0.0f;
        k = 1.0f;
    } else {
        k = 1.0f / IMUQ_SQRTF(n2);
    }
    *hc = x * k;
    *hs = y * k;
}

/* Sets the quaternion and the flags (INITIALISED, plus IMU_ONLY when mag was requested but
 * unusable). Called through self->startup, which init sets for START_FIRST_SAMPLE: the
 * updates do not reference it, so a firmware links it only through init (measured in
 * docs/performance.md: "MARG update only" versus "init + both updates + get_quat"). */
static void first_sample(imuq_madgwick_f32_t *self, const float am[6], uint8_t use_mag)
{
    const float ax = am[0];
    const float ay = am[1];
    const float az = am[2];
    const float mx = am[3];
    const float my = am[4];
    const float mz = am[5];
    const float ra = 1.0f / IMUQ_SQRTF(FMA(az, az, FMA(ay, ay, ax * ax)));
    const float ux = ax * ra;
    const float uy = ay * ra;
    const float uz = az * ra;
    const float ryz = IMUQ_SQRTF(FMA(uz, uz, uy * uy));
    uint32_t flags = IMUQ_MADGWICK_FLAG_INITIALISED;
    float cr;
    float sr;
    float cp;
    float sp;
    float zc = 1.0f;
    float zs = 0.0f;
    float q0;
    float q1;
    float q2;
    float q3;
    /* roll = atan2(a_y, a_z), pitch = atan2(-a_x, |(a_y, a_z)|) in [-pi/2, pi/2] */
    half_angle(uz, uy, ryz, &cr, &sr);
    half_angle(ryz, -ux, 1.0f, &cp, &sp);
    q0 = cp * cr;
    q1 = cp * sr;
    q2 = sp * cr;
    q3 = -sp * sr;
    if (use_mag) {
        /* h = Ry(pitch) Rx(roll) m (horizontal part): Rx m = (m_x, c m_y - s m_z,
         * s m_y + c m_z) with the full roll (c, s) = (cr^2 - sr^2, 2 cr sr), then
         * h_x = cos p m_x + sin p t with (cos p, sin p) = (ryz, -u_x) */
        const float c = FMA(cr, cr, -sr * sr);
        const float s = 2.0f * cr * sr;
        const float hy = FMA(c, my, -s * mz);
        const float t = FMA(s, my, c * mz);
        const float hx = FMA(ryz, mx, -ux * t);
        const float hxy = FMA(hy, hy, hx * hx);
        const float m2 = FMA(mz, mz, FMA(my, my, mx * mx));
        if (f32_bits(hxy) > f32_bits(MAG_HORIZ_SQ_MIN * m2) && f32_bits(m2) > BITS_NORM_SQ_MIN) {
            /* turn about up by -heading, heading = atan2(h_y, h_x) */
            half_angle(hx, -hy, IMUQ_SQRTF(hxy), &zc, &zs);
        } else {
            flags |= IMUQ_MADGWICK_FLAG_IMU_ONLY;
        }
    }
    /* q = qz (x) q with qz = (zc, 0, 0, zs) (the identity without a heading); a product of
     * unit quaternions: unit to the float rounding, like any normalised q */
    self->q[0] = FMA(zc, q0, -zs * q3);
    self->q[1] = FMA(zc, q1, -zs * q2);
    self->q[2] = FMA(zc, q2, zs * q1);
    self->q[3] = FMA(zc, q3, zs * q0);
    self->flags = flags;
}

/* The full path of both updates (IMU: use_mag false, and mag is a copy of acc), for every
 * sample that is not the usual one: not initialised, dt out of range, start-up, gyro-only,
 * IMU-only, non-finite or out-of-range input, a magnetometer of extreme scale. The arguments
 * are scalars: the hot paths then keep them in registers instead of spilling the vectors for
 * this call. Finiteness is tested with x - x, which is 0 for finite x and NaN for +-Inf and
 * NaN, summed over the inputs. */
// NOLINTNEXTLINE(readability-function-cognitive-complexity): the first-sample and degenerate-input paths of one update, kept together so the fast path stays branch-free
static COLD imuq_status_t update_slow(imuq_madgwick_f32_t *self, float gx, float gy, float gz,
                                      float ax, float ay, float az, float mx, float my, float mz,
                                      float dt_s, bool use_mag)
{
    const bool g_finite = finite_bits((gx - gx) + (gy - gy) + (gz - gz));
    const bool m_finite = finite_bits((mx - mx) + (my - my) + (mz - mz));
    /* for a rejection after the norm tests: non-finite input, else overflow */
    const imuq_status_t bad =
        (g_finite && m_finite && finite_bits((ax - ax) + (ay - ay) + (az - az) + (dt_s - dt_s)))
            ? IMUQ_ERR_RANGE
            : IMUQ_ERR_NOT_FINITE;
    float an;
    float mn;
    if (!is_ready(self)) {
        return IMUQ_ERR_NOT_INIT;
    }
    if (!(f32_bits(dt_s) - 1u < f32_bits(self->dt_max_s))) { /* 0 < dt <= dt_max */
        return reject(self, bad); /* a non-finite input anywhere takes precedence over RANGE */
    }
    an = FMA(az, az, FMA(ay, ay, ax * ax));
    if (!bits_between(f32_bits(an), BITS_NORM_SQ_MIN, BITS_NORM_SQ_MAX)) {
        if (!(f32_bits(an) <= BITS_NORM_SQ_MIN && m_finite)) {
            return reject(self, bad);
        }
        /* acc of zero length: gyro only; before start-up there is nothing to integrate */
        if (!g_finite) {
            return reject(self, IMUQ_ERR_NOT_FINITE);
        }
        if ((self->flags & IMUQ_MADGWICK_FLAG_INITIALISED) == 0u) {
            self->flags = IMUQ_MADGWICK_FLAG_GYRO_ONLY;
            return IMUQ_OK;
        }
        return step(self, gx, gy, gz, dt_s, 0.0f, 0.0f, 0.0f, 0.0f,
                    IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_GYRO_ONLY);
    }
    mn = FMA(mz, mz, FMA(my, my, mx * mx));
    if (!(f32_bits(mn) < BITS_NORM_SQ_MAX)) { /* Inf, NaN or huge */
        return reject(self, bad);
    }
    if ((self->flags & IMUQ_MADGWICK_FLAG_INITIALISED) == 0u) {
        /* start-up sample (acc usable, finite): sets the orientation directly */
        if (!g_finite) {
            return reject(self, IMUQ_ERR_NOT_FINITE);
        }
        if (self->startup != NULL) {
            const float am[6] = {ax, ay, az, mx, my, mz};
            self->startup(self, am, use_mag ? 1u : 0u);
        }
        return IMUQ_OK;
    }
    if (!use_mag || !(f32_bits(mn) > BITS_NORM_SQ_MIN)) {
        return imu_step(self, gx, gy, gz, ax, ay, az, IMUQ_SQRTF(an), dt_s,
                        use_mag ? IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_IMU_ONLY
                                : IMUQ_MADGWICK_FLAG_INITIALISED);
    }
    if (!bits_between(f32_bits(mn), BITS_MARG_MN_MIN, BITS_MARG_MN_MAX)) { /* extreme scale: use the unit field */
        const float rm = 1.0f / IMUQ_SQRTF(mn);
        mx *= rm;
        my *= rm;
        mz *= rm;
        mn = 1.0f;
    }
    return marg_step(self, gx, gy, gz, ax, ay, az, IMUQ_SQRTF(an), mx, my, mz, 1.0f / mn, dt_s);
}

/* The usual sample is recognised and run inline (FAST_PATH); -Os builds leave it out and take
 * the full path for every sample (same results: the full path makes the same calls to
 * imu_step and marg_step). */
#if !defined(__OPTIMIZE_SIZE__)
#define FAST_PATH 1
#else
#define FAST_PATH 0
#endif

imuq_status_t imuq_madgwick_update_imu_f32(imuq_madgwick_f32_t *self, imuq_vec3_f32_t gyr_rad_s,
                                           imuq_vec3_f32_t acc, float dt_s)
{
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
#if FAST_PATH
    {
        const float an = FMA(acc.z, acc.z, FMA(acc.y, acc.y, acc.x * acc.x));
        if (usual_sample(self, an, dt_s)) {
            return imu_step(self, gyr_rad_s.x, gyr_rad_s.y, gyr_rad_s.z, acc.x, acc.y, acc.z,
                            IMUQ_SQRTF(an), dt_s, IMUQ_MADGWICK_FLAG_INITIALISED);
        }
    }
#endif
    return update_slow(self, gyr_rad_s.x, gyr_rad_s.y, gyr_rad_s.z, acc.x, acc.y, acc.z, acc.x,
                       acc.y, acc.z, dt_s, false);
}

imuq_status_t imuq_madgwick_update_marg_f32(imuq_madgwick_f32_t *self, imuq_vec3_f32_t gyr_rad_s,
                                            imuq_vec3_f32_t acc, imuq_vec3_f32_t mag, float dt_s)
{
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
#if FAST_PATH
    {
        const float an = FMA(acc.z, acc.z, FMA(acc.y, acc.y, acc.x * acc.x));
        const float mn = FMA(mag.z, mag.z, FMA(mag.y, mag.y, mag.x * mag.x));
        if (usual_sample(self, an, dt_s) &&
            bits_between(f32_bits(mn), BITS_MARG_MN_MIN, BITS_MARG_MN_MAX)) {
            return marg_step(self, gyr_rad_s.x, gyr_rad_s.y, gyr_rad_s.z, acc.x, acc.y, acc.z,
                             IMUQ_SQRTF(an), mag.x, mag.y, mag.z, 1.0f / mn, dt_s);
        }
    }
#endif
    return update_slow(self, gyr_rad_s.x, gyr_rad_s.y, gyr_rad_s.z, acc.x, acc.y, acc.z, mag.x,
                       mag.y, mag.z, dt_s, true);
}

/* c (x) q for the frame's c (frame_c), written out: the same operations as
 * imuq_quat_mul_f32 without its products by 0 and 1 (the same results), in less code. */
static imuq_quat_f32_t to_frame(uint8_t earth, imuq_quat_f32_t q)
{
    imuq_quat_f32_t r = q; /* NWU: the identity */
    if (earth == (uint8_t)IMUQ_EARTH_ENU) {
        const float w = SQRT_HALF_F * q.w;
        const float x = SQRT_HALF_F * q.x;
        const float y = SQRT_HALF_F * q.y;
        const float z = SQRT_HALF_F * q.z;
        r.w = w - z;
        r.x = x - y;
        r.y = y + x;
        r.z = z + w;
    } else if (earth == (uint8_t)IMUQ_EARTH_NED) {
        r.w = -q.x;
        r.x = q.w;
        r.y = -q.z;
        r.z = q.y;
    } else {
        /* NWU */
    }
    return r;
}

imuq_quat_f32_t imuq_madgwick_get_quat_f32(const imuq_madgwick_f32_t *self)
{
    imuq_quat_f32_t q = {1.0f, 0.0f, 0.0f, 0.0f}; /* the identity (inline: no library call) */
    if (self != NULL && is_ready(self)) {
        q = to_frame(self->earth, nwu_quat(self));
    }
    return q;
}

imuq_vec3_f32_t imuq_madgwick_get_bias_f32(const imuq_madgwick_f32_t *self)
{
    imuq_vec3_f32_t b = {0.0f, 0.0f, 0.0f};
    if (self != NULL && is_ready(self)) {
        b.x = self->bias[0];
        b.y = self->bias[1];
        b.z = self->bias[2];
    }
    return b;
}

uint32_t imuq_madgwick_get_flags_f32(const imuq_madgwick_f32_t *self)
{
    return (self == NULL) ? 0u : self->flags;
}

uint32_t imuq_madgwick_get_rejected_f32(const imuq_madgwick_f32_t *self)
{
    return (self == NULL) ? 0u : self->rejected;
}

/* ---- the rarely used API (each function its own section) ---- */

/* Saturation bound of the linear-acceleration inputs: far above any sensor, and low enough that
 * acc - g_norm up and its rotation cannot overflow. */
#define LIN_ACC_MAX 1e30f

/* x - x is 0 for finite x and NaN for +-Inf and NaN. */
static bool finite3(imuq_vec3_f32_t v)
{
    return IMUQ_ISFINITE((v.x - v.x) + (v.y - v.y) + (v.z - v.z));
}

imuq_status_t imuq_madgwick_set_quat_f32(imuq_madgwick_f32_t *self, imuq_quat_f32_t q)
{
    imuq_quat_f32_t n;
    imuq_status_t st;
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!is_ready(self)) {
        return IMUQ_ERR_NOT_INIT;
    }
    st = imuq_quat_normalize_f32(q, &n);
    if (st != IMUQ_OK) {
        return st;
    }
    store_quat(self, imuq_quat_mul_f32(imuq_quat_conj_f32(frame_from_nwu(self->earth)), n));
    self->flags |= IMUQ_MADGWICK_FLAG_INITIALISED;
    return IMUQ_OK;
}

imuq_status_t imuq_madgwick_get_euler_f32(const imuq_madgwick_f32_t *self, imuq_euler_f32_t *out)
{
    if (self == NULL || out == NULL) {
        if (out != NULL) {
            out->roll = 0.0f;
            out->pitch = 0.0f;
            out->yaw = 0.0f;
        }
        return IMUQ_ERR_NULL;
    }
    return imuq_quat_to_euler_f32(imuq_madgwick_get_quat_f32(self), out);
}

imuq_vec3_f32_t imuq_madgwick_get_gravity_f32(const imuq_madgwick_f32_t *self)
{
    const imuq_vec3_f32_t up = {0.0f, 0.0f, 1.0f};
    if (self == NULL || !is_ready(self)) {
        return up;
    }
    return imuq_quat_rotate_inv_f32(nwu_quat(self), up);
}

imuq_status_t imuq_madgwick_get_linear_accel_f32(const imuq_madgwick_f32_t *self,
                                                 imuq_vec3_f32_t acc, float g_norm,
                                                 imuq_vec3_f32_t *sensor, imuq_vec3_f32_t *earth)
{
    const imuq_vec3_f32_t zero = {0.0f, 0.0f, 0.0f};
    imuq_vec3_f32_t lin;
    imuq_status_t st = IMUQ_OK;
    if (self == NULL) {
        st = IMUQ_ERR_NULL;
    } else if (!finite3(acc) || !IMUQ_ISFINITE(g_norm)) {
        st = IMUQ_ERR_NOT_FINITE;
    } else {
        /* valid input: st stays IMUQ_OK */
    }
    if (st != IMUQ_OK) {
        if (sensor != NULL) {
            *sensor = zero;
        }
        if (earth != NULL) {
            *earth = zero;
        }
        return st;
    }
    {
        /* saturate acc and g_norm at +-LIN_ACC_MAX (one loop: the code stays small) */
        float v[4];
        imuq_vec3_f32_t a;
        int i;
        v[0] = acc.x;
        v[1] = acc.y;
        v[2] = acc.z;
        v[3] = g_norm;
        for (i = 0; i < 4; ++i) {
            if (IMUQ_FABSF(v[i]) > LIN_ACC_MAX) {
                v[i] = (v[i] > 0.0f) ? LIN_ACC_MAX : -LIN_ACC_MAX;
            }
        }
        a.x = v[0];
        a.y = v[1];
        a.z = v[2];
        lin = imuq_vec3_sub_f32(a, imuq_vec3_scale_f32(imuq_madgwick_get_gravity_f32(self), v[3]));
    }
    if (sensor != NULL) {
        *sensor = lin;
    }
    if (earth != NULL) {
        *earth = imuq_quat_rotate_f32(imuq_madgwick_get_quat_f32(self), lin);
    }
    return IMUQ_OK;
}

imuq_status_t imuq_madgwick_get_residual_f32(const imuq_madgwick_f32_t *self, imuq_vec3_f32_t acc,
                                         imuq_vec3_f32_t mag, float *out)
{
    imuq_vec3_f32_t a;
    imuq_vec3_f32_t m;
    imuq_vec3_f32_t h;
    imuq_vec3_f32_t b;
    imuq_vec3_f32_t up;
    imuq_vec3_f32_t v;
    imuq_quat_f32_t q;
    imuq_status_t st;
    float fx;
    float fy;
    float fz;
    float gx;
    float gy;
    float gz;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    *out = 0.0f;
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    st = imuq_vec3_normalize_f32(acc, &a);
    if (st == IMUQ_OK) {
        st = imuq_vec3_normalize_f32(mag, &m);
    }
    if (st != IMUQ_OK) {
        return st;
    }
    q = nwu_quat(self);
    h = imuq_quat_rotate_f32(q, m);
    b.x = IMUQ_SQRTF(h.x * h.x + h.y * h.y);
    b.y = 0.0f;
    b.z = h.z;
    up.x = 0.0f;
    up.y = 0.0f;
    up.z = 1.0f;
    v = imuq_quat_rotate_inv_f32(q, up);
    fx = v.x - a.x;
    fy = v.y - a.y;
    fz = v.z - a.z;
    v = imuq_quat_rotate_inv_f32(q, b);
    gx = v.x - m.x;
    gy = v.y - m.y;
    gz = v.z - m.z;
    *out = IMUQ_SQRTF(fx * fx + fy * fy + fz * fz + gx * gx + gy * gy + gz * gz);
    return IMUQ_OK;
}

