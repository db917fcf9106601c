/*
 * test_protocol.c — firmware/protocol.c: round trip of every frame, rejection of bad frames
 * (CRC, length, FD flag, extended/unknown id, reserved bits, ranges), E2E counter verdicts, the
 * GyroClassic reassembly and the unit conversions.
 */
#include <math.h>
#include <string.h>

#include "unity.h"

#include "protocol.h"

static ProtocolTxState tx;
static ProtocolRxState rx;

void setUp(void)
{
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolTxInitialise(&tx));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolRxInitialise(&rx));
}

void tearDown(void) {}

static ProtocolGyroBlock SampleBlock(void)
{
    ProtocolGyroBlock b;
    memset(&b, 0, sizeof(b));
    b.firstSequence = 0xFFFFFFFEu;
    b.count = 5u;
    b.rate[0][0] = PROTOCOL_RATE_MAX;
    b.rate[0][1] = PROTOCOL_RATE_MIN;
    b.rate[0][2] = -1;
    b.rate[4][0] = 100000000; /* 100,000 °/s */
    b.rate[4][2] = 1;         /* 0.001 °/s */
    b.flags[1] = PROTOCOL_GYRO_SAT_Y;
    b.flags[3] = PROTOCOL_GYRO_FAULT | PROTOCOL_GYRO_SAT_X | PROTOCOL_GYRO_SAT_Z;
    return b;
}

void test_gyro_fd_round_trip(void)
{
    ProtocolGyroBlock in = SampleBlock();
    ProtocolGyroBlock out;
    HalCanFrame f;
    ProtocolCounterCheck v = E2E_P05_CHECK_ERROR;
    ProtocolFrameKind kind;

    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeGyroFd(&tx, &in, &f));
    TEST_ASSERT_EQUAL_HEX32(PROTOCOL_ID_GYRO_FD, f.id);
    TEST_ASSERT_EQUAL_UINT8(64u, f.length);
    TEST_ASSERT_EQUAL_HEX8(HAL_CAN_FLAG_FD | HAL_CAN_FLAG_BRS, f.flags);
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolIdentify(&f, &kind));
    TEST_ASSERT_EQUAL(PROTOCOL_FRAME_GYRO_FD, kind);
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeGyroFd(&rx, &f, &out, &v));
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_OK, v); /* counter 0 after the receiver's 0xFF */
    TEST_ASSERT_EQUAL_MEMORY(&in, &out, sizeof(in));
    /* the next frame: counter +1 */
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeGyroFd(&tx, &in, &f));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeGyroFd(&rx, &f, &out, &v));
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_OK, v);
    /* the same frame again: repeated */
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeGyroFd(&rx, &f, &out, &v));
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_REPEATED, v);
}

void test_gyro_fd_counter_jump(void)
{
    ProtocolGyroBlock in = SampleBlock();
    ProtocolGyroBlock out;
    HalCanFrame f;
    ProtocolCounterCheck v = E2E_P05_CHECK_ERROR;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeGyroFd(&tx, &in, &f));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeGyroFd(&rx, &f, &out, &v));
    tx.counters[PROTOCOL_FRAME_GYRO_FD].counter = 5u; /* frames 1..4 lost */
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeGyroFd(&tx, &in, &f));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeGyroFd(&rx, &f, &out, &v));
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_OK_SOME_LOST, v);
    tx.counters[PROTOCOL_FRAME_GYRO_FD].counter = 100u; /* far off */
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeGyroFd(&tx, &in, &f));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeGyroFd(&rx, &f, &out, &v));
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_WRONG_SEQUENCE, v);
}

