/*
 * fuzz_seed_writer.c — the writers of the seed corpus (fuzz_seed_writer.h): seed buffer, numbers,
 * text and frames, and the static cone's GyroFd/GyroClassic frames, commands, EndOfRun and
 * telemetry built by the protocol's own encoders.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fuzz_seed_writer.h"
#include "static_cone.h"

void SeedBegin(Seed *s)
{
    s->len = 0u;
}

void SeedEmit(Seed *s)
{
    if (s->sink != NULL) {
        s->sink(s->ctx, s->harness, s->count, s->buf, s->len);
    }
    s->count++;
}

void SeedPutU8(Seed *s, uint8_t v)
{
    FUZZ_CHECK(s->len < SEED_CAP);
    s->buf[s->len++] = v;
}

void SeedPutU16(Seed *s, uint16_t v)
{
    SeedPutU8(s, (uint8_t)(v & 0xFFu));
    SeedPutU8(s, (uint8_t)(v >> 8));
}

void SeedPutU32(Seed *s, uint32_t v)
{
    SeedPutU16(s, (uint16_t)(v & 0xFFFFu));
    SeedPutU16(s, (uint16_t)(v >> 16));
}

void SeedPutF32(Seed *s, float f)
{
    uint32_t bits;
    (void)memcpy(&bits, &f, sizeof(bits));
    SeedPutU32(s, bits);
}

void SeedPutF64(Seed *s, double d)
{
    uint64_t bits;
    (void)memcpy(&bits, &d, sizeof(bits));
    SeedPutU32(s, (uint32_t)(bits & 0xFFFFFFFFu));
    SeedPutU32(s, (uint32_t)(bits >> 32));
}

void SeedPutText(Seed *s, const char *text)
{
    while (*text != '\0') {
        SeedPutU8(s, (uint8_t)*text);
        text++;
    }
}

void SeedPutFrame(Seed *s, const HalCanFrame *frame, uint8_t ctl)
{
    FUZZ_CHECK(FuzzWriteFrame(s->buf, SEED_CAP, &s->len, frame, ctl));
}

/* ---- the static cone of eq. (2) -------------------------------------------------------------- */
void SeedConeRates(double t, double w[3])
{
    StaticConeRates(STATIC_CONE_PAPER_CONING_DPS, STATIC_CONE_PAPER_SPIN_DPS,
                    STATIC_CONE_PAPER_ALPHA_DEG, t, w);
}

int32_t SeedCounts(double radps)
{
    int32_t c = 0;
    (void)ProtocolRateCountsFromRadps(radps, &c);
    return c;
}

/* GyroFd block of `count` samples from sequence `first` at 1 kHz. */
void SeedConeBlock(uint32_t first, uint8_t count, ProtocolGyroBlock *b)
{
    uint32_t i;
    (void)memset(b, 0, sizeof(*b));
    b->firstSequence = first;
    b->count = count;
    for (i = 0u; i < count; ++i) {
        double w[3];
        SeedConeRates((double)(first + i) / 1000.0, w);
        b->rate[i][0] = SeedCounts(w[0]);
        b->rate[i][1] = SeedCounts(w[1]);
        b->rate[i][2] = SeedCounts(w[2]);
    }
}

void SeedGyroFdFrames(Seed *s, ProtocolTxState *tx, uint32_t firstSeq, uint32_t frames, uint8_t ctl)
{
    uint32_t f;
    for (f = 0u; f < frames; ++f) {
        ProtocolGyroBlock b;
        HalCanFrame frame;
        SeedConeBlock(firstSeq + 5u * f, 5u, &b);
        FUZZ_CHECK(ProtocolEncodeGyroFd(tx, &b, &frame) == PROTOCOL_OK);
        SeedPutFrame(s, &frame, ctl);
    }
}

