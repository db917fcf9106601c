/*
 * test_protocol_e2e.c — AUTOSAR E2E Profile 5 (firmware/e2e_p05.c): CRC, protect, check state
 * machine. Reference CRCs computed with cantools.autosar.end_to_end.compute_profile5_crc.
 */
#include <string.h>

#include "unity.h"

#include "e2e_p05.h"

void setUp(void) {}
void tearDown(void) {}

static E2eP05Config Config(uint16_t dataId, uint16_t length, uint8_t maxDelta)
{
    E2eP05Config c;
    c.dataId = dataId;
    c.dataLength = length;
    c.maxDeltaCounter = maxDelta;
    return c;
}

void test_crc16_ccitt_false_check_value(void)
{
    const uint8_t text[] = "123456789";
    TEST_ASSERT_EQUAL_HEX16(0x29B1, E2eP05Crc16(text, 9u, E2E_P05_CRC_START));
    TEST_ASSERT_EQUAL_HEX16(0xFFFF, E2eP05Crc16(text, 0u, E2E_P05_CRC_START));
    /* continuing a CRC equals computing it in one go */
    TEST_ASSERT_EQUAL_HEX16(0x29B1, E2eP05Crc16(&text[4], 5u, E2eP05Crc16(text, 4u, 0xFFFFu)));
}

void test_profile5_crc_matches_cantools(void)
{
    uint8_t a[8] = { 0, 0, 0, 1, 2, 3, 4, 5 };
    uint8_t b[16];
    uint16_t crc = 0u;
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05ComputeCrc(a, 8u, 0x1234u, &crc));
    TEST_ASSERT_EQUAL_HEX16(0x36EE, crc);
    memset(b, 0xAA, sizeof(b));
    b[0] = 0u;
    b[1] = 0u;
    b[2] = 7u;
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05ComputeCrc(b, 16u, 0xC0A0u, &crc));
    TEST_ASSERT_EQUAL_HEX16(0x3F45, crc);
}

void test_protect_writes_counter_and_crc_little_endian(void)
{
    E2eP05Config c = Config(0x1234u, 8u, 1u);
    E2eP05ProtectState p;
    uint8_t d[8] = { 0x55, 0x55, 0x55, 1, 2, 3, 4, 5 };
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05ProtectInitialise(&p));
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05Protect(&c, &p, d, 8u));
    TEST_ASSERT_EQUAL_HEX8(0x00, d[2]);
    TEST_ASSERT_EQUAL_HEX8(0xEE, d[0]);
    TEST_ASSERT_EQUAL_HEX8(0x36, d[1]);
    TEST_ASSERT_EQUAL_UINT8(1u, p.counter);
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05Protect(&c, &p, d, 8u));
    TEST_ASSERT_EQUAL_HEX8(0x01, d[2]);
}

void test_protect_counter_wraps(void)
{
    E2eP05Config c = Config(1u, 4u, 1u);
    E2eP05ProtectState p;
    uint8_t d[4] = { 0 };
    p.counter = 255u;
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05Protect(&c, &p, d, 4u));
    TEST_ASSERT_EQUAL_HEX8(0xFF, d[2]);
    TEST_ASSERT_EQUAL_UINT8(0u, p.counter);
}

void test_protect_parameter_errors(void)
{
    E2eP05Config c = Config(1u, 8u, 1u);
    E2eP05ProtectState p = { 0 };
    uint8_t d[8] = { 0 };
    TEST_ASSERT_EQUAL(E2E_P05_ERR_NULL_POINTER, E2eP05Protect(NULL, &p, d, 8u));
    TEST_ASSERT_EQUAL(E2E_P05_ERR_NULL_POINTER, E2eP05Protect(&c, NULL, d, 8u));
    TEST_ASSERT_EQUAL(E2E_P05_ERR_NULL_POINTER, E2eP05Protect(&c, &p, NULL, 8u));
    TEST_ASSERT_EQUAL(E2E_P05_ERR_PARAM, E2eP05Protect(&c, &p, d, 7u)); /* != dataLength */
    c.dataLength = 3u;
    TEST_ASSERT_EQUAL(E2E_P05_ERR_PARAM, E2eP05Protect(&c, &p, d, 3u)); /* too short */
    TEST_ASSERT_EQUAL_UINT8(0u, p.counter);
}