void test_bad_frames_rejected_and_state_unchanged(void)
{
    ProtocolGyroBlock in = SampleBlock();
    ProtocolGyroBlock out;
    HalCanFrame good;
    HalCanFrame bad;
    ProtocolCounterCheck v = E2E_P05_CHECK_OK;

    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeGyroFd(&tx, &in, &good));
    memset(&out, 0x5A, sizeof(out));

    bad = good;
    bad.data[40] ^= 0x10u;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_CRC, ProtocolDecodeGyroFd(&rx, &bad, &out, &v));
    bad = good;
    bad.length = 48u;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_WRONG_LENGTH, ProtocolDecodeGyroFd(&rx, &bad, &out, &v));
    bad = good;
    bad.flags = 0u;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_WRONG_FORMAT, ProtocolDecodeGyroFd(&rx, &bad, &out, &v));
    bad = good;
    bad.flags |= HAL_CAN_FLAG_EXTENDED;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_UNKNOWN_ID, ProtocolDecodeGyroFd(&rx, &bad, &out, &v));
    bad = good;
    bad.id = PROTOCOL_ID_ATTITUDE;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_WRONG_KIND, ProtocolDecodeGyroFd(&rx, &bad, &out, &v));
    bad.id = 0x7FFu;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_UNKNOWN_ID, ProtocolIdentify(&bad, &(ProtocolFrameKind){ 0 }));
    /* nothing written, counter not consumed */
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_OK, v);
    TEST_ASSERT_EACH_EQUAL_HEX8(0x5A, &out, sizeof(out));
    TEST_ASSERT_EQUAL_HEX8(0xFFu, rx.counters[PROTOCOL_FRAME_GYRO_FD].lastCounter);
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeGyroFd(&rx, &good, &out, &v));
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_OK, v);
}

/* Re-protects a frame after a test edited its payload (valid CRC, invalid content). */
static void Reprotect(HalCanFrame *f)
{
    uint16_t crc = 0u;
    TEST_ASSERT_EQUAL(
        E2E_P05_OK,
        E2eP05ComputeCrc(f->data, f->length, (uint16_t)(PROTOCOL_DATA_ID_BASE | f->id), &crc));
    f->data[0] = (uint8_t)(crc & 0xFFu);
    f->data[1] = (uint8_t)(crc >> 8);
}

void test_gyro_fd_field_checks(void)
{
    ProtocolGyroBlock in = SampleBlock();
    ProtocolGyroBlock out;
    HalCanFrame f;
    HalCanFrame bad;
    ProtocolCounterCheck v;

    in.count = 2u;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolEncodeGyroFd(&tx, &in, &f)); /* slot 4 used */
    in = SampleBlock();
    in.rate[2][1] = PROTOCOL_RATE_MAX + 1;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolEncodeGyroFd(&tx, &in, &f));
    in = SampleBlock();
    in.count = 0u;
    memset(in.rate, 0, sizeof(in.rate));
    memset(in.flags, 0, sizeof(in.flags));
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolEncodeGyroFd(&tx, &in, &f));
    in = SampleBlock();
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeGyroFd(&tx, &in, &f));
    bad = f;
    bad.data[7] = (uint8_t)((bad.data[7] & 0xF0u) | 6u); /* count 6 */
    Reprotect(&bad);
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolDecodeGyroFd(&rx, &bad, &out, &v));
    bad = f;
    bad.data[7] |= 0x80u; /* reserved bit */
    Reprotect(&bad);
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolDecodeGyroFd(&rx, &bad, &out, &v));
    bad = f;
    bad.data[63] = 1u; /* reserved tail */
    Reprotect(&bad);
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolDecodeGyroFd(&rx, &bad, &out, &v));
    /* a good CRC: the counter was taken (Profile 5), the content refused */
    TEST_ASSERT_EQUAL_UINT8(f.data[2], rx.counters[PROTOCOL_FRAME_GYRO_FD].lastCounter);
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_REPEATED, v); /* the same counter three times */
}

/* Issue 11 item 3: a frame with a good CRC and a field out of range has its counter committed and
 * its verdict reported with PROTOCOL_ERR_RANGE, for every decoder alike: the same frame content
 * fixed and sent again with the same counter is REPEATED, with the next counter OK. (Failed before:
 * the counter was left untouched, so the reuse was accepted and the next one "some lost".) */
