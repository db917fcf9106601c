/*
 * hal_settings.c — the defaults of the portable HAL settings (hal_can.h, hal_gyro.h), defined once
 * for every port (designated: a field added later defaults to 0). Port-specific settings live in
 * the port's own header (hal/linux/hal_linux.h).
 */
#include "hal_can.h"
#include "hal_gyro.h"

const HalCanSettings halCanSettingsDefault = {
    .fdEnabled = true,
    .nominalBitrate = 1000000u, /* bit/s */
    .dataBitrate = 5000000u,    /* bit/s */
    .receiveErrorFrames = true,
    .rxQueueBytes = 0u, /* OS default */
};

const HalGyroSettings halGyroSettingsDefault = {
    .sampleRateHz = 1000.0f,      /* Hz */
    .fullScaleRadps = 1745.3293f, /* rad/s: 100,000 °/s */
};
