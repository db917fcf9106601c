/*
 * protocol.h — every coneatt CAN frame: identifiers, layouts, encode and decode.
 *
 * Part of lib/coneatt_can (the frame codec, E2E Profile 5 and lib/coneatt_can/coneatt.dbc; tools/
 * coneatt.dbc is a link to it). It depends on hal/include/hal_can.h (the frame type) only.
 * All frame layouts live here and in the DBC, which must agree (tests/py/test_dbc*.py
 * checks both directions with cantools).
 *
 * Conventions
 *   - 11-bit identifiers. Signals little endian ("Intel"); bit n of a frame is bit (n % 8) of byte
 *     n / 8, as in a DBC "@1" signal whose start bit is its least significant bit.
 *   - Every frame is protected with AUTOSAR E2E Profile 5 at offset 0 (e2e_p05.h):
 *     bytes 0..1 CRC-16/CCITT-FALSE (low byte first), byte 2 alive counter, Data ID (not sent)
 *     = 0xC000 | CAN identifier.
 *   - Every frame has a fixed length; a frame of another length is rejected before its CRC is
 *     looked at. Reserved bits are sent as 0 and a decoded frame with a reserved bit set is
 *     rejected (PROTOCOL_ERR_RANGE).
 *   - Rates: 28-bit signed integers in 0.001 °/s (range ±134,217.727 °/s).
 *     Angles: int64 in 1e-9 rad for unbounded angles (total precession, total roll), int32 in
 *     1e-8 rad for bounded ones (nutation, command angles).
 *
 * Frames (id, length, direction)
 *   0x0A0 Command      16 B FD+BRS  host -> firmware   multiplexed by CommandCode
 *   0x0A1 AuthCommand  32 B FD+BRS  host -> firmware   a Command authenticated SecOC-style:
 *                                                      freshness + truncated AES-128-CMAC
 *   0x100 GyroFd       64 B FD+BRS  gyro -> firmware   up to 5 samples
 *   0x101 GyroClassic   8 B classic gyro -> firmware   one axis of one sample
 *   0x200 Attitude     32 B FD+BRS  firmware -> bus
 *   0x300 Status       64 B FD+BRS  firmware -> bus    heartbeat and counters
 *   0x301 RobustStatus 48 B FD+BRS  firmware -> bus    robust-mode estimator read-out, beside
 *                                                      each Status while the mode is ROBUST
 *   0x380 Truth        32 B FD+BRS  simulator -> bus   truth cone attitude (scoring only)
 *   0x3F0 EndOfRun      8 B classic simulator -> bus
 */
#ifndef PROTOCOL_H
#define PROTOCOL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "e2e_p05.h"
#include "hal_can.h"

/* ---- identifiers, lengths, Data IDs ---------------------------------------------------- */
#define PROTOCOL_ID_COMMAND      0x0A0u
#define PROTOCOL_ID_AUTH_COMMAND 0x0A1u
#define PROTOCOL_ID_GYRO_FD      0x100u
#define PROTOCOL_ID_GYRO_CLASSIC 0x101u
#define PROTOCOL_ID_ATTITUDE     0x200u
#define PROTOCOL_ID_STATUS       0x300u
#define PROTOCOL_ID_ROBUST       0x301u
#define PROTOCOL_ID_TRUTH        0x380u
#define PROTOCOL_ID_END_OF_RUN   0x3F0u

#define PROTOCOL_LEN_COMMAND      16u
#define PROTOCOL_LEN_AUTH_COMMAND 32u
#define PROTOCOL_LEN_GYRO_FD      64u
#define PROTOCOL_LEN_GYRO_CLASSIC 8u
#define PROTOCOL_LEN_ATTITUDE     32u
#define PROTOCOL_LEN_STATUS       64u
#define PROTOCOL_LEN_ROBUST       48u
#define PROTOCOL_LEN_TRUTH        32u
#define PROTOCOL_LEN_END_OF_RUN   8u

#define PROTOCOL_DATA_ID_BASE 0xC000u /* Data ID = base | identifier */

#define PROTOCOL_GYRO_FD_MAX_SAMPLES 5u
#define PROTOCOL_RATE_BITS           28u
#define PROTOCOL_RATE_MAX            134217727L    /* 2^27 - 1 (0.001 °/s) */
#define PROTOCOL_RATE_MIN            (-134217728L) /* -2^27 */
#define PROTOCOL_RATE_DEG_PER_LSB    0.001         /* °/s per count */
#define PROTOCOL_ANGLE64_RAD_PER_LSB 1e-9          /* rad */
#define PROTOCOL_ANGLE32_RAD_PER_LSB 1e-8          /* rad */