void test_range_error_consumes_the_counter(void)
{
    ProtocolCommand c;
    ProtocolCommand out;
    HalCanFrame f;
    HalCanFrame bad;
    ProtocolCounterCheck v = E2E_P05_CHECK_ERROR;
    memset(&c, 0, sizeof(c));
    c.code = PROTOCOL_CMD_SET_CORRECTION;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeCommand(&tx, &c, &f)); /* counter 0 */
    bad = f;
    bad.data[4] = 7u; /* mode 7 */
    Reprotect(&bad);
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolDecodeCommand(&rx, &bad, &out, &v));
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_OK, v);
    TEST_ASSERT_EQUAL_UINT8(0u, rx.counters[PROTOCOL_FRAME_COMMAND].lastCounter);
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeCommand(&rx, &f, &out, &v));
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_REPEATED, v); /* same counter as the refused one */
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeCommand(&tx, &c, &f)); /* counter 1 */
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeCommand(&rx, &f, &out, &v));
    TEST_ASSERT_EQUAL(E2E_P05_CHECK_OK, v);
}

/* Issue 11 item 7: the 64-bit angles are the NEAREST 1e-9 rad of revolutions·2π + angle, not a
 * truncation (before: up to 1.5 nrad off, about half the values not the nearest). The expected
 * value is computed here exactly in integers: 2π·1e9 = 6283185307.179586477 (+ < 1e-9). */
void test_angle64_from_parts_rounds_to_nearest(void)
{
    static const int32_t revs[] = { 1,  2,  3,  7,      100,     12345,      999999,     -1,
                                    -2, -3, -7, -12345, -999999, 1000000000, -1000000000 };
    uint32_t i;
    uint32_t off = 0u;
    for (i = 0u; i < sizeof(revs) / sizeof(revs[0]); ++i) {
        const int64_t r = (int64_t)revs[i];
        const int64_t units = r * 179586477LL; /* 1e-9 nrad */
        int64_t whole = units / 1000000000LL;
        int64_t rest = units - whole * 1000000000LL;
        int64_t expect;
        int64_t got = 0;
        if (rest < 0) {
            whole -= 1;
            rest += 1000000000LL;
        }
        expect = r * 6283185307LL + whole + ((rest >= 500000000LL) ? 1 : 0);
        TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolAngle64FromParts(revs[i], 0.0f, 0.0f, &got));
        if (got != expect) {
            off++;
        }
        TEST_ASSERT_EQUAL_INT64(expect, got);
        TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolAngle64FromParts(revs[i], 0.25f, 0.0f, &got));
        TEST_ASSERT_EQUAL_INT64(expect + 250000000LL, got); /* 0.25 rad exactly */
    }
    TEST_ASSERT_EQUAL_UINT32(0u, off);
}

