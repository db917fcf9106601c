/*
 * test_fw_commands.c — firmware/app.c command handling against the mocked HAL: every command
 * (RESET, SET_CORRECTION, SET_OUTPUT_RATE, REQUEST_STATUS, CONFIGURE), and rejection (counted,
 * never obeyed) of bad CRC, wrong length, wrong FD flag, unknown identifier, repeated or
 * out-of-sequence alive counter, out-of-range values, and valid values the library refuses.
 * Each command frame is answered by a Status frame (LastCommand/LastCommandResult).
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
    FwSettingsSetUp(&app, &cfg, 1000u);
    cfg.rejectAnswerPeriodMs = 0u; /* every rejection answered (rate limit: own test) */
    now = 0u;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolTxInitialise(&host));
    TEST_ASSERT_EQUAL(APP_OK, AppInitialise(&app, &cfg, 0u));
}

void tearDown(void) {}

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

static void ExpectFrame(const HalCanFrame *frame)
{
    FwExpectCommandFrame(frame);
}

static void ExpectNoCommand(void)
{
    HalCanReceive_ExpectAnyArgsAndReturn(HAL_CAN_NO_DATA);
}

static void ExpectStatusFrame(void)
{
    FwExpectStatusFrame(NULL, NULL);
}

static ProtocolStatusFrame LastStatus(void)
{
    return SentStatus(&app);
}

static ProtocolAttitude LastAttitude(void)
{
    return SentAttitude(&app);
}

/* One step at a fresh time that delivers `frame` (NULL: none) on the command poll, no gyro data,
 * and (if the frame is a command) the answering Status frame. */
static void StepWithCommand(const HalCanFrame *frame, bool expectStatus)
{
    now += 1000u;
    if (frame != NULL) {
        ExpectFrame(frame);
    }
    ExpectNoCommand();
    ExpectRead(HAL_GYRO_NO_DATA, 0u);
    if (expectStatus) {
        ExpectStatusFrame();
    }
    TEST_ASSERT_EQUAL(APP_OK, AppStep(&app, now, 5u));
}

static HalCanFrame Encode(const ProtocolCommand *cmd)
{
    HalCanFrame f;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeCommand(&host, cmd, &f));
    return f;
}

static ProtocolCommand Cmd(uint8_t code)
{
    ProtocolCommand c;
    memset(&c, 0, sizeof(c));
    c.code = code;
    return c;
}

static HalCanFrame EncodeCmd(uint8_t code)
{
    ProtocolCommand c = Cmd(code);
    return Encode(&c);
}

/* Feeds samples first..last at the current time (no command polls), expecting an attitude frame
 * whenever the attitude index hits a multiple of `every` (0: never). */
static void Feed(uint32_t first, uint32_t last, uint32_t every, uint32_t indexOffset)
{
    uint32_t seq;
    for (seq = first; seq <= last; ++seq) {
        uint32_t idx = seq - indexOffset;
        ExpectRead(HAL_GYRO_OK, seq);
        if ((every > 0u) && ((idx % every) == 0u) && ((idx % 2u) == 0u)) {
            HalCanSend_ExpectAnyArgsAndReturn(HAL_CAN_OK);
        }
        TEST_ASSERT_EQUAL(APP_OK, AppStep(&app, now, 5u));
    }
}

static void AssertResult(uint8_t code, ProtocolCommandResult result)
{
    ProtocolStatusFrame s = LastStatus();
    TEST_ASSERT_EQUAL_UINT8(code, s.lastCommand);
    TEST_ASSERT_EQUAL_UINT8(result, s.lastCommandResult);
}

/* ---- each command -------------------------------------------------------------------------- */
void test_request_status_answers_with_a_status_frame(void)
{
    HalCanFrame f = EncodeCmd(PROTOCOL_CMD_REQUEST_STATUS);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_REQUEST_STATUS, PROTOCOL_CMD_RESULT_ACCEPTED);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.commandsAccepted);
    TEST_ASSERT_EQUAL_UINT32(0u, LastStatus().rejectedCommands);
}

