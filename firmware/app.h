/*
 * app.h — the coneatt firmware as a testable step function.
 *
 * One AppStep: (retry a queued frame) -> (poll commands, at most every commandPollPeriodUs) ->
 * read one gyro sample -> sequence check and gap handling -> ConeattUpdate_f32 -> publish the
 * attitude at the configured rate -> heartbeat. Every HAL and library return value is checked and
 * counted (AppCounters); nothing is ignored silently.
 *
 * Gyro sample sequence handling: sample_sequencer.h (gap fill by interpolation up to
 * maxGapFillSamples, duplicates and out-of-order samples dropped; a run of resyncAfterOutOfOrder
 * backward ones is reported but never adopted, since old frames replayed look exactly like a
 * restarted source: a restart is announced by an accepted CONFIGURE or RESET; a jump ahead
 * beyond maxGapFillSamples is believed only once resyncAfterOutOfOrder consecutive samples
 * continue it, the ones before dropped as out of order); every case counted
 * here, a long gap (time base compromised) or a backward run flagged LARGE_GAP. A SATURATED sample
 * is used (clipped values are the best available) and counted/flagged.
 *
 * The parts: app.c (settings, library feeding, the step), app_publish.c (attitude and status
 * frames), app_commands.c (the command channel), sample_sequencer.c (the sequence policy).
 *
 * Commands (on settings.canChannel): see protocol.h. A command with a bad CRC, wrong length, a
 * repeated/out-of-sequence alive counter or a value out of range is rejected and counted, never
 * obeyed; the E2E counter is judged first (AUTOSAR Profile 5: REPEATED/WRONG_SEQUENCE reject the
 * frame whatever its content), then the values. A Status frame answers every valid command
 * (LastCommand/LastCommandResult); answers to rejected frames are rate-limited to one Status
 * frame per rejectAnswerPeriodMs (the rejections in between are answered together by one
 * deferred Status at the end of the period, counted in answersSuppressed), so garbage on the bus
 * is not amplified.
 * Flight-phase interlock: from the first gyro sample used after the last accepted CONFIGURE or
 * RESET the firmware is in flight; RESET, CONFIGURE and SET_CORRECTION are then refused
 * (REJECTED_LOCKED) unless they come as an authenticated AuthCommand: an unauthenticated node
 * cannot reset the attitude in flight.
 * Authenticated commands (AuthCommand, AUTOSAR SecOC style, app_auth.h): judged like a Command
 * (E2E CRC and counter first), then the MAC (AES-128-CMAC under settings.authKey, truncated),
 * then the freshness, which must exceed the last accepted one (kept across CONFIGURE/RESET; it
 * starts at 0 on power-up). A wrong MAC, no key provisioned, or a stale/replayed freshness is
 * REJECTED_AUTH and counted (authFailures, authStale); a genuine frame's freshness is consumed
 * even if its values are then out of range.
 * SET_CORRECTION (0 none, 1 paper, 2 robust) is applied by the library at its next RK4 step
 * boundary (ConeattSetCorrection_f32), the attitude, its revolutions and the sample index
 * continuous. While the mode in use is ROBUST, every Status frame is followed by a RobustStatus
 * frame with the estimator's read-out (ConeattGetRobustEstimate_f32).
 */
#ifndef APP_H
#define APP_H

#include <stdbool.h>
#include <stdint.h>

#include "app_auth.h"
#include "coneatt.h"
#include "hal_can.h"
#include "hal_gyro.h"
#include "protocol.h"
#include "sample_sequencer.h"

