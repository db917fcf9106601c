/*
 * bench_prefilter_target.c — `make bench` rows for the measurement pre-processing
 * (coneatt_prefilter.h) on QEMU mps2-an386 (Cortex-M4F): instructions per
 * ConeattPrefilterUpdate_f32, per configuration, and the state sizes.
 *
 * The method of tests/bench: QEMU runs the image with `-icount shift=0` (1 ns of virtual time per
 * executed instruction) and SysTick, clocked from the 25 MHz core clock of the model, counts down
 * once per 40 instructions. Each figure is the difference of two loops over the same samples, one
 * calling ConeattPrefilterUpdate_f32 through a volatile pointer, one calling an empty function of
 * the same type, divided by the number of samples; a block of 100,000 NOPs checks the scale. The
 * state is warmed (the fit ready, the radial frequency locked) before the timed loop.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>

#include "coneatt.h"
#include "coneatt_prefilter.h"

#define PB_SYST_CSR              (*(volatile uint32_t *)0xE000E010u)
#define PB_SYST_RVR              (*(volatile uint32_t *)0xE000E014u)
#define PB_SYST_CVR              (*(volatile uint32_t *)0xE000E018u)
#define PB_N                     4000u /* samples per timed loop, at 20 kHz: 0.2 s of an F1-like cone */
#define PB_INSTRUCTIONS_PER_TICK 40u

typedef ConeattStatus (*PbUpdateFn)(ConeattPrefilterState_f32 *, const ConeattVector3_f32 *,
                                    ConeattVector3_f32 *);

static ConeattStatus PbNull(ConeattPrefilterState_f32 *s, const ConeattVector3_f32 *in,
                            ConeattVector3_f32 *out)
{
    (void)s;
    *out = *in;
    return CONEATT_OK;
}

static PbUpdateFn volatile pbUpdate = ConeattPrefilterUpdate_f32;
static PbUpdateFn volatile pbNull = PbNull;
static ConeattVector3_f32 pbIn[PB_N];
static ConeattPrefilterState_f32 pbState;
static uint32_t pbErrors;

static uint32_t PbNow(void)
{
    return 0xFFFFFFu - PB_SYST_CVR; /* 24-bit down counter; a loop stays far below one period */
}

static uint32_t PbLoop(PbUpdateFn volatile *fn)
{
    ConeattVector3_f32 out;
    const uint32_t t0 = PbNow();
    uint32_t i;
    for (i = 0u; i < PB_N; i++) {
        if ((*fn)(&pbState, &pbIn[i], &out) != CONEATT_OK) {
            pbErrors++;
        }
    }
    return PbNow() - t0;
}

static void PbCase(const char *name, int filters, int differ, int offsets)
{
    ConeattPrefilterSettings_f32 c = coneattPrefilterSettingsDefault_f32;
    ConeattVector3_f32 out;
    uint32_t i;
    uint32_t a;
    uint32_t b;
    c.sampleRateHz = 20000.0f;
    c.removeRadialOffsets = offsets != 0;
    if (filters != 0) {
        for (i = 0u; i < 3u; i++) {
            c.filter[i].type = CONEATT_GYRO_FILTER_BUTTERWORTH2;
            c.filter[i].cutoffHz = 500.0f;
        }
        if (differ != 0) {
            c.filter[2].cutoffHz = 560.0f;
        }
    }
    if (ConeattPrefilterInitialise_f32(&pbState, &c) != CONEATT_OK) {
        pbErrors++;
        return;
    }
    for (i = 0u; i < PB_N; i++) {
        if (ConeattPrefilterUpdate_f32(&pbState, &pbIn[i], &out) != CONEATT_OK) {
            pbErrors++;
        }
    }
    a = PbLoop(&pbUpdate);
    b = PbLoop(&pbNull);
    printf("PREFILTER %-40s %5lu instructions/sample\n", name,
           (unsigned long)(((uint64_t)(a - b) * PB_INSTRUCTIONS_PER_TICK + PB_N / 2u) / PB_N));
}

int main(void)
{
    uint32_t i;
    uint32_t t0;
    uint32_t ticks;
    PB_SYST_CSR = 0u;
    PB_SYST_RVR = 0xFFFFFFu;
    PB_SYST_CVR = 0u;
    PB_SYST_CSR = 5u; /* enable, core clock, no exception */
    while (PB_SYST_CVR == 0u) {
        /* until the counter has loaded its reload value */
    }
    /* scale check: 1000 × 100 NOPs */
    t0 = PbNow();
    for (i = 0u; i < 1000u; i++) {
        __asm__ volatile(".rept 100\n\tnop\n\t.endr");
    }
    ticks = PbNow() - t0;
    printf("PREFILTER scale check: 100000 NOPs (+ loop) counted as %lu instructions\n",
           (unsigned long)(ticks * PB_INSTRUCTIONS_PER_TICK));
    /* an F1-like radial signal: 15.7 °/s coning at ν = Ω cos α − ωx on a 315 °/s offset */
    for (i = 0u; i < PB_N; i++) {
        const float t = (float)i / 20000.0f;
        const float ph = -1742.2f * t;
        pbIn[i].x = 1745.33f;
        pbIn[i].y = 0.2738f * cosf(ph) + 3.055f;
        pbIn[i].z = 0.2738f * sinf(ph) - 4.57f;
    }
    PbCase("offsets (bias + misalignment)", 0, 0, 1);
    PbCase("offsets + equal Butterworth (x, y, z)", 1, 0, 1);
    PbCase("offsets + different y/z Butterworth", 1, 1, 1);
    PbCase("Butterworth only (no offset removal)", 1, 0, 0);
    printf("PREFILTER state %u bytes (f32), rest-bias accumulator %u bytes\n",
           (unsigned)sizeof(ConeattPrefilterState_f32), (unsigned)sizeof(ConeattRestBiasState_f32));
    printf("PREFILTER %s\n", pbErrors == 0u ? "ok" : "FAILED: an update returned an error");
    return pbErrors == 0u ? 0 : 1;
}
