/*
 * sim_output.c — coneatt-sim's output files and JSON report, see sim_output.h. Output files are
 * checked and opened (as temporary files in their directory) before the run, and renamed over
 * their names only when complete: a failed run or write leaves an existing file as it was. An
 * existing file is replaced only with --force.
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
#include "sim_output.h"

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
int sameTarget(const char *a, const char *b)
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
int outOpen(OutFile *o, const char *flag, const char *path, uint32_t force, char *err,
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

void outAbort(OutFile *o)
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
int outCommit(OutFile *o, uint32_t force, char *err, size_t errLen)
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

uint64_t nonOkCount(const SimResult *r)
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

void writeJson(FILE *f, const SimConfig *cfg, const SimResult *r, SimStatus runStatus)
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
    if ((TruthInitialise(&tm, &cfg->motion) == TRUTH_OK) && (TruthIsStatic(&tm) != 0u)) {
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
