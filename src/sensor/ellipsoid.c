/* Ellipsoid fit by linear least squares (see ellipsoid.h). */
#include "ellipsoid.h"

#include <stddef.h>

#include "../math/imuq_math.h"

/* Relative pivot below which the normal matrix counts as singular: float has 24 bits, and a
 * matrix this close to singular gives parameters dominated by rounding and noise. */
#define ELL_PIVOT_MIN 1e-7f

/* Moment index of x^a y^b z^c (1 <= a + b + c <= 4). */
static const int8_t k_mom[5][5][5] = {
    [1][0][0] = 0, [0][1][0] = 1, [0][0][1] = 2,
    [2][0][0] = 3, [0][2][0] = 4, [0][0][2] = 5, [1][1][0] = 6, [1][0][1] = 7, [0][1][1] = 8,
    [3][0][0] = 9, [0][3][0] = 10, [0][0][3] = 11, [2][1][0] = 12, [2][0][1] = 13,
    [1][2][0] = 14, [0][2][1] = 15, [1][0][2] = 16, [0][1][2] = 17, [1][1][1] = 18,
    [4][0][0] = 19, [0][4][0] = 20, [0][0][4] = 21, [3][1][0] = 22, [3][0][1] = 23,
    [1][3][0] = 24, [0][3][1] = 25, [1][0][3] = 26, [0][1][3] = 27, [2][2][0] = 28,
    [2][0][2] = 29, [0][2][2] = 30, [2][1][1] = 31, [1][2][1] = 32, [1][1][2] = 33,
};

/* phi_i = coef x^a y^b z^c as { coef, a, b, c } */
static const uint8_t k_phi[ELL_N][4] = {
    { 1u, 2u, 0u, 0u }, { 1u, 0u, 2u, 0u }, { 1u, 0u, 0u, 2u }, { 2u, 1u, 1u, 0u }, { 2u, 1u, 0u, 1u },
    { 2u, 0u, 1u, 1u }, { 2u, 1u, 0u, 0u }, { 2u, 0u, 1u, 0u }, { 2u, 0u, 0u, 1u },
};

void ell_mom_reset(float mom[ELL_MOM])
{
    unsigned i;
    for (i = 0u; i < ELL_MOM; i++) {
        mom[i] = 0.0f;
    }
}

void ell_mom_add(float mom[ELL_MOM], imuq_vec3_f32_t p)
{
    const float x = p.x;
    const float y = p.y;
    const float z = p.z;
    const float xx = x * x;
    const float yy = y * y;
    const float zz = z * z;
    const float xy = x * y;
    const float xz = x * z;
    const float yz = y * z;
    mom[0] += x;
    mom[1] += y;
    mom[2] += z;
    mom[3] += xx;
    mom[4] += yy;
    mom[5] += zz;
    mom[6] += xy;
    mom[7] += xz;
    mom[8] += yz;
    mom[9] += xx * x;
    mom[10] += yy * y;
    mom[11] += zz * z;
    mom[12] += xx * y;
    mom[13] += xx * z;
    mom[14] += yy * x;
    mom[15] += yy * z;
    mom[16] += zz * x;
    mom[17] += zz * y;
    mom[18] += xy * z;
    mom[19] += xx * xx;
    mom[20] += yy * yy;
    mom[21] += zz * zz;
    mom[22] += xx * xy;
    mom[23] += xx * xz;
    mom[24] += yy * xy;
    mom[25] += yy * yz;
    mom[26] += zz * xz;
    mom[27] += zz * yz;
    mom[28] += xx * yy;
    mom[29] += xx * zz;
    mom[30] += yy * zz;
    mom[31] += xx * yz;
    mom[32] += yy * xz;
    mom[33] += zz * xy;
}

/* sum phi_i phi_j and sum phi_i, read from the moments */
static float ata(const float *mom, unsigned i, unsigned j)
{
    const uint8_t *a = k_phi[i];
    const uint8_t *b = k_phi[j];
    const unsigned k = (unsigned)(uint8_t)k_mom[a[1] + b[1]][a[2] + b[2]][a[3] + b[3]];
    return (float)(a[0] * b[0]) * mom[k];
}

static float atb(const float *mom, unsigned i)
{
    const uint8_t *a = k_phi[i];
    return (float)a[0] * mom[k_mom[a[1]][a[2]][a[3]]];
}

