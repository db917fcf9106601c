/*
 * gyrosim_main.c — build/host/coneatt-gyrosim: puts a host_sim scenario (truth + gyro model,
 * host_sim/scenario.h, the same flags and sample stream as coneatt-sim) on a SocketCAN bus:
 *   1. CONFIGURE (fs, correction, output rate) and RESET (the truth cone attitude at sample 0),
 *      each acknowledged by the firmware's Status frame (skipped with --no-handshake);
 *   2. the gyro samples as GyroFd frames (5 samples per 64-byte CAN FD frame) or GyroClassic frames
 *      (--layout classic: 3 classic frames per sample), with sequence numbers from 0;
 *   3. the truth cone attitude (Truth frames, --truth-rate per second) at even sample indices;
 *   4. an EndOfRun frame.
 * --realtime paces the frames at the sample rate; --fast sends as fast as the bus takes them:
 * a full transmit queue (HAL_CAN_BUSY: ENOBUFS/EAGAIN) is waited out with HalCanWaitTx (POLLOUT)
 * and the frame retried, never dropped; and the firmware's progress (Status.SamplesProcessed) bounds
 * the samples in flight (--window), so its receive queue does not overflow either.
 * Angles on the Truth frame are totals relative to the same whole-turn offset the firmware's
 * initial attitude drops (the RESET angles are wrapped to (-π, π]), so they compare directly with
 * the Attitude frames' Precession/Spin.
 * Exit status: 0 done, 1 runtime error (firmware silent, send failure), 2 usage error or no CAN.
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hal_can.h"
#include "hal_clock.h"
#include "hal_linux.h"
#include "protocol.h"
#include "scenario.h"
#include "status_text.h"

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

static volatile sig_atomic_t stopSignal = 0;

static void OnSignal(int signo)
{
    stopSignal = signo;
}

/* True when flag is among the first argc arguments (the scenario flags). */
static bool ArgGiven(int argc, char **argv, const char *flag)
{
    int i;
    for (i = 0; i < argc; ++i) {
        if (strcmp(argv[i], flag) == 0) {
            return true;
        }
    }
    return false;
}

static void PrintHelp(void)
{
    printf(
        "usage: " PROG " --can IFACE [--realtime | --fast] [--layout fd|classic]\n"
        "                       [--truth-rate HZ] [--output-rate HZ] [--window N]\n"
        "                       [--drop-every N] [--no-handshake] [scenario flags]\n"
        "Sends a host_sim scenario's gyro samples, its truth cone attitude and an end-of-run\n"
        "frame on the SocketCAN interface IFACE for coneatt-fw (frames: tools/coneatt.dbc).\n"
        "  --can IFACE       SocketCAN interface (CAN FD, mtu 72), e.g. vcan0 (required)\n"
        "  --realtime        pace frames at the sample rate (default)\n"
        "  --fast            as fast as the bus and the firmware take them (back-pressure)\n"
        "  --layout L        fd: GyroFd, 5 samples per 64-byte FD frame (default);\n"
        "                    classic: GyroClassic, one axis per 8-byte classic frame\n"
        "  --truth-rate HZ   Truth frames per second, 0 = none (default 100)\n"
        "  --output-rate HZ  attitude rate asked of the firmware, 0 = every update (default 100)\n"
        "  --window N        --fast: samples in flight beyond the firmware's progress (default\n"
        "                    8192; 0 = no limit)\n"
        "  --drop-every N    leave out every N-th sample (tests gap handling; default 0 = none)\n"
        "  --no-handshake    do not send CONFIGURE/RESET nor wait for the firmware's Status\n"
        "--correction none|paper|robust (a scenario flag) goes to the firmware in CONFIGURE;\n"
        "the firmware runs robust without the measurement prefilter (coneatt-sim's default for\n"
        "robust is --prefilter on; here it is off and --prefilter on is refused).\n"
        "scenario flags (as coneatt-sim):\n");
    SimPrintFlagsHelp(stdout);
    printf("Exit status: 0 done, 1 runtime error, 2 usage error or no CAN interface.\n");
}

