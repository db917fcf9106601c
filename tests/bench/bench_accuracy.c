/*
 * bench_accuracy.c — accuracy figures of `make bench`, on the host:
 *
 *   --scenarios   the paper's scenarios S1..S20. Every scenario's gyro stream is produced once (with
 *                 host_sim: SimStream, the very samples coneatt-sim uses; without it: eq. (2) with
 *                 the preset's spin and scale error, no noise) and fed, sample by sample, to
 *                   f32   ConeattUpdate_f32 on the float32 samples          (the flight code)
 *                   f64   ConeattUpdate_f64 on the double samples           (coneatt-sim --precision f64)
 *                   f64r  ConeattUpdate_f64 on the float32 samples widened  (isolates the library's
 *                                                                            own float32 round-off)
 *                 with the preset's correction, and on S1..S12 (the uncorrected presets) also to
 *                 coneatt f32 with the paper's correction and to the quaternion baseline
 *                 (baseline_quat.h; S1..S4, noise only, check that the baseline is sound). At every attitude
 *                 update: |f32 − f64| per angle (δ1 and δ3 as totals, revolutions included) and the
 *                 errors against the truth.
 *   --fast        300 rev/s spin (108,000 °/s), Ω = 180 °/s, α = 5°, 20 kHz, 120 s, exact eq. (2)
 *                 rates (no gyro error: pure arithmetic), both corrections.
 *
 * Baseline roll: the quaternion q (body -> cone frame) is decomposed as
 *     q = qx(δ1) ⊗ qz(δ2) ⊗ qx(δ3 − δ1)
 * — the rotation sequence whose body rates are the paper's eq. (3) (checked: ωx = δ1'(cos δ2 − 1)
 * + δ3', the δ2' terms rotate with φ = δ1 − δ3) — and δ3 is tracked unwrapped by adding, at every
 * update, the change of the extracted δ3 wrapped to (−π, π] (|Δδ3| per update is 11° at most
 * here). Its error against the truth δ3 is what is compared with coneatt's δ3 (total roll).
 *
 * Output lines: "BENCH <key> <value>".
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "baseline_quat.h"
#include "bench_input.h"
#include "coneatt.h"

#if defined(BENCH_HAVE_HOSTSIM)
#include "scenario.h"
#endif

#define PI      3.14159265358979323846
#define TWO_PI  (2.0 * PI)
#define RAD2DEG (180.0 / PI)

/* ---- one sample of a stream ----------------------------------------------------------------- */
typedef struct {
    uint64_t index;
    double truth[3];        /* δ1, δ2, δ3 (rad), totals */
    ConeattVector3_f64 w64; /* measured, double */
    ConeattVector3_f32 w32; /* measured, float */
} Sample;

typedef struct {
    int useSim;
#if defined(BENCH_HAVE_HOSTSIM)
    SimStream sim;
#endif
    BenchMotion motion;
    uint64_t next;
    uint64_t count;
} Stream;

static int StreamNext(Stream *s, Sample *out)
{
    if (s->next >= s->count) {
        return 0;
    }
#if defined(BENCH_HAVE_HOSTSIM)
    if (s->useSim) {
        TruthState t;
        GyroSample g;
        if (SimStreamNext(&s->sim, &out->index, &t, &g) != SIM_OK) {
            return 0;
        }
        out->truth[0] = SimTurnsToRad(&t.precession);
        out->truth[1] = t.nutationRad;
        out->truth[2] = SimTurnsToRad(&t.spin);
        out->w64 = g.rates64;
        out->w32 = g.rates32;
        s->next++;
        return 1;
    }
#endif
    {
        double w[3];
        out->index = s->next;
        BenchRatesAt(&s->motion, s->next, w);
        BenchTruthAt(&s->motion, s->next, out->truth);
        out->w64.x = w[0];
        out->w64.y = w[1];
        out->w64.z = w[2];
        out->w32.x = (float)w[0];
        out->w32.y = (float)w[1];
        out->w32.z = (float)w[2];
    }
    s->next++;
    return 1;
}

/* ---- the filters under comparison -------------------------------------------------------------- */
typedef enum { F_F32 = 0, F_F64 = 1, F_F64R = 2, F_F32_OTHER = 3, F_QUAT = 4, F_COUNT = 5 } Filter;

typedef struct {
    double value[3]; /* δ1, δ2, δ3 (rad), totals */
} Cone;