void test_reset_sets_the_initial_attitude(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_RESET);
    HalCanFrame f;
    ProtocolAttitude a;
    c.initialPrecession = 100000000; /* 1 rad */
    c.initialNutation = 20000000;    /* 0.2 rad */
    c.initialSpin = -300000000;      /* -3 rad */
    f = Encode(&c);
    StepWithCommand(&f, true); /* before the first sample: allowed */
    AssertResult(PROTOCOL_CMD_RESET, PROTOCOL_CMD_RESULT_ACCEPTED);
    Feed(0u, 0u, 10u, 0u); /* the stream starts at sequence 0 */
    a = LastAttitude();
    TEST_ASSERT_EQUAL_UINT32(0u, a.sampleIndex);
    TEST_ASSERT_INT64_WITHIN(100, 1000000000LL, a.precession);
    TEST_ASSERT_INT32_WITHIN(10, 20000000, a.nutation);
    TEST_ASSERT_INT64_WITHIN(300, -3000000000LL, a.spin);
    TEST_ASSERT_EQUAL_UINT32(0u, app.counters.outOfOrderSamples);
}

void test_reset_the_library_refuses_is_failed_and_not_applied(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_RESET);
    HalCanFrame f;
    ConeattState_f32 before = app.library;
    c.initialNutation = 1; /* 1e-8 rad: inside (0, π), below the limit */
    f = Encode(&c);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_RESET, PROTOCOL_CMD_RESULT_FAILED);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.commandsFailed);
    TEST_ASSERT_EQUAL_UINT32(1u, LastStatus().rejectedCommands);
    TEST_ASSERT_EQUAL_MEMORY(&before, &app.library, sizeof(before));
}

void test_set_output_rate(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_SET_OUTPUT_RATE);
    HalCanFrame f;
    c.outputRateHz = 250u; /* every 4th sample */
    f = Encode(&c);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_ACCEPTED);
    Feed(0u, 12u, 4u, 0u);
    TEST_ASSERT_EQUAL_UINT32(4u, app.counters.attitudeFrames); /* 0, 4, 8, 12 */
    c.outputRateHz = 501u;                                     /* > fs/2: out of range */
    f = Encode(&c);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_REJECTED_RANGE);
    TEST_ASSERT_EQUAL_UINT16(250u, app.settings.outputRateHz);
    c.outputRateHz = 0u; /* every update */
    f = Encode(&c);
    StepWithCommand(&f, true);
    Feed(13u, 16u, 2u, 0u);
    TEST_ASSERT_EQUAL_UINT32(6u, app.counters.attitudeFrames); /* + 14, 16 */
}

/* The library's mode of the step in progress and from its next step boundary on. */
static void ExpectLibraryModes(ConeattCorrection current, ConeattCorrection next)
{
    ConeattCorrection c = (ConeattCorrection)9;
    ConeattCorrection n = (ConeattCorrection)9;
    TEST_ASSERT_EQUAL(CONEATT_OK, ConeattGetCorrection_f32(&app.library, &c, &n));
    TEST_ASSERT_EQUAL(current, c);
    TEST_ASSERT_EQUAL(next, n);
}

void test_set_correction_before_data_applies_at_once(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_SET_CORRECTION);
    HalCanFrame f;
    c.correctionMode = 0u;
    f = Encode(&c);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_CORRECTION, PROTOCOL_CMD_RESULT_ACCEPTED);
    ExpectLibraryModes(CONEATT_CORRECTION_NONE, CONEATT_CORRECTION_NONE);
    TEST_ASSERT_EQUAL_UINT8(0u, LastStatus().correctionMode);
}

void test_status_frame_carries_the_protocol_version(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_REQUEST_STATUS);
    HalCanFrame f = Encode(&c);
    StepWithCommand(&f, true);
    TEST_ASSERT_EQUAL_UINT8(3u, PROTOCOL_VERSION);
    TEST_ASSERT_EQUAL_UINT8(PROTOCOL_VERSION, LastStatus().protocolVersion);
}

/* Issue 11 item 6 (a): the flight-phase interlock. Once a sample was used, RESET, CONFIGURE and
 * SET_CORRECTION are refused (REJECTED_LOCKED, counted) and change nothing; SET_OUTPUT_RATE and
 * REQUEST_STATUS still work. (Failed before: the RESET re-initialised the attitude in flight.) */
