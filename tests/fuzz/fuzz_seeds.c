/*
 * fuzz_seeds.c — the seed corpus of every harness, built from real frames: the firmware's own
 * encoders (firmware/protocol.c) fed with the paper's static cone (eq. 2: 1440 deg/s spin,
 * 180 deg/s coning, alpha = 5 deg, 1 kHz) and with the commands a ground station sends; plus
 * settings and rate streams for the library, command lines for the two text parsers. Each seed is
 * written by build/fuzz/seedgen into build/fuzz/seeds/<harness>/ and replayed by
 * test_fuzz_regressions.
 *
 * Most frame seeds come twice: as sent (ctl without FUZZ_CTL_FIX_CRC: the CRC bytes are the
 * encoder's) and with FUZZ_CTL_FIX_CRC, so that mutations of the payload keep a valid CRC and
 * reach the field checks.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fuzz_common.h"
#include "fuzz_harnesses.h"
#include "static_cone.h"

const FuzzHarness fuzzHarnesses[FUZZ_HARNESS_COUNT] = {
    { "gyro_fd", FuzzOne_gyro_fd },
    { "gyro_classic", FuzzOne_gyro_classic },
    { "command", FuzzOne_command },
    { "telemetry", FuzzOne_telemetry },
    { "e2e", FuzzOne_e2e },
    { "gyro_bus", FuzzOne_gyro_bus },
    { "fw_app", FuzzOne_fw_app },
    { "coneatt", FuzzOne_coneatt },
    { "frametool", FuzzOne_frametool },
    { "sim_args", FuzzOne_sim_args },
};

#define SEED_CAP 65536u
#define PI_D     3.14159265358979323846
#define DEG_D    (PI_D / 180.0)

typedef struct {
    uint8_t buf[SEED_CAP];
    size_t len;
    const char *harness;
    uint32_t count;
    FuzzSeedSink sink;
    void *ctx;
} Seed;

static void Begin(Seed *s)
{
    s->len = 0u;
}

static void Emit(Seed *s)
{
    if (s->sink != NULL) {
        s->sink(s->ctx, s->harness, s->count, s->buf, s->len);
    }
    s->count++;
}

static void PutU8(Seed *s, uint8_t v)
{
    FUZZ_CHECK(s->len < SEED_CAP);
    s->buf[s->len++] = v;
}

static void PutU16(Seed *s, uint16_t v)
{
    PutU8(s, (uint8_t)(v & 0xFFu));
    PutU8(s, (uint8_t)(v >> 8));
}

static void PutU32(Seed *s, uint32_t v)
{
    PutU16(s, (uint16_t)(v & 0xFFFFu));
    PutU16(s, (uint16_t)(v >> 16));
}

static void PutF32(Seed *s, float f)
{
    uint32_t bits;
    (void)memcpy(&bits, &f, sizeof(bits));
    PutU32(s, bits);
}

static void PutF64(Seed *s, double d)
{
    uint64_t bits;
    (void)memcpy(&bits, &d, sizeof(bits));
    PutU32(s, (uint32_t)(bits & 0xFFFFFFFFu));
    PutU32(s, (uint32_t)(bits >> 32));
}

static void PutText(Seed *s, const char *text)
{
    while (*text != '\0') {
        PutU8(s, (uint8_t)*text);
        text++;
    }
}

static void PutFrame(Seed *s, const HalCanFrame *frame, uint8_t ctl)
{
    FUZZ_CHECK(FuzzWriteFrame(s->buf, SEED_CAP, &s->len, frame, ctl));
}

/* ---- the static cone of eq. (2) -------------------------------------------------------------- */
static void ConeRates(double t, double w[3])
{
    StaticConeRates(STATIC_CONE_PAPER_CONING_DPS, STATIC_CONE_PAPER_SPIN_DPS,
                    STATIC_CONE_PAPER_ALPHA_DEG, t, w);
}

static int32_t Counts(double radps)
{
    int32_t c = 0;
    (void)ProtocolRateCountsFromRadps(radps, &c);
    return c;
}

