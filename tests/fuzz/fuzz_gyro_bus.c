/*
 * fuzz_gyro_bus.c — harness `gyro_bus`: the host gyro HAL hal/linux/hal_gyro_bus.c (GyroFd /
 * GyroClassic frames -> samples) on fuzzed bus traffic, through the fake CAN port.
 *
 * Input: frame records (fuzz_common.h; default kinds GyroFd, GyroClassic), all on the gyro's
 * channel. Oracle: every frame the HAL receives is also run through FuzzDecodeAll with an
 * independent receive state and assembler, which says how many samples the HAL must deliver and
 * how many frames it must count as CRC errors. Each delivered sample must have finite rates within
 * the 28-bit frame range, a consistent status/saturation mask, and the diagnostics must match.
 */
#include <math.h>
#include <string.h>

#include "fuzz_common.h"
#include "fuzz_fake_can.h"
#include "fuzz_harnesses.h"
#include "hal_gyro.h"
#include "hal_linux.h"

#define GYRO_CHANNEL 1u
#define MAX_READS    8192u
/* 2^27 counts of 0.001 deg/s in rad/s, with margin for the float rounding */
#define RATE_LIMIT_RADPS 2342.7f

typedef struct {
    ProtocolRxState rx;
    ProtocolClassicAssembler assembler;
    uint32_t expectedSamples;
    uint32_t expectedCrcErrors;
} Oracle;

static void OnReceive(void *ctx, uint8_t channel, const HalCanFrame *frame)
{
    Oracle *o = (Oracle *)ctx;
    ProtocolGyroBlock block;
    ProtocolCounterCheck verdict = E2E_P05_CHECK_ERROR;
    ProtocolRxState copy = o->rx;
    ProtocolStatus st;
    FUZZ_CHECK(channel == GYRO_CHANNEL);
    st = FuzzDecodeAll(&o->rx, &o->assembler, frame);
    if (st == PROTOCOL_ERR_CRC) {
        o->expectedCrcErrors++;
    }
    if (st != PROTOCOL_OK) {
        return;
    }
    if (frame->id == PROTOCOL_ID_GYRO_FD) {
        FUZZ_CHECK(ProtocolDecodeGyroFd(&copy, frame, &block, &verdict) == PROTOCOL_OK);
        o->expectedSamples += block.count;
    } else if ((frame->id == PROTOCOL_ID_GYRO_CLASSIC) && !o->assembler.collecting) {
        o->expectedSamples += 1u; /* the assembler just completed a sample */
    } else {
        /* another coneatt frame: the filters should not have let it through */
        FUZZ_CHECK((frame->id == PROTOCOL_ID_GYRO_CLASSIC) || (frame->id == PROTOCOL_ID_GYRO_FD));
    }
}

int FuzzOne_gyro_bus(const uint8_t *data, size_t size)
{
    static Oracle oracle;
    FuzzReader reader;
    HalGyroSettings settings = halGyroSettingsDefault;
    HalGyroDiagnostics diag;
    uint32_t delivered = 0u;
    uint32_t reads;

    FuzzReaderInitialise(&reader, data, size);
    FuzzCanReset(&reader, PROTOCOL_FRAME_GYRO_FD, PROTOCOL_FRAME_GYRO_CLASSIC, false, 0u);
    (void)memset(&oracle, 0, sizeof(oracle));
    FUZZ_CHECK(ProtocolRxInitialise(&oracle.rx) == PROTOCOL_OK);
    FUZZ_CHECK(ProtocolClassicAssemblerInitialise(&oracle.assembler) == PROTOCOL_OK);
    FuzzCanSetHooks(OnReceive, NULL, &oracle);
    FUZZ_CHECK(HalGyroBusSetInterface("fuzz0", GYRO_CHANNEL) == HAL_GYRO_OK);
    FUZZ_CHECK(HalGyroInitialise(&settings) == HAL_GYRO_OK);

    for (reads = 0u; reads < MAX_READS; ++reads) {
        HalGyroSample sample;
        HalGyroSample untouched;
        HalGyroStatus st;
        (void)memset(&sample, 0x3C, sizeof(sample));
        untouched = sample;
        st = HalGyroRead(&sample, 0u);
        if (st == HAL_GYRO_NO_DATA) {
            FUZZ_CHECK(memcmp(&sample, &untouched, sizeof(sample)) == 0);
            if (FuzzCanInputDone()) {
                break;
            }
            continue;
        }
        FUZZ_CHECK(st == HAL_GYRO_OK);
        FUZZ_CHECK((sample.quality == HAL_GYRO_QUALITY_OK) ||
                   (sample.quality == HAL_GYRO_QUALITY_SATURATED) ||
                   (sample.quality == HAL_GYRO_QUALITY_FAULT));
        delivered++;
        FUZZ_CHECK(isfinite(sample.xRadps) && isfinite(sample.yRadps) && isfinite(sample.zRadps));
        FUZZ_CHECK((fabsf(sample.xRadps) <= RATE_LIMIT_RADPS) &&
                   (fabsf(sample.yRadps) <= RATE_LIMIT_RADPS) &&
                   (fabsf(sample.zRadps) <= RATE_LIMIT_RADPS));
        FUZZ_CHECK((sample.saturatedMask & (uint8_t)~0x07u) == 0u);
        if (sample.quality == HAL_GYRO_QUALITY_OK) {
            FUZZ_CHECK(sample.saturatedMask == 0u);
        }
        if (sample.quality == HAL_GYRO_QUALITY_SATURATED) {
            FUZZ_CHECK(sample.saturatedMask != 0u);
        }
    }
    FUZZ_CHECK(HalGyroGetDiagnostics(&diag) == HAL_GYRO_OK);
    FUZZ_CHECK(diag.samples == delivered);
    FUZZ_CHECK(delivered == oracle.expectedSamples);
    FUZZ_CHECK(diag.transportFrames == FuzzCanDelivered(GYRO_CHANNEL));
    FUZZ_CHECK(diag.integrityErrors == oracle.expectedCrcErrors);
    FUZZ_CHECK(diag.overruns == 0u);
    return 0;
}
