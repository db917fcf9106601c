/*
 * coneatt_q31.h — the fixed-point twin `_q31` of the coneatt library: the same RK4 cone-attitude
 * update (h = 2/fs over samples k, k+1, k+2) and the same radial-gyro roll correction (paper eqs.
 * 15–26), in integer arithmetic only: no float, no double, no libm in lib/coneatt/src/coneatt_q31*.c
 * (`make q31-check` verifies it with nm on the Cortex-M0/M3/M4F objects). For FPU-less parts
 * (Cortex-M0/M0+/M3). Included by coneatt.h; may also be included on its own.
 *
 * Same structure and error contract as the float twins: caller-allocated state, a settings struct
 * with a default constant, one status enum (ConeattStatus); every error leaves the state exactly as
 * it was; bad settings are refused; NaN cannot occur, overflow can: every intermediate that could
 * leave its format is checked and the sample refused with CONEATT_ERR_INPUT_RANGE, never wrapped.
 * Correction modes: CONEATT_CORRECTION_NONE and CONEATT_CORRECTION_PAPER (the modes that existed
 * when this twin was written; any other value is refused as invalid settings).
 *
 * Formats (the full table of every variable is in lib/coneatt/src/coneatt_q31.c, "Q formats"):
 *   rate     int32, Q20 rad/s (CONEATT_Q31_RATE_ONE = 1 rad/s): range ±2048 rad/s (±117,340 °/s),
 *            resolution 2^-20 rad/s = 9.5e-7 rad/s = 5.5e-5 °/s (the CAN frame's LSB is 1e-3 °/s)
 *   angle    uint32 binary angle: 2^32 = one turn (wraps exactly), LSB 8.4e-8 °
 *   total    ConeattAngle_q31: revolutions (int32) + angle (uint32, 2^-32 turn) + angleLow
 *            (uint16, 2^-48 turn: the sub-LSB part the integration carries, so rounding does not
 *            build up over millions of steps)
 *   sin/cos  int32 Q30 (1.0 = 2^30)
 *
 * Conversions to and from SI units (double) for hosts and tests: ConeattQ31RateFromRadps etc.,
 * declared below when CONEATT_ENABLE_F64 is defined (host builds); they are in coneatt_q31_si.c,
 * which is not part of the integer-only twin and not needed on the target.
 */
#ifndef CONEATT_Q31_H
#define CONEATT_Q31_H

#include <stdint.h>

#include "coneatt.h"

#define CONEATT_Q31_RATE_FRAC_BITS 20
#define CONEATT_Q31_RATE_ONE       ((int32_t)1048576) /* 1 rad/s = 2^CONEATT_Q31_RATE_FRAC_BITS */
#define CONEATT_Q31_TRIG_ONE       ((int32_t)1073741824) /* 1.0 in Q30 = 2^30 */
#define CONEATT_Q31_QUARTER_TURN   UINT32_C(0x40000000)  /* 90° as a binary angle */

/** A body-frame vector of rates, int32 Q20 rad/s. x = longitudinal axis, y and z radial. */
typedef struct {
    int32_t x; /**< longitudinal rate ωx (Q20 rad/s) */
    int32_t y; /**< radial rate ωy (Q20 rad/s) */
    int32_t z; /**< radial rate ωz (Q20 rad/s) */
} ConeattVector3_q31;

/** Cone angles as binary angles (uint32, 2^32 = one turn). */
typedef struct {
    uint32_t precession; /**< δ1 (binary angle) */
    uint32_t nutation;   /**< δ2 (binary angle) */
    uint32_t spin;       /**< δ3 (binary angle) */
} ConeattCone_q31;

/** Cone-attitude rates, int32 Q20 rad/s (the float twins use ConeattCone for both; here angles and
 * rates have different types). */
typedef struct {
    int32_t precession; /**< δ1' (Q20 rad/s) */
    int32_t nutation;   /**< δ2' (Q20 rad/s) */
    int32_t spin;       /**< δ3' (Q20 rad/s) */
} ConeattConeRates_q31;

