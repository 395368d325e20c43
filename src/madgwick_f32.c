/* Madgwick's gradient-descent orientation filter, float32 (see madgwick_f32.h and
 * docs/filter.md). The update runs in Madgwick's native earth frame, NWU (gravity reference
 * (0, 0, 1), magnetic reference (b_x, 0, b_z)); outputs are rotated into the configured frame.
 * The objective is invariant under a constant rotation of the earth frame about the vertical
 * (ENU) and equivariant under a half turn about north (NED), so the filter behaves the same
 * in every frame. The update is written out by hand for speed (no calls, one division and
 * three square roots for MARG); init and outputs use the quaternion core. */
#include "imuq/madgwick_f32.h"

#include <stddef.h>

#include "imuq_math.h"

#define READY_MARK 0xA5u
/* |v|^2 bounds (in the caller's unit squared) for acc and mag: below MIN a vector is "zero",
 * above MAX (or non-finite) the sample is rejected, so that squaring cannot overflow. */
#define NORM_SQ_MIN 1e-30f
#define NORM_SQ_MAX 1e30f
/* (sin 0.57 deg)^2: a magnetometer with a smaller horizontal part is "parallel to gravity". */
#define MAG_HORIZ_SQ_MIN 1e-4f
/* |q|^2 accepted after integration (anything else means a non-finite or overflowed input). */
#define QNORM_SQ_MIN 1e-6f
#define QNORM_SQ_MAX 1e6f
#define SQRT_HALF_F 0.70710678118654752f

/* FMA(a, b, c) = a * b + c, fused where the target has a single-precision fused multiply-add
 * instruction (Cortex-M4F/M7 vfma; x86 with -mfma), plain elsewhere. ISO C mode turns off
 * contraction, so the fusion is spelled out: it saves ~30 instructions per update on M4F.
 * Results differ between the two forms only by float rounding. */
#if defined(__GNUC__) && (defined(__FP_FAST_FMAF) || defined(__ARM_FEATURE_FMA)) && \
    !defined(__SOFTFP__)
#define FMA(a, b, c) __builtin_fmaf((a), (b), (c))
#else
#define FMA(a, b, c) ((a) * (b) + (c))
#endif

const imuq_madgwick_config_f32_t imuq_madgwick_default_config_f32 = {
    0.1f, 0.0f, 0.5f, IMUQ_EARTH_ENU, IMUQ_MADGWICK_START_FIRST_SAMPLE};

