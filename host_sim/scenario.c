/*
 * scenario.c — settings, presets, flags, stream and run loop (see scenario.h).
 */
#include "scenario.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double RAD_TO_DEG = 180.0 / 3.14159265358979323846;
static const double TWO_PI = 6.28318530717958647692;

/* Frame rate range (°/s) and the largest run (the library counts samples in uint32). */
#define SIM_MAX_RATE_DPS 100000.0
#define SIM_MAX_SAMPLES 2000000000u
#define SIM_MIN_NUTATION_DEG 0.1
#define SIM_MAX_NUTATION_DEG 90.0
#define SIM_MAX_ARGS 128u
#define SIM_FLAG_NAME_LEN 40u

/* ---------------------------------------------------------------------------------------------
 * presets
 * ------------------------------------------------------------------------------------------- */
typedef struct {
    const char *name;
    const char *table;
    double spinDps;           /* ω0 */
    double statedError;       /* the paper's "proportional error (%)" column; 0 = none */
    ConeattCorrection correction;
    const char *description;
} SimPreset;

/* All presets: α = 5°, Ω = 180 °/s, 60 s, Gaussian white noise on the three gyros (the default
 * ARW, the same seed: "the same Gaussian white noise"), scale error on all three axes. */
static const SimPreset PRESETS[] = {
    {"S1", "2", 360.0, 0.0, CONEATT_CORRECTION_NONE, "Table 1/2: noise only, w0 = 360 deg/s"},
    {"S2", "2", 720.0, 0.0, CONEATT_CORRECTION_NONE, "Table 1/2: noise only, w0 = 720 deg/s"},
    {"S3", "2", 1440.0, 0.0, CONEATT_CORRECTION_NONE, "Table 1/2: noise only, w0 = 1440 deg/s"},
    {"S4", "2", 2880.0, 0.0, CONEATT_CORRECTION_NONE, "Table 1/2: noise only, w0 = 2880 deg/s"},
    {"S5", "4", 360.0, 0.001, CONEATT_CORRECTION_NONE, "Table 3/4 as stated: w0 = 360, 0.001"},
    {"S6", "4", 720.0, 0.001, CONEATT_CORRECTION_NONE, "Table 3/4 as stated: w0 = 720, 0.001"},
    {"S7", "4", 1440.0, 0.001, CONEATT_CORRECTION_NONE, "Table 3/4 as stated: w0 = 1440, 0.001"},
    {"S8", "4", 2880.0, 0.001, CONEATT_CORRECTION_NONE, "Table 3/4 as stated: w0 = 2880, 0.001"},
    {"S9", "6", 1440.0, 0.001, CONEATT_CORRECTION_NONE, "Table 5/6: w0 = 1440, 0.001"},
    {"S10", "6", 1440.0, 0.002, CONEATT_CORRECTION_NONE, "Table 5/6: w0 = 1440, 0.002"},
    {"S11", "6", 1440.0, 0.005, CONEATT_CORRECTION_NONE, "Table 5/6: w0 = 1440, 0.005"},
    {"S12", "6", 1440.0, 0.01, CONEATT_CORRECTION_NONE, "Table 5/6: w0 = 1440, 0.01"},
    {"S13", "7", 360.0, 0.001, CONEATT_CORRECTION_PAPER, "Table 7: S5 + correction"},
    {"S14", "7", 720.0, 0.001, CONEATT_CORRECTION_PAPER, "Table 7: S6 + correction"},
    {"S15", "7", 1440.0, 0.001, CONEATT_CORRECTION_PAPER, "Table 7: S7 + correction"},
    {"S16", "7", 2880.0, 0.001, CONEATT_CORRECTION_PAPER, "Table 7: S8 + correction"},
    {"S17", "8", 1440.0, 0.001, CONEATT_CORRECTION_PAPER, "Table 8: S9 + correction"},
    {"S18", "8", 1440.0, 0.002, CONEATT_CORRECTION_PAPER, "Table 8: S10 + correction"},
    {"S19", "8", 1440.0, 0.005, CONEATT_CORRECTION_PAPER, "Table 8: S11 + correction"},
    {"S20", "8", 1440.0, 0.01, CONEATT_CORRECTION_PAPER, "Table 8: S12 + correction"},
    {"S5K", "4", 720.0, 0.001, CONEATT_CORRECTION_NONE, "Table 4 read as a k-sweep at 720: 0.001"},
    {"S6K", "4", 720.0, 0.002, CONEATT_CORRECTION_NONE, "Table 4 read as a k-sweep at 720: 0.002"},
    {"S7K", "4", 720.0, 0.005, CONEATT_CORRECTION_NONE, "Table 4 read as a k-sweep at 720: 0.005"},
    {"S8K", "4", 720.0, 0.01, CONEATT_CORRECTION_NONE, "Table 4 read as a k-sweep at 720: 0.01"},
};
#define PRESET_COUNT ((uint32_t)(sizeof PRESETS / sizeof PRESETS[0]))

static void copyName(char *dst, const char *src)
{
    size_t n = strlen(src);
    if (n >= SIM_NAME_LEN) {
        n = SIM_NAME_LEN - 1u;
    }
    memcpy(dst, src, n);
    dst[n] = '\0';
}

