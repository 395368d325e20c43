/* Madgwick's gradient-descent orientation filter, float32 (see madgwick_f32.h and
 * docs/filter.md): init, the update path and the small getters. The update runs in
 * Madgwick's native earth frame, NWU (gravity reference (0, 0, 1), magnetic reference
 * (b_x, 0, b_z)); outputs are rotated into the configured frame. The objective is invariant
 * under a constant rotation of the earth frame about the vertical (ENU) and equivariant under
 * a half turn about north (NED), so the filter behaves the same in every frame. The update is
 * written out by hand for speed: the usual sample (initialised, dt and norms in range) is
 * recognised by integer compares of the float bits and runs straight through; everything
 * else (start-up, gyro-only, IMU-only, rejection) takes the out-of-line full path. The rarely
 * used API (start-up from the first sample, set_quaternion, Euler, gravity, linear
 * acceleration, residual) is in madgwick_f32_util.c, so an application links only what it
 * uses. */
#include "imuq/madgwick_f32.h"

#include <stddef.h>

#include "imuq_math.h"
#include "imuq_mem.h"
#include "madgwick_f32_internal.h"

#define READY_MARK IMUQ_MADGWICK_READY_MARK
#define NORM_SQ_MIN IMUQ_MADGWICK_NORM_SQ_MIN
#define NORM_SQ_MAX IMUQ_MADGWICK_NORM_SQ_MAX
#define MAG_HORIZ_SQ_MIN IMUQ_MADGWICK_MAG_HORIZ_SQ_MIN
/* The same bounds as IEEE-754 binary32 bit patterns, for unsigned compares (positive floats
 * order like their bits; NaN and negative values lie above +Inf's bits): 1e-30f, 1e30f. The
 * |q|^2 range accepted after integration, 1e-6f and 1e6f (anything else means a non-finite
 * or overflowed input). test_madgwick_f32 pins the bounds through the contract. */
#define BITS_NORM_SQ_MIN 0x0DA24260u
#define BITS_NORM_SQ_MAX 0x7149F2CAu
#define BITS_QNORM_SQ_MIN 0x358637BDu
#define BITS_QNORM_SQ_MAX 0x49742400u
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

static bool is_ready(const imuq_madgwick_f32_t *self)
{
    return imuq_madgwick_is_ready(self);
}

static void restart(imuq_madgwick_f32_t *self)
{
    /* the identity in the configured frame: q_NWU = c* */
    imuq_madgwick_store_quat(self,
                             imuq_quat_conj_f32(imuq_madgwick_frame_from_nwu(self->earth)));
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
    return reject(self, IMUQ_ISFINITE((gx - gx) + (gy - gy) + (gz - gz)) ? IMUQ_ERR_RANGE
                                                                          : IMUQ_ERR_NOT_FINITE);
}

/* The step shared by every update. Madgwick's update q' = q + dt (q (x) (0, w - b) / 2 -
 * beta s / |s|) with his gradient s = J^T f written in closed form: for unit q,
 * J^T f = 2 q (x) (r, u) with u = sum_d (v_d x s_d) (v_d = R(q)^T d the predicted and s_d the
 * measured direction of reference d) and r the radial part J q . f / 2 that his polynomial
 * objective adds (the identity is checked numerically in test_madgwick_f32.c). So
 * q' = q (x) p with p = (1 - k r, (w - b) dt / 2 - k u), k = beta dt / |(r, u)|, and the bias
 * rate of his eq. (47) is w_e = 2 q* (x) s_hat = 2 u / |(r, u)|. Commits q and the bias when
 * the result is usable, else rejects the sample with the state untouched (reject_step).
 * (r, u) may carry any positive common factor (imu_step passes |acc| (r, u)).
 * r = u = 0 (gyro only, or an exact fit): |(r, u)| is taken of r^2 + |u|^2 + GRAD_SQ_EPS, so
 * k stays finite (<= 1e26) and the correction k (r, u) vanishes, without a branch.
 * GRAD_SQ_EPS = 1e-37 is negligible against any resolved gradient: |acc| (r, u) with
 * |acc|^2 >= 1e-30 and a residual of 1e-3 rad already gives 1e-36, and realistic units give
 * >= 1e-20 (k changes by < 1e-16 relative). */