void test_reset_configure_set_correction_locked_in_flight(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_RESET);
    HalCanFrame f;
    ConeattState_f32 before;
    AppSettings settingsBefore;
    now = 0u;
    ExpectNoCommand();
    Feed(0u, 12u, 10u, 0u); /* in flight */
    before = app.library;
    settingsBefore = app.settings;
    c.initialNutation = 20000000;
    f = Encode(&c);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_RESET, PROTOCOL_CMD_RESULT_REJECTED_LOCKED);
    c = Cmd(PROTOCOL_CMD_CONFIGURE);
    c.sampleRateHz = 2000u;
    c.outputRateHz = 100u;
    f = Encode(&c);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_CONFIGURE, PROTOCOL_CMD_RESULT_REJECTED_LOCKED);
    c = Cmd(PROTOCOL_CMD_SET_CORRECTION);
    c.correctionMode = 0u;
    f = Encode(&c);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_CORRECTION, PROTOCOL_CMD_RESULT_REJECTED_LOCKED);
    TEST_ASSERT_EQUAL_MEMORY(&before, &app.library, sizeof(before));
    TEST_ASSERT_EQUAL_MEMORY(&settingsBefore, &app.settings, sizeof(settingsBefore));
    ExpectLibraryModes(CONEATT_CORRECTION_PAPER, CONEATT_CORRECTION_PAPER);
    TEST_ASSERT_EQUAL_UINT32(3u, app.counters.commandsLocked);
    TEST_ASSERT_EQUAL_UINT32(3u, LastStatus().rejectedCommands);
    c = Cmd(PROTOCOL_CMD_SET_OUTPUT_RATE); /* not locked */
    c.outputRateHz = 50u;
    f = Encode(&c);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_ACCEPTED);
    Feed(13u, 14u, 0u, 0u); /* the stream goes on, indices continue */
    TEST_ASSERT_EQUAL_UINT32(15u, app.counters.samplesProcessed);
}

/* The mode switch at a step boundary stays in the code for authenticated commands (not yet on
 * this bus); in flight an unauthenticated SET_CORRECTION is locked (above). */
void test_set_correction_while_running_is_locked(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_SET_CORRECTION);
    HalCanFrame f;
    ProtocolAttitude a;
    ProtocolAttitude b;
    ConeattState_f32 ref;
    ConeattAttitude_f32 refAtt;
    uint32_t seq;

    cfg.outputRateHz = 0u;
    TEST_ASSERT_EQUAL(APP_OK, AppInitialise(&app, &cfg, 0u));
    ref = app.library;
    now = 0u;
    ExpectNoCommand();
    Feed(0u, 10u, 2u, 0u);
    a = LastAttitude();
    TEST_ASSERT_EQUAL_UINT32(10u, a.sampleIndex);
    c.correctionMode = 0u;
    f = Encode(&c);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_CORRECTION, PROTOCOL_CMD_RESULT_REJECTED_LOCKED);
    ExpectLibraryModes(CONEATT_CORRECTION_PAPER, CONEATT_CORRECTION_PAPER);
    Feed(11u, 12u, 2u, 0u);
    ExpectLibraryModes(CONEATT_CORRECTION_PAPER, CONEATT_CORRECTION_PAPER);
    b = LastAttitude();
    TEST_ASSERT_EQUAL_UINT32(12u, b.sampleIndex);
    TEST_ASSERT_EQUAL_UINT8(1u, b.correctionMode);
    /* the attitude equals an uninterrupted run's (same samples, same mode) */
    for (seq = 0u; seq <= 12u; ++seq) {
        ConeattVector3_f32 r;
        r.x = 20.0f;
        r.y = 0.3f * cosf(0.02f * (float)seq);
        r.z = 0.3f * sinf(0.02f * (float)seq);
        TEST_ASSERT_EQUAL(CONEATT_OK, ConeattUpdate_f32(&ref, &r));
    }
    TEST_ASSERT_EQUAL(CONEATT_OK, ConeattGetAttitude_f32(&ref, &refAtt));
    {
        int64_t spin = 0;
        int64_t prec = 0;
        TEST_ASSERT_EQUAL(PROTOCOL_OK,
                          ProtocolAngle64FromParts(refAtt.spin.revolutions, refAtt.spin.angle,
                                                   refAtt.spin.angleLow, &spin));
        TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolAngle64FromParts(refAtt.precession.revolutions,
                                                                refAtt.precession.angle,
                                                                refAtt.precession.angleLow, &prec));
        TEST_ASSERT_INT64_WITHIN(1000, spin, b.spin);
        TEST_ASSERT_INT64_WITHIN(1000, prec, b.precession);
    }
    Feed(13u, 16u, 2u, 0u); /* sample indices continue */
    TEST_ASSERT_EQUAL_UINT32(16u, LastAttitude().sampleIndex);
}

