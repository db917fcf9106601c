/*
 * sim_config.c — default settings, names, sample count and the cross-field check of a SimConfig
 * (see scenario.h).
 */
#include <math.h>
#include <string.h>

#include "sim_internal.h"

void SimConfigDefault(SimConfig *cfg)
{
    if (cfg == NULL) {
        return;
    }
    memset(cfg, 0, sizeof *cfg);
    SimCopyName(cfg->scenario, "custom");
    SimCopyName(cfg->paperTable, "");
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
    cfg->motion.axisRateDps = 0.0;
    cfg->motion.dynamicStartS = 0.0;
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
    cfg->saturationXDps = 0.0;
    cfg->saturationRDps = 0.0;
    cfg->quantDps = 0.0;
    cfg->rrwDpsRtS = 0.0;
    cfg->misalignDeg[0] = 0.0;
    cfg->misalignDeg[1] = 0.0;
    cfg->misalignDeg[2] = 0.0;
    cfg->bandwidthHz = 0.0;
    cfg->prefilter = 0u;
    cfg->assumedBandwidthHz = -1.0;
    cfg->restBiasErrorDps = 0.0;
    cfg->prefilterWarmupS = 5.0;
    cfg->seed = SIM_DEFAULT_SEED;
    cfg->correction = CONEATT_CORRECTION_NONE;
    cfg->precision = SIM_PRECISION_F32;
    cfg->reading = SIM_READING_FRACTION;
}

const char *SimPrecisionName(SimPrecision p)
{
    if (p == SIM_PRECISION_Q31) {
        return "q31";
    }
    return (p == SIM_PRECISION_F64) ? "f64" : "f32";
}

const char *SimReadingName(SimPaperReading r)
{
    return (r == SIM_READING_PERCENT) ? "percent" : "fraction";
}

/* The library's correction modes: a new mode is one line here. */
typedef struct {
    const char *name;
    ConeattCorrection mode;
} SimCorrectionEntry;

static const SimCorrectionEntry CORRECTIONS[] = {
    { "none", CONEATT_CORRECTION_NONE },
    { "paper", CONEATT_CORRECTION_PAPER },
    { "robust", CONEATT_CORRECTION_ROBUST },
};
#define CORRECTION_COUNT ((uint32_t)(sizeof CORRECTIONS / sizeof CORRECTIONS[0]))

uint32_t SimCorrectionCount(void)
{
    return CORRECTION_COUNT;
}

const char *SimCorrectionNameAt(uint32_t index)
{
    return (index < CORRECTION_COUNT) ? CORRECTIONS[index].name : NULL;
}

int SimCorrectionFromName(const char *name, ConeattCorrection *out)
{
    uint32_t i;
    if ((name == NULL) || (out == NULL)) {
        return -1;
    }
    for (i = 0u; i < CORRECTION_COUNT; ++i) {
        if (strcmp(name, CORRECTIONS[i].name) == 0) {
            *out = CORRECTIONS[i].mode;
            return 0;
        }
    }
    return -1;
}

const char *SimCorrectionName(ConeattCorrection c)
{
    uint32_t i;
    for (i = 0u; i < CORRECTION_COUNT; ++i) {
        if (CORRECTIONS[i].mode == c) {
            return CORRECTIONS[i].name;
        }
    }
    return "unknown";
}

double SimSaturationAxisDps(const SimConfig *cfg, uint32_t axis)
{
    double own;
    if ((cfg == NULL) || (axis > 2u)) {
        return 0.0;
    }
    own = (axis == 0u) ? cfg->saturationXDps : cfg->saturationRDps;
    return (own > 0.0) ? own : cfg->saturationDps;
}

