/**
 * @file coneatt_api.inc
 * @brief The types of one precision twin.
 *
 * Included by coneatt.h only, once per precision, with the twin vocabulary of coneatt_twin.h (CA_REAL, CA_NAME) set for it. The
 * functions are declared in coneatt.h, written out per twin. No include guard on purpose.
 */

/* The measurement pre-processing's types (its functions: coneatt_prefilter.h). */
#include "coneatt_prefilter_types.inc"

/** A body-frame vector, e.g. gyro rates (rad/s). x = longitudinal axis, y and z radial. */
typedef struct {
    CA_REAL x; /**< longitudinal (spin-axis) rate ωx (rad/s) */
    CA_REAL y; /**< radial rate ωy (rad/s) */
    CA_REAL z; /**< radial rate ωz (rad/s) */
} CA_NAME(ConeattVector3);

/** Cone angles (rad) or their rates (rad/s): δ1 precession, δ2 nutation, δ3 spin. */
typedef struct {
    CA_REAL precession; /**< δ1 precession (rad or rad/s) */
    CA_REAL nutation;   /**< δ2 nutation (rad or rad/s) */
    CA_REAL spin;       /**< δ3 spin (rad or rad/s) */
} CA_NAME(ConeattCone);

/** Robust mode (correction = CONEATT_CORRECTION_ROBUST): every threshold of the estimator, with
 * its unit. k is the longitudinal gyro's scale error (measured ωx = (1 + k)·true ωx, a fraction).
 * Defaults in coneattSettingsDefault, chosen from the physics in docs/ROBUST.md, not per case. */
typedef struct {
    CA_REAL blockS;             /**< static estimator block length (s), [1e-3, 10]; default
                                         * 0.05. A block is committed only if it passes the gate,
                                         * else rolled back and the estimate frozen */
    CA_REAL gateSigmas;         /**< gate thresholds in standard deviations of the measured
                                         * radial-rate noise (σ from first differences) (1),
                                         * [1, 100]; default 5 */
    CA_REAL gateDriftK;         /**< drift of |ω_r| allowed beyond noise, as the bias in k it
                                         * would cause if it were a nutation change (fraction),
                                         * [0, 1]; default 2e-7 */
    CA_REAL acceptRelSigma;     /**< the static k̂ is fed back once its standard deviation is
                                         * below this fraction of |k̂| (1), (0, 1]; default 0.1 */
    CA_REAL maxScaleError;      /**< |k̂| above this is never fed back (fraction), (0, 0.5];
                                         * default 0.02 */
    CA_REAL centreResidRel;     /**< centre estimate trusted if the part of the measured centre
                                         * the model cannot explain, in k, is below
                                         * centreResidRel·|k̂c| + centreResidAbs: relative part (1),
                                         * [0, 10]; default 0.25 */
    CA_REAL centreResidAbs;     /**< absolute part of that bound (fraction), [0, 1]; default
                                         * 5e-7 */
    CA_REAL centreAgreeRel;     /**< two consecutive centre estimates must agree within
                                         * centreAgreeRel·|k̂c| + centreResidAbs (1), [0, 10];
                                         * default 0.2 */
    CA_REAL radialLowPassS;     /**< time constant of the |ω_r| low-pass used by the centre
                                         * model (s), [1e-4, 10]; default 0.01 */
    CA_REAL maxRateShare;       /**< a k̂ is never fed back if |k̂·ωx| exceeds this share of
                                         * the coning part of the radial phase rate, |Ω cos α|:
                                         * beyond it the library's cone turns over (1), (0, 1];
                                         * default 0.25 */
    CA_REAL centreSigmas;       /**< a centre estimate is trusted only if |k̂c| exceeds this
                                         * many standard deviations of the attitude random walk
                                         * the radial-rate noise causes by then (1), [0, 100];
                                         * default 3 */
    uint32_t centreRevolutions; /**< trusted centre estimates after which k̂c is frozen: the
                                         * centre's information is the start transient, the
                                         * random walk only grows (count), [1, 1000]; default 4 */
    uint32_t usePrefilter;      /**< 1: the measurement prefilter (coneatt_prefilter.h: rest
                                         * biases, spin-synchronous radial offset removal, known
                                         * sensor-filter compensation) runs inside the update, in
                                         * front of the estimator and the integration, from the
                                         * first sample; 0 (default): the caller runs it in front,
                                         * warmed up before the attitude starts (its fit needs
                                         * ~0.3 s at 100,000 °/s, ~5 s at 1,440 °/s), or none */
    CA_NAME(ConeattPrefilterSettings)
    prefilter; /**< its settings when usePrefilter = 1: what the
                                         * flight computer knows about its gyros (filter type and
                                         * cutoff per axis, biases at rest). sampleRateHz and
                                         * maxRateRadps are taken from the settings above; all
                                         * zero means coneattPrefilterSettingsDefault */
} CA_NAME(ConeattRobustSettings);

