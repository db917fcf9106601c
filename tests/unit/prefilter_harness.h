/*
 * prefilter_harness.h — the harness of the pre-processing tests (test_coneatt_prefilter.c,
 * test_coneatt_prefilter_rest.c): a deterministic Gaussian source, one prefilter of either twin
 * driven in double, and the synthetic cone X(t) = A·e^{iφ(t)} with its radial offsets. Test-only.
 */
#ifndef PREFILTER_HARNESS_H
#define PREFILTER_HARNESS_H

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

/* ---- a deterministic Gaussian source (splitmix64 + Box–Muller) ------------------------------- */
typedef struct {
    uint64_t s;
} Rng;
static inline double Uniform(Rng *r)
{
    uint64_t z = (r->s += UINT64_C(0x9E3779B97F4A7C15));
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    z ^= z >> 31;
    return ((double)(z >> 11) + 0.5) / 9007199254740992.0;
}
static inline double Gauss(Rng *r)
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

static inline Config DefaultConfig(double fs)
{
    Config c;
    memset(&c, 0, sizeof c);
    c.fs = fs;
    c.removeOffsets = true;
    return c;
}

static inline void PfInitialise(Pf *p, bool f64, const Config *c)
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

static inline void PfStep(Pf *p, const double in[3], double out[3])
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

/* e = the estimates x of either twin, in double */
#define PT_COPY_ESTIMATES(e, x)                                                                    \
    do {                                                                                           \
        (e).offset[0] = (x).offsetRadps[0];                                                        \
        (e).offset[1] = (x).offsetRadps[1];                                                        \
        (e).nu = (x).radialFrequencyRadps;                                                         \
        (e).coningRate = (x).coningRateRadps;                                                      \
        (e).amplitude = (x).coningAmplitudeRadps;                                                  \
        (e).ready = (x).ready;                                                                     \
        (e).settled = (x).settled;                                                                 \
        (e).removing = (x).removing;                                                               \
    } while (0)

static inline Est PfEstimates(const Pf *p)
{
    Est e;
    if (p->f64) {
        ConeattPrefilterEstimates_f64 x;
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattPrefilterGetEstimates_f64(&p->s64, &x));
        PT_COPY_ESTIMATES(e, x);
    } else {
        ConeattPrefilterEstimates_f32 x;
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattPrefilterGetEstimates_f32(&p->s32, &x));
        PT_COPY_ESTIMATES(e, x);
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
static inline Result RunCone(bool f64, const Cone *k, const Config *c)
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
    PfInitialise(&pf, f64, c);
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

static inline Cone F1Cone(void)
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

/* The radial offsets of the offset-removal tests: biases 0.5/−0.3 °/s, tilts 0.1/−0.15°. */
static inline void AddF1Offsets(Cone *k)
{
    k->biasDps[0] = 0.5;
    k->biasDps[1] = -0.3;
    k->tiltDeg[0] = 0.1;
    k->tiltDeg[1] = -0.15;
}

#endif /* PREFILTER_HARNESS_H */
