/*
 * test_coneatt.c — Unity tests of lib/coneatt: accuracy against an analytic truth, the equations,
 * the effect of a longitudinal scale error and its correction, and bad input.
 *
 * The truth here is the paper's closed-form static coning + spin, eq. (2), written independently
 * of the library: δ1 = Ω t, δ2 = α, δ3 = ω0 t, so φ = δ1 − δ3 = (Ω − ω0) t and
 *   ωx = Ω(cos α − 1) + ω0,  ωy = −Ω cos φ sin α,  ωz = −Ω sin φ sin α.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "coneatt.h"
#include "static_cone.h"
#include "unity.h"

#define PI  3.14159265358979323846
#define DEG (PI / 180.0)

void setUp(void) {}
void tearDown(void) {}

/* ---- truth and a driver shared by the accuracy tests ------------------------------------- */

typedef struct {
    double spinDps, coningDps, alphaDeg, rateHz, durationS;
    double scaleX, scaleRadial; /* measured = (1 + k)·true */
    ConeattCorrection correction;
} Scenario;

typedef struct {
    double maxAbsErrDeg[3]; /* δ1, δ2, δ3 over the run */
    double finalErrDeg[3];
    double inputShareSpinDeg; /* Σ (float32(ωx) − ωx)·Δt: the float32 rounding of the ωx input */
    int badStatus;            /* count of non-OK updates */
} Result;

static void TruthRates(const Scenario *sc, double t, double w[3])
{
    StaticConeRates(sc->coningDps, sc->spinDps, sc->alphaDeg, t, w);
}

/* double -> float32 -> double. Through a volatile on purpose: GCC 12.2 at -O2 (its SLP vectorizer)
 * was seen to drop the float rounding of a {(double)(float)a, (double)(float)b, ...} initializer in
 * this loop, which made the "f64 on float32 samples" run see unrounded samples. */
static double RoundToFloat(double x)
{
    volatile float f = (float)x;
    return (double)f;
}

/* f64 == 0: run the float32 library on float32 samples. f64 == 1: the float64 twin on the exact
 * samples. f64 == 2: the float64 twin on the float32-rounded samples (isolates float32 round-off
 * inside the library from the rounding of the input). */
static Result Run(const Scenario *sc, int f64)
{
    Result r;
    ConeattState_f32 s32;
    ConeattState_f64 s64;
    ConeattSettings_f32 c32 = coneattSettingsDefault_f32;
    ConeattSettings_f64 c64 = coneattSettingsDefault_f64;
    const double alpha = sc->alphaDeg * DEG;
    const long n = (long)(sc->durationS * sc->rateHz + 0.5);
    long i;
    memset(&r, 0, sizeof r);
    c32.sampleRateHz = (float)sc->rateHz;
    c32.initial.nutation = (float)alpha;
    c32.referenceNutationRad = (float)alpha;
    c32.correction = sc->correction;
    c64.sampleRateHz = sc->rateHz;
    c64.initial.nutation = alpha;
    c64.referenceNutationRad = alpha;
    c64.correction = sc->correction;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialise_f32(&s32, &c32));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialise_f64(&s64, &c64));
    for (i = 0; i <= n; i++) {
        double w[3];
        double est[3];
        double tAtt;
        uint32_t idx;
        int a;
        ConeattStatus st;
        TruthRates(sc, (double)i / sc->rateHz, w);
        w[0] *= 1.0 + sc->scaleX;
        w[1] *= 1.0 + sc->scaleRadial;
        w[2] *= 1.0 + sc->scaleRadial;
        if (f64 == 0) {
            const ConeattVector3_f32 v = { (float)w[0], (float)w[1], (float)w[2] };
            ConeattAttitude_f32 att;
            r.inputShareSpinDeg += ((double)v.x - w[0]) / sc->rateHz / DEG;
            st = ConeattUpdate_f32(&s32, &v);
            TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetAttitude_f32(&s32, &att));
            idx = att.sampleIndex;
            est[0] = ConeattAngleToDouble_f32(&att.precession);
            est[1] = (double)att.nutation;
            est[2] = ConeattAngleToDouble_f32(&att.spin);
        } else {
            ConeattVector3_f64 v = { w[0], w[1], w[2] };
            ConeattAttitude_f64 att;
            if (f64 == 2) {
                v.x = RoundToFloat(w[0]);
                v.y = RoundToFloat(w[1]);
                v.z = RoundToFloat(w[2]);
            }
            st = ConeattUpdate_f64(&s64, &v);
            TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetAttitude_f64(&s64, &att));
            idx = att.sampleIndex;
            est[0] = ConeattAngleToDouble_f64(&att.precession);
            est[1] = att.nutation;
            est[2] = ConeattAngleToDouble_f64(&att.spin);
        }
        if (st != CONEATT_OK) {
            r.badStatus++;
        }
        tAtt = (double)idx / sc->rateHz;
        {
            const double truth[3] = { sc->coningDps * DEG * tAtt, alpha, sc->spinDps * DEG * tAtt };
            for (a = 0; a < 3; a++) {
                const double e = (est[a] - truth[a]) / DEG;
                if (fabs(e) > r.maxAbsErrDeg[a]) {
                    r.maxAbsErrDeg[a] = fabs(e);
                }
                r.finalErrDeg[a] = e;
            }
        }
    }
    return r;
}

