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
    self->q[0] = 1.0f;
    self->q[1] = 0.0f;
    self->q[2] = 0.0f;
    self->q[3] = 0.0f;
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

/* Gyro-only step (acc unusable), with the classic Euler integration and normalisation. */
static imuq_status_t gyro_only(imuq_madgwick_f32_t *self, imuq_vec3_f32_t g, imuq_vec3_f32_t m,
                               float dt)
{
    const float q0 = self->q[0], q1 = self->q[1], q2 = self->q[2], q3 = self->q[3];
    float gx, gy, gz, n0, n1, n2, n3, nn, r;
    const float hdt = 0.5f * dt;
    if (!finite3(g) || !finite3(m)) {
        return reject(self, IMUQ_ERR_NOT_FINITE);
    }
    if (!(self->flags & IMUQ_MADGWICK_FLAG_INITIALISED)) {
        /* nothing to integrate from: wait for a usable accelerometer */
        self->flags = IMUQ_MADGWICK_FLAG_GYRO_ONLY;
        return IMUQ_OK;
    }
    gx = (g.x - self->bias[0]) * hdt;
    gy = (g.y - self->bias[1]) * hdt;
    gz = (g.z - self->bias[2]) * hdt;
    n0 = q0 - q1 * gx - q2 * gy - q3 * gz;
    n1 = q1 + q0 * gx + q2 * gz - q3 * gy;
    n2 = q2 + q0 * gy - q1 * gz + q3 * gx;
    n3 = q3 + q0 * gz + q1 * gy - q2 * gx;
    nn = n0 * n0 + n1 * n1 + n2 * n2 + n3 * n3;
    if (!(nn > QNORM_SQ_MIN && nn < QNORM_SQ_MAX)) {
        return reject(self, IMUQ_ERR_RANGE);
    }
    r = 1.0f / IMUQ_SQRTF(nn);
    self->q[0] = n0 * r;
    self->q[1] = n1 * r;
    self->q[2] = n2 * r;
    self->q[3] = n3 * r;
    self->flags = IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_GYRO_ONLY;
    return IMUQ_OK;
}

/* The corrective step shared by IMU and MARG: s (un-normalised gradient, any scale) is given;
 * integrates q' = q + dt (q (x) (0, w - b) / 2 - beta s / |s|), optionally updates the bias, and
 * commits the state when the result is usable. */
static imuq_status_t finish(imuq_madgwick_f32_t *self, imuq_vec3_f32_t g, imuq_vec3_f32_t a,
                            imuq_vec3_f32_t m, float dt, float s0, float s1, float s2, float s3,
                            uint32_t flags)
{
    const float q0 = self->q[0], q1 = self->q[1], q2 = self->q[2], q3 = self->q[3];
    float ss = s0 * s0 + s1 * s1 + s2 * s2 + s3 * s3;
    float bx = self->bias[0], by = self->bias[1], bz = self->bias[2];
    float gx, gy, gz, k, n0, n1, n2, n3, nn, r;
    const float hdt = 0.5f * dt;
    /* s == 0 exactly at the optimum: no correction (and no division by zero) */
    const float rs = (ss > 0.0f) ? 1.0f / IMUQ_SQRTF(ss) : 0.0f;
    s0 *= rs;
    s1 *= rs;
    s2 *= rs;
    s3 *= rs;
    if (self->zeta > 0.0f) {
        /* Madgwick eqs. (47)-(48): w_e = 2 q* (x) s_hat, b += zeta w_e dt */
        const float kz = 2.0f * self->zeta * dt;
        bx += kz * (q0 * s1 - q1 * s0 - q2 * s3 + q3 * s2);
        by += kz * (q0 * s2 + q1 * s3 - q2 * s0 - q3 * s1);
        bz += kz * (q0 * s3 - q1 * s2 + q2 * s1 - q3 * s0);
    }
    gx = (g.x - bx) * hdt;
    gy = (g.y - by) * hdt;
    gz = (g.z - bz) * hdt;
    k = self->beta * dt;
    n0 = q0 - q1 * gx - q2 * gy - q3 * gz - k * s0;
    n1 = q1 + q0 * gx + q2 * gz - q3 * gy - k * s1;
    n2 = q2 + q0 * gy - q1 * gz + q3 * gx - k * s2;
    n3 = q3 + q0 * gz + q1 * gy - q2 * gx - k * s3;
    nn = n0 * n0 + n1 * n1 + n2 * n2 + n3 * n3;
    /* catches every NaN/Inf input (they propagate here) and overflow of huge finite ones */
    if (!(nn > QNORM_SQ_MIN && nn < QNORM_SQ_MAX)) {
        return reject(self, bad_sample_status(g, a, m, dt));
    }
    r = 1.0f / IMUQ_SQRTF(nn);
    self->q[0] = n0 * r;
    self->q[1] = n1 * r;
    self->q[2] = n2 * r;
    self->q[3] = n3 * r;
    self->bias[0] = bx;
    self->bias[1] = by;
    self->bias[2] = bz;
    self->flags = flags;
    return IMUQ_OK;
}