void test_classic_axis_round_trip_and_assembly(void)
{
    ProtocolClassicAssembler as;
    ProtocolGyroAxis a;
    ProtocolGyroAxis out;
    ProtocolGyroBlock block;
    HalCanFrame f;
    ProtocolCounterCheck v;
    bool complete = true;
    uint8_t axis;

    memset(&a, 0, sizeof(a));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolClassicAssemblerInitialise(&as));
    for (axis = 0u; axis < 3u; ++axis) {
        a.sequenceLow = 255u;
        a.axis = axis;
        a.flags = (axis == 1u) ? PROTOCOL_GYRO_SAT_X : 0u;
        a.rate = (int32_t)(-1000 * (int32_t)axis - 7);
        TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeGyroClassic(&tx, &a, &f));
        TEST_ASSERT_EQUAL_UINT8(8u, f.length);
        TEST_ASSERT_EQUAL_HEX8(0u, f.flags);
        TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeGyroClassic(&rx, &f, &out, &v));
        TEST_ASSERT_EQUAL_MEMORY(&a, &out, sizeof(a));
        TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolClassicAssemblerAdd(&as, &out, &block, &complete));
        TEST_ASSERT_EQUAL(axis == 2u, complete);
    }
    TEST_ASSERT_EQUAL_UINT32(255u, block.firstSequence);
    TEST_ASSERT_EQUAL_UINT8(1u, block.count);
    TEST_ASSERT_EQUAL_INT32(-2007, block.rate[0][2]);
    TEST_ASSERT_EQUAL_HEX8(PROTOCOL_GYRO_SAT_Y, block.flags[0]);
    /* next sample: low byte wraps to 0, full sequence 256; axes in any order */
    a.sequenceLow = 0u;
    a.flags = PROTOCOL_GYRO_FAULT;
    a.axis = 2u;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolClassicAssemblerAdd(&as, &a, &block, &complete));
    a.flags = 0u;
    a.axis = 0u;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolClassicAssemblerAdd(&as, &a, &block, &complete));
    a.axis = 1u;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolClassicAssemblerAdd(&as, &a, &block, &complete));
    TEST_ASSERT_TRUE(complete);
    TEST_ASSERT_EQUAL_UINT32(256u, block.firstSequence);
    TEST_ASSERT_EQUAL_HEX8(PROTOCOL_GYRO_FAULT, block.flags[0]);
    /* sample 257 loses its z frame: abandoned when 258 starts */
    a.sequenceLow = 1u;
    a.axis = 0u;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolClassicAssemblerAdd(&as, &a, &block, &complete));
    a.axis = 1u;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolClassicAssemblerAdd(&as, &a, &block, &complete));
    a.axis = 1u;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolClassicAssemblerAdd(&as, &a, &block, &complete));
    TEST_ASSERT_EQUAL_UINT32(1u, as.repeatedAxes);
    a.sequenceLow = 2u;
    for (axis = 0u; axis < 3u; ++axis) {
        a.axis = axis;
        TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolClassicAssemblerAdd(&as, &a, &block, &complete));
    }
    TEST_ASSERT_TRUE(complete);
    TEST_ASSERT_EQUAL_UINT32(258u, block.firstSequence);
    TEST_ASSERT_EQUAL_UINT32(1u, as.incompleteSamples);
    a.axis = 3u;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolEncodeGyroClassic(&tx, &a, &f));
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolClassicAssemblerAdd(&as, &a, &block, &complete));
}

void test_attitude_truth_end_of_run_round_trip(void)
{
    ProtocolAttitude a;
    ProtocolAttitude ao;
    ProtocolTruth t;
    ProtocolTruth to;
    ProtocolEndOfRun e;
    ProtocolEndOfRun eo;
    HalCanFrame f;
    ProtocolCounterCheck v;

    memset(&a, 0, sizeof(a));
    a.correctionMode = 1u;
    a.sampleIndex = 123456u;
    a.precession = -9000000000000000000LL;
    a.nutation = -2147483647 - 1;
    a.spin = 169646003293LL; /* 27 rev */
    a.flags = PROTOCOL_ATT_VALID | PROTOCOL_ATT_FINAL;
    a.health = PROTOCOL_HEALTH_DEGRADED;
    a.substitutedSamples = 65535u;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeAttitude(&tx, &a, &f));
    TEST_ASSERT_EQUAL_UINT8(32u, f.length);
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeAttitude(&rx, &f, &ao, &v));
    TEST_ASSERT_EQUAL_MEMORY(&a, &ao, sizeof(a));
    a.flags = 0x40u;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolEncodeAttitude(&tx, &a, &f));

    memset(&t, 0, sizeof(t));
    t.scenarioId = 20u;
    t.sampleIndex = 0xFFFFFFFFu;
    t.precession = 1;
    t.nutation = 8726646;
    t.spin = -1;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeTruth(&tx, &t, &f));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeTruth(&rx, &f, &to, &v));
    TEST_ASSERT_EQUAL_MEMORY(&t, &to, sizeof(t));

    e.reason = 1u;
    e.samplesSent = 60001u;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeEndOfRun(&tx, &e, &f));
    TEST_ASSERT_EQUAL_UINT8(8u, f.length);
    TEST_ASSERT_EQUAL_HEX8(0u, f.flags);
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeEndOfRun(&rx, &f, &eo, &v));
    TEST_ASSERT_EQUAL_UINT8(1u, eo.reason);
    TEST_ASSERT_EQUAL_UINT32(60001u, eo.samplesSent);
}

