/*
 * truth.c — true cone motion (see truth.h). Double-double helpers keep long angles exact.
 */
#include "truth.h"

#include <math.h>
#include <stddef.h>

static const double TWO_PI = 6.28318530717958647692;
#define DEG_TO_RAD(x) ((x) * (3.14159265358979323846 / 180.0))

/* Largest |turns| accepted: int64 with a wide margin, and exact integers in double. */
static const double TURNS_LIMIT = 0x1.0p52;

/* ---- double-double arithmetic (Knuth two-sum, Dekker/Veltkamp two-product; no FMA) ---- */
typedef struct {
    double hi;
    double lo;
} Dd;

static Dd ddTwoSum(double a, double b)
{
    Dd r;
    const double s = a + b;
    const double bb = s - a;
    r.hi = s;
    r.lo = (a - (s - bb)) + (b - bb);
    return r;
}

static Dd ddQuickTwoSum(double a, double b)
{
    Dd r;
    const double s = a + b;
    r.hi = s;
    r.lo = b - (s - a);
    return r;
}

static void ddSplit(double a, double *hi, double *lo)
{
    const double c = 134217729.0 * a; /* 2^27 + 1 */
    *hi = c - (c - a);
    *lo = a - *hi;
}

static Dd ddTwoProd(double a, double b)
{
    Dd r;
    double ah;
    double al;
    double bh;
    double bl;
    const double p = a * b;
    ddSplit(a, &ah, &al);
    ddSplit(b, &bh, &bl);
    r.hi = p;
    r.lo = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    return r;
}

static Dd ddAdd(Dd a, Dd b)
{
    Dd s = ddTwoSum(a.hi, b.hi);
    s.lo += a.lo + b.lo;
    return ddQuickTwoSum(s.hi, s.lo);
}

static Dd ddMul(Dd a, Dd b)
{
    Dd p = ddTwoProd(a.hi, b.hi);
    p.lo += a.hi * b.lo + a.lo * b.hi;
    return ddQuickTwoSum(p.hi, p.lo);
}

static Dd ddFromDouble(double a)
{
    Dd r;
    r.hi = a;
    r.lo = 0.0;
    return r;
}

/* Splits a double-double number of turns into whole turns + fraction in [0, 1). */
static TruthStatus ddToTurns(Dd v, SimTurns *out)
{
    double w;
    double f;
    if (!isfinite(v.hi) || !isfinite(v.lo)) {
        return TRUTH_ERR_NON_FINITE;
    }
    if (fabs(v.hi) >= TURNS_LIMIT) {
        return TRUTH_ERR_RANGE;
    }
    w = floor(v.hi);
    f = (v.hi - w) + v.lo; /* v.hi - w exact: both on the grid of v.hi */
    if (f < 0.0) {
        f += 1.0;
        w -= 1.0;
    }
    if (f >= 1.0) {
        f -= 1.0;
        w += 1.0;
    }
    if ((f < 0.0) || (f >= 1.0)) {
        f = 0.0; /* only reachable by a rounding of a fraction within 1e-16 of an integer */
    }
    out->turns = (int64_t)w;
    out->frac = f;
    return TRUTH_OK;
}

double SimTurnsToRad(const SimTurns *a)
{
    if (a == NULL) {
        return (double)NAN;
    }
    return TWO_PI * ((double)a->turns + a->frac);
}

double SimTurnsFracRad(const SimTurns *a)
{
    if (a == NULL) {
        return (double)NAN;
    }
    return TWO_PI * a->frac;
}

double SimTurnsDiff(const SimTurns *a, const SimTurns *b)
{
    if ((a == NULL) || (b == NULL)) {
        return (double)NAN;
    }
    return (double)(a->turns - b->turns) + (a->frac - b->frac);
}