void SimConfigDefault(SimConfig *cfg)
{
    if (cfg == NULL) {
        return;
    }
    memset(cfg, 0, sizeof *cfg);
    copyName(cfg->scenario, "custom");
    copyName(cfg->paperTable, "");
    cfg->motion.precession0Deg = 0.0;
    cfg->motion.spin0Deg = 0.0;
    cfg->motion.alpha0Deg = 5.0;
    cfg->motion.alphaRateDps = 0.0;
    cfg->motion.coningDps = 180.0;
    cfg->motion.coningAccelDps2 = 0.0;
    cfg->motion.spinDps = 1440.0;
    cfg->motion.spinAccelDps2 = 0.0;
    cfg->motion.rippleDeg = 0.0;
    cfg->motion.rippleHz = 0.0;
    cfg->motion.ripplePhaseDeg = 0.0;
    cfg->rateHz = SIM_DEFAULT_RATE_HZ;
    cfg->durationS = 60.0;
    cfg->scale[0] = 0.0;
    cfg->scale[1] = 0.0;
    cfg->scale[2] = 0.0;
    cfg->paperStatedError = (double)NAN;
    cfg->scaleFromPaper = 0u;
    cfg->arwDpsRtHz = SIM_DEFAULT_ARW_DPS_RTHZ;
    cfg->biasDps[0] = 0.0;
    cfg->biasDps[1] = 0.0;
    cfg->biasDps[2] = 0.0;
    cfg->saturationDps = 0.0;
    cfg->quantDps = 0.0;
    cfg->seed = SIM_DEFAULT_SEED;
    cfg->correction = CONEATT_CORRECTION_NONE;
    cfg->precision = SIM_PRECISION_F32;
    cfg->reading = SIM_READING_FRACTION;
}

int SimScenarioApply(const char *name, SimConfig *cfg)
{
    uint32_t i;
    if ((name == NULL) || (cfg == NULL)) {
        return -1;
    }
    for (i = 0u; i < PRESET_COUNT; ++i) {
        if (strcmp(name, PRESETS[i].name) == 0) {
            const SimPreset *p = &PRESETS[i];
            const double k = (cfg->reading == SIM_READING_PERCENT) ? p->statedError / 100.0
                                                                     : p->statedError;
            copyName(cfg->scenario, p->name);
            copyName(cfg->paperTable, p->table);
            cfg->motion.precession0Deg = 0.0;
            cfg->motion.spin0Deg = 0.0;
            cfg->motion.alpha0Deg = 5.0;
            cfg->motion.alphaRateDps = 0.0;
            cfg->motion.coningDps = 180.0;
            cfg->motion.coningAccelDps2 = 0.0;
            cfg->motion.spinDps = p->spinDps;
            cfg->motion.spinAccelDps2 = 0.0;
            cfg->motion.rippleDeg = 0.0;
            cfg->motion.rippleHz = 0.0;
            cfg->motion.ripplePhaseDeg = 0.0;
            cfg->durationS = 60.0;
            cfg->scale[0] = k;
            cfg->scale[1] = k;
            cfg->scale[2] = k;
            cfg->paperStatedError = (p->statedError > 0.0) ? p->statedError : (double)NAN;
            cfg->scaleFromPaper = (p->statedError > 0.0) ? 1u : 0u;
            cfg->correction = p->correction;
            return 0;
        }
    }
    return -1;
}

uint32_t SimScenarioCount(void)
{
    return PRESET_COUNT;
}

const char *SimScenarioName(uint32_t index)
{
    return (index < PRESET_COUNT) ? PRESETS[index].name : NULL;
}

const char *SimScenarioDescription(uint32_t index)
{
    return (index < PRESET_COUNT) ? PRESETS[index].description : NULL;
}

const char *SimPrecisionName(SimPrecision p)
{
    return (p == SIM_PRECISION_F64) ? "f64" : "f32";
}

const char *SimReadingName(SimPaperReading r)
{
    return (r == SIM_READING_PERCENT) ? "percent" : "fraction";
}

const char *SimCorrectionName(ConeattCorrection c)
{
    if (c == CONEATT_CORRECTION_ROBUST) {
        return "robust";
    }
    return (c == CONEATT_CORRECTION_PAPER) ? "paper" : "none";
}

uint64_t SimSampleCount(const SimConfig *cfg)
{
    double n;
    if (cfg == NULL) {
        return 0u;
    }
    n = floor(cfg->durationS * cfg->rateHz + 0.5);
    if (!(n >= 0.0) || (n > (double)SIM_MAX_SAMPLES)) {
        return 0u;
    }
    return (uint64_t)n + 1u;
}

/* ---------------------------------------------------------------------------------------------
 * flags
 * ------------------------------------------------------------------------------------------- */
typedef enum {
    F_SCENARIO, F_READING, F_SPIN, F_CONING, F_ALPHA, F_RATE, F_DURATION, F_SCALE, F_SCALE_X,
    F_SCALE_Y, F_SCALE_Z, F_ARW, F_BIAS, F_SEED, F_CORRECTION, F_PRECISION, F_ALPHA_RATE,
    F_CONING_ACCEL, F_SPIN_ACCEL, F_RIPPLE, F_RIPPLE_HZ, F_RIPPLE_PHASE, F_PRECESSION0, F_SPIN0,
    F_SATURATION, F_QUANT, F_COUNT
} FlagId;

typedef enum { K_NUMBER, K_WORD, K_U64 } FlagKind;

typedef struct {
    const char *name;
    FlagId id;
    FlagKind kind;
    double min;            /* numbers: range */
    double max;
    uint32_t minOpen;      /* 1: min excluded */
    const char *meta;
    const char *help;
} FlagDef;

