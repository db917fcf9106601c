/*
 * sim_main.c — coneatt-sim: runs one scenario through the coneatt library against the truth and
 * reports the attitude errors (stdout summary, optional JSON and CSV). `coneatt-sim --help`.
 *
 * Output files are checked and opened (as temporary files in their directory) before the run,
 * and renamed over their names only when complete: a failed run or write leaves an existing file
 * as it was. An existing file is replaced only with --force.
 */
#define _POSIX_C_SOURCE 200809L /* open, fdopen, fsync, link, stat: host program only */

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <sys/stat.h>
#include <unistd.h>

#include "coneatt.h"
#include "scenario.h"

#define PROG         "coneatt-sim"
#define CSV_MAX_ROWS 5000u
#define PATH_LEN     1024u

typedef struct {
    char jsonPath[PATH_LEN];
    char csvPath[PATH_LEN];
    uint32_t haveJson;
    uint32_t haveCsv;
    uint32_t force;
    uint32_t haveForce;
} MainFlags;

/* One output written atomically: FILE on a temporary file beside the target. */
typedef struct {
    const char *path;
    char tmp[PATH_LEN + 64u];
    FILE *f;
} OutFile;

typedef struct {
    FILE *f;
    uint64_t stride;    /* write every stride-th record */
    uint64_t seen;      /* records seen */
    uint32_t lastIndex; /* sample index of the run's last attitude */
    uint32_t ioError;
} CsvSink;

static int takePath(char *dst, const char *flag, const char *value, char *err, size_t errLen)
{
    size_t n;
    if (value == NULL) {
        (void)snprintf(err, errLen, "%s needs a file name", flag);
        return -1;
    }
    n = strlen(value);
    if ((n == 0u) || (n >= PATH_LEN)) {
        (void)snprintf(err, errLen, "%s: file name empty or longer than %u", flag,
                       (unsigned)(PATH_LEN - 1u));
        return -1;
    }
    memcpy(dst, value, n + 1u);
    return 0;
}

static int extraFlag(void *ctx, const char *flag, const char *value, char *err, size_t errLen)
{
    MainFlags *m = (MainFlags *)ctx;
    if (strcmp(flag, "--json") == 0) {
        if (m->haveJson != 0u) {
            (void)snprintf(err, errLen, "--json given twice");
            return -1;
        }
        m->haveJson = 1u;
        return (takePath(m->jsonPath, flag, value, err, errLen) == 0) ? 1 : -1;
    }
    if (strcmp(flag, "--csv") == 0) {
        if (m->haveCsv != 0u) {
            (void)snprintf(err, errLen, "--csv given twice");
            return -1;
        }
        m->haveCsv = 1u;
        return (takePath(m->csvPath, flag, value, err, errLen) == 0) ? 1 : -1;
    }
    if (strcmp(flag, "--force") == 0) {
        if (m->haveForce != 0u) {
            (void)snprintf(err, errLen, "--force given twice");
            return -1;
        }
        if ((value != NULL) && ((strcmp(value, "yes") == 0) || (strcmp(value, "1") == 0))) {
            m->force = 1u;
        } else if ((value == NULL) || ((strcmp(value, "no") != 0) && (strcmp(value, "0") != 0))) {
            (void)snprintf(err, errLen, "--force: '%s' is not yes/1 or no/0",
                           (value != NULL) ? value : "");
            return -1;
        }
        m->haveForce = 1u;
        return 1;
    }
    return 0;
}

/* The directory part of path ("." if none) into dir; the base name's offset in path. */
static size_t splitPath(const char *path, char *dir, size_t dirLen)
{
    const char *slash = strrchr(path, '/');
    size_t n;
    if (slash == NULL) {
        (void)snprintf(dir, dirLen, ".");
        return 0u;
    }
    n = (size_t)(slash - path);
    if (n == 0u) {
        n = 1u; /* "/x" */
    }
    if (n >= dirLen) {
        n = dirLen - 1u;
    }
    memcpy(dir, path, n);
    dir[n] = '\0';
    return (size_t)(slash - path) + 1u;
}

