/*
 * coneatt_coverage_twin.inc — library paths the accuracy and bad-input tests do not take, for one
 * precision twin. Included by tests/unit/test_coneatt_coverage.c once per twin, in the twin
 * vocabulary of coneatt_twin.h (CA_REAL, CA_NAME(name), CA_C(literal), CA_TINY). Expected values come from the settings' documented ranges (coneatt_api.inc), the
 * paper's closed-form cone (eq. 2, written here) and the documented error contract.
 */

static void CA_NAME(ExpectInvalid)(const CA_NAME(ConeattSettings) * c)
{
    CA_NAME(ConeattState) s;
    CA_NAME(ConeattState) before;
    (void)memset(&s, 0x6B, sizeof(s));
    (void)memcpy(&before, &s, sizeof(s));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS, CA_NAME(ConeattInitialise)(&s, c));
    TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));
}

static void CA_NAME(ExpectValid)(const CA_NAME(ConeattSettings) * c)
{
    CA_NAME(ConeattState) s;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattInitialise)(&s, c));
}

/* Every settings field outside its documented range, one at a time; the range ends accepted. */
static void CA_NAME(SettingsRanges)(void)
{
    const CA_REAL nan = (CA_REAL)NAN;
    const CA_REAL inf = (CA_REAL)INFINITY;
    const CA_REAL quarterPi = (CA_REAL)(3.14159265358979323846 / 4.0);
    /* an angle below 0 whose sine is positive: sin(-2pi + 0.1) = sin(0.1) */
    const CA_REAL negativeWithPositiveSine = (CA_REAL)(-2.0 * 3.14159265358979323846 + 0.1);
    CA_NAME(ConeattSettings) c;
    int i;
    for (i = 0; i < 25; i++) {
        c = CA_NAME(coneattSettingsDefault);
        switch (i) {
        case 0: c.sampleRateHz = CA_C(2.0e6); break;
        case 1: c.initial.precession = nan; break;
        case 2: c.initial.nutation = nan; break;
        case 3: c.initial.spin = inf; break;
        case 4: c.initial.precession = CA_C(1.5e6); break;
        case 5: c.initial.spin = CA_C(-1.5e6); break;
        case 6: c.correction = (ConeattCorrection)3; break; /* 2 is ROBUST */
        case 7: c.nutationLimitRad = nan; break;
        case 8: c.nutationLimitRad = CA_C(-0.01); break;
        case 9: c.nutationLimitRad = CA_C(0.8); break;   /* > pi/4 */
        case 10: c.initial.nutation = CA_C(1e-6); break; /* sin below the limit */
        case 11: c.initial.nutation = negativeWithPositiveSine; break;
        case 12: c.referenceNutationRad = nan; break;
        case 13: c.referenceNutationRad = CA_C(1e-6); break; /* sin below the limit */
        case 14: c.referenceNutationRad = negativeWithPositiveSine; break;
        case 15: c.minRadialRateRadps = inf; break;
        case 16: c.minRadialRateRadps = CA_C(-1e-3); break;
        case 17: c.maxRateRadps = nan; break;
        case 18: c.maxRateRadps = CA_C(0.0); break;
        case 19: c.maxRateRadps = CA_C(1.5e5); break;
        case 20: c.initial.nutation = (CA_REAL)3.14159265358979323846; break;
        case 21: c.sampleRateHz = -inf; break;
        case 22: c.nutationLimitRad = CA_C(0.0); break;
        case 23: /* in range, but cot(reference) overflows to +Inf */
            c.nutationLimitRad = CA_TINY;
            c.referenceNutationRad = CA_C(4.0) * CA_TINY;
            break;
        default: c.referenceNutationRad = -inf; break;
        }
        CA_NAME(ExpectInvalid)(&c);
    }
    c = CA_NAME(coneattSettingsDefault);
    c.nutationLimitRad = quarterPi * CA_C(0.999999);
    c.initial.nutation = CA_C(1.0);
    c.referenceNutationRad = CA_C(1.0);
    CA_NAME(ExpectValid)(&c);
    c = CA_NAME(coneattSettingsDefault);
    c.maxRateRadps = CA_C(1.0e5);
    c.minRadialRateRadps = CA_C(0.0);
    c.initial.precession = CA_C(-1.0e6);
    c.initial.spin = CA_C(1.0e6);
    CA_NAME(ExpectValid)(&c);
}

