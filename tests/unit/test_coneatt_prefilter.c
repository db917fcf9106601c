/*
 * test_coneatt_prefilter.c — the measurement pre-processing (coneatt_prefilter.h), both twins.
 *
 * Every expected value comes from a formula, never from the code under test:
 * - the coning phasor X(t) = A·e^{iφ(t)}, φ' = ν = Ω cos α − ωx(t) (eq. 14 in the body frame), plus a
 *   radial bias and the misalignment coupling sin(tilt)·ωx: the output must be X within a bound;
 * - a 2nd-order Butterworth, H(s) = ωc²/(s² + √2ωc·s + ωc²): its steady-state response to a phasor
 *   is H(iν)·X, to a ramp the ramp delayed by √2/ωc; and, independently, the filter's ODE
 *   integrated by RK4 on a 16× oversampled grid;
 * - the rest-bias mean and standard error of Gaussian samples with a known mean and σ.
 * Bad settings and bad input must leave the state byte for byte unchanged.
 */
#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "coneatt.h"
#include "coneatt_prefilter.h"
#include "unity.h"

#define PT_PI  3.14159265358979323846
#define PT_DEG (PT_PI / 180.0)

void setUp(void) {}
void tearDown(void) {}

/* ---- a deterministic Gaussian source (splitmix64 + Box–Muller) ------------------------------- */
typedef struct {
    uint64_t s;
} Rng;
static double Uniform(Rng *r)
{
    uint64_t z = (r->s += UINT64_C(0x9E3779B97F4A7C15));
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    z ^= z >> 31;
    return ((double)(z >> 11) + 0.5) / 9007199254740992.0;
}
static double Gauss(Rng *r)
{
    const double u1 = Uniform(r);
    const double u2 = Uniform(r);
    return sqrt(-2.0 * log(u1)) * cos(2.0 * PT_PI * u2);
}

/* ---- one prefilter of either twin, driven in double ------------------------------------------ */
typedef struct {
    double fs;
    double restBias[3];
    double cutoffHz[3]; /* 0: no filter on that axis */
    bool removeOffsets;
    uint32_t fitDecimation; /* 0: the default */
} Config;

typedef struct {
    bool f64;
    ConeattPrefilterState_f32 s32;
    ConeattPrefilterState_f64 s64;
} Pf;

static Config DefaultConfig(double fs)
{
    Config c;
    memset(&c, 0, sizeof c);
    c.fs = fs;
    c.removeOffsets = true;
    return c;
}

static void PfInit(Pf *p, bool f64, const Config *c)
{
    ConeattPrefilterSettings_f32 s32 = coneattPrefilterSettingsDefault_f32;
    ConeattPrefilterSettings_f64 s64 = coneattPrefilterSettingsDefault_f64;
    int i;
    memset(p, 0, sizeof *p);
    p->f64 = f64;
    s32.sampleRateHz = (float)c->fs;
    s64.sampleRateHz = c->fs;
    s32.removeRadialOffsets = s64.removeRadialOffsets = c->removeOffsets;
    if (c->fitDecimation != 0u) {
        s32.fitDecimation = s64.fitDecimation = c->fitDecimation;
    }
    for (i = 0; i < 3; i++) {
        s32.restBiasRadps[i] = (float)c->restBias[i];
        s64.restBiasRadps[i] = c->restBias[i];
        if (c->cutoffHz[i] > 0.0) {
            s32.filter[i].type = s64.filter[i].type = CONEATT_GYRO_FILTER_BUTTERWORTH2;
            s32.filter[i].cutoffHz = (float)c->cutoffHz[i];
            s64.filter[i].cutoffHz = c->cutoffHz[i];
        }
    }
    if (f64) {
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattPrefilterInitialise_f64(&p->s64, &s64));
    } else {
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattPrefilterInitialise_f32(&p->s32, &s32));
    }
}

