/*
 * coneatt_impl.inc — the cone-attitude update and the radial-gyro roll correction, written once and
 * compiled per precision by coneatt_f32.c (float) and coneatt_f64.c (double), in the twin
 * vocabulary of coneatt_twin.h (CA_REAL, CA_NAME, CA_C, CA_SIN ... CA_FMA, the constants); the
 * float32 twin sets CA_OWN_MATH to 1: the update then uses only the primitives of coneatt_math.inc
 * (own sin/cos/atan2, maximum errors measured in tests/unit/test_coneatt_math.c) and sqrt.
 *
 * Where each equation of the paper lives:
 *   eq. (3)          ConeattBodyRatesFromCone       body rates from the cone attitude
 *   eq. (4)          ConeRatesFromBodySplit          cone-attitude rates from body rates
 *                    (+ ConeattConeRatesFromBody, the public wrapper)
 *   eqs. (27)–(31)   Rk4Step                         RK4 over samples k, k+1, k+2
 *   eq. (15)         RadialPhase                     δ1 − δ3 from the radial gyros
 *   eq. (16)         RadialPhaseIncrement            Σ of eq. (15), unwrapped
 *   eqs. (20)–(22)   PhaseRateIntegrandLessX, Sum2Step  δ3' − δ1' from the gyros, integrated
 *   eqs. (25)–(26)   RollErrorStep                   Δε = Sum1 + Sum2, applied to δ3
 *
 * Precision. At 300 rev/s the total roll after 120 s is 2.3e5 rad; float32 resolves 6e-8 of a
 * value, so a plain float accumulator would lose ~0.8° (and a constant rounding of h·ωx adds as
 * much again). The large terms are therefore carried as unevaluated sums hi + lo (error-free
 * TwoSum/TwoProd with fma), and angles are wrapped with whole revolutions counted apart. Only the
 * terms that integrate to large totals need it: the Simpson sum of ωx and the radial phase.
 */

#define CA_GUARD UINT32_C(0x434F4E45) /* "CONE" */

#include "coneatt_math.inc"

/* ---- error-free transformations ------------------------------------------------------------- */

/* s + e == a + b exactly (Knuth's TwoSum, valid for any magnitudes). */
static inline void CA_NAME(TwoSum)(CA_REAL a, CA_REAL b, CA_REAL *s, CA_REAL *e)
{
    const CA_REAL sum = a + b;
    const CA_REAL bVirtual = sum - a;
    const CA_REAL aVirtual = sum - bVirtual;
    *s = sum;
    *e = (a - aVirtual) + (b - bVirtual);
}

/* hi + lo ≈ (aHi + aLo)·(bHi + bLo), with the head product's rounding error kept exactly (fma). */
static CA_INLINE void CA_NAME(TwoProd)(CA_REAL aHi, CA_REAL aLo, CA_REAL bHi, CA_REAL bLo,
                                       CA_REAL *hi, CA_REAL *lo)
{
    const CA_REAL p = aHi * bHi;
    *hi = p;
    *lo = CA_FMA(aHi, bHi, -p) + (aHi * bLo + aLo * bHi);
}

/* Rounds x / 2π to the nearest integer into *n. With the default settings |x| stays far below
 * 2^24 rad, but the settings allow nutation limits so small (and rates so large) that one step's
 * increment can exceed any integer range or overflow to ±Inf: the conversion is only made for
 * |x / 2π| < 2^30 and false returned otherwise (x NaN included), so the caller refuses the step
 * instead of converting out of range, which is undefined behaviour (C99 6.3.1.4). */
#define CA_MAX_TURNS CA_C(1073741824.0) /* 2^30 */
static bool CA_NAME(NearestTurns)(CA_REAL x, int32_t *n)
{
    const CA_REAL turns = x * CA_INV_TWO_PI;
    if (!(CA_FABS(turns) < CA_MAX_TURNS)) {
        *n = 0;
        return false;
    }
    *n = (int32_t)(turns >= CA_C(0.0) ? turns + CA_C(0.5) : turns - CA_C(0.5));
    return true;
}

/* hi + lo − n·2π, exactly up to the last rounding of lo. */
CA_COLD static void CA_NAME(SubtractTurns)(int32_t n, CA_REAL *hi, CA_REAL *lo)
{
    const CA_REAL nReal = (CA_REAL)n;
    const CA_REAL turnsHi = nReal * CA_TWO_PI_HI;
    const CA_REAL turnsErr = CA_FMA(nReal, CA_TWO_PI_HI, -turnsHi);
    CA_REAL s;
    CA_REAL e;
    CA_NAME(TwoSum)(*hi, -turnsHi, &s, &e);
    *hi = s;
    *lo = *lo + e - turnsErr - nReal * CA_TWO_PI_LO;
}

/* Below this |x| NearestTurns(x) is 0 in both twins (x/2π < 0.4999996 even after rounding; just
 * below π the float64 product can round to 0.5 and give 1): AngleAddWrap stops there. */
#define CA_WRAPPED CA_C(3.14159)

/* AngleAdd's wrapping part (out of line: taken only when the sum s + lo left [-π, π)). */
CA_COLD static bool CA_NAME(AngleAddWrap)(CA_NAME(ConeattAngle) * angle, CA_REAL sum,
                                          CA_REAL sumLow)
{
    int64_t revolutions = (int64_t)angle->revolutions;
    CA_REAL s = sum;
    CA_REAL lo = sumLow;
    uint32_t pass;
    for (pass = 0u; pass < 2u; ++pass) {
        int32_t turns = 0;
        /* after the first pass |s| < CA_WRAPPED is the usual case, where NearestTurns finds 0 */
        if (((pass == 0u) || !(CA_FABS(s) < CA_WRAPPED)) && !CA_NAME(NearestTurns)(s, &turns)) {
            return false;
        }
        if (turns == 0) {
            break;
        }
        revolutions += (int64_t)turns;
        if ((revolutions > (int64_t)INT32_MAX) || (revolutions < (int64_t)INT32_MIN)) {
            return false;
        }
        CA_NAME(SubtractTurns)(turns, &s, &lo);
        CA_NAME(TwoSum)(s, lo, &s, &lo);
    }
    angle->revolutions = (int32_t)revolutions;
    angle->angle = s;
    angle->angleLow = lo;
    return true;
}

/* angle += incHi + incLo, keeping the wrapped part near [-π, π) and counting revolutions. False,
 * with *angle untouched, when the sum is not finite, too large to wrap (NearestTurns) or would
 * take the revolution count out of int32 (signed overflow is undefined behaviour). A second pass
 * wraps what the first leaves when the sum is so large (float32: above ~2^22 turns) that x/2π
 * itself is rounded to the wrong turn; for every ordinary increment it finds 0 turns. */
static CA_INLINE bool CA_NAME(AngleSum)(CA_REAL angle, CA_REAL angleLow, CA_REAL incHi,
                                        CA_REAL incLo, CA_REAL *sum, CA_REAL *sumLow);

static CA_INLINE bool CA_NAME(AngleAdd)(CA_NAME(ConeattAngle) * angle, CA_REAL incHi, CA_REAL incLo)
{
    CA_REAL s;
    CA_REAL lo;
    if (CA_NAME(AngleSum)(angle->angle, angle->angleLow, incHi, incLo, &s, &lo)) {
        /* no wrap (the usual case): NearestTurns would find 0 turns */
        angle->angle = s;
        angle->angleLow = lo;
        return true;
    }
    return CA_NAME(AngleAddWrap)(angle, s, lo);
}

/* AngleAdd's sum before the wrap: (angle + angleLow) + (incHi + incLo) as the renormalised pair
 * *sum + *sumLow; true when |*sum| < π, where AngleAdd stores the pair as it is (false also for
 * a sum that is not finite). The update sums its angles with it and commits them only when all
 * are in range (AngleAddWrap otherwise). */
static CA_INLINE bool CA_NAME(AngleSum)(CA_REAL angle, CA_REAL angleLow, CA_REAL incHi,
                                        CA_REAL incLo, CA_REAL *sum, CA_REAL *sumLow)
{
    CA_REAL s;
    CA_REAL e;
    CA_REAL lo;
    CA_REAL t;
    CA_NAME(TwoSum)(angle, incHi, &s, &e);
    lo = angleLow + e + incLo;
    /* renormalise s + lo (|lo| is below ulp(s) except when s cancelled to near 0, where the sum
     * is exact anyway): Fast2Sum */
    t = s + lo;
    lo = lo - (t - s);
    *sum = t;
    *sumLow = lo;
    return CA_FABS(t) < CA_C(3.14159265358979323846);
}

