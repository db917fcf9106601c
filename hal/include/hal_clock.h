/*
 * hal_clock.h — monotonic time base of the platform.
 *
 * Ports: hal/linux (CLOCK_MONOTONIC), hal/blank (always 0), later hal/stm32g4 (a 32-bit timer at
 * 1 MHz extended to 64 bits in its overflow interrupt, or DWT/SysTick).
 *
 * CMock-friendly on purpose: plain C99 types, no function-like macros, no variadics, every function
 * returns a status.
 */
#ifndef HAL_CLOCK_H
#define HAL_CLOCK_H

#include <stdint.h>

typedef enum {
    HAL_CLOCK_OK = 0,
    HAL_CLOCK_ERR_NULL_POINTER = 1,    /* an output pointer was NULL */
    HAL_CLOCK_ERR_NOT_INITIALISED = 2, /* HalClockInitialise not called (or failed) */
    HAL_CLOCK_ERR_HARDWARE = 3         /* the clock source failed (e.g. clock_gettime error) */
} HalClockStatus;

/* Human-readable name of a status (static string, never NULL; hal/common/hal_status.c). */
const char *HalClockStatusName(HalClockStatus status);

/* Starts the time base. Time 0 is the moment of the first HalClockInitialise. */
HalClockStatus HalClockInitialise(void);

/* Monotonic time since HalClockInitialise (µs). Never goes backwards; wraps after 584,000 years. */
HalClockStatus HalClockNowUs(uint64_t *nowUs);

/* Waits at least delayUs (µs) (sleeps on Linux, busy-waits or WFI on a microcontroller). */
HalClockStatus HalClockDelayUs(uint32_t delayUs);

#endif /* HAL_CLOCK_H */