static E2eP05CheckStatus CheckWith(E2eP05Config *c, E2eP05CheckState *s, uint8_t counter)
{
    E2eP05ProtectState p;
    uint8_t d[8] = { 0, 0, 0, 9, 8, 7, 6, 5 };
    E2eP05CheckStatus result = E2E_P05_CHECK_ERROR;
    p.counter = counter;
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05Protect(c, &p, d, 8u));
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05Check(c, s, d, 8u, &result));
    return result;
}

void test_check_counter_state_machine(void)
{
    E2eP05Config c = Config(0xBEEFu, 8u, 3u);
    E2eP05CheckState s;
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05CheckInitialise(&s));
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_WRONG_SEQUENCE, CheckWith(&c, &s, 200u)); /* 0xFF -> 200 */
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_OK, CheckWith(&c, &s, 201u));
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_REPEATED, CheckWith(&c, &s, 201u));
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_OK_SOME_LOST, CheckWith(&c, &s, 203u));   /* delta 2 */
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_OK_SOME_LOST, CheckWith(&c, &s, 206u));   /* delta 3 */
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_WRONG_SEQUENCE, CheckWith(&c, &s, 210u)); /* delta 4 */
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_OK, CheckWith(&c, &s, 211u));             /* resynced */
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_WRONG_SEQUENCE, CheckWith(&c, &s, 100u)); /* backwards */
    s.lastCounter = 255u;
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_OK, CheckWith(&c, &s, 0u)); /* wrap */
}

void test_check_errors_leave_state_untouched(void)
{
    E2eP05Config c = Config(0x0102u, 8u, 1u);
    E2eP05CheckState s;
    E2eP05ProtectState p;
    E2eP05CheckStatus result = E2E_P05_CHECK_OK;
    uint8_t d[8] = { 0, 0, 0, 1, 1, 1, 1, 1 };
    uint32_t bit;

    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05CheckInitialise(&s));
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_WRONG_SEQUENCE, CheckWith(&c, &s, 10u)); /* taken anyway */
    p.counter = 11u;
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05Protect(&c, &p, d, 8u));
    for (bit = 0u; bit < 64u; ++bit) { /* every single-bit error is caught */
        uint8_t bad[8];
        memcpy(bad, d, sizeof(bad));
        bad[bit / 8u] = (uint8_t)(bad[bit / 8u] ^ (1u << (bit % 8u)));
        TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05Check(&c, &s, bad, 8u, &result));
        TEST_ASSERT_EQUAL(E2E_P05_CHECK_ERROR, result);
    }
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05Check(&c, &s, d, 7u, &result)); /* wrong length */
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_ERROR, result);
    TEST_ASSERT_EQUAL_UINT8(10u, s.lastCounter);
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05Check(&c, &s, d, 8u, &result));
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_OK, result);
}

void test_check_wrong_data_id_is_an_error(void)
{
    E2eP05Config tx = Config(0x0100u, 8u, 1u);
    E2eP05Config rx = Config(0x0101u, 8u, 1u);
    E2eP05CheckState s;
    E2eP05ProtectState p = { 0 };
    E2eP05CheckStatus result = E2E_P05_CHECK_OK;
    uint8_t d[8] = { 0 };
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05CheckInitialise(&s));
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05Protect(&tx, &p, d, 8u));
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05Check(&rx, &s, d, 8u, &result));
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_ERROR, result);
}

