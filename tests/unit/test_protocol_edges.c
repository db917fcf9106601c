/*
 * test_protocol_edges.c — edges of the frame codec (lib/coneatt_can) that mutation testing
 * (tools/mutate, docs/MUTATION.md) found unchecked: the 64-bit angle fields read exactly 64 bits
 * (not the next field's first bit), the Status protocol version's full 4-bit range, kind bits
 * beyond the known frame kinds in ProtocolExactIdFilters, the GyroFd/GyroClassic flags, the
 * rounding of the angle conversions, the status names' end, RxResync's range and the Truth
 * frame's MaxDeltaCounter.
 */
#include <math.h>
#include <string.h>

#include "unity.h"

#include "e2e_p05.h"
#include "protocol.h"

static ProtocolTxState tx;
static ProtocolRxState rx;

void setUp(void)
{
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolTxInitialise(&tx));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolRxInitialise(&rx));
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

/* a sample flag beyond the four defined bits (x, y, z saturated, fault) is not encoded */
void test_gyro_fd_refuses_undefined_sample_flag_bits(void)
{
    ProtocolGyroBlock b;
    HalCanFrame f;
    memset(&b, 0, sizeof(b));
    b.firstSequence = 7u;
    b.count = 2u;
    b.flags[1] = 0x0Fu;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeGyroFd(&tx, &b, &f));
    b.flags[1] = 0x10u;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolEncodeGyroFd(&tx, &b, &f));
    b.flags[1] = 0u;
    b.flags[4] = 0x80u; /* also in a slot past count */
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolEncodeGyroFd(&tx, &b, &f));
}

/* ---- more edges found by the mutation campaign (docs/MUTATION.md, campaign D) ----------------- */

/* Angle32 0 is +0.0f, not -0.0f (a sign taken with <= instead of <) */
void test_angle32_zero_is_positive_zero(void)
{
    float rad = -1.0f;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolRadFFromAngle32(0, &rad));
    TEST_ASSERT_TRUE(rad == 0.0f);
    TEST_ASSERT_FALSE(signbit(rad));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolRadFFromAngle32(-1, &rad));
    TEST_ASSERT_TRUE(signbit(rad));
}

static uint32_t FloatBits(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof(u));
    return u;
}

/* value·1e-8 to the NEAREST float, checked against long double arithmetic on 20,000 values spread
 * over the whole int32 range (a rounding that truncates is wrong for about half of them) */
void test_angle32_to_float_is_the_nearest_float(void)
{
    uint32_t i;
    uint32_t x = 12345u;
    for (i = 0u; i < 20000u; i++) {
        int32_t v;
        float got = 0.0f;
        float want;
        x = x * 1664525u + 1013904223u; /* LCG: spread values, every bit pattern */
        v = (int32_t)(x >> (i % 24u));  /* from a few counts to the full range */
        if ((i & 1u) != 0u) {
            v = -v;
        }
        want = (float)((long double)v / 1.0e8L);
        TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolRadFFromAngle32(v, &got));
        TEST_ASSERT_EQUAL_HEX32(FloatBits(want), FloatBits(got));
    }
}

/* rad·1e8 rounded to the nearest count, and a value far below one count gives 0 */
void test_angle32_from_float_rounds_to_nearest_and_tiny_is_zero(void)
{
    uint32_t i;
    uint32_t x = 777u;
    int32_t v = 5;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolAngle32FromRadF(1.0e-30f, &v));
    TEST_ASSERT_EQUAL_INT32(0, v);
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolAngle32FromRadF(-1.0e-30f, &v));
    TEST_ASSERT_EQUAL_INT32(0, v);
    for (i = 0u; i < 20000u; i++) {
        float rad;
        long double exact;
        long double want;
        x = x * 1664525u + 1013904223u;
        rad = (float)((double)(x >> 8) / 16777216.0 * 20.0 - 10.0); /* [-10, 10) rad */
        exact = (long double)rad * 1.0e8L;
        want = roundl(exact);
        if (fabsl(exact - want) == 0.5L) {
            continue; /* a tie: either neighbour is "nearest" */
        }
        TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolAngle32FromRadF(rad, &v));
        TEST_ASSERT_EQUAL_INT32((int32_t)want, v);
    }
}

/* the angle parts' limit |angle| <= 1000 rad holds at 1000 itself */
void test_angle64_parts_limit_is_inclusive(void)
{
    int64_t v = 0;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolAngle64FromParts(0, 1000.0f, 0.0f, &v));
    TEST_ASSERT_EQUAL_INT64(1000000000000, v);
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolAngle64FromParts(0, 0.0f, -1000.0f, &v));
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE,
                      ProtocolAngle64FromParts(0, nextafterf(1000.0f, 2000.0f), 0.0f, &v));
}

