/*
 * protocol_telemetry.c — encoders and decoders of the data frames: GyroFd, GyroClassic, Attitude,
 * Truth and Status (see protocol.h, lib/coneatt_can/coneatt.dbc). The framing is protocol.c.
 *
 * Bit positions below are DBC start bits (little endian, LSB first): bit n = bit n%8 of byte n/8.
 */
#include "protocol.h"
#include "protocol_internal.h"

#include <stddef.h>
#include <string.h>

/* ---- bit positions ---------------------------------------------------------------------- */

/* GyroFd */
#define GFD_FIRST_SEQUENCE 24u  /* 32 bits */
#define GFD_COUNT          56u  /* 4 bits */
#define GFD_RESERVED_A     60u  /* 4 bits */
#define GFD_FLAGS          64u  /* 4 bits per sample: sat x, y, z, fault */
#define GFD_RATES          84u  /* 28 bits per axis, 84 per sample */
#define GFD_RESERVED_B     504u /* 8 bits */

/* GyroClassic */
#define GCL_SEQUENCE  24u /* 8 bits */
#define GCL_AXIS      32u /* 2 bits (multiplexer) */
#define GCL_SATURATED 34u
#define GCL_FAULT     35u
#define GCL_RATE      36u /* 28 bits */

/* Attitude and Truth */
#define ATT_MODE         24u  /* 8 bits (Truth: ScenarioId) */
#define ATT_SAMPLE_INDEX 32u  /* 32 bits */
#define ATT_PRECESSION   64u  /* 64 bits */
#define ATT_NUTATION     128u /* 32 bits */
#define ATT_SPIN         160u /* 64 bits */
#define ATT_FLAGS        224u /* 8 bits (Truth: reserved, 32 bits) */
#define ATT_HEALTH       232u /* 8 bits */
#define ATT_SUBSTITUTED  240u /* 16 bits */
#define ATT_FLAGS_KNOWN  0x3Fu

/* Status */
#define ST_HEALTH           24u
#define ST_COUNTERS         32u /* 14 x 32 bits, uptime first */
#define ST_COUNTER_COUNT    14u
#define ST_LAST_COMMAND     480u /* 4 bits */
#define ST_LAST_RESULT      484u /* 4 bits */
#define ST_BUS_STATE        488u /* 2 bits */
#define ST_MODE             490u /* 2 bits */
#define ST_PROTOCOL_VERSION 492u /* 4 bits */
#define ST_TEC              496u
#define ST_REC              504u

/* ---- field validation (shared by encoders and decoders) ------------------------------------ */
static bool RateValid(int32_t rate)
{
    return (rate >= PROTOCOL_RATE_MIN) && (rate <= PROTOCOL_RATE_MAX);
}

static bool GyroBlockValid(const ProtocolGyroBlock *block)
{
    uint32_t i;
    uint32_t a;
    if ((block->count == 0u) || (block->count > PROTOCOL_GYRO_FD_MAX_SAMPLES)) {
        return false;
    }
    for (i = 0u; i < PROTOCOL_GYRO_FD_MAX_SAMPLES; ++i) {
        if ((block->flags[i] & (uint8_t)~0x0Fu) != 0u) {
            return false;
        }
        for (a = 0u; a < 3u; ++a) {
            if (!RateValid(block->rate[i][a])) {
                return false;
            }
            if ((i >= block->count) && (block->rate[i][a] != 0)) {
                return false; /* unused slots must be zero */
            }
        }
        if ((i >= block->count) && (block->flags[i] != 0u)) {
            return false;
        }
    }
    return true;
}

bool ProtocolGyroAxisValid(const ProtocolGyroAxis *axis)
{
    return (axis->axis <= 2u) &&
           ((axis->flags & (uint8_t) ~(PROTOCOL_GYRO_SAT_X | PROTOCOL_GYRO_FAULT)) == 0u) &&
           RateValid(axis->rate);
}

static bool AttitudeValid(const ProtocolAttitude *attitude)
{
    return (attitude->correctionMode <= 2u) && (attitude->health <= 3u) &&
           ((attitude->flags & (uint8_t)~ATT_FLAGS_KNOWN) == 0u);
}