static const FlagDef FLAGS[] = {
    {"--scenario", F_SCENARIO, K_WORD, 0, 0, 0, "NAME",
     "paper preset S1..S20 (or S5K..S8K: Table 4 as a k-sweep at 720 deg/s); default: none"},
    {"--paper-reading", F_READING, K_WORD, 0, 0, 0, "fraction|percent",
     "how the paper's 'proportional error (%)' becomes k: fraction = the number itself (0.001 -> "
     "k = 1e-3, reproduces Tables 4 and 6), percent = number/100 (k = 1e-5)"},
    {"--spin-dps", F_SPIN, K_NUMBER, -SIM_MAX_RATE_DPS, SIM_MAX_RATE_DPS, 0, "W0",
     "spin rate w0 at t = 0 (deg/s)"},
    {"--coning-dps", F_CONING, K_NUMBER, -SIM_MAX_RATE_DPS, SIM_MAX_RATE_DPS, 0, "OMEGA",
     "coning (precession) rate at t = 0 (deg/s)"},
    {"--alpha-deg", F_ALPHA, K_NUMBER, SIM_MIN_NUTATION_DEG, SIM_MAX_NUTATION_DEG, 0, "ALPHA",
     "half cone angle = nutation at t = 0 (deg)"},
    {"--rate-hz", F_RATE, K_NUMBER, 10.0, 1.0e6, 0, "FS", "gyro sample rate (Hz)"},
    {"--duration-s", F_DURATION, K_NUMBER, 0.0, 3600.0, 1, "T", "simulated time (s)"},
    {"--scale", F_SCALE, K_NUMBER, -0.5, 0.5, 0, "K",
     "scale-factor error k on all three axes, measured = (1+k) true (fraction)"},
    {"--scale-x", F_SCALE_X, K_NUMBER, -0.5, 0.5, 0, "K", "k of the x (longitudinal) gyro only"},
    {"--scale-y", F_SCALE_Y, K_NUMBER, -0.5, 0.5, 0, "K", "k of the y (radial) gyro only"},
    {"--scale-z", F_SCALE_Z, K_NUMBER, -0.5, 0.5, 0, "K", "k of the z (radial) gyro only"},
    {"--arw-dps-rthz", F_ARW, K_NUMBER, 0.0, 10.0, 0, "N",
     "angle random walk density (deg/sqrt(s) = deg/s/sqrt(Hz)); per-sample sigma = N sqrt(fs)"},
    {"--bias-dps", F_BIAS, K_NUMBER, -1000.0, 1000.0, 0, "B", "constant bias, all axes (deg/s)"},
    {"--seed", F_SEED, K_U64, 0, 0, 0, "S", "noise seed (unsigned 64-bit decimal)"},
    {"--correction", F_CORRECTION, K_WORD, 0, 0, 0, "none|paper|robust",
     "roll correction: none, the paper's radial-gyro correction (eqs. 15-26), or robust (k estimated and fed back, docs/ROBUST.md)"},
    {"--precision", F_PRECISION, K_WORD, 0, 0, 0, "f32|f64",
     "library twin to run: f32 (flight) or f64 (host reference)"},
    {"--alpha-rate-dps", F_ALPHA_RATE, K_NUMBER, -100.0, 100.0, 0, "R",
     "dynamic coning: half-cone-angle ramp (deg/s)"},
    {"--coning-accel-dps2", F_CONING_ACCEL, K_NUMBER, -1.0e5, 1.0e5, 0, "A",
     "dynamic coning: coning-rate ramp (deg/s^2)"},
    {"--spin-accel-dps2", F_SPIN_ACCEL, K_NUMBER, -1.0e6, 1.0e6, 0, "A",
     "dynamic coning: spin-rate ramp (deg/s^2)"},
    {"--ripple-deg", F_RIPPLE, K_NUMBER, -45.0, 45.0, 0, "A",
     "dynamic coning: nutation ripple amplitude (deg)"},
    {"--ripple-hz", F_RIPPLE_HZ, K_NUMBER, 0.0, 2.5e5, 0, "F",
     "dynamic coning: nutation ripple frequency (Hz), at most fs/4"},
    {"--ripple-phase-deg", F_RIPPLE_PHASE, K_NUMBER, -360.0, 360.0, 0, "P",
     "dynamic coning: nutation ripple phase (deg)"},
    {"--precession0-deg", F_PRECESSION0, K_NUMBER, -360.0, 360.0, 0, "D1",
     "initial precession angle (deg)"},
    {"--spin0-deg", F_SPIN0, K_NUMBER, -360.0, 360.0, 0, "D3", "initial spin angle (deg)"},
    {"--saturation-dps", F_SATURATION, K_NUMBER, 0.0, 1.0e6, 0, "L",
     "gyro range: outputs clamped to +-L (deg/s); 0 = no limit"},
    {"--quant-dps", F_QUANT, K_NUMBER, 0.0, 100.0, 0, "Q",
     "gyro quantisation step (deg/s per LSB), round to nearest; 0 = none"},
};
#define FLAG_COUNT ((uint32_t)(sizeof FLAGS / sizeof FLAGS[0]))

static double flagNumber(const SimConfig *cfg, FlagId id)
{
    switch (id) {
    case F_SPIN: return cfg->motion.spinDps;
    case F_CONING: return cfg->motion.coningDps;
    case F_ALPHA: return cfg->motion.alpha0Deg;
    case F_RATE: return cfg->rateHz;
    case F_DURATION: return cfg->durationS;
    case F_SCALE: return cfg->scale[0];
    case F_SCALE_X: return cfg->scale[0];
    case F_SCALE_Y: return cfg->scale[1];
    case F_SCALE_Z: return cfg->scale[2];
    case F_ARW: return cfg->arwDpsRtHz;
    case F_BIAS: return cfg->biasDps[0];
    case F_ALPHA_RATE: return cfg->motion.alphaRateDps;
    case F_CONING_ACCEL: return cfg->motion.coningAccelDps2;
    case F_SPIN_ACCEL: return cfg->motion.spinAccelDps2;
    case F_RIPPLE: return cfg->motion.rippleDeg;
    case F_RIPPLE_HZ: return cfg->motion.rippleHz;
    case F_RIPPLE_PHASE: return cfg->motion.ripplePhaseDeg;
    case F_PRECESSION0: return cfg->motion.precession0Deg;
    case F_SPIN0: return cfg->motion.spin0Deg;
    case F_SATURATION: return cfg->saturationDps;
    case F_QUANT: return cfg->quantDps;
    case F_SCENARIO:
    case F_READING:
    case F_SEED:
    case F_CORRECTION:
    case F_PRECISION:
    case F_COUNT:
    default: return (double)NAN;
    }
}

