/*
 * presets.c — the scenario presets (--scenario): the paper's S1–S20 and S5K–S8K, and the flight
 * envelope F1–F9 (see scenario.h).
 */
#include <math.h>
#include <string.h>

#include "sim_internal.h"

/* ---------------------------------------------------------------------------------------------
 * presets
 * ------------------------------------------------------------------------------------------- */
typedef struct {
    const char *name;
    const char *table;
    double spinDps;     /* ω0 */
    double statedError; /* the paper's "proportional error (%)" column; 0 = none */
    ConeattCorrection correction;
    const char *description;
} SimPreset;

/* All presets: α = 5°, Ω = 180 °/s, 60 s, Gaussian white noise on the three gyros (the default
 * ARW, the same seed: "the same Gaussian white noise"), scale error on all three axes. */
static const SimPreset PRESETS[] = {
    { "S1", "2", 360.0, 0.0, CONEATT_CORRECTION_NONE, "Table 1/2: noise only, w0 = 360 deg/s" },
    { "S2", "2", 720.0, 0.0, CONEATT_CORRECTION_NONE, "Table 1/2: noise only, w0 = 720 deg/s" },
    { "S3", "2", 1440.0, 0.0, CONEATT_CORRECTION_NONE, "Table 1/2: noise only, w0 = 1440 deg/s" },
    { "S4", "2", 2880.0, 0.0, CONEATT_CORRECTION_NONE, "Table 1/2: noise only, w0 = 2880 deg/s" },
    { "S5", "4", 360.0, 0.001, CONEATT_CORRECTION_NONE, "Table 3/4 as stated: w0 = 360, 0.001" },
    { "S6", "4", 720.0, 0.001, CONEATT_CORRECTION_NONE, "Table 3/4 as stated: w0 = 720, 0.001" },
    { "S7", "4", 1440.0, 0.001, CONEATT_CORRECTION_NONE, "Table 3/4 as stated: w0 = 1440, 0.001" },
    { "S8", "4", 2880.0, 0.001, CONEATT_CORRECTION_NONE, "Table 3/4 as stated: w0 = 2880, 0.001" },
    { "S9", "6", 1440.0, 0.001, CONEATT_CORRECTION_NONE, "Table 5/6: w0 = 1440, 0.001" },
    { "S10", "6", 1440.0, 0.002, CONEATT_CORRECTION_NONE, "Table 5/6: w0 = 1440, 0.002" },
    { "S11", "6", 1440.0, 0.005, CONEATT_CORRECTION_NONE, "Table 5/6: w0 = 1440, 0.005" },
    { "S12", "6", 1440.0, 0.01, CONEATT_CORRECTION_NONE, "Table 5/6: w0 = 1440, 0.01" },
    { "S13", "7", 360.0, 0.001, CONEATT_CORRECTION_PAPER, "Table 7: S5 + correction" },
    { "S14", "7", 720.0, 0.001, CONEATT_CORRECTION_PAPER, "Table 7: S6 + correction" },
    { "S15", "7", 1440.0, 0.001, CONEATT_CORRECTION_PAPER, "Table 7: S7 + correction" },
    { "S16", "7", 2880.0, 0.001, CONEATT_CORRECTION_PAPER, "Table 7: S8 + correction" },
    { "S17", "8", 1440.0, 0.001, CONEATT_CORRECTION_PAPER, "Table 8: S9 + correction" },
    { "S18", "8", 1440.0, 0.002, CONEATT_CORRECTION_PAPER, "Table 8: S10 + correction" },
    { "S19", "8", 1440.0, 0.005, CONEATT_CORRECTION_PAPER, "Table 8: S11 + correction" },
    { "S20", "8", 1440.0, 0.01, CONEATT_CORRECTION_PAPER, "Table 8: S12 + correction" },
    { "S5K", "4", 720.0, 0.001, CONEATT_CORRECTION_NONE,
      "Table 4 read as a k-sweep at 720: 0.001" },
    { "S6K", "4", 720.0, 0.002, CONEATT_CORRECTION_NONE,
      "Table 4 read as a k-sweep at 720: 0.002" },
    { "S7K", "4", 720.0, 0.005, CONEATT_CORRECTION_NONE,
      "Table 4 read as a k-sweep at 720: 0.005" },
    { "S8K", "4", 720.0, 0.01, CONEATT_CORRECTION_NONE, "Table 4 read as a k-sweep at 720: 0.01" },
};
#define PRESET_COUNT ((uint32_t)(sizeof PRESETS / sizeof PRESETS[0]))