typedef struct {
    ConeattState_f32 s32[2]; /* [0] preset correction, [1] the other one */
    ConeattState_f64 s64;
    ConeattState_f64 s64r;
    BaselineQuatState quat;
    double quatSpinTotal; /* unwrapped δ3 of the baseline */
    double quatSpinPrev;  /* last extracted (wrapped) δ3 */
    int withExtras;       /* run F_F32_OTHER and F_QUAT */
    /* results */
    double maxDiff[2][3]; /* [f64, f64r] max |f32 − f64x| per angle (rad) */
    double finalDiff[2][3];
    double maxErr[F_COUNT][3]; /* max |est − truth| (rad) */
    double finalErr[F_COUNT][3];
    uint64_t updates;
    uint64_t bad;
} Compare;

static double Wrap(double a)
{
    return a - TWO_PI * floor((a + PI) / TWO_PI);
}

static void ConeFromQuat(const float qf[4], double cone[3])
{
    const double w = (double)qf[0];
    const double x = (double)qf[1];
    const double y = (double)qf[2];
    const double z = (double)qf[3];
    const double c11 = 1.0 - 2.0 * (y * y + z * z);
    const double c21 = 2.0 * (x * y + w * z);
    const double c31 = 2.0 * (x * z - w * y);
    const double c12 = 2.0 * (x * y - w * z);
    const double c13 = 2.0 * (x * z + w * y);
    const double precession = atan2(c31, c21);
    const double psi = atan2(c13, -c12); /* δ3 − δ1 */
    cone[0] = precession;
    cone[1] = atan2(sqrt(c21 * c21 + c31 * c31), c11);
    cone[2] = Wrap(psi + precession);
}

/* q = qx(δ1) ⊗ qz(δ2) ⊗ qx(δ3 − δ1) */
static void QuatFromCone(const double cone[3], float q[4])
{
    const double a = 0.5 * cone[0];
    const double b = 0.5 * cone[1];
    const double c = 0.5 * (cone[2] - cone[0]);
    /* qx(a) ⊗ qz(b) = (ca cb, sa cb, −sa sb, ca sb) */
    const double p0 = cos(a) * cos(b);
    const double p1 = sin(a) * cos(b);
    const double p2 = -sin(a) * sin(b);
    const double p3 = cos(a) * sin(b);
    /* ⊗ qx(c) = (cc, sc, 0, 0) */
    const double cc = cos(c);
    const double sc = sin(c);
    q[0] = (float)(p0 * cc - p1 * sc);
    q[1] = (float)(p0 * sc + p1 * cc);
    q[2] = (float)(p2 * cc + p3 * sc);
    q[3] = (float)(p3 * cc - p2 * sc);
}

static ConeattCorrection Other(ConeattCorrection c)
{
    return c == CONEATT_CORRECTION_NONE ? CONEATT_CORRECTION_PAPER : CONEATT_CORRECTION_NONE;
}

static int CompareInitialise(Compare *cmp, double rateHz, const double truth0[3],
                             ConeattCorrection corr, int withExtras)
{
    ConeattSettings_f32 c32 = coneattSettingsDefault_f32;
    ConeattSettings_f64 c64 = coneattSettingsDefault_f64;
    float q0[4];
    double cone0[3];
    memset(cmp, 0, sizeof *cmp);
    cmp->withExtras = withExtras;
    c64.sampleRateHz = rateHz;
    c64.initial.precession = truth0[0];
    c64.initial.nutation = truth0[1];
    c64.initial.spin = truth0[2];
    c64.referenceNutationRad = truth0[1];
    c64.correction = corr;
    c32.sampleRateHz = (float)rateHz;
    c32.initial.precession = (float)truth0[0];
    c32.initial.nutation = (float)truth0[1];
    c32.initial.spin = (float)truth0[2];
    c32.referenceNutationRad = (float)truth0[1];
    c32.correction = corr;
    if (ConeattInitialise_f32(&cmp->s32[0], &c32) != CONEATT_OK ||
        ConeattInitialise_f64(&cmp->s64, &c64) != CONEATT_OK ||
        ConeattInitialise_f64(&cmp->s64r, &c64) != CONEATT_OK) {
        return -1;
    }
    c32.correction = Other(corr);
    if (ConeattInitialise_f32(&cmp->s32[1], &c32) != CONEATT_OK) {
        return -1;
    }
    QuatFromCone(truth0, q0);
    BaselineQuatInitialise(&cmp->quat, (float)rateHz, q0);
    ConeFromQuat(cmp->quat.q, cone0);
    cmp->quatSpinPrev = cone0[2];
    cmp->quatSpinTotal = truth0[2] + Wrap(cone0[2] - truth0[2]);
    return 0;
}

