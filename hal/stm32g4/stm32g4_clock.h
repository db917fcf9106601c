/*
 * stm32g4_clock.h — STM32G474 clock tree: HSE 8 MHz -> PLL -> 170 MHz SYSCLK (range 1 boost).
 *
 * Board assumption: an 8.000 MHz crystal on OSC_IN/OSC_OUT (PF0/PF1), HSEBYP = 0. Any crystal of
 * 4..48 MHz that the PLL can bring to a 4 MHz reference works by changing STM32G4_HSE_HZ and the
 * M divider below.
 *
 *   PLL input  = HSE / M  = 8 MHz / 2    = 4 MHz      (RM0440 §7.2.4: 2.66..8 MHz)
 *   VCO        = 4 MHz x N = 4 MHz x 85  = 340 MHz    (96..344 MHz)
 *   PLLR       = VCO / 2                 = 170 MHz -> SYSCLK = HCLK = PCLK1 = PCLK2 = 170 MHz
 *   PLLQ       = VCO / 4                 = 85 MHz  -> FDCAN kernel clock (CCIPR.FDCANSEL = 01)
 *   Timers on APB1/APB2 (prescaler 1)    = 170 MHz
 *   Flash: 4 wait states (5 CPU cycles) in range 1 boost up to 170 MHz (RM0440 §3.3.3, Table 9),
 *   prefetch + instruction and data caches on.
 *
 * FDCAN kernel clock, why PLLQ at 85 MHz: 80 or 40 MHz (the CiA 601-3 recommendation) cannot be
 * made from a VCO that also gives 170 MHz (VCO = 340 MHz, Q in {2, 4, 6, 8} -> 170/85/56.7/42.5),
 * and the 8 MHz HSE itself allows 1 Mbit/s (8 tq) but not 5 Mbit/s (1.6 tq). 85 MHz is an integer
 * multiple of both rates: 1 Mbit/s = 85 tq, 5 Mbit/s = 17 tq, both exact; the sample points are
 * set by segment lengths, which is what interoperability needs (hal_can_stm32g4.c).
 *
 * If the HSE does not start (100 ms), the same PLL is run from HSI16 (M = 4): the core still
 * runs at 170 MHz, but the clock is only as good as the HSI (about ±1 %): Stm32g4ClockIsExact()
 * is then false and hal_can refuses to open (CAN bit timing needs well under 0.5 %).
 */
#ifndef STM32G4_CLOCK_H
#define STM32G4_CLOCK_H

#include <stdbool.h>
#include <stdint.h>

#define STM32G4_HSE_HZ          8000000u /* board crystal (assumption, see above) */
#define STM32G4_SYSCLK_HZ       170000000u
#define STM32G4_PCLK1_HZ        170000000u
#define STM32G4_PCLK2_HZ        170000000u
#define STM32G4_TIMER_CLOCK_HZ  170000000u /* TIM2..TIM7 kernel clock (APB1 prescaler 1) */
#define STM32G4_FDCAN_KERNEL_HZ 85000000u

typedef enum {
    STM32G4_CLOCK_OK = 0,         /* HSE + PLL, 170 MHz, exact */
    STM32G4_CLOCK_HSE_FAILED = 1, /* HSE did not start: PLL from HSI16, 170 MHz, ±1 % */
    STM32G4_CLOCK_FAILED = 2,     /* PLL or switch failed: still on HSI16 at 16 MHz */
    STM32G4_CLOCK_NOT_RUN = 3     /* Stm32g4ClockInitialise not called yet */
} Stm32g4ClockStatus;

/* Sets up the clock tree (called once by the startup code before main). */
Stm32g4ClockStatus Stm32g4ClockInitialise(void);

/* Result of the Stm32g4ClockInitialise call made at startup. */
Stm32g4ClockStatus Stm32g4ClockGetStatus(void);

/* Current core clock HCLK (Hz). */
uint32_t Stm32g4ClockCoreHz(void);

/* Current timer kernel clock of TIM2..TIM7 and PCLK1/PCLK2 (Hz): APB prescalers stay at 1, so
 * this equals HCLK (170 MHz normally, 16 MHz if the PLL could not be started). */
uint32_t Stm32g4ClockTimerHz(void);

/* True when SYSCLK and the FDCAN kernel clock come from the crystal (status OK). */
bool Stm32g4ClockIsExact(void);

#endif /* STM32G4_CLOCK_H */
