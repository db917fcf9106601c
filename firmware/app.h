/*
 * app.h — the coneatt firmware as a testable step function.
 *
 * One AppStep: (retry a queued frame) -> (poll commands, at most every commandPollPeriodUs) ->
 * read one gyro sample -> sequence check and gap handling -> ConeattUpdate_f32 -> publish the
 * attitude at the configured rate -> heartbeat. Every HAL and library return value is checked and
 * counted (AppCounters); nothing is ignored silently.
 *
 * Gyro sample sequence handling (sequence numbers from HalGyroSample.sequence):
 *   next expected     -> fed to the library;
 *   ahead by g+1      -> g samples lost: if g <= maxGapFillSamples they are substituted by linear
 *                        interpolation between the last good sample and this one (each fed to the
 *                        library, so the RK4 time step stays 2/fs) and counted; a longer gap is
 *                        not filled, flagged LARGE_GAP (time base compromised) and counted;
 *   same as last      -> duplicate, dropped and counted;
 *   behind            -> out of order (its slot was already filled), dropped and counted; after
 *                        resyncAfterOutOfOrder consecutive ones the stream is taken as restarted.
 * A FAULT sample or one the library rejects counts as missing (filled by the next gap fill).
 * A SATURATED sample is used (clipped values are the best available) and counted/flagged.
 *
 * Commands (on settings.canChannel): see protocol.h. A command with a bad CRC, wrong length, a
 * repeated/out-of-sequence alive counter or a value out of range is rejected and counted, never
 * obeyed. A Status frame follows every command (accepted or not): LastCommand/LastCommandResult.
 * SET_CORRECTION is applied at the next RK4 step boundary with a continuous attitude (the library
 * is re-initialised at the current attitude, revolutions carried over).
 */
#ifndef APP_H
#define APP_H

#include <stdbool.h>
#include <stdint.h>

#include "coneatt.h"
#include "hal_can.h"
#include "hal_gyro.h"
#include "protocol.h"

typedef struct {
    uint32_t sampleRateHz;             /* gyro sample rate fs (Hz), 1..PROTOCOL_SAMPLE_RATE_MAX_HZ */
    uint16_t outputRateHz;             /* attitude frames per second (Hz), 0 = every update;
                                        * otherwise <= fs/2 */
    uint32_t statusPeriodMs;           /* heartbeat period (ms), 0 = on request/command only */
    ConeattCorrection correction;
    float initialPrecessionRad;        /* δ1 at sample 0 (rad) */
    float initialNutationRad;          /* δ2 at sample 0 (rad), (0, π) */
    float initialSpinRad;              /* δ3 at sample 0 (rad) */
    float referenceNutationRad;        /* eq. (22) reference δ2 (rad); 0 = the initial nutation */
    uint32_t maxGapFillSamples;        /* longest gap filled by interpolation (samples) */
    uint32_t resyncAfterOutOfOrder;    /* consecutive backward samples before a resync */
    uint8_t canChannel;                /* HAL CAN channel for commands and published frames */
    uint32_t commandPollPeriodUs;      /* commands polled at most this often (µs), and whenever
                                        * the gyro has no data */
    uint8_t maxCommandsPerPoll;        /* frames read per command poll, >= 1 */
} AppSettings;

/* Defaults: fs 1000 Hz, 100 Hz attitude, 10 Hz status, PAPER correction, δ1 = 0, δ2 = 5°,
 * δ3 = 0, reference = initial nutation, gaps up to 256 samples filled, resync after 16 backward
 * samples, channel 0, commands polled every 1000 µs, up to 4 per poll. */
extern const AppSettings appSettingsDefault;

