/*
 * stm32g0_startup.h — start-up of the STM32G0B1RE (Cortex-M0+): the vector table and the reset
 * path (hal/stm32g0/stm32g0_startup.c), the reset request.
 */
#ifndef STM32G0_STARTUP_H
#define STM32G0_STARTUP_H

#include <stdint.h>

/** Requests a system reset (SCB AIRCR SYSRESETREQ); does not return. */
void Stm32g0SystemReset(void);

/** Every unused vector: requests a system reset. */
void Stm32g0DefaultHandler(void);

/** Milliseconds since start-up, counted by SysTick (Stm32g0TickStart). */
uint32_t Stm32g0Millis(void);

/** Starts SysTick at 1 kHz from the core clock (after reset: HSI16 = 16 MHz; the image keeps it).
 * @param coreClockHz the core clock (Hz) */
void Stm32g0TickStart(uint32_t coreClockHz);

#endif /* STM32G0_STARTUP_H */