/* Flag bits in a gyro sample's flags (GyroFd: Sat_i + Fault_i; GyroClassic: Saturated, Fault).
 * Bit a (a = 0, 1, 2) is axis a saturated. Ports that map them onto hal_gyro.h's
 * HAL_GYRO_AXIS_* masks do so axis by axis through ProtocolGyroSatFlag(axis),
 * not by the values happening to coincide. */
#define PROTOCOL_GYRO_SAT_X 0x01u
#define PROTOCOL_GYRO_SAT_Y 0x02u
#define PROTOCOL_GYRO_SAT_Z 0x04u
#define PROTOCOL_GYRO_FAULT 0x08u

/* Attitude.Flags bits */
#define PROTOCOL_ATT_VALID         0x01u /* initialised and no unrecovered error */
#define PROTOCOL_ATT_GAP_FILLED    0x02u /* samples substituted since the previous frame */
#define PROTOCOL_ATT_SATURATED     0x04u /* a saturated sample was used since the previous frame */
#define PROTOCOL_ATT_LIBRARY_ERROR 0x08u /* the library rejected a sample/step since then */
#define PROTOCOL_ATT_LARGE_GAP     0x10u /* a gap too long to fill: time base compromised */
#define PROTOCOL_ATT_FINAL         0x20u /* last frame of the run (after EndOfRun) */

typedef enum {
    PROTOCOL_OK = 0,
    PROTOCOL_ERR_NULL_POINTER = 1,
    PROTOCOL_ERR_UNKNOWN_ID = 2,   /* not a coneatt identifier (or extended id) */
    PROTOCOL_ERR_WRONG_KIND = 3,   /* decoder called with a frame of another kind */
    PROTOCOL_ERR_WRONG_LENGTH = 4, /* length differs from the fixed frame length */
    PROTOCOL_ERR_WRONG_FORMAT = 5, /* FD flag differs from the frame's definition */
    PROTOCOL_ERR_CRC = 6,          /* E2E CRC mismatch */
    PROTOCOL_ERR_RANGE = 7,        /* a field out of range (encode or decode), reserved bit set,
                                        * unknown command code */
    PROTOCOL_ERR_INTERNAL = 8      /* E2E library refused the parameters (a bug) */
} ProtocolStatus;

/* Human-readable name of a status (static string, never NULL). */
const char *ProtocolStatusName(ProtocolStatus status);

typedef enum {
    PROTOCOL_FRAME_COMMAND = 0,
    PROTOCOL_FRAME_GYRO_FD = 1,
    PROTOCOL_FRAME_GYRO_CLASSIC = 2,
    PROTOCOL_FRAME_ATTITUDE = 3,
    PROTOCOL_FRAME_STATUS = 4,
    PROTOCOL_FRAME_TRUTH = 5,
    PROTOCOL_FRAME_END_OF_RUN = 6,
    PROTOCOL_FRAME_ROBUST = 7, /* RobustStatus */
    PROTOCOL_FRAME_AUTH_COMMAND = 8,
    PROTOCOL_FRAME_KIND_COUNT = 9
} ProtocolFrameKind;

/* ---- payloads ----------------------------------------------------------------------------- */

/* GyroFd: consecutive samples firstSequence, firstSequence+1, ... */
typedef struct {
    uint32_t firstSequence;
    uint8_t count;                                 /* 1..5 */
    int32_t rate[PROTOCOL_GYRO_FD_MAX_SAMPLES][3]; /* x, y, z (0.001 °/s) */
    uint8_t flags[PROTOCOL_GYRO_FD_MAX_SAMPLES];   /* PROTOCOL_GYRO_SAT_* | FAULT */
} ProtocolGyroBlock;

/* GyroClassic: one axis of one sample. */
typedef struct {
    uint8_t sequenceLow; /* sample sequence number mod 256 */
    uint8_t axis;        /* 0 = x, 1 = y, 2 = z */
    uint8_t flags;       /* PROTOCOL_GYRO_SAT_X (this axis saturated) | FAULT */
    int32_t rate;        /* 0.001 °/s */
} ProtocolGyroAxis;

typedef struct {
    uint8_t correctionMode;      /* coneatt.h's ConeattCorrection: 0 none, 1 paper */
    uint32_t sampleIndex;        /* sample index (since reset) the attitude belongs to */
    int64_t precession;          /* δ1, total (1e-9 rad) */
    int32_t nutation;            /* δ2 (1e-8 rad) */
    int64_t spin;                /* δ3, total roll incl. revolutions (1e-9 rad) */
    uint8_t flags;               /* PROTOCOL_ATT_* */
    uint8_t health;              /* ProtocolHealth */
    uint16_t substitutedSamples; /* samples substituted since the previous frame (saturates) */
} ProtocolAttitude;