static void setNumber(SimConfig *cfg, FlagId id, double v)
{
    switch (id) {
    case F_SPIN: cfg->motion.spinDps = v; break;
    case F_CONING: cfg->motion.coningDps = v; break;
    case F_ALPHA: cfg->motion.alpha0Deg = v; break;
    case F_RATE: cfg->rateHz = v; break;
    case F_DURATION: cfg->durationS = v; break;
    case F_ARW: cfg->arwDpsRtHz = v; break;
    case F_BIAS:
        cfg->biasDps[0] = v;
        cfg->biasDps[1] = v;
        cfg->biasDps[2] = v;
        break;
    case F_ALPHA_RATE: cfg->motion.alphaRateDps = v; break;
    case F_CONING_ACCEL: cfg->motion.coningAccelDps2 = v; break;
    case F_SPIN_ACCEL: cfg->motion.spinAccelDps2 = v; break;
    case F_RIPPLE: cfg->motion.rippleDeg = v; break;
    case F_RIPPLE_HZ: cfg->motion.rippleHz = v; break;
    case F_RIPPLE_PHASE: cfg->motion.ripplePhaseDeg = v; break;
    case F_PRECESSION0: cfg->motion.precession0Deg = v; break;
    case F_SPIN0: cfg->motion.spin0Deg = v; break;
    case F_SATURATION: cfg->saturationDps = v; break;
    case F_QUANT: cfg->quantDps = v; break;
    case F_SCALE:
    case F_SCALE_X:
    case F_SCALE_Y:
    case F_SCALE_Z:
    case F_SCENARIO:
    case F_READING:
    case F_SEED:
    case F_CORRECTION:
    case F_PRECISION:
    case F_COUNT:
    default: break; /* handled by the caller */
    }
}

void SimPrintFlagsHelp(FILE *out)
{
    SimConfig d;
    uint32_t i;
    if (out == NULL) {
        return;
    }
    SimConfigDefault(&d);
    for (i = 0u; i < FLAG_COUNT; ++i) {
        const FlagDef *f = &FLAGS[i];
        char head[64];
        (void)snprintf(head, sizeof head, "%s %s", f->name, f->meta);
        (void)fprintf(out, "  %-34s %s", head, f->help);
        if (f->kind == K_NUMBER) {
            (void)fprintf(out, " %s%g, %g], default %g", (f->minOpen != 0u) ? "(" : "[", f->min,
                          f->max, flagNumber(&d, f->id));
        } else if (f->id == F_SEED) {
            (void)fprintf(out, ", default %llu", (unsigned long long)d.seed);
        } else if (f->id == F_READING) {
            (void)fprintf(out, ", default %s", SimReadingName(d.reading));
        } else if (f->id == F_CORRECTION) {
            (void)fprintf(out, ", default %s (presets set their own)", SimCorrectionName(d.correction));
        } else if (f->id == F_PRECISION) {
            (void)fprintf(out, ", default %s", SimPrecisionName(d.precision));
        } else {
            /* no default to show */
        }
        (void)fputc('\n', out);
    }
}

static const FlagDef *findFlag(const char *name)
{
    uint32_t i;
    for (i = 0u; i < FLAG_COUNT; ++i) {
        if (strcmp(name, FLAGS[i].name) == 0) {
            return &FLAGS[i];
        }
    }
    return NULL;
}

/* Strict decimal/float parse of the whole string. Returns 0 or -1 with a message. */
static int parseNumber(const FlagDef *f, const char *s, double *out, char *err, size_t errLen)
{
    char *end = NULL;
    double v;
    if ((s[0] == '\0') || (isspace((unsigned char)s[0]) != 0)) {
        (void)snprintf(err, errLen, "%s: '%s' is not a number", f->name, s);
        return -1;
    }
    errno = 0;
    v = strtod(s, &end);
    if ((end == s) || (end == NULL) || (*end != '\0')) {
        (void)snprintf(err, errLen, "%s: '%s' is not a number", f->name, s);
        return -1;
    }
    if ((errno == ERANGE) || !isfinite(v)) {
        (void)snprintf(err, errLen, "%s: '%s' is not a finite number in range", f->name, s);
        return -1;
    }
    if ((v > f->max) || (v < f->min) || ((f->minOpen != 0u) && (v <= f->min))) {
        (void)snprintf(err, errLen, "%s: %s is outside %s%g, %g]", f->name, s,
                       (f->minOpen != 0u) ? "(" : "[", f->min, f->max);
        return -1;
    }
    *out = v;
    return 0;
}

static int parseU64(const FlagDef *f, const char *s, uint64_t *out, char *err, size_t errLen)
{
    size_t i;
    size_t n = strlen(s);
    unsigned long long v;
    char *end = NULL;
    if ((n == 0u) || (n > 20u)) {
        (void)snprintf(err, errLen, "%s: '%s' is not an unsigned 64-bit decimal", f->name, s);
        return -1;
    }
    for (i = 0u; i < n; ++i) {
        if ((s[i] < '0') || (s[i] > '9')) {
            (void)snprintf(err, errLen, "%s: '%s' is not an unsigned 64-bit decimal", f->name, s);
            return -1;
        }
    }
    errno = 0;
    v = strtoull(s, &end, 10);
    if ((errno == ERANGE) || (end == NULL) || (*end != '\0')) {
        (void)snprintf(err, errLen, "%s: '%s' is not an unsigned 64-bit decimal", f->name, s);
        return -1;
    }
    *out = (uint64_t)v;
    return 0;
}

typedef struct {
    char name[SIM_FLAG_NAME_LEN];
    const char *value;
} ArgPair;