/* GyroFd block of `count` samples from sequence `first` at 1 kHz. */
static void ConeBlock(uint32_t first, uint8_t count, ProtocolGyroBlock *b)
{
    uint32_t i;
    (void)memset(b, 0, sizeof(*b));
    b->firstSequence = first;
    b->count = count;
    for (i = 0u; i < count; ++i) {
        double w[3];
        ConeRates((double)(first + i) / 1000.0, w);
        b->rate[i][0] = Counts(w[0]);
        b->rate[i][1] = Counts(w[1]);
        b->rate[i][2] = Counts(w[2]);
    }
}

static void GyroFdFrames(Seed *s, ProtocolTxState *tx, uint32_t firstSeq, uint32_t frames,
                         uint8_t ctl)
{
    uint32_t f;
    for (f = 0u; f < frames; ++f) {
        ProtocolGyroBlock b;
        HalCanFrame frame;
        ConeBlock(firstSeq + 5u * f, 5u, &b);
        FUZZ_CHECK(ProtocolEncodeGyroFd(tx, &b, &frame) == PROTOCOL_OK);
        PutFrame(s, &frame, ctl);
    }
}

static void GyroClassicFrames(Seed *s, ProtocolTxState *tx, uint32_t firstSeq, uint32_t samples,
                              uint8_t ctl)
{
    uint32_t i;
    uint8_t a;
    for (i = 0u; i < samples; ++i) {
        double w[3];
        ConeRates((double)(firstSeq + i) / 1000.0, w);
        for (a = 0u; a < 3u; ++a) {
            ProtocolGyroAxis axis;
            HalCanFrame frame;
            axis.sequenceLow = (uint8_t)((firstSeq + i) & 0xFFu);
            axis.axis = a;
            axis.flags = 0u;
            axis.rate = Counts(w[a]);
            FUZZ_CHECK(ProtocolEncodeGyroClassic(tx, &axis, &frame) == PROTOCOL_OK);
            PutFrame(s, &frame, ctl);
        }
    }
}

static void CommandFrame(Seed *s, ProtocolTxState *tx, const ProtocolCommand *cmd, uint8_t ctl)
{
    HalCanFrame frame;
    FUZZ_CHECK(ProtocolEncodeCommand(tx, cmd, &frame) == PROTOCOL_OK);
    PutFrame(s, &frame, ctl);
}

static ProtocolCommand Command(uint8_t code)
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

static void EndOfRunFrame(Seed *s, ProtocolTxState *tx, uint32_t samplesSent, uint8_t ctl)
{
    ProtocolEndOfRun eor;
    HalCanFrame frame;
    eor.reason = 0u;
    eor.samplesSent = samplesSent;
    FUZZ_CHECK(ProtocolEncodeEndOfRun(tx, &eor, &frame) == PROTOCOL_OK);
    PutFrame(s, &frame, ctl);
}

static void TelemetryFrames(Seed *s, ProtocolTxState *tx, uint32_t index, uint8_t ctl)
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
    PutFrame(s, &frame, ctl);
    (void)memset(&tr, 0, sizeof(tr));
    tr.scenarioId = 9u;
    tr.sampleIndex = index;
    tr.precession = att.precession;
    tr.nutation = att.nutation;
    tr.spin = att.spin;
    FUZZ_CHECK(ProtocolEncodeTruth(tx, &tr, &frame) == PROTOCOL_OK);
    PutFrame(s, &frame, ctl);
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
    PutFrame(s, &frame, ctl);
}

