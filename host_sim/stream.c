/*
 * stream.c — the sample stream: truth at each sample time, measured by the gyro model; with a gyro
 * bandwidth, the true rates at the oversampled times in between feed the gyro's filter
 * (see scenario.h and gyro_model.h).
 */
#include <math.h>

#include "sim_internal.h"

/* Feeds the filter the true rates at t = (n + j/M)/fs for j = 1..M−1 (the sample n+1 itself, j = M,
 * is pushed by the caller with the sample's own truth). Times as n·M + j over M·fs, double-double
 * inside the truth. */
const char *SimStatusName(SimStatus status)
{
    switch (status) {
    case SIM_OK: return "ok";
    case SIM_ERR_NULL_POINTER: return "null_pointer";
    case SIM_END: return "end";
    case SIM_ERR_SETUP: return "setup";
    case SIM_ERR_TRUTH: return "truth";
    case SIM_ERR_GYRO: return "gyro";
    case SIM_ERR_LIBRARY: return "library";
    case SIM_ERR_CALLBACK: return "callback";
    default: return "unknown_status";
    }
}

static SimStatus pushBetween(SimStream *stream, uint64_t n)
{
    const uint32_t m = stream->oversample;
    const double fo = stream->rateHz * (double)m;
    uint32_t j;
    for (j = 1u; j < m; ++j) {
        const double k = (double)n * (double)m + (double)j; /* exact: far below 2^53 */
        const double tHi = k / fo;
        const double tLo = -fma(tHi, fo, -k) / fo; /* k/fo − tHi */
        ConeattVector3_f64 w;
        if (TruthBodyRatesAt(&stream->truth, tHi, tLo, &w) != TRUTH_OK) {
            return SIM_ERR_TRUTH;
        }
        if (GyroModelFilterPush(&stream->gyro, &w) != GYRO_OK) {
            return SIM_ERR_GYRO;
        }
    }
    return SIM_OK;
}

/* The pre-roll: the filter runs over the (static) motion before t = 0, ending one oversampled step
 * before t = 0 (sample 0 pushes itself), so its state at t = 0 is settled. */
static SimStatus preroll(SimStream *stream, double bandwidthHz)
{
    const double fo = stream->rateHz * (double)stream->oversample;
    const double zetaOmega = 0.70710678118654752 * 6.28318530717958647692 * bandwidthHz;
    const double steps = ceil(GYRO_PREROLL_TIME_CONSTANTS / zetaOmega * fo);
    uint64_t i;
    uint64_t n;
    if (!(steps >= 1.0) || (steps > 1.0e9)) {
        return SIM_ERR_SETUP;
    }
    n = (uint64_t)steps;
    for (i = n; i >= 1u; --i) {
        const double k = (double)i;
        const double tHi = -k / fo;
        const double tLo = fma(tHi, -fo, -k) / fo; /* −k/fo − tHi */
        ConeattVector3_f64 w;
        GyroStatus gs;
        if (TruthBodyRatesAt(&stream->truth, tHi, tLo, &w) != TRUTH_OK) {
            return SIM_ERR_TRUTH;
        }
        gs = (i == n) ? GyroModelFilterSettle(&stream->gyro, &w)
                      : GyroModelFilterPush(&stream->gyro, &w);
        if (gs != GYRO_OK) {
            return SIM_ERR_GYRO;
        }
    }
    return SIM_OK;
}

SimStatus SimStreamInitialise(SimStream *stream, const SimConfig *cfg)
{
    GyroModelConfig gc;
    if ((stream == NULL) || (cfg == NULL)) {
        return SIM_ERR_NULL_POINTER;
    }
    if (TruthInitialise(&stream->truth, &cfg->motion) != TRUTH_OK) {
        return SIM_ERR_SETUP;
    }
    SimGyroConfigFrom(cfg, &gc);
    if (GyroModelInitialise(&stream->gyro, &gc, cfg->seed) != GYRO_OK) {
        return SIM_ERR_SETUP;
    }
    stream->rateHz = cfg->rateHz;
    stream->next = 0u;
    stream->count = SimSampleCount(cfg);
    stream->oversample = stream->gyro.oversample;
    if (stream->count == 0u) {
        return SIM_ERR_SETUP;
    }
    if (stream->gyro.filtered != 0u) {
        const SimStatus st = preroll(stream, cfg->bandwidthHz);
        if (st != SIM_OK) {
            return st;
        }
    }
    return SIM_OK;
}

SimStatus SimStreamNext(SimStream *stream, uint64_t *index, TruthState *truth, GyroSample *sample)
{
    if ((stream == NULL) || (index == NULL) || (truth == NULL) || (sample == NULL)) {
        return SIM_ERR_NULL_POINTER;
    }
    if (stream->next >= stream->count) {
        return SIM_END;
    }
    if (TruthAtSampleNear(&stream->truth, stream->next, stream->rateHz,
                          (stream->next > 0u) ? &stream->last : NULL, truth) != TRUTH_OK) {
        return SIM_ERR_TRUTH;
    }
    if (stream->gyro.filtered != 0u) {
        if (stream->next > 0u) {
            const SimStatus st = pushBetween(stream, stream->next - 1u);
            if (st != SIM_OK) {
                return st;
            }
        }
        if (GyroModelFilterPush(&stream->gyro, &truth->bodyRates) != GYRO_OK) {
            return SIM_ERR_GYRO;
        }
    }
    if (GyroModelMeasure(&stream->gyro, &truth->bodyRates, sample) != GYRO_OK) {
        return SIM_ERR_GYRO;
    }
    stream->last = *truth;
    *index = stream->next;
    stream->next += 1u;
    return SIM_OK;
}
