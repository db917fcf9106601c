/*
 * test_coneatt_robustmode.c — Unity tests of the robust roll correction (CONEATT_CORRECTION_ROBUST):
 * the static-cone gate and its estimate, the rollback of a block that is not static (estimate
 * frozen at the committed blocks), the fallback to the cone-centre estimator where no static
 * phase exists (a nutation ripple from the start), noise only (nothing fed back), and bad input
 * (settings refused, getter misuse, corrupted estimator state, non-finite rates: state unchanged),
 * the separate robust state (attach, ROBUST without one refused, the switch into ROBUST at a step
 * boundary with fresh estimators).
 *
 * The truth is written here, independently of the library: a cone with
 *   δ1 = Ω0 t + ½ Ω' t²,  δ2 = α0 + α' t + a sin(2π f t),  δ3 = ω0 t,
 * and the body rates of the paper's eq. (3), φ = δ1 − δ3:
 *   ωx = δ1'(cos δ2 − 1) + δ3',  ωy = −δ1' cos φ sin δ2 − δ2' sin φ,  ωz = −δ1' sin φ sin δ2 + δ2' cos φ.
 * The measured ωx is (1 + k)·ωx; optional white noise on every axis (a seeded LCG + Box–Muller).
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "coneatt.h"
#include "coneatt_prefilter.h"
#include "unity.h"

#define PI  3.14159265358979323846
#define DEG (PI / 180.0)

void setUp(void) {}
void tearDown(void) {}

typedef struct {
    double spinDps, coningDps, coningAccelDps2, alphaDeg, alphaRateDps, rippleDeg, rippleHz;
    double rateHz, durationS, k, noiseDps; /* noiseDps: per-sample σ on every axis (°/s) */
    int f32;                               /* 1: the float32 twin */
    double phaseChangeS;                   /* > 0: α' is 0 before this time, alphaRateDps after */
    uint32_t seed;                         /* noise seed */
    int rawSamples;                        /* 1: robust mode without the measurement prefilter */
} Case;

typedef struct {
    double maxRollErrDeg;
    double finalRollErrDeg;
    int badStatus;
    ConeattRobustEstimate_f64 est; /* float32 read-out widened */
} Outcome;

static uint64_t rngState;
static double Uniform(void)
{
    rngState = rngState * 6364136223846793005ull + 1442695040888963407ull;
    return ((double)(rngState >> 11) + 0.5) / 9007199254740992.0;
}
static double Gauss(void)
{
    return sqrt(-2.0 * log(Uniform())) * cos(2.0 * PI * Uniform());
}

static void Truth(const Case *c, double t, double ang[3], double w[3])
{
    const double om0 = c->coningDps * DEG;
    const double omd = c->coningAccelDps2 * DEG;
    const double spin = c->spinDps * DEG;
    const double ramp = c->alphaRateDps * DEG;
    const double tr =
        (c->phaseChangeS > 0.0) ? (t > c->phaseChangeS ? t - c->phaseChangeS : 0.0) : t;
    const double trRate = (c->phaseChangeS > 0.0) ? (t > c->phaseChangeS ? 1.0 : 0.0) : 1.0;
    const double wr = 2.0 * PI * c->rippleHz;
    const double d1 = om0 * t + 0.5 * omd * t * t;
    const double d2 = c->alphaDeg * DEG + ramp * tr + c->rippleDeg * DEG * sin(wr * t);
    const double d3 = spin * t;
    const double d1r = om0 + omd * t;
    const double d2r = ramp * trRate + c->rippleDeg * DEG * wr * cos(wr * t);
    const double phi = d1 - d3;
    ang[0] = d1;
    ang[1] = d2;
    ang[2] = d3;
    w[0] = d1r * (cos(d2) - 1.0) + spin;
    w[1] = -d1r * cos(phi) * sin(d2) - d2r * sin(phi);
    w[2] = -d1r * sin(phi) * sin(d2) + d2r * cos(phi);
}

static void Widen(const ConeattRobustEstimate_f32 *e, ConeattRobustEstimate_f64 *o)
{
    o->kApplied = e->kApplied;
    o->kVariance = e->kVariance;
    o->kStatic = e->kStatic;
    o->kStaticSigma = e->kStaticSigma;
    o->kCentre = e->kCentre;
    o->centreResidK = e->centreResidK;
    o->gate = e->gate;
    o->source = e->source;
    o->blocksCommitted = e->blocksCommitted;
    o->centreEstimates = e->centreEstimates;
    o->radialOffsetY = e->radialOffsetY;
    o->radialOffsetZ = e->radialOffsetZ;
}

/* the robust states of Run (static: ~1 kB each) */
static ConeattRobustState_f32 runRobust32;
static ConeattRobustState_f64 runRobust64;

