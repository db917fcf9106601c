/**
 * @file coneatt.h
 * @brief Cone-attitude update and radial-gyro roll correction for spinning bodies.
 *
 * Method: S. Zhang, X. Li, J. Yu, "Attitude correction method of spinning bodies based on radial
 * gyroscopes", Journal of Computers 31(5), 2020 (the "paper" below).
 *
 * Cone attitude (paper, Fig. 2): δ1 precession, δ2 nutation, δ3 spin (roll). Body axes: x is the
 * longitudinal (spin) axis, y and z the radial axes. Units: rad, rad/s, s, Hz.
 *
 * Usage (caller-allocated state, no malloc, no globals, no I/O):
 *     ConeattState_f32 st;
 *     ConeattSettings_f32 cfg = coneattSettingsDefault_f32;      // then edit fields
 *     if (ConeattInitialise_f32(&st, &cfg) != CONEATT_OK) { ... }
 *     for each gyro sample: status = ConeattUpdate_f32(&st, &rates);
 *     ConeattGetAttitude_f32(&st, &att);                          // cone attitude + total roll
 *
 * The robust correction's estimator state (~870 B) is separate, so that none/paper users do not
 * carry it: allocate a ConeattRobustState_f32 beside the state and attach it with
 *     ConeattInitialiseRobust_f32(&st, &robust, &cfg);   // cfg.correction NONE, PAPER or ROBUST
 * (then ConeattSetCorrection may also switch into ROBUST later). The robust state belongs to that
 * state from then on: do not share it, and re-attach (re-initialise) a copy of the state.
 *
 * Integration: RK4 (paper eqs. 27–31) with a step of h = 2/fs over the samples k, k+1, k+2: the
 * sample k feeds K1, the middle sample k+1 feeds K2 and K3, sample k+2 feeds K4. This is the
 * classical RK4 with its (t, t+h/2, t+h) abscissae landing exactly on samples, so it keeps fourth
 * order on sampled rates without interpolating. The attitude therefore advances on every second
 * sample; ConeattGetAttitude reports the sample index it belongs to.
 *
 * Every function exists as a float32 twin (suffix _f32, for the target) and, where
 * CONEATT_ENABLE_F64 is defined (host builds), a float64 twin (_f64) compiled from the same source
 * (src/coneatt_impl.inc, once per precision by coneatt_f32.c / coneatt_f64.c). The types of a twin
 * are generated from coneatt_api.inc; every function and constant is declared below, written out
 * per twin (the compiler checks each against its definition):
 *     types      ConeattVector3, ConeattCone, ConeattSettings, ConeattAngle, ConeattAttitude,
 *                ConeattState, ConeattRobustState, ConeattRobustEstimate          (each _f32/_f64)
 *     constant   coneattSettingsDefault
 *     functions  ConeattInitialise, ConeattInitialiseRobust, ConeattUpdate, ConeattGetAttitude,
 *                ConeattGetRollCorrection, ConeattSetCorrection, ConeattGetCorrection,
 *                ConeattGetRobustEstimate,
 *                ConeattBodyRatesFromCone (eq. 3), ConeattConeRatesFromBody (eq. 4),
 *                ConeattAngleToDouble
 *     one only   ConeattStatusName, ConeattVersion, ConeattVersionString, the enums
 *                ConeattStatus and ConeattCorrection (coneatt_version.h: CONEATT_VERSION)
 * Code written once for both twins (the library, its twin tests, the fuzz harness) uses the one
 * vocabulary of coneatt_twin.h (CA_REAL, CA_NAME(name), ...); include coneatt.h first.
 * The measurement pre-processing (radial offsets, known sensor filter, rest biases): its types
 * come with this header (coneatt_prefilter_types.inc, through coneatt_api.inc), its functions
 * with coneatt_prefilter.h.
 */
#ifndef CONEATT_H
#define CONEATT_H

#include <stdbool.h>
#include <stdint.h>

#include "coneatt_version.h"

