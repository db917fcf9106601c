/*
 * test_coneatt_q31.c — the fixed-point twin _q31: its primitives (sin/cos, atan2, sqrt,
 * reciprocal) against libm in double on dense grids, settings, the error contract (every error
 * leaves the state unchanged), and the whole update against the float64 twin fed the same samples
 * (S1–S20 and F1 of host_sim's stream, 60 s; 100,000 °/s at 20 kHz for 120 s).
 *
 * "The same samples": the q31 twin gets the stream's rates rounded to Q20; the f64 twin gets those
 * Q20 values converted back to rad/s (exactly representable in double), and the same initial
 * attitude (the binary angles converted back). What remains is the twin's own arithmetic.
 */
#include "unity.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "coneatt.h"
#include "scenario.h"

static const double kPi = 3.14159265358979323846;
static const double kTurnBam = 4294967296.0;
static const double kRadToDeg = 57.29577951308232;

void setUp(void) {}
void tearDown(void) {}

/* ---- primitives ------------------------------------------------------------------------------- */

static double BamToRad(uint32_t a)
{
    return (double)a / kTurnBam * 2.0 * kPi;
}

/* max |error| in Q30 LSB over every angle a = k·step + offset */
static double SinCosMaxError(uint32_t step, uint32_t offset)
{
    double maxErr = 0.0;
    uint64_t a;
    for (a = offset; a <= 0xFFFFFFFFu; a += step) {
        int32_t s;
        int32_t c;
        const double rad = BamToRad((uint32_t)a);
        double es;
        double ec;
        ConeattSinCos_q31((uint32_t)a, &s, &c);
        es = fabs((double)s - sin(rad) * 1073741824.0);
        ec = fabs((double)c - cos(rad) * 1073741824.0);
        if (es > maxErr) {
            maxErr = es;
        }
        if (ec > maxErr) {
            maxErr = ec;
        }
    }
    return maxErr;
}

void test_SinCos_DenseGridWithinOnePointOneLsb(void)
{
    /* 2^22 + 2^20 angles: every 1024th and an odd-offset grid that hits other table phases */
    const double e1 = SinCosMaxError(1024u, 0u);
    const double e2 = SinCosMaxError(4093u, 77u);
    printf("sin/cos max error %.3f / %.3f LSB Q30\n", e1, e2);
    TEST_ASSERT_TRUE(e1 <= 1.1); /* the stated bound (1.044 over all 2^32 angles) */
    TEST_ASSERT_TRUE(e2 <= 1.1);
}

void test_SinCos_ExactPointsAndRange(void)
{
    int32_t s;
    int32_t c;
    ConeattSinCos_q31(0u, &s, &c);
    TEST_ASSERT_EQUAL_INT32(0, s);
    TEST_ASSERT_EQUAL_INT32(1 << 30, c);
    ConeattSinCos_q31(0x40000000u, &s, &c);
    TEST_ASSERT_EQUAL_INT32(1 << 30, s);
    TEST_ASSERT_EQUAL_INT32(0, c);
    ConeattSinCos_q31(0x80000000u, &s, &c);
    TEST_ASSERT_EQUAL_INT32(0, s);
    TEST_ASSERT_EQUAL_INT32(-(1 << 30), c);
    ConeattSinCos_q31(0xC0000000u, &s, &c);
    TEST_ASSERT_EQUAL_INT32(-(1 << 30), s);
    TEST_ASSERT_EQUAL_INT32(0, c);
    /* never beyond ±1.0 near the maxima; NULL outputs allowed */
    ConeattSinCos_q31(0x3FFFFFFFu, &s, NULL);
    TEST_ASSERT_TRUE(s <= (1 << 30));
    ConeattSinCos_q31(0xFFFFFFFFu, NULL, &c);
    TEST_ASSERT_TRUE(c <= (1 << 30));
}

