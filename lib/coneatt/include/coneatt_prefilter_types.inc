/*
 * coneatt_prefilter_types.inc — the types of the measurement pre-processing (coneatt_prefilter.h)
 * for one precision twin. Included at the top of coneatt_api.inc (once per twin, with
 * CONEATT_REAL and CONEATT_NAME(name) defined), so the state of a correction mode can embed a
 * prefilter state. No include guard on purpose. Units: rad/s, s, Hz.
 */

/* What the flight computer knows about the sensor filter of one gyro axis. */
typedef struct {
    ConeattGyroFilterType type;         /* NONE or BUTTERWORTH2 */
    CONEATT_REAL cutoffHz;              /* -3 dB cutoff fc (Hz) of the BUTTERWORTH2 filter; must be
                                         * known to well under 1 % (the amplitude correction at the
                                         * radial frequency ν moves by 0.17 %/% at ν = 0.55·fc).
                                         * Finite, in (0, fs/2) for BUTTERWORTH2; ignored for NONE */
} CONEATT_NAME(ConeattGyroFilter);

typedef struct {
    CONEATT_REAL sampleRateHz;              /* gyro sample rate fs (Hz), [1, 1e6] */
    CONEATT_REAL restBiasRadps[3];          /* x, y, z biases measured at rest before launch,
                                             * subtracted first (rad/s), finite, |b| <= 1 */
    CONEATT_NAME(ConeattGyroFilter) filter[3]; /* x, y, z sensor filters, compensated */
    bool removeRadialOffsets;               /* spin-synchronous offset removal on y and z */
    uint32_t fitDecimation;                 /* K: the offset fit, the radial frequency and the
                                             * compensation coefficients are updated on every K-th
                                             * sample (the fit is exact on any subset of samples;
                                             * the cost per sample falls ~1/K), [1, 64] */
    CONEATT_REAL offsetWindowRevolutions;   /* exponential window of the offset fit, in turns of
                                             * the radial phasor (1/(1−λ) = N·2π/|ν·Δt| samples),
                                             * [0.5, 1000] */
    CONEATT_REAL maxOffsetWindowS;          /* the window never exceeds this (s) (slow spin),
                                             * [Δt, 1000] */
    CONEATT_REAL frequencyWindowRevolutions; /* exponential window of the radial frequency
                                             * estimate (mean of the radial phase rate + ωx), in
                                             * turns of the phasor, [0.5, 1000] ... */
    CONEATT_REAL frequencyMinWindowS;       /* ... but never shorter than this (s) (nor longer
                                             * than maxOffsetWindowS), [Δt, maxOffsetWindowS] */
    CONEATT_REAL restartFraction;           /* the offset fit restarts (forgets its window, keeps
                                             * the offsets) when νc has moved by more than this
                                             * fraction of |ν̂| since it started, (0, 1] */
    CONEATT_REAL minRadialRateRadps;        /* radial rate below which the phase rate is not used
                                             * (rad/s), finite, >= 0 */
    CONEATT_REAL maxRateRadps;              /* inputs with |ω| above this are refused (rad/s),
                                             * (0, 1e5] */
} CONEATT_NAME(ConeattPrefilterSettings);

/* The state. Caller-allocated, fixed size (no buffers: the offset fit is recursive); treat the
 * fields as private. */
