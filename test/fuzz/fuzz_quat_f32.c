/* libFuzzer target: float32 vector and quaternion functions (vec3_f32.h, quat_f32.h) on
 * arbitrary inputs (NaN, +-Inf, zero, denormal, huge, non-unit), checking each documented
 * result. The input is a sequence of (operation byte, operands).
 *
 * Properties, from the headers' contracts:
 * - a function that returns a status writes a finite output, whatever the input;
 * - a fallback is the documented one (identity or zero) whenever an error is returned;
 * - normalise-type outputs are unit (| |q| - 1 | <= 1e-5) when the status is IMUQ_OK;
 * - functions without a status never give NaN from finite inputs of moderate size (each
 *   component at most 1e15, so that no intermediate overflows; huge inputs are still run to
 *   check for crashes and UB, but their results are not judged);
 * - angle_between is always in [0, pi]; canonical gives w >= 0.
 *
 * fuzz-needs: imuq_vec3_normalize_f32 imuq_vec3_norm_f32 imuq_quat_normalize_f32
 * fuzz-needs: imuq_quat_mul_f32 imuq_quat_integrate_f32 imuq_quat_from_two_vectors_f32
 * fuzz-needs: imuq_quat_log_f32 imuq_quat_exp_f32 imuq_quat_to_rotvec_f32
 * fuzz-args: -max_len=2048 */
#include "fuzz_util.h"

#include "imuq/quat_f32.h"
#include "imuq/status.h"
#include "imuq/vec3_f32.h"

#define UNIT_TOL 1e-5f
#define MODERATE 1e15f

static imuq_vec3_f32_t rd_vec(fz_cursor_t *c)
{
    imuq_vec3_f32_t v;
    v.x = fz_float(c);
    v.y = fz_float(c);
    v.z = fz_float(c);
    return v;
}

static imuq_quat_f32_t rd_quat(fz_cursor_t *c)
{
    imuq_quat_f32_t q;
    q.w = fz_float(c);
    q.x = fz_float(c);
    q.y = fz_float(c);
    q.z = fz_float(c);
    return q;
}

static int v_finite(imuq_vec3_f32_t v) { return fz_finite(v.x) && fz_finite(v.y) && fz_finite(v.z); }
static int q_finite(imuq_quat_f32_t q)
{
    return fz_finite(q.w) && fz_finite(q.x) && fz_finite(q.y) && fz_finite(q.z);
}
static int v_moderate(imuq_vec3_f32_t v)
{
    return fz_small(v.x, MODERATE) && fz_small(v.y, MODERATE) && fz_small(v.z, MODERATE);
}
static int q_moderate(imuq_quat_f32_t q)
{
    return fz_small(q.w, MODERATE) && fz_small(q.x, MODERATE) && fz_small(q.y, MODERATE) &&
           fz_small(q.z, MODERATE);
}
static int v_nan(imuq_vec3_f32_t v) { return isnan(v.x) || isnan(v.y) || isnan(v.z); }
static int q_nan(imuq_quat_f32_t q) { return isnan(q.w) || isnan(q.x) || isnan(q.y) || isnan(q.z); }

static double q_norm_d(imuq_quat_f32_t q)
{
    return sqrt((double)q.w * (double)q.w + (double)q.x * (double)q.x +
                (double)q.y * (double)q.y + (double)q.z * (double)q.z);
}
static double v_norm_d(imuq_vec3_f32_t v)
{
    return sqrt((double)v.x * (double)v.x + (double)v.y * (double)v.y + (double)v.z * (double)v.z);
}
static int q_unit(imuq_quat_f32_t q) { return q_finite(q) && fabs(q_norm_d(q) - 1.0) <= (double)UNIT_TOL; }
static int q_is_identity(imuq_quat_f32_t q)
{
    return fabs((double)q.w - 1.0) <= 0.0 && fabs((double)q.x) <= 0.0 && fabs((double)q.y) <= 0.0 &&
           fabs((double)q.z) <= 0.0;
}
static int is_status(imuq_status_t s) { return s >= IMUQ_ERR_SEQUENCE && s <= IMUQ_INFO_SATURATED; }

#define QF "(%a %a %a %a)"
#define QA(q) (double)(q).w, (double)(q).x, (double)(q).y, (double)(q).z
#define VF "(%a %a %a)"
#define VA(v) (double)(v).x, (double)(v).y, (double)(v).z

