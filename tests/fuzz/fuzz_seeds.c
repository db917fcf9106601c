/*
 * fuzz_seeds.c — the seed corpus of every harness, built from real frames: the firmware's own
 * encoders (lib/coneatt_can, through fuzz_seed_writer.c) fed with the paper's static cone (eq. 2:
 * 1440 deg/s spin, 180 deg/s coning, alpha = 5 deg, 1 kHz) and with the commands a ground station
 * sends; plus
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
#include "fuzz_seed_writer.h"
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

/* ---- per harness ------------------------------------------------------------------------------ */
static void SeedsGyroFd(Seed *s)
{
    ProtocolTxState tx;
    ProtocolGyroBlock b;
    HalCanFrame frame;
    uint8_t ctl;
    for (ctl = 0u; ctl <= FUZZ_CTL_FIX_CRC; ++ctl) {
        FUZZ_CHECK(ProtocolTxInitialise(&tx) == PROTOCOL_OK);
        SeedBegin(s);
        SeedGyroFdFrames(s, &tx, 0u, 20u, ctl);
        SeedEmit(s);
    }
    /* short blocks, flags, a sequence about to wrap, counter jumps */
    FUZZ_CHECK(ProtocolTxInitialise(&tx) == PROTOCOL_OK);
    SeedBegin(s);
    SeedConeBlock(0xFFFFFFFEu, 3u, &b);
    b.flags[0] = PROTOCOL_GYRO_SAT_X;
    b.flags[1] = PROTOCOL_GYRO_FAULT;
    b.flags[2] = (uint8_t)(PROTOCOL_GYRO_SAT_Y | PROTOCOL_GYRO_SAT_Z);
    FUZZ_CHECK(ProtocolEncodeGyroFd(&tx, &b, &frame) == PROTOCOL_OK);
    SeedPutFrame(s, &frame, 0u);
    SeedConeBlock(1u, 1u, &b);
    b.rate[0][0] = (int32_t)PROTOCOL_RATE_MAX;
    b.rate[0][1] = (int32_t)PROTOCOL_RATE_MIN;
    tx.counters[PROTOCOL_FRAME_GYRO_FD].counter = 20u;
    FUZZ_CHECK(ProtocolEncodeGyroFd(&tx, &b, &frame) == PROTOCOL_OK);
    SeedPutFrame(s, &frame, FUZZ_CTL_FIX_CRC);
    SeedPutFrame(s, &frame, FUZZ_CTL_FIX_CRC); /* repeated */
    frame.data[5] ^= 0x10u;                    /* corrupted */
    SeedPutFrame(s, &frame, 0u);
    frame.length = 48u; /* wrong length */
    SeedPutFrame(s, &frame, 0u);
    SeedEmit(s);
}

static void SeedsGyroClassic(Seed *s)
{
    ProtocolTxState tx;
    uint8_t ctl;
    for (ctl = 0u; ctl <= FUZZ_CTL_FIX_CRC; ++ctl) {
        FUZZ_CHECK(ProtocolTxInitialise(&tx) == PROTOCOL_OK);
        SeedBegin(s);
        SeedGyroClassicFrames(s, &tx, 250u, 12u, ctl); /* the 8-bit sequence wraps */
        SeedEmit(s);
    }
}

static void SeedsCommand(Seed *s)
{
    ProtocolTxState tx;
    uint8_t ctl;
    uint8_t code;
    for (ctl = 0u; ctl <= FUZZ_CTL_FIX_CRC; ++ctl) {
        FUZZ_CHECK(ProtocolTxInitialise(&tx) == PROTOCOL_OK);
        SeedBegin(s);
        for (code = 1u; code <= (uint8_t)PROTOCOL_CMD_CONFIGURE; ++code) {
            const ProtocolCommand c = SeedCommand(code);
            SeedCommandFrame(s, &tx, &c, ctl);
        }
        SeedEndOfRunFrame(s, &tx, 1000u, ctl);
        SeedEmit(s);
    }
}