static void PfStep(Pf *p, const double in[3], double out[3])
{
    if (p->f64) {
        const ConeattVector3_f64 v = { in[0], in[1], in[2] };
        ConeattVector3_f64 o;
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattPrefilterUpdate_f64(&p->s64, &v, &o));
        out[0] = o.x;
        out[1] = o.y;
        out[2] = o.z;
    } else {
        const ConeattVector3_f32 v = { (float)in[0], (float)in[1], (float)in[2] };
        ConeattVector3_f32 o;
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattPrefilterUpdate_f32(&p->s32, &v, &o));
        out[0] = o.x;
        out[1] = o.y;
        out[2] = o.z;
    }
}

typedef struct {
    double offset[2];
    double nu;
    double coningRate;
    double amplitude;
    bool ready;
    bool settled;
    bool removing;
} Est;

static Est PfEstimates(const Pf *p)
{
    Est e;
    if (p->f64) {
        ConeattPrefilterEstimates_f64 x;
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattPrefilterGetEstimates_f64(&p->s64, &x));
        e.offset[0] = x.offsetRadps[0];
        e.offset[1] = x.offsetRadps[1];
        e.nu = x.radialFrequencyRadps;
        e.coningRate = x.coningRateRadps;
        e.amplitude = x.coningAmplitudeRadps;
        e.ready = x.ready;
        e.settled = x.settled;
        e.removing = x.removing;
    } else {
        ConeattPrefilterEstimates_f32 x;
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattPrefilterGetEstimates_f32(&p->s32, &x));
        e.offset[0] = x.offsetRadps[0];
        e.offset[1] = x.offsetRadps[1];
        e.nu = x.radialFrequencyRadps;
        e.coningRate = x.coningRateRadps;
        e.amplitude = x.coningAmplitudeRadps;
        e.ready = x.ready;
        e.settled = x.settled;
        e.removing = x.removing;
    }
    return e;
}

/* ---- the synthetic cone: X(t) = A e^{iφ}, φ' = Ω cos α − ωx(t), ωx(t) = ωx0 + s·t ------------- */
typedef struct {
    double spinDps, spinAccelDps2, coningDps, alphaDeg;
    double biasDps[2]; /* y, z radial biases */
    double tiltDeg[2]; /* y, z sense axes tilted toward x: + sin(tilt)·ωx */
    double arwDpsRtHz; /* white noise on every axis */
    double fs, durationS, settleS;
} Cone;

typedef struct {
    double inRms, outRms, outMax; /* radial error |r − X| (°/s), after settleS */
    double lastWx, lastT;
    Est est;
} Result;

/* Runs the cone through the prefilter with the radial axes either raw (cutoff 0) or through the
 * analytic steady-state response of per-axis Butterworths (y = Re(Hy·X), z = Im(Hz·X)) and ωx
 * through its steady-state ramp response (delayed by √2/ωc). The error is against X itself (noise
 * excluded: the noise drawn is added to the reference too). */
