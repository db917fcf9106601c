/*
 * stm32g4_spi.c — SPI1 master, polled (RM0440 §39.5.x "communication using polling"), see
 * stm32g4_spi.h.
 */
#include "stm32g4_spi.h"

#include "stm32g474_regs.h"
#include "stm32g4_timeout.h"

#include <stddef.h>

#define SPI1_AF             5u
#define SPI_BR_DIV32        4u   /* BR = 100: fPCLK / 32 */
#define SPI_FLAG_TIMEOUT_US 100u /* one byte takes 1.5 µs at 5.3 MHz, 16 µs at 0.5 MHz */
#define SPI_RX_FIFO_BYTES   4u
#define PIN_SCK             5u
#define PIN_MISO            6u
#define PIN_MOSI            7u

static void SpiPinAlternate(uint32_t pin)
{
    uint32_t base = STM32G4_GPIOA_BASE;
    STM32G4_GPIO_AFRL(base) =
        (STM32G4_GPIO_AFRL(base) & ~(0xFu << (4u * pin))) | (SPI1_AF << (4u * pin));
    STM32G4_GPIO_OSPEEDR(base) = (STM32G4_GPIO_OSPEEDR(base) & ~(0x3u << (2u * pin))) |
                                 (0x2u << (2u * pin)); /* high speed */
    STM32G4_GPIO_MODER(base) =
        (STM32G4_GPIO_MODER(base) & ~(0x3u << (2u * pin))) | (STM32G4_GPIO_MODE_AF << (2u * pin));
}

Stm32g4SpiStatus Stm32g4Spi1Initialise(void)
{
    STM32G4_RCC_AHB2ENR |= STM32G4_RCC_AHB2ENR_GPIOAEN;
    STM32G4_RCC_APB2ENR |= STM32G4_RCC_APB2ENR_SPI1EN;
    (void)STM32G4_RCC_APB2ENR;

    SpiPinAlternate(PIN_SCK);
    SpiPinAlternate(PIN_MISO);
    SpiPinAlternate(PIN_MOSI);
    /* MISO pull-up: a missing sensor reads 0xFF, not floating noise */
    STM32G4_GPIO_PUPDR(STM32G4_GPIOA_BASE) =
        (STM32G4_GPIO_PUPDR(STM32G4_GPIOA_BASE) & ~((uint32_t)0x3u << (2u * PIN_MISO))) |
        ((uint32_t)0x1u << (2u * PIN_MISO));

    STM32G4_SPI_CR1(STM32G4_SPI1_BASE) = 0u; /* SPE = 0 while configuring */
    STM32G4_SPI_CR2(STM32G4_SPI1_BASE) = STM32G4_SPI_CR2_DS_8BIT | STM32G4_SPI_CR2_FRXTH;
    STM32G4_SPI_CR1(STM32G4_SPI1_BASE) =
        STM32G4_SPI_CR1_CPHA | STM32G4_SPI_CR1_CPOL | STM32G4_SPI_CR1_MSTR |
        (SPI_BR_DIV32 << STM32G4_SPI_CR1_BR_POS) | STM32G4_SPI_CR1_SSM | STM32G4_SPI_CR1_SSI;
    STM32G4_SPI_CR1(STM32G4_SPI1_BASE) |= STM32G4_SPI_CR1_SPE;
    return ((STM32G4_SPI_SR(STM32G4_SPI1_BASE) & STM32G4_SPI_SR_MODF) != 0u) ? STM32G4_SPI_ERR_BUS
                                                                             : STM32G4_SPI_OK;
}

/* Empties the receive FIFO (at most 4 bytes deep). */
static void DrainRx(void)
{
    uint32_t i;
    for (i = 0u; i < SPI_RX_FIFO_BYTES; ++i) {
        if ((STM32G4_SPI_SR(STM32G4_SPI1_BASE) & STM32G4_SPI_SR_RXNE) == 0u) {
            break;
        }
        (void)STM32G4_SPI_DR8(STM32G4_SPI1_BASE);
    }
}

Stm32g4SpiStatus Stm32g4Spi1Transfer(const uint8_t *tx, uint8_t *rx, uint32_t length)
{
    volatile const uint32_t *sr = &STM32G4_SPI_SR(STM32G4_SPI1_BASE);
    uint32_t i;

    if ((tx == NULL) && (rx == NULL) && (length > 0u)) {
        return STM32G4_SPI_ERR_NULL_POINTER;
    }
    DrainRx();
    for (i = 0u; i < length; ++i) {
        uint8_t in;
        if (!Stm32g4WaitFlag(sr, STM32G4_SPI_SR_TXE, STM32G4_SPI_SR_TXE, SPI_FLAG_TIMEOUT_US)) {
            DrainRx();
            return STM32G4_SPI_ERR_TIMEOUT;
        }
        STM32G4_SPI_DR8(STM32G4_SPI1_BASE) = (tx != NULL) ? tx[i] : 0u;
        if (!Stm32g4WaitFlag(sr, STM32G4_SPI_SR_RXNE, STM32G4_SPI_SR_RXNE, SPI_FLAG_TIMEOUT_US)) {
            DrainRx();
            return STM32G4_SPI_ERR_TIMEOUT;
        }
        in = STM32G4_SPI_DR8(STM32G4_SPI1_BASE);
        if (rx != NULL) {
            rx[i] = in;
        }
    }
    if (!Stm32g4WaitFlag(sr, STM32G4_SPI_SR_BSY, 0u, SPI_FLAG_TIMEOUT_US)) {
        return STM32G4_SPI_ERR_TIMEOUT;
    }
    if ((*sr & (STM32G4_SPI_SR_OVR | STM32G4_SPI_SR_MODF)) != 0u) {
        DrainRx();
        (void)STM32G4_SPI_SR(STM32G4_SPI1_BASE); /* OVR clears by DR then SR read */
        return STM32G4_SPI_ERR_BUS;
    }
    return STM32G4_SPI_OK;
}
