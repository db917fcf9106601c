/*
 * protocol_internal.h — what the codec's sources share (protocol.c, protocol_classic.c, protocol_robust.c); not part
 * of the library's interface.
 */
#ifndef PROTOCOL_INTERNAL_H
#define PROTOCOL_INTERNAL_H

#include <stdbool.h>

#include "protocol.h"

/* protocol.c's frame steps, for the other frame sources (protocol_robust.c): an encoder begins
 * (zeroed frame of the kind's id, length, format), fills and finishes (E2E protect); a decoder
 * checks (shape, CRC, counter on a copy of the state), decodes, then commits the counter. */
void ProtocolFrameBegin(ProtocolFrameKind kind, HalCanFrame *frame);
ProtocolStatus ProtocolFrameFinish(ProtocolTxState *tx, ProtocolFrameKind kind, HalCanFrame *frame);
ProtocolStatus ProtocolFrameCheck(const ProtocolRxState *rx, ProtocolFrameKind kind,
                                  const HalCanFrame *frame, E2eP05CheckState *newState,
                                  ProtocolCounterCheck *verdict);
void ProtocolFrameCommit(ProtocolRxState *rx, ProtocolFrameKind kind,
                         const E2eP05CheckState *newState, ProtocolCounterCheck verdict,
                         ProtocolCounterCheck *counter);

/* A GyroClassic payload within its ranges (axis 0..2, flag bits, 28-bit rate). */
bool ProtocolGyroAxisValid(const ProtocolGyroAxis *axis);

#endif /* PROTOCOL_INTERNAL_H */
