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
    x = Q31RoundAsr64(
            (int64_t)coneRates->precession * ((int64_t)cosNutation - CONEATT_Q31_TRIG_ONE), 30) +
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

#define Q31_PI_Q29       1686629713 /* round(π·2^29) */
#define Q31_ROTATE_LIMIT 65536      /* |Δ| (BAM) rotated to second order: 9.6e-5 rad */
#define Q31_NEWTON_LIMIT 131072     /* 1/sin refined by one Newton step within 2^-14 */

/* Q30 -> Q31, 1.0 saturated to INT32_MAX (an error of 2^-31). */
static int32_t Q31Trig31(int32_t v)
{
    return (v >= CONEATT_Q31_TRIG_ONE) ? INT32_MAX : (v * 2);
}

static uint32_t OneMinusCos(int32_t cosQ30)
{
    const uint64_t v = (uint64_t)((int64_t)CONEATT_Q31_TRIG_ONE - cosQ30) << 1;
    return (v > (uint64_t)UINT32_MAX) ? UINT32_MAX : (uint32_t)v;
}

static int32_t ClampTrig(int32_t v)
{
    if (v > CONEATT_Q31_TRIG_ONE) {
        return CONEATT_Q31_TRIG_ONE;
    }
    return (v < -CONEATT_Q31_TRIG_ONE) ? -CONEATT_Q31_TRIG_ONE : v;
}

/* sin and cos (Q30) of a + Δ from those of a, |Δ| < Q31_ROTATE_LIMIT: the rotation to second
 * order, s' = s + c·dx - s·dx²/2, c' = c - s·dx - c·dx²/2 (dx = Δ in rad; the dropped dx³/6 <
 * 1.5e-13). dx in Q43 from one high word; dx² (Q40, < 2^13.3) and the dx²/2 terms (< 5 LSB) from
 * 16-bit parts, one MULS each. Error <= 1.2 LSB Q30 beyond that of (s, c). */
