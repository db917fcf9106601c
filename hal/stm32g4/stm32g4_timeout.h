/*
 * stm32g4_timeout.h — bounded waits on hardware flags, independent of the HAL clock.
 *
 * Every wait in this port (oscillator ready, ADC calibration, SPI flags, FDCAN INIT handshake,
 * receive/transmit timeouts) runs on one of these. Time is measured with the Cortex-M4 DWT cycle
 * counter (DWT_CYCCNT, 32 bit, at the core clock), accumulated into 64 bits on every poll, so a
 * timeout of any length (up to 2^32 ms) is measured correctly as long as two polls are less than
 * 2^32 cycles (25 s at 170 MHz) apart. Belt and braces: every poll also counts as at least one
 * cycle, so a wait still ends (late, never early) if the cycle counter did not run.
 *
 * Works before HalClockInitialise and inside interrupt handlers (no shared state).
 */
#ifndef STM32G4_TIMEOUT_H
#define STM32G4_TIMEOUT_H

#include <stdbool.h>
#include <stdint.h>

typedef struct {
    uint32_t lastCycles;    /* DWT_CYCCNT at the previous poll */
    uint64_t elapsedCycles; /* cycles measured since Stm32g4TimeoutStart */
    uint64_t limitCycles;   /* timeout (core clock cycles) */
    uint64_t polls;         /* polls so far (fallback bound: one poll >= one cycle) */
} Stm32g4Timeout;

/* Enables the DWT cycle counter (DEMCR.TRCENA, DWT_CTRL.CYCCNTENA). Called by the startup code. */
void Stm32g4TimeoutInitialise(void);

/* Core clock used to convert µs to cycles (Hz); set by the clock setup (16 MHz at reset). */
void Stm32g4TimeoutSetCoreClock(uint32_t coreClockHz);

/* Starts a timeout of timeoutUs (µs). */
void Stm32g4TimeoutStart(Stm32g4Timeout *timeout, uint64_t timeoutUs);

/* True once at least the timeout has elapsed since Stm32g4TimeoutStart. */
bool Stm32g4TimeoutExpired(Stm32g4Timeout *timeout);

/* Waits until (register & mask) == value, at most timeoutUs (µs). True if the condition was met. */
bool Stm32g4WaitFlag(volatile const uint32_t *reg, uint32_t mask, uint32_t value,
                     uint32_t timeoutUs);

/* Busy-waits at least delayUs (µs) on the cycle counter (for settling times before the HAL clock
 * runs). */
void Stm32g4BusyDelayUs(uint32_t delayUs);

#endif /* STM32G4_TIMEOUT_H */
