/*
 * test_fw_app_gaps.c — firmware/app.c against the mocked HAL: what the App does with the sample
 * sequence the gyro delivers: gaps (interpolated fills checked against a reference library run),
 * a fault inside a gap, duplicates, out-of-order samples, a swapped pair, resync after a restarted
 * stream, large gaps (flagged, not filled) and the sequence wrap. The policy alone is tested
 * without mocks by test_fw_sequencer.c; fixture: fw_app_fixture.h.
 */
#include <math.h>
#include <string.h>

#include "unity.h"

#include "mock_hal_can.h"
#include "mock_hal_gyro.h"

#include "app.h"
#include "fw_app_fixture.h"

void setUp(void)
{
    FwAppFixtureSetUp();
}

void tearDown(void) {}

/* ---- gaps, duplicates, order ---------------------------------------------------------------- */
void test_gap_is_filled_by_interpolation_with_the_right_time_step(void)
{
    ConeattState_f32 ref;
    ConeattAttitude_f32 got;
    ConeattAttitude_f32 want;
    ConeattVector3_f32 r;
    uint32_t seq;
    uint32_t j;

    Init();
    ref = app.library; /* same initial state */
    FeedRun(0u, 4u, true);
    for (seq = 0u; seq <= 4u; ++seq) {
        r.x = RateX(seq);
        r.y = RateY(seq);
        r.z = RateZ(seq);
        TEST_ASSERT_EQUAL(CONEATT_OK, ConeattUpdate_f32(&ref, &r));
    }
    /* samples 5, 6, 7 lost; 8 arrives */
    ExpectRead(HAL_GYRO_OK, 8u, 0u);
    Step();
    for (j = 1u; j <= 3u; ++j) {
        float t = (float)j / 4.0f;
        r.x = RateX(4u) + (RateX(8u) - RateX(4u)) * t;
        r.y = RateY(4u) + (RateY(8u) - RateY(4u)) * t;
        r.z = RateZ(4u) + (RateZ(8u) - RateZ(4u)) * t;
        TEST_ASSERT_EQUAL(CONEATT_OK, ConeattUpdate_f32(&ref, &r));
    }
    r.x = RateX(8u);
    r.y = RateY(8u);
    r.z = RateZ(8u);
    TEST_ASSERT_EQUAL(CONEATT_OK, ConeattUpdate_f32(&ref, &r));
    TEST_ASSERT_EQUAL(CONEATT_OK, ConeattGetAttitude_f32(&app.library, &got));
    TEST_ASSERT_EQUAL(CONEATT_OK, ConeattGetAttitude_f32(&ref, &want));
    TEST_ASSERT_EQUAL_UINT32(8u, got.sampleIndex); /* time base kept: index = sequence */
    TEST_ASSERT_EQUAL_MEMORY(&want, &got, sizeof(want));
    TEST_ASSERT_EQUAL_UINT32(3u, app.counters.lostSamples);
    TEST_ASSERT_EQUAL_UINT32(3u, app.counters.substitutedSamples);
    TEST_ASSERT_EQUAL_UINT32(9u, app.counters.samplesProcessed);
    /* the next attitude frame says so */
    ExpectRead(HAL_GYRO_OK, 9u, 0u);
    Step();
    ExpectRead(HAL_GYRO_OK, 10u, 0u);
    ExpectSend(HAL_CAN_OK);
    Step();
    TEST_ASSERT_TRUE((LastAttitude().flags & PROTOCOL_ATT_GAP_FILLED) != 0u);
    TEST_ASSERT_TRUE((LastAttitude().flags & PROTOCOL_ATT_VALID) != 0u);
    TEST_ASSERT_EQUAL_UINT16(3u, LastAttitude().substitutedSamples);
    TEST_ASSERT_EQUAL_UINT32(10u, LastAttitude().sampleIndex);
}

void test_duplicate_and_out_of_order_samples_dropped(void)
{
    ConeattState_f32 before;
    Init();
    FeedRun(0u, 5u, true);
    before = app.library;
    ExpectRead(HAL_GYRO_OK, 5u, 0u); /* duplicate */
    Step();
    ExpectRead(HAL_GYRO_OK, 3u, 0u); /* late */
    Step();
    TEST_ASSERT_EQUAL_MEMORY(&before, &app.library, sizeof(before));
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.duplicateSamples);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.outOfOrderSamples);
    TEST_ASSERT_EQUAL_UINT32(6u, app.counters.samplesProcessed);
    FeedRun(6u, 10u, false); /* the stream continues normally */
    TEST_ASSERT_EQUAL_UINT32(10u, LastAttitude().sampleIndex);
    TEST_ASSERT_EQUAL_UINT32(0u, app.counters.lostSamples);
    TEST_ASSERT_FALSE((LastAttitude().flags & PROTOCOL_ATT_GAP_FILLED) != 0u);
}

