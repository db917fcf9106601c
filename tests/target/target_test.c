/*
 * target_test.c — lib/coneatt's float32 API on fixed scenarios, built twice from this one source:
 * for the host (build/host/target/target_test) and for QEMU mps2-an386, Cortex-M4F
 * (build/m4f/target/target_test.elf, output through semihosting). tests/target/compare.py runs both
 * and compares what they print, value by value.
 *
 * Output, one value a line:   <scenario>.<quantity> <int|real> <value>
 * framed by "target_test begin" and "target_test end <number of value lines>". Reals are printed
 * with %.9g (enough digits to round-trip a float32; angles that grow without bound are printed as
 * the double total of their revolutions + angle + compensation, see ConeattAngleToDouble).
 * The exit status is the number of expectations (statuses, unchanged state) that did not hold.
 *
 * Gyro samples come from eq. (2) of the paper for a static cone of half-angle α, precession rate Ω
 * and spin rate ω0, computed in float at t = k / fs:
 *     ωx = Ω (cos α − 1) + ω0,   ωy = −Ω cos((Ω − ω0) t) sin α,   ωz = −Ω sin((Ω − ω0) t) sin α.
 */
#include "coneatt.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#define DEG_TO_RAD 0.0174532925199432957692f

static unsigned valueLines;
static unsigned failedExpectations;

static void PrintInt(const char *scenario, const char *quantity, long value)
{
    printf("%s.%s int %ld\n", scenario, quantity, value);
    ++valueLines;
}

static void PrintReal(const char *scenario, const char *quantity, double value)
{
    printf("%s.%s real %.9g\n", scenario, quantity, value);
    ++valueLines;
}

static void Expect(const char *scenario, const char *what, int holds)
{
    if (!holds) {
        /* Not a value line: compare.py reports it; the exit status counts it. */
        printf("# %s: expectation failed: %s\n", scenario, what);
        ++failedExpectations;
    }
}

typedef struct {
    const char *name;
    float coneHalfAngleDeg;  /* α */
    float precessionRateDps; /* Ω */
    float spinRateDps;       /* ω0 */
    float sampleRateHz;      /* fs */
    uint32_t sampleCount;
    ConeattCorrection correction;
    float scaleX; /* longitudinal gyro scale error k: ωx measured (1 + k)·ωx */
} ConingScenario;

static ConeattVector3_f32 ConingRates(const ConingScenario *sc, uint32_t k)
{
    const float alpha = sc->coneHalfAngleDeg * DEG_TO_RAD;
    const float omega = sc->precessionRateDps * DEG_TO_RAD;
    const float spin = sc->spinRateDps * DEG_TO_RAD;
    const float t = (float)k / sc->sampleRateHz;
    const float phase = (omega - spin) * t;
    ConeattVector3_f32 w;
    w.x = (omega * (cosf(alpha) - 1.0f) + spin) * (1.0f + sc->scaleX);
    w.y = -omega * cosf(phase) * sinf(alpha);
    w.z = -omega * sinf(phase) * sinf(alpha);
    return w;
}

static void PrintAttitude(const char *scenario, const ConeattState_f32 *state)
{
    ConeattAttitude_f32 att;
    memset(&att, 0, sizeof att);
    Expect(scenario, "ConeattGetAttitude_f32 == CONEATT_OK",
           ConeattGetAttitude_f32(state, &att) == CONEATT_OK);
    PrintInt(scenario, "sample_index", (long)att.sampleIndex);
    PrintReal(scenario, "precession", ConeattAngleToDouble_f32(&att.precession));
    PrintReal(scenario, "nutation", (double)att.nutation);
    PrintReal(scenario, "spin", ConeattAngleToDouble_f32(&att.spin));
    PrintInt(scenario, "spin_revolutions", (long)att.spin.revolutions);

    ConeattAngle_f32 correction;
    uint32_t skipped = 0;
    memset(&correction, 0, sizeof correction);
    Expect(scenario, "ConeattGetRollCorrection_f32 == CONEATT_OK",
           ConeattGetRollCorrection_f32(state, &correction, &skipped) == CONEATT_OK);
    PrintReal(scenario, "roll_correction", ConeattAngleToDouble_f32(&correction));
    PrintInt(scenario, "correction_skips", (long)skipped);
}

