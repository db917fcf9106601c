/*
 * test_fw_edges.c — the paths of firmware/app.c and app_publish.c that the scenario tests
 * (test_fw_app.c, test_fw_commands.c) do not take: every settings limit on its own, every NULL /
 * uninitialised argument of the public API, counters saturating at 2^32 − 1 (and the Status
 * frame's sums of them), the uptime clamps, a queued frame whose retry fails for good, and a
 * library state that is lost (health FAULT, no attitude published, the mode read from the
 * settings). Against the mocked HAL (hal_can, hal_gyro), strict call order as in test_fw_app.c.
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

static void ExpectSample(uint32_t seq)
{
    HalGyroSample s;
    memset(&s, 0, sizeof(s));
    s.xRadps = 10.0f + 0.001f * (float)seq;
    s.yRadps = 0.2f;
    s.zRadps = -0.1f;
    s.sequence = seq;
    s.quality = HAL_GYRO_QUALITY_OK;
    FwExpectSample(HAL_GYRO_OK, &s);
}

/* AppInitialise, then the first step: the command poll, sample 0, the initial attitude frame. */
static void StartWithFirstSample(HalCanStatus firstSend)
{
    TEST_ASSERT_EQUAL(APP_OK, AppInitialise(&app, &cfg, 0u));
    HalCanReceive_ExpectAnyArgsAndReturn(HAL_CAN_NO_DATA);
    ExpectSample(0u);
    HalCanSend_ExpectAnyArgsAndReturn(firstSend);
    TEST_ASSERT_EQUAL(APP_OK, AppStep(&app, 0u, 5u));
}

static void Refused(const AppSettings *s)
{
    TEST_ASSERT_EQUAL(APP_ERR_SETTINGS, AppInitialise(&app, s, 0u));
}

/* ---- settings ------------------------------------------------------------------------------ */
void test_each_settings_limit_is_refused_on_its_own(void)
{
    AppSettings s;
    s = cfg;
    s.sampleRateHz = PROTOCOL_SAMPLE_RATE_MAX_HZ + 1u;
    Refused(&s);
    s = cfg;
    s.correction = (ConeattCorrection)7;
    Refused(&s);
    s = cfg;
    s.initialPrecessionRad = NAN;
    Refused(&s);
    s = cfg;
    s.initialNutationRad = INFINITY;
    Refused(&s);
    s = cfg;
    s.initialNutationRad = 3.14159265f; /* π */
    Refused(&s);
    s = cfg;
    s.referenceNutationRad = NAN;
    Refused(&s);
    s = cfg;
    s.referenceNutationRad = -0.01f;
    Refused(&s);
    s = cfg;
    s.referenceNutationRad = 1.57079633f; /* π/2 */
    Refused(&s);
    s = cfg;
    s.maxGapFillSamples = 100001u;
    Refused(&s);
    s = cfg;
    s.resyncAfterOutOfOrder = 0u;
    Refused(&s);
    s = cfg;
    s.maxCommandsPerPoll = 17u;
    Refused(&s);
    /* the edges that are allowed */
    s = cfg;
    s.sampleRateHz = PROTOCOL_SAMPLE_RATE_MAX_HZ;
    s.correction = CONEATT_CORRECTION_NONE;
    s.referenceNutationRad = 1.5f;
    s.maxGapFillSamples = 100000u;
    s.resyncAfterOutOfOrder = 1u;
    s.maxCommandsPerPoll = 16u;
    TEST_ASSERT_EQUAL(APP_OK, AppInitialise(&app, &s, 0u));
}

