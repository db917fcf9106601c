/*
 * status_text.c — see status_text.h.
 */
#include "status_text.h"

const char *StatusTextCan(HalCanStatus status)
{
    switch (status) {
    case HAL_CAN_ERR_NO_KERNEL_SUPPORT:
        return "address family not supported (kernel without CAN? try tools/vcan-vm)";
    case HAL_CAN_ERR_NO_SUCH_INTERFACE:
        return "no such interface (e.g. ip link add dev vcan0 type vcan; "
               "ip link set vcan0 mtu 72 up)";
    case HAL_CAN_ERR_INTERFACE_DOWN: return "interface is down (ip link set IFACE up)";
    case HAL_CAN_ERR_FD_NOT_SUPPORTED:
        return "interface is not CAN FD capable (needs mtu 72: ip link set IFACE mtu 72)";
    default: return HalCanStatusName(status);
    }
}
