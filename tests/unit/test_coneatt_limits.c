/*
 * test_coneatt_limits.c — the edges of the prefilter settings' ranges, both twins.
 *
 * Written for the mutants tools/mutate found surviving (docs/MUTATION.md): every range check of
 * PrefilterSettingsValid was tested only well inside or well outside its range, so `<=` → `<` or
 * `>` → `>=` on a limit went unnoticed. Each limit here is taken from the settings' documentation
 * (coneatt_prefilter_types.inc: fs [1, 1e6], K [1, 64], windows [0.5, 1000] turns, restart
 * fraction (0, 1], min radial rate >= 0, max rate (0, 1e5], cutoff (0, fs/2)) and checked exactly
 * on the limit (accepted when the range is closed there, refused when open) and one step outside.
 * The values are exact in float and double, so both twins see the same number.
 * Also the q31 twin's settings conversion: fs a whole number in [1, 1e6] after rounding
 * (coneatt_q31.h), so 0.5 Hz (rounds to 1) and 1e6 Hz are taken, 0.25 Hz and 1e6 + 1 Hz are not.
 */
#include <float.h>
#include <math.h>

#include "coneatt.h"
#include "coneatt_prefilter.h"
#include "coneatt_q31.h"
#include "unity.h"

void setUp(void) {}
void tearDown(void) {}

static ConeattPrefilterState_f32 s32;
static ConeattPrefilterState_f64 s64;

/* The statements (on `c`, a pointer to a copy of the default settings) applied to both twins;
 * both must answer `expect`. */
#define CHECK(expect, ...)                                                                         \
    do {                                                                                           \
        ConeattPrefilterSettings_f32 c32 = coneattPrefilterSettingsDefault_f32;                    \
        ConeattPrefilterSettings_f64 c64 = coneattPrefilterSettingsDefault_f64;                    \
        {                                                                                          \
            ConeattPrefilterSettings_f32 *c = &c32;                                                \
            __VA_ARGS__;                                                                           \
        }                                                                                          \
        {                                                                                          \
            ConeattPrefilterSettings_f64 *c = &c64;                                                \
            __VA_ARGS__;                                                                           \
        }                                                                                          \
        TEST_ASSERT_EQUAL_INT_MESSAGE((expect), ConeattPrefilterInitialise_f32(&s32, &c32),        \
                                      "f32: " #__VA_ARGS__);                                       \
        TEST_ASSERT_EQUAL_INT_MESSAGE((expect), ConeattPrefilterInitialise_f64(&s64, &c64),        \
                                      "f64: " #__VA_ARGS__);                                       \
    } while (0)
#define CHECK_FIELD(field, value, expect) CHECK(expect, c->field = (value))

#define OK  CONEATT_OK
#define BAD CONEATT_ERR_INVALID_SETTINGS

void test_sample_rate_limits(void)
{
    /* at 1 Hz the windows must span 4 and 2 fit samples (K = 1): 8 s and 4 s do at 0.5 Hz too */
    CHECK(OK, c->sampleRateHz = 1.0, c->fitDecimation = 1u, c->maxOffsetWindowS = 8.0,
          c->frequencyMinWindowS = 4.0);
    CHECK(BAD, c->sampleRateHz = 0.5, c->fitDecimation = 1u, c->maxOffsetWindowS = 8.0,
          c->frequencyMinWindowS = 4.0);
    CHECK_FIELD(sampleRateHz, 1.0e6, OK);
    CHECK_FIELD(sampleRateHz, 2.0e6, BAD);
}

void test_fit_decimation_limits(void)
{
    CHECK_FIELD(fitDecimation, 1u, OK);
    CHECK_FIELD(fitDecimation, 0u, BAD);
    /* K = 64 needs a radial-frequency window of at least 2·64 samples (0.128 s at 1 kHz) */
    CHECK(OK, c->fitDecimation = 64u, c->frequencyMinWindowS = 0.5);
    CHECK(BAD, c->fitDecimation = 65u, c->frequencyMinWindowS = 0.5);
}

void test_window_limits(void)
{
    CHECK_FIELD(offsetWindowRevolutions, 0.5, OK);
    CHECK_FIELD(offsetWindowRevolutions, 0.25, BAD);
    CHECK_FIELD(offsetWindowRevolutions, 1000.0, OK);
    CHECK_FIELD(offsetWindowRevolutions, 1001.0, BAD);
    CHECK_FIELD(frequencyWindowRevolutions, 0.5, OK);
    CHECK_FIELD(frequencyWindowRevolutions, 0.25, BAD);
    CHECK_FIELD(frequencyWindowRevolutions, 1000.0, OK);
    CHECK_FIELD(frequencyWindowRevolutions, 1001.0, BAD);
    CHECK_FIELD(maxOffsetWindowS, 1000.0, OK);
    CHECK_FIELD(maxOffsetWindowS, 1001.0, BAD);
}

void test_restart_fraction_limits(void)
{
    CHECK_FIELD(restartFraction, 1.0, OK);
    CHECK_FIELD(restartFraction, 1.5, BAD);
    CHECK_FIELD(restartFraction, 0.0, BAD);
    CHECK_FIELD(restartFraction, 0.125, OK);
}

void test_rate_limits(void)
{
    CHECK_FIELD(minRadialRateRadps, 0.0, OK);
    CHECK_FIELD(minRadialRateRadps, -0.125, BAD);
    CHECK_FIELD(minRadialRateRadps, 1.0e5, OK);
    CHECK_FIELD(maxRateRadps, 0.0, BAD);
    CHECK_FIELD(maxRateRadps, 0.125, OK);
    CHECK_FIELD(maxRateRadps, 1.0e5, OK);
    CHECK_FIELD(maxRateRadps, 2.0e5, BAD);
}

/* Butterworth cutoff: open at 0 and at fs/2 (fs = 1000 Hz by default). */
void test_cutoff_limits(void)
{
    static const struct {
        float hz;
        ConeattStatus expect;
    } cases[] = { { 0.0, BAD }, { 0.125, OK }, { 499.5, OK }, { 500.0, BAD } };
    unsigned i, axis;
    for (axis = 0u; axis < 3u; axis++) {
        for (i = 0u; i < sizeof cases / sizeof cases[0]; i++) {
            ConeattPrefilterSettings_f32 c32 = coneattPrefilterSettingsDefault_f32;
            ConeattPrefilterSettings_f64 c64 = coneattPrefilterSettingsDefault_f64;
            c32.filter[axis].type = CONEATT_GYRO_FILTER_BUTTERWORTH2;
            c64.filter[axis].type = CONEATT_GYRO_FILTER_BUTTERWORTH2;
            c32.filter[axis].cutoffHz = cases[i].hz;
            c64.filter[axis].cutoffHz = (double)cases[i].hz;
            TEST_ASSERT_EQUAL_INT(cases[i].expect, ConeattPrefilterInitialise_f32(&s32, &c32));
            TEST_ASSERT_EQUAL_INT(cases[i].expect, ConeattPrefilterInitialise_f64(&s64, &c64));
        }
    }
}

static ConeattStatus Q31Rate(double hz, uint32_t *rounded)
{
    ConeattSettings_f64 in = coneattSettingsDefault_f64;
    ConeattSettings_q31 out;
    ConeattStatus st;
    in.sampleRateHz = hz;
    out.sampleRateHz = 0u;
    st = ConeattQ31SettingsFromF64(&in, &out);
    *rounded = out.sampleRateHz;
    return st;
}

void test_q31_settings_rate_limits(void)
{
    uint32_t hz = 0u;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, Q31Rate(1.0e6, &hz));
    TEST_ASSERT_EQUAL_UINT32(1000000u, hz);
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS, Q31Rate(1.0e6 + 1.0, &hz));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, Q31Rate(0.5, &hz));
    TEST_ASSERT_EQUAL_UINT32(1u, hz);
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS, Q31Rate(0.25, &hz));
}

