/*
 * static_cone.h — the static cone of the paper's eq. (2), written once for every test that feeds
 * it (tests/unit, tests/reliability, tests/fuzz): δ1 = Ω t, δ2 = α, δ3 = ω0 t, so by eq. (3)
 *     ωx = Ω (cos α − 1) + ω0,   ωy = −Ω cos φ sin α,   ωz = −Ω sin φ sin α,   φ = (Ω − ω0) t.
 * The paper's case: Ω = 180 °/s coning, ω0 = 1440 °/s spin, α = 5°. Test-only, double precision.
 */
#ifndef STATIC_CONE_H
#define STATIC_CONE_H

#include <math.h>

#define STATIC_CONE_DEG              (3.14159265358979323846 / 180.0) /* rad per ° */
#define STATIC_CONE_PAPER_CONING_DPS 180.0
#define STATIC_CONE_PAPER_SPIN_DPS   1440.0
#define STATIC_CONE_PAPER_ALPHA_DEG  5.0

/* Body rates w[x, y, z] (rad/s) at time t (s) of the cone: coning Ω and spin ω0 in °/s, α in °. */
static inline void StaticConeRates(double coningDps, double spinDps, double alphaDeg, double t,
                                   double w[3])
{
    const double omega = coningDps * STATIC_CONE_DEG;
    const double spin = spinDps * STATIC_CONE_DEG;
    const double alpha = alphaDeg * STATIC_CONE_DEG;
    const double phase = (omega - spin) * t;
    w[0] = omega * (cos(alpha) - 1.0) + spin;
    w[1] = -omega * cos(phase) * sin(alpha);
    w[2] = -omega * sin(phase) * sin(alpha);
}

/* The paper's cone at sample i of fs = 1 kHz. */
static inline void StaticConePaperRates(unsigned long i, double w[3])
{
    StaticConeRates(STATIC_CONE_PAPER_CONING_DPS, STATIC_CONE_PAPER_SPIN_DPS,
                    STATIC_CONE_PAPER_ALPHA_DEG, (double)i / 1000.0, w);
}

#endif /* STATIC_CONE_H */
