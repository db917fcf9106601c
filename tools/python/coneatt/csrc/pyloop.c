/*
 * pyloop.c — the C loop of the coneatt Python binding (see pyloop.h): both precision twins,
 * generated from pyloop_impl.inc.
 */
#include "pyloop.h"

#include <math.h>
#include <string.h>

#define CPY_TWO_PI 6.28318530717958647692

void CpySequencerInit(CpySequencer *sq, uint32_t maxGapFill, uint32_t resyncAfter)
{
    if (sq == NULL) {
        return;
    }
    (void)memset(sq, 0, sizeof *sq);
    sq->maxGapFill = maxGapFill;
    sq->resyncAfter = (resyncAfter >= 1u) ? resyncAfter : 1u;
}

#define CPY_REAL float
#define CPY_NAME(name) name##_f32
#define CONEATT_NAME_OF(name) name##_f32
#include "pyloop_impl.inc"
#undef CPY_REAL
#undef CPY_NAME
#undef CONEATT_NAME_OF

#define CPY_REAL double
#define CPY_NAME(name) name##_f64
#define CONEATT_NAME_OF(name) name##_f64
#include "pyloop_impl.inc"
#undef CPY_REAL
#undef CPY_NAME
#undef CONEATT_NAME_OF

uint64_t CpyBareLoop_f32(ConeattState_f32 *st, const float *rates, uint64_t n,
                         const CpyOutputs *out)
{
    uint64_t i;
    uint64_t accepted = 0u;
    if ((st == NULL) || (rates == NULL)) {
        return 0u;
    }
    for (i = 0u; i < n; ++i) {
        ConeattVector3_f32 v;
        ConeattStatus s;
        v.x = rates[3u * i];
        v.y = rates[3u * i + 1u];
        v.z = rates[3u * i + 2u];
        s = ConeattUpdate_f32(st, &v);
        if (s == CONEATT_OK) {
            accepted += 1u;
        }
        Record_f32(st, out, i, (int8_t)s, 0u, accepted, 1u);
    }
    return accepted;
}
