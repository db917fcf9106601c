/*
 * hal_clock_linux.c — hal_clock.h on Linux: CLOCK_MONOTONIC, time 0 at the first HalClockInitialise.
 */
#define _POSIX_C_SOURCE 200809L

#include "hal_clock.h"

#include <errno.h>
#include <stdbool.h>
#include <stddef.h>
#include <time.h>

static bool clockInitialised;
static uint64_t clockEpochUs;

static bool ReadMonotonicUs(uint64_t *us)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_MONOTONIC, &ts) != 0) {
        return false;
    }
    *us = (uint64_t)ts.tv_sec * 1000000u + (uint64_t)ts.tv_nsec / 1000u;
    return true;
}

HalClockStatus HalClockInitialise(void)
{
    uint64_t now = 0u;
    if (clockInitialised) {
        return HAL_CLOCK_OK;
    }
    if (!ReadMonotonicUs(&now)) {
        return HAL_CLOCK_ERR_HARDWARE;
    }
    clockEpochUs = now;
    clockInitialised = true;
    return HAL_CLOCK_OK;
}

HalClockStatus HalClockNowUs(uint64_t *nowUs)
{
    uint64_t now = 0u;
    if (nowUs == NULL) {
        return HAL_CLOCK_ERR_NULL_POINTER;
    }
    if (!clockInitialised) {
        return HAL_CLOCK_ERR_NOT_INITIALISED;
    }
    if (!ReadMonotonicUs(&now)) {
        return HAL_CLOCK_ERR_HARDWARE;
    }
    *nowUs = now - clockEpochUs;
    return HAL_CLOCK_OK;
}

HalClockStatus HalClockDelayUs(uint32_t delayUs)
{
    struct timespec request;
    struct timespec remaining;
    uint32_t attempt;
    const uint32_t seconds = delayUs / 1000000u;
    const uint32_t micros = delayUs % 1000000u;

    request.tv_sec = (time_t)seconds;
    request.tv_nsec = (long)micros * 1000L;
    /* interrupted sleeps continue with the rest; bounded so a signal storm cannot hang us */
    for (attempt = 0u; attempt < 1000u; ++attempt) {
        if (nanosleep(&request, &remaining) == 0) {
            return HAL_CLOCK_OK;
        }
        if (errno != EINTR) {
            return HAL_CLOCK_ERR_HARDWARE;
        }
        request = remaining;
    }
    return HAL_CLOCK_ERR_HARDWARE;
}
