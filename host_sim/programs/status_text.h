/*
 * status_text.h — human-readable text for HAL and protocol status codes (for the programs'
 * messages; the firmware logic itself never needs text). Static strings, never NULL.
 */
#ifndef STATUS_TEXT_H
#define STATUS_TEXT_H

#include "hal_can.h"
#include "hal_clock.h"
#include "hal_gyro.h"
#include "protocol.h"

/* e.g. "address family not supported (kernel without CAN? try tools/vcan-vm)" */
const char *StatusTextCan(HalCanStatus status);
const char *StatusTextGyro(HalGyroStatus status);
const char *StatusTextClock(HalClockStatus status);
const char *StatusTextProtocol(ProtocolStatus status);

#endif /* STATUS_TEXT_H */
