/*
 * bmi088_gyro.c — BMI088 gyroscope over SPI1, see bmi088_gyro.h for the part and register map.
 */
#include "bmi088_gyro.h"

#include "stm32g474_regs.h"
#include "stm32g4_spi.h"
#include "stm32g4_timeout.h"

#include <stddef.h>

#define REG_CHIP_ID        0x00u
#define REG_RATE_X_LSB     0x02u
#define REG_RANGE          0x0Fu
#define REG_BANDWIDTH      0x10u
#define REG_LPM1           0x11u
#define REG_SOFTRESET      0x14u
#define CHIP_ID            0x0Fu
#define RANGE_2000_DPS     0x00u
#define BANDWIDTH_2000_532 0x00u
#define BANDWIDTH_MASK     0x0Fu /* bit 7 is read-only 1 */
#define LPM1_NORMAL        0x00u
#define SOFTRESET_VALUE    0xB6u
#define SPI_READ           0x80u
#define START_UP_US        30000u /* power-up and soft-reset time (datasheet: 30 ms) */
#define PIN_CS_GYRO        4u     /* PA4 = CSB2 */
#define PIN_CS_ACCEL       0u     /* PB0 = CSB1, kept high */
#define CS_SETUP_CYCLES    8u

static void CsGyro(uint32_t active)
{
    STM32G4_GPIO_BSRR(STM32G4_GPIOA_BASE) =
        (active != 0u) ? ((uint32_t)1u << (PIN_CS_GYRO + 16u)) : ((uint32_t)1u << PIN_CS_GYRO);
}

static void PinOutputHigh(uint32_t base, uint32_t pin)
{
    STM32G4_GPIO_BSRR(base) = 1u << pin;
    STM32G4_GPIO_OTYPER(base) &= ~(1u << pin);
    STM32G4_GPIO_OSPEEDR(base) =
        (STM32G4_GPIO_OSPEEDR(base) & ~(0x3u << (2u * pin))) | (0x2u << (2u * pin));
    STM32G4_GPIO_MODER(base) = (STM32G4_GPIO_MODER(base) & ~(0x3u << (2u * pin))) |
                               (STM32G4_GPIO_MODE_OUTPUT << (2u * pin));
}

static void ShortPause(void)
{
    uint32_t i;
    for (i = 0u; i < CS_SETUP_CYCLES; ++i) {
        __asm__ volatile("nop");
    }
}

static Bmi088Status Transfer(const uint8_t *tx, uint8_t *rx, uint32_t length)
{
    Stm32g4SpiStatus status;

    CsGyro(1u);
    ShortPause();
    status = Stm32g4Spi1Transfer(tx, rx, length);
    ShortPause();
    CsGyro(0u);
    return (status == STM32G4_SPI_OK) ? BMI088_OK : BMI088_ERR_TRANSPORT;
}

static Bmi088Status WriteRegister(uint8_t reg, uint8_t value)
{
    uint8_t tx[2];
    tx[0] = (uint8_t)(reg & 0x7Fu);
    tx[1] = value;
    return Transfer(tx, NULL, 2u);
}

static Bmi088Status ReadRegister(uint8_t reg, uint8_t *value)
{
    uint8_t tx[2] = { 0u, 0u };
    uint8_t rx[2] = { 0u, 0u };
    Bmi088Status status;

    tx[0] = (uint8_t)(reg | SPI_READ);
    status = Transfer(tx, rx, 2u);
    if (status == BMI088_OK) {
        *value = rx[1];
    }
    return status;
}

static Bmi088Status WriteChecked(uint8_t reg, uint8_t value, uint8_t mask)
{
    uint8_t readBack = 0u;
    Bmi088Status status = WriteRegister(reg, value);
    if (status != BMI088_OK) {
        return status;
    }
    status = ReadRegister(reg, &readBack);
    if (status != BMI088_OK) {
        return status;
    }
    return ((readBack & mask) == (value & mask)) ? BMI088_OK : BMI088_ERR_CONFIG;
}

Bmi088Status Bmi088GyroInitialise(void)
{
    uint8_t id = 0u;
    Bmi088Status status;

    STM32G4_RCC_AHB2ENR |= STM32G4_RCC_AHB2ENR_GPIOAEN | STM32G4_RCC_AHB2ENR_GPIOBEN;
    (void)STM32G4_RCC_AHB2ENR;
    PinOutputHigh(STM32G4_GPIOA_BASE, PIN_CS_GYRO);
    PinOutputHigh(STM32G4_GPIOB_BASE, PIN_CS_ACCEL);
    if (Stm32g4Spi1Initialise() != STM32G4_SPI_OK) {
        return BMI088_ERR_TRANSPORT;
    }
    Stm32g4BusyDelayUs(START_UP_US);

    status = WriteRegister(REG_SOFTRESET, SOFTRESET_VALUE);
    if (status != BMI088_OK) {
        return status;
    }
    Stm32g4BusyDelayUs(START_UP_US);

    status = ReadRegister(REG_CHIP_ID, &id);
    if (status != BMI088_OK) {
        return status;
    }
    if (id != CHIP_ID) {
        return BMI088_ERR_CHIP_ID;
    }
    status = WriteChecked(REG_RANGE, RANGE_2000_DPS, 0xFFu);
    if (status == BMI088_OK) {
        status = WriteChecked(REG_BANDWIDTH, BANDWIDTH_2000_532, BANDWIDTH_MASK);
    }
    if (status == BMI088_OK) {
        status = WriteChecked(REG_LPM1, LPM1_NORMAL, 0xFFu);
    }
    return status;
}

Bmi088Status Bmi088GyroReadRates(int16_t rates[3])
{
    uint8_t tx[7] = { 0u, 0u, 0u, 0u, 0u, 0u, 0u };
    uint8_t rx[7] = { 0u, 0u, 0u, 0u, 0u, 0u, 0u };
    Bmi088Status status;
    uint32_t axis;

    if (rates == NULL) {
        return BMI088_ERR_NULL_POINTER;
    }
    tx[0] = (uint8_t)(REG_RATE_X_LSB | SPI_READ);
    status = Transfer(tx, rx, 7u);
    if (status != BMI088_OK) {
        return status;
    }
    for (axis = 0u; axis < 3u; ++axis) {
        const uint32_t raw = (uint32_t)rx[1u + 2u * axis] | ((uint32_t)rx[2u + 2u * axis] << 8);
        int32_t word = (int32_t)raw; /* 0..0xFFFF: the conversion keeps the value */
        if (word >= 0x8000) {
            word -= 0x10000; /* two's complement, without implementation-defined casts */
        }
        rates[axis] = (int16_t)word;
    }
    return BMI088_OK;
}