typedef struct {
    uint8_t scenarioId;   /* scenario number (S1 = 1), 0 = unknown */
    uint32_t sampleIndex; /* sample index the truth belongs to */
    int64_t precession;   /* δ1 total (1e-9 rad) */
    int32_t nutation;     /* δ2 (1e-8 rad) */
    int64_t spin;         /* δ3 total (1e-9 rad) */
} ProtocolTruth;

typedef enum {
    PROTOCOL_HEALTH_OK = 0,
    PROTOCOL_HEALTH_DEGRADED = 1, /* running, but samples were substituted/rejected recently */
    PROTOCOL_HEALTH_FAULT = 2,    /* no valid attitude (library error, gyro fault, large gap) */
    PROTOCOL_HEALTH_WAITING = 3   /* no gyro data yet since start/reset */
} ProtocolHealth;

typedef enum {
    PROTOCOL_CMD_NONE = 0,
    PROTOCOL_CMD_RESET = 1,           /* re-initialise at the given cone attitude */
    PROTOCOL_CMD_SET_CORRECTION = 2,  /* switch correction mode (continuous attitude) */
    PROTOCOL_CMD_SET_OUTPUT_RATE = 3, /* attitude frames per second, 0 = every update */
    PROTOCOL_CMD_REQUEST_STATUS = 4,  /* send a Status frame now */
    PROTOCOL_CMD_CONFIGURE = 5        /* sample rate, reference nutation, output rate, mode;
                                        * re-initialises at the current initial attitude */
} ProtocolCommandCode;

typedef enum {
    PROTOCOL_CMD_RESULT_NONE = 0, /* no command yet */
    PROTOCOL_CMD_RESULT_ACCEPTED = 1,
    PROTOCOL_CMD_RESULT_REJECTED_RANGE = 2,   /* a value out of range */
    PROTOCOL_CMD_RESULT_REJECTED_COUNTER = 3, /* repeated or out-of-sequence alive counter */
    PROTOCOL_CMD_RESULT_REJECTED_FRAME = 4,   /* bad CRC, wrong length/format, unknown code */
    PROTOCOL_CMD_RESULT_FAILED = 5,           /* valid but could not be applied (library error) */
    PROTOCOL_CMD_RESULT_REJECTED_LOCKED = 6,  /* valid, but not allowed in flight unauthenticated
                                               * (RESET, CONFIGURE, SET_CORRECTION once a gyro
                                               * sample was used) */
    PROTOCOL_CMD_RESULT_REJECTED_AUTH = 7     /* AuthCommand: wrong MAC, stale or replayed
                                               * freshness, or no key provisioned */
} ProtocolCommandResult;

#define PROTOCOL_OUTPUT_RATE_MAX_HZ 65535u
#define PROTOCOL_SAMPLE_RATE_MAX_HZ 100000u

typedef struct {
    uint8_t code; /* ProtocolCommandCode */
    /* RESET */
    int32_t initialPrecession; /* δ1 (1e-8 rad), |.| <= 2π */
    int32_t initialNutation;   /* δ2 (1e-8 rad), (0, π) */
    int32_t initialSpin;       /* δ3 (1e-8 rad), |.| <= 2π */
    /* SET_CORRECTION, CONFIGURE */
    uint8_t correctionMode; /* 0 none, 1 paper, 2 robust */
    /* SET_OUTPUT_RATE, CONFIGURE */
    uint16_t outputRateHz; /* Hz, 0 = every update */
    /* CONFIGURE */
    uint32_t sampleRateHz;     /* Hz, 1..PROTOCOL_SAMPLE_RATE_MAX_HZ */
    int32_t referenceNutation; /* 1e-8 rad, 0 = use the initial nutation, else (0, π/2) */
} ProtocolCommand;

/* AuthCommand (AUTOSAR SecOC style): a Command (bytes 3..15 laid out exactly as in the Command
 * frame), the full 32-bit freshness value (bytes 16..19) and the MAC truncated to 64 bits (bytes
 * 20..27, first MAC byte first); bytes 28..31 reserved (0). The E2E header (bytes 0..2) protects
 * the whole frame, MAC included. The MAC is AES-128-CMAC (RFC 4493) over the
 * DataToAuthenticator of ProtocolAuthData: Data ID (2 bytes, big endian) | bytes 3..15 of the
 * frame | freshness (4 bytes, big endian), truncated to its first 8 bytes. */
