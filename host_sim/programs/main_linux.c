/*
 * main_linux.c — build/host/coneatt-fw: the firmware (firmware/app.c) on the Linux HAL.
 *
 * CAN channel 0: commands + EndOfRun in, Attitude + Status out. CAN channel 1: the bus gyro
 * (hal/linux/hal_gyro_bus.c), both on the interface given with --can. Runs until an EndOfRun
 * frame or SIGINT/SIGTERM, then prints its counters. Exit status: 0 normal end, 1 runtime error,
 * 2 usage error or CAN interface unavailable.
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app.h"
#include "auth_key.h"
#include "hal_can.h"
#include "hal_clock.h"
#include "hal_gyro.h"
#include "hal_linux.h"
#include "protocol.h"
#include "status_text.h"

#define PROG         "coneatt-fw"
#define APP_CHANNEL  0u
#define GYRO_CHANNEL 1u
#define GYRO_WAIT_MS 5u

static volatile sig_atomic_t stopSignal = 0;

static void OnSignal(int signo)
{
    stopSignal = signo;
}

static void PrintHelp(void)
{
    printf(
        "usage: " PROG
        " --can IFACE [--sample-rate HZ] [--output-rate HZ] [--correction none|paper]\n"
        "                  [--status-period-ms MS] [--help]\n"
        "The coneatt firmware on the Linux HAL: reads gyro frames (GyroFd/GyroClassic) from the\n"
        "SocketCAN interface IFACE, runs the cone-attitude update (ConeattUpdate_f32) and "
        "publishes\n"
        "Attitude frames (default 100 Hz) and Status frames (10 Hz). Commands (RESET,\n"
        "SET_CORRECTION, SET_OUTPUT_RATE, REQUEST_STATUS, CONFIGURE) arrive on the same bus;\n"
        "see tools/coneatt.dbc. Stops on an EndOfRun frame or SIGINT/SIGTERM and prints counters.\n"
        "  --can IFACE           SocketCAN interface (CAN FD, mtu 72), e.g. vcan0 (required)\n"
        "  --sample-rate HZ      gyro sample rate until a CONFIGURE command (default 1000)\n"
        "  --output-rate HZ      attitude frames per second, 0 = every update (default 100)\n"
        "  --correction MODE     none or paper (default paper)\n"
        "  --status-period-ms MS heartbeat period, 0 = on request only (default 100)\n"
        "Exit status: 0 end of run or signal, 1 runtime error, 2 usage error or no CAN.\n");
}

static int ParseU32(const char *text, uint32_t max, uint32_t *value)
{
    char *end = NULL;
    unsigned long v;
    if ((text == NULL) || (text[0] == '\0') || (text[0] == '-')) {
        return -1;
    }
    errno = 0;
    v = strtoul(text, &end, 10);
    if ((errno != 0) || (end == NULL) || (*end != '\0') || (v > max)) {
        return -1;
    }
    *value = (uint32_t)v;
    return 0;
}

static void PrintCounters(const App *app, const char *why)
{
    AppCounters c;
    HalCanBusStatus bus;
    HalGyroDiagnostics gyro;
    if (AppGetCounters(app, &c) != APP_OK) {
        fprintf(stderr, PROG ": cannot read counters\n");
        return;
    }
    (void)memset(&bus, 0, sizeof(bus));
    (void)memset(&gyro, 0, sizeof(gyro));
    if (HalCanGetBusStatus(APP_CHANNEL, &bus) != HAL_CAN_OK) {
        fprintf(stderr, PROG ": cannot read bus status\n");
    }
    if (HalGyroGetDiagnostics(&gyro) != HAL_GYRO_OK) {
        fprintf(stderr, PROG ": cannot read gyro diagnostics\n");
    }
    printf(PROG ": stopped (%s)\n", why);
    printf(PROG ": counters samplesReceived=%u samplesProcessed=%u substitutedSamples=%u "
                "lostSamples=%u duplicateSamples=%u outOfOrderSamples=%u sequenceResyncs=%u "
                "largeGaps=%u saturations=%u gyroFaults=%u gyroErrors=%u libraryErrors=%u "
                "attitudeUpdates=%u attitudeFrames=%u statusFrames=%u txErrors=%u txRetries=%u "
                "txDropped=%u rxErrors=%u crcErrors=%u frameErrors=%u counterErrors=%u "
                "commandsAccepted=%u commandsRejected=%u commandsFailed=%u commandsLocked=%u "
                "answersSuppressed=%u robustFrames=%u authFailures=%u authStale=%u\n",
           (unsigned)c.samplesReceived, (unsigned)c.samplesProcessed,
           (unsigned)c.substitutedSamples, (unsigned)c.lostSamples, (unsigned)c.duplicateSamples,
           (unsigned)c.outOfOrderSamples, (unsigned)c.sequenceResyncs, (unsigned)c.largeGaps,
           (unsigned)c.saturations, (unsigned)c.gyroFaults, (unsigned)c.gyroErrors,
           (unsigned)c.libraryErrors, (unsigned)c.attitudeUpdates, (unsigned)c.attitudeFrames,
           (unsigned)c.statusFrames, (unsigned)c.txErrors, (unsigned)c.txRetries,
           (unsigned)c.txDropped, (unsigned)c.rxErrors, (unsigned)c.crcErrors,
           (unsigned)c.frameErrors, (unsigned)c.counterErrors, (unsigned)c.commandsAccepted,
           (unsigned)c.commandsRejected, (unsigned)c.commandsFailed, (unsigned)c.commandsLocked,
           (unsigned)c.answersSuppressed, (unsigned)c.robustFrames, (unsigned)c.authFailures,
           (unsigned)c.authStale);
    printf(PROG ": gyro-link frames=%u crcErrors=%u lengthErrors=%u counterErrors=%u overruns=%u\n",
           (unsigned)gyro.transportFrames, (unsigned)gyro.integrityErrors,
           (unsigned)gyro.lengthErrors, (unsigned)gyro.counterErrors, (unsigned)gyro.overruns);
    printf(PROG ": bus state=%u tec=%u rec=%u errorReports=%u rxOverflowDrops=%u busOff=%u "
                "busOffRecoveries=%u ignoredErrorFrames=%u txFrames=%u txBusy=%u rxFrames=%u\n",
           (unsigned)bus.state, (unsigned)bus.txErrorCounter, (unsigned)bus.rxErrorCounter,
           (unsigned)bus.errorReports, (unsigned)bus.rxOverflowDrops, (unsigned)bus.busOffEvents,
           (unsigned)bus.busOffRecoveries, (unsigned)bus.ignoredErrorFrames, (unsigned)bus.txFrames,
           (unsigned)bus.txBusy, (unsigned)bus.rxFrames);
}

static int InstallSignals(void)
{
    struct sigaction sa;
    (void)memset(&sa, 0, sizeof(sa));
    sa.sa_handler = OnSignal;
    if (sigemptyset(&sa.sa_mask) != 0) {
        return -1;
    }
    sa.sa_flags = 0; /* no SA_RESTART: poll() returns on a signal */
    if ((sigaction(SIGINT, &sa, NULL) != 0) || (sigaction(SIGTERM, &sa, NULL) != 0)) {
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    static App app;
    AppSettings settings = appSettingsDefault;
    HalCanSettings can = halCanSettingsDefault;
    HalGyroSettings gyro = halGyroSettingsDefault;
    HalCanFilter filters[3];
    uint8_t filterCount = 0u;
    const char *iface = NULL;
    HalCanStatus canStatus;
    HalGyroStatus gyroStatus;
    HalClockStatus clockStatus;
    uint64_t now = 0u;
    AppStatus appStatus;
    int i;
    int exitCode = 0;

    for (i = 1; i < argc; ++i) {
        const char *arg = argv[i];
        const char *val = (i + 1 < argc) ? argv[i + 1] : NULL;
        uint32_t v = 0u;
        if ((strcmp(arg, "--help") == 0) || (strcmp(arg, "-h") == 0)) {
            PrintHelp();
            return 0;
        }
        if (val == NULL) {
            fprintf(stderr, PROG ": %s needs a value (try --help)\n", arg);
            return 2;
        }
        if (strcmp(arg, "--can") == 0) {
            iface = val;
        } else if (strcmp(arg, "--sample-rate") == 0) {
            if (ParseU32(val, PROTOCOL_SAMPLE_RATE_MAX_HZ, &v) != 0 || (v == 0u)) {
                fprintf(stderr, PROG ": --sample-rate: '%s' is not 1..%u\n", val,
                        (unsigned)PROTOCOL_SAMPLE_RATE_MAX_HZ);
                return 2;
            }
            settings.sampleRateHz = v;
        } else if (strcmp(arg, "--output-rate") == 0) {
            if (ParseU32(val, PROTOCOL_OUTPUT_RATE_MAX_HZ, &v) != 0) {
                fprintf(stderr, PROG ": --output-rate: '%s' is not 0..65535\n", val);
                return 2;
            }
            settings.outputRateHz = (uint16_t)v;
        } else if (strcmp(arg, "--correction") == 0) {
            if (strcmp(val, "none") == 0) {
                settings.correction = CONEATT_CORRECTION_NONE;
            } else if (strcmp(val, "paper") == 0) {
                settings.correction = CONEATT_CORRECTION_PAPER;
            } else {
                fprintf(stderr, PROG ": --correction: '%s' is not none or paper\n", val);
                return 2;
            }
        } else if (strcmp(arg, "--status-period-ms") == 0) {
            if (ParseU32(val, 3600000u, &v) != 0) {
                fprintf(stderr, PROG ": --status-period-ms: '%s' is not 0..3600000\n", val);
                return 2;
            }
            settings.statusPeriodMs = v;
        } else {
            fprintf(stderr, PROG ": unknown argument '%s' (try --help)\n", arg);
            return 2;
        }
        ++i;
    }
    if (iface == NULL) {
        fprintf(stderr, PROG ": --can IFACE is required (try --help)\n");
        return 2;
    }
    if ((HalCanLinuxSetInterface(APP_CHANNEL, iface) != HAL_CAN_OK) ||
        (HalGyroBusSetInterface(iface, GYRO_CHANNEL) != HAL_GYRO_OK)) {
        fprintf(stderr, PROG ": --can: interface name '%s' empty or too long\n", iface);
        return 2;
    }
    gyro.sampleRateHz = (float)settings.sampleRateHz;
    settings.canChannel = APP_CHANNEL;
    /* the key provisioned at build time (this host build: the TEST key, tests/keys) */
    settings.authEnabled = true;
    (void)memcpy(settings.authKey, coneattAuthKey, sizeof(settings.authKey));

    clockStatus = HalClockInitialise();
    if (clockStatus != HAL_CLOCK_OK) {
        fprintf(stderr, PROG ": cannot start the clock: %s\n", HalClockStatusName(clockStatus));
        return 1;
    }
    canStatus = HalCanOpen(APP_CHANNEL, &can);
    if (canStatus != HAL_CAN_OK) {
        fprintf(stderr, PROG ": cannot open CAN interface %s: %s\n", iface,
                StatusTextCan(canStatus));
        return 2;
    }
    if (ProtocolExactIdFilters(PROTOCOL_KIND_BIT(PROTOCOL_FRAME_COMMAND) |
                                   PROTOCOL_KIND_BIT(PROTOCOL_FRAME_AUTH_COMMAND) |
                                   PROTOCOL_KIND_BIT(PROTOCOL_FRAME_END_OF_RUN),
                               filters, 3u, &filterCount) != PROTOCOL_OK) {
        fprintf(stderr, PROG ": internal error: CAN filter table\n");
        return 1;
    }
    canStatus = HalCanSetFilters(APP_CHANNEL, filters, filterCount);
    if (canStatus != HAL_CAN_OK) {
        fprintf(stderr, PROG ": cannot set CAN filters on %s: %s\n", iface,
                StatusTextCan(canStatus));
        return 1;
    }
    gyroStatus = HalGyroInitialise(&gyro);
    if (gyroStatus != HAL_GYRO_OK) {
        fprintf(stderr, PROG ": cannot start the bus gyro on %s: %s\n", iface,
                HalGyroStatusName(gyroStatus));
        return 2;
    }
    if (InstallSignals() != 0) {
        fprintf(stderr, PROG ": cannot install signal handlers\n");
        return 1;
    }
    clockStatus = HalClockNowUs(&now);
    if (clockStatus != HAL_CLOCK_OK) {
        fprintf(stderr, PROG ": clock: %s\n", HalClockStatusName(clockStatus));
        return 1;
    }
    appStatus = AppInitialise(&app, &settings, now);
    if (appStatus != APP_OK) {
        fprintf(stderr, PROG ": invalid settings (sample rate, output rate <= fs/2, ...)\n");
        return 2;
    }
    printf(PROG ": running on %s (fs %u Hz, attitude %u Hz, correction %s)\n", iface,
           (unsigned)settings.sampleRateHz, (unsigned)settings.outputRateHz,
           settings.correction == CONEATT_CORRECTION_PAPER ? "paper" : "none");
    if (fflush(stdout) != 0) {
        return 1;
    }

    appStatus = APP_OK;
    while ((stopSignal == 0) && (appStatus == APP_OK)) {
        clockStatus = HalClockNowUs(&now);
        if (clockStatus != HAL_CLOCK_OK) {
            fprintf(stderr, PROG ": clock: %s\n", HalClockStatusName(clockStatus));
            exitCode = 1;
            break;
        }
        appStatus = AppStep(&app, now, GYRO_WAIT_MS);
    }
    if (appStatus == APP_FINISHED) {
        PrintCounters(&app, "end of run");
    } else {
        if (HalClockNowUs(&now) != HAL_CLOCK_OK) {
            exitCode = 1;
        }
        if (AppFinish(&app, now) != APP_FINISHED) {
            exitCode = 1;
        }
        PrintCounters(&app, (stopSignal != 0) ? "signal" : "error");
        if ((stopSignal == 0) && (appStatus != APP_OK)) {
            exitCode = 1;
        }
    }
    if ((HalCanClose(GYRO_CHANNEL) != HAL_CAN_OK) || (HalCanClose(APP_CHANNEL) != HAL_CAN_OK)) {
        fprintf(stderr, PROG ": closing the CAN channels failed\n");
        exitCode = 1;
    }
    if (fflush(stdout) != 0) {
        exitCode = 1;
    }
    return exitCode;
}