static Outcome Run(const Case *c, ConeattCorrection correction)
{
    Outcome out;
    ConeattState_f64 s64;
    ConeattState_f32 s32;
    double ang[3];
    double w[3];
    const uint32_t n = (uint32_t)(c->durationS * c->rateHz) + 1u;
    uint32_t i;
    memset(&out, 0, sizeof(out));
    rngState = 12345u + 7919u * c->seed;
    Truth(c, 0.0, ang, w);
    if (c->f32 != 0) {
        ConeattSettings_f32 cfg = coneattSettingsDefault_f32;
        cfg.sampleRateHz = (float)c->rateHz;
        cfg.initial.precession = 0.0f;
        cfg.initial.nutation = (float)ang[1];
        cfg.initial.spin = 0.0f;
        cfg.referenceNutationRad = (float)ang[1];
        cfg.correction = correction;
        cfg.robust.usePrefilter = c->rawSamples != 0 ? 0u : 1u;
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialiseRobust_f32(&s32, &runRobust32, &cfg));
    } else {
        ConeattSettings_f64 cfg = coneattSettingsDefault_f64;
        cfg.sampleRateHz = c->rateHz;
        cfg.initial.precession = 0.0;
        cfg.initial.nutation = ang[1];
        cfg.initial.spin = 0.0;
        cfg.referenceNutationRad = ang[1];
        cfg.correction = correction;
        cfg.robust.usePrefilter = c->rawSamples != 0 ? 0u : 1u;
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialiseRobust_f64(&s64, &runRobust64, &cfg));
    }
    for (i = 0u; i < n; i++) {
        const double t = (double)i / c->rateHz;
        double m[3];
        ConeattStatus st;
        uint32_t index;
        double spinEst;
        Truth(c, t, ang, w);
        m[0] = (1.0 + c->k) * w[0];
        m[1] = w[1];
        m[2] = w[2];
        if (c->noiseDps > 0.0) {
            m[0] += c->noiseDps * DEG * Gauss();
            m[1] += c->noiseDps * DEG * Gauss();
            m[2] += c->noiseDps * DEG * Gauss();
        }
        if (c->f32 != 0) {
            const ConeattVector3_f32 v = { (float)m[0], (float)m[1], (float)m[2] };
            ConeattAttitude_f32 a;
            st = ConeattUpdate_f32(&s32, &v);
            TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetAttitude_f32(&s32, &a));
            index = a.sampleIndex;
            spinEst = ConeattAngleToDouble_f32(&a.spin);
        } else {
            const ConeattVector3_f64 v = { m[0], m[1], m[2] };
            ConeattAttitude_f64 a;
            st = ConeattUpdate_f64(&s64, &v);
            TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetAttitude_f64(&s64, &a));
            index = a.sampleIndex;
            spinEst = ConeattAngleToDouble_f64(&a.spin);
        }
        if (st != CONEATT_OK) {
            out.badStatus++;
        }
        if (index == i) {
            const double err = (spinEst - ang[2]) / DEG;
            if (fabs(err) > fabs(out.maxRollErrDeg)) {
                out.maxRollErrDeg = err;
            }
            out.finalRollErrDeg = err;
        }
    }
    if (correction == CONEATT_CORRECTION_ROBUST) {
        if (c->f32 != 0) {
            ConeattRobustEstimate_f32 e;
            TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetRobustEstimate_f32(&s32, &e));
            Widen(&e, &out.est);
        } else {
            TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetRobustEstimate_f64(&s64, &out.est));
        }
    }
    return out;
}

/* 100,000 °/s spin, 180 °/s coning, 5°: the flight-envelope geometry, 20 kHz */
static Case Base(void)
{
    Case c;
    memset(&c, 0, sizeof(c));
    c.spinDps = 100000.0;
    c.coningDps = 180.0;
    c.alphaDeg = 5.0;
    c.rateHz = 20000.0;
    c.durationS = 1.0;
    c.k = 1.0e-4;
    return c;
}

/* ---- the gate and the static estimator ------------------------------------------------------ */

static void StaticConeOpensGateAndEstimatesK(int f32)
{
    Case c = Base();
    Outcome none;
    Outcome rob;
    c.f32 = f32;
    c.noiseDps = 0.1; /* σ per sample, ≈ 7e-4 °/√s at 20 kHz */
    none = Run(&c, CONEATT_CORRECTION_NONE);
    rob = Run(&c, CONEATT_CORRECTION_ROBUST);
    TEST_ASSERT_EQUAL_INT(0, rob.badStatus);
    TEST_ASSERT_EQUAL_INT(CONEATT_ROBUST_GATE_OPEN, rob.est.gate);
    TEST_ASSERT_EQUAL_INT(CONEATT_ROBUST_SOURCE_STATIC, rob.est.source);
    /* 1 s of 0.05 s blocks, less block 0 and the block held before commit */
    TEST_ASSERT_TRUE(rob.est.blocksCommitted >= 17u);
    /* k to 0.5 %, its σ reported and consistent */
    TEST_ASSERT_DOUBLE_WITHIN(5.0e-7, 1.0e-4, rob.est.kStatic);
    TEST_ASSERT_EQUAL_DOUBLE(rob.est.kStatic, rob.est.kApplied);
    TEST_ASSERT_TRUE(rob.est.kStaticSigma > 0.0 && rob.est.kStaticSigma < 5.0e-7);
    TEST_ASSERT_DOUBLE_WITHIN(1e-20, rob.est.kStaticSigma * rob.est.kStaticSigma,
                              rob.est.kVariance);
    /* uncorrected: k·ωx·t ≈ 10° after 1 s; robust: the first 0.15 s only (≈ 1.5°) */
    TEST_ASSERT_TRUE(fabs(none.finalRollErrDeg) > 9.0);
    TEST_ASSERT_TRUE(fabs(rob.maxRollErrDeg) < 2.0); /* 3 blocks before the first commit */
    TEST_ASSERT_TRUE(fabs(rob.finalRollErrDeg) < 1.5);
}
void test_static_cone_gate_open_f64(void)
{
    StaticConeOpensGateAndEstimatesK(0);
}
void test_static_cone_gate_open_f32(void)
{
    StaticConeOpensGateAndEstimatesK(1);
}