/** One status enum for the whole library. Every error leaves the state exactly as it was. */
typedef enum {
    CONEATT_OK = 0,                   /**< success */
    CONEATT_ERR_NULL_POINTER = 1,     /**< a pointer argument was NULL */
    CONEATT_ERR_NOT_INITIALISED = 2,  /**< state never initialised, or corrupted (guard word wrong,
                                         * a field out of range, NaN or ±Inf) */
    CONEATT_ERR_INVALID_SETTINGS = 3, /**< a settings field out of range or non-finite, or a derived
                                         * value (e.g. cot of the reference nutation) overflows */
    CONEATT_ERR_NON_FINITE_INPUT = 4, /**< a rate was NaN or ±Inf: sample dropped */
    CONEATT_ERR_SINGULAR_NUTATION = 5, /**< sin δ2 fell below the limit during the step: precession
                                         * undefined (eq. 4 divides by sin δ2); step dropped */
    CONEATT_ERR_INPUT_RANGE = 6,     /**< |rate| above settings.maxRateRadps, or the step would take
                                         * an angle beyond what the state can hold (non-finite, or
                                         * more revolutions than int32): sample dropped */
    CONEATT_ERR_TOO_FEW_SAMPLES = 7, /**< rest-bias window shorter than its settings' minimum */
    CONEATT_ERR_NOT_AT_REST = 8      /**< rest-bias window holds a rate above its settings' limit */
} ConeattStatus;

/** Roll-correction mode. */
typedef enum {
    CONEATT_CORRECTION_NONE = 0,  /**< plain RK4 on the gyro rates */
    CONEATT_CORRECTION_PAPER = 1, /**< radial-gyro roll correction, paper eqs. (15)–(26) */
    CONEATT_CORRECTION_ROBUST = 2 /**< estimate the longitudinal scale error k and feed ωx/(1+k̂)
                                         * back: static-cone-gated estimator on the paper's
                                         * innovation, cone-centre estimator otherwise
                                         * (coneatt_robust.inc, docs/ROBUST.md) */
} ConeattCorrection;

/** Robust mode: state of the static-cone gate (the monitor on the radial rate |ω_r|). */
typedef enum {
    CONEATT_ROBUST_GATE_WARMUP = 0, /**< first block not complete yet */
    CONEATT_ROBUST_GATE_OPEN = 1,   /**< every block so far static: the static estimator runs */
    CONEATT_ROBUST_GATE_CLOSED = 2, /**< a block failed after >= 1 static block: estimate frozen */
    CONEATT_ROBUST_GATE_REFUSED = 3 /**< the first block already failed: no static estimate */
} ConeattRobustGate;

/** Robust mode: which estimate of k is fed back. */
typedef enum {
    CONEATT_ROBUST_SOURCE_NONE = 0,   /**< no estimate trusted yet: k̂ = 0 (uncorrected) */
    CONEATT_ROBUST_SOURCE_STATIC = 1, /**< static-cone estimator, gate open */
    CONEATT_ROBUST_SOURCE_CENTRE = 2, /**< cone-centre estimator */
    CONEATT_ROBUST_SOURCE_FROZEN = 3  /**< the static estimate frozen when the gate closed */
} ConeattRobustSource;

/** Sensor filter of a gyro axis, as the flight computer knows it (coneatt_prefilter.h). */
typedef enum {
    CONEATT_GYRO_FILTER_NONE = 0, /**< no filter to compensate */
    CONEATT_GYRO_FILTER_BUTTERWORTH2 =
        1 /**< 2nd-order Butterworth low-pass, ωc²/(s² + √2ωc·s + ωc²) */
} ConeattGyroFilterType;

/** @brief Human-readable name of a status.
 * @param status any value; one outside the enum gets "unknown_status"
 * @return a static string, never NULL */
const char *ConeattStatusName(ConeattStatus status);

/** @brief The version of the linked library as CONEATT_VERSION (0x00MMmmpp): compare it with the
 * header's CONEATT_VERSION to catch a header/library mismatch.
 * @return the library's version number */
uint32_t ConeattVersion(void);

/** @brief The version of the linked library as "MAJOR.MINOR.PATCH".
 * @return a static string, never NULL */
const char *ConeattVersionString(void);