/* ---- model ---- */
const char *TruthStatusName(TruthStatus status)
{
    switch (status) {
    case TRUTH_OK: return "ok";
    case TRUTH_ERR_NULL_POINTER: return "null_pointer";
    case TRUTH_ERR_NON_FINITE: return "non_finite";
    case TRUTH_ERR_RANGE: return "range";
    case TRUTH_ERR_NOT_STATIC: return "not_static";
    case TRUTH_ERR_LIBRARY: return "library";
    default: return "unknown_status";
    }
}

static int motionFinite(const TruthMotion *m)
{
    return isfinite(m->precession0Deg) && isfinite(m->spin0Deg) && isfinite(m->alpha0Deg) &&
           isfinite(m->alphaRateDps) && isfinite(m->coningDps) && isfinite(m->coningAccelDps2) &&
           isfinite(m->spinDps) && isfinite(m->spinAccelDps2) && isfinite(m->rippleDeg) &&
           isfinite(m->rippleHz) && isfinite(m->ripplePhaseDeg) && isfinite(m->axisRateDps) &&
           isfinite(m->dynamicStartS);
}

TruthStatus TruthInitialise(TruthModel *model, const TruthMotion *motion)
{
    if ((model == NULL) || (motion == NULL)) {
        return TRUTH_ERR_NULL_POINTER;
    }
    if (!motionFinite(motion)) {
        return TRUTH_ERR_NON_FINITE;
    }
    if (motion->dynamicStartS < 0.0) {
        return TRUTH_ERR_RANGE;
    }
    model->motion = *motion;
    /* turns: deg / 360; the ½ of the quadratic term is exact */
    model->precessionTurns[0] = motion->precession0Deg / 360.0;
    model->precessionTurns[1] = motion->coningDps / 360.0;
    model->precessionTurns[2] = 0.5 * (motion->coningAccelDps2 / 360.0);
    model->spinTurns[0] = motion->spin0Deg / 360.0;
    model->spinTurns[1] = motion->spinDps / 360.0;
    model->spinTurns[2] = 0.5 * (motion->spinAccelDps2 / 360.0);
    model->alpha0Rad = DEG_TO_RAD(motion->alpha0Deg);
    model->alphaRateRadps = DEG_TO_RAD(motion->alphaRateDps);
    model->coningRadps = DEG_TO_RAD(motion->coningDps);
    model->coningAccelRadps2 = DEG_TO_RAD(motion->coningAccelDps2);
    model->spinRadps = DEG_TO_RAD(motion->spinDps);
    model->spinAccelRadps2 = DEG_TO_RAD(motion->spinAccelDps2);
    model->rippleRad = DEG_TO_RAD(motion->rippleDeg);
    model->rippleHz = motion->rippleHz;
    model->ripplePhaseRad = DEG_TO_RAD(motion->ripplePhaseDeg);
    model->axisRateRadps = DEG_TO_RAD(motion->axisRateDps);
    model->dynamicStartS = motion->dynamicStartS;
    model->hasTurn = (motion->axisRateDps != 0.0) ? 1u : 0u;
    model->isStatic = ((motion->alphaRateDps == 0.0) && (motion->coningAccelDps2 == 0.0) &&
                       (motion->spinAccelDps2 == 0.0) && (model->hasTurn == 0u) &&
                       ((motion->rippleDeg == 0.0) || (motion->rippleHz == 0.0)))
                          ? 1u
                          : 0u;
    return TRUTH_OK;
}

uint32_t TruthIsStatic(const TruthModel *model)
{
    return (model != NULL) ? model->isStatic : 0u;
}