/* atan2 of the rounded integer vector against libm's atan2 of the same integers, in 2^-32 turn */
static double Atan2Error(int32_t y, int32_t x)
{
    const uint32_t a = ConeattAtan2_q31(y, x);
    double ref = atan2((double)y, (double)x) / (2.0 * kPi) * kTurnBam;
    double d;
    if (ref < 0.0) {
        ref += kTurnBam;
    }
    d = (double)a - ref;
    if (d > kTurnBam / 2.0) {
        d -= kTurnBam;
    }
    if (d < -kTurnBam / 2.0) {
        d += kTurnBam;
    }
    return fabs(d);
}

void test_Atan2_DenseGridOfDirectionsAndMagnitudes(void)
{
    static const double radii[] = { 2147483647.0, 1073741824.0, 123456789.0,
                                    1048576.0,    65536.0,      1000.0 };
    double maxErr[6] = { 0 };
    uint32_t r;
    uint32_t k;
    for (r = 0u; r < 6u; r++) {
        for (k = 0u; k < (1u << 18); k++) {
            const double th = ((double)k + 0.37) / (double)(1u << 18) * 2.0 * kPi;
            const double yy = nearbyint(radii[r] * sin(th));
            const double xx = nearbyint(radii[r] * cos(th));
            const int32_t y = (int32_t)(yy > 2147483647.0 ? 2147483647.0 : yy);
            const int32_t x = (int32_t)(xx > 2147483647.0 ? 2147483647.0 : xx);
            const double e = Atan2Error(y, x);
            if (e > maxErr[r]) {
                maxErr[r] = e;
            }
        }
    }
    printf("atan2 max error (2^-32 turn) at |v| = 2^31..1000: %.1f %.1f %.1f %.1f %.1f %.1f\n",
           maxErr[0], maxErr[1], maxErr[2], maxErr[3], maxErr[4], maxErr[5]);
    for (r = 0u; r < 6u; r++) {
        TEST_ASSERT_TRUE(maxErr[r] <= 32.0); /* 32·2^-32 turn = 2.7e-6 ° (stated bound) */
    }
}

void test_Atan2_AxesQuadrantsAndExtremes(void)
{
    TEST_ASSERT_EQUAL_UINT32(0u, ConeattAtan2_q31(0, 0));
    TEST_ASSERT_EQUAL_UINT32(0u, ConeattAtan2_q31(0, 5));
    TEST_ASSERT_EQUAL_UINT32(0x40000000u, ConeattAtan2_q31(5, 0));
    TEST_ASSERT_EQUAL_UINT32(0x80000000u, ConeattAtan2_q31(0, -5));
    TEST_ASSERT_EQUAL_UINT32(0xC0000000u, ConeattAtan2_q31(-5, 0));
    TEST_ASSERT_TRUE(Atan2Error(INT32_MIN, INT32_MIN) <= 32.0);
    TEST_ASSERT_TRUE(Atan2Error(INT32_MAX, INT32_MIN) <= 32.0);
    TEST_ASSERT_TRUE(Atan2Error(1, INT32_MAX) <= 32.0);
    TEST_ASSERT_TRUE(Atan2Error(-1, 1) <= 32.0);
}

/* (r - 1/2)² <= x < (r + 1/2)², i.e. r² - r < x + 1/4 ... in integers: r² - r < x + 1 and
 * x < r² + r + 1 (x, r integers; the halves never tie). */
static int SqrtRoundedOk(uint64_t x, uint32_t r)
{
    const unsigned __int128 rr = (unsigned __int128)r * r;
    const unsigned __int128 xx = x;
    if (r == 0u) {
        return x == 0u;
    }
    return (rr - r < xx + 1u) && (xx < rr + r + 1u);
}