static int ParseU64(const char *text, uint64_t max, uint64_t *value)
{
    char *end = NULL;
    unsigned long long v;
    if ((text == NULL) || (text[0] == '\0') || (text[0] == '-')) {
        return -1;
    }
    errno = 0;
    v = strtoull(text, &end, 10);
    if ((errno != 0) || (end == NULL) || (*end != '\0') || (v > max)) {
        return -1;
    }
    *value = (uint64_t)v;
    return 0;
}

/* Takes our own flags out of argv; the rest (scenario flags) go to simArgv. Returns 0, 1 (help),
 * or -1 (message printed). */
static int ParseOwnFlags(int argc, char **argv, Flags *f, int *simArgc, char **simArgv)
{
    int i;
    *simArgc = 1;
    simArgv[0] = argv[0];
    for (i = 1; i < argc; ++i) {
        const char *a = argv[i];
        const char *v = (i + 1 < argc) ? argv[i + 1] : NULL;
        uint64_t n = 0u;
        if ((strcmp(a, "--help") == 0) || (strcmp(a, "-h") == 0)) {
            return 1;
        } else if (strcmp(a, "--realtime") == 0) {
            f->realtime = true;
        } else if (strcmp(a, "--fast") == 0) {
            f->fast = true;
        } else if (strcmp(a, "--no-handshake") == 0) {
            f->handshake = false;
        } else if ((strcmp(a, "--can") == 0) || (strcmp(a, "--layout") == 0) ||
                   (strcmp(a, "--truth-rate") == 0) || (strcmp(a, "--drop-every") == 0) ||
                   (strcmp(a, "--window") == 0) || (strcmp(a, "--output-rate") == 0)) {
            if (v == NULL) {
                fprintf(stderr, PROG ": %s needs a value (try --help)\n", a);
                return -1;
            }
            ++i;
            if (strcmp(a, "--can") == 0) {
                f->iface = v;
            } else if (strcmp(a, "--layout") == 0) {
                if (strcmp(v, "fd") == 0) {
                    f->layout = LAYOUT_FD;
                } else if (strcmp(v, "classic") == 0) {
                    f->layout = LAYOUT_CLASSIC;
                } else {
                    fprintf(stderr, PROG ": --layout: '%s' is not fd or classic\n", v);
                    return -1;
                }
            } else if (strcmp(a, "--truth-rate") == 0) {
                if (ParseU64(v, 100000u, &n) != 0) {
                    fprintf(stderr, PROG ": --truth-rate: '%s' is not 0..100000\n", v);
                    return -1;
                }
                f->truthRateHz = (double)n;
            } else if (strcmp(a, "--drop-every") == 0) {
                if ((ParseU64(v, 1000000000u, &n) != 0) || (n == 1u)) {
                    fprintf(stderr, PROG ": --drop-every: '%s' is not 0 or 2..1e9\n", v);
                    return -1;
                }
                f->dropEvery = n;
            } else if (strcmp(a, "--window") == 0) {
                if (ParseU64(v, 100000000u, &n) != 0) {
                    fprintf(stderr, PROG ": --window: '%s' is not 0..1e8\n", v);
                    return -1;
                }
                f->window = (uint32_t)n;
            } else {
                if (ParseU64(v, PROTOCOL_OUTPUT_RATE_MAX_HZ, &n) != 0) {
                    fprintf(stderr, PROG ": --output-rate: '%s' is not 0..65535\n", v);
                    return -1;
                }
                f->outputRateHz = (uint32_t)n;
            }
        } else {
            if (*simArgc >= MAX_ARGS) {
                fprintf(stderr, PROG ": too many arguments\n");
                return -1;
            }
            simArgv[(*simArgc)++] = argv[i];
        }
    }
    if (f->realtime && f->fast) {
        fprintf(stderr, PROG ": --realtime and --fast exclude each other\n");
        return -1;
    }
    if (!f->fast) {
        f->realtime = true;
    }
    if (f->iface == NULL) {
        fprintf(stderr, PROG ": --can IFACE is required (try --help)\n");
        return -1;
    }
    return 0;
}