/** Settings of the q31 twin (start from coneattSettingsDefault_q31). */
typedef struct {
    uint32_t sampleRateHz;        /**< gyro sample rate fs (Hz), a whole number in [1, 1,000,000] */
    ConeattCone_q31 initial;      /**< cone attitude at the first sample (binary angles) */
    ConeattCorrection correction; /**< CONEATT_CORRECTION_NONE or CONEATT_CORRECTION_PAPER */
    uint32_t referenceNutation;   /**< δ2 of eq. (22), binary angle: give the initial nutation */
    uint32_t nutationLimit; /**< sin δ2 must stay >= sin(limit); (0, 45°] as a binary angle */
    int32_t minRadialRate;  /**< Q20 rad/s, >= 0: below it the radial phase is not
                                     * observable and the correction of that step is skipped */
    int32_t maxRate;        /**< Q20 rad/s, > 0: inputs with |ω| above it are rejected */
} ConeattSettings_q31;

/** Defaults, the float twins' defaults in these formats: fs = 1000 Hz; δ1 = 0, δ2 = 5°, δ3 = 0;
 * PAPER with reference nutation 5°; nutation limit 0.05°; min radial rate 1e-3 rad/s; max rate
 * 2000 rad/s. */
extern const ConeattSettings_q31 coneattSettingsDefault_q31;

/** An angle that grows without bound. Value in turns = revolutions + angle·2^-32 + angleLow·2^-48. */
typedef struct {
    int32_t revolutions; /**< whole turns */
    uint32_t angle;      /**< the wrapped part, 2^-32 turn */
    uint16_t angleLow;   /**< below the wrapped part, 2^-48 turn */
} ConeattAngle_q31;

/** The reported attitude. */
typedef struct {
    uint32_t sampleIndex;        /**< index (from 0) of the sample this attitude belongs to */
    ConeattAngle_q31 precession; /**< δ1 total */
    uint32_t nutation;           /**< δ2, binary angle (2^-32 turn; the low part dropped) */
    ConeattAngle_q31 spin;       /**< δ3 total roll */
} ConeattAttitude_q31;

/** The state (124 bytes). Caller-allocated; treat the fields as private. */
typedef struct {
    uint32_t guard;              /**< set by ConeattInitialise_q31; detects misuse */
    uint8_t correction;          /**< ConeattCorrection */
    uint8_t samplesInStep;       /**< 0, 1 or 2 samples of the current step */
    uint8_t stepShift;           /**< h/6 per Q20 unit in 2^-48 turn = stepMant·2^-stepShift */
    uint8_t corrShift;           /**< Δε (2^-48 turn) to Δε/h (Q20) = corrMant·2^-corrShift */
    uint32_t cachePhase;         /**< sample k's radial phase (binary angle), when cacheValid */
    int32_t cacheLessX;          /**< sample k's Sum 2 integrand less ωx (Q20), when cacheValid */
    int32_t maxRate;             /**< settings.maxRate (Q20 rad/s) */
    int32_t minRadialRate;       /**< settings.minRadialRate (Q20 rad/s) */
    int32_t sinNutationLimit;    /**< sin of settings.nutationLimit (Q30) */
    uint32_t stepMant;           /**< mantissa of the h/6 constant, [2^31, 2^32) */
    uint32_t corrMant;           /**< mantissa of the Δε/h constant, [2^31, 2^32) */
    uint32_t halfMant;           /**< h/2 per Q20 unit in binary angle = halfMant·2^-halfShift */
    uint32_t cotMant;            /**< |cot(reference nutation)| = cotMant·2^-cotShift */
    uint8_t cotShift;            /**< exponent of cotMant */
    uint8_t cotNegative;         /**< 1: reference nutation above 90° (cot < 0) */
    uint8_t cacheValid;          /**< 1: cachePhase and cacheLessX were computed from sampleK */
    uint8_t halfShift;           /**< exponent of halfMant */
    uint16_t nutationLow;        /**< δ2 below `nutation`, 2^-48 turn */
    uint32_t nutation;           /**< δ2, 2^-32 turn */
    ConeattAngle_q31 precession; /**< δ1 */
    ConeattAngle_q31 spin;       /**< δ3 */
    ConeattAngle_q31 rollCorrection; /**< Σ Δε applied to δ3 so far, eqs. (25)–(26) */
    ConeattVector3_q31 sampleK;      /**< sample k: start of the current RK4 step */
    ConeattVector3_q31 sampleMid;    /**< sample k+1 */
    uint32_t sampleIndex;            /**< index of the attitude (sample k) */
    uint32_t correctionSkips;        /**< steps whose radial phase was unobservable */
} ConeattState_q31;

