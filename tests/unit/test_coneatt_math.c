/*
 * test_coneatt_math.c — maximum error of lib/coneatt's own float32 math primitives
 * (lib/coneatt/src/coneatt_math.inc, compiled here from the same source with the float32 twin's
 * macros), against the C library in double precision on the same float inputs.
 *
 * Grids (make test: every STRIDE-th float, STRIDE = 16; with CONEATT_MATH_EXHAUSTIVE=1 in the
 * environment, `make math-exhaustive`, STRIDE = 1, i.e. every float):
 *   SinCosKernel  the floats of [2^-40, π/4]
 *   SinCos        the floats of [2^-12, 8] (every 64·STRIDE-th below, down to 2^-40), every
 *                 4096th float of (8, 2e5] (one reduction by π/2), a geometric grid of
 *                 (2e5, 6.7e9] (whole turns first); odd/even symmetry checked on a subset
 *   Atan2         the float ratios y/x in [2^-12, 1] with x = 1 (the polynomial and both octant
 *                 branches), then a ring of 65536 directions in all four quadrants at twelve
 *                 magnitudes from 1e-6 to 1e5
 * The bounds asserted are the ones stated in coneatt_math.inc's header, a little above the
 * exhaustive measurement (printed).
 */
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "unity.h"

#define CA_REAL       float
#define CA_NAME(name) name##_t32
#define CA_C(literal) literal##f
#define CA_FMA        fmaf
#define CA_FABS       fabsf
#define CA_OWN_MATH   1
#include "coneatt_math.inc"

void tearDown(void) {}

static float NextUp(float x)
{
    return nextafterf(x, INFINITY);
}

static uint32_t stride = 16u;

void setUp(void)
{
    const char *e = getenv("CONEATT_MATH_EXHAUSTIVE");
    stride = (e != NULL && e[0] == '1') ? 1u : 16u;
}

/* the stride-th float above x */
static float Next(float x)
{
    uint32_t bits;
    (void)memcpy(&bits, &x, sizeof bits);
    bits += stride;
    (void)memcpy(&x, &bits, sizeof x);
    return x;
}

/* ulp of a float value (of its binade; the smallest normal's below) */
static double Ulp(double v)
{
    int e;
    const double a = fabs(v);
    if (a < 1.17549435e-38) {
        return ldexp(1.0, -149);
    }
    (void)frexp(a, &e);
    return ldexp(1.0, e - 24);
}

typedef struct {
    double maxAbs;
    double maxUlp;
    double at;
} ErrStat;

static void Note(ErrStat *st, double got, double ref, double x)
{
    const double abserr = fabs(got - ref);
    const double ulps = abserr / Ulp(ref);
    if (abserr > st->maxAbs) {
        st->maxAbs = abserr;
        st->at = x;
    }
    if (ulps > st->maxUlp) {
        st->maxUlp = ulps;
    }
}

static void CheckSinCosAt(float x, ErrStat *s, ErrStat *c)
{
    float sv;
    float cv;
    TEST_ASSERT_TRUE(SinCos_t32(x, &sv, &cv));
    Note(s, (double)sv, sin((double)x), (double)x);
    Note(c, (double)cv, cos((double)x), (double)x);
}

void test_SinCosKernel_EveryFloatUpToQuarterPi(void)
{
    ErrStat s = { 0.0, 0.0, 0.0 };
    ErrStat cm = { 0.0, 0.0, 0.0 };
    const float top = 0.785398185f; /* float(π/4) rounds up */
    float r;
    uint64_t n = 0u;
    for (r = ldexpf(1.0f, -40); r <= top; r = Next(r)) {
        float sv;
        float cm1;
        double ref;
        SinCosKernel_t32(r, &sv, &cm1);
        Note(&s, (double)sv, sin((double)r), (double)r);
        ref = -2.0 * sin(0.5 * (double)r) * sin(0.5 * (double)r);
        if (fabs((double)cm1 - ref) > cm.maxAbs) {
            cm.maxAbs = fabs((double)cm1 - ref);
            cm.at = (double)r;
        }
        /* odd and even exactly */
        if ((n & 7u) == 0u) {
            float sn;
            float cn;
            SinCosKernel_t32(-r, &sn, &cn);
            TEST_ASSERT_TRUE(sn == -sv && cn == cm1);
        }
        n++;
    }
    printf("  SinCosKernel, %llu floats (stride %u) in [2^-40, pi/4]: sin max %.3g abs, %.3g ulp "
           "(at %.9g); "
           "cos-1 max %.3g abs (at %.9g)\n",
           (unsigned long long)n, stride, s.maxAbs, s.maxUlp, s.at, cm.maxAbs, cm.at);
    TEST_ASSERT_TRUE(s.maxUlp <= 1.0);
    TEST_ASSERT_TRUE(s.maxAbs <= 6.0e-8);
    TEST_ASSERT_TRUE(cm.maxAbs <= 6.0e-8);
}

