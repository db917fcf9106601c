/*
 * test_scenario.c — host_sim/scenario.c: presets, flag parsing and precedence, and whole runs
 * through the library checked against values derived without it:
 *   - S9 without noise (k = 1e-3 on all axes, w0 = 1440, Omega = 180 deg/s, alpha = 5 deg, no
 *     correction): an independent Python integration of eq. (4) (RK4, h = 0.2 ms, rates from the
 *     closed form of eq. (2) times 1 + k) gives at t = 60 s: d1 85.7163, d2 -0.03221, d3 86.1158 deg.
 *     Linearising eq. (4) about the cone gives a nutation error oscillating between 0 and
 *     2 k sin(alpha) (Omega - w0) / Omega = -0.0699 deg.
 *   - S17 without noise (the same with the paper's correction): Sum 2 sees (1 + k)(w0 - Omega) and
 *     Sum 1 the true phase rate (w0 - Omega), so the correction removes k (w0 - Omega) t from the
 *     roll error k w0 t, leaving k Omega t = 1e-3 * 180 * 60 = 10.8 deg.
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "scenario.h"
#include "sim_test_preset.h"
#include "unity.h"

void setUp(void) {}
void tearDown(void) {}

static SimArgsResult parse(int argc, const char **argv, SimConfig *cfg)
{
    char err[256];
    SimConfigDefault(cfg);
    return SimParseArgs(argc, (char **)argv, cfg, NULL, NULL, err, sizeof err);
}

void test_defaults(void)
{
    SimConfig c;
    SimConfigDefault(&c);
    TEST_ASSERT_EQUAL_DOUBLE(1000.0, c.rateHz);
    TEST_ASSERT_EQUAL_DOUBLE(60.0, c.durationS);
    TEST_ASSERT_EQUAL_DOUBLE(5.0e-4, c.arwDpsRtHz);
    TEST_ASSERT_EQUAL_UINT64(1u, c.seed);
    TEST_ASSERT_EQUAL_INT(SIM_READING_FRACTION, c.reading);
    TEST_ASSERT_EQUAL_UINT64(60001u, SimSampleCount(&c));
}

void test_presets_set_paper_conditions(void)
{
    SimConfig c;
    SimConfigDefault(&c);
    TEST_ASSERT_EQUAL_INT(0, SimScenarioApply("S7", &c));
    TEST_ASSERT_EQUAL_DOUBLE(1440.0, c.motion.spinDps);
    TEST_ASSERT_EQUAL_DOUBLE(180.0, c.motion.coningDps);
    TEST_ASSERT_EQUAL_DOUBLE(5.0, c.motion.alpha0Deg);
    TEST_ASSERT_EQUAL_DOUBLE(1e-3, c.scale[0]);
    TEST_ASSERT_EQUAL_DOUBLE(1e-3, c.scale[1]);
    TEST_ASSERT_EQUAL_DOUBLE(1e-3, c.scale[2]);
    TEST_ASSERT_EQUAL_INT(CONEATT_CORRECTION_NONE, c.correction);
    TEST_ASSERT_EQUAL_INT(0, SimScenarioApply("S20", &c));
    TEST_ASSERT_EQUAL_DOUBLE(0.01, c.scale[1]);
    TEST_ASSERT_EQUAL_INT(CONEATT_CORRECTION_PAPER, c.correction);
    TEST_ASSERT_EQUAL_INT(0, SimScenarioApply("S2", &c));
    TEST_ASSERT_EQUAL_DOUBLE(0.0, c.scale[0]);
    TEST_ASSERT_EQUAL_DOUBLE(720.0, c.motion.spinDps);
    TEST_ASSERT_EQUAL_INT(0, SimScenarioApply("S8K", &c));
    TEST_ASSERT_EQUAL_DOUBLE(720.0, c.motion.spinDps);
    TEST_ASSERT_EQUAL_DOUBLE(0.01, c.scale[2]);
    TEST_ASSERT_EQUAL_INT(-1, SimScenarioApply("S21", &c));
    TEST_ASSERT_EQUAL_INT(-1, SimScenarioApply("s9", &c));
}

void test_paper_reading_percent(void)
{
    SimConfig c;
    const char *argv[] = { "x", "--scenario", "S10", "--paper-reading", "percent" };
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_OK, parse(5, argv, &c));
    TEST_ASSERT_EQUAL_DOUBLE(2e-5, c.scale[0]);
    TEST_ASSERT_EQUAL_DOUBLE(0.002, c.paperStatedError);
    TEST_ASSERT_EQUAL_INT(SIM_READING_PERCENT, c.reading);
}

void test_explicit_flags_override_preset_in_any_order(void)
{
    SimConfig a;
    SimConfig b;
    const char *before[] = { "x", "--seed", "7", "--spin-dps=900", "--scenario", "S9" };
    const char *after[] = { "x", "--scenario", "S9", "--seed", "7", "--spin-dps", "900" };
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_OK, parse(6, before, &a));
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_OK, parse(7, after, &b));
    TEST_ASSERT_EQUAL_UINT64(7u, a.seed);
    TEST_ASSERT_EQUAL_DOUBLE(900.0, a.motion.spinDps);
    TEST_ASSERT_EQUAL_DOUBLE(1e-3, a.scale[0]);
    TEST_ASSERT_EQUAL_MEMORY(&a, &b, sizeof a);
}

void test_axis_scale_overrides_all_axes_scale(void)
{
    SimConfig c;
    const char *argv[] = { "x", "--scale-y", "0", "--scenario", "S12", "--scale", "0.004" };
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_OK, parse(7, argv, &c));
    TEST_ASSERT_EQUAL_DOUBLE(0.004, c.scale[0]);
    TEST_ASSERT_EQUAL_DOUBLE(0.0, c.scale[1]);
    TEST_ASSERT_EQUAL_DOUBLE(0.004, c.scale[2]);
    TEST_ASSERT_EQUAL_UINT32(0u, c.scaleFromPaper);
}

void test_bad_command_lines(void)
{
    SimConfig c;
    const char *notNumber[] = { "x", "--spin-dps", "12a" };
    const char *empty[] = { "x", "--spin-dps=" };
    const char *inf[] = { "x", "--rate-hz", "inf" };
    const char *range[] = { "x", "--alpha-deg", "95" };
    const char *unknown[] = { "x", "--spin", "100" };
    const char *missing[] = { "x", "--seed" };
    const char *negSeed[] = { "x", "--seed", "-3" };
    const char *twice[] = { "x", "--seed", "1", "--seed", "2" };
    const char *stray[] = { "x", "S9" };
    const char *word[] = { "x", "--correction", "Paper" };
    const char *nut[] = { "x", "--alpha-deg", "89", "--alpha-rate-dps", "1" };
    const char *help[] = { "x", "--spin-dps", "zz", "--help" };
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_ERROR, parse(3, notNumber, &c));
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_ERROR, parse(2, empty, &c));
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_ERROR, parse(3, inf, &c));
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_ERROR, parse(3, range, &c));
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_ERROR, parse(3, unknown, &c));
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_ERROR, parse(2, missing, &c));
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_ERROR, parse(3, negSeed, &c));
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_ERROR, parse(5, twice, &c));
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_ERROR, parse(2, stray, &c));
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_ERROR, parse(3, word, &c));
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_ERROR, parse(5, nut, &c));
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_HELP, parse(4, help, &c));
}

static int extraCounter(void *ctx, const char *flag, const char *value, char *err, size_t errLen)
{
    uint32_t *n = (uint32_t *)ctx;
    (void)err;
    (void)errLen;
    if ((strcmp(flag, "--json") == 0) && (value != NULL)) {
        *n += 1u;
        return 1;
    }
    return 0;
}

void test_extra_flags_go_to_the_caller(void)
{
    SimConfig c;
    char err[128];
    uint32_t n = 0u;
    const char *argv[] = { "x", "--json", "a.json", "--scenario", "S1" };
    const char *bad[] = { "x", "--csv", "a.csv" };
    SimConfigDefault(&c);
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_OK,
                          SimParseArgs(5, (char **)argv, &c, extraCounter, &n, err, sizeof err));
    TEST_ASSERT_EQUAL_UINT32(1u, n);
    TEST_ASSERT_EQUAL_INT(SIM_ARGS_ERROR,
                          SimParseArgs(3, (char **)bad, &c, extraCounter, &n, err, sizeof err));
}

void test_stream_is_deterministic(void)
{
    static SimStream a;
    static SimStream b;
    SimConfig c;
    uint32_t i;
    SimConfigDefault(&c);
    TEST_ASSERT_EQUAL_INT(0, SimScenarioApply("S11", &c));
    TEST_ASSERT_EQUAL_INT(SIM_OK, SimStreamInitialise(&a, &c));
    TEST_ASSERT_EQUAL_INT(SIM_OK, SimStreamInitialise(&b, &c));
    for (i = 0u; i < 1000u; ++i) {
        uint64_t ia = 0u;
        uint64_t ib = 0u;
        TruthState ta;
        TruthState tb;
        GyroSample ga;
        GyroSample gb;
        TEST_ASSERT_EQUAL_INT(SIM_OK, SimStreamNext(&a, &ia, &ta, &ga));
        TEST_ASSERT_EQUAL_INT(SIM_OK, SimStreamNext(&b, &ib, &tb, &gb));
        TEST_ASSERT_EQUAL_UINT64(i, ia);
        TEST_ASSERT_EQUAL_MEMORY(&ga, &gb, sizeof ga);
    }
}

typedef struct {
    uint32_t calls;
    uint32_t lastIndex;
    uint32_t misaligned;
} Counter;

static int countUpdates(void *ctx, const SimUpdateRecord *rec)
{
    Counter *c = (Counter *)ctx;
    if ((c->calls > 0u) && (rec->sampleIndex != c->lastIndex + 2u)) {
        c->misaligned += 1u;
    }
    if (fabs(rec->tS - (double)rec->sampleIndex / 1000.0) > 1e-12) {
        c->misaligned += 1u;
    }
    c->lastIndex = rec->sampleIndex;
    c->calls += 1u;
    return 0;
}

void test_ideal_run_has_tiny_errors_and_aligned_updates(void)
{
    SimConfig c = NoiselessPreset(NULL);
    SimResult r;
    Counter k = { 0u, 0u, 0u };
    c.precision = SIM_PRECISION_F64;
    c.durationS = 10.0;
    TEST_ASSERT_EQUAL_INT(SIM_OK, SimRun(&c, countUpdates, &k, &r));
    TEST_ASSERT_EQUAL_UINT64(10001u, r.samples);
    TEST_ASSERT_EQUAL_UINT64(5000u, r.updates);
    TEST_ASSERT_EQUAL_UINT32(5001u, k.calls); /* the initial attitude + every update */
    TEST_ASSERT_EQUAL_UINT32(0u, k.misaligned);
    TEST_ASSERT_EQUAL_DOUBLE(10.0, r.finalTimeS);
    TEST_ASSERT_TRUE(r.maxAbsErrDeg[0] < 1e-6);
    TEST_ASSERT_TRUE(r.maxAbsErrDeg[1] < 1e-6);
    TEST_ASSERT_TRUE(r.maxAbsErrDeg[2] < 1e-6);
    TEST_ASSERT_EQUAL_UINT64(10001u, r.statusCounts[CONEATT_OK]);
}