void test_configure_changes_rate_and_restarts(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_CONFIGURE);
    HalCanFrame f;
    c.sampleRateHz = 2000u;
    c.outputRateHz = 100u; /* every 20th sample */
    c.correctionMode = 0u;
    c.referenceNutation = 0;
    f = Encode(&c);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_CONFIGURE, PROTOCOL_CMD_RESULT_ACCEPTED);
    TEST_ASSERT_EQUAL_FLOAT(2000.0f, app.librarySettings.sampleRateHz);
    TEST_ASSERT_EQUAL(CONEATT_CORRECTION_NONE, app.librarySettings.correction);
    TEST_ASSERT_EQUAL_FLOAT(app.settings.initialNutationRad,
                            app.librarySettings.referenceNutationRad);
    c.outputRateHz = 1001u; /* > fs/2 */
    f = Encode(&c);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_CONFIGURE, PROTOCOL_CMD_RESULT_REJECTED_RANGE);
    c.outputRateHz = 100u;
    c.referenceNutation = 17453293; /* 10° reference */
    c.correctionMode = 1u;
    f = Encode(&c);
    StepWithCommand(&f, true); /* still before the first sample */
    AssertResult(PROTOCOL_CMD_CONFIGURE, PROTOCOL_CMD_RESULT_ACCEPTED);
    TEST_ASSERT_FLOAT_WITHIN(1e-6f, 0.17453293f, app.librarySettings.referenceNutationRad);
    Feed(0u, 40u, 20u, 0u);
    TEST_ASSERT_EQUAL_UINT32(3u, app.counters.attitudeFrames); /* 0, 20, 40 */
}

/* ---- rejection ----------------------------------------------------------------------------- */
void test_bad_crc_command_is_rejected_not_obeyed(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_SET_OUTPUT_RATE);
    HalCanFrame f;
    c.outputRateHz = 10u;
    f = Encode(&c);
    f.data[4] ^= 0x04u; /* 10 -> 14 Hz, CRC now wrong */
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_NONE, PROTOCOL_CMD_RESULT_REJECTED_FRAME);
    TEST_ASSERT_EQUAL_UINT16(100u, app.settings.outputRateHz);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.crcErrors);
    TEST_ASSERT_EQUAL_UINT32(1u, LastStatus().crcErrors);
    TEST_ASSERT_EQUAL_UINT32(1u, LastStatus().rejectedCommands);
}

void test_wrong_length_and_format_rejected(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_SET_OUTPUT_RATE);
    HalCanFrame f;
    HalCanFrame g;
    c.outputRateHz = 10u;
    f = Encode(&c);
    g = f;
    g.length = 12u;
    StepWithCommand(&g, true);
    AssertResult(PROTOCOL_CMD_NONE, PROTOCOL_CMD_RESULT_REJECTED_FRAME);
    g = f;
    g.flags = 0u; /* sent as classic CAN */
    g.length = 8u;
    StepWithCommand(&g, true);
    TEST_ASSERT_EQUAL_UINT32(2u, app.counters.frameErrors);
    TEST_ASSERT_EQUAL_UINT32(2u, app.counters.commandsRejected);
    TEST_ASSERT_EQUAL_UINT16(100u, app.settings.outputRateHz);
    StepWithCommand(&f, true); /* the intact frame is then accepted */
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_ACCEPTED);
    TEST_ASSERT_EQUAL_UINT16(10u, app.settings.outputRateHz);
}

void test_unknown_and_foreign_ids_are_counted(void)
{
    HalCanFrame f;
    ProtocolTruth t;
    memset(&f, 0, sizeof(f));
    f.id = 0x123u;
    f.length = 8u;
    StepWithCommand(&f, false); /* no status: not a command */
    f.flags = HAL_CAN_FLAG_EXTENDED;
    f.id = PROTOCOL_ID_COMMAND;
    StepWithCommand(&f, false);
    memset(&t, 0, sizeof(t));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeTruth(&host, &t, &f));
    StepWithCommand(&f, false); /* a coneatt frame, but not ours */
    TEST_ASSERT_EQUAL_UINT32(3u, app.counters.frameErrors);
    TEST_ASSERT_EQUAL_UINT32(0u, app.counters.commandsRejected + app.counters.commandsAccepted);
}