void test_SinCos_EveryFloatUpTo8_DenseTo1e5(void)
{
    ErrStat s = { 0.0, 0.0, 0.0 };
    ErrStat c = { 0.0, 0.0, 0.0 };
    ErrStat sFar = { 0.0, 0.0, 0.0 };
    ErrStat cFar = { 0.0, 0.0, 0.0 };
    float x;
    uint64_t n = 0u;
    uint32_t bits;
    for (x = ldexpf(1.0f, -40); x < ldexpf(1.0f, -12); x = NextUp(x)) {
        /* below 2^-12 sin x = x and cos x = 1 to float precision: every 64th float */
        uint32_t k;
        CheckSinCosAt(x, &s, &c);
        for (k = 0u; k < 63u; k++) {
            x = Next(x);
        }
    }
    for (x = ldexpf(1.0f, -12); x <= 8.0f; x = Next(x)) {
        CheckSinCosAt(x, &s, &c);
        if ((n & 7u) == 0u) {
            float sp;
            float cp;
            float sn;
            float cn;
            TEST_ASSERT_TRUE(SinCos_t32(x, &sp, &cp));
            TEST_ASSERT_TRUE(SinCos_t32(-x, &sn, &cn));
            TEST_ASSERT_TRUE(sn == -sp && cn == cp);
        }
        n++;
    }
    (void)memcpy(&bits, &x, sizeof bits);
    while (x <= 2.0e5f) {
        CheckSinCosAt(x, &sFar, &cFar);
        bits += 4096u;
        (void)memcpy(&x, &bits, sizeof x);
    }
    printf("  SinCos, %llu floats (stride %u) in [2^-12, 8]: sin max %.3g abs %.3g ulp (at %.9g), "
           "cos max %.3g "
           "abs %.3g ulp (at %.9g)\n",
           (unsigned long long)n, stride, s.maxAbs, s.maxUlp, s.at, c.maxAbs, c.maxUlp, c.at);
    printf("  SinCos, every 4096th float in (8, 2e5]: sin max %.3g abs (at %.9g), cos max %.3g abs "
           "(at %.9g)\n",
           sFar.maxAbs, sFar.at, cFar.maxAbs, cFar.at);
    TEST_ASSERT_TRUE(s.maxAbs <= 1.2e-7 && c.maxAbs <= 1.2e-7);
    TEST_ASSERT_TRUE(sFar.maxAbs <= 1.3e-7 && cFar.maxAbs <= 1.3e-7);
}

/* Beyond the fast path's 2e5 rad: reduction by whole turns first. The error grows with |x| (the
 * float 2π's rounding, times the turns): measured on a geometric grid up to the domain's end. */
void test_SinCos_WideArguments_RefusedBeyondDomain(void)
{
    float sv = 7.0f;
    float cv = 7.0f;
    double worstMid = 0.0;
    double worstTop = 0.0;
    double x;
    for (x = 2.0e5; x <= 6.7e9; x *= 1.0000371) {
        const float xf = (float)x;
        double e;
        TEST_ASSERT_TRUE(SinCos_t32(xf, &sv, &cv));
        TEST_ASSERT_TRUE(SinCos_t32(-xf, &sv, &cv));
        e = fabs((double)sv - sin(-(double)xf)) + fabs((double)cv - cos((double)xf));
        if (x < 1.0e7 && e > worstMid) {
            worstMid = e;
        }
        if (e > worstTop) {
            worstTop = e;
        }
    }
    printf("  SinCos wide: max |dsin| + |dcos| %.3g on (2e5, 1e7], %.3g up to 6.7e9\n", worstMid,
           worstTop);
    TEST_ASSERT_TRUE(worstMid <= 1.0e-6);
    TEST_ASSERT_TRUE(worstTop <= 5.0e-5);
    TEST_ASSERT_TRUE(SinCos_t32(6.7e9f, &sv, &cv));
    TEST_ASSERT_FALSE(SinCos_t32(NextUp(6.7e9f), &sv, &cv));
    TEST_ASSERT_TRUE(sv == 0.0f && cv == 1.0f);
    TEST_ASSERT_FALSE(SinCos_t32(-INFINITY, &sv, &cv));
    TEST_ASSERT_FALSE(SinCos_t32(NAN, &sv, &cv));
}

/* SinCosPair is SinCos twice, bit for bit, on both paths (fast, wide) and on refusal. */
void test_SinCosPair_EqualsSinCosTwice(void)
{
    static const float xs[] = { 0.0f,  1e-30f,    0.7f,   -2.5f,   3.14159274f,
                                -6.3f, 150000.0f, 3.0e5f, -4.0e9f, 7.0e9f };
    size_t i;
    size_t j;
    for (i = 0u; i < sizeof xs / sizeof xs[0]; i++) {
        for (j = 0u; j < sizeof xs / sizeof xs[0]; j++) {
            float s1;
            float c1;
            float s2;
            float c2;
            float a1;
            float b1;
            float a2;
            float b2;
            const bool okPair = SinCosPair_t32(xs[i], &s1, &c1, xs[j], &s2, &c2);
            const bool ok1 = SinCos_t32(xs[i], &a1, &b1);
            const bool ok2 = ok1 && SinCos_t32(xs[j], &a2, &b2);
            TEST_ASSERT_TRUE(okPair == (ok1 && ok2));
            if (okPair) {
                TEST_ASSERT_TRUE(s1 == a1 && c1 == b1 && s2 == a2 && c2 == b2);
            }
        }
    }
}

