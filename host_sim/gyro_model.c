/*
 * gyro_model.c — misalignment, bandwidth filter, scale factor, bias, rate random walk, white noise,
 * saturation, quantisation (see gyro_model.h).
 */
#include "gyro_model.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#define PI_D            3.14159265358979323846
#define DPS_TO_RADPS(x) ((x) * (PI_D / 180.0))
#define SQRT2_D         1.41421356237309504880

const char *GyroStatusName(GyroStatus status)
{
    switch (status) {
    case GYRO_OK: return "ok";
    case GYRO_ERR_NULL_POINTER: return "null_pointer";
    case GYRO_ERR_SETTINGS: return "settings";
    case GYRO_ERR_RNG: return "rng";
    case GYRO_ERR_INPUT: return "input";
    default: return "unknown_status";
    }
}

double GyroNoiseSigmaDps(double arwDpsRtHz, double sampleRateHz)
{
    return arwDpsRtHz * sqrt(sampleRateHz);
}

uint32_t GyroOversampleFactor(double bandwidthHz, double sampleRateHz)
{
    double m;
    if (!(bandwidthHz > 0.0) || !(sampleRateHz > 0.0)) {
        return 1u;
    }
    m = ceil(64.0 * bandwidthHz / sampleRateHz);
    if (m < (double)GYRO_MIN_OVERSAMPLE) {
        m = (double)GYRO_MIN_OVERSAMPLE;
    }
    if (m > (double)GYRO_MAX_OVERSAMPLE) {
        m = (double)GYRO_MAX_OVERSAMPLE;
    }
    return (uint32_t)m;
}

void GyroButterworthResponse(double fHz, double cutoffHz, double *gain, double *phaseRad)
{
    const double u = fHz / cutoffHz;
    const double re = 1.0 - u * u;
    const double im = SQRT2_D * u;
    /* H = 1 / (re + i im) */
    *gain = 1.0 / sqrt(re * re + im * im);
    *phaseRad = -atan2(im, re);
}

/* Bilinear transform of H(s) with the cutoff pre-warped: K = tan(π F / fo). */
static void filterDesign(GyroFilter *f, double cutoffHz, double rateHz)
{
    const double k = tan(PI_D * cutoffHz / rateHz);
    const double k2 = k * k;
    const double norm = 1.0 / (1.0 + SQRT2_D * k + k2);
    f->b0 = k2 * norm;
    f->b1 = 2.0 * f->b0;
    f->b2 = f->b0;
    f->a1 = 2.0 * (k2 - 1.0) * norm;
    f->a2 = (1.0 - SQRT2_D * k + k2) * norm;
    memset(f->z1, 0, sizeof f->z1);
    memset(f->z2, 0, sizeof f->z2);
    memset(f->y, 0, sizeof f->y);
}

static void sense(const GyroModel *model, const double w[3], double u[3])
{
    uint32_t i;
    if (model->misaligned == 0u) {
        u[0] = w[0];
        u[1] = w[1];
        u[2] = w[2];
        return;
    }
    for (i = 0u; i < 3u; ++i) {
        u[i] = model->sense[i][0] * w[0] + model->sense[i][1] * w[1] + model->sense[i][2] * w[2];
    }
}

GyroStatus GyroModelInitialise(GyroModel *model, const GyroModelConfig *config, uint64_t seed)
{
    uint32_t i;
    double m[3];
    if ((model == NULL) || (config == NULL)) {
        return GYRO_ERR_NULL_POINTER;
    }
    for (i = 0u; i < 3u; ++i) {
        if (!isfinite(config->scale[i]) || !(config->scale[i] > -1.0) ||
            !isfinite(config->biasDps[i]) || !isfinite(config->saturationDps[i]) ||
            (config->saturationDps[i] < 0.0) || !isfinite(config->misalignDeg[i]) ||
            (fabs(config->misalignDeg[i]) > 45.0)) {
            return GYRO_ERR_SETTINGS;
        }
    }
    if (!isfinite(config->arwDpsRtHz) || (config->arwDpsRtHz < 0.0) ||
        !isfinite(config->sampleRateHz) || !(config->sampleRateHz > 0.0) ||
        !isfinite(config->quantDps) || (config->quantDps < 0.0) || !isfinite(config->rrwDpsRtS) ||
        (config->rrwDpsRtS < 0.0) || !isfinite(config->bandwidthHz) ||
        (config->bandwidthHz < 0.0) || !(config->bandwidthHz < 0.5 * config->sampleRateHz)) {
        return GYRO_ERR_SETTINGS;
    }
    memset(model, 0, sizeof *model);
    for (i = 0u; i < 3u; ++i) {
        model->scale[i] = config->scale[i];
        model->biasRadps[i] = DPS_TO_RADPS(config->biasDps[i]);
        model->saturationRadps[i] = DPS_TO_RADPS(config->saturationDps[i]);
        m[i] = config->misalignDeg[i] * (PI_D / 180.0);
        if (m[i] != 0.0) {
            model->misaligned = 1u;
        }
    }
    model->sense[0][0] = cos(m[0]);
    model->sense[0][1] = sin(m[0]);
    model->sense[1][0] = sin(m[1]);
    model->sense[1][1] = cos(m[1]);
    model->sense[2][0] = sin(m[2]);
    model->sense[2][2] = cos(m[2]);
    model->sigmaRadps = DPS_TO_RADPS(GyroNoiseSigmaDps(config->arwDpsRtHz, config->sampleRateHz));
    model->quantRadps = DPS_TO_RADPS(config->quantDps);
    model->rrwStepRadps = DPS_TO_RADPS(config->rrwDpsRtS) * sqrt(1.0 / config->sampleRateHz);
    model->oversample = GyroOversampleFactor(config->bandwidthHz, config->sampleRateHz);
    if (config->bandwidthHz > 0.0) {
        model->filtered = 1u;
        filterDesign(&model->filter, config->bandwidthHz,
                     config->sampleRateHz * (double)model->oversample);
    }
    if ((SimRngSeed(&model->rng, seed) != SIM_RNG_OK) ||
        (SimRngSeed(&model->rrwRng, seed) != SIM_RNG_OK) ||
        (SimRngJump(&model->rrwRng) != SIM_RNG_OK)) {
        return GYRO_ERR_RNG;
    }
    return GYRO_OK;
}

