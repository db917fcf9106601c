/*
 * fuzz_sim_args.c — harness `sim_args`: the command-line parser SimParseArgs of host_sim/scenario.c
 * (shared by coneatt-sim and coneatt-gyrosim). Each line of the input is one argument (argv[1..],
 * at most 160 of them, so the parser's own limit of 128 flags is crossed too); the caller's extra
 * flag hook accepts --json and --csv with any value and refuses --bad (with and without message).
 * Contracts checked: the result is OK, HELP or ERROR; ERROR comes with a NUL-terminated message
 * that fits the buffer; OK means the configuration passes SimConfigCheck again and gives at least
 * three samples; the parser never writes past err.
 */
#include <math.h>
#include <string.h>

#include "fuzz_common.h"
#include "fuzz_harnesses.h"
#include "scenario.h"

#define MAX_ARGS 160u
#define MAX_TEXT 8192u
#define ERR_LEN  96u

static int ExtraFlag(void *ctx, const char *flag, const char *value, char *err, size_t errLen)
{
    unsigned *calls = (unsigned *)ctx;
    (*calls)++;
    FUZZ_CHECK((flag != NULL) && (err != NULL) && (errLen == ERR_LEN));
    if ((strcmp(flag, "--json") == 0) || (strcmp(flag, "--csv") == 0)) {
        return (value != NULL) ? 1 : -1;
    }
    if (strcmp(flag, "--bad") == 0) {
        return -1; /* no message: the parser writes one */
    }
    if (strcmp(flag, "--bad-msg") == 0) {
        (void)strcpy(err, "bad value for --bad-msg");
        return -1;
    }
    return 0;
}

int FuzzOne_sim_args(const uint8_t *data, size_t size)
{
    static char text[MAX_TEXT + 1u];
    static char *argv[MAX_ARGS + 2u];
    char err[ERR_LEN + 8u];
    char check[ERR_LEN];
    SimConfig cfg;
    SimArgsResult result;
    unsigned calls = 0u;
    size_t n = (size > MAX_TEXT) ? MAX_TEXT : size;
    size_t i;
    int argc = 1;

    if (n > 0u) {
        (void)memcpy(text, data, n);
    }
    text[n] = '\0';
    argv[0] = "coneatt-sim";
    if (n > 0u) {
        argv[argc++] = text;
    }
    for (i = 0u; i < n; ++i) {
        if (text[i] == '\n') {
            text[i] = '\0';
            if ((unsigned)argc <= MAX_ARGS) {
                argv[argc++] = &text[i + 1u];
            }
        }
    }
    argv[argc] = NULL;
    (void)memset(err, 0x7E, sizeof(err));
    SimConfigDefault(&cfg);
    result = SimParseArgs(argc, argv, &cfg, ExtraFlag, &calls, err, ERR_LEN);
    FUZZ_CHECK(memchr(err, '\0', ERR_LEN) != NULL);
    for (i = ERR_LEN; i < sizeof(err); ++i) {
        FUZZ_CHECK(err[i] == 0x7E); /* nothing written past the buffer */
    }
    switch (result) {
    case SIM_ARGS_OK:
        FUZZ_CHECK(SimConfigCheck(&cfg, check, sizeof(check)) == 0);
        FUZZ_CHECK(SimSampleCount(&cfg) >= 3u);
        FUZZ_CHECK(isfinite(cfg.rateHz) && isfinite(cfg.durationS));
        break;
    case SIM_ARGS_HELP: break;
    case SIM_ARGS_ERROR: FUZZ_CHECK(err[0] != '\0'); break;
    default: FUZZ_CHECK(false); break;
    }
    /* bad calls are refused */
    FUZZ_CHECK(SimParseArgs(argc, argv, NULL, NULL, NULL, err, ERR_LEN) == SIM_ARGS_ERROR);
    FUZZ_CHECK(SimParseArgs(argc, argv, &cfg, NULL, NULL, err, 0u) == SIM_ARGS_ERROR);
    return 0;
}