static Result RunCone(bool f64, const Cone *k, const Config *c)
{
    Pf pf;
    Rng rng = { UINT64_C(20261217) };
    const double dt = 1.0 / k->fs;
    const long n = (long)(k->durationS * k->fs + 0.5);
    const double amp = k->coningDps * PT_DEG * sin(k->alphaDeg * PT_DEG);
    const double coning = k->coningDps * PT_DEG * cos(k->alphaDeg * PT_DEG);
    const double sigma = k->arwDpsRtHz * PT_DEG * sqrt(k->fs);
    double phi = 0.3;
    double e2in = 0.0;
    double e2out = 0.0;
    double emax = 0.0;
    long cnt = 0;
    long i;
    Result r;
    PfInit(&pf, f64, c);
    for (i = 0; i < n; i++) {
        const double t = (double)i * dt;
        const double wx = (k->spinDps + k->spinAccelDps2 * t) * PT_DEG;
        const double nu = coning - wx;
        const double xr = amp * cos(phi);
        const double xi = amp * sin(phi);
        double yr = xr;
        double zi = xi;
        double wxm = wx;
        double in[3];
        double out[3];
        double noise[3];
        int a;
        for (a = 0; a < 2; a++) {
            const double fc = c->cutoffHz[a + 1];
            if (fc > 0.0) {
                const double u = nu / (2.0 * PT_PI * fc);
                const double dr = 1.0 - u * u;
                const double di = sqrt(2.0) * u;
                const double m = dr * dr + di * di;
                const double hr = dr / m;
                const double hi = -di / m;
                if (a == 0) {
                    yr = hr * xr - hi * xi; /* Re(H·X) */
                } else {
                    zi = hr * xi + hi * xr; /* Im(H·X) */
                }
            }
        }
        if (c->cutoffHz[0] > 0.0) {
            wxm = wx - k->spinAccelDps2 * PT_DEG * sqrt(2.0) / (2.0 * PT_PI * c->cutoffHz[0]);
        }
        noise[0] = sigma * Gauss(&rng);
        noise[1] = sigma * Gauss(&rng);
        noise[2] = sigma * Gauss(&rng);
        in[0] = wxm + noise[0] + c->restBias[0];
        in[1] = yr + k->biasDps[0] * PT_DEG + sin(k->tiltDeg[0] * PT_DEG) * wx + noise[1] +
                c->restBias[1];
        in[2] = zi + k->biasDps[1] * PT_DEG + sin(k->tiltDeg[1] * PT_DEG) * wx + noise[2] +
                c->restBias[2];
        PfStep(&pf, in, out);
        if (t >= k->settleS) {
            const double eiy = in[1] - c->restBias[1] - xr - noise[1];
            const double eiz = in[2] - c->restBias[2] - xi - noise[2];
            const double eoy = out[1] - xr - noise[1];
            const double eoz = out[2] - xi - noise[2];
            const double eo = sqrt(eoy * eoy + eoz * eoz);
            e2in += eiy * eiy + eiz * eiz;
            e2out += eo * eo;
            if (eo > emax) {
                emax = eo;
            }
            cnt++;
        }
        r.lastWx = out[0];
        r.lastT = t;
        /* exact phase increment of a linearly changing ν */
        phi += nu * dt - 0.5 * k->spinAccelDps2 * PT_DEG * dt * dt;
    }
    r.inRms = sqrt(e2in / (double)cnt) / PT_DEG;
    r.outRms = sqrt(e2out / (double)cnt) / PT_DEG;
    r.outMax = emax / PT_DEG;
    r.est = PfEstimates(&pf);
    {
        /* the figures, for the record: `build/host/tests/test_coneatt_prefilter` prints them */
        char msg[160];
        (void)snprintf(msg, sizeof msg,
                       "%s: radial error rms %.4g -> %.3g deg/s (max %.3g) from %.2f s",
                       f64 ? "f64" : "f32", r.inRms, r.outRms, r.outMax, k->settleS);
        TEST_MESSAGE(msg);
    }
    return r;
}

static Cone F1Cone(void)
{
    Cone k;
    memset(&k, 0, sizeof k);
    k.spinDps = 100000.0;
    k.coningDps = 180.0;
    k.alphaDeg = 5.0;
    k.fs = 20000.0;
    k.durationS = 1.5;
    k.settleS = 0.6; /* the radial-frequency estimate converges in ~0.5 s (1e-6 °/s at 0.55 s) */
    return k;
}

/* ---- spin-synchronous offset removal -------------------------------------------------------- */

/* Bias 0.5/−0.3 °/s and tilts 0.1/−0.15° at 100,000 °/s: 315 °/s of offset on a 15.7 °/s coning
 * signal. Residual bound from 0.6 s on: 1e-7 °/s in f64 (the tail of the convergence), 5e-5 °/s
 * in f32 (float32 resolves the 5.5 rad/s input to 4.8e-7 rad/s = 2.7e-5 °/s). The estimated
 * offsets are b + sin(tilt)·ωx, the estimated ν is Ω cos α − ωx. */
