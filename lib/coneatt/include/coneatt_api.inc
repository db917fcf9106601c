/*
 * coneatt_api.inc — declarations of one precision twin. Included by coneatt.h only, with
 * CONEATT_REAL (float or double) and CONEATT_NAME(name) (appends _f32 or _f64) defined.
 * No include guard on purpose: it is included once per precision.
 */

/* A body-frame vector, e.g. gyro rates (rad/s). x = longitudinal axis, y and z radial. */
typedef struct {
    CONEATT_REAL x;
    CONEATT_REAL y;
    CONEATT_REAL z;
} CONEATT_NAME(ConeattVector3);

/* Cone angles (rad) or their rates (rad/s): δ1 precession, δ2 nutation, δ3 spin. */
typedef struct {
    CONEATT_REAL precession;
    CONEATT_REAL nutation;
    CONEATT_REAL spin;
} CONEATT_NAME(ConeattCone);

/* Robust mode (correction = CONEATT_CORRECTION_ROBUST): every threshold of the estimator, with
 * its unit. k is the longitudinal gyro's scale error (measured ωx = (1 + k)·true ωx, a fraction).
 * Defaults in coneattSettingsDefault, chosen from the physics in docs/ROBUST.md, not per case. */
typedef struct {
    CONEATT_REAL blockS;                /* static estimator block length (s), [1e-3, 10]; default
                                         * 0.05. A block is committed only if it passes the gate,
                                         * else rolled back and the estimate frozen */
    CONEATT_REAL gateSigmas;            /* gate thresholds in standard deviations of the measured
                                         * radial-rate noise (σ from first differences) (1),
                                         * [1, 100]; default 5 */
    CONEATT_REAL gateDriftK;            /* drift of |ω_r| allowed beyond noise, as the bias in k it
                                         * would cause if it were a nutation change (fraction),
                                         * [0, 1]; default 2e-7 */
    CONEATT_REAL acceptRelSigma;        /* the static k̂ is fed back once its standard deviation is
                                         * below this fraction of |k̂| (1), (0, 1]; default 0.1 */
    CONEATT_REAL maxScaleError;         /* |k̂| above this is never fed back (fraction), (0, 0.5];
                                         * default 0.02 */
    CONEATT_REAL centreResidRel;        /* centre estimate trusted if the part of the measured centre
                                         * the model cannot explain, in k, is below
                                         * centreResidRel·|k̂c| + centreResidAbs: relative part (1),
                                         * [0, 10]; default 0.25 */
    CONEATT_REAL centreResidAbs;        /* absolute part of that bound (fraction), [0, 1]; default
                                         * 5e-7 */
    CONEATT_REAL centreAgreeRel;        /* two consecutive centre estimates must agree within
                                         * centreAgreeRel·|k̂c| + centreResidAbs (1), [0, 10];
                                         * default 0.2 */
    CONEATT_REAL radialLowPassS;        /* time constant of the |ω_r| low-pass used by the centre
                                         * model (s), [1e-4, 10]; default 0.01 */
    CONEATT_REAL maxRateShare;          /* a k̂ is never fed back if |k̂·ωx| exceeds this share of
                                         * the coning part of the radial phase rate, |Ω cos α|:
                                         * beyond it the library's cone turns over (1), (0, 1];
                                         * default 0.25 */
    CONEATT_REAL centreSigmas;          /* a centre estimate is trusted only if |k̂c| exceeds this
                                         * many standard deviations of the attitude random walk
                                         * the radial-rate noise causes by then (1), [0, 100];
                                         * default 3 */
    uint32_t centreRevolutions;         /* trusted centre estimates after which k̂c is frozen: the
                                         * centre's information is the start transient, the
                                         * random walk only grows (count), [1, 1000]; default 4 */
} CONEATT_NAME(ConeattRobustSettings);

typedef struct {
    CONEATT_REAL sampleRateHz;          /* gyro sample rate fs (Hz), finite, > 0 */
    CONEATT_NAME(ConeattCone) initial;  /* cone attitude at the first sample (rad) */
    ConeattCorrection correction;       /* NONE or PAPER */
    CONEATT_REAL referenceNutationRad;  /* δ2 used in tan δ2 of eq. (22) (rad). The correction rests
                                         * on the static cone of eq. (14): give the initial nutation
                                         * here, not a live estimate (the live δ2 makes the loop drift) */
    CONEATT_REAL nutationLimitRad;      /* sin δ2 must stay >= sin(limit): below it precession is
                                         * undefined. (0, π/4] */
    CONEATT_REAL minRadialRateRadps;    /* radial rate |(ωy, ωz)| below which the radial phase
                                         * (eq. 15) is not observable and the correction of that
                                         * step is skipped (counted) (rad/s), >= 0 */
    CONEATT_REAL maxRateRadps;          /* inputs with |ω| above this are rejected (rad/s), > 0 */
    CONEATT_NAME(ConeattRobustSettings) robust; /* used only when correction == ROBUST */
} CONEATT_NAME(ConeattSettings);

