/*
 * coneatt_prefilter_types.inc — the types of the measurement pre-processing (coneatt_prefilter.h)
 * for one precision twin. Included at the top of coneatt_api.inc (once per twin, with the twin
 * vocabulary of coneatt_twin.h set), so the state of a correction mode can embed a prefilter
 * state. No include guard on purpose. Units: rad/s, s, Hz.
 */

/* What the flight computer knows about the sensor filter of one gyro axis. */
typedef struct {
    ConeattGyroFilterType type;         /* NONE or BUTTERWORTH2 */
    CA_REAL cutoffHz;              /* -3 dB cutoff fc (Hz) of the BUTTERWORTH2 filter; must be
                                         * known to well under 1 % (the amplitude correction at the
                                         * radial frequency ν moves by 0.17 %/% at ν = 0.55·fc).
                                         * Finite, in (0, fs/2) for BUTTERWORTH2; ignored for NONE */
} CA_NAME(ConeattGyroFilter);

typedef struct {
    CA_REAL sampleRateHz;              /* gyro sample rate fs (Hz), [1, 1e6] */
    CA_REAL restBiasRadps[3];          /* x, y, z biases measured at rest before launch,
                                             * subtracted first (rad/s), finite, |b| <= 1 */
    CA_NAME(ConeattGyroFilter) filter[3]; /* x, y, z sensor filters, compensated */
    bool removeRadialOffsets;               /* spin-synchronous offset removal on y and z */
    uint32_t fitDecimation;                 /* K: the offset fit, the radial frequency and the
                                             * compensation coefficients are updated on every K-th
                                             * sample (the fit is exact on any subset of samples;
                                             * the cost per sample falls ~1/K), [1, 64] */
    CA_REAL offsetWindowRevolutions;   /* exponential window of the offset fit, in turns of
                                             * the radial phasor (1/(1−λ) = N·2π/|ν·Δt| samples),
                                             * [0.5, 1000] */
    CA_REAL maxOffsetWindowS;          /* the window never exceeds this (s) (slow spin),
                                             * [Δt, 1000] */
    CA_REAL frequencyWindowRevolutions; /* exponential window of the radial frequency
                                             * estimate (mean of the radial phase rate + ωx), in
                                             * turns of the phasor, [0.5, 1000] ... */
    CA_REAL frequencyMinWindowS;       /* ... but never shorter than this (s) (nor longer
                                             * than maxOffsetWindowS), [Δt, maxOffsetWindowS] */
    CA_REAL restartFraction;           /* the offset fit restarts (forgets its window, keeps
                                             * the offsets) when νc has moved by more than this
                                             * fraction of |ν̂| since it started, (0, 1] */
    CA_REAL minRadialRateRadps;        /* radial rate below which the phase rate is not used
                                             * (rad/s), finite, >= 0 */
    CA_REAL maxRateRadps;              /* inputs with |ω| above this are refused (rad/s),
                                             * (0, 1e5] */
} CA_NAME(ConeattPrefilterSettings);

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
                                             * bit 4: the x filter is compensated;
                                             * bit 5: frequency on; bit 6: settled;
                                             * bit 7: offsets being removed */
    CA_NAME(ConeattPrefilterSettings) settings;
    CA_REAL sampleIntervalS;           /* Δt = 1/fs (s) */
    CA_REAL fitIntervalS;              /* K·Δt (s) */
    CA_REAL compARe;                   /* radial compensation X = A·r + B·conj(r), at ν̂ of
                                             * the last fit sample (different y/z filters) */
    CA_REAL compAIm;
    CA_REAL compBRe;
    CA_REAL compBIm;
    CA_REAL lambdaPerRadian;           /* 1 − λ per radian of phasor turn: 1/(2π N) */
    CA_REAL minOneMinusLambda;         /* Δt / maxOffsetWindowS */
    CA_REAL frequencyPerRadian;        /* EMA gain per radian of turn: 1/(2π Nν) */
    CA_REAL maxFrequencyGain;          /* Δt / frequencyMinWindowS */
    CA_REAL groupDelayX;               /* τg = √2/ωc of the x filter (s), 0 without one */
    CA_REAL inverseCutoff[2];          /* 1/ωc of the y, z filters (s), 0 without one */
    CA_REAL prevX;                     /* previous ωx after the rest bias (rad/s) */
    CA_REAL prevRadial[2];             /* offset-free (ωy, ωz) of the last fit sample (rad/s) */
    CA_REAL coningRate;                /* νc = ν + ωx: the slow part of the radial frequency,
                                             * ≈ Ω cos α (rad/s) */
    CA_REAL coningRateFast;            /* first stage of the two cascaded EMAs of νc */
    CA_REAL radialFrequency;           /* ν̂ of the last sample (rad/s) */
    CA_REAL restartConingRate;         /* νc when the offset fit last started (rad/s) */
    CA_REAL refStepNu;                 /* ν at which stepRe/stepIm were computed (rad/s) */
    CA_REAL stepRe;                    /* e^{i·refStepNu·K·Δt} */
    CA_REAL stepIm;
    CA_REAL phasorRe;                  /* p = e^{iθ}: the regressor of the rotating part */
    CA_REAL phasorIm;
    CA_REAL offsetRe;                  /* o = (y, z) offsets of the fit (rad/s) */
    CA_REAL offsetIm;
    CA_REAL offsetLagRe;               /* o − ō, ō the EMA of o over the same window
                                             * (rad/s); the offset removed is o + (o − ō) */
    CA_REAL offsetLagIm;
    CA_REAL offsetSlopeRe;             /* Brown's trend of the offset per sample (rad/s),
                                             * carried between fit samples */
    CA_REAL offsetSlopeIm;
    CA_REAL s0;                        /* Σ λ^k */
    CA_REAL s1Re;                      /* Σ λ^k p_k */
    CA_REAL s1Im;
    CA_REAL r0Re;                      /* Σ λ^k (r_k − o) */
    CA_REAL r0Im;
    CA_REAL r1Re;                      /* Σ λ^k (r_k − o)·conj(p_k) */
    CA_REAL r1Im;
} CA_NAME(ConeattPrefilterState);

