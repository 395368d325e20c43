/* The magnetometer distortion of the issue-16 experiments (imuq-replay --mag-distort,
 * imuq-sim --mag-distort): u = W m + V with hard iron V = (20, -35, 10) uT and
 * W = R diag(1.15, 0.90, 1.05) R^T, R a 20 degree rotation about (1, 1, 1) / sqrt(3).
 * Computed in double (host code). */
#ifndef IMUQ_HOST_MAG_DISTORT_H
#define IMUQ_HOST_MAG_DISTORT_H

#ifdef __cplusplus
extern "C" {
#endif

/* out = W in + V (out may equal in). */
void imuq_host_mag_distort(const float in[3], float out[3]);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_HOST_MAG_DISTORT_H */
