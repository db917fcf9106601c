/*
 * protocol.c — coneatt CAN frame layouts, see protocol.h and lib/coneatt_can/coneatt.dbc: the
 * frame table, bit packing, E2E protection and every frame's encoder and decoder. GyroClassic
 * reassembly is protocol_classic.c, the unit conversions protocol_units.c.
 *
 * Bit positions below are DBC start bits (little endian, LSB first): bit n = bit n%8 of byte n/8.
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
    { PROTOCOL_ID_ROBUST, PROTOCOL_LEN_ROBUST, true, 15u }
};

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

/* Command */
#define CMD_CODE         24u
#define CMD_ARG0         32u
#define CMD_ARG1         64u
#define CMD_ARG2         96u
#define CMD_CFG_RATE     96u  /* 16 bits */
#define CMD_CFG_MODE     112u /* 8 bits */
#define CMD_CFG_RESERVED 120u /* 8 bits */

/* EndOfRun */
#define EOR_REASON  24u
#define EOR_SAMPLES 32u

/* Angle limits (1e-8 rad) */
#define ANGLE32_TWO_PI  628318531L
#define ANGLE32_PI      314159265L
#define ANGLE32_HALF_PI 157079633L

/* ---- bit helpers -------------------------------------------------------------------------- */
static void PutBits(uint8_t *data, uint32_t start, uint32_t length, uint64_t value)
{
    uint32_t i;
    for (i = 0u; i < length; ++i) {
        uint32_t bit = start + i;
        uint8_t mask = (uint8_t)(1u << (bit % 8u));
        if (((value >> i) & 1u) != 0u) {
            data[bit / 8u] = (uint8_t)(data[bit / 8u] | mask);
        } else {
            data[bit / 8u] = (uint8_t)(data[bit / 8u] & (uint8_t)~mask);
        }
    }
}

static void PutSigned(uint8_t *data, uint32_t start, uint32_t length, int64_t value)
{
    PutBits(data, start, length, (uint64_t)value);
}

static uint64_t GetBits(const uint8_t *data, uint32_t start, uint32_t length)
{
    uint64_t value = 0u;
    uint32_t i;
    for (i = 0u; i < length; ++i) {
        uint32_t bit = start + i;
        if (((unsigned)data[bit / 8u] & (1u << (bit % 8u))) != 0u) {
            value |= (uint64_t)1u << i;
        }
    }
    return value;
}

static int64_t GetSigned(const uint8_t *data, uint32_t start, uint32_t length)
{
    uint64_t raw = GetBits(data, start, length);
    const uint32_t signBit = length - 1u; /* callers pass 1 <= length <= 64 */
    if ((length < 64u) && (((raw >> signBit) & 1u) != 0u)) {
        raw |= ~(((uint64_t)1u << length) - 1u); /* sign extension */
    }
    return (int64_t)raw;
}

static uint32_t GetU32(const uint8_t *data, uint32_t start, uint32_t length)
{
    return (uint32_t)GetBits(data, start, length);
}

static uint8_t GetU8(const uint8_t *data, uint32_t start, uint32_t length)
{
    return (uint8_t)GetBits(data, start, length);
}

static int32_t GetS32(const uint8_t *data, uint32_t start, uint32_t length)
{
    return (int32_t)GetSigned(data, start, length);
}

/* ---- common encode / decode ---------------------------------------------------------------- */
static E2eP05Config E2eConfigOf(ProtocolFrameKind kind)
{
    E2eP05Config config;
    config.dataId = (uint16_t)(PROTOCOL_DATA_ID_BASE | frameDefs[kind].id);
    config.dataLength = frameDefs[kind].length;
    config.maxDeltaCounter = frameDefs[kind].maxDeltaCounter;
    return config;
}

static void BeginFrame(ProtocolFrameKind kind, HalCanFrame *frame)
{
    (void)memset(frame, 0, sizeof(*frame));
    frame->id = frameDefs[kind].id;
    frame->length = frameDefs[kind].length;
    frame->flags = frameDefs[kind].fd ? (uint8_t)(HAL_CAN_FLAG_FD | HAL_CAN_FLAG_BRS) : 0u;
}

