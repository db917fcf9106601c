/*
 * truth.h — true cone motion of a spinning body (host simulation, double precision).
 *
 * Cone attitude (paper Fig. 2): δ1 precession, δ2 nutation, δ3 spin. Motion of the cone, with
 * τ = max(0, t − T_d) the time since the dynamic start T_d (--dynamic-start-s, default 0; before it
 * the cone is static):
 *     δ1(t) = δ1_0 + Ω0 t + ½ Ω̇ τ²                  (coning rate with a linear ramp)
 *     δ2(t) = α0 + α̇ τ + A sin(2π f_r τ + ψ)         (half cone angle ramp + nutation ripple)
 *     δ3(t) = δ3_0 + ω0 t + ½ ω̇0 τ²                  (spin with a linear ramp, e.g. spin decay)
 * with exact derivatives. Body rates:
 *   - static cone (α̇ = Ω̇ = ω̇0 = A = 0): the closed form of the paper's eq. (2),
 *         ωx = Ω (cos α − 1) + ω0,  ωy = −Ω sin α cos φ,  ωz = −Ω sin α sin φ,
 *         φ(t) = δ1(t) − δ3(t) = φ0 + (Ω − ω0) t,  φ0 = δ1_0 − δ3_0,
 *     which is eq. (3) with δ̇2 = 0 and the phase convention of eq. (3) (the argument is δ1 − δ3);
 *     computed here independently of the library, so the paper's simulations do not rest on the
 *     library's own eq. (3);
 *   - otherwise eq. (3) through the library's ConeattBodyRatesFromCone_f64 (eq. 3 lives there only).
 *
 * Turning cone axis (gravity turn, --axis-rate-dps R): from T_d on, the cone frame turns about the
 * inertial (launch) y axis by θ(t) = R τ. The body attitude is the composed rotation
 *     C(t) = Ry(θ) · C_cone(δ1, δ2, δ3)        (attitude.h: C_cone = Rx(δ1) Rz(δ2) Rx(δ3 − δ1))
 * and the body rates are eq. (3)'s plus the turn seen in the body: ω += θ̇ · C_coneᵀ e_y. The truth
 * cone angles reported are those of the library's parameterisation relative to the launch frame,
 * extracted from C(t) (attitude.h). δ1 and δ3 are totals: the extracted angle minus the un-turned
 * cone's angle (the deviation, in turns) is followed from a previous state (the "hint", e.g. the
 * previous sample: TruthAtSampleNear) and taken within ±½ turn of it, so the totals stay
 * continuous; without a hint the deviation is taken in [−½, ½) turn. Between two evaluated times the
 * deviation must move by less than half a turn. Once θ exceeds the cone angle, the body axis no
 * longer circles the launch x axis: δ2 (launch frame) passes near 0 about when θ = α (the library's
 * parameterisation is singular there) and δ1 stops turning. Without a turn the angles are the cone's
 * own, exactly as before.
 *
 * Precision: δ1 and δ3 are kept as whole turns (int64) plus a fraction of a turn in [0, 1). The time
 * t = n / fs and the polynomials are evaluated in double-double arithmetic (error-free sums and
 * products, no FMA), so the fraction is good to ~1e-16 turn (< 1e-15 rad) for any run length
 * (e.g. 300 rev/s for 120 s = 36,000 turns), for the double values of the rates expressed in turns/s
 * (deg/s ÷ 360). A plain double ω0·t would lose ~1e-11 rad at 36,000 turns.
 */
#ifndef SIM_TRUTH_H
#define SIM_TRUTH_H

#include <stdint.h>

#include "attitude.h"
#include "coneatt.h"

/* An unbounded angle in turns: value = turns + frac, frac in [0, 1). */
typedef struct {
    int64_t turns;
    double frac;
} SimTurns;

/* The motion, in user units (deg, deg/s, deg/s², Hz). */
typedef struct {
    double precession0Deg;  /* δ1_0 */
    double spin0Deg;        /* δ3_0 */
    double alpha0Deg;       /* α0: half cone angle (nutation) at t = 0, before the ripple */
    double alphaRateDps;    /* α̇ */
    double coningDps;       /* Ω0 */
    double coningAccelDps2; /* Ω̇ */
    double spinDps;         /* ω0 */
    double spinAccelDps2;   /* ω̇0 */
    double rippleDeg;       /* A: nutation ripple amplitude */
    double rippleHz;        /* f_r */
    double ripplePhaseDeg;  /* ψ */
    double axisRateDps;     /* R: cone axis turn rate about the inertial y axis (gravity turn) */
    double dynamicStartS;   /* T_d: ramps, ripple and turn start here (s), >= 0 */
} TruthMotion;

