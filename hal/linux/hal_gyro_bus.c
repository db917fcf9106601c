/*
 * hal_gyro_bus.c — hal_gyro.h for the host: a "bus gyro" whose samples arrive as GyroFd (up to 5
 * samples per CAN FD frame) or GyroClassic (one axis per classic frame) frames, decoded by
 * lib/coneatt_can's frame codec (protocol.h; a host port may use that library, which sits below
 * the ports). Portable C: it talks to the bus through hal_can.h only (its own channel,
 * HalGyroBusSetInterface's channel and interface, hal_linux.h, filtered to the two gyro identifiers).
 *
 * Frames with a bad CRC, wrong length/format or a reserved bit set are dropped and counted; E2E
 * counter jumps/repeats are counted and the frame's samples still delivered (the sample sequence
 * numbers tell the firmware exactly what is missing or repeated). Samples are delivered in arrival
 * order, gaps and duplicates untouched.
 *
 * Timestamps: the frame's receive time for its last sample, earlier samples of the same frame
 * back-dated by 1/fs each.
 */
#include "hal_gyro.h"

#include <stdbool.h>
#include <stddef.h>
#include <string.h>

#include "hal_can.h"
#include "hal_linux.h"
#include "protocol.h"

#define RING_CAPACITY   8u  /* > PROTOCOL_GYRO_FD_MAX_SAMPLES */
#define FRAMES_PER_READ 16u /* frames examined per HalGyroRead at most */

/* hal_gyro.h's saturation mask from a frame's sample flags: axis a (0 = x, 1 = y, 2 = z) is
 * ProtocolGyroSatFlag(a) in the frame and halAxisMask[a] in the HAL. The two bit layouts are mapped
 * axis by axis, not assumed equal. */
static uint8_t SaturatedMaskFromFlags(uint8_t flags)
{
    static const uint8_t halAxisMask[3] = { HAL_GYRO_AXIS_X, HAL_GYRO_AXIS_Y, HAL_GYRO_AXIS_Z };
    uint8_t mask = 0u;
    uint32_t a;
    for (a = 0u; a < 3u; ++a) {
        if ((flags & ProtocolGyroSatFlag(a)) != 0u) {
            mask = (uint8_t)(mask | halAxisMask[a]);
        }
    }
    return mask;
}

typedef struct {
    HalGyroSample sample;
} RingEntry;

static struct {
    bool initialised;
    HalGyroSettings settings;
    uint8_t canChannel; /* the channel opened by HalGyroInitialise */
    uint32_t periodUs;
    ProtocolRxState rx;
    ProtocolClassicAssembler assembler;
    RingEntry ring[RING_CAPACITY];
    uint32_t head;
    uint32_t count;
    HalGyroDiagnostics diagnostics;
} bus;

/* Where the next HalGyroInitialise listens (hal_linux.h); survives HalGyroInitialise's reset of `bus`. */
static struct {
    bool set;
    char name[HAL_LINUX_MAX_INTERFACE_NAME];
    uint8_t canChannel;
} where;

/* Length of a NUL-terminated name within `capacity` bytes (capacity if unterminated). */
static size_t BoundedLength(const char *name, size_t capacity)
{
    size_t n = 0u;
    while ((n < capacity) && (name[n] != '\0')) {
        ++n;
    }
    return n;
}

HalGyroStatus HalGyroBusSetInterface(const char *name, uint8_t canChannel)
{
    size_t nameLen;
    if (name == NULL) {
        return HAL_GYRO_ERR_NULL_POINTER;
    }
    nameLen = BoundedLength(name, HAL_LINUX_MAX_INTERFACE_NAME);
    if ((nameLen == 0u) || (nameLen >= HAL_LINUX_MAX_INTERFACE_NAME) ||
        (canChannel >= HAL_CAN_MAX_CHANNELS)) {
        return HAL_GYRO_ERR_PARAM;
    }
    (void)memset(where.name, 0, sizeof(where.name));
    (void)memcpy(where.name, name, nameLen);
    where.canChannel = canChannel;
    where.set = true;
    return HAL_GYRO_OK;
}

