/*
 * test_coneatt_prefilter_branches.c — the measurement pre-processing's branches the other prefilter
 * tests leave untaken (issue #7's coverage goal, docs/COVERAGE.md), both precision twins: every
 * settings field at and beyond the ends of its range, every check of a corrupted state (at a fit
 * sample and between fit samples), the radial-frequency estimate's rejections (no radial rate, a
 * reversed phasor, a standing one), the fit window at its cap, the counters at 2^32 − 1, and the
 * pre-launch rest biases' whole contract.
 *
 * The bodies are written once (coneatt_prefilter_branches_twin.inc) for both twins.
 */
#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "coneatt.h"
#include "coneatt_prefilter.h"
#include "unity.h"

void setUp(void) {}
void tearDown(void) {}

#define CA_TWIN 32
#include "coneatt_twin.h"
#include "coneatt_prefilter_branches_twin.inc"
#undef CA_TWIN
#define CA_TWIN 64
#include "coneatt_twin.h"
#include "coneatt_prefilter_branches_twin.inc"

void test_Prefilter_SettingsEdges_f32(void)
{
    PfSettingsEdges_f32();
}
void test_Prefilter_SettingsEdges_f64(void)
{
    PfSettingsEdges_f64();
}
void test_Prefilter_CorruptStateRefused_f32(void)
{
    PfCorruptStates_f32();
}
void test_Prefilter_CorruptStateRefused_f64(void)
{
    PfCorruptStates_f64();
}
void test_Prefilter_CorruptBetweenFitSamples_f32(void)
{
    PfCorruptLightPath_f32();
}
void test_Prefilter_CorruptBetweenFitSamples_f64(void)
{
    PfCorruptLightPath_f64();
}
void test_Prefilter_PassThroughWithoutRemoval_f32(void)
{
    PfPassThrough_f32();
}
void test_Prefilter_PassThroughWithoutRemoval_f64(void)
{
    PfPassThrough_f64();
}
void test_Prefilter_WindowAtItsCap_f32(void)
{
    PfWindowCap_f32();
}
void test_Prefilter_WindowAtItsCap_f64(void)
{
    PfWindowCap_f64();
}
void test_RestBias_Contract_f32(void)
{
    RbContract_f32();
}
void test_RestBias_Contract_f64(void)
{
    RbContract_f64();
}
void test_RestBias_Statistics_f32(void)
{
    RbStatistics_f32();
}
void test_RestBias_Statistics_f64(void)
{
    RbStatistics_f64();
}
void test_Prefilter_FilterFallbackBeyond90Degrees_f32(void)
{
    PfFilterFallback_f32();
}
void test_Prefilter_FilterFallbackBeyond90Degrees_f64(void)
{
    PfFilterFallback_f64();
}