SimArgsResult SimParseArgs(int argc, char **argv, SimConfig *cfg, SimExtraFlagFn extra, void *ctx,
                           char *err, size_t errLen)
{
    static ArgPair pairs[SIM_MAX_ARGS];
    uint32_t nPairs = 0u;
    uint32_t i;
    int a;
    uint32_t seen[F_COUNT];
    uint32_t haveScale = 0u;
    uint32_t haveAxis[3] = {0u, 0u, 0u};
    double scaleAll = 0.0;
    double scaleAxis[3] = {0.0, 0.0, 0.0};
    if ((cfg == NULL) || (err == NULL) || (errLen == 0u) || ((argc > 0) && (argv == NULL))) {
        return SIM_ARGS_ERROR;
    }
    err[0] = '\0';
    memset(seen, 0, sizeof seen);

    /* tokenise into (flag, value) pairs */
    for (a = 1; a < argc; ++a) {
        const char *arg = argv[a];
        const char *eq;
        size_t nameLen;
        if ((arg == NULL) || (strncmp(arg, "--", 2u) != 0)) {
            (void)snprintf(err, errLen, "unexpected argument '%s' (flags start with --)",
                           (arg != NULL) ? arg : "(null)");
            return SIM_ARGS_ERROR;
        }
        if ((strcmp(arg, "--help") == 0) || (strcmp(arg, "-h") == 0)) {
            return SIM_ARGS_HELP;
        }
        if (nPairs >= SIM_MAX_ARGS) {
            (void)snprintf(err, errLen, "too many flags (at most %u)", (unsigned)SIM_MAX_ARGS);
            return SIM_ARGS_ERROR;
        }
        eq = strchr(arg, '=');
        nameLen = (eq != NULL) ? (size_t)(eq - arg) : strlen(arg);
        if (nameLen >= SIM_FLAG_NAME_LEN) {
            (void)snprintf(err, errLen, "unknown flag '%.60s'", arg);
            return SIM_ARGS_ERROR;
        }
        memcpy(pairs[nPairs].name, arg, nameLen);
        pairs[nPairs].name[nameLen] = '\0';
        if (eq != NULL) {
            pairs[nPairs].value = eq + 1;
        } else if ((a + 1) < argc) {
            a += 1;
            pairs[nPairs].value = argv[a];
        } else {
            (void)snprintf(err, errLen, "%s needs a value", pairs[nPairs].name);
            return SIM_ARGS_ERROR;
        }
        nPairs += 1u;
    }

    /* pass 1: --paper-reading, then --scenario */
    for (i = 0u; i < nPairs; ++i) {
        if (strcmp(pairs[i].name, "--paper-reading") == 0) {
            if (seen[F_READING] != 0u) {
                (void)snprintf(err, errLen, "--paper-reading given twice");
                return SIM_ARGS_ERROR;
            }
            seen[F_READING] = 1u;
            if (strcmp(pairs[i].value, "fraction") == 0) {
                cfg->reading = SIM_READING_FRACTION;
            } else if (strcmp(pairs[i].value, "percent") == 0) {
                cfg->reading = SIM_READING_PERCENT;
            } else {
                (void)snprintf(err, errLen, "--paper-reading: '%s' is not fraction or percent",
                               pairs[i].value);
                return SIM_ARGS_ERROR;
            }
        }
    }
    for (i = 0u; i < nPairs; ++i) {
        if (strcmp(pairs[i].name, "--scenario") == 0) {
            if (seen[F_SCENARIO] != 0u) {
                (void)snprintf(err, errLen, "--scenario given twice");
                return SIM_ARGS_ERROR;
            }
            seen[F_SCENARIO] = 1u;
            if (SimScenarioApply(pairs[i].value, cfg) != 0) {
                (void)snprintf(err, errLen, "--scenario: unknown scenario '%s' (S1..S20, S5K..S8K)",
                               pairs[i].value);
                return SIM_ARGS_ERROR;
            }
        }
    }

    /* pass 2: everything else, in order */
    for (i = 0u; i < nPairs; ++i) {
        const FlagDef *f = findFlag(pairs[i].name);
        const char *v = pairs[i].value;
        if (f == NULL) {
            int r = 0;
            if (extra != NULL) {
                r = extra(ctx, pairs[i].name, v, err, errLen);
            }
            if (r == 1) {
                continue;
            }
            if (r < 0) {
                if (err[0] == '\0') {
                    (void)snprintf(err, errLen, "%s: bad value '%s'", pairs[i].name, v);
                }
            } else {
                (void)snprintf(err, errLen, "unknown flag '%s' (see --help)", pairs[i].name);
            }
            return SIM_ARGS_ERROR;
        }
        if ((f->id == F_READING) || (f->id == F_SCENARIO)) {
            continue;
        }
        if (seen[f->id] != 0u) {
            (void)snprintf(err, errLen, "%s given twice", f->name);
            return SIM_ARGS_ERROR;
        }
        seen[f->id] = 1u;
        if (f->kind == K_NUMBER) {
            double x = 0.0;
            if (parseNumber(f, v, &x, err, errLen) != 0) {
                return SIM_ARGS_ERROR;
            }
            if (f->id == F_SCALE) {
                haveScale = 1u;
                scaleAll = x;
            } else if ((f->id == F_SCALE_X) || (f->id == F_SCALE_Y) || (f->id == F_SCALE_Z)) {
                const uint32_t ax = (uint32_t)(f->id - F_SCALE_X);
                haveAxis[ax] = 1u;
                scaleAxis[ax] = x;
            } else {
                setNumber(cfg, f->id, x);
            }
        } else if (f->kind == K_U64) {
            if (parseU64(f, v, &cfg->seed, err, errLen) != 0) {
                return SIM_ARGS_ERROR;
            }
        } else if (f->id == F_CORRECTION) {
            if (strcmp(v, "none") == 0) {
                cfg->correction = CONEATT_CORRECTION_NONE;
            } else if (strcmp(v, "paper") == 0) {
                cfg->correction = CONEATT_CORRECTION_PAPER;
            } else if (strcmp(v, "robust") == 0) {
                cfg->correction = CONEATT_CORRECTION_ROBUST;
            } else {
                (void)snprintf(err, errLen, "--correction: '%s' is not none, paper or robust", v);
                return SIM_ARGS_ERROR;
            }
        } else if (f->id == F_PRECISION) {
            if (strcmp(v, "f32") == 0) {
                cfg->precision = SIM_PRECISION_F32;
            } else if (strcmp(v, "f64") == 0) {
                cfg->precision = SIM_PRECISION_F64;
            } else {
                (void)snprintf(err, errLen, "--precision: '%s' is not f32 or f64", v);
                return SIM_ARGS_ERROR;
            }
        } else {
            (void)snprintf(err, errLen, "%s: internal error (flag kind)", f->name);
            return SIM_ARGS_ERROR;
        }
    }
    if (haveScale != 0u) {
        cfg->scale[0] = scaleAll;
        cfg->scale[1] = scaleAll;
        cfg->scale[2] = scaleAll;
    }
    for (i = 0u; i < 3u; ++i) {
        if (haveAxis[i] != 0u) {
            cfg->scale[i] = scaleAxis[i];
        }
    }
    if ((haveScale != 0u) || (haveAxis[0] != 0u) || (haveAxis[1] != 0u) || (haveAxis[2] != 0u)) {
        cfg->scaleFromPaper = 0u;
    }
    if (SimConfigCheck(cfg, err, errLen) != 0) {
        return SIM_ARGS_ERROR;
    }
    return SIM_ARGS_OK;
}