/* What the pre-processing currently estimates (ConeattPrefilterGetEstimates). */
typedef struct {
    CA_REAL offsetRadps[2];            /* y, z offsets being removed, as the sensor axes see
                                             * them (before the filter compensation) (rad/s) */
    CA_REAL radialFrequencyRadps;      /* ν̂ = −ωx + νc: rate of the radial phasor (rad/s) */
    CA_REAL coningRateRadps;           /* νc ≈ Ω cos α (rad/s) */
    CA_REAL coningAmplitudeRadps;      /* |a|: amplitude of the rotating part (rad/s), before
                                             * the filter compensation */
    CA_REAL windowSamples;             /* Σ λ^k: effective length of the offset fit */
    bool ready;                             /* the fit spans enough of a turn: offsets valid */
    bool settled;                           /* a half-full window agreed with the radial
                                             * frequency: the estimates have converged */
    bool removing;                          /* the offsets are being removed from the output
                                             * (from settling on, or earlier where |o| > |a|) */
    uint32_t samples;                       /* samples processed */
    uint32_t restarts;                      /* restarts of the offset fit (restartFraction) */
} CA_NAME(ConeattPrefilterEstimates);

/* Pre-launch rest-bias estimate: settings, accumulator, result. */
typedef struct {
    uint32_t minSamples;                    /* fewer samples: refused, >= 2 */
    CA_REAL maxRestRateRadps;          /* a sample with |ω| above this on any axis: the body
                                             * was not at rest, window refused (rad/s), > 0 */
} CA_NAME(ConeattRestBiasSettings);

typedef struct {
    uint32_t guard;
    uint32_t samples;
    uint32_t movingSamples;                 /* samples above maxRestRateRadps */
    CA_NAME(ConeattRestBiasSettings) settings;
    CA_REAL shift[3];                  /* first sample: sums are of (ω − shift) */
    CA_REAL sum[3];                    /* Σ(ω − shift), compensated (Neumaier) */
    CA_REAL sumLow[3];
    CA_REAL sumSq[3];                  /* Σ(ω − shift)², compensated */
    CA_REAL sumSqLow[3];
} CA_NAME(ConeattRestBiasState);

typedef struct {
    CA_REAL meanRadps[3];              /* x, y, z mean rate: the rest bias (rad/s) */
    CA_REAL standardErrorRadps[3];     /* standard error of each mean, s/√n (rad/s) */
    CA_REAL sampleStdRadps[3];         /* sample standard deviation s (rad/s) */
    uint32_t samples;
} CA_NAME(ConeattRestBiasResult);