/** The settings of ConeattInitialise (start from coneattSettingsDefault and edit fields). */
typedef struct {
    CA_REAL sampleRateHz; /**< gyro sample rate fs (Hz), in [1, 1e6] */
    CA_NAME(ConeattCone)
    initial;                      /**< cone attitude at the first sample (rad): |δ1|, |δ3| <= 1e6,
                                    * δ2 in (0, π) with sin δ2 >= sin(nutationLimitRad) */
    ConeattCorrection correction; /**< NONE, PAPER or ROBUST (ConeattCorrection; ROBUST only
                                   * with ConeattInitialiseRobust) */
    CA_REAL referenceNutationRad; /**< δ2 used in tan δ2 of eq. (22) (rad). The correction rests
                                         * on the static cone of eq. (14): give the initial nutation
                                         * here, not a live estimate (the live δ2 makes the loop drift);
                                         * in (0, π) with sin δ2 >= sin(nutationLimitRad) */
    CA_REAL nutationLimitRad;     /**< sin δ2 must stay >= sin(limit): below it precession is
                                         * undefined. (0, π/4] */
    CA_REAL minRadialRateRadps;   /**< radial rate |(ωy, ωz)| below which the radial phase
                                         * (eq. 15) is not observable and the correction of that
                                         * step is skipped (counted) (rad/s), >= 0 */
    CA_REAL maxRateRadps;         /**< inputs with |ω| above this are rejected (rad/s), > 0 */
    CA_NAME(ConeattRobustSettings)
    robust; /**< the robust estimator's settings: checked and
                                            * kept by ConeattInitialiseRobust (whatever the
                                            * mode: a later switch into ROBUST uses them);
                                            * ignored by ConeattInitialise */
} CA_NAME(ConeattSettings);

/** An angle that grows without bound (total roll, total precession), kept as whole revolutions plus
 * a wrapped part [-π, π) with a compensation term, so float32 keeps its resolution for minutes at
 * hundreds of rev/s. Value = 2π·revolutions + angle + angleLow. */
typedef struct {
    int32_t revolutions; /**< whole revolutions (2π rad each) */
    CA_REAL angle;       /**< rad, in [-π, π) */
    CA_REAL angleLow;    /**< rad, rounding-error compensation, |angleLow| <= ulp(angle) */
} CA_NAME(ConeattAngle);

/** The reported attitude. */
typedef struct {
    uint32_t sampleIndex;             /**< index (from 0) of the sample this attitude belongs to */
    CA_NAME(ConeattAngle) precession; /**< δ1 (total, with revolutions) */
    CA_REAL nutation;                 /**< δ2 (rad) */
    CA_NAME(ConeattAngle) spin;       /**< δ3: total roll (with revolutions) */
} CA_NAME(ConeattAttitude);

/** Robust-mode estimator state: caller-allocated beside the ConeattState and attached to it by
 * ConeattInitialiseRobust (treat the fields as private; ~870 B, so none/paper users do not carry
 * it). Complex numbers as re/im pairs. */
