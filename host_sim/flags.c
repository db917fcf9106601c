/*
 * flags.c — the command-line flags shared by coneatt-sim and coneatt-gyrosim: table, help text and
 * the parser (see scenario.h for the precedence rules).
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sim_internal.h"

#define SIM_MAX_ARGS      128u
#define SIM_FLAG_NAME_LEN 40u

/* ---------------------------------------------------------------------------------------------
 * flags
 * ------------------------------------------------------------------------------------------- */
typedef enum {
    F_SCENARIO,
    F_READING,
    F_SPIN,
    F_CONING,
    F_ALPHA,
    F_RATE,
    F_DURATION,
    F_SCALE,
    F_SCALE_X,
    F_SCALE_Y,
    F_SCALE_Z,
    F_ARW,
    F_BIAS,
    F_SEED,
    F_CORRECTION,
    F_PRECISION,
    F_ALPHA_RATE,
    F_CONING_ACCEL,
    F_SPIN_ACCEL,
    F_RIPPLE,
    F_RIPPLE_HZ,
    F_RIPPLE_PHASE,
    F_PRECESSION0,
    F_SPIN0,
    F_SATURATION,
    F_QUANT,
    F_BIAS_X,
    F_BIAS_Y,
    F_BIAS_Z,
    F_RRW,
    F_MISALIGN_X,
    F_MISALIGN_Y,
    F_MISALIGN_Z,
    F_BANDWIDTH,
    F_SATURATION_X,
    F_SATURATION_R,
    F_AXIS_RATE,
    F_DYNAMIC_START,
    F_PREFILTER,
    F_ASSUMED_BANDWIDTH,
    F_REST_BIAS_ERROR,
    F_PREFILTER_WARMUP,
    F_COUNT
} FlagId;

typedef enum { K_NUMBER, K_WORD, K_U64 } FlagKind;

typedef struct {
    const char *name;
    FlagId id;
    FlagKind kind;
    double min; /* numbers: range */
    double max;
    uint32_t minOpen; /* 1: min excluded */
    const char *meta;
    const char *help;
} FlagDef;

