/*
 * protocol.c — coneatt CAN frame layouts, see protocol.h and lib/coneatt_can/coneatt.dbc: the
 * frame table, the E2E framing every frame shares, init/identify and the encoders by kind. The
 * frames' encoders and decoders are protocol_telemetry.c (GyroFd, GyroClassic, Attitude, Truth,
 * Status) and protocol_command.c (Command, EndOfRun); GyroClassic reassembly is
 * protocol_classic.c, the unit conversions protocol_units.c.
 */
#include "protocol.h"
#include "protocol_internal.h"

#include <stddef.h>
#include <string.h>

/* ---- frame table ------------------------------------------------------------------------ */
typedef struct {
    uint32_t id;
    uint8_t length;
    bool fd;
    uint8_t maxDeltaCounter; /* E2E check: largest counter step accepted as "some lost" */
} FrameDef;

static const FrameDef frameDefs[PROTOCOL_FRAME_KIND_COUNT] = {
    { PROTOCOL_ID_COMMAND, PROTOCOL_LEN_COMMAND, true, 3u },
    { PROTOCOL_ID_GYRO_FD, PROTOCOL_LEN_GYRO_FD, true, 15u },
    { PROTOCOL_ID_GYRO_CLASSIC, PROTOCOL_LEN_GYRO_CLASSIC, false, 15u },
    { PROTOCOL_ID_ATTITUDE, PROTOCOL_LEN_ATTITUDE, true, 15u },
    { PROTOCOL_ID_STATUS, PROTOCOL_LEN_STATUS, true, 15u },
    { PROTOCOL_ID_TRUTH, PROTOCOL_LEN_TRUTH, true, 15u },
    { PROTOCOL_ID_END_OF_RUN, PROTOCOL_LEN_END_OF_RUN, false, 15u },
    { PROTOCOL_ID_ROBUST, PROTOCOL_LEN_ROBUST, true, 15u },
    { PROTOCOL_ID_AUTH_COMMAND, PROTOCOL_LEN_AUTH_COMMAND, true, 3u }
};

/* ---- common encode / decode ---------------------------------------------------------------- */
static E2eP05Config E2eConfigOf(ProtocolFrameKind kind)
{
    E2eP05Config config;
    config.dataId = (uint16_t)(PROTOCOL_DATA_ID_BASE | frameDefs[kind].id);
    config.dataLength = frameDefs[kind].length;
    config.maxDeltaCounter = frameDefs[kind].maxDeltaCounter;
    return config;
}

void ProtocolFrameBegin(ProtocolFrameKind kind, HalCanFrame *frame)
{
    (void)memset(frame, 0, sizeof(*frame));
    frame->id = frameDefs[kind].id;
    frame->length = frameDefs[kind].length;
    frame->flags = frameDefs[kind].fd ? (uint8_t)(HAL_CAN_FLAG_FD | HAL_CAN_FLAG_BRS) : 0u;
}

ProtocolStatus ProtocolFrameFinish(ProtocolTxState *tx, ProtocolFrameKind kind, HalCanFrame *frame)
{
    E2eP05Config config = E2eConfigOf(kind);
    if (E2eP05Protect(&config, &tx->counters[kind], frame->data, frame->length) != E2E_P05_OK) {
        return PROTOCOL_ERR_INTERNAL;
    }
    return PROTOCOL_OK;
}

/* Shape and CRC check on a copy of the counter state; the caller commits it after the field
 * checks passed. */
ProtocolStatus ProtocolFrameCheck(const ProtocolRxState *rx, ProtocolFrameKind kind,
                                  const HalCanFrame *frame, E2eP05CheckState *newState,
                                  ProtocolCounterCheck *verdict)
{
    E2eP05Config config = E2eConfigOf(kind);
    E2eP05CheckStatus result = E2E_P05_CHECK_ERROR;
    bool isFd;

    if ((frame->flags & HAL_CAN_FLAG_EXTENDED) != 0u) {
        return PROTOCOL_ERR_UNKNOWN_ID;
    }
    if (frame->id != frameDefs[kind].id) {
        return PROTOCOL_ERR_WRONG_KIND;
    }
    if (frame->length != frameDefs[kind].length) {
        return PROTOCOL_ERR_WRONG_LENGTH;
    }
    isFd = (frame->flags & HAL_CAN_FLAG_FD) != 0u;
    if (isFd != frameDefs[kind].fd) {
        return PROTOCOL_ERR_WRONG_FORMAT;
    }
    *newState = rx->counters[kind];
    if (E2eP05Check(&config, newState, frame->data, frame->length, &result) != E2E_P05_OK) {
        return PROTOCOL_ERR_INTERNAL;
    }
    if (result == E2E_P05_CHECK_ERROR) {
        return PROTOCOL_ERR_CRC;
    }
    *verdict = result;
    return PROTOCOL_OK;
}

