/*
 * status_text.c — see status_text.h.
 */
#include "status_text.h"

const char *StatusTextCan(HalCanStatus status)
{
    switch (status) {
    case HAL_CAN_OK: return "ok";
    case HAL_CAN_NO_DATA: return "no data";
    case HAL_CAN_BUSY: return "transmit queue full";
    case HAL_CAN_TIMEOUT: return "timed out";
    case HAL_CAN_ERR_NULL_POINTER: return "null pointer";
    case HAL_CAN_ERR_PARAM: return "invalid parameter (channel, name, length or identifier)";
    case HAL_CAN_ERR_NOT_OPEN: return "channel not open";
    case HAL_CAN_ERR_ALREADY_OPEN: return "channel already open";
    case HAL_CAN_ERR_NO_KERNEL_SUPPORT:
        return "address family not supported (kernel without CAN? try tools/vcan-vm)";
    case HAL_CAN_ERR_NO_SUCH_INTERFACE:
        return "no such interface (e.g. ip link add dev vcan0 type vcan; "
               "ip link set vcan0 mtu 72 up)";
    case HAL_CAN_ERR_INTERFACE_DOWN: return "interface is down (ip link set IFACE up)";
    case HAL_CAN_ERR_FD_NOT_SUPPORTED:
        return "interface is not CAN FD capable (needs mtu 72: ip link set IFACE mtu 72)";
    case HAL_CAN_ERR_PERMISSION: return "permission denied";
    case HAL_CAN_ERR_TOO_MANY_FILTERS: return "too many acceptance filters";
    case HAL_CAN_ERR_BUS_OFF: return "controller is bus-off";
    case HAL_CAN_ERR_IO: return "I/O error";
    default: return "unknown CAN status";
    }
}

const char *StatusTextGyro(HalGyroStatus status)
{
    switch (status) {
    case HAL_GYRO_OK: return "ok";
    case HAL_GYRO_NO_DATA: return "no data";
    case HAL_GYRO_SATURATED: return "saturated";
    case HAL_GYRO_FAULT: return "sensor fault";
    case HAL_GYRO_ERR_NULL_POINTER: return "null pointer";
    case HAL_GYRO_ERR_PARAM: return "invalid gyro settings";
    case HAL_GYRO_ERR_NOT_INITIALISED: return "gyro not initialised";
    case HAL_GYRO_ERR_TRANSPORT: return "gyro link failed";
    default: return "unknown gyro status";
    }
}

const char *StatusTextClock(HalClockStatus status)
{
    switch (status) {
    case HAL_CLOCK_OK: return "ok";
    case HAL_CLOCK_ERR_NULL_POINTER: return "null pointer";
    case HAL_CLOCK_ERR_NOT_INITIALISED: return "clock not initialised";
    case HAL_CLOCK_ERR_HARDWARE: return "clock source failed";
    default: return "unknown clock status";
    }
}

const char *StatusTextProtocol(ProtocolStatus status)
{
    switch (status) {
    case PROTOCOL_OK: return "ok";
    case PROTOCOL_ERR_NULL_POINTER: return "null pointer";
    case PROTOCOL_ERR_UNKNOWN_ID: return "unknown identifier";
    case PROTOCOL_ERR_WRONG_KIND: return "wrong frame kind";
    case PROTOCOL_ERR_WRONG_LENGTH: return "wrong length";
    case PROTOCOL_ERR_WRONG_FORMAT: return "wrong format (FD flag)";
    case PROTOCOL_ERR_CRC: return "CRC mismatch";
    case PROTOCOL_ERR_RANGE: return "value out of range";
    case PROTOCOL_ERR_INTERNAL: return "internal error";
    default: return "unknown protocol status";
    }
}
