/*
 * test_truth_check.c — an independent check of host_sim's truth for the flight-envelope motions
 * (F1, F2, F3, F4, F6, F7: ramps, ripple, dynamic start, spin decay, gravity turn): the truth body
 * rates, integrated here as a quaternion by a fixed-step RK4 of our own, must give the truth
 * attitude (the reported cone angles, turned into a rotation by this file's own formula) within
 * 1e-6 rad over the whole 60 s.
 *
 * The integrator. At 100,000 °/s a plain quaternion RK4 needs h ≈ 8 µs (its phase error per step is
 * ~(ωh/2)^5/120), 7.5 M steps per run. Instead the fast spin is taken out exactly: with
 *     q(t) = p(t) ⊗ qx(s(t)),   qx(s) = (cos s/2, sin s/2 · e_x),   ds/dt = ωx,
 * q̇ = ½ q ⊗ (0, ω) holds if and only if ṗ = ½ p ⊗ (0, Rx(s) (0, ωy, ωz)) (Rx(s): rotation by s about
 * x). In that frame the radial rates turn at Ω cos α instead of ~1,745 rad/s, so the classical RK4 on
 * (s, p) with h = 100 µs is accurate to ~1e-9 rad over 60 s (halving h changes the result by less
 * than that: test_integrator_converges). s (up to 1e5 rad) is summed with compensation. Nothing of
 * host_sim is used except TruthInitialise/TruthAtTime (the thing under test) and the preset table.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "scenario.h"
#include "truth.h"
#include "unity.h"

#define PI_D     3.14159265358979323846
#define TWO_PI_D 6.28318530717958647692

void setUp(void) {}
void tearDown(void) {}

typedef struct {
    double w, x, y, z;
} Q;

static Q qmul(Q a, Q b)
{
    Q r;
    r.w = a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z;
    r.x = a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y;
    r.y = a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x;
    r.z = a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w;
    return r;
}

static Q qaxis(double angle, int axis)
{
    Q r = { cos(angle / 2.0), 0.0, 0.0, 0.0 };
    const double s = sin(angle / 2.0);
    if (axis == 0) {
        r.x = s;
    } else if (axis == 1) {
        r.y = s;
    } else {
        r.z = s;
    }
    return r;
}

/* The cone attitude as a quaternion, from our own reading of the parameterisation:
 * body -> cone frame = Rx(δ1) Rz(δ2) Rx(δ3 − δ1). */
static Q coneQuat(const TruthState *s)
{
    const double p = TWO_PI_D * s->precession.frac;
    double d = (double)(s->spin.turns - s->precession.turns) + (s->spin.frac - s->precession.frac);
    d -= floor(d + 0.5);
    return qmul(qmul(qaxis(p, 0), qaxis(s->nutationRad, 2)), qaxis(TWO_PI_D * d, 0));
}

/* angle (rad) of the rotation between two unit quaternions */
static double qangle(Q a, Q b)
{
    const Q conj = { a.w, -a.x, -a.y, -a.z };
    const Q e = qmul(conj, b);
    return 2.0 * atan2(sqrt(e.x * e.x + e.y * e.y + e.z * e.z), fabs(e.w));
}

/* truth at t = k / rate (double-double time) */
static void truthAt(const TruthModel *m, uint64_t k, double rate, TruthState *out)
{
    const double kd = (double)k;
    const double hi = kd / rate;
    const double lo = -fma(hi, rate, -kd) / rate;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthAtTime(m, hi, lo, out));
}

typedef struct {
    double ws;     /* ωx */
    double vy, vz; /* ωy, ωz */
} Rates;

static Rates ratesAt(const TruthModel *m, uint64_t k, double rate, double xScale)
{
    TruthState s;
    Rates r;
    truthAt(m, k, rate, &s);
    r.ws = s.bodyRates.x * xScale;
    r.vy = s.bodyRates.y;
    r.vz = s.bodyRates.z;
    return r;
}

/* ṗ = ½ p ⊗ (0, Rx(s)(0, ωy, ωz)) */
static Q pdot(Q p, double s, Rates w)
{
    const double c = cos(s);
    const double sn = sin(s);
    const Q v = { 0.0, 0.0, w.vy * c - w.vz * sn, w.vy * sn + w.vz * c };
    Q r = qmul(p, v);
    r.w *= 0.5;
    r.x *= 0.5;
    r.y *= 0.5;
    r.z *= 0.5;
    return r;
}

static Q qaxpy(Q p, double h, Q k)
{
    Q r;
    r.w = p.w + h * k.w;
    r.x = p.x + h * k.x;
    r.y = p.y + h * k.y;
    r.z = p.z + h * k.z;
    return r;
}

/* Integrates over [0, durationS] with step 1/stepsPerS; returns the largest angle between the
 * integrated and the truth attitude, checked every checkEvery steps and at the end. */
