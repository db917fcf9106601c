/*
 * hal_linux.h — settings of the Linux host port that the portable HAL headers do not carry:
 * which SocketCAN interface a HAL CAN channel opens, and where the bus gyro (hal_gyro_bus.c)
 * listens. Host programs call these before HalCanOpen / HalGyroInitialise; without a call a channel
 * opens HAL_LINUX_DEFAULT_INTERFACE and the bus gyro listens there on HAL_LINUX_DEFAULT_GYRO_CHANNEL.
 */
#ifndef HAL_LINUX_H
#define HAL_LINUX_H

#include <stdint.h>

#include "hal_can.h"
#include "hal_gyro.h"

#define HAL_LINUX_MAX_INTERFACE_NAME   16u /* bytes incl. the terminating NUL (IFNAMSIZ) */
#define HAL_LINUX_DEFAULT_INTERFACE    "vcan0"
#define HAL_LINUX_DEFAULT_GYRO_CHANNEL 1u

/* The SocketCAN interface the next HalCanOpen(channel, ...) binds to. name: NUL-terminated,
 * 1..HAL_LINUX_MAX_INTERFACE_NAME-1 characters (else HAL_CAN_ERR_PARAM, nothing changed). */
HalCanStatus HalCanLinuxSetInterface(uint8_t channel, const char *name);

/* The bus gyro's SocketCAN interface and the HAL CAN channel it opens on it, for the next
 * HalGyroInitialise (HAL_GYRO_ERR_PARAM for a bad name or channel, nothing changed). */
HalGyroStatus HalGyroBusSetInterface(const char *name, uint8_t canChannel);

#endif /* HAL_LINUX_H */