/* ---- rollback: the first non-static block is dropped, the estimate frozen ------------------- */

void test_nutation_change_rolls_back_and_freezes(void)
{
    Case c = Base();
    Case still = Base();
    Outcome rob;
    Outcome ref;
    c.durationS = 0.6;
    c.noiseDps = 0.1;
    c.alphaRateDps = -0.5; /* from 0.3 s on */
    c.phaseChangeS = 0.3;
    still.durationS = 0.3;
    still.noiseDps = 0.1;
    rob = Run(&c, CONEATT_CORRECTION_ROBUST);
    ref = Run(&still, CONEATT_CORRECTION_ROBUST);
    TEST_ASSERT_EQUAL_INT(CONEATT_ROBUST_GATE_CLOSED, rob.est.gate);
    TEST_ASSERT_EQUAL_INT(CONEATT_ROBUST_SOURCE_FROZEN, rob.est.source); /* no revolution yet */
    /* the estimate is the one of the static blocks (at most one more block than the static
     * 0.3 s run: the block straddling the change may still pass), not one biased by the ramp */
    TEST_ASSERT_TRUE(rob.est.blocksCommitted <= ref.est.blocksCommitted + 1u);
    TEST_ASSERT_DOUBLE_WITHIN(3.0e-6, 1.0e-4, rob.est.kStatic);
    TEST_ASSERT_EQUAL_DOUBLE(rob.est.kStatic, rob.est.kApplied);
    /* without the rollback a 0.5 °/s ramp read as k would be ≈ 35 % off after 0.3 s */
}

/* ---- fallback: a nutation ripple from the start refuses the gate; the centre takes over ----- */

static void FallbackToCentre(int f32)
{
    Case c = Base();
    Outcome rob;
    Outcome none;
    /* faster coning so that revolutions are short: 720 °/s (0.5 s per revolution) */
    c.coningDps = 720.0;
    c.spinDps = 36000.0;
    c.k = 1.0e-3;
    c.rippleDeg = 0.2;
    c.rippleHz = 11.0;
    c.alphaRateDps = -0.2;
    c.coningAccelDps2 = -4.0;
    c.durationS = 4.0;
    c.f32 = f32;
    /* the estimator on its own: an 11 Hz ripple this close to the 98 Hz radial frequency leaks
     * into the prefilter's offset fit (|H| ≈ 11/98), which is not what this test is about */
    c.rawSamples = 1;
    none = Run(&c, CONEATT_CORRECTION_NONE);
    rob = Run(&c, CONEATT_CORRECTION_ROBUST);
    TEST_ASSERT_EQUAL_INT(0, rob.badStatus);
    TEST_ASSERT_EQUAL_INT(CONEATT_ROBUST_GATE_REFUSED, rob.est.gate);
    TEST_ASSERT_EQUAL_INT(CONEATT_ROBUST_SOURCE_CENTRE, rob.est.source);
    TEST_ASSERT_TRUE(rob.est.centreEstimates >= 4u);
    TEST_ASSERT_DOUBLE_WITHIN(3.0e-5, 1.0e-3, rob.est.kCentre); /* 3 % */
    TEST_ASSERT_EQUAL_DOUBLE(rob.est.kCentre, rob.est.kApplied);
    /* the first revolution runs uncorrected: ≈ 0.5 s of k·ωx = 36 °/s */
    TEST_ASSERT_TRUE(fabs(none.finalRollErrDeg) > 120.0);
    TEST_ASSERT_TRUE(fabs(rob.finalRollErrDeg) < 0.25 * fabs(none.finalRollErrDeg));
}
void test_ripple_falls_back_to_centre_f64(void)
{
    FallbackToCentre(0);
}
void test_ripple_falls_back_to_centre_f32(void)
{
    FallbackToCentre(1);
}

void test_no_estimate_before_first_revolution(void)
{
    Case c = Base();
    Outcome rob;
    c.rippleDeg = 0.2;
    c.rippleHz = 3.0;
    c.durationS = 1.0; /* half a precession revolution at 180 °/s */
    rob = Run(&c, CONEATT_CORRECTION_ROBUST);
    TEST_ASSERT_EQUAL_INT(CONEATT_ROBUST_GATE_REFUSED, rob.est.gate);
    TEST_ASSERT_EQUAL_INT(CONEATT_ROBUST_SOURCE_NONE, rob.est.source);
    TEST_ASSERT_EQUAL_DOUBLE(0.0, rob.est.kApplied);
    TEST_ASSERT_EQUAL_UINT32(0u, rob.est.centreEstimates);
    TEST_ASSERT_EQUAL_DOUBLE(-1.0, rob.est.kVariance);
}

/* A 3 Hz nutation ripple from the start, 12 noise seeds: no seed may feed back a static k̂ more
 * than 10 % off (in coneatt-sim, seed 2 of such a case once passed the |ω_r| tests with a k̂ 20×
 * too large; the block-slope test of the gate was added for it). */
void test_ripple_with_steady_radial_rate_is_not_static(void)
{
    Case c = Base();
    uint32_t seed;
    c.rippleDeg = 0.2;
    c.rippleHz = 3.0;
    c.noiseDps = 0.1;
    c.durationS = 0.4;
    for (seed = 0u; seed < 12u; seed++) {
        Outcome rob;
        c.seed = seed;
        rob = Run(&c, CONEATT_CORRECTION_ROBUST);
        TEST_ASSERT_TRUE(rob.est.source == CONEATT_ROBUST_SOURCE_NONE ||
                         fabs(rob.est.kApplied - c.k) < 0.1 * c.k);
    }
}

