/*
 * test_gyro_model.c — host_sim/gyro_model.c: each error effect on its own, expected values worked
 * out here from the model's definition.
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "gyro_model.h"
#include "rng.h"
#include "unity.h"

#define PI_D 3.14159265358979323846
#define DEG  (PI_D / 180.0)

void setUp(void) {}
void tearDown(void) {}

static GyroModelConfig quietConfig(void)
{
    GyroModelConfig c;
    memset(&c, 0, sizeof c);
    c.sampleRateHz = 1000.0;
    return c;
}

static ConeattVector3_f64 vec(double x, double y, double z)
{
    ConeattVector3_f64 v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}

void test_ideal_gyro_passes_rates_through(void)
{
    GyroModelConfig c = quietConfig();
    GyroModel g;
    GyroSample s;
    const ConeattVector3_f64 w = vec(25.1, -0.27, 0.13);
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelInitialise(&g, &c, 1u));
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&g, &w, &s));
    TEST_ASSERT_EQUAL_DOUBLE(25.1, s.rates64.x);
    TEST_ASSERT_EQUAL_DOUBLE(-0.27, s.rates64.y);
    TEST_ASSERT_EQUAL_DOUBLE(0.13, s.rates64.z);
    TEST_ASSERT_EQUAL_UINT32(0u, s.saturated);
}

void test_scale_factor_per_axis(void)
{
    GyroModelConfig c = quietConfig();
    GyroModel g;
    GyroSample s;
    const ConeattVector3_f64 w = vec(1.0, -2.0, 3.0);
    c.scale[0] = 1e-3;
    c.scale[1] = 2e-3;
    c.scale[2] = -5e-4;
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelInitialise(&g, &c, 1u));
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&g, &w, &s));
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 1.001, s.rates64.x);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, -2.004, s.rates64.y);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 2.9985, s.rates64.z);
}

void test_bias_in_dps(void)
{
    GyroModelConfig c = quietConfig();
    GyroModel g;
    GyroSample s;
    const ConeattVector3_f64 w = vec(0.0, 1.0, -1.0);
    c.biasDps[0] = 0.1;
    c.biasDps[1] = -0.2;
    c.biasDps[2] = 0.3;
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelInitialise(&g, &c, 1u));
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&g, &w, &s));
    TEST_ASSERT_DOUBLE_WITHIN(1e-16, 0.1 * DEG, s.rates64.x);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 1.0 - 0.2 * DEG, s.rates64.y);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, -1.0 + 0.3 * DEG, s.rates64.z);
}

/* The bias adds after the scale factor: (1 + k) w + b, not (1 + k)(w + b). */
void test_scale_and_bias_together(void)
{
    GyroModelConfig c = quietConfig();
    GyroModel g;
    GyroSample s;
    const ConeattVector3_f64 w = vec(10.0, 0.0, 0.0);
    c.scale[0] = 0.01;
    c.biasDps[0] = 100.0;
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelInitialise(&g, &c, 1u));
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&g, &w, &s));
    TEST_ASSERT_DOUBLE_WITHIN(1e-14, 10.1 + 100.0 * DEG, s.rates64.x);
}

void test_sigma_from_arw(void)
{
    /* N = 0.002 °/√s at 1 kHz: σ = 0.002·√1000 = 0.0632455532 °/s */
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 0.0632455532033676, GyroNoiseSigmaDps(0.002, 1000.0));
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 0.2, GyroNoiseSigmaDps(0.01, 400.0));
}

/* The noise is σ times the RNG's normals, drawn x, y, z per sample from the seeded generator. */
void test_noise_is_sigma_times_rng_normals_in_axis_order(void)
{
    GyroModelConfig c = quietConfig();
    GyroModel g;
    SimRng ref;
    GyroSample s;
    const ConeattVector3_f64 w = vec(0.0, 0.0, 0.0);
    const double sigma = 0.01 * sqrt(400.0) * DEG;
    uint32_t i;
    c.arwDpsRtHz = 0.01;
    c.sampleRateHz = 400.0;
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelInitialise(&g, &c, 31u));
    TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngSeed(&ref, 31u));
    for (i = 0u; i < 50u; ++i) {
        double n[3];
        uint32_t a;
        for (a = 0u; a < 3u; ++a) {
            TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngNormal(&ref, &n[a]));
        }
        TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&g, &w, &s));
        TEST_ASSERT_DOUBLE_WITHIN(1e-18, sigma * n[0], s.rates64.x);
        TEST_ASSERT_DOUBLE_WITHIN(1e-18, sigma * n[1], s.rates64.y);
        TEST_ASSERT_DOUBLE_WITHIN(1e-18, sigma * n[2], s.rates64.z);
    }
}