/* ---- per harness ------------------------------------------------------------------------------ */
static void SeedsGyroFd(Seed *s)
{
    ProtocolTxState tx;
    ProtocolGyroBlock b;
    HalCanFrame frame;
    uint8_t ctl;
    for (ctl = 0u; ctl <= FUZZ_CTL_FIX_CRC; ++ctl) {
        FUZZ_CHECK(ProtocolTxInit(&tx) == PROTOCOL_OK);
        Begin(s);
        GyroFdFrames(s, &tx, 0u, 20u, ctl);
        Emit(s);
    }
    /* short blocks, flags, a sequence about to wrap, counter jumps */
    FUZZ_CHECK(ProtocolTxInit(&tx) == PROTOCOL_OK);
    Begin(s);
    ConeBlock(0xFFFFFFFEu, 3u, &b);
    b.flags[0] = PROTOCOL_GYRO_SAT_X;
    b.flags[1] = PROTOCOL_GYRO_FAULT;
    b.flags[2] = (uint8_t)(PROTOCOL_GYRO_SAT_Y | PROTOCOL_GYRO_SAT_Z);
    FUZZ_CHECK(ProtocolEncodeGyroFd(&tx, &b, &frame) == PROTOCOL_OK);
    PutFrame(s, &frame, 0u);
    ConeBlock(1u, 1u, &b);
    b.rate[0][0] = (int32_t)PROTOCOL_RATE_MAX;
    b.rate[0][1] = (int32_t)PROTOCOL_RATE_MIN;
    tx.counters[PROTOCOL_FRAME_GYRO_FD].counter = 20u;
    FUZZ_CHECK(ProtocolEncodeGyroFd(&tx, &b, &frame) == PROTOCOL_OK);
    PutFrame(s, &frame, FUZZ_CTL_FIX_CRC);
    PutFrame(s, &frame, FUZZ_CTL_FIX_CRC); /* repeated */
    frame.data[5] ^= 0x10u;                /* corrupted */
    PutFrame(s, &frame, 0u);
    frame.length = 48u; /* wrong length */
    PutFrame(s, &frame, 0u);
    Emit(s);
}

static void SeedsGyroClassic(Seed *s)
{
    ProtocolTxState tx;
    uint8_t ctl;
    for (ctl = 0u; ctl <= FUZZ_CTL_FIX_CRC; ++ctl) {
        FUZZ_CHECK(ProtocolTxInit(&tx) == PROTOCOL_OK);
        Begin(s);
        GyroClassicFrames(s, &tx, 250u, 12u, ctl); /* the 8-bit sequence wraps */
        Emit(s);
    }
}

static void SeedsCommand(Seed *s)
{
    ProtocolTxState tx;
    uint8_t ctl;
    uint8_t code;
    for (ctl = 0u; ctl <= FUZZ_CTL_FIX_CRC; ++ctl) {
        FUZZ_CHECK(ProtocolTxInit(&tx) == PROTOCOL_OK);
        Begin(s);
        for (code = 1u; code <= (uint8_t)PROTOCOL_CMD_CONFIGURE; ++code) {
            const ProtocolCommand c = Command(code);
            CommandFrame(s, &tx, &c, ctl);
        }
        EndOfRunFrame(s, &tx, 1000u, ctl);
        Emit(s);
    }
}

static void SeedsTelemetry(Seed *s)
{
    ProtocolTxState tx;
    uint8_t ctl;
    uint32_t i;
    for (ctl = 0u; ctl <= FUZZ_CTL_FIX_CRC; ++ctl) {
        FUZZ_CHECK(ProtocolTxInit(&tx) == PROTOCOL_OK);
        Begin(s);
        for (i = 0u; i < 4u; ++i) {
            TelemetryFrames(s, &tx, 10u * i, ctl);
        }
        EndOfRunFrame(s, &tx, 40u, ctl);
        Emit(s);
    }
}

