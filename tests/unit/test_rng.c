/*
 * test_rng.c — host_sim/rng.c: exact outputs against an independent reference, log accuracy,
 * statistics of the deviates.
 *
 * The expected values were computed once by this independent Python reimplementation (Python
 * floats are IEEE binary64 with correctly rounded + - * / and sqrt, no contraction, so it gives
 * the bit-exact values the C code must reproduce on every platform):
 *
 *   import math, struct
 *   M = (1 << 64) - 1
 *   def splitmix(state):
 *       state = (state + 0x9E3779B97F4A7C15) & M
 *       z = state
 *       z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M
 *       z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M
 *       return state, z ^ (z >> 31)
 *   def rotl(x, k): return ((x << k) | (x >> (64 - k))) & M
 *   class X:
 *       def __init__(self, seed):
 *           st = seed; self.s = []
 *           for _ in range(4):
 *               st, z = splitmix(st); self.s.append(z)
 *           self.spare = None
 *       def u64(self):
 *           s = self.s
 *           r = (rotl((s[1] * 5) & M, 7) * 9) & M
 *           t = (s[1] << 17) & M
 *           s[2] ^= s[0]; s[3] ^= s[1]; s[1] ^= s[2]; s[0] ^= s[3]; s[2] ^= t; s[3] = rotl(s[3], 45)
 *           return r
 *       def normal(self):
 *           if self.spare is not None:
 *               v = self.spare; self.spare = None; return v
 *           for _ in range(64):
 *               u = float(self.u64() >> 11) * 2.0**-52 - 1.0
 *               v = float(self.u64() >> 11) * 2.0**-52 - 1.0
 *               s = u * u + v * v
 *               if 0.0 < s < 1.0:
 *                   f = math.sqrt((-2.0 * detlog(s)) / s)
 *                   self.spare = v * f
 *                   return u * f
 *   LN2_HI = float.fromhex('0x1.62e42feep-1'); LN2_LO = float.fromhex('0x1.a39ef35793c76p-33')
 *   def detlog(x):                      # frexp here, bit fields in C: same m and e
 *       m, e = math.frexp(x); m *= 2.0; e -= 1
 *       if m > 1.4142135623730951: m *= 0.5; e += 1
 *       f = (m - 1.0) / (m + 1.0); s = f * f
 *       r = 2.0 / 23.0
 *       for d in (21, 19, 17, 15, 13, 11, 9, 7, 5, 3): r = r * s + 2.0 / d
 *       r = r * s
 *       return float(e) * LN2_HI + ((f * r + float(e) * LN2_LO) + 2.0 * f)
 *
 * LN2_HI/LN2_LO: ln 2 from Python's decimal module (60 digits), the double nearest it with its low
 * 21 mantissa bits cleared, and the rest rounded. splitmix64(0)'s first output 0xE220A8397B1DCDAF
 * is also the published reference value of Vigna's splitmix64.c.
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "rng.h"
#include "unity.h"

void setUp(void) {}
void tearDown(void) {}

static uint64_t bitsOf(double x)
{
    uint64_t b;
    memcpy(&b, &x, sizeof b);
    return b;
}

/* distance in units in the last place between two finite doubles of the same sign */
static uint64_t ulpDistance(double a, double b)
{
    const uint64_t ba = bitsOf(a);
    const uint64_t bb = bitsOf(b);
    return (ba > bb) ? (ba - bb) : (bb - ba);
}

void test_splitmix64_reference(void)
{
    uint64_t st = 0u;
    TEST_ASSERT_EQUAL_HEX64(0xE220A8397B1DCDAFull, SimSplitMix64(&st));
    TEST_ASSERT_EQUAL_HEX64(0x6E789E6AA1B965F4ull, SimSplitMix64(&st));
    TEST_ASSERT_EQUAL_HEX64(0u, SimSplitMix64(NULL));
}

void test_seed_fills_state_from_splitmix(void)
{
    SimRng r;
    TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngSeed(&r, 1u));
    TEST_ASSERT_EQUAL_HEX64(0x910A2DEC89025CC1ull, r.s[0]);
    TEST_ASSERT_EQUAL_HEX64(0xBEEB8DA1658EEC67ull, r.s[1]);
    TEST_ASSERT_EQUAL_HEX64(0xF893A2EEFB32555Eull, r.s[2]);
    TEST_ASSERT_EQUAL_HEX64(0x71C18690EE42C90Bull, r.s[3]);
    TEST_ASSERT_EQUAL_INT(SIM_RNG_ERR_NULL_POINTER, SimRngSeed(NULL, 1u));
}

void test_xoshiro_outputs_seed_1(void)
{
    static const uint64_t expected[4] = { 0xB3F2AF6D0FC710C5ull, 0x853B559647364CEAull,
                                          0x92F89756082A4514ull, 0x642E1C7BC266A3A7ull };
    SimRng r;
    uint32_t i;
    TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngSeed(&r, 1u));
    for (i = 0u; i < 4u; ++i) {
        TEST_ASSERT_EQUAL_HEX64(expected[i], SimRngNextU64(&r));
    }
}

