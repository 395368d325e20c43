/// @file magcal.h
/// @brief Online magnetometer calibrator: hard and soft iron fitted on the device, beside the
///        filter, in bounded state without allocation.
///
/// Feed raw (aligned) magnetometer samples in uT at a low rate (10-25 Hz) with
/// imuq_magcal_add_f32, and call imuq_magcal_step_f32 once per sample (or whenever there is
/// idle time): each step does a bounded slice of the solve, so no call is long.
///
/// How it works. Samples are kept by field direction: the sphere of directions is cut into
/// IMUQ_MAGCAL_BINS bins (the six faces of a cube, IMUQ_MAGCAL_GRID x IMUQ_MAGCAL_GRID cells
/// each), seen from the current centre estimate (the accepted hard iron, else the middle of
/// the per-axis min/max); each bin holds the newest sample that fell into it. A sample within
/// field_min_ut / 2 of the centre is counted but not binned (a module at rest would otherwise
/// fill every bin with noise around one point). A solve runs in
/// phases over the bins: accumulate the normal equations of an ellipsoid fit (a chunk of
/// IMUQ_MAGCAL_CHUNK bins per call), solve the 4-parameter (hard iron + field strength),
/// 7-parameter (diagonal soft iron) or 10-parameter (full symmetric soft iron) model, chosen by
/// the coverage (the fraction of bins filled), then evaluate the candidate and the accepted
/// solution on the same samples (a chunk per call). The candidate is accepted only when it is
/// plausible (field strength in [field_min_ut, field_max_ut], soft-iron condition number
/// <= cond_max, fit error <= fit_max_pct) and better than the accepted one: a fit error lower
/// by the margin plus the sampling uncertainty 1 / sqrt(2 (n - p)) of an rms over n - p values, or no higher with more parameters or with at least 5/4 of the samples (a
/// stored solution counts as fitted on every bin, so only a lower fit error replaces it). Samples that all lie in one plane or around one
/// direction are degenerate: their spread (smallest over largest variance) is below
/// spread_min and no solve is attempted.
///
/// Fit error (%): 100 sqrt(sum_k e_k^2 / (n - p)), e_k = (|m_k|^2 / B^2 - 1) / 2 over the n
/// binned samples, m_k the calibrated sample, B the fitted field and p the parameter count:
/// the rms relative deviation of the calibrated field strength from B (to first order) per
/// degree of freedom, so that models of 4, 7 and 10 parameters compare fairly (with 0.5 %
/// sensor noise it reads about 0.5 %). Coverage (%): the fraction of bins holding a sample.
///
/// State: sizeof(imuq_magcal_f32_t) is 17 IMUQ_MAGCAL_BINS + 372 bytes on 32-bit targets (plus
/// alignment): GRID 3 (54 bins) 1,288 bytes, GRID 4 (96, the default) 2,004 bytes, checked at
/// compile time to stay below 2 KB, GRID 5 (150) 2,932 bytes. The bin count is the trade-off:
/// more bins keep more samples (lower noise in the fit, finer coverage) and cost 17 bytes and
/// about 300 Cortex-M4F instructions of solve each (docs/calibration.md). Set IMUQ_MAGCAL_GRID
/// (3..5, default 4) in the IMUQ_CONFIG_HEADER; make magcal-grid-test runs test_magcal at 3 and
/// 5. Once the model has all the parameters the configuration allows, each bin keeps its newest
/// sample's direction at the running mean of the bin's calibrated field strengths (up to 8
/// samples), which averages the radial noise that moves a fit.
///
/// Cost (make bench-magcal, Cortex-M4F, -O2): sample step 289 instructions; one complete
/// 10-parameter solve 37,377 instructions over 14 step calls (1 start, 6 accumulate of about
/// 3,000, 1-3 solve attempts, the 10-parameter one 6,471, 6 evaluate of about 1,900; an
/// accepted model re-expresses the 96 bin means, about 2,400 more in that call).
///
/// Bad input: a sample with NaN/Inf, or with a component beyond 8 field_max_ut, is rejected
/// (counted in rejected, state otherwise unchanged); nothing here writes NaN. Pointers must not
/// alias; const objects are never modified.
#ifndef IMUQ_MAGCAL_H
#define IMUQ_MAGCAL_H

