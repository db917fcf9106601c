/*
 * hal_can_blank.c — template port of hal_can.h: compiles anywhere, does nothing.
 * Opening succeeds, sends are accepted and vanish, nothing is ever received, the bus is always
 * error-active. Copy this file to start a new port (e.g. hal/stm32g4: FDCAN).
 */
#include "hal_can.h"

#include <stddef.h>

static bool channelOpen[HAL_CAN_MAX_CHANNELS];
static HalCanBusStatus channelStatus[HAL_CAN_MAX_CHANNELS];

HalCanStatus HalCanOpen(uint8_t channel, const HalCanSettings *settings)
{
    if (settings == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    if (channel >= HAL_CAN_MAX_CHANNELS) {
        return HAL_CAN_ERR_PARAM;
    }
    if (channelOpen[channel]) {
        return HAL_CAN_ERR_ALREADY_OPEN;
    }
    channelOpen[channel] = true;
    channelStatus[channel].state = HAL_CAN_BUS_ERROR_ACTIVE;
    return HAL_CAN_OK;
}

HalCanStatus HalCanClose(uint8_t channel)
{
    if ((channel >= HAL_CAN_MAX_CHANNELS) || !channelOpen[channel]) {
        return HAL_CAN_ERR_NOT_OPEN;
    }
    channelOpen[channel] = false;
    return HAL_CAN_OK;
}

HalCanStatus HalCanSetFilters(uint8_t channel, const HalCanFilter *filters, uint8_t count)
{
    if (filters == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    if ((channel >= HAL_CAN_MAX_CHANNELS) || !channelOpen[channel]) {
        return HAL_CAN_ERR_NOT_OPEN;
    }
    if ((count == 0u) || (count > HAL_CAN_MAX_FILTERS)) {
        return HAL_CAN_ERR_TOO_MANY_FILTERS;
    }
    return HAL_CAN_OK;
}

HalCanStatus HalCanSend(uint8_t channel, const HalCanFrame *frame)
{
    if (frame == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    if ((channel >= HAL_CAN_MAX_CHANNELS) || !channelOpen[channel]) {
        return HAL_CAN_ERR_NOT_OPEN;
    }
    channelStatus[channel].txFrames++;
    return HAL_CAN_OK;
}

HalCanStatus HalCanWaitTx(uint8_t channel, uint32_t timeoutMs)
{
    (void)timeoutMs;
    if ((channel >= HAL_CAN_MAX_CHANNELS) || !channelOpen[channel]) {
        return HAL_CAN_ERR_NOT_OPEN;
    }
    return HAL_CAN_OK;
}

HalCanStatus HalCanReceive(uint8_t channel, HalCanFrame *frame, uint32_t timeoutMs)
{
    (void)timeoutMs;
    if (frame == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    if ((channel >= HAL_CAN_MAX_CHANNELS) || !channelOpen[channel]) {
        return HAL_CAN_ERR_NOT_OPEN;
    }
    return HAL_CAN_NO_DATA;
}

HalCanStatus HalCanGetBusStatus(uint8_t channel, HalCanBusStatus *status)
{
    if (status == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    if ((channel >= HAL_CAN_MAX_CHANNELS) || !channelOpen[channel]) {
        return HAL_CAN_ERR_NOT_OPEN;
    }
    *status = channelStatus[channel];
    return HAL_CAN_OK;
}