#define PROTOCOL_AUTH_MAC_BYTES  8u
#define PROTOCOL_AUTH_DATA_BYTES 19u /* 2 + 13 + 4 */
typedef struct {
    ProtocolCommand command;
    uint32_t freshness; /* strictly increasing per accepted frame (the receiver keeps the last) */
    uint8_t mac[PROTOCOL_AUTH_MAC_BYTES];
} ProtocolAuthCommand;

/* The version of the frame layouts (every frame of lib/coneatt_can/coneatt.dbc, whose VERSION string
 * is "coneatt-<PROTOCOL_VERSION>"). Sent in every Status frame, so a log says which protocol the
 * firmware that wrote it speaks. 1: coneatt 0.1.0; 2: coneatt 0.2.0 (Status.ProtocolVersion,
 * Status.CorrectionMode 2 bits); 3: the RobustStatus frame, correction mode 2 (robust) in
 * Command, Attitude and Status. */
#define PROTOCOL_VERSION 3u

typedef struct {
    uint8_t health;            /* ProtocolHealth */
    uint32_t uptimeMs;         /* ms since start */
    uint32_t samplesProcessed; /* samples fed to the library (incl. substituted) */
    uint32_t crcErrors;        /* frames dropped for a bad CRC (commands + gyro) */
    uint32_t frameErrors;      /* wrong length/format/reserved bits, unknown ids */
    uint32_t counterErrors;    /* E2E counter jumps/repeats (commands + gyro) */
    uint32_t lostSamples;      /* sequence numbers never received */
    uint32_t duplicateSamples;
    uint32_t outOfOrderSamples;
    uint32_t saturations; /* saturated samples */
    uint32_t gyroFaults;  /* fault samples + gyro HAL errors */
    uint32_t busErrors;   /* CAN error reports + rx overflow drops + bus-off events */
    uint32_t rejectedCommands;
    uint32_t libraryErrors;    /* coneatt calls that returned an error */
    uint32_t txErrors;         /* sends that failed or found the queue full */
    uint8_t lastCommand;       /* ProtocolCommandCode, 4 bits */
    uint8_t lastCommandResult; /* ProtocolCommandResult, 4 bits */
    uint8_t busState;          /* HalCanBusState, 2 bits */
    uint8_t correctionMode;    /* 2 bits (coneatt.h's ConeattCorrection) */
    uint8_t protocolVersion;   /* PROTOCOL_VERSION of the sender, 4 bits */
    uint8_t txErrorCounter;    /* TEC */
    uint8_t rxErrorCounter;    /* REC */
} ProtocolStatusFrame;

/* RobustStatus: the robust correction's estimator (coneatt.h ConeattRobustEstimate), sent by the
 * firmware beside every Status frame while its correction mode is ROBUST. k values are fractions
 * (measured ωx = (1 + k)·ωx) in 1e-9; a standard deviation of PROTOCOL_ROBUST_SIGMA_UNKNOWN means
 * "none yet". Values beyond a field's range are sent saturated (the firmware's rule). */
#define PROTOCOL_ROBUST_K_PER_LSB          1e-9        /* fraction */
#define PROTOCOL_ROBUST_OFFSET_DPS_PER_LSB 1e-6        /* °/s */
#define PROTOCOL_ROBUST_K_COUNTS           1e9f        /* counts per unit of k */
#define PROTOCOL_ROBUST_OFFSET_COUNTS      57295779.5f /* counts per rad/s (1e6·180/π) */
#define PROTOCOL_ROBUST_SIGMA_UNKNOWN      0xFFFFFFFFu
typedef struct {
    uint8_t gate;          /* ConeattRobustGate, 2 bits: 0 warm-up, 1 open, 2 closed, 3 refused */
    uint8_t source;        /* ConeattRobustSource, 2 bits: 0 none, 1 static, 2 centre, 3 frozen */
    uint32_t sampleIndex;  /* sample (since reset) of the attitude the estimate belongs to */
    int32_t kApplied;      /* k̂ fed back now (1e-9) */
    uint32_t kSigma;       /* its standard deviation (1e-9), or SIGMA_UNKNOWN */
    int32_t kStatic;       /* static-cone estimate (1e-9) */
    uint32_t kStaticSigma; /* its standard deviation (1e-9), or SIGMA_UNKNOWN */
    int32_t kCentre;       /* last cone-centre estimate (1e-9) */
    int32_t centreResidK;  /* its unexplained part (1e-9) */
    uint32_t blocksCommitted; /* static blocks committed */
    uint32_t centreEstimates; /* centre estimates made (one per precession revolution) */
    int32_t radialOffsetY;    /* radial offset removed by the prefilter, y (1e-6 °/s) */
    int32_t radialOffsetZ;    /* the same, z (1e-6 °/s) */
} ProtocolRobustStatus;

