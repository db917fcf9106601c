/*
 * main_stm32g0.c — the STM32G0B1RE image (Cortex-M0+, no FPU): the q31 twin of lib/coneatt at
 * 1 kHz on SysTick. A minimal application: the firmware's loop (firmware/app.c: gyro HAL ->
 * coneatt -> CAN frames) runs the float32 twin and there is no G0 gyro or FDCAN port yet, so this
 * image feeds the twin a static cone made with integers only (eq. 2: ωx constant, the radial
 * rates rotating at Ω - ω0) and keeps the attitude where a debugger (or a later CAN publisher)
 * reads it. What it shows: the q31 library links and runs on an FPU-less part with no float,
 * double or libm symbol in the image (`make stm32g0-check`).
 */
#include <stdint.h>

#include "coneatt.h"
#include "stm32g0_startup.h"

#define G0_CORE_CLOCK_HZ 16000000u /* HSI16 after reset (RM0444 §5.2.2), not changed here */

/* the static cone of tests/q31/q31_target.c "cone1k" (α = 5°, Ω = 180 °/s, ωx = 25.1 rad/s,
 * 1 kHz): Q20 rad/s and BAM per sample */
#define G0_WX        26367395    /* ωx, Q20 rad/s */
#define G0_AMPLITUDE 287395      /* Ω sin α, Q20 rad/s */
#define G0_DPHASE    (-15032386) /* radial phase step per sample, BAM */

/* read by the debugger: the last attitude and the count of refused samples (file scope, so they
 * keep their names in the image's symbol table) */
static volatile ConeattAttitude_q31 g0Attitude;
static volatile uint32_t g0Errors;

static ConeattVector3_q31 Sample(uint32_t k)
{
    int32_t s;
    int32_t c;
    ConeattVector3_q31 w;
    ConeattSinCos_q31(k * (uint32_t)G0_DPHASE, &s, &c);
    w.x = G0_WX;
    w.y = (int32_t)(-(((int64_t)G0_AMPLITUDE * c) / (INT64_C(1) << 30))); /* Q20·Q30 / 2^30 */
    w.z = (int32_t)(-(((int64_t)G0_AMPLITUDE * s) / (INT64_C(1) << 30)));
    return w;
}

int main(void)
{
    static ConeattState_q31 state;
    ConeattSettings_q31 settings = coneattSettingsDefault_q31;
    uint32_t k = 0u;
    uint32_t last = 0u;
    if (ConeattInitialise_q31(&state, &settings) != CONEATT_OK) {
        Stm32g0SystemReset();
    }
    Stm32g0TickStart(G0_CORE_CLOCK_HZ);
    for (;;) {
        const uint32_t now = Stm32g0Millis();
        if (now != last) {
            const ConeattVector3_q31 w = Sample(k);
            ConeattAttitude_q31 att;
            ConeattStatus status;
            last = now;
            k++;
            status = ConeattUpdate_q31(&state, &w);
            if (status == CONEATT_OK) {
                status = ConeattGetAttitude_q31(&state, &att);
            }
            if (status == CONEATT_OK) {
                g0Attitude = att;
            } else {
                g0Errors = g0Errors + 1u;
            }
        }
        __asm__ volatile("wfi");
    }
}
