/*
 * protocol_command.c — encoders and decoders of the host's frames: Command, AuthCommand (the
 * SecOC-style authenticated command; the MAC itself is computed by the caller, who holds the
 * key) and EndOfRun (see protocol.h, lib/coneatt_can/coneatt.dbc). The framing is protocol.c.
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

/* AuthCommand: the Command's bytes 3..15, then freshness, MAC, reserved */
#define AUTH_COMMAND_FIRST 3u   /* byte */
#define AUTH_COMMAND_BYTES 13u  /* bytes 3..15 */
#define AUTH_FRESHNESS     128u /* 32 bits */
#define AUTH_MAC_FIRST     20u  /* byte; PROTOCOL_AUTH_MAC_BYTES bytes */
#define AUTH_RESERVED      224u /* 32 bits */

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
/* ---- Command ------------------------------------------------------------------------------ */
/* The command's code and arguments into bytes 3..15 (the same layout in Command and AuthCommand;
 * the bytes past the arguments stay as they are: 0 from ProtocolFrameBegin). */
static void PutCommandFields(uint8_t *data, const ProtocolCommand *command)
{
    PutBits(data, CMD_CODE, 8u, command->code);
    switch (command->code) {
    case PROTOCOL_CMD_RESET:
        PutSigned(data, CMD_ARG0, 32u, command->initialPrecession);
        PutSigned(data, CMD_ARG1, 32u, command->initialNutation);
        PutSigned(data, CMD_ARG2, 32u, command->initialSpin);
        break;
    case PROTOCOL_CMD_SET_CORRECTION: PutBits(data, CMD_ARG0, 8u, command->correctionMode); break;
    case PROTOCOL_CMD_SET_OUTPUT_RATE: PutBits(data, CMD_ARG0, 16u, command->outputRateHz); break;
    case PROTOCOL_CMD_CONFIGURE:
        PutBits(data, CMD_ARG0, 32u, command->sampleRateHz);
        PutSigned(data, CMD_ARG1, 32u, command->referenceNutation);
        PutBits(data, CMD_CFG_RATE, 16u, command->outputRateHz);
        PutBits(data, CMD_CFG_MODE, 8u, command->correctionMode);
        break;
    default: /* REQUEST_STATUS: no argument */ break;
    }
}

