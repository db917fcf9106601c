/*
 * scenario.h — simulation settings, the scenario presets (the paper's S1–S20, the flight envelope
 * F1–F9), the command-line flags shared by the host simulators, the truth + gyro sample stream and
 * the run loop that feeds the coneatt library and scores its attitude against the truth.
 * Sources: presets.c, sim_config.c (defaults, names, checks), flags.c, stream.c, run.c.
 *
 * Reused by coneatt-sim (host_sim/sim_main.c) and coneatt-gyrosim: both take the same flags and see
 * the same gyro stream for the same settings and seed.
 */
#ifndef SIM_SCENARIO_H
#define SIM_SCENARIO_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "coneatt.h"
#include "gyro_model.h"
#include "truth.h"

/* Defaults chosen for the paper's simulations (the paper states neither a rate nor a noise). */
#define SIM_DEFAULT_RATE_HZ 1000.0
/* ARW density N (°/√s), chosen so the pure-noise runs S1–S4 have maxima of the order of Table 2.
 * In these runs every maximum scales with N (eq. 4 maps radial noise onto δ1 with a gain of about
 * 1/sin α = 11.5, onto δ2 and δ3 with a gain of about 1; a random walk has E max|W| ≈ 1.25 N √T).
 * A least-squares fit of log(ours/paper) over the 12 entries of Table 2, with our maxima averaged
 * over 30 seeds, gives N = 5.1e-4; rounded to 5e-4 °/√s (= 0.03 °/√h; per-sample σ = N·√fs =
 * 0.0158 °/s at 1 kHz). Seed-averaged maxima then ≈ 0.075° (δ1), 0.0065° (δ2), 0.0044° (δ3)
 * against the paper's means 0.070°, 0.0061°, 0.0071°. */
#define SIM_DEFAULT_ARW_DPS_RTHZ 5.0e-4
#define SIM_DEFAULT_SEED         1u
#define SIM_NAME_LEN             16u

/* Library twin: float32, float64, or the fixed-point q31 twin (modes none and paper only). */
typedef enum { SIM_PRECISION_F32 = 0, SIM_PRECISION_F64 = 1, SIM_PRECISION_Q31 = 2 } SimPrecision;

/* How the paper's "proportional error (%)" column becomes the scale factor k. */
typedef enum {
    SIM_READING_FRACTION =
        0,                  /* k = the stated number (0.001 -> k = 1e-3); reproduces Tables 4, 6 */
    SIM_READING_PERCENT = 1 /* k = stated / 100 (0.001 % -> k = 1e-5) */
} SimPaperReading;

typedef struct {
    char scenario[SIM_NAME_LEN];   /* preset name, or "custom" */
    char paperTable[SIM_NAME_LEN]; /* the paper's table of the preset ("" for custom) */
    TruthMotion motion;
    double rateHz; /* fs */
    double durationS;
    double scale[3];         /* k per axis */
    double paperStatedError; /* the preset's "proportional error" column (NaN: none) */
    uint32_t scaleFromPaper; /* 1: scale[] came from paperStatedError via the reading */
    double arwDpsRtHz;
    double biasDps[3];
    double saturationDps;      /* all axes; 0: none */
    double saturationXDps;     /* x (longitudinal) only; 0: as saturationDps */
    double saturationRDps;     /* y and z (radial); 0: as saturationDps */
    double quantDps;           /* 0: none */
    double rrwDpsRtS;          /* rate random walk (°/s/√s), 0: none */
    double misalignDeg[3];     /* sense-axis tilts x→+y, y→+x, z→+x (deg) */
    double bandwidthHz;        /* gyro filter cutoff (Hz), 0: none */
    uint32_t prefilter;        /* 1: the library's measurement pre-processing
                                      * (coneatt_prefilter.h) runs in front of the update */
    double assumedBandwidthHz; /* the gyro filter cutoff the pre-processing is told (Hz);
                                      * < 0: the model's own (bandwidthHz), 0: none */
    double restBiasErrorDps;   /* error of the pre-launch rest-bias estimate given to the
                                      * pre-processing, added on every axis (°/s) */
    double prefilterWarmupS;   /* the pre-processing runs this long before t = 0 (s) */
    uint64_t seed;
    ConeattCorrection correction;
    SimPrecision precision;
    SimPaperReading reading;
} SimConfig;