static void SeedsE2e(Seed *s)
{
    ProtocolTxState tx;
    HalCanFrame frame;
    ProtocolGyroBlock b;
    uint32_t i;
    uint32_t k;
    /* GyroFd's configuration: protect + check four frames, then a raw real frame, a repeat */
    Begin(s);
    PutU16(s, 0xC100u);
    PutU16(s, 64u);
    PutU8(s, 15u);
    PutU16(s, 0xFFFFu);
    for (k = 0u; k < 4u; ++k) {
        PutU8(s, 1u);
        PutU16(s, 64u);
        for (i = 0u; i < 64u; ++i) {
            PutU8(s, (uint8_t)(i * 7u + k));
        }
    }
    FUZZ_CHECK(ProtocolTxInit(&tx) == PROTOCOL_OK);
    ConeBlock(0u, 5u, &b);
    FUZZ_CHECK(ProtocolEncodeGyroFd(&tx, &b, &frame) == PROTOCOL_OK);
    for (k = 0u; k < 2u; ++k) {
        PutU8(s, 0u);
        PutU16(s, 64u);
        for (i = 0u; i < 64u; ++i) {
            PutU8(s, frame.data[i]);
        }
    }
    Emit(s);
    /* EndOfRun's (classic, 8 bytes), with a length mismatch and a short frame */
    Begin(s);
    PutU16(s, 0xC3F0u);
    PutU16(s, 8u);
    PutU8(s, 3u);
    PutU16(s, 0x1D0Fu);
    for (k = 0u; k < 6u; ++k) {
        PutU8(s, (uint8_t)((k == 3u) ? 0u : 1u));
        PutU16(s, (uint16_t)((k == 4u) ? 7u : 8u));
        for (i = 0u; i < 8u; ++i) {
            PutU8(s, (uint8_t)(i + k));
        }
    }
    Emit(s);
}

static void SeedsGyroBus(Seed *s)
{
    ProtocolTxState tx;
    uint8_t ctl;
    for (ctl = 0u; ctl <= FUZZ_CTL_FIX_CRC; ++ctl) {
        FUZZ_CHECK(ProtocolTxInit(&tx) == PROTOCOL_OK);
        Begin(s);
        GyroFdFrames(s, &tx, 0u, 8u, ctl);
        GyroClassicFrames(s, &tx, 40u, 4u, ctl);
        GyroFdFrames(s, &tx, 44u, 4u, ctl);
        Emit(s);
    }
}

/* A ground-station session: CONFIGURE, RESET, gyro frames, a mode change, EndOfRun. */
static void AppSession(Seed *s, uint8_t h0, uint8_t h1, bool classic, bool gap)
{
    ProtocolTxState cmdTx;
    ProtocolTxState gyroTx;
    ProtocolCommand c;
    const uint8_t gyro = (uint8_t)(FUZZ_CTL_ALT | FUZZ_CTL_FIX_CRC);
    Begin(s);
    PutU8(s, h0);
    PutU8(s, h1);
    PutU16(s, 0u);
    FUZZ_CHECK(ProtocolTxInit(&cmdTx) == PROTOCOL_OK);
    FUZZ_CHECK(ProtocolTxInit(&gyroTx) == PROTOCOL_OK);
    c = Command(PROTOCOL_CMD_CONFIGURE);
    CommandFrame(s, &cmdTx, &c, FUZZ_CTL_FIX_CRC);
    c = Command(PROTOCOL_CMD_RESET);
    CommandFrame(s, &cmdTx, &c, FUZZ_CTL_FIX_CRC);
    if (classic) {
        GyroClassicFrames(s, &gyroTx, 0u, 40u, gyro);
    } else {
        GyroFdFrames(s, &gyroTx, 0u, 40u, gyro);
    }
    c = Command(PROTOCOL_CMD_SET_CORRECTION);
    c.correctionMode = 0u;
    CommandFrame(s, &cmdTx, &c, FUZZ_CTL_FIX_CRC);
    c = Command(PROTOCOL_CMD_REQUEST_STATUS);
    CommandFrame(s, &cmdTx, &c, FUZZ_CTL_FIX_CRC);
    if (classic) {
        GyroClassicFrames(s, &gyroTx, gap ? 50u : 40u, 40u, gyro);
    } else {
        GyroFdFrames(s, &gyroTx, gap ? 230u : 200u, 40u, gyro);
    }
    c = Command(PROTOCOL_CMD_SET_OUTPUT_RATE);
    CommandFrame(s, &cmdTx, &c, FUZZ_CTL_FIX_CRC);
    EndOfRunFrame(s, &cmdTx, classic ? 90u : 440u, FUZZ_CTL_FIX_CRC);
    Emit(s);
}

