/*
 * hal_clock_stm32g4.c — hal_clock.h on the STM32G474: TIM2 (32 bit) at 1 MHz, extended to 64 bits.
 *
 * TIM2 (RM0440 §29) counts at 1 MHz (PSC = timer clock / 1 MHz - 1 = 169 at 170 MHz), ARR =
 * 0xFFFFFFFF, so it wraps every 2^32 µs (71.6 min). The wraps are counted in software
 * (overflowCount, the high 32 bits):
 *   - TIM2's update interrupt (UIF) counts a wrap while nobody reads the clock;
 *   - HalClockNowUs reads, with interrupts masked: CNT, then UIF; if UIF is set, a wrap happened
 *     that the interrupt has not counted yet (it may have happened just after CNT was read), so it
 *     counts it there (clears UIF, +1) and reads CNT again. The pair (high, low) is therefore
 *     always consistent, also when read near the wrap, from thread or interrupt code, and when the
 *     update interrupt is held off by a higher-priority handler.
 * Time 0 is the first HalClockInitialise (CNT = 0 there); later calls do not restart it.
 */
#include "hal_clock.h"

#include "stm32g474_regs.h"
#include "stm32g4_clock.h"
#include "stm32g4_startup.h"
#include "stm32g4_timeout.h"

#include <stdbool.h>
#include <stddef.h>

#define TICK_HZ           1000000u /* 1 µs per count */
#define TIM2_IRQ_PRIORITY 3u       /* below the gyro sampling interrupt (1) */
#define DELAY_GUARD_US    1000u    /* extra time before a stuck TIM2 is declared broken */

static bool clockRunning;
static volatile uint32_t overflowCount;

/* Counts a pending wrap. Interrupts must be masked. */
static void AccountWrap(void)
{
    if ((STM32G4_TIM_SR(STM32G4_TIM2_BASE) & STM32G4_TIM_SR_UIF) != 0u) {
        STM32G4_TIM_SR(STM32G4_TIM2_BASE) = ~STM32G4_TIM_SR_UIF; /* rc_w0: clears UIF only */
        overflowCount++;
    }
}

void TIM2_IRQHandler(void)
{
    uint32_t primask = Stm32g4IrqSave();
    AccountWrap();
    Stm32g4IrqRestore(primask);
}

HalClockStatus HalClockInitialise(void)
{
    uint32_t timerHz = Stm32g4ClockTimerHz();

    if (clockRunning) {
        return HAL_CLOCK_OK;
    }
    if ((timerHz < TICK_HZ) || ((timerHz % TICK_HZ) != 0u)) {
        return HAL_CLOCK_ERR_HARDWARE; /* no exact 1 MHz tick from this timer clock */
    }
    STM32G4_RCC_APB1ENR1 |= STM32G4_RCC_APB1ENR1_TIM2EN;
    (void)STM32G4_RCC_APB1ENR1;

    STM32G4_TIM_CR1(STM32G4_TIM2_BASE) = STM32G4_TIM_CR1_URS;
    STM32G4_TIM_DIER(STM32G4_TIM2_BASE) = 0u;
    STM32G4_TIM_PSC(STM32G4_TIM2_BASE) = timerHz / TICK_HZ - 1u;
    STM32G4_TIM_ARR(STM32G4_TIM2_BASE) = 0xFFFFFFFFu;
    STM32G4_TIM_CNT(STM32G4_TIM2_BASE) = 0u;
    STM32G4_TIM_EGR(STM32G4_TIM2_BASE) = STM32G4_TIM_EGR_UG; /* load PSC now */
    STM32G4_TIM_CNT(STM32G4_TIM2_BASE) = 0u;
    STM32G4_TIM_SR(STM32G4_TIM2_BASE) = 0u;
    overflowCount = 0u;
    STM32G4_TIM_DIER(STM32G4_TIM2_BASE) = STM32G4_TIM_DIER_UIE;
    Stm32g4NvicEnable(STM32G4_IRQ_TIM2, TIM2_IRQ_PRIORITY);
    STM32G4_TIM_CR1(STM32G4_TIM2_BASE) = STM32G4_TIM_CR1_URS | STM32G4_TIM_CR1_CEN;
    clockRunning = true;
    return HAL_CLOCK_OK;
}

HalClockStatus HalClockNowUs(uint64_t *nowUs)
{
    uint32_t primask;
    uint32_t low;
    uint32_t high;

    if (nowUs == NULL) {
        return HAL_CLOCK_ERR_NULL_POINTER;
    }
    if (!clockRunning) {
        return HAL_CLOCK_ERR_NOT_INITIALISED;
    }
    primask = Stm32g4IrqSave();
    low = STM32G4_TIM_CNT(STM32G4_TIM2_BASE);
    if ((STM32G4_TIM_SR(STM32G4_TIM2_BASE) & STM32G4_TIM_SR_UIF) != 0u) {
        AccountWrap();
        low = STM32G4_TIM_CNT(STM32G4_TIM2_BASE);
    }
    high = overflowCount;
    Stm32g4IrqRestore(primask);
    *nowUs = ((uint64_t)high << 32) | (uint64_t)low;
    return HAL_CLOCK_OK;
}

HalClockStatus HalClockDelayUs(uint32_t delayUs)
{
    Stm32g4Timeout guard;
    uint64_t start;
    uint64_t now;
    HalClockStatus status;

    status = HalClockNowUs(&start);
    if (status != HAL_CLOCK_OK) {
        return status;
    }
    /* The cycle-counter guard only ends the wait if TIM2 stopped counting. */
    Stm32g4TimeoutStart(&guard, (uint64_t)delayUs + DELAY_GUARD_US);
    for (;;) {
        status = HalClockNowUs(&now);
        if (status != HAL_CLOCK_OK) {
            return status;
        }
        if (now - start >= (uint64_t)delayUs) {
            return HAL_CLOCK_OK;
        }
        if (Stm32g4TimeoutExpired(&guard)) {
            return HAL_CLOCK_ERR_HARDWARE;
        }
    }
}