static void CheckBiasAndMisalignment(bool f64, uint32_t fitDecimation)
{
    Cone k = F1Cone();
    Config c = DefaultConfig(k.fs);
    Result r;
    double wx;
    k.biasDps[0] = 0.5;
    k.biasDps[1] = -0.3;
    k.tiltDeg[0] = 0.1;
    k.tiltDeg[1] = -0.15;
    c.fitDecimation = fitDecimation;
    r = RunCone(f64, &k, &c);
    wx = k.spinDps * PT_DEG;
    TEST_ASSERT_TRUE(r.inRms > 300.0);
    TEST_ASSERT_TRUE_MESSAGE(r.outRms < (f64 ? 1e-7 : 5e-5), "radial residual rms");
    TEST_ASSERT_TRUE(r.est.ready);
    TEST_ASSERT_DOUBLE_WITHIN(f64 ? 1e-9 : 2e-6, 0.5 * PT_DEG + sin(0.1 * PT_DEG) * wx,
                              r.est.offset[0]);
    TEST_ASSERT_DOUBLE_WITHIN(f64 ? 1e-9 : 2e-6, -0.3 * PT_DEG + sin(-0.15 * PT_DEG) * wx,
                              r.est.offset[1]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-4 * wx, 180.0 * PT_DEG * cos(5.0 * PT_DEG) - wx, r.est.nu);
    TEST_ASSERT_DOUBLE_WITHIN(1e-3 * r.est.amplitude, 180.0 * PT_DEG * sin(5.0 * PT_DEG),
                              r.est.amplitude);
}
/* Each error alone (f32): a bias of 0.5/−0.3 °/s, and the tilts alone (314 °/s). */
void test_Offsets_BiasOnly_And_MisalignmentOnly_f32(void)
{
    Cone k = F1Cone();
    const Config c = DefaultConfig(k.fs);
    Result r;
    k.biasDps[0] = 0.5;
    k.biasDps[1] = -0.3;
    r = RunCone(false, &k, &c);
    TEST_ASSERT_TRUE(r.inRms > 0.5);
    TEST_ASSERT_TRUE_MESSAGE(r.outRms < 5e-5, "bias only");
    k.biasDps[0] = 0.0;
    k.biasDps[1] = 0.0;
    k.tiltDeg[0] = 0.1;
    k.tiltDeg[1] = -0.15;
    r = RunCone(false, &k, &c);
    TEST_ASSERT_TRUE(r.inRms > 300.0);
    TEST_ASSERT_TRUE_MESSAGE(r.outRms < 5e-5, "misalignment only");
}

void test_Offsets_BiasAndMisalignment_f64(void)
{
    CheckBiasAndMisalignment(true, 0u);
}
void test_Offsets_BiasAndMisalignment_f32(void)
{
    CheckBiasAndMisalignment(false, 0u);
}
/* the same with the fit on every sample (K = 1) and on every 3rd (K prime to the default) */
void test_Offsets_BiasAndMisalignment_EverySample_f64(void)
{
    CheckBiasAndMisalignment(true, 1u);
}
void test_Offsets_BiasAndMisalignment_EveryThird_f32(void)
{
    CheckBiasAndMisalignment(false, 3u);
}

/* The slow end of the envelope: 1,440 °/s at 1 kHz, where ν = Ω cos α − ωx is 14 % away from −ωx
 * (the radial-frequency estimate must find Ω cos α). From 10 s on: rms below 3e-4 °/s (f32 at 1.4e-4;
 * the fit converges in ~6 s to 1e-3 °/s here: its window is 2 turns of 0.28 s). */
static void CheckLowSpin(bool f64)
{
    Cone k = F1Cone();
    const Config c = DefaultConfig(1000.0);
    Result r;
    k.spinDps = 1440.0;
    k.fs = 1000.0;
    k.durationS = 20.0;
    k.settleS = 10.0;
    k.biasDps[0] = 0.5;
    k.biasDps[1] = -0.3;
    k.tiltDeg[0] = 0.1;
    k.tiltDeg[1] = -0.15;
    r = RunCone(f64, &k, &c);
    TEST_ASSERT_TRUE(r.inRms > 4.0);
    TEST_ASSERT_TRUE_MESSAGE(r.outRms < 3e-4, "radial residual rms");
    TEST_ASSERT_DOUBLE_WITHIN(0.05 * PT_DEG, 180.0 * PT_DEG * cos(5.0 * PT_DEG), r.est.coningRate);
}
/* A clean cone at the slow end, every sample from t = 0: until the fit has settled (ν̂ = −ωx is
 * 14 % off) a small fitted offset is leak, not offset, and the output stays the raw signal; after
 * settling the offsets are removed. The output never strays far from X: max 0.3 °/s (2 % of the
 * 15.7 °/s coning), rms 0.02 °/s over 20 s (removing the leaky estimate from the start gave
 * max 4.6, rms 0.48). */