// NOLINTNEXTLINE(readability-function-cognitive-complexity): Jacobi rotations of a 3x3 symmetric matrix, a textbook kernel
void ell_eig3(const float a_in[9], float lam[3], float v[9])
{
    float a[9];
    unsigned i;
    unsigned sweep;
    static const unsigned pp[3] = { 0u, 0u, 1u };
    static const unsigned qq[3] = { 1u, 2u, 2u };
    for (i = 0u; i < 9u; i++) {
        a[i] = a_in[i];
        v[i] = (i % 4u == 0u) ? 1.0f : 0.0f;
    }
    for (sweep = 0u; sweep < 8u; sweep++) {
        unsigned r;
        float off = a[1] * a[1] + a[2] * a[2] + a[5] * a[5];
        float diag = a[0] * a[0] + a[4] * a[4] + a[8] * a[8];
        if (!(off > 1e-14f * diag)) {
            break;
        }
        for (r = 0u; r < 3u; r++) {
            unsigned p = pp[r];
            unsigned q = qq[r];
            unsigned k;
            float apq = a[3u * p + q];
            float theta;
            float t;
            float c;
            float s;
            if (!(IMUQ_FABSF(apq) > 1e-20f * (IMUQ_FABSF(a[(size_t)4u * p]) + IMUQ_FABSF(a[(size_t)4u * q])))) {
                continue;
            }
            theta = (a[(size_t)4u * q] - a[(size_t)4u * p]) / (2.0f * apq);
            if (IMUQ_FABSF(theta) > 1e18f) {
                t = 0.5f / theta;
            } else {
                t = 1.0f / (IMUQ_FABSF(theta) + IMUQ_SQRTF(theta * theta + 1.0f));
                if (theta < 0.0f) {
                    t = -t;
                }
            }
            c = 1.0f / IMUQ_SQRTF(t * t + 1.0f);
            s = t * c;
            /* A' = J^T A J with J the rotation in the (p, q) plane */
            for (k = 0u; k < 3u; k++) {
                float akp = a[3u * k + p];
                float akq = a[3u * k + q];
                a[3u * k + p] = c * akp - s * akq;
                a[3u * k + q] = s * akp + c * akq;
            }
            for (k = 0u; k < 3u; k++) {
                float apk = a[3u * p + k];
                float aqk = a[3u * q + k];
                a[3u * p + k] = c * apk - s * aqk;
                a[3u * q + k] = s * apk + c * aqk;
            }
            for (k = 0u; k < 3u; k++) {
                float vkp = v[3u * k + p];
                float vkq = v[3u * k + q];
                v[3u * k + p] = c * vkp - s * vkq;
                v[3u * k + q] = s * vkp + c * vkq;
            }
        }
    }
    lam[0] = a[0];
    lam[1] = a[4];
    lam[2] = a[8];
}

float ell_spread(const float mom[ELL_MOM], uint32_t n)
{
    float cov[9];
    float lam[3];
    float vec[9];
    float inv_n;
    float m[3];
    float lo;
    float hi;
    unsigned i;
    unsigned j;
    if (n < 2u) {
        return 0.0f;
    }
    inv_n = 1.0f / (float)n;
    for (i = 0u; i < 3u; i++) {
        m[i] = mom[i] * inv_n;
    }
    cov[0] = mom[3] * inv_n;
    cov[4] = mom[4] * inv_n;
    cov[8] = mom[5] * inv_n;
    cov[1] = mom[6] * inv_n;
    cov[2] = mom[7] * inv_n;
    cov[5] = mom[8] * inv_n;
    cov[3] = cov[1];
    cov[6] = cov[2];
    cov[7] = cov[5];
    for (i = 0u; i < 3u; i++) {
        for (j = 0u; j < 3u; j++) {
            cov[3u * i + j] -= m[i] * m[j];
        }
    }
    ell_eig3(cov, lam, vec);
    lo = lam[0];
    hi = lam[0];
    for (i = 1u; i < 3u; i++) {
        lo = (lam[i] < lo) ? lam[i] : lo;
        hi = (lam[i] > hi) ? lam[i] : hi;
    }
    if (!(hi > 0.0f) || !(lo > 0.0f)) {
        return 0.0f;
    }
    return lo / hi;
}

/* Cholesky solve of the n x n system N t = b (N full row-major, n <= 9); 0, or -1 when a
 * pivot is not positive relative to the largest diagonal entry. */