int SimConfigCheck(const SimConfig *cfg, char *err, size_t errLen)
{
    TruthModel tm;
    double nMin = 0.0;
    double nMax = 0.0;
    double rates[4];
    uint32_t i;
    if ((cfg == NULL) || (err == NULL) || (errLen == 0u)) {
        return -1;
    }
    if (TruthInit(&tm, &cfg->motion) != TRUTH_OK) {
        (void)snprintf(err, errLen, "motion parameters are not finite");
        return -1;
    }
    if (!(cfg->rateHz >= 10.0) || !(cfg->rateHz <= 1.0e6) || !(cfg->durationS > 0.0) ||
        !(cfg->durationS <= 3600.0)) {
        (void)snprintf(err, errLen, "sample rate or duration out of range");
        return -1;
    }
    if (SimSampleCount(cfg) < 3u) {
        (void)snprintf(err, errLen, "duration x rate gives %llu samples: need 3 to %u",
                       (unsigned long long)SimSampleCount(cfg), (unsigned)SIM_MAX_SAMPLES);
        return -1;
    }
    if (TruthNutationBounds(&tm, cfg->durationS, &nMin, &nMax) != TRUTH_OK) {
        (void)snprintf(err, errLen, "cannot bound the nutation");
        return -1;
    }
    if ((nMin * RAD_TO_DEG < SIM_MIN_NUTATION_DEG) || (nMax * RAD_TO_DEG > SIM_MAX_NUTATION_DEG)) {
        (void)snprintf(err, errLen,
                       "nutation ranges over [%g, %g] deg during the run: must stay within "
                       "[%g, %g] deg (alpha, alpha ramp, ripple)",
                       nMin * RAD_TO_DEG, nMax * RAD_TO_DEG, SIM_MIN_NUTATION_DEG,
                       SIM_MAX_NUTATION_DEG);
        return -1;
    }
    if (cfg->motion.rippleHz > cfg->rateHz / 4.0) {
        (void)snprintf(err, errLen, "--ripple-hz %g is above fs/4 = %g Hz (one RK4 step is 2/fs)",
                       cfg->motion.rippleHz, cfg->rateHz / 4.0);
        return -1;
    }
    rates[0] = cfg->motion.spinDps;
    rates[1] = cfg->motion.spinDps + cfg->motion.spinAccelDps2 * cfg->durationS;
    rates[2] = cfg->motion.coningDps;
    rates[3] = cfg->motion.coningDps + cfg->motion.coningAccelDps2 * cfg->durationS;
    for (i = 0u; i < 4u; ++i) {
        if (fabs(rates[i]) > SIM_MAX_RATE_DPS) {
            (void)snprintf(err, errLen,
                           "the %s rate reaches %g deg/s during the run (limit %g deg/s)",
                           (i < 2u) ? "spin" : "coning", rates[i], SIM_MAX_RATE_DPS);
            return -1;
        }
    }
    for (i = 0u; i < 3u; ++i) {
        if (!isfinite(cfg->scale[i]) || (fabs(cfg->scale[i]) > 0.5)) {
            (void)snprintf(err, errLen, "scale factor out of range [-0.5, 0.5]");
            return -1;
        }
    }
    return 0;
}

/* ---------------------------------------------------------------------------------------------
 * stream
 * ------------------------------------------------------------------------------------------- */
SimStatus SimStreamInit(SimStream *stream, const SimConfig *cfg)
{
    GyroModelConfig gc;
    uint32_t i;
    if ((stream == NULL) || (cfg == NULL)) {
        return SIM_ERR_NULL;
    }
    if (TruthInit(&stream->truth, &cfg->motion) != TRUTH_OK) {
        return SIM_ERR_SETUP;
    }
    for (i = 0u; i < 3u; ++i) {
        gc.scale[i] = cfg->scale[i];
        gc.biasDps[i] = cfg->biasDps[i];
    }
    gc.arwDpsRtHz = cfg->arwDpsRtHz;
    gc.sampleRateHz = cfg->rateHz;
    gc.saturationDps = cfg->saturationDps;
    gc.quantDps = cfg->quantDps;
    if (GyroModelInit(&stream->gyro, &gc, cfg->seed) != GYRO_OK) {
        return SIM_ERR_SETUP;
    }
    stream->rateHz = cfg->rateHz;
    stream->next = 0u;
    stream->count = SimSampleCount(cfg);
    if (stream->count == 0u) {
        return SIM_ERR_SETUP;
    }
    return SIM_OK;
}

SimStatus SimStreamNext(SimStream *stream, uint64_t *index, TruthState *truth, GyroSample *sample)
{
    if ((stream == NULL) || (index == NULL) || (truth == NULL) || (sample == NULL)) {
        return SIM_ERR_NULL;
    }
    if (stream->next >= stream->count) {
        return SIM_END;
    }
    if (TruthAtSample(&stream->truth, stream->next, stream->rateHz, truth) != TRUTH_OK) {
        return SIM_ERR_TRUTH;
    }
    if (GyroModelMeasure(&stream->gyro, &truth->bodyRates, sample) != GYRO_OK) {
        return SIM_ERR_GYRO;
    }
    *index = stream->next;
    stream->next += 1u;
    return SIM_OK;
}

/* ---------------------------------------------------------------------------------------------
 * run
 * ------------------------------------------------------------------------------------------- */