static void CheckCleanFromStart(bool f64)
{
    Cone k = F1Cone();
    const Config c = DefaultConfig(1000.0);
    Result r;
    k.spinDps = 1440.0;
    k.fs = 1000.0;
    k.durationS = 20.0;
    k.settleS = 0.0;
    r = RunCone(f64, &k, &c);
    TEST_ASSERT_TRUE_MESSAGE(r.outMax < 0.3, "max distortion of a clean signal");
    TEST_ASSERT_TRUE_MESSAGE(r.outRms < 0.02, "rms distortion of a clean signal");
    TEST_ASSERT_TRUE(r.est.settled && r.est.removing);
}
void test_Offsets_CleanSignalFromStart_LowSpin_f64(void)
{
    CheckCleanFromStart(true);
}
void test_Offsets_CleanSignalFromStart_LowSpin_f32(void)
{
    CheckCleanFromStart(false);
}

void test_Offsets_LowSpin_f64(void)
{
    CheckLowSpin(true);
}
void test_Offsets_LowSpin_f32(void)
{
    CheckLowSpin(false);
}

/* Spin decay −1,000 °/s² with the misalignment coupling: the offset ramps by sin(0.18°)·1000 =
 * 3.1 °/s per s. A plain exponential fit would lag by its window (290 samples at 20 kHz: 0.045 °/s);
 * the double smoothing removes a ramp's lag: rms below 5e-4 °/s over 3 s. */
static void CheckSpinDecay(bool f64)
{
    Cone k = F1Cone();
    const Config c = DefaultConfig(k.fs);
    Result r;
    k.spinAccelDps2 = -1000.0;
    k.durationS = 3.0;
    k.biasDps[0] = 0.5;
    k.biasDps[1] = -0.3;
    k.tiltDeg[0] = 0.1;
    k.tiltDeg[1] = -0.15;
    r = RunCone(f64, &k, &c);
    TEST_ASSERT_TRUE(r.inRms > 300.0);
    TEST_ASSERT_TRUE_MESSAGE(r.outRms < 5e-4, "radial residual rms under spin decay");
    TEST_ASSERT_DOUBLE_WITHIN(
        1e-5, 0.5 * PT_DEG + sin(0.1 * PT_DEG) * (k.spinDps - 1000.0 * r.lastT) * PT_DEG,
        r.est.offset[0]);
}
void test_Offsets_SpinDecay_f64(void)
{
    CheckSpinDecay(true);
}
void test_Offsets_SpinDecay_f32(void)
{
    CheckSpinDecay(false);
}

/* With white noise (7e-4 °/√s, σ = 0.1 °/s per sample at 20 kHz) the offset estimate averages its
 * window: 2 turns = 18 fit samples (K = 8), an effective 36 for the exponential weights, so each
 * axis is off by σ/√36 = 0.017 °/s, |error| by √2 of that, and the ramp-lag term 2o − ō raises it
 * ~1.6×: 0.037 °/s rms, bound 0.05 °/s — low-frequency noise, far below σ and away from ν, where
 * the coning signal is. */
static void CheckNoise(bool f64)
{
    Cone k = F1Cone();
    const Config c = DefaultConfig(k.fs);
    Result r;
    k.arwDpsRtHz = 7e-4;
    k.biasDps[0] = 0.5;
    k.tiltDeg[0] = 0.1;
    r = RunCone(f64, &k, &c);
    TEST_ASSERT_TRUE_MESSAGE(r.outRms < 0.05, "offset error under noise");
    TEST_ASSERT_DOUBLE_WITHIN(5e-4 * k.spinDps * PT_DEG,
                              180.0 * PT_DEG * cos(5.0 * PT_DEG) - k.spinDps * PT_DEG, r.est.nu);
}
void test_Offsets_Noise_f64(void)
{
    CheckNoise(true);
}
void test_Offsets_Noise_f32(void)
{
    CheckNoise(false);
}