typedef struct {
    uint8_t reason;       /* 0 = scenario complete, 1 = aborted */
    uint32_t samplesSent; /* gyro samples sent (= last sequence + 1) */
} ProtocolEndOfRun;

/* Every payload, one per frame kind (the member named after the kind). */
typedef union {
    ProtocolCommand command;         /* PROTOCOL_FRAME_COMMAND */
    ProtocolGyroBlock gyroFd;        /* PROTOCOL_FRAME_GYRO_FD */
    ProtocolGyroAxis gyroClassic;    /* PROTOCOL_FRAME_GYRO_CLASSIC */
    ProtocolAttitude attitude;       /* PROTOCOL_FRAME_ATTITUDE */
    ProtocolStatusFrame status;      /* PROTOCOL_FRAME_STATUS */
    ProtocolTruth truth;             /* PROTOCOL_FRAME_TRUTH */
    ProtocolEndOfRun endOfRun;       /* PROTOCOL_FRAME_END_OF_RUN */
    ProtocolRobustStatus robust;     /* PROTOCOL_FRAME_ROBUST */
    ProtocolAuthCommand authCommand; /* PROTOCOL_FRAME_AUTH_COMMAND */
} ProtocolPayload;

/* A decoded frame: its kind, the E2E counter verdict and the payload of that kind. */
typedef struct {
    ProtocolFrameKind kind;    /* PROTOCOL_FRAME_KIND_COUNT: identifier not a coneatt one */
    E2eP05CheckStatus counter; /* OK/OK_SOME_LOST/REPEATED/WRONG_SEQUENCE */
    ProtocolPayload payload;
} ProtocolMessage;

/* Set of frame kinds for ProtocolDecode. */
#define PROTOCOL_KIND_BIT(kind) ((uint32_t)1u << (uint32_t)(kind))
#define PROTOCOL_KINDS_ALL      (((uint32_t)1u << (uint32_t)PROTOCOL_FRAME_KIND_COUNT) - 1u)

/* ---- E2E state ------------------------------------------------------------------------- */
typedef struct {
    E2eP05ProtectState counters[PROTOCOL_FRAME_KIND_COUNT];
} ProtocolTxState;

typedef struct {
    E2eP05CheckState counters[PROTOCOL_FRAME_KIND_COUNT];
} ProtocolRxState;

/* Result of one decode: the E2E counter verdict (OK/OK_SOME_LOST/REPEATED/WRONG_SEQUENCE), set
 * when the decode returned PROTOCOL_OK and also when it returned PROTOCOL_ERR_RANGE: a frame with
 * a good CRC has its counter taken (AUTOSAR Profile 5) before its fields are judged, so a range
 * error consumes the counter like any other CRC-valid frame (one rule, wherever the range check
 * sits). Every other error leaves the receive state and *counter untouched. */
typedef E2eP05CheckStatus ProtocolCounterCheck;

ProtocolStatus ProtocolTxInitialise(ProtocolTxState *tx);
ProtocolStatus ProtocolRxInitialise(ProtocolRxState *rx);
/* Sets the receive counter of one frame kind back to its initial 0xFF (as after init). */
ProtocolStatus ProtocolRxResync(ProtocolRxState *rx, ProtocolFrameKind kind);

/* Frame kind from the identifier (PROTOCOL_ERR_UNKNOWN_ID for anything else). */
ProtocolStatus ProtocolIdentify(const HalCanFrame *frame, ProtocolFrameKind *kind);

/* Exact-identifier receive filters (11-bit, standard frames only) for every frame kind in the set
 * `kinds` (PROTOCOL_KIND_BIT(...) | ...), into filters[0 .. *count-1]. PROTOCOL_ERR_RANGE (nothing
 * written) when they need more than `capacity` entries. */
ProtocolStatus ProtocolExactIdFilters(uint32_t kinds, HalCanFilter *filters, uint8_t capacity,
                                      uint8_t *count);

/* Static description of a frame kind. */
ProtocolStatus ProtocolFrameInfo(ProtocolFrameKind kind, uint32_t *id, uint8_t *length,
                                 uint16_t *dataId, bool *fd);

/* Encoders: fill *frame (id, flags, length, data with E2E header) and advance the counter. */
ProtocolStatus ProtocolEncodeGyroFd(ProtocolTxState *tx, const ProtocolGyroBlock *block,
                                    HalCanFrame *frame);
