/*
 * fuzz_e2e.c — harness `e2e`: firmware/e2e_p05.c (AUTOSAR E2E Profile 5) against a model written
 * here from the profile's description in e2e_p05.h:
 *   - CRC-16/CCITT-FALSE computed bit by bit (polynomial 0x1021, no reflection, no final XOR), over
 *     bytes 2..length-1 then the Data ID low byte, high byte;
 *   - the check's verdict: ERROR for a wrong length or CRC (state untouched), else by
 *     delta = counter - last (mod 256), last = 0xFF after init (no INITIAL status in Profile 5):
 *     0 REPEATED, 1 OK, up to maxDeltaCounter OK_SOME_LOST, else WRONG_SEQUENCE; every good
 *     frame's counter becomes last;
 *   - a frame protected with E2eP05Protect always passes the check's CRC.
 *
 * Input: dataId (2 bytes), dataLength (2 bytes, mod 4200), maxDeltaCounter (1), a CRC start
 * value (2), then records: op (1; bit 0: protect before checking), length (2, mod 4200),
 * data (up to the length, zeros after).
 */
#include <string.h>

#include "e2e_p05.h"
#include "fuzz_common.h"
#include "fuzz_harnesses.h"

#define BUF_BYTES   4200u
#define MAX_RECORDS 64u

static uint16_t RefCrcBits(uint16_t crc, const uint8_t *data, uint32_t length)
{
    uint32_t i;
    uint32_t b;
    for (i = 0u; i < length; ++i) {
        crc = (uint16_t)(crc ^ (uint16_t)((uint16_t)data[i] << 8));
        for (b = 0u; b < 8u; ++b) {
            if ((crc & 0x8000u) != 0u) {
                crc = (uint16_t)((uint16_t)(crc << 1) ^ 0x1021u);
            } else {
                crc = (uint16_t)(crc << 1);
            }
        }
    }
    return crc;
}

static uint16_t RefFrameCrc(const uint8_t *data, uint16_t length, uint16_t dataId)
{
    uint8_t id[2];
    uint16_t crc = RefCrcBits(0xFFFFu, &data[2], (uint32_t)length - 2u);
    id[0] = (uint8_t)(dataId & 0xFFu);
    id[1] = (uint8_t)(dataId >> 8);
    return RefCrcBits(crc, id, 2u);
}

static bool RefLengthValid(uint16_t length)
{
    return (length >= 4u) && (length <= 4096u);
}

typedef struct {
    uint8_t last;
} RefState;

static E2eP05CheckStatus RefVerdict(const RefState *s, uint8_t counter, uint8_t maxDelta)
{
    uint8_t delta;
    delta = (uint8_t)(counter - s->last);
    if (delta == 0u) {
        return E2E_P05_CHECK_REPEATED;
    }
    if (delta == 1u) {
        return E2E_P05_CHECK_OK;
    }
    if (delta <= maxDelta) {
        return E2E_P05_CHECK_OK_SOME_LOST;
    }
    return E2E_P05_CHECK_WRONG_SEQUENCE;
}