/* Rest biases are subtracted first; with no offset removal and no filter the radial output is the
 * input less the rest bias, exactly (f64). */
void test_RestBiasSubtracted_NoOtherProcessing(void)
{
    Config c = DefaultConfig(1000.0);
    Pf pf;
    int i;
    c.removeOffsets = false;
    c.restBias[0] = 0.01;
    c.restBias[1] = -0.02;
    c.restBias[2] = 0.03;
    PfInit(&pf, true, &c);
    for (i = 0; i < 100; i++) {
        const double in[3] = { 1.0 + 0.01 * i, 0.5 * sin(0.1 * i), 0.5 * cos(0.1 * i) };
        double out[3];
        PfStep(&pf, in, out);
        TEST_ASSERT_EQUAL_DOUBLE(in[0] - 0.01, out[0]);
        TEST_ASSERT_EQUAL_DOUBLE(in[1] + 0.02, out[1]);
        TEST_ASSERT_EQUAL_DOUBLE(in[2] - 0.03, out[2]);
    }
}

/* ---- known-filter compensation -------------------------------------------------------------- */

/* 500 Hz Butterworth on every axis at 100,000 °/s: the radial signal at 277 Hz loses 4.4 % and
 * lags 48.5°; ωx under spin decay lags by √2/ωc = 0.45 ms (0.45 °/s). Compensated: radial rms below
 * 5e-5 °/s (the measured phase rate of the filtered chirp is off by d(arg H)/dt = 0.5 °/s, which
 * moves 1/H(iν̂) by ~2e-7), ωx within 1e-8 rad/s (f32: 2e-3, its resolution at 1745 rad/s) of the
 * truth. */
static void CheckButterworthEqual(bool f64)
{
    Cone k = F1Cone();
    Config c = DefaultConfig(k.fs);
    Result r;
    k.spinAccelDps2 = -1000.0;
    c.cutoffHz[0] = c.cutoffHz[1] = c.cutoffHz[2] = 500.0;
    r = RunCone(f64, &k, &c);
    TEST_ASSERT_TRUE(r.inRms > 10.0);
    TEST_ASSERT_TRUE_MESSAGE(r.outRms < 5e-5, "compensated radial rms");
    TEST_ASSERT_DOUBLE_WITHIN(f64 ? 1e-8 : 2e-3, (k.spinDps - 1000.0 * r.lastT) * PT_DEG, r.lastWx);
}
void test_Filter_ButterworthEqual_f64(void)
{
    CheckButterworthEqual(true);
}
void test_Filter_ButterworthEqual_f32(void)
{
    CheckButterworthEqual(false);
}

/* Different y and z filters (450 and 560 Hz), simulated independently: the filter's ODE
 * x'' = ωc²(u − x) − √2ωc·x' integrated by RK4 at 16× the sample rate from its steady state, on
 * the exact input; the widely-linear inverse must give X back within 6e-5 °/s rms from 0.6 s on
 * (bias removed too; f64 reaches 5e-8). */
