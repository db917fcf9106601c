/*
 * fw_test_pools.h — the CMock expectation helpers shared by the firmware unit tests
 * (test_fw_app.c, test_fw_commands.c). CMock's ReturnThruPtr copies at call time, so every value a
 * mock hands back lives in a pool that outlives the expectation; FwPoolsReset() in setUp.
 * Test-only. It includes what it uses (Unity's generated runner includes it before the mocks).
 */
#ifndef FW_TEST_POOLS_H
#define FW_TEST_POOLS_H

#include <string.h>

#include "unity.h"

#include "mock_hal_can.h"
#include "mock_hal_gyro.h"

#include "app.h"

static struct {
    HalGyroSample samples[1024];
    uint32_t samplesUsed;
    HalCanFrame frames[64];
    uint32_t framesUsed;
    HalGyroDiagnostics diagnostics[32];
    HalCanBusStatus buses[32];
    uint32_t statusUsed;
} fwPools;

static inline void FwPoolsReset(void)
{
    fwPools.samplesUsed = 0u;
    fwPools.framesUsed = 0u;
    fwPools.statusUsed = 0u;
}

/* The settings every firmware test starts from: the defaults, no status heartbeat, commands
 * polled every commandPollPeriodUs (µs); the pools emptied and *app zeroed. */
static inline void FwSettingsSetUp(App *app, AppSettings *cfg, uint32_t commandPollPeriodUs)
{
    *cfg = appSettingsDefault;
    cfg->statusPeriodMs = 0u;
    cfg->commandPollPeriodUs = commandPollPeriodUs;
    FwPoolsReset();
    memset(app, 0, sizeof(*app));
}

/* HalGyroRead returns `status`, and *sample with it when that is HAL_GYRO_OK. */
static inline void FwExpectSample(HalGyroStatus status, const HalGyroSample *sample)
{
    HalGyroSample *s;
    TEST_ASSERT_TRUE(fwPools.samplesUsed < sizeof(fwPools.samples) / sizeof(fwPools.samples[0]));
    s = &fwPools.samples[fwPools.samplesUsed++];
    *s = *sample;
    HalGyroRead_ExpectAnyArgsAndReturn(status);
    if (status == HAL_GYRO_OK) {
        HalGyroRead_ReturnThruPtr_sample(s);
    }
}

/* HalCanReceive delivers *frame on the command channel. */
static inline void FwExpectCommandFrame(const HalCanFrame *frame)
{
    HalCanFrame *f;
    TEST_ASSERT_TRUE(fwPools.framesUsed < sizeof(fwPools.frames) / sizeof(fwPools.frames[0]));
    f = &fwPools.frames[fwPools.framesUsed++];
    *f = *frame;
    HalCanReceive_ExpectAnyArgsAndReturn(HAL_CAN_OK);
    HalCanReceive_ReturnThruPtr_frame(f);
}

/* A Status frame: the gyro diagnostics and bus status it reads (NULL: all zero), then its send. */
static inline void FwExpectStatusFrame(const HalGyroDiagnostics *diag, const HalCanBusStatus *bus)
{
    HalGyroDiagnostics *d;
    HalCanBusStatus *b;
    TEST_ASSERT_TRUE(fwPools.statusUsed < sizeof(fwPools.buses) / sizeof(fwPools.buses[0]));
    d = &fwPools.diagnostics[fwPools.statusUsed];
    b = &fwPools.buses[fwPools.statusUsed];
    fwPools.statusUsed++;
    memset(d, 0, sizeof(*d));
    memset(b, 0, sizeof(*b));
    if (diag != NULL) {
        *d = *diag;
    }
    if (bus != NULL) {
        *b = *bus;
    }
    HalGyroGetDiagnostics_ExpectAnyArgsAndReturn(HAL_GYRO_OK);
    HalGyroGetDiagnostics_ReturnThruPtr_diagnostics(d);
    HalCanGetBusStatus_ExpectAnyArgsAndReturn(HAL_CAN_OK);
    HalCanGetBusStatus_ReturnThruPtr_status(b);
    HalCanSend_ExpectAnyArgsAndReturn(HAL_CAN_OK);
}

#endif /* FW_TEST_POOLS_H */
