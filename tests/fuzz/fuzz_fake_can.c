/*
 * fuzz_fake_can.c — hal_can.h on fuzz input, see fuzz_fake_can.h.
 */
#include "fuzz_fake_can.h"

#include "hal_linux.h"

#include <stddef.h>
#include <string.h>

typedef struct {
    bool open;
    HalCanFilter filters[HAL_CAN_MAX_FILTERS];
    uint8_t filterCount;
    uint32_t delivered;
    HalCanBusStatus status;
} FakeChannel;

static struct {
    FuzzReader *reader;
    ProtocolFrameKind defaultA;
    ProtocolFrameKind defaultB;
    bool route;
    uint32_t sendPattern;
    uint32_t sends;
    bool havePending;
    HalCanFrame pending;
    uint8_t pendingChannel;
    uint64_t clockUs;
    FakeChannel channels[HAL_CAN_MAX_CHANNELS];
    FuzzCanFrameHook onReceive;
    FuzzCanFrameHook onSend;
    void *ctx;
} fake;

void FuzzCanReset(FuzzReader *reader, ProtocolFrameKind defaultA, ProtocolFrameKind defaultB,
                  bool route, uint32_t sendPattern)
{
    bool open[HAL_CAN_MAX_CHANNELS];
    uint32_t c;
    /* channels stay open across inputs, like the sockets of a long-running process: the HALs
     * using them keep their own state between inputs too */
    for (c = 0u; c < HAL_CAN_MAX_CHANNELS; ++c) {
        open[c] = fake.channels[c].open;
    }
    (void)memset(&fake, 0, sizeof(fake));
    for (c = 0u; c < HAL_CAN_MAX_CHANNELS; ++c) {
        fake.channels[c].open = open[c];
    }
    fake.reader = reader;
    fake.defaultA = defaultA;
    fake.defaultB = defaultB;
    fake.route = route;
    fake.sendPattern = sendPattern;
}

void FuzzCanSetHooks(FuzzCanFrameHook onReceive, FuzzCanFrameHook onSend, void *ctx)
{
    fake.onReceive = onReceive;
    fake.onSend = onSend;
    fake.ctx = ctx;
}

uint32_t FuzzCanDelivered(uint8_t channel)
{
    return (channel < HAL_CAN_MAX_CHANNELS) ? fake.channels[channel].delivered : 0u;
}

bool FuzzCanInputDone(void)
{
    return !fake.havePending && ((fake.reader == NULL) || FuzzReaderDone(fake.reader));
}

static bool Passes(const FakeChannel *ch, const HalCanFrame *frame)
{
    uint8_t i;
    const bool extended = (frame->flags & HAL_CAN_FLAG_EXTENDED) != 0u;
    if (ch->filterCount == 0u) {
        return true;
    }
    for (i = 0u; i < ch->filterCount; ++i) {
        const HalCanFilter *f = &ch->filters[i];
        if (((frame->id & f->mask) == (f->id & f->mask)) &&
            (!f->matchExtended || (f->extended == extended))) {
            return true;
        }
    }
    return false;
}

