/* coneatt_q31_si.c — conversions between the q31 twin's formats and SI units (double), for hosts
 * and tests only (CONEATT_ENABLE_F64 builds). Not part of the integer-only twin: the target never
 * needs them (its gyro driver produces Q20 rates directly). */
#include <math.h>
#include <stddef.h> /* NULL */

#include "coneatt.h"

#if !defined(CONEATT_ENABLE_F64)
#error "coneatt_q31_si.c needs CONEATT_ENABLE_F64 (host builds only)"
#endif

static const double kTwoPi = 6.283185307179586476925;
static const double kTurnBam = 4294967296.0; /* 2^32 */

int32_t ConeattQ31RateFromRadps(double radps)
{
    const double q = radps * (double)CONEATT_Q31_RATE_ONE;
    if (!(q == q)) {
        return 0;
    }
    if (q >= 2147483647.0) {
        return INT32_MAX;
    }
    if (q <= -2147483647.0) {
        return -INT32_MAX;
    }
    return (int32_t)lround(q);
}

double ConeattQ31RateToRadps(int32_t rate)
{
    return (double)rate / (double)CONEATT_Q31_RATE_ONE;
}

uint32_t ConeattQ31AngleFromRad(double rad)
{
    double turns;
    double bam;
    if (!isfinite(rad)) {
        return 0u;
    }
    turns = rad / kTwoPi;
    turns -= floor(turns); /* [0, 1] */
    bam = nearbyint(turns * kTurnBam);
    if (bam >= kTurnBam) {
        bam -= kTurnBam;
    }
    return (uint32_t)bam;
}

double ConeattQ31AngleToRad(uint32_t angle)
{
    return (double)angle / kTurnBam * kTwoPi;
}

double ConeattQ31AngleTotalRad(const ConeattAngle_q31 *angle)
{
    if (angle == NULL) {
        return 0.0;
    }
    return ((double)angle->revolutions + (double)angle->angle / kTurnBam +
            (double)angle->angleLow / (kTurnBam * 65536.0)) *
           kTwoPi;
}

static int FitsRate(double radps)
{
    return isfinite(radps) && fabs(radps) * (double)CONEATT_Q31_RATE_ONE < 2147483647.0;
}

ConeattStatus ConeattQ31SettingsFromF64(const ConeattSettings_f64 *in, ConeattSettings_q31 *out)
{
    ConeattSettings_q31 s;
    if (in == NULL || out == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!isfinite(in->sampleRateHz) || in->sampleRateHz < 0.5 || in->sampleRateHz > 1.0e6 ||
        !FitsRate(in->maxRateRadps) || !FitsRate(in->minRadialRateRadps)) {
        return CONEATT_ERR_INVALID_SETTINGS;
    }
    s.sampleRateHz = (uint32_t)lround(in->sampleRateHz);
    s.initial.precession = ConeattQ31AngleFromRad(in->initial.precession);
    s.initial.nutation = ConeattQ31AngleFromRad(in->initial.nutation);
    s.initial.spin = ConeattQ31AngleFromRad(in->initial.spin);
    s.correction = in->correction;
    s.referenceNutation = ConeattQ31AngleFromRad(in->referenceNutationRad);
    s.nutationLimit = ConeattQ31AngleFromRad(in->nutationLimitRad);
    s.minRadialRate = ConeattQ31RateFromRadps(in->minRadialRateRadps);
    s.maxRate = ConeattQ31RateFromRadps(in->maxRateRadps);
    *out = s;
    return CONEATT_OK;
}
