/*
 * bench_host.c — host benchmark of lib/coneatt (and of the quaternion baseline, baseline_quat.h).
 *
 *   coneatt-bench-host --time [--runs R] [--n N]   wall clock: R timed runs of N samples per variant
 *   coneatt-bench-host --ir VARIANT [--n N]        one loop of N samples, to be run under
 *                                                  valgrind --tool=callgrind (instruction counts)
 *   coneatt-bench-host --sizeof                    sizes of the state structs on this host
 *
 * Variants: f32-none f32-paper f64-none f64-paper quat, the empty stand-ins null-f32 null-f64
 * null-quat, and init-update / init-null (n × {Initialise; first-sample Update or stand-in}).
 * The stream is bench_input.h's eq. (2) workload (1440 °/s spin, 180 °/s coning, α = 5°, 1 kHz,
 * k = 1e-3), computed once before any timing. Output lines: "BENCH <key> <value>".
 */
#define _POSIX_C_SOURCE 199309L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "baseline_quat.h"
#include "bench_input.h"
#include "bench_loops.h"
#include "coneatt.h"

#include <math.h>

#define BENCH_DEFAULT_TIME_N 200000u
#define BENCH_DEFAULT_IR_N   20000u
#define BENCH_DEFAULT_RUNS   15u

static BenchUpdateFn_f32 volatile benchUpdate32 = ConeattUpdate_f32;
static BenchUpdateFn_f32 volatile benchNull32 = BenchNullUpdate_f32;
static BenchUpdateFn_f64 volatile benchUpdate64 = ConeattUpdate_f64;
static BenchUpdateFn_f64 volatile benchNull64 = BenchNullUpdate_f64;
static BenchUpdateFnQuat volatile benchQuatUpdate = BaselineQuatUpdate;
static BenchUpdateFnQuat volatile benchQuatNull = BenchNullUpdateQuat;

typedef struct {
    BenchMotion motion;
    uint32_t n;
    ConeattVector3_f32 *w32;
    ConeattVector3_f64 *w64;
    ConeattSettings_f32 cfg32[2]; /* [correction] */
    ConeattSettings_f64 cfg64[2];
    ConeattState_f32 s32;
    ConeattState_f64 s64;
    BaselineQuatState quat;
} Bench;

static int BenchSetup(Bench *b, uint32_t n)
{
    const double alpha = b->motion.alphaDeg * 0.017453292519943295;
    int c;
    b->n = n;
    b->w32 = (ConeattVector3_f32 *)malloc(sizeof(ConeattVector3_f32) * n);
    b->w64 = (ConeattVector3_f64 *)malloc(sizeof(ConeattVector3_f64) * n);
    if (b->w32 == NULL || b->w64 == NULL) {
        return -1;
    }
    BenchFillInput_f32(&b->motion, 0u, n, b->w32);
    BenchFillInput_f64(&b->motion, 0u, n, b->w64);
    for (c = 0; c < 2; c++) {
        b->cfg32[c] = coneattSettingsDefault_f32;
        b->cfg32[c].sampleRateHz = (float)b->motion.rateHz;
        b->cfg32[c].initial.nutation = (float)alpha;
        b->cfg32[c].referenceNutationRad = (float)alpha;
        b->cfg32[c].correction = (c == 0) ? CONEATT_CORRECTION_NONE : CONEATT_CORRECTION_PAPER;
        b->cfg64[c] = coneattSettingsDefault_f64;
        b->cfg64[c].sampleRateHz = b->motion.rateHz;
        b->cfg64[c].initial.nutation = alpha;
        b->cfg64[c].referenceNutationRad = alpha;
        b->cfg64[c].correction = b->cfg32[c].correction;
    }
    return 0;
}

static void QuatInitialise(Bench *b)
{
    const float halfAlpha = (float)(0.5 * b->motion.alphaDeg * 0.017453292519943295);
    const float q0[4] = { cosf(halfAlpha), 0.0f, 0.0f, sinf(halfAlpha) };
    BaselineQuatInitialise(&b->quat, (float)b->motion.rateHz, q0);
}

typedef enum {
    V_F32_NONE,
    V_F32_PAPER,
    V_F64_NONE,
    V_F64_PAPER,
    V_QUAT,
    V_NULL_F32,
    V_NULL_F64,
    V_NULL_QUAT,
    V_INIT_UPDATE,
    V_INIT_NULL,
    V_COUNT
} Variant;

static const char *const variantNames[V_COUNT] = { "f32-none",  "f32-paper", "f64-none",
                                                   "f64-paper", "quat",      "null-f32",
                                                   "null-f64",  "null-quat", "init-update",
                                                   "init-null" };

/* Prepares the state of a variant and runs its loop once; returns the non-OK count. */
static uint32_t RunVariant(Bench *b, Variant v)
{
    switch (v) {
    case V_F32_NONE:
    case V_F32_PAPER:
    case V_NULL_F32:
        (void)ConeattInitialise_f32(&b->s32, &b->cfg32[v == V_F32_PAPER ? 1 : 0]);
        return BenchRunLoop_f32(v == V_NULL_F32 ? benchNull32 : benchUpdate32, &b->s32, b->w32,
                                b->n);
    case V_F64_NONE:
    case V_F64_PAPER:
    case V_NULL_F64:
        (void)ConeattInitialise_f64(&b->s64, &b->cfg64[v == V_F64_PAPER ? 1 : 0]);
        return BenchRunLoop_f64(v == V_NULL_F64 ? benchNull64 : benchUpdate64, &b->s64, b->w64,
                                b->n);
    case V_QUAT:
    case V_NULL_QUAT:
        QuatInitialise(b);
        return BenchRunLoopQuat(v == V_NULL_QUAT ? benchQuatNull : benchQuatUpdate, &b->quat,
                                b->w32, b->n);
    case V_INIT_UPDATE:
    case V_INIT_NULL:
        return BenchRunInitialiseLoop_f32(v == V_INIT_NULL ? benchNull32 : benchUpdate32, &b->s32,
                                          &b->cfg32[0], b->w32, b->n);
    case V_COUNT:
    default: return 1u;
    }
}