static HOT_INLINE imuq_status_t step(imuq_madgwick_f32_t *self, float gx, float gy, float gz,
                                     float dt, float r, float ux, float uy, float uz,
                                     uint32_t flags)
{
    const float q0 = self->q[0];
    const float q1 = self->q[1];
    const float q2 = self->q[2];
    const float q3 = self->q[3];
    const float gg = FMA(uz, uz, FMA(uy, uy, FMA(ux, ux, FMA(r, r, GRAD_SQ_EPS))));
    const float rg = 1.0f / IMUQ_SQRTF(gg);
    const float bdt = self->beta * dt;
    const float k = bdt * rg;
    const float hdt = 0.5f * dt;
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
    float nn;
    float rn;
    if (f32_bits(self->zeta) != 0u) { /* zeta >= 0 (init): any set bit means bias tracking */
        const float kz = 2.0f * self->zeta * dt * rg;
        bx = FMA(kz, ux, bx);
        by = FMA(kz, uy, by);
        bz = FMA(kz, uz, bz);
    }
    p0 = FMA(-k, r, 1.0f);
    p1 = FMA(-k, ux, (gx - bx) * hdt);
    p2 = FMA(-k, uy, (gy - by) * hdt);
    p3 = FMA(-k, uz, (gz - bz) * hdt);
    n0 = FMA(-q3, p3, FMA(-q2, p2, FMA(-q1, p1, q0 * p0)));
    n1 = FMA(-q3, p2, FMA(q2, p3, FMA(q1, p0, q0 * p1)));
    n2 = FMA(q3, p1, FMA(q2, p0, FMA(-q1, p3, q0 * p2)));
    n3 = FMA(q3, p0, FMA(-q2, p1, FMA(q1, p2, q0 * p3)));
    nn = FMA(n3, n3, FMA(n2, n2, FMA(n1, n1, n0 * n0)));
    /* catches every NaN/Inf that reached the arithmetic, and overflow of huge finite input:
     * QNORM_SQ_MIN < nn < QNORM_SQ_MAX as one unsigned compare of the bits */
    if (!bits_between(f32_bits(nn), BITS_QNORM_SQ_MIN, BITS_QNORM_SQ_MAX)) {
        return reject_step(self, gx, gy, gz);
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

/* MARG correction with unit acc a and unit mag m (Madgwick's polynomial R(q)). Falls back to
 * the IMU correction (IMU_ONLY) when the field is (nearly) vertical. */
static HOT_INLINE imuq_status_t marg_step(imuq_madgwick_f32_t *self, float gx, float gy,
                                          float gz, float ax, float ay, float az, float mx,
                                          float my, float mz, float dt)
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
    float bx;
    float bz;
    float v0;
    float v1;
    float v2;
    float r;
    if (hxy < MAG_HORIZ_SQ_MIN) { /* field (nearly) vertical: no heading information */
        return imu_step(self, gx, gy, gz, ax, ay, az, 1.0f, dt,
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
    return step(self, gx, gy, gz, dt, r, FMA(-v2, my, FMA(v1, mz, FMA(-r22, ay, r21 * az))),
                FMA(-v0, mz, FMA(v2, mx, FMA(-r20, az, r22 * ax))),
                FMA(-v1, mx, FMA(v0, my, FMA(-r21, ax, r20 * ay))), IMUQ_MADGWICK_FLAG_INITIALISED);
}

/* The full path of both updates (IMU: use_mag false, and mag is a copy of acc), for every
 * sample that is not the usual one: not initialised, dt out of range, start-up, gyro-only,
 * IMU-only, non-finite or out-of-range input. The arguments are scalars: the hot paths then
 * keep them in registers instead of spilling the vectors for this call. Finiteness is tested
 * with x - x, which is 0 for finite x and NaN for +-Inf and NaN, summed over the inputs. */
static COLD imuq_status_t update_slow(imuq_madgwick_f32_t *self, float gx, float gy, float gz,
                                      float ax, float ay, float az, float mx, float my, float mz,
                                      float dt_s, bool use_mag)
{
    const bool g_finite = IMUQ_ISFINITE((gx - gx) + (gy - gy) + (gz - gz));
    const bool m_finite = IMUQ_ISFINITE((mx - mx) + (my - my) + (mz - mz));
    /* for a rejection after the norm tests: non-finite input, else overflow */
    const imuq_status_t bad =
        (g_finite && m_finite && IMUQ_ISFINITE((ax - ax) + (ay - ay) + (az - az) + (dt_s - dt_s)))
            ? IMUQ_ERR_RANGE
            : IMUQ_ERR_NOT_FINITE;
    float an;
    float mn;
    float ra;
    float rm;
    if (!is_ready(self)) {
        return IMUQ_ERR_NOT_INIT;
    }
    if (!(dt_s > 0.0f && dt_s <= self->dt_max_s)) {
        return reject(self, bad); /* a non-finite input anywhere takes precedence over RANGE */
    }
    an = FMA(az, az, FMA(ay, ay, ax * ax));
    if (!(an > NORM_SQ_MIN && an < NORM_SQ_MAX)) {
        if (!(an <= NORM_SQ_MIN && m_finite)) {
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
    if (!(mn < NORM_SQ_MAX)) { /* Inf, NaN or huge */
        return reject(self, bad);
    }
    if ((self->flags & IMUQ_MADGWICK_FLAG_INITIALISED) == 0u) {
        /* start-up sample (acc usable, finite): sets the orientation directly */
        const imuq_vec3_f32_t acc = {ax, ay, az};
        const imuq_vec3_f32_t mag = {mx, my, mz};
        if (!g_finite) {
            return reject(self, IMUQ_ERR_NOT_FINITE);
        }
        imuq_madgwick_first_sample_f32(self, acc, mag, use_mag);
        return IMUQ_OK;
    }
    if (!use_mag || !(mn > NORM_SQ_MIN)) {
        return imu_step(self, gx, gy, gz, ax, ay, az, IMUQ_SQRTF(an), dt_s,
                        use_mag ? IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_IMU_ONLY
                                : IMUQ_MADGWICK_FLAG_INITIALISED);
    }
    ra = 1.0f / IMUQ_SQRTF(an);
    rm = 1.0f / IMUQ_SQRTF(mn);
    return marg_step(self, gx, gy, gz, ax * ra, ay * ra, az * ra, mx * rm, my * rm, mz * rm,
                     dt_s);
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
            bits_between(f32_bits(mn), BITS_NORM_SQ_MIN, BITS_NORM_SQ_MAX)) {
            const float ra = 1.0f / IMUQ_SQRTF(an);
            const float rm = 1.0f / IMUQ_SQRTF(mn);
            return marg_step(self, gyr_rad_s.x, gyr_rad_s.y, gyr_rad_s.z, acc.x * ra,
                             acc.y * ra, acc.z * ra, mag.x * rm, mag.y * rm, mag.z * rm, dt_s);
        }
    }
#endif
    return update_slow(self, gyr_rad_s.x, gyr_rad_s.y, gyr_rad_s.z, acc.x, acc.y, acc.z, mag.x,
                       mag.y, mag.z, dt_s, true);
}

imuq_quat_f32_t imuq_madgwick_get_quat_f32(const imuq_madgwick_f32_t *self)
{
    if (self == NULL || !is_ready(self)) {
        return imuq_quat_identity_f32();
    }
    return imuq_quat_mul_f32(imuq_madgwick_frame_from_nwu(self->earth),
                             imuq_madgwick_nwu_quat(self));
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