/* The float32 twin feeds k̂ back as precisely as the float64 one: a static cone whose k puts
 * 1 + k half-way between two floats (k = 838.5·2^-23), where a float32 gain 1/(1 + k̂) would be
 * off by up to 6e-8 in k (0.017° of roll per 3 s at 100,000 °/s). */
void test_f32_feedback_not_quantised(void)
{
    Case c = Base();
    Outcome r32;
    Outcome r64;
    c.k = 838.5 / 8388608.0;
    c.durationS = 3.0;
    c.rawSamples = 1;
    c.f32 = 1;
    r32 = Run(&c, CONEATT_CORRECTION_ROBUST);
    c.f32 = 0;
    r64 = Run(&c, CONEATT_CORRECTION_ROBUST);
    TEST_ASSERT_EQUAL_INT(CONEATT_ROBUST_SOURCE_STATIC, r32.est.source);
    TEST_ASSERT_EQUAL_INT(CONEATT_ROBUST_SOURCE_STATIC, r64.est.source);
    /* the estimates agree to 3e-8 here (the float32 sums), the fed-back rolls to 1.4e-4°
     * (measured; 0.011° with the quantised gain) */
    TEST_ASSERT_DOUBLE_WITHIN(1.0e-7, r64.est.kApplied, r32.est.kApplied);
    TEST_ASSERT_DOUBLE_WITHIN(0.002, r64.finalRollErrDeg, r32.finalRollErrDeg);
}

/* ---- noise only: nothing is fed back, the error stays that of no correction ----------------- */

void test_noise_only_feeds_nothing_back(void)
{
    Case c = Base();
    Outcome rob;
    Outcome none;
    c.k = 0.0;
    c.noiseDps = 0.1;
    c.durationS = 5.0;
    rob = Run(&c, CONEATT_CORRECTION_ROBUST);
    none = Run(&c, CONEATT_CORRECTION_NONE);
    TEST_ASSERT_EQUAL_DOUBLE(0.0, rob.est.kApplied);
    TEST_ASSERT_EQUAL_INT(CONEATT_ROBUST_SOURCE_NONE, rob.est.source);
    /* never worse than none: the prefilter only moves the noise, by far less than 0.01° */
    TEST_ASSERT_TRUE(fabs(rob.maxRollErrDeg) <= fabs(none.maxRollErrDeg) + 0.01);
    /* without the prefilter nothing is fed back and nothing changes: exactly none */
    c.rawSamples = 1;
    rob = Run(&c, CONEATT_CORRECTION_ROBUST);
    TEST_ASSERT_DOUBLE_WITHIN(1.0e-9, none.maxRollErrDeg, rob.maxRollErrDeg);
}

/* ---- bad input ------------------------------------------------------------------------------ */

void test_bad_robust_settings_refused(void)
{
    ConeattSettings_f64 good = coneattSettingsDefault_f64;
    ConeattState_f64 s;
    ConeattState_f64 before;
    static ConeattRobustState_f64 rs;
    static ConeattRobustState_f64 rBefore;
    size_t i;
    good.correction = CONEATT_CORRECTION_ROBUST;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialiseRobust_f64(&s, &rs, &good));
    for (i = 0u; i < 24u; i++) {
        ConeattSettings_f64 bad = good;
        ConeattRobustSettings_f64 *r = &bad.robust;
        switch (i) {
        case 0: r->blockS = 0.0; break;
        case 1: r->blockS = NAN; break;
        case 2: r->blockS = 11.0; break;
        case 3: r->gateSigmas = 0.5; break;
        case 4: r->gateSigmas = INFINITY; break;
        case 5: r->gateDriftK = -1e-9; break;
        case 6: r->acceptRelSigma = 0.0; break;
        case 7: r->acceptRelSigma = 1.5; break;
        case 8: r->maxScaleError = 0.0; break;
        case 9: r->maxScaleError = 0.6; break;
        case 10: r->centreResidRel = -0.1; break;
        case 11: r->centreResidAbs = NAN; break;
        case 12: r->centreAgreeRel = 11.0; break;
        case 13: r->radialLowPassS = 0.0; break;
        case 14: r->centreSigmas = -1.0; break;
        case 15: r->centreRevolutions = 0u; break;
        case 16: r->centreRevolutions = 1001u; break;
        case 17: r->centreSigmas = NAN; break;
        case 18: r->radialLowPassS = -INFINITY; break;
        case 19: r->gateDriftK = 2.0; break;
        case 20: r->centreResidAbs = 2.0; break;
        case 21: r->maxRateShare = 0.0; break;
        case 22: r->maxRateShare = 1.5; break;
        default: bad.correction = (ConeattCorrection)3; break;
        }
        memcpy(&before, &s, sizeof(s));
        memcpy(&rBefore, &rs, sizeof(rs));
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS,
                              ConeattInitialiseRobust_f64(&s, &rs, &bad));
        TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));
        TEST_ASSERT_EQUAL_MEMORY(&rBefore, &rs, sizeof(rs));
        /* a robust state attached for a later switch: its settings are checked in PAPER too */
        if (i < 23u) {
            bad.correction = CONEATT_CORRECTION_PAPER;
            TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS,
                                  ConeattInitialiseRobust_f64(&s, &rs, &bad));
            TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));
            TEST_ASSERT_EQUAL_MEMORY(&rBefore, &rs, sizeof(rs));
        }
    }
    /* the prefilter's own settings (embedded) refused: both states unchanged */
    {
        ConeattSettings_f64 bad = good;
        bad.robust.usePrefilter = 1u;
        bad.robust.prefilter = coneattPrefilterSettingsDefault_f64;
        bad.robust.prefilter.sampleRateHz = 1000.0; /* replaced by the settings' own */
        bad.robust.prefilter.offsetWindowRevolutions = -1.0;
        memcpy(&before, &s, sizeof(s));
        memcpy(&rBefore, &rs, sizeof(rs));
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS,
                              ConeattInitialiseRobust_f64(&s, &rs, &bad));
        TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));
        TEST_ASSERT_EQUAL_MEMORY(&rBefore, &rs, sizeof(rs));
    }
    /* without a robust state the robust block is not looked at, and ROBUST is refused */
    {
        ConeattSettings_f32 other = coneattSettingsDefault_f32;
        ConeattState_f32 s32;
        ConeattState_f32 b32;
        other.correction = CONEATT_CORRECTION_PAPER;
        other.robust.blockS = -1.0f;
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialise_f32(&s32, &other));
        memcpy(&b32, &s32, sizeof(s32));
        other.robust.blockS = 0.05f;
        other.correction = CONEATT_CORRECTION_ROBUST;
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS, ConeattInitialise_f32(&s32, &other));
        TEST_ASSERT_EQUAL_MEMORY(&b32, &s32, sizeof(s32));
    }
}