typedef struct {
    uint32_t samplesReceived;          /* samples from the gyro HAL (any status) */
    uint32_t samplesProcessed;         /* samples fed to the library successfully (incl. fills) */
    uint32_t substitutedSamples;       /* interpolated fills fed */
    uint32_t lostSamples;              /* sequence numbers never received (incl. at end of run) */
    uint32_t duplicateSamples;
    uint32_t outOfOrderSamples;
    uint32_t sequenceResyncs;
    uint32_t largeGaps;                /* gaps longer than maxGapFillSamples (not filled) */
    uint32_t saturations;              /* saturated samples */
    uint32_t gyroFaults;               /* FAULT samples */
    uint32_t gyroErrors;               /* HalGyroRead/GetDiagnostics errors */
    uint32_t libraryErrors;            /* coneatt calls returning an error */
    uint32_t attitudeUpdates;          /* RK4 updates seen */
    uint32_t attitudeFrames;           /* attitude frames sent */
    uint32_t statusFrames;             /* status frames sent */
    uint32_t txErrors;                 /* sends that failed or hit a full queue */
    uint32_t txRetries;                /* queued frames sent on a later step */
    uint32_t txDropped;                /* queued frames replaced by a newer one before sending */
    uint32_t rxErrors;                 /* HalCanReceive/GetBusStatus errors */
    uint32_t crcErrors;                /* command-channel frames with a bad CRC */
    uint32_t frameErrors;              /* command-channel frames: wrong length/format/unknown id */
    uint32_t counterErrors;            /* command-channel E2E counter jumps/repeats */
    uint32_t commandsAccepted;
    uint32_t commandsRejected;
    uint32_t commandsFailed;           /* valid but the library refused the new settings */
} AppCounters;

typedef enum {
    APP_RUNNING = 0,
    APP_FINISHED = 1,                  /* end of run handled: final frames sent */
    APP_ERR_NULL_POINTER = 2,
    APP_ERR_SETTINGS = 3,              /* invalid AppSettings (or the library refused them) */
    APP_ERR_NOT_INITIALISED = 4
} AppStatus;

#define APP_TX_SLOTS 2u                /* queued frames: [0] attitude, [1] status */

/* The state. Caller-allocated; treat the fields as private (tests read some). */
typedef struct {
    uint32_t guard;
    AppSettings settings;
    ConeattSettings_f32 librarySettings;
    ConeattState_f32 library;
    ProtocolTxState tx;
    ProtocolRxState rx;
    AppCounters counters;
    /* sequence tracking */
    bool haveLast;
    uint32_t lastSequence;             /* sequence of the last sample fed */
    ConeattVector3_f32 lastRates;      /* its rates (rad/s) */
    uint32_t accountedAhead;           /* sequence offsets after lastSequence already counted as
                                        * missing (fault, rejected) */
    uint32_t backwardRun;
    uint32_t samplesFed;               /* samples fed since the last (re)initialisation */
    /* attitude bookkeeping across re-initialisations (SET_CORRECTION) */
    int32_t precessionRevOffset;
    int32_t spinRevOffset;
    uint32_t sampleIndexOffset;
    bool haveAttitudeIndex;
    uint32_t lastAttitudeIndex;
    bool modeChangePending;
    ConeattCorrection pendingMode;
    /* publishing */
    uint64_t publishCount;             /* attitude frames due so far since reset */
    uint8_t flagsSincePublish;         /* PROTOCOL_ATT_* accumulated */
    uint16_t substitutedSincePublish;
    bool eventsSinceStatus;            /* anything abnormal since the previous status frame */
    bool timeBaseBroken;               /* large gap or resync since the last reset (sticky) */
    bool libraryFault;                 /* the last library call failed fatally (singular, ...) */
    HalCanFrame pending[APP_TX_SLOTS];
    bool pendingValid[APP_TX_SLOTS];
    HalCanFrame lastSent[APP_TX_SLOTS];/* last frame handed to HalCanSend successfully */
    /* time */
    uint64_t nowUs;
    uint64_t startUs;
    uint64_t lastStatusUs;
    uint64_t lastCommandPollUs;
    bool polledOnce;
    /* commands */
    uint8_t lastCommand;
    uint8_t lastCommandResult;
    bool statusRequested;
    /* end of run */
    bool endRequested;
    uint32_t endSamplesSent;
    bool finished;
} App;

AppStatus AppInit(App *app, const AppSettings *settings, uint64_t nowUs);

/* One loop iteration at time nowUs (µs, from HalClockNowUs), waiting up to gyroTimeoutMs for a
 * sample. APP_RUNNING, or APP_FINISHED once an EndOfRun was handled. */
AppStatus AppStep(App *app, uint64_t nowUs, uint32_t gyroTimeoutMs);

/* Ends the run now (signal, shutdown): publishes the final attitude and a status frame. */
AppStatus AppFinish(App *app, uint64_t nowUs);

AppStatus AppGetCounters(const App *app, AppCounters *counters);

/* Current attitude (with revolutions carried over re-initialisations) as it would be published. */
AppStatus AppGetAttitude(const App *app, ProtocolAttitude *attitude);

#endif /* APP_H */
