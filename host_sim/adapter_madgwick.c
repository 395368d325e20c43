/* host_sim: filter adapters for the madgwick filters (placeholder until the filter lands). */
#include <stdio.h>

#include "filter_adapter.h"

static void *create_unavailable(const imuq_filter_options_t *opt, char *err, size_t err_len)
{
    (void)opt;
    (void)snprintf(err, err_len, "this filter is not built yet");
    return NULL;
}

const imuq_filter_adapter_t imuq_adapter_madgwick = {"madgwick", "(not built yet)", create_unavailable, NULL, NULL, NULL, NULL};
const imuq_filter_adapter_t imuq_adapter_madgwick_fixed = {"madgwick-fixed", "(not built yet)", create_unavailable, NULL, NULL, NULL, NULL};