/** Checks the settings and sets the state to the initial attitude; on error the state is not
 * touched.
 * @param state    caller-allocated state
 * @param settings the settings (e.g. a copy of coneattSettingsDefault_q31, edited)
 * @return CONEATT_OK, CONEATT_ERR_NULL_POINTER or CONEATT_ERR_INVALID_SETTINGS */
ConeattStatus ConeattInitialise_q31(ConeattState_q31 *state, const ConeattSettings_q31 *settings);

/** Feeds one gyro sample. Every second sample completes an RK4 step of 2/fs.
 * @param state an initialised state
 * @param rates body rates (Q20 rad/s)
 * @return CONEATT_OK, or an error with the state unchanged: CONEATT_ERR_INPUT_RANGE for |ω| >
 *         maxRate (or INT32_MIN) and for a step whose intermediate rates or angles would leave
 *         their formats; CONEATT_ERR_SINGULAR_NUTATION as the float twins;
 *         CONEATT_ERR_NOT_INITIALISED, CONEATT_ERR_NULL_POINTER. (CONEATT_ERR_NON_FINITE_INPUT
 *         cannot occur.) */
ConeattStatus ConeattUpdate_q31(ConeattState_q31 *state, const ConeattVector3_q31 *rates);

/** Copies the current attitude out.
 * @param state    an initialised state
 * @param attitude where the attitude goes
 * @return CONEATT_OK, CONEATT_ERR_NOT_INITIALISED or CONEATT_ERR_NULL_POINTER */
ConeattStatus ConeattGetAttitude_q31(const ConeattState_q31 *state, ConeattAttitude_q31 *attitude);

/** Total roll correction applied so far (Σ Δε, eq. 25) and the count of skipped correction steps.
 * @param state        an initialised state
 * @param correction   where Σ Δε goes
 * @param skippedSteps where the count of skipped correction steps goes
 * @return CONEATT_OK, CONEATT_ERR_NOT_INITIALISED or CONEATT_ERR_NULL_POINTER */
ConeattStatus ConeattGetRollCorrection_q31(const ConeattState_q31 *state,
                                           ConeattAngle_q31 *correction, uint32_t *skippedSteps);

/** Eq. (3): body rates from the cone attitude and its rates.
 * @param angles    cone attitude (binary angles)
 * @param coneRates its rates (Q20 rad/s)
 * @param bodyRates where the body rates go (untouched on error)
 * @return CONEATT_OK, CONEATT_ERR_INPUT_RANGE (a result leaves Q20) or CONEATT_ERR_NULL_POINTER */
ConeattStatus ConeattBodyRatesFromCone_q31(const ConeattCone_q31 *angles,
                                           const ConeattConeRates_q31 *coneRates,
                                           ConeattVector3_q31 *bodyRates);