CA_COLD static void CA_NAME(AngleSet)(CA_NAME(ConeattAngle) * angle, CA_REAL value)
{
    angle->revolutions = 0;
    angle->angle = CA_C(0.0);
    angle->angleLow = CA_C(0.0);
    /* cannot fail: |value| <= 1e6 rad (SettingsValid) or 0 */
    (void)CA_NAME(AngleAdd)(angle, value, CA_C(0.0));
}

double CA_NAME(ConeattAngleToDouble)(const CA_NAME(ConeattAngle) * angle)
{
    if (angle == NULL) {
        return 0.0;
    }
    return (double)angle->revolutions * 6.283185307179586 + (double)angle->angle +
           (double)angle->angleLow;
}

/* ---- the equations ------------------------------------------------------------------------- */

static bool CA_NAME(IsFinite)(CA_REAL x);
static bool CA_NAME(VectorFinite)(const CA_NAME(ConeattVector3) * v);
static bool CA_NAME(ConeFinite)(const CA_NAME(ConeattCone) * c);

/* Eq. (3): body rates from the cone attitude (δ1, δ2, δ3) and its rates. */
ConeattStatus CA_NAME(ConeattBodyRatesFromCone)(const CA_NAME(ConeattCone) * angles,
                                                const CA_NAME(ConeattCone) * coneRates,
                                                CA_NAME(ConeattVector3) * bodyRates)
{
    CA_REAL phase;
    CA_REAL cosPhase;
    CA_REAL sinPhase;
    CA_REAL sinNutation;
    CA_NAME(ConeattVector3) w;
    if (angles == NULL || coneRates == NULL || bodyRates == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!CA_NAME(ConeFinite)(angles) || !CA_NAME(ConeFinite)(coneRates)) {
        return CONEATT_ERR_NON_FINITE_INPUT;
    }
    phase = angles->precession - angles->spin;
    cosPhase = CA_COS(phase);
    sinPhase = CA_SIN(phase);
    sinNutation = CA_SIN(angles->nutation);
    w.x = coneRates->precession * (CA_COS(angles->nutation) - CA_C(1.0)) + coneRates->spin;
    w.y = -coneRates->precession * cosPhase * sinNutation - coneRates->nutation * sinPhase;
    w.z = -coneRates->precession * sinPhase * sinNutation + coneRates->nutation * cosPhase;
    if (!CA_NAME(VectorFinite)(&w)) {
        return CONEATT_ERR_INPUT_RANGE; /* finite inputs, overflowing result */
    }
    *bodyRates = w;
    return CONEATT_OK;
}

/* Eq. (4): cone-attitude rates from body rates, for the phase φ = δ1 − δ3 and the nutation δ2
 * given by their cosines and sines. The spin rate is returned WITHOUT its ωx term (spinRateLessX = δ3' − ωx) so the caller can
 * integrate the large ωx term in extended precision. Fails when sin δ2 < sinNutationLimit. */
static inline ConeattStatus CA_NAME(ConeRatesFromBodySplit)(
    CA_REAL cosPhase, CA_REAL sinPhase, CA_REAL cosNutation, CA_REAL sinNutation,
    const CA_NAME(ConeattVector3) * w, CA_REAL sinNutationLimit, CA_NAME(ConeattCone) * rates)
{
    CA_REAL minusInPlane; /* −(cos φ·ωy + sin φ·ωz) */
    if (!(sinNutation >= sinNutationLimit)) {
        return CONEATT_ERR_SINGULAR_NUTATION;
    }
    minusInPlane = CA_FMA(-cosPhase, w->y, -(sinPhase * w->z));
    rates->precession = minusInPlane / sinNutation;
    rates->nutation = CA_FMA(cosPhase, w->z, -(sinPhase * w->y));
    /* tan(δ2/2) = sin δ2/(1 + cos δ2): no cancellation at small nutation */
    rates->spin = minusInPlane * (sinNutation / (CA_C(1.0) + cosNutation));
    return CONEATT_OK;
}

ConeattStatus CA_NAME(ConeattConeRatesFromBody)(const CA_NAME(ConeattCone) * angles,
                                                const CA_NAME(ConeattVector3) * bodyRates,
                                                CA_REAL sinNutationLimit,
                                                CA_NAME(ConeattCone) * coneRates)
{
    CA_NAME(ConeattCone) rates;
    ConeattStatus status;
    if (angles == NULL || bodyRates == NULL || coneRates == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!CA_NAME(ConeFinite)(angles) || !CA_NAME(VectorFinite)(bodyRates) ||
        !CA_NAME(IsFinite)(sinNutationLimit)) {
        return CONEATT_ERR_NON_FINITE_INPUT;
    }
    /* the public helper takes any angle: the C library's sin/cos, not the update's own ones */
    {
        const CA_REAL phase = angles->precession - angles->spin;
        status = CA_NAME(ConeRatesFromBodySplit)(CA_COS(phase), CA_SIN(phase),
                                                 CA_COS(angles->nutation), CA_SIN(angles->nutation),
                                                 bodyRates, sinNutationLimit, &rates);
    }
    if (status != CONEATT_OK) {
        return status;
    }
    rates.spin += bodyRates->x;
    if (!CA_NAME(ConeFinite)(&rates)) {
        return CONEATT_ERR_INPUT_RANGE; /* finite inputs, overflowing result */
    }
    *coneRates = rates;
    return CONEATT_OK;
}

/* Eq. (15): the radial phase δ1 − δ3 seen by the radial gyros, atan(ωz/ωy), taken with atan2 so
 * the quadrant is kept. The true phase is this plus π when δ1' > 0 (eq. 14: (ωy, ωz) =
 * −δ1' sin δ2 (cos φ, sin φ)); the constant offset cancels in the increments eq. (16) sums. */
static CA_INLINE CA_REAL CA_NAME(RadialPhase)(const CA_NAME(ConeattVector3) * w)
{
    return CA_NAME(Atan2)(w->z, w->y);
}

/* RadialPhase out of line: sample k's phase when the previous step did not leave it (the first
 * step, or after an uncorrected one). */
CA_COLD static CA_REAL CA_NAME(RadialPhaseCold)(const CA_NAME(ConeattVector3) * w)
{
    return CA_NAME(RadialPhase)(w);
}

/* Eqs. (20)–(22): the integrand of Sum 2, δ3' − δ1' = ωx − δ1'cos δ2, with
 * δ1'cos δ2 = ±sqrt(ωy² + ωz²)/tan δ2 and the sign of ωx (eq. 20), δ2 the reference nutation;
 * radialSq = ωy² + ωz². */
static CA_REAL CA_NAME(PhaseRateIntegrandLessX)(CA_REAL radialSq, CA_REAL wx,
                                                CA_REAL cotReferenceNutation)
{
    const CA_REAL precessionCosNutation = CA_SQRT(radialSq) * cotReferenceNutation;
    return wx >= CA_C(0.0) ? -precessionCosNutation : precessionCosNutation;
}

/* Eq. (16): increment of the radial phase from phase a to phase b (eq. 15 values), as hi + lo.
 * The raw difference is exact (TwoSum), so summed increments telescope and never accumulate
 * round-off; the 2π ambiguity is resolved with the increment predicted from the gyro integral of
 * eq. (22), predicted = −(Sum 2 integrand) integrated over the interval, so the unwrap holds even
 * past π per sample. False when the predicted increment is beyond the turn arithmetic
 * (NearestTurns): no unwrap. */
static CA_INLINE bool CA_NAME(RadialPhaseIncrement)(CA_REAL phaseA, CA_REAL phaseB,
                                                    CA_REAL predicted, CA_REAL *hi, CA_REAL *lo)
{
    CA_REAL d;
    CA_REAL e;
    int32_t turns;
    CA_NAME(TwoSum)(phaseB, -phaseA, &d, &e);
    {
        /* the usual case, a few turns at most: rounded by the float magic number */
        const CA_REAL t = (d - predicted) * CA_INV_TWO_PI;
        if (CA_FABS(t) < CA_C(1048576.0)) {
            const CA_REAL nearest = (t + CA_ROUND_TURNS) - CA_ROUND_TURNS;
            turns = (int32_t)nearest;
        } else {
            int32_t wide;
            if (!CA_NAME(NearestTurns)(d - predicted, &wide)) {
                return false;
            }
            turns = wide;
        }
    }
    if (turns != 0) {
        /* on copies (out of line): d and e keep their registers on the usual path */
        CA_REAL dd = d;
        CA_REAL ee = e;
        CA_NAME(SubtractTurns)(turns, &dd, &ee);
        d = dd;
        e = ee;
    }
    *hi = d;
    *lo = e;
    return true;
}

