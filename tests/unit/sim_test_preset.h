/*
 * sim_test_preset.h — the starting point of the host_sim run tests (test_scenario.c,
 * test_scenario_envelope.c): a preset (S1..S20, S5K..S8K, F1..F9; NULL: none) on the defaults,
 * noise off, so that the expected values of a run are those of the noiseless formulas. Test-only.
 */
#ifndef SIM_TEST_PRESET_H
#define SIM_TEST_PRESET_H

#include <stddef.h>

#include "scenario.h"
#include "unity.h"

static inline SimConfig NoiselessPreset(const char *name)
{
    SimConfig c;
    SimConfigDefault(&c);
    if (name != NULL) {
        TEST_ASSERT_EQUAL_INT_MESSAGE(0, SimScenarioApply(name, &c), name);
    }
    c.arwDpsRtHz = 0.0;
    return c;
}

#endif /* SIM_TEST_PRESET_H */