ProtocolStatus ProtocolEncodeGyroClassic(ProtocolTxState *tx, const ProtocolGyroAxis *axis,
                                         HalCanFrame *frame);
ProtocolStatus ProtocolEncodeAttitude(ProtocolTxState *tx, const ProtocolAttitude *attitude,
                                      HalCanFrame *frame);
ProtocolStatus ProtocolEncodeTruth(ProtocolTxState *tx, const ProtocolTruth *truth,
                                   HalCanFrame *frame);
ProtocolStatus ProtocolEncodeStatus(ProtocolTxState *tx, const ProtocolStatusFrame *status,
                                    HalCanFrame *frame);
ProtocolStatus ProtocolEncodeRobust(ProtocolTxState *tx, const ProtocolRobustStatus *robust,
                                    HalCanFrame *frame);
ProtocolStatus ProtocolEncodeCommand(ProtocolTxState *tx, const ProtocolCommand *command,
                                     HalCanFrame *frame);
ProtocolStatus ProtocolEncodeEndOfRun(ProtocolTxState *tx, const ProtocolEndOfRun *endOfRun,
                                      HalCanFrame *frame);
/* The MAC in *auth is sent as given: compute it first over ProtocolAuthData. */
ProtocolStatus ProtocolEncodeAuthCommand(ProtocolTxState *tx, const ProtocolAuthCommand *auth,
                                         HalCanFrame *frame);

/* The SecOC DataToAuthenticator of an AuthCommand carrying *command with this freshness (what
 * the MAC is computed over, see ProtocolAuthCommand). PROTOCOL_ERR_RANGE for a command out of
 * range. */
ProtocolStatus ProtocolAuthData(const ProtocolCommand *command, uint32_t freshness,
                                uint8_t data[PROTOCOL_AUTH_DATA_BYTES]);
/* The same from a received AuthCommand frame's bytes, with the frame's freshness and MAC (any
 * content: the MAC is checked before the fields are trusted, also for a frame whose decode gave
 * PROTOCOL_ERR_RANGE). PROTOCOL_ERR_WRONG_KIND/WRONG_LENGTH for another frame. */
ProtocolStatus ProtocolAuthDataOfFrame(const HalCanFrame *frame,
                                       uint8_t data[PROTOCOL_AUTH_DATA_BYTES], uint32_t *freshness,
                                       uint8_t mac[PROTOCOL_AUTH_MAC_BYTES]);

/* Decodes *frame as the frame kind `kind` (the decoder of that kind below, by kind; a frame of
 * another kind gives that decoder's PROTOCOL_ERR_WRONG_KIND). */
ProtocolStatus ProtocolDecodeAs(ProtocolRxState *rx, const HalCanFrame *frame,
                                ProtocolFrameKind kind, ProtocolPayload *payload,
                                ProtocolCounterCheck *counter);

/* Encodes the payload of kind `kind` (the encoder of that kind below, by kind). */
ProtocolStatus ProtocolEncode(ProtocolTxState *tx, ProtocolFrameKind kind,
                              const ProtocolPayload *payload, HalCanFrame *frame);

/* Decoders: check id, length, FD flag, CRC, then the fields; on PROTOCOL_OK the payload and the
 * counter verdict are written and the receive counter advanced. On an error nothing is written
 * and the counter state is unchanged. */
ProtocolStatus ProtocolDecodeGyroFd(ProtocolRxState *rx, const HalCanFrame *frame,
                                    ProtocolGyroBlock *block, ProtocolCounterCheck *counter);
ProtocolStatus ProtocolDecodeGyroClassic(ProtocolRxState *rx, const HalCanFrame *frame,
                                         ProtocolGyroAxis *axis, ProtocolCounterCheck *counter);
ProtocolStatus ProtocolDecodeAttitude(ProtocolRxState *rx, const HalCanFrame *frame,
                                      ProtocolAttitude *attitude, ProtocolCounterCheck *counter);
ProtocolStatus ProtocolDecodeTruth(ProtocolRxState *rx, const HalCanFrame *frame,
                                   ProtocolTruth *truth, ProtocolCounterCheck *counter);
ProtocolStatus ProtocolDecodeStatus(ProtocolRxState *rx, const HalCanFrame *frame,
                                    ProtocolStatusFrame *status, ProtocolCounterCheck *counter);
ProtocolStatus ProtocolDecodeRobust(ProtocolRxState *rx, const HalCanFrame *frame,
                                    ProtocolRobustStatus *robust, ProtocolCounterCheck *counter);
ProtocolStatus ProtocolDecodeCommand(ProtocolRxState *rx, const HalCanFrame *frame,
                                     ProtocolCommand *command, ProtocolCounterCheck *counter);