static void Att32(const ConeattState_f32 *s, Cone *c, uint32_t *idx)
{
    ConeattAttitude_f32 a;
    (void)ConeattGetAttitude_f32(s, &a);
    c->value[0] = ConeattAngleToDouble_f32(&a.precession);
    c->value[1] = (double)a.nutation;
    c->value[2] = ConeattAngleToDouble_f32(&a.spin);
    *idx = a.sampleIndex;
}

static void Att64(const ConeattState_f64 *s, Cone *c, uint32_t *idx)
{
    ConeattAttitude_f64 a;
    (void)ConeattGetAttitude_f64(s, &a);
    c->value[0] = ConeattAngleToDouble_f64(&a.precession);
    c->value[1] = a.nutation;
    c->value[2] = ConeattAngleToDouble_f64(&a.spin);
    *idx = a.sampleIndex;
}

/* Total-angle difference of two revolutions+angle values through double: both are < 2^31 turns
 * and double keeps 1e-16 of them, far below the float32 differences measured here. */
static void Track(double maxv[3], double finalv[3], const Cone *a, const double b[3], int angles)
{
    int i;
    for (i = 0; i < angles; i++) {
        const double d = a->value[i] - b[i];
        if (fabs(d) > maxv[i]) {
            maxv[i] = fabs(d);
        }
        finalv[i] = d;
    }
}

static void CompareFeed(Compare *cmp, const Sample *smp)
{
    const ConeattVector3_f64 w64r = { (double)smp->w32.x, (double)smp->w32.y, (double)smp->w32.z };
    Cone c32;
    Cone c64;
    Cone c64r;
    uint32_t i32;
    uint32_t i64;
    uint32_t i64r;
    cmp->bad += ConeattUpdate_f32(&cmp->s32[0], &smp->w32) != CONEATT_OK;
    cmp->bad += ConeattUpdate_f64(&cmp->s64, &smp->w64) != CONEATT_OK;
    cmp->bad += ConeattUpdate_f64(&cmp->s64r, &w64r) != CONEATT_OK;
    if (cmp->withExtras) {
        cmp->bad += ConeattUpdate_f32(&cmp->s32[1], &smp->w32) != CONEATT_OK;
        (void)BaselineQuatUpdate(&cmp->quat, &smp->w32);
    }
    Att32(&cmp->s32[0], &c32, &i32);
    if ((uint64_t)i32 != smp->index || smp->index == 0u) {
        return; /* no attitude update at this sample */
    }
    Att64(&cmp->s64, &c64, &i64);
    Att64(&cmp->s64r, &c64r, &i64r);
    if (i64 != i32 || i64r != i32) {
        cmp->bad++;
        return;
    }
    cmp->updates++;
    Track(cmp->maxDiff[0], cmp->finalDiff[0], &c32, c64.value, 3);
    Track(cmp->maxDiff[1], cmp->finalDiff[1], &c32, c64r.value, 3);
    Track(cmp->maxErr[F_F32], cmp->finalErr[F_F32], &c32, smp->truth, 3);
    Track(cmp->maxErr[F_F64], cmp->finalErr[F_F64], &c64, smp->truth, 3);
    Track(cmp->maxErr[F_F64R], cmp->finalErr[F_F64R], &c64r, smp->truth, 3);
    if (cmp->withExtras) {
        Cone other;
        Cone quat;
        double cone[3];
        uint32_t io;
        Att32(&cmp->s32[1], &other, &io);
        Track(cmp->maxErr[F_F32_OTHER], cmp->finalErr[F_F32_OTHER], &other, smp->truth, 3);
        ConeFromQuat(cmp->quat.q, cone);
        cmp->quatSpinTotal += Wrap(cone[2] - cmp->quatSpinPrev);
        cmp->quatSpinPrev = cone[2];
        quat.value[0] = smp->truth[0] + Wrap(cone[0] - smp->truth[0]); /* δ1: wrapped error */
        quat.value[1] = cone[1];
        quat.value[2] = cmp->quatSpinTotal;
        if (cmp->quat.sampleIndex != i32) {
            cmp->bad++;
        }
        Track(cmp->maxErr[F_QUAT], cmp->finalErr[F_QUAT], &quat, smp->truth, 3);
    }
}

