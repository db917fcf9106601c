/*
 * protocol_command.c — encoders and decoders of the host's frames: Command and EndOfRun (see
 * protocol.h, lib/coneatt_can/coneatt.dbc). The framing is protocol.c.
 *
 * Bit positions below are DBC start bits (little endian, LSB first): bit n = bit n%8 of byte n/8.
 */
#include "protocol.h"
#include "protocol_internal.h"

#include <stddef.h>
#include <string.h>

/* ---- bit positions ---------------------------------------------------------------------- */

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

/* ---- field validation ------------------------------------------------------------------- */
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
    case PROTOCOL_CMD_SET_CORRECTION: return command->correctionMode <= 1u;
    case PROTOCOL_CMD_SET_OUTPUT_RATE:
    case PROTOCOL_CMD_REQUEST_STATUS: return true;
    case PROTOCOL_CMD_CONFIGURE:
        return (command->sampleRateHz >= 1u) &&
               (command->sampleRateHz <= PROTOCOL_SAMPLE_RATE_MAX_HZ) &&
               (command->referenceNutation >= 0) &&
               (command->referenceNutation < ANGLE32_HALF_PI) && (command->correctionMode <= 1u);
    default: return false;
    }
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
    ProtocolBeginFrame(PROTOCOL_FRAME_COMMAND, frame);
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
    return ProtocolFinishFrame(tx, PROTOCOL_FRAME_COMMAND, frame);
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
    status = ProtocolCheckFrame(rx, PROTOCOL_FRAME_COMMAND, frame, &newState, &verdict);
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
        return ProtocolRangeError(rx, PROTOCOL_FRAME_COMMAND, &newState, verdict, counter);
    }
    *command = out;
    ProtocolCommitFrame(rx, PROTOCOL_FRAME_COMMAND, &newState, verdict, counter);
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
    ProtocolBeginFrame(PROTOCOL_FRAME_END_OF_RUN, frame);
    PutBits(frame->data, EOR_REASON, 8u, endOfRun->reason);
    PutBits(frame->data, EOR_SAMPLES, 32u, endOfRun->samplesSent);
    return ProtocolFinishFrame(tx, PROTOCOL_FRAME_END_OF_RUN, frame);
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
    status = ProtocolCheckFrame(rx, PROTOCOL_FRAME_END_OF_RUN, frame, &newState, &verdict);
    if (status != PROTOCOL_OK) {
        return status;
    }
    (void)memset(&out, 0, sizeof(out));
    out.reason = GetU8(frame->data, EOR_REASON, 8u);
    out.samplesSent = GetU32(frame->data, EOR_SAMPLES, 32u);
    if (out.reason > 1u) {
        return ProtocolRangeError(rx, PROTOCOL_FRAME_END_OF_RUN, &newState, verdict, counter);
    }
    *endOfRun = out;
    ProtocolCommitFrame(rx, PROTOCOL_FRAME_END_OF_RUN, &newState, verdict, counter);
    return PROTOCOL_OK;
}