#include <stdint.h>

#include "imuq/calib.h"
#include "imuq/config.h"
#include "imuq/status.h"
#include "imuq/vec3_f32.h"

#ifdef __cplusplus
extern "C" {
#endif

#ifndef IMUQ_MAGCAL_GRID
#define IMUQ_MAGCAL_GRID 4
#endif
#if IMUQ_MAGCAL_GRID < 3 || IMUQ_MAGCAL_GRID > 5
#error "IMUQ_MAGCAL_GRID must be 3..5 (54..150 direction bins)"
#endif
/// Number of direction bins: 6 cube faces x GRID^2 cells.
#define IMUQ_MAGCAL_BINS (6 * IMUQ_MAGCAL_GRID * IMUQ_MAGCAL_GRID)
/// Bins handled per imuq_magcal_step_f32 call in the accumulate and evaluate phases.
#define IMUQ_MAGCAL_CHUNK 16

/// Calibrator settings; units in the names (uT, %).
typedef struct imuq_magcal_config_f32 {
    float field_min_ut;  ///< uT, plausible field strength, [1, 1000); default 15.
    float field_max_ut;  ///< uT, (field_min_ut, 1000]; default 100.
    float cond_max;      ///< soft-iron condition number bound (largest / smallest axis gain), [1, 100]; default 3.
    float fit_max_pct;   ///< %, a solution with a larger fit error is never accepted, (0, 50]; default 5.
    float margin;        ///< relative improvement needed to replace a solution, [0, 1); default 0.1.
    float cover_7_pct;   ///< %, coverage for the 7-parameter fit, [0, 100]; default 35.
    float cover_10_pct;  ///< %, coverage for the 10-parameter fit, [cover_7_pct, 100]; default 50.
    float spread_min;    ///< smallest / largest sample variance needed for any fit, (0, 1]; default 0.04.
    uint16_t min_bins;   ///< filled bins needed for any fit, [10, IMUQ_MAGCAL_BINS]; default 14.
    uint8_t max_params;  ///< largest model tried: 4 (hard iron only), 7 or 10; default 10.
} imuq_magcal_config_f32_t;

/// Defaults for the earth's field (25-65 uT) and a typical module.
extern const imuq_magcal_config_f32_t imuq_magcal_default_config_f32;

/// What a product UI shows.
typedef enum imuq_magcal_state {
    IMUQ_MAGCAL_COLLECTING = 0, ///< No solution accepted yet: "keep rotating".
    IMUQ_MAGCAL_CALIBRATED = 1  ///< A solution is applied: "calibrated, fit error x %".
} imuq_magcal_state_t;

/// Progress and quality, for logs and the UI.
typedef struct imuq_magcal_info {
    imuq_magcal_state_t state;
    uint8_t params;        ///< 0 (none), 4, 7 or 10: the accepted model.
    float fit_error_pct;   ///< Fit error of the accepted model on the latest samples (0 if none).
    float coverage_pct;    ///< Bins filled, %.
    float field_ut;        ///< Fitted field strength (0 if none).
    uint32_t samples;      ///< Samples accepted by imuq_magcal_add_f32.
    uint32_t rejected;     ///< Samples rejected (NaN/Inf, out of range).
    uint32_t solves;       ///< Solves completed (candidate evaluated or refused).
    uint32_t accepted;     ///< Solutions accepted.
} imuq_magcal_info_t;

/// Calibrator state: caller-owned, initialise with imuq_magcal_init_f32. Private by contract.
typedef struct imuq_magcal_f32 {
    imuq_magcal_config_f32_t cfg;
    float bin[IMUQ_MAGCAL_BINS][3];                   ///< newest raw sample per bin, uT (at
                                                      ///< the bin's mean field strength once
                                                      ///< a full model exists)
    float bin_r[IMUQ_MAGCAL_BINS];                    ///< that mean, |W^-1 (u - V)|, uT
    uint8_t bin_n[IMUQ_MAGCAL_BINS];                  ///< samples in the mean (0: none yet)
    uint32_t filled[(IMUQ_MAGCAL_BINS + 31) / 32];    ///< bit per bin
    imuq_vec3_f32_t lo;                               ///< per-axis minimum of raw samples
    imuq_vec3_f32_t hi;                               ///< per-axis maximum
    imuq_mag_model_f32_t model;                       ///< accepted solution
    imuq_mag_model_f32_t cand;                        ///< candidate of the running solve
    float mom[34];                                    ///< moment sums of the running fit
    imuq_vec3_f32_t c0;                               ///< centre of the running solve
    float s0;                                         ///< scale of the running solve, 1/uT
    float model_fit_pct;
    float sum_cand;                                   ///< evaluation sums of e^2
    float sum_model;
    uint32_t samples;
    uint32_t rejected;
    uint32_t solves;
    uint32_t accepted;
    uint16_t n_filled;
    uint16_t changed;                                 ///< bins written since the solve began
    uint16_t cursor;                                  ///< next bin of the running phase
    uint16_t acc_n;                                   ///< points in ata / evaluated
    uint16_t model_n;                                 ///< samples the accepted model was fitted on
    uint8_t phase;
    uint8_t try_params;                               ///< 10, 7 or 4 in the solve phase
    uint8_t model_params;
    uint8_t ready;                                    ///< 1 after a successful init
} imuq_magcal_f32_t;

/// Validates cfg (ranges above; NaN fails) and empties the calibrator.
/// @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_CONFIG (self left not ready).
imuq_status_t imuq_magcal_init_f32(imuq_magcal_f32_t *self, const imuq_magcal_config_f32_t *cfg);
/// Forgets samples and solution (keeps the config), e.g. after the module was re-mounted.
/// @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT.
imuq_status_t imuq_magcal_reset_f32(imuq_magcal_f32_t *self);
/// Starts from a stored solution (flash): it is applied at once and replaced only by a better
/// one. @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT; IMUQ_ERR_NOT_FINITE for a
///         non-finite model; IMUQ_ERR_RANGE for params not 4, 7 or 10, a field outside the
///         plausible range, or fit_pct outside [0, fit_max_pct]. Nothing changes on error.
imuq_status_t imuq_magcal_set_model_f32(imuq_magcal_f32_t *self, const imuq_mag_model_f32_t *model,
                                        uint8_t params, float fit_pct);
/// The sample step: bins one raw sample (uT, after axis alignment). About 100 instructions.
/// @return IMUQ_OK (also for a sample near the centre, which is not binned);
///         IMUQ_ERR_NOT_FINITE / IMUQ_ERR_RANGE for a rejected sample (counted);
///         IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT.
imuq_status_t imuq_magcal_add_f32(imuq_magcal_f32_t *self, imuq_vec3_f32_t raw_ut);
/// One bounded slice of the solve (accumulate IMUQ_MAGCAL_CHUNK bins, or one solve attempt,
/// or evaluate IMUQ_MAGCAL_CHUNK bins); does nothing while no bin changed since the last solve.
/// @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT.
imuq_status_t imuq_magcal_step_f32(imuq_magcal_f32_t *self);
/// The accepted model (the identity model while collecting).
/// @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT (out = identity if out is not NULL).
imuq_status_t imuq_magcal_get_model_f32(const imuq_magcal_f32_t *self, imuq_mag_model_f32_t *out);
/// Progress and quality. @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT (out zeroed).
imuq_status_t imuq_magcal_get_info_f32(const imuq_magcal_f32_t *self, imuq_magcal_info_t *out);
/// Applies the accepted model to a raw sample (imuq_mag_model_apply_f32).
/// @return as imuq_mag_model_apply_f32; IMUQ_ERR_NOT_INIT (out = 0).
imuq_status_t imuq_magcal_apply_f32(const imuq_magcal_f32_t *self, imuq_vec3_f32_t raw_ut,
                                    imuq_vec3_f32_t *out);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_MAGCAL_H */