/* Settings before any preset or flag: 1440 °/s spin, 180 °/s coning, α = 5°, 1 kHz, 60 s, no scale
 * error, the default ARW, seed 1, no correction, float32. */
void SimConfigDefault(SimConfig *cfg);

/* Applies preset `name` (S1..S20, or S5K..S8K: the k-sweep reading of Table 4) over cfg, using
 * cfg->reading to turn the paper's stated proportional error into k. Returns 0, or -1 if unknown. */
int SimScenarioApply(const char *name, SimConfig *cfg);

/* Number of presets and the i-th preset's name (NULL past the end), for listings. */
uint32_t SimScenarioCount(void);
const char *SimScenarioName(uint32_t index);
/* One-line description of the i-th preset (NULL past the end). */
const char *SimScenarioDescription(uint32_t index);

/* Flags the caller handles itself (e.g. --json FILE): called for a flag not in the common set with
 * its value (NULL when the flag is last). Returns 1 if consumed, 0 if unknown, -1 on a bad value
 * (with a message in err). */
typedef int (*SimExtraFlagFn)(void *ctx, const char *flag, const char *value, char *err,
                              size_t errLen);

typedef enum {
    SIM_ARGS_OK = 0,
    SIM_ARGS_HELP = 1, /* --help given */
    SIM_ARGS_ERROR = 2 /* message in err */
} SimArgsResult;

/* Parses argv[1..argc-1]. Every flag takes one value, as "--flag VALUE" or "--flag=VALUE"; a flag
 * may be given once. Precedence: defaults < --scenario preset < every other explicit flag, wherever
 * it stands on the line; --scale sets the three axes and --scale-x/-y/-z then override one axis.
 * --paper-reading is applied before the preset. Numbers: strtod/strtoull over the whole value,
 * finite, within the flag's range. Checks the whole configuration at the end (SimConfigCheck). */
SimArgsResult SimParseArgs(int argc, char **argv, SimConfig *cfg, SimExtraFlagFn extra, void *ctx,
                           char *err, size_t errLen);

/* Cross-field checks (nutation within [0.1°, 90°] over the run, ripple below fs/4, sample count).
 * Returns 0 or -1 with a message. */
int SimConfigCheck(const SimConfig *cfg, char *err, size_t errLen);

/* Prints the common flags with units, ranges and defaults. */
void SimPrintFlagsHelp(FILE *out);

const char *SimPrecisionName(SimPrecision p);
const char *SimReadingName(SimPaperReading r);
const char *SimCorrectionName(ConeattCorrection c);

/* The library's correction modes by name, one list (used by --correction, --help and make envelope):
 * the number of modes, the i-th mode's name (NULL past the end) and its value. */
uint32_t SimCorrectionCount(void);
const char *SimCorrectionNameAt(uint32_t index);
int SimCorrectionFromName(const char *name, ConeattCorrection *out); /* 0, or -1 if unknown */

/* Effective range limit of axis i (0 x, 1 y, 2 z) in °/s (0: none). */
double SimSaturationAxisDps(const SimConfig *cfg, uint32_t axis);

/* Number of gyro samples of a run: round(duration·fs) + 1 (sample 0 at t = 0). */
uint64_t SimSampleCount(const SimConfig *cfg);

/* ---- the sample stream: truth + gyro model ---- */
/* With a gyro bandwidth the true rates are also evaluated at M − 1 oversampled times between two
 * samples (M = stream.oversample, gyro_model.h) and fed to the gyro's filter, after a pre-roll of
 * the static cone before t = 0. */
typedef struct {
    TruthModel truth;
    GyroModel gyro;
    double rateHz;
    uint64_t next;       /* index of the next sample */
    uint64_t count;      /* samples in the run */
    uint32_t oversample; /* M: 1 without a gyro filter */
    TruthState last;     /* truth at the last sample (continues a turning axis's angles) */
} SimStream;

