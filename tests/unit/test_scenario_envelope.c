/*
 * test_scenario_envelope.c — host_sim's flight-envelope settings: presets F1–F9, the new flags
 * (ranges, precedence, refused combinations), the filtered stream against the analytic filter
 * response, and the frame-independent scores of whole runs.
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "scenario.h"
#include "sim_test_preset.h"
#include "unity.h"

#define PI_D 3.14159265358979323846
#define DEG  (PI_D / 180.0)

void setUp(void) {}
void tearDown(void) {}

static char lastErr[256];

static SimArgsResult parseN(int argc, const char **argv, SimConfig *cfg)
{
    SimConfigDefault(cfg);
    lastErr[0] = '\0';
    return SimParseArgs(argc, (char **)argv, cfg, NULL, NULL, lastErr, sizeof lastErr);
}

#define PARSE(cfg, ...)                                                                            \
    do {                                                                                           \
        const char *av_[] = { "x", __VA_ARGS__ };                                                  \
        result = parseN((int)(sizeof av_ / sizeof av_[0]), av_, (cfg));                            \
    } while (0)

void test_envelope_presets(void)
{
    SimConfig c;
    SimConfigDefault(&c);
    c.correction = CONEATT_CORRECTION_PAPER;
    TEST_ASSERT_EQUAL_INT(0, SimScenarioApply("F1", &c));
    TEST_ASSERT_EQUAL_DOUBLE(100000.0, c.motion.spinDps);
    TEST_ASSERT_EQUAL_DOUBLE(20000.0, c.rateHz);
    TEST_ASSERT_EQUAL_DOUBLE(7e-4, c.arwDpsRtHz);
    TEST_ASSERT_EQUAL_DOUBLE(1e-4, c.scale[0]);
    TEST_ASSERT_EQUAL_DOUBLE(0.0, c.scale[1]);
    TEST_ASSERT_EQUAL_INT(CONEATT_CORRECTION_PAPER, c.correction); /* physics only */
    TEST_ASSERT_EQUAL_INT(0, SimScenarioApply("F2", &c));
    TEST_ASSERT_EQUAL_DOUBLE(2.0, c.motion.alpha0Deg + c.motion.alphaRateDps * 60.0);
    TEST_ASSERT_EQUAL_DOUBLE(120.0, c.motion.coningDps + c.motion.coningAccelDps2 * 60.0);
    TEST_ASSERT_EQUAL_INT(0, SimScenarioApply("F3", &c));
    TEST_ASSERT_EQUAL_DOUBLE(0.2, c.motion.rippleDeg);
    TEST_ASSERT_EQUAL_DOUBLE(3.0, c.motion.rippleHz);
    TEST_ASSERT_EQUAL_INT(0, SimScenarioApply("F4", &c));
    TEST_ASSERT_EQUAL_DOUBLE(3.0, c.motion.dynamicStartS);
    TEST_ASSERT_EQUAL_DOUBLE(0.0, c.motion.rippleDeg);
    TEST_ASSERT_EQUAL_INT(0, SimScenarioApply("F5", &c));
    TEST_ASSERT_EQUAL_DOUBLE(0.0, c.motion.dynamicStartS);
    TEST_ASSERT_EQUAL_DOUBLE(0.5, c.biasDps[1]);
    TEST_ASSERT_EQUAL_DOUBLE(-0.15, c.misalignDeg[2]);
    TEST_ASSERT_EQUAL_DOUBLE(1e-3, c.rrwDpsRtS);
    TEST_ASSERT_EQUAL_INT(0, SimScenarioApply("F6", &c));
    TEST_ASSERT_EQUAL_DOUBLE(0.0, c.rrwDpsRtS);
    TEST_ASSERT_EQUAL_DOUBLE(500.0, c.bandwidthHz);
    TEST_ASSERT_EQUAL_DOUBLE(-1000.0, c.motion.spinAccelDps2);
    TEST_ASSERT_EQUAL_INT(0, SimScenarioApply("F7", &c));
    TEST_ASSERT_EQUAL_DOUBLE(0.7, c.motion.axisRateDps);
    TEST_ASSERT_EQUAL_DOUBLE(0.0, c.bandwidthHz);
    TEST_ASSERT_EQUAL_INT(0, SimScenarioApply("F8", &c));
    TEST_ASSERT_EQUAL_DOUBLE(1e-2, c.scale[2]);
    TEST_ASSERT_EQUAL_DOUBLE(1000.0, c.rateHz);
    TEST_ASSERT_EQUAL_INT(0, SimScenarioApply("F9", &c));
    TEST_ASSERT_EQUAL_DOUBLE(0.0, c.scale[0]);
    TEST_ASSERT_EQUAL_DOUBLE(5e-4, c.arwDpsRtHz);
    TEST_ASSERT_EQUAL_INT(-1, SimScenarioApply("F10", &c));
}

