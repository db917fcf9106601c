/*
 * test_fw_app.c — firmware/app.c against the mocked HAL (hal_can, hal_gyro): the step loop,
 * publishing at the configured rate, the heartbeat, read errors, saturation, faults, CAN send
 * busy/failure, library rejection of non-finite input, sample gaps (interpolated fills checked
 * against a reference library run), duplicates, out-of-order samples, resync, large gaps,
 * sequence wrap and the end of run.
 *
 * CMock runs with strict ordering: every HAL call of a step is expected in order. The tests use
 * now = 0 for every step (the only command poll is the first step's) unless they test time.
 */
#include <math.h>
#include <string.h>

#include "unity.h"

#include "mock_hal_can.h"
#include "mock_hal_gyro.h"

#include "app.h"
#include "fw_test_frames.h"
#include "fw_test_pools.h"

static App app;
static AppSettings cfg;

void setUp(void)
{
    cfg = appSettingsDefault;
    cfg.statusPeriodMs = 0u;
    cfg.commandPollPeriodUs = 1000000000u;
    FwPoolsReset();
    memset(&app, 0, sizeof(app));
}

void tearDown(void) {}

static void Init(void)
{
    TEST_ASSERT_EQUAL(APP_OK, AppInit(&app, &cfg, 0u));
}

static float RateX(uint32_t seq)
{
    return 10.0f + 0.001f * (float)(seq % 1000u);
}
static float RateY(uint32_t seq)
{
    return 0.2f * cosf(0.01f * (float)(seq % 1000u));
}
static float RateZ(uint32_t seq)
{
    return 0.2f * sinf(0.01f * (float)(seq % 1000u));
}

static void ExpectReadQuality(HalGyroStatus status, HalGyroQuality quality, uint32_t seq,
                              uint8_t satMask)
{
    HalGyroSample s;
    memset(&s, 0, sizeof(s));
    s.xRadps = RateX(seq);
    s.yRadps = RateY(seq);
    s.zRadps = RateZ(seq);
    s.sequence = seq;
    s.timestampUs = (uint64_t)seq * 1000u;
    s.saturatedMask = satMask;
    s.quality = quality;
    FwExpectSample(status, &s);
}

static void ExpectRead(HalGyroStatus status, uint32_t seq, uint8_t satMask)
{
    ExpectReadQuality(status, HAL_GYRO_QUALITY_OK, seq, satMask);
}

static void ExpectReadRates(uint32_t seq, float x, float y, float z)
{
    HalGyroSample s;
    memset(&s, 0, sizeof(s));
    s.xRadps = x;
    s.yRadps = y;
    s.zRadps = z;
    s.sequence = seq;
    FwExpectSample(HAL_GYRO_OK, &s);
}

static void ExpectNoCommand(void)
{
    HalCanReceive_ExpectAnyArgsAndReturn(HAL_CAN_NO_DATA);
}

static void ExpectCommandFrame(const HalCanFrame *frame)
{
    FwExpectCommandFrame(frame);
}

static void ExpectSend(HalCanStatus status)
{
    HalCanSend_ExpectAnyArgsAndReturn(status);
}

static void ExpectStatusFrame(const HalGyroDiagnostics *diag, const HalCanBusStatus *bus)
{
    FwExpectStatusFrame(diag, bus);
}

static void Step(void)
{
    TEST_ASSERT_EQUAL(APP_OK, AppStep(&app, 0u, 5u));
}

/* Feeds samples first..last (all OK) with the sends the 100 Hz / 1 kHz default implies:
 * an attitude frame at sample indices 0, 10, 20, ... The very first step also polls commands. */
static void FeedRun(uint32_t first, uint32_t last, bool firstStep)
{
    uint32_t seq;
    for (seq = first; seq <= last; ++seq) {
        if (firstStep && (seq == first)) {
            ExpectNoCommand();
        }
        ExpectRead(HAL_GYRO_OK, seq, 0u);
        if ((seq % 10u) == 0u) {
            ExpectSend(HAL_CAN_OK);
        }
        Step();
    }
}

static ProtocolAttitude LastAttitude(void)
{
    return SentAttitude(&app);
}