void test_s9_without_noise_matches_independent_integration(void)
{
    SimConfig c = NoiselessPreset("S9");
    SimResult r;
    c.precision = SIM_PRECISION_F64;
    TEST_ASSERT_EQUAL_INT(SIM_OK, SimRun(&c, NULL, NULL, &r));
    TEST_ASSERT_DOUBLE_WITHIN(2e-3, 85.7163, r.finalErrDeg[0]);
    TEST_ASSERT_DOUBLE_WITHIN(2e-4, -0.03221, r.finalErrDeg[1]);
    TEST_ASSERT_DOUBLE_WITHIN(2e-3, 86.1158, r.finalErrDeg[2]);
    /* max signed nutation error: the linear-theory extreme within 2 % */
    TEST_ASSERT_DOUBLE_WITHIN(0.02 * 0.0699, -0.0699, r.maxSignedErrDeg[1]);
    /* total angles: 86° of spin error is reported as such, not wrapped */
    TEST_ASSERT_DOUBLE_WITHIN(2e-3, 86.1158, r.finalWrappedErrDeg[2]);
}

void test_s12_total_spin_error_beyond_one_turn(void)
{
    SimConfig c = NoiselessPreset("S12");
    SimResult r;
    TEST_ASSERT_EQUAL_INT(SIM_OK, SimRun(&c, NULL, NULL, &r));
    /* k ωx T = 0.01 · 1439.3 · 60 = 863.6°, less the nutation coupling: > 360° as a total */
    TEST_ASSERT_TRUE(r.maxSignedErrDeg[2] > 850.0);
    TEST_ASSERT_TRUE(r.maxSignedErrDeg[2] < 865.0);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, r.finalErrDeg[2] - 720.0, r.finalWrappedErrDeg[2]);
}