static void Report(const char *name, const Result *r)
{
    printf("  %s: max |err| deg: precession %.3e nutation %.3e spin %.3e; final spin %.6g\n", name,
           r->maxAbsErrDeg[0], r->maxAbsErrDeg[1], r->maxAbsErrDeg[2], r->finalErrDeg[2]);
}

/* every angle's largest |error| (deg) of the run below `bound` */
static void ExpectMaxErrBelow(const Result *r, double bound)
{
    int a;
    for (a = 0; a < 3; a++) {
        TEST_ASSERT_TRUE_MESSAGE(r->maxAbsErrDeg[a] < bound, "max |error| of an angle");
    }
}

/* ---- accuracy without gyro error ---------------------------------------------------------- */

void test_NoGyroError_2880dps_1kHz_60s_f64_below_1e6deg(void)
{
    const Scenario sc = { 2880.0, 180.0, 5.0, 1000.0, 60.0, 0.0, 0.0, CONEATT_CORRECTION_NONE };
    const Result r = Run(&sc, 1);
    Report("f64", &r);
    TEST_ASSERT_EQUAL_INT(0, r.badStatus);
    ExpectMaxErrBelow(&r, 1e-6);
}

void test_NoGyroError_2880dps_1kHz_60s_f32_below_0p01deg(void)
{
    Scenario sc = { 2880.0, 180.0, 5.0, 1000.0, 60.0, 0.0, 0.0, CONEATT_CORRECTION_NONE };
    Result r = Run(&sc, 0);
    Report("f32 none", &r);
    TEST_ASSERT_EQUAL_INT(0, r.badStatus);
    ExpectMaxErrBelow(&r, 0.01);
    sc.correction = CONEATT_CORRECTION_PAPER;
    r = Run(&sc, 0);
    Report("f32 paper", &r);
    ExpectMaxErrBelow(&r, 0.01);
}

/* 300 rev/s, 20 kHz, 120 s: 36,000 revolutions. float32 represents the input ωx = 1884.94 rad/s
 * only to 6e-5 rad/s (half an ulp), a constant error that alone moves the uncorrected roll by up to
 * 0.42° in 120 s — whatever the library does. So the uncorrected run is judged on the library's own
 * round-off: against the f64 twin fed the same float32 samples, and against the truth once the
 * input's rounding share (computed exactly here) is taken out. The corrected run does not
 * integrate ωx for the roll (Sum 2 cancels it, eq. 25) and is judged against the truth directly. */