TruthStatus TruthStaticRatesEq2(const TruthModel *model, double tHi, double tLo,
                                ConeattVector3_f64 *bodyRates)
{
    Dd t;
    Dd c0;
    Dd c1;
    SimTurns phase;
    TruthStatus st;
    double phi;
    double alpha;
    double omega;
    if ((model == NULL) || (bodyRates == NULL)) {
        return TRUTH_ERR_NULL_POINTER;
    }
    if (model->isStatic == 0u) {
        return TRUTH_ERR_NOT_STATIC;
    }
    if (!isfinite(tHi) || !isfinite(tLo)) {
        return TRUTH_ERR_NON_FINITE;
    }
    t = ddQuickTwoSum(tHi, tLo);
    /* φ(t) = φ0 + (Ω − ω0) t in turns; both differences formed exactly */
    c0 = ddTwoSum(model->precessionTurns[0], -model->spinTurns[0]);
    c1 = ddTwoSum(model->precessionTurns[1], -model->spinTurns[1]);
    st = ddToTurns(ddAdd(c0, ddMul(c1, t)), &phase);
    if (st != TRUTH_OK) {
        return st;
    }
    phi = TWO_PI * phase.frac;
    /* a static cone with a ripple of zero frequency has the constant nutation α0 + A sin ψ */
    alpha = model->alpha0Rad + model->rippleRad * sin(model->ripplePhaseRad);
    omega = model->coningRadps;
    bodyRates->x = omega * (cos(alpha) - 1.0) + model->spinRadps;
    bodyRates->y = -omega * cos(phi) * sin(alpha);
    bodyRates->z = -omega * sin(phi) * sin(alpha);
    return TRUTH_OK;
}

/* x − round(x): a number of turns reduced to [−½, ½] */
static double reduceTurns(double x)
{
    return x - floor(x + 0.5);
}

/* a + d turns (|d| of order 1), normalised to frac in [0, 1) */
static SimTurns addTurns(const SimTurns *a, double d)
{
    SimTurns r;
    const double v = a->frac + d;
    const double w = floor(v);
    r.turns = a->turns + (int64_t)w;
    r.frac = v - w;
    if (r.frac >= 1.0) {
        r.frac -= 1.0;
        r.turns += 1;
    }
    return r;
}

/* The turning-axis part of the truth (truth.h): body rates of the turn added to r->bodyRates; with
 * anglesToo, the launch-frame cone angles extracted from Ry(θ)·C_cone replace the cone's own. */
static TruthStatus applyTurn(const TruthModel *model, double thetaRad, double thetaRate,
                             const TruthState *hint, uint32_t anglesToo, TruthState *r)
{
    SimDcm cone;
    SimDcm turn;
    SimDcm c;
    double e1;
    double e2;
    double epsi;
    double dev1;
    double dev3;
    const double p1 = TWO_PI * r->precession.frac;
    const double psi = TWO_PI * reduceTurns(SimTurnsDiff(&r->spin, &r->precession));
    ConeattCone_f64 angles;
    (void)model;
    SimDcmFromCone(p1, r->nutationRad, psi, &cone);
    /* ω += θ̇ C_coneᵀ e_y: row 1 of C_cone */
    r->bodyRates.x += thetaRate * cone.m[1][0];
    r->bodyRates.y += thetaRate * cone.m[1][1];
    r->bodyRates.z += thetaRate * cone.m[1][2];
    r->axisAngleRad = thetaRad;
    if (anglesToo == 0u) {
        return TRUTH_OK;
    }
    SimDcmRotY(thetaRad, &turn);
    SimDcmMul(&turn, &cone, &c);
    SimConeFromDcm(&c, &e1, &e2, &epsi);
    dev1 = reduceTurns(e1 / TWO_PI - r->precession.frac);
    dev3 = reduceTurns((e1 + epsi) / TWO_PI - r->spin.frac);
    if ((hint != NULL) && isfinite(hint->precessionDevTurns) && isfinite(hint->spinDevTurns)) {
        dev1 = hint->precessionDevTurns + reduceTurns(dev1 - hint->precessionDevTurns);
        dev3 = hint->spinDevTurns + reduceTurns(dev3 - hint->spinDevTurns);
    }
    r->precession = addTurns(&r->precession, dev1);
    r->spin = addTurns(&r->spin, dev3);
    r->precessionDevTurns = dev1;
    r->spinDevTurns = dev3;
    r->nutationRad = e2;
    angles.precession = e1;
    angles.nutation = e2;
    angles.spin = e1 + epsi;
    if (ConeattConeRatesFromBody_f64(&angles, &r->bodyRates, 1e-300, &r->coneRates) != CONEATT_OK) {
        r->coneRates.precession = (double)NAN;
        r->coneRates.nutation = (double)NAN;
        r->coneRates.spin = (double)NAN;
    }
    return TRUTH_OK;
}

