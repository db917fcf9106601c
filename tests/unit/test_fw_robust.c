/*
 * test_fw_robust.c — the firmware in the robust correction mode (issue 17) against the mocked HAL:
 * CONFIGURE and SET_CORRECTION with mode 2 (before data at once, while running at the step
 * boundary, and back), mode 3 refused, the RobustStatus frame sent after each
 * Status frame while the mode in use is ROBUST (and never otherwise), its fields against the
 * library's own read-out, and the codec's float-only conversions (rounding, saturation, "none").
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
static ProtocolTxState host;
static uint64_t now;

void setUp(void)
{
    cfg = appSettingsDefault;
    cfg.statusPeriodMs = 0u;
    cfg.outputRateHz = 0u;
    cfg.commandPollPeriodUs = 1000u;
    FwPoolsReset();
    now = 0u;
    memset(&app, 0, sizeof(app));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolTxInitialise(&host));
    TEST_ASSERT_EQUAL(APP_OK, AppInitialise(&app, &cfg, 0u));
}

void tearDown(void) {}

/* A static cone: 20 rad/s spin, 0.3 rad/s radial rate turning at 0.02 rad per sample. */
static void ExpectRead(HalGyroStatus status, uint32_t seq)
{
    HalGyroSample s;
    memset(&s, 0, sizeof(s));
    s.xRadps = 20.0f;
    s.yRadps = 0.3f * cosf(0.02f * (float)seq);
    s.zRadps = 0.3f * sinf(0.02f * (float)seq);
    s.sequence = seq;
    FwExpectSample(status, &s);
}

static ProtocolCommand Cmd(uint8_t code)
{
    ProtocolCommand c;
    memset(&c, 0, sizeof(c));
    c.code = code;
    return c;
}

/* One step that delivers command c, then the Status answer (+ RobustStatus when robustAfter). */
static void StepWithCommand(const ProtocolCommand *c, bool robustAfter)
{
    HalCanFrame f;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeCommand(&host, c, &f));
    now += 1000u;
    FwExpectCommandFrame(&f);
    HalCanReceive_ExpectAnyArgsAndReturn(HAL_CAN_NO_DATA);
    ExpectRead(HAL_GYRO_NO_DATA, 0u);
    FwExpectStatusFrame(NULL, NULL);
    if (robustAfter) {
        HalCanSend_ExpectAnyArgsAndReturn(HAL_CAN_OK);
    }
    TEST_ASSERT_EQUAL(APP_OK, AppStep(&app, now, 5u));
}

/* The app with a test key (AuthCommand accepted), re-initialised. */
static const uint8_t testKey[APP_AUTH_KEY_BYTES] = { 7u, 6u, 5u, 4u, 3u, 2u, 1u, 0u,
                                                     7u, 6u, 5u, 4u, 3u, 2u, 1u, 0u };
static void WithTestKey(void)
{
    cfg.authEnabled = true;
    memcpy(cfg.authKey, testKey, sizeof(cfg.authKey));
    TEST_ASSERT_EQUAL(APP_OK, AppInitialise(&app, &cfg, 0u));
}

/* As StepWithCommand, the command sent as an AuthCommand with this freshness. */
static void StepWithAuthCommand(const ProtocolCommand *c, uint32_t freshness, bool robustAfter)
{
    ProtocolAuthCommand a;
    uint8_t data[PROTOCOL_AUTH_DATA_BYTES];
    uint8_t cmac[APP_AUTH_CMAC_BYTES];
    HalCanFrame f;
    a.command = *c;
    a.freshness = freshness;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolAuthData(c, freshness, data));
    TEST_ASSERT_TRUE(AppAuthCmac(testKey, data, sizeof(data), cmac));
    memcpy(a.mac, cmac, sizeof(a.mac));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeAuthCommand(&host, &a, &f));
    now += 1000u;
    FwExpectCommandFrame(&f);
    HalCanReceive_ExpectAnyArgsAndReturn(HAL_CAN_NO_DATA);
    ExpectRead(HAL_GYRO_NO_DATA, 0u);
    FwExpectStatusFrame(NULL, NULL);
    if (robustAfter) {
        HalCanSend_ExpectAnyArgsAndReturn(HAL_CAN_OK);
    }
    TEST_ASSERT_EQUAL(APP_OK, AppStep(&app, now, 5u));
}