void test_Sqrt_RoundsExactly(void)
{
    uint64_t seed = 88172645463325252u;
    uint32_t i;
    TEST_ASSERT_EQUAL_UINT32(0u, ConeattSqrt_q31(0u));
    TEST_ASSERT_EQUAL_UINT32(1u, ConeattSqrt_q31(1u));
    TEST_ASSERT_EQUAL_UINT32(1u, ConeattSqrt_q31(2u));
    TEST_ASSERT_EQUAL_UINT32(2u, ConeattSqrt_q31(3u));
    TEST_ASSERT_EQUAL_UINT32(UINT32_MAX, ConeattSqrt_q31(UINT64_MAX));
    TEST_ASSERT_EQUAL_UINT32(UINT32_MAX, ConeattSqrt_q31((uint64_t)UINT32_MAX * UINT32_MAX));
    for (i = 0u; i < 2000000u; i++) {
        uint64_t x;
        uint32_t r;
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        x = seed >> (i % 64u); /* every magnitude */
        r = ConeattSqrt_q31(x);
        if (!(x >= 0xFFFFFFFF00000000u && r == UINT32_MAX)) {
            TEST_ASSERT_TRUE_MESSAGE(SqrtRoundedOk(x, r), "sqrt not correctly rounded");
        }
        /* around the rounding boundaries (k + 1/2)² = k² + k + 1/4 */
        {
            const uint64_t k = (uint64_t)(seed & 0x7FFFFFFFu);
            const uint64_t b = k * k + k;
            TEST_ASSERT_EQUAL_UINT32((uint32_t)k, ConeattSqrt_q31(b));
            TEST_ASSERT_EQUAL_UINT32((uint32_t)k + 1u, ConeattSqrt_q31(b + 1u));
        }
    }
}

static int RecipRoundedOk(uint32_t m, uint32_t r)
{
    /* |2^63 - m·r| <= m/2, r = 2^32 reported as UINT32_MAX */
    const unsigned __int128 half = (unsigned __int128)1 << 63;
    const unsigned __int128 rr = (m == 0x80000000u) ? ((unsigned __int128)1 << 32) : r;
    const unsigned __int128 p = (unsigned __int128)m * rr;
    const unsigned __int128 d = (p > half) ? p - half : half - p;
    if (m == 0x80000000u) {
        return r == UINT32_MAX;
    }
    return 2u * d <= m;
}

void test_Reciprocal_DenseGridCorrectlyRounded(void)
{
    uint64_t m;
    for (m = 0x80000000u; m <= 0xFFFFFFFFu; m += 127u) {
        TEST_ASSERT_TRUE_MESSAGE(RecipRoundedOk((uint32_t)m, ConeattReciprocal_q31((uint32_t)m)),
                                 "reciprocal not correctly rounded");
    }
    TEST_ASSERT_TRUE(RecipRoundedOk(0xFFFFFFFFu, ConeattReciprocal_q31(0xFFFFFFFFu)));
    TEST_ASSERT_TRUE(RecipRoundedOk(0x80000001u, ConeattReciprocal_q31(0x80000001u)));
    TEST_ASSERT_EQUAL_UINT32(UINT32_MAX, ConeattReciprocal_q31(0x80000000u));
    TEST_ASSERT_EQUAL_UINT32(0u, ConeattReciprocal_q31(0x7FFFFFFFu));
    TEST_ASSERT_EQUAL_UINT32(0u, ConeattReciprocal_q31(0u));
}