static int chol_solve(float *nm, float *b, unsigned n)
{
    unsigned i;
    unsigned j;
    unsigned k;
    float dmax = 0.0f;
    for (i = 0u; i < n; i++) {
        dmax = (nm[i * n + i] > dmax) ? nm[i * n + i] : dmax;
    }
    if (!(dmax > 0.0f)) {
        return -1;
    }
    for (j = 0u; j < n; j++) {
        float d = nm[j * n + j];
        for (k = 0u; k < j; k++) {
            d -= nm[j * n + k] * nm[j * n + k];
        }
        if (!(d > ELL_PIVOT_MIN * dmax)) {
            return -1;
        }
        d = IMUQ_SQRTF(d);
        nm[j * n + j] = d;
        for (i = j + 1u; i < n; i++) {
            float s = nm[i * n + j];
            for (k = 0u; k < j; k++) {
                s -= nm[i * n + k] * nm[j * n + k];
            }
            nm[i * n + j] = s / d;
        }
    }
    for (i = 0u; i < n; i++) { /* L y = b */
        float s = b[i];
        for (k = 0u; k < i; k++) {
            s -= nm[i * n + k] * b[k];
        }
        b[i] = s / nm[i * n + i];
    }
    for (i = n; i-- > 0u;) { /* L^T t = y */
        float s = b[i];
        for (k = i + 1u; k < n; k++) {
            s -= nm[k * n + i] * b[k];
        }
        b[i] = s / nm[i * n + i];
    }
    return 0;
}

/* Cube root of p > 0 by Newton's method from a power-of-two start (no libm). */
static float cbrt_pos(float p)
{
    float y = 1.0f;
    unsigned i;
    while (y * y * y > 8.0f * p) {
        y *= 0.5f;
    }
    while (y * y * y < 0.125f * p) {
        y *= 2.0f;
    }
    for (i = 0u; i < 8u; i++) {
        y = (2.0f * y + p / (y * y)) * (1.0f / 3.0f);
    }
    return y;
}