/* Sample σ over 2e5 samples: N·√fs within 2 % (5 standard errors = 1.1 %), and the integrated
 * angle grows as N·√t (angle random walk): over 1 s at 400 Hz, std N·√1 across 4000 walks. */
void test_noise_statistics_match_arw(void)
{
    GyroModelConfig c = quietConfig();
    GyroModel g;
    GyroSample s;
    const ConeattVector3_f64 w = vec(0.0, 0.0, 0.0);
    const double sigmaDps = 0.2;
    const uint32_t n = 200000u;
    uint32_t i;
    double s1 = 0.0;
    double s2 = 0.0;
    double angleVar = 0.0;
    uint32_t walk;
    c.arwDpsRtHz = 0.01;
    c.sampleRateHz = 400.0;
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelInitialise(&g, &c, 5u));
    for (i = 0u; i < n; ++i) {
        double v;
        TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&g, &w, &s));
        v = s.rates64.y / DEG;
        s1 += v;
        s2 += v * v;
    }
    TEST_ASSERT_DOUBLE_WITHIN(5.0 * sigmaDps / sqrt((double)n), 0.0, s1 / (double)n);
    TEST_ASSERT_DOUBLE_WITHIN(0.02 * sigmaDps, sigmaDps, sqrt(s2 / (double)n));
    for (walk = 0u; walk < 4000u; ++walk) {
        double angle = 0.0;
        for (i = 0u; i < 400u; ++i) {
            TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&g, &w, &s));
            angle += (s.rates64.x / DEG) / 400.0;
        }
        angleVar += angle * angle;
    }
    /* std of the angle after 1 s = N = 0.01 °; 4000 walks: 5 standard errors ≈ 5.6 % */
    TEST_ASSERT_DOUBLE_WITHIN(0.06 * 0.01, 0.01, sqrt(angleVar / 4000.0));
}

void test_saturation_clamps_and_flags(void)
{
    GyroModelConfig c = quietConfig();
    GyroModel g;
    GyroSample s;
    const ConeattVector3_f64 w = vec(200.0 * DEG, -300.0 * DEG, 50.0 * DEG);
    const ConeattVector3_f64 w2 = vec(0.0, 0.0, -101.0 * DEG);
    c.saturationDps[0] = 100.0;
    c.saturationDps[1] = 100.0;
    c.saturationDps[2] = 100.0;
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelInitialise(&g, &c, 1u));
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&g, &w, &s));
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 100.0 * DEG, s.rates64.x);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, -100.0 * DEG, s.rates64.y);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 50.0 * DEG, s.rates64.z);
    TEST_ASSERT_EQUAL_UINT32(0x3u, s.saturated);
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&g, &w2, &s));
    TEST_ASSERT_EQUAL_UINT32(0x4u, s.saturated);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, -100.0 * DEG, s.rates64.z);
    TEST_ASSERT_EQUAL_UINT64(2u, g.saturatedSamples);
    TEST_ASSERT_EQUAL_UINT64(3u, g.saturatedAxes);
}

/* Scale error applies before the range limit: (1 + k)·99 °/s with k = 2 % saturates at 100. */
void test_scale_then_saturation(void)
{
    GyroModelConfig c = quietConfig();
    GyroModel g;
    GyroSample s;
    const ConeattVector3_f64 w = vec(99.0 * DEG, 0.0, 0.0);
    c.scale[0] = 0.02;
    c.saturationDps[0] = 100.0;
    c.saturationDps[1] = 100.0;
    c.saturationDps[2] = 100.0;
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelInitialise(&g, &c, 1u));
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&g, &w, &s));
    TEST_ASSERT_EQUAL_UINT32(0x1u, s.saturated);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 100.0 * DEG, s.rates64.x);
}

