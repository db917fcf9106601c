/*
 * test_coneatt_q31_exact.c — bit-exact checks of the q31 twin's integer helpers, the expected
 * values computed independently here with 128-bit integer arithmetic (unsigned __int128), not by
 * the code under test:
 *   - the 16-bit-part products of Armv6-M (Q31_PORTABLE_MUL, the form the Cortex-M0 build runs)
 *     against the exact product, on boundary operands and 2^20 random pairs;
 *   - Q31MulShift (round half up of the magnitude, the 96-bit product), Q31ShiftRoundU64 and
 *     Q31Normalise against their definitions;
 *   - sin/cos at the table points and the quadrant boundaries, exact;
 *   - one update step with exactly known results (spin alone; singular nutation on the rotation
 *     path) and the default settings as documented.
 * The tolerance-based tests of test_coneatt_q31 cannot see a 1-LSB slip in these (tools/mutate).
 */
#define Q31_PORTABLE_MUL 1 /* this file's copies of the inline products are the Armv6-M form */
#include "unity.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "coneatt.h"
#include "coneatt_q31_internal.h"

typedef unsigned __int128 U128;
typedef __int128 S128;

void setUp(void) {}
void tearDown(void) {}

static uint64_t seed = 0x9E3779B97F4A7C15u;

static uint64_t Next(void)
{
    seed ^= seed << 13;
    seed ^= seed >> 7;
    seed ^= seed << 17;
    return seed;
}

/* floor(v / 2^s) for a signed 128-bit v */
static S128 FloorShift(S128 v, unsigned s)
{
    const S128 d = (S128)1 << s;
    S128 q = v / d;
    if ((v % d) != 0 && v < 0) {
        q -= 1;
    }
    return q;
}

static const int32_t kEdges[] = { INT32_MIN, INT32_MIN + 1, -65537,   -65536,
                                  -65535,    -32768,        -1,       0,
                                  1,         32767,         32768,    65535,
                                  65536,     INT32_MAX - 1, INT32_MAX };

static void CheckProducts(int32_t a, int32_t b)
{
    const uint32_t ua = (uint32_t)a;
    const uint32_t ub = (uint32_t)b;
    const S128 sab = (S128)a * (S128)b;
    const S128 sau = (S128)a * (S128)ub;
    TEST_ASSERT_TRUE(Q31MulU64(ua, ub) == (uint64_t)((U128)ua * ub));
    TEST_ASSERT_TRUE((S128)Q31MulHiR(a, b) == FloorShift(sab + ((S128)1 << 31), 32));
    TEST_ASSERT_TRUE((S128)Q31MulHiRU(a, ub) == FloorShift(sau + ((S128)1 << 31), 32));
    TEST_ASSERT_TRUE((S128)Q31MulRS(a, b, 30) == FloorShift(sab + ((S128)1 << 29), 30));
    TEST_ASSERT_TRUE((S128)Q31MulRU(a, ub, 31) == FloorShift(sau + ((S128)1 << 30), 31));
}

void test_PortableProducts_EqualTheExactProduct(void)
{
    uint32_t i;
    uint32_t j;
    for (i = 0u; i < sizeof kEdges / sizeof kEdges[0]; i++) {
        for (j = 0u; j < sizeof kEdges / sizeof kEdges[0]; j++) {
            CheckProducts(kEdges[i], kEdges[j]);
        }
    }
    for (i = 0u; i < (1u << 20); i++) {
        const uint64_t r = Next();
        CheckProducts((int32_t)(uint32_t)r, (int32_t)(uint32_t)(r >> 32));
    }
}

/* round(a·m / 2^sh), the magnitude rounded half up and the sign applied after */
static int Reference(int64_t a, uint32_t m, uint32_t sh, int64_t *out)
{
    const U128 mag = (U128)((a < 0) ? (0u - (uint64_t)a) : (uint64_t)a) * m;
    U128 q;
    if (sh == 0u) {
        q = mag;
    } else if (sh < 128u) {
        q = (mag + ((U128)1 << (sh - 1u))) >> sh;
    } else {
        q = 0u;
    }
    if (q >= ((U128)1 << 62)) {
        return 0;
    }
    *out = (a < 0) ? -(int64_t)q : (int64_t)q;
    return 1;
}