void test_xoshiro_outputs_other_seeds(void)
{
    SimRng r;
    TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngSeed(&r, 0xDEADBEEFu));
    TEST_ASSERT_EQUAL_HEX64(0xC5555444A74D7E83ull, SimRngNextU64(&r));
    TEST_ASSERT_EQUAL_HEX64(0x65C30D37B4B16E38ull, SimRngNextU64(&r));
    TEST_ASSERT_EQUAL_HEX64(0x54F773200A4EFA23ull, SimRngNextU64(&r));
    TEST_ASSERT_EQUAL_HEX64(0x429AED75FB958AF7ull, SimRngNextU64(&r));
    TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngSeed(&r, 42u));
    TEST_ASSERT_EQUAL_HEX64(0x15780B2E0C2EC716ull, SimRngNextU64(&r));
    TEST_ASSERT_EQUAL_HEX64(0x6104D9866D113A7Eull, SimRngNextU64(&r));
}

void test_uniform_values_seed_7(void)
{
    static const double expected[3] = { 0.7005764821796896, 0.2787512294737843,
                                        0.8396274618764198 };
    SimRng r;
    uint32_t i;
    double u = -1.0;
    TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngSeed(&r, 7u));
    for (i = 0u; i < 3u; ++i) {
        TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngUniform(&r, &u));
        TEST_ASSERT_EQUAL_HEX64(bitsOf(expected[i]), bitsOf(u));
    }
    TEST_ASSERT_EQUAL_INT(SIM_RNG_ERR_NULL_POINTER, SimRngUniform(&r, NULL));
}

void test_normals_bit_exact_seed_1(void)
{
    static const uint64_t expected[6] = { 0x3FFE267C87AC62EBull, 0x3FC84ABD879D0E18ull,
                                          0x3FF4D55C9633557Cull, 0xBFFE8D0B0399EE9Cull,
                                          0x3FDC0D732AE4B3DDull, 0xBFE95ABEA9281847ull };
    SimRng r;
    uint32_t i;
    double z = 0.0;
    TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngSeed(&r, 1u));
    for (i = 0u; i < 6u; ++i) {
        TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngNormal(&r, &z));
        TEST_ASSERT_EQUAL_HEX64(expected[i], bitsOf(z));
    }
    /* the 1001st deviate: the stream stays exact */
    TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngSeed(&r, 1u));
    for (i = 0u; i < 1000u; ++i) {
        TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngNormal(&r, &z));
    }
    TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngNormal(&r, &z));
    TEST_ASSERT_EQUAL_HEX64(0x3FE1CE40CE774A71ull, bitsOf(z));
}

void test_normals_bit_exact_seed_42(void)
{
    static const double expected[6] = { -0.7262191382447857, -0.21119691823195985,
                                        0.2216227015035933,  0.5227716877560146,
                                        0.46417731016247366, 0.7409788916865562 };
    SimRng r;
    uint32_t i;
    double z = 0.0;
    TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngSeed(&r, 42u));
    for (i = 0u; i < 6u; ++i) {
        TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngNormal(&r, &z));
        TEST_ASSERT_EQUAL_HEX64(bitsOf(expected[i]), bitsOf(z));
    }
    TEST_ASSERT_EQUAL_INT(SIM_RNG_ERR_NULL_POINTER, SimRngNormal(NULL, &z));
}

void test_log_exact_values(void)
{
    TEST_ASSERT_EQUAL_HEX64(bitsOf(0.0), bitsOf(SimRngLog(1.0)));
    /* ln 0.5 = -ln 2: the double nearest ln 2 is 0x3FE62E42FEFA39EF */
    TEST_ASSERT_EQUAL_HEX64(0xBFE62E42FEFA39EFull, bitsOf(SimRngLog(0.5)));
    TEST_ASSERT_EQUAL_HEX64(0x3FE62E42FEFA39EFull, bitsOf(SimRngLog(2.0)));
    /* reference outputs of the Python detlog above */
    TEST_ASSERT_EQUAL_HEX64(0xBFD269621134DB92ull, bitsOf(SimRngLog(0.75)));
    TEST_ASSERT_EQUAL_HEX64(0xC085963447F87FB5ull, bitsOf(SimRngLog(1e-300)));
    TEST_ASSERT_EQUAL_HEX64(0xC0874385446D71C3ull, bitsOf(SimRngLog(5e-324))); /* subnormal */
    TEST_ASSERT_EQUAL_HEX64(0x40277281CAD8A844ull, bitsOf(SimRngLog(123456.789)));
    TEST_ASSERT_TRUE(isinf(SimRngLog(0.0)) && (SimRngLog(0.0) < 0.0));
    TEST_ASSERT_TRUE(isnan(SimRngLog(-1.0)));
    TEST_ASSERT_TRUE(isnan(SimRngLog((double)NAN)));
    TEST_ASSERT_TRUE(isinf(SimRngLog((double)INFINITY)) && (SimRngLog((double)INFINITY) > 0.0));
}

