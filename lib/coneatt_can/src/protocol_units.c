/*
 * protocol_units.c — the frame codec's unit conversions (rates in 0.001 °/s counts, angles in
 * 1e-9 / 1e-8 rad), see protocol.h. The float ones (ProtocolAngle64FromParts,
 * ProtocolAngle32FromRadF, ProtocolRadFFromAngle32) are the flight path's: integer and
 * fixed-point arithmetic on the float's bits, no double (checked by make stm32g4-check).
 */
#include "protocol.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#define PI_D 3.14159265358979323846

/* ---- unit conversions ------------------------------------------------------------------- */
ProtocolStatus ProtocolRateCountsFromRadps(double radps, int32_t *counts)
{
    double value;
    if (counts == NULL) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    if (!isfinite(radps)) {
        *counts = 0;
        return PROTOCOL_ERR_RANGE;
    }
    value = radps * (180000.0 / PI_D);
    if (value > (double)PROTOCOL_RATE_MAX) {
        *counts = (int32_t)PROTOCOL_RATE_MAX;
        return PROTOCOL_ERR_RANGE;
    }
    if (value < (double)PROTOCOL_RATE_MIN) {
        *counts = (int32_t)PROTOCOL_RATE_MIN;
        return PROTOCOL_ERR_RANGE;
    }
    *counts = (int32_t)llround(value);
    return PROTOCOL_OK;
}

ProtocolStatus ProtocolRateRadpsFromCounts(int32_t counts, float *radps)
{
    if (radps == NULL) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    *radps = (float)((double)counts * (PI_D / 180000.0));
    return PROTOCOL_OK;
}

#define TWO_PI_NRAD_INT  6283185307LL /* 2π·1e9, integer part */
#define TWO_PI_NRAD_FRAC 179586477LL  /* fractional part of 2π·1e9, times 1e9 */
#define MAX_REVOLUTIONS  1400000000L  /* |revolutions| for which 2π·rev·1e9 fits an int64 */

/* ---- float-only fixed-point conversions (the flight path: no double arithmetic) ------------- */

/* The bits of an IEEE-754 binary32 (the float's object representation, copied). */
static uint32_t FloatBits(float x)
{
    uint32_t bits;
    (void)memcpy(&bits, &x, sizeof(bits));
    return bits;
}

/* x·scale·2^fracBits exactly up to the rounding of the last fractional bit (round half up on the
 * magnitude), as a signed integer. x finite; the caller bounds |x| so the result fits an int64
 * (|x|·scale·2^fracBits < 2^63). scale < 2^30. */
static int64_t ScaledFixed(float x, uint32_t scale, uint32_t fracBits)
{
    const uint32_t bits = FloatBits(x);
    uint32_t biased = (bits >> 23) & 0xFFu;
    uint32_t mant = bits & 0x7FFFFFu;
    int32_t shift;
    uint64_t p;
    int64_t magnitude;
    if (biased != 0u) {
        mant |= 0x800000u; /* normal: implicit bit; value mant·2^(e-150) */
    } else {
        biased = 1u; /* subnormal: mant·2^-149 */
    }
    p = (uint64_t)mant * (uint64_t)scale; /* < 2^24 · 2^30 */
    shift = (int32_t)biased - 150;
    shift += (int32_t)fracBits;
    if (shift >= 0) {
        p <<= (uint32_t)shift; /* fits: bounded by the caller */
    } else if (shift > -63) {
        const uint32_t s = (uint32_t)(-shift);
        const uint64_t half = UINT64_C(1) << (s - 1u);
        p = (p + half) >> s;
    } else {
        p = 0u;
    }
    magnitude = (int64_t)p;
    return ((bits >> 31) != 0u) ? -magnitude : magnitude;
}

/* fixed / 2^fracBits rounded to nearest, halves away from zero (llround's rounding). */
static int64_t RoundFixed(int64_t fixed, uint32_t fracBits)
{
    const uint64_t half = UINT64_C(1) << (fracBits - 1u);
    const bool negative = fixed < 0;
    const uint64_t magnitude = negative ? (uint64_t)(-fixed) : (uint64_t)fixed;
    const uint64_t rounded = (magnitude + half) >> fracBits;
    const int64_t value = (int64_t)rounded;
    return negative ? -value : value;
}

#define ANGLE64_FRAC_BITS 20u /* |wrapped| <= 1000 rad: 1e12 · 2^20 < 2^63 */
#define ANGLE32_FRAC_BITS 30u /* |rad| <= 21.47: 2.2e9 · 2^30 < 2^63 */