/* w = the true rates as an array; 1 if one of them is NaN/Inf */
static uint32_t ratesOf(const ConeattVector3_f64 *trueRates, double w[3])
{
    uint32_t i;
    w[0] = trueRates->x;
    w[1] = trueRates->y;
    w[2] = trueRates->z;
    for (i = 0u; i < 3u; ++i) {
        if (!isfinite(w[i])) {
            return 1u;
        }
    }
    return 0u;
}

/* One filter step on the true rates (through the sense axes): settle = 1 sets the filter to its
 * steady state for that input, else it advances by one input sample. No-op without a filter. */
static GyroStatus filterStep(GyroModel *model, const ConeattVector3_f64 *trueRates, uint32_t settle)
{
    double w[3];
    double u[3];
    uint32_t i;
    GyroFilter *f;
    if ((model == NULL) || (trueRates == NULL)) {
        return GYRO_ERR_NULL_POINTER;
    }
    if (model->filtered == 0u) {
        return GYRO_OK;
    }
    if (ratesOf(trueRates, w) != 0u) {
        return GYRO_ERR_INPUT;
    }
    sense(model, w, u);
    f = &model->filter;
    for (i = 0u; i < 3u; ++i) {
        if (settle != 0u) {
            /* transposed direct form II at rest with input u and output u */
            f->y[i] = u[i];
            f->z1[i] = u[i] - f->b0 * u[i];
            f->z2[i] = f->b2 * u[i] - f->a2 * u[i];
        } else {
            const double y = f->b0 * u[i] + f->z1[i];
            f->z1[i] = f->b1 * u[i] - f->a1 * y + f->z2[i];
            f->z2[i] = f->b2 * u[i] - f->a2 * y;
            f->y[i] = y;
        }
    }
    return GYRO_OK;
}

GyroStatus GyroModelFilterSettle(GyroModel *model, const ConeattVector3_f64 *trueRates)
{
    return filterStep(model, trueRates, 1u);
}

GyroStatus GyroModelFilterPush(GyroModel *model, const ConeattVector3_f64 *trueRates)
{
    return filterStep(model, trueRates, 0u);
}

/* One axis after the sense/filter stage: returns the measured value, sets *clamped when the range
 * limit was hit. */
static double measureAxis(const GyroModel *model, uint32_t axis, double sensed, double normal,
                          uint32_t *clamped)
{
    double v =
        (1.0 + model->scale[axis]) * sensed + model->biasRadps[axis] + model->sigmaRadps * normal;
    const double lim = model->saturationRadps[axis];
    const double q = model->quantRadps;
    if (model->rrwStepRadps > 0.0) {
        v += model->rrwRadps[axis];
    }
    *clamped = 0u;
    if (lim > 0.0) {
        if (v > lim) {
            v = lim;
            *clamped = 1u;
        } else if (v < -lim) {
            v = -lim;
            *clamped = 1u;
        } else {
            /* in range */
        }
    }
    if (q > 0.0) {
        v = q * round(v / q);
        if (lim > 0.0) {
            if (v > lim) {
                v -= q;
            } else if (v < -lim) {
                v += q;
            } else {
                /* on the grid and in range */
            }
        }
    }
    return v;
}

GyroStatus GyroModelMeasure(GyroModel *model, const ConeattVector3_f64 *trueRates, GyroSample *out)
{
    double n[3];
    double w[3];
    double u[3];
    double m[3];
    uint32_t i;
    uint32_t flags = 0u;
    uint32_t clamped = 0u;
    if ((model == NULL) || (trueRates == NULL) || (out == NULL)) {
        return GYRO_ERR_NULL_POINTER;
    }
    if (ratesOf(trueRates, w) != 0u) {
        return GYRO_ERR_INPUT;
    }
    if (model->filtered != 0u) {
        u[0] = model->filter.y[0];
        u[1] = model->filter.y[1];
        u[2] = model->filter.y[2];
    } else {
        sense(model, w, u);
    }
    for (i = 0u; i < 3u; ++i) {
        if (SimRngNormal(&model->rng, &n[i]) != SIM_RNG_OK) {
            return GYRO_ERR_RNG;
        }
    }
    if ((model->rrwStepRadps > 0.0) && (model->measured > 0u)) {
        for (i = 0u; i < 3u; ++i) {
            double r;
            if (SimRngNormal(&model->rrwRng, &r) != SIM_RNG_OK) {
                return GYRO_ERR_RNG;
            }
            model->rrwRadps[i] += model->rrwStepRadps * r;
        }
    }
    for (i = 0u; i < 3u; ++i) {
        m[i] = measureAxis(model, i, u[i], n[i], &clamped);
        if (clamped != 0u) {
            flags |= (1u << i);
            model->saturatedAxes += 1u;
        }
    }
    if (flags != 0u) {
        model->saturatedSamples += 1u;
    }
    model->measured += 1u;
    out->rates64.x = m[0];
    out->rates64.y = m[1];
    out->rates64.z = m[2];
    out->rates32.x = (float)m[0];
    out->rates32.y = (float)m[1];
    out->rates32.z = (float)m[2];
    out->saturated = flags;
    return GYRO_OK;
}
