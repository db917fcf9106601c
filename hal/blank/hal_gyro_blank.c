/*
 * hal_gyro_blank.c — template port of hal_gyro.h: compiles anywhere, does nothing.
 * Initialisation succeeds; there is never a sample (HAL_GYRO_NO_DATA). Copy this file to start a
 * new port (e.g. hal/stm32g4: ADC longitudinal gyro + SPI radial gyro on a sampling timer).
 */
#include "hal_gyro.h"

#include <stdbool.h>
#include <stddef.h>

static bool gyroInitialised;

HalGyroStatus HalGyroInitialise(const HalGyroSettings *settings)
{
    if (settings == NULL) {
        return HAL_GYRO_ERR_NULL_POINTER;
    }
    if (!(settings->sampleRateHz > 0.0f) || !(settings->fullScaleRadps > 0.0f)) {
        return HAL_GYRO_ERR_PARAM;
    }
    gyroInitialised = true;
    return HAL_GYRO_OK;
}

HalGyroStatus HalGyroRead(HalGyroSample *sample, uint32_t timeoutMs)
{
    (void)timeoutMs;
    if (sample == NULL) {
        return HAL_GYRO_ERR_NULL_POINTER;
    }
    if (!gyroInitialised) {
        return HAL_GYRO_ERR_NOT_INITIALISED;
    }
    return HAL_GYRO_NO_DATA;
}

HalGyroStatus HalGyroGetDiagnostics(HalGyroDiagnostics *diagnostics)
{
    static const HalGyroDiagnostics none = { 0u, 0u, 0u, 0u, 0u, 0u }; /* nothing ever happens */
    if (diagnostics == NULL) {
        return HAL_GYRO_ERR_NULL_POINTER;
    }
    if (!gyroInitialised) {
        return HAL_GYRO_ERR_NOT_INITIALISED;
    }
    *diagnostics = none;
    return HAL_GYRO_OK;
}