/* The defaults are the ones coneatt_prefilter.h documents ("Defaults: fs 1000 Hz; rest biases 0;
 * no sensor filter on any axis; offset removal on, fit on every 8th sample, window 2 turns, capped
 * at 2 s; radial-frequency window 2 turns but at least 0.05 s; restart fraction 1e-3; min radial
 * rate 1e-3 rad/s; max rate 2000 rad/s"), in both twins. */
#define CHECK_DEFAULTS(d, real)                                                                    \
    do {                                                                                           \
        unsigned k;                                                                                \
        TEST_ASSERT_TRUE((d).sampleRateHz == (real)1000.0);                                        \
        for (k = 0u; k < 3u; k++) {                                                                \
            TEST_ASSERT_TRUE((d).restBiasRadps[k] == (real)0.0);                                   \
            TEST_ASSERT_EQUAL_INT(CONEATT_GYRO_FILTER_NONE, (d).filter[k].type);                   \
        }                                                                                          \
        TEST_ASSERT_TRUE((d).removeRadialOffsets);                                                 \
        TEST_ASSERT_EQUAL_UINT32(8u, (d).fitDecimation);                                           \
        TEST_ASSERT_TRUE((d).offsetWindowRevolutions == (real)2.0);                                \
        TEST_ASSERT_TRUE((d).maxOffsetWindowS == (real)2.0);                                       \
        TEST_ASSERT_TRUE((d).frequencyWindowRevolutions == (real)2.0);                             \
        TEST_ASSERT_TRUE((d).frequencyMinWindowS == (real)0.05);                                   \
        TEST_ASSERT_TRUE((d).restartFraction == (real)1.0e-3);                                     \
        TEST_ASSERT_TRUE((d).minRadialRateRadps == (real)1.0e-3);                                  \
        TEST_ASSERT_TRUE((d).maxRateRadps == (real)2000.0);                                        \
    } while (0)

void test_prefilter_defaults_as_documented(void)
{
    CHECK_DEFAULTS(coneattPrefilterSettingsDefault_f32, float);
    CHECK_DEFAULTS(coneattPrefilterSettingsDefault_f64, double);
}