static const FlagDef FLAGS[] = {
    { "--scenario", F_SCENARIO, K_WORD, 0, 0, 0, "NAME",
      "preset: the paper's S1..S20 (or S5K..S8K: Table 4 as a k-sweep at 720 deg/s), or the flight "
      "envelope F1..F9 (physics only; list below); default: none" },
    { "--paper-reading", F_READING, K_WORD, 0, 0, 0, "fraction|percent",
      "how the paper's 'proportional error (%)' becomes k: fraction = the number itself (0.001 -> "
      "k = 1e-3, reproduces Tables 4 and 6), percent = number/100 (k = 1e-5)" },
    { "--spin-dps", F_SPIN, K_NUMBER, -SIM_MAX_RATE_DPS, SIM_MAX_RATE_DPS, 0, "W0",
      "spin rate w0 at t = 0 (deg/s; the library takes up to 114,592 deg/s, GyroFd frames "
      "134,217)" },
    { "--coning-dps", F_CONING, K_NUMBER, -SIM_MAX_RATE_DPS, SIM_MAX_RATE_DPS, 0, "OMEGA",
      "coning (precession) rate at t = 0 (deg/s)" },
    { "--alpha-deg", F_ALPHA, K_NUMBER, SIM_MIN_NUTATION_DEG, SIM_MAX_NUTATION_DEG, 0, "ALPHA",
      "half cone angle = nutation at t = 0 (deg)" },
    { "--rate-hz", F_RATE, K_NUMBER, 10.0, 1.0e6, 0, "FS", "gyro sample rate (Hz)" },
    { "--duration-s", F_DURATION, K_NUMBER, 0.0, 3600.0, 1, "T", "simulated time (s)" },
    { "--scale", F_SCALE, K_NUMBER, -0.5, 0.5, 0, "K",
      "scale-factor error k on all three axes, measured = (1+k) true (fraction)" },
    { "--scale-x", F_SCALE_X, K_NUMBER, -0.5, 0.5, 0, "K", "k of the x (longitudinal) gyro only" },
    { "--scale-y", F_SCALE_Y, K_NUMBER, -0.5, 0.5, 0, "K", "k of the y (radial) gyro only" },
    { "--scale-z", F_SCALE_Z, K_NUMBER, -0.5, 0.5, 0, "K", "k of the z (radial) gyro only" },
    { "--arw-dps-rthz", F_ARW, K_NUMBER, 0.0, 10.0, 0, "N",
      "angle random walk density (deg/sqrt(s) = deg/s/sqrt(Hz)); per-sample sigma = N sqrt(fs)" },
    { "--bias-dps", F_BIAS, K_NUMBER, -1000.0, 1000.0, 0, "B", "constant bias, all axes (deg/s)" },
    { "--bias-x-dps", F_BIAS_X, K_NUMBER, -1000.0, 1000.0, 0, "B",
      "constant bias of the x gyro (overrides --bias-dps for x)" },
    { "--bias-y-dps", F_BIAS_Y, K_NUMBER, -1000.0, 1000.0, 0, "B", "constant bias of the y gyro" },
    { "--bias-z-dps", F_BIAS_Z, K_NUMBER, -1000.0, 1000.0, 0, "B", "constant bias of the z gyro" },
    { "--rrw-dps-rts", F_RRW, K_NUMBER, 0.0, 1.0, 0, "R",
      "bias instability as rate random walk, every axis (deg/s per sqrt(s)): the bias moves by "
      "R sqrt(1/fs) N(0,1) per sample from 0 at t = 0, variance R^2 t; own random stream, so the "
      "white noise stays the same" },
    { "--misalign-x-deg", F_MISALIGN_X, K_NUMBER, -5.0, 5.0, 0, "M",
      "x sense axis tilted toward +y by M (exact rotation): x reads cos M wx + sin M wy" },
    { "--misalign-y-deg", F_MISALIGN_Y, K_NUMBER, -5.0, 5.0, 0, "M",
      "y sense axis tilted toward +x: y reads sin M wx + cos M wy (0.1 deg at 100,000 deg/s: "
      "175 deg/s of spin on y)" },
    { "--misalign-z-deg", F_MISALIGN_Z, K_NUMBER, -5.0, 5.0, 0, "M",
      "z sense axis tilted toward +x: z reads sin M wx + cos M wz" },
    { "--bandwidth-hz", F_BANDWIDTH, K_NUMBER, 0.0, 5.0e5, 0, "F",
      "gyro bandwidth: 2nd-order Butterworth low-pass at F on every axis (0 = none; else 1 Hz to "
      "below fs/2), run on the true rate oversampled M = max(8, ceil(64 F/fs)) times and then "
      "sampled. Gain 1/sqrt(1+u^4), phase lag atan2(sqrt(2) u, 1-u^2) at u = f/F; the radial "
      "signal is at f = |w0 - coning|/360 Hz (w0 = --spin-dps; = |wx - coning cos(alpha)|/360 with "
      "the x rate wx): F1 with 500 Hz (f = 277.3 Hz) loses 4.4 % "
      "and lags 48.5 deg; the x rate is delayed by sqrt(2)/(2 pi F) = 0.45 ms" },
    { "--prefilter", F_PREFILTER, K_WORD, 0, 0, 0, "off|on",
      "the library's measurement pre-processing (coneatt_prefilter.h) in front of the update, for "
      "any --correction: the rest biases (the model's constant biases, as a pre-launch rest "
      "estimate would give them) subtracted, the known gyro filter (--assumed-bandwidth-hz) "
      "compensated, the radial offsets (bias, misalignment coupling) removed spin-synchronously; "
      "on by "
      "default in the robust correction mode" },
    { "--assumed-bandwidth-hz", F_ASSUMED_BANDWIDTH, K_NUMBER, -1.0, 5.0e5, 0, "F",
      "the gyro filter cutoff the pre-processing is told: -1 = the model's own (--bandwidth-hz), "
      "0 = none; mis-state it to see the sensitivity (1 % of fc moves the amplitude at 277 Hz of a "
      "500 Hz filter by 0.17 %)" },
    { "--rest-bias-error-dps", F_REST_BIAS_ERROR, K_NUMBER, -1000.0, 1000.0, 0, "E",
      "error of the pre-launch rest-bias estimate given to the pre-processing, on every axis "
      "(deg/s)" },
    { "--prefilter-warmup-s", F_PREFILTER_WARMUP, K_NUMBER, 0.0, 60.0, 0, "W",
      "the pre-processing runs over W s of the (static) motion before t = 0, before the attitude "
      "starts, as a flight computer powered up before it initialises the attitude (own noise "
      "draws); "
      "it settles in ~0.3 s at 100,000 deg/s, ~5 s at 1,440 deg/s (F9 paper: 1 s gives 5.8 deg, "
      "5 s 0.30 deg, off 0.30 deg)" },
    { "--seed", F_SEED, K_U64, 0, 0, 0, "S", "noise seed (unsigned 64-bit decimal)" },
    { "--correction", F_CORRECTION, K_WORD, 0, 0, 0, NULL,
      "roll correction mode of the library: none, paper (the paper's radial-gyro correction, eqs. "
      "15-26), robust (k estimated and fed back, docs/ROBUST.md)" },
    { "--precision", F_PRECISION, K_WORD, 0, 0, 0, "f32|f64|q31",
      "library twin to run: f32 (flight), f64 (host reference) or q31 (fixed point, integer only; "
      "corrections none and paper; rates rounded to Q20 rad/s)" },
    { "--alpha-rate-dps", F_ALPHA_RATE, K_NUMBER, -100.0, 100.0, 0, "R",
      "dynamic coning: half-cone-angle ramp (deg/s)" },
    { "--coning-accel-dps2", F_CONING_ACCEL, K_NUMBER, -1.0e5, 1.0e5, 0, "A",
      "dynamic coning: coning-rate ramp (deg/s^2)" },
    { "--spin-accel-dps2", F_SPIN_ACCEL, K_NUMBER, -1.0e6, 1.0e6, 0, "A",
      "dynamic coning: spin-rate ramp (deg/s^2; negative = spin decay)" },
    { "--ripple-deg", F_RIPPLE, K_NUMBER, -45.0, 45.0, 0, "A",
      "dynamic coning: nutation ripple amplitude (deg)" },
    { "--ripple-hz", F_RIPPLE_HZ, K_NUMBER, 0.0, 2.5e5, 0, "F",
      "dynamic coning: nutation ripple frequency (Hz), at most fs/4" },
    { "--ripple-phase-deg", F_RIPPLE_PHASE, K_NUMBER, -360.0, 360.0, 0, "P",
      "dynamic coning: nutation ripple phase (deg)" },
    { "--precession0-deg", F_PRECESSION0, K_NUMBER, -360.0, 360.0, 0, "D1",
      "initial precession angle (deg)" },
    { "--spin0-deg", F_SPIN0, K_NUMBER, -360.0, 360.0, 0, "D3", "initial spin angle (deg)" },
    { "--saturation-dps", F_SATURATION, K_NUMBER, 0.0, 1.0e6, 0, "L",
      "gyro range: outputs clamped to +-L (deg/s); 0 = no limit" },
    { "--saturation-x-dps", F_SATURATION_X, K_NUMBER, 0.0, 1.0e6, 0, "L",
      "range of the x (longitudinal) gyro, e.g. 20000 (ADXRS649); 0 = as --saturation-dps" },
    { "--saturation-r-dps", F_SATURATION_R, K_NUMBER, 0.0, 1.0e6, 0, "L",
      "range of the y and z (radial) gyros, e.g. 2000 (BMI088); 0 = as --saturation-dps" },
    { "--axis-rate-dps", F_AXIS_RATE, K_NUMBER, -30.0, 30.0, 0, "R",
      "gravity turn: the cone axis turns at R about the inertial y axis (0.7 = a shell at 800 "
      "m/s); "
      "truth angles are the library's cone angles relative to the launch frame" },
    { "--dynamic-start-s", F_DYNAMIC_START, K_NUMBER, 0.0, 3600.0, 0, "T",
      "ramps, ripple, spin decay and axis turn start at T (static cone before), at most the "
      "duration" },
    { "--quant-dps", F_QUANT, K_NUMBER, 0.0, 100.0, 0, "Q",
      "gyro quantisation step (deg/s per LSB), round to nearest; 0 = none" },
};
#define FLAG_COUNT ((uint32_t)(sizeof FLAGS / sizeof FLAGS[0]))