void test_check_parameter_errors(void)
{
    E2eP05Config c = Config(1u, 8u, 0u);
    E2eP05CheckState s = { 0 };
    E2eP05CheckStatus result = E2E_P05_CHECK_OK;
    uint8_t d[8] = { 0 };
    TEST_ASSERT_EQUAL(E2E_P05_ERR_PARAM, E2eP05Check(&c, &s, d, 8u, &result)); /* maxDelta 0 */
    c.maxDeltaCounter = 1u;
    TEST_ASSERT_EQUAL(E2E_P05_ERR_NULL_POINTER, E2eP05Check(&c, &s, d, 8u, NULL));
    TEST_ASSERT_EQUAL(E2E_P05_ERR_NULL_POINTER, E2eP05Check(&c, NULL, d, 8u, &result));
    TEST_ASSERT_EQUAL(E2E_P05_ERR_NULL_POINTER, E2eP05CheckInitialise(NULL));
    TEST_ASSERT_EQUAL(E2E_P05_ERR_NULL_POINTER, E2eP05ProtectInitialise(NULL));
}

/* Issue 11 item 2: the receiver as AUTOSAR Profile 5 specifies it: Counter = 0xFF after init, no
 * INITIAL status, the counter taken from every CRC-valid frame. (Failed before: INITIAL for any
 * first frame, so a stale frame was accepted after every start.) */
void test_check_starts_at_0xff_without_initial(void)
{
    E2eP05Config c = Config(0xC0A0u, 8u, 3u);
    E2eP05CheckState s;
    static const struct {
        uint8_t counter;
        E2eP05CheckStatus verdict;
    } first[] = { { 0u, E2E_P05_CHECK_OK },
                  { 1u, E2E_P05_CHECK_OK_SOME_LOST },
                  { 2u, E2E_P05_CHECK_OK_SOME_LOST },
                  { 3u, E2E_P05_CHECK_WRONG_SEQUENCE },
                  { 57u, E2E_P05_CHECK_WRONG_SEQUENCE },
                  { 255u, E2E_P05_CHECK_REPEATED } };
    uint32_t i;
    for (i = 0u; i < sizeof(first) / sizeof(first[0]); ++i) {
        TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05CheckInitialise(&s));
        TEST_ASSERT_EQUAL_HEX8(0xFFu, s.lastCounter);
        TEST_ASSERT_EQUAL(first[i].verdict, CheckWith(&c, &s, first[i].counter));
        TEST_ASSERT_EQUAL_UINT8(first[i].counter, s.lastCounter); /* taken whatever the verdict */
    }
}

/* The PRS example (E2E Protocol Specification, Profile 5): Data ID 0x1234, 8 bytes of zeros:
 * counter 0 -> 1C CA 00 ..., counter 1 -> CF 8D 01 ...; both OK for a fresh receiver in order. */
void test_prs_example_vectors(void)
{
    E2eP05Config c = Config(0x1234u, 8u, 1u);
    E2eP05ProtectState p;
    E2eP05CheckState s;
    E2eP05CheckStatus result = E2E_P05_CHECK_ERROR;
    uint8_t d0[8] = { 0 };
    uint8_t d1[8] = { 0 };
    static const uint8_t want0[8] = { 0x1C, 0xCA, 0x00, 0, 0, 0, 0, 0 };
    static const uint8_t want1[8] = { 0xCF, 0x8D, 0x01, 0, 0, 0, 0, 0 };
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05ProtectInitialise(&p));
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05Protect(&c, &p, d0, 8u));
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05Protect(&c, &p, d1, 8u));
    TEST_ASSERT_EQUAL_HEX8_ARRAY(want0, d0, 8u);
    TEST_ASSERT_EQUAL_HEX8_ARRAY(want1, d1, 8u);
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05CheckInitialise(&s));
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05Check(&c, &s, d0, 8u, &result));
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_OK, result);
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05Check(&c, &s, d1, 8u, &result));
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_OK, result);
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05Check(&c, &s, d1, 8u, &result));
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_REPEATED, result);
}