void test_status_round_trip(void)
{
    ProtocolStatusFrame s;
    ProtocolStatusFrame so;
    HalCanFrame f;
    ProtocolCounterCheck v;
    memset(&s, 0, sizeof(s));
    s.health = PROTOCOL_HEALTH_FAULT;
    s.uptimeMs = 0xFFFFFFFFu;
    s.samplesProcessed = 1u;
    s.crcErrors = 2u;
    s.frameErrors = 3u;
    s.counterErrors = 4u;
    s.lostSamples = 5u;
    s.duplicateSamples = 6u;
    s.outOfOrderSamples = 7u;
    s.saturations = 8u;
    s.gyroFaults = 9u;
    s.busErrors = 10u;
    s.rejectedCommands = 11u;
    s.libraryErrors = 12u;
    s.txErrors = 13u;
    s.lastCommand = PROTOCOL_CMD_CONFIGURE;
    s.lastCommandResult = PROTOCOL_CMD_RESULT_FAILED;
    s.busState = HAL_CAN_BUS_OFF;
    s.correctionMode = 1u;
    s.txErrorCounter = 255u;
    s.rxErrorCounter = 128u;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeStatus(&tx, &s, &f));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeStatus(&rx, &f, &so, &v));
    TEST_ASSERT_EQUAL_MEMORY(&s, &so, sizeof(s));
    s.lastCommand = 6u;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolEncodeStatus(&tx, &s, &f));
}

void test_every_command_round_trip(void)
{
    ProtocolCommand c[5];
    ProtocolCommand out;
    HalCanFrame f;
    ProtocolCounterCheck v;
    uint32_t i;

    memset(c, 0, sizeof(c));
    c[0].code = PROTOCOL_CMD_RESET;
    c[0].initialPrecession = -628318531;
    c[0].initialNutation = 314159264;
    c[0].initialSpin = 628318531;
    c[1].code = PROTOCOL_CMD_SET_CORRECTION;
    c[1].correctionMode = 1u;
    c[2].code = PROTOCOL_CMD_SET_OUTPUT_RATE;
    c[2].outputRateHz = 65535u;
    c[3].code = PROTOCOL_CMD_REQUEST_STATUS;
    c[4].code = PROTOCOL_CMD_CONFIGURE;
    c[4].sampleRateHz = 100000u;
    c[4].referenceNutation = 157079632;
    c[4].outputRateHz = 0u;
    c[4].correctionMode = 0u;
    for (i = 0u; i < 5u; ++i) {
        TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeCommand(&tx, &c[i], &f));
        TEST_ASSERT_EQUAL_UINT8(16u, f.length);
        TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeCommand(&rx, &f, &out, &v));
        TEST_ASSERT_EQUAL_MEMORY(&c[i], &out, sizeof(out));
        TEST_ASSERT_EQUAL(E2E_P05_CHECK_OK, v); /* 0 after 0xFF, then +1 each */
    }
}

void test_command_ranges(void)
{
    ProtocolCommand c;
    HalCanFrame f;
    memset(&c, 0, sizeof(c));
    c.code = PROTOCOL_CMD_RESET;
    c.initialNutation = 0;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolEncodeCommand(&tx, &c, &f));
    c.initialNutation = 314159265; /* π */
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolEncodeCommand(&tx, &c, &f));
    c.initialNutation = 1;
    c.initialSpin = 628318532; /* > 2π */
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolEncodeCommand(&tx, &c, &f));
    memset(&c, 0, sizeof(c));
    c.code = PROTOCOL_CMD_CONFIGURE;
    c.sampleRateHz = 0u;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolEncodeCommand(&tx, &c, &f));
    c.sampleRateHz = 100001u;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolEncodeCommand(&tx, &c, &f));
    c.sampleRateHz = 1000u;
    c.referenceNutation = -1;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolEncodeCommand(&tx, &c, &f));
    c.referenceNutation = 0;
    c.correctionMode = 2u; /* robust */
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeCommand(&tx, &c, &f));
    c.correctionMode = 3u;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolEncodeCommand(&tx, &c, &f));
    c.code = 0u;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolEncodeCommand(&tx, &c, &f));
    c.code = 6u;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolEncodeCommand(&tx, &c, &f));
}