typedef struct {
    double x, v;
} Ode;
static void OdeDeriv(double wc, double u, const Ode *s, Ode *d)
{
    d->x = s->v;
    d->v = wc * wc * (u - s->x) - sqrt(2.0) * wc * s->v;
}
static double InputAt(int axis, double t, double amp, double nu, double phi0, double offset)
{
    const double ph = phi0 + nu * t;
    return (axis == 0 ? amp * cos(ph) : amp * sin(ph)) + offset;
}
static void OdeStep(double wc, int axis, double t, double h, double amp, double nu, double phi0,
                    double offset, Ode *s)
{
    Ode k1, k2, k3, k4, tmp;
    OdeDeriv(wc, InputAt(axis, t, amp, nu, phi0, offset), s, &k1);
    tmp.x = s->x + 0.5 * h * k1.x;
    tmp.v = s->v + 0.5 * h * k1.v;
    OdeDeriv(wc, InputAt(axis, t + 0.5 * h, amp, nu, phi0, offset), &tmp, &k2);
    tmp.x = s->x + 0.5 * h * k2.x;
    tmp.v = s->v + 0.5 * h * k2.v;
    OdeDeriv(wc, InputAt(axis, t + 0.5 * h, amp, nu, phi0, offset), &tmp, &k3);
    tmp.x = s->x + h * k3.x;
    tmp.v = s->v + h * k3.v;
    OdeDeriv(wc, InputAt(axis, t + h, amp, nu, phi0, offset), &tmp, &k4);
    s->x += h / 6.0 * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x);
    s->v += h / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
}
static void CheckButterworthDifferent(bool f64)
{
    const double fs = 20000.0;
    const double fc[2] = { 450.0, 560.0 };
    const double wx = 100000.0 * PT_DEG;
    const double amp = 180.0 * PT_DEG * sin(5.0 * PT_DEG);
    const double nu = 180.0 * PT_DEG * cos(5.0 * PT_DEG) - wx;
    const double phi0 = 0.7;
    const double offset[2] = { 0.5 * PT_DEG, -0.3 * PT_DEG };
    const int over = 16;
    const long n = 30000;
    Config c = DefaultConfig(fs);
    Pf pf;
    Ode ode[2];
    double e2 = 0.0;
    double e2raw = 0.0;
    long cnt = 0;
    long i;
    int a;
    c.cutoffHz[1] = fc[0];
    c.cutoffHz[2] = fc[1];
    PfInit(&pf, f64, &c);
    for (a = 0; a < 2; a++) {
        /* steady state at t = 0: H(iν)·X(0) (+ the offset, H(0) = 1) and its derivative */
        const double wc = 2.0 * PT_PI * fc[a];
        const double u = nu / wc;
        const double dr = 1.0 - u * u;
        const double di = sqrt(2.0) * u;
        const double m = dr * dr + di * di;
        const double hr = dr / m;
        const double hi = -di / m;
        const double xr = amp * cos(phi0);
        const double xi = amp * sin(phi0);
        const double yr = hr * xr - hi * xi; /* H·X */
        const double yi = hr * xi + hi * xr;
        /* d/dt (H·X) = iν·H·X */
        ode[a].x = (a == 0 ? yr : yi) + offset[a];
        ode[a].v = (a == 0 ? -nu * yi : nu * yr);
    }
    for (i = 0; i < n; i++) {
        const double t = (double)i / fs;
        const double in[3] = { wx, ode[0].x, ode[1].x };
        double out[3];
        PfStep(&pf, in, out);
        if (t >= 0.6) {
            const double xr = amp * cos(phi0 + nu * t);
            const double xi = amp * sin(phi0 + nu * t);
            e2 += (out[1] - xr) * (out[1] - xr) + (out[2] - xi) * (out[2] - xi);
            e2raw += (in[1] - offset[0] - xr) * (in[1] - offset[0] - xr) +
                     (in[2] - offset[1] - xi) * (in[2] - offset[1] - xi);
            cnt++;
        }
        for (a = 0; a < over; a++) {
            const double h = 1.0 / (fs * over);
            const double ts = t + a * h;
            OdeStep(2.0 * PT_PI * fc[0], 0, ts, h, amp, nu, phi0, offset[0], &ode[0]);
            OdeStep(2.0 * PT_PI * fc[1], 1, ts, h, amp, nu, phi0, offset[1], &ode[1]);
        }
    }
    {
        char msg[160];
        (void)snprintf(msg, sizeof msg, "%s: radial error rms %.4g -> %.3g deg/s from 0.60 s",
                       f64 ? "f64" : "f32", sqrt(e2raw / (double)cnt) / PT_DEG,
                       sqrt(e2 / (double)cnt) / PT_DEG);
        TEST_MESSAGE(msg);
    }
    TEST_ASSERT_TRUE(sqrt(e2raw / (double)cnt) / PT_DEG > 5.0); /* the filters do matter */
    TEST_ASSERT_TRUE_MESSAGE(sqrt(e2 / (double)cnt) / PT_DEG < 6e-5, "compensated radial rms");
    {
        /* the getter reports the offsets on the sensor axes, before the compensation */
        const Est e = PfEstimates(&pf);
        TEST_ASSERT_DOUBLE_WITHIN(1e-6, offset[0], e.offset[0]);
        TEST_ASSERT_DOUBLE_WITHIN(1e-6, offset[1], e.offset[1]);
    }
}
void test_Filter_ButterworthDifferentAxes_OdeSimulated_f64(void)
{
    CheckButterworthDifferent(true);
}
void test_Filter_ButterworthDifferentAxes_OdeSimulated_f32(void)
{
    CheckButterworthDifferent(false);
}

