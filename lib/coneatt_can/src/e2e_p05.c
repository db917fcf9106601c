/*
 * e2e_p05.c — AUTOSAR E2E Profile 5, see e2e_p05.h.
 */
#include "e2e_p05.h"

#include <stddef.h>

static uint16_t CrcNibble(uint16_t crc, uint8_t nibble)
{
    /* CRC-16/CCITT-FALSE, one nibble at a time: entry n is the CRC register contribution of the
     * nibble n shifted through polynomial 0x1021. */
    static const uint16_t crcNibbleTable[16] = { 0x0000u, 0x1021u, 0x2042u, 0x3063u,
                                                 0x4084u, 0x50A5u, 0x60C6u, 0x70E7u,
                                                 0x8108u, 0x9129u, 0xA14Au, 0xB16Bu,
                                                 0xC18Cu, 0xD1ADu, 0xE1CEu, 0xF1EFu };
    uint8_t index = (uint8_t)(((unsigned)(crc >> 12) ^ nibble) & 0x0Fu);
    return (uint16_t)(((unsigned)crc << 4) ^ crcNibbleTable[index]);
}

uint16_t E2eP05Crc16(const uint8_t *data, uint32_t length, uint16_t startValue)
{
    uint16_t crc = startValue;
    uint32_t i;

    if (data == NULL) {
        return crc;
    }
    for (i = 0u; i < length; ++i) {
        crc = CrcNibble(crc, (uint8_t)(data[i] >> 4));
        crc = CrcNibble(crc, (uint8_t)(data[i] & 0x0Fu));
    }
    return crc;
}

static bool LengthValid(uint16_t length)
{
    return (length >= E2E_P05_MIN_LENGTH) && (length <= E2E_P05_MAX_LENGTH);
}

E2eP05Status E2eP05ComputeCrc(const uint8_t *data, uint16_t length, uint16_t dataId, uint16_t *crc)
{
    uint8_t idBytes[2];
    uint16_t value;

    if ((data == NULL) || (crc == NULL)) {
        return E2E_P05_ERR_NULL_POINTER;
    }
    if (!LengthValid(length)) {
        return E2E_P05_ERR_PARAM;
    }
    value = E2eP05Crc16(&data[2], (uint32_t)length - 2u, E2E_P05_CRC_START);
    idBytes[0] = (uint8_t)(dataId & 0xFFu);
    idBytes[1] = (uint8_t)(dataId >> 8);
    *crc = E2eP05Crc16(idBytes, 2u, value);
    return E2E_P05_OK;
}

E2eP05Status E2eP05ProtectInitialise(E2eP05ProtectState *state)
{
    if (state == NULL) {
        return E2E_P05_ERR_NULL_POINTER;
    }
    state->counter = 0u;
    return E2E_P05_OK;
}

E2eP05Status E2eP05Protect(const E2eP05Config *config, E2eP05ProtectState *state, uint8_t *data,
                           uint16_t length)
{
    uint16_t crc = 0u;
    E2eP05Status status;

    if ((config == NULL) || (state == NULL) || (data == NULL)) {
        return E2E_P05_ERR_NULL_POINTER;
    }
    if (!LengthValid(length) || (length != config->dataLength)) {
        return E2E_P05_ERR_PARAM;
    }
    data[2] = state->counter;
    status = E2eP05ComputeCrc(data, length, config->dataId, &crc);
    if (status != E2E_P05_OK) {
        return status;
    }
    data[0] = (uint8_t)(crc & 0xFFu);
    data[1] = (uint8_t)(crc >> 8);
    state->counter = (uint8_t)(state->counter + 1u);
    return E2E_P05_OK;
}

E2eP05Status E2eP05CheckInitialise(E2eP05CheckState *state)
{
    if (state == NULL) {
        return E2E_P05_ERR_NULL_POINTER;
    }
    state->lastCounter = E2E_P05_COUNTER_INIT;
    return E2E_P05_OK;
}

E2eP05Status E2eP05Check(const E2eP05Config *config, E2eP05CheckState *state, const uint8_t *data,
                         uint16_t length, E2eP05CheckStatus *result)
{
    uint16_t crc = 0u;
    uint16_t received;

    if ((config == NULL) || (state == NULL) || (data == NULL) || (result == NULL)) {
        return E2E_P05_ERR_NULL_POINTER;
    }
    if ((config->maxDeltaCounter == 0u) || !LengthValid(config->dataLength)) {
        return E2E_P05_ERR_PARAM;
    }
    if (length != config->dataLength) {
        *result = E2E_P05_CHECK_ERROR;
        return E2E_P05_OK;
    }
    if (E2eP05ComputeCrc(data, length, config->dataId, &crc) != E2E_P05_OK) {
        *result = E2E_P05_CHECK_ERROR;
        return E2E_P05_OK;
    }
    received = (uint16_t)((unsigned)data[0] | ((unsigned)data[1] << 8));
    if (received != crc) {
        *result = E2E_P05_CHECK_ERROR;
        return E2E_P05_OK;
    }
    {
        const uint8_t delta = (uint8_t)(data[2] - state->lastCounter);
        if (delta == 0u) {
            *result = E2E_P05_CHECK_REPEATED;
        } else if (delta == 1u) {
            *result = E2E_P05_CHECK_OK;
        } else if (delta <= config->maxDeltaCounter) {
            *result = E2E_P05_CHECK_OK_SOME_LOST;
        } else {
            *result = E2E_P05_CHECK_WRONG_SEQUENCE;
        }
    }
    state->lastCounter = data[2]; /* every CRC-valid frame, whatever its verdict */
    return E2E_P05_OK;
}

const char *E2eP05StatusName(E2eP05Status status)
{
    static const char *const names[] = { "ok", "null pointer",
                                         "invalid parameter (length or maxDeltaCounter)" };
    const uint32_t i = (uint32_t)status;
    return (i < sizeof(names) / sizeof(names[0])) ? names[i] : "unknown E2E status";
}