void test_command_unused_bytes_must_be_zero(void)
{
    ProtocolCommand c;
    ProtocolCommand out;
    HalCanFrame f;
    ProtocolCounterCheck v;
    memset(&c, 0, sizeof(c));
    c.code = PROTOCOL_CMD_REQUEST_STATUS;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeCommand(&tx, &c, &f));
    f.data[15] = 1u;
    Reprotect(&f);
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolDecodeCommand(&rx, &f, &out, &v));
}

void test_rate_conversions(void)
{
    int32_t counts = 0;
    float radps = 0.0f;
    const double degToRad = 3.14159265358979323846 / 180.0;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolRateCountsFromRadps(100000.0 * degToRad, &counts));
    TEST_ASSERT_EQUAL_INT32(100000000, counts);
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolRateCountsFromRadps(-0.0014 * degToRad, &counts));
    TEST_ASSERT_EQUAL_INT32(-1, counts); /* rounded to nearest */
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolRateCountsFromRadps(0.0004 * degToRad, &counts));
    TEST_ASSERT_EQUAL_INT32(0, counts);
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE,
                      ProtocolRateCountsFromRadps(200000.0 * degToRad, &counts));
    TEST_ASSERT_EQUAL_INT32(PROTOCOL_RATE_MAX, counts); /* clamped */
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolRateCountsFromRadps(-1e9, &counts));
    TEST_ASSERT_EQUAL_INT32(PROTOCOL_RATE_MIN, counts);
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolRateCountsFromRadps(NAN, &counts));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolRateRadpsFromCounts(100000000, &radps));
    TEST_ASSERT_FLOAT_WITHIN(1e-3f, 1745.3293f, radps);
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_NULL_POINTER, ProtocolRateRadpsFromCounts(1, NULL));
}

void test_angle_conversions(void)
{
    struct {
        int32_t revolutions;
        float angle;
        float angleLow;
    } a; /* ConeattAngle_f32's fields */
    int64_t v64 = 0;
    int32_t v32 = 0;
    float f = 0.0f;
    a.revolutions = 27000;
    a.angle = 0.5f;
    a.angleLow = 0.0f;
    TEST_ASSERT_EQUAL(PROTOCOL_OK,
                      ProtocolAngle64FromParts(a.revolutions, a.angle, a.angleLow, &v64));
    /* 27000·2π·1e9 = 169,646,003,293,848.8 -> 169646003293849 (the nearest), + 0.5e9 */
    TEST_ASSERT_EQUAL_INT64(169646003293849LL + 500000000LL, v64);
    a.revolutions = -1;
    a.angle = 0.0f;
    TEST_ASSERT_EQUAL(PROTOCOL_OK,
                      ProtocolAngle64FromParts(a.revolutions, a.angle, a.angleLow, &v64));
    TEST_ASSERT_EQUAL_INT64(-6283185307LL, v64);
    a.revolutions = 1500000000;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE,
                      ProtocolAngle64FromParts(a.revolutions, a.angle, a.angleLow, &v64));
    a.revolutions = 0;
    a.angle = NAN;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE,
                      ProtocolAngle64FromParts(a.revolutions, a.angle, a.angleLow, &v64));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolAngle64FromRad(-1.5, &v64));
    TEST_ASSERT_EQUAL_INT64(-1500000000LL, v64);
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolAngle64FromRad(1e10, &v64));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolAngle32FromRad(0.0872664626, &v32));
    TEST_ASSERT_EQUAL_INT32(8726646, v32);
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolAngle32FromRad(22.0, &v32));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolRadFFromAngle32(314159265, &f));
    TEST_ASSERT_FLOAT_WITHIN(1e-6f, 3.14159265f, f);
}