void test_quantisation_rounds_to_nearest_lsb(void)
{
    GyroModelConfig c = quietConfig();
    GyroModel g;
    GyroSample s;
    const double q = 0.1 * DEG;
    const ConeattVector3_f64 w = vec(2.6 * q, -2.6 * q, 0.4 * q);
    const ConeattVector3_f64 w2 = vec(7.49 * q, -7.51 * q, 1234.2 * q);
    c.quantDps = 0.1;
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelInitialise(&g, &c, 1u));
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&g, &w, &s));
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 3.0 * q, s.rates64.x);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, -3.0 * q, s.rates64.y);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 0.0, s.rates64.z);
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&g, &w2, &s));
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 7.0 * q, s.rates64.x);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, -8.0 * q, s.rates64.y);
    TEST_ASSERT_DOUBLE_WITHIN(1e-13, 1234.0 * q, s.rates64.z);
}

/* With a limit that is not on the LSB grid the output stays on the grid and inside ±L. */
void test_quantisation_with_saturation_stays_in_range(void)
{
    GyroModelConfig c = quietConfig();
    GyroModel g;
    GyroSample s;
    const ConeattVector3_f64 w = vec(5.0 * DEG, -5.0 * DEG, 1.0 * DEG);
    c.quantDps = 0.1;
    c.saturationDps[0] = 1.05;
    c.saturationDps[1] = 1.05;
    c.saturationDps[2] = 1.05;
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelInitialise(&g, &c, 1u));
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&g, &w, &s));
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 1.0 * DEG, s.rates64.x);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, -1.0 * DEG, s.rates64.y);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 1.0 * DEG, s.rates64.z);
    TEST_ASSERT_EQUAL_UINT32(0x3u, s.saturated);
}

void test_float_copy_is_the_same_value_rounded(void)
{
    GyroModelConfig c = quietConfig();
    GyroModel g;
    GyroSample s;
    const ConeattVector3_f64 w = vec(25.13274122871834, -0.2739, 0.1);
    uint32_t i;
    c.arwDpsRtHz = 0.001;
    c.scale[0] = 1e-3;
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelInitialise(&g, &c, 3u));
    for (i = 0u; i < 100u; ++i) {
        TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&g, &w, &s));
        TEST_ASSERT_TRUE(s.rates32.x == (float)s.rates64.x);
        TEST_ASSERT_TRUE(s.rates32.y == (float)s.rates64.y);
        TEST_ASSERT_TRUE(s.rates32.z == (float)s.rates64.z);
        TEST_ASSERT_DOUBLE_WITHIN(2e-6, s.rates64.x, (double)s.rates32.x);
    }
}

void test_same_seed_same_stream(void)
{
    GyroModelConfig c = quietConfig();
    GyroModel a;
    GyroModel b;
    GyroSample sa;
    GyroSample sb;
    const ConeattVector3_f64 w = vec(1.0, 2.0, 3.0);
    uint32_t i;
    c.arwDpsRtHz = 0.005;
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelInitialise(&a, &c, 77u));
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelInitialise(&b, &c, 77u));
    for (i = 0u; i < 100u; ++i) {
        TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&a, &w, &sa));
        TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&b, &w, &sb));
        TEST_ASSERT_EQUAL_MEMORY(&sa, &sb, sizeof sa);
    }
}

void test_invalid_settings_and_inputs(void)
{
    GyroModelConfig c = quietConfig();
    GyroModel g;
    GyroSample s;
    ConeattVector3_f64 w = vec(0.0, 0.0, 0.0);
    TEST_ASSERT_EQUAL_INT(GYRO_ERR_NULL_POINTER, GyroModelInitialise(NULL, &c, 1u));
    c.scale[1] = (double)NAN;
    TEST_ASSERT_EQUAL_INT(GYRO_ERR_SETTINGS, GyroModelInitialise(&g, &c, 1u));
    c = quietConfig();
    c.scale[2] = -1.0;
    TEST_ASSERT_EQUAL_INT(GYRO_ERR_SETTINGS, GyroModelInitialise(&g, &c, 1u));
    c = quietConfig();
    c.arwDpsRtHz = -0.1;
    TEST_ASSERT_EQUAL_INT(GYRO_ERR_SETTINGS, GyroModelInitialise(&g, &c, 1u));
    c = quietConfig();
    c.sampleRateHz = 0.0;
    TEST_ASSERT_EQUAL_INT(GYRO_ERR_SETTINGS, GyroModelInitialise(&g, &c, 1u));
    c = quietConfig();
    c.quantDps = -1.0;
    TEST_ASSERT_EQUAL_INT(GYRO_ERR_SETTINGS, GyroModelInitialise(&g, &c, 1u));
    c = quietConfig();
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelInitialise(&g, &c, 1u));
    w.y = (double)INFINITY;
    TEST_ASSERT_EQUAL_INT(GYRO_ERR_INPUT, GyroModelMeasure(&g, &w, &s));
    TEST_ASSERT_EQUAL_INT(GYRO_ERR_NULL_POINTER, GyroModelMeasure(&g, NULL, &s));
}

