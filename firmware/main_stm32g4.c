/*
 * main_stm32g4.c — target main of the coneatt flight image for the STM32G474RE board
 * (build/m4f/coneatt-fw.elf, hal/stm32g4). Built, never run here: there is no board, and QEMU
 * has no STM32G4 model.
 *
 * Before main (hal/stm32g4/stm32g4_startup.c): FPU on, .data/.bss, clock tree to 170 MHz.
 * Here:
 *   1. the clock status is checked (HSE failure: CAN refuses to open, see below);
 *   2. HAL clock (TIM2), CAN (FDCAN1, 1 Mbit/s / 5 Mbit/s FD, filters for the frames the
 *      firmware consumes: Command 0x0A0 and EndOfRun 0x3F0), gyro (ADC1 + TIM6 + BMI088 at fs),
 *      then AppInitialise;
 *   3. forever: AppStep(now, gyro timeout = two sample periods). The gyro HAL is re-initialised
 *      when a CONFIGURE command changed the app's sample rate (the sampling hardware must follow
 *      the rate the library integrates with; a rate it cannot make restarts the default set-up);
 *      after an EndOfRun a new run is started.
 * Any failure during start-up is retried every STARTUP_RETRY_US; nothing runs half-initialised.
 */
#include "app.h"
#include "auth_key.h"
#include "hal_can.h"
#include "hal_clock.h"
#include "hal_gyro.h"
#include "protocol.h"
#include "stm32g4_clock.h"
#include "stm32g4_timeout.h"

#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#define STARTUP_RETRY_US 100000u /* 100 ms between start-up attempts */
#define FILTER_COUNT     3u

/* The app state is large (library state, frame queues): static, in .bss. */
static App app;

static bool StartCan(const AppSettings *settings)
{
    HalCanFilter filters[FILTER_COUNT];
    uint8_t count = 0u;
    HalCanStatus status;

    if (ProtocolExactIdFilters(PROTOCOL_KIND_BIT(PROTOCOL_FRAME_COMMAND) |
                                   PROTOCOL_KIND_BIT(PROTOCOL_FRAME_AUTH_COMMAND) |
                                   PROTOCOL_KIND_BIT(PROTOCOL_FRAME_END_OF_RUN),
                               filters, (uint8_t)FILTER_COUNT, &count) != PROTOCOL_OK) {
        return false;
    }
    status = HalCanOpen(settings->canChannel, &halCanSettingsDefault);
    if ((status != HAL_CAN_OK) && (status != HAL_CAN_ERR_ALREADY_OPEN)) {
        return false;
    }
    return HalCanSetFilters(settings->canChannel, filters, count) == HAL_CAN_OK;
}

static bool StartGyro(uint32_t sampleRateHz)
{
    HalGyroSettings gyro = halGyroSettingsDefault;
    gyro.sampleRateHz = (float)sampleRateHz;
    return HalGyroInitialise(&gyro) == HAL_GYRO_OK;
}

/* Two sample periods, at least 1 ms (ms). */
static uint32_t GyroTimeoutMs(uint32_t sampleRateHz)
{
    uint32_t rate = (sampleRateHz == 0u) ? 1u : sampleRateHz;
    return 2000u / rate + 1u;
}

static bool StartApp(uint32_t *gyroRateHz)
{
    uint64_t nowUs;
    AppSettings settings = appSettingsDefault;

    if (HalClockNowUs(&nowUs) != HAL_CLOCK_OK) {
        return false;
    }
    /* the flight key, provisioned at build time (AUTH_KEY_FILE, never in the repository) */
    settings.authEnabled = true;
    (void)memcpy(settings.authKey, coneattAuthKey, sizeof(settings.authKey));
    if (AppInitialise(&app, &settings, nowUs) != APP_OK) {
        return false;
    }
    if (!StartGyro(appSettingsDefault.sampleRateHz)) {
        return false;
    }
    *gyroRateHz = appSettingsDefault.sampleRateHz;
    return true;
}

/* Start-up, retried until it succeeds. */
static void StartUp(uint32_t *gyroRateHz)
{
    for (;;) {
        bool ok = (Stm32g4ClockGetStatus() == STM32G4_CLOCK_OK) &&
                  (HalClockInitialise() == HAL_CLOCK_OK) && StartCan(&appSettingsDefault) &&
                  StartApp(gyroRateHz);
        if (ok) {
            return;
        }
        /* HSE failure (STM32G4_CLOCK_HSE_FAILED) lands here for good: without the crystal the
         * CAN bit timing is off by up to 1 %, so the node stays off the bus rather than
         * disturb it. Other failures (sensor not answering, ...) may clear. */
        Stm32g4BusyDelayUs(STARTUP_RETRY_US);
    }
}

int main(void)
{
    uint32_t gyroRateHz = 0u;
    uint32_t appRateHz = 0u;

    StartUp(&gyroRateHz);
    for (;;) {
        uint64_t nowUs;
        AppStatus status;

        if (HalClockNowUs(&nowUs) != HAL_CLOCK_OK) {
            StartUp(&gyroRateHz);
            continue;
        }
        status = AppStep(&app, nowUs, GyroTimeoutMs(gyroRateHz));
        if (status == APP_FINISHED) {
            /* EndOfRun handled (final frames sent): begin a new run with the default set-up */
            if (!StartApp(&gyroRateHz)) {
                StartUp(&gyroRateHz);
            }
            continue;
        }
        if (status != APP_OK) {
            StartUp(&gyroRateHz);
            continue;
        }
        /* A CONFIGURE command changed the sample rate: retune the sampling hardware. */
        if ((AppGetSampleRateHz(&app, &appRateHz) == APP_OK) && (appRateHz != gyroRateHz)) {
            if (StartGyro(appRateHz)) {
                gyroRateHz = appRateHz;
            } else {
                /* A rate the sampler cannot make exactly (10^6/fs an integer, 15..2000 Hz) or a
                 * sensor failure: the library must not integrate at a rate the hardware does not
                 * sample at, so fall back to the default configuration (a visible reset). */
                StartUp(&gyroRateHz);
            }
        }
    }
}