/* The robust estimator's read-out: the same decisions (gate, source, counts) and estimates. */
static void PrintRobust(const char *scenario, const ConeattState_f32 *state)
{
    ConeattRobustEstimate_f32 e;
    memset(&e, 0, sizeof e);
    Expect(scenario, "ConeattGetRobustEstimate_f32 == CONEATT_OK",
           ConeattGetRobustEstimate_f32(state, &e) == CONEATT_OK);
    PrintInt(scenario, "robust_gate", (long)e.gate);
    PrintInt(scenario, "robust_source", (long)e.source);
    PrintInt(scenario, "robust_blocks", (long)e.blocksCommitted);
    PrintInt(scenario, "robust_centres", (long)e.centreEstimates);
    PrintReal(scenario, "robust_k_applied", (double)e.kApplied);
    PrintReal(scenario, "robust_k_static", (double)e.kStatic);
    PrintReal(scenario, "robust_k_centre", (double)e.kCentre);
}

static void RunConing(const ConingScenario *sc)
{
    ConeattSettings_f32 cfg = coneattSettingsDefault_f32;
    cfg.sampleRateHz = sc->sampleRateHz;
    cfg.initial.precession = 0.0f;
    cfg.initial.nutation = sc->coneHalfAngleDeg * DEG_TO_RAD;
    cfg.initial.spin = 0.0f;
    cfg.referenceNutationRad = sc->coneHalfAngleDeg * DEG_TO_RAD;
    cfg.correction = sc->correction;

    ConeattState_f32 state;
    static ConeattRobustState_f32 robust; /* attached in robust mode only */
    memset(&state, 0, sizeof state);
    const ConeattStatus init = (sc->correction == CONEATT_CORRECTION_ROBUST)
                                   ? ConeattInitialiseRobust_f32(&state, &robust, &cfg)
                                   : ConeattInitialise_f32(&state, &cfg);
    PrintInt(sc->name, "init_status", (long)init);
    Expect(sc->name, "ConeattInitialise(Robust)_f32 == CONEATT_OK", init == CONEATT_OK);

    long notOk = 0;
    for (uint32_t k = 0; k < sc->sampleCount; ++k) {
        const ConeattVector3_f32 w = ConingRates(sc, k);
        if (ConeattUpdate_f32(&state, &w) != CONEATT_OK) {
            ++notOk;
        }
    }
    PrintInt(sc->name, "updates_not_ok", notOk);
    Expect(sc->name, "every ConeattUpdate_f32 == CONEATT_OK", notOk == 0);
    PrintAttitude(sc->name, &state);
    if (sc->correction == CONEATT_CORRECTION_ROBUST) {
        PrintRobust(sc->name, &state);
    }
}