typedef struct {
    uint32_t guard;                         /* set by ConeattPrefilterInitialise */
    uint32_t samples;                       /* samples processed (saturates at UINT32_MAX) */
    uint32_t blockCount;                    /* fit steps since the reference step was recomputed */
    uint32_t restarts;                      /* restarts of the offset fit */
    uint32_t frequencyUpdates;              /* phase-rate updates so far (saturates) */
    uint32_t fitPhase;                      /* samples since the last fit sample, [0, K) */
    uint32_t flags;                         /* bit 0: fit ready; bit 1: previous sample held;
                                             * bit 2: radial filters differ (widely-linear inverse);
                                             * bit 3: a radial filter is compensated;
                                             * bit 4: the x filter is compensated */
    CONEATT_NAME(ConeattPrefilterSettings) settings;
    CONEATT_REAL sampleIntervalS;           /* Δt = 1/fs (s) */
    CONEATT_REAL fitIntervalS;              /* K·Δt (s) */
    CONEATT_REAL compARe;                   /* radial compensation X = A·r + B·conj(r), at ν̂ of
                                             * the last fit sample (different y/z filters) */
    CONEATT_REAL compAIm;
    CONEATT_REAL compBRe;
    CONEATT_REAL compBIm;
    CONEATT_REAL lambdaPerRadian;           /* 1 − λ per radian of phasor turn: 1/(2π N) */
    CONEATT_REAL minOneMinusLambda;         /* Δt / maxOffsetWindowS */
    CONEATT_REAL frequencyPerRadian;        /* EMA gain per radian of turn: 1/(2π Nν) */
    CONEATT_REAL maxFrequencyGain;          /* Δt / frequencyMinWindowS */
    CONEATT_REAL groupDelayX;               /* τg = √2/ωc of the x filter (s), 0 without one */
    CONEATT_REAL inverseCutoff[2];          /* 1/ωc of the y, z filters (s), 0 without one */
    CONEATT_REAL prevX;                     /* previous ωx after the rest bias (rad/s) */
    CONEATT_REAL prevRadial[2];             /* offset-free (ωy, ωz) of the last fit sample (rad/s) */
    CONEATT_REAL coningRate;                /* νc = ν + ωx: the slow part of the radial frequency,
                                             * ≈ Ω cos α (rad/s) */
    CONEATT_REAL coningRateFast;            /* first stage of the two cascaded EMAs of νc */
    CONEATT_REAL radialFrequency;           /* ν̂ of the last sample (rad/s) */
    CONEATT_REAL restartConingRate;         /* νc when the offset fit last started (rad/s) */
    CONEATT_REAL refStepNu;                 /* ν at which stepRe/stepIm were computed (rad/s) */
    CONEATT_REAL stepRe;                    /* e^{i·refStepNu·K·Δt} */
    CONEATT_REAL stepIm;
    CONEATT_REAL phasorRe;                  /* p = e^{iθ}: the regressor of the rotating part */
    CONEATT_REAL phasorIm;
    CONEATT_REAL offsetRe;                  /* o = (y, z) offsets of the fit (rad/s) */
    CONEATT_REAL offsetIm;
    CONEATT_REAL offsetLagRe;               /* o − ō, ō the EMA of o over the same window
                                             * (rad/s); the offset removed is o + (o − ō) */
    CONEATT_REAL offsetLagIm;
    CONEATT_REAL offsetSlopeRe;             /* Brown's trend of the offset per sample (rad/s),
                                             * carried between fit samples */
    CONEATT_REAL offsetSlopeIm;
    CONEATT_REAL s0;                        /* Σ λ^k */
    CONEATT_REAL s1Re;                      /* Σ λ^k p_k */
    CONEATT_REAL s1Im;
    CONEATT_REAL r0Re;                      /* Σ λ^k (r_k − o) */
    CONEATT_REAL r0Im;
    CONEATT_REAL r1Re;                      /* Σ λ^k (r_k − o)·conj(p_k) */
    CONEATT_REAL r1Im;
} CONEATT_NAME(ConeattPrefilterState);

/* What the pre-processing currently estimates (ConeattPrefilterGetEstimates). */
typedef struct {
    CONEATT_REAL offsetRadps[2];            /* y, z offsets being removed, as the sensor axes see
                                             * them (before the filter compensation) (rad/s) */
    CONEATT_REAL radialFrequencyRadps;      /* ν̂ = −ωx + νc: rate of the radial phasor (rad/s) */
    CONEATT_REAL coningRateRadps;           /* νc ≈ Ω cos α (rad/s) */
    CONEATT_REAL coningAmplitudeRadps;      /* |a|: amplitude of the rotating part (rad/s), before
                                             * the filter compensation */
    CONEATT_REAL windowSamples;             /* Σ λ^k: effective length of the offset fit */
    bool ready;                             /* the fit spans enough of a turn: offsets valid */
    uint32_t samples;                       /* samples processed */
    uint32_t restarts;                      /* restarts of the offset fit (restartFraction) */
} CONEATT_NAME(ConeattPrefilterEstimates);

/* Pre-launch rest-bias estimate: settings, accumulator, result. */
typedef struct {
    uint32_t minSamples;                    /* fewer samples: refused, >= 2 */
    CONEATT_REAL maxRestRateRadps;          /* a sample with |ω| above this on any axis: the body
                                             * was not at rest, window refused (rad/s), > 0 */
} CONEATT_NAME(ConeattRestBiasSettings);

typedef struct {
    uint32_t guard;
    uint32_t samples;
    uint32_t movingSamples;                 /* samples above maxRestRateRadps */
    CONEATT_NAME(ConeattRestBiasSettings) settings;
    CONEATT_REAL shift[3];                  /* first sample: sums are of (ω − shift) */
    CONEATT_REAL sum[3];                    /* Σ(ω − shift), compensated (Neumaier) */
    CONEATT_REAL sumLow[3];
    CONEATT_REAL sumSq[3];                  /* Σ(ω − shift)², compensated */
    CONEATT_REAL sumSqLow[3];
} CONEATT_NAME(ConeattRestBiasState);

typedef struct {
    CONEATT_REAL meanRadps[3];              /* x, y, z mean rate: the rest bias (rad/s) */
    CONEATT_REAL standardErrorRadps[3];     /* standard error of each mean, s/√n (rad/s) */
    CONEATT_REAL sampleStdRadps[3];         /* sample standard deviation s (rad/s) */
    uint32_t samples;
} CONEATT_NAME(ConeattRestBiasResult);