ProtocolStatus ProtocolEncodeCommand(ProtocolTxState *tx, const ProtocolCommand *command,
                                     HalCanFrame *frame)
{
    if ((tx == NULL) || (command == NULL) || (frame == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    if (!CommandValid(command)) {
        return PROTOCOL_ERR_RANGE;
    }
    ProtocolFrameBegin(PROTOCOL_FRAME_COMMAND, frame);
    PutCommandFields(frame->data, command);
    return ProtocolFrameFinish(tx, PROTOCOL_FRAME_COMMAND, frame);
}

/* True when bits [start, end) are all zero (byte steps). */
static bool BitsZero(const uint8_t *data, uint32_t start, uint32_t end)
{
    uint32_t bit;
    for (bit = start; bit < end; bit += 8u) {
        if (GetBits(data, bit, 8u) != 0u) {
            return false;
        }
    }
    return true;
}

/* The command of bytes 3..15; false when the bits past its arguments (up to bit 128) are not 0
 * or the code is unknown. */
static bool GetCommandFields(const uint8_t *data, ProtocolCommand *out)
{
    const uint32_t end = PROTOCOL_LEN_COMMAND * 8u;
    bool tailZero;
    (void)memset(out, 0, sizeof(*out));
    out->code = GetU8(data, CMD_CODE, 8u);
    switch (out->code) {
    case PROTOCOL_CMD_RESET:
        out->initialPrecession = GetS32(data, CMD_ARG0, 32u);
        out->initialNutation = GetS32(data, CMD_ARG1, 32u);
        out->initialSpin = GetS32(data, CMD_ARG2, 32u);
        tailZero = true;
        break;
    case PROTOCOL_CMD_SET_CORRECTION:
        out->correctionMode = GetU8(data, CMD_ARG0, 8u);
        tailZero = BitsZero(data, CMD_ARG0 + 8u, end);
        break;
    case PROTOCOL_CMD_SET_OUTPUT_RATE:
        out->outputRateHz = (uint16_t)GetBits(data, CMD_ARG0, 16u);
        tailZero = BitsZero(data, CMD_ARG0 + 16u, end);
        break;
    case PROTOCOL_CMD_REQUEST_STATUS: tailZero = BitsZero(data, CMD_ARG0, end); break;
    case PROTOCOL_CMD_CONFIGURE:
        out->sampleRateHz = GetU32(data, CMD_ARG0, 32u);
        out->referenceNutation = GetS32(data, CMD_ARG1, 32u);
        out->outputRateHz = (uint16_t)GetBits(data, CMD_CFG_RATE, 16u);
        out->correctionMode = GetU8(data, CMD_CFG_MODE, 8u);
        tailZero = BitsZero(data, CMD_CFG_RESERVED, end);
        break;
    default: tailZero = false; break;
    }
    return tailZero;
}

ProtocolStatus ProtocolDecodeCommand(ProtocolRxState *rx, const HalCanFrame *frame,
                                     ProtocolCommand *command, ProtocolCounterCheck *counter)
{
    E2eP05CheckState newState;
    ProtocolCounterCheck verdict = E2E_P05_CHECK_ERROR;
    ProtocolCommand out;
    ProtocolStatus status;

    if ((rx == NULL) || (frame == NULL) || (command == NULL) || (counter == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    status = ProtocolFrameCheck(rx, PROTOCOL_FRAME_COMMAND, frame, &newState, &verdict);
    if (status != PROTOCOL_OK) {
        return status;
    }
    if (!GetCommandFields(frame->data, &out) || !CommandValid(&out)) {
        return ProtocolRangeError(rx, PROTOCOL_FRAME_COMMAND, &newState, verdict, counter);
    }
    *command = out;
    ProtocolFrameCommit(rx, PROTOCOL_FRAME_COMMAND, &newState, verdict, counter);
    return PROTOCOL_OK;
}

/* ---- AuthCommand (SecOC style) ---------------------------------------------------------------- */
static void PutBigEndian32(uint8_t *out, uint32_t value)
{
    out[0] = (uint8_t)(value >> 24);
    out[1] = (uint8_t)(value >> 16);
    out[2] = (uint8_t)(value >> 8);
    out[3] = (uint8_t)value;
}

/* DataToAuthenticator: Data ID (big endian) | bytes 3..15 | freshness (big endian). */
static void AuthDataOf(const uint8_t *frameData, uint32_t freshness, uint8_t *data)
{
    const uint16_t dataId = (uint16_t)(PROTOCOL_DATA_ID_BASE | PROTOCOL_ID_AUTH_COMMAND);
    data[0] = (uint8_t)(dataId >> 8);
    data[1] = (uint8_t)dataId;
    (void)memcpy(&data[2], &frameData[AUTH_COMMAND_FIRST], AUTH_COMMAND_BYTES);
    PutBigEndian32(&data[2u + AUTH_COMMAND_BYTES], freshness);
}

ProtocolStatus ProtocolAuthData(const ProtocolCommand *command, uint32_t freshness,
                                uint8_t data[PROTOCOL_AUTH_DATA_BYTES])
{
    HalCanFrame scratch;
    if ((command == NULL) || (data == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    if (!CommandValid(command)) {
        return PROTOCOL_ERR_RANGE;
    }
    ProtocolFrameBegin(PROTOCOL_FRAME_AUTH_COMMAND, &scratch);
    PutCommandFields(scratch.data, command);
    AuthDataOf(scratch.data, freshness, data);
    return PROTOCOL_OK;
}

ProtocolStatus ProtocolAuthDataOfFrame(const HalCanFrame *frame,
                                       uint8_t data[PROTOCOL_AUTH_DATA_BYTES], uint32_t *freshness,
                                       uint8_t mac[PROTOCOL_AUTH_MAC_BYTES])
{
    if ((frame == NULL) || (data == NULL) || (freshness == NULL) || (mac == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    if ((frame->id != PROTOCOL_ID_AUTH_COMMAND) || ((frame->flags & HAL_CAN_FLAG_EXTENDED) != 0u)) {
        return PROTOCOL_ERR_WRONG_KIND;
    }
    if (frame->length != PROTOCOL_LEN_AUTH_COMMAND) {
        return PROTOCOL_ERR_WRONG_LENGTH;
    }
    *freshness = GetU32(frame->data, AUTH_FRESHNESS, 32u);
    (void)memcpy(mac, &frame->data[AUTH_MAC_FIRST], PROTOCOL_AUTH_MAC_BYTES);
    AuthDataOf(frame->data, *freshness, data);
    return PROTOCOL_OK;
}

ProtocolStatus ProtocolEncodeAuthCommand(ProtocolTxState *tx, const ProtocolAuthCommand *auth,
                                         HalCanFrame *frame)
{
    if ((tx == NULL) || (auth == NULL) || (frame == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    if (!CommandValid(&auth->command)) {
        return PROTOCOL_ERR_RANGE;
    }
    ProtocolFrameBegin(PROTOCOL_FRAME_AUTH_COMMAND, frame);
    PutCommandFields(frame->data, &auth->command);
    PutBits(frame->data, AUTH_FRESHNESS, 32u, auth->freshness);
    (void)memcpy(&frame->data[AUTH_MAC_FIRST], auth->mac, PROTOCOL_AUTH_MAC_BYTES);
    return ProtocolFrameFinish(tx, PROTOCOL_FRAME_AUTH_COMMAND, frame);
}

ProtocolStatus ProtocolDecodeAuthCommand(ProtocolRxState *rx, const HalCanFrame *frame,
                                         ProtocolAuthCommand *auth, ProtocolCounterCheck *counter)
{
    E2eP05CheckState newState;
    ProtocolCounterCheck verdict = E2E_P05_CHECK_ERROR;
    ProtocolAuthCommand out;
    ProtocolStatus status;
    bool fieldsOk;

    if ((rx == NULL) || (frame == NULL) || (auth == NULL) || (counter == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    status = ProtocolFrameCheck(rx, PROTOCOL_FRAME_AUTH_COMMAND, frame, &newState, &verdict);
    if (status != PROTOCOL_OK) {
        return status;
    }
    fieldsOk = GetCommandFields(frame->data, &out.command) && CommandValid(&out.command) &&
               BitsZero(frame->data, AUTH_RESERVED, PROTOCOL_LEN_AUTH_COMMAND * 8u);
    if (!fieldsOk) {
        return ProtocolRangeError(rx, PROTOCOL_FRAME_AUTH_COMMAND, &newState, verdict, counter);
    }
    out.freshness = GetU32(frame->data, AUTH_FRESHNESS, 32u);
    (void)memcpy(out.mac, &frame->data[AUTH_MAC_FIRST], PROTOCOL_AUTH_MAC_BYTES);
    *auth = out;
    ProtocolFrameCommit(rx, PROTOCOL_FRAME_AUTH_COMMAND, &newState, verdict, counter);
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
    ProtocolFrameBegin(PROTOCOL_FRAME_END_OF_RUN, frame);
    PutBits(frame->data, EOR_REASON, 8u, endOfRun->reason);
    PutBits(frame->data, EOR_SAMPLES, 32u, endOfRun->samplesSent);
    return ProtocolFrameFinish(tx, PROTOCOL_FRAME_END_OF_RUN, frame);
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
    status = ProtocolFrameCheck(rx, PROTOCOL_FRAME_END_OF_RUN, frame, &newState, &verdict);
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
    ProtocolFrameCommit(rx, PROTOCOL_FRAME_END_OF_RUN, &newState, verdict, counter);
    return PROTOCOL_OK;
}