static const char *const angleNames[3] = { "precession", "nutation", "spin" };

static void PrintTriple(const char *prefix, const char *field, const double v[3])
{
    int i;
    for (i = 0; i < 3; i++) {
        (void)printf("BENCH %s.%s_deg.%s %.6e\n", prefix, field, angleNames[i], v[i] * RAD2DEG);
    }
}

static void PrintCompare(const char *prefix, const Compare *cmp, const char *corrName)
{
    (void)printf("BENCH %s.correction %s\n", prefix, corrName);
    (void)printf("BENCH %s.updates %llu\n", prefix, (unsigned long long)cmp->updates);
    (void)printf("BENCH %s.non_ok %llu\n", prefix, (unsigned long long)cmp->bad);
    PrintTriple(prefix, "max_abs_f32_minus_f64", cmp->maxDiff[0]);
    PrintTriple(prefix, "final_f32_minus_f64", cmp->finalDiff[0]);
    PrintTriple(prefix, "max_abs_f32_minus_f64r", cmp->maxDiff[1]);
    PrintTriple(prefix, "max_abs_err_f32", cmp->maxErr[F_F32]);
    PrintTriple(prefix, "final_err_f32", cmp->finalErr[F_F32]);
    PrintTriple(prefix, "max_abs_err_f64", cmp->maxErr[F_F64]);
    if (cmp->withExtras) {
        PrintTriple(prefix, "max_abs_err_f32_other_correction", cmp->maxErr[F_F32_OTHER]);
        PrintTriple(prefix, "final_err_f32_other_correction", cmp->finalErr[F_F32_OTHER]);
        PrintTriple(prefix, "max_abs_err_baseline", cmp->maxErr[F_QUAT]);
        PrintTriple(prefix, "final_err_baseline", cmp->finalErr[F_QUAT]);
    }
}

static const char *CorrName(ConeattCorrection c)
{
    return c == CONEATT_CORRECTION_PAPER ? "paper" : "none";
}

static int RunStream(const char *prefix, Stream *st, double rateHz, ConeattCorrection corr,
                     int withExtras)
{
    static Compare cmp;
    Sample smp;
    if (!StreamNext(st, &smp)) {
        return -1;
    }
    if (CompareInitialise(&cmp, rateHz, smp.truth, corr, withExtras) != 0) {
        return -1;
    }
    do {
        CompareFeed(&cmp, &smp);
    } while (StreamNext(st, &smp));
    PrintCompare(prefix, &cmp, CorrName(corr));
    return cmp.bad == 0u ? 0 : -1;
}

/* ---- the paper's scenarios ------------------------------------------------------------------- */
#if !defined(BENCH_HAVE_HOSTSIM)
/* Without host_sim: eq. (2) with the preset's spin and scale error (k = the stated number), no
 * noise, α = 5°, Ω = 180 °/s, 1 kHz, 60 s. S1..S4 (noise only) then have no gyro error at all. */
typedef struct {
    const char *name;
    double spinDps;
    double scale;
    ConeattCorrection corr;
} Preset;
static const Preset presets[] = { { "S1", 360.0, 0.0, CONEATT_CORRECTION_NONE },
                                  { "S2", 720.0, 0.0, CONEATT_CORRECTION_NONE },
                                  { "S3", 1440.0, 0.0, CONEATT_CORRECTION_NONE },
                                  { "S4", 2880.0, 0.0, CONEATT_CORRECTION_NONE },
                                  { "S5", 360.0, 0.001, CONEATT_CORRECTION_NONE },
                                  { "S6", 720.0, 0.001, CONEATT_CORRECTION_NONE },
                                  { "S7", 1440.0, 0.001, CONEATT_CORRECTION_NONE },
                                  { "S8", 2880.0, 0.001, CONEATT_CORRECTION_NONE },
                                  { "S9", 1440.0, 0.001, CONEATT_CORRECTION_NONE },
                                  { "S10", 1440.0, 0.002, CONEATT_CORRECTION_NONE },
                                  { "S11", 1440.0, 0.005, CONEATT_CORRECTION_NONE },
                                  { "S12", 1440.0, 0.01, CONEATT_CORRECTION_NONE },
                                  { "S13", 360.0, 0.001, CONEATT_CORRECTION_PAPER },
                                  { "S14", 720.0, 0.001, CONEATT_CORRECTION_PAPER },
                                  { "S15", 1440.0, 0.001, CONEATT_CORRECTION_PAPER },
                                  { "S16", 2880.0, 0.001, CONEATT_CORRECTION_PAPER },
                                  { "S17", 1440.0, 0.001, CONEATT_CORRECTION_PAPER },
                                  { "S18", 1440.0, 0.002, CONEATT_CORRECTION_PAPER },
                                  { "S19", 1440.0, 0.005, CONEATT_CORRECTION_PAPER },
                                  { "S20", 1440.0, 0.01, CONEATT_CORRECTION_PAPER } };
