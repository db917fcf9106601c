/*
 * test_coneatt_coverage.c — library paths the other tests do not take (project issue #7: at least
 * 95 % of lib/coneatt's branches from the unit tests, each twin counted on its own; see
 * docs/COVERAGE.md), both precision twins: every settings field out of its documented range and
 * the range ends; the radial-gyro correction with negative spin (eq. 20 takes the sign of wx);
 * the correction skipped without radial rate; the accumulated roll correction at the end of its
 * revolution counter; steps whose increments are beyond the angle arithmetic.
 *
 * The bodies are written once (tests/reliability/coneatt_coverage_twin.inc) for both twins.
 */
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "coneatt.h"
#include "static_cone.h"
#include "unity.h"

void setUp(void) {}
void tearDown(void) {}

#define CA_TWIN 32
#include "coneatt_twin.h"
#include "coneatt_coverage_twin.inc"
#undef CA_TWIN
#define CA_TWIN 64
#include "coneatt_twin.h"
#include "coneatt_coverage_twin.inc"

void test_SettingsOutOfRange_EachField_f32(void)
{
    SettingsRanges_f32();
}
void test_SettingsOutOfRange_EachField_f64(void)
{
    SettingsRanges_f64();
}
void test_Correction_NegativeSpinAndConing_f32(void)
{
    CorrectionNegativeSpin_f32();
}
void test_Correction_NegativeSpinAndConing_f64(void)
{
    CorrectionNegativeSpin_f64();
}
void test_Correction_SkippedWithoutRadialRate_f64(void)
{
    CorrectionSkipped_f64();
}
void test_Correction_SkippedWithoutRadialRate_f32(void)
{
    CorrectionSkipped_f32();
}
void test_Correction_RevolutionCounterLimit_f32(void)
{
    CorrectionCounterLimit_f32();
}
void test_Correction_RevolutionCounterLimit_f64(void)
{
    CorrectionCounterLimit_f64();
}
void test_StepIncrementsOutOfRange_Refused_f32(void)
{
    StepOutOfRangeSweep_f32();
}
void test_StepIncrementsOutOfRange_Refused_f64(void)
{
    StepOutOfRangeSweep_f64();
}