/* The flight envelope: physics only (the correction stays the user's choice). Common to all unless
 * the row says otherwise: f32 library, ARW 7e-4 deg/sqrt(s) on every axis, coning 180 deg/s,
 * alpha 5 deg, k_x = 1e-4 (x only), 60 s. */
typedef struct {
    const char *name;
    const char *description;
    double spinDps;
    double rateHz;
    double arwDpsRtHz;
    double scale[3];
    double alphaRateDps;    /* alpha 5 -> 2 deg over 60 s: -0.05 */
    double coningAccelDps2; /* coning 180 -> 120 deg/s over 60 s: -1 */
    double rippleDeg;
    double rippleHz;
    double dynamicStartS;
    double biasDps[3];
    double misalignDeg[3];
    double rrwDpsRtS;
    double bandwidthHz;
    double spinAccelDps2;
    double axisRateDps;
} SimEnvelopePreset;

#define F_ARW 7.0e-4
#define F_KX                                                                                       \
    {                                                                                              \
        1.0e-4, 0.0, 0.0                                                                           \
    }
#define F_ZERO3                                                                                    \
    {                                                                                              \
        0.0, 0.0, 0.0                                                                              \
    }
#define F_SPIN 100000.0
#define F_RATE 20000.0

static const SimEnvelopePreset ENVELOPE[] = {
    { "F1", "high-spin static cone: 100,000 deg/s, 20 kHz, 60 s", F_SPIN, F_RATE, F_ARW, F_KX, 0.0,
      0.0, 0.0, 0.0, 0.0, F_ZERO3, F_ZERO3, 0.0, 0.0, 0.0, 0.0 },
    { "F2", "nutation damping: F1 + alpha 5 -> 2 deg, coning 180 -> 120 deg/s over 60 s", F_SPIN,
      F_RATE, F_ARW, F_KX, -0.05, -1.0, 0.0, 0.0, 0.0, F_ZERO3, F_ZERO3, 0.0, 0.0, 0.0, 0.0 },
    { "F3", "damping + nutation ripple: F2 + 0.2 deg ripple at 3 Hz on d2", F_SPIN, F_RATE, F_ARW,
      F_KX, -0.05, -1.0, 0.2, 3.0, 0.0, F_ZERO3, F_ZERO3, 0.0, 0.0, 0.0, 0.0 },
    { "F4", "static, then damping: F2 with the ramps starting at 3 s", F_SPIN, F_RATE, F_ARW, F_KX,
      -0.05, -1.0, 0.0, 0.0, 3.0, F_ZERO3, F_ZERO3, 0.0, 0.0, 0.0, 0.0 },
    { "F5",
      "real MEMS errors: F1 + bias 1, 0.5, -0.3 deg/s, misalignment 0.05, 0.1, -0.15 deg, "
      "RRW 1e-3 deg/s/sqrt(s)",
      F_SPIN,
      F_RATE,
      F_ARW,
      F_KX,
      0.0,
      0.0,
      0.0,
      0.0,
      0.0,
      { 1.0, 0.5, -0.3 },
      { 0.05, 0.1, -0.15 },
      1.0e-3,
      0.0,
      0.0,
      0.0 },
    { "F6", "gyro bandwidth + spin decay: F1 + 500 Hz Butterworth, spin -1,000 deg/s^2", F_SPIN,
      F_RATE, F_ARW, F_KX, 0.0, 0.0, 0.0, 0.0, 0.0, F_ZERO3, F_ZERO3, 0.0, 500.0, -1000.0, 0.0 },
    { "F7", "gravity turn: F1 + cone axis turning at 0.7 deg/s about the inertial y axis", F_SPIN,
      F_RATE, F_ARW, F_KX, 0.0, 0.0, 0.0, 0.0, 0.0, F_ZERO3, F_ZERO3, 0.0, 0.0, 0.0, 0.7 },
    { "F8",
      "the paper's S20 physics: 1440 deg/s, 1 kHz, k = 1e-2 on all axes, ARW 5e-4",
      1440.0,
      1000.0,
      SIM_DEFAULT_ARW_DPS_RTHZ,
      { 1.0e-2, 1.0e-2, 1.0e-2 },
      0.0,
      0.0,
      0.0,
      0.0,
      0.0,
      F_ZERO3,
      F_ZERO3,
      0.0,
      0.0,
      0.0,
      0.0 },
    { "F9", "noise only: 1440 deg/s, 1 kHz, ARW 5e-4, no scale error", 1440.0, 1000.0,
      SIM_DEFAULT_ARW_DPS_RTHZ, F_ZERO3, 0.0, 0.0, 0.0, 0.0, 0.0, F_ZERO3, F_ZERO3, 0.0, 0.0, 0.0,
      0.0 },
};
#define ENVELOPE_COUNT ((uint32_t)(sizeof ENVELOPE / sizeof ENVELOPE[0]))