#endif

static int RunScenarios(void)
{
    int failures = 0;
    uint32_t i;
    char prefix[48];
#if defined(BENCH_HAVE_HOSTSIM)
    (void)printf("BENCH acc.stream host_sim\n");
    for (i = 1u; i <= 20u; i++) {
        static Stream st;
        SimConfig cfg;
        char name[8];
        char err[200];
        (void)snprintf(name, sizeof name, "S%u", (unsigned)i);
        SimConfigDefault(&cfg);
        if (SimScenarioApply(name, &cfg) != 0 || SimConfigCheck(&cfg, err, sizeof err) != 0) {
            (void)printf("BENCH acc.%s.error setup\n", name);
            failures++;
            continue;
        }
        memset(&st, 0, sizeof st);
        st.useSim = 1;
        if (SimStreamInitialise(&st.sim, &cfg) != SIM_OK) {
            (void)printf("BENCH acc.%s.error stream\n", name);
            failures++;
            continue;
        }
        st.count = SimSampleCount(&cfg);
        (void)snprintf(prefix, sizeof prefix, "acc.%s", name);
        if (RunStream(prefix, &st, cfg.rateHz, cfg.correction, i <= 12u) != 0) {
            failures++;
        }
    }
#else
    (void)printf("BENCH acc.stream own_eq2_no_noise\n");
    for (i = 0u; i < sizeof presets / sizeof presets[0]; i++) {
        static Stream st;
        memset(&st, 0, sizeof st);
        st.useSim = 0;
        st.motion.spinDps = presets[i].spinDps;
        st.motion.coningDps = 180.0;
        st.motion.alphaDeg = 5.0;
        st.motion.rateHz = 1000.0;
        st.motion.scale = presets[i].scale;
        st.count = 60001u;
        (void)snprintf(prefix, sizeof prefix, "acc.%s", presets[i].name);
        if (RunStream(prefix, &st, 1000.0, presets[i].corr, i <= 11u) != 0) {
            failures++;
        }
    }
#endif
    return failures == 0 ? 0 : 1;
}

/* ---- 300 rev/s, 20 kHz, 120 s -------------------------------------------------------------- */
static int RunFast(double durationS)
{
    static Stream st;
    int failures = 0;
    int c;
    for (c = 0; c < 2; c++) {
        const ConeattCorrection corr = c == 0 ? CONEATT_CORRECTION_NONE : CONEATT_CORRECTION_PAPER;
        char prefix[48];
        memset(&st, 0, sizeof st);
        st.useSim = 0;
        st.motion.spinDps = 300.0 * 360.0;
        st.motion.coningDps = 180.0;
        st.motion.alphaDeg = 5.0;
        st.motion.rateHz = 20000.0;
        st.motion.scale = 0.0;
        st.count = (uint64_t)(durationS * st.motion.rateHz + 0.5) + 1u;
        (void)snprintf(prefix, sizeof prefix, "fast.%s", CorrName(corr));
        if (RunStream(prefix, &st, st.motion.rateHz, corr, 0) != 0) {
            failures++;
        }
    }
    (void)printf("BENCH fast.duration_s %.0f\n", durationS);
    return failures == 0 ? 0 : 1;
}

int main(int argc, char **argv)
{
    if (argc == 2 && strcmp(argv[1], "--scenarios") == 0) {
        return RunScenarios();
    }
    if ((argc == 2 || argc == 3) && strcmp(argv[1], "--fast") == 0) {
        double duration = 120.0;
        if (argc == 3 && sscanf(argv[2], "%lf", &duration) != 1) {
            return 2;
        }
        return RunFast(duration);
    }
    (void)fprintf(stderr, "usage: coneatt-bench-accuracy --scenarios | --fast [DURATION_S]\n");
    return 2;
}