void test_repeated_counter_is_rejected(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_SET_OUTPUT_RATE);
    HalCanFrame f;
    HalCanFrame g;
    c.outputRateHz = 20u;
    f = Encode(&c);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_ACCEPTED);
    c.outputRateHz = 30u;
    host.counters[PROTOCOL_FRAME_COMMAND].counter = f.data[2]; /* same counter again */
    g = Encode(&c);
    StepWithCommand(&g, true);
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_REJECTED_COUNTER);
    TEST_ASSERT_EQUAL_UINT16(20u, app.settings.outputRateHz);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.counterErrors);
    StepWithCommand(&f, true); /* a replay of the first one too */
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_REJECTED_COUNTER);
}

void test_counter_jump_small_accepted_large_rejected(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_SET_OUTPUT_RATE);
    HalCanFrame f;
    c.outputRateHz = 20u;
    f = Encode(&c);
    StepWithCommand(&f, true);
    host.counters[PROTOCOL_FRAME_COMMAND].counter = (uint8_t)(f.data[2] + 3u); /* 2 lost */
    c.outputRateHz = 40u;
    f = Encode(&c);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_ACCEPTED);
    TEST_ASSERT_EQUAL_UINT16(40u, app.settings.outputRateHz);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.counterErrors);
    host.counters[PROTOCOL_FRAME_COMMAND].counter = (uint8_t)(f.data[2] + 10u); /* far jump */
    c.outputRateHz = 50u;
    f = Encode(&c);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_REJECTED_COUNTER);
    TEST_ASSERT_EQUAL_UINT16(40u, app.settings.outputRateHz);
    f = Encode(&c); /* the sender's next one is in sequence */
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_ACCEPTED);
}

void test_out_of_range_value_with_good_crc_rejected(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_SET_CORRECTION);
    HalCanFrame f;
    uint16_t crc = 0u;
    c.correctionMode = 0u;
    f = Encode(&c);
    f.data[4] = 7u; /* mode 7 */
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05ComputeCrc(f.data, f.length, 0xC0A0u, &crc));
    f.data[0] = (uint8_t)(crc & 0xFFu);
    f.data[1] = (uint8_t)(crc >> 8);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_CORRECTION, PROTOCOL_CMD_RESULT_REJECTED_RANGE);
    TEST_ASSERT_EQUAL(CONEATT_CORRECTION_PAPER, app.librarySettings.correction);
    f.data[2] = (uint8_t)(f.data[2] + 1u); /* the next counter (the first one was taken) */
    f.data[3] = 9u;                        /* unknown command code */
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05ComputeCrc(f.data, f.length, 0xC0A0u, &crc));
    f.data[0] = (uint8_t)(crc & 0xFFu);
    f.data[1] = (uint8_t)(crc >> 8);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_NONE, PROTOCOL_CMD_RESULT_REJECTED_RANGE);
    TEST_ASSERT_EQUAL_UINT32(2u, app.counters.commandsRejected);
}

void test_command_polls_are_bounded_per_step(void)
{
    HalCanFrame f;
    uint32_t i;
    now += 1000u;
    for (i = 0u; i < 4u; ++i) { /* maxCommandsPerPoll = 4, no NO_DATA read */
        f = EncodeCmd(PROTOCOL_CMD_REQUEST_STATUS);
        ExpectFrame(&f);
    }
    ExpectRead(HAL_GYRO_NO_DATA, 0u);
    ExpectStatusFrame(); /* one status answers the batch */
    TEST_ASSERT_EQUAL(APP_OK, AppStep(&app, now, 5u));
    TEST_ASSERT_EQUAL_UINT32(4u, app.counters.commandsAccepted);
}

/* ---- issue 11: the E2E receiver as AUTOSAR Profile 5 specifies it, garbage not amplified ---- */

static HalCanFrame Reprotect(HalCanFrame f)
{
    uint16_t crc = 0u;
    TEST_ASSERT_EQUAL(E2E_P05_OK, E2eP05ComputeCrc(f.data, f.length, 0xC0A0u, &crc));
    f.data[0] = (uint8_t)(crc & 0xFFu);
    f.data[1] = (uint8_t)(crc >> 8);
    return f;
}

/* Item 2: after boot the receiver's counter is 0xFF (no INITIAL status): a stale command with
 * another counter is WRONG_SEQUENCE, not obeyed. (Failed before: the first CRC-valid command after
 * boot ran whatever its counter.) Its counter is taken, so the sender's next one is OK. */