static void SeedsTelemetry(Seed *s)
{
    ProtocolTxState tx;
    uint8_t ctl;
    uint32_t i;
    for (ctl = 0u; ctl <= FUZZ_CTL_FIX_CRC; ++ctl) {
        FUZZ_CHECK(ProtocolTxInitialise(&tx) == PROTOCOL_OK);
        SeedBegin(s);
        for (i = 0u; i < 4u; ++i) {
            SeedTelemetryFrames(s, &tx, 10u * i, ctl);
        }
        SeedEndOfRunFrame(s, &tx, 40u, ctl);
        SeedEmit(s);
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
    SeedBegin(s);
    SeedPutU16(s, 0xC100u);
    SeedPutU16(s, 64u);
    SeedPutU8(s, 15u);
    SeedPutU16(s, 0xFFFFu);
    for (k = 0u; k < 4u; ++k) {
        SeedPutU8(s, 1u);
        SeedPutU16(s, 64u);
        for (i = 0u; i < 64u; ++i) {
            SeedPutU8(s, (uint8_t)(i * 7u + k));
        }
    }
    FUZZ_CHECK(ProtocolTxInitialise(&tx) == PROTOCOL_OK);
    SeedConeBlock(0u, 5u, &b);
    FUZZ_CHECK(ProtocolEncodeGyroFd(&tx, &b, &frame) == PROTOCOL_OK);
    for (k = 0u; k < 2u; ++k) {
        SeedPutU8(s, 0u);
        SeedPutU16(s, 64u);
        for (i = 0u; i < 64u; ++i) {
            SeedPutU8(s, frame.data[i]);
        }
    }
    SeedEmit(s);
    /* EndOfRun's (classic, 8 bytes), with a length mismatch and a short frame */
    SeedBegin(s);
    SeedPutU16(s, 0xC3F0u);
    SeedPutU16(s, 8u);
    SeedPutU8(s, 3u);
    SeedPutU16(s, 0x1D0Fu);
    for (k = 0u; k < 6u; ++k) {
        SeedPutU8(s, (uint8_t)((k == 3u) ? 0u : 1u));
        SeedPutU16(s, (uint16_t)((k == 4u) ? 7u : 8u));
        for (i = 0u; i < 8u; ++i) {
            SeedPutU8(s, (uint8_t)(i + k));
        }
    }
    SeedEmit(s);
}

static void SeedsGyroBus(Seed *s)
{
    ProtocolTxState tx;
    uint8_t ctl;
    for (ctl = 0u; ctl <= FUZZ_CTL_FIX_CRC; ++ctl) {
        FUZZ_CHECK(ProtocolTxInitialise(&tx) == PROTOCOL_OK);
        SeedBegin(s);
        SeedGyroFdFrames(s, &tx, 0u, 8u, ctl);
        SeedGyroClassicFrames(s, &tx, 40u, 4u, ctl);
        SeedGyroFdFrames(s, &tx, 44u, 4u, ctl);
        SeedEmit(s);
    }
}

/* A ground-station session: CONFIGURE, RESET, gyro frames, a mode change, EndOfRun. */
static void AppSession(Seed *s, uint8_t h0, uint8_t h1, bool classic, bool gap)
{
    ProtocolTxState cmdTx;
    ProtocolTxState gyroTx;
    ProtocolCommand c;
    const uint8_t gyro = (uint8_t)(FUZZ_CTL_ALT | FUZZ_CTL_FIX_CRC);
    SeedBegin(s);
    SeedPutU8(s, h0);
    SeedPutU8(s, h1);
    SeedPutU16(s, 0u);
    FUZZ_CHECK(ProtocolTxInitialise(&cmdTx) == PROTOCOL_OK);
    FUZZ_CHECK(ProtocolTxInitialise(&gyroTx) == PROTOCOL_OK);
    c = SeedCommand(PROTOCOL_CMD_CONFIGURE);
    SeedCommandFrame(s, &cmdTx, &c, FUZZ_CTL_FIX_CRC);
    c = SeedCommand(PROTOCOL_CMD_RESET);
    SeedCommandFrame(s, &cmdTx, &c, FUZZ_CTL_FIX_CRC);
    if (classic) {
        SeedGyroClassicFrames(s, &gyroTx, 0u, 40u, gyro);
    } else {
        SeedGyroFdFrames(s, &gyroTx, 0u, 40u, gyro);
    }
    c = SeedCommand(PROTOCOL_CMD_SET_CORRECTION);
    c.correctionMode = 0u;
    SeedCommandFrame(s, &cmdTx, &c, FUZZ_CTL_FIX_CRC);
    c = SeedCommand(PROTOCOL_CMD_REQUEST_STATUS);
    SeedCommandFrame(s, &cmdTx, &c, FUZZ_CTL_FIX_CRC);
    if (classic) {
        SeedGyroClassicFrames(s, &gyroTx, gap ? 50u : 40u, 40u, gyro);
    } else {
        SeedGyroFdFrames(s, &gyroTx, gap ? 230u : 200u, 40u, gyro);
    }
    c = SeedCommand(PROTOCOL_CMD_SET_OUTPUT_RATE);
    SeedCommandFrame(s, &cmdTx, &c, FUZZ_CTL_FIX_CRC);
    SeedEndOfRunFrame(s, &cmdTx, classic ? 90u : 440u, FUZZ_CTL_FIX_CRC);
    SeedEmit(s);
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
        SeedBegin(s);
        SeedPutU8(s, twin);
        SeedPutU8(s, 0u);
        for (i = 0u; i < 400u; ++i) {
            double w[3];
            SeedConeRates((double)i / 1000.0, w);
            SeedPutU8(s, 1u);
            SeedPutU16(s, (uint16_t)(int16_t)lround(w[0] / 0.05));
            SeedPutU16(s, (uint16_t)(int16_t)lround(w[1] / 0.05));
            SeedPutU16(s, (uint16_t)(int16_t)lround(w[2] / 0.05));
        }
        SeedPutU8(s, 2u);
        SeedEmit(s);
        /* every settings field given, raw IEEE samples incl. NaN, Inf and huge, pure functions */
        SeedBegin(s);
        SeedPutU8(s, twin);
        SeedPutU8(s, 0x7Fu);
        if (twin == 0u) {
            SeedPutF32(s, 1000.0f);
            SeedPutF32(s, 0.1f);
            SeedPutF32(s, 0.0873f);
            SeedPutF32(s, -0.2f);
            SeedPutU8(s, 1u);
            SeedPutF32(s, 0.0873f);
            SeedPutF32(s, 0.001f);
            SeedPutF32(s, 0.001f);
            SeedPutF32(s, 2000.0f);
        } else {
            SeedPutF64(s, 1000.0);
            SeedPutF64(s, 0.1);
            SeedPutF64(s, 0.0873);
            SeedPutF64(s, -0.2);
            SeedPutU8(s, 1u);
            SeedPutF64(s, 0.0873);
            SeedPutF64(s, 0.001);
            SeedPutF64(s, 0.001);
            SeedPutF64(s, 2000.0);
        }
        for (i = 0u; i < 60u; ++i) {
            double w[3];
            uint32_t a;
            SeedConeRates((double)i / 1000.0, w);
            if (i == 17u) {
                w[1] = (double)NAN;
            }
            if (i == 31u) {
                w[0] = (double)INFINITY;
            }
            if (i == 45u) {
                w[2] = 1.0e30;
            }
            SeedPutU8(s, 0u);
            for (a = 0u; a < 3u; ++a) {
                if (twin == 0u) {
                    SeedPutF32(s, (float)w[a]);
                } else {
                    SeedPutF64(s, w[a]);
                }
            }
        }
        SeedPutU8(s, 3u);
        for (i = 0u; i < 7u; ++i) {
            if (twin == 0u) {
                SeedPutF32(s, (float)(0.1 * (double)(i + 1u)));
            } else {
                SeedPutF64(s, 0.1 * (double)(i + 1u));
            }
        }
        SeedEmit(s);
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
    FUZZ_CHECK(ProtocolTxInitialise(&tx) == PROTOCOL_OK);
    SeedBegin(s);
    SeedPutText(s, "encode GyroFd 7 FirstSequence=100 SampleCount=2 RateX0=1440000 RateY0=-15000 "
                   "RateZ0=2000 Sat1=5 Fault1=1 RateX1=-134217728\n");
    SeedPutText(s, "encode Command 3 CommandCode=1 Reset_InitialPrecession=0 "
                   "Reset_InitialNutation=8726646 Reset_InitialSpin=-628318531\n");
    SeedPutText(s, "encode GyroClassic 0 SequenceLow=255 Axis=2 RateZ=-1 Saturated=1\n");
    SeedPutText(s, "encode Status 1 Health=2 UptimeMs=4294967295 LastCommand=5 BusState=3\n");
    SeedPutText(s, "encode Attitude 9 Precession=-9200000000000000000 Spin=0x7fff FlagFinal=1\n");
    SeedPutText(s, "encode EndOfRun 255 Reason=1 SamplesSent=12\n");
    SeedPutText(s, "encode Truth 2 ScenarioId=20 Nutation=-2147483648\n");
    SeedConeBlock(0u, 5u, &b);
    FUZZ_CHECK(ProtocolEncodeGyroFd(&tx, &b, &frame) == PROTOCOL_OK);
    HexOf(&frame, hex, sizeof(hex));
    (void)snprintf(line, sizeof(line), "decode 100 1 %s\n", hex);
    SeedPutText(s, line);
    c = SeedCommand(PROTOCOL_CMD_CONFIGURE);
    FUZZ_CHECK(ProtocolEncodeCommand(&tx, &c, &frame) == PROTOCOL_OK);
    HexOf(&frame, hex, sizeof(hex));
    (void)snprintf(line, sizeof(line), "decode 0A0 1 %s\n", hex);
    SeedPutText(s, line);
    SeedPutText(s, "decode 3F0 0 00112233445566\n");
    SeedPutText(s, "decode 7FF 0 zz\n");
    SeedPutText(s, "bogus line\n\n   \t\nencode\nencode Nope 1\nencode Status 1 Nope=3\n");
    SeedEmit(s);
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
        SeedBegin(s);
        SeedPutText(s, lines[i]);
        SeedEmit(s);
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