typedef enum {
    TRUTH_OK = 0,
    TRUTH_ERR_NULL_POINTER = 1,
    TRUTH_ERR_NON_FINITE = 2, /* a motion parameter or time is NaN/Inf */
    TRUTH_ERR_RANGE = 3,      /* an angle left the int64 turn range, or fs <= 0 */
    TRUTH_ERR_NOT_STATIC = 4, /* eq. (2) asked of a dynamic cone */
    TRUTH_ERR_LIBRARY = 5     /* ConeattBodyRatesFromCone_f64 returned an error */
} TruthStatus;

/* Human-readable name of a status (static string, never NULL). */
const char *TruthStatusName(TruthStatus status);

/* The prepared model (treat as private). Turn coefficients: value(t) = c[0] + c[1] t + c[2] t². */
typedef struct {
    TruthMotion motion;
    double precessionTurns[3];
    double spinTurns[3];
    double alpha0Rad, alphaRateRadps;
    double coningRadps, coningAccelRadps2;
    double spinRadps, spinAccelRadps2;
    double rippleRad, rippleHz, ripplePhaseRad;
    double axisRateRadps;
    double dynamicStartS;
    uint32_t isStatic; /* 1: eq. (2) gives the body rates */
    uint32_t hasTurn;  /* 1: the cone axis turns */
} TruthModel;

/* The truth at one instant. Angles: precession/spin in turns, nutation in rad; rates in rad/s. */
typedef struct {
    double tS;                    /* time (s), rounded to double */
    SimTurns precession;          /* δ1 */
    double nutationRad;           /* δ2 */
    SimTurns spin;                /* δ3 */
    ConeattCone_f64 coneRates;    /* δ̇1, δ̇2, δ̇3 (rad/s) */
    ConeattVector3_f64 bodyRates; /* ωx, ωy, ωz (rad/s) */
    double axisAngleRad;          /* θ: cone axis turn so far (rad), 0 without a turn */
    double precessionDevTurns;    /* turning axis: δ1 minus the un-turned cone's δ1 (turns) */
    double spinDevTurns;          /* turning axis: δ3 minus the un-turned cone's δ3 (turns) */
} TruthState;

/* Checks (finite) and prepares the model. */
TruthStatus TruthInitialise(TruthModel *model, const TruthMotion *motion);

/* 1 if the model is a static cone (eq. 2 applies). */
uint32_t TruthIsStatic(const TruthModel *model);

/* Truth at t = tHi + tLo (a double-double time, tLo may be 0). */
TruthStatus TruthAtTime(const TruthModel *model, double tHi, double tLo, TruthState *out);

/* As TruthAtTime; with a turning axis δ1 and δ3 are continued from hint (a state at a nearby time,
 * see above; NULL: none). Without a turn the hint is not used. */
TruthStatus TruthAtTimeNear(const TruthModel *model, double tHi, double tLo, const TruthState *hint,
                            TruthState *out);

/* Truth at sample n of a stream sampled at fs: t = n / fs evaluated as double-double. */
TruthStatus TruthAtSample(const TruthModel *model, uint64_t n, double sampleRateHz,
                          TruthState *out);
TruthStatus TruthAtSampleNear(const TruthModel *model, uint64_t n, double sampleRateHz,
                              const TruthState *hint, TruthState *out);

/* Body rates only (rad/s) at t = tHi + tLo: what TruthAtTime gives in bodyRates, for the
 * oversampled gyro filter input. */
TruthStatus TruthBodyRatesAt(const TruthModel *model, double tHi, double tLo,
                             ConeattVector3_f64 *bodyRates);

/* The true attitude as a DCM (body -> launch frame, attitude.h) from the reported angles. */
void TruthDcm(const TruthState *state, SimDcm *out);

/* Eq. (2) closed form for a static cone at t = tHi + tLo: body rates (rad/s). */
TruthStatus TruthStaticRatesEq2(const TruthModel *model, double tHi, double tLo,
                                ConeattVector3_f64 *bodyRates);

/* Minimum and maximum of the cone's own δ2 over [0, durationS] (rad), bounding the ripple by its
 * amplitude (a turning axis moves δ2 of the launch frame by up to ±θ more: see truth.c's users). */
TruthStatus TruthNutationBounds(const TruthModel *model, double durationS, double *minRad,
                                double *maxRad);

/* Total value in rad (rounded to double). */
double SimTurnsToRad(const SimTurns *a);
/* Fraction as an angle in [0, 2π) (rad). */
double SimTurnsFracRad(const SimTurns *a);
/* a − b in turns, without cancellation of the whole turns. */
double SimTurnsDiff(const SimTurns *a, const SimTurns *b);

#endif /* SIM_TRUTH_H */