/** Eq. (4): cone-attitude rates from body rates.
 * @param angles              cone attitude (binary angles)
 * @param bodyRates           body rates (Q20 rad/s)
 * @param sinNutationLimitQ30 smallest sin δ2 accepted (Q30)
 * @param coneRates           where the cone rates go (untouched on error)
 * @return CONEATT_OK, CONEATT_ERR_SINGULAR_NUTATION (sin δ2 below the limit),
 *         CONEATT_ERR_INPUT_RANGE (a rate leaves Q20) or CONEATT_ERR_NULL_POINTER */
ConeattStatus ConeattConeRatesFromBody_q31(const ConeattCone_q31 *angles,
                                           const ConeattVector3_q31 *bodyRates,
                                           int32_t sinNutationLimitQ30,
                                           ConeattConeRates_q31 *coneRates);

/* ---- the fixed-point primitives (public so they can be tested on their own) ---- */

/** sin and cos of a binary angle, Q30. Max error 1.1 LSB (1.0e-9; 1.044 measured), checked over all 2^32 angles
 * by `make q31-exhaustive` and on a dense grid by the unit test.
 * @param angle  binary angle
 * @param sinQ30 where sin goes (may be NULL)
 * @param cosQ30 where cos goes (may be NULL) */
void ConeattSinCos_q31(uint32_t angle, int32_t *sinQ30, int32_t *cosQ30);

/** atan2(y, x) as a binary angle (CORDIC, 12 iterations on 32 bits, then the residual y/x).
 * Max error 32·2^-32 turn (2.7e-6°; 10 measured), checked on a dense grid of directions and
 * magnitudes.
 * @param y any scale, common with x
 * @param x any scale, common with y
 * @return the angle of (x, y), 2^32 per turn; 0 for (0, 0) */
uint32_t ConeattAtan2_q31(int32_t y, int32_t x);

/** Correctly rounded square root.
 * @param x any value
 * @return r = round(sqrt(x)), i.e. (r - 1/2)² <= x < (r + 1/2)²; UINT32_MAX when that is 2^32 */
uint32_t ConeattSqrt_q31(uint64_t x);

/** Reciprocal of a normalised mantissa, correctly rounded (checked over all 2^31 inputs by
 * `make q31-exhaustive`, on a dense grid by the unit test).
 * @param m mantissa in [2^31, 2^32)
 * @return round(2^63 / m), in (2^31, 2^32]; UINT32_MAX for m = 2^31; 0 for m < 2^31 */
uint32_t ConeattReciprocal_q31(uint32_t m);

#if defined(CONEATT_ENABLE_F64)
/* ---- SI conversions (host/test only; coneatt_q31_si.c, uses double) ---- */
/** rad/s to Q20, rounded to nearest, saturated at ±INT32_MAX.
 * @param radps rate (rad/s)
 * @return Q20 rate (0 for NaN) */
int32_t ConeattQ31RateFromRadps(double radps);
/** Q20 to rad/s (exact).
 * @param rate Q20 rate
 * @return rate in rad/s */
double ConeattQ31RateToRadps(int32_t rate);
/** rad to binary angle, reduced modulo one turn.
 * @param rad angle (rad)
 * @return binary angle (0 for a non-finite input) */
uint32_t ConeattQ31AngleFromRad(double rad);
/** Binary angle to rad.
 * @param angle binary angle
 * @return angle in [0, 2π) */
double ConeattQ31AngleToRad(uint32_t angle);
/** Total value of an unbounded angle.
 * @param angle the angle
 * @return its value in rad (0 for NULL) */
double ConeattQ31AngleTotalRad(const ConeattAngle_q31 *angle);
/** Settings from the float64 twin's settings (the sample rate rounded to a whole number of Hz).
 * @param in  float64 settings
 * @param out where the q31 settings go
 * @return CONEATT_OK, CONEATT_ERR_INVALID_SETTINGS (a value does not fit its format) or
 *         CONEATT_ERR_NULL_POINTER */
ConeattStatus ConeattQ31SettingsFromF64(const ConeattSettings_f64 *in, ConeattSettings_q31 *out);
#endif

#endif /* CONEATT_Q31_H */
