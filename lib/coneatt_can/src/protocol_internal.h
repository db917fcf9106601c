/*
 * protocol_internal.h — what the codec's sources share (protocol.c, protocol_classic.c); not part
 * of the library's interface.
 */
#ifndef PROTOCOL_INTERNAL_H
#define PROTOCOL_INTERNAL_H

#include <stdbool.h>

#include "protocol.h"

/* A GyroClassic payload within its ranges (axis 0..2, flag bits, 28-bit rate). */
bool ProtocolGyroAxisValid(const ProtocolGyroAxis *axis);

#endif /* PROTOCOL_INTERNAL_H */
