/*
 * test_stm32g4_fdcan_timing.c — the STM32G4 FDCAN's bit-timing search and DLC coding
 * (hal/stm32g4/stm32g4_fdcan_timing.c, pure C, so it runs on the host). Expected values are worked
 * out by hand from the 85 MHz kernel clock: 1 Mbit/s = 85 tq at prescaler 1, sample point 80 %
 * -> tq 68 from the bit start: TSEG1 67, TSEG2 17; 5 Mbit/s = 17 tq, 75 % -> 12.75 rounds to 13:
 * TSEG1 12, TSEG2 4 (76.5 %); 2 Mbit/s = 42.5 tq: no integer prescaler, refused.
 */
#include <stdbool.h>
#include <stdint.h>

#include "stm32g4_fdcan_timing.h"
#include "unity.h"

#define KERNEL_HZ 85000000u

static const Stm32g4FdcanLimits nominalLimits = { 512u, 256u, 128u, 128u, 8u };
static const Stm32g4FdcanLimits dataLimits = { 32u, 32u, 16u, 16u, 5u };

void setUp(void) {}
void tearDown(void) {}

static void ExpectTiming(uint32_t bitrate, uint32_t sp, const Stm32g4FdcanLimits *limits,
                         uint32_t prescaler, uint32_t tseg1, uint32_t tseg2, uint32_t sjw)
{
    Stm32g4FdcanBitTiming t = { 0u, 0u, 0u, 0u };
    TEST_ASSERT_TRUE(Stm32g4FdcanTiming(KERNEL_HZ, bitrate, sp, limits, &t));
    TEST_ASSERT_EQUAL_UINT32(prescaler, t.prescaler);
    TEST_ASSERT_EQUAL_UINT32(tseg1, t.tseg1);
    TEST_ASSERT_EQUAL_UINT32(tseg2, t.tseg2);
    TEST_ASSERT_EQUAL_UINT32(sjw, t.sjw);
    TEST_ASSERT_EQUAL_UINT32(KERNEL_HZ, bitrate * prescaler * (1u + tseg1 + tseg2));
}

void test_default_nominal_and_data_timing(void)
{
    ExpectTiming(1000000u, 800u, &nominalLimits, 1u, 67u, 17u, 17u);
    ExpectTiming(5000000u, 750u, &dataLimits, 1u, 12u, 4u, 4u);
}

/* 500 kbit/s: 170 tq at prescaler 1 (within 1 + 256 + 128), 80 % of 170 = 136 exactly; prescaler 2
 * (85 tq, 80.0 %) ties and loses to the smaller prescaler */
void test_500k_nominal(void)
{
    ExpectTiming(500000u, 800u, &nominalLimits, 1u, 135u, 34u, 34u);
}

void test_rates_85mhz_cannot_make_are_refused(void)
{
    Stm32g4FdcanBitTiming t = { 0u, 0u, 0u, 0u };
    TEST_ASSERT_FALSE(Stm32g4FdcanTiming(KERNEL_HZ, 2000000u, 750u, &dataLimits, &t));
    TEST_ASSERT_FALSE(Stm32g4FdcanTiming(KERNEL_HZ, 8000000u, 750u, &dataLimits, &t));
    TEST_ASSERT_FALSE(Stm32g4FdcanTiming(KERNEL_HZ, 0u, 800u, &nominalLimits, &t));
    TEST_ASSERT_EQUAL_UINT32(0u, t.prescaler); /* untouched */
}

void test_length_to_dlc(void)
{
    static const uint8_t fdLengths[7] = { 12u, 16u, 20u, 24u, 32u, 48u, 64u };
    uint32_t dlc = 99u;
    uint32_t i;
    for (i = 0u; i <= 8u; ++i) {
        TEST_ASSERT_TRUE(Stm32g4FdcanLengthToDlc((uint8_t)i, false, &dlc));
        TEST_ASSERT_EQUAL_UINT32(i, dlc);
    }
    for (i = 0u; i < 7u; ++i) {
        TEST_ASSERT_TRUE(Stm32g4FdcanLengthToDlc(fdLengths[i], true, &dlc));
        TEST_ASSERT_EQUAL_UINT32(9u + i, dlc);
        TEST_ASSERT_EQUAL_UINT8(fdLengths[i], stm32g4FdcanDlcToLength[9u + i]);
        TEST_ASSERT_FALSE(Stm32g4FdcanLengthToDlc(fdLengths[i], false, &dlc));
    }
    TEST_ASSERT_FALSE(Stm32g4FdcanLengthToDlc(9u, true, &dlc));
    TEST_ASSERT_FALSE(Stm32g4FdcanLengthToDlc(65u, true, &dlc));
}
