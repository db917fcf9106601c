/**
 * @file coneatt_prefilter_types.inc
 * @brief The types of the measurement pre-processing (coneatt_prefilter.h) for one precision twin.
 *
 * Included at the top of coneatt_api.inc (once per twin, with the twin vocabulary of
 * coneatt_twin.h set), so the state of a correction mode can embed a prefilter state. No include
 * guard on purpose. Units: rad/s, s, Hz. The documentation shows the `_f32` twin; the `_f64` twin
 * (host builds, CONEATT_ENABLE_F64) has the same fields in double.
 */

/** What the flight computer knows about the sensor filter of one gyro axis. */
typedef struct {
    ConeattGyroFilterType type; /**< CONEATT_GYRO_FILTER_NONE or CONEATT_GYRO_FILTER_BUTTERWORTH2 */
    CA_REAL cutoffHz;           /**< -3 dB cutoff fc (Hz) of the BUTTERWORTH2 filter; must be known
                                 * to well under 1 % (the amplitude correction at the radial
                                 * frequency ν moves by 0.17 % per % at ν = 0.55·fc). Finite, in
                                 * (0, fs/2) for BUTTERWORTH2; ignored for NONE */
} CA_NAME(ConeattGyroFilter);

/** Settings of the pre-processing (start from coneattPrefilterSettingsDefault_f32). Δt = 1/fs is
 * the sample interval, K = fitDecimation. */
typedef struct {
    CA_REAL sampleRateHz;                 /**< gyro sample rate fs (Hz), [1, 1e6] */
    CA_REAL restBiasRadps[3];             /**< x, y, z biases measured at rest before launch,
                                           * subtracted first (rad/s), finite, |b| <= 10 */
    CA_NAME(ConeattGyroFilter) filter[3]; /**< x, y, z sensor filters, compensated */
    bool removeRadialOffsets;             /**< spin-synchronous offset removal on y and z */
    uint32_t fitDecimation;               /**< K: the offset fit, the radial frequency and the
                                           * compensation coefficients are updated on every K-th
                                           * sample (the fit is exact on any subset of samples;
                                           * the cost per sample falls ~1/K), [1, 64] */
    CA_REAL offsetWindowRevolutions;      /**< exponential window of the offset fit, in turns of
                                           * the radial phasor (1/(1−λ) = N·2π/|ν·K·Δt| fit
                                           * samples), [0.5, 1000] */
    CA_REAL maxOffsetWindowS;             /**< the window never exceeds this (s) (slow spin),
                                           * [4·K·Δt, 1000] */
    CA_REAL frequencyWindowRevolutions;   /**< exponential window of the radial frequency estimate
                                           * (mean of the radial phase rate + ωx), in turns of the
                                           * phasor, [0.5, 1000], but never shorter than
                                           * frequencyMinWindowS */
    CA_REAL frequencyMinWindowS;          /**< the frequency window is never shorter than this (s)
                                           * (nor longer than maxOffsetWindowS),
                                           * [2·K·Δt, maxOffsetWindowS] */
    CA_REAL restartFraction;              /**< the offset fit restarts (forgets its window, keeps
                                           * the offsets) when νc has moved by more than this
                                           * fraction of |ν̂| since it started, (0, 1] */
    CA_REAL minRadialRateRadps;           /**< radial rate below which the phase rate is not used
                                           * (rad/s), finite, [0, 1e5] */
    CA_REAL maxRateRadps;                 /**< inputs with |ω| above this on any axis are refused
                                           * (rad/s), (0, 1e5] */
} CA_NAME(ConeattPrefilterSettings);

/** The state of the pre-processing. Caller-allocated, fixed size (no buffers: the offset fit is
 * recursive); treat the fields as private. */