static TruthStatus truthCore(const TruthModel *model, double tHi, double tLo,
                             const TruthState *hint, uint32_t ratesOnly, TruthState *out)
{
    Dd t;
    Dd tau;
    Dd rip;
    SimTurns ripTurns;
    TruthStatus st;
    double tD;
    double tauD;
    double theta;
    uint32_t active;
    ConeattCone_f64 angles;
    TruthState r;
    if ((model == NULL) || (out == NULL)) {
        return TRUTH_ERR_NULL_POINTER;
    }
    if (!isfinite(tHi) || !isfinite(tLo)) {
        return TRUTH_ERR_NON_FINITE;
    }
    t = ddQuickTwoSum(tHi, tLo);
    tD = t.hi;
    /* τ = max(0, t − T_d): the ramps, the ripple and the turn run on τ */
    tau = (model->dynamicStartS != 0.0) ? ddAdd(t, ddFromDouble(-model->dynamicStartS)) : t;
    active = (tau.hi >= 0.0) ? 1u : 0u;
    if (active == 0u) {
        tau = ddFromDouble(0.0);
    }
    tauD = tau.hi;
    st = ddToTurns(ddAdd(ddAdd(ddFromDouble(model->precessionTurns[0]),
                               ddMul(ddFromDouble(model->precessionTurns[1]), t)),
                         ddMul(ddFromDouble(model->precessionTurns[2]), ddMul(tau, tau))),
                   &r.precession);
    if (st != TRUTH_OK) {
        return st;
    }
    st = ddToTurns(
        ddAdd(ddAdd(ddFromDouble(model->spinTurns[0]), ddMul(ddFromDouble(model->spinTurns[1]), t)),
              ddMul(ddFromDouble(model->spinTurns[2]), ddMul(tau, tau))),
        &r.spin);
    if (st != TRUTH_OK) {
        return st;
    }
    /* ripple phase 2π f_r τ + ψ, with f_r τ reduced exactly to a fraction of a turn */
    rip = ddMul(ddFromDouble(model->rippleHz), tau);
    st = ddToTurns(rip, &ripTurns);
    if (st != TRUTH_OK) {
        return st;
    }
    theta = TWO_PI * ripTurns.frac + model->ripplePhaseRad;
    r.tS = tD;
    r.nutationRad = model->alpha0Rad + model->alphaRateRadps * tauD + model->rippleRad * sin(theta);
    r.coneRates.precession = model->coningRadps + model->coningAccelRadps2 * tauD;
    r.coneRates.nutation =
        (active != 0u)
            ? (model->alphaRateRadps + model->rippleRad * (TWO_PI * model->rippleHz) * cos(theta))
            : 0.0;
    r.coneRates.spin = model->spinRadps + model->spinAccelRadps2 * tauD;
    r.axisAngleRad = 0.0;
    r.precessionDevTurns = 0.0;
    r.spinDevTurns = 0.0;
    if (model->isStatic != 0u) {
        st = TruthStaticRatesEq2(model, tHi, tLo, &r.bodyRates);
        if (st != TRUTH_OK) {
            return st;
        }
    } else {
        /* eq. (3) needs δ1 − δ3 only: pass the fractions (in [0, 2π)) to keep full precision */
        angles.precession = SimTurnsFracRad(&r.precession);
        angles.nutation = r.nutationRad;
        angles.spin = SimTurnsFracRad(&r.spin);
        if (ConeattBodyRatesFromCone_f64(&angles, &r.coneRates, &r.bodyRates) != CONEATT_OK) {
            return TRUTH_ERR_LIBRARY;
        }
    }
    if (model->hasTurn != 0u) {
        const double rate = (active != 0u) ? model->axisRateRadps : 0.0;
        st = applyTurn(model, model->axisRateRadps * tauD, rate, hint, (ratesOnly != 0u) ? 0u : 1u,
                       &r);
        if (st != TRUTH_OK) {
            return st;
        }
    }
    *out = r;
    return TRUTH_OK;
}