/* The field of a number flag in *cfg (--scale, --bias: axis 0, as --help shows it); NULL for the
 * other flags. The one map from a number flag to its setting, for --help's defaults and the
 * parser. */
static double *numberField(SimConfig *cfg, FlagId id)
{
    switch (id) {
    case F_SPIN: return &cfg->motion.spinDps;
    case F_CONING: return &cfg->motion.coningDps;
    case F_ALPHA: return &cfg->motion.alpha0Deg;
    case F_RATE: return &cfg->rateHz;
    case F_DURATION: return &cfg->durationS;
    case F_SCALE: return &cfg->scale[0];
    case F_SCALE_X: return &cfg->scale[0];
    case F_SCALE_Y: return &cfg->scale[1];
    case F_SCALE_Z: return &cfg->scale[2];
    case F_ARW: return &cfg->arwDpsRtHz;
    case F_BIAS: return &cfg->biasDps[0];
    case F_ALPHA_RATE: return &cfg->motion.alphaRateDps;
    case F_CONING_ACCEL: return &cfg->motion.coningAccelDps2;
    case F_SPIN_ACCEL: return &cfg->motion.spinAccelDps2;
    case F_RIPPLE: return &cfg->motion.rippleDeg;
    case F_RIPPLE_HZ: return &cfg->motion.rippleHz;
    case F_RIPPLE_PHASE: return &cfg->motion.ripplePhaseDeg;
    case F_PRECESSION0: return &cfg->motion.precession0Deg;
    case F_SPIN0: return &cfg->motion.spin0Deg;
    case F_SATURATION: return &cfg->saturationDps;
    case F_QUANT: return &cfg->quantDps;
    case F_BIAS_X: return &cfg->biasDps[0];
    case F_BIAS_Y: return &cfg->biasDps[1];
    case F_BIAS_Z: return &cfg->biasDps[2];
    case F_RRW: return &cfg->rrwDpsRtS;
    case F_MISALIGN_X: return &cfg->misalignDeg[0];
    case F_MISALIGN_Y: return &cfg->misalignDeg[1];
    case F_MISALIGN_Z: return &cfg->misalignDeg[2];
    case F_BANDWIDTH: return &cfg->bandwidthHz;
    case F_SATURATION_X: return &cfg->saturationXDps;
    case F_SATURATION_R: return &cfg->saturationRDps;
    case F_AXIS_RATE: return &cfg->motion.axisRateDps;
    case F_DYNAMIC_START: return &cfg->motion.dynamicStartS;
    case F_ASSUMED_BANDWIDTH: return &cfg->assumedBandwidthHz;
    case F_REST_BIAS_ERROR: return &cfg->restBiasErrorDps;
    case F_PREFILTER_WARMUP: return &cfg->prefilterWarmupS;
    case F_PREFILTER:
    case F_SCENARIO:
    case F_READING:
    case F_SEED:
    case F_CORRECTION:
    case F_PRECISION:
    case F_COUNT:
    default: return NULL;
    }
}