void ProtocolFrameCommit(ProtocolRxState *rx, ProtocolFrameKind kind,
                         const E2eP05CheckState *newState, ProtocolCounterCheck verdict,
                         ProtocolCounterCheck *counter)
{
    rx->counters[kind] = *newState;
    *counter = verdict;
}

/* A frame with a good CRC and a field out of range: the E2E check has judged it (Profile 5 takes
 * the counter of every CRC-valid frame), so the counter is committed and its verdict reported;
 * only then is the content refused. One rule whether a range check sits here or in the caller. */
ProtocolStatus ProtocolRangeError(ProtocolRxState *rx, ProtocolFrameKind kind,
                                  const E2eP05CheckState *newState, ProtocolCounterCheck verdict,
                                  ProtocolCounterCheck *counter)
{
    ProtocolFrameCommit(rx, kind, newState, verdict, counter);
    return PROTOCOL_ERR_RANGE;
}

/* ---- init / identify ---------------------------------------------------------------------- */
ProtocolStatus ProtocolTxInitialise(ProtocolTxState *tx)
{
    uint32_t k;
    if (tx == NULL) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    for (k = 0u; k < (uint32_t)PROTOCOL_FRAME_KIND_COUNT; ++k) {
        if (E2eP05ProtectInitialise(&tx->counters[k]) != E2E_P05_OK) {
            return PROTOCOL_ERR_INTERNAL;
        }
    }
    return PROTOCOL_OK;
}

ProtocolStatus ProtocolRxInitialise(ProtocolRxState *rx)
{
    uint32_t k;
    if (rx == NULL) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    for (k = 0u; k < (uint32_t)PROTOCOL_FRAME_KIND_COUNT; ++k) {
        if (E2eP05CheckInitialise(&rx->counters[k]) != E2E_P05_OK) {
            return PROTOCOL_ERR_INTERNAL;
        }
    }
    return PROTOCOL_OK;
}

ProtocolStatus ProtocolRxResync(ProtocolRxState *rx, ProtocolFrameKind kind)
{
    if (rx == NULL) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    if ((unsigned)kind >= (unsigned)PROTOCOL_FRAME_KIND_COUNT) {
        return PROTOCOL_ERR_RANGE;
    }
    if (E2eP05CheckInitialise(&rx->counters[kind]) != E2E_P05_OK) {
        return PROTOCOL_ERR_INTERNAL;
    }
    return PROTOCOL_OK;
}

const char *ProtocolStatusName(ProtocolStatus status)
{
    static const char *const names[] = { "ok",
                                         "null pointer",
                                         "unknown identifier",
                                         "wrong frame kind",
                                         "wrong length",
                                         "wrong format (FD flag)",
                                         "CRC mismatch",
                                         "value out of range",
                                         "internal error" };
    const uint32_t i = (uint32_t)status;
    return (i < sizeof(names) / sizeof(names[0])) ? names[i] : "unknown protocol status";
}