/* ---- sending with back-pressure ----------------------------------------------------------- */
static int SendFrame(Sender *s, const HalCanFrame *frame)
{
    uint32_t waits;
    for (waits = 0u; waits <= SEND_MAX_WAITS; ++waits) {
        HalCanStatus st = HalCanSend(CHANNEL, frame);
        if (st == HAL_CAN_OK) {
            s->framesSent++;
            return 0;
        }
        if (st != HAL_CAN_BUSY) {
            fprintf(stderr, PROG ": send failed: %s\n", StatusTextCan(st));
            return -1;
        }
        s->sendRetries++;
        st = HalCanWaitTx(CHANNEL, SEND_WAIT_MS);
        if ((st != HAL_CAN_OK) && (st != HAL_CAN_TIMEOUT)) {
            fprintf(stderr, PROG ": waiting for the transmit queue failed: %s\n",
                    StatusTextCan(st));
            return -1;
        }
        if (stopSignal != 0) {
            return -1;
        }
    }
    fprintf(stderr, PROG ": transmit queue blocked for %u s\n",
            (unsigned)(SEND_MAX_WAITS * SEND_WAIT_MS / 1000u));
    return -1;
}

static uint64_t NowUs(void)
{
    uint64_t now = 0u;
    if (HalClockNowUs(&now) != HAL_CLOCK_OK) {
        return 0u;
    }
    return now;
}

/* Reads Status frames (waiting up to timeoutMs for the first); remembers SamplesProcessed.
 * Returns 1 if a status frame was seen (copied to *out if non-NULL), 0 if none, -1 on error. */
static int ReadStatus(Sender *s, uint32_t timeoutMs, ProtocolStatusFrame *out)
{
    int seen = 0;
    uint32_t i;
    uint32_t timeout = timeoutMs;
    for (i = 0u; i < 64u; ++i) {
        HalCanFrame frame;
        ProtocolStatusFrame st;
        ProtocolCounterCheck verdict = E2E_P05_CHECK_ERROR;
        HalCanStatus cs = HalCanReceive(CHANNEL, &frame, timeout);
        if (cs == HAL_CAN_NO_DATA) {
            break;
        }
        if (cs != HAL_CAN_OK) {
            fprintf(stderr, PROG ": receive failed: %s\n", StatusTextCan(cs));
            return -1;
        }
        timeout = 0u;
        if (ProtocolDecodeStatus(&s->rx, &frame, &st, &verdict) != PROTOCOL_OK) {
            continue; /* not a valid status frame: counted by nobody, harmless */
        }
        if (!s->haveFwProcessed || (st.samplesProcessed != s->fwProcessed)) {
            s->lastProgressUs = NowUs();
        }
        s->fwProcessed = st.samplesProcessed;
        s->haveFwProcessed = true;
        if (out != NULL) {
            *out = st;
        }
        seen = 1;
        if (out != NULL) {
            break; /* the caller looks at each status frame */
        }
    }
    return seen;
}