/* The three samples of one RK4 step and the Simpson sum of their ωx, h/6·(ωx_k + 4ωx_k+1 + ωx_k+2),
 * as hi + lo: RK4 weights the middle sample 4/6 (K2 and K3) and the ends 1/6. */
typedef struct {
    const CA_NAME(ConeattVector3) * w0; /* sample k */
    const CA_NAME(ConeattVector3) * w1; /* sample k+1 */
    const CA_NAME(ConeattVector3) * w2; /* sample k+2 */
    CA_REAL spinFromXHi;
    CA_REAL spinFromXLo;
} CA_NAME(StepSamples);

static CA_INLINE void CA_NAME(SimpsonX)(const CA_NAME(ConeattState) * st, CA_NAME(StepSamples) * s)
{
    CA_REAL a;
    CA_REAL ea;
    CA_REAL sumHi;
    CA_REAL eb;
    CA_NAME(TwoSum)(s->w0->x, s->w2->x, &a, &ea);
    CA_NAME(TwoSum)(a, CA_C(4.0) * s->w1->x, &sumHi, &eb);
    CA_NAME(TwoProd)
    (st->stepSixthHi, st->stepSixthLo, sumHi, ea + eb, &s->spinFromXHi, &s->spinFromXLo);
}

/* Eqs. (27)–(31): one RK4 step of h = 2/fs. K1 at sample k, K2 and K3 at the middle sample k+1
 * (x + h/2), K4 at sample k+2. Only φ = δ1 − δ3 and δ2 enter eq. (4), so the stages carry φ and δ2;
 * δ1 and δ3 get their increments at the end. The ωx part of δ3' is the Simpson sum above.
 * spinCorrectionRate is the roll correction of this step spread over it (Δε/h, eq. 26): the stages
 * then see the corrected phase, so the correction does not kick the precession (without it δ1
 * would oscillate with an amplitude of one step's roll error, k·ωx·h).
 * The stage angles are the step start's plus a small offset (h/2 or h times the previous stage's
 * rate): sin and cos are taken once at the step start (SinCos) and turned by each offset
 * (Rotate: a short polynomial and a complex multiply), which is the same value to float32
 * rounding, so RK4 stays RK4. */
typedef struct {
    CA_REAL precessionInc; /* Δδ1 (rad) */
    CA_REAL nutationInc;   /* Δδ2 (rad) */
    CA_REAL spinIncLessX;  /* Δδ3 without the ωx part (rad) */
} CA_NAME(Rk4Increment);

/* One RK4 stage: (cos, sin) of φ and δ2 in from[] turned by the offsets dPhase, dNutation into
 * at[], then eq. (4) on sample w; *phaseRate = φ' = δ1' − δ3' at the stage, the correction
 * included. */
static CA_INLINE ConeattStatus CA_NAME(Rk4Stage)(
    const CA_REAL from[4], CA_REAL dPhase, CA_REAL dNutation, const CA_NAME(ConeattVector3) * w,
    CA_REAL sinNutationLimit, CA_REAL spinCorrectionRate, CA_REAL at[4], CA_NAME(ConeattCone) * k,
    CA_REAL *phaseRate, bool phaseTurnSmall)
{
    ConeattStatus status;
    bool turned;
    at[0] = from[0];
    at[1] = from[1];
    at[2] = from[2];
    at[3] = from[3];
    /* the inline case of the turn: the series for the nutation (its stage offsets are tiny) and
     * for stage 3's phase, the kernel for stages 2 and 4's phase (h/2·φ', h·φ') */
    turned = phaseTurnSmall ? CA_NAME(RotateSmall)(dPhase, &at[0], &at[1])
                            : CA_NAME(RotateMid)(dPhase, &at[0], &at[1]);
    if (!turned || !CA_NAME(RotateSmall)(dNutation, &at[2], &at[3])) {
        return CONEATT_ERR_INPUT_RANGE; /* a stage angle beyond any sensible step */
    }
    status = CA_NAME(ConeRatesFromBodySplit)(at[0], at[1], at[2], at[3], w, sinNutationLimit, k);
    *phaseRate = k->precession - (k->spin + (w->x - spinCorrectionRate));
    return status;
}

static CA_INLINE ConeattStatus CA_NAME(Rk4Step)(const CA_NAME(ConeattState) * st,
                                                const CA_NAME(StepSamples) * s,
                                                CA_REAL spinCorrectionRate,
                                                CA_NAME(Rk4Increment) * inc)
{
    const CA_REAL halfStep = st->sampleIntervalS; /* h/2 */
    const CA_REAL step = CA_C(2.0) * halfStep;
    const CA_REAL phase0 =
        (st->precession.angle - st->spin.angle) + (st->precession.angleLow - st->spin.angleLow);
    CA_REAL start[4]; /* cos φ, sin φ, cos δ2, sin δ2 at the step start */
    CA_REAL at2[4];   /* the same at stage 2 */
    CA_REAL at[4];    /* at stages 3, 4 */
    CA_NAME(ConeattCone) k1;
    CA_NAME(ConeattCone) k2;
    CA_NAME(ConeattCone) k3;
    CA_NAME(ConeattCone) k4;
    CA_REAL rate1;
    CA_REAL rate2;
    CA_REAL rate3;
    CA_REAL rate4;
    CA_REAL sum;
    ConeattStatus status;
    if (!CA_NAME(SinCosPair)(phase0, &start[1], &start[0], st->nutation, &start[3], &start[2])) {
        return CONEATT_ERR_INPUT_RANGE; /* a nutation beyond any sensible value */
    }
    /* K1 at sample k (no offset: Rotate by 0 is the identity) */
    status = CA_NAME(ConeRatesFromBodySplit)(start[0], start[1], start[2], start[3], s->w0,
                                             st->sinNutationLimit, &k1);
    if (status != CONEATT_OK) {
        return status;
    }
    rate1 = k1.precession - (k1.spin + (s->w0->x - spinCorrectionRate));
    /* K2, K3 at sample k+1 (h/2 along K1, then K2); K4 at sample k+2 (h along K3). Stage 3's
     * angles are stage 2's turned by the difference of the offsets, h/2·(K2 − K1), which is
     * tiny (the series path of Rotate) */
    status = CA_NAME(Rk4Stage)(start, halfStep * rate1, halfStep * k1.nutation, s->w1,
                               st->sinNutationLimit, spinCorrectionRate, at2, &k2, &rate2, false);
    if (status != CONEATT_OK) {
        return status;
    }
    status =
        CA_NAME(Rk4Stage)(at2, halfStep * (rate2 - rate1), halfStep * (k2.nutation - k1.nutation),
                          s->w1, st->sinNutationLimit, spinCorrectionRate, at, &k3, &rate3, true);
    if (status != CONEATT_OK) {
        return status;
    }
    status = CA_NAME(Rk4Stage)(start, step * rate3, step * k3.nutation, s->w2, st->sinNutationLimit,
                               spinCorrectionRate, at, &k4, &rate4, false);
    if (status != CONEATT_OK) {
        return status;
    }
    (void)rate4;
    /* h/6·(K1 + 2 K2 + 2 K3 + K4), h/6 with its low part (the head alone is a constant relative
     * bias, 1e-8 at 1 kHz) */
    sum = CA_FMA(CA_C(2.0), k2.precession + k3.precession, k1.precession + k4.precession);
    inc->precessionInc = CA_FMA(st->stepSixthLo, sum, st->stepSixthHi * sum);
    sum = CA_FMA(CA_C(2.0), k2.nutation + k3.nutation, k1.nutation + k4.nutation);
    inc->nutationInc = CA_FMA(st->stepSixthLo, sum, st->stepSixthHi * sum);
    sum = CA_FMA(CA_C(2.0), k2.spin + k3.spin, k1.spin + k4.spin);
    inc->spinIncLessX = CA_FMA(st->stepSixthLo, sum, st->stepSixthHi * sum);
    return CONEATT_OK;
}

/* Sum 2 of eq. (22) over one step: ∫(δ3' − δ1')dt = h/6·Σ(ωx − ±|ω_r|/tan δ2) (Simpson, the same
 * quadrature RK4 applies to ωx), as hi + lo. lessX[i] is the integrand without ωx at sample i. */
static CA_INLINE void CA_NAME(Sum2Step)(const CA_NAME(ConeattState) * st,
                                        const CA_NAME(StepSamples) * s, const CA_REAL lessX[3],
                                        CA_REAL *hi, CA_REAL *lo)
{
    const CA_REAL radialSum = lessX[0] + CA_C(4.0) * lessX[1] + lessX[2];
    const CA_REAL radialHi = st->stepSixthHi * radialSum;
    const CA_REAL radialLo = CA_FMA(st->stepSixthHi, radialSum, -radialHi);
    CA_REAL e;
    CA_NAME(TwoSum)(s->spinFromXHi, radialHi, hi, &e);
    *lo = s->spinFromXLo + radialLo + e;
}