typedef struct {
    uint32_t sampleRateHz;   /* gyro sample rate fs (Hz), 1..PROTOCOL_SAMPLE_RATE_MAX_HZ */
    uint16_t outputRateHz;   /* attitude frames per second (Hz), 0 = every update;
                                        * otherwise <= fs/2 */
    uint32_t statusPeriodMs; /* heartbeat period (ms), 0 = on request/command only */
    ConeattCorrection correction;
    float initialPrecessionRad;     /* δ1 at sample 0 (rad) */
    float initialNutationRad;       /* δ2 at sample 0 (rad), (0, π) */
    float initialSpinRad;           /* δ3 at sample 0 (rad) */
    float referenceNutationRad;     /* eq. (22) reference δ2 (rad); 0 = the initial nutation */
    uint32_t maxGapFillSamples;     /* longest gap filled by interpolation (samples) */
    uint32_t resyncAfterOutOfOrder; /* consecutive backward samples reported as a resync;
                                        * consecutive samples confirming a jump ahead beyond
                                        * maxGapFillSamples */
    uint8_t canChannel;             /* HAL CAN channel for commands and published frames */
    uint32_t commandPollPeriodUs;   /* commands polled at most this often (µs), and whenever
                                        * the gyro has no data */
    uint8_t maxCommandsPerPoll;     /* frames read per command poll, >= 1 */
    uint32_t rejectAnswerPeriodMs;  /* at most one Status answer to a rejected command frame
                                        * per this period (ms); 0 = answer every one */
    bool authEnabled;               /* a key is provisioned: AuthCommand frames can be accepted */
    uint8_t authKey[APP_AUTH_KEY_BYTES]; /* AES-128 key of AuthCommand (auth_key.h) */
} AppSettings;

/* Defaults: fs 1000 Hz, 100 Hz attitude, 10 Hz status, PAPER correction, δ1 = 0, δ2 = 5°,
 * δ3 = 0, reference = initial nutation, gaps up to 256 samples filled, resync after 16 backward
 * samples, channel 0, commands polled every 1000 µs, up to 4 per poll, at most 10 answers per
 * second to rejected commands, no authentication key (every AuthCommand refused). */
extern const AppSettings appSettingsDefault;

typedef struct {
    uint32_t samplesReceived;    /* samples from the gyro HAL (any status) */
    uint32_t samplesProcessed;   /* samples fed to the library successfully (incl. fills) */
    uint32_t substitutedSamples; /* interpolated fills fed */
    uint32_t lostSamples;        /* sequence numbers never received (incl. at end of run) */
    uint32_t duplicateSamples;
    uint32_t outOfOrderSamples; /* behind, or too far ahead and not (yet) confirmed */
    uint32_t sequenceResyncs;   /* runs of resyncAfterOutOfOrder backward samples (never
                                        * adopted: reported only) */
    uint32_t largeGaps;         /* gaps longer than maxGapFillSamples (not filled) */
    uint32_t saturations;       /* saturated samples */
    uint32_t gyroFaults;        /* FAULT samples */
    uint32_t gyroErrors;        /* HalGyroRead/GetDiagnostics errors */
    uint32_t libraryErrors;     /* coneatt calls returning an error */
    uint32_t attitudeUpdates;   /* RK4 updates seen */
    uint32_t attitudeFrames;    /* attitude frames sent */
    uint32_t statusFrames;      /* status frames sent */
    uint32_t txErrors;          /* sends that failed or hit a full queue */
    uint32_t txRetries;         /* queued frames sent on a later step */
    uint32_t txDropped;         /* queued frames replaced by a newer one before sending */
    uint32_t rxErrors;          /* HalCanReceive/GetBusStatus errors */
    uint32_t crcErrors;         /* command-channel frames with a bad CRC */
    uint32_t frameErrors;       /* command-channel frames: wrong length/format/unknown id */
    uint32_t counterErrors;     /* command-channel E2E counter jumps/repeats */
    uint32_t commandsAccepted;
    uint32_t commandsRejected;
    uint32_t commandsFailed;    /* valid but the library refused the new settings */
    uint32_t commandsLocked;    /* refused in flight (also counted in commandsRejected) */
    uint32_t answersSuppressed; /* answers to rejected frames folded into a later, deferred
                                        * Status frame (rate limit) */
    uint32_t robustFrames;      /* RobustStatus frames sent (one after each Status in ROBUST) */
    uint32_t authFailures;      /* AuthCommand with a wrong MAC (or no key provisioned) */
    uint32_t authStale;         /* AuthCommand with a good MAC but a stale/replayed freshness */
} AppCounters;