void test_getter_misuse(void)
{
    ConeattSettings_f64 cfg = coneattSettingsDefault_f64;
    ConeattState_f64 s;
    ConeattRobustEstimate_f64 e;
    ConeattRobustEstimate_f64 eBefore;
    memset(&e, 0x5A, sizeof(e));
    memcpy(&eBefore, &e, sizeof(e));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattGetRobustEstimate_f64(NULL, &e));
    cfg.correction = CONEATT_CORRECTION_PAPER;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialise_f64(&s, &cfg));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattGetRobustEstimate_f64(&s, NULL));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS, ConeattGetRobustEstimate_f64(&s, &e));
    TEST_ASSERT_EQUAL_MEMORY(&eBefore, &e, sizeof(e));
    memset(&s, 0, sizeof(s));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, ConeattGetRobustEstimate_f64(&s, &e));
    TEST_ASSERT_EQUAL_MEMORY(&eBefore, &e, sizeof(e));
    cfg.correction = CONEATT_CORRECTION_ROBUST;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialiseRobust_f64(&s, &runRobust64, &cfg));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetRobustEstimate_f64(&s, &e));
    TEST_ASSERT_EQUAL_INT(CONEATT_ROBUST_GATE_WARMUP, e.gate);
    TEST_ASSERT_EQUAL_INT(CONEATT_ROBUST_SOURCE_NONE, e.source);
    TEST_ASSERT_EQUAL_DOUBLE(0.0, e.kApplied);
}

void test_corrupted_estimator_state_refused(void)
{
    const double bad[3] = { NAN, INFINITY, -INFINITY };
    ConeattSettings_f64 cfg = coneattSettingsDefault_f64;
    ConeattState_f64 good;
    ConeattState_f64 s;
    const ConeattVector3_f64 w = { 10.0, 0.1, -0.05 };
    ConeattRobustEstimate_f64 e;
    uint32_t i;
    size_t b;
    size_t f;
    static ConeattRobustState_f64 rGood;
    static ConeattRobustState_f64 r;
    static ConeattRobustState_f64 rBefore;
    cfg.correction = CONEATT_CORRECTION_ROBUST;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialiseRobust_f64(&good, &rGood, &cfg));
    for (i = 0u; i < 101u; i++) {
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattUpdate_f64(&good, &w));
    }
    good.robust = &r; /* each case corrupts a copy of the robust state */
    for (b = 0u; b < 3u; b++) {
        for (f = 0u; f < 4u; f++) {
            memcpy(&s, &good, sizeof(s));
            memcpy(&r, &rGood, sizeof(r));
            switch (f) {
            case 0: r.kApplied = bad[b]; break;
            case 1: r.m1Re = bad[b]; break;
            case 2: r.kCentre = bad[b]; break;
            default: r.phase = bad[b]; break;
            }
            {
                ConeattState_f64 before;
                memcpy(&before, &s, sizeof(s));
                memcpy(&rBefore, &r, sizeof(r));
                TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, ConeattUpdate_f64(&s, &w));
                TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED,
                                      ConeattGetRobustEstimate_f64(&s, &e));
                TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));
                TEST_ASSERT_EQUAL_MEMORY(&rBefore, &r, sizeof(r));
            }
        }
    }
    memcpy(&s, &good, sizeof(s));
    memcpy(&r, &rGood, sizeof(r));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattUpdate_f64(&s, &w)); /* the copy itself is good */
    memcpy(&s, &good, sizeof(s));
    memcpy(&r, &rGood, sizeof(r));
    r.gate = 4u;
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, ConeattUpdate_f64(&s, &w));
    memcpy(&r, &rGood, sizeof(r));
    r.blockN = r.blockSteps + 1u;
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, ConeattUpdate_f64(&s, &w));
    memcpy(&r, &rGood, sizeof(r));
    r.guard ^= 1u; /* a robust state never initialised (or overwritten) */
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, ConeattUpdate_f64(&s, &w));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, ConeattGetRobustEstimate_f64(&s, &e));
}

