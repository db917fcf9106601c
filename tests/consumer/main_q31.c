/*
 * tests/consumer/main_q31.c — the consumer of tests/consumer/main.c for an FPU-less part: the same
 * static cone through the fixed-point twin _q31 (no float anywhere, so the output is the same to the
 * last bit on every core). Built by tests/py/test_consumer.py with CMake and
 * lib/coneatt/cmake/arm-none-eabi.cmake for Cortex-M0+ (CONEATT_ENABLE_Q31; run under QEMU microbit,
 * a Cortex-M0, which executes ARMv6-M code for the M0+), and by the project's Makefile for the host
 * (build/host/consumer/consumer_q31_ref), the reference.
 *
 * Rates of eq. (2) in Q20 rad/s from the twin's own sin/cos (binary angles): α = 5°, Ω = 180 °/s,
 * ω0 = 1440 °/s, 1 kHz, 1001 samples, k = 1e-3 on x, the paper's correction. Output:
 *     consumer_q31 begin
 *     consumer_q31.<quantity> int <value>
 *     consumer_q31 end
 * Exit status 0, or 1 when a library call failed.
 */
#include <stdint.h>

#include "coneatt.h"

#if defined(CONSUMER_BARE_METAL)
#include "bench_board.h"
static void Out(const char *text)
{
    BenchBoardPuts(text);
}
#else
#include <stdio.h>
static void Out(const char *text)
{
    (void)fputs(text, stdout);
}
#endif

#define SAMPLES 1001u
/* binary angles (2^32 = one turn) */
#define DEG_5 UINT32_C(59652324) /* round(5/360 · 2^32) */
/* rates in Q20 rad/s: round(rate_rad_s · 2^20) */
#define OMEGA_Q20 INT32_C(3294199)  /* 180 °/s = π rad/s */
#define SPIN_Q20  INT32_C(26353589) /* 1440 °/s = 8π rad/s */

static void PutInt(const char *quantity, int64_t value)
{
    char text[64];
    char digits[24];
    uint32_t n = 0u;
    uint32_t i = 0u;
    uint64_t magnitude = value < 0 ? (uint64_t)(-(value + 1)) + 1u : (uint64_t)value;
    const char *prefix = "consumer_q31.";
    while (prefix[i] != '\0') {
        text[n++] = prefix[i++];
    }
    i = 0u;
    while (quantity[i] != '\0' && n < 40u) {
        text[n++] = quantity[i++];
    }
    text[n++] = ' ';
    text[n++] = 'i';
    text[n++] = 'n';
    text[n++] = 't';
    text[n++] = ' ';
    if (value < 0) {
        text[n++] = '-';
    }
    i = 0u;
    do {
        digits[i++] = (char)('0' + (int)(magnitude % 10u));
        magnitude /= 10u;
    } while (magnitude != 0u && i < sizeof digits);
    while (i > 0u) {
        text[n++] = digits[--i];
    }
    text[n++] = '\n';
    text[n] = '\0';
    Out(text);
}

int main(void)
{
    ConeattSettings_q31 cfg = coneattSettingsDefault_q31;
    ConeattState_q31 st;
    ConeattAttitude_q31 att;
    int32_t sinAlpha;
    int32_t cosAlpha;
    uint32_t k;
    Out("consumer_q31 begin\n");
    cfg.sampleRateHz = 1000u;
    cfg.initial.nutation = DEG_5;
    cfg.referenceNutation = DEG_5;
    cfg.correction = CONEATT_CORRECTION_PAPER;
    if (ConeattInitialise_q31(&st, &cfg) != CONEATT_OK) {
        Out("consumer_q31: ConeattInitialise_q31 failed\n");
        return 1;
    }
    ConeattSinCos_q31(DEG_5, &sinAlpha, &cosAlpha);
    for (k = 0u; k < SAMPLES; ++k) {
        /* phase (Ω − ω0)·t as a binary angle: (180 − 1440) °/s · k / 1000 Hz = −1.26° per sample
         * = −15,032,385.536 (2^-32 turn) per sample */
        const uint32_t phase =
            (uint32_t)(UINT64_C(0) - ((uint64_t)k * UINT64_C(15032385536)) / 1000u);
        int32_t s;
        int32_t c;
        int64_t wx;
        ConeattVector3_q31 w;
        ConeattSinCos_q31(phase, &s, &c);
        /* ωx = (Ω (cos α − 1) + ω0)·(1 + 1e-3); cos in Q30 */
        wx = (int64_t)SPIN_Q20 +
             (((int64_t)OMEGA_Q20 * ((int64_t)cosAlpha - INT64_C(1073741824))) >> 30);
        w.x = (int32_t)(wx + wx / 1000);
        w.y = (int32_t)(-(((int64_t)OMEGA_Q20 * c) >> 30) * sinAlpha >> 30);
        w.z = (int32_t)(-(((int64_t)OMEGA_Q20 * s) >> 30) * sinAlpha >> 30);
        if (ConeattUpdate_q31(&st, &w) != CONEATT_OK) {
            Out("consumer_q31: ConeattUpdate_q31 failed\n");
            return 1;
        }
    }
    if (ConeattGetAttitude_q31(&st, &att) != CONEATT_OK) {
        Out("consumer_q31: ConeattGetAttitude_q31 failed\n");
        return 1;
    }
    PutInt("sample_index", (int64_t)att.sampleIndex);
    PutInt("precession_revolutions", (int64_t)att.precession.revolutions);
    PutInt("precession_angle", (int64_t)att.precession.angle);
    PutInt("nutation", (int64_t)att.nutation);
    PutInt("spin_revolutions", (int64_t)att.spin.revolutions);
    PutInt("spin_angle", (int64_t)att.spin.angle);
    Out("consumer_q31 end\n");
    return 0;
}
