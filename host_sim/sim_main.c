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
#include "sim_output.h"

#define CSV_MAX_ROWS 5000u

typedef struct {
    char jsonPath[PATH_LEN];
    char csvPath[PATH_LEN];
    uint32_t haveJson;
    uint32_t haveCsv;
    uint32_t force;
    uint32_t haveForce;
} MainFlags;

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
