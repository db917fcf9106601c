/*
 * gyrosim.h — what the two halves of coneatt-gyrosim share: gyrosim_main.c (flags, help, the
 * handshake and main) and gyrosim_stream.c (sending with back-pressure, the firmware's Status
 * answers, the sample stream, EndOfRun). Host program only.
 */
#ifndef GYROSIM_H
#define GYROSIM_H

#include <signal.h>
#include <stdbool.h>
#include <stdint.h>

#include "protocol.h"
#include "scenario.h"

#define PROG                 "coneatt-gyrosim"
#define CHANNEL              0u
#define MAX_ARGS             128
#define HANDSHAKE_TIMEOUT_MS 2000u
#define HANDSHAKE_ATTEMPTS   3u
#define SEND_WAIT_MS         100u
#define SEND_MAX_WAITS       600u   /* 60 s of a blocked queue: give up */
#define PROGRESS_TIMEOUT_MS  10000u /* firmware made no progress for this long: give up */
#define TWO_PI               6.283185307179586476925

typedef enum { LAYOUT_FD = 0, LAYOUT_CLASSIC = 1 } Layout;

typedef struct {
    const char *iface;
    bool realtime;
    bool fast;
    Layout layout;
    double truthRateHz;
    uint64_t dropEvery;
    bool handshake;
    uint32_t window;
    uint32_t outputRateHz;
} Flags;

typedef struct {
    ProtocolTxState tx;
    ProtocolRxState rx;
    uint64_t framesSent;
    uint64_t gyroFrames;
    uint64_t truthFrames;
    uint64_t samplesSent;
    uint64_t samplesDropped; /* --drop-every: deliberately not sent */
    uint64_t sendRetries;    /* sends repeated after a full queue */
    uint64_t saturatedSamples;
    uint32_t fwProcessedBase; /* firmware SamplesProcessed at the start of the stream */
    uint32_t fwProcessed;     /* latest SamplesProcessed seen */
    bool haveFwProcessed;
    uint64_t lastProgressUs;
} Sender;

/* the signal that asked the program to stop (0: none), set by its handler in gyrosim_main.c */
extern volatile sig_atomic_t stopSignal;

/* gyrosim_stream.c */
uint64_t NowUs(void);
/* Sends a command and waits for the firmware's Status answer (HANDSHAKE_ATTEMPTS tries):
 * 0 accepted, -1 refused, silent or a send error (one line on stderr). */
int Command(Sender *s, const ProtocolCommand *cmd, const char *what);
/* The Truth frame's ScenarioId of a preset name (S1..S255; 0 otherwise). */
uint8_t ScenarioId(const char *name);
/* Whole-turn offset so that the angle at sample 0 lands in (-π, π]. */
int64_t TurnOffset(const SimTurns *t0);
double RelativeRad(const SimTurns *t, int64_t offset);
/* The whole stream: gyro frames (and Truth frames), with --window back-pressure: 0 or -1. */
int Stream(Sender *s, const Flags *f, const SimConfig *cfg, SimStream *stream, int64_t precOffset,
           int64_t spinOffset, uint8_t scenarioId);
int SendEndOfRun(Sender *s, uint8_t reason);

#endif /* GYROSIM_H */
