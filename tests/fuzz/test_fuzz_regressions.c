/*
 * test_fuzz_regressions.c — Unity test, part of `make test` (and of `make check`, sanitized):
 * every fuzz harness replays, in-process and deterministically,
 *   1. its seed corpus (fuzz_seeds.c: real frames, settings, command lines), and
 *   2. every file under tests/fuzz/regressions/<harness>/ — each crash or contract violation a
 *      fuzzer ever found is kept there (named after the issue), so it stays fixed.
 * A harness that finds a broken contract aborts (FUZZ_CHECK): the runner counts the crash.
 */
#define _POSIX_C_SOURCE 200809L

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_harnesses.h"
#include "unity.h"

#ifndef FUZZ_REGRESSION_DIR
#define FUZZ_REGRESSION_DIR "tests/fuzz/regressions"
#endif

#define MAX_FILE_BYTES (1u << 20)

void setUp(void) {}
void tearDown(void) {}

static void RunSeed(void *ctx, const char *harness, uint32_t index, const uint8_t *data,
                    size_t size)
{
    FuzzHarnessFn fn = *(FuzzHarnessFn *)ctx;
    (void)harness;
    (void)index;
    TEST_ASSERT_EQUAL_INT(0, fn(data, size));
}

static int ReplayFile(FuzzHarnessFn fn, const char *path)
{
    static uint8_t buf[MAX_FILE_BYTES];
    size_t n;
    FILE *f = fopen(path, "rb");
    TEST_ASSERT_NOT_NULL_MESSAGE(f, path);
    n = fread(buf, 1u, sizeof(buf), f);
    TEST_ASSERT_EQUAL_INT_MESSAGE(0, ferror(f), path);
    TEST_ASSERT_EQUAL_INT(0, fclose(f));
    TEST_ASSERT_TRUE_MESSAGE(n < sizeof(buf), "regression file too large");
    TEST_ASSERT_EQUAL_INT_MESSAGE(0, fn(buf, n), path);
    return 1;
}

static void Replay(const char *name)
{
    FuzzHarnessFn fn = NULL;
    char dirPath[512];
    uint32_t seeds;
    int files = 0;
    uint32_t h;
    DIR *dir;
    for (h = 0u; h < FUZZ_HARNESS_COUNT; ++h) {
        if (strcmp(fuzzHarnesses[h].name, name) == 0) {
            fn = fuzzHarnesses[h].fn;
        }
    }
    TEST_ASSERT_NOT_NULL_MESSAGE(fn, name);
    /* the empty input and one zero byte are always valid inputs */
    TEST_ASSERT_EQUAL_INT(0, fn(NULL, 0u));
    TEST_ASSERT_EQUAL_INT(0, fn((const uint8_t *)"", 1u));
    seeds = FuzzMakeSeeds(name, RunSeed, &fn);
    TEST_ASSERT_TRUE_MESSAGE(seeds > 0u, "a harness without seeds");
    (void)snprintf(dirPath, sizeof(dirPath), "%s/%s", FUZZ_REGRESSION_DIR, name);
    dir = opendir(dirPath);
    if (dir != NULL) {
        struct dirent *e;
        while ((e = readdir(dir)) != NULL) {
            char path[1024];
            if ((e->d_name[0] == '.') || (strcmp(e->d_name, "README.md") == 0)) {
                continue;
            }
            (void)snprintf(path, sizeof(path), "%s/%s", dirPath, e->d_name);
            files += ReplayFile(fn, path);
        }
        TEST_ASSERT_EQUAL_INT(0, closedir(dir));
    }
    printf("  %s: %u seeds, %d regression files replayed\n", name, (unsigned)seeds, files);
}

void test_Replay_gyro_fd(void)
{
    Replay("gyro_fd");
}
void test_Replay_gyro_classic(void)
{
    Replay("gyro_classic");
}
void test_Replay_command(void)
{
    Replay("command");
}
void test_Replay_telemetry(void)
{
    Replay("telemetry");
}
void test_Replay_e2e(void)
{
    Replay("e2e");
}
void test_Replay_gyro_bus(void)
{
    Replay("gyro_bus");
}
void test_Replay_fw_app(void)
{
    Replay("fw_app");
}
void test_Replay_coneatt(void)
{
    Replay("coneatt");
}
void test_Replay_frametool(void)
{
    Replay("frametool");
}
void test_Replay_sim_args(void)
{
    Replay("sim_args");
}
