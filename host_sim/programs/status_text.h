/*
 * status_text.h — the host programs' text for a CAN status: the HAL's name plus what to do on Linux
 * (the firmware logic itself never needs text). Static strings, never NULL.
 */
#ifndef STATUS_TEXT_H
#define STATUS_TEXT_H

#include "hal_can.h"
#include "hal_clock.h"
#include "hal_gyro.h"
#include "protocol.h"

/* HalCanStatusName() with the Linux advice where there is one, e.g. "address family not supported
 * (kernel without CAN? try tools/vcan-vm)". The other modules' texts are their *StatusName(). */
const char *StatusTextCan(HalCanStatus status);

#endif /* STATUS_TEXT_H */
