/*
 * test_coneatt_prefilter_rest.c — the measurement pre-processing (coneatt_prefilter.h), both twins:
 * the rest-bias estimate (mean and standard error of Gaussian samples with a known mean and σ) and
 * the error contract: bad settings and bad input leave the state byte for byte unchanged. The
 * harness is prefilter_harness.h; the offset removal and filter compensation are
 * test_coneatt_prefilter.c.
 */
#include "prefilter_harness.h"

void setUp(void) {}
void tearDown(void) {}

/* ---- rest-bias estimate --------------------------------------------------------------------- */

/* n Gaussian samples with mean μ and σ per axis: the mean within 4σ/√n, the standard error within
 * 2 % of σ/√n, the sample σ within 2 %. f32 with 1e6 samples: the compensated sums keep the mean
 * to 4σ/√n + 1e-7 rad/s (a plain float32 running sum would be off by ~1e-4). */
/* n samples of mean mu and deviation sigma (rad/s) through the rest-bias estimate of twin S (real
 * type T): its mean, standard error and sample deviation */
#define PT_REST_BIAS_RUN(S, T)                                                                     \
    static void RestBiasRun_##S(uint32_t n, const double mu[3], const double sigma[3],             \
                                double mean[3], double se[3], double sd[3])                        \
    {                                                                                              \
        Rng rng = { UINT64_C(77) };                                                                \
        ConeattRestBiasState_##S st;                                                               \
        ConeattRestBiasResult_##S res;                                                             \
        uint32_t i;                                                                                \
        int a;                                                                                     \
        TEST_ASSERT_EQUAL_INT(                                                                     \
            CONEATT_OK, ConeattRestBiasInitialise_##S(&st, &coneattRestBiasSettingsDefault_##S));  \
        for (i = 0; i < n; i++) {                                                                  \
            const ConeattVector3_##S v = { (T)(mu[0] + sigma[0] * Gauss(&rng)),                    \
                                           (T)(mu[1] + sigma[1] * Gauss(&rng)),                    \
                                           (T)(mu[2] + sigma[2] * Gauss(&rng)) };                  \
            TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattRestBiasAdd_##S(&st, &v));                    \
        }                                                                                          \
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattRestBiasFinish_##S(&st, &res));                   \
        TEST_ASSERT_EQUAL_UINT32(n, res.samples);                                                  \
        for (a = 0; a < 3; a++) {                                                                  \
            mean[a] = res.meanRadps[a];                                                            \
            se[a] = res.standardErrorRadps[a];                                                     \
            sd[a] = res.sampleStdRadps[a];                                                         \
        }                                                                                          \
    }
PT_REST_BIAS_RUN(f64, double)
PT_REST_BIAS_RUN(f32, float)

static void CheckRestBias(bool f64, uint32_t n)
{
    const double mu[3] = { 0.0123, -0.0211, 0.0049 }; /* rad/s */
    const double sigma[3] = { 0.003, 0.002, 0.004 };
    double mean[3];
    double se[3];
    double sd[3];
    int a;
    if (f64) {
        RestBiasRun_f64(n, mu, sigma, mean, se, sd);
    } else {
        RestBiasRun_f32(n, mu, sigma, mean, se, sd);
    }
    for (a = 0; a < 3; a++) {
        const double expectSe = sigma[a] / sqrt((double)n);
        TEST_ASSERT_DOUBLE_WITHIN(4.0 * expectSe + (f64 ? 0.0 : 1e-7), mu[a], mean[a]);
        TEST_ASSERT_DOUBLE_WITHIN(0.02 * expectSe, expectSe, se[a]);
        TEST_ASSERT_DOUBLE_WITHIN(0.02 * sigma[a], sigma[a], sd[a]);
    }
}
void test_RestBias_MeanAndStandardError_f64(void)
{
    CheckRestBias(true, 20000u);
}
void test_RestBias_MeanAndStandardError_f32(void)
{
    CheckRestBias(false, 20000u);
}
void test_RestBias_LongWindowKeepsPrecision_f32(void)
{
    CheckRestBias(false, 1000000u);
}