static ProtocolStatusFrame LastStatus(void)
{
    return SentStatus(&app);
}

/* ---- init --------------------------------------------------------------------------------- */
void test_init_rejects_bad_settings(void)
{
    AppSettings s;
    TEST_ASSERT_EQUAL(APP_ERR_NULL_POINTER, AppInit(NULL, &cfg, 0u));
    TEST_ASSERT_EQUAL(APP_ERR_NULL_POINTER, AppInit(&app, NULL, 0u));
    s = cfg;
    s.sampleRateHz = 0u;
    TEST_ASSERT_EQUAL(APP_ERR_SETTINGS, AppInit(&app, &s, 0u));
    s = cfg;
    s.outputRateHz = 501u; /* > fs/2 */
    TEST_ASSERT_EQUAL(APP_ERR_SETTINGS, AppInit(&app, &s, 0u));
    s = cfg;
    s.initialNutationRad = 0.0f;
    TEST_ASSERT_EQUAL(APP_ERR_SETTINGS, AppInit(&app, &s, 0u));
    s = cfg;
    s.initialSpinRad = NAN;
    TEST_ASSERT_EQUAL(APP_ERR_SETTINGS, AppInit(&app, &s, 0u));
    s = cfg;
    s.canChannel = HAL_CAN_MAX_CHANNELS;
    TEST_ASSERT_EQUAL(APP_ERR_SETTINGS, AppInit(&app, &s, 0u));
    s = cfg;
    s.maxCommandsPerPoll = 0u;
    TEST_ASSERT_EQUAL(APP_ERR_SETTINGS, AppInit(&app, &s, 0u));
    s = cfg;
    s.initialNutationRad = 1e-6f; /* below the library's nutation limit */
    TEST_ASSERT_EQUAL(APP_ERR_SETTINGS, AppInit(&app, &s, 0u));
    TEST_ASSERT_EQUAL(APP_ERR_NOT_INITIALISED, AppStep(&app, 0u, 0u));
}

/* ---- the loop ------------------------------------------------------------------------------ */
void test_publishes_initial_attitude_and_then_at_100hz(void)
{
    ProtocolAttitude a;
    AppCounters c;
    Init();
    FeedRun(0u, 0u, true);
    a = LastAttitude();
    TEST_ASSERT_EQUAL_UINT32(0u, a.sampleIndex);
    TEST_ASSERT_EQUAL_INT32(8726646, a.nutation); /* 5° initial */
    TEST_ASSERT_EQUAL_HEX8(PROTOCOL_ATT_VALID, a.flags);
    TEST_ASSERT_EQUAL_UINT8(CONEATT_CORRECTION_PAPER, a.correctionMode);
    FeedRun(1u, 30u, false);
    a = LastAttitude();
    TEST_ASSERT_EQUAL_UINT32(30u, a.sampleIndex);
    TEST_ASSERT_EQUAL(APP_OK, AppGetCounters(&app, &c));
    TEST_ASSERT_EQUAL_UINT32(31u, c.samplesReceived);
    TEST_ASSERT_EQUAL_UINT32(31u, c.samplesProcessed);
    TEST_ASSERT_EQUAL_UINT32(15u, c.attitudeUpdates);
    TEST_ASSERT_EQUAL_UINT32(4u, c.attitudeFrames);
    TEST_ASSERT_EQUAL_UINT32(0u, c.lostSamples + c.txErrors + c.libraryErrors);
}

void test_every_update_when_output_rate_zero(void)
{
    uint32_t seq;
    cfg.outputRateHz = 0u;
    Init();
    ExpectNoCommand();
    ExpectRead(HAL_GYRO_OK, 0u, 0u);
    ExpectSend(HAL_CAN_OK);
    Step();
    for (seq = 1u; seq <= 8u; ++seq) {
        ExpectRead(HAL_GYRO_OK, seq, 0u);
        if ((seq % 2u) == 0u) {
            ExpectSend(HAL_CAN_OK); /* every RK4 update: samples 2, 4, 6, 8 */
        }
        Step();
    }
    TEST_ASSERT_EQUAL_UINT32(8u, LastAttitude().sampleIndex);
    TEST_ASSERT_EQUAL_UINT32(5u, app.counters.attitudeFrames);
}

