/* host_sim: the BROAD orientation error metric (Laidig et al., Data 2021, 6(7), 72), in double,
 * as described in ../shared/data/broad/README.md and implemented by
 * ../shared/tools/broad/broad_metrics.py (this C version agrees with it within 1e-3 deg).
 *
 * Quaternions are Hamilton, (w, x, y, z), sensor -> earth (ENU for BROAD truth). Per sample
 * the earth-frame error e = q_est (x) q_true^-1 (both normalised) gives
 *   total = angle of e, heading = 2 atan(|e_z| / |e_w|), inclination = 2 acos(sqrt(e_w^2 + e_z^2)),
 * evaluated in the stable atan2 forms; each is summarised as an RMSE in degrees over the
 * samples with moving != 0 and a finite truth. With align_heading one constant rotation about
 * the vertical (closed-form least squares, as the Python tool) is removed first. */
#ifndef IMUQ_HOST_BROAD_METRIC_H
#define IMUQ_HOST_BROAD_METRIC_H

#include <stdbool.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct imuq_broad_result {
    double total_rmse_deg;
    double heading_rmse_deg;
    double inclination_rmse_deg;
    double heading_offset_deg; /* yaw removed by align_heading (0 without it) */
    size_t n_scored;           /* samples scored */
} imuq_broad_result_t;

/* Error angles (rad) of one earth-frame error quaternion e = (w, x, y, z), assumed unit. */
void imuq_broad_error_angles(const double e[4], double *total, double *heading, double *incl);

/* Scores n estimates q_est[4 * i ...] against q_true (both (w, x, y, z), ENU) over the rows with
 * moving[i] != 0 and a finite truth. Returns 0, or -1 when no row is scored or a scored row
 * has a non-finite or zero estimate (out is then zeroed). */
int imuq_broad_score(const double *q_est, const double *q_true, const int *moving, size_t n,
                     bool align_heading, imuq_broad_result_t *out);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_HOST_BROAD_METRIC_H */