void test_RestBias_RefusesShortWindow_MovingBody_AndBadInput(void)
{
    ConeattRestBiasSettings_f32 cfg = coneattRestBiasSettingsDefault_f32;
    ConeattRestBiasState_f32 st;
    ConeattRestBiasState_f32 copy;
    ConeattRestBiasResult_f32 res;
    ConeattRestBiasResult_f32 resCopy;
    const ConeattVector3_f32 still = { 0.01f, -0.02f, 0.005f };
    const ConeattVector3_f32 moving = { 0.01f, 0.2f, 0.005f }; /* 11.5 °/s > 10 °/s */
    const ConeattVector3_f32 bad = { NAN, 0.0f, 0.0f };
    const ConeattVector3_f32 inf = { 0.0f, 0.0f, INFINITY };
    uint32_t i;
    cfg.minSamples = 10u;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattRestBiasInitialise_f32(&st, &cfg));
    for (i = 0; i < 9u; i++) {
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattRestBiasAdd_f32(&st, &still));
    }
    memset(&res, 0x5A, sizeof res);
    resCopy = res;
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_TOO_FEW_SAMPLES, ConeattRestBiasFinish_f32(&st, &res));
    TEST_ASSERT_EQUAL_MEMORY(&resCopy, &res, sizeof res);
    copy = st;
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NON_FINITE_INPUT, ConeattRestBiasAdd_f32(&st, &bad));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NON_FINITE_INPUT, ConeattRestBiasAdd_f32(&st, &inf));
    TEST_ASSERT_EQUAL_MEMORY(&copy, &st, sizeof st);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattRestBiasAdd_f32(&st, &still));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattRestBiasFinish_f32(&st, &res));
    TEST_ASSERT_EQUAL_FLOAT(0.01f, res.meanRadps[0]);
    TEST_ASSERT_EQUAL_FLOAT(0.0f, res.standardErrorRadps[0]);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattRestBiasAdd_f32(&st, &moving));
    memset(&res, 0x5A, sizeof res);
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_AT_REST, ConeattRestBiasFinish_f32(&st, &res));
    TEST_ASSERT_EQUAL_MEMORY(&resCopy, &res, sizeof res);
}

void test_RestBias_BadSettingsAndPointers(void)
{
    ConeattRestBiasSettings_f64 cfg = coneattRestBiasSettingsDefault_f64;
    ConeattRestBiasState_f64 st;
    ConeattRestBiasState_f64 copy;
    ConeattRestBiasResult_f64 res;
    const ConeattVector3_f64 v = { 0.0, 0.0, 0.0 };
    memset(&st, 0xA5, sizeof st);
    copy = st;
    cfg.minSamples = 1u;
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS, ConeattRestBiasInitialise_f64(&st, &cfg));
    cfg = coneattRestBiasSettingsDefault_f64;
    cfg.maxRestRateRadps = 0.0;
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS, ConeattRestBiasInitialise_f64(&st, &cfg));
    cfg.maxRestRateRadps = NAN;
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS, ConeattRestBiasInitialise_f64(&st, &cfg));
    TEST_ASSERT_EQUAL_MEMORY(&copy, &st, sizeof st);
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, ConeattRestBiasAdd_f64(&st, &v));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, ConeattRestBiasFinish_f64(&st, &res));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattRestBiasInitialise_f64(NULL, &cfg));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattRestBiasAdd_f64(&st, NULL));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattRestBiasFinish_f64(NULL, &res));
    TEST_ASSERT_EQUAL_MEMORY(&copy, &st, sizeof st);
}

/* ---- the error contract ------------------------------------------------------------------- */