typedef enum {
    SIM_OK = 0,
    SIM_ERR_NULL_POINTER = 1,
    SIM_END = 2,       /* stream exhausted */
    SIM_ERR_SETUP = 3, /* bad settings (truth or gyro model refused them) */
    SIM_ERR_TRUTH = 4,
    SIM_ERR_GYRO = 5,
    SIM_ERR_LIBRARY = 6, /* the library refused its settings or failed twice on one sample */
    SIM_ERR_CALLBACK = 7
} SimStatus;

/* Human-readable name of a status (static string, never NULL; stream.c). */
const char *SimStatusName(SimStatus status);

SimStatus SimStreamInitialise(SimStream *stream, const SimConfig *cfg);
/* Next sample: its index, the truth at its time and the measured rates. */
SimStatus SimStreamNext(SimStream *stream, uint64_t *index, TruthState *truth, GyroSample *sample);

/* ---- the run ---- */
#define SIM_STATUS_SLOTS 8u /* ConeattStatus values 0..6, slot 7 = any other value */

/* One scored attitude update (angles and errors in degrees; δ1, δ3 totals with revolutions).
 * attitudeErrDeg and rollErrDeg are frame-independent (attitude.h): the angle of the rotation
 * C_trueᵀ C_est between the true and the estimated body, in [0, 180], and its twist about the body x
 * axis, followed continuously from update to update (a total: it can exceed 180°). */
typedef struct {
    uint32_t sampleIndex;
    double tS;
    double truthDeg[3]; /* precession (total), nutation, spin (total) */
    double estDeg[3];
    double errDeg[3]; /* estimate − truth, δ1 and δ3 as total-angle differences */
    double attitudeErrDeg;
    double rollErrDeg;
} SimUpdateRecord;

typedef int (*SimUpdateFn)(void *ctx, const SimUpdateRecord *rec); /* 0 = go on */

typedef struct {
    uint64_t samples; /* samples fed to the library (fills included) */
    uint64_t updates; /* attitude updates scored */
    double maxAbsErrDeg[3];
    double maxSignedErrDeg[3]; /* the signed error of largest magnitude */
    double maxAbsErrTimeS[3];  /* when it happened */
    double finalErrDeg[3];
    double finalWrappedErrDeg[3]; /* final δ1, δ3 errors wrapped to (−180, 180] (δ2 as is) */
    double finalTimeS;
    double maxAttitudeErrDeg; /* largest attitude error angle (deg, 0..180) */
    double maxRollErrDeg;     /* largest |roll error| (deg, continuous total) */
    double finalAttitudeErrDeg;
    double finalRollErrDeg;   /* signed */
    double rollCorrectionDeg; /* Σ Δε applied by the library (paper correction) */
    uint32_t correctionSkips;
    uint32_t robustValid;   /* 1: correction robust and the read-out below was taken */
    double robustK[5];      /* k̂ applied, static k̂, its σ, centre k̂, centre residual */
    uint32_t robustGate;    /* ConeattRobustGate */
    uint32_t robustSource;  /* ConeattRobustSource */
    uint32_t robustBlocks;  /* static blocks committed */
    uint32_t robustCentres; /* centre estimates made */
    uint64_t statusCounts[SIM_STATUS_SLOTS]; /* per ConeattUpdate return value */
    uint64_t filledSamples; /* rejected samples replaced by the last accepted one */
    uint64_t saturatedSamples;
    int32_t firstErrorStatus; /* first non-OK ConeattStatus, or 0 */
    uint64_t firstErrorSample;
    uint32_t aborted; /* 1: run stopped early (library failed twice on one sample) */
} SimResult;

/* Runs the whole scenario: stream -> library (f32 or f64) -> scored against the truth at every
 * attitude update (the attitude's sampleIndex tells which sample time it belongs to). A sample the
 * library rejects is counted and replaced by the last accepted sample, so the sample count stays
 * aligned with the truth; if that fails too, the run stops (aborted = 1, SIM_ERR_LIBRARY). The
 * callback (optional) sees the initial attitude (sample 0) and every update. */
SimStatus SimRun(const SimConfig *cfg, SimUpdateFn onUpdate, void *ctx, SimResult *result);

#endif /* SIM_SCENARIO_H */
