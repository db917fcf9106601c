/*
 * stm32g4_timeout.c — bounded waits on the DWT cycle counter, see stm32g4_timeout.h.
 */
#include "stm32g4_timeout.h"

#include "stm32g474_regs.h"

#include <stddef.h>

#define RESET_CORE_CLOCK_HZ 16000000u /* HSI16 after reset (RM0440 §7.2.2) */

static volatile uint32_t coreClockHz = RESET_CORE_CLOCK_HZ;

void Stm32g4TimeoutInitialise(void)
{
    STM32G4_CORE_DEMCR |= STM32G4_CORE_DEMCR_TRCENA;
    STM32G4_DWT_CTRL |= STM32G4_DWT_CTRL_CYCCNTENA;
}

void Stm32g4TimeoutSetCoreClock(uint32_t hz)
{
    coreClockHz = (hz == 0u) ? RESET_CORE_CLOCK_HZ : hz;
}

void Stm32g4TimeoutStart(Stm32g4Timeout *timeout, uint64_t timeoutUs)
{
    const uint32_t mhz = (coreClockHz + 999999u) / 1000000u; /* rounded up */
    uint64_t cyclesPerUs = (uint64_t)mhz;
    uint64_t limit;

    if (timeout == NULL) {
        return;
    }
    /* 2^44 µs (203 days) is far beyond any wait of this port: saturate instead of overflowing. */
    const uint64_t us = (timeoutUs > (1ULL << 44)) ? (1ULL << 44) : timeoutUs;
    limit = us * cyclesPerUs;
    timeout->lastCycles = STM32G4_DWT_CYCCNT;
    timeout->elapsedCycles = 0u;
    timeout->limitCycles = limit;
    timeout->polls = 0u;
}

bool Stm32g4TimeoutExpired(Stm32g4Timeout *timeout)
{
    uint32_t now;

    if (timeout == NULL) {
        return true;
    }
    now = STM32G4_DWT_CYCCNT;
    timeout->elapsedCycles += (uint64_t)(uint32_t)(now - timeout->lastCycles); /* wrap-safe */
    timeout->lastCycles = now;
    timeout->polls++;
    return (timeout->elapsedCycles >= timeout->limitCycles) ||
           (timeout->polls >= timeout->limitCycles + 1u);
}

bool Stm32g4WaitFlag(volatile const uint32_t *reg, uint32_t mask, uint32_t value,
                     uint32_t timeoutUs)
{
    Stm32g4Timeout timeout;

    if (reg == NULL) {
        return false;
    }
    Stm32g4TimeoutStart(&timeout, timeoutUs);
    for (;;) {
        if ((*reg & mask) == value) {
            return true;
        }
        if (Stm32g4TimeoutExpired(&timeout)) {
            /* one last look: the flag may have changed while the timeout was evaluated */
            return (*reg & mask) == value;
        }
    }
}

void Stm32g4BusyDelayUs(uint32_t delayUs)
{
    Stm32g4Timeout timeout;

    Stm32g4TimeoutStart(&timeout, delayUs);
    while (!Stm32g4TimeoutExpired(&timeout)) {
        /* spin: every poll reads the cycle counter */
    }
}
