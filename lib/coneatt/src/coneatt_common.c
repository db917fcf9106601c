/* coneatt_common.c — the parts shared by every precision twin. */
#include "coneatt.h"

const char *ConeattStatusName(ConeattStatus status)
{
    switch (status) {
    case CONEATT_OK: return "ok";
    case CONEATT_ERR_NULL_POINTER: return "null_pointer";
    case CONEATT_ERR_NOT_INITIALISED: return "not_initialised";
    case CONEATT_ERR_INVALID_SETTINGS: return "invalid_settings";
    case CONEATT_ERR_NON_FINITE_INPUT: return "non_finite_input";
    case CONEATT_ERR_SINGULAR_NUTATION: return "singular_nutation";
    case CONEATT_ERR_INPUT_RANGE: return "input_range";
    case CONEATT_ERR_TOO_FEW_SAMPLES: return "too_few_samples";
    case CONEATT_ERR_NOT_AT_REST: return "not_at_rest";
    default: return "unknown_status";
    }
}

uint32_t ConeattVersion(void)
{
    return CONEATT_VERSION;
}

const char *ConeattVersionString(void)
{
    return CONEATT_VERSION_STRING;
}
