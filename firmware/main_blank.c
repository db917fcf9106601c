/*
 * main_blank.c — the firmware on the blank HAL (hal/blank): a template for a target main and a
 * link check that the portable firmware needs nothing beyond hal/include. Built for the host as
 * build/host/coneatt-fw-blank and for Cortex-M4F (QEMU mps2-an386) as
 * build/m4f/coneatt-fw-blank.elf. Runs a bounded number of steps (the blank gyro never has data),
 * finishes, and prints one line.
 */
#include <stdio.h>

#include "app.h"
#include "hal_can.h"
#include "hal_clock.h"
#include "hal_gyro.h"

#define STEPS 100u

int main(void)
{
    static App app;
    AppCounters counters;
    uint64_t now = 0u;
    uint32_t i;

    if ((HalClockInitialise() != HAL_CLOCK_OK) ||
        (HalCanOpen(0u, &halCanSettingsDefault) != HAL_CAN_OK) ||
        (HalGyroInitialise(&halGyroSettingsDefault) != HAL_GYRO_OK) ||
        (HalClockNowUs(&now) != HAL_CLOCK_OK) ||
        (AppInitialise(&app, &appSettingsDefault, now) != APP_OK)) {
        printf("coneatt-fw-blank: initialisation failed\n");
        return 1;
    }
    for (i = 0u; i < STEPS; ++i) {
        if ((HalClockNowUs(&now) != HAL_CLOCK_OK) ||
            (AppStep(&app, now + (uint64_t)i * 1000u, 0u) != APP_OK)) {
            printf("coneatt-fw-blank: step %u failed\n", (unsigned)i);
            return 1;
        }
    }
    if ((AppFinish(&app, now + (uint64_t)STEPS * 1000u) != APP_FINISHED) ||
        (AppGetCounters(&app, &counters) != APP_OK)) {
        printf("coneatt-fw-blank: finish failed\n");
        return 1;
    }
    printf("coneatt-fw-blank: ok, %u steps, %u status frames, %u attitude frames\n",
           (unsigned)STEPS, (unsigned)counters.statusFrames, (unsigned)counters.attitudeFrames);
    return 0;
}