typedef struct {
    uint32_t guard; /**< set by ConeattInitialiseRobust; detects misuse */
    /* static-cone estimator: blocks of the paper's innovation E = Σ Δε (eqs. 16, 22, 25) against
     * X = ∫ωx dt, committed while |ω_r| stays static */
    uint32_t gate;            /**< ConeattRobustGate */
    uint32_t source;          /**< ConeattRobustSource */
    uint32_t blockSteps;      /**< steps per block */
    uint32_t blockN;          /**< steps in the current block */
    uint32_t blocksCommitted; /**< blocks committed after block 0 */
    CA_REAL eLocal;           /**< E, X since the current block began (rad) */
    CA_REAL xLocal;           /**< X since the current block began (rad) */
    CA_REAL sumE;             /**< Σ over the block's steps of eLocal, xLocal (rad) */
    CA_REAL sumX;             /**< Σ over the block's steps of xLocal (rad) */
    CA_REAL sumXX;            /**< Σ xLocal², Σ xLocal·eLocal (rad²): the block's slope */
    CA_REAL sumXE;            /**< Σ xLocal·eLocal (rad²) */
    CA_REAL kRef;             /**< slope of the last committed block and its variance */
    CA_REAL kRefVar;          /**< variance of kRef (fraction²) */
    CA_REAL sumR;             /**< Σ(R − R0), Σ(R − R0)², Σ(ΔR)² of the block (rad/s) */
    CA_REAL sumR2;            /**< Σ(R − R0)² of the block ((rad/s)²) */
    CA_REAL sumDR2;           /**< Σ(ΔR)² of the block ((rad/s)²) */
    CA_REAL radialPrev;       /**< R = |ω_r| of the previous step (rad/s); < 0: none */
    CA_REAL spanEHi;          /**< E from block 0's start to the current block's (rad) */
    CA_REAL spanELo;          /**< low part of spanEHi (rad) */
    CA_REAL spanXHi;          /**< X likewise (rad) */
    CA_REAL spanXLo;          /**< low part of spanXHi (rad) */
    CA_REAL meanE0;           /**< block 0 means (rad) */
    CA_REAL meanX0;           /**< block 0 mean of X (rad) */
    CA_REAL radial0;          /**< block 0 mean of |ω_r| (rad/s) */
    CA_REAL noiseVar0;        /**< block 0 variance of the radial-rate noise ((rad/s)²) */
    uint32_t n0;              /**< steps in block 0 */
    CA_REAL pendingDE;        /**< the block held before commit: Ē − Ē0 (rad) */
    CA_REAL pendingDX;        /**< and X̄ − X̄0 (rad) */
    uint32_t pendingN;        /**< its steps; 0: none held */
    CA_REAL pendingK;         /**< k̂ with the held block (fed back once confirmed) */
    CA_REAL pendingSigma;     /**< its standard deviation */
    CA_REAL kStatic;          /**< static estimate of k and its standard deviation */
    CA_REAL kStaticSigma;
    /**< cone-centre estimator: the estimated body-axis trace p = sin δ2·e^{iδ1} circles a centre
     * offset from the reference axis by a known function of k (libration from the start and
     * from every change of k̂, booked in m0 + m1 k + m2 k²) */
    CA_REAL cosP0;               /**< e^{iδ1(0)} */
    CA_REAL sinP0;               /**< imaginary part of e^{iδ1(0)} */
    CA_REAL precessionSign;      /**< sign of δ1' (1 or −1; 0: not known yet) */
    CA_REAL radialLp;            /**< |ω_r| low-pass (rad/s) */
    CA_REAL phase;               /**< precession travelled since start, |δ1 − δ1(0)| (rad) */
    uint32_t revolution;         /**< index of the revolution being accumulated */
    CA_REAL pRe;                 /**< p at the previous step */
    CA_REAL pIm;                 /**< imaginary part of p at the previous step */
    CA_REAL aRe;                 /**< this revolution: ∫p du, ∫p·(u − 2πj) du */
    CA_REAL aIm;                 /**< imaginary part of this revolution's ∫p du */
    CA_REAL bRe;                 /**< real part of this revolution's ∫p·(u − 2πj) du */
    CA_REAL bIm;                 /**< imaginary part of this revolution's ∫p·(u − 2πj) du */
    CA_REAL bPrevRe;             /**< the previous revolution's ∫p·(u − 2πj) du */
    CA_REAL bPrevIm;             /**< imaginary part of bPrevRe's integral */
    CA_REAL accLow[4];           /**< compensation terms of aRe, aIm, bRe, bIm (Kahan) */
    CA_REAL mwLow[12];           /**< compensation terms of mw */
    CA_REAL part[16];            /**< plain partial sums of the 16 window integrals over the
                                         * last partN steps (aRe, aIm, bRe, bIm, mw[0..11]), added
                                         * into them (compensated) every CA_ROBUST_PART_STEPS steps
                                         * and at each revolution's end */
    uint32_t partN;              /**< steps in part */
    CA_REAL mw[12];              /**< the same integrals of the centre model's coefficients
                                         * (m0, m1, m2 re/im: ∫m du, then ∫m·(u − 2πj) du) */
    CA_REAL mwPrev[12];          /**< mw of the previous revolution */
    CA_REAL cotAlpha0;           /**< cot of the initial nutation */
    CA_REAL wx0;                 /**< ωx over the first block (rad/s) */
    CA_REAL startPrecession;     /**< Σ Δδ1 over the first block's steps (rad) */
    CA_REAL startX;              /**< Σ ∫ωx dt over them (rad) */
    uint32_t startSteps;         /**< steps summed there */
    uint32_t startBooked;        /**< 1 once the initial libration is in the model */
    CA_REAL nutationSum;         /**< this revolution's ∫δ2 du (rad²) */
    CA_REAL nutationMean;        /**< last complete revolution's mean δ2 (rad) */
    CA_REAL eqHalf[4];           /**< this revolution's ∫(δ2 − modelled libration) du and
                                         * ∫(in-phase radial rate) du, first half then second */
    CA_REAL nutationEnd;         /**< equilibrium nutation at the last revolution's end,
                                         * extrapolated from its two halves (rad) */
    CA_REAL radialEnd;           /**< in-phase radial rate there, likewise (rad/s) */
    CA_REAL noiseVar;            /**< radial-rate noise variance per sample ((rad/s)²) */
    CA_REAL elapsedS;            /**< time since the first sample (s) */
    CA_REAL m0Re;                /**< centre model in nutation units (rad) */
    CA_REAL m0Im;                /**< imaginary part of m0 (rad) */
    CA_REAL m1Re;                /**< real part of m1 (rad) */
    CA_REAL m1Im;                /**< imaginary part of m1 (rad) */
    CA_REAL m2Re;                /**< real part of m2 (rad) */
    CA_REAL m2Im;                /**< imaginary part of m2 (rad) */
    CA_REAL kCentre;             /**< centre estimates (last, previous) */
    CA_REAL kCentrePrev;         /**< the previous centre estimate (fraction) */
    CA_REAL centreResidK;        /**< unexplained part of the last centre, in k */
    CA_REAL centreSigma;         /**< its standard deviation: the attitude random walk and
                                         * the unexplained part, in quadrature (fraction) */
    uint32_t centreCount;        /**< centre estimates made */
    uint32_t centreTrusted;      /**< 1 once a centre estimate passed its checks */
    CA_REAL kCentreTrusted;      /**< the last centre estimate that passed them */
    CA_REAL centreTrustedSigma;  /**< its standard deviation */
    uint32_t centreFrozen;       /**< 1 once centreRevolutions trusted estimates were made */
    uint32_t centreTrustedCount; /**< trusted centre estimates made */
    CA_REAL kApplied;            /**< k̂ fed back: ωx/(1 + k̂) */
    CA_REAL alpha0;              /**< the initial nutation (rad) */
    /* last: a restart of the estimators (ConeattSetCorrection into ROBUST) clears every field
     * above (but the block length), keeps the step constants and the settings and
     * re-initialises the prefilter from its own kept settings */
    CA_REAL stepS;                            /**< one RK4 step, 2/fs (s) */
    CA_REAL lpGain;                           /**< |ω_r| low-pass gain per step, min(1,
                                               * stepS/radialLowPassS) */
    CA_NAME(ConeattRobustSettings) settings;  /**< settings.robust, kept for the estimator */
    CA_NAME(ConeattPrefilterState) prefilter; /**< usePrefilter == 1 only */
} CA_NAME(ConeattRobustState);

