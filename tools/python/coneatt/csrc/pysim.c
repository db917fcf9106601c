/*
 * pysim.c — host_sim's sample stream for the Python binding (see pysim.h).
 */
#include "pysim.h"

#include <stdio.h>
#include <string.h>

#include <math.h>

#include "attitude.h"
#include "scenario.h"
#include "truth.h"

#define CPY_TWO_PI     6.28318530717958647692
#define CPY_RAD_TO_DEG (180.0 / 3.14159265358979323846)

/* x − 2π·round(x / 2π), as host_sim/run.c wraps */
static double WrapRad(double x)
{
    return x - CPY_TWO_PI * floor(x / CPY_TWO_PI + 0.5);
}

static int32_t Parse(int32_t argc, char **argv, SimConfig *cfg, char *err, size_t errLen)
{
    SimArgsResult r;
    SimConfigDefault(cfg);
    r = SimParseArgs((int)argc, argv, cfg, NULL, NULL, err, errLen);
    if (r == SIM_ARGS_HELP) {
        (void)snprintf(err, errLen, "--help is not a simulation setting");
        return -1;
    }
    return (r == SIM_ARGS_OK) ? 0 : -1;
}

int32_t CpySimInfoFromArgs(int32_t argc, char **argv, CpySimInfo *info, char *err, size_t errLen)
{
    static SimConfig cfg;
    static SimStream stream;
    TruthState t0;
    if ((info == NULL) || (err == NULL) || (errLen == 0u)) {
        return -1;
    }
    err[0] = '\0';
    if (Parse(argc, argv, &cfg, err, errLen) != 0) {
        return -1;
    }
    if (SimStreamInitialise(&stream, &cfg) != SIM_OK) {
        (void)snprintf(err, errLen, "the simulator refused these settings");
        return -1;
    }
    if (TruthAtSample(&stream.truth, 0u, cfg.rateHz, &t0) != TRUTH_OK) {
        (void)snprintf(err, errLen, "no truth at sample 0");
        return -1;
    }
    info->count = stream.count;
    info->rateHz = cfg.rateHz;
    info->correction = (int32_t)cfg.correction;
    info->precision = (int32_t)cfg.precision;
    info->initial[0] = SimTurnsToRad(&t0.precession);
    info->initial[1] = t0.nutationRad;
    info->initial[2] = SimTurnsToRad(&t0.spin);
    info->referenceNutation = t0.nutationRad;
    return 0;
}

int32_t CpySimSamples(int32_t argc, char **argv, uint64_t n, double *rates64, float *rates32,
                      double *tS, int64_t *precessionTurns, double *precessionFrac,
                      double *nutationRad, int64_t *spinTurns, double *spinFrac, char *err,
                      size_t errLen)
{
    static SimConfig cfg;
    static SimStream stream;
    uint64_t k;
    if ((err == NULL) || (errLen == 0u)) {
        return -1;
    }
    err[0] = '\0';
    if (Parse(argc, argv, &cfg, err, errLen) != 0) {
        return -1;
    }
    if (SimStreamInitialise(&stream, &cfg) != SIM_OK) {
        (void)snprintf(err, errLen, "the simulator refused these settings");
        return -1;
    }
    if (n != stream.count) {
        (void)snprintf(err, errLen, "buffer of %llu samples for a run of %llu",
                       (unsigned long long)n, (unsigned long long)stream.count);
        return -1;
    }
    for (k = 0u; k < n; ++k) {
        uint64_t index;
        TruthState truth;
        GyroSample g;
        if (SimStreamNext(&stream, &index, &truth, &g) != SIM_OK) {
            (void)snprintf(err, errLen, "the stream failed at sample %llu", (unsigned long long)k);
            return -1;
        }
        if (rates64 != NULL) {
            rates64[3u * k] = g.rates64.x;
            rates64[3u * k + 1u] = g.rates64.y;
            rates64[3u * k + 2u] = g.rates64.z;
        }
        if (rates32 != NULL) {
            rates32[3u * k] = g.rates32.x;
            rates32[3u * k + 1u] = g.rates32.y;
            rates32[3u * k + 2u] = g.rates32.z;
        }
        if (tS != NULL) {
            tS[k] = truth.tS;
        }
        if (precessionTurns != NULL) {
            precessionTurns[k] = truth.precession.turns;
        }
        if (precessionFrac != NULL) {
            precessionFrac[k] = truth.precession.frac;
        }
        if (nutationRad != NULL) {
            nutationRad[k] = truth.nutationRad;
        }
        if (spinTurns != NULL) {
            spinTurns[k] = truth.spin.turns;
        }
        if (spinFrac != NULL) {
            spinFrac[k] = truth.spin.frac;
        }
    }
    return 0;
}

int32_t CpyAttitudeErrors(uint64_t m, const double *estPrecessionRad, const double *estNutationRad,
                          const double *estSpinRad, const int64_t *truePrecessionTurns,
                          const double *truePrecessionFrac, const double *trueNutationRad,
                          const int64_t *trueSpinTurns, const double *trueSpinFrac,
                          double *attitudeErrDeg, double *rollErrDeg)
{
    uint64_t k;
    double rollTotal = 0.0;
    if ((estPrecessionRad == NULL) || (estNutationRad == NULL) || (estSpinRad == NULL) ||
        (truePrecessionTurns == NULL) || (truePrecessionFrac == NULL) ||
        (trueNutationRad == NULL) || (trueSpinTurns == NULL) || (trueSpinFrac == NULL) ||
        (attitudeErrDeg == NULL) || (rollErrDeg == NULL)) {
        return -1;
    }
    for (k = 0u; k < m; ++k) {
        TruthState t;
        SimDcm est;
        SimDcm tru;
        double angle = 0.0;
        double roll = 0.0;
        (void)memset(&t, 0, sizeof t);
        t.precession.turns = truePrecessionTurns[k];
        t.precession.frac = truePrecessionFrac[k];
        t.nutationRad = trueNutationRad[k];
        t.spin.turns = trueSpinTurns[k];
        t.spin.frac = trueSpinFrac[k];
        SimDcmFromCone(estPrecessionRad[k], estNutationRad[k],
                       WrapRad(estSpinRad[k] - estPrecessionRad[k]), &est);
        TruthDcm(&t, &tru);
        SimAttitudeError(&est, &tru, &angle, &roll);
        rollTotal += WrapRad(roll - rollTotal);
        attitudeErrDeg[k] = angle * CPY_RAD_TO_DEG;
        rollErrDeg[k] = rollTotal * CPY_RAD_TO_DEG;
    }
    return 0;
}