ProtocolStatus ProtocolDecodeEndOfRun(ProtocolRxState *rx, const HalCanFrame *frame,
                                      ProtocolEndOfRun *endOfRun, ProtocolCounterCheck *counter);
/* Checks the frame (E2E, fields) but not the MAC: the receiver verifies auth->mac over
 * ProtocolAuthData/ProtocolAuthDataOfFrame with its key. */
ProtocolStatus ProtocolDecodeAuthCommand(ProtocolRxState *rx, const HalCanFrame *frame,
                                         ProtocolAuthCommand *auth, ProtocolCounterCheck *counter);

/* ---- decode by kind ------------------------------------------------------------------------ */

/* The decoder of `kind` if it is in the set `accept`, else PROTOCOL_ERR_WRONG_KIND (nothing
 * decoded). Inline: with a constant `accept` (ProtocolDecode in an image) the compiler drops the
 * other kinds' calls, so the image does not link decoders it never uses. */
static inline ProtocolStatus ProtocolDecodeKind(ProtocolRxState *rx, const HalCanFrame *frame,
                                                ProtocolFrameKind kind, uint32_t accept,
                                                ProtocolPayload *payload,
                                                ProtocolCounterCheck *counter)
{
    ProtocolStatus status = PROTOCOL_ERR_WRONG_KIND;
    if (payload == NULL) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    if (kind >= PROTOCOL_FRAME_KIND_COUNT) {
        return PROTOCOL_ERR_WRONG_KIND;
    }
    switch (kind) {
    case PROTOCOL_FRAME_COMMAND:
        if ((accept & PROTOCOL_KIND_BIT(PROTOCOL_FRAME_COMMAND)) != 0u) {
            status = ProtocolDecodeCommand(rx, frame, &payload->command, counter);
        }
        break;
    case PROTOCOL_FRAME_GYRO_FD:
        if ((accept & PROTOCOL_KIND_BIT(PROTOCOL_FRAME_GYRO_FD)) != 0u) {
            status = ProtocolDecodeGyroFd(rx, frame, &payload->gyroFd, counter);
        }
        break;
    case PROTOCOL_FRAME_GYRO_CLASSIC:
        if ((accept & PROTOCOL_KIND_BIT(PROTOCOL_FRAME_GYRO_CLASSIC)) != 0u) {
            status = ProtocolDecodeGyroClassic(rx, frame, &payload->gyroClassic, counter);
        }
        break;
    case PROTOCOL_FRAME_ATTITUDE:
        if ((accept & PROTOCOL_KIND_BIT(PROTOCOL_FRAME_ATTITUDE)) != 0u) {
            status = ProtocolDecodeAttitude(rx, frame, &payload->attitude, counter);
        }
        break;
    case PROTOCOL_FRAME_STATUS:
        if ((accept & PROTOCOL_KIND_BIT(PROTOCOL_FRAME_STATUS)) != 0u) {
            status = ProtocolDecodeStatus(rx, frame, &payload->status, counter);
        }
        break;
    case PROTOCOL_FRAME_ROBUST:
        if ((accept & PROTOCOL_KIND_BIT(PROTOCOL_FRAME_ROBUST)) != 0u) {
            status = ProtocolDecodeRobust(rx, frame, &payload->robust, counter);
        }
        break;
    case PROTOCOL_FRAME_TRUTH:
        if ((accept & PROTOCOL_KIND_BIT(PROTOCOL_FRAME_TRUTH)) != 0u) {
            status = ProtocolDecodeTruth(rx, frame, &payload->truth, counter);
        }
        break;
    case PROTOCOL_FRAME_END_OF_RUN:
        if ((accept & PROTOCOL_KIND_BIT(PROTOCOL_FRAME_END_OF_RUN)) != 0u) {
            status = ProtocolDecodeEndOfRun(rx, frame, &payload->endOfRun, counter);
        }
        break;
    default: /* PROTOCOL_FRAME_AUTH_COMMAND */
        if ((accept & PROTOCOL_KIND_BIT(PROTOCOL_FRAME_AUTH_COMMAND)) != 0u) {
            status = ProtocolDecodeAuthCommand(rx, frame, &payload->authCommand, counter);
        }
        break;
    }
    return status;
}

/* Identifies *frame and decodes it as its kind: message->kind is written as soon as the
 * identifier is known (PROTOCOL_FRAME_KIND_COUNT and PROTOCOL_ERR_UNKNOWN_ID for a foreign one).
 * A kind outside the set `accept` (PROTOCOL_KIND_BIT(...) | ..., or PROTOCOL_KINDS_ALL) is not
 * decoded: PROTOCOL_ERR_WRONG_KIND, counter state untouched. Otherwise the result of that kind's
 * decoder, which writes message->counter and message->payload only on PROTOCOL_OK. */