static ProtocolStatus FinishFrame(ProtocolTxState *tx, ProtocolFrameKind kind, HalCanFrame *frame)
{
    E2eP05Config config = E2eConfigOf(kind);
    if (E2eP05Protect(&config, &tx->counters[kind], frame->data, frame->length) != E2E_P05_OK) {
        return PROTOCOL_ERR_INTERNAL;
    }
    return PROTOCOL_OK;
}

/* Shape and CRC check on a copy of the counter state; the caller commits it after the field
 * checks passed. */
static ProtocolStatus CheckFrame(const ProtocolRxState *rx, ProtocolFrameKind kind,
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

static void CommitFrame(ProtocolRxState *rx, ProtocolFrameKind kind,
                        const E2eP05CheckState *newState, ProtocolCounterCheck verdict,
                        ProtocolCounterCheck *counter)
{
    rx->counters[kind] = *newState;
    *counter = verdict;
}

/* The frame steps for the codec's other sources (protocol_internal.h). */
void ProtocolFrameBegin(ProtocolFrameKind kind, HalCanFrame *frame)
{
    BeginFrame(kind, frame);
}

ProtocolStatus ProtocolFrameFinish(ProtocolTxState *tx, ProtocolFrameKind kind, HalCanFrame *frame)
{
    return FinishFrame(tx, kind, frame);
}

ProtocolStatus ProtocolFrameCheck(const ProtocolRxState *rx, ProtocolFrameKind kind,
                                  const HalCanFrame *frame, E2eP05CheckState *newState,
                                  ProtocolCounterCheck *verdict)
{
    return CheckFrame(rx, kind, frame, newState, verdict);
}

void ProtocolFrameCommit(ProtocolRxState *rx, ProtocolFrameKind kind,
                         const E2eP05CheckState *newState, ProtocolCounterCheck verdict,
                         ProtocolCounterCheck *counter)
{
    CommitFrame(rx, kind, newState, verdict, counter);
}

/* ---- init / identify ---------------------------------------------------------------------- */
ProtocolStatus ProtocolTxInit(ProtocolTxState *tx)
{
    uint32_t k;
    if (tx == NULL) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    for (k = 0u; k < (uint32_t)PROTOCOL_FRAME_KIND_COUNT; ++k) {
        if (E2eP05ProtectInit(&tx->counters[k]) != E2E_P05_OK) {
            return PROTOCOL_ERR_INTERNAL;
        }
    }
    return PROTOCOL_OK;
}

ProtocolStatus ProtocolRxInit(ProtocolRxState *rx)
{
    uint32_t k;
    if (rx == NULL) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    for (k = 0u; k < (uint32_t)PROTOCOL_FRAME_KIND_COUNT; ++k) {
        if (E2eP05CheckInit(&rx->counters[k]) != E2E_P05_OK) {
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
    if (E2eP05CheckInit(&rx->counters[kind]) != E2E_P05_OK) {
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
           (status->lastCommandResult <= (uint8_t)PROTOCOL_CMD_RESULT_FAILED) &&
           (status->busState <= 3u) && (status->correctionMode <= 2u) &&
           (status->protocolVersion <= 15u);
}

static bool Angle2PiValid(int32_t angle)
{
    return (angle >= -ANGLE32_TWO_PI) && (angle <= ANGLE32_TWO_PI);
}

static bool CommandValid(const ProtocolCommand *command)
{
    switch (command->code) {
    case PROTOCOL_CMD_RESET:
        return Angle2PiValid(command->initialPrecession) && Angle2PiValid(command->initialSpin) &&
               (command->initialNutation > 0) && (command->initialNutation < ANGLE32_PI);
    case PROTOCOL_CMD_SET_CORRECTION: return command->correctionMode <= 2u;
    case PROTOCOL_CMD_SET_OUTPUT_RATE:
    case PROTOCOL_CMD_REQUEST_STATUS: return true;
    case PROTOCOL_CMD_CONFIGURE:
        return (command->sampleRateHz >= 1u) &&
               (command->sampleRateHz <= PROTOCOL_SAMPLE_RATE_MAX_HZ) &&
               (command->referenceNutation >= 0) &&
               (command->referenceNutation < ANGLE32_HALF_PI) && (command->correctionMode <= 2u);
    default: return false;
    }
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
    BeginFrame(PROTOCOL_FRAME_GYRO_FD, frame);
    PutBits(frame->data, GFD_FIRST_SEQUENCE, 32u, block->firstSequence);
    PutBits(frame->data, GFD_COUNT, 4u, block->count);
    for (i = 0u; i < block->count; ++i) {
        PutBits(frame->data, GFD_FLAGS + 4u * i, 4u, block->flags[i]);
        for (a = 0u; a < 3u; ++a) {
            PutSigned(frame->data, GyroRateBit(i, a), PROTOCOL_RATE_BITS, block->rate[i][a]);
        }
    }
    return FinishFrame(tx, PROTOCOL_FRAME_GYRO_FD, frame);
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
    status = CheckFrame(rx, PROTOCOL_FRAME_GYRO_FD, frame, &newState, &verdict);
    if (status != PROTOCOL_OK) {
        return status;
    }
    if ((GetBits(frame->data, GFD_RESERVED_A, 4u) != 0u) ||
        (GetBits(frame->data, GFD_RESERVED_B, 8u) != 0u)) {
        return PROTOCOL_ERR_RANGE;
    }
    (void)memset(&out, 0, sizeof(out));
    out.firstSequence = GetU32(frame->data, GFD_FIRST_SEQUENCE, 32u);
    out.count = GetU8(frame->data, GFD_COUNT, 4u);
    for (i = 0u; i < PROTOCOL_GYRO_FD_MAX_SAMPLES; ++i) {
        out.flags[i] = GetU8(frame->data, GFD_FLAGS + 4u * i, 4u);
        for (a = 0u; a < 3u; ++a) {
            out.rate[i][a] = GetS32(frame->data, GyroRateBit(i, a), PROTOCOL_RATE_BITS);
        }
    }
    if (!GyroBlockValid(&out)) {
        return PROTOCOL_ERR_RANGE;
    }
    *block = out;
    CommitFrame(rx, PROTOCOL_FRAME_GYRO_FD, &newState, verdict, counter);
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
    BeginFrame(PROTOCOL_FRAME_GYRO_CLASSIC, frame);
    PutBits(frame->data, GCL_SEQUENCE, 8u, axis->sequenceLow);
    PutBits(frame->data, GCL_AXIS, 2u, axis->axis);
    PutBits(frame->data, GCL_SATURATED, 1u, (axis->flags & PROTOCOL_GYRO_SAT_X) != 0u ? 1u : 0u);
    PutBits(frame->data, GCL_FAULT, 1u, (axis->flags & PROTOCOL_GYRO_FAULT) != 0u ? 1u : 0u);
    PutSigned(frame->data, GCL_RATE, PROTOCOL_RATE_BITS, axis->rate);
    return FinishFrame(tx, PROTOCOL_FRAME_GYRO_CLASSIC, frame);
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
    status = CheckFrame(rx, PROTOCOL_FRAME_GYRO_CLASSIC, frame, &newState, &verdict);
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
        return PROTOCOL_ERR_RANGE;
    }
    *axis = out;
    CommitFrame(rx, PROTOCOL_FRAME_GYRO_CLASSIC, &newState, verdict, counter);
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
    BeginFrame(PROTOCOL_FRAME_ATTITUDE, frame);
    PutBits(frame->data, ATT_MODE, 8u, attitude->correctionMode);
    PutAngles(frame->data, attitude->sampleIndex, attitude->precession, attitude->nutation,
              attitude->spin);
    PutBits(frame->data, ATT_FLAGS, 8u, attitude->flags);
    PutBits(frame->data, ATT_HEALTH, 8u, attitude->health);
    PutBits(frame->data, ATT_SUBSTITUTED, 16u, attitude->substitutedSamples);
    return FinishFrame(tx, PROTOCOL_FRAME_ATTITUDE, frame);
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
    status = CheckFrame(rx, PROTOCOL_FRAME_ATTITUDE, frame, &newState, &verdict);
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
        return PROTOCOL_ERR_RANGE;
    }
    *attitude = out;
    CommitFrame(rx, PROTOCOL_FRAME_ATTITUDE, &newState, verdict, counter);
    return PROTOCOL_OK;
}

ProtocolStatus ProtocolEncodeTruth(ProtocolTxState *tx, const ProtocolTruth *truth,
                                   HalCanFrame *frame)
{
    if ((tx == NULL) || (truth == NULL) || (frame == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    BeginFrame(PROTOCOL_FRAME_TRUTH, frame);
    PutBits(frame->data, ATT_MODE, 8u, truth->scenarioId);
    PutAngles(frame->data, truth->sampleIndex, truth->precession, truth->nutation, truth->spin);
    return FinishFrame(tx, PROTOCOL_FRAME_TRUTH, frame);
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
    status = CheckFrame(rx, PROTOCOL_FRAME_TRUTH, frame, &newState, &verdict);
    if (status != PROTOCOL_OK) {
        return status;
    }
    if (GetBits(frame->data, ATT_FLAGS, 32u) != 0u) {
        return PROTOCOL_ERR_RANGE;
    }
    (void)memset(&out, 0, sizeof(out));
    out.scenarioId = GetU8(frame->data, ATT_MODE, 8u);
    out.sampleIndex = GetU32(frame->data, ATT_SAMPLE_INDEX, 32u);
    out.precession = GetSigned(frame->data, ATT_PRECESSION, 64u);
    out.nutation = GetS32(frame->data, ATT_NUTATION, 32u);
    out.spin = GetSigned(frame->data, ATT_SPIN, 64u);
    *truth = out;
    CommitFrame(rx, PROTOCOL_FRAME_TRUTH, &newState, verdict, counter);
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
    BeginFrame(PROTOCOL_FRAME_STATUS, frame);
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
    return FinishFrame(tx, PROTOCOL_FRAME_STATUS, frame);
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
    result = CheckFrame(rx, PROTOCOL_FRAME_STATUS, frame, &newState, &verdict);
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
        return PROTOCOL_ERR_RANGE;
    }
    *status = out;
    CommitFrame(rx, PROTOCOL_FRAME_STATUS, &newState, verdict, counter);
    return PROTOCOL_OK;
}

/* ---- Command ------------------------------------------------------------------------------ */
ProtocolStatus ProtocolEncodeCommand(ProtocolTxState *tx, const ProtocolCommand *command,
                                     HalCanFrame *frame)
{
    if ((tx == NULL) || (command == NULL) || (frame == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    if (!CommandValid(command)) {
        return PROTOCOL_ERR_RANGE;
    }
    BeginFrame(PROTOCOL_FRAME_COMMAND, frame);
    PutBits(frame->data, CMD_CODE, 8u, command->code);
    switch (command->code) {
    case PROTOCOL_CMD_RESET:
        PutSigned(frame->data, CMD_ARG0, 32u, command->initialPrecession);
        PutSigned(frame->data, CMD_ARG1, 32u, command->initialNutation);
        PutSigned(frame->data, CMD_ARG2, 32u, command->initialSpin);
        break;
    case PROTOCOL_CMD_SET_CORRECTION:
        PutBits(frame->data, CMD_ARG0, 8u, command->correctionMode);
        break;
    case PROTOCOL_CMD_SET_OUTPUT_RATE:
        PutBits(frame->data, CMD_ARG0, 16u, command->outputRateHz);
        break;
    case PROTOCOL_CMD_CONFIGURE:
        PutBits(frame->data, CMD_ARG0, 32u, command->sampleRateHz);
        PutSigned(frame->data, CMD_ARG1, 32u, command->referenceNutation);
        PutBits(frame->data, CMD_CFG_RATE, 16u, command->outputRateHz);
        PutBits(frame->data, CMD_CFG_MODE, 8u, command->correctionMode);
        break;
    default: /* REQUEST_STATUS: no argument */ break;
    }
    return FinishFrame(tx, PROTOCOL_FRAME_COMMAND, frame);
}

/* True when bits [start, PROTOCOL_LEN_COMMAND*8) are all zero. */
static bool CommandTailZero(const uint8_t *data, uint32_t start)
{
    uint32_t bit;
    for (bit = start; bit < PROTOCOL_LEN_COMMAND * 8u; bit += 8u) {
        if (GetBits(data, bit, 8u) != 0u) {
            return false;
        }
    }
    return true;
}

ProtocolStatus ProtocolDecodeCommand(ProtocolRxState *rx, const HalCanFrame *frame,
                                     ProtocolCommand *command, ProtocolCounterCheck *counter)
{
    E2eP05CheckState newState;
    ProtocolCounterCheck verdict = E2E_P05_CHECK_ERROR;
    ProtocolCommand out;
    ProtocolStatus status;
    bool tailZero;

    if ((rx == NULL) || (frame == NULL) || (command == NULL) || (counter == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    status = CheckFrame(rx, PROTOCOL_FRAME_COMMAND, frame, &newState, &verdict);
    if (status != PROTOCOL_OK) {
        return status;
    }
    (void)memset(&out, 0, sizeof(out));
    out.code = GetU8(frame->data, CMD_CODE, 8u);
    switch (out.code) {
    case PROTOCOL_CMD_RESET:
        out.initialPrecession = GetS32(frame->data, CMD_ARG0, 32u);
        out.initialNutation = GetS32(frame->data, CMD_ARG1, 32u);
        out.initialSpin = GetS32(frame->data, CMD_ARG2, 32u);
        tailZero = true;
        break;
    case PROTOCOL_CMD_SET_CORRECTION:
        out.correctionMode = GetU8(frame->data, CMD_ARG0, 8u);
        tailZero = CommandTailZero(frame->data, CMD_ARG0 + 8u);
        break;
    case PROTOCOL_CMD_SET_OUTPUT_RATE:
        out.outputRateHz = (uint16_t)GetBits(frame->data, CMD_ARG0, 16u);
        tailZero = CommandTailZero(frame->data, CMD_ARG0 + 16u);
        break;
    case PROTOCOL_CMD_REQUEST_STATUS: tailZero = CommandTailZero(frame->data, CMD_ARG0); break;
    case PROTOCOL_CMD_CONFIGURE:
        out.sampleRateHz = GetU32(frame->data, CMD_ARG0, 32u);
        out.referenceNutation = GetS32(frame->data, CMD_ARG1, 32u);
        out.outputRateHz = (uint16_t)GetBits(frame->data, CMD_CFG_RATE, 16u);
        out.correctionMode = GetU8(frame->data, CMD_CFG_MODE, 8u);
        tailZero = CommandTailZero(frame->data, CMD_CFG_RESERVED);
        break;
    default: tailZero = false; break;
    }
    if (!tailZero || !CommandValid(&out)) {
        return PROTOCOL_ERR_RANGE;
    }
    *command = out;
    CommitFrame(rx, PROTOCOL_FRAME_COMMAND, &newState, verdict, counter);
    return PROTOCOL_OK;
}

/* ---- EndOfRun ----------------------------------------------------------------------------- */
ProtocolStatus ProtocolEncodeEndOfRun(ProtocolTxState *tx, const ProtocolEndOfRun *endOfRun,
                                      HalCanFrame *frame)
{
    if ((tx == NULL) || (endOfRun == NULL) || (frame == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    if (endOfRun->reason > 1u) {
        return PROTOCOL_ERR_RANGE;
    }
    BeginFrame(PROTOCOL_FRAME_END_OF_RUN, frame);
    PutBits(frame->data, EOR_REASON, 8u, endOfRun->reason);
    PutBits(frame->data, EOR_SAMPLES, 32u, endOfRun->samplesSent);
    return FinishFrame(tx, PROTOCOL_FRAME_END_OF_RUN, frame);
}

ProtocolStatus ProtocolDecodeEndOfRun(ProtocolRxState *rx, const HalCanFrame *frame,
                                      ProtocolEndOfRun *endOfRun, ProtocolCounterCheck *counter)
{
    E2eP05CheckState newState;
    ProtocolCounterCheck verdict = E2E_P05_CHECK_ERROR;
    ProtocolEndOfRun out;
    ProtocolStatus status;

    if ((rx == NULL) || (frame == NULL) || (endOfRun == NULL) || (counter == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    status = CheckFrame(rx, PROTOCOL_FRAME_END_OF_RUN, frame, &newState, &verdict);
    if (status != PROTOCOL_OK) {
        return status;
    }
    (void)memset(&out, 0, sizeof(out));
    out.reason = GetU8(frame->data, EOR_REASON, 8u);
    out.samplesSent = GetU32(frame->data, EOR_SAMPLES, 32u);
    if (out.reason > 1u) {
        return PROTOCOL_ERR_RANGE;
    }
    *endOfRun = out;
    CommitFrame(rx, PROTOCOL_FRAME_END_OF_RUN, &newState, verdict, counter);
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
    default: status = PROTOCOL_ERR_RANGE; break;
    }
    return status;
}