/* Sends a command and waits for the firmware's Status frame answering it. */
static int Command(Sender *s, const ProtocolCommand *cmd, const char *what)
{
    uint32_t attempt;
    for (attempt = 0u; attempt < HANDSHAKE_ATTEMPTS; ++attempt) {
        HalCanFrame frame;
        uint64_t start;
        ProtocolStatus ps = ProtocolEncodeCommand(&s->tx, cmd, &frame);
        if (ps != PROTOCOL_OK) {
            fprintf(stderr, PROG ": cannot encode %s: %s\n", what, ProtocolStatusName(ps));
            return -1;
        }
        if (SendFrame(s, &frame) != 0) {
            return -1;
        }
        start = NowUs();
        while (NowUs() - start < (uint64_t)HANDSHAKE_TIMEOUT_MS * 1000u) {
            ProtocolStatusFrame st;
            int r = ReadStatus(s, 100u, &st);
            if (r < 0) {
                return -1;
            }
            if (stopSignal != 0) {
                return -1;
            }
            if ((r == 1) && (st.lastCommand == cmd->code)) {
                if (st.lastCommandResult == (uint8_t)PROTOCOL_CMD_RESULT_ACCEPTED) {
                    s->fwProcessedBase = st.samplesProcessed;
                    return 0;
                }
                if (st.lastCommandResult == (uint8_t)PROTOCOL_CMD_RESULT_REJECTED_COUNTER) {
                    break; /* firmware remembered an older counter: send again */
                }
                fprintf(stderr, PROG ": the firmware refused %s (result %u)\n", what,
                        (unsigned)st.lastCommandResult);
                return -1;
            }
        }
    }
    fprintf(stderr, PROG ": no answer from the firmware to %s (Status frame) within %u ms\n", what,
            (unsigned)HANDSHAKE_TIMEOUT_MS);
    return -1;
}

/* ---- stream -------------------------------------------------------------------------------- */
static uint8_t ScenarioId(const char *name)
{
    char *end = NULL;
    long n;
    if ((name[0] != 'S') || (name[1] < '0') || (name[1] > '9')) {
        return 0u;
    }
    n = strtol(&name[1], &end, 10);
    if ((end == NULL) || (*end != '\0') || (n < 0) || (n > 255)) {
        return 0u;
    }
    return (uint8_t)n;
}

/* Whole-turn offset so that the angle at sample 0 lands in (-π, π]. */
static int64_t TurnOffset(const SimTurns *t0)
{
    return t0->turns + ((t0->frac > 0.5) ? 1 : 0);
}

static double RelativeRad(const SimTurns *t, int64_t offset)
{
    return ((double)(t->turns - offset) + t->frac) * TWO_PI;
}

typedef struct {
    ProtocolGyroBlock block;
    HalCanFrame truth[PROTOCOL_GYRO_FD_MAX_SAMPLES];
    uint32_t truthCount;
} Pending;

static int FlushBlock(Sender *s, Pending *p)
{
    HalCanFrame frame;
    uint32_t i;
    ProtocolStatus ps;
    if (p->block.count > 0u) {
        ps = ProtocolEncodeGyroFd(&s->tx, &p->block, &frame);
        if (ps != PROTOCOL_OK) {
            fprintf(stderr, PROG ": cannot encode GyroFd: %s\n", ProtocolStatusName(ps));
            return -1;
        }
        if (SendFrame(s, &frame) != 0) {
            return -1;
        }
        s->gyroFrames++;
    }
    for (i = 0u; i < p->truthCount; ++i) {
        if (SendFrame(s, &p->truth[i]) != 0) {
            return -1;
        }
        s->truthFrames++;
    }
    (void)memset(p, 0, sizeof(*p));
    return 0;
}

static int SendClassic(Sender *s, uint32_t sequence, const int32_t counts[3], uint8_t flags)
{
    uint8_t axis;
    for (axis = 0u; axis < 3u; ++axis) {
        ProtocolGyroAxis a;
        HalCanFrame frame;
        ProtocolStatus ps;
        a.sequenceLow = (uint8_t)(sequence & 0xFFu);
        a.axis = axis;
        a.flags = (uint8_t)((((flags >> axis) & 1u) != 0u) ? PROTOCOL_GYRO_SAT_X : 0u);
        a.rate = counts[axis];
        ps = ProtocolEncodeGyroClassic(&s->tx, &a, &frame);
        if (ps != PROTOCOL_OK) {
            fprintf(stderr, PROG ": cannot encode GyroClassic: %s\n", ProtocolStatusName(ps));
            return -1;
        }
        if (SendFrame(s, &frame) != 0) {
            return -1;
        }
        s->gyroFrames++;
    }
    return 0;
}