void test_no_data_polls_commands_when_idle(void)
{
    Init();
    ExpectNoCommand();
    ExpectRead(HAL_GYRO_NO_DATA, 0u, 0u);
    Step(); /* polled already at this time */
    ExpectRead(HAL_GYRO_NO_DATA, 0u, 0u);
    ExpectNoCommand(); /* idle at a new time: poll again */
    TEST_ASSERT_EQUAL(APP_OK, AppStep(&app, 7u, 5u));
    TEST_ASSERT_EQUAL_UINT32(0u, app.counters.samplesReceived);
}

void test_read_errors_are_counted(void)
{
    Init();
    ExpectNoCommand();
    ExpectRead(HAL_GYRO_ERR_TRANSPORT, 0u, 0u);
    Step();
    ExpectRead(HAL_GYRO_ERR_NOT_INITIALISED, 0u, 0u);
    Step();
    TEST_ASSERT_EQUAL_UINT32(2u, app.counters.gyroErrors);
    TEST_ASSERT_EQUAL_UINT32(0u, app.counters.samplesProcessed);
    /* reported in the status frame's GyroFaults */
    ExpectRead(HAL_GYRO_NO_DATA, 0u, 0u);
    app.statusRequested = true;
    ExpectStatusFrame(NULL, NULL);
    Step();
    TEST_ASSERT_EQUAL_UINT32(2u, LastStatus().gyroFaults);
    TEST_ASSERT_EQUAL_UINT8(PROTOCOL_HEALTH_WAITING, LastStatus().health);
}

void test_receive_error_on_command_channel_counted(void)
{
    Init();
    HalCanReceive_ExpectAnyArgsAndReturn(HAL_CAN_ERR_IO);
    ExpectRead(HAL_GYRO_NO_DATA, 0u, 0u);
    Step();
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.rxErrors);
}

void test_saturated_sample_is_used_counted_and_flagged(void)
{
    ProtocolAttitude a;
    Init();
    FeedRun(0u, 4u, true);
    ExpectReadQuality(HAL_GYRO_OK, HAL_GYRO_QUALITY_SATURATED, 5u, HAL_GYRO_AXIS_X);
    Step();
    FeedRun(6u, 10u, false);
    a = LastAttitude();
    TEST_ASSERT_EQUAL_UINT32(10u, a.sampleIndex);
    TEST_ASSERT_TRUE((a.flags & PROTOCOL_ATT_SATURATED) != 0u);
    TEST_ASSERT_TRUE((a.flags & PROTOCOL_ATT_VALID) != 0u);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.saturations);
    TEST_ASSERT_EQUAL_UINT32(11u, app.counters.samplesProcessed);
    /* flags are per frame: the next one is clean */
    FeedRun(11u, 20u, false);
    TEST_ASSERT_EQUAL_HEX8(PROTOCOL_ATT_VALID, LastAttitude().flags);
}

void test_fault_sample_is_substituted_not_lost(void)
{
    Init();
    FeedRun(0u, 0u, true);
    ExpectReadQuality(HAL_GYRO_OK, HAL_GYRO_QUALITY_FAULT, 1u, 0u);
    Step();
    ExpectRead(HAL_GYRO_OK, 2u, 0u);
    Step();
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.gyroFaults);
    TEST_ASSERT_EQUAL_UINT32(0u, app.counters.lostSamples);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.substitutedSamples);
    TEST_ASSERT_EQUAL_UINT32(3u, app.counters.samplesProcessed);
    TEST_ASSERT_EQUAL_UINT32(2u, app.sequencer.lastSequence);
}

void test_non_finite_sample_rejected_by_library_then_filled(void)
{
    Init();
    FeedRun(0u, 2u, true);
    ExpectReadRates(3u, NAN, 0.0f, 0.0f);
    Step();
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.libraryErrors);
    TEST_ASSERT_EQUAL_UINT32(2u, app.sequencer.lastSequence);
    ExpectRead(HAL_GYRO_OK, 4u, 0u);
    Step();
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.substitutedSamples);
    TEST_ASSERT_EQUAL_UINT32(0u, app.counters.lostSamples); /* it arrived, was just unusable */
    TEST_ASSERT_EQUAL_UINT32(5u, app.counters.samplesProcessed);
    ExpectReadRates(5u, 1e6f, 0.0f, 0.0f); /* above maxRateRadps */
    Step();
    TEST_ASSERT_EQUAL_UINT32(2u, app.counters.libraryErrors);
}

