/*
 * stream.c — the sample stream: truth at each sample time, measured by the gyro model
 * (see scenario.h).
 */
#include "sim_internal.h"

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