static void Push(const HalGyroSample *sample)
{
    uint32_t tail;
    if (bus.count >= RING_CAPACITY) {
        bus.diagnostics.overruns++; /* cannot happen: reads refill only an empty ring */
        return;
    }
    tail = (bus.head + bus.count) % RING_CAPACITY;
    bus.ring[tail].sample = *sample;
    bus.count++;
}

static HalGyroStatus Pop(HalGyroSample *sample)
{
    *sample = bus.ring[bus.head].sample;
    bus.head = (bus.head + 1u) % RING_CAPACITY;
    bus.count--;
    bus.diagnostics.samples++;
    return HAL_GYRO_OK;
}

static void PushBlock(const ProtocolGyroBlock *block, uint64_t rxTimeUs)
{
    uint32_t i;
    for (i = 0u; i < block->count; ++i) {
        HalGyroSample s;
        uint64_t back = (uint64_t)(block->count - 1u - i) * bus.periodUs;
        (void)memset(&s, 0, sizeof(s));
        if ((ProtocolRateRadpsFromCounts(block->rate[i][0], &s.xRadps) != PROTOCOL_OK) ||
            (ProtocolRateRadpsFromCounts(block->rate[i][1], &s.yRadps) != PROTOCOL_OK) ||
            (ProtocolRateRadpsFromCounts(block->rate[i][2], &s.zRadps) != PROTOCOL_OK)) {
            bus.diagnostics.lengthErrors++; /* cannot happen; counted, sample not delivered */
            continue;
        }
        s.timestampUs = (rxTimeUs > back) ? (rxTimeUs - back) : 0u;
        s.sequence = block->firstSequence + i;
        s.saturatedMask = SaturatedMaskFromFlags(block->flags[i]);
        if ((block->flags[i] & PROTOCOL_GYRO_FAULT) != 0u) {
            s.quality = HAL_GYRO_QUALITY_FAULT;
        } else if (s.saturatedMask != 0u) {
            s.quality = HAL_GYRO_QUALITY_SATURATED;
        } else {
            s.quality = HAL_GYRO_QUALITY_OK;
        }
        Push(&s);
    }
}

static void CountDecodeError(ProtocolStatus status)
{
    if (status == PROTOCOL_ERR_CRC) {
        bus.diagnostics.integrityErrors++;
    } else {
        bus.diagnostics.lengthErrors++;
    }
}

static void CountCounter(ProtocolCounterCheck verdict)
{
    if (verdict != E2E_P05_CHECK_OK) {
        bus.diagnostics.counterErrors++;
    }
}

static void HandleFrame(const HalCanFrame *frame)
{
    ProtocolMessage message;
    ProtocolStatus status;

    bus.diagnostics.transportFrames++;
    /* anything but a good gyro frame (foreign or other coneatt identifier, bad length/format,
     * reserved bits) is a malformed transfer; a bad CRC an integrity error */
    status = ProtocolDecode(&bus.rx, frame,
                            PROTOCOL_KIND_BIT(PROTOCOL_FRAME_GYRO_FD) |
                                PROTOCOL_KIND_BIT(PROTOCOL_FRAME_GYRO_CLASSIC),
                            &message);
    if (status != PROTOCOL_OK) {
        CountDecodeError(status);
        return;
    }
    CountCounter(message.counter);
    if (message.kind == PROTOCOL_FRAME_GYRO_FD) {
        PushBlock(&message.payload.gyroFd, frame->timestampUs);
    } else {
        ProtocolGyroBlock block;
        bool complete = false;
        uint32_t incompleteBefore = bus.assembler.incompleteSamples;
        status = ProtocolClassicAssemblerAdd(&bus.assembler, &message.payload.gyroClassic, &block,
                                             &complete);
        if (status != PROTOCOL_OK) {
            bus.diagnostics.lengthErrors++;
            return;
        }
        /* an abandoned sample (axis frame lost) is a malformed transfer */
        bus.diagnostics.lengthErrors += bus.assembler.incompleteSamples - incompleteBefore;
        if (complete) {
            PushBlock(&block, frame->timestampUs);
        }
    }
}

