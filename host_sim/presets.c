/*
 * presets.c — the scenario presets (--scenario): the paper's S1–S20 and S5K–S8K (see scenario.h).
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
    double spinDps;           /* ω0 */
    double statedError;       /* the paper's "proportional error (%)" column; 0 = none */
    ConeattCorrection correction;
    const char *description;
} SimPreset;

/* All presets: α = 5°, Ω = 180 °/s, 60 s, Gaussian white noise on the three gyros (the default
 * ARW, the same seed: "the same Gaussian white noise"), scale error on all three axes. */
static const SimPreset PRESETS[] = {
    {"S1", "2", 360.0, 0.0, CONEATT_CORRECTION_NONE, "Table 1/2: noise only, w0 = 360 deg/s"},
    {"S2", "2", 720.0, 0.0, CONEATT_CORRECTION_NONE, "Table 1/2: noise only, w0 = 720 deg/s"},
    {"S3", "2", 1440.0, 0.0, CONEATT_CORRECTION_NONE, "Table 1/2: noise only, w0 = 1440 deg/s"},
    {"S4", "2", 2880.0, 0.0, CONEATT_CORRECTION_NONE, "Table 1/2: noise only, w0 = 2880 deg/s"},
    {"S5", "4", 360.0, 0.001, CONEATT_CORRECTION_NONE, "Table 3/4 as stated: w0 = 360, 0.001"},
    {"S6", "4", 720.0, 0.001, CONEATT_CORRECTION_NONE, "Table 3/4 as stated: w0 = 720, 0.001"},
    {"S7", "4", 1440.0, 0.001, CONEATT_CORRECTION_NONE, "Table 3/4 as stated: w0 = 1440, 0.001"},
    {"S8", "4", 2880.0, 0.001, CONEATT_CORRECTION_NONE, "Table 3/4 as stated: w0 = 2880, 0.001"},
    {"S9", "6", 1440.0, 0.001, CONEATT_CORRECTION_NONE, "Table 5/6: w0 = 1440, 0.001"},
    {"S10", "6", 1440.0, 0.002, CONEATT_CORRECTION_NONE, "Table 5/6: w0 = 1440, 0.002"},
    {"S11", "6", 1440.0, 0.005, CONEATT_CORRECTION_NONE, "Table 5/6: w0 = 1440, 0.005"},
    {"S12", "6", 1440.0, 0.01, CONEATT_CORRECTION_NONE, "Table 5/6: w0 = 1440, 0.01"},
    {"S13", "7", 360.0, 0.001, CONEATT_CORRECTION_PAPER, "Table 7: S5 + correction"},
    {"S14", "7", 720.0, 0.001, CONEATT_CORRECTION_PAPER, "Table 7: S6 + correction"},
    {"S15", "7", 1440.0, 0.001, CONEATT_CORRECTION_PAPER, "Table 7: S7 + correction"},
    {"S16", "7", 2880.0, 0.001, CONEATT_CORRECTION_PAPER, "Table 7: S8 + correction"},
    {"S17", "8", 1440.0, 0.001, CONEATT_CORRECTION_PAPER, "Table 8: S9 + correction"},
    {"S18", "8", 1440.0, 0.002, CONEATT_CORRECTION_PAPER, "Table 8: S10 + correction"},
    {"S19", "8", 1440.0, 0.005, CONEATT_CORRECTION_PAPER, "Table 8: S11 + correction"},
    {"S20", "8", 1440.0, 0.01, CONEATT_CORRECTION_PAPER, "Table 8: S12 + correction"},
    {"S5K", "4", 720.0, 0.001, CONEATT_CORRECTION_NONE, "Table 4 read as a k-sweep at 720: 0.001"},
    {"S6K", "4", 720.0, 0.002, CONEATT_CORRECTION_NONE, "Table 4 read as a k-sweep at 720: 0.002"},
    {"S7K", "4", 720.0, 0.005, CONEATT_CORRECTION_NONE, "Table 4 read as a k-sweep at 720: 0.005"},
    {"S8K", "4", 720.0, 0.01, CONEATT_CORRECTION_NONE, "Table 4 read as a k-sweep at 720: 0.01"},
};
#define PRESET_COUNT ((uint32_t)(sizeof PRESETS / sizeof PRESETS[0]))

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
            const double k = (cfg->reading == SIM_READING_PERCENT) ? p->statedError / 100.0
                                                                     : p->statedError;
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
    return -1;
}

uint32_t SimScenarioCount(void)
{
    return PRESET_COUNT;
}

const char *SimScenarioName(uint32_t index)
{
    return (index < PRESET_COUNT) ? PRESETS[index].name : NULL;
}

const char *SimScenarioDescription(uint32_t index)
{
    return (index < PRESET_COUNT) ? PRESETS[index].description : NULL;
}
