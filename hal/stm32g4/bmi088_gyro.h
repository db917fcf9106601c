/*
 * bmi088_gyro.h — the gyroscope part of a Bosch Sensortec BMI088 over SPI1: the radial (y, z)
 * rate sensor of this board.
 *
 * Part: BMI088 (Bosch BST-BMI088-DS001), gyroscope die: 3 axes, 16 bit two's complement,
 * range set to ±2000 °/s = 16.384 LSB/(°/s) (1 LSB = 0.0610 °/s = 1.0653e-3 rad/s); full scale is
 * therefore ±34.9 rad/s, ample for the coning rates of a spinning body, not for its spin.
 * Register map used (gyro die; SPI read = address | 0x80, data follow directly — no dummy byte,
 * unlike the accelerometer die; burst reads auto-increment):
 *   0x00 GYRO_CHIP_ID     reads 0x0F
 *   0x02..0x07 RATE_X_LSB, RATE_X_MSB, RATE_Y_LSB, RATE_Y_MSB, RATE_Z_LSB, RATE_Z_MSB
 *   0x0F GYRO_RANGE       0x00 = ±2000 °/s
 *   0x10 GYRO_BANDWIDTH   0x00 = ODR 2000 Hz, filter bandwidth 532 Hz (bit 7 reads as 1)
 *   0x11 GYRO_LPM1        0x00 = normal mode
 *   0x14 GYRO_SOFTRESET   write 0xB6; 30 ms to restart
 * ODR 2 kHz / 532 Hz chosen because the radial rates of a spinning body are modulated at the spin
 * frequency (tens to ~270 rev/s): the filter must pass them. The BMI088 runs on its own clock, so
 * a sample read at our sampling instant is up to one ODR period (0.5 ms) old, plus the filter
 * group delay: characterise on the bench.
 *
 * Wiring (assumption): CSB2 (gyro chip select) = PA4, CSB1 (accelerometer chip select) = PB0
 * held high (accelerometer unused), PS = GND (SPI), SPI1 on PA5/PA6/PA7 (stm32g4_spi.h).
 */
#ifndef BMI088_GYRO_H
#define BMI088_GYRO_H

#include <stdint.h>

#define BMI088_GYRO_LSB_PER_DPS    16.384f /* at ±2000 °/s */
#define BMI088_GYRO_FULL_SCALE_DPS 2000.0f

typedef enum {
    BMI088_OK = 0,
    BMI088_ERR_NULL_POINTER = 1,
    BMI088_ERR_TRANSPORT = 2, /* SPI timeout or bus error */
    BMI088_ERR_CHIP_ID = 3,   /* GYRO_CHIP_ID is not 0x0F: no or wrong part */
    BMI088_ERR_CONFIG = 4     /* a configuration register did not read back */
} Bmi088Status;

/* SPI1 and chip-select pins, soft reset, chip ID check, range/bandwidth/power mode with
 * read-back. Blocks about 60 ms (power-up and reset times). */
Bmi088Status Bmi088GyroInitialise(void);

/* Reads the three rates in one burst (sensor axes X, Y, Z; counts, 16.384 per °/s). */
Bmi088Status Bmi088GyroReadRates(int16_t rates[3]);

#endif /* BMI088_GYRO_H */