/* The library, either twin, behind one face. */
typedef struct {
    SimPrecision precision;
    ConeattState_f32 s32;
    ConeattState_f64 s64;
} LibBox;

typedef struct {
    uint32_t sampleIndex;
    int32_t rev[2];     /* precession, spin: whole revolutions */
    double rad[2];      /* wrapped part (angle + angleLow) */
    double nutationRad;
} LibAttitude;

static ConeattStatus libInit(LibBox *box, const SimConfig *cfg, const TruthState *t0)
{
    const double p0 = SimTurnsToRad(&t0->precession);
    const double s0 = SimTurnsToRad(&t0->spin);
    const double refNut = t0->nutationRad;
    box->precision = cfg->precision;
    if (cfg->precision == SIM_PRECISION_F64) {
        ConeattSettings_f64 s = coneattSettingsDefault_f64;
        s.sampleRateHz = cfg->rateHz;
        s.initial.precession = p0;
        s.initial.nutation = t0->nutationRad;
        s.initial.spin = s0;
        s.correction = cfg->correction;
        s.referenceNutationRad = refNut;
        return ConeattInitialise_f64(&box->s64, &s);
    } else {
        ConeattSettings_f32 s = coneattSettingsDefault_f32;
        s.sampleRateHz = (float)cfg->rateHz;
        s.initial.precession = (float)p0;
        s.initial.nutation = (float)t0->nutationRad;
        s.initial.spin = (float)s0;
        s.correction = cfg->correction;
        s.referenceNutationRad = (float)refNut;
        return ConeattInitialise_f32(&box->s32, &s);
    }
}

static ConeattStatus libUpdate(LibBox *box, const GyroSample *g)
{
    if (box->precision == SIM_PRECISION_F64) {
        return ConeattUpdate_f64(&box->s64, &g->rates64);
    }
    return ConeattUpdate_f32(&box->s32, &g->rates32);
}

static ConeattStatus libAttitude(const LibBox *box, LibAttitude *out)
{
    ConeattStatus st;
    if (box->precision == SIM_PRECISION_F64) {
        ConeattAttitude_f64 a;
        st = ConeattGetAttitude_f64(&box->s64, &a);
        if (st == CONEATT_OK) {
            out->sampleIndex = a.sampleIndex;
            out->rev[0] = a.precession.revolutions;
            out->rad[0] = a.precession.angle + a.precession.angleLow;
            out->rev[1] = a.spin.revolutions;
            out->rad[1] = a.spin.angle + a.spin.angleLow;
            out->nutationRad = a.nutation;
        }
    } else {
        ConeattAttitude_f32 a;
        st = ConeattGetAttitude_f32(&box->s32, &a);
        if (st == CONEATT_OK) {
            out->sampleIndex = a.sampleIndex;
            out->rev[0] = a.precession.revolutions;
            out->rad[0] = (double)a.precession.angle + (double)a.precession.angleLow;
            out->rev[1] = a.spin.revolutions;
            out->rad[1] = (double)a.spin.angle + (double)a.spin.angleLow;
            out->nutationRad = (double)a.nutation;
        }
    }
    return st;
}

static ConeattStatus libRollCorrection(const LibBox *box, double *totalRad, uint32_t *skips)
{
    ConeattStatus st;
    if (box->precision == SIM_PRECISION_F64) {
        ConeattAngle_f64 c;
        st = ConeattGetRollCorrection_f64(&box->s64, &c, skips);
        if (st == CONEATT_OK) {
            *totalRad = ConeattAngleToDouble_f64(&c);
        }
    } else {
        ConeattAngle_f32 c;
        st = ConeattGetRollCorrection_f32(&box->s32, &c, skips);
        if (st == CONEATT_OK) {
            *totalRad = ConeattAngleToDouble_f32(&c);
        }
    }
    return st;
}

/* estimate − truth of a total angle (rad): whole turns subtracted apart, no cancellation */
/* The robust estimator's read-out at the end of the run, into the result. */
static ConeattStatus libRobust(const LibBox *box, SimResult *r)
{
    ConeattStatus st;
    if (box->precision == SIM_PRECISION_F64) {
        ConeattRobustEstimate_f64 e;
        st = ConeattGetRobustEstimate_f64(&box->s64, &e);
        if (st == CONEATT_OK) {
            r->robustK[0] = e.kApplied;
            r->robustK[1] = e.kStatic;
            r->robustK[2] = e.kStaticSigma;
            r->robustK[3] = e.kCentre;
            r->robustK[4] = e.centreResidK;
            r->robustGate = (uint32_t)e.gate;
            r->robustSource = (uint32_t)e.source;
            r->robustBlocks = e.blocksCommitted;
            r->robustCentres = e.centreEstimates;
        }
    } else {
        ConeattRobustEstimate_f32 e;
        st = ConeattGetRobustEstimate_f32(&box->s32, &e);
        if (st == CONEATT_OK) {
            r->robustK[0] = (double)e.kApplied;
            r->robustK[1] = (double)e.kStatic;
            r->robustK[2] = (double)e.kStaticSigma;
            r->robustK[3] = (double)e.kCentre;
            r->robustK[4] = (double)e.centreResidK;
            r->robustGate = (uint32_t)e.gate;
            r->robustSource = (uint32_t)e.source;
            r->robustBlocks = e.blocksCommitted;
            r->robustCentres = e.centreEstimates;
        }
    }
    return st;
}

static double totalDiffRad(int32_t rev, double wrapped, const SimTurns *truth)
{
    return TWO_PI * ((double)rev - (double)truth->turns) + (wrapped - TWO_PI * truth->frac);
}

static double wrapDeg180(double d)
{
    return d - 360.0 * ceil((d - 180.0) / 360.0);
}