void test_Conversions_RoundTrip(void)
{
    ConeattAngle_q31 a = { -3, 0x80000000u, 0x8000u };
    TEST_ASSERT_EQUAL_INT32(CONEATT_Q31_RATE_ONE, ConeattQ31RateFromRadps(1.0));
    TEST_ASSERT_EQUAL_INT32(INT32_MAX, ConeattQ31RateFromRadps(5000.0));
    TEST_ASSERT_EQUAL_INT32(-INT32_MAX, ConeattQ31RateFromRadps(-5000.0));
    TEST_ASSERT_EQUAL_INT32(0, ConeattQ31RateFromRadps(NAN));
    TEST_ASSERT_EQUAL_UINT32(0x40000000u, ConeattQ31AngleFromRad(kPi / 2.0));
    TEST_ASSERT_EQUAL_UINT32(0xC0000000u, ConeattQ31AngleFromRad(-kPi / 2.0));
    TEST_ASSERT_EQUAL_UINT32(0u, ConeattQ31AngleFromRad(2.0 * kPi));
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, kPi, ConeattQ31AngleToRad(0x80000000u));
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, (-3.0 + 0.5 + 0.5 / 4294967296.0) * 2.0 * kPi,
                              ConeattQ31AngleTotalRad(&a));
}

/* ---- settings and the error contract ---------------------------------------------------------- */

void test_Settings_DefaultAcceptedAndBadOnesRefused(void)
{
    ConeattState_q31 st;
    ConeattSettings_q31 s;
    memset(&st, 0xA5, sizeof st);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialise_q31(&st, &coneattSettingsDefault_q31));
    TEST_ASSERT_TRUE(sizeof(ConeattState_q31) <= 128u);
#define REFUSED(field, value)                                                                      \
    do {                                                                                           \
        ConeattState_q31 before;                                                                   \
        s = coneattSettingsDefault_q31;                                                            \
        s.field = value;                                                                           \
        memcpy(&before, &st, sizeof st);                                                           \
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS, ConeattInitialise_q31(&st, &s));       \
        TEST_ASSERT_EQUAL_MEMORY(&before, &st, sizeof st);                                         \
    } while (0)
    REFUSED(sampleRateHz, 0u);
    REFUSED(sampleRateHz, 1000001u);
    REFUSED(correction, (ConeattCorrection)2);
    REFUSED(nutationLimit, 0u);
    REFUSED(nutationLimit, 0x20000001u);
    REFUSED(initial.nutation, 0u);
    REFUSED(initial.nutation, 0x80000000u); /* 180° */
    REFUSED(initial.nutation, 0xF0000000u); /* -22.5° */
    REFUSED(initial.nutation, 500000u);     /* below the 0.05° limit */
    REFUSED(referenceNutation, 0u);
    REFUSED(minRadialRate, -1);
    REFUSED(maxRate, 0);
    REFUSED(maxRate, -5);
#undef REFUSED
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattInitialise_q31(NULL, &s));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattInitialise_q31(&st, NULL));
    s = coneattSettingsDefault_q31;
    s.sampleRateHz = 1u;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialise_q31(&st, &s));
    s.sampleRateHz = 1000000u;
    s.referenceNutation = 0x60000000u; /* 135°: cot < 0 */
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialise_q31(&st, &s));
}

static void FeedOk(ConeattState_q31 *st, const ConeattVector3_q31 *w, uint32_t n)
{
    uint32_t i;
    for (i = 0u; i < n; i++) {
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattUpdate_q31(st, w));
    }
}

static void ExpectUnchanged(ConeattState_q31 *st, const ConeattVector3_q31 *w,
                            ConeattStatus expected)
{
    ConeattState_q31 before;
    memcpy(&before, st, sizeof before);
    TEST_ASSERT_EQUAL_INT(expected, ConeattUpdate_q31(st, w));
    TEST_ASSERT_EQUAL_MEMORY(&before, st, sizeof before);
}