static bool StatusValid(const ProtocolStatusFrame *status)
{
    return (status->health <= 3u) && (status->lastCommand <= (uint8_t)PROTOCOL_CMD_CONFIGURE) &&
           (status->lastCommandResult <= (uint8_t)PROTOCOL_CMD_RESULT_REJECTED_AUTH) &&
           (status->busState <= 3u) && (status->correctionMode <= 2u) &&
           (status->protocolVersion <= 15u);
}

/* ---- GyroFd ------------------------------------------------------------------------------ */
static uint32_t GyroRateBit(uint32_t sample, uint32_t axis)
{
    return GFD_RATES + (sample * 3u + axis) * PROTOCOL_RATE_BITS;
}

ProtocolStatus ProtocolEncodeGyroFd(ProtocolTxState *tx, const ProtocolGyroBlock *block,
                                    HalCanFrame *frame)
{
    uint32_t i;
    uint32_t a;
    if ((tx == NULL) || (block == NULL) || (frame == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    if (!GyroBlockValid(block)) {
        return PROTOCOL_ERR_RANGE;
    }
    ProtocolFrameBegin(PROTOCOL_FRAME_GYRO_FD, frame);
    PutBits(frame->data, GFD_FIRST_SEQUENCE, 32u, block->firstSequence);
    PutBits(frame->data, GFD_COUNT, 4u, block->count);
    for (i = 0u; i < block->count; ++i) {
        PutBits(frame->data, GFD_FLAGS + 4u * i, 4u, block->flags[i]);
        for (a = 0u; a < 3u; ++a) {
            PutSigned(frame->data, GyroRateBit(i, a), PROTOCOL_RATE_BITS, block->rate[i][a]);
        }
    }
    return ProtocolFrameFinish(tx, PROTOCOL_FRAME_GYRO_FD, frame);
}

ProtocolStatus ProtocolDecodeGyroFd(ProtocolRxState *rx, const HalCanFrame *frame,
                                    ProtocolGyroBlock *block, ProtocolCounterCheck *counter)
{
    E2eP05CheckState newState;
    ProtocolCounterCheck verdict = E2E_P05_CHECK_ERROR;
    ProtocolGyroBlock out;
    ProtocolStatus status;
    uint32_t i;
    uint32_t a;

    if ((rx == NULL) || (frame == NULL) || (block == NULL) || (counter == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    status = ProtocolFrameCheck(rx, PROTOCOL_FRAME_GYRO_FD, frame, &newState, &verdict);
    if (status != PROTOCOL_OK) {
        return status;
    }
    if ((GetBits(frame->data, GFD_RESERVED_A, 4u) != 0u) ||
        (GetBits(frame->data, GFD_RESERVED_B, 8u) != 0u)) {
        return ProtocolRangeError(rx, PROTOCOL_FRAME_GYRO_FD, &newState, verdict, counter);
    }
    (void)memset(&out, 0, sizeof(out));
    out.firstSequence = GetU32(frame->data, GFD_FIRST_SEQUENCE, 32u);
    out.count = GetU8(frame->data, GFD_COUNT, 4u);
    /* only the slots SampleCount says are used are read: a DBC-conformant sender may put any
     * value in the others (the DBC cannot express "0 past SampleCount"), so they are ignored */
    for (i = 0u; (i < PROTOCOL_GYRO_FD_MAX_SAMPLES) && (i < out.count); ++i) {
        out.flags[i] = GetU8(frame->data, GFD_FLAGS + 4u * i, 4u);
        for (a = 0u; a < 3u; ++a) {
            out.rate[i][a] = GetS32(frame->data, GyroRateBit(i, a), PROTOCOL_RATE_BITS);
        }
    }
    if (!GyroBlockValid(&out)) {
        return ProtocolRangeError(rx, PROTOCOL_FRAME_GYRO_FD, &newState, verdict, counter);
    }
    *block = out;
    ProtocolFrameCommit(rx, PROTOCOL_FRAME_GYRO_FD, &newState, verdict, counter);
    return PROTOCOL_OK;
}

/* ---- GyroClassic -------------------------------------------------------------------------- */
ProtocolStatus ProtocolEncodeGyroClassic(ProtocolTxState *tx, const ProtocolGyroAxis *axis,
                                         HalCanFrame *frame)
{
    if ((tx == NULL) || (axis == NULL) || (frame == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    if (!ProtocolGyroAxisValid(axis)) {
        return PROTOCOL_ERR_RANGE;
    }
    ProtocolFrameBegin(PROTOCOL_FRAME_GYRO_CLASSIC, frame);
    PutBits(frame->data, GCL_SEQUENCE, 8u, axis->sequenceLow);
    PutBits(frame->data, GCL_AXIS, 2u, axis->axis);
    PutBits(frame->data, GCL_SATURATED, 1u, (axis->flags & PROTOCOL_GYRO_SAT_X) != 0u ? 1u : 0u);
    PutBits(frame->data, GCL_FAULT, 1u, (axis->flags & PROTOCOL_GYRO_FAULT) != 0u ? 1u : 0u);
    PutSigned(frame->data, GCL_RATE, PROTOCOL_RATE_BITS, axis->rate);
    return ProtocolFrameFinish(tx, PROTOCOL_FRAME_GYRO_CLASSIC, frame);
}

ProtocolStatus ProtocolDecodeGyroClassic(ProtocolRxState *rx, const HalCanFrame *frame,
                                         ProtocolGyroAxis *axis, ProtocolCounterCheck *counter)
{
    E2eP05CheckState newState;
    ProtocolCounterCheck verdict = E2E_P05_CHECK_ERROR;
    ProtocolGyroAxis out;
    ProtocolStatus status;

    if ((rx == NULL) || (frame == NULL) || (axis == NULL) || (counter == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    status = ProtocolFrameCheck(rx, PROTOCOL_FRAME_GYRO_CLASSIC, frame, &newState, &verdict);
    if (status != PROTOCOL_OK) {
        return status;
    }
    (void)memset(&out, 0, sizeof(out));
    out.sequenceLow = GetU8(frame->data, GCL_SEQUENCE, 8u);
    out.axis = GetU8(frame->data, GCL_AXIS, 2u);
    out.flags =
        (uint8_t)((GetBits(frame->data, GCL_SATURATED, 1u) != 0u ? PROTOCOL_GYRO_SAT_X : 0u) |
                  (GetBits(frame->data, GCL_FAULT, 1u) != 0u ? PROTOCOL_GYRO_FAULT : 0u));
    out.rate = GetS32(frame->data, GCL_RATE, PROTOCOL_RATE_BITS);
    if (!ProtocolGyroAxisValid(&out)) {
        return ProtocolRangeError(rx, PROTOCOL_FRAME_GYRO_CLASSIC, &newState, verdict, counter);
    }
    *axis = out;
    ProtocolFrameCommit(rx, PROTOCOL_FRAME_GYRO_CLASSIC, &newState, verdict, counter);
    return PROTOCOL_OK;
}

/* ---- Attitude and Truth ----------------------------------------------------------------- */
static void PutAngles(uint8_t *data, uint32_t sampleIndex, int64_t precession, int32_t nutation,
                      int64_t spin)
{
    PutBits(data, ATT_SAMPLE_INDEX, 32u, sampleIndex);
    PutSigned(data, ATT_PRECESSION, 64u, precession);
    PutSigned(data, ATT_NUTATION, 32u, nutation);
    PutSigned(data, ATT_SPIN, 64u, spin);
}

ProtocolStatus ProtocolEncodeAttitude(ProtocolTxState *tx, const ProtocolAttitude *attitude,
                                      HalCanFrame *frame)
{
    if ((tx == NULL) || (attitude == NULL) || (frame == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    if (!AttitudeValid(attitude)) {
        return PROTOCOL_ERR_RANGE;
    }
    ProtocolFrameBegin(PROTOCOL_FRAME_ATTITUDE, frame);
    PutBits(frame->data, ATT_MODE, 8u, attitude->correctionMode);
    PutAngles(frame->data, attitude->sampleIndex, attitude->precession, attitude->nutation,
              attitude->spin);
    PutBits(frame->data, ATT_FLAGS, 8u, attitude->flags);
    PutBits(frame->data, ATT_HEALTH, 8u, attitude->health);
    PutBits(frame->data, ATT_SUBSTITUTED, 16u, attitude->substitutedSamples);
    return ProtocolFrameFinish(tx, PROTOCOL_FRAME_ATTITUDE, frame);
}

ProtocolStatus ProtocolDecodeAttitude(ProtocolRxState *rx, const HalCanFrame *frame,
                                      ProtocolAttitude *attitude, ProtocolCounterCheck *counter)
{
    E2eP05CheckState newState;
    ProtocolCounterCheck verdict = E2E_P05_CHECK_ERROR;
    ProtocolAttitude out;
    ProtocolStatus status;

    if ((rx == NULL) || (frame == NULL) || (attitude == NULL) || (counter == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    status = ProtocolFrameCheck(rx, PROTOCOL_FRAME_ATTITUDE, frame, &newState, &verdict);
    if (status != PROTOCOL_OK) {
        return status;
    }
    (void)memset(&out, 0, sizeof(out));
    out.correctionMode = GetU8(frame->data, ATT_MODE, 8u);
    out.sampleIndex = GetU32(frame->data, ATT_SAMPLE_INDEX, 32u);
    out.precession = GetSigned(frame->data, ATT_PRECESSION, 64u);
    out.nutation = GetS32(frame->data, ATT_NUTATION, 32u);
    out.spin = GetSigned(frame->data, ATT_SPIN, 64u);
    out.flags = GetU8(frame->data, ATT_FLAGS, 8u);
    out.health = GetU8(frame->data, ATT_HEALTH, 8u);
    out.substitutedSamples = (uint16_t)GetBits(frame->data, ATT_SUBSTITUTED, 16u);
    if (!AttitudeValid(&out)) {
        return ProtocolRangeError(rx, PROTOCOL_FRAME_ATTITUDE, &newState, verdict, counter);
    }
    *attitude = out;
    ProtocolFrameCommit(rx, PROTOCOL_FRAME_ATTITUDE, &newState, verdict, counter);
    return PROTOCOL_OK;
}

ProtocolStatus ProtocolEncodeTruth(ProtocolTxState *tx, const ProtocolTruth *truth,
                                   HalCanFrame *frame)
{
    if ((tx == NULL) || (truth == NULL) || (frame == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    ProtocolFrameBegin(PROTOCOL_FRAME_TRUTH, frame);
    PutBits(frame->data, ATT_MODE, 8u, truth->scenarioId);
    PutAngles(frame->data, truth->sampleIndex, truth->precession, truth->nutation, truth->spin);
    return ProtocolFrameFinish(tx, PROTOCOL_FRAME_TRUTH, frame);
}

ProtocolStatus ProtocolDecodeTruth(ProtocolRxState *rx, const HalCanFrame *frame,
                                   ProtocolTruth *truth, ProtocolCounterCheck *counter)
{
    E2eP05CheckState newState;
    ProtocolCounterCheck verdict = E2E_P05_CHECK_ERROR;
    ProtocolTruth out;
    ProtocolStatus status;

    if ((rx == NULL) || (frame == NULL) || (truth == NULL) || (counter == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    status = ProtocolFrameCheck(rx, PROTOCOL_FRAME_TRUTH, frame, &newState, &verdict);
    if (status != PROTOCOL_OK) {
        return status;
    }
    if (GetBits(frame->data, ATT_FLAGS, 32u) != 0u) {
        return ProtocolRangeError(rx, PROTOCOL_FRAME_TRUTH, &newState, verdict, counter);
    }
    (void)memset(&out, 0, sizeof(out));
    out.scenarioId = GetU8(frame->data, ATT_MODE, 8u);
    out.sampleIndex = GetU32(frame->data, ATT_SAMPLE_INDEX, 32u);
    out.precession = GetSigned(frame->data, ATT_PRECESSION, 64u);
    out.nutation = GetS32(frame->data, ATT_NUTATION, 32u);
    out.spin = GetSigned(frame->data, ATT_SPIN, 64u);
    *truth = out;
    ProtocolFrameCommit(rx, PROTOCOL_FRAME_TRUTH, &newState, verdict, counter);
    return PROTOCOL_OK;
}

/* ---- Status --------------------------------------------------------------------------------- */
static void StatusCounters(const ProtocolStatusFrame *status, uint32_t values[ST_COUNTER_COUNT])
{
    values[0] = status->uptimeMs;
    values[1] = status->samplesProcessed;
    values[2] = status->crcErrors;
    values[3] = status->frameErrors;
    values[4] = status->counterErrors;
    values[5] = status->lostSamples;
    values[6] = status->duplicateSamples;
    values[7] = status->outOfOrderSamples;
    values[8] = status->saturations;
    values[9] = status->gyroFaults;
    values[10] = status->busErrors;
    values[11] = status->rejectedCommands;
    values[12] = status->libraryErrors;
    values[13] = status->txErrors;
}

ProtocolStatus ProtocolEncodeStatus(ProtocolTxState *tx, const ProtocolStatusFrame *status,
                                    HalCanFrame *frame)
{
    uint32_t values[ST_COUNTER_COUNT];
    uint32_t i;
    if ((tx == NULL) || (status == NULL) || (frame == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    if (!StatusValid(status)) {
        return PROTOCOL_ERR_RANGE;
    }
    ProtocolFrameBegin(PROTOCOL_FRAME_STATUS, frame);
    PutBits(frame->data, ST_HEALTH, 8u, status->health);
    StatusCounters(status, values);
    for (i = 0u; i < ST_COUNTER_COUNT; ++i) {
        PutBits(frame->data, ST_COUNTERS + 32u * i, 32u, values[i]);
    }
    PutBits(frame->data, ST_LAST_COMMAND, 4u, status->lastCommand);
    PutBits(frame->data, ST_LAST_RESULT, 4u, status->lastCommandResult);
    PutBits(frame->data, ST_BUS_STATE, 2u, status->busState);
    PutBits(frame->data, ST_MODE, 2u, status->correctionMode);
    PutBits(frame->data, ST_PROTOCOL_VERSION, 4u, status->protocolVersion);
    PutBits(frame->data, ST_TEC, 8u, status->txErrorCounter);
    PutBits(frame->data, ST_REC, 8u, status->rxErrorCounter);
    return ProtocolFrameFinish(tx, PROTOCOL_FRAME_STATUS, frame);
}

ProtocolStatus ProtocolDecodeStatus(ProtocolRxState *rx, const HalCanFrame *frame,
                                    ProtocolStatusFrame *status, ProtocolCounterCheck *counter)
{
    E2eP05CheckState newState;
    ProtocolCounterCheck verdict = E2E_P05_CHECK_ERROR;
    ProtocolStatusFrame out;
    ProtocolStatus result;
    uint32_t v[ST_COUNTER_COUNT];
    uint32_t i;

    if ((rx == NULL) || (frame == NULL) || (status == NULL) || (counter == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    result = ProtocolFrameCheck(rx, PROTOCOL_FRAME_STATUS, frame, &newState, &verdict);
    if (result != PROTOCOL_OK) {
        return result;
    }
    for (i = 0u; i < ST_COUNTER_COUNT; ++i) {
        v[i] = GetU32(frame->data, ST_COUNTERS + 32u * i, 32u);
    }
    (void)memset(&out, 0, sizeof(out));
    out.health = GetU8(frame->data, ST_HEALTH, 8u);
    out.uptimeMs = v[0];
    out.samplesProcessed = v[1];
    out.crcErrors = v[2];
    out.frameErrors = v[3];
    out.counterErrors = v[4];
    out.lostSamples = v[5];
    out.duplicateSamples = v[6];
    out.outOfOrderSamples = v[7];
    out.saturations = v[8];
    out.gyroFaults = v[9];
    out.busErrors = v[10];
    out.rejectedCommands = v[11];
    out.libraryErrors = v[12];
    out.txErrors = v[13];
    out.lastCommand = GetU8(frame->data, ST_LAST_COMMAND, 4u);
    out.lastCommandResult = GetU8(frame->data, ST_LAST_RESULT, 4u);
    out.busState = GetU8(frame->data, ST_BUS_STATE, 2u);
    out.correctionMode = GetU8(frame->data, ST_MODE, 2u);
    out.protocolVersion = GetU8(frame->data, ST_PROTOCOL_VERSION, 4u);
    out.txErrorCounter = GetU8(frame->data, ST_TEC, 8u);
    out.rxErrorCounter = GetU8(frame->data, ST_REC, 8u);
    if (!StatusValid(&out)) {
        return ProtocolRangeError(rx, PROTOCOL_FRAME_STATUS, &newState, verdict, counter);
    }
    *status = out;
    ProtocolFrameCommit(rx, PROTOCOL_FRAME_STATUS, &newState, verdict, counter);
    return PROTOCOL_OK;
}