/* Feeds samples first..last (no command polls; an attitude frame after every RK4 step). */
static void Feed(uint32_t first, uint32_t last)
{
    uint32_t seq;
    for (seq = first; seq <= last; ++seq) {
        ExpectRead(HAL_GYRO_OK, seq);
        if ((seq % 2u) == 0u) {
            HalCanSend_ExpectAnyArgsAndReturn(HAL_CAN_OK);
        }
        TEST_ASSERT_EQUAL(APP_OK, AppStep(&app, now, 5u));
    }
}

static ProtocolRobustStatus SentRobust(void)
{
    ProtocolRxState rx;
    ProtocolRobustStatus r;
    ProtocolCounterCheck v;
    TEST_ASSERT_EQUAL_UINT32(PROTOCOL_ID_ROBUST, app.lastSent[2].id);
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolRxInitialise(&rx));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeRobust(&rx, &app.lastSent[2], &r, &v));
    return r;
}

static void ConfigureRobust(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_CONFIGURE);
    c.sampleRateHz = 1000u;
    c.outputRateHz = 0u;
    c.correctionMode = 2u;
    StepWithCommand(&c, true);
    TEST_ASSERT_EQUAL_UINT8(PROTOCOL_CMD_CONFIGURE, SentStatus(&app).lastCommand);
    TEST_ASSERT_EQUAL_UINT8(PROTOCOL_CMD_RESULT_ACCEPTED, SentStatus(&app).lastCommandResult);
}

void test_configure_robust_runs_the_library_in_robust_and_sends_robust_status(void)
{
    ProtocolRobustStatus r;
    ConfigureRobust();
    TEST_ASSERT_EQUAL(CONEATT_CORRECTION_ROBUST, app.librarySettings.correction);
    TEST_ASSERT_EQUAL_UINT8(2u, SentStatus(&app).correctionMode);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.robustFrames);
    r = SentRobust();                      /* before any sample: nothing estimated */
    TEST_ASSERT_EQUAL_UINT8(0u, r.gate);   /* WARMUP */
    TEST_ASSERT_EQUAL_UINT8(0u, r.source); /* NONE */
    TEST_ASSERT_EQUAL_INT32(0, r.kApplied);
    TEST_ASSERT_EQUAL_UINT32(PROTOCOL_ROBUST_SIGMA_UNKNOWN, r.kStaticSigma);
    TEST_ASSERT_EQUAL_UINT32(0u, r.blocksCommitted);
    TEST_ASSERT_EQUAL_UINT32(0u, r.centreEstimates);
    TEST_ASSERT_EQUAL_INT32(0, r.radialOffsetY);
}

void test_robust_status_carries_the_library_read_out(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_REQUEST_STATUS);
    ConeattRobustEstimate_f32 e;
    ConeattAttitude_f32 att;
    ProtocolRobustStatus r;
    ConfigureRobust();
    Feed(0u, 120u); /* 0.12 s: the gate has judged its first 0.05 s blocks */
    StepWithCommand(&c, true);
    r = SentRobust();
    TEST_ASSERT_EQUAL(CONEATT_OK, ConeattGetRobustEstimate_f32(&app.library, &e));
    TEST_ASSERT_EQUAL(CONEATT_OK, ConeattGetAttitude_f32(&app.library, &att));
    TEST_ASSERT_EQUAL_UINT32(120u, att.sampleIndex);
    TEST_ASSERT_EQUAL_UINT32(att.sampleIndex, r.sampleIndex);
    TEST_ASSERT_NOT_EQUAL(0, (int)e.gate); /* past the warm-up: the frame must say so */
    TEST_ASSERT_EQUAL_UINT8((uint8_t)e.gate, r.gate);
    TEST_ASSERT_EQUAL_UINT8((uint8_t)e.source, r.source);
    TEST_ASSERT_EQUAL_UINT32(e.blocksCommitted, r.blocksCommitted);
    TEST_ASSERT_EQUAL_UINT32(e.centreEstimates, r.centreEstimates);
    TEST_ASSERT_INT32_WITHIN(1, (int32_t)lroundf(e.kApplied * 1e9f), r.kApplied);
    TEST_ASSERT_INT32_WITHIN(1, (int32_t)lroundf(e.kStatic * 1e9f), r.kStatic);
    TEST_ASSERT_INT32_WITHIN(1, (int32_t)lroundf(e.kCentre * 1e9f), r.kCentre);
    if (e.kStaticSigma >= 0.0f) {
        TEST_ASSERT_UINT32_WITHIN(1u, (uint32_t)lroundf(e.kStaticSigma * 1e9f), r.kStaticSigma);
    } else {
        TEST_ASSERT_EQUAL_UINT32(PROTOCOL_ROBUST_SIGMA_UNKNOWN, r.kStaticSigma);
    }
    TEST_ASSERT_EQUAL_UINT32(2u, app.counters.robustFrames);
}