static void applyEnvelope(const SimEnvelopePreset *p, SimConfig *cfg)
{
    SimConfig d;
    uint32_t i;
    SimConfigDefault(&d);
    SimCopyName(cfg->scenario, p->name);
    SimCopyName(cfg->paperTable, "");
    cfg->motion = d.motion;
    cfg->motion.spinDps = p->spinDps;
    cfg->motion.alphaRateDps = p->alphaRateDps;
    cfg->motion.coningAccelDps2 = p->coningAccelDps2;
    cfg->motion.rippleDeg = p->rippleDeg;
    cfg->motion.rippleHz = p->rippleHz;
    cfg->motion.dynamicStartS = p->dynamicStartS;
    cfg->motion.spinAccelDps2 = p->spinAccelDps2;
    cfg->motion.axisRateDps = p->axisRateDps;
    cfg->rateHz = p->rateHz;
    cfg->durationS = 60.0;
    cfg->arwDpsRtHz = p->arwDpsRtHz;
    for (i = 0u; i < 3u; ++i) {
        cfg->scale[i] = p->scale[i];
        cfg->biasDps[i] = p->biasDps[i];
        cfg->misalignDeg[i] = p->misalignDeg[i];
    }
    cfg->paperStatedError = (double)NAN;
    cfg->scaleFromPaper = 0u;
    cfg->rrwDpsRtS = p->rrwDpsRtS;
    cfg->bandwidthHz = p->bandwidthHz;
    cfg->saturationDps = 0.0;
    cfg->saturationXDps = 0.0;
    cfg->saturationRDps = 0.0;
    cfg->quantDps = 0.0;
    cfg->precision = SIM_PRECISION_F32;
}

void SimCopyName(char *dst, const char *src)
{
    size_t n = strlen(src);
    if (n >= SIM_NAME_LEN) {
        n = SIM_NAME_LEN - 1u;
    }
    memcpy(dst, src, n);
    dst[n] = '\0';
}

int SimScenarioApply(const char *name, SimConfig *cfg)
{
    uint32_t i;
    if ((name == NULL) || (cfg == NULL)) {
        return -1;
    }
    for (i = 0u; i < PRESET_COUNT; ++i) {
        if (strcmp(name, PRESETS[i].name) == 0) {
            const SimPreset *p = &PRESETS[i];
            const double k =
                (cfg->reading == SIM_READING_PERCENT) ? p->statedError / 100.0 : p->statedError;
            SimCopyName(cfg->scenario, p->name);
            SimCopyName(cfg->paperTable, p->table);
            cfg->motion.precession0Deg = 0.0;
            cfg->motion.spin0Deg = 0.0;
            cfg->motion.alpha0Deg = 5.0;
            cfg->motion.alphaRateDps = 0.0;
            cfg->motion.coningDps = 180.0;
            cfg->motion.coningAccelDps2 = 0.0;
            cfg->motion.spinDps = p->spinDps;
            cfg->motion.spinAccelDps2 = 0.0;
            cfg->motion.rippleDeg = 0.0;
            cfg->motion.rippleHz = 0.0;
            cfg->motion.ripplePhaseDeg = 0.0;
            cfg->durationS = 60.0;
            cfg->scale[0] = k;
            cfg->scale[1] = k;
            cfg->scale[2] = k;
            cfg->paperStatedError = (p->statedError > 0.0) ? p->statedError : (double)NAN;
            cfg->scaleFromPaper = (p->statedError > 0.0) ? 1u : 0u;
            cfg->correction = p->correction;
            return 0;
        }
    }
    for (i = 0u; i < ENVELOPE_COUNT; ++i) {
        if (strcmp(name, ENVELOPE[i].name) == 0) {
            applyEnvelope(&ENVELOPE[i], cfg);
            return 0;
        }
    }
    return -1;
}

uint32_t SimScenarioCount(void)
{
    return PRESET_COUNT + ENVELOPE_COUNT;
}

const char *SimScenarioName(uint32_t index)
{
    if (index < PRESET_COUNT) {
        return PRESETS[index].name;
    }
    return (index < PRESET_COUNT + ENVELOPE_COUNT) ? ENVELOPE[index - PRESET_COUNT].name : NULL;
}

const char *SimScenarioDescription(uint32_t index)
{
    if (index < PRESET_COUNT) {
        return PRESETS[index].description;
    }
    return (index < PRESET_COUNT + ENVELOPE_COUNT) ? ENVELOPE[index - PRESET_COUNT].description
                                                   : NULL;
}