static inline ProtocolStatus ProtocolDecode(ProtocolRxState *rx, const HalCanFrame *frame,
                                            uint32_t accept, ProtocolMessage *message)
{
    ProtocolFrameKind kind = PROTOCOL_FRAME_KIND_COUNT;
    ProtocolStatus status;
    if ((rx == NULL) || (frame == NULL) || (message == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    status = ProtocolIdentify(frame, &kind);
    message->kind = (status == PROTOCOL_OK) ? kind : PROTOCOL_FRAME_KIND_COUNT;
    if (status != PROTOCOL_OK) {
        return status;
    }
    return ProtocolDecodeKind(rx, frame, kind, accept, &message->payload, &message->counter);
}

/* ---- GyroClassic reassembly: three axis frames -> one sample ------------------------------ */
typedef struct {
    bool haveSequence;     /* a full sequence number has been established */
    uint32_t lastSequence; /* sequence of the last completed (or started) sample */
    bool collecting;
    uint32_t sequence;   /* sample being collected */
    uint8_t axesPresent; /* bit a = axis a received */
    int32_t rate[3];
    uint8_t flags;
    uint32_t incompleteSamples; /* samples abandoned with an axis missing */
    uint32_t repeatedAxes;      /* an axis received twice for the same sample */
} ProtocolClassicAssembler;

ProtocolStatus ProtocolClassicAssemblerInitialise(ProtocolClassicAssembler *assembler);

/* Adds one decoded axis frame. When the three axes of a sample are present, *complete is true
 * and *block holds that one sample (count 1, full 32-bit sequence unwrapped from the 8-bit one:
 * the nearest to the previous sequence + 1 within ±128). */
ProtocolStatus ProtocolClassicAssemblerAdd(ProtocolClassicAssembler *assembler,
                                           const ProtocolGyroAxis *axis, ProtocolGyroBlock *block,
                                           bool *complete);

/* ---- unit conversions ------------------------------------------------------------------- */

/* rad/s -> 0.001 °/s counts, rounded to nearest. Out of the 28-bit range: clamped and
 * PROTOCOL_ERR_RANGE (the caller then flags the sample saturated). Non-finite: 0 and RANGE. */
ProtocolStatus ProtocolRateCountsFromRadps(double radps, int32_t *counts);
/* value·countsPerUnit rounded to the nearest int32 (RobustStatus fields; float arithmetic only),
 * saturated at ±(2^31 − 128) with PROTOCOL_ERR_RANGE; NaN: 0 and PROTOCOL_ERR_RANGE. */
ProtocolStatus ProtocolScaledCountsFromF(float value, float countsPerUnit, int32_t *counts);
/* A standard deviation (>= 0)·countsPerUnit as uint32, saturated below
 * PROTOCOL_ROBUST_SIGMA_UNKNOWN with PROTOCOL_ERR_RANGE; negative or NaN: SIGMA_UNKNOWN and
 * PROTOCOL_OK (the library's −1 = "none yet"). */
ProtocolStatus ProtocolSigmaCountsFromF(float sigma, float countsPerUnit, uint32_t *counts);
/* 0.001 °/s counts -> rad/s. */
ProtocolStatus ProtocolRateRadpsFromCounts(int32_t counts, float *radps);

/* Total angle 2π·revolutions + angle + angleLow (coneatt.h's ConeattAngle_f32 fields) -> 1e-9 rad,
 * exact integer arithmetic for the revolutions. */
ProtocolStatus ProtocolAngle64FromParts(int32_t revolutions, float angle, float angleLow,
                                        int64_t *value);

/* Saturation flag bit (PROTOCOL_GYRO_SAT_*) of axis 0..2; 0 for any other axis. */
uint8_t ProtocolGyroSatFlag(uint32_t axis);
/* rad -> 1e-9 rad (|rad| <= 9.2e9) / 1e-8 rad (|rad| <= 21.47), rounded; RANGE otherwise. */
ProtocolStatus ProtocolAngle64FromRad(double rad, int64_t *value);
ProtocolStatus ProtocolAngle32FromRad(double rad, int32_t *value);
ProtocolStatus ProtocolAngle32FromRadF(float rad, int32_t *value);
/* 1e-8 rad -> rad (float). */
ProtocolStatus ProtocolRadFFromAngle32(int32_t value, float *rad);

#endif /* PROTOCOL_H */