/** Robust-mode read-out (ConeattGetRobustEstimate). */
typedef struct {
    CA_REAL kApplied;           /**< k̂ fed back now (fraction) */
    CA_REAL kVariance;          /**< its variance where known (static source), else the
                                         * square of the centre's unexplained part; −1 if none */
    CA_REAL kStatic;            /**< static-cone estimate (fraction; 0 until 2 blocks) */
    CA_REAL kStaticSigma;       /**< its standard deviation (fraction; −1 until 2 blocks) */
    CA_REAL kCentre;            /**< last cone-centre estimate (fraction; 0 until 1 rev) */
    CA_REAL centreResidK;       /**< its unexplained part (fraction) */
    ConeattRobustGate gate;     /**< state of the static-cone gate */
    ConeattRobustSource source; /**< which estimate is fed back */
    uint32_t blocksCommitted;   /**< static blocks committed after the first */
    uint32_t centreEstimates;   /**< centre estimates made (one per precession revolution) */
    CA_REAL radialOffsetY;      /**< radial offsets removed by the prefilter (rad/s); 0
                                         * while no prefilter runs */
    CA_REAL
    radialOffsetZ; /**< radial offset of the z axis removed by the prefilter (rad/s); 0 while no prefilter runs */
} CA_NAME(ConeattRobustEstimate);

