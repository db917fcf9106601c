/*
 * fuzz_coneatt.c — harness `coneatt`: the library's public API (lib/coneatt) on fuzzed settings,
 * rates and call sequences, float32 twin or float64 twin.
 *
 * Input: byte 0 bit 0 selects the twin (0 f32, 1 f64); byte 1 says which settings fields come from
 * the input (bit 0 sampleRateHz, 1 initial cone, 2 correction (a byte), 3 referenceNutationRad,
 * 4 nutationLimitRad, 5 minRadialRateRadps, 6 maxRateRadps), each then read as a raw IEEE value
 * (4 or 8 bytes); then operations, one byte each (+ operands): 0 a sample of three raw IEEE rates,
 * 1 a sample of three int16 x 0.05 rad/s, 2 the last accepted sample again, 3 the pure functions
 * eq. (3)/(4) on seven raw values.
 * Contracts checked (coneatt.h): an uninitialised state is refused (NOT_INITIALISED) and left
 * alone; settings are accepted or refused with INVALID_SETTINGS, leaving the state untouched; a
 * NaN/Inf rate gives NON_FINITE_INPUT, |rate| > maxRateRadps INPUT_RANGE; the first two samples
 * of a step are stored (OK), the third moves the attitude by two samples or gives
 * SINGULAR_NUTATION, or INPUT_RANGE for a step whose angles leave the representable range
 * (extreme settings); every error leaves the state byte for byte as it was; the attitude and the
 * roll correction are finite after every call (no NaN out); NULL pointers give NULL_POINTER.
 */
#include <math.h>
#include <stdbool.h>
#include <string.h>

#include "coneatt.h"
#include "fuzz_common.h"
#include "fuzz_harnesses.h"

#define CA_TWIN 32
#include "coneatt_twin.h"
#include "fuzz_coneatt_impl.inc"
#undef CA_TWIN
#define CA_TWIN 64
#include "coneatt_twin.h"
#include "fuzz_coneatt_impl.inc"

int FuzzOne_coneatt(const uint8_t *data, size_t size)
{
    FuzzReader r;
    uint8_t twin;
    FuzzReaderInitialise(&r, data, size);
    twin = FuzzReadU8(&r);
    if ((twin & 1u) == 0u) {
        Run_f32(&r);
    } else {
        Run_f64(&r);
    }
    return 0;
}
