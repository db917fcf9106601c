/*
 * test_truth.c — host_sim/truth.c: eq. (2) closed form vs eq. (3), dynamic-coning derivatives vs
 * finite differences of the angles, long-run angle precision against integer arithmetic.
 * Expected values are computed here from the formulas (plain double at short times, exact integer
 * arithmetic at long times), not by the code under test.
 */
#include <math.h>
#include <stdint.h>

#include "coneatt.h"
#include "truth.h"
#include "unity.h"

#define PI_D 3.14159265358979323846
#define DEG  (PI_D / 180.0)

void setUp(void) {}
void tearDown(void) {}

static TruthMotion staticMotion(void)
{
    TruthMotion m = { 0 };
    m.precession0Deg = 30.0;
    m.spin0Deg = -50.0;
    m.alpha0Deg = 5.0;
    m.coningDps = 180.0;
    m.spinDps = 1440.0;
    return m;
}

static TruthMotion dynamicMotion(void)
{
    TruthMotion m = { 0 };
    m.precession0Deg = 10.0;
    m.spin0Deg = 20.0;
    m.alpha0Deg = 5.0;
    m.alphaRateDps = 0.2;
    m.coningDps = 180.0;
    m.coningAccelDps2 = 5.0;
    m.spinDps = 1440.0;
    m.spinAccelDps2 = 30.0;
    m.rippleDeg = 0.5;
    m.rippleHz = 2.0;
    m.ripplePhaseDeg = 30.0;
    return m;
}

static double turnsValue(const SimTurns *a)
{
    return (double)a->turns + a->frac;
}

/* Eq. (2) with the test's own arithmetic (short t: plain double is exact enough). */
void test_static_rates_match_eq2_written_here(void)
{
    const TruthMotion m = staticMotion();
    TruthModel model;
    TruthState s;
    const double times[4] = { 0.0, 0.123, 1.5, 7.25 };
    uint32_t i;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthInitialise(&model, &m));
    TEST_ASSERT_EQUAL_UINT32(1u, TruthIsStatic(&model));
    for (i = 0u; i < 4u; ++i) {
        const double t = times[i];
        const double omega = 180.0 * DEG;
        const double alpha = 5.0 * DEG;
        const double phi =
            (30.0 - (-50.0)) * DEG + (180.0 - 1440.0) * DEG * t; /* φ0 = δ1_0 − δ3_0 */
        TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthAtTime(&model, t, 0.0, &s));
        TEST_ASSERT_DOUBLE_WITHIN(1e-13, omega * (cos(alpha) - 1.0) + 1440.0 * DEG, s.bodyRates.x);
        TEST_ASSERT_DOUBLE_WITHIN(1e-13, -omega * cos(phi) * sin(alpha), s.bodyRates.y);
        TEST_ASSERT_DOUBLE_WITHIN(1e-13, -omega * sin(phi) * sin(alpha), s.bodyRates.z);
    }
    /* at t = 0 the phase is 80°: ωy = −Ω sin α cos 80° (a sign or phase slip would show here) */
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthAtTime(&model, 0.0, 0.0, &s));
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, -PI_D * sin(5.0 * DEG) * 0.17364817766693033, s.bodyRates.y);
}

/* Eq. (2) closed form vs eq. (3) (library) on the truth's angles: agree to 1e-12 rad/s. */
void test_static_eq2_agrees_with_eq3_to_1e12(void)
{
    const TruthMotion m = staticMotion();
    TruthModel model;
    uint32_t i;
    double worst = 0.0;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthInitialise(&model, &m));
    for (i = 0u; i <= 2000u; ++i) {
        const uint64_t n = (uint64_t)i * 59999u + 7u; /* up to 120 s at 1 kHz */
        TruthState s;
        ConeattCone_f64 angles;
        ConeattVector3_f64 eq3;
        TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthAtSample(&model, n, 1000.0, &s));
        angles.precession = SimTurnsFracRad(&s.precession);
        angles.nutation = s.nutationRad;
        angles.spin = SimTurnsFracRad(&s.spin);
        TEST_ASSERT_EQUAL_INT(CONEATT_OK,
                              ConeattBodyRatesFromCone_f64(&angles, &s.coneRates, &eq3));
        worst = fmax(worst, fabs(eq3.x - s.bodyRates.x));
        worst = fmax(worst, fabs(eq3.y - s.bodyRates.y));
        worst = fmax(worst, fabs(eq3.z - s.bodyRates.z));
    }
    TEST_ASSERT_TRUE_MESSAGE(worst < 1e-12, "eq. (2) and eq. (3) differ by more than 1e-12 rad/s");
}