/* ---- transmit ------------------------------------------------------------------------------ */
void test_send_busy_is_counted_and_retried(void)
{
    Init();
    ExpectNoCommand();
    ExpectRead(HAL_GYRO_OK, 0u, 0u);
    ExpectSend(HAL_CAN_BUSY);
    Step();
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.txErrors);
    TEST_ASSERT_EQUAL_UINT32(0u, app.counters.attitudeFrames);
    ExpectSend(HAL_CAN_BUSY); /* retry: still busy, not counted again */
    ExpectRead(HAL_GYRO_OK, 1u, 0u);
    Step();
    ExpectSend(HAL_CAN_OK); /* retry succeeds */
    ExpectRead(HAL_GYRO_OK, 2u, 0u);
    Step();
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.txErrors);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.txRetries);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.attitudeFrames);
    TEST_ASSERT_EQUAL_UINT32(0u, LastAttitude().sampleIndex);
}

void test_send_busy_frame_superseded_by_newer(void)
{
    cfg.outputRateHz = 0u;
    Init();
    ExpectNoCommand();
    ExpectRead(HAL_GYRO_OK, 0u, 0u);
    ExpectSend(HAL_CAN_BUSY);
    Step();
    ExpectSend(HAL_CAN_BUSY); /* retry */
    ExpectRead(HAL_GYRO_OK, 1u, 0u);
    Step();
    ExpectSend(HAL_CAN_BUSY); /* retry */
    ExpectRead(HAL_GYRO_OK, 2u, 0u);
    ExpectSend(HAL_CAN_OK); /* new attitude replaces the queued one */
    Step();
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.txDropped);
    TEST_ASSERT_EQUAL_UINT32(2u, LastAttitude().sampleIndex);
    TEST_ASSERT_FALSE(app.pendingValid[0]);
}

void test_send_error_is_counted_not_queued(void)
{
    Init();
    ExpectNoCommand();
    ExpectRead(HAL_GYRO_OK, 0u, 0u);
    ExpectSend(HAL_CAN_ERR_BUS_OFF);
    Step();
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.txErrors);
    TEST_ASSERT_FALSE(app.pendingValid[0]);
}

/* ---- heartbeat ------------------------------------------------------------------------------- */
void test_heartbeat_period_and_counters_from_hal(void)
{
    HalGyroDiagnostics d;
    HalCanBusStatus b;
    ProtocolStatusFrame s;
    cfg.statusPeriodMs = 100u;
    Init();
    ExpectNoCommand();
    ExpectRead(HAL_GYRO_NO_DATA, 0u, 0u);
    TEST_ASSERT_EQUAL(APP_OK, AppStep(&app, 0u, 5u));
    ExpectRead(HAL_GYRO_NO_DATA, 0u, 0u);
    ExpectNoCommand();
    TEST_ASSERT_EQUAL(APP_OK, AppStep(&app, 99999u, 5u)); /* not yet */
    memset(&d, 0, sizeof(d));
    memset(&b, 0, sizeof(b));
    d.integrityErrors = 3u;
    d.lengthErrors = 4u;
    d.counterErrors = 5u;
    d.overruns = 6u;
    b.errorReports = 7u;
    b.rxOverflowDrops = 8u;
    b.busOffEvents = 1u;
    b.state = HAL_CAN_BUS_ERROR_PASSIVE;
    b.txErrorCounter = 130u;
    b.rxErrorCounter = 12u;
    ExpectRead(HAL_GYRO_NO_DATA, 0u, 0u);
    ExpectNoCommand();
    ExpectStatusFrame(&d, &b);
    TEST_ASSERT_EQUAL(APP_OK, AppStep(&app, 100000u, 5u));
    s = LastStatus();
    TEST_ASSERT_EQUAL_UINT32(100u, s.uptimeMs);
    TEST_ASSERT_EQUAL_UINT32(3u, s.crcErrors);
    TEST_ASSERT_EQUAL_UINT32(4u, s.frameErrors);
    TEST_ASSERT_EQUAL_UINT32(5u, s.counterErrors);
    TEST_ASSERT_EQUAL_UINT32(6u + 7u + 8u + 1u, s.busErrors);
    TEST_ASSERT_EQUAL_UINT8(HAL_CAN_BUS_ERROR_PASSIVE, s.busState);
    TEST_ASSERT_EQUAL_UINT8(130u, s.txErrorCounter);
    TEST_ASSERT_EQUAL_UINT8(12u, s.rxErrorCounter);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.statusFrames);
}