void test_no_robust_status_outside_robust_mode(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_REQUEST_STATUS);
    StepWithCommand(&c, false); /* paper (the default): Status only (CMock: no other send) */
    TEST_ASSERT_EQUAL_UINT8(1u, SentStatus(&app).correctionMode);
    TEST_ASSERT_EQUAL_UINT32(0u, app.counters.robustFrames);
}

void test_set_correction_mode_3_is_refused(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_SET_CORRECTION);
    HalCanFrame f;
    uint16_t crc = 0u;
    c.correctionMode = 3u;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolEncodeCommand(&host, &c, &f));
    c.correctionMode = 0u;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeCommand(&host, &c, &f));
    f.data[4] = 3u; /* mode 3 with a good CRC */
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05ComputeCrc(f.data, f.length, 0xC0A0u, &crc));
    f.data[0] = (uint8_t)(crc & 0xFFu);
    f.data[1] = (uint8_t)(crc >> 8);
    now += 1000u;
    FwExpectCommandFrame(&f);
    HalCanReceive_ExpectAnyArgsAndReturn(HAL_CAN_NO_DATA);
    ExpectRead(HAL_GYRO_NO_DATA, 0u);
    FwExpectStatusFrame(NULL, NULL);
    TEST_ASSERT_EQUAL(APP_OK, AppStep(&app, now, 5u));
    TEST_ASSERT_EQUAL_UINT8(PROTOCOL_CMD_RESULT_REJECTED_RANGE, SentStatus(&app).lastCommandResult);
    TEST_ASSERT_EQUAL(CONEATT_CORRECTION_PAPER, app.librarySettings.correction);
}

/* ---- the codec's conversions (float only, the flight path's) ------------------------------- */
void test_scaled_counts_round_and_saturate(void)
{
    int32_t n = 7;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolScaledCountsFromF(1e-4f, PROTOCOL_ROBUST_K_COUNTS, &n));
    TEST_ASSERT_EQUAL_INT32(100000, n);
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolScaledCountsFromF(-2.5e-9f, 1e9f, &n));
    TEST_ASSERT_EQUAL_INT32(-3, n); /* half away from zero */
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolScaledCountsFromF(2.4e-9f, 1e9f, &n));
    TEST_ASSERT_EQUAL_INT32(2, n);
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolScaledCountsFromF(3.0f, 1e9f, &n));
    TEST_ASSERT_EQUAL_INT32(INT32_MAX, n);
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolScaledCountsFromF(-INFINITY, 1e9f, &n));
    TEST_ASSERT_EQUAL_INT32(-INT32_MAX, n);
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolScaledCountsFromF(NAN, 1e9f, &n));
    TEST_ASSERT_EQUAL_INT32(0, n);
    /* 5.5 °/s radial offset = 0.0959931 rad/s -> 5,500,000 counts of 1e-6 °/s */
    TEST_ASSERT_EQUAL(PROTOCOL_OK,
                      ProtocolScaledCountsFromF(0.0959931f, PROTOCOL_ROBUST_OFFSET_COUNTS, &n));
    TEST_ASSERT_INT32_WITHIN(2, 5500000, n);
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_NULL_POINTER, ProtocolScaledCountsFromF(1.0f, 1.0f, NULL));
}