void test_MulShift_RoundsHalfUpExactly(void)
{
    uint32_t i;
    for (i = 0u; i < 400000u; i++) {
        const uint64_t r = Next();
        const int64_t a = (int64_t)(Next() >> (i % 40u)) * ((r & 1u) ? -1 : 1);
        const uint32_t m = (uint32_t)(r >> 32) | 0x80000000u;
        const uint32_t sh = (uint32_t)(r >> 8) % 91u;
        int64_t got = 0;
        int64_t want = 0;
        const int ok = Q31MulShift(a, m, sh, &got) ? 1 : 0;
        const int okRef = Reference(a, m, sh, &want);
        TEST_ASSERT_EQUAL_INT(okRef, ok);
        if (ok) {
            TEST_ASSERT_TRUE(got == want);
        }
    }
    /* ties: a·m = (2k + 1)·2^(sh - 1) rounds away from zero */
    {
        int64_t got = 0;
        TEST_ASSERT_TRUE(Q31MulShift(3, 0x80000000u, 32, &got));
        TEST_ASSERT_TRUE(got == 2); /* 1.5 -> 2 */
        TEST_ASSERT_TRUE(Q31MulShift(-3, 0x80000000u, 32, &got));
        TEST_ASSERT_TRUE(got == -2);
        TEST_ASSERT_TRUE(Q31MulShift((INT64_C(1) << 40) + 1, 0x80000000u, 32, &got));
        TEST_ASSERT_TRUE(got == (INT64_C(1) << 39) + 1); /* (2^40 + 1)/2 = 2^39 + 0.5 */
        TEST_ASSERT_FALSE(Q31MulShift(INT64_C(1) << 62, 0x80000000u, 31, &got));
        /* a result of exactly 2^62 is out of range on both paths: 2^31·2^31 (|a| < 2^32), and
         * (2^63 - 2^32 + 2)(2^31 + 1)/2^32 = 2^62 + 2^-31 (|a| >= 2^32); one less is taken */
        TEST_ASSERT_FALSE(Q31MulShift(INT64_C(1) << 31, 0x80000000u, 0, &got));
        TEST_ASSERT_TRUE(Q31MulShift((INT64_C(1) << 31) - 1, 0x80000000u, 0, &got));
        TEST_ASSERT_FALSE(Q31MulShift(INT64_MAX - (INT64_C(1) << 32) + 3, 0x80000001u, 32, &got));
        TEST_ASSERT_TRUE(Q31MulShift(INT64_MAX - (INT64_C(1) << 33), 0x80000001u, 32, &got));
    }
}

void test_ShiftRoundAndNormalise_Exact(void)
{
    uint32_t i;
    for (i = 0u; i < 200000u; i++) {
        const uint64_t v = Next() >> (i % 64u);
        const int32_t k = (int32_t)(Next() % 190u) - 62; /* the documented range [-62, 127] */
        uint64_t got = 0u;
        U128 want;
        const int ok = Q31ShiftRoundU64(v, k, &got) ? 1 : 0;
        if (k > 0) {
            want = (k >= 64) ? 0u : (((U128)v + ((U128)1 << (k - 1))) >> k);
        } else {
            want = (U128)v << (-k);
        }
        TEST_ASSERT_EQUAL_INT(want < ((U128)1 << 62) ? 1 : 0, ok);
        if (ok) {
            TEST_ASSERT_TRUE((U128)got == want);
        }
        if (v != 0u) {
            uint32_t mant = 0u;
            int32_t e = 0;
            const int bits = 64 - __builtin_clzll(v);
            U128 m;
            Q31Normalise(v, &mant, &e);
            /* mant = round(v / 2^(bits - 32)) (or v·2^(32 - bits)), renormalised on a carry */
            if (bits > 32) {
                m = ((U128)v + ((U128)1 << (bits - 33))) >> (bits - 32);
            } else {
                m = (U128)v << (32 - bits);
            }
            if (m > UINT32_MAX) {
                TEST_ASSERT_EQUAL_UINT32(0x80000000u, mant);
                TEST_ASSERT_EQUAL_INT32(bits - 31, e);
            } else {
                TEST_ASSERT_EQUAL_UINT32((uint32_t)m, mant);
                TEST_ASSERT_EQUAL_INT32(bits - 32, e);
            }
        }
    }
}

void test_SinCos_TablePointsAndQuadrantsExact(void)
{
    /* at a table point (angle = k·2^24) the Taylor terms vanish: the result is the table entry,
     * round(sin·2^30), independently computed here from libm (k = 0..255 over the full turn) */
    uint32_t k;
    for (k = 0u; k < 256u; k++) {
        const uint32_t angle = k << 24;
        const double rad = (double)angle / 4294967296.0 * 2.0 * 3.14159265358979323846;
        int32_t s = 0;
        int32_t c = 0;
        ConeattSinCos_q31(angle, &s, &c);
        TEST_ASSERT_EQUAL_INT32((int32_t)lround(sin(rad) * 1073741824.0), s);
        TEST_ASSERT_EQUAL_INT32((int32_t)lround(cos(rad) * 1073741824.0), c);
    }
}