static void RotateTrig(int32_t delta, int32_t *sinQ30, int32_t *cosQ30)
{
    const int32_t s = *sinQ30;
    const int32_t c = *cosQ30;
    const int32_t dx = Q31MulHiR(delta * 32768, Q31_PI_Q29);   /* Q43, |dx| < 2^29.7 */
    const int32_t dxh = dx >> 15;                              /* Q28 */
    const int32_t q = (dxh * dxh) >> 16;                       /* dx² Q40 */
    const int32_t sHalf = (((s >> 15) * q) + (1 << 25)) >> 26; /* s·dx²/2, Q30 */
    const int32_t cHalf = (((c >> 15) * q) + (1 << 25)) >> 26;
    *sinQ30 = ClampTrig(s + ((Q31MulHiR(c, dx) + 1024) >> 11) - sHalf);
    *cosQ30 = ClampTrig(c - ((Q31MulHiR(s, dx) + 1024) >> 11) - cHalf);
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

/* The trigonometry of a stage's δ2 from the step's (t0): the same when δ2 did not move; when it
 * moved by less than Q31_ROTATE_LIMIT, sin and cos rotated (RotateTrig) and 1/sin refined by one
 * Newton step from the step's value when that is within 2^-14 (so within ~2^-28 after it);
 * otherwise computed in full. */
static bool NutationTrigMove(uint32_t nutation, int32_t sinLimit, const Q31NutationTrig *t0,
                             Q31NutationTrig *t)
{
    const int32_t off = Q31WrapInt32(nutation - t0->angle);
    int32_t s = t0->sin;
    int32_t c = t0->cos;
    if (off == 0) {
        *t = *t0;
        return true;
    }
    if (off > -Q31_ROTATE_LIMIT && off < Q31_ROTATE_LIMIT) {
        RotateTrig(off, &s, &c);
        if (s < sinLimit || s <= 0) {
            return false;
        }
        if (Q31Clz32((uint32_t)s) == t0->lz) {
            const uint32_t m = (uint32_t)s << t0->lz;
            const int32_t e = (int32_t)Q31Asr64(Q31RemainderFromHalf(Q31MulU64(m, t0->recip)), 32);
            if (e > -Q31_NEWTON_LIMIT && e < Q31_NEWTON_LIMIT) {
                const int64_t next = (int64_t)t0->recip + Q31MulHiRU(2 * e, t0->recip);
                t->recip = (next > (int64_t)UINT32_MAX) ? UINT32_MAX : (uint32_t)next;
                t->lz = t0->lz;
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

/* Eq. (4): cone-attitude rates from body rates, for the phase φ = δ1 - δ3 (its sin and cos, Q30)
 * and the nutation's trigonometry. The spin rate without its ωx term, as in coneatt_impl.inc:
 *   δ1' = -(cos φ ωy + sin φ ωz)/sin δ2,  δ2' = -sin φ ωy + cos φ ωz,
 *   δ3' - ωx = δ1'·(1 - cos δ2).
 * The in-plane rate and δ2' from four rounded high words Q31 x Q20 -> Q19 (|.| < 2^30.5); δ1' from
 * the in-plane rate times the reciprocal mantissa, rounded once to Q20; δ3' - ωx from the exact
 * 64-bit product (its rounding is not dithered by the rotation, so it keeps Q20). False when a
 * rate leaves ±INT32_MAX. */
static bool StageRates(int32_t sinPhase, int32_t cosPhase, const Q31NutationTrig *t,
                       const ConeattVector3_q31 *w, Q31Rates *k)
{
    const int32_t s = Q31Trig31(sinPhase);
    const int32_t c = Q31Trig31(cosPhase);
    int32_t inPlane;
    int64_t nutation;
    int64_t precession;
    /* Q31 x Q20 high words: Q19, |.| < 2^30 each */
    inPlane = Q31MulHiR(c, w->y) + Q31MulHiR(s, w->z);
    nutation = 2 * ((int64_t)Q31MulHiR(c, w->z) - (int64_t)Q31MulHiR(s, w->y));
    /* δ1' = -inPlane·recip·2^(lz - 32) (Q20): one high word when inPlane·2^lz fits 31 bits,
     * otherwise the 64-bit product rounded by 32 - lz in [1, 31] */
    if (inPlane < (INT32_C(1) << (31u - t->lz)) && inPlane > -(INT32_C(1) << (31u - t->lz))) {
        precession = -(int64_t)Q31MulHiRU(Q31WrapInt32((uint32_t)inPlane << t->lz), t->recip);
    } else {
        const uint64_t product = Q31MulU64(Q31AbsU32(inPlane), t->recip);
        precession = Q31RoundSigned(product, inPlane > 0, 32u - t->lz);
    }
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
    int32_t s;
    int32_t c;
    if (angles == NULL || bodyRates == NULL || coneRates == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!NutationTrigFull(angles->nutation, sinNutationLimitQ30, &t)) {
        return CONEATT_ERR_SINGULAR_NUTATION;
    }
    ConeattSinCos_q31(angles->precession - angles->spin, &s, &c);
    if (!StageRates(s, c, &t, bodyRates, &rates)) {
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
    if (!Q31ShiftRoundU64(Q31MulU64(mag, st->cotMant), shift + (int32_t)st->cotShift, &magnitude) ||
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
static int32_t SampleRadial(const ConeattState_q31 *st, const ConeattVector3_q31 *w, Q31Radial *out)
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
    const uint32_t sh = (uint32_t)st->halfShift;
    int64_t q;
    if (rate <= Q31_RATE_MAX && rate >= -Q31_RATE_MAX) {
        /* one high word, then the rest of the shift (rounded) or a left shift for sh < 32
         * (offsets then on a grid of 2^(32 - sh) <= 2^10 BAM, fs < 652 Hz) */
        const int32_t p = Q31MulHiRU((int32_t)rate, st->halfMant);
        if (sh >= 32u) {
            *offset = (sh == 32u) ? (uint32_t)p : (uint32_t)Q31RoundAsr64((int64_t)p, sh - 32u);
        } else {
            *offset = (uint32_t)p << (32u - sh);
        }
        return true;
    }
    if (!Q31MulShift(rate, st->halfMant, sh, &q)) {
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
    const uint32_t phase0 = st->precession.angle - st->spin.angle;
    Q31NutationTrig t0;
    uint32_t phaseOffset = 0u;
    uint32_t nutationOffset = 0u;
    uint32_t lastOffset = 0u; /* stage 2's phase offset, for stage 3 */
    int32_t sinPhase = 0;
    int32_t cosPhase = 0;
    int64_t sumPrecession = 0;
    int64_t sumNutation = 0;
    int64_t sumSpin = 0;
    uint32_t i;
    if (!NutationTrigFull(st->nutation, st->sinNutationLimit, &t0)) {
        return CONEATT_ERR_SINGULAR_NUTATION;
    }
    for (i = 0u; i < 4u; i++) {
        const ConeattVector3_q31 *wi = w[stageSample[i]];
        Q31NutationTrig moved;
        const Q31NutationTrig *t = &t0;
        Q31Rates k;
        int64_t phaseRate;
        if (i > 0u) {
            if (!NutationTrigMove(st->nutation + nutationOffset, st->sinNutationLimit, &t0,
                                  &moved)) {
                return CONEATT_ERR_SINGULAR_NUTATION;
            }
            t = &moved;
        }
        if (i == 2u && Q31WrapInt32(phaseOffset - lastOffset) > -Q31_ROTATE_LIMIT &&
            Q31WrapInt32(phaseOffset - lastOffset) < Q31_ROTATE_LIMIT) {
            /* stage 3's phase is stage 2's moved by the difference of two h/2 offsets */
            RotateTrig(Q31WrapInt32(phaseOffset - lastOffset), &sinPhase, &cosPhase);
        } else {
            ConeattSinCos_q31(phase0 + phaseOffset, &sinPhase, &cosPhase);
        }
        lastOffset = phaseOffset;
        if (!StageRates(sinPhase, cosPhase, t, wi, &k)) {
            return CONEATT_ERR_INPUT_RANGE;
        }
        /* φ' = δ1' - δ3', |φ'| < 3·2^31 + 2^33 < 2^34 */
        phaseRate =
            (int64_t)k.precession - ((int64_t)k.spinLessX + ((int64_t)wi->x - correctionRate));
        if (!StageOffset(st, phaseRate, &phaseOffset) ||
            !StageOffset(st, (int64_t)k.nutation, &nutationOffset)) {
            return CONEATT_ERR_INPUT_RANGE;
        }
        if (i == 2u) { /* K4 at a full step h = 2·(h/2) */
            phaseOffset *= 2u;
            nutationOffset *= 2u;
        }
        /* weights 1, 2, 2, 1 */
        sumPrecession += (int64_t)k.precession;
        sumNutation += (int64_t)k.nutation;
        sumSpin += (int64_t)k.spinLessX;
        if (i == 1u || i == 2u) {
            sumPrecession += (int64_t)k.precession;
            sumNutation += (int64_t)k.nutation;
            sumSpin += (int64_t)k.spinLessX;
        }
    }
    if (!Q31StepIncrement(st, sumPrecession, &inc->precession) ||
        !Q31StepIncrement(st, sumNutation, &inc->nutation) ||
        !Q31StepIncrement(st, sumSpin, &inc->spinLessX)) {
        return CONEATT_ERR_INPUT_RANGE;
    }
    return CONEATT_OK;
}