/* Nonzero when the two names are one file (same directory by device+inode, same base name). */
static int sameTarget(const char *a, const char *b)
{
    char da[PATH_LEN];
    char db[PATH_LEN];
    struct stat sa;
    struct stat sb;
    const size_t ba = splitPath(a, da, sizeof da);
    const size_t bb = splitPath(b, db, sizeof db);
    if (strcmp(a, b) == 0) {
        return 1;
    }
    if (strcmp(a + ba, b + bb) != 0) {
        return 0;
    }
    if ((stat(da, &sa) != 0) || (stat(db, &sb) != 0)) {
        return 0;
    }
    return ((sa.st_dev == sb.st_dev) && (sa.st_ino == sb.st_ino)) ? 1 : 0;
}

/* Checks the target and opens its temporary file; 0, or -1 with the reason in err. */
static int outOpen(OutFile *o, const char *flag, const char *path, uint32_t force, char *err,
                   size_t errLen)
{
    struct stat st;
    char dir[PATH_LEN];
    const size_t base = splitPath(path, dir, sizeof dir);
    int fd;
    o->path = path;
    o->f = NULL;
    o->tmp[0] = '\0';
    if (path[base] == '\0') {
        (void)snprintf(err, errLen, "%s %s: not a file name", flag, path);
        return -1;
    }
    if (stat(path, &st) == 0) {
        if (S_ISDIR(st.st_mode)) {
            (void)snprintf(err, errLen, "%s %s: is a directory", flag, path);
            return -1;
        }
        if (!S_ISREG(st.st_mode)) {
            (void)snprintf(err, errLen, "%s %s: not a regular file", flag, path);
            return -1;
        }
        if (force == 0u) {
            (void)snprintf(err, errLen, "%s %s exists (give --force to replace it)", flag, path);
            return -1;
        }
    }
    (void)snprintf(o->tmp, sizeof o->tmp, "%s/.%s.%ld.tmp", dir, path + base, (long)getpid());
    fd = open(o->tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
    if (fd < 0) {
        (void)snprintf(err, errLen, "cannot write %s: %s", path, strerror(errno));
        o->tmp[0] = '\0';
        return -1;
    }
    o->f = fdopen(fd, "w");
    if (o->f == NULL) {
        (void)snprintf(err, errLen, "cannot write %s: %s", path, strerror(errno));
        (void)close(fd);
        (void)unlink(o->tmp);
        o->tmp[0] = '\0';
        return -1;
    }
    return 0;
}

static void outAbort(OutFile *o)
{
    if (o->f != NULL) {
        (void)fclose(o->f);
        o->f = NULL;
    }
    if (o->tmp[0] != '\0') {
        (void)unlink(o->tmp);
        o->tmp[0] = '\0';
    }
}

/* Flushes, syncs and renames the temporary file over the target; 0 or -1 (reason in err). */
static int outCommit(OutFile *o, uint32_t force, char *err, size_t errLen)
{
    int e = 0;
    if ((fflush(o->f) != 0) || (ferror(o->f) != 0)) {
        e = (errno != 0) ? errno : EIO;
    } else if (fsync(fileno(o->f)) != 0) {
        e = errno;
    }
    if (fclose(o->f) != 0) {
        if (e == 0) {
            e = errno;
        }
    }
    o->f = NULL;
    if (e == 0) {
        if (force != 0u) {
            if (rename(o->tmp, o->path) != 0) {
                e = errno;
            }
        } else if (link(o->tmp, o->path) != 0) { /* never replaces a file that appeared */
            e = errno;
        }
    }
    if (e != 0) {
        (void)snprintf(err, errLen, "cannot write %s: %s (an existing file is left as it was)",
                       o->path, strerror(e));
        outAbort(o);
        return -1;
    }
    if (force == 0u) {
        (void)unlink(o->tmp);
    }
    o->tmp[0] = '\0';
    return 0;
}

static void printHelp(void)
{
    uint32_t i;
    (void)printf(
        "usage: " PROG " [flags]\n"
        "Simulates a spinning body in (static or dynamic) coning, measures it with a modelled\n"
        "triaxial gyro, runs the coneatt cone-attitude library (RK4 + optional radial-gyro roll\n"
        "correction, Zhang, Li, Yu, J. Computers 31(5) 2020) and reports its attitude error.\n\n"
        "flags (every flag takes one value: --flag VALUE or --flag=VALUE; each at most once):\n");
    SimPrintFlagsHelp(stdout);
    (void)printf("  %-34s write results and every setting used as JSON\n"
                 "  %-34s write the time series (t, truth/estimate/error of d1 d2 d3, attitude\n"
                 "  %-34s and roll error, deg),\n"
                 "  %-34s decimated to at most %u rows\n"
                 "  %-34s replace existing --json/--csv files (without it they are refused);\n"
                 "  %-34s outputs are checked before the run and written atomically\n"
                 "  %-34s this text\n\n",
                 "--json FILE", "--csv FILE", "", "", (unsigned)CSV_MAX_ROWS, "--force yes|no", "",
                 "--help");
    (void)printf(
        "precedence: defaults < --scenario preset < any other explicit flag, wherever it stands "
        "on\n"
        "  the line (so --scenario S9 --seed 7 and --seed 7 --scenario S9 are the same run).\n"
        "  --paper-reading is applied to the preset's 'proportional error' before anything else.\n"
        "  --scale sets k on the three axes; --scale-x/-y/-z then override one axis.\n\n"
        "errors: estimate minus truth, evaluated at every attitude update (the library advances\n"
        "  every second sample; the attitude's sample index gives its time). Precession d1 and\n"
        "  spin d3 are compared as TOTAL angles, revolutions included (an uncorrected spin error\n"
        "  reaches 861 deg in the paper's Table 6), and reported as the true total difference;\n"
        "  the JSON also gives the final errors wrapped to (-180, 180]. Nutation d2 is compared\n"
        "  directly. max_signed = the signed error of largest magnitude (as the paper's "
        "tables).\n\n"
        "defaults chosen here (the paper states no sample rate and no noise level):\n"
        "  fs = %g Hz (noise-free results are the same from 50 Hz to 4 kHz). ARW N = %g "
        "deg/sqrt(s)\n"
        "  (per-sample sigma = N sqrt(fs) = %.4g deg/s at %g Hz): in the pure-noise runs S1-S4\n"
        "  every maximum scales with N; a least-squares fit of log(ours/paper) over the 12\n"
        "  entries of Table 2 (our maxima averaged over 30 seeds) gives 5.1e-4, rounded to 5e-4.\n"
        "  Seed %llu, the same for every scenario (\"the same Gaussian white noise\").\n\n"
        "scenarios: S* are the paper's (alpha = 5 deg, coning 180 deg/s, 60 s, noise on; scale\n"
        "  error on all axes; they set their correction). F* are the flight envelope: physics\n"
        "  only, the correction stays yours (default none); unless the line says otherwise\n"
        "  f32, ARW 7e-4 deg/sqrt(s) on every axis, coning 180 deg/s, alpha 5 deg, k_x = 1e-4\n"
        "  (x only), 60 s:\n",
        SIM_DEFAULT_RATE_HZ, SIM_DEFAULT_ARW_DPS_RTHZ,
        SIM_DEFAULT_ARW_DPS_RTHZ * sqrt(SIM_DEFAULT_RATE_HZ), SIM_DEFAULT_RATE_HZ,
        (unsigned long long)SIM_DEFAULT_SEED);
    for (i = 0u; i < SimScenarioCount(); ++i) {
        (void)printf("  %-5s %s\n", SimScenarioName(i), SimScenarioDescription(i));
    }
    (void)printf(
        "  The stated 'proportional error (%%)' becomes k by --paper-reading: fraction (default,\n"
        "  k = 0.001 for '0.001 %%': reproduces Tables 4 and 6) or percent (k = 1e-5).\n\n"
        "truth: static cone -> body rates by the closed form of eq. (2); dynamic cone (any ramp "
        "or\n"
        "  ripple) -> eq. (3) through the library. Truth angles in whole turns + fraction,\n"
        "  double-double time: < 1e-15 rad at any run length. With --axis-rate-dps the body\n"
        "  attitude is Ry(theta) C_cone and the truth angles are the library's cone angles of "
        "that\n"
        "  rotation relative to the launch frame (d2 seen from the launch frame passes near 0\n"
        "  when theta reaches alpha: the d1/d3 split is ill-conditioned there).\n"
        "scores: besides the d1/d2/d3 errors, the attitude error = the angle of the rotation\n"
        "  E = C_true^T C_est between the true and the estimated body (C = Rx(d1) Rz(d2)\n"
        "  Rx(d3 - d1), derived from eq. (3)), in [0, 180] deg, and the roll error = the twist of\n"
        "  E about the body x axis, followed continuously (a total that can exceed 180 deg).\n"
        "  JSON: max_attitude_err_deg, max_roll_err_deg (of |roll|), final_attitude_err_deg,\n"
        "  final_roll_err_deg (signed).\n"
        "exit status: 0 ok, 1 run failed (library refused settings or samples, I/O error),\n"
        "  2 bad command line.\n");
}

static int csvCallback(void *ctx, const SimUpdateRecord *rec)
{
    CsvSink *s = (CsvSink *)ctx;
    int n;
    const uint64_t k = s->seen;
    s->seen += 1u;
    if (s->f == NULL) {
        return 0;
    }
    if (((k % s->stride) != 0u) && (rec->sampleIndex != s->lastIndex)) {
        return 0;
    }
    n = fprintf(s->f, "%.9g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.9g,%.9g,%.9g,%.9g,%.9g\n",
                rec->tS, rec->truthDeg[0], rec->truthDeg[1], rec->truthDeg[2], rec->estDeg[0],
                rec->estDeg[1], rec->estDeg[2], rec->errDeg[0], rec->errDeg[1], rec->errDeg[2],
                rec->attitudeErrDeg, rec->rollErrDeg);
    if (n < 0) {
        s->ioError = 1u;
        return 1;
    }
    return 0;
}

static uint64_t nonOkCount(const SimResult *r)
{
    uint64_t n = 0u;
    uint32_t i;
    for (i = 1u; i < SIM_STATUS_SLOTS; ++i) {
        n += r->statusCounts[i];
    }
    return n;
}

/* JSON number, or null when not finite. */
static void jnum(FILE *f, double v)
{
    if (isfinite(v)) {
        (void)fprintf(f, "%.17g", v);
    } else {
        (void)fputs("null", f);
    }
}

static void jtriple(FILE *f, const char *key, const double v[3], const char *n0, const char *n1,
                    const char *n2, const char *tail)
{
    (void)fprintf(f, "  \"%s\": {\"%s\": ", key, n0);
    jnum(f, v[0]);
    (void)fprintf(f, ", \"%s\": ", n1);
    jnum(f, v[1]);
    (void)fprintf(f, ", \"%s\": ", n2);
    jnum(f, v[2]);
    (void)fprintf(f, "}%s\n", tail);
}

static void writeJson(FILE *f, const SimConfig *cfg, const SimResult *r, SimStatus runStatus)
{
    static const char *const STATUS_NAMES[SIM_STATUS_SLOTS] = { "ok",
                                                                "null_pointer",
                                                                "not_initialised",
                                                                "invalid_settings",
                                                                "non_finite_input",
                                                                "singular_nutation",
                                                                "input_range",
                                                                "other" };
    uint32_t i;
    uint32_t first = 1u;
    TruthModel tm;
    const char *truthModel = "eq3_dynamic";
    const char *statusName;
    if ((TruthInit(&tm, &cfg->motion) == TRUTH_OK) && (TruthIsStatic(&tm) != 0u)) {
        truthModel = "eq2_static";
    }
    statusName = (r->firstErrorStatus != 0) ? ConeattStatusName((ConeattStatus)r->firstErrorStatus)
                                            : ConeattStatusName(CONEATT_OK);
    (void)fprintf(f, "{\n  \"program\": \"" PROG "\",\n");
    (void)fprintf(f, "  \"scenario\": \"%s\",\n  \"paper_table\": \"%s\",\n", cfg->scenario,
                  cfg->paperTable);
    (void)fprintf(f, "  \"settings\": {\n");
    (void)fprintf(f, "    \"spin_dps\": ");
    jnum(f, cfg->motion.spinDps);
    (void)fprintf(f, ",\n    \"coning_dps\": ");
    jnum(f, cfg->motion.coningDps);
    (void)fprintf(f, ",\n    \"alpha_deg\": ");
    jnum(f, cfg->motion.alpha0Deg);
    (void)fprintf(f, ",\n    \"alpha_rate_dps\": ");
    jnum(f, cfg->motion.alphaRateDps);
    (void)fprintf(f, ",\n    \"coning_accel_dps2\": ");
    jnum(f, cfg->motion.coningAccelDps2);
    (void)fprintf(f, ",\n    \"spin_accel_dps2\": ");
    jnum(f, cfg->motion.spinAccelDps2);
    (void)fprintf(f, ",\n    \"ripple_deg\": ");
    jnum(f, cfg->motion.rippleDeg);
    (void)fprintf(f, ",\n    \"ripple_hz\": ");
    jnum(f, cfg->motion.rippleHz);
    (void)fprintf(f, ",\n    \"ripple_phase_deg\": ");
    jnum(f, cfg->motion.ripplePhaseDeg);
    (void)fprintf(f, ",\n    \"precession0_deg\": ");
    jnum(f, cfg->motion.precession0Deg);
    (void)fprintf(f, ",\n    \"spin0_deg\": ");
    jnum(f, cfg->motion.spin0Deg);
    (void)fprintf(f, ",\n    \"rate_hz\": ");
    jnum(f, cfg->rateHz);
    (void)fprintf(f, ",\n    \"duration_s\": ");
    jnum(f, cfg->durationS);
    (void)fprintf(f, ",\n    \"scale\": {\"x\": ");
    jnum(f, cfg->scale[0]);
    (void)fprintf(f, ", \"y\": ");
    jnum(f, cfg->scale[1]);
    (void)fprintf(f, ", \"z\": ");
    jnum(f, cfg->scale[2]);
    (void)fprintf(f, "},\n    \"paper_stated_proportional_error\": ");
    jnum(f, cfg->paperStatedError);
    (void)fprintf(f, ",\n    \"scale_from_paper\": %s",
                  (cfg->scaleFromPaper != 0u) ? "true" : "false");
    (void)fprintf(f, ",\n    \"paper_reading\": \"%s\"", SimReadingName(cfg->reading));
    (void)fprintf(f, ",\n    \"arw_dps_rthz\": ");
    jnum(f, cfg->arwDpsRtHz);
    (void)fprintf(f, ",\n    \"noise_sigma_dps\": ");
    jnum(f, GyroNoiseSigmaDps(cfg->arwDpsRtHz, cfg->rateHz));
    (void)fprintf(f, ",\n    \"bias_dps\": {\"x\": ");
    jnum(f, cfg->biasDps[0]);
    (void)fprintf(f, ", \"y\": ");
    jnum(f, cfg->biasDps[1]);
    (void)fprintf(f, ", \"z\": ");
    jnum(f, cfg->biasDps[2]);
    (void)fprintf(f, "},\n    \"saturation_dps\": ");
    jnum(f, cfg->saturationDps);
    (void)fprintf(f, ",\n    \"saturation_x_dps\": ");
    jnum(f, SimSaturationAxisDps(cfg, 0u));
    (void)fprintf(f, ",\n    \"saturation_r_dps\": ");
    jnum(f, SimSaturationAxisDps(cfg, 1u));
    (void)fprintf(f, ",\n    \"quant_dps\": ");
    jnum(f, cfg->quantDps);
    (void)fprintf(f, ",\n    \"rrw_dps_rts\": ");
    jnum(f, cfg->rrwDpsRtS);
    (void)fprintf(f, ",\n    \"misalign_deg\": {\"x\": ");
    jnum(f, cfg->misalignDeg[0]);
    (void)fprintf(f, ", \"y\": ");
    jnum(f, cfg->misalignDeg[1]);
    (void)fprintf(f, ", \"z\": ");
    jnum(f, cfg->misalignDeg[2]);
    (void)fprintf(f, "},\n    \"bandwidth_hz\": ");
    jnum(f, cfg->bandwidthHz);
    (void)fprintf(f, ",\n    \"oversample\": %lu",
                  (unsigned long)GyroOversampleFactor(cfg->bandwidthHz, cfg->rateHz));
    (void)fprintf(f, ",\n    \"axis_rate_dps\": ");
    jnum(f, cfg->motion.axisRateDps);
    (void)fprintf(f, ",\n    \"dynamic_start_s\": ");
    jnum(f, cfg->motion.dynamicStartS);
    (void)fprintf(f, ",\n    \"seed\": %llu", (unsigned long long)cfg->seed);
    (void)fprintf(f, ",\n    \"correction\": \"%s\"", SimCorrectionName(cfg->correction));
    (void)fprintf(f, ",\n    \"prefilter\": \"%s\"", (cfg->prefilter != 0u) ? "on" : "off");
    (void)fprintf(f, ",\n    \"assumed_bandwidth_hz\": ");
    jnum(f, (cfg->assumedBandwidthHz < 0.0) ? cfg->bandwidthHz : cfg->assumedBandwidthHz);
    (void)fprintf(f, ",\n    \"rest_bias_error_dps\": ");
    jnum(f, cfg->restBiasErrorDps);
    (void)fprintf(f, ",\n    \"prefilter_warmup_s\": ");
    jnum(f, cfg->prefilterWarmupS);
    (void)fprintf(f, ",\n    \"precision\": \"%s\"", SimPrecisionName(cfg->precision));
    (void)fprintf(f, ",\n    \"truth_model\": \"%s\"", truthModel);
    (void)fprintf(
        f,
        ",\n    \"noise_choice\": \"the paper gives no sample rate or noise: default fs = %g "
        "Hz; default ARW %g deg/sqrt(s) from a least-squares fit of log(ours/paper) over "
        "Table 2 (S1-S4, 30-seed means)\"",
        SIM_DEFAULT_RATE_HZ, SIM_DEFAULT_ARW_DPS_RTHZ);
    (void)fprintf(f, "\n  },\n");
    (void)fprintf(f, "  \"samples\": %llu,\n  \"updates\": %llu,\n  \"final_time_s\": ",
                  (unsigned long long)r->samples, (unsigned long long)r->updates);
    jnum(f, r->finalTimeS);
    (void)fprintf(f, ",\n  \"error_convention\": \"estimate minus truth (deg); precession and spin "
                     "as total angles, revolutions included\",\n");
    jtriple(f, "max_abs_err_deg", r->maxAbsErrDeg, "precession", "nutation", "spin", ",");
    jtriple(f, "max_signed_err_deg", r->maxSignedErrDeg, "precession", "nutation", "spin", ",");
    jtriple(f, "max_abs_err_time_s", r->maxAbsErrTimeS, "precession", "nutation", "spin", ",");
    jtriple(f, "final_err_deg", r->finalErrDeg, "precession", "nutation", "spin", ",");
    jtriple(f, "final_wrapped_err_deg", r->finalWrappedErrDeg, "precession", "nutation", "spin",
            ",");
    (void)fprintf(f,
                  "  \"attitude_error_convention\": \"E = C_true^T C_est (body frame, C = "
                  "Rx(d1) Rz(d2) Rx(d3 - d1)); attitude error = angle of E in [0, 180] deg; roll "
                  "error = twist of E about body x, followed continuously (a total, can exceed "
                  "180 deg)\",\n");
    (void)fprintf(f, "  \"max_attitude_err_deg\": ");
    jnum(f, r->maxAttitudeErrDeg);
    (void)fprintf(f, ",\n  \"max_roll_err_deg\": ");
    jnum(f, r->maxRollErrDeg);
    (void)fprintf(f, ",\n  \"final_attitude_err_deg\": ");
    jnum(f, r->finalAttitudeErrDeg);
    (void)fprintf(f, ",\n  \"final_roll_err_deg\": ");
    jnum(f, r->finalRollErrDeg);
    (void)fprintf(f, ",\n  \"roll_correction_deg\": ");
    jnum(f, r->rollCorrectionDeg);
    (void)fprintf(f, ",\n  \"correction_skips\": %lu,\n", (unsigned long)r->correctionSkips);
    if (r->robustValid != 0u) {
        static const char *const GATES[4] = { "warmup", "open", "closed", "refused" };
        static const char *const SOURCES[4] = { "none", "static", "centre", "frozen" };
        (void)fprintf(f, "  \"robust\": {\"k_applied\": ");
        jnum(f, r->robustK[0]);
        (void)fprintf(f, ", \"k_static\": ");
        jnum(f, r->robustK[1]);
        (void)fprintf(f, ", \"k_static_sigma\": ");
        jnum(f, r->robustK[2]);
        (void)fprintf(f, ", \"k_centre\": ");
        jnum(f, r->robustK[3]);
        (void)fprintf(f, ", \"centre_residual\": ");
        jnum(f, r->robustK[4]);
        (void)fprintf(
            f, ", \"gate\": \"%s\", \"source\": \"%s\", \"blocks\": %lu, \"centres\": %lu},\n",
            GATES[r->robustGate & 3u], SOURCES[r->robustSource & 3u],
            (unsigned long)r->robustBlocks, (unsigned long)r->robustCentres);
    }
    (void)fprintf(f, "  \"status\": {\"name\": \"%s\", \"run\": \"%s\", \"counts\": {", statusName,
                  (runStatus == SIM_OK) ? "ok" : "failed");
    for (i = 0u; i < SIM_STATUS_SLOTS; ++i) {
        if ((r->statusCounts[i] != 0u) || (i == 0u)) {
            (void)fprintf(f, "%s\"%s\": %llu", (first != 0u) ? "" : ", ", STATUS_NAMES[i],
                          (unsigned long long)r->statusCounts[i]);
            first = 0u;
        }
    }
    (void)fprintf(
        f, "}, \"non_ok\": %llu, \"first_error_sample\": ", (unsigned long long)nonOkCount(r));
    if (r->firstErrorStatus != 0) {
        (void)fprintf(f, "%llu", (unsigned long long)r->firstErrorSample);
    } else {
        (void)fputs("null", f);
    }
    (void)fprintf(f,
                  ", \"filled_samples\": %llu, \"saturated_samples\": %llu, \"aborted\": %s}\n}\n",
                  (unsigned long long)r->filledSamples, (unsigned long long)r->saturatedSamples,
                  (r->aborted != 0u) ? "true" : "false");
}

int main(int argc, char **argv)
{
    static SimConfig cfg;
    static MainFlags mf;
    SimResult res;
    CsvSink sink;
    OutFile jsonOut;
    OutFile csvOut;
    SimStatus st;
    SimArgsResult ar;
    char err[256];
    uint64_t count;
    uint64_t records;
    int exitCode = 0;

    SimConfigDefault(&cfg);
    memset(&mf, 0, sizeof mf);
    ar = SimParseArgs(argc, argv, &cfg, extraFlag, &mf, err, sizeof err);
    if (ar == SIM_ARGS_HELP) {
        printHelp();
        return 0;
    }
    if (ar != SIM_ARGS_OK) {
        (void)fprintf(stderr, PROG ": %s\n", err);
        return 2;
    }

    memset(&sink, 0, sizeof sink);
    memset(&jsonOut, 0, sizeof jsonOut);
    memset(&csvOut, 0, sizeof csvOut);
    count = SimSampleCount(&cfg);
    records = (count - 1u) / 2u + 1u; /* initial attitude + one per RK4 step */
    sink.stride = (records + (CSV_MAX_ROWS - 1u) - 1u) / (CSV_MAX_ROWS - 1u);
    if (sink.stride == 0u) {
        sink.stride = 1u;
    }
    sink.lastIndex = (uint32_t)(2u * ((count - 1u) / 2u));
    /* every output is checked and opened before the run (a bad path costs nothing) */
    if ((mf.haveJson != 0u) && (mf.haveCsv != 0u) && (sameTarget(mf.jsonPath, mf.csvPath) != 0)) {
        (void)fprintf(stderr, PROG ": --json and --csv name the same file %s\n", mf.jsonPath);
        return 2;
    }
    if ((mf.haveJson != 0u) &&
        (outOpen(&jsonOut, "--json", mf.jsonPath, mf.force, err, sizeof err) != 0)) {
        (void)fprintf(stderr, PROG ": %s\n", err);
        return 2;
    }
    if ((mf.haveCsv != 0u) &&
        (outOpen(&csvOut, "--csv", mf.csvPath, mf.force, err, sizeof err) != 0)) {
        (void)fprintf(stderr, PROG ": %s\n", err);
        outAbort(&jsonOut);
        return 2;
    }
    if (mf.haveCsv != 0u) {
        sink.f = csvOut.f;
        if (fprintf(sink.f, "t_s,truth_precession_deg,truth_nutation_deg,truth_spin_deg,"
                            "est_precession_deg,est_nutation_deg,est_spin_deg,"
                            "err_precession_deg,err_nutation_deg,err_spin_deg,"
                            "attitude_err_deg,roll_err_deg\n") < 0) {
            sink.ioError = 1u;
        }
    }

    st = SimRun(&cfg, csvCallback, &sink, &res);

    if (mf.haveCsv != 0u) {
        if (sink.ioError != 0u) {
            (void)fprintf(stderr,
                          PROG ": cannot write %s: %s (an existing file is left as it "
                               "was)\n",
                          mf.csvPath, strerror((errno != 0) ? errno : EIO));
            outAbort(&csvOut);
            outAbort(&jsonOut);
            return 1;
        }
        if (outCommit(&csvOut, mf.force, err, sizeof err) != 0) {
            (void)fprintf(stderr, PROG ": %s\n", err);
            outAbort(&jsonOut);
            return 1;
        }
    }
    if (st != SIM_OK) {
        (void)fprintf(stderr, PROG ": run failed (status %d%s%s)\n", (int)st,
                      (res.firstErrorStatus != 0) ? ", first library error " : "",
                      (res.firstErrorStatus != 0)
                          ? ConeattStatusName((ConeattStatus)res.firstErrorStatus)
                          : "");
        exitCode = 1;
    }
    if (mf.haveJson != 0u) {
        writeJson(jsonOut.f, &cfg, &res, st);
        if (outCommit(&jsonOut, mf.force, err, sizeof err) != 0) {
            (void)fprintf(stderr, PROG ": %s\n", err);
            exitCode = 1;
        }
    }
    (void)printf("%s: scenario %s, w0 %g deg/s, coning %g deg/s, alpha %g deg, %g s at %g Hz, "
                 "k = (%g, %g, %g), ARW %g deg/sqrt(s), seed %llu, correction %s, %s, "
                 "reading %s\n",
                 PROG, cfg.scenario, cfg.motion.spinDps, cfg.motion.coningDps, cfg.motion.alpha0Deg,
                 cfg.durationS, cfg.rateHz, cfg.scale[0], cfg.scale[1], cfg.scale[2],
                 cfg.arwDpsRtHz, (unsigned long long)cfg.seed, SimCorrectionName(cfg.correction),
                 SimPrecisionName(cfg.precision), SimReadingName(cfg.reading));
    (void)printf("  max signed error (deg): precession %.6g  nutation %.6g  spin %.6g\n",
                 res.maxSignedErrDeg[0], res.maxSignedErrDeg[1], res.maxSignedErrDeg[2]);
    (void)printf("  final error (deg) at t = %g s: precession %.6g  nutation %.6g  spin %.6g\n",
                 res.finalTimeS, res.finalErrDeg[0], res.finalErrDeg[1], res.finalErrDeg[2]);
    (void)printf("  attitude error (deg): max %.6g  final %.6g;  roll error (deg): max |.| %.6g  "
                 "final %.6g\n",
                 res.maxAttitudeErrDeg, res.finalAttitudeErrDeg, res.maxRollErrDeg,
                 res.finalRollErrDeg);
    (void)printf("  samples %llu, updates %llu, non-ok library statuses %llu, saturated %llu\n",
                 (unsigned long long)res.samples, (unsigned long long)res.updates,
                 (unsigned long long)nonOkCount(&res), (unsigned long long)res.saturatedSamples);
    if (res.robustValid != 0u) {
        static const char *const SOURCES[4] = { "none", "static", "centre", "frozen" };
        (void)printf("  robust: k fed back %.6g (%s), static %.6g (sd %.3g), centre %.6g "
                     "(residual %.3g), %lu static blocks, %lu centre estimates\n",
                     res.robustK[0], SOURCES[res.robustSource & 3u], res.robustK[1], res.robustK[2],
                     res.robustK[3], res.robustK[4], (unsigned long)res.robustBlocks,
                     (unsigned long)res.robustCentres);
    }
    return exitCode;
}
