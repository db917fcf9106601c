/*
 * fuzz_fw_app.c — harness `fw_app`: the firmware loop firmware/app.c (AppInitialise, AppStep,
 * AppFinish) with the real bus gyro hal/linux/hal_gyro_bus.c and the float32 library, on fuzzed
 * bus traffic through the fake CAN port: commands and EndOfRun on channel 0 (the firmware's
 * channel), GyroFd/GyroClassic frames on channel 1 (the gyro's).
 *
 * Input: 4 header bytes, then frame records (fuzz_common.h; FUZZ_CTL_ALT = gyro channel; default
 * kinds GyroFd and Command):
 *   byte 0  bit 0 correction PAPER (else NONE); bits 1-2 output rate {0, 100, 250, 1} Hz;
 *           bits 3-4 status period {0, 100, 1, 1000} ms; bits 5-7 gap fill limit
 *           {0, 1, 4, 16, 256, 1000, 2, 100000}
 *   byte 1  bits 0-1 sample rate {1000, 500, 2000, 4000} Hz; bits 2-4 commands per poll - 1 (1..8)
 *   byte 2-3 HalCanSend answer pattern low 16 bits (fuzz_fake_can.h), high bits zero
 * Oracle: AppStep only returns RUNNING or FINISHED; every frame the firmware sends is a valid
 * coneatt frame (FuzzDecodeAll on a separate receive state returns PROTOCOL_OK for it); the
 * published attitude and the counters are readable to the end; AppFinish finishes.
 */
#include <string.h>

#include "app.h"
#include "fuzz_common.h"
#include "fuzz_fake_can.h"
#include "fuzz_harnesses.h"
#include "hal_gyro.h"
#include "hal_linux.h"

#define FW_CHANNEL   0u
#define GYRO_CHANNEL 1u

typedef struct {
    ProtocolRxState rx;
    uint32_t sent;
} SendOracle;

static void OnSend(void *ctx, uint8_t channel, const HalCanFrame *frame)
{
    SendOracle *o = (SendOracle *)ctx;
    FUZZ_CHECK(channel == FW_CHANNEL);
    FUZZ_CHECK(FuzzDecodeAll(&o->rx, NULL, frame) == PROTOCOL_OK);
    o->sent++;
}

int FuzzOne_fw_app(const uint8_t *data, size_t size)
{
    static const uint16_t outputRates[4] = { 0u, 100u, 250u, 1u };
    static const uint32_t statusPeriods[4] = { 0u, 100u, 1u, 1000u };
    static const uint32_t gapFills[8] = { 0u, 1u, 4u, 16u, 256u, 1000u, 2u, 100000u };
    static const uint32_t sampleRates[4] = { 1000u, 500u, 2000u, 4000u };
    static App app;
    static SendOracle oracle;
    FuzzReader reader;
    AppSettings s = appSettingsDefault;
    HalGyroSettings gs = halGyroSettingsDefault;
    AppCounters counters;
    ProtocolAttitude att;
    uint8_t h0;
    uint8_t h1;
    uint32_t pattern;
    uint64_t now = 0u;
    uint64_t periodUs;
    uint32_t step;
    uint32_t idle = 0u;
    uint32_t maxSteps;
    AppStatus st = APP_OK;

    FuzzReaderInitialise(&reader, data, size);
    h0 = FuzzReadU8(&reader);
    h1 = FuzzReadU8(&reader);
    pattern = FuzzReadU16(&reader);
    s.correction = ((h0 & 1u) != 0u) ? CONEATT_CORRECTION_PAPER : CONEATT_CORRECTION_NONE;
    s.outputRateHz = outputRates[(h0 >> 1) & 3u];
    s.statusPeriodMs = statusPeriods[(h0 >> 3) & 3u];
    s.maxGapFillSamples = gapFills[(h0 >> 5) & 7u];
    s.sampleRateHz = sampleRates[h1 & 3u];
    s.maxCommandsPerPoll = (uint8_t)(((h1 >> 2) & 7u) + 1u);
    s.canChannel = FW_CHANNEL;
    periodUs = 1000000u / s.sampleRateHz;

    FuzzCanReset(&reader, PROTOCOL_FRAME_GYRO_FD, PROTOCOL_FRAME_COMMAND, true, pattern);
    (void)memset(&oracle, 0, sizeof(oracle));
    FUZZ_CHECK(ProtocolRxInitialise(&oracle.rx) == PROTOCOL_OK);
    FuzzCanSetHooks(NULL, OnSend, &oracle);
    FUZZ_CHECK(HalCanOpen(FW_CHANNEL, &halCanSettingsDefault) == HAL_CAN_OK);
    gs.sampleRateHz = (float)s.sampleRateHz;
    FUZZ_CHECK(HalGyroBusSetInterface("fuzz0", GYRO_CHANNEL) == HAL_GYRO_OK);
    FUZZ_CHECK(HalGyroInitialise(&gs) == HAL_GYRO_OK);
    FUZZ_CHECK(AppInitialise(&app, &s, now) == APP_OK);

    maxSteps = 8u * (uint32_t)size + 64u;
    for (step = 0u; step < maxSteps; ++step) {
        now += periodUs;
        st = AppStep(&app, now, 0u);
        FUZZ_CHECK((st == APP_OK) || (st == APP_FINISHED));
        FUZZ_CHECK(AppGetCounters(&app, &counters) == APP_OK);
        if (st == APP_FINISHED) {
            break;
        }
        /* after the input is used up: a few more steps to flush, then stop */
        if (FuzzCanInputDone()) {
            idle++;
            if (idle > 8u) {
                break;
            }
        }
    }
    (void)AppGetAttitude(&app, &att);
    FUZZ_CHECK(AppFinish(&app, now + periodUs) == APP_FINISHED);
    FUZZ_CHECK(AppStep(&app, now + 2u * periodUs, 0u) == APP_FINISHED);
    FUZZ_CHECK(AppGetCounters(&app, &counters) == APP_OK);
    FUZZ_CHECK(counters.substitutedSamples <= counters.samplesProcessed);
    (void)HalCanClose(FW_CHANNEL);
    return 0;
}