/* ---- flight-envelope error terms: each against its formula, worked out here ---- */

void test_bias_per_axis(void)
{
    GyroModelConfig c = quietConfig();
    GyroModel g;
    GyroSample s;
    const ConeattVector3_f64 w = vec(100.0, -0.2, 0.3);
    c.biasDps[0] = 1.0;
    c.biasDps[1] = 0.5;
    c.biasDps[2] = -0.3;
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelInitialise(&g, &c, 1u));
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&g, &w, &s));
    TEST_ASSERT_DOUBLE_WITHIN(1e-13, 100.0 + 1.0 * DEG, s.rates64.x);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, -0.2 + 0.5 * DEG, s.rates64.y);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 0.3 - 0.3 * DEG, s.rates64.z);
}

/* Sense axes turned by exact rotations: x reads cos m wx + sin m wy, y sin m wx + cos m wy, z
 * sin m wx + cos m wz. At 5 deg a small-angle sum (wx + m wy) would be off by 1 - cos 5° = 3.8e-3
 * of wx; the tolerance is 1e-12 relative. */
void test_misalignment_is_an_exact_rotation(void)
{
    const double m[3] = { 5.0, -4.0, 3.0 };
    GyroModelConfig c = quietConfig();
    GyroModel g;
    GyroSample s;
    const ConeattVector3_f64 w = vec(1745.3, 0.27, -0.13);
    uint32_t i;
    for (i = 0u; i < 3u; ++i) {
        c.misalignDeg[i] = m[i];
    }
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelInitialise(&g, &c, 1u));
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&g, &w, &s));
    TEST_ASSERT_DOUBLE_WITHIN(1e-12 * 1745.3, cos(m[0] * DEG) * w.x + sin(m[0] * DEG) * w.y,
                              s.rates64.x);
    TEST_ASSERT_DOUBLE_WITHIN(1e-12 * 1745.3, sin(m[1] * DEG) * w.x + cos(m[1] * DEG) * w.y,
                              s.rates64.y);
    TEST_ASSERT_DOUBLE_WITHIN(1e-12 * 1745.3, sin(m[2] * DEG) * w.x + cos(m[2] * DEG) * w.z,
                              s.rates64.z);
    /* a rate along the tilted y sense axis is read at full gain: the axis is a unit vector */
    {
        const ConeattVector3_f64 along = vec(10.0 * sin(m[1] * DEG), 10.0 * cos(m[1] * DEG), 0.0);
        TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&g, &along, &s));
        TEST_ASSERT_DOUBLE_WITHIN(1e-13, 10.0, s.rates64.y);
    }
}

/* Rate random walk: r(0) = 0, Var r(t) = R² t. 1,200 realisations (400 seeds x 3 axes): the sample
 * variance has a relative standard error of sqrt(2/1200) = 4 %; the bound is 15 %. */