/* ---- the public API's arguments ------------------------------------------------------------ */
void test_null_and_uninitialised_arguments_are_refused(void)
{
    AppCounters c;
    ProtocolAttitude a;
    uint32_t rate = 7u;
    TEST_ASSERT_EQUAL(APP_ERR_NULL_POINTER, AppStep(NULL, 0u, 0u));
    TEST_ASSERT_EQUAL(APP_ERR_NULL_POINTER, AppFinish(NULL, 0u));
    TEST_ASSERT_EQUAL(APP_ERR_NOT_INITIALISED, AppFinish(&app, 0u));
    TEST_ASSERT_EQUAL(APP_ERR_NULL_POINTER, AppGetCounters(NULL, &c));
    TEST_ASSERT_EQUAL(APP_ERR_NULL_POINTER, AppGetCounters(&app, NULL));
    TEST_ASSERT_EQUAL(APP_ERR_NOT_INITIALISED, AppGetCounters(&app, &c));
    TEST_ASSERT_EQUAL(APP_ERR_NULL_POINTER, AppGetSampleRateHz(NULL, &rate));
    TEST_ASSERT_EQUAL(APP_ERR_NULL_POINTER, AppGetSampleRateHz(&app, NULL));
    TEST_ASSERT_EQUAL(APP_ERR_NOT_INITIALISED, AppGetSampleRateHz(&app, &rate));
    TEST_ASSERT_EQUAL_UINT32(7u, rate);
    TEST_ASSERT_EQUAL(APP_ERR_NULL_POINTER, AppGetAttitude(NULL, &a));
    TEST_ASSERT_EQUAL(APP_ERR_NULL_POINTER, AppGetAttitude(&app, NULL));
    TEST_ASSERT_EQUAL(APP_ERR_NOT_INITIALISED, AppGetAttitude(&app, &a));
    cfg.sampleRateHz = 2000u;
    TEST_ASSERT_EQUAL(APP_OK, AppInitialise(&app, &cfg, 0u));
    TEST_ASSERT_EQUAL(APP_OK, AppGetSampleRateHz(&app, &rate));
    TEST_ASSERT_EQUAL_UINT32(2000u, rate);
}

void test_status_names(void)
{
    TEST_ASSERT_EQUAL_STRING("ok", AppStatusName(APP_OK));
    TEST_ASSERT_EQUAL_STRING("null pointer", AppStatusName(APP_ERR_NULL_POINTER));
    TEST_ASSERT_EQUAL_STRING("finished", AppStatusName(APP_FINISHED));
    TEST_ASSERT_EQUAL_STRING("invalid settings", AppStatusName(APP_ERR_SETTINGS));
    TEST_ASSERT_EQUAL_STRING("not initialised", AppStatusName(APP_ERR_NOT_INITIALISED));
    TEST_ASSERT_EQUAL_STRING("unknown app status", AppStatusName((AppStatus)5));
}

/* ---- saturation ---------------------------------------------------------------------------- */
void test_counters_and_status_sums_saturate_at_their_end(void)
{
    HalGyroDiagnostics diag;
    ProtocolStatusFrame st;
    AppCounters c;
    StartWithFirstSample(HAL_CAN_OK);
    app.counters.samplesReceived = UINT32_MAX;
    app.counters.lostSamples = UINT32_MAX - 1u;
    app.counters.crcErrors = UINT32_MAX;
    app.counters.gyroFaults = UINT32_MAX - 2u;
    app.counters.gyroErrors = 3u;
    app.substitutedSincePublish = UINT16_MAX;
    /* samples 1..4 lost: 4 fills (no attitude frame due at 100 Hz before index 10) */
    ExpectSample(5u);
    TEST_ASSERT_EQUAL(APP_OK, AppStep(&app, 0u, 5u));
    TEST_ASSERT_EQUAL(APP_OK, AppGetCounters(&app, &c));
    TEST_ASSERT_EQUAL_UINT32(UINT32_MAX, c.samplesReceived);
    TEST_ASSERT_EQUAL_UINT32(UINT32_MAX, c.lostSamples); /* + 4 would wrap */
    TEST_ASSERT_EQUAL_UINT32(4u, c.substitutedSamples);
    TEST_ASSERT_EQUAL_UINT16(UINT16_MAX, app.substitutedSincePublish);
    /* the Status frame: crc = counter + gyro integrity errors, faults = faults + read errors */
    memset(&diag, 0, sizeof(diag));
    diag.integrityErrors = 5u;
    HalCanSend_ExpectAnyArgsAndReturn(HAL_CAN_OK); /* the final attitude */
    FwExpectStatusFrame(&diag, NULL);
    /* 5e12 µs after the start: 5e9 ms does not fit the 32-bit uptime */
    TEST_ASSERT_EQUAL(APP_FINISHED, AppFinish(&app, 5000000000000u));
    st = SentStatus(&app);
    TEST_ASSERT_EQUAL_UINT32(UINT32_MAX, st.crcErrors);
    TEST_ASSERT_EQUAL_UINT32(UINT32_MAX, st.gyroFaults);
    TEST_ASSERT_EQUAL_UINT32(UINT32_MAX, st.lostSamples);
    TEST_ASSERT_EQUAL_UINT32(UINT32_MAX, st.uptimeMs);
    TEST_ASSERT_EQUAL_UINT32(6u, st.samplesProcessed);
}