/* Every out-of-range settings field is refused and leaves the state untouched. */
void test_Settings_EveryBadFieldRefused_StateUnchanged(void)
{
    ConeattPrefilterState_f32 st;
    ConeattPrefilterState_f32 copy;
    ConeattPrefilterSettings_f32 c;
    int caseNo;
    memset(&st, 0xC3, sizeof st);
    copy = st;
    for (caseNo = 0; caseNo < 28; caseNo++) {
        c = coneattPrefilterSettingsDefault_f32;
        switch (caseNo) {
        case 0: c.sampleRateHz = 0.5f; break;
        case 1: c.sampleRateHz = NAN; break;
        case 2: c.sampleRateHz = 2e6f; break;
        case 3: c.restBiasRadps[1] = INFINITY; break;
        case 4: c.restBiasRadps[2] = 11.0f; break;
        case 5: c.filter[0].type = (ConeattGyroFilterType)7; break;
        case 6:
            c.filter[1].type = CONEATT_GYRO_FILTER_BUTTERWORTH2;
            c.filter[1].cutoffHz = 0.0f;
            break;
        case 7:
            c.filter[2].type = CONEATT_GYRO_FILTER_BUTTERWORTH2;
            c.filter[2].cutoffHz = 500.0f;
            break; /* = fs/2 */
        case 8:
            c.filter[0].type = CONEATT_GYRO_FILTER_BUTTERWORTH2;
            c.filter[0].cutoffHz = NAN;
            break;
        case 9: c.offsetWindowRevolutions = 0.4f; break;
        case 10: c.offsetWindowRevolutions = 2000.0f; break;
        case 11: c.offsetWindowRevolutions = NAN; break;
        case 12: c.maxOffsetWindowS = 0.0005f; break; /* < Δt */
        case 13: c.maxOffsetWindowS = 1e4f; break;
        case 14: c.frequencyWindowRevolutions = 0.1f; break;
        case 15: c.frequencyWindowRevolutions = INFINITY; break;
        case 16: c.frequencyMinWindowS = 0.0f; break;
        case 17: c.frequencyMinWindowS = 3.0f; break; /* > maxOffsetWindowS */
        case 18: c.restartFraction = 0.0f; break;
        case 19: c.restartFraction = 1.5f; break;
        case 20: c.minRadialRateRadps = -1.0f; break;
        case 21: c.minRadialRateRadps = NAN; break;
        case 22: c.maxRateRadps = 0.0f; break;
        case 23: c.maxRateRadps = 2e5f; break;
        case 24: c.restartFraction = NAN; break;
        case 25: c.fitDecimation = 0u; break;
        case 26: c.fitDecimation = 65u; break;
        default: c.frequencyMinWindowS = NAN; break;
        }
        TEST_ASSERT_EQUAL_INT_MESSAGE(CONEATT_ERR_INVALID_SETTINGS,
                                      ConeattPrefilterInitialise_f32(&st, &c),
                                      "bad settings accepted");
        TEST_ASSERT_EQUAL_MEMORY(&copy, &st, sizeof st);
    }
    c = coneattPrefilterSettingsDefault_f32;
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattPrefilterInitialise_f32(NULL, &c));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattPrefilterInitialise_f32(&st, NULL));
    TEST_ASSERT_EQUAL_MEMORY(&copy, &st, sizeof st);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattPrefilterInitialise_f32(&st, &c));
}

/* NaN/Inf/out-of-range input, NULL pointers, a state never initialised or corrupted: an error, the
 * state byte for byte unchanged, nothing written to the output. Checked after the fit is running. */
static void CheckBadInput(bool f64)
{
    Config c = DefaultConfig(20000.0);
    Pf pf;
    Pf copy;
    int i;
    c.cutoffHz[0] = c.cutoffHz[1] = c.cutoffHz[2] = 500.0;
    PfInitialise(&pf, f64, &c);
    for (i = 0; i < 2000; i++) {
        const double in[3] = { 1745.0, 0.3 * cos(-1745.0 * i / 20000.0) + 5.0,
                               0.3 * sin(-1745.0 * i / 20000.0) };
        double out[3];
        PfStep(&pf, in, out);
    }
    TEST_ASSERT_TRUE(PfEstimates(&pf).ready);
    copy = pf;
    for (i = 0; i < 7; i++) {
        const double bad[7][3] = { { NAN, 0, 0 },    { 0, INFINITY, 0 }, { 0, 0, -INFINITY },
                                   { 2001.0, 0, 0 }, { 0, -2001.0, 0 },  { 0, 0, 2001.0 },
                                   { NAN, NAN, NAN } };
        const ConeattStatus expect =
            (i >= 3 && i <= 5) ? CONEATT_ERR_INPUT_RANGE : CONEATT_ERR_NON_FINITE_INPUT;
        if (f64) {
            const ConeattVector3_f64 v = { bad[i][0], bad[i][1], bad[i][2] };
            ConeattVector3_f64 o = { 7.0, 7.0, 7.0 };
            TEST_ASSERT_EQUAL_INT(expect, ConeattPrefilterUpdate_f64(&pf.s64, &v, &o));
            TEST_ASSERT_EQUAL_DOUBLE(7.0, o.x);
            TEST_ASSERT_EQUAL_DOUBLE(7.0, o.z);
        } else {
            const ConeattVector3_f32 v = { (float)bad[i][0], (float)bad[i][1], (float)bad[i][2] };
            ConeattVector3_f32 o = { 7.0f, 7.0f, 7.0f };
            TEST_ASSERT_EQUAL_INT(expect, ConeattPrefilterUpdate_f32(&pf.s32, &v, &o));
            TEST_ASSERT_EQUAL_FLOAT(7.0f, o.x);
            TEST_ASSERT_EQUAL_FLOAT(7.0f, o.z);
        }
        TEST_ASSERT_EQUAL_MEMORY(&copy, &pf, sizeof pf);
    }
    if (f64) {
        ConeattVector3_f64 v = { 0, 0, 0 };
        ConeattPrefilterEstimates_f64 e;
        ConeattPrefilterState_f64 zero;
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattPrefilterUpdate_f64(NULL, &v, &v));
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                              ConeattPrefilterUpdate_f64(&pf.s64, NULL, &v));
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                              ConeattPrefilterUpdate_f64(&pf.s64, &v, NULL));
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                              ConeattPrefilterGetEstimates_f64(&pf.s64, NULL));
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattPrefilterGetEstimates_f64(NULL, &e));
        memset(&zero, 0, sizeof zero);
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED,
                              ConeattPrefilterUpdate_f64(&zero, &v, &v));
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED,
                              ConeattPrefilterGetEstimates_f64(&zero, &e));
        pf.s64.r1Im = NAN; /* corrupted */
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED,
                              ConeattPrefilterUpdate_f64(&pf.s64, &v, &v));
        pf = copy;
        pf.s64.flags |= 0x100u;
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED,
                              ConeattPrefilterUpdate_f64(&pf.s64, &v, &v));
    } else {
        ConeattVector3_f32 v = { 0, 0, 0 };
        ConeattPrefilterEstimates_f32 e;
        ConeattPrefilterState_f32 zero;
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattPrefilterUpdate_f32(NULL, &v, &v));
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                              ConeattPrefilterUpdate_f32(&pf.s32, NULL, &v));
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                              ConeattPrefilterUpdate_f32(&pf.s32, &v, NULL));
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattPrefilterGetEstimates_f32(NULL, &e));
        memset(&zero, 0, sizeof zero);
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED,
                              ConeattPrefilterUpdate_f32(&zero, &v, &v));
        pf.s32.offsetRe = INFINITY; /* corrupted */
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED,
                              ConeattPrefilterUpdate_f32(&pf.s32, &v, &v));
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED,
                              ConeattPrefilterGetEstimates_f32(&pf.s32, &e));
    }
}
/* A corruption met on a sample between fit samples (which checks its outputs, not every field):
 * refused, nothing written. */
