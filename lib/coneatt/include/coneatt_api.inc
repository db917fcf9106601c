/*
 * coneatt_api.inc — declarations of one precision twin. Included by coneatt.h only, with
 * CONEATT_REAL (float or double) and CONEATT_NAME(name) (appends _f32 or _f64) defined.
 * No include guard on purpose: it is included once per precision.
 */

/* The measurement pre-processing's types (its functions: coneatt_prefilter.h). */
#include "coneatt_prefilter_types.inc"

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