/* Bad inputs: each must be refused with its status and leave the state exactly as it was. */
static void RunBadInput(void)
{
    static const char name[] = "bad_input";
    const ConingScenario sc = { name, 5.0f, 180.0f, 1440.0f, 1000.0f, 0u, CONEATT_CORRECTION_PAPER,
                                0.0f };
    ConeattSettings_f32 cfg = coneattSettingsDefault_f32;
    ConeattState_f32 state;
    memset(&state, 0, sizeof state);

    /* Settings out of range: the state is not touched. */
    ConeattSettings_f32 bad = cfg;
    bad.sampleRateHz = 0.0f;
    ConeattStatus st = ConeattInitialise_f32(&state, &bad);
    PrintInt(name, "zero_rate_status", (long)st);
    Expect(name, "fs = 0 -> CONEATT_ERR_INVALID_SETTINGS", st == CONEATT_ERR_INVALID_SETTINGS);
    bad = cfg;
    bad.sampleRateHz = NAN;
    st = ConeattInitialise_f32(&state, &bad);
    PrintInt(name, "nan_rate_status", (long)st);
    Expect(name, "fs = NaN -> CONEATT_ERR_INVALID_SETTINGS", st == CONEATT_ERR_INVALID_SETTINGS);

    /* Update before any successful Initialise. */
    const ConeattVector3_f32 good = ConingRates(&sc, 0u);
    st = ConeattUpdate_f32(&state, &good);
    PrintInt(name, "uninitialised_status", (long)st);
    Expect(name, "update before init -> CONEATT_ERR_NOT_INITIALISED",
           st == CONEATT_ERR_NOT_INITIALISED);

    st = ConeattInitialise_f32(&state, &cfg);
    Expect(name, "ConeattInitialise_f32 == CONEATT_OK", st == CONEATT_OK);
    for (uint32_t k = 0; k < 101u; ++k) {
        const ConeattVector3_f32 w = ConingRates(&sc, k);
        Expect(name, "good sample accepted", ConeattUpdate_f32(&state, &w) == CONEATT_OK);
    }

    ConeattState_f32 before;
    memcpy(&before, &state, sizeof before);

    ConeattVector3_f32 w = ConingRates(&sc, 101u);
    w.y = NAN;
    st = ConeattUpdate_f32(&state, &w);
    PrintInt(name, "nan_sample_status", (long)st);
    Expect(name, "NaN rate -> CONEATT_ERR_NON_FINITE_INPUT", st == CONEATT_ERR_NON_FINITE_INPUT);

    w = ConingRates(&sc, 101u);
    w.z = -INFINITY;
    st = ConeattUpdate_f32(&state, &w);
    PrintInt(name, "inf_sample_status", (long)st);
    Expect(name, "-Inf rate -> CONEATT_ERR_NON_FINITE_INPUT", st == CONEATT_ERR_NON_FINITE_INPUT);

    w = ConingRates(&sc, 101u);
    w.x = 2.0f * cfg.maxRateRadps;
    st = ConeattUpdate_f32(&state, &w);
    PrintInt(name, "over_range_status", (long)st);
    Expect(name, "|rate| > max -> CONEATT_ERR_INPUT_RANGE", st == CONEATT_ERR_INPUT_RANGE);

    st = ConeattUpdate_f32(&state, NULL);
    PrintInt(name, "null_rates_status", (long)st);
    Expect(name, "NULL rates -> CONEATT_ERR_NULL_POINTER", st == CONEATT_ERR_NULL_POINTER);

    const int unchanged = memcmp(&before, &state, sizeof before) == 0;
    PrintInt(name, "state_unchanged", (long)unchanged);
    Expect(name, "refused samples leave the state unchanged", unchanged);

    /* The same sample, now valid, is accepted and the run goes on. */
    w = ConingRates(&sc, 101u);
    st = ConeattUpdate_f32(&state, &w);
    PrintInt(name, "recovery_status", (long)st);
    Expect(name, "valid sample after refusals -> CONEATT_OK", st == CONEATT_OK);
    PrintAttitude(name, &state);
}

/* A state corrupted after Initialise: NaN or +Inf in any one of its reals, at either phase of a
 * step, is refused by the next update (CONEATT_ERR_NOT_INITIALISED) and left as it is. On the
 * Cortex-M4F the library checks the reals with vldmia runs (coneatt_impl.inc, StateRealsFinite):
 * this is where that code is tested field by field. */