void test_frame_info_and_null_pointers(void)
{
    uint32_t id = 0u;
    uint8_t length = 0u;
    uint16_t dataId = 0u;
    bool fd = false;
    HalCanFrame f;
    ProtocolCounterCheck v;
    ProtocolGyroBlock b;
    TEST_ASSERT_EQUAL(PROTOCOL_OK,
                      ProtocolFrameInfo(PROTOCOL_FRAME_STATUS, &id, &length, &dataId, &fd));
    TEST_ASSERT_EQUAL_HEX32(0x300u, id);
    TEST_ASSERT_EQUAL_UINT8(64u, length);
    TEST_ASSERT_EQUAL_HEX16(0xC300u, dataId);
    TEST_ASSERT_TRUE(fd);
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE,
                      ProtocolFrameInfo(PROTOCOL_FRAME_KIND_COUNT, &id, &length, &dataId, &fd));
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_NULL_POINTER, ProtocolEncodeGyroFd(&tx, NULL, &f));
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_NULL_POINTER, ProtocolDecodeGyroFd(&rx, &f, &b, NULL));
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_NULL_POINTER, ProtocolIdentify(NULL, NULL));
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_NULL_POINTER, ProtocolTxInitialise(NULL));
    (void)v;
}

/* ---- the flight path's float-only conversions against exact rounding ---------------------------
 * Expected values from x86 long double (64-bit mantissa): a float times 1e9 or 1e8 is exact there,
 * so llroundl of it is the correctly rounded count; value / 1e8 rounded once to float is the
 * nearest float (a double rounding would need the 64-bit quotient within 2^-40 of a tie). */
static uint32_t lcgState = 12345u;
static uint32_t Lcg(void)
{
    lcgState = lcgState * 1664525u + 1013904223u;
    return lcgState;
}
static float UniformF(float lo, float hi)
{
    return lo + (hi - lo) * ((float)(Lcg() >> 8) / 16777216.0f);
}

void test_angle64_from_parts_is_exactly_rounded(void)
{
    uint32_t i;
    for (i = 0u; i < 20000u; ++i) {
        const float angle = UniformF(-3.1415926f, 3.1415926f);
        const float low = (i % 3u == 0u) ? 0.0f : UniformF(-1e-7f, 1e-7f);
        const int32_t revs = (int32_t)(Lcg() % 2000001u) - 1000000;
        int64_t v = 0;
        /* revs·2π·1e9 = revs·6283185307 + revs·0.179586477 nrad: the fraction (units of 1e-9
         * nrad, exact) split into whole nrad (floor) and the rest in [0, 1), which joins the
         * angle before the one rounding to the nearest nrad (issue 11 item 7) */
        const long long fracUnits = (long long)revs * 179586477LL;
        const long double fracWhole = floorl((long double)fracUnits / 1e9L);
        const long double fracRest = ((long double)fracUnits - fracWhole * 1e9L) / 1e9L;
        const long long expect =
            revs * 6283185307LL + (long long)fracWhole +
            llroundl(((long double)angle + (long double)low) * 1e9L + fracRest);
        TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolAngle64FromParts(revs, angle, low, &v));
        TEST_ASSERT_EQUAL_INT64(expect, v);
    }
    {
        int64_t v = 0;
        TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolAngle64FromParts(0, 0.5f, 0.0f, &v));
        TEST_ASSERT_EQUAL_INT64(500000000LL, v);
        TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolAngle64FromParts(0, -0.5f, 0.0f, &v));
        TEST_ASSERT_EQUAL_INT64(-500000000LL, v);
        TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolAngle64FromParts(0, INFINITY, 0.0f, &v));
        TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolAngle64FromParts(0, 1001.0f, 0.0f, &v));
    }
}