/* The static cone of eq. (2): delta1 = W t, delta2 = a, delta3 = w0 t, phi = (W - w0) t. */
static CA_NAME(ConeattVector3)
    CA_NAME(ConeRates)(double coningDps, double spinDps, double alphaDeg, double t, double scaleX)
{
    double w[3];
    CA_NAME(ConeattVector3) v;
    StaticConeRates(coningDps, spinDps, alphaDeg, t, w);
    v.x = (CA_REAL)(w[0] * (1.0 + scaleX));
    v.y = (CA_REAL)w[1];
    v.z = (CA_REAL)w[2];
    return v;
}

/* Final roll error (deg) of 10 s at 1 kHz on the cone, against delta3 = w0 t. */
static double CA_NAME(RollErrorDeg)(double coningDps, double spinDps, double scaleX,
                                    ConeattCorrection mode)
{
    CA_NAME(ConeattState) s;
    CA_NAME(ConeattSettings) c = CA_NAME(coneattSettingsDefault);
    CA_NAME(ConeattAttitude) att;
    int i;
    c.correction = mode;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattInitialise)(&s, &c));
    for (i = 0; i <= 10000; i++) {
        const CA_NAME(ConeattVector3) v =
            CA_NAME(ConeRates)(coningDps, spinDps, 5.0, (double)i / 1000.0, scaleX);
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattUpdate)(&s, &v));
    }
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattGetAttitude)(&s, &att));
    return (CA_NAME(ConeattAngleToDouble)(&att.spin) -
            spinDps * 3.14159265358979323846 / 180.0 * (double)att.sampleIndex / 1000.0) *
           180.0 / 3.14159265358979323846;
}

/* Spin and coning both negative (the mirror image of the paper's cone): eq. (20) takes the sign
 * of delta1' cos delta2 from wx, here negative. Without gyro error the corrected roll follows the
 * truth; with k = 1e-3 on the longitudinal gyro the correction removes the drift as it does for
 * positive spin (test_coneatt.c), the uncorrected error being k wx cos(a) T ~ 14 deg. */
static void CA_NAME(CorrectionNegativeSpin)(void)
{
    const double clean = CA_NAME(RollErrorDeg)(-180.0, -1440.0, 0.0, CONEATT_CORRECTION_PAPER);
    const double none = CA_NAME(RollErrorDeg)(-180.0, -1440.0, 1e-3, CONEATT_CORRECTION_NONE);
    const double paper = CA_NAME(RollErrorDeg)(-180.0, -1440.0, 1e-3, CONEATT_CORRECTION_PAPER);
    printf("  negative spin: clean %.2e deg, k=1e-3 none %.3f deg, paper %.2e deg\n", clean, none,
           paper);
    TEST_ASSERT_TRUE(fabs(clean) < 0.01);
    TEST_ASSERT_TRUE(fabs(none) > 10.0);
    TEST_ASSERT_TRUE(fabs(paper) < 0.01 * fabs(none));
}

/* No radial rate: the radial phase is unobservable, the correction step is skipped and counted. */
static void CA_NAME(CorrectionSkipped)(void)
{
    CA_NAME(ConeattState) s;
    CA_NAME(ConeattAngle) corr;
    uint32_t skips = 0u;
    const CA_NAME(ConeattVector3) v = { CA_C(10.0), CA_C(0.0), CA_C(0.0) };
    int i;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK,
                          CA_NAME(ConeattInitialise)(&s, &CA_NAME(coneattSettingsDefault)));
    for (i = 0; i < 21; i++) {
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattUpdate)(&s, &v));
    }
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattGetRollCorrection)(&s, &corr, &skips));
    TEST_ASSERT_EQUAL_UINT32(10u, skips);
    TEST_ASSERT_EQUAL_DOUBLE(0.0, CA_NAME(ConeattAngleToDouble)(&corr));
}

/* The accumulated roll correction leaves its int32 revolution counter: a reference nutation of
 * 3.3e-13 rad (cot = 3e12, accepted: above a 1e-14 nutation limit) makes eq. (22)'s Sum 2 ~1e10
 * rad per step when the radial rate peaks at the middle sample (4 mrad/s between 1e-15 ones),
 * while the unwrap prediction (trapezoid, ~5e9 rad) still fits: Sum 1 + Sum 2 ~ 3e9 rad per
 * step, 5e8 turns. After a few steps the next one is refused, the state untouched. */