/* c with q_frame = c (x) q_NWU, indexed by imuq_earth_frame_t. */
static imuq_quat_f32_t frame_from_nwu(uint8_t earth)
{
    imuq_quat_f32_t c = {1.0f, 0.0f, 0.0f, 0.0f};
    if (earth == (uint8_t)IMUQ_EARTH_ENU) { /* +90 deg about up: north (x) -> y */
        c.w = SQRT_HALF_F;
        c.z = SQRT_HALF_F;
    } else if (earth == (uint8_t)IMUQ_EARTH_NED) { /* half turn about north */
        c.w = 0.0f;
        c.x = 1.0f;
    }
    return c;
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

static bool is_ready(const imuq_madgwick_f32_t *self)
{
    return self->ready == READY_MARK;
}

static bool finite3(imuq_vec3_f32_t v)
{
    return imuq_vec3_is_finite_f32(v);
}

static void restart(imuq_madgwick_f32_t *self)
{
    /* the identity in the configured frame: q_NWU = c* */
    store_quat(self, imuq_quat_conj_f32(frame_from_nwu(self->earth)));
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
    /* Written as !(in range) so that NaN fails every check. */
    if (!(cfg->beta >= 0.0f && cfg->beta <= 1e6f) || !(cfg->zeta >= 0.0f && cfg->zeta <= 1e6f) ||
        !(cfg->dt_max_s > 0.0f && cfg->dt_max_s <= 10.0f)) {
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

imuq_status_t imuq_madgwick_set_quaternion_f32(imuq_madgwick_f32_t *self, imuq_quat_f32_t q)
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

/* Rejects the current sample: state unchanged except the counter and the flags. */
static imuq_status_t reject(imuq_madgwick_f32_t *self, imuq_status_t st)
{
    if (self->rejected != UINT32_MAX) {
        self->rejected++;
    }
    self->flags = (self->flags & IMUQ_MADGWICK_FLAG_INITIALISED) | IMUQ_MADGWICK_FLAG_REJECTED;
    return st;
}

/* Status for a sample whose arithmetic did not give a usable result: non-finite input, or a
 * finite input so large that it overflowed. Only reached on the rejection path. */
static imuq_status_t bad_sample_status(imuq_vec3_f32_t g, imuq_vec3_f32_t a, imuq_vec3_f32_t m,
                                       float dt)
{
    if (!finite3(g) || !finite3(a) || !finite3(m) || !IMUQ_ISFINITE(dt)) {
        return IMUQ_ERR_NOT_FINITE;
    }
    return IMUQ_ERR_RANGE;
}

/* First valid sample: tilt from acc, heading from mag (when usable). acc is usable (the
 * caller checked its norm). Sets IMU_ONLY when mag was requested but unusable. */
static void first_sample(imuq_madgwick_f32_t *self, imuq_vec3_f32_t a, imuq_vec3_f32_t m,
                         bool use_mag)
{
    imuq_quat_f32_t qt;
    uint32_t flags = IMUQ_MADGWICK_FLAG_INITIALISED;
    (void)imuq_quat_from_gravity_f32(a, IMUQ_EARTH_NWU, &qt);
    if (use_mag) {
        const imuq_vec3_f32_t h = imuq_quat_rotate_f32(qt, m);
        const float hxy = h.x * h.x + h.y * h.y;
        const float m2 = imuq_vec3_norm_sq_f32(m);
        if (hxy > MAG_HORIZ_SQ_MIN * m2 && m2 > NORM_SQ_MIN) {
            /* rotate about up by -heading so that the horizontal field points north (+x) */
            const float half = -0.5f * IMUQ_ATAN2F(h.y, h.x);
            imuq_quat_f32_t qz;
            qz.w = IMUQ_COSF(half);
            qz.x = 0.0f;
            qz.y = 0.0f;
            qz.z = IMUQ_SINF(half);
            (void)imuq_quat_normalize_f32(imuq_quat_mul_f32(qz, qt), &qt);
        } else {
            flags |= IMUQ_MADGWICK_FLAG_IMU_ONLY;
        }
    }
    store_quat(self, qt);
    self->flags = flags;
}

/* Start-up sample (acc usable, finite): sets the orientation directly. */
static imuq_status_t start(imuq_madgwick_f32_t *self, imuq_vec3_f32_t g, imuq_vec3_f32_t a,
                           imuq_vec3_f32_t m, bool use_mag)
{
    if (!finite3(g)) {
        return reject(self, IMUQ_ERR_NOT_FINITE);
    }
    first_sample(self, a, m, use_mag);
    return IMUQ_OK;
}

/* The step shared by every update. Madgwick's update q' = q + dt (q (x) (0, w - b) / 2 -
 * beta s / |s|) with his gradient s = J^T f written in closed form: for unit q,
 * J^T f = 2 q (x) (r, u) with u = sum_d (v_d x s_d) (v_d = R(q)^T d the predicted and s_d the
 * measured direction of reference d) and r the radial part J q . f / 2 that his polynomial
 * objective adds (the identity is checked numerically in test_madgwick_f32.c). So
 * q' = q (x) p with p = (1 - k r, (w - b) dt / 2 - k u), k = beta dt / |(r, u)|, and the bias
 * rate of his eq. (47) is w_e = 2 q* (x) s_hat = 2 u / |(r, u)|. Commits q and the bias when
 * the result is usable. Otherwise the sample is rejected with the state untouched: acc, mag and
 * dt were validated by the caller, so the culprit is a non-finite gyro (IMUQ_ERR_NOT_FINITE)
 * or one so large that the step overflowed (IMUQ_ERR_RANGE). r = u = 0: gyro only. */
static imuq_status_t step(imuq_madgwick_f32_t *self, imuq_vec3_f32_t g, float dt, float r,
                          float ux, float uy, float uz, uint32_t flags)
{
    const float q0 = self->q[0], q1 = self->q[1], q2 = self->q[2], q3 = self->q[3];
    const float gg = FMA(uz, uz, FMA(uy, uy, FMA(ux, ux, r * r)));
    const float rg = (gg > 0.0f) ? 1.0f / IMUQ_SQRTF(gg) : 0.0f; /* gg == 0: no correction */
    const float k = self->beta * dt * rg;
    const float hdt = 0.5f * dt;
    float bx = self->bias[0], by = self->bias[1], bz = self->bias[2];
    float p0, p1, p2, p3, n0, n1, n2, n3, nn, rn;
    if (self->zeta > 0.0f) {
        const float kz = 2.0f * self->zeta * dt * rg;
        bx = FMA(kz, ux, bx);
        by = FMA(kz, uy, by);
        bz = FMA(kz, uz, bz);
    }
    p0 = FMA(-k, r, 1.0f);
    p1 = FMA(-k, ux, (g.x - bx) * hdt);
    p2 = FMA(-k, uy, (g.y - by) * hdt);
    p3 = FMA(-k, uz, (g.z - bz) * hdt);
    n0 = FMA(-q3, p3, FMA(-q2, p2, FMA(-q1, p1, q0 * p0)));
    n1 = FMA(-q3, p2, FMA(q2, p3, FMA(q1, p0, q0 * p1)));
    n2 = FMA(q3, p1, FMA(q2, p0, FMA(-q1, p3, q0 * p2)));
    n3 = FMA(q3, p0, FMA(-q2, p1, FMA(q1, p2, q0 * p3)));
    nn = FMA(n3, n3, FMA(n2, n2, FMA(n1, n1, n0 * n0)));
    /* catches every NaN/Inf that reached the arithmetic, and overflow of huge finite input */
    if (!(nn > QNORM_SQ_MIN && nn < QNORM_SQ_MAX)) {
        return reject(self, finite3(g) ? IMUQ_ERR_RANGE : IMUQ_ERR_NOT_FINITE);
    }
    rn = 1.0f / IMUQ_SQRTF(nn);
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

/* Gyro-only sample (acc unusable). Before start-up there is nothing to integrate. */
static imuq_status_t gyro_only(imuq_madgwick_f32_t *self, imuq_vec3_f32_t g, float dt)
{
    if (!finite3(g)) {
        return reject(self, IMUQ_ERR_NOT_FINITE);
    }
    if ((self->flags & IMUQ_MADGWICK_FLAG_INITIALISED) == 0u) {
        self->flags = IMUQ_MADGWICK_FLAG_GYRO_ONLY;
        return IMUQ_OK;
    }
    return step(self, g, dt, 0.0f, 0.0f, 0.0f, 0.0f,
                IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_GYRO_ONLY);
}

/* IMU correction with unit acc a: v = R^T (0, 0, 1) = (R20, R21, R22) (Madgwick's f_g
 * prediction), u = v x a, r = |v|^2 - v . a - (v_z - a_z) with |v|^2 = 1. */
static imuq_status_t imu_step(imuq_madgwick_f32_t *self, imuq_vec3_f32_t g, float ax, float ay,
                              float az, float dt, uint32_t flags)
{
    const float q0 = self->q[0], q1 = self->q[1], q2 = self->q[2], q3 = self->q[3];
    const float vx = 2.0f * FMA(q1, q3, -q0 * q2);
    const float vy = 2.0f * FMA(q2, q3, q0 * q1);
    const float vz = FMA(-2.0f, FMA(q2, q2, q1 * q1), 1.0f);
    const float r = 1.0f - FMA(vz, az, FMA(vy, ay, vx * ax)) - vz + az;
    return step(self, g, dt, r, FMA(vy, az, -vz * ay), FMA(vz, ax, -vx * az), FMA(vx, ay, -vy * ax),
                flags);
}

imuq_status_t imuq_madgwick_update_imu_f32(imuq_madgwick_f32_t *self, imuq_vec3_f32_t gyr_rad_s,
                                           imuq_vec3_f32_t acc, float dt_s)
{
    float an, ra;
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!is_ready(self)) {
        return IMUQ_ERR_NOT_INIT;
    }
    if (!(dt_s > 0.0f && dt_s <= self->dt_max_s)) {
        return reject(self, IMUQ_ISFINITE(dt_s) ? IMUQ_ERR_RANGE : IMUQ_ERR_NOT_FINITE);
    }
    an = acc.x * acc.x + acc.y * acc.y + acc.z * acc.z;
    if (!(an > NORM_SQ_MIN && an < NORM_SQ_MAX)) {
        if (an <= NORM_SQ_MIN) {
            return gyro_only(self, gyr_rad_s, dt_s);
        }
        return reject(self, bad_sample_status(gyr_rad_s, acc, acc, dt_s));
    }
    if ((self->flags & IMUQ_MADGWICK_FLAG_INITIALISED) == 0u) {
        return start(self, gyr_rad_s, acc, acc, false);
    }
    ra = 1.0f / IMUQ_SQRTF(an);
    return imu_step(self, gyr_rad_s, acc.x * ra, acc.y * ra, acc.z * ra, dt_s,
                    IMUQ_MADGWICK_FLAG_INITIALISED);
}

imuq_status_t imuq_madgwick_update_marg_f32(imuq_madgwick_f32_t *self, imuq_vec3_f32_t gyr_rad_s,
                                            imuq_vec3_f32_t acc, imuq_vec3_f32_t mag, float dt_s)
{
    float an, mn, ra, rm, ax, ay, az, mx, my, mz, hx, hy, hz, hxy, bx, bz;
    float q0, q1, q2, q3, x2, y2, z2, wx, wy, wz, xx, xy, xz, yy, yz, zz;
    float r00, r01, r02, r10, r11, r12, r20, r21, r22, v0, v1, v2, r;
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!is_ready(self)) {
        return IMUQ_ERR_NOT_INIT;
    }
    if (!(dt_s > 0.0f && dt_s <= self->dt_max_s)) {
        return reject(self, IMUQ_ISFINITE(dt_s) ? IMUQ_ERR_RANGE : IMUQ_ERR_NOT_FINITE);
    }
    an = acc.x * acc.x + acc.y * acc.y + acc.z * acc.z;
    if (!(an > NORM_SQ_MIN && an < NORM_SQ_MAX)) {
        if (an <= NORM_SQ_MIN && finite3(mag)) {
            return gyro_only(self, gyr_rad_s, dt_s);
        }
        return reject(self, bad_sample_status(gyr_rad_s, acc, mag, dt_s));
    }
    mn = mag.x * mag.x + mag.y * mag.y + mag.z * mag.z;
    if (!(mn < NORM_SQ_MAX)) { /* Inf, NaN or huge */
        return reject(self, bad_sample_status(gyr_rad_s, acc, mag, dt_s));
    }
    if ((self->flags & IMUQ_MADGWICK_FLAG_INITIALISED) == 0u) {
        return start(self, gyr_rad_s, acc, mag, true);
    }
    ra = 1.0f / IMUQ_SQRTF(an);
    ax = acc.x * ra;
    ay = acc.y * ra;
    az = acc.z * ra;
    if (!(mn > NORM_SQ_MIN)) {
        return imu_step(self, gyr_rad_s, ax, ay, az, dt_s,
                        IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_IMU_ONLY);
    }
    rm = 1.0f / IMUQ_SQRTF(mn);
    mx = mag.x * rm;
    my = mag.y * rm;
    mz = mag.z * rm;
    /* R(q) with Madgwick's polynomial diagonal (1 - 2 (..)) */
    q0 = self->q[0];
    q1 = self->q[1];
    q2 = self->q[2];
    q3 = self->q[3];
    x2 = q1 + q1;
    y2 = q2 + q2;
    z2 = q3 + q3;
    wx = q0 * x2;
    wy = q0 * y2;
    wz = q0 * z2;
    xx = q1 * x2;
    xy = q1 * y2;
    xz = q1 * z2;
    yy = q2 * y2;
    yz = q2 * z2;
    zz = q3 * z2;
    r00 = 1.0f - (yy + zz);
    r01 = xy - wz;
    r02 = xz + wy;
    r10 = xy + wz;
    r11 = 1.0f - (xx + zz);
    r12 = yz - wx;
    r20 = xz - wy;
    r21 = yz + wx;
    r22 = 1.0f - (xx + yy);
    /* h = R m: the measured field in the earth frame */
    hx = FMA(r02, mz, FMA(r01, my, r00 * mx));
    hy = FMA(r12, mz, FMA(r11, my, r10 * mx));
    hz = FMA(r22, mz, FMA(r21, my, r20 * mx));
    hxy = FMA(hy, hy, hx * hx);
    if (hxy < MAG_HORIZ_SQ_MIN) { /* field (nearly) vertical: no heading information */
        return imu_step(self, gyr_rad_s, ax, ay, az, dt_s,
                        IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_IMU_ONLY);
    }
    /* The reference b = (b_x, 0, b_z), b_x = sqrt(h_x^2 + h_y^2), b_z = h_z (the classic C
     * code takes sqrt(h_x^2 + h_y^2) for 2 b_x: the bug this fixes). v = R^T b. */
    bx = IMUQ_SQRTF(hxy);
    bz = hz;
    v0 = FMA(bz, r20, bx * r00);
    v1 = FMA(bz, r21, bx * r01);
    v2 = FMA(bz, r22, bx * r02);
    /* r = (1 - g.a - (g_z - a_z)) + (|b|^2 - v.m - b_x (v_x - m_x) - b_z (v_z - m_z)),
     * g = (r20, r21, r22) the predicted gravity; u = g x a + v x m */
    r = 1.0f - FMA(r22, az, FMA(r21, ay, r20 * ax)) - r22 + az + FMA(hz, hz, hxy) -
        FMA(v2, mz, FMA(v1, my, v0 * mx)) - FMA(bz, v2 - mz, bx * (v0 - mx));
    return step(self, gyr_rad_s, dt_s, r, FMA(-v2, my, FMA(v1, mz, FMA(-r22, ay, r21 * az))),
                FMA(-v0, mz, FMA(v2, mx, FMA(-r20, az, r22 * ax))),
                FMA(-v1, mx, FMA(v0, my, FMA(-r21, ax, r20 * ay))), IMUQ_MADGWICK_FLAG_INITIALISED);
}

imuq_quat_f32_t imuq_madgwick_get_quat_f32(const imuq_madgwick_f32_t *self)
{
    if (self == NULL || !is_ready(self)) {
        return imuq_quat_identity_f32();
    }
    return imuq_quat_mul_f32(frame_from_nwu(self->earth), nwu_quat(self));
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
    lin = imuq_vec3_sub_f32(acc, imuq_vec3_scale_f32(imuq_madgwick_get_gravity_f32(self), g_norm));
    if (sensor != NULL) {
        *sensor = lin;
    }
    if (earth != NULL) {
        *earth = imuq_quat_rotate_f32(imuq_madgwick_get_quat_f32(self), lin);
    }
    return IMUQ_OK;
}

imuq_status_t imuq_madgwick_residual_f32(const imuq_madgwick_f32_t *self, imuq_vec3_f32_t acc,
                                         imuq_vec3_f32_t mag, float *out)
{
    imuq_vec3_f32_t a, m, h, b, up, v;
    imuq_quat_f32_t q;
    imuq_status_t st;
    float fx, fy, fz, gx, gy, gz;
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
