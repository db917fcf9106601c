/*
 * test_sim_status.c — the status enums of host_sim have the one shape of the tree (OK = 0,
 * NULL_POINTER = 1, then the module's codes) and each has a name function beside it:
 * SimRngStatusName, TruthStatusName, GyroStatusName, SimStatusName. The expected names are written
 * here, not taken from the code; an unknown value names itself "unknown_status".
 */
#include <stddef.h>
#include <string.h>

#include "gyro_model.h"
#include "rng.h"
#include "scenario.h"
#include "truth.h"
#include "unity.h"

void setUp(void) {}
void tearDown(void) {}

typedef enum { M_RNG, M_TRUTH, M_GYRO, M_SIM } Module;

static const char *nameOf(Module m, int value)
{
    switch (m) {
    case M_RNG: return SimRngStatusName((SimRngStatus)value);
    case M_TRUTH: return TruthStatusName((TruthStatus)value);
    case M_GYRO: return GyroStatusName((GyroStatus)value);
    case M_SIM:
    default: return SimStatusName((SimStatus)value);
    }
}

static const struct {
    Module module;
    int value;
    int expectedValue; /* -1: any (a module code) */
    const char *name;
} CASES[] = {
    { M_RNG, SIM_RNG_OK, 0, "ok" },
    { M_RNG, SIM_RNG_ERR_NULL_POINTER, 1, "null_pointer" },
    { M_RNG, SIM_RNG_ERR_REJECTS, -1, "rejects" },
    { M_TRUTH, TRUTH_OK, 0, "ok" },
    { M_TRUTH, TRUTH_ERR_NULL_POINTER, 1, "null_pointer" },
    { M_TRUTH, TRUTH_ERR_NON_FINITE, -1, "non_finite" },
    { M_TRUTH, TRUTH_ERR_RANGE, -1, "range" },
    { M_TRUTH, TRUTH_ERR_NOT_STATIC, -1, "not_static" },
    { M_TRUTH, TRUTH_ERR_LIBRARY, -1, "library" },
    { M_GYRO, GYRO_OK, 0, "ok" },
    { M_GYRO, GYRO_ERR_NULL_POINTER, 1, "null_pointer" },
    { M_GYRO, GYRO_ERR_SETTINGS, -1, "settings" },
    { M_GYRO, GYRO_ERR_RNG, -1, "rng" },
    { M_GYRO, GYRO_ERR_INPUT, -1, "input" },
    { M_SIM, SIM_OK, 0, "ok" },
    { M_SIM, SIM_ERR_NULL_POINTER, 1, "null_pointer" },
    { M_SIM, SIM_END, -1, "end" },
    { M_SIM, SIM_ERR_SETUP, -1, "setup" },
    { M_SIM, SIM_ERR_TRUTH, -1, "truth" },
    { M_SIM, SIM_ERR_GYRO, -1, "gyro" },
    { M_SIM, SIM_ERR_LIBRARY, -1, "library" },
    { M_SIM, SIM_ERR_CALLBACK, -1, "callback" },
};
#define CASE_COUNT (sizeof CASES / sizeof CASES[0])

void test_every_status_enum_starts_ok_then_null_pointer(void)
{
    size_t i;
    for (i = 0u; i < CASE_COUNT; ++i) {
        if (CASES[i].expectedValue >= 0) {
            TEST_ASSERT_EQUAL_INT_MESSAGE(CASES[i].expectedValue, CASES[i].value, CASES[i].name);
        } else {
            TEST_ASSERT_TRUE_MESSAGE(CASES[i].value > 1, CASES[i].name);
        }
    }
}

void test_every_status_has_its_name_and_unknown_values_are_named_so(void)
{
    size_t i;
    for (i = 0u; i < CASE_COUNT; ++i) {
        TEST_ASSERT_EQUAL_STRING(CASES[i].name, nameOf(CASES[i].module, CASES[i].value));
    }
    for (i = 0u; i <= (size_t)M_SIM; ++i) {
        TEST_ASSERT_EQUAL_STRING("unknown_status", nameOf((Module)i, 99));
    }
}

/* the NULL-pointer code is what each module returns for a NULL argument */
void test_null_arguments_give_the_null_pointer_code(void)
{
    SimConfig cfg;
    SimStream stream;
    SimConfigDefault(&cfg);
    TEST_ASSERT_EQUAL_INT(SIM_RNG_ERR_NULL_POINTER, SimRngSeed(NULL, 1u));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_NULL_POINTER, TruthInit(NULL, &cfg.motion));
    TEST_ASSERT_EQUAL_INT(GYRO_ERR_NULL_POINTER, GyroModelInit(NULL, NULL, 1u));
    TEST_ASSERT_EQUAL_INT(SIM_ERR_NULL_POINTER, SimStreamInit(NULL, &cfg));
    TEST_ASSERT_EQUAL_INT(SIM_ERR_NULL_POINTER, SimStreamInit(&stream, NULL));
}