void test_Update_ErrorsLeaveTheStateUnchanged(void)
{
    ConeattState_q31 st;
    ConeattAttitude_q31 att;
    ConeattAngle_q31 corr;
    uint32_t skips;
    const ConeattVector3_q31 ok = { ConeattQ31RateFromRadps(25.0), ConeattQ31RateFromRadps(-0.27),
                                    0 };
    ConeattVector3_q31 bad;
    uint32_t phase;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialise_q31(&st, &coneattSettingsDefault_q31));
    for (phase = 0u; phase < 3u; phase++) {
        bad = ok;
        bad.x = coneattSettingsDefault_q31.maxRate + 1;
        ExpectUnchanged(&st, &bad, CONEATT_ERR_INPUT_RANGE);
        bad = ok;
        bad.y = INT32_MIN;
        ExpectUnchanged(&st, &bad, CONEATT_ERR_INPUT_RANGE);
        bad = ok;
        bad.z = -coneattSettingsDefault_q31.maxRate - 1;
        ExpectUnchanged(&st, &bad, CONEATT_ERR_INPUT_RANGE);
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattUpdate_q31(&st, NULL));
        FeedOk(&st, &ok, 1u);
    }
    /* a state corrupted after init */
    {
        ConeattState_q31 c = st;
        c.guard ^= 1u;
        ExpectUnchanged(&c, &ok, CONEATT_ERR_NOT_INITIALISED);
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, ConeattGetAttitude_q31(&c, &att));
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED,
                              ConeattGetRollCorrection_q31(&c, &corr, &skips));
        c = st;
        c.samplesInStep = 3u;
        ExpectUnchanged(&c, &ok, CONEATT_ERR_NOT_INITIALISED);
        c = st;
        c.sampleK.x = INT32_MIN;
        ExpectUnchanged(&c, &ok, CONEATT_ERR_NOT_INITIALISED);
        c = st;
        c.stepMant = 1u;
        ExpectUnchanged(&c, &ok, CONEATT_ERR_NOT_INITIALISED);
    }
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetAttitude_q31(&st, &att));
    TEST_ASSERT_EQUAL_UINT32(2u, att.sampleIndex);
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattGetAttitude_q31(NULL, &att));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                          ConeattGetRollCorrection_q31(&st, NULL, &skips));
}

void test_Update_SingularNutationRefusedUnchanged(void)
{
    ConeattState_q31 st;
    ConeattSettings_q31 s = coneattSettingsDefault_q31;
    /* nutation just above the limit and a nutation rate driving it below within the step */
    const ConeattVector3_q31 w = { 0, 0, -ConeattQ31RateFromRadps(2.0) };
    s.initial.nutation = s.nutationLimit + 2000u;
    s.correction = CONEATT_CORRECTION_NONE;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialise_q31(&st, &s));
    FeedOk(&st, &w, 2u);
    ExpectUnchanged(&st, &w, CONEATT_ERR_SINGULAR_NUTATION);
}

void test_Update_OverflowReportedNotWrapped(void)
{
    /* at the smallest nutation the settings allow, full-scale radial rates make δ1' leave its
     * format (2^34 Q20): reported as an input-range error, the state untouched */
    ConeattState_q31 st;
    ConeattSettings_q31 s = coneattSettingsDefault_q31;
    const ConeattVector3_q31 w = { 0, 2000000000, 2000000000 };
    s.nutationLimit = 1000u;
    s.initial.nutation = 1000u;
    s.correction = CONEATT_CORRECTION_NONE;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialise_q31(&st, &s));
    FeedOk(&st, &w, 2u);
    ExpectUnchanged(&st, &w, CONEATT_ERR_INPUT_RANGE);
}

void test_Update_RevolutionCounterOverflowReported(void)
{
    ConeattState_q31 st;
    ConeattSettings_q31 s = coneattSettingsDefault_q31;
    const ConeattVector3_q31 w = { 2000000000, 0, 0 };
    s.correction = CONEATT_CORRECTION_NONE;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialise_q31(&st, &s));
    st.spin.revolutions = INT32_MAX;
    st.spin.angle = 0xFFFFFFFFu;
    FeedOk(&st, &w, 2u);
    ExpectUnchanged(&st, &w, CONEATT_ERR_INPUT_RANGE);
}