/* A unit quaternion made from the input (normalised by the library; identity on error). */
static imuq_quat_f32_t rd_unit(fz_cursor_t *c)
{
    imuq_quat_f32_t q = rd_quat(c);
    imuq_quat_f32_t u;
    imuq_status_t s = imuq_quat_normalize_f32(q, &u);
    FZ_CHECK(q_unit(u), "normalize " QF " -> " QF " status %d", QA(q), QA(u), (int)s);
    return u;
}

static void op_vec3(fz_cursor_t *c)
{
    imuq_vec3_f32_t a = rd_vec(c);
    imuq_vec3_f32_t b = rd_vec(c);
    float s = fz_float(c);
    imuq_vec3_f32_t out;
    imuq_status_t st;
    float n;
    int fin = v_finite(a);

    FZ_CHECK((imuq_vec3_is_finite_f32(a) ? 1 : 0) == fin, "is_finite " VF, VA(a));
    n = imuq_vec3_norm_f32(a);
    if (fin && v_norm_d(a) <= (double)FLT_MAX) {
        /* No spurious overflow or underflow: within 1e-6 of the exact norm. */
        double nd = v_norm_d(a);
        FZ_CHECK(fz_finite(n) && fabs((double)n - nd) <= 1e-6 * nd + 1e-45,
                 "norm " VF " = %a, exact %a", VA(a), (double)n, nd);
    }
    st = imuq_vec3_normalize_f32(a, &out);
    FZ_CHECK(is_status(st) && st <= IMUQ_OK, "vec3_normalize status %d", (int)st);
    FZ_CHECK(v_finite(out), "vec3_normalize " VF " -> " VF, VA(a), VA(out));
    if (st == IMUQ_OK) {
        FZ_CHECK(fabs(v_norm_d(out) - 1.0) <= (double)UNIT_TOL, "vec3_normalize " VF " -> " VF,
                 VA(a), VA(out));
    } else {
        FZ_CHECK(v_norm_d(out) <= 0.0, "vec3_normalize fallback " VF " -> " VF " st %d", VA(a),
                 VA(out), (int)st);
        FZ_CHECK(fin || st == IMUQ_ERR_NOT_FINITE, "vec3_normalize " VF " st %d", VA(a), (int)st);
    }
    FZ_CHECK(imuq_vec3_normalize_f32(a, NULL) == IMUQ_ERR_NULL, "vec3_normalize NULL");
    if (v_moderate(a) && v_moderate(b) && fz_small(s, MODERATE)) {
        FZ_CHECK(!v_nan(imuq_vec3_add_f32(a, b)), "add");
        FZ_CHECK(!v_nan(imuq_vec3_sub_f32(a, b)), "sub");
        FZ_CHECK(!v_nan(imuq_vec3_scale_f32(a, s)), "scale");
        FZ_CHECK(!v_nan(imuq_vec3_cross_f32(a, b)), "cross");
        FZ_CHECK(!isnan(imuq_vec3_dot_f32(a, b)), "dot");
        FZ_CHECK(!isnan(imuq_vec3_norm_sq_f32(a)), "norm_sq");
    } else {
        (void)imuq_vec3_add_f32(a, b);
        (void)imuq_vec3_sub_f32(a, b);
        (void)imuq_vec3_scale_f32(a, s);
        (void)imuq_vec3_cross_f32(a, b);
        (void)imuq_vec3_dot_f32(a, b);
        (void)imuq_vec3_norm_sq_f32(a);
    }
}