/* What RollErrorStep found about the radial phase of sample k+2 (kept for the next step, whose
 * sample k it is). */
typedef struct {
    CA_REAL phaseEnd; /* eq. (15) at sample k+2 */
    bool phaseEndSet; /* false: not computed (correction off, or |ω_r| too small) */
} CA_NAME(RadialEnd);

/* Eqs. (25)–(26): the roll error of this step, Δε = ΔSum1 + ΔSum2, with ΔSum1 the unwrapped radial
 * phase increment over the step (eq. 16) and ΔSum2 the gyro-integrated δ3 − δ1 (eq. 22). Without
 * gyro error ΔSum1 = −ΔSum2 (eq. 24); what remains is attributed to δ3 (eq. 26). Returns false
 * when the radial phase is not observable (|ω_r| below the settings' minimum at any of the three
 * samples) or cannot be unwrapped (RadialPhaseIncrement).
 * ΔSum1 telescopes over the step's samples, so it is the phase at k+2 minus the phase at k,
 * unwrapped once with the gyro-predicted increment over both intervals (trapezoids): the same
 * sum as two unwrapped increments whenever each is within π of its prediction. The phase at k is
 * the previous step's phase at k+2, kept in the state: one atan2 per step. */
static CA_INLINE bool CA_NAME(RollErrorStep)(const CA_NAME(ConeattState) * st,
                                             const CA_NAME(StepSamples) * s,
                                             CA_NAME(RadialEnd) * end, CA_REAL *hi, CA_REAL *lo)
{
    const CA_REAL minSq = st->minRadialRateSq;
    const CA_REAL r0 = s->w0->y * s->w0->y + s->w0->z * s->w0->z;
    const CA_REAL r1 = s->w1->y * s->w1->y + s->w1->z * s->w1->z;
    const CA_REAL r2 = s->w2->y * s->w2->y + s->w2->z * s->w2->z;
    CA_REAL lessX[3];
    CA_REAL phaseK;
    CA_REAL predictedA;
    CA_REAL predictedB;
    CA_REAL sum2Hi;
    CA_REAL sum2Lo;
    CA_REAL dHi;
    CA_REAL dLo;
    CA_REAL accHi;
    CA_REAL accLo;
    end->phaseEnd = CA_C(0.0);
    end->phaseEndSet = false;
    if (!(r0 > minSq) || !(r1 > minSq) || !(r2 > minSq)) {
        return false;
    }
    lessX[0] = CA_NAME(PhaseRateIntegrandLessX)(r0, s->w0->x, st->cotReferenceNutation);
    lessX[1] = CA_NAME(PhaseRateIntegrandLessX)(r1, s->w1->x, st->cotReferenceNutation);
    lessX[2] = CA_NAME(PhaseRateIntegrandLessX)(r2, s->w2->x, st->cotReferenceNutation);
    end->phaseEnd = CA_NAME(RadialPhase)(s->w2);
    end->phaseEndSet = true;
    phaseK = (st->radialPhaseKSet != 0u) ? st->radialPhaseK : CA_NAME(RadialPhaseCold)(s->w0);
    /* predicted increments over the two intervals (trapezoids of the Sum 2 integrand g):
     * −Δt/2·(g_k + g_k+1) and −Δt/2·(g_k+1 + g_k+2) */
    predictedA = -CA_C(0.5) * st->sampleIntervalS * ((s->w0->x + lessX[0]) + (s->w1->x + lessX[1]));
    predictedB = -CA_C(0.5) * st->sampleIntervalS * ((s->w1->x + lessX[1]) + (s->w2->x + lessX[2]));
    if (!CA_NAME(RadialPhaseIncrement)(phaseK, end->phaseEnd, predictedA + predictedB, &dHi,
                                       &dLo)) {
        /* more than 2^30 turns over the step (only with extreme settings, e.g. a reference
         * nutation of 1e-13 rad): each interval unwrapped on its own, with half the raw phase
         * difference each, as far as each still fits the turn arithmetic */
        CA_REAL bHi;
        CA_REAL bLo;
        if (!CA_NAME(RadialPhaseIncrement)(CA_C(0.5) * phaseK, CA_C(0.5) * end->phaseEnd,
                                           predictedA, &dHi, &dLo) ||
            !CA_NAME(RadialPhaseIncrement)(CA_C(0.5) * phaseK, CA_C(0.5) * end->phaseEnd,
                                           predictedB, &bHi, &bLo)) {
            return false;
        }
        CA_NAME(TwoSum)(dHi, bHi, &dHi, &accLo);
        dLo += bLo + accLo;
    }
    CA_NAME(Sum2Step)(st, s, lessX, &sum2Hi, &sum2Lo);
    /* Sum1 and Sum2 are large and nearly opposite: add the heads exactly first. */
    CA_NAME(TwoSum)(dHi, sum2Hi, &accHi, &accLo);
    accLo += dLo + sum2Lo;
    CA_NAME(TwoSum)(accHi, accLo, hi, lo);
    return true;
}

static bool CA_NAME(IsFinite)(CA_REAL x);
static bool CA_NAME(StateValid)(const CA_NAME(ConeattState) * state);

/* ---- the robust correction (CONEATT_CORRECTION_ROBUST) ------------------------------------- */
#include "coneatt_robust.inc"

/* ---- settings, state ----------------------------------------------------------------------- */

const CA_NAME(ConeattSettings) CA_NAME(coneattSettingsDefault) = {
    CA_C(1000.0),                                 /* sampleRateHz */
    { CA_C(0.0), CA_C(5.0) * CA_DEG, CA_C(0.0) }, /* initial δ1, δ2, δ3 */
    CONEATT_CORRECTION_PAPER,                     /* correction */
    CA_C(5.0) * CA_DEG,                           /* referenceNutationRad */
    CA_C(0.05) * CA_DEG,                          /* nutationLimitRad */
    CA_C(1.0e-3),                                 /* minRadialRateRadps */
    CA_C(2000.0),                                 /* maxRateRadps */
    /* robust (see coneatt_api.inc); designated, so that the prefilter settings left out are
     * zero: "the prefilter's defaults" */
    .robust = { .blockS = CA_C(0.05), /* s */
                .gateSigmas = CA_C(5.0),
                .gateDriftK = CA_C(2.0e-7),
                .acceptRelSigma = CA_C(0.1),
                .maxScaleError = CA_C(0.02),
                .centreResidRel = CA_C(0.25),
                .centreResidAbs = CA_C(5.0e-7),
                .centreAgreeRel = CA_C(0.2),
                .radialLowPassS = CA_C(0.01), /* s */
                .maxRateShare = CA_C(0.25),
                .centreSigmas = CA_C(3.0),
                .centreRevolutions = 4u,
                .usePrefilter = 0u }
};

static bool CA_NAME(IsFinite)(CA_REAL x)
{
    return isfinite(x) != 0;
}

static bool CA_NAME(CorrectionValid)(ConeattCorrection mode)
{
    return mode == CONEATT_CORRECTION_NONE || mode == CONEATT_CORRECTION_PAPER ||
           mode == CONEATT_CORRECTION_ROBUST;
}

CA_COLD static bool CA_NAME(SettingsValid)(const CA_NAME(ConeattSettings) * c)
{
    const CA_REAL quarterPi = CA_C(0.25) * CA_PI_HI;
    CA_REAL sinLimit;
    CA_REAL sinX;
    CA_REAL cosX;
    if (!CA_NAME(IsFinite)(c->sampleRateHz) || !(c->sampleRateHz >= CA_C(1.0)) ||
        !(c->sampleRateHz <= CA_C(1.0e6))) {
        return false;
    }
    if (!CA_NAME(IsFinite)(c->initial.precession) || !CA_NAME(IsFinite)(c->initial.nutation) ||
        !CA_NAME(IsFinite)(c->initial.spin) || CA_FABS(c->initial.precession) > CA_C(1.0e6) ||
        CA_FABS(c->initial.spin) > CA_C(1.0e6)) {
        return false;
    }
    if (!CA_NAME(CorrectionValid)(c->correction)) {
        return false;
    }
    if (c->correction == CONEATT_CORRECTION_ROBUST && !CA_NAME(RobustSettingsValid)(&c->robust)) {
        return false;
    }
    if (!CA_NAME(IsFinite)(c->nutationLimitRad) || !(c->nutationLimitRad > CA_C(0.0)) ||
        !(c->nutationLimitRad <= quarterPi)) {
        return false;
    }
    /* the nutations: beyond SinCos's domain (1e5 rad) they are refused like a non-finite one */
    (void)CA_NAME(SinCos)(c->nutationLimitRad, &sinLimit, &cosX);
    /* δ2 in (0, π) itself, not only its sine (2π + 0.1 has a good sine and is no nutation) */
    if (!CA_NAME(SinCos)(c->initial.nutation, &sinX, &cosX) || !(sinX >= sinLimit) ||
        !(c->initial.nutation > CA_C(0.0)) || !(c->initial.nutation < CA_PI_HI)) {
        return false;
    }
    if (!CA_NAME(SinCos)(c->referenceNutationRad, &sinX, &cosX) || !(sinX >= sinLimit) ||
        !(c->referenceNutationRad > CA_C(0.0)) || !(c->referenceNutationRad < CA_PI_HI)) {
        return false;
    }
    if (!CA_NAME(IsFinite)(c->minRadialRateRadps) || !(c->minRadialRateRadps >= CA_C(0.0))) {
        return false;
    }
    /* bound |rate| so one step's angle increment stays far inside the turn arithmetic's range */
    if (!CA_NAME(IsFinite)(c->maxRateRadps) || !(c->maxRateRadps > CA_C(0.0)) ||
        !(c->maxRateRadps <= CA_C(1.0e5))) {
        return false;
    }
    return true;
}