/* The IMU gradient of Madgwick's eq. (25)-(26) with f_g written as in his code
 * (f_z = 2 (1/2 - q1^2 - q2^2) - a_z), halved (only its direction is used). */
static imuq_status_t imu_step(imuq_madgwick_f32_t *self, imuq_vec3_f32_t g, imuq_vec3_f32_t a,
                              imuq_vec3_f32_t m, float dt, float ra, uint32_t flags)
{
    const float q0 = self->q[0], q1 = self->q[1], q2 = self->q[2], q3 = self->q[3];
    const float ax = a.x * ra, ay = a.y * ra, az = a.z * ra;
    const float f1 = 2.0f * (q1 * q3 - q0 * q2) - ax;
    const float f2 = 2.0f * (q0 * q1 + q2 * q3) - ay;
    const float f3 = 1.0f - 2.0f * (q1 * q1 + q2 * q2) - az;
    const float s0 = -q2 * f1 + q1 * f2;
    const float s1 = q3 * f1 + q0 * f2 - 2.0f * q1 * f3;
    const float s2 = -q0 * f1 + q3 * f2 - 2.0f * q2 * f3;
    const float s3 = q1 * f1 + q2 * f2;
    return finish(self, g, a, m, dt, s0, s1, s2, s3, flags);
}

imuq_status_t imuq_madgwick_update_imu_f32(imuq_madgwick_f32_t *self, imuq_vec3_f32_t gyr_rad_s,
                                           imuq_vec3_f32_t acc, float dt_s)
{
    const imuq_vec3_f32_t zero = {0.0f, 0.0f, 0.0f};
    float an;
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
            return gyro_only(self, gyr_rad_s, zero, dt_s);
        }
        return reject(self, bad_sample_status(gyr_rad_s, acc, zero, dt_s));
    }
    if (!(self->flags & IMUQ_MADGWICK_FLAG_INITIALISED)) {
        if (!finite3(gyr_rad_s)) {
            return reject(self, IMUQ_ERR_NOT_FINITE);
        }
        first_sample(self, acc, zero, false);
        return IMUQ_OK;
    }
    return imu_step(self, gyr_rad_s, acc, zero, dt_s, 1.0f / IMUQ_SQRTF(an),
                    IMUQ_MADGWICK_FLAG_INITIALISED);
}