void test_Update_CorrectionSkippedWithoutRadialRate(void)
{
    ConeattState_q31 st;
    ConeattAngle_q31 corr;
    uint32_t skips = 99u;
    const ConeattVector3_q31 w = { ConeattQ31RateFromRadps(10.0), 0, 0 };
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialise_q31(&st, &coneattSettingsDefault_q31));
    FeedOk(&st, &w, 5u);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetRollCorrection_q31(&st, &corr, &skips));
    TEST_ASSERT_EQUAL_UINT32(2u, skips);
    TEST_ASSERT_EQUAL_INT32(0, corr.revolutions);
    TEST_ASSERT_EQUAL_UINT32(0u, corr.angle);
}

/* Eqs. (3) and (4) are inverse: body rates from cone rates and back. */
void test_Equations3And4_RoundTrip(void)
{
    const ConeattCone_q31 ang = { 0x12345678u, 59652324u, 0x9ABCDEF0u };
    const ConeattConeRates_q31 rates = { ConeattQ31RateFromRadps(3.14159),
                                         ConeattQ31RateFromRadps(0.01),
                                         ConeattQ31RateFromRadps(25.13) };
    ConeattVector3_q31 body;
    ConeattConeRates_q31 back;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattBodyRatesFromCone_q31(&ang, &rates, &body));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattConeRatesFromBody_q31(&ang, &body, 1, &back));
    TEST_ASSERT_INT32_WITHIN(40, rates.precession, back.precession);
    TEST_ASSERT_INT32_WITHIN(4, rates.nutation, back.nutation);
    TEST_ASSERT_INT32_WITHIN(4, rates.spin, back.spin);
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_SINGULAR_NUTATION,
                          ConeattConeRatesFromBody_q31(&ang, &body, 1 << 30, &back));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                          ConeattBodyRatesFromCone_q31(&ang, NULL, &body));
}

/* ---- against the float64 twin ----------------------------------------------------------------- */

typedef struct {
    ConeattState_q31 q;
    ConeattState_f64 d;
    double maxDiffDeg[3];
} Twins;

static void TwinsInitialise(Twins *t, uint32_t fs, uint32_t prec0, uint32_t nut0, uint32_t spin0,
                            ConeattCorrection corr)
{
    ConeattSettings_q31 sq = coneattSettingsDefault_q31;
    ConeattSettings_f64 sd = coneattSettingsDefault_f64;
    sq.sampleRateHz = fs;
    sq.initial.precession = prec0;
    sq.initial.nutation = nut0;
    sq.initial.spin = spin0;
    sq.referenceNutation = nut0;
    sq.correction = corr;
    sd.sampleRateHz = (double)fs;
    sd.initial.precession = ConeattQ31AngleToRad(prec0);
    sd.initial.nutation = ConeattQ31AngleToRad(nut0);
    sd.initial.spin = ConeattQ31AngleToRad(spin0);
    sd.referenceNutationRad = sd.initial.nutation;
    sd.correction = corr;
    sd.minRadialRateRadps = ConeattQ31RateToRadps(sq.minRadialRate);
    sd.nutationLimitRad = ConeattQ31AngleToRad(sq.nutationLimit);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialise_q31(&t->q, &sq));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialise_f64(&t->d, &sd));
    t->maxDiffDeg[0] = t->maxDiffDeg[1] = t->maxDiffDeg[2] = 0.0;
}