void SimGyroConfigFrom(const SimConfig *cfg, GyroModelConfig *gc)
{
    uint32_t i;
    for (i = 0u; i < 3u; ++i) {
        gc->scale[i] = cfg->scale[i];
        gc->biasDps[i] = cfg->biasDps[i];
        gc->saturationDps[i] = SimSaturationAxisDps(cfg, i);
        gc->misalignDeg[i] = cfg->misalignDeg[i];
    }
    gc->arwDpsRtHz = cfg->arwDpsRtHz;
    gc->sampleRateHz = cfg->rateHz;
    gc->quantDps = cfg->quantDps;
    gc->rrwDpsRtS = cfg->rrwDpsRtS;
    gc->bandwidthHz = cfg->bandwidthHz;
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
    if (TruthInitialise(&tm, &cfg->motion) != TRUTH_OK) {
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
    if ((nMin * SIM_RAD_TO_DEG < SIM_MIN_NUTATION_DEG) ||
        (nMax * SIM_RAD_TO_DEG > SIM_MAX_NUTATION_DEG)) {
        (void)snprintf(err, errLen,
                       "nutation ranges over [%g, %g] deg during the run: must stay within "
                       "[%g, %g] deg (alpha, alpha ramp, ripple)",
                       nMin * SIM_RAD_TO_DEG, nMax * SIM_RAD_TO_DEG, SIM_MIN_NUTATION_DEG,
                       SIM_MAX_NUTATION_DEG);
        return -1;
    }
    if (cfg->motion.dynamicStartS > cfg->durationS) {
        (void)snprintf(err, errLen, "--dynamic-start-s %g is beyond the duration %g s",
                       cfg->motion.dynamicStartS, cfg->durationS);
        return -1;
    }
    if (nMax * SIM_RAD_TO_DEG +
            fabs(cfg->motion.axisRateDps) * (cfg->durationS - cfg->motion.dynamicStartS) >
        SIM_MAX_NUTATION_DEG) {
        (void)snprintf(
            err, errLen,
            "--axis-rate-dps %g turns the cone axis so far that the nutation seen from the "
            "launch frame can pass %g deg during the run",
            cfg->motion.axisRateDps, SIM_MAX_NUTATION_DEG);
        return -1;
    }
    if ((cfg->bandwidthHz != 0.0) &&
        (!(cfg->bandwidthHz >= 1.0) || !(cfg->bandwidthHz < cfg->rateHz / 2.0))) {
        (void)snprintf(err, errLen,
                       "--bandwidth-hz %g: must be 0 (no filter) or in [1, fs/2) = [1, %g) Hz",
                       cfg->bandwidthHz, cfg->rateHz / 2.0);
        return -1;
    }
    if ((cfg->assumedBandwidthHz > 0.0) &&
        (!(cfg->assumedBandwidthHz >= 1.0) || !(cfg->assumedBandwidthHz < cfg->rateHz / 2.0))) {
        (void)snprintf(err, errLen,
                       "--assumed-bandwidth-hz %g: must be -1 (the model's), 0 (none) or in [1, "
                       "fs/2) = [1, %g) Hz",
                       cfg->assumedBandwidthHz, cfg->rateHz / 2.0);
        return -1;
    }
    if ((cfg->prefilter != 0u) && (cfg->precision == SIM_PRECISION_Q31)) {
        (void)snprintf(err, errLen,
                       "--prefilter on needs --precision f32 or f64 (the "
                       "pre-processing has no q31 twin)");
        return -1;
    }
    if (!isfinite(cfg->prefilterWarmupS) || (cfg->prefilterWarmupS < 0.0) ||
        (cfg->prefilterWarmupS > 60.0)) {
        (void)snprintf(err, errLen, "--prefilter-warmup-s must be in [0, 60] s");
        return -1;
    }
    if ((cfg->prefilter == 0u) &&
        ((cfg->assumedBandwidthHz != -1.0) || (cfg->restBiasErrorDps != 0.0) ||
         (cfg->prefilterWarmupS != 5.0))) {
        (void)snprintf(err, errLen,
                       "--assumed-bandwidth-hz, --rest-bias-error-dps and "
                       "--prefilter-warmup-s need --prefilter on");
        return -1;
    }
    for (i = 0u; i < 3u; ++i) {
        if (!isfinite(cfg->misalignDeg[i]) || (fabs(cfg->misalignDeg[i]) > 5.0) ||
            !isfinite(cfg->biasDps[i]) || (fabs(cfg->biasDps[i]) > 1000.0)) {
            (void)snprintf(err, errLen,
                           "misalignment (|m| <= 5 deg) or bias (|b| <= 1000 deg/s) "
                           "out of range");
            return -1;
        }
    }
    if (!isfinite(cfg->rrwDpsRtS) || (cfg->rrwDpsRtS < 0.0) || !isfinite(cfg->saturationXDps) ||
        (cfg->saturationXDps < 0.0) || !isfinite(cfg->saturationRDps) ||
        (cfg->saturationRDps < 0.0)) {
        (void)snprintf(err, errLen, "rate random walk or saturation out of range");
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
