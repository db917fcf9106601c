/*
 * protocol_internal.h — what the codec's sources share (protocol.c: the frame table and the E2E
 * framing; protocol_telemetry.c: gyro, attitude, truth and status frames; protocol_command.c:
 * commands and EndOfRun; protocol_robust.c: RobustStatus; protocol_classic.c; protocol_units.c);
 * not part of the library's interface.
 */
#ifndef PROTOCOL_INTERNAL_H
#define PROTOCOL_INTERNAL_H

#include <stdbool.h>
#include <stdint.h>

#include "protocol.h"

/* A GyroClassic payload within its ranges (axis 0..2, flag bits, 28-bit rate). */
bool ProtocolGyroAxisValid(const ProtocolGyroAxis *axis);

/* ---- framing (protocol.c) ------------------------------------------------------------------ */
/* A zeroed frame of `kind`: identifier, length, FD/BRS flags. */
void ProtocolFrameBegin(ProtocolFrameKind kind, HalCanFrame *frame);
/* E2E header (counter, CRC) of a filled frame; advances the send counter. */
ProtocolStatus ProtocolFrameFinish(ProtocolTxState *tx, ProtocolFrameKind kind, HalCanFrame *frame);
/* Shape and CRC check on a copy of the counter state (*newState); the caller commits it with
 * ProtocolFrameCommit after the field checks passed, or ProtocolRangeError after they failed. */
ProtocolStatus ProtocolFrameCheck(const ProtocolRxState *rx, ProtocolFrameKind kind,
                                  const HalCanFrame *frame, E2eP05CheckState *newState,
                                  ProtocolCounterCheck *verdict);
void ProtocolFrameCommit(ProtocolRxState *rx, ProtocolFrameKind kind,
                         const E2eP05CheckState *newState, ProtocolCounterCheck verdict,
                         ProtocolCounterCheck *counter);
ProtocolStatus ProtocolRangeError(ProtocolRxState *rx, ProtocolFrameKind kind,
                                  const E2eP05CheckState *newState, ProtocolCounterCheck verdict,
                                  ProtocolCounterCheck *counter);

/* ---- bit helpers (DBC start bits, little endian, LSB first: bit n = bit n%8 of byte n/8) --- */
static inline void PutBits(uint8_t *data, uint32_t start, uint32_t length, uint64_t value)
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

static inline void PutSigned(uint8_t *data, uint32_t start, uint32_t length, int64_t value)
{
    PutBits(data, start, length, (uint64_t)value);
}

static inline uint64_t GetBits(const uint8_t *data, uint32_t start, uint32_t length)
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

static inline int64_t GetSigned(const uint8_t *data, uint32_t start, uint32_t length)
{
    uint64_t raw = GetBits(data, start, length);
    const uint32_t signBit = length - 1u; /* callers pass 1 <= length <= 64 */
    if ((length < 64u) && (((raw >> signBit) & 1u) != 0u)) {
        raw |= ~(((uint64_t)1u << length) - 1u); /* sign extension */
    }
    return (int64_t)raw;
}

static inline uint32_t GetU32(const uint8_t *data, uint32_t start, uint32_t length)
{
    return (uint32_t)GetBits(data, start, length);
}

static inline uint8_t GetU8(const uint8_t *data, uint32_t start, uint32_t length)
{
    return (uint8_t)GetBits(data, start, length);
}

static inline int32_t GetS32(const uint8_t *data, uint32_t start, uint32_t length)
{
    return (int32_t)GetSigned(data, start, length);
}

#endif /* PROTOCOL_INTERNAL_H */
