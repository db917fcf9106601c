/*
 * stm32g4_fdcan_timing.h — the FDCAN's bit timing and DLC coding, pure (no register access; used
 * by hal_can_stm32g4.c).
 *
 * Bit timing, from the 85 MHz FDCAN kernel clock (PLLQ, see stm32g4_clock.h) and the settings:
 * an integer number of time quanta per bit, sample point nearest to 80.0 % (nominal) / 75.0 %
 * (data), ties to the smallest prescaler (most tq per bit), SJW = phase segment 2. A bit rate that
 * 85 MHz cannot make exactly is refused (HAL_CAN_ERR_PARAM): 1 Mbit/s, 500/250/125 kbit/s and
 * 5 Mbit/s work; 2, 4 and 8 Mbit/s data rates do not (they need an 80 MHz kernel clock, i.e.
 * SYSCLK 160 MHz with PLLQ = 80 MHz). For the defaults:
 *   nominal 1 Mbit/s: prescaler 1, 85 tq = 1 sync + 67 (TSEG1) + 17 (TSEG2), SJW 17, SP 80.0 %
 *   data    5 Mbit/s: prescaler 1, 17 tq = 1 sync + 12 (TSEG1) +  4 (TSEG2), SJW  4, SP 76.5 %
 *   transmitter delay compensation on (data >= 1 Mbit/s): TDCO = 13 mtq (= data sample point),
 *   TDCF = 0.
 */
#ifndef STM32G4_FDCAN_TIMING_H
#define STM32G4_FDCAN_TIMING_H

#include <stdbool.h>
#include <stdint.h>

typedef struct {
    uint32_t prescaler; /* functional values (not minus 1) */
    uint32_t tseg1;     /* prop + phase 1 (tq) */
    uint32_t tseg2;     /* phase 2 (tq) */
    uint32_t sjw;       /* (tq) */
} Stm32g4FdcanBitTiming;

typedef struct {
    uint32_t maxPrescaler;
    uint32_t maxTseg1;
    uint32_t maxTseg2;
    uint32_t maxSjw;
    uint32_t minTq;
} Stm32g4FdcanLimits;

/* CAN FD DLC -> data length (bytes) */
extern const uint8_t stm32g4FdcanDlcToLength[16];

/* Best exact timing for `bitrate` (bit/s) from clockHz: every prescaler that gives an integer
 * number of tq within the limits is tried; the one whose sample point is nearest to spPermille
 * wins, ties going to the smaller prescaler (more tq per bit). False if the clock cannot make the
 * rate. */
bool Stm32g4FdcanTiming(uint32_t clockHz, uint32_t bitrate, uint32_t spPermille,
                        const Stm32g4FdcanLimits *limits, Stm32g4FdcanBitTiming *out);

/* The DLC of a data length (bytes): lengths 0..8 are their own DLC, 12..64 CAN FD only. False
 * for a length no DLC codes. */
bool Stm32g4FdcanLengthToDlc(uint8_t length, bool fd, uint32_t *dlc);

#endif /* STM32G4_FDCAN_TIMING_H */