static void SeedsFwApp(Seed *s)
{
    AppSession(s, 0x03u, 0x00u, false, false); /* paper, 100 Hz output, 1 kHz */
    AppSession(s, 0x08u, 0x04u, true, false);  /* none, every update, status 100 ms */
    AppSession(s, 0x81u, 0x00u, false, true);  /* gap fill 256, a 30-sample gap */
}

static void SeedsConeatt(Seed *s)
{
    uint32_t i;
    uint8_t twin;
    for (twin = 0u; twin < 2u; ++twin) {
        /* default settings, a static cone in int16 steps, then bad samples */
        Begin(s);
        PutU8(s, twin);
        PutU8(s, 0u);
        for (i = 0u; i < 400u; ++i) {
            double w[3];
            ConeRates((double)i / 1000.0, w);
            PutU8(s, 1u);
            PutU16(s, (uint16_t)(int16_t)lround(w[0] / 0.05));
            PutU16(s, (uint16_t)(int16_t)lround(w[1] / 0.05));
            PutU16(s, (uint16_t)(int16_t)lround(w[2] / 0.05));
        }
        PutU8(s, 2u);
        Emit(s);
        /* every settings field given, raw IEEE samples incl. NaN, Inf and huge, pure functions */
        Begin(s);
        PutU8(s, twin);
        PutU8(s, 0x7Fu);
        if (twin == 0u) {
            PutF32(s, 1000.0f);
            PutF32(s, 0.1f);
            PutF32(s, 0.0873f);
            PutF32(s, -0.2f);
            PutU8(s, 1u);
            PutF32(s, 0.0873f);
            PutF32(s, 0.001f);
            PutF32(s, 0.001f);
            PutF32(s, 2000.0f);
        } else {
            PutF64(s, 1000.0);
            PutF64(s, 0.1);
            PutF64(s, 0.0873);
            PutF64(s, -0.2);
            PutU8(s, 1u);
            PutF64(s, 0.0873);
            PutF64(s, 0.001);
            PutF64(s, 0.001);
            PutF64(s, 2000.0);
        }
        for (i = 0u; i < 60u; ++i) {
            double w[3];
            uint32_t a;
            ConeRates((double)i / 1000.0, w);
            if (i == 17u) {
                w[1] = (double)NAN;
            }
            if (i == 31u) {
                w[0] = (double)INFINITY;
            }
            if (i == 45u) {
                w[2] = 1.0e30;
            }
            PutU8(s, 0u);
            for (a = 0u; a < 3u; ++a) {
                if (twin == 0u) {
                    PutF32(s, (float)w[a]);
                } else {
                    PutF64(s, w[a]);
                }
            }
        }
        PutU8(s, 3u);
        for (i = 0u; i < 7u; ++i) {
            if (twin == 0u) {
                PutF32(s, (float)(0.1 * (double)(i + 1u)));
            } else {
                PutF64(s, 0.1 * (double)(i + 1u));
            }
        }
        Emit(s);
    }
}

static void HexOf(const HalCanFrame *frame, char *out, size_t cap)
{
    uint32_t i;
    size_t p = 0u;
    for (i = 0u; (i < frame->length) && (p + 3u <= cap); ++i) {
        (void)snprintf(&out[p], cap - p, "%02X", (unsigned)frame->data[i]);
        p += 2u;
    }
    out[p] = '\0';
}