void test_every_envelope_preset_passes_the_checks(void)
{
    static const char *const names[] = { "F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8", "F9" };
    uint32_t i;
    for (i = 0u; i < 9u; ++i) {
        SimConfig c;
        SimArgsResult result;
        const char *av[] = { "x", "--scenario", names[i] };
        result = parseN(3, av, &c);
        TEST_ASSERT_EQUAL_INT_MESSAGE(SIM_ARGS_OK, result, lastErr);
    }
}

void test_per_axis_bias_overrides_all_axes_bias_in_any_order(void)
{
    SimConfig c;
    SimArgsResult result;
    PARSE(&c, "--bias-y-dps", "0.5", "--bias-dps", "2");
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_OK, result);
    TEST_ASSERT_EQUAL_DOUBLE(2.0, c.biasDps[0]);
    TEST_ASSERT_EQUAL_DOUBLE(0.5, c.biasDps[1]);
    TEST_ASSERT_EQUAL_DOUBLE(2.0, c.biasDps[2]);
    PARSE(&c, "--scenario", "F5", "--bias-z-dps", "0");
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_OK, result);
    TEST_ASSERT_EQUAL_DOUBLE(1.0, c.biasDps[0]);
    TEST_ASSERT_EQUAL_DOUBLE(0.0, c.biasDps[2]);
}

void test_saturation_per_axis_group(void)
{
    SimConfig c;
    SimArgsResult result;
    PARSE(&c, "--saturation-dps", "3000", "--saturation-x-dps", "20000");
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_OK, result);
    TEST_ASSERT_EQUAL_DOUBLE(20000.0, SimSaturationAxisDps(&c, 0u));
    TEST_ASSERT_EQUAL_DOUBLE(3000.0, SimSaturationAxisDps(&c, 1u));
    PARSE(&c, "--saturation-r-dps", "2000");
    TEST_ASSERT_EQUAL_DOUBLE(0.0, SimSaturationAxisDps(&c, 0u));
    TEST_ASSERT_EQUAL_DOUBLE(2000.0, SimSaturationAxisDps(&c, 2u));
}

void test_spin_range_is_what_the_library_takes(void)
{
    SimConfig c;
    SimArgsResult result;
    PARSE(&c, "--spin-dps", "114000", "--rate-hz", "20000", "--duration-s", "0.01");
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_OK, result);
    PARSE(&c, "--spin-dps", "114001");
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_ERROR, result);
}

/* every refusal is one line */
static void refused(SimArgsResult result, const char *what)
{
    TEST_ASSERT_EQUAL_INT_MESSAGE(SIM_ARGS_ERROR, result, what);
    TEST_ASSERT_TRUE_MESSAGE(lastErr[0] != '\0', what);
    TEST_ASSERT_NULL_MESSAGE(strchr(lastErr, '\n'), what);
}

