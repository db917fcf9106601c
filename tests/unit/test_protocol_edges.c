/*
 * test_protocol_edges.c — edges of the frame codec (lib/coneatt_can) that mutation testing
 * (tools/mutate, docs/MUTATION.md) found unchecked: the 64-bit angle fields read exactly 64 bits
 * (not the next field's first bit), the Status protocol version's full 4-bit range, and kind bits
 * beyond the known frame kinds in ProtocolExactIdFilters.
 */
#include <string.h>

#include "unity.h"

#include "protocol.h"

static ProtocolTxState tx;
static ProtocolRxState rx;

void setUp(void)
{
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolTxInit(&tx));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolRxInit(&rx));
}

void tearDown(void) {}

/* precession (bits 64..127) is followed by the nutation (128..159): an even precession next to an
 * odd nutation, and an even spin (160..223) next to the flags, must come back as they were */
void test_truth_angles_read_their_own_64_bits(void)
{
    ProtocolTruth t;
    ProtocolTruth got;
    HalCanFrame f;
    ProtocolCounterCheck v;
    memset(&t, 0, sizeof(t));
    t.scenarioId = 3u;
    t.sampleIndex = 10u;
    t.precession = 2;
    t.nutation = 1;
    t.spin = 4;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeTruth(&tx, &t, &f));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeTruth(&rx, &f, &got, &v));
    TEST_ASSERT_EQUAL_INT64(2, got.precession);
    TEST_ASSERT_EQUAL_INT32(1, got.nutation);
    TEST_ASSERT_EQUAL_INT64(4, got.spin);
}

void test_attitude_angles_read_their_own_64_bits(void)
{
    ProtocolAttitude a;
    ProtocolAttitude got;
    HalCanFrame f;
    ProtocolCounterCheck v;
    memset(&a, 0, sizeof(a));
    a.correctionMode = 1u;
    a.sampleIndex = 20u;
    a.precession = -2; /* all ones but bit 0: a 65-bit read would also see the nutation's bit */
    a.nutation = 1;
    a.spin = 6;
    a.flags = PROTOCOL_ATT_VALID;
    a.health = (uint8_t)PROTOCOL_HEALTH_OK;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeAttitude(&tx, &a, &f));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeAttitude(&rx, &f, &got, &v));
    TEST_ASSERT_EQUAL_INT64(-2, got.precession);
    TEST_ASSERT_EQUAL_INT32(1, got.nutation);
    TEST_ASSERT_EQUAL_INT64(6, got.spin);
}

/* the version field is 4 bits: 15 is the last value it holds, 16 is refused */
void test_status_protocol_version_takes_its_whole_4_bit_range(void)
{
    ProtocolStatusFrame s;
    ProtocolStatusFrame got;
    HalCanFrame f;
    ProtocolCounterCheck v;
    memset(&s, 0, sizeof(s));
    s.protocolVersion = 15u;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeStatus(&tx, &s, &f));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeStatus(&rx, &f, &got, &v));
    TEST_ASSERT_EQUAL_UINT8(15u, got.protocolVersion);
    s.protocolVersion = 16u;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolEncodeStatus(&tx, &s, &f));
}

/* bits above the known kinds name no frame: they take no filter entry */
void test_exact_id_filters_ignore_bits_beyond_the_known_kinds(void)
{
    HalCanFilter filters[PROTOCOL_FRAME_KIND_COUNT];
    uint8_t count = 0u;
    const uint32_t kinds = PROTOCOL_KINDS_ALL | PROTOCOL_KIND_BIT(PROTOCOL_FRAME_KIND_COUNT);
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolExactIdFilters(
                                       kinds, filters, (uint8_t)PROTOCOL_FRAME_KIND_COUNT, &count));
    TEST_ASSERT_EQUAL_UINT8((uint8_t)PROTOCOL_FRAME_KIND_COUNT, count);
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE,
                      ProtocolExactIdFilters(PROTOCOL_KINDS_ALL, filters,
                                             (uint8_t)(PROTOCOL_FRAME_KIND_COUNT - 1), &count));
}