void test_Polar_MagnitudeWithinBound(void)
{
    /* |v| = mag·2^-shift within 2^-25 relative, on random vectors of every scale */
    uint32_t i;
    for (i = 0u; i < 200000u; i++) {
        const uint64_t r = Next();
        const int32_t y = (int32_t)(uint32_t)r >> (i % 31u);
        const int32_t x = (int32_t)(uint32_t)(r >> 32) >> ((i / 31u) % 31u);
        uint32_t mag = 0u;
        int32_t shift = 0;
        double want;
        double got;
        (void)Q31Polar(y, x, &mag, &shift);
        want = sqrt((double)x * (double)x + (double)y * (double)y);
        got = ldexp((double)mag, -shift);
        if (want == 0.0) {
            TEST_ASSERT_EQUAL_UINT32(0u, mag);
        } else {
            TEST_ASSERT_TRUE(fabs(got - want) <= want * 2.9802322387695312e-8); /* 2^-25 */
        }
    }
}

/* One RK4 step without radial rates, exactly: ωy = ωz = 0 makes every stage's δ1', δ2' and
 * δ3' - ωx zero (the in-plane products are exact zeros), so δ1 and δ2 stay bit for bit and δ3
 * advances by ωx·h alone: 1 rad/s for h = 2/fs = 2 ms is 0.002/(2π) turn = 89,595,794.6·2^-48 turn
 * (computed here in double), within the h/6 constant's 2^-32 relative rounding (±21) + 1. */
void test_Update_SpinAloneExactlyOmegaTimesH(void)
{
    ConeattState_q31 st;
    ConeattSettings_q31 s = coneattSettingsDefault_q31;
    ConeattAttitude_q31 att;
    const ConeattVector3_q31 w = { CONEATT_Q31_RATE_ONE, 0, 0 };
    const double want = 0.002 / (2.0 * 3.14159265358979323846) * 281474976710656.0;
    double got;
    uint32_t k;
    s.correction = CONEATT_CORRECTION_NONE;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialise_q31(&st, &s));
    for (k = 0u; k < 3u; k++) {
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattUpdate_q31(&st, &w));
    }
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattGetAttitude_q31(&st, &att));
    TEST_ASSERT_EQUAL_UINT32(2u, att.sampleIndex);
    TEST_ASSERT_EQUAL_INT32(0, att.precession.revolutions);
    TEST_ASSERT_EQUAL_UINT32(s.initial.precession, att.precession.angle);
    TEST_ASSERT_EQUAL_UINT16(0u, att.precession.angleLow);
    TEST_ASSERT_EQUAL_UINT32(s.initial.nutation, att.nutation);
    TEST_ASSERT_EQUAL_INT32(0, att.spin.revolutions);
    got = (double)att.spin.angle * 65536.0 + (double)att.spin.angleLow;
    TEST_ASSERT_TRUE(fabs(got - want) <= 22.0);
}

/* sin δ2 falling below the limit inside a stage on the rotation path (δ2 moved by about -1000
 * BAM, well under the 2^16 BAM of the second-order rotation): refused, state unchanged. */
void test_Update_SingularNutationOnTheRotationPath(void)
{
    ConeattState_q31 st;
    ConeattState_q31 before;
    ConeattSettings_q31 s = coneattSettingsDefault_q31;
    /* δ2' = ωz at φ = 0: -1534 Q20 = -1.46e-3 rad/s moves δ2 by ~ -1000 BAM in 1/fs = 1 ms */
    const ConeattVector3_q31 w = { 0, 0, -1534 };
    s.initial.nutation = s.nutationLimit + 100u;
    s.correction = CONEATT_CORRECTION_NONE;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattInitialise_q31(&st, &s));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattUpdate_q31(&st, &w));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattUpdate_q31(&st, &w));
    memcpy(&before, &st, sizeof before);
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_SINGULAR_NUTATION, ConeattUpdate_q31(&st, &w));
    TEST_ASSERT_EQUAL_MEMORY(&before, &st, sizeof before);
}

/* The defaults as coneatt_q31.h documents them, each converted here independently. */
void test_Defaults_AsDocumented(void)
{
    const ConeattSettings_q31 *d = &coneattSettingsDefault_q31;
    const double turn = 4294967296.0;
    TEST_ASSERT_EQUAL_UINT32(1000u, d->sampleRateHz);
    TEST_ASSERT_EQUAL_UINT32(0u, d->initial.precession);
    TEST_ASSERT_EQUAL_UINT32((uint32_t)llround(5.0 / 360.0 * turn), d->initial.nutation);
    TEST_ASSERT_EQUAL_UINT32(0u, d->initial.spin);
    TEST_ASSERT_EQUAL_INT(CONEATT_CORRECTION_PAPER, d->correction);
    TEST_ASSERT_EQUAL_UINT32((uint32_t)llround(5.0 / 360.0 * turn), d->referenceNutation);
    TEST_ASSERT_EQUAL_UINT32((uint32_t)llround(0.05 / 360.0 * turn), d->nutationLimit);
    TEST_ASSERT_EQUAL_INT32((int32_t)lround(1e-3 * 1048576.0), d->minRadialRate);
    TEST_ASSERT_EQUAL_INT32((int32_t)lround(2000.0 * 1048576.0), d->maxRate);
}