void test_rate_random_walk_variance_grows_as_r2_t(void)
{
    const double rDps = 0.02;
    const double fs = 100.0;
    const double r = rDps * DEG;
    double sum1 = 0.0;
    double sum4 = 0.0;
    uint32_t seed;
    uint32_t k;
    uint32_t i;
    uint32_t n = 0u;
    for (seed = 1u; seed <= 400u; ++seed) {
        GyroModelConfig c = quietConfig();
        GyroModel g;
        GyroSample s;
        const ConeattVector3_f64 w = vec(0.0, 0.0, 0.0);
        c.sampleRateHz = fs;
        c.rrwDpsRtS = rDps;
        TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelInitialise(&g, &c, seed));
        for (k = 0u; k <= 400u; ++k) {
            TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&g, &w, &s));
            if (k == 0u) {
                TEST_ASSERT_EQUAL_DOUBLE(0.0, s.rates64.x); /* r(0) = 0 */
            }
            if ((k == 100u) || (k == 400u)) {
                const double v[3] = { s.rates64.x, s.rates64.y, s.rates64.z };
                for (i = 0u; i < 3u; ++i) {
                    if (k == 100u) {
                        sum1 += v[i] * v[i];
                    } else {
                        sum4 += v[i] * v[i];
                    }
                }
            }
        }
        n += 3u;
    }
    /* the mean is 0 by construction: the variance is the mean square */
    TEST_ASSERT_DOUBLE_WITHIN(0.15, 1.0, (sum1 / (double)n) / (r * r * 1.0));
    TEST_ASSERT_DOUBLE_WITHIN(0.15, 1.0, (sum4 / (double)n) / (r * r * 4.0));
}

/* Adding the random walk changes neither the white-noise draws nor anything else: the two runs
 * differ by exactly the walk, and the white-noise generator ends in the same state. */
void test_rate_random_walk_keeps_the_white_noise(void)
{
    GyroModelConfig c = quietConfig();
    GyroModel a;
    GyroModel b;
    GyroSample sa;
    GyroSample sb;
    const ConeattVector3_f64 w = vec(1.0, -2.0, 0.5);
    uint32_t k;
    c.arwDpsRtHz = 0.01;
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelInitialise(&a, &c, 9u));
    c.rrwDpsRtS = 0.5;
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelInitialise(&b, &c, 9u));
    for (k = 0u; k < 1000u; ++k) {
        TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&a, &w, &sa));
        TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&b, &w, &sb));
        TEST_ASSERT_DOUBLE_WITHIN(1e-14, b.rrwRadps[0], sb.rates64.x - sa.rates64.x);
        TEST_ASSERT_DOUBLE_WITHIN(1e-14, b.rrwRadps[1], sb.rates64.y - sa.rates64.y);
        TEST_ASSERT_DOUBLE_WITHIN(1e-14, b.rrwRadps[2], sb.rates64.z - sa.rates64.z);
    }
    TEST_ASSERT_TRUE(fabs(b.rrwRadps[0]) > 0.0);
    TEST_ASSERT_EQUAL_MEMORY(&a.rng, &b.rng, sizeof a.rng);
}

/* Runs a unit sinusoid at f through the filter at the oversampled rate, samples every M-th output
 * and fits amplitude and phase over whole periods after a settling time. */
static void measureFilter(double fHz, double cutoffHz, double fs, double *gain, double *phase)
{
    GyroModelConfig c = quietConfig();
    GyroModel g;
    GyroSample s;
    uint32_t m;
    uint64_t k;
    uint64_t j;
    double sc = 0.0;
    double ss = 0.0;
    double n = 0.0;
    const double settle = 40.0 / cutoffHz;
    const double periods = ceil(2.0 * fHz); /* about 2 s worth of whole periods */
    const uint64_t first = (uint64_t)ceil(settle * fs);
    /* a whole number of periods: the nearest number of samples (fs/f need not be whole, the fit
     * over many periods makes the leftover negligible) */
    const uint64_t count = (uint64_t)floor(periods / fHz * fs);
    c.sampleRateHz = fs;
    c.bandwidthHz = cutoffHz;
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelInitialise(&g, &c, 1u));
    m = g.oversample;
    for (k = 0u; k <= first + count; ++k) {
        for (j = (k == 0u) ? (uint64_t)m : 1u; j <= (uint64_t)m; ++j) {
            const double t = ((double)k - 1.0 + (double)j / (double)m) / fs;
            const ConeattVector3_f64 u = vec(sin(2.0 * PI_D * fHz * t), 0.0, 0.0);
            TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelFilterPush(&g, &u));
        }
        {
            const ConeattVector3_f64 dummy = vec(0.0, 0.0, 0.0);
            TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&g, &dummy, &s));
        }
        if (k >= first) {
            const double t = (double)k / fs;
            sc += s.rates64.x * cos(2.0 * PI_D * fHz * t);
            ss += s.rates64.x * sin(2.0 * PI_D * fHz * t);
            n += 1.0;
        }
    }
    /* y = G sin(ωt + p) = G cos p sin ωt + G sin p cos ωt */
    *gain = 2.0 * sqrt(sc * sc + ss * ss) / n;
    *phase = atan2(sc, ss);
}