static bool CA_NAME(StateCoreValid)(const CA_NAME(ConeattState) * state);

/* The checked settings turned into a state (robust: the pointer to attach, or NULL) in *st only. */
CA_COLD static ConeattStatus CA_NAME(InitialiseCore)(CA_NAME(ConeattState) * st,
                                                     CA_NAME(ConeattRobustState) * robust,
                                                     const CA_NAME(ConeattSettings) * settings)
{
    CA_REAL threeFs;
    CA_REAL residual;
    CA_REAL sinX;
    CA_REAL cosX;
    if (!CA_NAME(SettingsValid)(settings)) {
        return CONEATT_ERR_INVALID_SETTINGS;
    }
    if (robust == NULL && settings->correction == CONEATT_CORRECTION_ROBUST) {
        return CONEATT_ERR_INVALID_SETTINGS; /* ROBUST needs a robust state to attach */
    }
    if (robust != NULL && !CA_NAME(RobustSettingsValid)(&settings->robust)) {
        return CONEATT_ERR_INVALID_SETTINGS;
    }
    st->guard = CA_GUARD;
    st->correction = settings->correction;
    st->nextCorrection = settings->correction;
    st->maxRateRadps = settings->maxRateRadps;
    /* rates are at most 1e5 rad/s (SettingsValid), rate² at most 2e10: a larger square changes
     * nothing, and the cap keeps it finite */
    st->minRadialRateSq = (settings->minRadialRateRadps < CA_C(1.0e15))
                              ? settings->minRadialRateRadps * settings->minRadialRateRadps
                              : CA_C(1.0e30);
    /* h/6 = 1/(3 fs) as hi + lo: the residual of the head is exact with fma */
    threeFs = CA_C(3.0) * settings->sampleRateHz;
    st->stepSixthHi = CA_C(1.0) / threeFs;
    residual = CA_FMA(-st->stepSixthHi, threeFs, CA_C(1.0));
    st->stepSixthLo = residual / threeFs;
    st->sampleIntervalS = CA_C(1.0) / settings->sampleRateHz;
    /* stored as cot: eq. (22) divides by tan δ2 */
    (void)CA_NAME(SinCos)(settings->referenceNutationRad, &sinX,
                          &cosX); /* in domain: SettingsValid */
    st->cotReferenceNutation = cosX / sinX;
    (void)CA_NAME(SinCos)(settings->nutationLimitRad, &sinX, &cosX);
    st->sinNutationLimit = sinX;
    CA_NAME(AngleSet)(&st->precession, settings->initial.precession);
    st->nutation = settings->initial.nutation;
    CA_NAME(AngleSet)(&st->spin, settings->initial.spin);
    st->sampleK.x = CA_C(0.0);
    st->sampleK.y = CA_C(0.0);
    st->sampleK.z = CA_C(0.0);
    st->sampleMid = st->sampleK;
    st->radialPhaseK = CA_C(0.0);
    st->radialPhaseKSet = 0u;
    st->samplesInStep = 0u;
    st->sampleIndex = 0u;
    CA_NAME(AngleSet)(&st->rollCorrection, CA_C(0.0));
    st->correctionSkips = 0u;
    st->robust = robust;
    /* settings in range can still make a derived value overflow (the cot of a subnormal
     * reference nutation is +Inf): such a state would be refused by every later call */
    if (!CA_NAME(StateCoreValid)(st)) {
        return CONEATT_ERR_INVALID_SETTINGS;
    }
    return CONEATT_OK;
}