static void RunCorruptedState(void)
{
    static const char name[] = "corrupted_state";
    const ConingScenario sc = { name, 5.0f, 180.0f, 1440.0f, 1000.0f, 0u, CONEATT_CORRECTION_PAPER,
                                0.0f };
    const float bad[2] = { NAN, INFINITY };
    long refused = 0;
    long cases = 0;
    for (uint32_t phase = 0u; phase < 2u; ++phase) {
        ConeattState_f32 good;
        ConeattSettings_f32 cfg = coneattSettingsDefault_f32;
        Expect(name, "ConeattInitialise_f32 == CONEATT_OK",
               ConeattInitialise_f32(&good, &cfg) == CONEATT_OK);
        for (uint32_t k = 0; k < 40u + phase; ++k) {
            const ConeattVector3_f32 w = ConingRates(&sc, k);
            Expect(name, "good sample accepted", ConeattUpdate_f32(&good, &w) == CONEATT_OK);
        }
        for (uint32_t b = 0u; b < 2u; ++b) {
            ConeattState_f32 s;
            ConeattState_f32 before;
            float *fields[24];
            uint32_t n = 0u;
            memcpy(&s, &good, sizeof s);
            fields[n++] = &s.stepSixthHi;
            fields[n++] = &s.stepSixthLo;
            fields[n++] = &s.sampleIntervalS;
            fields[n++] = &s.cotReferenceNutation;
            fields[n++] = &s.sinNutationLimit;
            fields[n++] = &s.minRadialRateSq;
            fields[n++] = &s.maxRateRadps;
            fields[n++] = &s.precession.angle;
            fields[n++] = &s.precession.angleLow;
            fields[n++] = &s.nutation;
            fields[n++] = &s.spin.angle;
            fields[n++] = &s.spin.angleLow;
            fields[n++] = &s.rollCorrection.angle;
            fields[n++] = &s.rollCorrection.angleLow;
            fields[n++] = &s.sampleK.x;
            fields[n++] = &s.sampleK.y;
            fields[n++] = &s.sampleK.z;
            fields[n++] = &s.sampleMid.x;
            fields[n++] = &s.sampleMid.y;
            fields[n++] = &s.sampleMid.z;
            fields[n++] = &s.radialPhaseK;
            for (uint32_t f = 0u; f < n; ++f) {
                const float keep = *fields[f];
                const ConeattVector3_f32 w = ConingRates(&sc, 40u + phase);
                *fields[f] = bad[b];
                memcpy(&before, &s, sizeof before);
                ++cases;
                if (ConeattUpdate_f32(&s, &w) == CONEATT_ERR_NOT_INITIALISED &&
                    memcmp(&before, &s, sizeof s) == 0) {
                    ++refused;
                }
                *fields[f] = keep;
            }
        }
    }
    PrintInt(name, "cases", cases);
    PrintInt(name, "refused_unchanged", refused);
    Expect(name, "every corrupted real refused, state unchanged", refused == cases);
}

int main(void)
{
    /* α, Ω, ω0 and fs of the brief: static coning, 2 s at 1 kHz, without and with correction;
     * then a fast spinner (100 rev/s) at 10 kHz for 1 s; the robust mode on both cones with a
     * longitudinal scale error (6 s and 2 s). */
    static const ConingScenario coning[] = {
        { "coning_none", 5.0f, 180.0f, 1440.0f, 1000.0f, 2000u, CONEATT_CORRECTION_NONE, 0.0f },
        { "coning_paper", 5.0f, 180.0f, 1440.0f, 1000.0f, 2000u, CONEATT_CORRECTION_PAPER, 0.0f },
        { "fast_spin_paper", 2.0f, 360.0f, 36000.0f, 10000.0f, 10000u, CONEATT_CORRECTION_PAPER,
          0.0f },
        /* the robust mode (issue 17) with a scale error to estimate: 3 precession turns */
        { "coning_robust", 5.0f, 180.0f, 1440.0f, 1000.0f, 6000u, CONEATT_CORRECTION_ROBUST,
          1e-3f },
        { "fast_spin_robust", 2.0f, 360.0f, 36000.0f, 10000.0f, 20000u, CONEATT_CORRECTION_ROBUST,
          1e-4f },
    };

    printf("target_test begin\n");
    for (size_t i = 0; i < sizeof coning / sizeof coning[0]; ++i) {
        RunConing(&coning[i]);
    }
    RunBadInput();
    RunCorruptedState();
    printf("target_test end %u\n", valueLines);
    fflush(stdout);
    return failedExpectations > 100u ? 100 : (int)failedExpectations;
}
