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
#include "gyrosim.h"

volatile sig_atomic_t stopSignal = 0;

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
    if (SimStreamInitialise(&stream, &cfg) != SIM_OK) {
        fprintf(stderr, PROG ": the scenario settings were refused by the truth/gyro model\n");
        return 2;
    }
    if (TruthAtSample(&stream.truth, 0u, cfg.rateHz, &t0) != TRUTH_OK) {
        fprintf(stderr, PROG ": cannot evaluate the truth at sample 0\n");
        return 2;
    }
    precOffset = TurnOffset(&t0.precession);
    spinOffset = TurnOffset(&t0.spin);

    if (HalClockInitialise() != HAL_CLOCK_OK) {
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
    if ((ProtocolTxInitialise(&sender.tx) != PROTOCOL_OK) ||
        (ProtocolRxInitialise(&sender.rx) != PROTOCOL_OK) || (InstallSignals() != 0)) {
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
