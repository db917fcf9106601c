/*
 * coneatt_q31.c — the fixed-point twin: coneatt_impl.inc's algorithm (RK4 of h = 2/fs over samples
 * k, k+1, k+2; the radial-gyro roll correction of the paper, eqs. 15–26) in integer arithmetic
 * only. No float, no double, no libm (`make q31-check` verifies the objects with nm). Every result
 * is a deterministic function of the inputs: the host build and the Cortex-M builds give the same
 * bits (`make target-test`).
 *
 * Three parts: coneatt_q31_prim.c (sin/cos, atan2 + magnitude, sqrt, reciprocal, the
 * extended-precision products), coneatt_q31_eq.c (the equations; where each lives is listed
 * there), this file (settings, state, the update and the getters). The shared integer helpers
 * (32x32-bit products, written once for Armv6-M) are in coneatt_q31_internal.h.
 *
 * Q formats. "Qn" = signed value·2^n; "BAM" = binary angle, 2^32 per turn, wrapping; "T48" =
 * 2^-48 turn. Worst-case ranges are those the code checks or that follow from the checked inputs
 * (|ω| <= maxRate < 2^31 Q20); a value that would leave its range makes the update return
 * CONEATT_ERR_INPUT_RANGE with the state untouched.
 *
 *   variable                       type    format          worst-case range
 *   ---------------------------------------------------------------------------------------------
 *   gyro rates w.x, w.y, w.z       int32   Q20 rad/s       ±maxRate <= ±(2^31 - 1) (±2048 rad/s)
 *   settings maxRate, minRadial    int32   Q20 rad/s       (0, 2^31), [0, 2^31)
 *   angles: phase φ, δ1, δ2, δ3    uint32  BAM             one turn, wraps (δ2 kept in [0, 1 turn))
 *   angle totals (ConeattAngle)    int32 + uint32 + uint16  turns + BAM + T48   ±2^31 turns
 *   δ2 in the state                uint32 + uint16 BAM + T48  [0, 1 turn)
 *   sin, cos (ConeattSinCos_q31)   int32   Q30             [-2^30, 2^30]
 *     inside: x = angle - table point  int32 Q36 rad   |x| < 2^29.7; x² Q40 < 2^27.3;
 *             1 - cos x Q41 < 2^27.3; corrections Q34 < 2^28
 *   sinNutationLimit               int32   Q30             [1, 2^30]
 *   1/sin δ2 mantissa              uint32  2^63/m, m = sin δ2·2^lz in [2^31, 2^32)
 *   1 - cos δ2                     uint32  Q31             [0, 2^32)
 *   in-plane rate, δ2' (4 rounded Q30xQ20 products)  int64  Q20  |.| < 2^32
 *   stage rates δ1', δ2', δ3'-ωx   int32   Q20 rad/s       ±(2^31 - 1), checked
 *   stage phase rate φ' = δ1' - δ3'  int64 Q20 rad/s       < 2^34 (by construction)
 *   stage offsets (h/2·rate)       uint32  BAM             modulo one turn
 *   h/2 constant                   uint32 mantissa + shift: BAM per Q20 unit = 2^12/(2π fs)
 *   weighted sums K1+2K2+2K3+K4    int64   Q20 rad/s       < 6·2^31
 *   Simpson sum ωx0+4ωx1+ωx2       int64   Q20 rad/s       < 6·2^31
 *   h/6 constant (step)            uint32 mantissa + shift: T48 per Q20 unit = 2^28/(6π fs),
 *                                  mantissa in [2^31, 2^32) (relative rounding <= 2^-32)
 *   angle increments of a step     int64   T48             < 2^62 (16,384 turns), checked
 *   |ω_r| (CORDIC magnitude)       uint32 mantissa [2^29, 2^31) + shift, relative error <= 2^-25
 *   cot(reference nutation)        uint32 mantissa + shift + sign, |cot| < 2^31
 *   Sum 2 integrand less ωx (eq. 22) int32 Q20 rad/s      ±(2^31 - 1), checked
 *   radial phase (eq. 15)          uint32  BAM             one turn
 *   phase increments, Sum 1, Sum 2, Δε  int64 T48          < 2^62, checked
 *   Δε/h (correction rate)         int64   Q20 rad/s       < 2^33 (8192 rad/s), checked
 *   Δε -> Δε/h constant            uint32 mantissa + shift = π·fs·2^-28
 */
#include "coneatt_q31_internal.h"