typedef struct {
    uint32_t guard;            /**< set by ConeattPrefilterInitialise_f32; detects misuse */
    uint32_t samples;          /**< samples processed (saturates at UINT32_MAX) */
    uint32_t blockCount;       /**< fit steps since the reference step was recomputed */
    uint32_t restarts;         /**< restarts of the offset fit */
    uint32_t frequencyUpdates; /**< phase-rate updates so far (saturates) */
    uint32_t fitPhase;         /**< samples since the last fit sample, [0, K) */
    uint32_t flags;            /**< bit 0: fit ready; bit 1: previous sample held; bit 2: radial
                                * filters differ (widely-linear inverse); bit 3: a radial filter
                                * is compensated; bit 4: the x filter is compensated; bit 5:
                                * frequency on; bit 6: settled; bit 7: offsets being removed */
    CA_NAME(ConeattPrefilterSettings) settings; /**< a copy of the settings it was started with */
    CA_REAL sampleIntervalS;                    /**< Δt = 1/fs (s) */
    CA_REAL fitIntervalS;                       /**< K·Δt (s) */
    CA_REAL compARe;         /**< radial compensation X = A·r + B·conj(r), at ν̂ of the last fit
                                 * sample (different y/z filters): Re A */
    CA_REAL compAIm;         /**< Im A */
    CA_REAL compBRe;         /**< Re B */
    CA_REAL compBIm;         /**< Im B */
    CA_REAL lambdaPerRadian; /**< 1 − λ per radian of phasor turn: 1/(2π N) */
    CA_REAL minOneMinusLambda;  /**< lower bound of 1 − λ: K·Δt / maxOffsetWindowS */
    CA_REAL frequencyPerRadian; /**< EMA gain per radian of turn: 1/(2π Nν), Nν =
                                 * frequencyWindowRevolutions */
    CA_REAL maxFrequencyGain;   /**< upper bound of that gain: K·Δt / frequencyMinWindowS */
    CA_REAL groupDelayX;        /**< τg = √2/ωc of the x filter (s), 0 without one */
    CA_REAL inverseCutoff[2];   /**< 1/ωc of the y, z filters (s), 0 without one */
    CA_REAL prevX;              /**< previous ωx after the rest bias (rad/s) */
    CA_REAL prevRadial[2];      /**< offset-free (ωy, ωz) of the last fit sample (rad/s) */
    CA_REAL coningRate;         /**< νc = ν + ωx: the slow part of the radial frequency,
                                 * ≈ Ω cos α (rad/s) */
    CA_REAL coningRateFast;     /**< first stage of the two cascaded EMAs of νc (rad/s) */
    CA_REAL radialFrequency;    /**< ν̂ of the last sample (rad/s) */
    CA_REAL restartConingRate;  /**< νc when the offset fit last started (rad/s) */
    CA_REAL refStepNu;          /**< ν at which stepRe/stepIm were computed (rad/s) */
    CA_REAL stepRe;             /**< Re e^{i·refStepNu·K·Δt} */
    CA_REAL stepIm;             /**< Im e^{i·refStepNu·K·Δt} */
    CA_REAL phasorRe;           /**< Re p, p = e^{iθ}: the regressor of the rotating part */
    CA_REAL phasorIm;           /**< Im p */
    CA_REAL offsetRe;           /**< o = (y, z) offsets of the fit: y (rad/s) */
    CA_REAL offsetIm;           /**< z offset of the fit (rad/s) */
    CA_REAL offsetLagRe;        /**< o − ō, ō the EMA of o over the same window, y (rad/s); the
                                 * offset removed is o + (o − ō) */
    CA_REAL offsetLagIm;        /**< o − ō, z (rad/s) */
    CA_REAL offsetSlopeRe;      /**< Brown's trend of the y offset per sample (rad/s), carried
                                 * between fit samples */
    CA_REAL offsetSlopeIm;      /**< Brown's trend of the z offset per sample (rad/s) */
    CA_REAL s0;                 /**< Σ λ^k */
    CA_REAL s1Re;               /**< Re Σ λ^k p_k */
    CA_REAL s1Im;               /**< Im Σ λ^k p_k */
    CA_REAL r0Re;               /**< Re Σ λ^k (r_k − o) (rad/s) */
    CA_REAL r0Im;               /**< Im Σ λ^k (r_k − o) (rad/s) */
    CA_REAL r1Re;               /**< Re Σ λ^k (r_k − o)·conj(p_k) (rad/s) */
    CA_REAL r1Im;               /**< Im Σ λ^k (r_k − o)·conj(p_k) (rad/s) */
} CA_NAME(ConeattPrefilterState);

