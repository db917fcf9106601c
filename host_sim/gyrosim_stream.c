/*
 * gyrosim_stream.c — coneatt-gyrosim's sending half (see gyrosim.h and gyrosim_main.c): frames
 * sent with back-pressure (a full transmit queue waited out and retried, never dropped), the
 * firmware's Status answers, the sample stream as GyroFd/GyroClassic + Truth frames bounded by
 * the firmware's progress (--window), EndOfRun.
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gyrosim.h"
#include "hal_can.h"
#include "hal_clock.h"
#include "hal_linux.h"
#include "protocol.h"
#include "scenario.h"
#include "status_text.h"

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

uint64_t NowUs(void)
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
int Command(Sender *s, const ProtocolCommand *cmd, const char *what)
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
uint8_t ScenarioId(const char *name)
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
int64_t TurnOffset(const SimTurns *t0)
{
    return t0->turns + ((t0->frac > 0.5) ? 1 : 0);
}

double RelativeRad(const SimTurns *t, int64_t offset)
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

int Stream(Sender *s, const Flags *f, const SimConfig *cfg, SimStream *stream, int64_t precOffset,
           int64_t spinOffset, uint8_t scenarioId)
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

int SendEndOfRun(Sender *s, uint8_t reason)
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