void test_s17_correction_leaves_radial_share(void)
{
    SimConfig c = NoiselessPreset("S17");
    SimResult r;
    TEST_ASSERT_EQUAL_INT(SIM_OK, SimRun(&c, NULL, NULL, &r));
    TEST_ASSERT_DOUBLE_WITHIN(0.05, 10.8, r.finalErrDeg[2]);
    TEST_ASSERT_DOUBLE_WITHIN(0.05, 10.8, r.finalErrDeg[0]);
    /* the correction applied is k (w0 - Omega) T = 1e-3 · 1260 · 60 = 75.6° (subtracted) */
    TEST_ASSERT_DOUBLE_WITHIN(0.05, 75.6, fabs(r.rollCorrectionDeg));
}

void test_bias_shows_as_spin_drift_without_rejects(void)
{
    SimConfig c = NoiselessPreset(NULL);
    SimResult r;
    Counter k = { 0u, 0u, 0u };
    c.durationS = 1.0;
    c.precision = SIM_PRECISION_F64;
    /* a bias of 1000 °/s plus 1440 °/s spin stays inside the library's 2000 rad/s limit: no rejects */
    c.biasDps[0] = 1000.0;
    TEST_ASSERT_EQUAL_INT(SIM_OK, SimRun(&c, countUpdates, &k, &r));
    TEST_ASSERT_EQUAL_UINT64(0u, r.filledSamples);
    TEST_ASSERT_EQUAL_UINT32(0u, k.misaligned);
    /* the bias shows as a spin error of 1000 °/s · 1 s */
    TEST_ASSERT_DOUBLE_WITHIN(1.0, 1000.0, r.finalErrDeg[2]);
}