ProtocolStatus ProtocolAngle64FromParts(int32_t revolutions, float angle, float angleLow,
                                        int64_t *value)
{
    int64_t revs;
    int64_t fixed;
    int64_t fracUnits;
    int64_t fracWhole;
    int64_t fracRest;
    uint64_t restFixed;
    if (value == NULL) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    if ((revolutions > MAX_REVOLUTIONS) || (revolutions < -MAX_REVOLUTIONS) ||
        !(fabsf(angle) <= 1000.0f) || !(fabsf(angleLow) <= 1000.0f)) {
        return PROTOCOL_ERR_RANGE; /* non-finite, or not a wrapped angle */
    }
    fixed = ScaledFixed(angle, 1000000000u, ANGLE64_FRAC_BITS) +
            ScaledFixed(angleLow, 1000000000u, ANGLE64_FRAC_BITS);
    /* value = revs·2π·1e9 + wrapped, rounded once to the nearest nrad: revs·FRAC (units of
     * 1e-9 nrad, exact in int64) is split into whole nrad (floor) and a remainder in [0, 1) nrad
     * that joins the wrapped part (in nrad·2^20) before the one rounding */
    revs = (int64_t)revolutions;
    fracUnits = revs * TWO_PI_NRAD_FRAC;
    fracWhole = fracUnits / 1000000000LL;
    fracRest = fracUnits - fracWhole * 1000000000LL;
    if (fracRest < 0) {
        fracWhole -= 1;
        fracRest += 1000000000LL;
    }
    restFixed = ((uint64_t)fracRest << ANGLE64_FRAC_BITS) / 1000000000u;
    fixed += (int64_t)restFixed;
    *value = revs * TWO_PI_NRAD_INT + fracWhole + RoundFixed(fixed, ANGLE64_FRAC_BITS);
    return PROTOCOL_OK;
}

uint8_t ProtocolGyroSatFlag(uint32_t axis)
{
    static const uint8_t sat[3] = { PROTOCOL_GYRO_SAT_X, PROTOCOL_GYRO_SAT_Y, PROTOCOL_GYRO_SAT_Z };
    return (axis < 3u) ? sat[axis] : 0u;
}

ProtocolStatus ProtocolAngle64FromRad(double rad, int64_t *value)
{
    if (value == NULL) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    if (!isfinite(rad) || (rad > 9.2e9) || (rad < -9.2e9)) {
        return PROTOCOL_ERR_RANGE;
    }
    *value = (int64_t)llround(rad * 1e9);
    return PROTOCOL_OK;
}

ProtocolStatus ProtocolAngle32FromRad(double rad, int32_t *value)
{
    if (value == NULL) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    if (!isfinite(rad) || (rad > 21.47) || (rad < -21.47)) {
        return PROTOCOL_ERR_RANGE;
    }
    *value = (int32_t)llround(rad * 1e8);
    return PROTOCOL_OK;
}

ProtocolStatus ProtocolAngle32FromRadF(float rad, int32_t *value)
{
    if (value == NULL) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    /* the same bounds as ProtocolAngle32FromRad: 21.47f is the float below 21.47 */
    if (!(rad <= 21.47f) || !(rad >= -21.47f)) {
        return PROTOCOL_ERR_RANGE;
    }
    *value =
        (int32_t)RoundFixed(ScaledFixed(rad, 100000000u, ANGLE32_FRAC_BITS), ANGLE32_FRAC_BITS);
    return PROTOCOL_OK;
}

static uint32_t BitLength64(uint64_t x)
{
    uint64_t rest = x;
    uint32_t n = 0u;
    while ((rest != 0u) && (n < 64u)) {
        rest >>= 1;
        n++;
    }
    return n;
}

ProtocolStatus ProtocolRadFFromAngle32(int32_t value, float *rad)
{
    /* the float nearest to value·1e-8 (ties to even), in integer arithmetic: value·2^k / 1e8 with
     * 25 or 26 significant bits, then rounded to 24 with the remainder as sticky bit */
    const uint64_t magnitude = (value < 0) ? (uint64_t)(-(int64_t)value) : (uint64_t)value;
    uint64_t scaled;
    uint64_t q;
    uint64_t rest;
    uint64_t below;
    uint32_t k;
    uint32_t qBits;
    uint32_t drop;
    uint32_t firstDropped;
    uint64_t lowBits;
    uint32_t mant;
    int32_t exponent;
    uint32_t biased;
    uint32_t bits;
    bool roundUp;
    if (rad == NULL) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    if (magnitude == 0u) {
        *rad = 0.0f;
        return PROTOCOL_OK;
    }
    k = 52u - BitLength64(magnitude); /* magnitude·2^k in [2^51, 2^52) */
    scaled = magnitude << k;
    q = scaled / 100000000u; /* in [2^24.4, 2^25.4) */
    rest = scaled % 100000000u;
    qBits = BitLength64(q);
    if ((qBits < 25u) || (qBits > 26u)) {
        return PROTOCOL_ERR_INTERNAL; /* cannot happen: the bounds above */
    }
    drop = qBits - 24u; /* 1 or 2 */
    mant = (uint32_t)(q >> drop);
    firstDropped = drop - 1u;
    lowBits = q >> firstDropped;
    roundUp = (lowBits & UINT64_C(1)) != 0u; /* the first dropped bit: at least a half */
    below = q & ((UINT64_C(1) << firstDropped) - UINT64_C(1));
    if (roundUp && (below == 0u) && (rest == 0u) && ((mant & 1u) == 0u)) {
        roundUp = false; /* exactly a half: to even */
    }
    exponent = (int32_t)drop - (int32_t)k; /* value = mant·2^exponent */
    if (roundUp) {
        mant++;
        if (mant == 0x1000000u) {
            mant >>= 1;
            exponent++;
        }
    }
    /* |value|·1e-8 is in [1e-8, 21.5]: always a normal float */
    exponent += 23 + 127;
    biased = (uint32_t)exponent;
    bits = (biased << 23) | (mant & 0x7FFFFFu);
    if (value < 0) {
        bits |= 0x80000000u;
    }
    (void)memcpy(rad, &bits, sizeof(bits));
    return PROTOCOL_OK;
}
