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
 *
 * This file: the spin-synchronous offset removal and the known-filter compensation; the rest-bias
 * estimate and the error contract are test_coneatt_prefilter_rest.c; the harness is
 * prefilter_harness.h.
 */
#include "prefilter_harness.h"

void setUp(void) {}
void tearDown(void) {}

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
    AddF1Offsets(&k);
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
    AddF1Offsets(&k);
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
    AddF1Offsets(&k);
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
    PfInitialise(&pf, true, &c);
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
    PfInitialise(&pf, f64, &c);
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
