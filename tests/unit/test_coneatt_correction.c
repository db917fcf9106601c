/*
 * test_coneatt_correction.c — switching the roll-correction mode of a running state
 * (ConeattSetCorrection, ConeattGetCorrection), both precision twins: applied at the next RK4 step
 * boundary, nothing else changed, the state untouched on every error.
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "coneatt.h"
#include "static_cone.h"
#include "unity.h"

void setUp(void) {}
void tearDown(void) {}

#define CA_TWIN 32
#include "coneatt_twin.h"
#include "coneatt_correction_twin.inc"
#undef CA_TWIN
#define CA_TWIN 64
#include "coneatt_twin.h"
#include "coneatt_correction_twin.inc"

void test_SetCorrection_TwoSamplesHeld_AppliedAtTheNextBoundary_f32(void)
{
    SwitchAtNextBoundary_f32(2u);
}
void test_SetCorrection_TwoSamplesHeld_AppliedAtTheNextBoundary_f64(void)
{
    SwitchAtNextBoundary_f64(2u);
}
void test_SetCorrection_OneSampleHeld_AppliedAtTheNextBoundary_f32(void)
{
    SwitchAtNextBoundary_f32(1u);
}
void test_SetCorrection_OneSampleHeld_AppliedAtTheNextBoundary_f64(void)
{
    SwitchAtNextBoundary_f64(1u);
}
void test_SetCorrection_BeforeTheFirstSample_FromTheFirstStep_f32(void)
{
    SwitchBeforeFirstSample_f32();
}
void test_SetCorrection_BeforeTheFirstSample_FromTheFirstStep_f64(void)
{
    SwitchBeforeFirstSample_f64();
}
void test_SetCorrection_LaterCallReplacesThePending_f32(void)
{
    SwitchBackBeforeBoundary_f32();
}
void test_SetCorrection_LaterCallReplacesThePending_f64(void)
{
    SwitchBackBeforeBoundary_f64();
}
void test_SetCorrection_Errors_StateUnchanged_f32(void)
{
    SetCorrectionErrors_f32();
}
void test_SetCorrection_Errors_StateUnchanged_f64(void)
{
    SetCorrectionErrors_f64();
}