void test_sigma_counts_none_and_saturation(void)
{
    uint32_t n = 7u;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolSigmaCountsFromF(2.5e-8f, 1e9f, &n));
    TEST_ASSERT_EQUAL_UINT32(25u, n);
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolSigmaCountsFromF(-1.0f, 1e9f, &n)); /* "none yet" */
    TEST_ASSERT_EQUAL_UINT32(PROTOCOL_ROBUST_SIGMA_UNKNOWN, n);
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolSigmaCountsFromF(NAN, 1e9f, &n));
    TEST_ASSERT_EQUAL_UINT32(PROTOCOL_ROBUST_SIGMA_UNKNOWN, n);
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolSigmaCountsFromF(10.0f, 1e9f, &n));
    TEST_ASSERT_EQUAL_UINT32(PROTOCOL_ROBUST_SIGMA_UNKNOWN - 1u, n); /* saturated, not "none" */
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_NULL_POINTER, ProtocolSigmaCountsFromF(1.0f, 1.0f, NULL));
}

void test_robust_frame_encoder_checks_its_fields(void)
{
    ProtocolRobustStatus r;
    HalCanFrame f;
    memset(&r, 0, sizeof(r));
    r.gate = 4u;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolEncodeRobust(&host, &r, &f));
    r.gate = 3u;
    r.source = 4u;
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_RANGE, ProtocolEncodeRobust(&host, &r, &f));
    TEST_ASSERT_EQUAL(PROTOCOL_ERR_NULL_POINTER, ProtocolEncodeRobust(NULL, &r, &f));
    r.source = 3u;
    r.kApplied = INT32_MIN;
    r.radialOffsetZ = -1;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeRobust(&host, &r, &f));
    TEST_ASSERT_EQUAL_UINT8(48u, f.length);
    TEST_ASSERT_EQUAL_HEX8(0x0Fu, f.data[3]);
    TEST_ASSERT_EQUAL_HEX8(0x80u, f.data[11]); /* KApplied's top byte: INT32_MIN */
    TEST_ASSERT_EQUAL_HEX8(0xFFu, f.data[47]); /* RadialOffsetZ = -1 */
}

/* ---- SET_CORRECTION into ROBUST (the library switches at its next step boundary) ------------ */
static void ExpectLibraryModes(ConeattCorrection current, ConeattCorrection next)
{
    ConeattCorrection c = (ConeattCorrection)9;
    ConeattCorrection n = (ConeattCorrection)9;
    TEST_ASSERT_EQUAL(CONEATT_OK, ConeattGetCorrection_f32(&app.library, &c, &n));
    TEST_ASSERT_EQUAL(current, c);
    TEST_ASSERT_EQUAL(next, n);
}

void test_set_correction_robust_before_data_applies_at_once(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_SET_CORRECTION);
    c.correctionMode = 2u;
    StepWithCommand(&c, true); /* the Status answer is in ROBUST already: RobustStatus follows */
    TEST_ASSERT_EQUAL_UINT8(PROTOCOL_CMD_RESULT_ACCEPTED, SentStatus(&app).lastCommandResult);
    ExpectLibraryModes(CONEATT_CORRECTION_ROBUST, CONEATT_CORRECTION_ROBUST);
    TEST_ASSERT_EQUAL_UINT8(2u, SentStatus(&app).correctionMode);
    TEST_ASSERT_EQUAL_UINT8(0u, SentRobust().gate);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.robustFrames);
    TEST_ASSERT_EQUAL_UINT32(0u, app.counters.libraryErrors);
}

/* In flight an unauthenticated SET_CORRECTION is refused (the flight-phase interlock, issue 11
 * item 6 (a)); the switch at the step boundary while running is the authenticated command's. */