void test_NoGyroError_300revs_20kHz_120s_f32_below_0p05deg(void)
{
    Scenario sc = { 108000.0, 180.0, 5.0, 20000.0, 120.0, 0.0, 0.0, CONEATT_CORRECTION_NONE };
    const Result r32 = Run(&sc, 0);
    const Result r64q = Run(&sc, 2);
    Result rPaper;
    int a;
    Report("f32 none", &r32);
    Report("f64 on f32 samples", &r64q);
    printf("  float32 rounding of the ωx input alone: %.6f deg\n", r32.inputShareSpinDeg);
    TEST_ASSERT_EQUAL_INT(0, r32.badStatus);
    for (a = 0; a < 3; a++) {
        TEST_ASSERT_TRUE(fabs(r32.finalErrDeg[a] - r64q.finalErrDeg[a]) < 0.05);
    }
    TEST_ASSERT_TRUE(fabs(r32.finalErrDeg[2] - r32.inputShareSpinDeg) < 0.05);
    TEST_ASSERT_TRUE(r32.maxAbsErrDeg[1] < 0.05);
    sc.correction = CONEATT_CORRECTION_PAPER;
    rPaper = Run(&sc, 0);
    Report("f32 paper", &rPaper);
    ExpectMaxErrBelow(&rPaper, 0.05);
}

/* ---- the equations ------------------------------------------------------------------------- */

/* Eq. (3) then eq. (4) returns the cone rates; eq. (4) then eq. (3) the body rates. */
void test_Eq3ThenEq4_RoundTrip(void)
{
    int i;
    for (i = 0; i < 200; i++) {
        const double x = (double)i;
        const ConeattCone_f64 ang = { 0.37 * x, 0.02 + 1.5 * fabs(sin(0.71 * x)), -1.3 * x };
        const ConeattCone_f64 rates = { 3.0 * sin(x), 0.5 * cos(1.3 * x), 100.0 + 10.0 * x };
        ConeattVector3_f64 body;
        ConeattCone_f64 back;
        ConeattVector3_f64 body2;
        ConeattCone_f32 ang32 = { (float)ang.precession, (float)ang.nutation, (float)ang.spin };
        ConeattCone_f32 rates32 = { (float)rates.precession, (float)rates.nutation,
                                    (float)rates.spin };
        ConeattVector3_f32 body32;
        ConeattCone_f32 back32;
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattBodyRatesFromCone_f64(&ang, &rates, &body));
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattConeRatesFromBody_f64(&ang, &body, 1e-3, &back));
        TEST_ASSERT_DOUBLE_WITHIN(1e-9 * (1.0 + fabs(rates.precession)), rates.precession,
                                  back.precession);
        TEST_ASSERT_DOUBLE_WITHIN(1e-9, rates.nutation, back.nutation);
        TEST_ASSERT_DOUBLE_WITHIN(1e-9 * fabs(rates.spin), rates.spin, back.spin);
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattBodyRatesFromCone_f64(&ang, &back, &body2));
        TEST_ASSERT_DOUBLE_WITHIN(1e-9 * fabs(body.x), body.x, body2.x);
        TEST_ASSERT_DOUBLE_WITHIN(1e-9, body.y, body2.y);
        TEST_ASSERT_DOUBLE_WITHIN(1e-9, body.z, body2.z);
        /* float32 twin: same within float32 resolution */
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattBodyRatesFromCone_f32(&ang32, &rates32, &body32));
        TEST_ASSERT_EQUAL_INT(CONEATT_OK,
                              ConeattConeRatesFromBody_f32(&ang32, &body32, 1e-3f, &back32));
        TEST_ASSERT_FLOAT_WITHIN(2e-4f * (1.0f + fabsf(rates32.precession) / sinf(ang32.nutation)),
                                 rates32.precession, back32.precession);
        TEST_ASSERT_FLOAT_WITHIN(1e-4f * (1.0f + fabsf(rates32.spin)), rates32.spin, back32.spin);
    }
}

