/*
 * test_coneatt_robust.c — bad input at the library API (project issue #7), both precision twins:
 * NULL at every pointer of every public function, a state never initialised, an initialised
 * state with one field corrupted (NaN/Inf in every real it holds, an impossible step phase, a bit
 * off the guard), calls in an unexpected order, NaN/Inf/huge rates at every step phase and at the
 * limit, sample rates <= 0 or out of range, the nutation driven to zero, settings that would let a
 * step overflow the angle arithmetic (found by tests/fuzz, harness coneatt) and the int32
 * revolution counters at their end. Expected: a status, the state byte for byte unchanged,
 * nothing written through an output pointer, no NaN out.
 *
 * test_coneatt.c already covers the float32 twin's basic cases; this adds what it lacks. The
 * test bodies are written once (tests/reliability/coneatt_robust_twin.inc) for both twins.
 */
#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#include "coneatt.h"
#include "static_cone.h"
#include "unity.h"

void setUp(void) {}
void tearDown(void) {}

#define CA_TWIN 32
#include "coneatt_twin.h"
#include "coneatt_robust_twin.inc"
#include "coneatt_edges_twin.inc"
#undef CA_TWIN
#define CA_TWIN 64
#include "coneatt_twin.h"
#include "coneatt_robust_twin.inc"
#include "coneatt_edges_twin.inc"

/* issue 11, item 12 (tests/unit/coneatt_edges_twin.inc) */
void test_NutationOutsideZeroPi_Refused_f32(void)
{
    EdgeNutationOutsideZeroPi_f32();
}
void test_NutationOutsideZeroPi_Refused_f64(void)
{
    EdgeNutationOutsideZeroPi_f64();
}
void test_SampleIndex_RefusesToWrap_f32(void)
{
    EdgeSampleIndexDoesNotWrap_f32();
}
void test_SampleIndex_RefusesToWrap_f64(void)
{
    EdgeSampleIndexDoesNotWrap_f64();
}
void test_CorrectionSkips_Saturate_f32(void)
{
    EdgeCorrectionSkipsSaturate_f32();
}
void test_CorrectionSkips_Saturate_f64(void)
{
    EdgeCorrectionSkipsSaturate_f64();
}
void test_PureFunctions_RefuseNonFinite_f32(void)
{
    EdgePureFunctionsRefuseNonFinite_f32();
}
void test_PureFunctions_RefuseNonFinite_f64(void)
{
    EdgePureFunctionsRefuseNonFinite_f64();
}

void test_NullPointers_f32(void)
{
    NullPointers_f32();
}
void test_NullPointers_f64(void)
{
    NullPointers_f64();
}
void test_UninitialisedState_f32(void)
{
    UninitialisedState_f32();
}
void test_UninitialisedState_f64(void)
{
    UninitialisedState_f64();
}
void test_CorruptedFieldsBeyondGuard_f32(void)
{
    CorruptedFields_f32();
}
void test_CorruptedFieldsBeyondGuard_f64(void)
{
    CorruptedFields_f64();
}
void test_CallsInUnexpectedOrder_f32(void)
{
    WrongOrder_f32();
}
void test_CallsInUnexpectedOrder_f64(void)
{
    WrongOrder_f64();
}
void test_NaNInfHugeRates_EveryStepPhase_f32(void)
{
    BadRates_f32();
}
void test_NaNInfHugeRates_EveryStepPhase_f64(void)
{
    BadRates_f64();
}
void test_SampleRateNotPositiveOrOutOfRange_f32(void)
{
    BadSampleRate_f32();
}
void test_SampleRateNotPositiveOrOutOfRange_f64(void)
{
    BadSampleRate_f64();
}
void test_NutationToZero_RefusedAndStaysRefused_f32(void)
{
    NutationToZero_f32();
}
void test_NutationToZero_RefusedAndStaysRefused_f64(void)
{
    NutationToZero_f64();
}
void test_ExtremeSettings_StepOutOfRangeRefused_f32(void)
{
    ExtremeSettingsNoOverflow_f32();
}
void test_ExtremeSettings_StepOutOfRangeRefused_f64(void)
{
    ExtremeSettingsNoOverflow_f64();
}
void test_RevolutionCounter_RefusedAtInt32Limit_f32(void)
{
    RevolutionCounterLimit_f32();
}
void test_RevolutionCounter_RefusedAtInt32Limit_f64(void)
{
    RevolutionCounterLimit_f64();
}

void test_StatusNames_EveryValue(void)
{
    TEST_ASSERT_EQUAL_STRING("ok", ConeattStatusName(CONEATT_OK));
    TEST_ASSERT_EQUAL_STRING("null_pointer", ConeattStatusName(CONEATT_ERR_NULL_POINTER));
    TEST_ASSERT_EQUAL_STRING("not_initialised", ConeattStatusName(CONEATT_ERR_NOT_INITIALISED));
    TEST_ASSERT_EQUAL_STRING("invalid_settings", ConeattStatusName(CONEATT_ERR_INVALID_SETTINGS));
    TEST_ASSERT_EQUAL_STRING("non_finite_input", ConeattStatusName(CONEATT_ERR_NON_FINITE_INPUT));
    TEST_ASSERT_EQUAL_STRING("singular_nutation", ConeattStatusName(CONEATT_ERR_SINGULAR_NUTATION));
    TEST_ASSERT_EQUAL_STRING("input_range", ConeattStatusName(CONEATT_ERR_INPUT_RANGE));
    TEST_ASSERT_EQUAL_STRING("too_few_samples", ConeattStatusName(CONEATT_ERR_TOO_FEW_SAMPLES));
    TEST_ASSERT_EQUAL_STRING("not_at_rest", ConeattStatusName(CONEATT_ERR_NOT_AT_REST));
    TEST_ASSERT_EQUAL_STRING("unknown_status", ConeattStatusName((ConeattStatus)9));
    TEST_ASSERT_EQUAL_STRING("unknown_status", ConeattStatusName((ConeattStatus)-1));
}