void test_stale_command_after_boot_is_not_obeyed(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_SET_OUTPUT_RATE);
    HalCanFrame f;
    c.outputRateHz = 20u;
    host.counters[PROTOCOL_FRAME_COMMAND].counter = 57u; /* recorded in an earlier run */
    f = Encode(&c);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_REJECTED_COUNTER);
    TEST_ASSERT_EQUAL_UINT16(100u, app.settings.outputRateHz);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.counterErrors);
    f = Encode(&c); /* counter 58: in sequence */
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_ACCEPTED);
    TEST_ASSERT_EQUAL_UINT16(20u, app.settings.outputRateHz);
}

void test_first_command_with_counter_zero_is_ok(void)
{
    HalCanFrame f = EncodeCmd(PROTOCOL_CMD_REQUEST_STATUS); /* counter 0 = 0xFF + 1 */
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_REQUEST_STATUS, PROTOCOL_CMD_RESULT_ACCEPTED);
    TEST_ASSERT_EQUAL_UINT32(0u, app.counters.counterErrors);
}

/* Item 3: a frame with a good CRC and a field out of range consumes its counter (the standard's
 * rule, wherever the range check sits): a valid command reusing that counter is REPEATED, and the
 * next counter is plain OK, not "some lost". (Failed before on both counts.) */
void test_range_rejected_frame_consumes_its_counter(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_SET_CORRECTION);
    HalCanFrame bad;
    HalCanFrame f;
    uint8_t used;
    c.correctionMode = 0u;
    bad = Encode(&c);
    used = bad.data[2];
    bad.data[4] = 7u; /* mode 7: decoder range error */
    bad = Reprotect(bad);
    StepWithCommand(&bad, true);
    AssertResult(PROTOCOL_CMD_SET_CORRECTION, PROTOCOL_CMD_RESULT_REJECTED_RANGE);
    c = Cmd(PROTOCOL_CMD_SET_OUTPUT_RATE);
    c.outputRateHz = 20u;
    host.counters[PROTOCOL_FRAME_COMMAND].counter = used; /* reuses the rejected counter */
    f = Encode(&c);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_REJECTED_COUNTER);
    TEST_ASSERT_EQUAL_UINT16(100u, app.settings.outputRateHz);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.counterErrors);
    f = Encode(&c); /* used + 1 */
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_ACCEPTED);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.counterErrors); /* no "lost" counted */
    /* an execution-time range error (rate > fs/2) follows the same rule */
    c.outputRateHz = 900u;
    f = Encode(&c);
    used = f.data[2];
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_REJECTED_RANGE);
    c.outputRateHz = 25u;
    host.counters[PROTOCOL_FRAME_COMMAND].counter = used;
    f = Encode(&c);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_REJECTED_COUNTER);
}

/* Item 5: a flood of rejected frames gets at most one Status frame per rejectAnswerPeriodMs (the
 * rejections in between answered together by one deferred Status, all counted); a valid command
 * is still answered at once. (Failed before: one Status frame per garbage frame.) */
void test_answers_to_rejected_frames_are_rate_limited(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_SET_OUTPUT_RATE);
    HalCanFrame garbage;
    HalCanFrame f;
    uint32_t i;
    app.settings.rejectAnswerPeriodMs = 100u;
    c.outputRateHz = 10u;
    garbage = Encode(&c);
    garbage.data[5] ^= 0x10u;        /* bad CRC */
    StepWithCommand(&garbage, true); /* the first one: answered */
    for (i = 0u; i < 50u; ++i) {     /* 50 more within 50 ms */
        StepWithCommand(&garbage, false);
    }
    TEST_ASSERT_EQUAL_UINT32(51u, app.counters.commandsRejected);
    TEST_ASSERT_EQUAL_UINT32(50u, app.counters.answersSuppressed);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.statusFrames);
    f = Encode(&c); /* a valid command: at once */
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_ACCEPTED);
    StepWithCommand(&garbage, false); /* deferred ... */
    now += 100000u;                   /* ... to the end of the period */
    StepWithCommand(NULL, true);
    AssertResult(PROTOCOL_CMD_NONE, PROTOCOL_CMD_RESULT_REJECTED_FRAME);
    TEST_ASSERT_EQUAL_UINT32(52u, LastStatus().rejectedCommands);
    TEST_ASSERT_EQUAL_UINT32(3u, app.counters.statusFrames);
}

/* ---- authenticated commands (AuthCommand, SecOC style; issue 11 item 6 (b)) ------------------ */
static const uint8_t testKey[APP_AUTH_KEY_BYTES] = {
    0x10, 0x21, 0x32, 0x43, 0x54, 0x65, 0x76, 0x87, 0x98, 0xa9, 0xba, 0xcb, 0xdc, 0xed, 0xfe, 0x0f
};

