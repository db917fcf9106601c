/*
 * e2e_p05.h — AUTOSAR E2E Profile 5 (protect and check), as specified in the AUTOSAR
 * "E2E Protocol Specification" (PRS_E2EProtocol) / "Specification of SW-C End-to-End
 * Communication Protection Library" (SWS_E2ELibrary), with Offset = 0:
 *
 *   byte 0..1  CRC-16, little endian (low byte first)
 *   byte 2     alive counter, 8 bit, +1 per transmitted frame, wraps 255 -> 0
 *   byte 3..   payload
 *
 *   CRC: CRC-16/CCITT-FALSE (Crc_CalculateCRC16: polynomial 0x1021, start value 0xFFFF, no
 *   reflection, no final XOR) over bytes 2..length-1, then continued over the 16-bit Data ID,
 *   low byte first then high byte. The Data ID is not transmitted; it identifies the frame.
 *
 * The check is the profile's (E2E_P05Check): the receiver state starts with Counter = 0xFF;
 * delta = (received - last) mod 256; 0 = REPEATED, 1 = OK, 2..maxDeltaCounter = OK_SOME_LOST,
 * above = WRONG_SEQUENCE; the received counter becomes `last` for EVERY frame with a good CRC,
 * whatever its verdict. Profile 5 has no INITIAL status: the first frame after init is judged
 * against 0xFF like any other (counter 0 is OK; a stale frame with another counter is not).
 * A wrong length or CRC is ERROR and leaves the counter state untouched.
 *
 * Pure C99, no allocation, no I/O, caller-allocated state.
 */
#ifndef E2E_P05_H
#define E2E_P05_H

#include <stdbool.h>
#include <stdint.h>

#define E2E_P05_HEADER_BYTES 3u    /* CRC (2) + counter (1) */
#define E2E_P05_MIN_LENGTH   4u    /* header + at least one payload byte (bytes) */
#define E2E_P05_MAX_LENGTH   4096u /* profile limit (bytes) */
#define E2E_P05_CRC_START    0xFFFFu

typedef enum {
    E2E_P05_OK = 0,
    E2E_P05_ERR_NULL_POINTER = 1,
    E2E_P05_ERR_PARAM = 2 /* length outside [E2E_P05_MIN_LENGTH, E2E_P05_MAX_LENGTH]
                                         * or maxDeltaCounter 0 */
} E2eP05Status;

/* Human-readable name of a status (static string, never NULL). */
const char *E2eP05StatusName(E2eP05Status status);

typedef enum {
    E2E_P05_CHECK_OK = 0, /* CRC good, counter +1 */
    /* 1 is not used: Profile 5 has no INITIAL status (the value is kept free, not reused) */
    E2E_P05_CHECK_OK_SOME_LOST = 2,   /* CRC good, 2 <= delta <= maxDeltaCounter */
    E2E_P05_CHECK_REPEATED = 3,       /* CRC good, same counter as last time */
    E2E_P05_CHECK_WRONG_SEQUENCE = 4, /* CRC good, delta > maxDeltaCounter (incl. going back) */
    E2E_P05_CHECK_ERROR = 5           /* wrong length or CRC mismatch: frame must be dropped */
} E2eP05CheckStatus;

typedef struct {
    uint16_t dataId;         /* 16-bit Data ID folded into the CRC */
    uint16_t dataLength;     /* expected frame length (bytes) */
    uint8_t maxDeltaCounter; /* largest counter step still accepted as OK_SOME_LOST, >= 1 */
} E2eP05Config;

typedef struct {
    uint8_t counter; /* counter of the next protected frame */
} E2eP05ProtectState;

#define E2E_P05_COUNTER_INIT 0xFFu /* receiver's Counter after init (the profile's value) */

typedef struct {
    uint8_t lastCounter; /* counter of the last CRC-valid frame (0xFF after init) */
} E2eP05CheckState;

/* CRC-16/CCITT-FALSE of `length` bytes, continuing from `startValue` (E2E_P05_CRC_START for a
 * fresh CRC). Check value: "123456789" -> 0x29B1. */
uint16_t E2eP05Crc16(const uint8_t *data, uint32_t length, uint16_t startValue);

/* CRC of a Profile 5 frame as the profile defines it (bytes 2..length-1, then the Data ID). */
E2eP05Status E2eP05ComputeCrc(const uint8_t *data, uint16_t length, uint16_t dataId, uint16_t *crc);

E2eP05Status E2eP05ProtectInitialise(E2eP05ProtectState *state);

/* Writes the counter into byte 2 and the CRC into bytes 0..1 of data[0..length-1] (length must
 * equal config->dataLength), then advances the counter. */
E2eP05Status E2eP05Protect(const E2eP05Config *config, E2eP05ProtectState *state, uint8_t *data,
                           uint16_t length);

E2eP05Status E2eP05CheckInitialise(E2eP05CheckState *state);

/* Checks a received frame and reports the result in *result. Returns E2E_P05_OK whenever the
 * arguments were usable (whatever the frame's verdict). */
E2eP05Status E2eP05Check(const E2eP05Config *config, E2eP05CheckState *state, const uint8_t *data,
                         uint16_t length, E2eP05CheckStatus *result);

#endif /* E2E_P05_H */