/* ---- the separate robust state: attach, ROBUST without one, the switch into ROBUST ---------- */

void test_sizeof_state_without_robust_estimator(void)
{
    /* none/paper users carry only a pointer: 124 B on the M4F (120 B + the pointer), 136 B on a
     * 64-bit host (8-byte pointer and its alignment) */
    TEST_ASSERT_TRUE(sizeof(ConeattState_f32) <= 128u + sizeof(void *));
    TEST_ASSERT_TRUE(sizeof(ConeattRobustState_f32) > 512u);
}

void test_initialise_robust_null_pointers(void)
{
    ConeattSettings_f32 cfg = coneattSettingsDefault_f32;
    ConeattState_f32 s;
    ConeattState_f32 before;
    static ConeattRobustState_f32 r;
    static ConeattRobustState_f32 rBefore;
    memset(&s, 0x3C, sizeof(s));
    memset(&r, 0x3C, sizeof(r));
    memcpy(&before, &s, sizeof(s));
    memcpy(&rBefore, &r, sizeof(r));
    cfg.correction = CONEATT_CORRECTION_ROBUST;
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattInitialiseRobust_f32(NULL, &r, &cfg));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattInitialiseRobust_f32(&s, NULL, &cfg));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, ConeattInitialiseRobust_f32(&s, &r, NULL));
    TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));
    TEST_ASSERT_EQUAL_MEMORY(&rBefore, &r, sizeof(r));
    /* ROBUST through the plain initialise: refused, nothing written */
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS, ConeattInitialise_f32(&s, &cfg));
    TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));
}

void test_robust_mode_without_robust_state_refused(void)
{
    ConeattSettings_f32 cfg = coneattSettingsDefault_f32;
    ConeattState_f32 s;
    ConeattState_f32 before;
    static ConeattRobustState_f32 r;
    const ConeattVector3_f32 w = { 10.0f, 0.1f, -0.05f };
    ConeattRobustEstimate_f32 e;
    ConeattAttitude_f32 a;
    ConeattCorrection cur;
    ConeattCorrection next;
    /* SetCorrection into ROBUST without a robust state: refused, state unchanged */
    cfg.correction = CONEATT_CORRECTION_PAPER;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialise_f32(&s, &cfg));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattUpdate_f32(&s, &w));
    memcpy(&before, &s, sizeof(s));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS,
                          ConeattSetCorrection_f32(&s, CONEATT_CORRECTION_ROBUST));
    TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetCorrection_f32(&s, &cur, &next));
    TEST_ASSERT_EQUAL_INT(CONEATT_CORRECTION_PAPER, next);
    /* a state that says ROBUST (now, or from the next boundary) with no robust state attached is a
     * bad state: every call refuses it */
    cfg.correction = CONEATT_CORRECTION_ROBUST;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialiseRobust_f32(&s, &r, &cfg));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattUpdate_f32(&s, &w));
    s.robust = NULL;
    memcpy(&before, &s, sizeof(s));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, ConeattUpdate_f32(&s, &w));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, ConeattGetRobustEstimate_f32(&s, &e));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, ConeattGetAttitude_f32(&s, &a));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED,
                          ConeattSetCorrection_f32(&s, CONEATT_CORRECTION_PAPER));
    TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));
    cfg.correction = CONEATT_CORRECTION_PAPER;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialise_f32(&s, &cfg));
    s.nextCorrection = CONEATT_CORRECTION_ROBUST; /* pending ROBUST, nothing attached */
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, ConeattUpdate_f32(&s, &w));
}

/* A static cone: PAPER first, then ROBUST from a step boundary in the middle of the run: fresh
 * estimators that start there and find k as if the run had begun there; PAPER again and back
 * into ROBUST: fresh once more. */
