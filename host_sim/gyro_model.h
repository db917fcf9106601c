/*
 * gyro_model.h — triaxial gyro error model for the host simulators.
 *
 * Per axis i (x longitudinal, y and z radial), in this order:
 *     u_i = s_i · ω                               sense axis s_i (misalignment, exact rotation)
 *     y_i = H(u_i)                                the gyro's own filter (bandwidth), optional
 *     v = (1 + k_i) y_i + b_i + r_i(t) + σ n_i    scale factor k, bias b, rate random walk r,
 *                                                 white noise (n ~ N(0, 1))
 *     v = clamp(v, −L_i, +L_i)                    range saturation (L_i > 0; flagged per axis)
 *     v = q · round(v / q)                        quantisation, round to nearest (half away from 0),
 *                                                 then pulled back one LSB if it left ±L_i
 * Misalignment (angles m_x, m_y, m_z, rad): each sense axis is its body axis turned in one plane,
 *     s_x = (cos m_x, sin m_x, 0)   (x tilted toward +y)
 *     s_y = (sin m_y, cos m_y, 0)   (y tilted toward +x)
 *     s_z = (sin m_z, 0, cos m_z)   (z tilted toward +x)
 * unit vectors, so a tilt never changes the gain along the axis's own direction by a small-angle
 * approximation (at 100,000 °/s a 0.1° tilt of y puts ωx sin 0.1° = 175 °/s on it).
 * Bandwidth F (Hz): a second-order Butterworth low-pass per axis,
 *     H(s) = ωc² / (s² + √2 ωc s + ωc²),  ωc = 2π F,  |H(jω)| = 1/√(1 + (ω/ωc)⁴),
 *     arg H(jω) = −atan2(√2 u, 1 − u²), u = ω/ωc; low-frequency delay √2/ωc,
 * discretised by the bilinear transform with the cutoff pre-warped, run on the true rate at an
 * oversampled rate M·fs (M = GyroOversampleFactor: at least 8, and at least 64 F/fs so that the
 * bilinear frequency warping stays below 1e-3 up to the cutoff) and sampled at fs (every M-th
 * output), so the gyro's signal is filtered before it is sampled, not aliased. The filter state at
 * t = 0 comes from setting it to the steady state of the first pre-roll input and then running it
 * over a pre-roll of GYRO_PREROLL_TIME_CONSTANTS / (ζ ωc) seconds (ζ = 1/√2) of the motion before
 * t = 0 (the caller feeds it; the cone is static before t = 0).
 * Rate random walk R (°/s/√s): r_i(0) = 0, r_i(t_k) = r_i(t_{k−1}) + R √(1/fs) m_{i,k}, with its own
 * normals m from a second stream of the generator (the seed's stream jumped by 2^128), so adding it
 * does not change the white-noise draws n. Var r_i(t) = R² t.
 * White noise: angle random walk density N (°/√s, = °/s/√Hz). A rate sample at fs stands for the
 * mean rate over 1/fs, so its standard deviation is σ = N·√fs (°/s): integrating n samples gives an
 * angle error of std σ·(1/fs)·√n = N·√(n/fs) = N·√t, the definition of ARW.
 * Three normals are drawn per sample (x, y, z) whatever σ is, so a given seed gives one noise
 * realisation scaled by N. The sample is produced once in double; the float32 copy is the same
 * value rounded, so f32 and f64 runs see the same data.
 */
#ifndef SIM_GYRO_MODEL_H
#define SIM_GYRO_MODEL_H

#include <stdint.h>

#include "coneatt.h"
#include "rng.h"

#define GYRO_MIN_OVERSAMPLE 8u
#define GYRO_MAX_OVERSAMPLE 64u
/* pre-roll length in filter time constants 1/(ζ ωc): the start transient decays as e^-20 */
#define GYRO_PREROLL_TIME_CONSTANTS 20.0