static void scoreRecord(const LibAttitude *att, const TruthState *truth, SimUpdateRecord *rec)
{
    rec->sampleIndex = att->sampleIndex;
    rec->tS = truth->tS;
    rec->truthDeg[0] = 360.0 * ((double)truth->precession.turns + truth->precession.frac);
    rec->truthDeg[1] = truth->nutationRad * RAD_TO_DEG;
    rec->truthDeg[2] = 360.0 * ((double)truth->spin.turns + truth->spin.frac);
    rec->estDeg[0] = (TWO_PI * (double)att->rev[0] + att->rad[0]) * RAD_TO_DEG;
    rec->estDeg[1] = att->nutationRad * RAD_TO_DEG;
    rec->estDeg[2] = (TWO_PI * (double)att->rev[1] + att->rad[1]) * RAD_TO_DEG;
    rec->errDeg[0] = totalDiffRad(att->rev[0], att->rad[0], &truth->precession) * RAD_TO_DEG;
    rec->errDeg[1] = (att->nutationRad - truth->nutationRad) * RAD_TO_DEG;
    rec->errDeg[2] = totalDiffRad(att->rev[1], att->rad[1], &truth->spin) * RAD_TO_DEG;
}

static void countStatus(SimResult *r, ConeattStatus st, uint64_t sampleIndex)
{
    const uint32_t slot = ((uint32_t)st < (SIM_STATUS_SLOTS - 1u)) ? (uint32_t)st
                                                                    : (SIM_STATUS_SLOTS - 1u);
    r->statusCounts[slot] += 1u;
    if ((st != CONEATT_OK) && (r->firstErrorStatus == 0)) {
        r->firstErrorStatus = (int32_t)st;
        r->firstErrorSample = sampleIndex;
    }
}

SimStatus SimRun(const SimConfig *cfg, SimUpdateFn onUpdate, void *ctx, SimResult *result)
{
    static SimStream stream;
    static LibBox box;
    SimResult r;
    TruthState truth;
    TruthState truthAt;
    GyroSample sample;
    GyroSample held;
    uint32_t haveHeld = 0u;
    uint64_t index = 0u;
    uint32_t lastScored;
    LibAttitude att;
    SimUpdateRecord rec;
    SimStatus sst;
    uint64_t guard;
    uint32_t i;
    char err[160];

    if ((cfg == NULL) || (result == NULL)) {
        return SIM_ERR_NULL;
    }
    memset(&r, 0, sizeof r);
    memset(&rec, 0, sizeof rec);
    *result = r;
    if (SimConfigCheck(cfg, err, sizeof err) != 0) {
        return SIM_ERR_SETUP;
    }
    sst = SimStreamInit(&stream, cfg);
    if (sst != SIM_OK) {
        return sst;
    }
    if (TruthAtSample(&stream.truth, 0u, cfg->rateHz, &truth) != TRUTH_OK) {
        return SIM_ERR_TRUTH;
    }
    if (libInit(&box, cfg, &truth) != CONEATT_OK) {
        return SIM_ERR_LIBRARY;
    }
    if (libAttitude(&box, &att) != CONEATT_OK) {
        return SIM_ERR_LIBRARY;
    }
    lastScored = att.sampleIndex;
    scoreRecord(&att, &truth, &rec);
    if ((onUpdate != NULL) && (onUpdate(ctx, &rec) != 0)) {
        return SIM_ERR_CALLBACK;
    }

    for (guard = 0u; guard <= stream.count; ++guard) {
        ConeattStatus st;
        sst = SimStreamNext(&stream, &index, &truth, &sample);
        if (sst == SIM_END) {
            break;
        }
        if (sst != SIM_OK) {
            *result = r;
            return sst;
        }
        st = libUpdate(&box, &sample);
        countStatus(&r, st, index);
        if (st == CONEATT_OK) {
            held = sample;
            haveHeld = 1u;
        } else {
            /* fill the gap with the last accepted sample so the library's count stays aligned */
            ConeattStatus st2 = CONEATT_ERR_INPUT_RANGE;
            if (haveHeld != 0u) {
                st2 = libUpdate(&box, &held);
            }
            if (st2 != CONEATT_OK) {
                r.aborted = 1u;
                break;
            }
            r.filledSamples += 1u;
        }
        r.samples += 1u;
        if (libAttitude(&box, &att) != CONEATT_OK) {
            r.aborted = 1u;
            break;
        }
        if (att.sampleIndex != lastScored) {
            const TruthState *tp = &truth;
            if ((uint64_t)att.sampleIndex != index) {
                if (TruthAtSample(&stream.truth, att.sampleIndex, cfg->rateHz, &truthAt) !=
                    TRUTH_OK) {
                    *result = r;
                    return SIM_ERR_TRUTH;
                }
                tp = &truthAt;
            }
            lastScored = att.sampleIndex;
            scoreRecord(&att, tp, &rec);
            r.updates += 1u;
            for (i = 0u; i < 3u; ++i) {
                const double e = rec.errDeg[i];
                if (fabs(e) > r.maxAbsErrDeg[i]) {
                    r.maxAbsErrDeg[i] = fabs(e);
                    r.maxSignedErrDeg[i] = e;
                    r.maxAbsErrTimeS[i] = rec.tS;
                }
                r.finalErrDeg[i] = e;
            }
            r.finalTimeS = rec.tS;
            if ((onUpdate != NULL) && (onUpdate(ctx, &rec) != 0)) {
                *result = r;
                return SIM_ERR_CALLBACK;
            }
        }
    }
    r.finalWrappedErrDeg[0] = wrapDeg180(r.finalErrDeg[0]);
    r.finalWrappedErrDeg[1] = r.finalErrDeg[1];
    r.finalWrappedErrDeg[2] = wrapDeg180(r.finalErrDeg[2]);
    r.saturatedSamples = stream.gyro.saturatedSamples;
    {
        double corr = 0.0;
        uint32_t skips = 0u;
        if (libRollCorrection(&box, &corr, &skips) == CONEATT_OK) {
            r.rollCorrectionDeg = corr * RAD_TO_DEG;
            r.correctionSkips = skips;
        }
    }
    if (cfg->correction == CONEATT_CORRECTION_ROBUST) {
        r.robustValid = (libRobust(&box, &r) == CONEATT_OK) ? 1u : 0u;
    }
    *result = r;
    return (r.aborted != 0u) ? SIM_ERR_LIBRARY : SIM_OK;
}