/* Eq. (3) at a static cone gives the paper's closed form eq. (2) (written in TruthRates). */
void test_Eq3_StaticCone_EqualsEq2(void)
{
    const Scenario sc = { 1440.0, 180.0, 5.0, 1000.0, 1.0, 0.0, 0.0, CONEATT_CORRECTION_NONE };
    int i;
    for (i = 0; i < 100; i++) {
        const double t = 0.0137 * (double)i;
        const ConeattCone_f64 ang = { 180.0 * DEG * t, 5.0 * DEG, 1440.0 * DEG * t };
        const ConeattCone_f64 rates = { 180.0 * DEG, 0.0, 1440.0 * DEG };
        ConeattVector3_f64 body;
        double w[3];
        TruthRates(&sc, t, w);
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattBodyRatesFromCone_f64(&ang, &rates, &body));
        TEST_ASSERT_DOUBLE_WITHIN(1e-12, w[0], body.x);
        TEST_ASSERT_DOUBLE_WITHIN(1e-12, w[1], body.y);
        TEST_ASSERT_DOUBLE_WITHIN(1e-12, w[2], body.z);
    }
}

/* RK4 order: a dynamic cone (precession accelerating, nutation rippling, spin accelerating) whose
 * rates come from eq. (3), integrated at fs and 2 fs. A fourth-order method cuts the error 16x. */
static void DynamicCone(double t, ConeattCone_f64 *ang, ConeattCone_f64 *rate)
{
    const double w = 2.0 * PI * 3.0; /* 3 Hz nutation ripple */
    ang->precession = 3.0 * t + 0.5 * 2.0 * t * t;
    rate->precession = 3.0 + 2.0 * t;
    ang->nutation = 0.3 + 0.05 * sin(w * t);
    rate->nutation = 0.05 * w * cos(w * t);
    ang->spin = 40.0 * t + 0.5 * 5.0 * t * t;
    rate->spin = 40.0 + 5.0 * t;
}

static double DynamicConeMaxError(double fs)
{
    ConeattSettings_f64 c = coneattSettingsDefault_f64;
    ConeattState_f64 s;
    const long n = (long)(2.0 * fs + 0.5);
    double maxErr = 0.0;
    long i;
    c.sampleRateHz = fs;
    c.initial.nutation = 0.3;
    c.correction = CONEATT_CORRECTION_NONE;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialise_f64(&s, &c));
    for (i = 0; i <= n; i++) {
        ConeattCone_f64 ang;
        ConeattCone_f64 rate;
        ConeattVector3_f64 body;
        ConeattAttitude_f64 att;
        double tAtt;
        DynamicCone((double)i / fs, &ang, &rate);
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattBodyRatesFromCone_f64(&ang, &rate, &body));
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattUpdate_f64(&s, &body));
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetAttitude_f64(&s, &att));
        tAtt = (double)att.sampleIndex / fs;
        DynamicCone(tAtt, &ang, &rate);
        {
            const double e1 = fabs(ConeattAngleToDouble_f64(&att.precession) - ang.precession);
            const double e2 = fabs(att.nutation - ang.nutation);
            const double e3 = fabs(ConeattAngleToDouble_f64(&att.spin) - ang.spin);
            maxErr = fmax(maxErr, fmax(e1, fmax(e2, e3)));
        }
    }
    return maxErr;
}

void test_Rk4_IsFourthOrderOnSampledRates(void)
{
    const double e1 = DynamicConeMaxError(100.0);
    const double e2 = DynamicConeMaxError(200.0);
    const double e4 = DynamicConeMaxError(400.0);
    printf("  max error: %.3e (100 Hz) %.3e (200 Hz) %.3e (400 Hz), ratios %.2f %.2f\n", e1, e2, e4,
           e1 / e2, e2 / e4);
    TEST_ASSERT_TRUE(e1 > 1e-9); /* far above round-off, so the ratio measures truncation */
    TEST_ASSERT_TRUE(e1 / e2 > 12.0 && e1 / e2 < 20.0);
    TEST_ASSERT_TRUE(e2 / e4 > 12.0 && e2 / e4 < 20.0);
}