/* ---- the types of each twin (coneatt_api.inc, generated per precision) ------------------------ */
/** @cond INTERNAL */
#undef CA_TWIN
#define CA_TWIN 32
#include "coneatt_twin.h"
#include "coneatt_api.inc"
#if defined(CONEATT_ENABLE_F64)
#undef CA_TWIN
#define CA_TWIN 64
#include "coneatt_twin.h"
#include "coneatt_api.inc"
#endif
#undef CA_TWIN
#include "coneatt_twin.h" /* CA_TWIN undefined: removes the CA_ names again */
/** @endcond */

/* ---- functions and constants, float32 twin ------------------------------------------------------ */

/** Defaults: fs = 1000 Hz; δ1 = 0, δ2 = 5°, δ3 = 0; correction PAPER with reference nutation 5°;
 * nutation limit 0.05° (sin = 8.7e-4); min radial rate 1e-3 rad/s; max rate 2000 rad/s
 * (≈ 114,600 °/s, above the ±100,000 °/s frame range); the robust settings as documented in
 * coneatt_api.inc. The same for the _f64 twin. */
extern const ConeattSettings_f32 coneattSettingsDefault_f32;

/** @brief Checks the settings and sets the state to the initial attitude, with no robust state
 * attached (settings.robust is ignored). On error the state is not touched.
 * @param state    caller-allocated state to initialise
 * @param settings the settings (start from coneattSettingsDefault_f32); only read, not kept
 * @return CONEATT_OK; CONEATT_ERR_NULL_POINTER (an argument NULL); CONEATT_ERR_INVALID_SETTINGS
 *         (a field out of range or non-finite, correction ROBUST (it needs
 *         ConeattInitialiseRobust_f32), or a derived value, e.g. the cot of the reference
 *         nutation, overflows) */
ConeattStatus ConeattInitialise_f32(ConeattState_f32 *state, const ConeattSettings_f32 *settings);

/** @brief As ConeattInitialise_f32, and attaches the caller-allocated robust estimator state,
 * initialised from settings.robust (checked whatever settings.correction is: with NONE or PAPER
 * the robust state waits for a ConeattSetCorrection_f32 into ROBUST). On error neither state is
 * touched.
 * @param state    caller-allocated state to initialise
 * @param robust   caller-allocated robust state to initialise and attach; it must stay alive, in
 *                 place, as long as the state is used
 * @param settings the settings (start from coneattSettingsDefault_f32); only read
 * @return CONEATT_OK; CONEATT_ERR_NULL_POINTER (an argument NULL); CONEATT_ERR_INVALID_SETTINGS
 *         (as ConeattInitialise_f32, or settings.robust, its embedded prefilter settings
 *         included, refused) */
ConeattStatus ConeattInitialiseRobust_f32(ConeattState_f32 *state, ConeattRobustState_f32 *robust,
                                          const ConeattSettings_f32 *settings);

/** @brief Feeds one gyro sample (body rates, rad/s). Every second sample completes an RK4 step of
 * 2/fs and moves the attitude. Returns CONEATT_OK, or an error with the state left unchanged (the
 * sample is then not counted: the caller decides how to fill the gap). After 2^32 - 2 samples the
 * sample index would wrap: the step is refused with CONEATT_ERR_INPUT_RANGE (re-initialise to go on).
 * @param state an initialised state
 * @param rates the body rates ωx, ωy, ωz of this sample (rad/s)
 * @return CONEATT_OK; CONEATT_ERR_NULL_POINTER (an argument NULL); CONEATT_ERR_NOT_INITIALISED
 *         (state never initialised or corrupted); CONEATT_ERR_NON_FINITE_INPUT (a rate NaN/±Inf);
 *         CONEATT_ERR_INPUT_RANGE (|rate| above settings.maxRateRadps, the step would take an
 *         angle beyond what the state holds, or the sample index would wrap);
 *         CONEATT_ERR_SINGULAR_NUTATION (sin δ2 fell below the limit during the step); in ROBUST
 *         mode with usePrefilter = 1 also any status of ConeattPrefilterUpdate_f32 */
ConeattStatus ConeattUpdate_f32(ConeattState_f32 *state, const ConeattVector3_f32 *rates);