CA_COLD ConeattStatus CA_NAME(ConeattInitialise)(CA_NAME(ConeattState) * state,
                                                 const CA_NAME(ConeattSettings) * settings)
{
    CA_NAME(ConeattState) st;
    ConeattStatus status;
    if (state == NULL || settings == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    status = CA_NAME(InitialiseCore)(&st, NULL, settings);
    if (status != CONEATT_OK) {
        return status;
    }
    *state = st;
    return CONEATT_OK;
}

CA_COLD ConeattStatus CA_NAME(ConeattInitialiseRobust)(CA_NAME(ConeattState) * state,
                                                       CA_NAME(ConeattRobustState) * robust,
                                                       const CA_NAME(ConeattSettings) * settings)
{
    CA_NAME(ConeattState) st;
    ConeattStatus status;
    if (state == NULL || robust == NULL || settings == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    status = CA_NAME(InitialiseCore)(&st, robust, settings);
    if (status != CONEATT_OK) {
        return status;
    }
    if (settings->robust.usePrefilter != 0u) {
        /* first, so that its refusal leaves the robust state unchanged (it writes only on OK) */
        CA_NAME(ConeattPrefilterSettings) pf = settings->robust.prefilter;
        if (pf.sampleRateHz == CA_C(0.0)) {
            pf = CA_NAME(coneattPrefilterSettingsDefault);
        }
        pf.sampleRateHz = settings->sampleRateHz;
        pf.maxRateRadps = settings->maxRateRadps;
        if (CA_NAME(ConeattPrefilterInitialise)(&robust->prefilter, &pf) != CONEATT_OK) {
            return CONEATT_ERR_INVALID_SETTINGS;
        }
    }
    CA_NAME(RobustInitialise)(robust, settings);
    *state = st;
    return CONEATT_OK;
}

/* Adds x·0 to acc: ±0 for a finite x, NaN for NaN or ±Inf, so acc stays 0 exactly when every x
 * added is finite (one vfma per value where the FPU has fma; a multiply and an add elsewhere). */
#if CA_FAST_FMA
#define CA_FINITE_ACC(acc, x) ((acc) = CA_FMA((x), CA_C(0.0), (acc)))
#else
#define CA_FINITE_ACC(acc, x) ((acc) = (acc) + (x)*CA_C(0.0))
#endif

/* Finite checks of the pure functions' inputs and outputs (eqs. 3, 4; issue 11). */
static bool CA_NAME(VectorFinite)(const CA_NAME(ConeattVector3) * v)
{
    return CA_NAME(IsFinite)(v->x) && CA_NAME(IsFinite)(v->y) && CA_NAME(IsFinite)(v->z);
}

static bool CA_NAME(ConeFinite)(const CA_NAME(ConeattCone) * c)
{
    return CA_NAME(IsFinite)(c->precession) && CA_NAME(IsFinite)(c->nutation) &&
           CA_NAME(IsFinite)(c->spin);
}

/* Cortex-M4F/M7 (single-precision FPU with fma, Thumb-2): the state's reals are loaded with two
 * vldmia (one instruction each) instead of one vldr per field, and 21 vmul/vfma fold them as in
 * the C version below; the FPSCR flags of the final compare come back in a core register (one
 * bit test instead of a boolean). The 24 words from stepSixthHi to radialPhaseK are consecutive
 * (coneatt_api.inc: the seven settings-derived reals, then precession, nutation, spin,
 * rollCorrection, sampleK, sampleMid, radialPhaseK); the three int32 revolution counters among
 * them (words 7, 11 and 14) are loaded but not folded: an integer's bits are no float.
 * tests/target/target_test.c corrupts every real on the target, one at a time, and expects the
 * state refused: a layout that no longer matches fails there. */
#if CA_OWN_MATH && CA_FAST_FMA && defined(__GNUC__) && defined(__thumb2__) && defined(__ARM_FP)
#define CA_STATE_ASM 1
#else
#define CA_STATE_ASM 0
#endif

#if CA_STATE_ASM
static CA_INLINE bool CA_NAME(StateRealsFinite)(const CA_NAME(ConeattState) * state)
{
    uint32_t fpscr;
    const CA_REAL *words = &state->stepSixthHi;
    __asm__("vmov     s14, %[zero]\n\t"
            "vldmia   %[p]!, {s0-s13}\n\t"
            "vmul.f32 s15, s0, s14\n\t"
            "vfma.f32 s15, s1, s14\n\t"
            "vfma.f32 s15, s2, s14\n\t"
            "vfma.f32 s15, s3, s14\n\t"
            "vfma.f32 s15, s4, s14\n\t"
            "vfma.f32 s15, s5, s14\n\t"
            "vfma.f32 s15, s6, s14\n\t"
            "vfma.f32 s15, s8, s14\n\t"
            "vfma.f32 s15, s9, s14\n\t"
            "vfma.f32 s15, s10, s14\n\t"
            "vfma.f32 s15, s12, s14\n\t"
            "vfma.f32 s15, s13, s14\n\t"
            "vldmia   %[p], {s0-s9}\n\t"
            "vfma.f32 s15, s1, s14\n\t"
            "vfma.f32 s15, s2, s14\n\t"
            "vfma.f32 s15, s3, s14\n\t"
            "vfma.f32 s15, s4, s14\n\t"
            "vfma.f32 s15, s5, s14\n\t"
            "vfma.f32 s15, s6, s14\n\t"
            "vfma.f32 s15, s7, s14\n\t"
            "vfma.f32 s15, s8, s14\n\t"
            "vfma.f32 s15, s9, s14\n\t"
            "vcmp.f32 s15, #0\n\t"
            "vmrs     %[fpscr], fpscr"
            : [fpscr] "=r"(fpscr), [p] "+r"(words)
            : [zero] "r"(0u)
            : "s0", "s1", "s2", "s3", "s4", "s5", "s6", "s7", "s8", "s9", "s10", "s11", "s12",
              "s13", "s14", "s15", "memory");
    return (fpscr & UINT32_C(0x40000000)) != 0u; /* Z: the sum is 0, every real finite */
}
#else
static bool CA_NAME(StateRealsFinite)(const CA_NAME(ConeattState) * state)
{
    CA_REAL acc = CA_C(0.0);
    CA_FINITE_ACC(acc, state->stepSixthHi);
    CA_FINITE_ACC(acc, state->stepSixthLo);
    CA_FINITE_ACC(acc, state->sampleIntervalS);
    CA_FINITE_ACC(acc, state->cotReferenceNutation);
    CA_FINITE_ACC(acc, state->sinNutationLimit);
    CA_FINITE_ACC(acc, state->minRadialRateSq);
    CA_FINITE_ACC(acc, state->maxRateRadps);
    CA_FINITE_ACC(acc, state->precession.angle);
    CA_FINITE_ACC(acc, state->precession.angleLow);
    CA_FINITE_ACC(acc, state->nutation);
    CA_FINITE_ACC(acc, state->spin.angle);
    CA_FINITE_ACC(acc, state->spin.angleLow);
    CA_FINITE_ACC(acc, state->rollCorrection.angle);
    CA_FINITE_ACC(acc, state->rollCorrection.angleLow);
    CA_FINITE_ACC(acc, state->sampleK.x);
    CA_FINITE_ACC(acc, state->sampleK.y);
    CA_FINITE_ACC(acc, state->sampleK.z);
    CA_FINITE_ACC(acc, state->sampleMid.x);
    CA_FINITE_ACC(acc, state->sampleMid.y);
    CA_FINITE_ACC(acc, state->sampleMid.z);
    CA_FINITE_ACC(acc, state->radialPhaseK);
    return acc == CA_C(0.0);
}
#endif

/* The guard word and the step phase, then every real an update computes with or a getter reports:
 * a state corrupted after ConeattInitialise (a stray write, a bit flip) that holds a NaN or an
 * infinity is refused (CONEATT_ERR_NOT_INITIALISED) instead of passing NaN on. Finite but wrong
 * values cannot be told from right ones here; a step they drive out of range is refused by
 * ConeattUpdate's commit checks. The reals are folded into one sum of x·0 and tested once. */
static CA_INLINE bool CA_NAME(StateValidNoRobust)(const CA_NAME(ConeattState) * state)
{
    /* ROBUST from the next boundary on needs an attached robust state (the mode in use, when
     * ROBUST, is checked by StateRobustValid) */
    return (state->guard == CA_GUARD) && (state->samplesInStep <= 2u) &&
           (state->radialPhaseKSet <= 1u) && CA_NAME(CorrectionValid)(state->nextCorrection) &&
           CA_NAME(StateRealsFinite)(state) &&
           ((state->nextCorrection != CONEATT_CORRECTION_ROBUST) || (state->robust != NULL));
}

/* The robust mode's part of the check (its estimator state). */
static CA_INLINE bool CA_NAME(StateRobustValid)(const CA_NAME(ConeattState) * state)
{
    return (state->correction != CONEATT_CORRECTION_ROBUST) ||
           ((state->robust != NULL) && CA_NAME(RobustStateValid)(state->robust));
}

/* The whole check, for Initialise and the getters; the update inlines StateValidNoRobust and
 * checks the robust part in UpdateRobust, first thing (the same order of refusals). */
static bool CA_NAME(StateValid)(const CA_NAME(ConeattState) * state)
{
    return CA_NAME(StateValidNoRobust)(state) && CA_NAME(StateRobustValid)(state);
}

#if CA_OWN_MATH
/* The bits of a float32 with the sign shifted out: for finite x and y, |x| <= |y| exactly when
 * AbsBits(x) <= AbsBits(y) (IEEE 754 binary32 orders non-negative values like their bit patterns),
 * and ±Inf and every NaN are above every finite value. */
static CA_INLINE uint32_t CA_NAME(AbsBits)(const CA_REAL *x)
{
    uint32_t bits;
    (void)memcpy(&bits, x, sizeof bits);
    return bits << 1u;
}
#endif

/* The rates of one sample against settings.maxRateRadps: one test for the usual case (NaN fails
 * it, ±Inf is above any finite limit), the cause only when it fails. float32: on the bit patterns
 * (integer compares, no FPU flag transfers). */
static CA_INLINE ConeattStatus CA_NAME(RatesValid)(const CA_NAME(ConeattState) * state,
                                                   const CA_NAME(ConeattVector3) * w)
{
#if CA_OWN_MATH
    const uint32_t limit = CA_NAME(AbsBits)(&state->maxRateRadps);
    const bool inRange = (CA_NAME(AbsBits)(&w->x) <= limit) && (CA_NAME(AbsBits)(&w->y) <= limit) &&
                         (CA_NAME(AbsBits)(&w->z) <= limit);
#else
    const bool inRange = (CA_FABS(w->x) <= state->maxRateRadps) &&
                         (CA_FABS(w->y) <= state->maxRateRadps) &&
                         (CA_FABS(w->z) <= state->maxRateRadps);
#endif
    if (!inRange) {
        if (!CA_NAME(IsFinite)(w->x) || !CA_NAME(IsFinite)(w->y) || !CA_NAME(IsFinite)(w->z)) {
            return CONEATT_ERR_NON_FINITE_INPUT;
        }
        return CONEATT_ERR_INPUT_RANGE;
    }
    return CONEATT_OK;
}

/* The first two samples of a step are only stored: true when w was one of them. */
static CA_INLINE bool CA_NAME(StoreSample)(CA_NAME(ConeattState) * state,
                                           const CA_NAME(ConeattVector3) * w)
{
    if (state->samplesInStep == 0u) {
        state->sampleK = *w;
        state->samplesInStep = 1u;
        return true;
    }
    if (state->samplesInStep == 1u) {
        state->sampleMid = *w;
        state->samplesInStep = 2u;
        return true;
    }
    return false;
}

/* StepCommit's commit when an angle sum (AngleSum) left [-π, π) or is not finite: each sum
 * stored as AngleAdd would (wrapped by AngleAddWrap where out of range), all or none. False, the
 * state untouched, when a wrap refuses. Out of line: taken about once per revolution. */
/* The sum in *next (revolutions, then the sum from AngleSum and its low part) wrapped into
 * [-π, π) as AngleAdd would leave it. One turn (|sum| < 6 rad, the only case an update step
 * meets) directly: NearestTurns would find ±1 turn, SubtractTurns subtracts 2π exactly (Sterbenz:
 * the sum is within a factor 2 of 2π's head) and the TwoSum that follows is AngleAddWrap's; a
 * result below CA_WRAPPED is then AngleAddWrap's bit for bit; any other case through
 * AngleAddWrap. False, *next
 * untouched, when it refuses. */
CA_COLD static bool CA_NAME(AngleWrap)(CA_NAME(ConeattAngle) * next)
{
    const CA_REAL sum = next->angle;
    if (CA_FABS(sum) < CA_C(3.14159265358979323846)) {
        return true;
    }
    if ((CA_FABS(sum) < CA_C(6.0)) && (next->revolutions > INT32_MIN) &&
        (next->revolutions < INT32_MAX)) {
        int32_t turn = 1;
        CA_REAL turnReal;
        if (sum < CA_C(0.0)) {
            turn = -1;
        }
        turnReal = (CA_REAL)turn;
        CA_REAL s;
        CA_REAL lo;
        CA_NAME(TwoSum)
        (sum - turnReal * CA_TWO_PI_HI, next->angleLow - turnReal * CA_TWO_PI_LO, &s, &lo);
        if (CA_FABS(s) < CA_WRAPPED) {
            next->revolutions += turn;
            next->angle = s;
            next->angleLow = lo;
            return true;
        }
    }
    return CA_NAME(AngleAddWrap)(next, sum, next->angleLow);
}

/* StepCommit's commit when an angle sum (AngleSum) left [-π, π) or is not finite: each sum
 * stored as AngleAdd would (AngleWrap), all or none. False, the state untouched, when a wrap
 * refuses. Out of line: taken about once per revolution. */
CA_COLD static bool CA_NAME(CommitWrapped)(CA_NAME(ConeattState) * state, CA_REAL pS, CA_REAL pLo,
                                           CA_REAL sS, CA_REAL sLo, bool corrected, CA_REAL cS,
                                           CA_REAL cLo)
{
    CA_NAME(ConeattAngle) next[3]; /* precession, spin, roll correction, as AngleAdd leaves them */
    next[0].revolutions = state->precession.revolutions;
    next[0].angle = pS;
    next[0].angleLow = pLo;
    next[1].revolutions = state->spin.revolutions;
    next[1].angle = sS;
    next[1].angleLow = sLo;
    next[2].revolutions = state->rollCorrection.revolutions;
    next[2].angle = cS;
    next[2].angleLow = cLo;
    if (!CA_NAME(AngleWrap)(&next[0]) || !CA_NAME(AngleWrap)(&next[1]) ||
        (corrected && !CA_NAME(AngleWrap)(&next[2]))) {
        return false;
    }
    state->precession = next[0];
    state->spin = next[1];
    if (corrected) {
        state->rollCorrection = next[2];
    }
    return true;
}

/* One RK4 step over the samples of `integrated` (sample k+2 = w), with the paper's roll
 * correction of eqs. (25)–(26) when `paper` is set (it reads the same samples), then committed:
 * the attitude and the correction total. *precessionInc is the step's Δδ1, *radialEnd what the
 * next step can reuse. On an error nothing of the state is written. */
static CA_INLINE ConeattStatus CA_NAME(StepCommit)(CA_NAME(ConeattState) * state,
                                                   CA_NAME(StepSamples) * integrated, bool paper,
                                                   CA_REAL *precessionInc,
                                                   CA_NAME(RadialEnd) * radialEnd)
{
    CA_NAME(Rk4Increment) inc;
    CA_REAL spinIncHi;
    CA_REAL spinIncLo;
    CA_REAL errHi = CA_C(0.0); /* Δε of this step, eqs. (25)–(26) (rad) */
    CA_REAL errLo = CA_C(0.0);
    CA_REAL e;
    CA_REAL nutation;
    ConeattStatus status;
    bool corrected = false; /* the roll correction Δε of this step is applied */
    radialEnd->phaseEnd = CA_C(0.0);
    radialEnd->phaseEndSet = false;
    if (paper) {
        corrected = CA_NAME(RollErrorStep)(state, integrated, radialEnd, &errHi, &errLo);
    }
    status = CA_NAME(Rk4Step)(state, integrated,
                              corrected ? errHi / (CA_C(2.0) * state->sampleIntervalS) : CA_C(0.0),
                              &inc);
    if (status != CONEATT_OK) {
        return status;
    }
    /* δ3 increment = Simpson(ωx) + the rest of eq. (4)'s spin rate − Δε (eq. 26) */
    CA_NAME(TwoSum)(integrated->spinFromXHi, inc.spinIncLessX, &spinIncHi, &spinIncLo);
    spinIncLo += integrated->spinFromXLo;
    nutation = state->nutation + inc.nutationInc;
    if (corrected) {
        CA_NAME(TwoSum)(spinIncHi, -errHi, &spinIncHi, &e);
        spinIncLo += e - errLo;
    }
    /* the new angles, committed only when all are good: a step whose angles leave the
     * representable range (non-finite, or more turns than the counters hold: possible only with
     * extreme settings, e.g. a nutation limit near 0) is refused like an out-of-range sample,
     * the state untouched */
    {
        CA_REAL pS;
        CA_REAL pLo;
        CA_REAL sS;
        CA_REAL sLo;
        CA_REAL cS = CA_C(0.0);
        CA_REAL cLo = CA_C(0.0);
        const bool pIn = CA_NAME(AngleSum)(state->precession.angle, state->precession.angleLow,
                                           inc.precessionInc, CA_C(0.0), &pS, &pLo);
        const bool sIn = CA_NAME(AngleSum)(state->spin.angle, state->spin.angleLow, spinIncHi,
                                           spinIncLo, &sS, &sLo);
        const bool cIn = !corrected ||
                         CA_NAME(AngleSum)(state->rollCorrection.angle,
                                           state->rollCorrection.angleLow, errHi, errLo, &cS, &cLo);
        if (!CA_NAME(IsFinite)(nutation)) {
            return CONEATT_ERR_INPUT_RANGE;
        }
        if (pIn && sIn && cIn) {
            /* commit, no wrap (the usual case) */
            state->precession.angle = pS;
            state->precession.angleLow = pLo;
            state->spin.angle = sS;
            state->spin.angleLow = sLo;
            if (corrected) {
                state->rollCorrection.angle = cS;
                state->rollCorrection.angleLow = cLo;
            }
        } else if (!CA_NAME(CommitWrapped)(state, pS, pLo, sS, sLo, corrected, cS, cLo)) {
            return CONEATT_ERR_INPUT_RANGE;
        } else {
            /* committed with a wrap */
        }
    }
    state->nutation = nutation;
    if (paper && !corrected && (state->correctionSkips < UINT32_MAX)) {
        /* radial phase not observable: no correction this step; a count that stops at its
         * maximum, never wraps to 0 */
        state->correctionSkips++;
    }
    *precessionInc = inc.precessionInc;
    return CONEATT_OK;
}

/* The step boundary after a committed step: sample k+2 = w becomes the next step's sample k. */
static CA_INLINE void CA_NAME(StepBoundary)(CA_NAME(ConeattState) * state,
                                            const CA_NAME(ConeattVector3) * w,
                                            const CA_NAME(RadialEnd) * radialEnd)
{
    state->sampleK = *w;
    state->radialPhaseK = radialEnd->phaseEnd;
    state->radialPhaseKSet = radialEnd->phaseEndSet ? 1u : 0u;
    state->samplesInStep = 1u;
    state->sampleIndex += 2u;
    if (state->nextCorrection != state->correction) {
        /* a step boundary (ConeattSetCorrection); into ROBUST with fresh estimators */
        state->correction = state->nextCorrection;
        if (state->correction == CONEATT_CORRECTION_ROBUST) {
            CA_NAME(RobustRestart)(state);
        }
    }
}

/* ConeattUpdate in ROBUST mode (out of line: the NONE/PAPER path stays as short as it is without
 * the robust mode): the prefilter in front, ωx fed back to the RK4, the estimators after a
 * committed step. Every error leaves the state, the prefilter's included, unchanged. */
CA_NOINLINE static ConeattStatus CA_NAME(UpdateRobust)(CA_NAME(ConeattState) * state,
                                                       const CA_NAME(ConeattVector3) * rates)
{
    CA_NAME(ConeattVector3) w = *rates;
    CA_NAME(ConeattVector3) raw[3];     /* the samples of the step, raw (the estimators) */
    CA_NAME(ConeattVector3) fedBack[3]; /* and with ωx fed back (the RK4) */
    CA_NAME(StepSamples) samples;
    CA_NAME(StepSamples) integrated;
    CA_NAME(ConeattPrefilterState) prefilterBefore; /* with the prefilter: for a failing step */
    CA_NAME(RadialEnd) radialEnd;
    CA_NAME(ConeattRobustState) * rob;
    CA_REAL c;
    CA_REAL p;
    CA_REAL pErr;
    CA_REAL precessionInc;
    ConeattStatus status;
    uint32_t i;
    bool prefiltered;
    if (!CA_NAME(StateRobustValid)(state)) {
        return CONEATT_ERR_NOT_INITIALISED; /* ConeattUpdate checked the rest of the state */
    }
    rob = state->robust; /* attached: StateRobustValid */
    status = CA_NAME(RatesValid)(state, rates);
    if (status != CONEATT_OK) {
        return status;
    }
    prefiltered = rob->settings.usePrefilter != 0u;
    if (prefiltered) {
        /* the measurement prefilter in front (coneatt_prefilter.h); a step that fails below
         * restores its state, so every error leaves the whole state unchanged */
        CA_NAME(ConeattVector3) clean;
        if (state->samplesInStep == 2u) {
            prefilterBefore = rob->prefilter;
        }
        status = CA_NAME(ConeattPrefilterUpdate)(&rob->prefilter, &w, &clean);
        if (status != CONEATT_OK) {
            return status;
        }
        w = clean;
    }
    if (CA_NAME(StoreSample)(state, &w)) {
        return CONEATT_OK;
    }
    if (state->sampleIndex > (UINT32_MAX - 2u)) {
        if (prefiltered) {
            rob->prefilter = prefilterBefore;
        }
        return CONEATT_ERR_INPUT_RANGE; /* the sample index would wrap to 0: re-initialise */
    }
    /* copies: the commit overwrites sampleK, which the estimators read after it */
    raw[0] = state->sampleK;
    raw[1] = state->sampleMid;
    raw[2] = w;
    samples.w0 = &raw[0];
    samples.w1 = &raw[1];
    samples.w2 = &raw[2];
    CA_NAME(SimpsonX)(state, &samples);
    /* feedback: the RK4 sees ωx/(1 + k̂) = ωx − c·ωx, c = k̂/(1 + k̂) (k̂ chosen at the end of
     * the previous step). Never as ωx·(1/(1 + k̂)): in float32 1 + k̂ is a multiple of 2^-23,
     * which quantises k̂ to ±6e-8, a systematic 0.36° over 60 s at 100,000 °/s */
    c = rob->kApplied / (CA_C(1.0) + rob->kApplied);
    for (i = 0u; i < 3u; i++) {
        fedBack[i] = raw[i];
        fedBack[i].x -= c * fedBack[i].x; /* the stage rates: rounding moves φ in one step only */
    }
    integrated.w0 = &fedBack[0];
    integrated.w1 = &fedBack[1];
    integrated.w2 = &fedBack[2];
    /* the step's ωx integral: the raw Simpson sum times (1 − c), compensated (the product's
     * rounding error exact by fma), so the fed-back roll keeps the raw sum's precision */
    p = -samples.spinFromXHi * c;
    pErr = CA_FMA(-samples.spinFromXHi, c, -p);
    CA_NAME(TwoSum)(samples.spinFromXHi, p, &integrated.spinFromXHi, &integrated.spinFromXLo);
    integrated.spinFromXLo += pErr + (samples.spinFromXLo - samples.spinFromXLo * c);
    status = CA_NAME(StepCommit)(state, &integrated, false, &precessionInc, &radialEnd);
    if (status != CONEATT_OK) {
        if (prefiltered) {
            rob->prefilter = prefilterBefore;
        }
        return status;
    }
    /* the estimators cannot fail: they run on the committed step, in place */
    CA_NAME(RobustStaticStep)(state, &samples, rob);
    CA_NAME(RobustCentreStep)
    (state, rob, &state->precession, state->nutation, precessionInc,
     samples.spinFromXHi + samples.spinFromXLo);
    CA_NAME(RobustChooseK)(state, &samples, rob);
    CA_NAME(StepBoundary)(state, &w, &radialEnd);
    return CONEATT_OK;
}

/* ConeattUpdate's third sample of a step (NONE/PAPER), out of line: the two store calls of a step
 * then do not pay for its register saves and frame. */
CA_NOINLINE static ConeattStatus CA_NAME(UpdateStep)(CA_NAME(ConeattState) * state,
                                                     const CA_NAME(ConeattVector3) * rates)
{
    const CA_NAME(ConeattVector3) w = *rates;
    CA_NAME(StepSamples) samples;
    CA_NAME(RadialEnd) radialEnd;
    CA_REAL precessionInc;
    ConeattStatus status;
    if (state->sampleIndex > (UINT32_MAX - 2u)) {
        return CONEATT_ERR_INPUT_RANGE; /* the sample index would wrap to 0: re-initialise */
    }
    samples.w0 = &state->sampleK;
    samples.w1 = &state->sampleMid;
    samples.w2 = &w;
    CA_NAME(SimpsonX)(state, &samples);
    status = CA_NAME(StepCommit)(state, &samples, state->correction == CONEATT_CORRECTION_PAPER,
                                 &precessionInc, &radialEnd);
    if (status != CONEATT_OK) {
        return status;
    }
    (void)precessionInc;
    CA_NAME(StepBoundary)(state, &w, &radialEnd);
    return CONEATT_OK;
}

/* StateValid without the attached robust state's own check (Initialise: not built yet). */
static bool CA_NAME(StateCoreValid)(const CA_NAME(ConeattState) * state)
{
    return (state->guard == CA_GUARD) && CA_NAME(StateRealsFinite)(state);
}

ConeattStatus CA_NAME(ConeattUpdate)(CA_NAME(ConeattState) * state,
                                     const CA_NAME(ConeattVector3) * rates)
{
    ConeattStatus status;
    if (state == NULL || rates == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!CA_NAME(StateValidNoRobust)(state)) {
        return CONEATT_ERR_NOT_INITIALISED;
    }
    if (state->correction == CONEATT_CORRECTION_ROBUST) {
        return CA_NAME(UpdateRobust)(state, rates);
    }
    status = CA_NAME(RatesValid)(state, rates);
    if (status != CONEATT_OK) {
        return status;
    }
    if (CA_NAME(StoreSample)(state, rates)) {
        return CONEATT_OK;
    }
    return CA_NAME(UpdateStep)(state, rates);
}

ConeattStatus CA_NAME(ConeattSetCorrection)(CA_NAME(ConeattState) * state, ConeattCorrection mode)
{
    if (state == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!CA_NAME(StateValid)(state)) {
        return CONEATT_ERR_NOT_INITIALISED;
    }
    if (!CA_NAME(CorrectionValid)(mode)) {
        return CONEATT_ERR_INVALID_SETTINGS;
    }
    if (mode == CONEATT_CORRECTION_ROBUST && state->robust == NULL) {
        return CONEATT_ERR_INVALID_SETTINGS; /* no robust state attached (ConeattInitialiseRobust) */
    }
    state->nextCorrection = mode;
    if (state->samplesInStep == 0u && state->correction != mode) {
        /* no step begun yet: the first one uses it (into ROBUST: fresh estimators) */
        state->correction = mode;
        if (mode == CONEATT_CORRECTION_ROBUST) {
            CA_NAME(RobustRestart)(state);
        }
    }
    return CONEATT_OK;
}

ConeattStatus CA_NAME(ConeattGetCorrection)(const CA_NAME(ConeattState) * state,
                                            ConeattCorrection *current, ConeattCorrection *next)
{
    if (state == NULL || current == NULL || next == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!CA_NAME(StateValid)(state)) {
        return CONEATT_ERR_NOT_INITIALISED;
    }
    *current = state->correction;
    *next = state->nextCorrection;
    return CONEATT_OK;
}

CA_COLD ConeattStatus CA_NAME(ConeattGetAttitude)(const CA_NAME(ConeattState) * state,
                                                  CA_NAME(ConeattAttitude) * attitude)
{
    if (state == NULL || attitude == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!CA_NAME(StateValid)(state)) {
        return CONEATT_ERR_NOT_INITIALISED;
    }
    attitude->sampleIndex = state->sampleIndex;
    attitude->precession = state->precession;
    attitude->nutation = state->nutation;
    attitude->spin = state->spin;
    return CONEATT_OK;
}

CA_COLD ConeattStatus CA_NAME(ConeattGetRollCorrection)(const CA_NAME(ConeattState) * state,
                                                        CA_NAME(ConeattAngle) * correction,
                                                        uint32_t *skippedSteps)
{
    if (state == NULL || correction == NULL || skippedSteps == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!CA_NAME(StateValid)(state)) {
        return CONEATT_ERR_NOT_INITIALISED;
    }
    *correction = state->rollCorrection;
    *skippedSteps = state->correctionSkips;
    return CONEATT_OK;
}