/** What the pre-processing currently estimates (ConeattPrefilterGetEstimates_f32). */
typedef struct {
    CA_REAL offsetRadps[2];       /**< y, z offsets being removed from the last sample, as the
                                   * sensor axes see them (before the filter compensation)
                                   * (rad/s) */
    CA_REAL radialFrequencyRadps; /**< ν̂ = −ωx + νc: rate of the radial phasor (rad/s) */
    CA_REAL coningRateRadps;      /**< νc ≈ Ω cos α (rad/s) */
    CA_REAL coningAmplitudeRadps; /**< |a|: amplitude of the rotating part (rad/s), before the
                                   * filter compensation; 0 until the fit is ready */
    CA_REAL windowSamples;        /**< Σ λ^k: effective length of the offset fit, in fit samples
                                   * (one every fitDecimation samples) */
    bool ready;                   /**< the fit spans enough of a turn: offsets valid */
    bool settled;                 /**< a half-full window agreed with the radial frequency: the
                                   * estimates have converged */
    bool removing;                /**< the offsets are being removed from the output (from
                                   * settling on, or earlier where |o| > |a|) */
    uint32_t samples;             /**< samples processed (saturates at UINT32_MAX) */
    uint32_t restarts;            /**< restarts of the offset fit (restartFraction) */
} CA_NAME(ConeattPrefilterEstimates);

/** Settings of the pre-launch rest-bias estimate (start from
 * coneattRestBiasSettingsDefault_f32). */
typedef struct {
    uint32_t minSamples;      /**< fewer samples: refused, >= 2 */
    CA_REAL maxRestRateRadps; /**< a sample with |ω| above this on any axis: the body was not at
                               * rest, window refused (rad/s), finite, (0, 1e5] */
} CA_NAME(ConeattRestBiasSettings);

/** The accumulator of the pre-launch rest-bias estimate. Caller-allocated; treat the fields as
 * private. */
typedef struct {
    uint32_t guard;                            /**< set by ConeattRestBiasInitialise_f32 */
    uint32_t samples;                          /**< samples added (moving ones included) */
    uint32_t movingSamples;                    /**< samples above maxRestRateRadps */
    CA_NAME(ConeattRestBiasSettings) settings; /**< a copy of the settings */
    CA_REAL shift[3];    /**< first summed sample (rad/s): sums are of (ω − shift) */
    CA_REAL sum[3];      /**< Σ(ω − shift), compensated (Neumaier) (rad/s) */
    CA_REAL sumLow[3];   /**< the compensation term of sum (rad/s) */
    CA_REAL sumSq[3];    /**< Σ(ω − shift)², compensated ((rad/s)²) */
    CA_REAL sumSqLow[3]; /**< the compensation term of sumSq ((rad/s)²) */
} CA_NAME(ConeattRestBiasState);

/** The result of the pre-launch rest-bias estimate (ConeattRestBiasFinish_f32). */
typedef struct {
    CA_REAL meanRadps[3];          /**< x, y, z mean rate: the rest bias (rad/s) */
    CA_REAL standardErrorRadps[3]; /**< standard error of each mean, s/√n (rad/s) */
    CA_REAL sampleStdRadps[3];     /**< sample standard deviation s (rad/s) */
    uint32_t samples;              /**< n: samples the estimate is made of */
} CA_NAME(ConeattRestBiasResult);
