/*
 * coneatt_api.inc — the types of one precision twin. Included by coneatt.h only, once per
 * precision, with the twin vocabulary of coneatt_twin.h (CA_REAL, CA_NAME) set for it. The
 * functions are declared in coneatt.h, written out per twin. No include guard on purpose.
 */

/* The measurement pre-processing's types (its functions: coneatt_prefilter.h). */
#include "coneatt_prefilter_types.inc"

/* A body-frame vector, e.g. gyro rates (rad/s). x = longitudinal axis, y and z radial. */
typedef struct {
    CA_REAL x;
    CA_REAL y;
    CA_REAL z;
} CA_NAME(ConeattVector3);

/* Cone angles (rad) or their rates (rad/s): δ1 precession, δ2 nutation, δ3 spin. */
typedef struct {
    CA_REAL precession;
    CA_REAL nutation;
    CA_REAL spin;
} CA_NAME(ConeattCone);

typedef struct {
    CA_REAL sampleRateHz;          /* gyro sample rate fs (Hz), in [1, 1e6] */
    CA_NAME(ConeattCone) initial;  /* cone attitude at the first sample (rad): |δ1|, |δ3| <= 1e6,
                                    * δ2 in (0, π) with sin δ2 >= sin(nutationLimitRad) */
    ConeattCorrection correction;       /* NONE or PAPER */
    CA_REAL referenceNutationRad;  /* δ2 used in tan δ2 of eq. (22) (rad). The correction rests
                                         * on the static cone of eq. (14): give the initial nutation
                                         * here, not a live estimate (the live δ2 makes the loop drift);
                                         * in (0, π) with sin δ2 >= sin(nutationLimitRad) */
    CA_REAL nutationLimitRad;      /* sin δ2 must stay >= sin(limit): below it precession is
                                         * undefined. (0, π/4] */
    CA_REAL minRadialRateRadps;    /* radial rate |(ωy, ωz)| below which the radial phase
                                         * (eq. 15) is not observable and the correction of that
                                         * step is skipped (counted) (rad/s), >= 0 */
    CA_REAL maxRateRadps;          /* inputs with |ω| above this are rejected (rad/s), > 0 */
} CA_NAME(ConeattSettings);

/* An angle that grows without bound (total roll, total precession), kept as whole revolutions plus
 * a wrapped part [-π, π) with a compensation term, so float32 keeps its resolution for minutes at
 * hundreds of rev/s. Value = 2π·revolutions + angle + angleLow. */
typedef struct {
    int32_t revolutions;
    CA_REAL angle;     /* rad, in [-π, π) */
    CA_REAL angleLow;  /* rad, rounding-error compensation, |angleLow| <= ulp(angle) */
} CA_NAME(ConeattAngle);

/* The reported attitude. */
typedef struct {
    uint32_t sampleIndex;                 /* index (from 0) of the sample this attitude belongs to */
    CA_NAME(ConeattAngle) precession;/* δ1 (total, with revolutions) */
    CA_REAL nutation;                /* δ2 (rad) */
    CA_NAME(ConeattAngle) spin;      /* δ3: total roll (with revolutions) */
} CA_NAME(ConeattAttitude);

/* The state. Caller-allocated; treat the fields as private. Only what an update or a getter reads
 * lives here: the settings are checked and turned into the derived values below by Initialise
 * (sampleRateHz → the step constants, the nutations → their sine/cotangent, the initial attitude
 * → the angles) and not kept. Every real is checked for NaN/Inf on every call. */
typedef struct {
    uint32_t guard;                                 /* set by Initialise; detects misuse */
    uint32_t samplesInStep;                         /* 0: no sample yet; 1: have k; 2: have k, k+1 */
    uint32_t sampleIndex;                           /* index of the attitude (sample k) */
    uint32_t correctionSkips;                       /* steps whose radial phase was unobservable
                                                     * (stops at UINT32_MAX) */
    ConeattCorrection correction;                   /* the mode of the step in progress */
    ConeattCorrection nextCorrection;               /* the mode from the next step boundary on
                                                     * (ConeattSetCorrection) */
    uint32_t radialPhaseKSet;                       /* 1: radialPhaseK belongs to sampleK */
    CA_REAL stepSixthHi, stepSixthLo;          /* h/6 = 1/(3 fs) as an unevaluated sum (s) */
    CA_REAL sampleIntervalS;                   /* 1/fs (s) */
    CA_REAL cotReferenceNutation;              /* 1/tan of settings.referenceNutationRad (eq. 22) */
    CA_REAL sinNutationLimit;                  /* sin of settings.nutationLimitRad */
    CA_REAL minRadialRateSq;                   /* settings.minRadialRateRadps² ((rad/s)²; capped
                                                     * at 1e30, far above any accepted rate²) */
    CA_REAL maxRateRadps;                      /* settings.maxRateRadps (rad/s) */
    CA_NAME(ConeattAngle) precession;          /* δ1 */
    CA_REAL nutation;                          /* δ2 (rad) */
    CA_NAME(ConeattAngle) spin;                /* δ3 */
    CA_NAME(ConeattAngle) rollCorrection;      /* Σ Δε applied to δ3 so far, eqs. (25)–(26) */
    CA_NAME(ConeattVector3) sampleK;           /* sample k: start of the current RK4 step */
    CA_NAME(ConeattVector3) sampleMid;         /* sample k+1 */
    CA_REAL radialPhaseK;                      /* eq. (15) at sample k, from the previous step */
} CA_NAME(ConeattState);