void test_new_flags_are_range_checked_and_nonsense_refused(void)
{
    SimConfig c;
    SimArgsResult result;
    PARSE(&c, "--misalign-x-deg", "5.1");
    refused(result, "misalignment");
    PARSE(&c, "--rrw-dps-rts", "-1e-3");
    refused(result, "rrw");
    PARSE(&c, "--bias-z-dps", "nan");
    refused(result, "bias");
    PARSE(&c, "--saturation-x-dps", "-5");
    refused(result, "saturation");
    PARSE(&c, "--axis-rate-dps", "31");
    refused(result, "axis rate range");
    PARSE(&c, "--bandwidth-hz", "500", "--rate-hz", "1000");
    refused(result, "bandwidth at fs/2");
    TEST_ASSERT_NOT_NULL(strstr(lastErr, "fs/2"));
    PARSE(&c, "--bandwidth-hz", "0.5");
    refused(result, "bandwidth below 1 Hz");
    PARSE(&c, "--dynamic-start-s", "61");
    refused(result, "dynamic start beyond the duration");
    TEST_ASSERT_NOT_NULL(strstr(lastErr, "beyond the duration"));
    PARSE(&c, "--axis-rate-dps", "2");
    refused(result, "the turn takes the nutation past 90 deg"); /* 5 + 2·60 > 90 */
    PARSE(&c, "--ripple-hz", "300", "--ripple-deg", "0.1");
    refused(result, "ripple above fs/4");
    PARSE(&c, "--correction", "robustish");
    refused(result, "unknown correction");
    PARSE(&c, "--dynamic-start-s", "60", "--axis-rate-dps", "1");
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_OK, result);
}

void test_correction_modes_come_from_one_list(void)
{
    ConeattCorrection m = CONEATT_CORRECTION_PAPER;
    uint32_t i;
    TEST_ASSERT_TRUE(SimCorrectionCount() >= 2u);
    TEST_ASSERT_EQUAL_STRING("none", SimCorrectionNameAt(0u));
    TEST_ASSERT_NULL(SimCorrectionNameAt(SimCorrectionCount()));
    for (i = 0u; i < SimCorrectionCount(); ++i) {
        TEST_ASSERT_EQUAL_INT(0, SimCorrectionFromName(SimCorrectionNameAt(i), &m));
        TEST_ASSERT_EQUAL_STRING(SimCorrectionNameAt(i), SimCorrectionName(m));
    }
    TEST_ASSERT_EQUAL_INT(-1, SimCorrectionFromName("Paper", &m));
}

/* The filtered stream from its first sample (the pre-roll settled the filter): F1 physics without
 * errors and a 500 Hz filter; the radial rates are the truth's sinusoid at f = (w0 − Ω)/360 =
 * 277.28 Hz through |H| = 1/sqrt(1 + u^4), arg H = −atan2(sqrt 2 u, 1 − u²) (worked out here), the x
 * rate (constant) passes at gain 1. */
void test_filtered_stream_matches_the_analytic_response_from_sample_0(void)
{
    SimConfig c;
    SimStream st;
    uint32_t k;
    const double f = (100000.0 - 180.0) / 360.0;
    const double u = f / 500.0;
    const double gain = 1.0 / sqrt(1.0 + u * u * u * u);
    const double lag = atan2(sqrt(2.0) * u, 1.0 - u * u);
    const double amp = 180.0 * DEG * sin(5.0 * DEG);
    SimConfigDefault(&c);
    TEST_ASSERT_EQUAL_INT(0, SimScenarioApply("F1", &c));
    c.scale[0] = 0.0;
    c.arwDpsRtHz = 0.0;
    c.bandwidthHz = 500.0;
    c.durationS = 0.05;
    TEST_ASSERT_EQUAL_INT(SIM_OK, SimStreamInitialise(&st, &c));
    TEST_ASSERT_EQUAL_UINT32(8u, st.oversample);
    for (k = 0u; k < 1000u; ++k) {
        uint64_t index;
        TruthState t;
        GyroSample g;
        double phi;
        TEST_ASSERT_EQUAL_INT(SIM_OK, SimStreamNext(&st, &index, &t, &g));
        /* static cone, eq. (2): ωy = −A cos φ, ωz = −A sin φ, φ = δ1 − δ3 turning at −2π f;
         * the filter delays the phase: φ_out = φ + lag */
        phi = 2.0 * PI_D * (t.precession.frac - t.spin.frac);
        TEST_ASSERT_DOUBLE_WITHIN(0.002 * amp, -amp * gain * cos(phi + lag), g.rates64.y);
        TEST_ASSERT_DOUBLE_WITHIN(0.002 * amp, -amp * gain * sin(phi + lag), g.rates64.z);
        TEST_ASSERT_DOUBLE_WITHIN(1e-9 * t.bodyRates.x, t.bodyRates.x, g.rates64.x);
    }
}