static double NowNs(void)
{
    struct timespec ts;
    (void)clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1.0e9 + (double)ts.tv_nsec;
}

static int ParseU32(const char *s, uint32_t *out)
{
    char *end = NULL;
    const unsigned long v = strtoul(s, &end, 10);
    if (end == s || *end != '\0' || v == 0ul || v > 100000000ul) {
        return -1;
    }
    *out = (uint32_t)v;
    return 0;
}

static int Usage(void)
{
    (void)fprintf(stderr,
                  "usage: coneatt-bench-host --time [--runs R] [--n N] | --ir VARIANT [--n N] | "
                  "--sizeof\n");
    return 2;
}

int main(int argc, char **argv)
{
    Bench b;
    const char *mode = NULL;
    const char *variantName = NULL;
    uint32_t n = 0u;
    uint32_t runs = BENCH_DEFAULT_RUNS;
    uint32_t bad = 0u;
    int i;
    memset(&b, 0, sizeof b);
    BenchMotionDefault(&b.motion);
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--time") == 0 || strcmp(argv[i], "--sizeof") == 0) {
            mode = argv[i];
        } else if (strcmp(argv[i], "--ir") == 0 && i + 1 < argc) {
            mode = argv[i];
            variantName = argv[++i];
        } else if (strcmp(argv[i], "--n") == 0 && i + 1 < argc) {
            if (ParseU32(argv[++i], &n) != 0) {
                return Usage();
            }
        } else if (strcmp(argv[i], "--runs") == 0 && i + 1 < argc) {
            if (ParseU32(argv[++i], &runs) != 0) {
                return Usage();
            }
        } else {
            return Usage();
        }
    }
    if (mode == NULL) {
        return Usage();
    }
    if (strcmp(mode, "--sizeof") == 0) {
        (void)printf("BENCH sizeof_state_f32 %u\n", (unsigned)sizeof(ConeattState_f32));
        (void)printf("BENCH sizeof_state_f64 %u\n", (unsigned)sizeof(ConeattState_f64));
        (void)printf("BENCH sizeof_robust_state_f32 %u\n",
                     (unsigned)sizeof(ConeattRobustState_f32));
        (void)printf("BENCH sizeof_robust_state_f64 %u\n",
                     (unsigned)sizeof(ConeattRobustState_f64));
        (void)printf("BENCH sizeof_settings_f32 %u\n", (unsigned)sizeof(ConeattSettings_f32));
        (void)printf("BENCH sizeof_baseline_state %u\n", (unsigned)sizeof(BaselineQuatState));
        return 0;
    }
    if (strcmp(mode, "--ir") == 0) {
        Variant v = V_COUNT;
        int k;
        for (k = 0; k < (int)V_COUNT; k++) {
            if (strcmp(variantName, variantNames[k]) == 0) {
                v = (Variant)k;
            }
        }
        if (v == V_COUNT) {
            return Usage();
        }
        if (BenchSetup(&b, n != 0u ? n : BENCH_DEFAULT_IR_N) != 0) {
            return 1;
        }
        bad = RunVariant(&b, v);
        (void)printf("BENCH ir_variant %s\nBENCH n %u\nBENCH bad %u\n", variantNames[v],
                     (unsigned)b.n, (unsigned)bad);
        return bad == 0u ? 0 : 1;
    }
    /* --time */
    if (BenchSetup(&b, n != 0u ? n : BENCH_DEFAULT_TIME_N) != 0) {
        return 1;
    }
    (void)printf("BENCH n %u\nBENCH runs %u\n", (unsigned)b.n, (unsigned)runs);
    {
        static const Variant timed[] = { V_F32_NONE,  V_F32_PAPER, V_F64_NONE,
                                         V_F64_PAPER, V_QUAT,      V_NULL_F32 };
        const uint32_t count = (uint32_t)(sizeof timed / sizeof timed[0]);
        uint32_t t;
        uint32_t r;
        for (t = 0u; t < count; t++) {
            bad += RunVariant(&b, timed[t]); /* warm-up: caches, page faults, frequency */
        }
        /* round robin, so that a burst of load elsewhere on the machine hits every variant */
        for (r = 0u; r < runs; r++) {
            for (t = 0u; t < count; t++) {
                const double t0 = NowNs();
                double t1;
                bad += RunVariant(&b, timed[t]);
                t1 = NowNs();
                (void)printf("BENCH time %s %u %.0f\n", variantNames[timed[t]], (unsigned)r,
                             t1 - t0);
            }
        }
    }
    (void)printf("BENCH bad %u\n", (unsigned)bad);
    free(b.w32);
    free(b.w64);
    return bad == 0u ? 0 : 1;
}
