/*
 * hal_clock_blank.c — template port of hal_clock.h: compiles anywhere, does nothing.
 * Time stands still at 0 µs. Copy this file to start a new port.
 */
#include "hal_clock.h"

#include <stddef.h>

HalClockStatus HalClockInitialise(void)
{
    return HAL_CLOCK_OK;
}

HalClockStatus HalClockNowUs(uint64_t *nowUs)
{
    if (nowUs == NULL) {
        return HAL_CLOCK_ERR_NULL_POINTER;
    }
    *nowUs = 0u;
    return HAL_CLOCK_OK;
}

HalClockStatus HalClockDelayUs(uint32_t delayUs)
{
    (void)delayUs;
    return HAL_CLOCK_OK;
}