HalGyroStatus HalGyroInitialise(const HalGyroSettings *settings)
{
    HalCanSettings can = halCanSettingsDefault;
    HalCanFilter filters[2];
    uint8_t filterCount = 0u;
    uint8_t channel;
    float periodUs;

    if (settings == NULL) {
        return HAL_GYRO_ERR_NULL_POINTER;
    }
    if (!(settings->sampleRateHz > 0.0f) || !(settings->sampleRateHz <= 1.0e6f) ||
        !(settings->fullScaleRadps > 0.0f)) {
        return HAL_GYRO_ERR_PARAM;
    }
    if (!where.set && (HalGyroBusSetInterface(HAL_LINUX_DEFAULT_INTERFACE,
                                              HAL_LINUX_DEFAULT_GYRO_CHANNEL) != HAL_GYRO_OK)) {
        return HAL_GYRO_ERR_PARAM;
    }
    channel = where.canChannel;
    if (bus.initialised) {
        if (HalCanClose(bus.canChannel) != HAL_CAN_OK) {
            return HAL_GYRO_ERR_TRANSPORT;
        }
    }
    (void)memset(&bus, 0, sizeof(bus));
    if (HalCanLinuxSetInterface(channel, where.name) != HAL_CAN_OK) {
        return HAL_GYRO_ERR_PARAM;
    }
    can.fdEnabled = true;
    can.receiveErrorFrames = false;        /* the firmware's own channel watches the bus state */
    can.rxQueueBytes = 4u * 1024u * 1024u; /* bursts of a --fast simulator: ~4000 FD frames */
    if (HalCanOpen(channel, &can) != HAL_CAN_OK) {
        return HAL_GYRO_ERR_TRANSPORT;
    }
    if ((ProtocolExactIdFilters(PROTOCOL_KIND_BIT(PROTOCOL_FRAME_GYRO_FD) |
                                    PROTOCOL_KIND_BIT(PROTOCOL_FRAME_GYRO_CLASSIC),
                                filters, 2u, &filterCount) != PROTOCOL_OK) ||
        (HalCanSetFilters(channel, filters, filterCount) != HAL_CAN_OK) ||
        (ProtocolRxInitialise(&bus.rx) != PROTOCOL_OK) ||
        (ProtocolClassicAssemblerInitialise(&bus.assembler) != PROTOCOL_OK)) {
        (void)HalCanClose(channel); /* already failing: report the first error */
        return HAL_GYRO_ERR_TRANSPORT;
    }
    bus.settings = *settings;
    bus.canChannel = channel;
    periodUs = 1.0e6f / settings->sampleRateHz; /* 1 .. 1e6 µs (sampleRateHz checked) */
    bus.periodUs = (uint32_t)periodUs;
    bus.initialised = true;
    return HAL_GYRO_OK;
}

HalGyroStatus HalGyroRead(HalGyroSample *sample, uint32_t timeoutMs)
{
    uint32_t frames;
    uint32_t timeout = timeoutMs;

    if (sample == NULL) {
        return HAL_GYRO_ERR_NULL_POINTER;
    }
    if (!bus.initialised) {
        return HAL_GYRO_ERR_NOT_INITIALISED;
    }
    for (frames = 0u; (bus.count == 0u) && (frames < FRAMES_PER_READ); ++frames) {
        HalCanFrame frame;
        HalCanStatus status = HalCanReceive(bus.canChannel, &frame, timeout);
        if (status == HAL_CAN_NO_DATA) {
            return HAL_GYRO_NO_DATA;
        }
        if (status != HAL_CAN_OK) {
            return HAL_GYRO_ERR_TRANSPORT;
        }
        HandleFrame(&frame);
        timeout = 0u; /* after the first frame, only what is already queued */
    }
    if (bus.count == 0u) {
        return HAL_GYRO_NO_DATA;
    }
    return Pop(sample);
}

HalGyroStatus HalGyroGetDiagnostics(HalGyroDiagnostics *diagnostics)
{
    HalCanBusStatus can;
    if (diagnostics == NULL) {
        return HAL_GYRO_ERR_NULL_POINTER;
    }
    if (!bus.initialised) {
        return HAL_GYRO_ERR_NOT_INITIALISED;
    }
    if (HalCanGetBusStatus(bus.canChannel, &can) != HAL_CAN_OK) {
        return HAL_GYRO_ERR_TRANSPORT;
    }
    *diagnostics = bus.diagnostics;
    diagnostics->overruns += can.rxOverflowDrops; /* frames the socket queue dropped */
    return HAL_GYRO_OK;
}
