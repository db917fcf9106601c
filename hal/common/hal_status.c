/*
 * hal_status.c — the names of the HAL status codes (hal_can.h, hal_gyro.h, hal_clock.h), one
 * definition for every port. Host programs add port-specific advice (host_sim/programs/
 * status_text.c).
 */
#include "hal_can.h"
#include "hal_clock.h"
#include "hal_gyro.h"

const char *HalCanStatusName(HalCanStatus status)
{
    switch (status) {
    case HAL_CAN_OK: return "ok";
    case HAL_CAN_ERR_NULL_POINTER: return "null pointer";
    case HAL_CAN_NO_DATA: return "no data";
    case HAL_CAN_BUSY: return "transmit queue full";
    case HAL_CAN_TIMEOUT: return "timed out";
    case HAL_CAN_ERR_PARAM: return "invalid parameter (channel, name, length or identifier)";
    case HAL_CAN_ERR_NOT_OPEN: return "channel not open";
    case HAL_CAN_ERR_ALREADY_OPEN: return "channel already open";
    case HAL_CAN_ERR_NO_KERNEL_SUPPORT:
        return "address family not supported (no CAN in the kernel)";
    case HAL_CAN_ERR_NO_SUCH_INTERFACE: return "no such interface";
    case HAL_CAN_ERR_INTERFACE_DOWN: return "interface is down";
    case HAL_CAN_ERR_FD_NOT_SUPPORTED: return "interface is not CAN FD capable";
    case HAL_CAN_ERR_PERMISSION: return "permission denied";
    case HAL_CAN_ERR_TOO_MANY_FILTERS: return "too many acceptance filters";
    case HAL_CAN_ERR_BUS_OFF: return "controller is bus-off";
    case HAL_CAN_ERR_IO: return "I/O error";
    default: return "unknown CAN status";
    }
}

const char *HalGyroStatusName(HalGyroStatus status)
{
    switch (status) {
    case HAL_GYRO_OK: return "ok";
    case HAL_GYRO_ERR_NULL_POINTER: return "null pointer";
    case HAL_GYRO_NO_DATA: return "no data";
    case HAL_GYRO_ERR_PARAM: return "invalid gyro settings";
    case HAL_GYRO_ERR_NOT_INITIALISED: return "gyro not initialised";
    case HAL_GYRO_ERR_TRANSPORT: return "gyro link failed";
    default: return "unknown gyro status";
    }
}

const char *HalClockStatusName(HalClockStatus status)
{
    switch (status) {
    case HAL_CLOCK_OK: return "ok";
    case HAL_CLOCK_ERR_NULL_POINTER: return "null pointer";
    case HAL_CLOCK_ERR_NOT_INITIALISED: return "clock not initialised";
    case HAL_CLOCK_ERR_HARDWARE: return "clock source failed";
    default: return "unknown clock status";
    }
}