/* ---- scale-factor error and the correction ----------------------------------------------- */

/* k on the longitudinal gyro only, no correction: the roll drifts by k·ωx·cos α·T. (The phase lock
 * of eq. (4) tilts the nutation by −k·ωx·sin α/Ω, which takes the cos α; ωx = ω0 − Ω(1 − cos α).
 * The k·ω0·cos α·T is the same to 0.05 % here.) */
void test_LongitudinalScale_UncorrectedDrift_Is_k_wx_cosA_T(void)
{
    const Scenario sc = { 1440.0, 180.0, 5.0, 1000.0, 60.0, 1e-3, 0.0, CONEATT_CORRECTION_NONE };
    const Result r = Run(&sc, 1);
    const double wx = 1440.0 - 180.0 * (1.0 - cos(5.0 * DEG));
    const double expected = 1e-3 * wx * cos(5.0 * DEG) * 60.0;
    Report("k_x=1e-3 none", &r);
    printf("  expected k·ωx·cos α·T = %.4f deg\n", expected);
    TEST_ASSERT_DOUBLE_WITHIN(0.01 * expected, expected, r.finalErrDeg[2]);
}

void test_LongitudinalScale_PaperCorrection_Cuts1000x(void)
{
    Scenario sc = { 1440.0, 180.0, 5.0, 1000.0, 60.0, 1e-3, 0.0, CONEATT_CORRECTION_NONE };
    const Result none = Run(&sc, 0);
    Result paper;
    sc.correction = CONEATT_CORRECTION_PAPER;
    paper = Run(&sc, 0);
    Report("f32 none", &none);
    Report("f32 paper", &paper);
    printf("  roll error cut %.3gx\n", none.maxAbsErrDeg[2] / paper.maxAbsErrDeg[2]);
    TEST_ASSERT_TRUE(none.maxAbsErrDeg[2] > 80.0);
    TEST_ASSERT_TRUE(none.maxAbsErrDeg[2] > 1000.0 * paper.maxAbsErrDeg[2]);
    TEST_ASSERT_TRUE(none.maxAbsErrDeg[0] > 1000.0 * paper.maxAbsErrDeg[0]);
}

/* Same k on all three axes: the correction removes the longitudinal share, leaving the radial
 * gyros' own: Sum 2 then over-counts δ1'cos δ2 by k, so the roll keeps k·Ω·T. */
void test_AllAxesScale_CorrectedRollError_IsRadialShare_k_Omega_T(void)
{
    const Scenario sc = { 1440.0, 180.0, 5.0, 1000.0, 60.0, 1e-3, 1e-3, CONEATT_CORRECTION_PAPER };
    const Result r = Run(&sc, 0);
    const double expected = 1e-3 * 180.0 * 60.0;
    Report("k=1e-3 all axes, paper", &r);
    TEST_ASSERT_DOUBLE_WITHIN(0.1 * expected, expected, r.finalErrDeg[2]);
}

/* The radial phase turns by more than π between samples (300 rev/s at 500 Hz: 216° per sample);
 * the unwrap predicted from the gyro integral must still find the right turn. */
void test_Correction_UnwrapsMoreThanPiPerSample(void)
{
    Scenario sc = { 108000.0, 180.0, 5.0, 500.0, 10.0, 1e-3, 0.0, CONEATT_CORRECTION_NONE };
    const Result none = Run(&sc, 1);
    Result paper;
    sc.correction = CONEATT_CORRECTION_PAPER;
    paper = Run(&sc, 1);
    Report("none", &none);
    Report("paper", &paper);
    TEST_ASSERT_TRUE(none.maxAbsErrDeg[2] > 1000.0);
    TEST_ASSERT_TRUE(paper.maxAbsErrDeg[2] < 0.01);
    TEST_ASSERT_TRUE(paper.maxAbsErrDeg[0] < 0.01);
}

/* ---- bad input ---------------------------------------------------------------------------- */