// NOLINTNEXTLINE(readability-function-cognitive-complexity): the 4/7/10-parameter ellipsoid solve as one numerical kernel (docs/calibration.md)
imuq_status_t ell_solve(const float mom[ELL_MOM], uint32_t n_pts, unsigned nparam, imuq_vec3_f32_t c0,
                        float s0, float radius, imuq_mag_model_f32_t *out, float *cond)
{
    static const unsigned sel7[6] = { 0u, 1u, 2u, 6u, 7u, 8u };
    float nm[ELL_N * ELL_N];
    float b[ELL_N];
    float theta[ELL_N] = { 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f };
    float amat[9];
    float lam[3];
    float ev[9];
    float ainv_g[3];
    float gv[3];
    float k;
    float sq[3];
    float lo;
    float hi;
    float bscale;
    unsigned n;
    unsigned i;
    unsigned j;
    unsigned r;
    if (nparam == 10u) {
        n = 9u;
        for (i = 0u; i < n; i++) {
            b[i] = atb(mom, i);
            for (j = 0u; j < n; j++) {
                nm[i * n + j] = ata(mom, i, j);
            }
        }
    } else if (nparam == 7u) {
        n = 6u;
        for (i = 0u; i < n; i++) {
            b[i] = atb(mom, sel7[i]);
            for (j = 0u; j < n; j++) {
                nm[i * n + j] = ata(mom, sel7[i], sel7[j]);
            }
        }
    } else if (nparam == 4u) {
        /* phi4 = (phi0 + phi1 + phi2, phi6, phi7, phi8) */
        float t[4][ELL_N];
        n = 4u;
        for (i = 0u; i < 4u; i++) {
            for (j = 0u; j < ELL_N; j++) {
                t[i][j] = 0.0f;
            }
        }
        t[0][0] = 1.0f;
        t[0][1] = 1.0f;
        t[0][2] = 1.0f;
        t[1][6] = 1.0f;
        t[2][7] = 1.0f;
        t[3][8] = 1.0f;
        for (i = 0u; i < 4u; i++) {
            float s = 0.0f;
            for (j = 0u; j < ELL_N; j++) {
                s += t[i][j] * atb(mom, j);
            }
            b[i] = s;
            for (j = 0u; j < 4u; j++) {
                unsigned p;
                unsigned q;
                float sum = 0.0f;
                for (p = 0u; p < ELL_N; p++) {
                    if (t[i][p] > 0.5f) {
                        for (q = 0u; q < ELL_N; q++) {
                            if (t[j][q] > 0.5f) {
                                sum += ata(mom, p, q);
                            }
                        }
                    }
                }
                nm[i * n + j] = sum;
            }
        }
    } else {
        return IMUQ_ERR_RANGE;
    }
    if (n_pts < n || chol_solve(nm, b, n) != 0) {
        return IMUQ_ERR_DEGENERATE;
    }
    if (nparam == 10u) {
        for (i = 0u; i < 9u; i++) {
            theta[i] = b[i];
        }
    } else if (nparam == 7u) {
        for (i = 0u; i < 6u; i++) {
            theta[sel7[i]] = b[i];
        }
    } else {
        theta[0] = b[0];
        theta[1] = b[0];
        theta[2] = b[0];
        theta[6] = b[1];
        theta[7] = b[2];
        theta[8] = b[3];
    }
    amat[0] = theta[0];
    amat[4] = theta[1];
    amat[8] = theta[2];
    amat[1] = theta[3];
    amat[3] = theta[3];
    amat[2] = theta[4];
    amat[6] = theta[4];
    amat[5] = theta[5];
    amat[7] = theta[5];
    gv[0] = theta[6];
    gv[1] = theta[7];
    gv[2] = theta[8];
    for (i = 0u; i < 9u; i++) {
        if (!IMUQ_ISFINITE(amat[i])) {
            return IMUQ_ERR_DEGENERATE;
        }
    }
    ell_eig3(amat, lam, ev);
    lo = lam[0];
    hi = lam[0];
    for (i = 1u; i < 3u; i++) {
        lo = (lam[i] < lo) ? lam[i] : lo;
        hi = (lam[i] > hi) ? lam[i] : hi;
    }
    if (!(lo > 1e-6f * hi) || !(hi > 0.0f)) {
        return IMUQ_ERR_DEGENERATE; /* not an ellipsoid (a hyperboloid or a degenerate one) */
    }
    /* A^-1 g = E diag(1/lam) E^T g */
    {
        float eg[3];
        for (r = 0u; r < 3u; r++) {
            eg[r] = (ev[r] * gv[0] + ev[3u + r] * gv[1] + ev[6u + r] * gv[2]) / lam[r];
        }
        for (i = 0u; i < 3u; i++) {
            ainv_g[i] = ev[(size_t)3u * i] * eg[0] + ev[(size_t)3u * i + 1u] * eg[1] + ev[(size_t)3u * i + 2u] * eg[2];
        }
    }
    k = 1.0f + gv[0] * ainv_g[0] + gv[1] * ainv_g[1] + gv[2] * ainv_g[2];
    if (!(k > 0.0f)) {
        return IMUQ_ERR_DEGENERATE;
    }
    /* (u - V)^T Q (u - V) = 1 with Q = s0^2 A / k; sqrt(Q) = E diag(sqrt(lam/k) s0) E^T */
    for (r = 0u; r < 3u; r++) {
        sq[r] = IMUQ_SQRTF(lam[r] / k);
    }
    if (radius > 0.0f) {
        bscale = radius * s0; /* W^-1 = radius sqrt(Q) */
    } else {
        bscale = 1.0f / cbrt_pos(sq[0] * sq[1] * sq[2]); /* det(W^-1) = 1 */
    }
    for (i = 0u; i < 3u; i++) {
        for (j = 0u; j < 3u; j++) {
            float s = 0.0f;
            for (r = 0u; r < 3u; r++) {
                s += ev[3u * i + r] * sq[r] * ev[3u * j + r];
            }
            out->soft_inv[3u * i + j] = bscale * s;
        }
    }
    /* symmetric by construction; make it exactly so */
    out->soft_inv[3] = out->soft_inv[1] = 0.5f * (out->soft_inv[1] + out->soft_inv[3]);
    out->soft_inv[6] = out->soft_inv[2] = 0.5f * (out->soft_inv[2] + out->soft_inv[6]);
    out->soft_inv[7] = out->soft_inv[5] = 0.5f * (out->soft_inv[5] + out->soft_inv[7]);
    out->hard_iron.x = c0.x - ainv_g[0] / s0;
    out->hard_iron.y = c0.y - ainv_g[1] / s0;
    out->hard_iron.z = c0.z - ainv_g[2] / s0;
    out->field = (radius > 0.0f) ? radius : bscale / s0;
    {
        float slo = sq[0];
        float shi = sq[0];
        for (r = 1u; r < 3u; r++) {
            slo = (sq[r] < slo) ? sq[r] : slo;
            shi = (sq[r] > shi) ? sq[r] : shi;
        }
        *cond = shi / slo;
    }
    return IMUQ_OK;
}
