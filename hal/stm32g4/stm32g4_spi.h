/*
 * stm32g4_spi.h — SPI1 master for the radial gyro, polled, every flag wait bounded.
 *
 * Pins (AF5, RM0440 §9 / STM32G474 datasheet alternate-function table): PA5 = SPI1_SCK,
 * PA6 = SPI1_MISO, PA7 = SPI1_MOSI. Chip selects are plain GPIO outputs owned by the device
 * driver (bmi088_gyro.c). Mode 3 (CPOL = 1, CPHA = 1), 8-bit frames, MSB first,
 * fSCK = PCLK2 / 32 = 5.31 MHz at 170 MHz (BMI088: 10 MHz max).
 */
#ifndef STM32G4_SPI_H
#define STM32G4_SPI_H

#include <stdint.h>

typedef enum {
    STM32G4_SPI_OK = 0,
    STM32G4_SPI_ERR_NULL_POINTER = 1,
    STM32G4_SPI_ERR_TIMEOUT = 2, /* TXE/RXNE/BSY did not come in time */
    STM32G4_SPI_ERR_BUS = 3      /* overrun or mode fault flagged */
} Stm32g4SpiStatus;

/* Clocks, pins and SPI1 configuration. */
Stm32g4SpiStatus Stm32g4Spi1Initialise(void);

/* Full-duplex transfer of length bytes (tx may be NULL: 0x00 is sent; rx may be NULL). The
 * caller drives the chip select around it. Safe from one context at a time only. */
Stm32g4SpiStatus Stm32g4Spi1Transfer(const uint8_t *tx, uint8_t *rx, uint32_t length);

#endif /* STM32G4_SPI_H */