static void InitDefault(ConeattState_f32 *s)
{
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialise_f32(s, &coneattSettingsDefault_f32));
}

static void FeedStaticCone(ConeattState_f32 *s, int n)
{
    const Scenario sc = { 1440.0, 180.0, 5.0, 1000.0, 1.0, 0.0, 0.0, CONEATT_CORRECTION_PAPER };
    int i;
    for (i = 0; i < n; i++) {
        double w[3];
        ConeattVector3_f32 v;
        TruthRates(&sc, (double)i / 1000.0, w);
        v.x = (float)w[0];
        v.y = (float)w[1];
        v.z = (float)w[2];
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattUpdate_f32(s, &v));
    }
}

void test_NonFiniteInput_ReturnsStatus_StateUnchanged(void)
{
    const float bad[] = { NAN, INFINITY, -INFINITY };
    ConeattState_f32 s;
    ConeattState_f32 before;
    size_t i;
    int axis;
    InitDefault(&s);
    for (i = 0; i < 3; i++) { /* at every phase of the 3-sample step */
        FeedStaticCone(&s, 1);
        for (axis = 0; axis < 3; axis++) {
            size_t b;
            for (b = 0; b < sizeof bad / sizeof bad[0]; b++) {
                ConeattVector3_f32 v = { 25.0f, 0.1f, 0.2f };
                if (axis == 0)
                    v.x = bad[b];
                if (axis == 1)
                    v.y = bad[b];
                if (axis == 2)
                    v.z = bad[b];
                memcpy(&before, &s, sizeof s);
                TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NON_FINITE_INPUT, ConeattUpdate_f32(&s, &v));
                TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof s);
            }
        }
    }
}

void test_HugeRate_ReturnsInputRange_StateUnchanged(void)
{
    ConeattState_f32 s;
    ConeattState_f32 before;
    const ConeattVector3_f32 v = { 2.5e3f, 0.0f, 0.0f };
    const ConeattVector3_f32 big = { 3.0e38f, -3.0e38f, 1.0f };
    InitDefault(&s);
    FeedStaticCone(&s, 2);
    memcpy(&before, &s, sizeof s);
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INPUT_RANGE, ConeattUpdate_f32(&s, &v));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INPUT_RANGE, ConeattUpdate_f32(&s, &big));
    TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof s);
}

void test_InvalidSettings_Rejected_StateUntouched(void)
{
    ConeattState_f32 s;
    ConeattState_f32 before;
    ConeattSettings_f32 c;
    int i;
    memset(&s, 0xA5, sizeof s);
    memcpy(&before, &s, sizeof s);
    for (i = 0; i < 12; i++) {
        c = coneattSettingsDefault_f32;
        switch (i) {
        case 0: c.sampleRateHz = 0.0f; break;
        case 1: c.sampleRateHz = -1000.0f; break;
        case 2: c.sampleRateHz = NAN; break;
        case 3: c.initial.nutation = 0.0f; break; /* precession undefined */
        case 4: c.initial.nutation = (float)PI; break;
        case 5: c.initial.precession = INFINITY; break;
        case 6: c.referenceNutationRad = 0.0f; break;
        case 7: c.correction = (ConeattCorrection)7; break;
        case 8: c.nutationLimitRad = 0.0f; break;
        case 9: c.maxRateRadps = -1.0f; break;
        case 10: c.minRadialRateRadps = NAN; break;
        default: c.initial.spin = NAN; break;
        }
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS, ConeattInitialise_f32(&s, &c));
        TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof s);
    }
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattInitialise_f32(&s, NULL));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattInitialise_f32(NULL, &c));
}