/* --fast flow control: keep at most `window` samples beyond the firmware's progress. */
static int WaitForWindow(Sender *s, const Flags *f)
{
    uint64_t inFlight = 0u;
    if ((f->window == 0u) || !f->handshake) {
        return 0;
    }
    for (;;) {
        int r;
        /* stream position (sent + deliberately dropped, which the firmware fills) against the
         * samples it has processed since the RESET was acknowledged */
        uint64_t position = s->samplesSent + s->samplesDropped;
        uint64_t processed = (uint32_t)(s->fwProcessed - s->fwProcessedBase);
        inFlight = (position > processed) ? (position - processed) : 0u;
        if (inFlight < f->window) {
            return 0;
        }
        r = ReadStatus(s, 50u, NULL);
        if (r < 0) {
            return -1;
        }
        if (stopSignal != 0) {
            return -1;
        }
        if (NowUs() - s->lastProgressUs > (uint64_t)PROGRESS_TIMEOUT_MS * 1000u) {
            fprintf(stderr,
                    PROG ": the firmware made no progress for %u ms (%u samples in flight)\n",
                    (unsigned)PROGRESS_TIMEOUT_MS, (unsigned)inFlight);
            return -1;
        }
    }
}

static int Stream(Sender *s, const Flags *f, const SimConfig *cfg, SimStream *stream,
                  int64_t precOffset, int64_t spinOffset, uint8_t scenarioId)
{
    Pending p;
    uint64_t truthStride = 0u;
    uint64_t startUs = NowUs();
    uint64_t index = 0u;
    TruthState truth;
    GyroSample gs;

    (void)memset(&p, 0, sizeof(p));
    if (f->truthRateHz > 0.0) {
        truthStride = (uint64_t)llround(cfg->rateHz / f->truthRateHz);
        if (truthStride < 1u) {
            truthStride = 1u;
        }
    }
    s->lastProgressUs = startUs;
    for (;;) {
        SimStatus ss = SimStreamNext(stream, &index, &truth, &gs);
        int32_t counts[3];
        uint8_t flags = (uint8_t)(gs.saturated & 0x07u);
        uint32_t a;
        if (ss == SIM_END) {
            break;
        }
        if (ss != SIM_OK) {
            fprintf(stderr, PROG ": the scenario stream failed (status %d)\n", (int)ss);
            return -1;
        }
        if (stopSignal != 0) {
            return -1;
        }
        if (index > 0xFFFFFFFFu) {
            fprintf(stderr, PROG ": more than 2^32 samples\n");
            return -1;
        }
        for (a = 0u; a < 3u; ++a) {
            const double r = (a == 0u) ? gs.rates64.x : ((a == 1u) ? gs.rates64.y : gs.rates64.z);
            if (ProtocolRateCountsFromRadps(r, &counts[a]) != PROTOCOL_OK) {
                flags = (uint8_t)(flags | (1u << a)); /* beyond the frame range: clipped */
            }
        }
        if (flags != 0u) {
            s->saturatedSamples++;
        }
        if ((truthStride > 0u) && ((index % truthStride) == 0u)) {
            ProtocolTruth t;
            ProtocolStatus ps;
            (void)memset(&t, 0, sizeof(t));
            t.scenarioId = scenarioId;
            t.sampleIndex = (uint32_t)index;
            if ((ProtocolAngle64FromRad(RelativeRad(&truth.precession, precOffset),
                                        &t.precession) != PROTOCOL_OK) ||
                (ProtocolAngle32FromRad(truth.nutationRad, &t.nutation) != PROTOCOL_OK) ||
                (ProtocolAngle64FromRad(RelativeRad(&truth.spin, spinOffset), &t.spin) !=
                 PROTOCOL_OK)) {
                fprintf(stderr, PROG ": truth angle out of the frame range at sample %llu\n",
                        (unsigned long long)index);
                return -1;
            }
            ps = ProtocolEncodeTruth(&s->tx, &t, &p.truth[p.truthCount]);
            if (ps != PROTOCOL_OK) {
                fprintf(stderr, PROG ": cannot encode Truth: %s\n", ProtocolStatusName(ps));
                return -1;
            }
            p.truthCount++;
        }
        if ((f->dropEvery > 0u) && (((index + 1u) % f->dropEvery) == 0u)) {
            s->samplesDropped++;
            if (FlushBlock(s, &p) != 0) { /* samples of a block must be consecutive */
                return -1;
            }
            continue;
        }
        if (f->layout == LAYOUT_CLASSIC) {
            if ((SendClassic(s, (uint32_t)index, counts, flags) != 0) || (FlushBlock(s, &p) != 0)) {
                return -1;
            }
        } else {
            uint32_t k = p.block.count;
            if (k == 0u) {
                p.block.firstSequence = (uint32_t)index;
            }
            p.block.rate[k][0] = counts[0];
            p.block.rate[k][1] = counts[1];
            p.block.rate[k][2] = counts[2];
            p.block.flags[k] = flags;
            p.block.count = (uint8_t)(k + 1u);
        }
        s->samplesSent++;
        if ((p.block.count >= PROTOCOL_GYRO_FD_MAX_SAMPLES) ||
            (p.truthCount >= PROTOCOL_GYRO_FD_MAX_SAMPLES)) {
            if (f->realtime) {
                /* the block's last sample is due at (index + 1) / fs after the start */
                uint64_t dueUs =
                    startUs + (uint64_t)llround((double)(index + 1u) * 1e6 / cfg->rateHz);
                uint64_t now = NowUs();
                if ((dueUs > now) && (HalClockDelayUs((uint32_t)(dueUs - now)) != HAL_CLOCK_OK)) {
                    fprintf(stderr, PROG ": clock delay failed\n");
                    return -1;
                }
            }
            if (FlushBlock(s, &p) != 0) {
                return -1;
            }
            if (f->fast && (WaitForWindow(s, f) != 0)) {
                return -1;
            }
        } else if (f->realtime && (f->layout == LAYOUT_CLASSIC)) {
            uint64_t dueUs = startUs + (uint64_t)llround((double)(index + 1u) * 1e6 / cfg->rateHz);
            uint64_t now = NowUs();
            if ((dueUs > now) && (HalClockDelayUs((uint32_t)(dueUs - now)) != HAL_CLOCK_OK)) {
                fprintf(stderr, PROG ": clock delay failed\n");
                return -1;
            }
        } else if (f->fast && (f->layout == LAYOUT_CLASSIC) && ((index & 63u) == 0u) &&
                   (WaitForWindow(s, f) != 0)) {
            return -1;
        }
    }
    return FlushBlock(s, &p);
}