/* ---- rest-bias estimate --------------------------------------------------------------------- */

/* n Gaussian samples with mean μ and σ per axis: the mean within 4σ/√n, the standard error within
 * 2 % of σ/√n, the sample σ within 2 %. f32 with 1e6 samples: the compensated sums keep the mean
 * to 4σ/√n + 1e-7 rad/s (a plain float32 running sum would be off by ~1e-4). */
static void CheckRestBias(bool f64, uint32_t n)
{
    const double mu[3] = { 0.0123, -0.0211, 0.0049 }; /* rad/s */
    const double sigma[3] = { 0.003, 0.002, 0.004 };
    Rng rng = { UINT64_C(77) };
    double mean[3];
    double se[3];
    double sd[3];
    uint32_t i;
    int a;
    if (f64) {
        ConeattRestBiasState_f64 st;
        ConeattRestBiasResult_f64 res;
        TEST_ASSERT_EQUAL_INT(
            CONEATT_OK, ConeattRestBiasInitialise_f64(&st, &coneattRestBiasSettingsDefault_f64));
        for (i = 0; i < n; i++) {
            const ConeattVector3_f64 v = { mu[0] + sigma[0] * Gauss(&rng),
                                           mu[1] + sigma[1] * Gauss(&rng),
                                           mu[2] + sigma[2] * Gauss(&rng) };
            TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattRestBiasAdd_f64(&st, &v));
        }
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattRestBiasFinish_f64(&st, &res));
        TEST_ASSERT_EQUAL_UINT32(n, res.samples);
        for (a = 0; a < 3; a++) {
            mean[a] = res.meanRadps[a];
            se[a] = res.standardErrorRadps[a];
            sd[a] = res.sampleStdRadps[a];
        }
    } else {
        ConeattRestBiasState_f32 st;
        ConeattRestBiasResult_f32 res;
        TEST_ASSERT_EQUAL_INT(
            CONEATT_OK, ConeattRestBiasInitialise_f32(&st, &coneattRestBiasSettingsDefault_f32));
        for (i = 0; i < n; i++) {
            const ConeattVector3_f32 v = { (float)(mu[0] + sigma[0] * Gauss(&rng)),
                                           (float)(mu[1] + sigma[1] * Gauss(&rng)),
                                           (float)(mu[2] + sigma[2] * Gauss(&rng)) };
            TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattRestBiasAdd_f32(&st, &v));
        }
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattRestBiasFinish_f32(&st, &res));
        TEST_ASSERT_EQUAL_UINT32(n, res.samples);
        for (a = 0; a < 3; a++) {
            mean[a] = res.meanRadps[a];
            se[a] = res.standardErrorRadps[a];
            sd[a] = res.sampleStdRadps[a];
        }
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
    PfInit(&pf, f64, &c);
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
    PfInit(&pf, false, &c);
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
    PfInit(&pf, false, &c);
    e = PfEstimates(&pf);
    TEST_ASSERT_FALSE(e.ready);
    PfStep(&pf, in, out);
    PfStep(&pf, in, out);
    e = PfEstimates(&pf);
    TEST_ASSERT_FALSE(e.ready);
    TEST_ASSERT_EQUAL_DOUBLE(0.0, e.offset[0]);
    TEST_ASSERT_EQUAL_FLOAT(5.0f, (float)out[1]);
}
