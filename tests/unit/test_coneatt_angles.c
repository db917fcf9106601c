/*
 * test_coneatt_angles.c — the update's angle arithmetic on large steps (issue #7's coverage goal,
 * docs/COVERAGE.md), both precision twins, against the closed form of a cone with constant rates
 * (coneatt_angles_twin.inc): at fs = 50 Hz a spin of 100 rad/s turns the phase by 1.94 rad per
 * sample, so the RK4 stages turn (cos φ, sin φ) by more than π/4 (a full sin/cos of the offset,
 * not the kernel), a nutation rate of 0.5 rad/s turns δ2 by 0.01 rad > 2^-10 per half step (the
 * kernel, not the series), and the radial phase of the correction is unwrapped over whole turns.
 * With constant cone rates RK4 is exact (eq. (4) gives the same rates at every stage state that
 * lies on the closed form, and every stage state does): what remains is rounding, bounded here
 * by 2e-6 rad in float32 (a few ulp of the 100 rad spin) and 1e-11 rad in float64.
 */
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include "coneatt.h"
#include "unity.h"

void setUp(void) {}
void tearDown(void) {}

#define CA_TWIN 32
#include "coneatt_twin.h"
#include "coneatt_angles_twin.inc"
#undef CA_TWIN
#define CA_TWIN 64
#include "coneatt_twin.h"
#include "coneatt_angles_twin.inc"

static const AngCone_f64 nutating = { 3.0, 0.5, 0.5, 100.0 };
static const AngCone_f64 steady = { 3.0, 0.5, 0.0, 100.0 };

/* The cone m at 50 Hz for 51 samples in one twin; the error bound of that twin. */
static void CheckCone(bool f64, const AngCone_f64 *m, ConeattCorrection mode)
{
    const AngCone_f32 m32 = { m->coning, m->nutation, m->rate, m->spin };
    const double err =
        f64 ? AngMaxError_f64(m, 50.0, 51, mode) : AngMaxError_f32(&m32, 50.0, 51, mode);
    printf("  cone (nutation rate %g rad/s, correction %d), 50 Hz, %s: max error %.3e rad\n",
           m->rate, (int)mode, f64 ? "f64" : "f32", err);
    TEST_ASSERT_TRUE(err < (f64 ? 1e-11 : 2e-6));
}

void test_LargeSteps_NutatingCone_f32(void)
{
    CheckCone(false, &nutating, CONEATT_CORRECTION_NONE);
}
void test_LargeSteps_NutatingCone_f64(void)
{
    CheckCone(true, &nutating, CONEATT_CORRECTION_NONE);
}
void test_LargeSteps_SteadyConeCorrected_f32(void)
{
    CheckCone(false, &steady, CONEATT_CORRECTION_PAPER);
}
void test_LargeSteps_SteadyConeCorrected_f64(void)
{
    CheckCone(true, &steady, CONEATT_CORRECTION_PAPER);
}