/* Scores of a whole run: an x scale error on a static cone turns δ1 and δ3 by about the same angle
 * (a rotation about the cone axis, 5° from body x): the roll error is that angle, the attitude error
 * its angle (below 180°); F1 without noise for 2 s: k ωx t = 1e-4 · 100,000 · 2 = 20°. */
void test_run_scores_roll_and_attitude_error(void)
{
    SimConfig c = NoiselessPreset("F1");
    SimResult r;
    c.durationS = 2.0;
    TEST_ASSERT_EQUAL_INT(SIM_OK, SimRun(&c, NULL, NULL, &r));
    TEST_ASSERT_DOUBLE_WITHIN(0.2, 20.0, r.finalErrDeg[2]);
    TEST_ASSERT_DOUBLE_WITHIN(0.02 * 20.0, r.finalErrDeg[2], r.finalRollErrDeg);
    TEST_ASSERT_DOUBLE_WITHIN(0.02 * 20.0, fabs(r.finalRollErrDeg), r.finalAttitudeErrDeg);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, fabs(r.finalRollErrDeg), r.maxRollErrDeg);
    /* without the scale error the f32 library follows the truth: both scores tiny */
    c.scale[0] = 0.0;
    TEST_ASSERT_EQUAL_INT(SIM_OK, SimRun(&c, NULL, NULL, &r));
    TEST_ASSERT_TRUE(r.maxAttitudeErrDeg < 0.01);
    TEST_ASSERT_TRUE(r.maxRollErrDeg < 0.01);
}

/* The roll error is followed past 180°: an uncorrected F1 reaches ~600° in 60 s; 12 s give about
 * 120° (k ωx t), 24 s about 240°. */
void test_roll_error_is_a_continuous_total(void)
{
    SimConfig c = NoiselessPreset("F1");
    SimResult r;
    c.durationS = 24.0;
    c.rateHz = 5000.0;
    TEST_ASSERT_EQUAL_INT(SIM_OK, SimRun(&c, NULL, NULL, &r));
    TEST_ASSERT_DOUBLE_WITHIN(0.03 * 240.0, 240.0, r.finalRollErrDeg);
    TEST_ASSERT_TRUE(r.maxAttitudeErrDeg <= 180.0);
}

/* A turning axis: the library integrates the true rates (which include the turn) in the launch
 * frame; the truth's launch-frame angles, δ1 and δ3 as continued totals, must agree with it. F7
 * without gyro errors, f64, the whole 60 s: the axis passes the cone angle at 7 s (δ2 of the launch
 * frame dips to 0.45° at 6.5 s; δ1 then stops turning, 1357° in all instead of 10,800°); measured
 * errors below 1e-9°. */
void test_gravity_turn_truth_agrees_with_the_library(void)
{
    SimConfig c = NoiselessPreset("F7");
    SimResult r;
    c.scale[0] = 0.0;
    c.precision = SIM_PRECISION_F64;
    TEST_ASSERT_EQUAL_INT(SIM_OK, SimRun(&c, NULL, NULL, &r));
    TEST_ASSERT_EQUAL_UINT64(0u, r.filledSamples);
    TEST_ASSERT_TRUE(r.maxAbsErrDeg[0] < 1e-6);
    TEST_ASSERT_TRUE(r.maxAbsErrDeg[1] < 1e-6);
    TEST_ASSERT_TRUE(r.maxAbsErrDeg[2] < 1e-6);
    TEST_ASSERT_TRUE(r.maxAttitudeErrDeg < 1e-6);
}