void test_UninitialisedOrCorruptedState_Rejected(void)
{
    ConeattState_f32 s;
    ConeattState_f32 before;
    ConeattAttitude_f32 att;
    ConeattAngle_f32 corr;
    uint32_t skips;
    const ConeattVector3_f32 v = { 25.0f, 0.1f, 0.2f };
    memset(&s, 0, sizeof s);
    memcpy(&before, &s, sizeof s);
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, ConeattUpdate_f32(&s, &v));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, ConeattGetAttitude_f32(&s, &att));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED,
                          ConeattGetRollCorrection_f32(&s, &corr, &skips));
    TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof s);
    InitDefault(&s);
    s.samplesInStep = 9u; /* corrupted */
    memcpy(&before, &s, sizeof s);
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, ConeattUpdate_f32(&s, &v));
    TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof s);
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattUpdate_f32(NULL, &v));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattUpdate_f32(&s, NULL));
}

/* A nutation rate that drives δ2 through zero: the step that would cross the limit is refused with
 * CONEATT_ERR_SINGULAR_NUTATION, the state is intact and nothing is NaN. */
void test_NutationToZero_SingularStatus_NoNaN(void)
{
    ConeattState_f32 s;
    ConeattState_f32 before;
    ConeattSettings_f32 c = coneattSettingsDefault_f32;
    ConeattAttitude_f32 att;
    int i;
    int singular = 0;
    c.initial.nutation = 0.01f;
    c.correction = CONEATT_CORRECTION_NONE;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialise_f32(&s, &c));
    for (i = 0; i < 200 && singular == 0; i++) {
        /* φ = δ1 − δ3 = 0, so eq. (4) gives δ2' = ωz: −1 rad/s closes the cone in 10 ms */
        const ConeattVector3_f32 v = { 10.0f, 0.0f, -1.0f };
        ConeattStatus st;
        memcpy(&before, &s, sizeof s);
        st = ConeattUpdate_f32(&s, &v);
        if (st == CONEATT_ERR_SINGULAR_NUTATION) {
            singular = 1;
            TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof s);
        } else {
            TEST_ASSERT_EQUAL_INT(CONEATT_OK, st);
        }
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetAttitude_f32(&s, &att));
        TEST_ASSERT_FALSE(isnan(att.nutation) || isnan(att.precession.angle) ||
                          isnan(att.spin.angle));
        TEST_ASSERT_TRUE(att.nutation >= 0.0f);
    }
    TEST_ASSERT_EQUAL_INT(1, singular);
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_SINGULAR_NUTATION,
                          ConeattConeRatesFromBody_f32(&(ConeattCone_f32){ 0.0f, 0.0f, 0.0f },
                                                       &(ConeattVector3_f32){ 1.0f, 1.0f, 1.0f },
                                                       1e-3f,
                                                       &(ConeattCone_f32){ 0.0f, 0.0f, 0.0f }));
}

/* Without coning the radial phase is not observable: the correction is skipped and counted, the
 * roll still integrates. */
void test_NoRadialRate_CorrectionSkippedAndCounted(void)
{
    ConeattState_f32 s;
    ConeattAttitude_f32 att;
    ConeattAngle_f32 corr;
    uint32_t skips = 0u;
    const ConeattVector3_f32 v = { 10.0f, 0.0f, 0.0f };
    int i;
    InitDefault(&s);
    for (i = 0; i < 1001; i++) {
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattUpdate_f32(&s, &v));
    }
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetRollCorrection_f32(&s, &corr, &skips));
    TEST_ASSERT_EQUAL_UINT32(500u, skips);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetAttitude_f32(&s, &att));
    TEST_ASSERT_EQUAL_UINT32(1000u, att.sampleIndex);
    TEST_ASSERT_DOUBLE_WITHIN(1e-4, 10.0, ConeattAngleToDouble_f32(&att.spin));
}

void test_StatusNames(void)
{
    TEST_ASSERT_EQUAL_STRING("ok", ConeattStatusName(CONEATT_OK));
    TEST_ASSERT_EQUAL_STRING("singular_nutation", ConeattStatusName(CONEATT_ERR_SINGULAR_NUTATION));
    TEST_ASSERT_EQUAL_STRING("unknown_status", ConeattStatusName((ConeattStatus)99));
}