/** The state. Caller-allocated; treat the fields as private. Only what an update or a getter reads
 * lives here: the settings are checked and turned into the derived values below by Initialise
 * (sampleRateHz → the step constants, the nutations → their sine/cotangent, the initial attitude
 * → the angles) and not kept. Every real is checked for NaN/Inf on every call. */
typedef struct {
    uint32_t guard;                       /**< set by Initialise; detects misuse */
    uint32_t samplesInStep;               /**< 0: no sample yet; 1: have k; 2: have k, k+1 */
    uint32_t sampleIndex;                 /**< index of the attitude (sample k) */
    uint32_t correctionSkips;             /**< steps whose radial phase was unobservable
                                                     * (stops at UINT32_MAX) */
    ConeattCorrection correction;         /**< the mode of the step in progress */
    ConeattCorrection nextCorrection;     /**< the mode from the next step boundary on
                                                     * (ConeattSetCorrection) */
    uint32_t radialPhaseKSet;             /**< 1: radialPhaseK belongs to sampleK */
    CA_REAL stepSixthHi;                  /**< h/6 = 1/(3 fs) as an unevaluated sum (s): head */
    CA_REAL stepSixthLo;                  /**< and tail (s) */
    CA_REAL sampleIntervalS;              /**< 1/fs (s) */
    CA_REAL cotReferenceNutation;         /**< 1/tan of settings.referenceNutationRad (eq. 22) */
    CA_REAL sinNutationLimit;             /**< sin of settings.nutationLimitRad */
    CA_REAL minRadialRateSq;              /**< settings.minRadialRateRadps² ((rad/s)²; capped
                                                     * at 1e30, far above any accepted rate²) */
    CA_REAL maxRateRadps;                 /**< settings.maxRateRadps (rad/s) */
    CA_NAME(ConeattAngle) precession;     /**< δ1 */
    CA_REAL nutation;                     /**< δ2 (rad) */
    CA_NAME(ConeattAngle) spin;           /**< δ3 */
    CA_NAME(ConeattAngle) rollCorrection; /**< Σ Δε applied to δ3 so far, eqs. (25)–(26) */
    CA_NAME(ConeattVector3) sampleK;      /**< sample k: start of the current RK4 step */
    CA_NAME(ConeattVector3) sampleMid;    /**< sample k+1 */
    CA_REAL radialPhaseK;                 /**< eq. (15) at sample k, from the previous step */
    /* last: the M4F state check reads the reals above as runs of consecutive words */
    CA_NAME(ConeattRobustState) * robust; /**< the attached robust estimator state
                                           * (ConeattInitialiseRobust); NULL: none, and the
                                           * mode cannot be ROBUST */
} CA_NAME(ConeattState);