void test_set_correction_robust_while_running_is_locked_unauthenticated(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_SET_CORRECTION);
    HalCanReceive_ExpectAnyArgsAndReturn(HAL_CAN_NO_DATA); /* the first step polls commands */
    Feed(0u, 10u);
    c.correctionMode = 2u;
    StepWithCommand(&c, false);
    TEST_ASSERT_EQUAL_UINT8(PROTOCOL_CMD_RESULT_REJECTED_LOCKED,
                            SentStatus(&app).lastCommandResult);
    ExpectLibraryModes(CONEATT_CORRECTION_PAPER, CONEATT_CORRECTION_PAPER);
    Feed(11u, 12u);
    TEST_ASSERT_EQUAL_UINT8(1u, SentAttitude(&app).correctionMode);
    TEST_ASSERT_EQUAL_UINT32(0u, app.counters.robustFrames);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.commandsLocked);
}

/* The switch into ROBUST while running, by an authenticated SET_CORRECTION (in flight a plain one
 * is locked, above). */
void test_set_correction_robust_while_running_switches_at_the_step_boundary(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_SET_CORRECTION);
    ProtocolCommand rq = Cmd(PROTOCOL_CMD_REQUEST_STATUS);
    ProtocolRobustStatus r;
    WithTestKey();
    HalCanReceive_ExpectAnyArgsAndReturn(HAL_CAN_NO_DATA); /* the first step polls commands */
    Feed(0u, 10u); /* paper; sample 10 is the start of the step 10..12 */
    c.correctionMode = 2u;
    StepWithAuthCommand(&c, 1u, false); /* accepted, pending: the answer is still in paper */
    TEST_ASSERT_EQUAL_UINT8(PROTOCOL_CMD_RESULT_ACCEPTED, SentStatus(&app).lastCommandResult);
    TEST_ASSERT_EQUAL_UINT8(1u, SentStatus(&app).correctionMode);
    ExpectLibraryModes(CONEATT_CORRECTION_PAPER, CONEATT_CORRECTION_ROBUST);
    TEST_ASSERT_EQUAL_UINT32(0u, app.counters.robustFrames);
    Feed(11u, 12u); /* boundary at sample 12: applied */
    ExpectLibraryModes(CONEATT_CORRECTION_ROBUST, CONEATT_CORRECTION_ROBUST);
    TEST_ASSERT_EQUAL_UINT8(2u, SentAttitude(&app).correctionMode);
    TEST_ASSERT_EQUAL_UINT32(12u, SentAttitude(&app).sampleIndex); /* indices carry on */
    StepWithCommand(&rq, true);
    r = SentRobust();
    TEST_ASSERT_EQUAL_UINT32(12u, r.sampleIndex);
    TEST_ASSERT_EQUAL_UINT8(0u, r.gate); /* fresh estimators from the boundary */
    TEST_ASSERT_EQUAL_UINT32(0u, r.blocksCommitted);
    Feed(13u, 140u); /* the estimators run: the gate judges its first blocks */
    StepWithCommand(&rq, true);
    r = SentRobust();
    TEST_ASSERT_EQUAL_UINT32(140u, r.sampleIndex);
    TEST_ASSERT_NOT_EQUAL(0u, r.gate);
    TEST_ASSERT_EQUAL_UINT32(0u, app.counters.libraryErrors);
    /* and back to none: pending (the step 140..142 has begun), so this answer still carries a
     * RobustStatus; none after the boundary */
    c.correctionMode = 0u;
    StepWithAuthCommand(&c, 2u, true);
    ExpectLibraryModes(CONEATT_CORRECTION_ROBUST, CONEATT_CORRECTION_NONE);
    Feed(141u, 142u);
    ExpectLibraryModes(CONEATT_CORRECTION_NONE, CONEATT_CORRECTION_NONE);
    StepWithCommand(&rq, false);
    TEST_ASSERT_EQUAL_UINT8(0u, SentStatus(&app).correctionMode);
    TEST_ASSERT_EQUAL_UINT32(3u, app.counters.robustFrames);
    TEST_ASSERT_EQUAL_UINT32(0u, app.counters.libraryErrors);
}