imuq_status_t imuq_madgwick_update_marg_f32(imuq_madgwick_f32_t *self, imuq_vec3_f32_t gyr_rad_s,
                                            imuq_vec3_f32_t acc, imuq_vec3_f32_t mag, float dt_s)
{
    float an, mn, ra, rm, ax, ay, az, mx, my, mz;
    float q0, q1, q2, q3, hx, hy, hz, hxy, bx2, bz2, bx4, bz4;
    float f1, f2, f3, f4, f5, f6, s0, s1, s2, s3;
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
            return gyro_only(self, gyr_rad_s, mag, dt_s);
        }
        return reject(self, bad_sample_status(gyr_rad_s, acc, mag, dt_s));
    }
    mn = mag.x * mag.x + mag.y * mag.y + mag.z * mag.z;
    if (!(mn < NORM_SQ_MAX)) { /* Inf, NaN or huge */
        return reject(self, bad_sample_status(gyr_rad_s, acc, mag, dt_s));
    }
    if (!(self->flags & IMUQ_MADGWICK_FLAG_INITIALISED)) {
        if (!finite3(gyr_rad_s)) {
            return reject(self, IMUQ_ERR_NOT_FINITE);
        }
        first_sample(self, acc, mag, true);
        return IMUQ_OK;
    }
    ra = 1.0f / IMUQ_SQRTF(an);
    if (!(mn > NORM_SQ_MIN)) {
        return imu_step(self, gyr_rad_s, acc, mag, dt_s, ra,
                        IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_IMU_ONLY);
    }
    rm = 1.0f / IMUQ_SQRTF(mn);
    q0 = self->q[0];
    q1 = self->q[1];
    q2 = self->q[2];
    q3 = self->q[3];
    mx = mag.x * rm;
    my = mag.y * rm;
    mz = mag.z * rm;
    /* h = q (0, m) q*: the measured field in the earth frame */
    {
        const float q0q0 = q0 * q0, q1q1 = q1 * q1, q2q2 = q2 * q2, q3q3 = q3 * q3;
        const float q0q1 = q0 * q1, q0q2 = q0 * q2, q0q3 = q0 * q3;
        const float q1q2 = q1 * q2, q1q3 = q1 * q3, q2q3 = q2 * q3;
        hx = mx * (q0q0 + q1q1 - q2q2 - q3q3) + 2.0f * (my * (q1q2 - q0q3) + mz * (q1q3 + q0q2));
        hy = 2.0f * (mx * (q1q2 + q0q3) + mz * (q2q3 - q0q1)) + my * (q0q0 - q1q1 + q2q2 - q3q3);
        hz = 2.0f * (mx * (q1q3 - q0q2) + my * (q2q3 + q0q1)) + mz * (q0q0 - q1q1 - q2q2 + q3q3);
        hxy = hx * hx + hy * hy;
        if (hxy < MAG_HORIZ_SQ_MIN) { /* field (nearly) vertical: no heading information */
            return imu_step(self, gyr_rad_s, acc, mag, dt_s, ra,
                            IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_IMU_ONLY);
        }
        /* The reference b = (b_x, 0, b_z), b_x = sqrt(h_x^2 + h_y^2), b_z = h_z (the classic C
         * code takes sqrt(h_x^2 + h_y^2) for 2 b_x: the bug this fixes). */
        bx2 = 2.0f * IMUQ_SQRTF(hxy);
        bz2 = 2.0f * hz;
        bx4 = 2.0f * bx2;
        bz4 = 2.0f * bz2;
        ax = acc.x * ra;
        ay = acc.y * ra;
        az = acc.z * ra;
        f1 = 2.0f * (q1q3 - q0q2) - ax;
        f2 = 2.0f * (q0q1 + q2q3) - ay;
        f3 = 1.0f - 2.0f * (q1q1 + q2q2) - az;
        f4 = bx2 * (0.5f - q2q2 - q3q3) + bz2 * (q1q3 - q0q2) - mx;
        f5 = bx2 * (q1q2 - q0q3) + bz2 * (q0q1 + q2q3) - my;
        f6 = bx2 * (q0q2 + q1q3) + bz2 * (0.5f - q1q1 - q2q2) - mz;
    }
    /* J^T f of Madgwick's eqs. (31)-(34), halved */
    s0 = -q2 * f1 + q1 * f2 + 0.5f * (-bz2 * q2 * f4 + (bz2 * q1 - bx2 * q3) * f5 + bx2 * q2 * f6);
    s1 = q3 * f1 + q0 * f2 - 2.0f * q1 * f3 +
         0.5f * (bz2 * q3 * f4 + (bx2 * q2 + bz2 * q0) * f5 + (bx2 * q3 - bz4 * q1) * f6);
    s2 = -q0 * f1 + q3 * f2 - 2.0f * q2 * f3 +
         0.5f * ((-bx4 * q2 - bz2 * q0) * f4 + (bx2 * q1 + bz2 * q3) * f5 + (bx2 * q0 - bz4 * q2) * f6);
    s3 = q1 * f1 + q2 * f2 +
         0.5f * ((-bx4 * q3 + bz2 * q1) * f4 + (bz2 * q2 - bx2 * q0) * f5 + bx2 * q1 * f6);
    return finish(self, gyr_rad_s, acc, mag, dt_s, s0, s1, s2, s3, IMUQ_MADGWICK_FLAG_INITIALISED);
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