void test_static_cone_rates_and_nutation(void)
{
    const TruthMotion m = staticMotion();
    TruthModel model;
    TruthState s;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthInitialise(&model, &m));
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthAtTime(&model, 3.0, 0.0, &s));
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 180.0 * DEG, s.coneRates.precession);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 0.0, s.coneRates.nutation);
    TEST_ASSERT_DOUBLE_WITHIN(1e-13, 1440.0 * DEG, s.coneRates.spin);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 5.0 * DEG, s.nutationRad);
    /* δ1(3 s) = 30° + 540° = 570° = 1 turn + 210°; δ3 = −50° + 4320° = 11 turns + 310° */
    TEST_ASSERT_EQUAL_INT64(1, s.precession.turns);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 210.0 / 360.0, s.precession.frac);
    TEST_ASSERT_EQUAL_INT64(11, s.spin.turns);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 310.0 / 360.0, s.spin.frac);
}

/* Dynamic cone: angle formulas and exact derivatives, written out here at short times. */
void test_dynamic_angles_and_rates_formulas(void)
{
    const TruthMotion m = dynamicMotion();
    TruthModel model;
    TruthState s;
    const double t = 0.37;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthInitialise(&model, &m));
    TEST_ASSERT_EQUAL_UINT32(0u, TruthIsStatic(&model));
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthAtTime(&model, t, 0.0, &s));
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, (10.0 + 180.0 * t + 0.5 * 5.0 * t * t) / 360.0,
                              turnsValue(&s.precession));
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, (20.0 + 1440.0 * t + 0.5 * 30.0 * t * t) / 360.0,
                              turnsValue(&s.spin));
    TEST_ASSERT_DOUBLE_WITHIN(
        1e-14, (5.0 + 0.2 * t + 0.5 * sin(2.0 * PI_D * 2.0 * t + 30.0 * DEG)) * DEG, s.nutationRad);
    TEST_ASSERT_DOUBLE_WITHIN(1e-14, (180.0 + 5.0 * t) * DEG, s.coneRates.precession);
    TEST_ASSERT_DOUBLE_WITHIN(
        1e-14, (0.2 + 0.5 * 2.0 * PI_D * 2.0 * cos(2.0 * PI_D * 2.0 * t + 30.0 * DEG)) * DEG,
        s.coneRates.nutation);
    TEST_ASSERT_DOUBLE_WITHIN(1e-13, (1440.0 + 30.0 * t) * DEG, s.coneRates.spin);
}

/* Dynamic cone: the exact derivatives agree with central differences of the angles, and the body
 * rates with eq. (3) fed those differences. h = 1e-4 s: truncation ≈ A(2πf)³h²/6 = 3e-8 rad/s. */
void test_dynamic_rates_match_central_difference(void)
{
    const TruthMotion m = dynamicMotion();
    TruthModel model;
    const double times[4] = { 0.3, 7.77, 31.25, 55.5 };
    const double h = 1e-4;
    uint32_t i;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthInitialise(&model, &m));
    for (i = 0u; i < 4u; ++i) {
        const double t = times[i];
        TruthState s;
        TruthState sp;
        TruthState sm;
        ConeattCone_f64 fd;
        ConeattCone_f64 angles;
        ConeattVector3_f64 body;
        TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthAtTime(&model, t, 0.0, &s));
        TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthAtTime(&model, t + h, 0.0, &sp));
        TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthAtTime(&model, t - h, 0.0, &sm));
        fd.precession = 2.0 * PI_D * SimTurnsDiff(&sp.precession, &sm.precession) / (2.0 * h);
        fd.nutation = (sp.nutationRad - sm.nutationRad) / (2.0 * h);
        fd.spin = 2.0 * PI_D * SimTurnsDiff(&sp.spin, &sm.spin) / (2.0 * h);
        TEST_ASSERT_DOUBLE_WITHIN(2e-7, fd.precession, s.coneRates.precession);
        TEST_ASSERT_DOUBLE_WITHIN(2e-7, fd.nutation, s.coneRates.nutation);
        TEST_ASSERT_DOUBLE_WITHIN(2e-7, fd.spin, s.coneRates.spin);
        angles.precession = SimTurnsFracRad(&s.precession);
        angles.nutation = s.nutationRad;
        angles.spin = SimTurnsFracRad(&s.spin);
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattBodyRatesFromCone_f64(&angles, &fd, &body));
        TEST_ASSERT_DOUBLE_WITHIN(1e-6, body.x, s.bodyRates.x);
        TEST_ASSERT_DOUBLE_WITHIN(1e-6, body.y, s.bodyRates.y);
        TEST_ASSERT_DOUBLE_WITHIN(1e-6, body.z, s.bodyRates.z);
    }
}