void test_CorruptionBetweenFitSamples_Refused_StateUnchanged(void)
{
    Config c = DefaultConfig(20000.0);
    Pf pf;
    Pf copy;
    int i;
    const ConeattVector3_f32 v = { 1745.0f, 5.3f, 0.1f };
    ConeattVector3_f32 o = { 7.0f, 7.0f, 7.0f };
    PfInitialise(&pf, false, &c);
    for (i = 0; i < 2001; i++) {
        const double in[3] = { 1745.0, 0.3 * cos(-1745.0 * i / 20000.0) + 5.0,
                               0.3 * sin(-1745.0 * i / 20000.0) };
        double out[3];
        PfStep(&pf, in, out);
    }
    TEST_ASSERT_NOT_EQUAL(0u, pf.s32.fitPhase);
    pf.s32.offsetLagIm = NAN;
    copy = pf;
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, ConeattPrefilterUpdate_f32(&pf.s32, &v, &o));
    TEST_ASSERT_EQUAL_MEMORY(&copy, &pf, sizeof pf);
    TEST_ASSERT_EQUAL_FLOAT(7.0f, o.y);
    pf.s32.offsetLagIm = 0.0f;
    pf.s32.settings.restBiasRadps[0] = INFINITY;
    copy = pf;
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, ConeattPrefilterUpdate_f32(&pf.s32, &v, &o));
    TEST_ASSERT_EQUAL_MEMORY(&copy, &pf, sizeof pf);
    pf.s32.settings.restBiasRadps[0] = 0.0f;
    pf.s32.fitPhase = pf.s32.settings.fitDecimation; /* impossible phase */
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, ConeattPrefilterUpdate_f32(&pf.s32, &v, &o));
}

void test_BadInput_StateUnchanged_f64(void)
{
    CheckBadInput(true);
}
void test_BadInput_StateUnchanged_f32(void)
{
    CheckBadInput(false);
}

/* Before the window spans half a turn the fit is not used: not ready, offsets 0. */
void test_Estimates_NotReadyAtStart(void)
{
    Config c = DefaultConfig(20000.0);
    Pf pf;
    Est e;
    double out[3];
    const double in[3] = { 1745.0, 5.0, 0.0 };
    PfInitialise(&pf, false, &c);
    e = PfEstimates(&pf);
    TEST_ASSERT_FALSE(e.ready);
    PfStep(&pf, in, out);
    PfStep(&pf, in, out);
    e = PfEstimates(&pf);
    TEST_ASSERT_FALSE(e.ready);
    TEST_ASSERT_EQUAL_DOUBLE(0.0, e.offset[0]);
    TEST_ASSERT_EQUAL_FLOAT(5.0f, (float)out[1]);
}