static void TwinsFeed(Twins *t, double wx, double wy, double wz, int compare)
{
    const ConeattVector3_q31 wq = { ConeattQ31RateFromRadps(wx), ConeattQ31RateFromRadps(wy),
                                    ConeattQ31RateFromRadps(wz) };
    const ConeattVector3_f64 wd = { ConeattQ31RateToRadps(wq.x), ConeattQ31RateToRadps(wq.y),
                                    ConeattQ31RateToRadps(wq.z) };
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattUpdate_q31(&t->q, &wq));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattUpdate_f64(&t->d, &wd));
    if (compare && t->q.samplesInStep == 1u) {
        ConeattAttitude_q31 aq;
        ConeattAttitude_f64 ad;
        double diff[3];
        uint32_t i;
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetAttitude_q31(&t->q, &aq));
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetAttitude_f64(&t->d, &ad));
        TEST_ASSERT_EQUAL_UINT32(ad.sampleIndex, aq.sampleIndex);
        diff[0] =
            ConeattQ31AngleTotalRad(&aq.precession) - ConeattAngleToDouble_f64(&ad.precession);
        diff[1] = ConeattQ31AngleToRad(aq.nutation) - ad.nutation;
        diff[2] = ConeattQ31AngleTotalRad(&aq.spin) - ConeattAngleToDouble_f64(&ad.spin);
        for (i = 0u; i < 3u; i++) {
            const double e = fabs(diff[i]) * kRadToDeg;
            if (e > t->maxDiffDeg[i]) {
                t->maxDiffDeg[i] = e;
            }
        }
    }
}

static double SimTurnsRad(const SimTurns *t)
{
    return ((double)t->turns + t->frac) * 2.0 * kPi;
}

void test_Twin_MatchesF64OnS1ToS20AndF1(void)
{
    static const char *const names[] = { "S1",  "S2",  "S3",  "S4",  "S5",  "S6",  "S7",  "S8",
                                         "S9",  "S10", "S11", "S12", "S13", "S14", "S15", "S16",
                                         "S17", "S18", "S19", "S20", "F1",  "F1" };
    double worst = 0.0;
    uint32_t n;
    for (n = 0u; n < 22u; n++) {
        SimConfig cfg;
        SimStream stream;
        Twins t;
        uint64_t idx;
        TruthState truth;
        GyroSample g;
        int first = 1;
        SimConfigDefault(&cfg);
        TEST_ASSERT_EQUAL_INT(0, SimScenarioApply(names[n], &cfg));
        if (n == 21u) {
            cfg.correction = CONEATT_CORRECTION_PAPER; /* F1 twice: as preset, then corrected */
        }
        TEST_ASSERT_EQUAL_INT(SIM_OK, SimStreamInitialise(&stream, &cfg));
        while (SimStreamNext(&stream, &idx, &truth, &g) == SIM_OK) {
            if (first) {
                TwinsInitialise(&t, (uint32_t)cfg.rateHz,
                                ConeattQ31AngleFromRad(SimTurnsRad(&truth.precession)),
                                ConeattQ31AngleFromRad(truth.nutationRad),
                                ConeattQ31AngleFromRad(SimTurnsRad(&truth.spin)), cfg.correction);
                first = 0;
            }
            TwinsFeed(&t, g.rates64.x, g.rates64.y, g.rates64.z, 1);
        }
        printf("%-4s %-5s q31 - f64 max |diff| (deg): prec %.2e  nut %.2e  spin %.2e\n", names[n],
               SimCorrectionName(cfg.correction), t.maxDiffDeg[0], t.maxDiffDeg[1],
               t.maxDiffDeg[2]);
        if (t.maxDiffDeg[0] > worst) {
            worst = t.maxDiffDeg[0];
        }
        if (t.maxDiffDeg[1] > worst) {
            worst = t.maxDiffDeg[1];
        }
        if (t.maxDiffDeg[2] > worst) {
            worst = t.maxDiffDeg[2];
        }
    }
    printf("S1-S20, F1 worst q31 - f64: %.2e deg\n", worst);
    TEST_ASSERT_TRUE(worst <= 0.01);
}