static int SendEndOfRun(Sender *s, uint8_t reason)
{
    ProtocolEndOfRun eor;
    HalCanFrame frame;
    eor.reason = reason;
    eor.samplesSent = (uint32_t)(s->samplesSent + s->samplesDropped);
    if (ProtocolEncodeEndOfRun(&s->tx, &eor, &frame) != PROTOCOL_OK) {
        fprintf(stderr, PROG ": cannot encode EndOfRun\n");
        return -1;
    }
    return SendFrame(s, &frame);
}

static int InstallSignals(void)
{
    struct sigaction sa;
    (void)memset(&sa, 0, sizeof(sa));
    sa.sa_handler = OnSignal;
    if (sigemptyset(&sa.sa_mask) != 0) {
        return -1;
    }
    if ((sigaction(SIGINT, &sa, NULL) != 0) || (sigaction(SIGTERM, &sa, NULL) != 0)) {
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    static char *simArgv[MAX_ARGS + 1];
    static Sender sender;
    static SimStream stream;
    Flags flags;
    SimConfig cfg;
    char err[256];
    int simArgc = 0;
    int r;
    HalCanSettings can = halCanSettingsDefault;
    HalCanFilter filter;
    uint8_t filterCount = 0u;
    HalCanStatus cs;
    TruthState t0;
    int64_t precOffset;
    int64_t spinOffset;
    int exitCode = 0;
    uint64_t startUs;

    (void)memset(&flags, 0, sizeof(flags));
    flags.truthRateHz = 100.0;
    flags.handshake = true;
    flags.window = 8192u;
    flags.outputRateHz = 100u;
    r = ParseOwnFlags(argc, argv, &flags, &simArgc, simArgv);
    if (r == 1) {
        PrintHelp();
        return 0;
    }
    if (r != 0) {
        return 2;
    }
    SimConfigDefault(&cfg);
    switch (SimParseArgs(simArgc, simArgv, &cfg, NULL, NULL, err, sizeof(err))) {
    case SIM_ARGS_OK: break;
    case SIM_ARGS_HELP: PrintHelp(); return 0;
    default: fprintf(stderr, PROG ": %s\n", err); return 2;
    }
    if ((cfg.correction == CONEATT_CORRECTION_ROBUST) &&
        !ArgGiven(simArgc, simArgv, "--prefilter")) {
        /* coneatt-sim's default for robust (the prefilter in front) has no switch in the firmware */
        cfg.prefilter = 0u;
    }
    if (cfg.prefilter != 0u) {
        /* the pre-processing runs in the library on the receiving side; the frames carry raw rates */
        fprintf(stderr,
                PROG ": --prefilter on: the firmware has no switch for it (coneatt-sim only)\n");
        return 2;
    }
    if ((cfg.rateHz != floor(cfg.rateHz)) || (cfg.rateHz < 1.0) ||
        (cfg.rateHz > (double)PROTOCOL_SAMPLE_RATE_MAX_HZ)) {
        fprintf(stderr, PROG ": the firmware takes whole sample rates 1..%u Hz (got %g)\n",
                (unsigned)PROTOCOL_SAMPLE_RATE_MAX_HZ, cfg.rateHz);
        return 2;
    }
    if ((flags.outputRateHz != 0u) && (2.0 * (double)flags.outputRateHz > cfg.rateHz)) {
        fprintf(stderr, PROG ": --output-rate must be 0 or at most fs/2\n");
        return 2;
    }
    if (HalCanLinuxSetInterface(CHANNEL, flags.iface) != HAL_CAN_OK) {
        fprintf(stderr, PROG ": --can: interface name '%s' empty or too long\n", flags.iface);
        return 2;
    }
    if (SimStreamInit(&stream, &cfg) != SIM_OK) {
        fprintf(stderr, PROG ": the scenario settings were refused by the truth/gyro model\n");
        return 2;
    }
    if (TruthAtSample(&stream.truth, 0u, cfg.rateHz, &t0) != TRUTH_OK) {
        fprintf(stderr, PROG ": cannot evaluate the truth at sample 0\n");
        return 2;
    }
    precOffset = TurnOffset(&t0.precession);
    spinOffset = TurnOffset(&t0.spin);

    if (HalClockInit() != HAL_CLOCK_OK) {
        fprintf(stderr, PROG ": cannot start the clock\n");
        return 1;
    }
    can.receiveErrorFrames = false;
    cs = HalCanOpen(CHANNEL, &can);
    if (cs != HAL_CAN_OK) {
        fprintf(stderr, PROG ": cannot open CAN interface %s: %s\n", flags.iface,
                StatusTextCan(cs));
        return 2;
    }
    if (ProtocolExactIdFilters(PROTOCOL_KIND_BIT(PROTOCOL_FRAME_STATUS), &filter, 1u,
                               &filterCount) != PROTOCOL_OK) {
        fprintf(stderr, PROG ": internal error: CAN filter table\n");
        return 1;
    }
    cs = HalCanSetFilters(CHANNEL, &filter, filterCount);
    if (cs != HAL_CAN_OK) {
        fprintf(stderr, PROG ": cannot set the CAN filter: %s\n", StatusTextCan(cs));
        return 1;
    }
    if ((ProtocolTxInit(&sender.tx) != PROTOCOL_OK) ||
        (ProtocolRxInit(&sender.rx) != PROTOCOL_OK) || (InstallSignals() != 0)) {
        fprintf(stderr, PROG ": initialisation failed\n");
        return 1;
    }

    if (flags.handshake) {
        ProtocolCommand cmd;
        (void)memset(&cmd, 0, sizeof(cmd));
        cmd.code = PROTOCOL_CMD_CONFIGURE;
        cmd.sampleRateHz = (uint32_t)cfg.rateHz;
        cmd.referenceNutation = 0;
        cmd.outputRateHz = (uint16_t)flags.outputRateHz;
        cmd.correctionMode = (uint8_t)cfg.correction; /* the protocol's codes are the library's */
        if (Command(&sender, &cmd, "CONFIGURE") != 0) {
            return 1;
        }
        (void)memset(&cmd, 0, sizeof(cmd));
        cmd.code = PROTOCOL_CMD_RESET;
        if ((ProtocolAngle32FromRad(RelativeRad(&t0.precession, precOffset),
                                    &cmd.initialPrecession) != PROTOCOL_OK) ||
            (ProtocolAngle32FromRad(t0.nutationRad, &cmd.initialNutation) != PROTOCOL_OK) ||
            (ProtocolAngle32FromRad(RelativeRad(&t0.spin, spinOffset), &cmd.initialSpin) !=
             PROTOCOL_OK)) {
            fprintf(stderr, PROG ": initial attitude out of range\n");
            return 2;
        }
        if (Command(&sender, &cmd, "RESET") != 0) {
            return 1;
        }
    }
    printf(PROG ": %s on %s, fs %.0f Hz, %llu samples, %s, %s layout\n", cfg.scenario, flags.iface,
           cfg.rateHz, (unsigned long long)stream.count, flags.fast ? "fast" : "realtime",
           flags.layout == LAYOUT_FD ? "fd" : "classic");
    if (fflush(stdout) != 0) {
        return 1;
    }
    startUs = NowUs();
    if (Stream(&sender, &flags, &cfg, &stream, precOffset, spinOffset, ScenarioId(cfg.scenario)) !=
        0) {
        exitCode = 1;
    }
    if (SendEndOfRun(&sender, (uint8_t)((exitCode == 0) ? 0u : 1u)) != 0) {
        exitCode = 1;
    }
    printf(PROG ": %s: samples sent=%llu dropped=%llu saturated=%llu gyroFrames=%llu "
                "truthFrames=%llu frames=%llu sendRetries=%llu elapsed=%.3f s\n",
           (stopSignal != 0) ? "stopped by signal" : ((exitCode == 0) ? "done" : "aborted"),
           (unsigned long long)sender.samplesSent, (unsigned long long)sender.samplesDropped,
           (unsigned long long)sender.saturatedSamples, (unsigned long long)sender.gyroFrames,
           (unsigned long long)sender.truthFrames, (unsigned long long)sender.framesSent,
           (unsigned long long)sender.sendRetries, (double)(NowUs() - startUs) * 1e-6);
    if (HalCanClose(CHANNEL) != HAL_CAN_OK) {
        exitCode = 1;
    }
    if (fflush(stdout) != 0) {
        exitCode = 1;
    }
    return exitCode;
}