/* Defaults: fs = 1000 Hz; δ1 = 0, δ2 = 5°, δ3 = 0; correction PAPER with reference nutation 5°;
 * nutation limit 0.05° (sin = 8.7e-4); min radial rate 1e-3 rad/s; max rate 2000 rad/s
 * (≈ 114,600 °/s, above the ±100,000 °/s frame range). */
extern const CONEATT_NAME(ConeattSettings) CONEATT_NAME(coneattSettingsDefault);

/* An angle that grows without bound (total roll, total precession), kept as whole revolutions plus
 * a wrapped part [-π, π) with a compensation term, so float32 keeps its resolution for minutes at
 * hundreds of rev/s. Value = 2π·revolutions + angle + angleLow. */
typedef struct {
    int32_t revolutions;
    CONEATT_REAL angle;     /* rad, in [-π, π) */
    CONEATT_REAL angleLow;  /* rad, rounding-error compensation, |angleLow| <= ulp(angle) */
} CONEATT_NAME(ConeattAngle);

/* The reported attitude. */
typedef struct {
    uint32_t sampleIndex;                 /* index (from 0) of the sample this attitude belongs to */
    CONEATT_NAME(ConeattAngle) precession;/* δ1 (total, with revolutions) */
    CONEATT_REAL nutation;                /* δ2 (rad) */
    CONEATT_NAME(ConeattAngle) spin;      /* δ3: total roll (with revolutions) */
} CONEATT_NAME(ConeattAttitude);

