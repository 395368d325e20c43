/* host_sim: the table of filter adapters (each defined next to its filter's host glue). */
#include <stddef.h>
#include <string.h>

#include "sim/filter_adapter.h"

extern const imuq_filter_adapter_t imuq_adapter_madgwick;
extern const imuq_filter_adapter_t imuq_adapter_madgwick_fixed;
extern const imuq_filter_adapter_t imuq_adapter_robust;
extern const imuq_filter_adapter_t imuq_adapter_robust_fixed;

static const imuq_filter_adapter_t *const k_adapters[] = {
    &imuq_adapter_robust, &imuq_adapter_robust_fixed, &imuq_adapter_madgwick,
    &imuq_adapter_madgwick_fixed, NULL};

const imuq_filter_adapter_t *const *imuq_filter_list(void) { return k_adapters; }

const imuq_filter_adapter_t *imuq_filter_find(const char *name)
{
    size_t i;
    if (name == NULL) {
        return NULL;
    }
    for (i = 0U; k_adapters[i] != NULL; ++i) {
        if (strcmp(k_adapters[i]->name, name) == 0) {
            return k_adapters[i];
        }
    }
    return NULL;
}

imuq_filter_options_t imuq_filter_default_options(void)
{
    imuq_filter_options_t o;
    o.beta = -1.0f;
    o.zeta = -1.0f;
    o.six_d = false;
    o.earth = IMUQ_EARTH_ENU;
    o.rate_hz = 100.0f;
    return o;
}