static void op_quat_basic(fz_cursor_t *c)
{
    imuq_quat_f32_t a = rd_quat(c);
    imuq_quat_f32_t b = rd_quat(c);
    float s = fz_float(c);
    imuq_quat_f32_t out;
    imuq_status_t st;
    int fin = q_finite(a);

    FZ_CHECK((imuq_quat_is_finite_f32(a) ? 1 : 0) == fin, "is_finite " QF, QA(a));
    st = imuq_quat_normalize_f32(a, &out);
    FZ_CHECK(is_status(st) && st <= IMUQ_OK, "normalize status %d", (int)st);
    if (st == IMUQ_OK) {
        FZ_CHECK(q_unit(out), "normalize " QF " -> " QF, QA(a), QA(out));
    } else {
        FZ_CHECK(q_is_identity(out), "normalize fallback " QF " -> " QF " st %d", QA(a), QA(out),
                 (int)st);
        FZ_CHECK(fin ? st == IMUQ_ERR_DEGENERATE : st == IMUQ_ERR_NOT_FINITE,
                 "normalize " QF " st %d", QA(a), (int)st);
    }
    st = imuq_quat_inverse_f32(a, &out);
    FZ_CHECK(is_status(st) && st <= IMUQ_OK, "inverse status %d", (int)st);
    FZ_CHECK(q_finite(out), "inverse " QF " -> " QF " st %d", QA(a), QA(out), (int)st);
    if (st != IMUQ_OK) {
        FZ_CHECK(q_is_identity(out), "inverse fallback " QF " -> " QF, QA(a), QA(out));
    }
    {
        float ang = imuq_quat_angle_between_f32(a, b);
        FZ_CHECK(fz_finite(ang) && ang >= 0.0f && ang <= 3.1415927f, "angle_between " QF " " QF
                 " = %a", QA(a), QA(b), (double)ang);
    }
    if (fin) {
        imuq_quat_f32_t k = imuq_quat_canonical_f32(a);
        FZ_CHECK(q_finite(k) && !(k.w < 0.0f), "canonical " QF " -> " QF, QA(a), QA(k));
    } else {
        (void)imuq_quat_canonical_f32(a);
    }
    if (q_moderate(a) && q_moderate(b) && fz_small(s, MODERATE)) {
        FZ_CHECK(!q_nan(imuq_quat_add_f32(a, b)), "add");
        FZ_CHECK(!q_nan(imuq_quat_scale_f32(a, s)), "scale");
        FZ_CHECK(!q_nan(imuq_quat_mul_f32(a, b)), "mul " QF " " QF, QA(a), QA(b));
        FZ_CHECK(!q_nan(imuq_quat_conj_f32(a)), "conj");
        FZ_CHECK(!isnan(imuq_quat_dot_f32(a, b)), "dot");
        FZ_CHECK(fz_finite(imuq_quat_norm_f32(a)), "norm");
        FZ_CHECK(!isnan(imuq_quat_norm_sq_f32(a)), "norm_sq");
    } else {
        (void)imuq_quat_add_f32(a, b);
        (void)imuq_quat_scale_f32(a, s);
        (void)imuq_quat_mul_f32(a, b);
        (void)imuq_quat_conj_f32(a);
        (void)imuq_quat_dot_f32(a, b);
        (void)imuq_quat_norm_f32(a);
        (void)imuq_quat_norm_sq_f32(a);
    }
}

static void op_rotate(fz_cursor_t *c)
{
    imuq_quat_f32_t q = rd_unit(c);
    imuq_vec3_f32_t v = rd_vec(c);
    imuq_vec3_f32_t r = imuq_quat_rotate_f32(q, v);
    imuq_vec3_f32_t ri = imuq_quat_rotate_inv_f32(q, v);
    imuq_vec3_f32_t rv;
    if (v_moderate(v)) {
        double nv = v_norm_d(v);
        FZ_CHECK(v_finite(r) && fabs(v_norm_d(r) - nv) <= 1e-5 * nv + 1e-30,
                 "rotate " QF " " VF " -> " VF, QA(q), VA(v), VA(r));
        FZ_CHECK(v_finite(ri) && fabs(v_norm_d(ri) - nv) <= 1e-5 * nv + 1e-30,
                 "rotate_inv " QF " " VF " -> " VF, QA(q), VA(v), VA(ri));
    }
    rv = imuq_quat_to_rotvec_f32(q);
    FZ_CHECK(v_finite(rv) && v_norm_d(rv) <= 3.1416, "to_rotvec " QF " -> " VF, QA(q), VA(rv));
    {
        imuq_quat_f32_t back = imuq_quat_from_rotvec_f32(rv);
        float ang = imuq_quat_angle_between_f32(q, back);
        FZ_CHECK(q_unit(back) && ang <= 1e-3f, "rotvec round trip " QF " -> " VF " -> " QF,
                 QA(q), VA(rv), QA(back));
    }
}