void test_uptime_is_zero_when_the_clock_is_before_the_start(void)
{
    ProtocolStatusFrame st;
    TEST_ASSERT_EQUAL(APP_OK, AppInitialise(&app, &cfg, 1000000u));
    HalCanSend_ExpectAnyArgsAndReturn(HAL_CAN_OK); /* the final attitude */
    FwExpectStatusFrame(NULL, NULL);
    TEST_ASSERT_EQUAL(APP_FINISHED, AppFinish(&app, 999u));
    st = SentStatus(&app);
    TEST_ASSERT_EQUAL_UINT32(0u, st.uptimeMs);
    TEST_ASSERT_EQUAL_UINT8(PROTOCOL_HEALTH_WAITING, st.health);
    /* finished: a second AppFinish sends nothing */
    TEST_ASSERT_EQUAL(APP_FINISHED, AppFinish(&app, 2000000u));
}

/* ---- sending ------------------------------------------------------------------------------- */
void test_a_queued_frame_whose_retry_fails_is_dropped(void)
{
    AppCounters c;
    StartWithFirstSample(HAL_CAN_BUSY); /* the initial attitude waits in its slot */
    TEST_ASSERT_TRUE(app.pendingValid[0]);
    HalCanSend_ExpectAnyArgsAndReturn(HAL_CAN_ERR_IO); /* the retry at the next step */
    ExpectSample(1u);
    TEST_ASSERT_EQUAL(APP_OK, AppStep(&app, 0u, 5u));
    TEST_ASSERT_FALSE(app.pendingValid[0]);
    TEST_ASSERT_EQUAL(APP_OK, AppGetCounters(&app, &c));
    TEST_ASSERT_EQUAL_UINT32(2u, c.txErrors); /* busy once, failed once */
    TEST_ASSERT_EQUAL_UINT32(0u, c.txRetries);
    TEST_ASSERT_EQUAL_UINT32(0u, c.attitudeFrames);
    /* nothing left to retry: the next step reads only */
    ExpectSample(2u);
    TEST_ASSERT_EQUAL(APP_OK, AppStep(&app, 0u, 5u));
    TEST_ASSERT_EQUAL(APP_OK, AppGetCounters(&app, &c));
    TEST_ASSERT_EQUAL_UINT32(2u, c.txErrors);
}

/* ---- a lost library state ------------------------------------------------------------------ */
void test_a_lost_library_state_is_a_fault_and_nothing_is_published(void)
{
    AppCounters c;
    ProtocolAttitude a;
    ProtocolStatusFrame st;
    cfg.correction = CONEATT_CORRECTION_NONE;
    StartWithFirstSample(HAL_CAN_OK);
    TEST_ASSERT_EQUAL(APP_OK, AppGetAttitude(&app, &a));
    TEST_ASSERT_EQUAL_HEX8(PROTOCOL_ATT_VALID, a.flags & PROTOCOL_ATT_VALID);
    memset(&app.library, 0, sizeof(app.library)); /* e.g. a memory fault: guard word gone */
    ExpectSample(1u);
    TEST_ASSERT_EQUAL(APP_OK, AppStep(&app, 0u, 5u));
    TEST_ASSERT_TRUE(app.libraryFault);
    TEST_ASSERT_EQUAL(APP_ERR_NOT_INITIALISED, AppGetAttitude(&app, &a));
    /* AppFinish: no attitude frame (it cannot be read), a Status frame saying FAULT */
    FwExpectStatusFrame(NULL, NULL);
    TEST_ASSERT_EQUAL(APP_FINISHED, AppFinish(&app, 0u));
    TEST_ASSERT_EQUAL(APP_OK, AppGetCounters(&app, &c));
    TEST_ASSERT_EQUAL_UINT32(2u, c.libraryErrors); /* the refused update, the final attitude */
    TEST_ASSERT_EQUAL_UINT32(1u, c.attitudeFrames);
    TEST_ASSERT_EQUAL_UINT32(1u, c.samplesProcessed);
    st = SentStatus(&app);
    TEST_ASSERT_EQUAL_UINT8(PROTOCOL_HEALTH_FAULT, st.health);
    TEST_ASSERT_EQUAL_UINT8(CONEATT_CORRECTION_NONE, st.correctionMode); /* from the settings */
    TEST_ASSERT_EQUAL_UINT32(2u, st.libraryErrors);
}