static void SwitchIntoRobust(int usePrefilter)
{
    Case c = Base();
    ConeattSettings_f64 cfg = coneattSettingsDefault_f64;
    ConeattState_f64 s;
    ConeattRobustEstimate_f64 e;
    ConeattCorrection cur;
    ConeattCorrection next;
    ConeattAttitude_f64 a;
    double ang[3];
    double w[3];
    double errAtSwitch = 0.0;
    double err = 0.0;
    const uint32_t n = 20000u; /* 1 s */
    const uint32_t at = 4001u; /* odd: in the middle of a step */
    uint32_t i;
    c.noiseDps = 0.1;
    rngState = 777u;
    Truth(&c, 0.0, ang, w);
    cfg.sampleRateHz = c.rateHz;
    cfg.initial.nutation = ang[1];
    cfg.referenceNutationRad = ang[1];
    cfg.correction = CONEATT_CORRECTION_NONE;
    cfg.robust.usePrefilter = (uint32_t)usePrefilter;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialiseRobust_f64(&s, &runRobust64, &cfg));
    /* no estimator while the mode is not ROBUST */
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS, ConeattGetRobustEstimate_f64(&s, &e));
    for (i = 0u; i < n; i++) {
        const double t = (double)i / c.rateHz;
        ConeattVector3_f64 v;
        Truth(&c, t, ang, w);
        v.x = (1.0 + c.k) * w[0] + c.noiseDps * DEG * Gauss();
        v.y = w[1] + c.noiseDps * DEG * Gauss();
        v.z = w[2] + c.noiseDps * DEG * Gauss();
        if (i == at) {
            TEST_ASSERT_EQUAL_INT(CONEATT_OK,
                                  ConeattSetCorrection_f64(&s, CONEATT_CORRECTION_ROBUST));
            TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetCorrection_f64(&s, &cur, &next));
            TEST_ASSERT_EQUAL_INT(CONEATT_CORRECTION_NONE, cur); /* the step in progress */
            TEST_ASSERT_EQUAL_INT(CONEATT_CORRECTION_ROBUST, next);
        }
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattUpdate_f64(&s, &v));
        if (i == at + 1u) {
            /* the boundary: ROBUST from here, its estimators fresh */
            TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetCorrection_f64(&s, &cur, &next));
            TEST_ASSERT_EQUAL_INT(CONEATT_CORRECTION_ROBUST, cur);
            TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetRobustEstimate_f64(&s, &e));
            TEST_ASSERT_EQUAL_INT(CONEATT_ROBUST_GATE_WARMUP, e.gate);
            TEST_ASSERT_EQUAL_UINT32(0u, e.blocksCommitted);
            TEST_ASSERT_EQUAL_DOUBLE(0.0, e.kApplied);
        }
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetAttitude_f64(&s, &a));
        if (a.sampleIndex == i) {
            err = (ConeattAngleToDouble_f64(&a.spin) - ang[2]) / DEG;
            if (i == at + 1u) {
                errAtSwitch = err;
            }
        }
    }
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetRobustEstimate_f64(&s, &e));
    TEST_ASSERT_TRUE(fabs(errAtSwitch) > 1.5);
    if (usePrefilter == 0) {
        TEST_ASSERT_EQUAL_INT(CONEATT_ROBUST_GATE_OPEN, e.gate);
        TEST_ASSERT_EQUAL_INT(CONEATT_ROBUST_SOURCE_STATIC, e.source);
        TEST_ASSERT_TRUE(e.blocksCommitted >= 12u);           /* 0.8 s of blocks from the switch */
        TEST_ASSERT_DOUBLE_WITHIN(2.0e-6, 1.0e-4, e.kStatic); /* 2 % */
        /* uncorrected the error would grow by k·ωx·0.8 s = 8° after the switch */
        TEST_ASSERT_TRUE(fabs(err - errAtSwitch) < 2.0);
    } else {
        /* the prefilter started fresh at the switch: its start transient (its offset fit
         * settles in ~0.3 s) is read by the gate, which closes; its offsets are being fitted */
        TEST_ASSERT_TRUE(e.gate != CONEATT_ROBUST_GATE_WARMUP);
        TEST_ASSERT_TRUE(fabs(err - errAtSwitch) < 8.5); /* never worse than uncorrected */
    }
    /* PAPER, then ROBUST again before any step: fresh once more */
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattSetCorrection_f64(&s, CONEATT_CORRECTION_PAPER));
    {
        ConeattVector3_f64 v = { (1.0 + c.k) * w[0], w[1], w[2] };
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattUpdate_f64(&s, &v));
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattUpdate_f64(&s, &v));
    }
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetCorrection_f64(&s, &cur, &next));
    TEST_ASSERT_EQUAL_INT(CONEATT_CORRECTION_PAPER, cur);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattSetCorrection_f64(&s, CONEATT_CORRECTION_ROBUST));
    {
        ConeattVector3_f64 v = { (1.0 + c.k) * w[0], w[1], w[2] };
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattUpdate_f64(&s, &v));
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattUpdate_f64(&s, &v));
    }
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetRobustEstimate_f64(&s, &e));
    TEST_ASSERT_EQUAL_INT(CONEATT_ROBUST_GATE_WARMUP, e.gate);
    TEST_ASSERT_EQUAL_UINT32(0u, e.blocksCommitted);
}
void test_set_correction_into_robust_at_step_boundary(void)
{
    SwitchIntoRobust(0);
}
void test_set_correction_into_robust_with_prefilter(void)
{
    SwitchIntoRobust(1);
}

/* Before the first sample the switch takes effect at once (fresh estimators from the initial
 * attitude): the same run as one initialised in ROBUST, bit for bit. */
void test_set_correction_into_robust_before_first_sample(void)
{
    Case c = Base();
    ConeattSettings_f32 cfg = coneattSettingsDefault_f32;
    ConeattState_f32 a;
    ConeattState_f32 b;
    static ConeattRobustState_f32 ra;
    static ConeattRobustState_f32 rb;
    ConeattAttitude_f32 attA;
    ConeattAttitude_f32 attB;
    double ang[3];
    double w[3];
    uint32_t i;
    Truth(&c, 0.0, ang, w);
    cfg.sampleRateHz = (float)c.rateHz;
    cfg.initial.nutation = (float)ang[1];
    cfg.referenceNutationRad = (float)ang[1];
    cfg.correction = CONEATT_CORRECTION_ROBUST;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialiseRobust_f32(&a, &ra, &cfg));
    cfg.correction = CONEATT_CORRECTION_PAPER;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialiseRobust_f32(&b, &rb, &cfg));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattSetCorrection_f32(&b, CONEATT_CORRECTION_ROBUST));
    for (i = 0u; i < 6000u; i++) {
        ConeattVector3_f32 v;
        Truth(&c, (double)i / c.rateHz, ang, w);
        v.x = (float)((1.0 + c.k) * w[0]);
        v.y = (float)w[1];
        v.z = (float)w[2];
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattUpdate_f32(&a, &v));
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattUpdate_f32(&b, &v));
    }
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetAttitude_f32(&a, &attA));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetAttitude_f32(&b, &attB));
    TEST_ASSERT_EQUAL_MEMORY(&attA, &attB, sizeof(attA));
    TEST_ASSERT_EQUAL_MEMORY(&ra, &rb, sizeof(ra));
}

