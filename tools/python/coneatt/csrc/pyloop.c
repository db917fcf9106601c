/*
 * pyloop.c — the C loop of the coneatt Python binding (see pyloop.h): both precision twins,
 * generated from pyloop_impl.inc.
 */
#include "pyloop.h"

#include <math.h>
#include <string.h>

#define CPY_TWO_PI 6.28318530717958647692

void CpySequencerInitialise(CpySequencer *sq, uint32_t maxGapFill, uint32_t resyncAfter)
{
    if (sq == NULL) {
        return;
    }
    SequencerSettings settings;
    (void)memset(sq, 0, sizeof *sq);
    settings.maxGapFillSamples = maxGapFill;
    settings.resyncAfterOutOfOrder = (resyncAfter >= 1u) ? resyncAfter : 1u;
    SequencerInitialise(&sq->sequencer, &settings);
}

#define CPY_SEQUENCER_RATES   /* float rates: the sequencer's own fills */
#define CPY_REAL              float
#define CPY_NAME(name)        name##_f32
#define CONEATT_NAME_OF(name) name##_f32
#include "pyloop_impl.inc"
#undef CPY_SEQUENCER_RATES
#undef CPY_REAL
#undef CPY_NAME
#undef CONEATT_NAME_OF

#define CPY_REAL              double
#define CPY_NAME(name)        name##_f64
#define CONEATT_NAME_OF(name) name##_f64
#include "pyloop_impl.inc"
#undef CPY_REAL
#undef CPY_NAME
#undef CONEATT_NAME_OF

/* ---- the q31 twin: rates in as double rad/s, converted to Q20 at the library's boundary
 * (ConeattQ31RateFromRadps, as coneatt-sim does); fills interpolated in double before that;
 * the attitude out in rad through the SI helpers (wrapped part with revolutions = 0, as
 * coneatt-sim's run loop reads it). */
static void Record_q31(const ConeattState_q31 *st, const CpyOutputs *out, uint64_t i, int8_t status,
                       uint8_t flags, uint64_t fed, uint32_t mustRead);
static ConeattStatus Feed_q31(ConeattState_q31 *st, const double r[3], CpyCounters *c);

#define CPY_OWN_FEED
#define CPY_REAL              double
#define CPY_NAME(name)        name##_q31
#define CONEATT_NAME_OF(name) name##_q31
#include "pyloop_impl.inc"
#undef CPY_REAL
#undef CPY_NAME
#undef CONEATT_NAME_OF
#undef CPY_OWN_FEED

static void Record_q31(const ConeattState_q31 *st, const CpyOutputs *out, uint64_t i, int8_t status,
                       uint8_t flags, uint64_t fed, uint32_t mustRead)
{
    ConeattAttitude_q31 a;
    ConeattAngle_q31 wrapped;
    double pRad = NAN;
    double sRad = NAN;
    double nut = NAN;
    int32_t pRev = 0;
    int32_t sRev = 0;
    uint32_t index = 0u;
    if (out == NULL) {
        return;
    }
    if (out->status != NULL) {
        out->status[i] = status;
    }
    if (out->flags != NULL) {
        out->flags[i] = flags;
    }
    if (out->fedAfter != NULL) {
        out->fedAfter[i] = fed;
    }
    if ((mustRead == 0u) && (i > 0u)) {
        RepeatRow_q31(out, i);
        return;
    }
    if (ConeattGetAttitude_q31(st, &a) == CONEATT_OK) {
        index = a.sampleIndex;
        wrapped = a.precession;
        wrapped.revolutions = 0;
        pRev = a.precession.revolutions;
        pRad = ConeattQ31AngleTotalRad(&wrapped);
        wrapped = a.spin;
        wrapped.revolutions = 0;
        sRev = a.spin.revolutions;
        sRad = ConeattQ31AngleTotalRad(&wrapped);
        nut = ConeattQ31AngleToRad(a.nutation);
    }
    if (out->index != NULL) {
        out->index[i] = index;
    }
    if (out->precession != NULL) {
        out->precession[i] = CPY_TWO_PI * (double)pRev + pRad;
    }
    if (out->nutation != NULL) {
        out->nutation[i] = nut;
    }
    if (out->spin != NULL) {
        out->spin[i] = CPY_TWO_PI * (double)sRev + sRad;
    }
    if (out->precessionRev != NULL) {
        out->precessionRev[i] = pRev;
    }
    if (out->precessionRad != NULL) {
        out->precessionRad[i] = pRad;
    }
    if (out->spinRev != NULL) {
        out->spinRev[i] = sRev;
    }
    if (out->spinRad != NULL) {
        out->spinRad[i] = sRad;
    }
}

static ConeattStatus Feed_q31(ConeattState_q31 *st, const double r[3], CpyCounters *c)
{
    ConeattVector3_q31 v;
    ConeattStatus s;
    if (!isfinite(r[0]) || !isfinite(r[1]) || !isfinite(r[2])) {
        c->rejected += 1u; /* no NaN in Q20: refused as the float twins refuse it */
        return CONEATT_ERR_NON_FINITE_INPUT;
    }
    v.x = ConeattQ31RateFromRadps(r[0]);
    v.y = ConeattQ31RateFromRadps(r[1]);
    v.z = ConeattQ31RateFromRadps(r[2]);
    s = ConeattUpdate_q31(st, &v);
    if (s == CONEATT_OK) {
        c->fed += 1u;
    } else {
        c->rejected += 1u;
    }
    return s;
}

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