/* 300.125 rev/s (108045 °/s) + 1 rev/s² (720 °/s²) at sample 119999 of 1 kHz (t = 119.999 s).
 * In micro-turns, exactly: 300125·n + n² = 36014699875 + 14399760001 = 50414459876, i.e. 50414
 * turns + 0.459876. A plain double product would be off by ~1e-11 turn. */
void test_long_run_spin_precision(void)
{
    TruthMotion m = staticMotion();
    TruthModel model;
    TruthState s;
    const uint64_t n = 119999u;
    const uint64_t microTurns = 300125u * n + n * n;
    m.precession0Deg = 0.0;
    m.spin0Deg = 0.0;
    m.spinDps = 108045.0;
    m.spinAccelDps2 = 720.0;
    TEST_ASSERT_EQUAL_UINT64(50414459876u, microTurns);
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthInitialise(&model, &m));
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthAtSample(&model, n, 1000.0, &s));
    TEST_ASSERT_EQUAL_INT64((int64_t)(microTurns / 1000000u), s.spin.turns);
    TEST_ASSERT_DOUBLE_WITHIN(1e-13, (double)(microTurns % 1000000u) / 1e6, s.spin.frac);
    /* precession 0.5 turn/s: 0.5·119.999 = 59.9995 turns */
    TEST_ASSERT_EQUAL_INT64(59, s.precession.turns);
    TEST_ASSERT_DOUBLE_WITHIN(1e-13, 0.9995, s.precession.frac);
    /* spin rate at t: 108045 + 720·119.999 °/s */
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, (108045.0 + 720.0 * 119.999) * DEG, s.coneRates.spin);
}

/* 300 rev/s for 120 s: exactly 36,000 turns, fraction 0 (or just below 1). */
void test_long_run_whole_turns(void)
{
    TruthMotion m = staticMotion();
    TruthModel model;
    TruthState s;
    double frac;
    m.spin0Deg = 0.0;
    m.spinDps = 108000.0;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthInitialise(&model, &m));
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthAtSample(&model, 120000u, 1000.0, &s));
    frac = (s.spin.frac > 0.5) ? (s.spin.frac - 1.0) : s.spin.frac;
    TEST_ASSERT_EQUAL_INT64(36000, s.spin.turns + ((s.spin.frac > 0.5) ? 1 : 0));
    TEST_ASSERT_DOUBLE_WITHIN(1e-14, 0.0, frac);
}

void test_turns_helpers(void)
{
    const SimTurns a = { 1000000, 0.25 };
    const SimTurns b = { 999998, 0.75 };
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 1.5, SimTurnsDiff(&a, &b));
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 0.5 * PI_D, SimTurnsFracRad(&a));
    TEST_ASSERT_DOUBLE_WITHIN(1e-8, 2.0 * PI_D * 1000000.25, SimTurnsToRad(&a));
    TEST_ASSERT_TRUE(isnan(SimTurnsDiff(NULL, &b)));
}

void test_nutation_bounds(void)
{
    TruthMotion m = dynamicMotion();
    TruthModel model;
    double lo = 0.0;
    double hi = 0.0;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthInitialise(&model, &m));
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthNutationBounds(&model, 10.0, &lo, &hi));
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, (5.0 - 0.5) * DEG, lo);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, (5.0 + 2.0 + 0.5) * DEG, hi);
    m.alphaRateDps = -0.2;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthInitialise(&model, &m));
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthNutationBounds(&model, 10.0, &lo, &hi));
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, (5.0 - 2.0 - 0.5) * DEG, lo);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, (5.0 + 0.5) * DEG, hi);
}

void test_errors(void)
{
    TruthMotion m = staticMotion();
    TruthModel model;
    TruthState s;
    ConeattVector3_f64 w;
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_NULL_POINTER, TruthInitialise(NULL, &m));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_NULL_POINTER, TruthInitialise(&model, NULL));
    m.coningDps = (double)NAN;
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_NON_FINITE, TruthInitialise(&model, &m));
    m = dynamicMotion();
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthInitialise(&model, &m));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_NOT_STATIC, TruthStaticRatesEq2(&model, 1.0, 0.0, &w));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_NON_FINITE, TruthAtTime(&model, (double)INFINITY, 0.0, &s));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_RANGE, TruthAtSample(&model, 1u, 0.0, &s));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_RANGE, TruthAtTime(&model, 1e20, 0.0, &s));
}