void test_angle32_from_rad_f_is_exactly_rounded(void)
{
    uint32_t i;
    int32_t v = 0;
    for (i = 0u; i < 20000u; ++i) {
        const float rad = (i % 2u == 0u) ? UniformF(-21.47f, 21.47f) : UniformF(-0.01f, 0.01f);
        TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolAngle32FromRadF(rad, &v));
        TEST_ASSERT_EQUAL_INT32((int32_t)llroundl((long double)rad * 1e8L), v);
    }
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolAngle32FromRadF(21.47f, &v));
    TEST_ASSERT_EQUAL_INT32((int32_t)llroundl((long double)21.47f * 1e8L), v);
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolAngle32FromRadF(nextafterf(21.47f, 30.0f), &v));
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolAngle32FromRadF(NAN, &v));
    /* the double version agrees (the host tools use it) */
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE,
                      ProtocolAngle32FromRad((double)nextafterf(21.47f, 30.0f), &v));
}

void test_rad_f_from_angle32_is_the_nearest_float(void)
{
    static const int32_t edges[] = { 0,         1,         -1,        2,
                                     3,         5,         99999999,  100000000,
                                     100000001, INT32_MAX, INT32_MIN, INT32_MIN + 1,
                                     314159265, -314159265 };
    uint32_t i;
    float f = 1.0f;
    for (i = 0u; i < sizeof(edges) / sizeof(edges[0]); ++i) {
        TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolRadFFromAngle32(edges[i], &f));
        TEST_ASSERT_TRUE(f == (float)((long double)edges[i] / 1e8L));
    }
    for (i = 0u; i < 50000u; ++i) {
        const int32_t v = (int32_t)Lcg() >> (Lcg() % 31u);
        TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolRadFFromAngle32(v, &f));
        TEST_ASSERT_TRUE(f == (float)((long double)v / 1e8L));
    }
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_NULL_POINTER, ProtocolRadFFromAngle32(1, NULL));
}

/* Issue 11 item 7: slots past SampleCount are ignored (the DBC cannot say they must be 0, so a
 * DBC-conformant sender may fill them): the frame is accepted with only the used slots.
 * (Failed before: PROTOCOL_ERR_RANGE, 77 % of a DBC-random sender's frames refused.) */
void test_gyro_fd_unused_slots_ignored(void)
{
    ProtocolGyroBlock in = SampleBlock();
    ProtocolGyroBlock out;
    HalCanFrame f;
    ProtocolCounterCheck v = E2E_P05_CHECK_ERROR;
    uint32_t i;
    in.count = 2u;
    for (i = 2u; i < PROTOCOL_GYRO_FD_MAX_SAMPLES; ++i) {
        memset(in.rate[i], 0, sizeof(in.rate[i]));
        in.flags[i] = 0u;
    }
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeGyroFd(&tx, &in, &f));
    for (i = 32u; i < 63u; ++i) { /* bits 256..503: rates of slots 2..4, anything */
        f.data[i] = (uint8_t)(0xA5u ^ i);
    }
    f.data[9] = 0xFFu;                          /* bits 72..79: flags of slots 2 and 3 */
    f.data[10] = (uint8_t)(f.data[10] | 0x0Fu); /* bits 80..83: flags of slot 4 */
    Reprotect(&f);
    memset(&out, 0x5A, sizeof(out));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeGyroFd(&rx, &f, &out, &v));
    TEST_ASSERT_EQUAL_UINT8(2u, out.count);
    TEST_ASSERT_EQUAL_MEMORY(in.rate[0], out.rate[0], sizeof(out.rate[0]));
    TEST_ASSERT_EQUAL_MEMORY(in.rate[1], out.rate[1], sizeof(out.rate[1]));
    for (i = 2u; i < PROTOCOL_GYRO_FD_MAX_SAMPLES; ++i) {
        TEST_ASSERT_EQUAL_INT32(0, out.rate[i][0]);
        TEST_ASSERT_EQUAL_UINT8(0u, out.flags[i]);
    }
}