void SeedGyroClassicFrames(Seed *s, ProtocolTxState *tx, uint32_t firstSeq, uint32_t samples,
                           uint8_t ctl)
{
    uint32_t i;
    uint8_t a;
    for (i = 0u; i < samples; ++i) {
        double w[3];
        SeedConeRates((double)(firstSeq + i) / 1000.0, w);
        for (a = 0u; a < 3u; ++a) {
            ProtocolGyroAxis axis;
            HalCanFrame frame;
            axis.sequenceLow = (uint8_t)((firstSeq + i) & 0xFFu);
            axis.axis = a;
            axis.flags = 0u;
            axis.rate = SeedCounts(w[a]);
            FUZZ_CHECK(ProtocolEncodeGyroClassic(tx, &axis, &frame) == PROTOCOL_OK);
            SeedPutFrame(s, &frame, ctl);
        }
    }
}

void SeedCommandFrame(Seed *s, ProtocolTxState *tx, const ProtocolCommand *cmd, uint8_t ctl)
{
    HalCanFrame frame;
    FUZZ_CHECK(ProtocolEncodeCommand(tx, cmd, &frame) == PROTOCOL_OK);
    SeedPutFrame(s, &frame, ctl);
}

ProtocolCommand SeedCommand(uint8_t code)
{
    ProtocolCommand c;
    (void)memset(&c, 0, sizeof(c));
    c.code = code;
    switch (code) {
    case PROTOCOL_CMD_RESET:
        c.initialPrecession = 0;
        c.initialNutation = 8726646; /* 5 deg in 1e-8 rad */
        c.initialSpin = 0;
        break;
    case PROTOCOL_CMD_SET_CORRECTION: c.correctionMode = 1u; break;
    case PROTOCOL_CMD_SET_OUTPUT_RATE: c.outputRateHz = 50u; break;
    case PROTOCOL_CMD_CONFIGURE:
        c.sampleRateHz = 1000u;
        c.referenceNutation = 8726646;
        c.outputRateHz = 100u;
        c.correctionMode = 1u;
        break;
    default: break;
    }
    return c;
}

void SeedEndOfRunFrame(Seed *s, ProtocolTxState *tx, uint32_t samplesSent, uint8_t ctl)
{
    ProtocolEndOfRun eor;
    HalCanFrame frame;
    eor.reason = 0u;
    eor.samplesSent = samplesSent;
    FUZZ_CHECK(ProtocolEncodeEndOfRun(tx, &eor, &frame) == PROTOCOL_OK);
    SeedPutFrame(s, &frame, ctl);
}

void SeedTelemetryFrames(Seed *s, ProtocolTxState *tx, uint32_t index, uint8_t ctl)
{
    ProtocolAttitude att;
    ProtocolStatusFrame st;
    ProtocolTruth tr;
    HalCanFrame frame;
    const double t = (double)index / 1000.0;
    (void)memset(&att, 0, sizeof(att));
    att.correctionMode = 1u;
    att.sampleIndex = index;
    FUZZ_CHECK(ProtocolAngle64FromRad(180.0 * DEG_D * t, &att.precession) == PROTOCOL_OK);
    FUZZ_CHECK(ProtocolAngle32FromRad(5.0 * DEG_D, &att.nutation) == PROTOCOL_OK);
    FUZZ_CHECK(ProtocolAngle64FromRad(1440.0 * DEG_D * t, &att.spin) == PROTOCOL_OK);
    att.flags = PROTOCOL_ATT_VALID;
    att.health = 0u;
    FUZZ_CHECK(ProtocolEncodeAttitude(tx, &att, &frame) == PROTOCOL_OK);
    SeedPutFrame(s, &frame, ctl);
    (void)memset(&tr, 0, sizeof(tr));
    tr.scenarioId = 9u;
    tr.sampleIndex = index;
    tr.precession = att.precession;
    tr.nutation = att.nutation;
    tr.spin = att.spin;
    FUZZ_CHECK(ProtocolEncodeTruth(tx, &tr, &frame) == PROTOCOL_OK);
    SeedPutFrame(s, &frame, ctl);
    (void)memset(&st, 0, sizeof(st));
    st.health = 1u;
    st.uptimeMs = index;
    st.samplesProcessed = index;
    st.lostSamples = 3u;
    st.lastCommand = 5u;
    st.lastCommandResult = 1u;
    st.busState = 0u;
    st.correctionMode = 1u;
    st.txErrorCounter = 8u;
    FUZZ_CHECK(ProtocolEncodeStatus(tx, &st, &frame) == PROTOCOL_OK);
    SeedPutFrame(s, &frame, ctl);
}