/* ---- settings, state --------------------------------------------------------------------------- */

const ConeattSettings_q31 coneattSettingsDefault_q31 = {
    1000u,                    /* sampleRateHz */
    { 0u, 59652324u, 0u },    /* initial δ1, δ2 = 5°, δ3 (binary angles) */
    CONEATT_CORRECTION_PAPER, /* correction */
    59652324u,                /* referenceNutation: 5° */
    596523u,                  /* nutationLimit: 0.05° */
    1049,                     /* minRadialRate: 1e-3 rad/s in Q20 */
    2097152000                /* maxRate: 2000 rad/s in Q20 */
};

#define Q31_INV_TWO_PI_Q64 2935890503282001226u /* round(2^64/2π) */
#define Q31_PI_Q30         3373259426u          /* round(π·2^30) */
#define Q31_MAX_RATE_HZ    1000000u

static int32_t SinQ30(uint32_t angle)
{
    int32_t s;
    ConeattSinCos_q31(angle, &s, NULL);
    return s;
}

static bool SettingsValid(const ConeattSettings_q31 *c, int32_t *sinLimit)
{
    if (c->sampleRateHz < 1u || c->sampleRateHz > Q31_MAX_RATE_HZ) {
        return false;
    }
    if (c->correction != CONEATT_CORRECTION_NONE && c->correction != CONEATT_CORRECTION_PAPER) {
        return false;
    }
    if (c->nutationLimit == 0u || c->nutationLimit > (CONEATT_Q31_QUARTER_TURN / 2u)) {
        return false;
    }
    *sinLimit = SinQ30(c->nutationLimit);
    if (*sinLimit <= 0) {
        return false;
    }
    /* sin >= sin(limit) > 0 puts δ2 in (0, 180°) */
    if (SinQ30(c->initial.nutation) < *sinLimit || SinQ30(c->referenceNutation) < *sinLimit) {
        return false;
    }
    if (c->minRadialRate < 0 || c->maxRate <= 0) {
        return false;
    }
    return true;
}

static bool StateValid(const ConeattState_q31 *s);

ConeattStatus ConeattInitialise_q31(ConeattState_q31 *state, const ConeattSettings_q31 *settings)
{
    ConeattState_q31 st;
    int32_t sinLimit = 0;
    int32_t sinRef;
    int32_t cosRef;
    uint64_t q;
    int32_t e;
    if (state == NULL || settings == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!SettingsValid(settings, &sinLimit)) {
        return CONEATT_ERR_INVALID_SETTINGS;
    }
    st.guard = Q31_GUARD;
    st.correction = (uint8_t)settings->correction;
    st.samplesInStep = 0u;
    st.maxRate = settings->maxRate;
    st.minRadialRate = settings->minRadialRate;
    st.sinNutationLimit = sinLimit;
    /* h/6 per Q20 unit in T48: 2^28/(2π·3fs) = (2^64/2π)/(3fs)·2^-36 */
    q = Q31_INV_TWO_PI_Q64 / (3u * (uint64_t)settings->sampleRateHz);
    Q31Normalise(q, &st.stepMant, &e);
    st.stepShift = (uint8_t)(36 - e);
    /* h/2 = 1/fs per Q20 unit in BAM: 2^12/(2π fs) = (2^64/2π)/fs·2^-52 */
    q = Q31_INV_TWO_PI_Q64 / (uint64_t)settings->sampleRateHz;
    Q31Normalise(q, &st.halfMant, &e);
    st.halfShift = (uint8_t)(52 - e);
    /* Δε (T48) -> Δε/h (Q20): 2π·2^-48·fs/2·2^20 = π·fs·2^-28 = (π·2^30)·fs·2^-58 */
    q = Q31_PI_Q30 * (uint64_t)settings->sampleRateHz;
    Q31Normalise(q, &st.corrMant, &e);
    st.corrShift = (uint8_t)(58 - e);
    /* |cot δ2ref| = |cos|/sin: q = |cos|·2^32/sin = cot·2^32 */
    ConeattSinCos_q31(settings->referenceNutation, &sinRef, &cosRef);
    q = ((uint64_t)((cosRef < 0) ? -(int64_t)cosRef : (int64_t)cosRef) << 32) / (uint64_t)sinRef;
    if (q == 0u) {
        st.cotMant = 0u;
        st.cotShift = 0u;
    } else {
        Q31Normalise(q, &st.cotMant, &e);
        st.cotShift = (uint8_t)(32 - e);
    }
    st.cotNegative = (uint8_t)((cosRef < 0) ? 1u : 0u);
    st.nutation = settings->initial.nutation;
    st.nutationLow = 0u;
    st.precession.revolutions = 0;
    st.precession.angle = settings->initial.precession;
    st.precession.angleLow = 0u;
    st.spin.revolutions = 0;
    st.spin.angle = settings->initial.spin;
    st.spin.angleLow = 0u;
    st.rollCorrection.revolutions = 0;
    st.rollCorrection.angle = 0u;
    st.rollCorrection.angleLow = 0u;
    st.sampleK.x = 0;
    st.sampleK.y = 0;
    st.sampleK.z = 0;
    st.sampleMid = st.sampleK;
    st.sampleIndex = 0u;
    st.correctionSkips = 0u;
    st.cacheLessX = 0;
    st.cachePhase = 0u;
    st.cacheValid = 0u;
    if (!StateValid(&st)) {
        return CONEATT_ERR_INVALID_SETTINGS;
    }
    *state = st;
    return CONEATT_OK;
}