/* Robust-mode estimator state (inside ConeattState; private). Complex numbers as re/im pairs. */
typedef struct {
    /* static-cone estimator: blocks of the paper's innovation E = Σ Δε (eqs. 16, 22, 25) against
     * X = ∫ωx dt, committed while |ω_r| stays static */
    uint32_t gate;                      /* ConeattRobustGate */
    uint32_t source;                    /* ConeattRobustSource */
    uint32_t blockSteps;                /* steps per block */
    uint32_t blockN;                    /* steps in the current block */
    uint32_t blocksCommitted;           /* blocks committed after block 0 */
    CONEATT_REAL eLocal, xLocal;        /* E, X since the current block began (rad) */
    CONEATT_REAL sumE, sumX;            /* Σ over the block's steps of eLocal, xLocal (rad) */
    CONEATT_REAL sumXX, sumXE;          /* Σ xLocal², Σ xLocal·eLocal (rad²): the block's slope */
    CONEATT_REAL kRef, kRefVar;         /* slope of the last committed block and its variance */
    CONEATT_REAL sumR, sumR2, sumDR2;   /* Σ(R − R0), Σ(R − R0)², Σ(ΔR)² of the block (rad/s) */
    CONEATT_REAL radialPrev;            /* R = |ω_r| of the previous step (rad/s); < 0: none */
    CONEATT_REAL spanEHi, spanELo;      /* E from block 0's start to the current block's (rad) */
    CONEATT_REAL spanXHi, spanXLo;      /* X likewise (rad) */
    CONEATT_REAL meanE0, meanX0;        /* block 0 means (rad) */
    CONEATT_REAL radial0;               /* block 0 mean of |ω_r| (rad/s) */
    CONEATT_REAL noiseVar0;             /* block 0 variance of the radial-rate noise ((rad/s)²) */
    uint32_t n0;                        /* steps in block 0 */
    CONEATT_REAL kStatic, kStaticSigma; /* static estimate of k and its standard deviation */
    /* cone-centre estimator: the estimated body-axis trace p = sin δ2·e^{iδ1} circles a centre
     * offset from the reference axis by a known function of k (libration from the start and
     * from every change of k̂, booked in m0 + m1 k + m2 k²) */
    CONEATT_REAL cosP0, sinP0;          /* e^{iδ1(0)} */
    CONEATT_REAL precessionSign;        /* sign of δ1' (1 or −1; 0: not known yet) */
    CONEATT_REAL radialLp;              /* |ω_r| low-pass (rad/s) */
    CONEATT_REAL phase;                 /* precession travelled since start, |δ1 − δ1(0)| (rad) */
    uint32_t revolution;                /* index of the revolution being accumulated */
    CONEATT_REAL pRe, pIm;              /* p at the previous step */
    CONEATT_REAL aRe, aIm, bRe, bIm;    /* this revolution: ∫p du, ∫p·(u − 2πj) du */
    CONEATT_REAL bPrevRe, bPrevIm;      /* the previous revolution's ∫p·(u − 2πj) du */
    CONEATT_REAL accLow[4];             /* compensation terms of aRe, aIm, bRe, bIm (Kahan) */
    CONEATT_REAL mwLow[12];             /* compensation terms of mw */
    CONEATT_REAL mw[12], mwPrev[12];    /* the same integrals of the centre model's coefficients
                                         * (m0, m1, m2 re/im: ∫m du, then ∫m·(u − 2πj) du) */
    CONEATT_REAL cotAlpha0;             /* cot of the initial nutation */
    CONEATT_REAL wx0;                   /* ωx over the first block (rad/s) */
    CONEATT_REAL startPrecession;       /* Σ Δδ1 over the first block's steps (rad) */
    CONEATT_REAL startX;                /* Σ ∫ωx dt over them (rad) */
    uint32_t startSteps;                /* steps summed there */
    uint32_t startBooked;               /* 1 once the initial libration is in the model */
    CONEATT_REAL nutationSum;           /* this revolution's ∫δ2 du (rad²) */
    CONEATT_REAL nutationMean;          /* last complete revolution's mean δ2 (rad) */
    CONEATT_REAL eqHalf[4];             /* this revolution's ∫(δ2 − modelled libration) du and
                                         * ∫(in-phase radial rate) du, first half then second */
    CONEATT_REAL nutationEnd;           /* equilibrium nutation at the last revolution's end,
                                         * extrapolated from its two halves (rad) */
    CONEATT_REAL radialEnd;             /* in-phase radial rate there, likewise (rad/s) */
    CONEATT_REAL noiseVar;              /* radial-rate noise variance per sample ((rad/s)²) */
    CONEATT_REAL elapsedS;              /* time since the first sample (s) */
    CONEATT_REAL m0Re, m0Im, m1Re, m1Im, m2Re, m2Im; /* centre model in nutation units (rad) */
    CONEATT_REAL kCentre, kCentrePrev;  /* centre estimates (last, previous) */
    CONEATT_REAL centreResidK;          /* unexplained part of the last centre, in k */
    uint32_t centreCount;               /* centre estimates made */
    uint32_t centreTrusted;             /* 1 if the last centre estimate passed its checks */
    uint32_t centreFrozen;              /* 1 once centreRevolutions trusted estimates were made */
    uint32_t centreTrustedCount;        /* trusted centre estimates made */
    CONEATT_REAL kApplied;              /* k̂ fed back: ωx/(1 + k̂) */
} CONEATT_NAME(ConeattRobustState);

/* Robust-mode read-out (ConeattGetRobustEstimate). */
typedef struct {
    CONEATT_REAL kApplied;              /* k̂ fed back now (fraction) */
    CONEATT_REAL kVariance;             /* its variance where known (static source), else the
                                         * square of the centre's unexplained part; −1 if none */
    CONEATT_REAL kStatic;               /* static-cone estimate (fraction; 0 until 2 blocks) */
    CONEATT_REAL kStaticSigma;          /* its standard deviation (fraction; −1 until 2 blocks) */
    CONEATT_REAL kCentre;               /* last cone-centre estimate (fraction; 0 until 1 rev) */
    CONEATT_REAL centreResidK;          /* its unexplained part (fraction) */
    ConeattRobustGate gate;
    ConeattRobustSource source;
    uint32_t blocksCommitted;           /* static blocks committed after the first */
    uint32_t centreEstimates;           /* centre estimates made (one per precession revolution) */
    CONEATT_REAL radialOffsetY;         /* radial offsets removed by the prefilter (rad/s); 0
                                         * while no prefilter runs */
    CONEATT_REAL radialOffsetZ;
} CONEATT_NAME(ConeattRobustEstimate);