static void CA_NAME(CorrectionCounterLimit)(void)
{
    CA_NAME(ConeattState) s;
    CA_NAME(ConeattState) before;
    CA_NAME(ConeattSettings) c = CA_NAME(coneattSettingsDefault);
    CA_NAME(ConeattAngle) corr;
    uint32_t skips = 0u;
    ConeattStatus st = CONEATT_OK;
    int i;
    c.sampleRateHz = CA_C(1.0);
    c.nutationLimitRad = CA_C(1e-14);
    c.referenceNutationRad = CA_C(3.3e-13);
    c.initial.nutation = CA_C(0.5);
    c.minRadialRateRadps = CA_C(0.0);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattInitialise)(&s, &c));
    for (i = 0; (i < 200) && (st == CONEATT_OK); i++) {
        const CA_NAME(ConeattVector3) end = { CA_C(0.0), CA_C(1e-15), CA_C(0.0) };
        const CA_NAME(ConeattVector3) mid = { CA_C(0.0), CA_C(4e-3), CA_C(0.0) };
        (void)memcpy(&before, &s, sizeof(s));
        st = CA_NAME(ConeattUpdate)(&s, ((i % 2) == 0) ? &end : &mid);
    }
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INPUT_RANGE, st);
    TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattGetRollCorrection)(&s, &corr, &skips));
    TEST_ASSERT_EQUAL_UINT32(0u, skips);
    TEST_ASSERT_TRUE((corr.revolutions > 1000000000) || (corr.revolutions < -1000000000));
    TEST_ASSERT_TRUE(isfinite(corr.angle));
}

/* One step whose precession or spin increment is beyond the turn arithmetic: a sweep of nutations
 * next to the singular ones (0 and pi) and radial rates, one RK4 step each (fs = 1 Hz, h = 2 s).
 * Every step is OK or refused with the state untouched and the attitude finite; some are refused
 * with INPUT_RANGE (the precession rate ~ w_r / sin d2 exceeds 3e9 rad/s). */
static void CA_NAME(StepOutOfRangeSweep)(void)
{
    static const double nutations[] = { 1e-12,
                                        3e-12,
                                        1e-11,
                                        3e-11,
                                        1e-10,
                                        3.14159265358979 - 1e-5,
                                        3.14159265358979 - 3e-6,
                                        3.14159265358979 - 1e-6 };
    static const double radial[] = { 1e-2, 3e-2, 0.1, 0.3, 1.0, 3.0, 10.0, 3e4, 6e4, 9e4 };
    int refused = 0;
    size_t a;
    size_t b;
    int corr;
    for (corr = 0; corr < 2; corr++) {
        for (a = 0u; a < sizeof(nutations) / sizeof(nutations[0]); ++a) {
            for (b = 0u; b < sizeof(radial) / sizeof(radial[0]); ++b) {
                CA_NAME(ConeattState) s;
                CA_NAME(ConeattState) before;
                CA_NAME(ConeattSettings) c = CA_NAME(coneattSettingsDefault);
                const CA_NAME(ConeattVector3) v = { CA_C(1.0), (CA_REAL)radial[b], CA_C(0.0) };
                ConeattStatus st;
                c.sampleRateHz = CA_C(1.0);
                c.maxRateRadps = CA_C(1.0e5);
                c.nutationLimitRad = CA_C(1e-14);
                c.initial.nutation = (CA_REAL)nutations[a];
                c.referenceNutationRad = CA_C(0.0873);
                c.correction = (corr == 0) ? CONEATT_CORRECTION_NONE : CONEATT_CORRECTION_PAPER;
                TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattInitialise)(&s, &c));
                TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattUpdate)(&s, &v));
                TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattUpdate)(&s, &v));
                (void)memcpy(&before, &s, sizeof(s));
                st = CA_NAME(ConeattUpdate)(&s, &v);
                TEST_ASSERT_TRUE((st == CONEATT_OK) || (st == CONEATT_ERR_INPUT_RANGE) ||
                                 (st == CONEATT_ERR_SINGULAR_NUTATION));
                if (st != CONEATT_OK) {
                    TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));
                }
                if (st == CONEATT_ERR_INPUT_RANGE) {
                    refused++;
                }
                {
                    CA_NAME(ConeattAttitude) att;
                    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattGetAttitude)(&s, &att));
                    TEST_ASSERT_TRUE(isfinite(att.nutation) && isfinite(att.precession.angle) &&
                                     isfinite(att.spin.angle));
                    /* the wrapped parts stay wrapped (to the rounding of the last TwoSum) */
                    TEST_ASSERT_TRUE(fabs((double)att.precession.angle) <= 3.2);
                    TEST_ASSERT_TRUE(fabs((double)att.spin.angle) <= 3.2);
                }
            }
        }
    }
    printf(
        "  %d of %d steps refused with INPUT_RANGE\n", refused,
        2 * (int)(sizeof(nutations) / sizeof(nutations[0]) * sizeof(radial) / sizeof(radial[0])));
    TEST_ASSERT_TRUE(refused > 0);
}