/* Settings in user units. */
typedef struct {
    double scale[3];         /* k per axis (fraction: 1e-3 = 0.1 %) */
    double biasDps[3];       /* bias per axis (°/s) */
    double arwDpsRtHz;       /* angle random walk density N (°/√s), >= 0 */
    double sampleRateHz;     /* fs (Hz), > 0 */
    double saturationDps[3]; /* range limit L per axis (°/s); 0 = none */
    double quantDps;         /* quantisation step q (°/s); 0 = none */
    double rrwDpsRtS;        /* rate random walk R (°/s/√s), >= 0 */
    double misalignDeg[3];   /* m_x, m_y, m_z (deg), |m| <= 45 */
    double bandwidthHz;      /* F (Hz): Butterworth cutoff; 0 = no filter; else < fs/2 */
} GyroModelConfig;

/* One biquad section per axis (transposed direct form II). */
typedef struct {
    double b0, b1, b2, a1, a2; /* y = b0 u + z1; z1 = b1 u − a1 y + z2; z2 = b2 u − a2 y */
    double z1[3];
    double z2[3];
    double y[3]; /* last output */
} GyroFilter;

typedef struct {
    double scale[3];
    double biasRadps[3];
    double sigmaRadps;         /* per-sample σ = N √fs (rad/s) */
    double saturationRadps[3]; /* 0: none */
    double quantRadps;         /* 0: none */
    double rrwStepRadps;       /* R √(1/fs) (rad/s) */
    double rrwRadps[3];        /* r_i at the last sample (rad/s) */
    double sense[3][3];        /* sense axes s_i (rows) */
    uint32_t misaligned;       /* 1: some m_i != 0 */
    uint32_t filtered;         /* 1: bandwidth filter on */
    uint32_t oversample;       /* M (1 without a filter) */
    GyroFilter filter;
    SimRng rng;                /* white noise */
    SimRng rrwRng;             /* rate random walk (jumped stream) */
    uint64_t measured;         /* samples measured so far */
    uint64_t saturatedSamples; /* samples with at least one axis clamped */
    uint64_t saturatedAxes;    /* axis-samples clamped */
} GyroModel;

/* One measured sample. */
typedef struct {
    ConeattVector3_f64 rates64; /* measured rates (rad/s), double */
    ConeattVector3_f32 rates32; /* the same values rounded to float */
    uint32_t saturated;         /* bit 0: x clamped, bit 1: y, bit 2: z */
} GyroSample;

typedef enum {
    GYRO_OK = 0,
    GYRO_ERR_NULL_POINTER = 1,
    GYRO_ERR_SETTINGS = 2, /* non-finite or out-of-range setting */
    GYRO_ERR_RNG = 3,      /* the RNG failed (polar method exhausted its tries) */
    GYRO_ERR_INPUT = 4     /* a true rate was NaN/Inf */
} GyroStatus;

/* Human-readable name of a status (static string, never NULL). */
const char *GyroStatusName(GyroStatus status);

/* Checks the settings and seeds the noise RNG (and the random-walk stream). */
GyroStatus GyroModelInitialise(GyroModel *model, const GyroModelConfig *config, uint64_t seed);

/* Oversampling factor M of the filter input for a cutoff F at fs (1 for F = 0). */
uint32_t GyroOversampleFactor(double bandwidthHz, double sampleRateHz);

/* Filter on: sets the filter to its steady state for a constant input trueRates (output = input),
 * e.g. before a pre-roll, so that a large constant rate (the spin) needs no settling. */
GyroStatus GyroModelFilterSettle(GyroModel *model, const ConeattVector3_f64 *trueRates);

/* Filter on: feeds one oversampled true rate (rad/s, at t_{k−1} + j/(M fs), j = 1..M; the last one
 * at the sample time t_k) through the sense axes and the filter. No-op without a filter. */
GyroStatus GyroModelFilterPush(GyroModel *model, const ConeattVector3_f64 *trueRates);

/* Measures one sample of true body rates (rad/s). With the filter on, the filter's output (after
 * the pushes up to this sample time) is measured and trueRates is only checked. */
GyroStatus GyroModelMeasure(GyroModel *model, const ConeattVector3_f64 *trueRates, GyroSample *out);

/* The filter's analytic response at f (Hz) for a cutoff F: gain and phase (rad, negative = lag). */
void GyroButterworthResponse(double fHz, double cutoffHz, double *gain, double *phaseRad);

/* Per-sample noise σ (°/s) for an ARW density N (°/√s) at fs (Hz): N·√fs. */
double GyroNoiseSigmaDps(double arwDpsRtHz, double sampleRateHz);

#endif /* SIM_GYRO_MODEL_H */