/* An AuthCommand carrying *cmd with this freshness, its MAC computed with `key` (the sender's
 * side: DataToAuthenticator of the codec, AES-128-CMAC, the first 8 bytes). */
static HalCanFrame EncodeAuthWith(const ProtocolCommand *cmd, uint32_t freshness,
                                  const uint8_t *key)
{
    ProtocolAuthCommand a;
    uint8_t data[PROTOCOL_AUTH_DATA_BYTES];
    uint8_t cmac[APP_AUTH_CMAC_BYTES];
    HalCanFrame f;
    a.command = *cmd;
    a.freshness = freshness;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolAuthData(cmd, freshness, data));
    TEST_ASSERT_TRUE(AppAuthCmac(key, data, sizeof(data), cmac));
    memcpy(a.mac, cmac, sizeof(a.mac));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeAuthCommand(&host, &a, &f));
    return f;
}

static HalCanFrame EncodeAuth(const ProtocolCommand *cmd, uint32_t freshness)
{
    return EncodeAuthWith(cmd, freshness, testKey);
}

/* The app with the test key, in flight (samples 0..12 used). */
static void InFlightWithKey(void)
{
    cfg.authEnabled = true;
    memcpy(cfg.authKey, testKey, sizeof(cfg.authKey));
    TEST_ASSERT_EQUAL(APP_OK, AppInitialise(&app, &cfg, 0u));
    now = 0u;
    ExpectNoCommand();
    Feed(0u, 12u, 10u, 0u);
    TEST_ASSERT_TRUE(app.inFlight);
}

static ProtocolCommand ResetTo(int32_t nutation)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_RESET);
    c.initialPrecession = 100000000; /* 1 rad */
    c.initialNutation = nutation;
    c.initialSpin = -300000000; /* -3 rad */
    return c;
}

/* An authenticated RESET is obeyed in flight (the interlock refuses the same command unsigned). */
void test_authenticated_reset_is_obeyed_in_flight(void)
{
    ProtocolCommand c = ResetTo(20000000);
    HalCanFrame f;
    ProtocolAttitude a;
    InFlightWithKey();
    f = Encode(&c);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_RESET, PROTOCOL_CMD_RESULT_REJECTED_LOCKED);
    f = EncodeAuth(&c, 1u);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_RESET, PROTOCOL_CMD_RESULT_ACCEPTED);
    TEST_ASSERT_EQUAL_UINT32(1u, app.authFreshness);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.commandsAccepted);
    Feed(0u, 0u, 10u, 0u); /* a new stream from sequence 0 */
    a = LastAttitude();
    TEST_ASSERT_EQUAL_UINT32(0u, a.sampleIndex);
    TEST_ASSERT_INT64_WITHIN(100, 1000000000LL, a.precession);
    TEST_ASSERT_INT32_WITHIN(10, 20000000, a.nutation);
}

/* A wrong MAC (another key, or one bit of the frame changed with the E2E CRC recomputed, as any
 * node can) is refused and counted; nothing changes. */
void test_wrong_mac_is_refused_and_counted(void)
{
    static const uint8_t otherKey[APP_AUTH_KEY_BYTES] = { 1u };
    ProtocolCommand c = ResetTo(20000000);
    HalCanFrame f;
    ConeattState_f32 before;
    ProtocolAuthCommand a;
    InFlightWithKey();
    before = app.library;
    f = EncodeAuthWith(&c, 5u, otherKey);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_RESET, PROTOCOL_CMD_RESULT_REJECTED_AUTH);
    /* a genuine frame's value changed by a forger who recomputes only the E2E CRC */
    f = EncodeAuth(&c, 6u);
    a.command = ResetTo(20000001);
    a.freshness = 6u;
    memcpy(a.mac, &f.data[20], sizeof(a.mac));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeAuthCommand(&host, &a, &f));
    now += 200000u; /* past the rejected-answer period: answered at once */
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_RESET, PROTOCOL_CMD_RESULT_REJECTED_AUTH);
    TEST_ASSERT_EQUAL_UINT32(2u, app.counters.authFailures);
    TEST_ASSERT_EQUAL_UINT32(2u, app.counters.commandsRejected);
    TEST_ASSERT_EQUAL_UINT32(0u, app.authFreshness);
    TEST_ASSERT_EQUAL_MEMORY(&before, &app.library, sizeof(before));
}