static double integrate(const SimConfig *cfg, uint32_t stepsPerS, double durationS,
                        uint32_t checkEvery, double xScale)
{
    TruthModel m;
    TruthState t0;
    TruthState tn;
    const double h = 1.0 / (double)stepsPerS;
    const double stageRate = 2.0 * (double)stepsPerS; /* stage times are multiples of h/2 */
    const uint64_t steps = (uint64_t)llround(durationS * (double)stepsPerS);
    uint64_t n;
    double sHi = 0.0;
    double sLo = 0.0;
    double worst = 0.0;
    Q p;
    Rates w0;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, TruthInitialise(&m, &cfg->motion));
    truthAt(&m, 0u, stageRate, &t0);
    p = coneQuat(&t0);
    w0 = ratesAt(&m, 0u, stageRate, xScale);
    for (n = 0u; n < steps; ++n) {
        const Rates wm = ratesAt(&m, 2u * n + 1u, stageRate, xScale);
        const Rates w1 = ratesAt(&m, 2u * n + 2u, stageRate, xScale);
        const double s = sHi + sLo;
        /* RK4 on (s, p); ds/dt = ωx does not depend on the state */
        const double s2 = s + 0.5 * h * w0.ws;
        const double s3 = s + 0.5 * h * wm.ws;
        const double s4 = s + h * wm.ws;
        const Q k1 = pdot(p, s, w0);
        const Q k2 = pdot(qaxpy(p, 0.5 * h, k1), s2, wm);
        const Q k3 = pdot(qaxpy(p, 0.5 * h, k2), s3, wm);
        const Q k4 = pdot(qaxpy(p, h, k3), s4, w1);
        const double ds = (h / 6.0) * (w0.ws + 4.0 * wm.ws + w1.ws);
        double norm;
        {
            /* compensated sum of s */
            const double y = ds - sLo;
            const double tt = sHi + y;
            sLo = (tt - sHi) - y;
            sHi = tt;
        }
        p.w += (h / 6.0) * (k1.w + 2.0 * k2.w + 2.0 * k3.w + k4.w);
        p.x += (h / 6.0) * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x);
        p.y += (h / 6.0) * (k1.y + 2.0 * k2.y + 2.0 * k3.y + k4.y);
        p.z += (h / 6.0) * (k1.z + 2.0 * k2.z + 2.0 * k3.z + k4.z);
        norm = sqrt(p.w * p.w + p.x * p.x + p.y * p.y + p.z * p.z);
        p.w /= norm;
        p.x /= norm;
        p.y /= norm;
        p.z /= norm;
        w0 = w1;
        if ((((n + 1u) % checkEvery) == 0u) || ((n + 1u) == steps)) {
            const Q q = qmul(p, qaxis(sHi + sLo, 0));
            double a;
            truthAt(&m, 2u * (n + 1u), stageRate, &tn);
            a = qangle(q, coneQuat(&tn));
            if (a > worst) {
                worst = a;
            }
        }
    }
    return worst;
}

static void checkPreset(const char *name)
{
    SimConfig cfg;
    double worst;
    SimConfigDefault(&cfg);
    TEST_ASSERT_EQUAL_INT(0, SimScenarioApply(name, &cfg));
    worst = integrate(&cfg, 10000u, cfg.durationS, 1000u, 1.0);
    (void)printf("truth check %s: largest attitude difference over %g s = %.3g rad\n", name,
                 cfg.durationS, worst);
    TEST_ASSERT_TRUE_MESSAGE(worst < 1e-6, name);
}

void test_F1_static_truth_integrates_to_its_attitude(void)
{
    checkPreset("F1");
}
void test_F2_damping_truth_integrates_to_its_attitude(void)
{
    checkPreset("F2");
}
void test_F3_ripple_truth_integrates_to_its_attitude(void)
{
    checkPreset("F3");
}
void test_F4_dynamic_start_truth_integrates_to_its_attitude(void)
{
    checkPreset("F4");
}
void test_F6_spin_decay_truth_integrates_to_its_attitude(void)
{
    checkPreset("F6");
}
void test_F7_gravity_turn_truth_integrates_to_its_attitude(void)
{
    checkPreset("F7");
}

/* The integrator itself: halving the step moves the F3 result by less than 1e-8 rad over 10 s. */
void test_integrator_converges(void)
{
    SimConfig cfg;
    double a;
    double b;
    SimConfigDefault(&cfg);
    TEST_ASSERT_EQUAL_INT(0, SimScenarioApply("F3", &cfg));
    a = integrate(&cfg, 10000u, 10.0, 100000u, 1.0);
    b = integrate(&cfg, 20000u, 10.0, 200000u, 1.0);
    TEST_ASSERT_TRUE(fabs(a - b) < 1e-8);
}

/* The check can fail: an x rate off by 1e-8 (1.7e-5 rad/s at 100,000 °/s) is seen within 1 s. */
void test_check_sees_a_wrong_rate(void)
{
    SimConfig cfg;
    SimConfigDefault(&cfg);
    TEST_ASSERT_EQUAL_INT(0, SimScenarioApply("F7", &cfg));
    TEST_ASSERT_TRUE(integrate(&cfg, 10000u, 1.0, 1000u, 1.0 + 1e-8) > 1e-6);
}