ProtocolStatus ProtocolExactIdFilters(uint32_t kinds, HalCanFilter *filters, uint8_t capacity,
                                      uint8_t *count)
{
    uint32_t k;
    uint8_t n = 0u;
    if ((filters == NULL) || (count == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    for (k = 0u; k < (uint32_t)PROTOCOL_FRAME_KIND_COUNT; ++k) {
        if ((kinds & PROTOCOL_KIND_BIT(k)) != 0u) {
            n++;
        }
    }
    if (n > capacity) {
        return PROTOCOL_ERR_RANGE;
    }
    n = 0u;
    for (k = 0u; k < (uint32_t)PROTOCOL_FRAME_KIND_COUNT; ++k) {
        if ((kinds & PROTOCOL_KIND_BIT(k)) != 0u) {
            filters[n].id = frameDefs[k].id;
            filters[n].mask = HAL_CAN_STD_ID_MAX;
            filters[n].extended = false;
            filters[n].matchExtended = true;
            n++;
        }
    }
    *count = n;
    return PROTOCOL_OK;
}

ProtocolStatus ProtocolIdentify(const HalCanFrame *frame, ProtocolFrameKind *kind)
{
    uint32_t k;
    if ((frame == NULL) || (kind == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    if ((frame->flags & HAL_CAN_FLAG_EXTENDED) != 0u) {
        return PROTOCOL_ERR_UNKNOWN_ID;
    }
    for (k = 0u; k < (uint32_t)PROTOCOL_FRAME_KIND_COUNT; ++k) {
        if (frameDefs[k].id == frame->id) {
            *kind = (ProtocolFrameKind)k;
            return PROTOCOL_OK;
        }
    }
    return PROTOCOL_ERR_UNKNOWN_ID;
}

ProtocolStatus ProtocolFrameInfo(ProtocolFrameKind kind, uint32_t *id, uint8_t *length,
                                 uint16_t *dataId, bool *fd)
{
    if ((id == NULL) || (length == NULL) || (dataId == NULL) || (fd == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    if ((unsigned)kind >= (unsigned)PROTOCOL_FRAME_KIND_COUNT) {
        return PROTOCOL_ERR_RANGE;
    }
    *id = frameDefs[kind].id;
    *length = frameDefs[kind].length;
    *dataId = (uint16_t)(PROTOCOL_DATA_ID_BASE | frameDefs[kind].id);
    *fd = frameDefs[kind].fd;
    return PROTOCOL_OK;
}

/* ---- by kind: the one place that maps a frame kind to its encoder ---------------------------- */
/* (the decoders' map is ProtocolDecodeKind in protocol.h, inline so that an image links only the
 * decoders of the kinds it accepts) */
ProtocolStatus ProtocolDecodeAs(ProtocolRxState *rx, const HalCanFrame *frame,
                                ProtocolFrameKind kind, ProtocolPayload *payload,
                                ProtocolCounterCheck *counter)
{
    return ProtocolDecodeKind(rx, frame, kind, PROTOCOL_KINDS_ALL, payload, counter);
}

ProtocolStatus ProtocolEncode(ProtocolTxState *tx, ProtocolFrameKind kind,
                              const ProtocolPayload *payload, HalCanFrame *frame)
{
    ProtocolStatus status;
    if (payload == NULL) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    switch (kind) {
    case PROTOCOL_FRAME_COMMAND:
        status = ProtocolEncodeCommand(tx, &payload->command, frame);
        break;
    case PROTOCOL_FRAME_GYRO_FD: status = ProtocolEncodeGyroFd(tx, &payload->gyroFd, frame); break;
    case PROTOCOL_FRAME_GYRO_CLASSIC:
        status = ProtocolEncodeGyroClassic(tx, &payload->gyroClassic, frame);
        break;
    case PROTOCOL_FRAME_ATTITUDE:
        status = ProtocolEncodeAttitude(tx, &payload->attitude, frame);
        break;
    case PROTOCOL_FRAME_STATUS: status = ProtocolEncodeStatus(tx, &payload->status, frame); break;
    case PROTOCOL_FRAME_ROBUST: status = ProtocolEncodeRobust(tx, &payload->robust, frame); break;
    case PROTOCOL_FRAME_TRUTH: status = ProtocolEncodeTruth(tx, &payload->truth, frame); break;
    case PROTOCOL_FRAME_END_OF_RUN:
        status = ProtocolEncodeEndOfRun(tx, &payload->endOfRun, frame);
        break;
    case PROTOCOL_FRAME_AUTH_COMMAND:
        status = ProtocolEncodeAuthCommand(tx, &payload->authCommand, frame);
        break;
    default: status = PROTOCOL_ERR_RANGE; break;
    }
    return status;
}