/** @brief Copies the current attitude out.
 * @param state    an initialised state
 * @param attitude receives the attitude and the sample index it belongs to (written on CONEATT_OK)
 * @return CONEATT_OK; CONEATT_ERR_NULL_POINTER (an argument NULL); CONEATT_ERR_NOT_INITIALISED */
ConeattStatus ConeattGetAttitude_f32(const ConeattState_f32 *state, ConeattAttitude_f32 *attitude);

/** @brief Total roll correction applied so far (Σ Δε, eq. 25) and the count of skipped correction
 * steps.
 * @param state        an initialised state
 * @param correction   receives Σ Δε (rad, with revolutions)
 * @param skippedSteps receives the steps whose radial phase was unobservable (stops at UINT32_MAX)
 * @return CONEATT_OK; CONEATT_ERR_NULL_POINTER (an argument NULL); CONEATT_ERR_NOT_INITIALISED */
ConeattStatus ConeattGetRollCorrection_f32(const ConeattState_f32 *state,
                                           ConeattAngle_f32 *correction, uint32_t *skippedSteps);

/** @brief Switches the roll-correction mode at the next RK4 step boundary: the step in progress (the
 * one the held samples belong to) finishes with the current mode, every later step uses `mode`;
 * with no sample fed yet, from the first step. The attitude, its revolutions and the sample index
 * carry on. On any error the state is unchanged. A later call before the boundary replaces the
 * pending mode.
 * @param state an initialised state
 * @param mode  the mode from the next step boundary on
 * Into ROBUST (from NONE or PAPER) the robust estimators start fresh at that boundary, from the
 * attitude there (and the prefilter, if settings.robust.usePrefilter, from its settings).
 * @return CONEATT_OK; CONEATT_ERR_NULL_POINTER (state NULL); CONEATT_ERR_NOT_INITIALISED;
 *         CONEATT_ERR_INVALID_SETTINGS (an unknown mode, or ROBUST with no robust state attached:
 *         initialise with ConeattInitialiseRobust_f32) */
ConeattStatus ConeattSetCorrection_f32(ConeattState_f32 *state, ConeattCorrection mode);

/** @brief The mode of the step in progress (*current) and the mode from the next boundary on (*next).
 * @param state   an initialised state
 * @param current receives the mode of the step in progress
 * @param next    receives the mode from the next step boundary on
 * @return CONEATT_OK; CONEATT_ERR_NULL_POINTER (an argument NULL); CONEATT_ERR_NOT_INITIALISED */
ConeattStatus ConeattGetCorrection_f32(const ConeattState_f32 *state, ConeattCorrection *current,
                                       ConeattCorrection *next);

/** @brief Robust mode: the estimator's read-out (k̂ fed back, the static and centre estimates, gate,
 * source). On error the output is not written.
 * @param state    an initialised state
 * @param estimate receives the read-out
 * @return CONEATT_OK; CONEATT_ERR_NULL_POINTER (an argument NULL); CONEATT_ERR_NOT_INITIALISED;
 *         CONEATT_ERR_INVALID_SETTINGS (the state's correction is not ROBUST) */
ConeattStatus ConeattGetRobustEstimate_f32(const ConeattState_f32 *state,
                                           ConeattRobustEstimate_f32 *estimate);

/** @brief Eq. (3): body rates from the cone attitude and its rates. Pure function; output untouched
 * on error.
 * @param angles    cone angles δ1, δ2, δ3 (rad)
 * @param coneRates their rates δ1', δ2', δ3' (rad/s)
 * @param bodyRates receives ωx, ωy, ωz (rad/s)
 * @return CONEATT_OK; CONEATT_ERR_NULL_POINTER (an argument NULL); CONEATT_ERR_NON_FINITE_INPUT (a
 *         NaN/Inf input); CONEATT_ERR_INPUT_RANGE (finite inputs, overflowing result) */
ConeattStatus ConeattBodyRatesFromCone_f32(const ConeattCone_f32 *angles,
                                           const ConeattCone_f32 *coneRates,
                                           ConeattVector3_f32 *bodyRates);