/* a GyroClassic axis sample keeps its FAULT and SATURATED flags through the frame */
void test_gyro_classic_keeps_fault_and_saturation_flags(void)
{
    ProtocolGyroAxis a;
    ProtocolGyroAxis got;
    HalCanFrame f;
    ProtocolCounterCheck v;
    memset(&a, 0, sizeof(a));
    a.sequenceLow = 9u;
    a.axis = 2u;
    a.rate = -1234;
    a.flags = PROTOCOL_GYRO_FAULT;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeGyroClassic(&tx, &a, &f));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeGyroClassic(&rx, &f, &got, &v));
    TEST_ASSERT_EQUAL_HEX8(PROTOCOL_GYRO_FAULT, got.flags);
    TEST_ASSERT_EQUAL_INT32(-1234, got.rate);
    a.flags = PROTOCOL_GYRO_SAT_X;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeGyroClassic(&tx, &a, &f));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeGyroClassic(&rx, &f, &got, &v));
    TEST_ASSERT_EQUAL_HEX8(PROTOCOL_GYRO_SAT_X, got.flags);
}

/* the names end at the last status: one past it is "unknown", not the next string in memory */
void test_status_names_end_at_the_last_status(void)
{
    TEST_ASSERT_EQUAL_STRING("unknown protocol status",
                             ProtocolStatusName((ProtocolStatus)(PROTOCOL_ERR_INTERNAL + 1)));
    TEST_ASSERT_EQUAL_STRING("unknown E2E status",
                             E2eP05StatusName((E2eP05Status)(E2E_P05_ERR_PARAM + 1)));
}

void test_rx_resync_refuses_a_kind_out_of_range(void)
{
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolRxResync(&rx, PROTOCOL_FRAME_TRUTH));
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolRxResync(&rx, PROTOCOL_FRAME_KIND_COUNT));
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_NULL_POINTER, ProtocolRxResync(NULL, PROTOCOL_FRAME_TRUTH));
}

/* Truth frames: MaxDeltaCounter 15 — 14 lost is OK_SOME_LOST, 15 lost is WRONG_SEQUENCE */
void test_truth_max_delta_counter_is_15(void)
{
    ProtocolTruth t;
    ProtocolTruth got;
    HalCanFrame f;
    ProtocolCounterCheck v;
    uint32_t i;
    memset(&t, 0, sizeof(t));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeTruth(&tx, &t, &f));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeTruth(&rx, &f, &got, &v)); /* the first */
    for (i = 0u; i < 15u; i++) {                                            /* delta 15 */
        TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeTruth(&tx, &t, &f));
    }
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeTruth(&rx, &f, &got, &v));
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_OK_SOME_LOST, v);
    for (i = 0u; i < 16u; i++) { /* delta 16 */
        TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeTruth(&tx, &t, &f));
    }
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeTruth(&rx, &f, &got, &v));
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_WRONG_SEQUENCE, v);
}

/* the filters are the requested kinds' identifiers, in kind order, and no others */
void test_exact_id_filters_hold_only_the_requested_kinds(void)
{
    HalCanFilter filters[PROTOCOL_FRAME_KIND_COUNT];
    uint8_t count = 0u;
    TEST_ASSERT_EQUAL(PROTOCOL_OK,
                      ProtocolExactIdFilters(PROTOCOL_KIND_BIT(PROTOCOL_FRAME_ATTITUDE) |
                                                 PROTOCOL_KIND_BIT(PROTOCOL_FRAME_TRUTH),
                                             filters, 2u, &count));
    TEST_ASSERT_EQUAL_UINT8(2u, count);
    TEST_ASSERT_EQUAL_HEX32(PROTOCOL_ID_ATTITUDE, filters[0].id);
    TEST_ASSERT_EQUAL_HEX32(PROTOCOL_ID_TRUTH, filters[1].id);
    TEST_ASSERT_FALSE(filters[0].extended);
}

/* Adds the three axes of sample `low` (mod 256); returns the completed block's sequence. */
static uint32_t ClassicSample(ProtocolClassicAssembler *as, uint8_t low)
{
    ProtocolGyroAxis a;
    ProtocolGyroBlock b;
    bool complete = false;
    uint8_t axis;
    memset(&a, 0, sizeof(a));
    a.sequenceLow = low;
    for (axis = 0u; axis < 3u; axis++) {
        a.axis = axis;
        a.rate = (int32_t)axis + 1;
        TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolClassicAssemblerAdd(as, &a, &b, &complete));
    }
    TEST_ASSERT_TRUE(complete);
    TEST_ASSERT_EQUAL_INT32(3, b.rate[0][2]);
    return b.firstSequence;
}

/* the 8-bit sequence unwraps into [next − 128, next + 127] around the next expected number: after
 * 300, 427 (+127) is ahead, and after 427, 300 (next − 128) is behind */
void test_gyro_classic_sequence_unwraps_at_the_window_edges(void)
{
    ProtocolClassicAssembler as;
    uint32_t i;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolClassicAssemblerInitialise(&as));
    for (i = 0u; i <= 300u; i++) {
        TEST_ASSERT_EQUAL_UINT32(i, ClassicSample(&as, (uint8_t)i));
    }
    TEST_ASSERT_EQUAL_UINT32(300u + 127u, ClassicSample(&as, (uint8_t)(300u + 127u)));
    TEST_ASSERT_EQUAL_UINT32(428u - 128u, ClassicSample(&as, (uint8_t)(428u - 128u)));
}
