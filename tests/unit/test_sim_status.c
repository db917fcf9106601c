/*
 * test_sim_status.c — the status enums of host_sim have the one shape of the tree (OK = 0,
 * NULL_POINTER = 1, then the module's codes) and each has a name function beside it:
 * SimRngStatusName, TruthStatusName, GyroStatusName, SimStatusName. The expected names are written
 * here, not taken from the code; an unknown value names itself "unknown_status".
 */
#include <string.h>

#include "gyro_model.h"
#include "rng.h"
#include "scenario.h"
#include "truth.h"
#include "unity.h"

void setUp(void) {}
void tearDown(void) {}

void test_every_status_enum_starts_ok_then_null_pointer(void)
{
    TEST_ASSERT_EQUAL_INT(0, SIM_RNG_OK);
    TEST_ASSERT_EQUAL_INT(1, SIM_RNG_ERR_NULL_POINTER);
    TEST_ASSERT_EQUAL_INT(0, TRUTH_OK);
    TEST_ASSERT_EQUAL_INT(1, TRUTH_ERR_NULL_POINTER);
    TEST_ASSERT_EQUAL_INT(0, GYRO_OK);
    TEST_ASSERT_EQUAL_INT(1, GYRO_ERR_NULL_POINTER);
    TEST_ASSERT_EQUAL_INT(0, SIM_OK);
    TEST_ASSERT_EQUAL_INT(1, SIM_ERR_NULL_POINTER);
}

void test_rng_status_names(void)
{
    TEST_ASSERT_EQUAL_STRING("ok", SimRngStatusName(SIM_RNG_OK));
    TEST_ASSERT_EQUAL_STRING("null_pointer", SimRngStatusName(SIM_RNG_ERR_NULL_POINTER));
    TEST_ASSERT_EQUAL_STRING("rejects", SimRngStatusName(SIM_RNG_ERR_REJECTS));
    TEST_ASSERT_EQUAL_STRING("unknown_status", SimRngStatusName((SimRngStatus)99));
}

void test_truth_status_names(void)
{
    TEST_ASSERT_EQUAL_STRING("ok", TruthStatusName(TRUTH_OK));
    TEST_ASSERT_EQUAL_STRING("null_pointer", TruthStatusName(TRUTH_ERR_NULL_POINTER));
    TEST_ASSERT_EQUAL_STRING("non_finite", TruthStatusName(TRUTH_ERR_NON_FINITE));
    TEST_ASSERT_EQUAL_STRING("range", TruthStatusName(TRUTH_ERR_RANGE));
    TEST_ASSERT_EQUAL_STRING("not_static", TruthStatusName(TRUTH_ERR_NOT_STATIC));
    TEST_ASSERT_EQUAL_STRING("library", TruthStatusName(TRUTH_ERR_LIBRARY));
    TEST_ASSERT_EQUAL_STRING("unknown_status", TruthStatusName((TruthStatus)99));
}

void test_gyro_status_names(void)
{
    TEST_ASSERT_EQUAL_STRING("ok", GyroStatusName(GYRO_OK));
    TEST_ASSERT_EQUAL_STRING("null_pointer", GyroStatusName(GYRO_ERR_NULL_POINTER));
    TEST_ASSERT_EQUAL_STRING("settings", GyroStatusName(GYRO_ERR_SETTINGS));
    TEST_ASSERT_EQUAL_STRING("rng", GyroStatusName(GYRO_ERR_RNG));
    TEST_ASSERT_EQUAL_STRING("input", GyroStatusName(GYRO_ERR_INPUT));
    TEST_ASSERT_EQUAL_STRING("unknown_status", GyroStatusName((GyroStatus)99));
}

void test_sim_status_names(void)
{
    TEST_ASSERT_EQUAL_STRING("ok", SimStatusName(SIM_OK));
    TEST_ASSERT_EQUAL_STRING("null_pointer", SimStatusName(SIM_ERR_NULL_POINTER));
    TEST_ASSERT_EQUAL_STRING("end", SimStatusName(SIM_END));
    TEST_ASSERT_EQUAL_STRING("setup", SimStatusName(SIM_ERR_SETUP));
    TEST_ASSERT_EQUAL_STRING("truth", SimStatusName(SIM_ERR_TRUTH));
    TEST_ASSERT_EQUAL_STRING("gyro", SimStatusName(SIM_ERR_GYRO));
    TEST_ASSERT_EQUAL_STRING("library", SimStatusName(SIM_ERR_LIBRARY));
    TEST_ASSERT_EQUAL_STRING("callback", SimStatusName(SIM_ERR_CALLBACK));
    TEST_ASSERT_EQUAL_STRING("unknown_status", SimStatusName((SimStatus)99));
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