static bool SampleValid(const ConeattVector3_q31 *v, int32_t maxRate)
{
    return v->x >= -maxRate && v->x <= maxRate && v->y >= -maxRate && v->y <= maxRate &&
           v->z >= -maxRate && v->z <= maxRate;
}

/* The guard word and every field an update relies on for its ranges: a state corrupted after
 * ConeattInitialise_q31 (a stray write, a bit flip) with a value out of its format is refused
 * (CONEATT_ERR_NOT_INITIALISED). Values in range but wrong cannot be told from right ones. */
static bool StateValid(const ConeattState_q31 *s)
{
    return s->guard == Q31_GUARD && s->samplesInStep <= 2u &&
           (s->correction == (uint8_t)CONEATT_CORRECTION_NONE ||
            s->correction == (uint8_t)CONEATT_CORRECTION_PAPER) &&
           s->maxRate > 0 && s->minRadialRate >= 0 && s->sinNutationLimit > 0 &&
           s->sinNutationLimit <= CONEATT_Q31_TRIG_ONE && s->stepMant >= 0x80000000u &&
           s->corrMant >= 0x80000000u && s->halfMant >= 0x80000000u && s->stepShift >= 8u &&
           s->stepShift <= 28u && s->halfShift >= 22u && s->halfShift <= 42u &&
           s->corrShift >= 38u && s->corrShift <= 58u && s->cotShift <= 64u &&
           (s->cotMant == 0u || s->cotMant >= 0x80000000u) && s->cotNegative <= 1u &&
           SampleValid(&s->sampleK, s->maxRate) && SampleValid(&s->sampleMid, s->maxRate) &&
           s->cacheValid <= 1u && s->cacheLessX != INT32_MIN;
}

/* ---- the update -------------------------------------------------------------------------------- */

/* angle += inc (T48, |inc| < 2^62). False, *angle untouched, when the revolutions leave int32. */
static bool AngleAdd(ConeattAngle_q31 *angle, int64_t inc)
{
    const int64_t v = (int64_t)(((uint64_t)angle->angle << 16) | (uint64_t)angle->angleLow) + inc;
    const int64_t turns = Q31Asr64(v, 48u);
    const int64_t frac = v - turns * Q31_TURN_T48; /* [0, 2^48) */
    const int64_t revolutions = (int64_t)angle->revolutions + turns;
    if (revolutions > (int64_t)INT32_MAX || revolutions < (int64_t)INT32_MIN) {
        return false;
    }
    angle->revolutions = (int32_t)revolutions;
    angle->angle = (uint32_t)((uint64_t)frac >> 16);
    angle->angleLow = (uint16_t)((uint64_t)frac & 0xFFFFu);
    return true;
}