/* Replay and stale freshness: a genuine frame sent again (with a new E2E counter and CRC, as any
 * node can) and an older genuine frame held back are refused and counted in authStale. */
void test_replayed_or_stale_authenticated_frame_is_refused(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_SET_OUTPUT_RATE);
    HalCanFrame old;
    HalCanFrame f;
    ProtocolAuthCommand a;
    InFlightWithKey();
    c.outputRateHz = 50u;
    old = EncodeAuth(&c, 7u); /* recorded by the attacker, never delivered */
    c.outputRateHz = 20u;
    f = EncodeAuth(&c, 9u);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_ACCEPTED);
    TEST_ASSERT_EQUAL_UINT16(20u, app.settings.outputRateHz);
    /* the same frame re-protected with the next E2E counter: a replay */
    a.command = c;
    a.freshness = 9u;
    memcpy(a.mac, &f.data[20], sizeof(a.mac));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeAuthCommand(&host, &a, &f));
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_REJECTED_AUTH);
    /* the older one (freshness 7 < 9), its E2E counter made current */
    a.command.outputRateHz = 50u;
    a.freshness = 7u;
    memcpy(a.mac, &old.data[20], sizeof(a.mac));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolEncodeAuthCommand(&host, &a, &f));
    now += 200000u;
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_REJECTED_AUTH);
    TEST_ASSERT_EQUAL_UINT32(2u, app.counters.authStale);
    TEST_ASSERT_EQUAL_UINT32(0u, app.counters.authFailures);
    TEST_ASSERT_EQUAL_UINT16(20u, app.settings.outputRateHz);
    TEST_ASSERT_EQUAL_UINT32(9u, app.authFreshness);
}

/* Without a provisioned key (the default settings) every AuthCommand is refused. */
void test_no_key_refuses_every_authenticated_command(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_REQUEST_STATUS);
    HalCanFrame f = EncodeAuthWith(&c, 1u, testKey);
    TEST_ASSERT_FALSE(app.settings.authEnabled);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_REQUEST_STATUS, PROTOCOL_CMD_RESULT_REJECTED_AUTH);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.authFailures);
}

/* A genuine frame whose values are out of range consumes its freshness (it was sent by the key's
 * holder) and is refused as out of range. */
void test_genuine_frame_out_of_range_consumes_its_freshness(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_SET_OUTPUT_RATE);
    HalCanFrame f;
    InFlightWithKey();
    c.outputRateHz = 999u; /* > fs/2: refused at execution */
    f = EncodeAuth(&c, 3u);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_REJECTED_RANGE);
    TEST_ASSERT_EQUAL_UINT32(3u, app.authFreshness);
    f = EncodeAuth(&c, 3u);
    now += 200000u;
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_OUTPUT_RATE, PROTOCOL_CMD_RESULT_REJECTED_AUTH);
    TEST_ASSERT_EQUAL_UINT32(1u, app.counters.authStale);
}

/* An authenticated SET_CORRECTION in flight switches at the library's next step boundary with a
 * continuous attitude (the path the interlock closes to unauthenticated frames). */
void test_authenticated_set_correction_in_flight_switches_at_the_boundary(void)
{
    ProtocolCommand c = Cmd(PROTOCOL_CMD_SET_CORRECTION);
    HalCanFrame f;
    cfg.outputRateHz = 0u;
    cfg.authEnabled = true;
    memcpy(cfg.authKey, testKey, sizeof(cfg.authKey));
    TEST_ASSERT_EQUAL(APP_OK, AppInitialise(&app, &cfg, 0u));
    now = 0u;
    ExpectNoCommand();
    Feed(0u, 10u, 2u, 0u);
    c.correctionMode = 0u;
    f = EncodeAuth(&c, 1u);
    StepWithCommand(&f, true);
    AssertResult(PROTOCOL_CMD_SET_CORRECTION, PROTOCOL_CMD_RESULT_ACCEPTED);
    ExpectLibraryModes(CONEATT_CORRECTION_PAPER, CONEATT_CORRECTION_NONE);
    Feed(11u, 12u, 2u, 0u); /* boundary at sample 12: applied */
    ExpectLibraryModes(CONEATT_CORRECTION_NONE, CONEATT_CORRECTION_NONE);
    TEST_ASSERT_EQUAL_UINT32(12u, LastAttitude().sampleIndex);
    TEST_ASSERT_EQUAL_UINT8(0u, LastAttitude().correctionMode);
}