void test_swapped_pair_counts_one_fill_and_one_late(void)
{
    Init();
    FeedRun(0u, 3u, true);
    ExpectRead(HAL_GYRO_OK, 5u, 0u); /* 4 and 5 swapped on the bus */
    Step();
    ExpectRead(HAL_GYRO_OK, 4u, 0u);
    Step();
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.lostSamples); /* 4 was filled when 5 came */
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.substitutedSamples);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.outOfOrderSamples);
    TEST_ASSERT_EQUAL_UINT32(6u, app.counters.samplesProcessed);
}

/* Issue 11 item 4: a burst of old gyro frames replayed (here 20 samples, more than
 * resyncAfterOutOfOrder = 16) is reported (sequenceResyncs, LARGE_GAP flag) but never taken as a
 * restarted source: the stream goes on where it was, nothing is declared lost, the time base and
 * the attitude stay right. (Failed before: the replay was adopted, the real stream's samples after
 * it counted lost and the roll rewound for good.) */
void test_replayed_old_frames_do_not_resync(void)
{
    uint32_t i;
    ProtocolAttitude a;
    Init();
    FeedRun(0u, 40u, true);
    for (i = 0u; i < 20u; ++i) { /* samples 10..29 again */
        ExpectRead(HAL_GYRO_OK, 10u + i, 0u);
        Step();
    }
    TEST_ASSERT_EQUAL_UINT32(20u, app.counters.outOfOrderSamples);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.sequenceResyncs); /* reported once */
    TEST_ASSERT_EQUAL_UINT32(40u, app.sequencer.lastSequence);
    TEST_ASSERT_FALSE(app.timeBaseBroken);
    FeedRun(41u, 50u, false); /* the live stream continues */
    TEST_ASSERT_EQUAL_UINT32(0u, app.counters.lostSamples);
    TEST_ASSERT_EQUAL_UINT32(51u, app.counters.samplesProcessed);
    a = LastAttitude();
    TEST_ASSERT_EQUAL_UINT32(50u, a.sampleIndex);
    TEST_ASSERT_TRUE((a.flags & PROTOCOL_ATT_LARGE_GAP) != 0u); /* the replay is flagged */
}

void test_large_gap_is_flagged_not_filled(void)
{
    ProtocolAttitude a;
    cfg.maxGapFillSamples = 4u;
    cfg.resyncAfterOutOfOrder = 3u;
    Init();
    FeedRun(0u, 0u, true);
    ExpectRead(HAL_GYRO_OK, 6u, 0u); /* gap of 5 > 4: held until 3 in a row continue it */
    Step();
    ExpectRead(HAL_GYRO_OK, 7u, 0u);
    Step();
    TEST_ASSERT_EQUAL_UINT32(0u, app.counters.largeGaps);
    TEST_ASSERT_EQUAL_UINT32(2u, app.counters.outOfOrderSamples);
    ExpectRead(HAL_GYRO_OK, 8u, 0u); /* confirmed: 1..7 lost */
    Step();
    TEST_ASSERT_EQUAL_UINT32(7u, app.counters.lostSamples);
    TEST_ASSERT_EQUAL_UINT32(0u, app.counters.substitutedSamples);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.largeGaps);
    ExpectRead(HAL_GYRO_OK, 9u, 0u);
    Step();
    ExpectRead(HAL_GYRO_OK, 10u, 0u);
    Step();
    TEST_ASSERT_EQUAL(APP_OK, AppGetAttitude(&app, &a));
    TEST_ASSERT_TRUE((a.flags & PROTOCOL_ATT_LARGE_GAP) != 0u);
    TEST_ASSERT_FALSE((a.flags & PROTOCOL_ATT_VALID) != 0u);
    TEST_ASSERT_EQUAL_UINT8(PROTOCOL_HEALTH_FAULT, a.health);
}

void test_gap_with_a_fault_inside_is_not_double_counted(void)
{
    Init();
    FeedRun(0u, 0u, true);
    ExpectReadQuality(HAL_GYRO_OK, HAL_GYRO_QUALITY_FAULT, 2u, 0u); /* 1 lost, 2 faulty */
    Step();
    ExpectRead(HAL_GYRO_OK, 4u, 0u); /* 3 lost too */
    Step();
    TEST_ASSERT_EQUAL_UINT32(2u, app.counters.lostSamples); /* 1 and 3 */
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.gyroFaults);  /* 2 */
    TEST_ASSERT_EQUAL_UINT32(3u, app.counters.substitutedSamples);
    TEST_ASSERT_EQUAL_UINT32(5u, app.counters.samplesProcessed);
}

void test_sequence_wraps_without_loss(void)
{
    uint32_t i;
    Init();
    ExpectNoCommand();
    ExpectRead(HAL_GYRO_OK, 0xFFFFFFFEu, 0u); /* any first sequence is accepted */
    ExpectSend(HAL_CAN_OK);
    Step();
    for (i = 0u; i < 4u; ++i) {
        ExpectRead(HAL_GYRO_OK, 0xFFFFFFFFu + i, 0u);
        Step();
    }
    TEST_ASSERT_EQUAL_UINT32(2u, app.sequencer.lastSequence);
    TEST_ASSERT_EQUAL_UINT32(0u, app.counters.lostSamples + app.counters.outOfOrderSamples);
    TEST_ASSERT_EQUAL_UINT32(5u, app.counters.samplesProcessed);
}