/* The state. Caller-allocated; treat the fields as private. */
typedef struct {
    uint32_t guard;                                 /* set by Initialise; detects misuse */
    CONEATT_NAME(ConeattSettings) settings;
    CONEATT_REAL stepSixthHi, stepSixthLo;          /* h/6 = 1/(3 fs) as an unevaluated sum (s) */
    CONEATT_REAL sampleIntervalS;                   /* 1/fs (s) */
    CONEATT_REAL cotReferenceNutation;              /* 1/tan of referenceNutationRad (eq. 22) */
    CONEATT_REAL sinNutationLimit;                  /* sin of nutationLimitRad */
    CONEATT_NAME(ConeattAngle) precession;          /* δ1 */
    CONEATT_REAL nutation;                          /* δ2 (rad) */
    CONEATT_NAME(ConeattAngle) spin;                /* δ3 */
    CONEATT_NAME(ConeattVector3) sampleK;           /* sample k: start of the current RK4 step */
    CONEATT_NAME(ConeattVector3) sampleMid;         /* sample k+1 */
    uint32_t samplesInStep;                         /* 0: no sample yet; 1: have k; 2: have k, k+1 */
    uint32_t sampleIndex;                           /* index of the attitude (sample k) */
    CONEATT_NAME(ConeattAngle) rollCorrection;      /* Σ Δε applied to δ3 so far, eqs. (25)–(26) */
    uint32_t correctionSkips;                       /* steps whose radial phase was unobservable */
    CONEATT_NAME(ConeattRobustState) robust;        /* correction == ROBUST only */
} CONEATT_NAME(ConeattState);

/* Checks the settings and sets the state to the initial attitude. On error the state is not
 * touched. */
ConeattStatus CONEATT_NAME(ConeattInitialise)(CONEATT_NAME(ConeattState) *state,
                                              const CONEATT_NAME(ConeattSettings) *settings);

/* Feeds one gyro sample (body rates, rad/s). Every second sample completes an RK4 step of 2/fs and
 * moves the attitude. Returns CONEATT_OK, or an error with the state left unchanged (the sample is
 * then not counted: the caller decides how to fill the gap). */
ConeattStatus CONEATT_NAME(ConeattUpdate)(CONEATT_NAME(ConeattState) *state,
                                          const CONEATT_NAME(ConeattVector3) *rates);

/* Copies the current attitude out. */
ConeattStatus CONEATT_NAME(ConeattGetAttitude)(const CONEATT_NAME(ConeattState) *state,
                                               CONEATT_NAME(ConeattAttitude) *attitude);

/* Total roll correction applied so far (Σ Δε, eq. 25) and the count of skipped correction steps. */
ConeattStatus CONEATT_NAME(ConeattGetRollCorrection)(const CONEATT_NAME(ConeattState) *state,
                                                     CONEATT_NAME(ConeattAngle) *correction,
                                                     uint32_t *skippedSteps);

/* Robust mode: the estimator's read-out (k̂ fed back, the static and centre estimates, gate,
 * source). CONEATT_ERR_INVALID_SETTINGS when the state's correction is not ROBUST. */
ConeattStatus CONEATT_NAME(ConeattGetRobustEstimate)(const CONEATT_NAME(ConeattState) *state,
                                                     CONEATT_NAME(ConeattRobustEstimate) *estimate);

/* Eq. (3): body rates from the cone attitude and its rates. Pure function. */
ConeattStatus CONEATT_NAME(ConeattBodyRatesFromCone)(const CONEATT_NAME(ConeattCone) *angles,
                                                     const CONEATT_NAME(ConeattCone) *coneRates,
                                                     CONEATT_NAME(ConeattVector3) *bodyRates);

/* Eq. (4): cone-attitude rates from body rates. Fails with CONEATT_ERR_SINGULAR_NUTATION when
 * |sin δ2| < sinNutationLimit (pass e.g. sin of the settings' limit); output untouched then. */
ConeattStatus CONEATT_NAME(ConeattConeRatesFromBody)(const CONEATT_NAME(ConeattCone) *angles,
                                                     const CONEATT_NAME(ConeattVector3) *bodyRates,
                                                     CONEATT_REAL sinNutationLimit,
                                                     CONEATT_NAME(ConeattCone) *coneRates);

/* Total value of a ConeattAngle in rad, in double (host/test use; on the target this pulls in
 * soft-double arithmetic, so firmware uses the fields). */
double CONEATT_NAME(ConeattAngleToDouble)(const CONEATT_NAME(ConeattAngle) *angle);
