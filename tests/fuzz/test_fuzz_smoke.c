/*
 * test_fuzz_smoke.c — Unity test, part of `make test`: a short libFuzzer run of every harness
 * (build/fuzz/<harness>, $FUZZ_SMOKE_SECONDS each, default 3 s, from a fresh corpus seeded with
 * build/fuzz/seeds/<harness>). A test passes when the fuzzer exits 0 (no crash, no sanitizer
 * report, no broken contract, no timeout or leak) and really executed inputs; it prints the
 * number of executions. Logs: build/test/fuzz-smoke/<harness>/log. `make fuzz` is the long run.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "unity.h"

#ifndef FUZZ_BIN_DIR
#define FUZZ_BIN_DIR "build/fuzz"
#endif
#ifndef FUZZ_SMOKE_DIR
#define FUZZ_SMOKE_DIR "build/test/fuzz-smoke"
#endif
#ifndef FUZZ_SMOKE_SECONDS
#define FUZZ_SMOKE_SECONDS 3
#endif

void setUp(void) {}
void tearDown(void) {}

/* "stat::number_of_executed_units: N" from libFuzzer's final stats, or -1. */
static long ExecutedUnits(const char *logPath)
{
    char line[512];
    long units = -1;
    FILE *f = fopen(logPath, "r");
    if (f == NULL) {
        return -1;
    }
    while (fgets(line, sizeof(line), f) != NULL) {
        const char *p = strstr(line, "stat::number_of_executed_units:");
        if (p != NULL) {
            units = strtol(p + strlen("stat::number_of_executed_units:"), NULL, 10);
        }
    }
    (void)fclose(f);
    return units;
}

/* Seconds per harness: $FUZZ_SMOKE_SECONDS (1..60), else FUZZ_SMOKE_SECONDS. */
static int SmokeSeconds(void)
{
    const char *env = getenv("FUZZ_SMOKE_SECONDS");
    long s = (env != NULL) ? strtol(env, NULL, 10) : 0;
    return ((s >= 1) && (s <= 60)) ? (int)s : FUZZ_SMOKE_SECONDS;
}

static void Smoke(const char *name)
{
    const int seconds = SmokeSeconds();
    char cmd[2048];
    char log[512];
    char msg[600];
    long units;
    int rc;
    (void)snprintf(log, sizeof(log), FUZZ_SMOKE_DIR "/%s/log", name);
    (void)snprintf(cmd, sizeof(cmd),
                   "rm -rf " FUZZ_SMOKE_DIR "/%s && mkdir -p " FUZZ_SMOKE_DIR
                   "/%s/corpus && " FUZZ_BIN_DIR
                   "/%s -max_total_time=%d -timeout=10 -rss_limit_mb=2048 "
                   "-print_final_stats=1 -artifact_prefix=" FUZZ_SMOKE_DIR "/%s/ " FUZZ_SMOKE_DIR
                   "/%s/corpus " FUZZ_BIN_DIR "/seeds/%s >%s 2>&1",
                   name, name, name, seconds, name, name, name, log);
    rc = system(cmd);
    units = ExecutedUnits(log);
    (void)snprintf(msg, sizeof(msg), "fuzzer %s failed (status %d), see %s", name, rc, log);
    TEST_ASSERT_EQUAL_INT_MESSAGE(0, rc, msg);
    TEST_ASSERT_TRUE_MESSAGE(units > 0, "no executions reported");
    printf("  %s: %ld executions in %d s, 0 crashes\n", name, units, seconds);
}

void test_FuzzSmoke_gyro_fd(void)
{
    Smoke("gyro_fd");
}
void test_FuzzSmoke_gyro_classic(void)
{
    Smoke("gyro_classic");
}
void test_FuzzSmoke_command(void)
{
    Smoke("command");
}
void test_FuzzSmoke_telemetry(void)
{
    Smoke("telemetry");
}
void test_FuzzSmoke_e2e(void)
{
    Smoke("e2e");
}
void test_FuzzSmoke_gyro_bus(void)
{
    Smoke("gyro_bus");
}
void test_FuzzSmoke_fw_app(void)
{
    Smoke("fw_app");
}
void test_FuzzSmoke_coneatt(void)
{
    Smoke("coneatt");
}
void test_FuzzSmoke_frametool(void)
{
    Smoke("frametool");
}
void test_FuzzSmoke_sim_args(void)
{
    Smoke("sim_args");
}