/* eq. (2) static cone: α, Ω, ω0 (rad, rad/s), scale error k on all axes */
static void ConeRun(double alpha, double omega, double spin, uint32_t fs, double seconds, double k,
                    ConeattCorrection corr, double maxDiffDeg[3])
{
    static Twins t;
    const uint32_t n = (uint32_t)(seconds * fs) + 1u;
    uint32_t i;
    TwinsInitialise(&t, fs, 0u, ConeattQ31AngleFromRad(alpha), 0u, corr);
    for (i = 0u; i < n; i++) {
        const double tt = (double)i / fs;
        const double ph = (omega - spin) * tt;
        TwinsFeed(&t, (1.0 + k) * (omega * (cos(alpha) - 1.0) + spin),
                  (1.0 + k) * (-omega * cos(ph) * sin(alpha)),
                  (1.0 + k) * (-omega * sin(ph) * sin(alpha)), 1);
    }
    memcpy(maxDiffDeg, t.maxDiffDeg, sizeof t.maxDiffDeg);
}

void test_Twin_MatchesF64At100000DpsAnd20kHzFor120s(void)
{
    const double d2r = kPi / 180.0;
    double none[3];
    double paper[3];
    ConeRun(5.0 * d2r, 180.0 * d2r, 100000.0 * d2r, 20000u, 120.0, 1e-3, CONEATT_CORRECTION_NONE,
            none);
    ConeRun(5.0 * d2r, 180.0 * d2r, 100000.0 * d2r, 20000u, 120.0, 1e-3, CONEATT_CORRECTION_PAPER,
            paper);
    printf("100000 deg/s 20 kHz 120 s, q31 - f64 max |diff| (deg): none %.2e %.2e %.2e  "
           "paper %.2e %.2e %.2e\n",
           none[0], none[1], none[2], paper[0], paper[1], paper[2]);
    TEST_ASSERT_TRUE(none[0] <= 0.01 && none[1] <= 0.01 && none[2] <= 0.01);
    TEST_ASSERT_TRUE(paper[0] <= 0.01 && paper[1] <= 0.01 && paper[2] <= 0.01);
}

/* coneatt-sim --precision q31: the run loop drives the q31 twin (rates rounded to Q20) and scores
 * it like the others; its errors against the truth match the f64 twin's within 0.01°. */
void test_Sim_PrecisionQ31RunsAndMatchesF64(void)
{
    char err[200];
    char *argv[] = { "coneatt-sim", "--scenario", "S20", "--precision", "q31" };
    SimConfig cfg;
    SimResult r31;
    SimResult r64;
    uint32_t i;
    SimConfigDefault(&cfg);
    TEST_ASSERT_EQUAL_INT_MESSAGE(SIM_ARGS_OK,
                                  SimParseArgs(5, argv, &cfg, NULL, NULL, err, sizeof err), err);
    TEST_ASSERT_EQUAL_INT(SIM_PRECISION_Q31, cfg.precision);
    TEST_ASSERT_EQUAL_STRING("q31", SimPrecisionName(cfg.precision));
    TEST_ASSERT_EQUAL_INT(SIM_OK, SimRun(&cfg, NULL, NULL, &r31));
    cfg.precision = SIM_PRECISION_F64;
    TEST_ASSERT_EQUAL_INT(SIM_OK, SimRun(&cfg, NULL, NULL, &r64));
    TEST_ASSERT_EQUAL_UINT64(r64.updates, r31.updates);
    TEST_ASSERT_EQUAL_UINT64(r31.samples, r31.statusCounts[CONEATT_OK]);
    for (i = 0u; i < 3u; i++) {
        TEST_ASSERT_DOUBLE_WITHIN(0.01, r64.maxAbsErrDeg[i], r31.maxAbsErrDeg[i]);
        TEST_ASSERT_DOUBLE_WITHIN(0.01, r64.finalErrDeg[i], r31.finalErrDeg[i]);
    }
    TEST_ASSERT_DOUBLE_WITHIN(0.01, r64.rollCorrectionDeg, r31.rollCorrectionDeg);
    argv[4] = "q64";
    SimConfigDefault(&cfg);
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_ERROR, SimParseArgs(5, argv, &cfg, NULL, NULL, err, sizeof err));
}
