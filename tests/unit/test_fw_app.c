/*
 * test_fw_app.c — firmware/app.c against the mocked HAL (hal_can, hal_gyro): the step loop,
 * publishing at the configured rate, the heartbeat, read errors, saturation, faults, CAN send
 * busy/failure, library rejection of non-finite input and the end of run. The sample sequence
 * (gaps, duplicates, order, wrap) is test_fw_app_gaps.c; the fixture is fw_app_fixture.h.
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
#include "fw_app_fixture.h"

void setUp(void)
{
    FwAppFixtureSetUp();
}

void tearDown(void) {}

/* ---- init --------------------------------------------------------------------------------- */
void test_init_rejects_bad_settings(void)
{
    AppSettings s;
    TEST_ASSERT_EQUAL(APP_ERR_NULL_POINTER, AppInitialise(NULL, &cfg, 0u));
    TEST_ASSERT_EQUAL(APP_ERR_NULL_POINTER, AppInitialise(&app, NULL, 0u));
    s = cfg;
    s.sampleRateHz = 0u;
    TEST_ASSERT_EQUAL(APP_ERR_SETTINGS, AppInitialise(&app, &s, 0u));
    s = cfg;
    s.outputRateHz = 501u; /* > fs/2 */
    TEST_ASSERT_EQUAL(APP_ERR_SETTINGS, AppInitialise(&app, &s, 0u));
    s = cfg;
    s.initialNutationRad = 0.0f;
    TEST_ASSERT_EQUAL(APP_ERR_SETTINGS, AppInitialise(&app, &s, 0u));
    s = cfg;
    s.initialSpinRad = NAN;
    TEST_ASSERT_EQUAL(APP_ERR_SETTINGS, AppInitialise(&app, &s, 0u));
    s = cfg;
    s.canChannel = HAL_CAN_MAX_CHANNELS;
    TEST_ASSERT_EQUAL(APP_ERR_SETTINGS, AppInitialise(&app, &s, 0u));
    s = cfg;
    s.maxCommandsPerPoll = 0u;
    TEST_ASSERT_EQUAL(APP_ERR_SETTINGS, AppInitialise(&app, &s, 0u));
    s = cfg;
    s.initialNutationRad = 1e-6f; /* below the library's nutation limit */
    TEST_ASSERT_EQUAL(APP_ERR_SETTINGS, AppInitialise(&app, &s, 0u));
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

/* ---- end of run ---------------------------------------------------------------------------- */
void test_end_of_run_drains_then_publishes_final_frames(void)
{
    ProtocolTxState host;
    ProtocolEndOfRun eor;
    HalCanFrame f;
    ProtocolStatusFrame s;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolTxInitialise(&host));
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
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolTxInitialise(&host));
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