/* Against the platform's libm log (an independent implementation), over many magnitudes. */
void test_log_within_2_ulp_of_libm(void)
{
    uint64_t worst = 0u;
    uint32_t i;
    SimRng r;
    double u = 0.0;
    TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngSeed(&r, 99u));
    for (i = 0u; i < 200000u; ++i) {
        double x;
        double ours;
        double ref;
        uint64_t d;
        TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngUniform(&r, &u));
        if (i < 100000u) {
            x = ldexp(0.5 + 0.5 * u, (int)(i % 2000u) - 1000); /* 2^-1001 .. 2^999 */
        } else {
            x = 0.5 + 1.5 * u; /* near 1, where the atanh series works hardest */
        }
        ours = SimRngLog(x);
        ref = log(x);
        if ((ref == 0.0) || (ours == 0.0)) {
            TEST_ASSERT_EQUAL_DOUBLE(ref, ours);
            continue;
        }
        TEST_ASSERT_TRUE((ours < 0.0) == (ref < 0.0));
        d = ulpDistance(ours, ref);
        if (d > worst) {
            worst = d;
        }
    }
    TEST_ASSERT_TRUE_MESSAGE(worst <= 2u, "SimRngLog more than 2 ulp from libm log");
}

void test_same_seed_same_stream_different_seed_differs(void)
{
    SimRng a;
    SimRng b;
    SimRng c;
    uint32_t i;
    uint32_t differ = 0u;
    TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngSeed(&a, 12345u));
    TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngSeed(&b, 12345u));
    TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngSeed(&c, 12346u));
    for (i = 0u; i < 1000u; ++i) {
        double za = 0.0;
        double zb = 0.0;
        double zc = 0.0;
        TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngNormal(&a, &za));
        TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngNormal(&b, &zb));
        TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngNormal(&c, &zc));
        TEST_ASSERT_EQUAL_HEX64(bitsOf(za), bitsOf(zb));
        differ += (bitsOf(za) != bitsOf(zc)) ? 1u : 0u;
    }
    TEST_ASSERT_TRUE(differ > 990u);
}

void test_uniform_statistics(void)
{
    const uint32_t n = 1000000u;
    SimRng r;
    uint32_t i;
    double sum = 0.0;
    double mn = 1.0;
    double mx = 0.0;
    TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngSeed(&r, 2024u));
    for (i = 0u; i < n; ++i) {
        double u = -1.0;
        TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngUniform(&r, &u));
        TEST_ASSERT_TRUE((u >= 0.0) && (u < 1.0));
        sum += u;
        mn = (u < mn) ? u : mn;
        mx = (u > mx) ? u : mx;
    }
    /* mean 1/2, σ of the mean sqrt(1/12/n) = 2.9e-4: 5σ bound */
    TEST_ASSERT_DOUBLE_WITHIN(5.0 * sqrt(1.0 / 12.0 / (double)n), 0.5, sum / (double)n);
    TEST_ASSERT_TRUE(mn < 1e-5);
    TEST_ASSERT_TRUE(mx > 1.0 - 1e-5);
}

/* 1e6 normals: mean, variance, kurtosis and P(|z| < 1) within 5 standard errors. */
void test_normal_statistics(void)
{
    const uint32_t n = 1000000u;
    SimRng r;
    uint32_t i;
    double s1 = 0.0;
    double s2 = 0.0;
    double s4 = 0.0;
    uint32_t inside = 0u;
    double mean;
    double var;
    double kurt;
    double p1;
    const double pExpected = 0.682689492137086; /* erf(1/sqrt 2) */
    TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngSeed(&r, 777u));
    for (i = 0u; i < n; ++i) {
        double z = 0.0;
        TEST_ASSERT_EQUAL_INT(SIM_RNG_OK, SimRngNormal(&r, &z));
        s1 += z;
        s2 += z * z;
        s4 += z * z * z * z;
        inside += (fabs(z) < 1.0) ? 1u : 0u;
    }
    mean = s1 / (double)n;
    var = s2 / (double)n - mean * mean;
    kurt = (s4 / (double)n) / (var * var);
    p1 = (double)inside / (double)n;
    TEST_ASSERT_DOUBLE_WITHIN(5.0 / sqrt((double)n), 0.0, mean);
    TEST_ASSERT_DOUBLE_WITHIN(5.0 * sqrt(2.0 / (double)n), 1.0, var);
    TEST_ASSERT_DOUBLE_WITHIN(5.0 * sqrt(96.0 / (double)n), 3.0, kurt);
    TEST_ASSERT_DOUBLE_WITHIN(5.0 * sqrt(pExpected * (1.0 - pExpected) / (double)n), pExpected, p1);
}
