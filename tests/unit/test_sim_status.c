/*
 * test_sim_status.c — the status enums of host_sim have the one shape of the tree (OK = 0,
 * NULL_POINTER = 1, then the module's codes) and each has a name function beside it:
 * SimRngStatusName, TruthStatusName, GyroStatusName, SimStatusName. The expected names are written
 * here, not taken from the code; an unknown value names itself "unknown_status".
 */
#include <stddef.h>

#include "gyro_model.h"
#include "rng.h"
#include "scenario.h"
#include "truth.h"
#include "unity.h"

void setUp(void) {}
void tearDown(void) {}

typedef enum { M_RNG, M_TRUTH, M_GYRO, M_SIM, M_COUNT } Module;

static const char *nameOf(Module m, int value)
{
    switch (m) {
    case M_RNG: return SimRngStatusName((SimRngStatus)value);
    case M_TRUTH: return TruthStatusName((TruthStatus)value);
    case M_GYRO: return GyroStatusName((GyroStatus)value);
    case M_SIM:
    case M_COUNT:
    default: return SimStatusName((SimStatus)value);
    }
}

/* each module's names in the order of its values 0, 1, 2, ...: "ok" first, "null_pointer" next */
static const char *const RNG_NAMES[] = { "ok", "null_pointer", "rejects", NULL };
static const char *const TRUTH_NAMES[] = { "ok",         "null_pointer", "non_finite", "range",
                                           "not_static", "library",      NULL };
static const char *const GYRO_NAMES[] = { "ok", "null_pointer", "settings", "rng", "input", NULL };
static const char *const SIM_NAMES[] = { "ok",   "null_pointer", "end",      "setup", "truth",
                                         "gyro", "library",      "callback", NULL };
static const char *const *const NAMES[M_COUNT] = { RNG_NAMES, TRUTH_NAMES, GYRO_NAMES, SIM_NAMES };

void test_every_status_enum_starts_ok_then_null_pointer(void)
{
    static const int shape[M_COUNT][2] = { { SIM_RNG_OK, SIM_RNG_ERR_NULL_POINTER },
                                           { TRUTH_OK, TRUTH_ERR_NULL_POINTER },
                                           { GYRO_OK, GYRO_ERR_NULL_POINTER },
                                           { SIM_OK, SIM_ERR_NULL_POINTER } };
    int m;
    for (m = 0; m < (int)M_COUNT; ++m) {
        TEST_ASSERT_EQUAL_INT(0, shape[m][0]);
        TEST_ASSERT_EQUAL_INT(1, shape[m][1]);
    }
    /* the codes that follow keep their names (the last of each enum) */
    TEST_ASSERT_EQUAL_STRING("rejects", SimRngStatusName(SIM_RNG_ERR_REJECTS));
    TEST_ASSERT_EQUAL_STRING("library", TruthStatusName(TRUTH_ERR_LIBRARY));
    TEST_ASSERT_EQUAL_STRING("input", GyroStatusName(GYRO_ERR_INPUT));
    TEST_ASSERT_EQUAL_STRING("callback", SimStatusName(SIM_ERR_CALLBACK));
}

void test_every_status_has_its_name_and_unknown_values_are_named_so(void)
{
    int m;
    for (m = 0; m < (int)M_COUNT; ++m) {
        int v = 0;
        while (NAMES[m][v] != NULL) {
            TEST_ASSERT_EQUAL_STRING(NAMES[m][v], nameOf((Module)m, v));
            v++;
        }
        TEST_ASSERT_EQUAL_STRING("unknown_status", nameOf((Module)m, v));
        TEST_ASSERT_EQUAL_STRING("unknown_status", nameOf((Module)m, 99));
    }
}

/* the NULL-pointer code is what each module returns for a NULL argument */
void test_null_arguments_give_the_null_pointer_code(void)
{
    SimConfig cfg;
    SimStream stream;
    SimConfigDefault(&cfg);
    TEST_ASSERT_EQUAL_INT(SIM_RNG_ERR_NULL_POINTER, SimRngSeed(NULL, 1u));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_NULL_POINTER, TruthInitialise(NULL, &cfg.motion));
    TEST_ASSERT_EQUAL_INT(GYRO_ERR_NULL_POINTER, GyroModelInitialise(NULL, NULL, 1u));
    TEST_ASSERT_EQUAL_INT(SIM_ERR_NULL_POINTER, SimStreamInitialise(NULL, &cfg));
    TEST_ASSERT_EQUAL_INT(SIM_ERR_NULL_POINTER, SimStreamInitialise(&stream, NULL));
}