/* The filter's response against the analytic 2nd-order Butterworth, worked out here:
 * |H| = 1/sqrt(1 + u^4), arg H = -atan2(sqrt(2) u, 1 - u^2), u = f/F; within 1 % at three
 * frequencies each for two rate/cutoff pairs (F6's 500 Hz at 20 kHz, and 400 Hz at 1 kHz). */
void test_butterworth_gain_and_phase_against_the_analytic_response(void)
{
    static const double cases[2][5] = {
        /* F, fs, f1, f2, f3 */
        { 500.0, 20000.0, 100.0, 277.28, 1000.0 },
        { 400.0, 1000.0, 50.0, 200.0, 400.0 },
    };
    uint32_t i;
    uint32_t j;
    for (i = 0u; i < 2u; ++i) {
        for (j = 2u; j < 5u; ++j) {
            const double f = cases[i][j];
            const double u = f / cases[i][0];
            const double gainA = 1.0 / sqrt(1.0 + u * u * u * u);
            const double phaseA = -atan2(sqrt(2.0) * u, 1.0 - u * u);
            double gain = 0.0;
            double phase = 0.0;
            measureFilter(f, cases[i][0], cases[i][1], &gain, &phase);
            TEST_ASSERT_DOUBLE_WITHIN(0.01 * gainA, gainA, gain);
            TEST_ASSERT_DOUBLE_WITHIN(0.01 * fabs(phaseA), phaseA, phase);
        }
    }
}

void test_oversample_factor(void)
{
    TEST_ASSERT_EQUAL_UINT32(1u, GyroOversampleFactor(0.0, 20000.0));
    TEST_ASSERT_EQUAL_UINT32(8u, GyroOversampleFactor(500.0, 20000.0)); /* at least 8 */
    TEST_ASSERT_EQUAL_UINT32(26u, GyroOversampleFactor(400.0, 1000.0)); /* ceil(64 F / fs) */
}

void test_per_axis_saturation(void)
{
    GyroModelConfig c = quietConfig();
    GyroModel g;
    GyroSample s;
    const ConeattVector3_f64 w = vec(400.0 * DEG, 50.0 * DEG, -50.0 * DEG);
    c.saturationDps[0] = 350.0;
    c.saturationDps[1] = 40.0;
    c.saturationDps[2] = 60.0;
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelInitialise(&g, &c, 1u));
    TEST_ASSERT_EQUAL_INT(GYRO_OK, GyroModelMeasure(&g, &w, &s));
    TEST_ASSERT_DOUBLE_WITHIN(1e-13, 350.0 * DEG, s.rates64.x);
    TEST_ASSERT_DOUBLE_WITHIN(1e-13, 40.0 * DEG, s.rates64.y);
    TEST_ASSERT_DOUBLE_WITHIN(1e-13, -50.0 * DEG, s.rates64.z);
    TEST_ASSERT_EQUAL_UINT32(0x3u, s.saturated);
}

void test_envelope_settings_refused(void)
{
    GyroModelConfig c = quietConfig();
    GyroModel g;
    c.bandwidthHz = 500.0; /* fs/2 = 500: not below */
    TEST_ASSERT_EQUAL_INT(GYRO_ERR_SETTINGS, GyroModelInitialise(&g, &c, 1u));
    c = quietConfig();
    c.misalignDeg[2] = 46.0;
    TEST_ASSERT_EQUAL_INT(GYRO_ERR_SETTINGS, GyroModelInitialise(&g, &c, 1u));
    c = quietConfig();
    c.rrwDpsRtS = -1e-3;
    TEST_ASSERT_EQUAL_INT(GYRO_ERR_SETTINGS, GyroModelInitialise(&g, &c, 1u));
    c = quietConfig();
    c.saturationDps[1] = -1.0;
    TEST_ASSERT_EQUAL_INT(GYRO_ERR_SETTINGS, GyroModelInitialise(&g, &c, 1u));
    c = quietConfig();
    c.biasDps[0] = (double)INFINITY;
    TEST_ASSERT_EQUAL_INT(GYRO_ERR_SETTINGS, GyroModelInitialise(&g, &c, 1u));
}
