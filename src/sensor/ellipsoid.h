/* Internal: ellipsoid fit by linear least squares, shared by the online magnetometer
 * calibrator (magcal.c) and the accelerometer calibration (calib.c).
 *
 * Points are first centred and scaled by the caller, x = (u - c0) s0, so that the centre lies
 * well inside the ellipsoid and every coordinate is O(1) (float normal equations stay well
 * conditioned). The quadric x^T A x + 2 g^T x = 1 is then linear in
 * theta = (A00, A11, A22, A01, A02, A12, g0, g1, g2) with the regressor
 * phi = (x^2, y^2, z^2, 2xy, 2xz, 2yz, 2x, 2y, 2z) and target 1, so one 9x9 normal matrix
 * serves all three models: 10 parameters (all of theta), 7 (A diagonal: rows 0-2, 6-8) and
 * 4 (a sphere, A = a I: phi4 = (x^2 + y^2 + z^2, 2x, 2y, 2z) = T phi, N4 = T N9 T^T).
 * Every entry of N = sum phi phi^T and of sum phi is a moment sum x^a y^b z^c of degree 1 to
 * 4, so the points are accumulated as the 34 distinct moments (31 products and 34 adds per
 * point instead of 54 multiply-adds) and N is assembled at solve time. */
#ifndef IMUQ_SENSOR_ELLIPSOID_H
#define IMUQ_SENSOR_ELLIPSOID_H

#include <stdint.h>

#include "imuq/calib.h"
#include "imuq/status.h"
#include "imuq/vec3_f32.h"

#define ELL_N 9u
#define ELL_MOM 34u /* moments of degree 1 (3), 2 (6), 3 (10), 4 (15) */

void ell_mom_reset(float mom[ELL_MOM]);
/* Adds one centred, scaled point to the moment sums. */
void ell_mom_add(float mom[ELL_MOM], imuq_vec3_f32_t p);
/* Ratio smallest / largest variance of the n accumulated points (0 for coplanar points). */
float ell_spread(const float mom[ELL_MOM], uint32_t n);
/* Fits the model with nparam = 4, 7 or 10 parameters and writes it in the coordinates of u
 * (centre c0, scale s0 undone). radius > 0 fixes |m| = radius (accelerometer); radius = 0
 * chooses det(W^-1) = 1, so that |m| = field (magnetometer). *cond receives the condition
 * number of W^-1 (largest / smallest axis scale). IMUQ_OK, or IMUQ_ERR_DEGENERATE when the
 * normal equations are singular or the quadric is no ellipsoid (*out untouched). */
imuq_status_t ell_solve(const float mom[ELL_MOM], uint32_t n_pts, unsigned nparam, imuq_vec3_f32_t c0,
                        float s0, float radius, imuq_mag_model_f32_t *out, float *cond);
/* Eigen-decomposition of a symmetric 3x3 matrix a (row-major): eigenvalues lam, eigenvectors
 * as the columns of v (row-major). Cyclic Jacobi, at most 8 sweeps. */
void ell_eig3(const float a[9], float lam[3], float v[9]);

#endif /* IMUQ_SENSOR_ELLIPSOID_H */
