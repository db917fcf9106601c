/*
 * coneatt_q31_eq.c — the q31 twin's equations, the same names as coneatt_impl.inc:
 *   eq. (3)          ConeattBodyRatesFromCone_q31
 *   eq. (4)          StageRates (+ ConeattConeRatesFromBody_q31)
 *   eqs. (27)–(31)   Q31Rk4Step
 *   eq. (15)         RadialPhase
 *   eq. (16)         RadialPhaseIncrement
 *   eqs. (20)–(22)   PhaseRateIntegrandLessX, Sum2Step
 *   eqs. (25)–(26)   Q31RollErrorStep
 * Integer only. The Q formats and worst-case ranges are tabled in coneatt_q31.c.
 */
#include "coneatt_q31_internal.h"

static bool RateInt32(int64_t v, int32_t *out)
{
    if (v > Q31_RATE_MAX || v < -Q31_RATE_MAX) {
        return false;
    }
    *out = (int32_t)v;
    return true;
}

/* Eq. (3): body rates from the cone attitude (δ1, δ2, δ3) and its rates (not on the update's
 * path: plain 64-bit products). */
ConeattStatus ConeattBodyRatesFromCone_q31(const ConeattCone_q31 *angles,
                                           const ConeattConeRates_q31 *coneRates,
                                           ConeattVector3_q31 *bodyRates)
{
    int32_t sinPhase;
    int32_t cosPhase;
    int32_t sinNutation;
    int32_t cosNutation;
    int64_t precSin; /* δ1'·sin δ2, Q20 */
    int64_t x;
    int64_t y;
    int64_t z;
    ConeattVector3_q31 out;
    if (angles == NULL || coneRates == NULL || bodyRates == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    ConeattSinCos_q31(angles->precession - angles->spin, &sinPhase, &cosPhase);
    ConeattSinCos_q31(angles->nutation, &sinNutation, &cosNutation);
    precSin = Q31RoundAsr64((int64_t)coneRates->precession * sinNutation, 30);
    x = Q31RoundAsr64((int64_t)coneRates->precession *
                          ((int64_t)cosNutation - CONEATT_Q31_TRIG_ONE),
                      30) +
        (int64_t)coneRates->spin;
    y = -Q31RoundAsr64(precSin * cosPhase + (int64_t)coneRates->nutation * sinPhase, 30);
    z = Q31RoundAsr64(-precSin * sinPhase + (int64_t)coneRates->nutation * cosPhase, 30);
    if (!RateInt32(x, &out.x) || !RateInt32(y, &out.y) || !RateInt32(z, &out.z)) {
        return CONEATT_ERR_INPUT_RANGE;
    }
    *bodyRates = out;
    return CONEATT_OK;
}

/* ---- the nutation's trigonometry of a stage ---------------------------------------------------- */

/* sin, cos, 1/sin and 1 - cos of δ2 at one stage. */
typedef struct {
    uint32_t angle; /* δ2 (binary angle) these values belong to */
    int32_t sin;    /* Q30, >= the settings' sinNutationLimit > 0 */
    int32_t cos;    /* Q30 */
    uint32_t lz;    /* leading zeros of sin, 1..31 */
    uint32_t recip; /* round(2^63 / (sin << lz)): 1/sin δ2 = recip·2^(lz - 33) */
    uint32_t omc;   /* 1 - cos δ2, Q31 (< 2; saturated at UINT32_MAX) */
} Q31NutationTrig;

#define Q31_PI_Q20          3294199 /* round(π·2^20): binary angle -> rad in Q51 */
#define Q31_NUTATION_LINEAR 512     /* |Δδ2| (BAM) moved linearly: 7.5e-7 rad, (Δ²/2 < 3e-4 LSB) */

static uint32_t OneMinusCos(int32_t cosQ30)
{
    const uint64_t v = (uint64_t)((int64_t)CONEATT_Q31_TRIG_ONE - cosQ30) << 1;
    return (v > (uint64_t)UINT32_MAX) ? UINT32_MAX : (uint32_t)v;
}

static bool NutationTrigFull(uint32_t nutation, int32_t sinLimit, Q31NutationTrig *t)
{
    int32_t s;
    int32_t c;
    ConeattSinCos_q31(nutation, &s, &c);
    if (s < sinLimit || s <= 0) {
        return false;
    }
    t->angle = nutation;
    t->sin = s;
    t->cos = c;
    t->lz = Q31Clz32((uint32_t)s);
    t->recip = ConeattReciprocal_q31((uint32_t)s << t->lz);
    t->omc = OneMinusCos(c);
    return true;
}

/* The trigonometry of a stage's δ2 from the step's (t, for t->angle): reused when δ2 did not
 * move; when it moved by less than Q31_NUTATION_LINEAR, sin and cos rotated to first order and
 * 1/sin refined by one Newton step from the step's value (taken only when that value is within
 * 2^-16, so the result is within ~2^-31); otherwise computed in full. */
static bool NutationTrigMove(uint32_t nutation, int32_t sinLimit, Q31NutationTrig *t)
{
    const int32_t off = Q31WrapInt32(nutation - t->angle);
    if (off == 0) {
        return true;
    }
    if (off > -Q31_NUTATION_LINEAR && off < Q31_NUTATION_LINEAR) {
        const int32_t dx = off * Q31_PI_Q20; /* Q51 rad, |dx| < 2^30.7 */
        int32_t s = t->sin + (int32_t)Q31MulRS(t->cos, dx, 51);
        int32_t c = t->cos - (int32_t)Q31MulRS(t->sin, dx, 51);
        if (s > CONEATT_Q31_TRIG_ONE) {
            s = CONEATT_Q31_TRIG_ONE;
        }
        if (c > CONEATT_Q31_TRIG_ONE) {
            c = CONEATT_Q31_TRIG_ONE;
        }
        if (c < -CONEATT_Q31_TRIG_ONE) {
            c = -CONEATT_Q31_TRIG_ONE;
        }
        if (s < sinLimit || s <= 0) {
            return false;
        }
        if (Q31Clz32((uint32_t)s) == t->lz) {
            const uint32_t m = (uint32_t)s << t->lz;
            const int32_t e = (int32_t)Q31Asr64(Q31RemainderFromHalf(Q31MulU64(m, t->recip)), 32);
            if (e > -(1 << 15) && e < (1 << 15)) {
                const int64_t next = (int64_t)t->recip + Q31MulRU(e, t->recip, 31);
                t->recip = (next > (int64_t)UINT32_MAX) ? UINT32_MAX : (uint32_t)next;
                t->angle = nutation;
                t->sin = s;
                t->cos = c;
                t->omc = OneMinusCos(c);
                return true;
            }
        }
    }
    return NutationTrigFull(nutation, sinLimit, t);
}

/* ---- eq. (4) ----------------------------------------------------------------------------------- */

/* Cone-attitude rates of one stage, Q20 rad/s, each |.| <= INT32_MAX (checked). */
typedef struct {
    int32_t precession;
    int32_t nutation;
    int32_t spinLessX; /* δ3' - ωx */
} Q31Rates;

/* Eq. (4): cone-attitude rates from body rates, for the phase φ = δ1 - δ3 and the nutation's
 * trigonometry. The spin rate without its ωx term, as in coneatt_impl.inc:
 *   δ1' = -(cos φ ωy + sin φ ωz)/sin δ2,  δ2' = -sin φ ωy + cos φ ωz,
 *   δ3' - ωx = δ1'·(1 - cos δ2).
 * The in-plane rate and δ2' from four rounded Q30 x Q20 products (Q20, |.| < 2^32); δ1' from the
 * in-plane magnitude times the reciprocal mantissa, rounded once to Q20. False when a rate leaves
 * ±INT32_MAX. */
static bool StageRates(uint32_t phase, const Q31NutationTrig *t, const ConeattVector3_q31 *w,
                       Q31Rates *k)
{
    int32_t s;
    int32_t c;
    int64_t inPlane;
    int64_t nutation;
    int64_t precession;
    uint64_t product;
    ConeattSinCos_q31(phase, &s, &c);
    inPlane = Q31MulRS(c, w->y, 30) + Q31MulRS(s, w->z, 30);
    nutation = Q31MulRS(c, w->z, 30) - Q31MulRS(s, w->y, 30);
    /* |inPlane| < 2^32; δ1' = -inPlane·recip·2^(lz - 33), 33 - lz in [2, 32]: a product of
     * 2^63 or more is out of range (and would overflow the rounding) */
    product = Q31MulU64((uint32_t)Q31AbsU64(inPlane), t->recip);
    if (product >= (UINT64_C(1) << 63)) {
        return false;
    }
    precession = Q31RoundSigned(product, inPlane > 0, 33u - t->lz);
    if (!RateInt32(precession, &k->precession) || !RateInt32(nutation, &k->nutation) ||
        !RateInt32(Q31MulRU(k->precession, t->omc, 31), &k->spinLessX)) {
        return false;
    }
    return true;
}

ConeattStatus ConeattConeRatesFromBody_q31(const ConeattCone_q31 *angles,
                                           const ConeattVector3_q31 *bodyRates,
                                           int32_t sinNutationLimitQ30,
                                           ConeattConeRates_q31 *coneRates)
{
    Q31NutationTrig t;
    Q31Rates rates;
    ConeattConeRates_q31 out;
    if (angles == NULL || bodyRates == NULL || coneRates == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!NutationTrigFull(angles->nutation, sinNutationLimitQ30, &t)) {
        return CONEATT_ERR_SINGULAR_NUTATION;
    }
    if (!StageRates(angles->precession - angles->spin, &t, bodyRates, &rates)) {
        return CONEATT_ERR_INPUT_RANGE;
    }
    out.precession = rates.precession;
    out.nutation = rates.nutation;
    if (!RateInt32((int64_t)rates.spinLessX + (int64_t)bodyRates->x, &out.spin)) {
        return CONEATT_ERR_INPUT_RANGE;
    }
    *coneRates = out;
    return CONEATT_OK;
}

/* ---- the correction ---------------------------------------------------------------------------- */

bool Q31StepIncrement(const ConeattState_q31 *st, int64_t sum, int64_t *inc)
{
    return Q31MulShift(sum, st->stepMant, (uint32_t)st->stepShift, inc);
}

/* Eq. (15): the radial phase δ1 - δ3 seen by the radial gyros, atan2(ωz, ωy) (binary angle; the
 * constant offset of π cancels in the increments of eq. 16, as in coneatt_impl.inc), with |ω_r|
 * from the same CORDIC: |ω_r| = *mag·2^-*shift. */
static uint32_t RadialPhase(const ConeattVector3_q31 *w, uint32_t *mag, int32_t *shift)
{
    return Q31Polar(w->z, w->y, mag, shift);
}

/* Eqs. (20)–(22): the integrand of Sum 2 without ωx, ∓|ω_r|·cot δ2ref (sign of ωx, eq. 20), Q20;
 * false when it leaves ±INT32_MAX. */
static bool PhaseRateIntegrandLessX(const ConeattState_q31 *st, const ConeattVector3_q31 *w,
                                    uint32_t mag, int32_t shift, int32_t *lessX)
{
    uint64_t magnitude;
    bool negative;
    if (!Q31ShiftRoundU64(Q31MulU64(mag, st->cotMant), shift + (int32_t)st->cotShift,
                          &magnitude) ||
        magnitude > (uint64_t)INT32_MAX) {
        return false;
    }
    negative = (w->x >= 0) ? (st->cotNegative == 0u) : (st->cotNegative != 0u);
    *lessX = negative ? -(int32_t)magnitude : (int32_t)magnitude;
    return true;
}

/* Eq. (16): the increment from radial phase a to b (T48), its 2π ambiguity resolved with the
 * increment predicted from the gyro integral of eq. (22) (T48). */
static int64_t RadialPhaseIncrement(uint32_t phaseA, uint32_t phaseB, int64_t predicted)
{
    const int64_t d = (int64_t)Q31WrapInt32(phaseB - phaseA) * INT64_C(65536); /* |d| <= 2^47 */
    const int64_t turns = Q31Asr64((predicted - d) + (Q31_TURN_T48 / 2), 48u);
    return d + turns * Q31_TURN_T48;
}

/* Sum 2 of eq. (22) over one step, T48: h/6·Σ(ωx - ±|ω_r|/tan δ2), Simpson weights 1, 4, 1 (the
 * quadrature RK4 applies to ωx). simpsonX = ωx0 + 4ωx1 + ωx2, lessX, all Q20. */
static bool Sum2Step(const ConeattState_q31 *st, int64_t simpsonX, const int32_t lessX[3],
                     int64_t *sum2)
{
    const int64_t total = simpsonX + (int64_t)lessX[0] + (4 * (int64_t)lessX[1]) + lessX[2];
    return Q31StepIncrement(st, total, sum2);
}

/* The per-sample part of the correction: the radial phase (eq. 15) and the Sum 2 integrand less
 * ωx (eq. 22) of one sample. 1: computed; 0: the radial phase is not observable (|ω_r| <= the
 * settings' minimum, |ω_r| from the CORDIC, within 2^-25); -1: a value out of its format. A pure
 * function of the sample and the settings, so the values of sample k+2 are kept in the state for
 * the next step's sample k. */
static int32_t SampleRadial(const ConeattState_q31 *st, const ConeattVector3_q31 *w,
                            Q31Radial *out)
{
    uint32_t mag;
    int32_t shift;
    uint64_t radial; /* |ω_r|, Q20 */
    const uint32_t phase = RadialPhase(w, &mag, &shift);
    if (!Q31ShiftRoundU64((uint64_t)mag, shift, &radial) ||
        !(radial > (uint64_t)(uint32_t)st->minRadialRate)) {
        return 0;
    }
    if (!PhaseRateIntegrandLessX(st, w, mag, shift, &out->lessX)) {
        return -1;
    }
    out->phase = phase;
    out->valid = 1u;
    return 1;
}

int32_t Q31RollErrorStep(const ConeattState_q31 *st, const ConeattVector3_q31 *const w[3],
                         int64_t simpsonX, int64_t *err, Q31Radial *last)
{
    Q31Radial r[3];
    int32_t lessX[3];
    int64_t sum1 = 0;
    int64_t sum2;
    uint32_t i;
    for (i = 0u; i < 3u; i++) {
        if (i == 0u && st->cacheValid == 1u) {
            r[0].lessX = st->cacheLessX;
            r[0].phase = st->cachePhase;
            r[0].valid = 1u;
        } else {
            const int32_t status = SampleRadial(st, w[i], &r[i]);
            if (status <= 0) {
                return status;
            }
        }
        lessX[i] = r[i].lessX;
    }
    *last = r[2];
    for (i = 0u; i < 2u; i++) {
        /* predicted increment over one sample interval: -(g_i + g_i+1)/2·Δt (trapezoid), with
         * Δt = 3·(h/6): -1.5·(g_i + g_i+1)·(h/6) */
        const int64_t gSum =
            (int64_t)w[i]->x + w[i + 1u]->x + (int64_t)lessX[i] + (int64_t)lessX[i + 1u];
        int64_t t;
        if (!Q31StepIncrement(st, gSum, &t) || t >= (Q31_T48_BOUND / 2) ||
            t <= -(Q31_T48_BOUND / 2)) {
            return -1;
        }
        sum1 += RadialPhaseIncrement(r[i].phase, r[i + 1u].phase, -(t + Q31RoundAsr64(t, 1u)));
    }
    if (!Sum2Step(st, simpsonX, lessX, &sum2)) {
        return -1;
    }
    if (sum1 + sum2 >= Q31_T48_BOUND / 2 || sum1 + sum2 <= -(Q31_T48_BOUND / 2)) {
        return -1;
    }
    *err = sum1 + sum2;
    return 1;
}

/* ---- RK4 --------------------------------------------------------------------------------------- */

/* round(rate·halfMant / 2^halfShift) modulo 2^32: the stage offset of a Q20 rate over h/2 = 1/fs
 * as a binary angle (exact modulo one turn up to the rounding). |rate| < 2^34 and halfShift >= 22
 * keep the product below 2^44 (Q31MulShift cannot fail; a failure is reported all the same). */
static bool StageOffset(const ConeattState_q31 *st, int64_t rate, uint32_t *offset)
{
    int64_t q;
    if (!Q31MulShift(rate, st->halfMant, (uint32_t)st->halfShift, &q)) {
        return false;
    }
    *offset = (uint32_t)((uint64_t)q & 0xFFFFFFFFu);
    return true;
}

/* Eqs. (27)–(31): one RK4 step of h = 2/fs; K1 at sample k, K2 and K3 at k+1, K4 at k+2; the
 * stages carry φ = δ1 - δ3 and δ2 (binary angles, offsets h/2, h/2, h), as in coneatt_impl.inc.
 * correctionRate is Δε/h (Q20, |.| < 2^33), removed from ωx inside the step. The stage rates are int32 Q20,
 * their weighted sums int64 (< 6·2^31), the increments T48. */
ConeattStatus Q31Rk4Step(const ConeattState_q31 *st, const ConeattVector3_q31 *const w[3],
                         int64_t correctionRate, Q31Increment *inc)
{
    static const uint8_t stageSample[4] = { 0u, 1u, 1u, 2u };
    static const uint8_t stageWeight[4] = { 1u, 2u, 2u, 1u };
    const uint32_t phase0 = st->precession.angle - st->spin.angle;
    Q31NutationTrig t0;
    uint32_t phaseOffset = 0u;
    uint32_t nutationOffset = 0u;
    int64_t sumPrecession = 0;
    int64_t sumNutation = 0;
    int64_t sumSpin = 0;
    uint32_t i;
    if (!NutationTrigFull(st->nutation, st->sinNutationLimit, &t0)) {
        return CONEATT_ERR_SINGULAR_NUTATION;
    }
    for (i = 0u; i < 4u; i++) {
        const ConeattVector3_q31 *wi = w[stageSample[i]];
        const int64_t weight = (int64_t)stageWeight[i];
        Q31NutationTrig t = t0;
        Q31Rates k;
        int64_t phaseRate;
        if (i > 0u && !NutationTrigMove(st->nutation + nutationOffset, st->sinNutationLimit, &t)) {
            return CONEATT_ERR_SINGULAR_NUTATION;
        }
        if (!StageRates(phase0 + phaseOffset, &t, wi, &k)) {
            return CONEATT_ERR_INPUT_RANGE;
        }
        /* φ' = δ1' - δ3', |φ'| < 3·2^31 + 2^33 < 2^34 */
        phaseRate = (int64_t)k.precession -
                    ((int64_t)k.spinLessX + ((int64_t)wi->x - correctionRate));
        if (!StageOffset(st, phaseRate, &phaseOffset) ||
            !StageOffset(st, (int64_t)k.nutation, &nutationOffset)) {
            return CONEATT_ERR_INPUT_RANGE;
        }
        if (i == 2u) { /* K4 at a full step h = 2·(h/2) */
            phaseOffset *= 2u;
            nutationOffset *= 2u;
        }
        sumPrecession += weight * k.precession;
        sumNutation += weight * k.nutation;
        sumSpin += weight * k.spinLessX;
    }
    if (!Q31StepIncrement(st, sumPrecession, &inc->precession) ||
        !Q31StepIncrement(st, sumNutation, &inc->nutation) ||
        !Q31StepIncrement(st, sumSpin, &inc->spinLessX)) {
        return CONEATT_ERR_INPUT_RANGE;
    }
    return CONEATT_OK;
}