typedef enum {
    APP_OK = 0, /* done; for AppStep: running */
    APP_ERR_NULL_POINTER = 1,
    APP_FINISHED = 2,     /* AppStep/AppFinish: end of run handled, final frames sent */
    APP_ERR_SETTINGS = 3, /* invalid AppSettings (or the library refused them) */
    APP_ERR_NOT_INITIALISED = 4
} AppStatus;

/* Human-readable name of a status (static string, never NULL). */
const char *AppStatusName(AppStatus status);

#define APP_TX_SLOTS 3u /* queued frames: [0] attitude, [1] status, [2] robust status */

/* The state. Caller-allocated; treat the fields as private (tests read some). */
typedef struct {
    uint32_t guard;
    AppSettings settings;
    ConeattSettings_f32 librarySettings;
    ConeattState_f32 library;
    ConeattRobustState_f32 libraryRobust; /* attached to library: ROBUST from SET_CORRECTION */
    ProtocolTxState tx;
    ProtocolRxState rx;
    AppCounters counters;
    Sequencer sequencer; /* the sample sequence (sample_sequencer.h) */
    uint32_t samplesFed; /* samples fed since the last (re)initialisation */
    bool inFlight;       /* a sample was used since the last CONFIGURE/RESET */
    bool haveAttitudeIndex;
    uint32_t lastAttitudeIndex; /* sample index of the last attitude seen */
    /* publishing */
    uint64_t publishCount;     /* attitude frames due so far since reset */
    uint8_t flagsSincePublish; /* PROTOCOL_ATT_* accumulated */
    uint16_t substitutedSincePublish;
    bool eventsSinceStatus; /* anything abnormal since the previous status frame */
    bool timeBaseBroken;    /* large gap or resync since the last reset (sticky) */
    bool libraryFault;      /* the last library call failed fatally (singular, ...) */
    HalCanFrame pending[APP_TX_SLOTS];
    bool pendingValid[APP_TX_SLOTS];
    HalCanFrame lastSent[APP_TX_SLOTS]; /* last frame handed to HalCanSend successfully */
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
    bool rejectAnswered; /* a rejected frame was answered at lastRejectAnswerUs */
    bool answerDeferred; /* rejections waiting for the period's one answer */
    uint64_t lastRejectAnswerUs;
    uint32_t authFreshness; /* freshness of the last accepted AuthCommand (0: none yet) */
    /* end of run */
    bool endRequested;
    uint32_t endSamplesSent;
    bool finished;
} App;

AppStatus AppInitialise(App *app, const AppSettings *settings, uint64_t nowUs);

/* One loop iteration at time nowUs (µs, from HalClockNowUs), waiting up to gyroTimeoutMs for a
 * sample. APP_OK (running), or APP_FINISHED once an EndOfRun was handled. */
AppStatus AppStep(App *app, uint64_t nowUs, uint32_t gyroTimeoutMs);

/* Ends the run now (signal, shutdown): publishes the final attitude and a status frame. */
AppStatus AppFinish(App *app, uint64_t nowUs);

AppStatus AppGetCounters(const App *app, AppCounters *counters);

/* Current attitude as it would be published. */
AppStatus AppGetAttitude(const App *app, ProtocolAttitude *attitude);

/* The gyro sample rate the app runs at now (Hz; a CONFIGURE command can change it): the port's
 * main restarts its gyro when it changes. */
AppStatus AppGetSampleRateHz(const App *app, uint32_t *sampleRateHz);

#endif /* APP_H */