void test_status_hal_errors_are_counted(void)
{
    cfg.statusPeriodMs = 1u;
    Init();
    ExpectNoCommand();
    ExpectRead(HAL_GYRO_NO_DATA, 0u, 0u);
    HalGyroGetDiagnostics_ExpectAnyArgsAndReturn(HAL_GYRO_ERR_NOT_INITIALISED);
    HalCanGetBusStatus_ExpectAnyArgsAndReturn(HAL_CAN_ERR_NOT_OPEN);
    ExpectSend(HAL_CAN_OK);
    TEST_ASSERT_EQUAL(APP_OK, AppStep(&app, 1000u, 5u));
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.gyroErrors);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.rxErrors);
}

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

/* ---- end of run ---------------------------------------------------------------------------- */
void test_end_of_run_drains_then_publishes_final_frames(void)
{
    ProtocolTxState host;
    ProtocolEndOfRun eor;
    HalCanFrame f;
    ProtocolStatusFrame s;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolTxInit(&host));
    eor.reason = 0u;
    eor.samplesSent = 4u;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeEndOfRun(&host, &eor, &f));
    Init();
    ExpectCommandFrame(&f);
    ExpectNoCommand();
    ExpectRead(HAL_GYRO_OK, 0u, 0u); /* still queued: processed */
    ExpectSend(HAL_CAN_OK);
    Step();
    ExpectRead(HAL_GYRO_OK, 1u, 0u);
    Step();
    ExpectRead(HAL_GYRO_NO_DATA, 0u, 0u); /* drained: samples 2, 3 never came */
    ExpectSend(HAL_CAN_OK);
    ExpectStatusFrame(NULL, NULL);
    TEST_ASSERT_EQUAL(APP_FINISHED, AppStep(&app, 0u, 5u));
    TEST_ASSERT_TRUE((LastAttitude().flags & PROTOCOL_ATT_FINAL) != 0u);
    s = LastStatus();
    TEST_ASSERT_EQUAL_UINT32(2u, s.lostSamples);
    TEST_ASSERT_EQUAL_UINT32(2u, s.samplesProcessed);
    TEST_ASSERT_EQUAL(APP_FINISHED, AppStep(&app, 0u, 5u)); /* stays finished, no HAL calls */
}

void test_end_of_run_with_bad_crc_is_ignored_and_counted(void)
{
    ProtocolTxState host;
    ProtocolEndOfRun eor;
    HalCanFrame f;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolTxInit(&host));
    eor.reason = 0u;
    eor.samplesSent = 0u;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeEndOfRun(&host, &eor, &f));
    f.data[5] ^= 0x01u;
    Init();
    ExpectCommandFrame(&f);
    ExpectNoCommand();
    ExpectRead(HAL_GYRO_NO_DATA, 0u, 0u);
    Step();
    TEST_ASSERT_FALSE(app.endRequested);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.crcErrors);
}

void test_finish_on_signal_sends_final_frames(void)
{
    Init();
    FeedRun(0u, 3u, true);
    ExpectSend(HAL_CAN_OK);
    ExpectStatusFrame(NULL, NULL);
    TEST_ASSERT_EQUAL(APP_FINISHED, AppFinish(&app, 5000u));
    TEST_ASSERT_EQUAL_UINT32(2u, LastAttitude().sampleIndex);
    TEST_ASSERT_TRUE((LastAttitude().flags & PROTOCOL_ATT_FINAL) != 0u);
    TEST_ASSERT_EQUAL(APP_FINISHED, AppFinish(&app, 6000u)); /* idempotent */
}
