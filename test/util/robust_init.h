/* robust_init.h: the tests' one-call init of a robust filter from a config: params_init, then
 * init with those params (which a failed params_init leaves refused, so a bad config leaves the
 * filter unusable, as it did when init took the config); the first error is returned. The
 * params must outlive the filter, so the caller passes their storage. */
#ifndef IMUQ_TEST_ROBUST_INIT_H
#define IMUQ_TEST_ROBUST_INIT_H

#include "imuq/robust_f32.h"
#include "imuq/robust_q30.h"

static inline imuq_status_t robust_init_cfg_f32(imuq_robust_f32_t *f, imuq_robust_params_f32_t *p,
                                                const imuq_robust_config_f32_t *c)
{
    const imuq_status_t st = imuq_robust_params_init_f32(p, c);
    const imuq_status_t st_init = imuq_robust_init_f32(f, p);
    return st != IMUQ_OK ? st : st_init;
}

static inline imuq_status_t robust_init_cfg_q30(imuq_robust_q30_t *f, imuq_robust_params_q30_t *p,
                                                const imuq_robust_config_q30_t *c)
{
    const imuq_status_t st = imuq_robust_params_init_q30(p, c);
    const imuq_status_t st_init = imuq_robust_init_q30(f, p);
    return st != IMUQ_OK ? st : st_init;
}

#endif