TruthStatus TruthAtTimeNear(const TruthModel *model, double tHi, double tLo, const TruthState *hint,
                            TruthState *out)
{
    return truthCore(model, tHi, tLo, hint, 0u, out);
}

TruthStatus TruthAtTime(const TruthModel *model, double tHi, double tLo, TruthState *out)
{
    return truthCore(model, tHi, tLo, NULL, 0u, out);
}

TruthStatus TruthBodyRatesAt(const TruthModel *model, double tHi, double tLo,
                             ConeattVector3_f64 *bodyRates)
{
    TruthState r;
    TruthStatus st;
    if (bodyRates == NULL) {
        return TRUTH_ERR_NULL_POINTER;
    }
    st = truthCore(model, tHi, tLo, NULL, 1u, &r);
    if (st == TRUTH_OK) {
        *bodyRates = r.bodyRates;
    }
    return st;
}

/* t = n / fs as a double-double */
static TruthStatus sampleTime(uint64_t n, double sampleRateHz, Dd *t)
{
    Dd p;
    double nD;
    if (!isfinite(sampleRateHz) || !(sampleRateHz > 0.0) || (n > (1ull << 52))) {
        return TRUTH_ERR_RANGE;
    }
    nD = (double)n; /* exact below 2^53 */
    t->hi = nD / sampleRateHz;
    /* remainder n − t.hi·fs computed exactly, then divided: t = n/fs to double-double accuracy */
    p = ddTwoProd(t->hi, sampleRateHz);
    t->lo = ((nD - p.hi) - p.lo) / sampleRateHz;
    return TRUTH_OK;
}

TruthStatus TruthAtSampleNear(const TruthModel *model, uint64_t n, double sampleRateHz,
                              const TruthState *hint, TruthState *out)
{
    Dd t;
    TruthStatus st;
    if ((model == NULL) || (out == NULL)) {
        return TRUTH_ERR_NULL_POINTER;
    }
    st = sampleTime(n, sampleRateHz, &t);
    if (st != TRUTH_OK) {
        return st;
    }
    return truthCore(model, t.hi, t.lo, hint, 0u, out);
}

TruthStatus TruthAtSample(const TruthModel *model, uint64_t n, double sampleRateHz, TruthState *out)
{
    return TruthAtSampleNear(model, n, sampleRateHz, NULL, out);
}

void TruthDcm(const TruthState *state, SimDcm *out)
{
    SimDcmFromCone(TWO_PI * state->precession.frac, state->nutationRad,
                   TWO_PI * reduceTurns(SimTurnsDiff(&state->spin, &state->precession)), out);
}

TruthStatus TruthNutationBounds(const TruthModel *model, double durationS, double *minRad,
                                double *maxRad)
{
    double a0;
    double a1;
    double amp;
    if ((model == NULL) || (minRad == NULL) || (maxRad == NULL)) {
        return TRUTH_ERR_NULL_POINTER;
    }
    if (!isfinite(durationS) || (durationS < 0.0)) {
        return TRUTH_ERR_RANGE;
    }
    a0 = model->alpha0Rad;
    a1 = model->alpha0Rad + model->alphaRateRadps * fmax(0.0, durationS - model->dynamicStartS);
    amp = fabs(model->rippleRad);
    if (model->rippleHz == 0.0) {
        amp = 0.0;
        a0 += model->rippleRad * sin(model->ripplePhaseRad);
        a1 += model->rippleRad * sin(model->ripplePhaseRad);
    }
    *minRad = fmin(a0, a1) - amp;
    *maxRad = fmax(a0, a1) + amp;
    return TRUTH_OK;
}