/* hal_linux.h's binding of a channel to an interface: the fake bus has one, any name will do. */
HalCanStatus HalCanLinuxSetInterface(uint8_t channel, const char *name)
{
    if (name == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    return (channel < HAL_CAN_MAX_CHANNELS) ? HAL_CAN_OK : HAL_CAN_ERR_PARAM;
}

HalCanStatus HalCanOpen(uint8_t channel, const HalCanSettings *settings)
{
    if (settings == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    if (channel >= HAL_CAN_MAX_CHANNELS) {
        return HAL_CAN_ERR_PARAM;
    }
    if (fake.channels[channel].open) {
        return HAL_CAN_ERR_ALREADY_OPEN;
    }
    (void)memset(&fake.channels[channel], 0, sizeof(fake.channels[channel]));
    fake.channels[channel].open = true;
    return HAL_CAN_OK;
}

HalCanStatus HalCanClose(uint8_t channel)
{
    if ((channel >= HAL_CAN_MAX_CHANNELS) || !fake.channels[channel].open) {
        return HAL_CAN_ERR_NOT_OPEN;
    }
    fake.channels[channel].open = false;
    return HAL_CAN_OK;
}

HalCanStatus HalCanSetFilters(uint8_t channel, const HalCanFilter *filters, uint8_t count)
{
    if (filters == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    if ((channel >= HAL_CAN_MAX_CHANNELS) || !fake.channels[channel].open) {
        return HAL_CAN_ERR_NOT_OPEN;
    }
    if ((count == 0u) || (count > HAL_CAN_MAX_FILTERS)) {
        return HAL_CAN_ERR_TOO_MANY_FILTERS;
    }
    (void)memcpy(fake.channels[channel].filters, filters, (size_t)count * sizeof(filters[0]));
    fake.channels[channel].filterCount = count;
    return HAL_CAN_OK;
}

HalCanStatus HalCanSend(uint8_t channel, const HalCanFrame *frame)
{
    uint32_t answer;
    if (frame == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    if ((channel >= HAL_CAN_MAX_CHANNELS) || !fake.channels[channel].open) {
        return HAL_CAN_ERR_NOT_OPEN;
    }
    answer = (fake.sendPattern >> (2u * (fake.sends % 16u))) & 3u;
    fake.sends++;
    if (answer == 2u) {
        fake.channels[channel].status.txBusy++;
        return HAL_CAN_BUSY;
    }
    if (answer == 3u) {
        return HAL_CAN_ERR_BUS_OFF;
    }
    fake.channels[channel].status.txFrames++;
    if (fake.onSend != NULL) {
        fake.onSend(fake.ctx, channel, frame);
    }
    return HAL_CAN_OK;
}

HalCanStatus HalCanWaitTx(uint8_t channel, uint32_t timeoutMs)
{
    (void)timeoutMs;
    if ((channel >= HAL_CAN_MAX_CHANNELS) || !fake.channels[channel].open) {
        return HAL_CAN_ERR_NOT_OPEN;
    }
    return HAL_CAN_OK;
}

HalCanStatus HalCanReceive(uint8_t channel, HalCanFrame *frame, uint32_t timeoutMs)
{
    uint32_t guard;
    (void)timeoutMs;
    if (frame == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    if ((channel >= HAL_CAN_MAX_CHANNELS) || !fake.channels[channel].open) {
        return HAL_CAN_ERR_NOT_OPEN;
    }
    for (guard = 0u; guard < 4096u; ++guard) {
        if (!fake.havePending) {
            uint8_t ctl = 0u;
            if ((fake.reader == NULL) ||
                !FuzzNextFrame(fake.reader, fake.defaultA, fake.defaultB, &fake.pending, &ctl)) {
                return HAL_CAN_NO_DATA;
            }
            fake.havePending = true;
            fake.pendingChannel = ((ctl & FUZZ_CTL_ALT) != 0u) ? 1u : 0u;
        }
        if (fake.route && (fake.pendingChannel != channel)) {
            return HAL_CAN_NO_DATA;
        }
        fake.havePending = false;
        if (!Passes(&fake.channels[channel], &fake.pending)) {
            continue; /* dropped by the acceptance filter */
        }
        fake.clockUs += 1000u;
        fake.pending.timestampUs = fake.clockUs;
        *frame = fake.pending;
        fake.channels[channel].delivered++;
        fake.channels[channel].status.rxFrames++;
        if (fake.onReceive != NULL) {
            fake.onReceive(fake.ctx, channel, frame);
        }
        return HAL_CAN_OK;
    }
    return HAL_CAN_NO_DATA;
}

HalCanStatus HalCanGetBusStatus(uint8_t channel, HalCanBusStatus *status)
{
    if (status == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    if ((channel >= HAL_CAN_MAX_CHANNELS) || !fake.channels[channel].open) {
        return HAL_CAN_ERR_NOT_OPEN;
    }
    *status = fake.channels[channel].status;
    return HAL_CAN_OK;
}