static void setNumber(SimConfig *cfg, FlagId id, double v)
{
    double *field = numberField(cfg, id);
    if (field != NULL) {
        *field = v;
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
        if (f->id == F_CORRECTION) {
            /* the modes come from the one list in sim_config.c */
            size_t used = (size_t)snprintf(head, sizeof head, "%s ", f->name);
            uint32_t m;
            for (m = 0u; (m < SimCorrectionCount()) && (used < sizeof head); ++m) {
                used += (size_t)snprintf(&head[used], sizeof head - used, "%s%s",
                                         (m == 0u) ? "" : "|", SimCorrectionNameAt(m));
            }
        } else {
            (void)snprintf(head, sizeof head, "%s %s", f->name, f->meta);
        }
        (void)fprintf(out, "  %-34s %s", head, f->help);
        if (f->kind == K_NUMBER) {
            const double *field = numberField(&d, f->id);
            (void)fprintf(out, " %s%g, %g], default %g", (f->minOpen != 0u) ? "(" : "[", f->min,
                          f->max, (field != NULL) ? *field : (double)NAN);
        } else if (f->id == F_SEED) {
            (void)fprintf(out, ", default %llu", (unsigned long long)d.seed);
        } else if (f->id == F_READING) {
            (void)fprintf(out, ", default %s", SimReadingName(d.reading));
        } else if (f->id == F_CORRECTION) {
            (void)fprintf(out, ", default %s (presets set their own)",
                          SimCorrectionName(d.correction));
        } else if (f->id == F_PRECISION) {
            (void)fprintf(out, ", default %s", SimPrecisionName(d.precision));
        } else if (f->id == F_PREFILTER) {
            (void)fprintf(out, ", default %s", (d.prefilter != 0u) ? "on" : "off");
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
    ArgPair pairs[SIM_MAX_ARGS];
    uint32_t nPairs = 0u;
    uint32_t i;
    int a;
    uint32_t seen[F_COUNT];
    uint32_t haveScale = 0u;
    uint32_t haveAxis[3] = { 0u, 0u, 0u };
    double scaleAll = 0.0;
    double scaleAxis[3] = { 0.0, 0.0, 0.0 };
    uint32_t haveBias = 0u;
    uint32_t haveBiasAxis[3] = { 0u, 0u, 0u };
    double biasAll = 0.0;
    double biasAxis[3] = { 0.0, 0.0, 0.0 };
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
                (void)snprintf(err, errLen,
                               "--scenario: unknown scenario '%s' (S1..S20, S5K..S8K, F1..F9)",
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
            } else if (f->id == F_BIAS) {
                haveBias = 1u;
                biasAll = x;
            } else if ((f->id == F_BIAS_X) || (f->id == F_BIAS_Y) || (f->id == F_BIAS_Z)) {
                const uint32_t ax = (uint32_t)(f->id - F_BIAS_X);
                haveBiasAxis[ax] = 1u;
                biasAxis[ax] = x;
            } else {
                setNumber(cfg, f->id, x);
            }
        } else if (f->kind == K_U64) {
            if (parseU64(f, v, &cfg->seed, err, errLen) != 0) {
                return SIM_ARGS_ERROR;
            }
        } else if (f->id == F_CORRECTION) {
            if (SimCorrectionFromName(v, &cfg->correction) != 0) {
                (void)snprintf(err, errLen, "--correction: '%s' is not a mode (see --help)", v);
                return SIM_ARGS_ERROR;
            }
        } else if (f->id == F_PREFILTER) {
            if (strcmp(v, "on") == 0) {
                cfg->prefilter = 1u;
            } else if (strcmp(v, "off") == 0) {
                cfg->prefilter = 0u;
            } else {
                (void)snprintf(err, errLen, "--prefilter: '%s' is not off or on", v);
                return SIM_ARGS_ERROR;
            }
        } else if (f->id == F_PRECISION) {
            if (strcmp(v, "f32") == 0) {
                cfg->precision = SIM_PRECISION_F32;
            } else if (strcmp(v, "f64") == 0) {
                cfg->precision = SIM_PRECISION_F64;
            } else if (strcmp(v, "q31") == 0) {
                cfg->precision = SIM_PRECISION_Q31;
            } else {
                (void)snprintf(err, errLen, "--precision: '%s' is not f32, f64 or q31", v);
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
    for (i = 0u; i < 3u; ++i) {
        if (haveBias != 0u) {
            cfg->biasDps[i] = biasAll;
        }
        if (haveBiasAxis[i] != 0u) {
            cfg->biasDps[i] = biasAxis[i];
        }
    }
    if ((haveScale != 0u) || (haveAxis[0] != 0u) || (haveAxis[1] != 0u) || (haveAxis[2] != 0u)) {
        cfg->scaleFromPaper = 0u;
    }
    /* the robust mode is meant for real sensors: the measurement pre-processing runs in front of
     * it unless --prefilter says otherwise */
    if ((cfg->correction == CONEATT_CORRECTION_ROBUST) && (seen[F_PREFILTER] == 0u)) {
        cfg->prefilter = 1u;
    }
    if (SimConfigCheck(cfg, err, errLen) != 0) {
        return SIM_ARGS_ERROR;
    }
    return SIM_ARGS_OK;
}
