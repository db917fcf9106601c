/*
 * fw_app_fixture.h — the fixture of the firmware/app.c tests against the mocked HAL
 * (test_fw_app.c, test_fw_app_gaps.c): the App under test, its settings, the reference rates of
 * sample `seq`, and the expectation helpers for one step. Test-only; each test file's setUp calls
 * FwAppFixtureSetUp().
 */
#ifndef FW_APP_FIXTURE_H
#define FW_APP_FIXTURE_H

#include <math.h>
#include <stdbool.h>
#include <string.h>

#include "unity.h"

#include "mock_hal_can.h"
#include "mock_hal_gyro.h"

#include "app.h"
#include "fw_test_frames.h"
#include "fw_test_pools.h"

static App app;
static AppSettings cfg;

/* status heartbeat off, commands polled once (the first step's) unless a test says otherwise */
static inline void FwAppFixtureSetUp(void)
{
    FwSettingsSetUp(&app, &cfg, 1000000000u);
}

static inline void Init(void)
{
    TEST_ASSERT_EQUAL(APP_OK, AppInitialise(&app, &cfg, 0u));
}

static inline float RateX(uint32_t seq)
{
    return 10.0f + 0.001f * (float)(seq % 1000u);
}
static inline float RateY(uint32_t seq)
{
    return 0.2f * cosf(0.01f * (float)(seq % 1000u));
}
static inline float RateZ(uint32_t seq)
{
    return 0.2f * sinf(0.01f * (float)(seq % 1000u));
}

static inline void ExpectReadQuality(HalGyroStatus status, HalGyroQuality quality, uint32_t seq,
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

static inline void ExpectRead(HalGyroStatus status, uint32_t seq, uint8_t satMask)
{
    ExpectReadQuality(status, HAL_GYRO_QUALITY_OK, seq, satMask);
}

static inline void ExpectReadRates(uint32_t seq, float x, float y, float z)
{
    HalGyroSample s;
    memset(&s, 0, sizeof(s));
    s.xRadps = x;
    s.yRadps = y;
    s.zRadps = z;
    s.sequence = seq;
    FwExpectSample(HAL_GYRO_OK, &s);
}

static inline void ExpectNoCommand(void)
{
    HalCanReceive_ExpectAnyArgsAndReturn(HAL_CAN_NO_DATA);
}

static inline void ExpectCommandFrame(const HalCanFrame *frame)
{
    FwExpectCommandFrame(frame);
}

static inline void ExpectSend(HalCanStatus status)
{
    HalCanSend_ExpectAnyArgsAndReturn(status);
}

static inline void ExpectStatusFrame(const HalGyroDiagnostics *diag, const HalCanBusStatus *bus)
{
    FwExpectStatusFrame(diag, bus);
}

static inline void Step(void)
{
    TEST_ASSERT_EQUAL(APP_OK, AppStep(&app, 0u, 5u));
}

/* Feeds samples first..last (all OK) with the sends the 100 Hz / 1 kHz default implies:
 * an attitude frame at sample indices 0, 10, 20, ... The very first step also polls commands. */
static inline void FeedRun(uint32_t first, uint32_t last, bool firstStep)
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

static inline ProtocolAttitude LastAttitude(void)
{
    return SentAttitude(&app);
}

static inline ProtocolStatusFrame LastStatus(void)
{
    return SentStatus(&app);
}

#endif /* FW_APP_FIXTURE_H */