/** @brief Eq. (4): cone-attitude rates from body rates. Pure function; the output is untouched on
 * every error.
 * @param angles           cone angles δ1, δ2, δ3 (rad)
 * @param bodyRates        body rates ωx, ωy, ωz (rad/s)
 * @param sinNutationLimit smallest sin δ2 accepted (the signed sine: δ2 in (0, π) gives a positive
 *                         one; pass e.g. sin of the settings' limit)
 * @param coneRates        receives δ1', δ2', δ3' (rad/s)
 * @return CONEATT_OK; CONEATT_ERR_NULL_POINTER (an argument NULL); CONEATT_ERR_NON_FINITE_INPUT (a
 *         NaN/Inf input); CONEATT_ERR_SINGULAR_NUTATION (sin δ2 < sinNutationLimit);
 *         CONEATT_ERR_INPUT_RANGE (finite inputs, overflowing result) */
ConeattStatus ConeattConeRatesFromBody_f32(const ConeattCone_f32 *angles,
                                           const ConeattVector3_f32 *bodyRates,
                                           float sinNutationLimit, ConeattCone_f32 *coneRates);

/** @brief Total value of a ConeattAngle in rad, in double (host/test use; on the target this pulls
 * in soft-double arithmetic, so firmware uses the fields).
 * @param angle the angle
 * @return 2π·revolutions + angle + angleLow (rad); 0.0 when angle is NULL */
double ConeattAngleToDouble_f32(const ConeattAngle_f32 *angle);

/* ---- functions and constants, float64 twin (host builds: CONEATT_ENABLE_F64), as above --------- */
#if defined(CONEATT_ENABLE_F64)
/** @copydoc coneattSettingsDefault_f32 */
extern const ConeattSettings_f64 coneattSettingsDefault_f64;
/** @copydoc ConeattInitialise_f32 */
ConeattStatus ConeattInitialise_f64(ConeattState_f64 *state, const ConeattSettings_f64 *settings);
/** @copydoc ConeattInitialiseRobust_f32 */
ConeattStatus ConeattInitialiseRobust_f64(ConeattState_f64 *state, ConeattRobustState_f64 *robust,
                                          const ConeattSettings_f64 *settings);
/** @copydoc ConeattUpdate_f32 */
ConeattStatus ConeattUpdate_f64(ConeattState_f64 *state, const ConeattVector3_f64 *rates);
/** @copydoc ConeattGetAttitude_f32 */
ConeattStatus ConeattGetAttitude_f64(const ConeattState_f64 *state, ConeattAttitude_f64 *attitude);
/** @copydoc ConeattGetRollCorrection_f32 */
ConeattStatus ConeattGetRollCorrection_f64(const ConeattState_f64 *state,
                                           ConeattAngle_f64 *correction, uint32_t *skippedSteps);
/** @copydoc ConeattSetCorrection_f32 */
ConeattStatus ConeattSetCorrection_f64(ConeattState_f64 *state, ConeattCorrection mode);
/** @copydoc ConeattGetCorrection_f32 */
ConeattStatus ConeattGetCorrection_f64(const ConeattState_f64 *state, ConeattCorrection *current,
                                       ConeattCorrection *next);
/** @copydoc ConeattGetRobustEstimate_f32 */
ConeattStatus ConeattGetRobustEstimate_f64(const ConeattState_f64 *state,
                                           ConeattRobustEstimate_f64 *estimate);
/** @copydoc ConeattBodyRatesFromCone_f32 */
ConeattStatus ConeattBodyRatesFromCone_f64(const ConeattCone_f64 *angles,
                                           const ConeattCone_f64 *coneRates,
                                           ConeattVector3_f64 *bodyRates);
/** @copydoc ConeattConeRatesFromBody_f32 */
ConeattStatus ConeattConeRatesFromBody_f64(const ConeattCone_f64 *angles,
                                           const ConeattVector3_f64 *bodyRates,
                                           double sinNutationLimit, ConeattCone_f64 *coneRates);
/** @copydoc ConeattAngleToDouble_f32 */
double ConeattAngleToDouble_f64(const ConeattAngle_f64 *angle);
#endif

#include "coneatt_q31.h" /* the fixed-point twin _q31 (integer only) */

#endif /* CONEATT_H */
