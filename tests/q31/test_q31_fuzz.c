/*
 * test_q31_fuzz.c — the q31 fuzz harness (tests/q31/fuzz_q31.c) on 20,000 inputs from a fixed
 * xorshift stream, and on hand-made inputs that reach the error paths (part of `make test`; under
 * `make check` with ASan + UBSan). A broken contract aborts the binary: the runner counts it.
 */
#include "unity.h"

#include <stdio.h>

#include "fuzz_q31.h"

void setUp(void) {}
void tearDown(void) {}

static uint64_t state = 0x9E3779B97F4A7C15u;
static uint8_t Next(void)
{
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return (uint8_t)(state >> 24);
}

void test_Q31Fuzz_PseudoRandomInputs(void)
{
    static uint8_t buf[1024];
    uint32_t n;
    for (n = 0u; n < 20000u; n++) {
        const uint32_t len = 1u + (uint32_t)Next() * 4u;
        uint32_t i;
        for (i = 0u; i < len; i++) {
            buf[i] = Next();
        }
        /* bias toward valid settings: most inputs keep the defaults */
        if ((n % 4u) != 0u) {
            buf[0] &= 0x04u;
        }
        TEST_ASSERT_EQUAL_INT(0, Q31FuzzOne(buf, len));
    }
}

void test_Q31Fuzz_HandMadeInputs(void)
{
    /* defaults; op 1 samples of small rates, then a corrupted byte, then samples and getters */
    static const uint8_t a[] = { 0x00, 1,    0x10, 0x00, 0x00, 0xFF, 0x00, 0x01, 1,    0x10, 0x00,
                                 0x00, 0xFF, 0x00, 0x01, 1,    0x10, 0x00, 0x00, 0xFF, 0x00, 0x01,
                                 5,    4,    9,    0x40, 1,    1,    2,    2,    5,    0,    0xFF,
                                 0xFF, 0xFF, 0x7F, 0,    0,    0,    0x80, 1,    2,    3,    4 };
    /* every settings field raw */
    static const uint8_t b[] = { 0x7F, 0xE8, 0x03, 0, 0,    0, 0, 0,    0,    0x24, 0x8E,
                                 0x8E, 0x03, 0,    0, 0,    0, 1, 0x24, 0x8E, 0x8E, 0x03,
                                 0x01, 0,    0,    0, 0,    0, 0, 0,    0xFF, 0xFF, 0xFF,
                                 0x7F, 0,    0,    0, 0x7F, 0, 0, 0x7F, 0,    0,    0x7F,
                                 0,    0,    0x7F, 0, 0,    2, 2, 2,    2 };
    /* found by `make q31-fuzz`: a corrupted step constant made a stage offset overflow int64 */
    static const uint8_t crash1[] = { 0x00, 0x7C, 0x06, 0x11, 0xE6, 0x1D, 0x00, 0x00, 0x00,
                                      0x00, 0x00, 0x00, 0x00, 0x00, 0x26, 0x26, 0x26, 0x26,
                                      0x26, 0x00, 0x00, 0x10, 0x00, 0x00, 0x00, 0x14 };
    TEST_ASSERT_EQUAL_INT(0, Q31FuzzOne(crash1, sizeof crash1));
    TEST_ASSERT_EQUAL_INT(0, Q31FuzzOne(a, sizeof a));
    TEST_ASSERT_EQUAL_INT(0, Q31FuzzOne(b, sizeof b));
    TEST_ASSERT_EQUAL_INT(0, Q31FuzzOne(a, 0));
}