void test_non_finite_rate_leaves_state_unchanged(void)
{
    ConeattSettings_f32 cfg = coneattSettingsDefault_f32;
    ConeattState_f32 s;
    ConeattState_f32 before;
    static ConeattRobustState_f32 r;
    static ConeattRobustState_f32 rBefore;
    const ConeattVector3_f32 w = { 10.0f, 0.1f, -0.05f };
    const ConeattVector3_f32 nanRate = { NAN, 0.1f, -0.05f };
    const ConeattVector3_f32 huge = { 1.0e4f, 0.1f, -0.05f };
    uint32_t i;
    uint32_t pre;
    cfg.correction = CONEATT_CORRECTION_ROBUST;
    for (pre = 0u; pre < 2u; pre++) {
        cfg.robust.usePrefilter = pre;
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialiseRobust_f32(&s, &r, &cfg));
        for (i = 0u; i < 7u; i++) { /* every step phase, mid-block */
            memcpy(&before, &s, sizeof(s));
            memcpy(&rBefore, &r, sizeof(r));
            TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NON_FINITE_INPUT, ConeattUpdate_f32(&s, &nanRate));
            TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));
            TEST_ASSERT_EQUAL_MEMORY(&rBefore, &r, sizeof(r));
            TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INPUT_RANGE, ConeattUpdate_f32(&s, &huge));
            TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));
            TEST_ASSERT_EQUAL_MEMORY(&rBefore, &r, sizeof(r));
            TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattUpdate_f32(&s, &w));
        }
    }
}

/* A step that fails after the prefilter ran (the nutation driven below its limit at the sample
 * that completes an RK4 step) leaves the whole state as it was, the prefilter included: the
 * prefilter's state is saved at the step-completing sample and restored. A cone for 1000 samples
 * (the prefilter warmed up), then a radial rate of 300 rad/s that takes the nutation to 0. */
void test_singular_step_with_prefilter_leaves_state_unchanged(void)
{
    ConeattSettings_f32 cfg = coneattSettingsDefault_f32;
    ConeattState_f32 s;
    ConeattState_f32 before;
    static ConeattRobustState_f32 r;
    static ConeattRobustState_f32 rBefore;
    uint32_t i;
    uint32_t failures = 0u;
    cfg.correction = CONEATT_CORRECTION_ROBUST;
    cfg.robust.usePrefilter = 1u;
    cfg.initial.nutation = 0.3f;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialiseRobust_f32(&s, &r, &cfg));
    for (i = 0u; (i < 3000u) && (failures < 3u); i++) {
        ConeattVector3_f32 w = { 20.0f, -300.0f, 0.0f };
        ConeattStatus st;
        if (i < 1000u) {
            w.y = 0.2f * cosf(0.02f * (float)i);
            w.z = 0.2f * sinf(0.02f * (float)i);
        }
        memcpy(&before, &s, sizeof(s));
        memcpy(&rBefore, &r, sizeof(r));
        st = ConeattUpdate_f32(&s, &w);
        if (st != CONEATT_OK) {
            TEST_ASSERT_EQUAL_INT(CONEATT_ERR_SINGULAR_NUTATION, st);
            TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));
            TEST_ASSERT_EQUAL_MEMORY(&rBefore, &r, sizeof(r));
            failures++;
        }
    }
    TEST_ASSERT_EQUAL_UINT32(3u, failures);
}

/* The robust settings' defaults are the ones coneatt_api.inc documents (written here from the
 * header, both twins). */
void test_robust_defaults_as_documented(void)
{
    const ConeattRobustSettings_f32 *a = &coneattSettingsDefault_f32.robust;
    const ConeattRobustSettings_f64 *b = &coneattSettingsDefault_f64.robust;
    TEST_ASSERT_EQUAL_FLOAT(0.05f, a->blockS);
    TEST_ASSERT_EQUAL_FLOAT(5.0f, a->gateSigmas);
    TEST_ASSERT_EQUAL_FLOAT(2.0e-7f, a->gateDriftK);
    TEST_ASSERT_EQUAL_FLOAT(0.1f, a->acceptRelSigma);
    TEST_ASSERT_EQUAL_FLOAT(0.02f, a->maxScaleError);
    TEST_ASSERT_EQUAL_FLOAT(0.25f, a->centreResidRel);
    TEST_ASSERT_EQUAL_FLOAT(0.2f, a->centreAgreeRel);
    TEST_ASSERT_EQUAL_FLOAT(0.01f, a->radialLowPassS);
    TEST_ASSERT_EQUAL_FLOAT(0.25f, a->maxRateShare);
    TEST_ASSERT_EQUAL_FLOAT(3.0f, a->centreSigmas);
    TEST_ASSERT_EQUAL_UINT32(4u, a->centreRevolutions);
    TEST_ASSERT_EQUAL_UINT32(0u, a->usePrefilter);
    TEST_ASSERT_EQUAL_DOUBLE(0.05, b->blockS);
    TEST_ASSERT_EQUAL_DOUBLE(0.02, b->maxScaleError);
    TEST_ASSERT_EQUAL_DOUBLE(0.1, b->acceptRelSigma);
    TEST_ASSERT_EQUAL_DOUBLE(0.25, b->maxRateShare);
    TEST_ASSERT_EQUAL_UINT32(4u, b->centreRevolutions);
}
