/*
 * stm32g4_startup.h — reset, vector table and fault handling of the STM32G474RE image.
 *
 * Reset_Handler (stm32g4_startup.c) runs, in this order: FPU enable (CPACR CP10/CP11 full access,
 * DSB, ISB — written in assembly so that no floating-point instruction can come first), .data
 * copy from flash, .bss zero, VTOR = 0x08000000, DWT cycle counter on, clock tree
 * (Stm32g4ClockInitialise), main(). If main returns, the MCU is reset.
 *
 * Every fault and unexpected interrupt ends in Stm32g4DefaultHandler: it records the exception
 * number in a word that survives the reset (.noinit), and resets the MCU (AIRCR.SYSRESETREQ).
 * The clock security system NMI (HSE lost in flight) takes the same path, and the next start runs
 * on HSI16 (Stm32g4ClockGetStatus() == STM32G4_CLOCK_HSE_FAILED).
 */
#ifndef STM32G4_STARTUP_H
#define STM32G4_STARTUP_H

#include <stdbool.h>
#include <stdint.h>

#include "hal_cortexm.h"

/* Exception handlers of the vector table: the core's (hal_cortexm.h) and this port's own. */
void Reset_Handler(void);
void ADC1_2_IRQHandler(void); /* hal_gyro_stm32g4.c */
void TIM2_IRQHandler(void);   /* hal_clock_stm32g4.c */
void Stm32g4DefaultHandler(void);

/* C part of the reset sequence, entered from Reset_Handler once the FPU is on. */
void Stm32g4StartupRun(void);

/* Exception number (IPSR: 2 = NMI, 3 = HardFault, 16 + n = IRQ n) of the fault that caused the
 * last reset, and how many such resets happened since power-up. False: no fault recorded. */
bool Stm32g4StartupLastFault(uint32_t *exception, uint32_t *faultResets);

/* Resets the MCU (does not return). */
void Stm32g4SystemReset(void) __attribute__((noreturn));

#endif /* STM32G4_STARTUP_H */