void test_Rotate_SmallAndLargeTurns(void)
{
    /* (cos a, sin a) turned by d against cos/sin of a + d in double, a and d on a grid */
    double worst = 0.0;
    int i;
    int j;
    for (i = -64; i <= 64; i++) {
        const double a = (double)i * 0.049;
        for (j = -400; j <= 400; j++) {
            const double d = (double)j * (double)j * (double)j * 3.1e-8; /* to ±1.98 rad */
            float c = (float)cos(a);
            float s = (float)sin(a);
            const double c0 = (double)c;
            const double s0 = (double)s;
            double e;
            float c2 = c;
            float s2 = s;
            float c3 = c;
            float s3 = s;
            TEST_ASSERT_TRUE(RotateAny_t32((float)d, &c, &s));
            /* reference: the same float start (c0, s0) turned exactly by float(d) */
            e = fabs((double)c - (c0 * cos((double)(float)d) - s0 * sin((double)(float)d))) +
                fabs((double)s - (s0 * cos((double)(float)d) + c0 * sin((double)(float)d)));
            if (e > worst) {
                worst = e;
            }
            /* the inline variants: RotateSmall is RotateAny; RotateMid takes the kernel also
             * below 2^-10 (as accurate, not the same bits) */
            TEST_ASSERT_TRUE(RotateSmall_t32((float)d, &c2, &s2));
            TEST_ASSERT_TRUE(RotateMid_t32((float)d, &c3, &s3));
            TEST_ASSERT_TRUE(c2 == c && s2 == s);
            e = fabs((double)c3 - (c0 * cos((double)(float)d) - s0 * sin((double)(float)d))) +
                fabs((double)s3 - (s0 * cos((double)(float)d) + c0 * sin((double)(float)d)));
            if (e > worst) {
                worst = e;
            }
        }
    }
    printf("  Rotate: max |error| (c + s) %.3g over 129 x 801 (angle, turn) pairs\n", worst);
    TEST_ASSERT_TRUE(worst <= 3.0e-7);
    {
        float c = 1.0f;
        float s = 0.0f;
        TEST_ASSERT_FALSE(RotateAny_t32(1.0e10f, &c, &s));
        TEST_ASSERT_TRUE(c == 1.0f && s == 0.0f);
    }
}

void test_Atan2_EveryFloatRatio_AndAllQuadrants(void)
{
    ErrStat ratio = { 0.0, 0.0, 0.0 };
    ErrStat ring = { 0.0, 0.0, 0.0 };
    float y;
    uint64_t n = 0u;
    int k;
    int m;
    for (y = ldexpf(1.0f, -12); y <= 1.0f; y = Next(y)) {
        Note(&ratio, (double)Atan2_t32(y, 1.0f), atan2((double)y, 1.0), (double)y);
        n++;
    }
    for (m = 0; m < 12; m++) {
        const double mag = 1.0e-6 * pow(10.0, (double)m * 11.0 / 11.0);
        for (k = 0; k < 65536; k++) {
            const double th = -3.14159265358979 + 6.28318530717958 * ((double)k + 0.5) / 65536.0;
            const float xf = (float)(mag * cos(th));
            const float yf = (float)(mag * sin(th));
            Note(&ring, (double)Atan2_t32(yf, xf), atan2((double)yf, (double)xf), th);
        }
    }
    printf("  Atan2: %llu float ratios (stride %u) y/x in [2^-12, 1]: max %.3g rad abs, %.3g ulp "
           "(at %.9g); "
           "12 x 65536 directions, |v| 1e-6..1e5: max %.3g rad (at %.6f)\n",
           (unsigned long long)n, stride, ratio.maxAbs, ratio.maxUlp, ratio.at, ring.maxAbs,
           ring.at);
    TEST_ASSERT_TRUE(ratio.maxAbs <= 1.2e-7);
    TEST_ASSERT_TRUE(ring.maxAbs <= 3.0e-7);
    TEST_ASSERT_TRUE(Atan2_t32(0.0f, 0.0f) == 0.0f);
    TEST_ASSERT_TRUE(fabs((double)Atan2_t32(0.0f, -1.0f) - 3.14159265358979) < 2.4e-7);
    TEST_ASSERT_TRUE(fabs((double)Atan2_t32(-1.0f, 0.0f) + 1.5707963267949) < 2.4e-7);
}