int FuzzOne_e2e(const uint8_t *data, size_t size)
{
    static uint8_t buf[BUF_BYTES];
    static const uint8_t checkString[9] = { '1', '2', '3', '4', '5', '6', '7', '8', '9' };
    FuzzReader r;
    E2eP05Config config;
    E2eP05ProtectState protect;
    E2eP05CheckState check;
    RefState ref;
    uint16_t start;
    uint32_t n;
    bool configValid;

    FUZZ_CHECK(E2eP05Crc16(checkString, 9u, E2E_P05_CRC_START) == 0x29B1u);
    FuzzReaderInitialise(&r, data, size);
    config.dataId = FuzzReadU16(&r);
    config.dataLength = (uint16_t)(FuzzReadU16(&r) % BUF_BYTES);
    config.maxDeltaCounter = FuzzReadU8(&r);
    start = FuzzReadU16(&r);
    configValid = (config.maxDeltaCounter != 0u) && RefLengthValid(config.dataLength);
    FUZZ_CHECK(E2eP05ProtectInitialise(&protect) == E2E_P05_OK);
    FUZZ_CHECK(E2eP05CheckInitialise(&check) == E2E_P05_OK);
    ref.last = 0xFFu; /* the profile's receiver Counter after init */

    for (n = 0u; (n < MAX_RECORDS) && !FuzzReaderDone(&r); ++n) {
        const uint8_t op = FuzzReadU8(&r);
        const uint16_t length = (uint16_t)(FuzzReadU16(&r) % BUF_BYTES);
        E2eP05CheckState before;
        E2eP05CheckStatus result = E2E_P05_CHECK_ERROR;
        E2eP05Status st;
        uint16_t crc = 0u;
        bool protectedOk = false;
        uint32_t i;
        (void)memset(buf, 0, sizeof(buf));
        for (i = 0u; (i < length) && !FuzzReaderDone(&r); ++i) {
            buf[i] = FuzzReadU8(&r);
        }
        /* the raw CRC routine against the bitwise reference, from a fuzzed start value */
        FUZZ_CHECK(E2eP05Crc16(buf, length, start) == RefCrcBits(start, buf, length));
        st = E2eP05ComputeCrc(buf, length, config.dataId, &crc);
        if (RefLengthValid(length)) {
            FUZZ_CHECK(st == E2E_P05_OK);
            FUZZ_CHECK(crc == RefFrameCrc(buf, length, config.dataId));
        } else {
            FUZZ_CHECK(st == E2E_P05_ERR_PARAM);
        }
        if ((op & 1u) != 0u) {
            const uint8_t counterBefore = protect.counter;
            st = E2eP05Protect(&config, &protect, buf, length);
            if (RefLengthValid(length) && (length == config.dataLength)) {
                FUZZ_CHECK(st == E2E_P05_OK);
                FUZZ_CHECK(buf[2] == counterBefore);
                FUZZ_CHECK(protect.counter == (uint8_t)(counterBefore + 1u));
                protectedOk = true;
            } else {
                FUZZ_CHECK(st == E2E_P05_ERR_PARAM);
                FUZZ_CHECK(protect.counter == counterBefore);
            }
        }
        before = check;
        st = E2eP05Check(&config, &check, buf, length, &result);
        if (!configValid) {
            FUZZ_CHECK(st == E2E_P05_ERR_PARAM);
            FUZZ_CHECK(memcmp(&before, &check, sizeof(check)) == 0);
            continue;
        }
        FUZZ_CHECK(st == E2E_P05_OK);
        if ((length != config.dataLength) ||
            (((uint16_t)((uint16_t)buf[0] | (uint16_t)((uint16_t)buf[1] << 8))) !=
             RefFrameCrc(buf, length, config.dataId))) {
            FUZZ_CHECK(!protectedOk);
            FUZZ_CHECK(result == E2E_P05_CHECK_ERROR);
            FUZZ_CHECK(memcmp(&before, &check, sizeof(check)) == 0);
            continue;
        }
        FUZZ_CHECK(result == RefVerdict(&ref, buf[2], config.maxDeltaCounter));
        ref.last = buf[2];
        FUZZ_CHECK(check.lastCounter == buf[2]);
    }
    /* NULL arguments are refused, never dereferenced */
    FUZZ_CHECK(E2eP05Check(NULL, &check, buf, 8u, NULL) == E2E_P05_ERR_NULL_POINTER);
    FUZZ_CHECK(E2eP05Protect(&config, NULL, buf, 8u) == E2E_P05_ERR_NULL_POINTER);
    FUZZ_CHECK(E2eP05ComputeCrc(NULL, 8u, 0u, NULL) == E2E_P05_ERR_NULL_POINTER);
    FUZZ_CHECK(E2eP05Crc16(NULL, 8u, start) == start);
    return 0;
}