static void SeedsFrametool(Seed *s)
{
    ProtocolTxState tx;
    ProtocolGyroBlock b;
    HalCanFrame frame;
    ProtocolCommand c;
    char hex[2u * HAL_CAN_MAX_DATA + 1u];
    char line[256];
    FUZZ_CHECK(ProtocolTxInit(&tx) == PROTOCOL_OK);
    Begin(s);
    PutText(s, "encode GyroFd 7 FirstSequence=100 SampleCount=2 RateX0=1440000 RateY0=-15000 "
               "RateZ0=2000 Sat1=5 Fault1=1 RateX1=-134217728\n");
    PutText(s, "encode Command 3 CommandCode=1 Reset_InitialPrecession=0 "
               "Reset_InitialNutation=8726646 Reset_InitialSpin=-628318531\n");
    PutText(s, "encode GyroClassic 0 SequenceLow=255 Axis=2 RateZ=-1 Saturated=1\n");
    PutText(s, "encode Status 1 Health=2 UptimeMs=4294967295 LastCommand=5 BusState=3\n");
    PutText(s, "encode Attitude 9 Precession=-9200000000000000000 Spin=0x7fff FlagFinal=1\n");
    PutText(s, "encode EndOfRun 255 Reason=1 SamplesSent=12\n");
    PutText(s, "encode Truth 2 ScenarioId=20 Nutation=-2147483648\n");
    ConeBlock(0u, 5u, &b);
    FUZZ_CHECK(ProtocolEncodeGyroFd(&tx, &b, &frame) == PROTOCOL_OK);
    HexOf(&frame, hex, sizeof(hex));
    (void)snprintf(line, sizeof(line), "decode 100 1 %s\n", hex);
    PutText(s, line);
    c = Command(PROTOCOL_CMD_CONFIGURE);
    FUZZ_CHECK(ProtocolEncodeCommand(&tx, &c, &frame) == PROTOCOL_OK);
    HexOf(&frame, hex, sizeof(hex));
    (void)snprintf(line, sizeof(line), "decode 0A0 1 %s\n", hex);
    PutText(s, line);
    PutText(s, "decode 3F0 0 00112233445566\n");
    PutText(s, "decode 7FF 0 zz\n");
    PutText(s, "bogus line\n\n   \t\nencode\nencode Nope 1\nencode Status 1 Nope=3\n");
    Emit(s);
}

static void SeedsSimArgs(Seed *s)
{
    static const char *const lines[] = {
        "--scenario\nS9",
        "--scenario=S17\n--paper-reading=percent\n--precision\nf64",
        "--spin-dps=1440\n--coning-dps\n180\n--alpha-deg=5\n--duration-s=1\n--rate-hz=2000",
        "--scale=1e-3\n--scale-x\n-0.002\n--seed\n18446744073709551615\n--correction=paper",
        "--alpha-rate-dps=0.05\n--ripple-deg=1\n--ripple-hz=3\n--duration-s\n2",
        "--json\nout.json\n--csv=out.csv\n--arw-dps-rthz=0\n--bias-dps=0.1",
        "--saturation-dps=2000\n--quant-dps=0.01\n--precession0-deg=10\n--spin0-deg=-10",
        "--bad\nx",
        "--bad-msg=y",
        "--help",
        "--rate-hz=nan\n--duration-s=1e400",
        "plain\n--scenario",
    };
    uint32_t i;
    for (i = 0u; i < (uint32_t)(sizeof(lines) / sizeof(lines[0])); ++i) {
        Begin(s);
        PutText(s, lines[i]);
        Emit(s);
    }
}

uint32_t FuzzMakeSeeds(const char *name, FuzzSeedSink sink, void *ctx)
{
    static Seed s;
    s.harness = name;
    s.count = 0u;
    s.sink = sink;
    s.ctx = ctx;
    if (strcmp(name, "gyro_fd") == 0) {
        SeedsGyroFd(&s);
    } else if (strcmp(name, "gyro_classic") == 0) {
        SeedsGyroClassic(&s);
    } else if (strcmp(name, "command") == 0) {
        SeedsCommand(&s);
    } else if (strcmp(name, "telemetry") == 0) {
        SeedsTelemetry(&s);
    } else if (strcmp(name, "e2e") == 0) {
        SeedsE2e(&s);
    } else if (strcmp(name, "gyro_bus") == 0) {
        SeedsGyroBus(&s);
    } else if (strcmp(name, "fw_app") == 0) {
        SeedsFwApp(&s);
    } else if (strcmp(name, "coneatt") == 0) {
        SeedsConeatt(&s);
    } else if (strcmp(name, "frametool") == 0) {
        SeedsFrametool(&s);
    } else if (strcmp(name, "sim_args") == 0) {
        SeedsSimArgs(&s);
    } else {
        /* unknown harness: no seeds */
    }
    return s.count;
}