static void op_exp_log(fz_cursor_t *c)
{
    imuq_quat_f32_t q = rd_quat(c);
    imuq_vec3_f32_t rv = rd_vec(c);
    imuq_quat_f32_t out;
    imuq_quat_f32_t e = imuq_quat_exp_f32(q);
    imuq_status_t st;
    if (!q_finite(q)) {
        FZ_CHECK(q_is_identity(e), "exp of non-finite " QF " -> " QF, QA(q), QA(e));
    } else if (fabsf(q.w) <= 80.0f && fz_small(q.x, 1e18f) && fz_small(q.y, 1e18f) &&
               fz_small(q.z, 1e18f)) {
        FZ_CHECK(q_finite(e), "exp " QF " -> " QF, QA(q), QA(e));
    }
    st = imuq_quat_log_f32(q, &out);
    FZ_CHECK(is_status(st) && st <= IMUQ_OK, "log status %d", (int)st);
    FZ_CHECK(q_finite(out), "log " QF " -> " QF " st %d", QA(q), QA(out), (int)st);
    if (st == IMUQ_OK) {
        double vn = sqrt((double)out.x * (double)out.x + (double)out.y * (double)out.y +
                         (double)out.z * (double)out.z);
        FZ_CHECK(vn <= 3.1416, "log angle " QF " -> " QF, QA(q), QA(out));
    }
    out = imuq_quat_from_rotvec_f32(rv);
    if (v_finite(rv)) {
        FZ_CHECK(q_finite(out), "from_rotvec " VF " -> " QF, VA(rv), QA(out));
        if (v_moderate(rv)) {
            FZ_CHECK(q_unit(out), "from_rotvec " VF " -> " QF, VA(rv), QA(out));
        }
    } else {
        FZ_CHECK(q_is_identity(out), "from_rotvec non-finite " VF " -> " QF, VA(rv), QA(out));
    }
}

static void op_integrate(fz_cursor_t *c)
{
    imuq_quat_f32_t q = rd_quat(c);
    imuq_vec3_f32_t w = rd_vec(c);
    float dt = fz_float(c);
    imuq_quat_f32_t out;
    imuq_status_t st = imuq_quat_integrate_f32(q, w, dt, &out);
    FZ_CHECK(is_status(st) && st <= IMUQ_OK, "integrate status %d", (int)st);
    FZ_CHECK(q_finite(out), "integrate " QF " " VF " %a -> " QF " st %d", QA(q), VA(w),
             (double)dt, QA(out), (int)st);
    FZ_CHECK(q_unit(out), "integrate " QF " " VF " %a -> " QF " st %d (not unit)", QA(q), VA(w),
             (double)dt, QA(out), (int)st);
    /* NaN/Inf anywhere gives IMUQ_ERR_NOT_FINITE; with a zero q as well, the header does not
     * say which error wins, so IMUQ_ERR_DEGENERATE is accepted then. */
    if (!q_finite(q) || !v_finite(w) || !fz_finite(dt)) {
        FZ_CHECK(st == IMUQ_ERR_NOT_FINITE || (q_finite(q) && q_norm_d(q) <= 0.0 &&
                                               st == IMUQ_ERR_DEGENERATE), "integrate non-finite " QF " " VF " %a st %d", QA(q),
                 VA(w), (double)dt, (int)st);
    }
}

static void op_two_vectors(fz_cursor_t *c)
{
    imuq_vec3_f32_t a = rd_vec(c);
    imuq_vec3_f32_t b = rd_vec(c);
    imuq_quat_f32_t out;
    imuq_status_t st = imuq_quat_from_two_vectors_f32(a, b, &out);
    FZ_CHECK(is_status(st) && st <= IMUQ_OK, "from_two_vectors status %d", (int)st);
    if (st == IMUQ_OK) {
        FZ_CHECK(q_unit(out), "from_two_vectors " VF " " VF " -> " QF, VA(a), VA(b), QA(out));
        if (v_moderate(a) && v_moderate(b)) {
            /* The rotated direction of a must be the direction of b. */
            imuq_vec3_f32_t ua;
            imuq_vec3_f32_t ub;
            if (imuq_vec3_normalize_f32(a, &ua) == IMUQ_OK &&
                imuq_vec3_normalize_f32(b, &ub) == IMUQ_OK) {
                imuq_vec3_f32_t r = imuq_quat_rotate_f32(out, ua);
                double d = sqrt(((double)r.x - (double)ub.x) * ((double)r.x - (double)ub.x) +
                                ((double)r.y - (double)ub.y) * ((double)r.y - (double)ub.y) +
                                ((double)r.z - (double)ub.z) * ((double)r.z - (double)ub.z));
                FZ_CHECK(d <= 1e-3, "from_two_vectors " VF " " VF " -> " QF " maps a to " VF,
                         VA(a), VA(b), QA(out), VA(r));
            }
        }
    } else {
        FZ_CHECK(q_is_identity(out), "from_two_vectors fallback " VF " " VF " -> " QF " st %d",
                 VA(a), VA(b), QA(out), (int)st);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_cursor_t c = fz_init(data, size);
    while (fz_more(&c)) {
        switch (fz_u8(&c) % 6U) {
        case 0: op_vec3(&c); break;
        case 1: op_quat_basic(&c); break;
        case 2: op_rotate(&c); break;
        case 3: op_exp_log(&c); break;
        case 4: op_integrate(&c); break;
        default: op_two_vectors(&c); break;
        }
    }
    return 0;
}
