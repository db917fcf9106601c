/*
 * q31_exhaustive.c — `make q31-exhaustive`: the q31 primitives over every input where that is
 * possible: ConeattSinCos_q31 over all 2^32 binary angles against libm's sin/cos in double, and
 * ConeattReciprocal_q31 over all 2^31 normalised mantissas (exact rounding: |2^63 - m·r| <= m/2). Prints the maximum errors; exit 1 if a bound stated in coneatt_q31.h is exceeded.
 * Takes minutes: not part of `make test` (the unit test checks dense grids of the same functions).
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>

#include "coneatt.h"

int main(void)
{
    const double scale = 1073741824.0;
    const double toRad = 6.283185307179586476925 / 4294967296.0;
    double maxSin = 0.0;
    double maxCos = 0.0;
    uint64_t a;
    uint64_t m;
    uint64_t badRecip = 0u;
    for (a = 0u; a <= 0xFFFFFFFFu; a++) {
        int32_t s;
        int32_t c;
        const double rad = (double)a * toRad;
        double e;
        ConeattSinCos_q31((uint32_t)a, &s, &c);
        e = fabs((double)s - sin(rad) * scale);
        if (e > maxSin) {
            maxSin = e;
        }
        e = fabs((double)c - cos(rad) * scale);
        if (e > maxCos) {
            maxCos = e;
        }
    }
    printf("ConeattSinCos_q31, all 2^32 angles: max |error| sin %.3f, cos %.3f LSB (Q30)\n", maxSin,
           maxCos);
    for (m = 0x80000001u; m <= 0xFFFFFFFFu; m++) {
        const uint32_t r = ConeattReciprocal_q31((uint32_t)m);
        const uint64_t half = UINT64_C(1) << 63;
        const uint64_t p = m * (uint64_t)r; /* < 2^64 */
        const uint64_t d = (p > half) ? p - half : half - p;
        if (d > (m >> 1)) {
            badRecip++;
        }
    }
    printf("ConeattReciprocal_q31, all 2^31 mantissas: %llu not correctly rounded\n",
           (unsigned long long)badRecip);
    return (maxSin <= 1.1 && maxCos <= 1.1 && badRecip == 0u) ? 0 : 1;
}