ConeattStatus ConeattUpdate_q31(ConeattState_q31 *state, const ConeattVector3_q31 *rates)
{
    ConeattVector3_q31 w;
    const ConeattVector3_q31 *samples[3];
    Q31Increment inc;
    ConeattAngle_q31 spin;
    ConeattAngle_q31 precession;
    ConeattAngle_q31 correction;
    int64_t simpsonX;
    int64_t simpsonInc;
    int64_t err = 0; /* Δε of this step, eqs. (25)–(26), T48 */
    int64_t correctionRate = 0;
    int64_t nutation;
    ConeattStatus status;
    bool skipped = false;
    Q31Radial next; /* sample k+2's correction values, cached for the next step */
    next.lessX = 0;
    next.phase = 0u;
    next.valid = 0u;
    if (state == NULL || rates == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!StateValid(state)) {
        return CONEATT_ERR_NOT_INITIALISED;
    }
    w = *rates;
    if (!SampleValid(&w, state->maxRate)) {
        return CONEATT_ERR_INPUT_RANGE;
    }
    if (state->samplesInStep == 0u) {
        state->sampleK = w;
        state->cacheValid = 0u;
        state->samplesInStep = 1u;
        return CONEATT_OK;
    }
    if (state->samplesInStep == 1u) {
        state->sampleMid = w;
        state->samplesInStep = 2u;
        return CONEATT_OK;
    }

    samples[0] = &state->sampleK;
    samples[1] = &state->sampleMid;
    samples[2] = &w;
    simpsonX = (int64_t)samples[0]->x + 4 * (int64_t)samples[1]->x + (int64_t)samples[2]->x;
    if (state->correction == (uint8_t)CONEATT_CORRECTION_PAPER) {
        const int32_t r = Q31RollErrorStep(state, samples, simpsonX, &err, &next);
        if (r < 0) {
            return CONEATT_ERR_INPUT_RANGE;
        }
        if (r == 0) {
            skipped = true; /* radial phase not observable: no correction this step */
            err = 0;
        } else if (!Q31MulShift(err, state->corrMant, state->corrShift, &correctionRate) ||
                   correctionRate >= Q31_CORR_BOUND || correctionRate <= -Q31_CORR_BOUND) {
            return CONEATT_ERR_INPUT_RANGE;
        } else {
            /* Δε/h in range */
        }
    }
    status = Q31Rk4Step(state, samples, correctionRate, &inc);
    if (status != CONEATT_OK) {
        return status;
    }
    if (!Q31StepIncrement(state, simpsonX, &simpsonInc)) {
        return CONEATT_ERR_INPUT_RANGE;
    }
    correction = state->rollCorrection;
    precession = state->precession;
    spin = state->spin;
    nutation =
        (int64_t)(((uint64_t)state->nutation << 16) | (uint64_t)state->nutationLow) + inc.nutation;
    /* δ3 increment = Simpson(ωx) + the rest of eq. (4)'s spin rate - Δε (eq. 26); each term
     * < 2^62, the sum checked by AngleAdd's range only if it is formed safely: */
    if (simpsonInc + inc.spinLessX >= Q31_T48_BOUND ||
        simpsonInc + inc.spinLessX <= -Q31_T48_BOUND || !AngleAdd(&correction, err) ||
        !AngleAdd(&precession, inc.precession) || !AngleAdd(&spin, simpsonInc + inc.spinLessX) ||
        !AngleAdd(&spin, -err) || nutation < 0 || nutation >= Q31_TURN_T48) {
        return CONEATT_ERR_INPUT_RANGE;
    }

    /* commit */
    state->precession = precession;
    state->nutation = (uint32_t)((uint64_t)nutation >> 16);
    state->nutationLow = (uint16_t)((uint64_t)nutation & 0xFFFFu);
    state->spin = spin;
    state->rollCorrection = correction;
    if (skipped) {
        state->correctionSkips++;
    }
    state->sampleK = w;
    state->cacheLessX = next.lessX;
    state->cachePhase = next.phase;
    state->cacheValid = (uint8_t)next.valid;
    state->samplesInStep = 1u;
    state->sampleIndex += 2u;
    return CONEATT_OK;
}

ConeattStatus ConeattGetAttitude_q31(const ConeattState_q31 *state, ConeattAttitude_q31 *attitude)
{
    if (state == NULL || attitude == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!StateValid(state)) {
        return CONEATT_ERR_NOT_INITIALISED;
    }
    attitude->sampleIndex = state->sampleIndex;
    attitude->precession = state->precession;
    attitude->nutation = state->nutation;
    attitude->spin = state->spin;
    return CONEATT_OK;
}

ConeattStatus ConeattGetRollCorrection_q31(const ConeattState_q31 *state,
                                           ConeattAngle_q31 *correction, uint32_t *skippedSteps)
{
    if (state == NULL || correction == NULL || skippedSteps == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!StateValid(state)) {
        return CONEATT_ERR_NOT_INITIALISED;
    }
    *correction = state->rollCorrection;
    *skippedSteps = state->correctionSkips;
    return CONEATT_OK;
}
