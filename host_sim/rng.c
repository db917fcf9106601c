/*
 * rng.c — xoshiro256** + splitmix64 seeding + polar-method normals with a deterministic log.
 * See rng.h for the reproducibility argument.
 */
#include "rng.h"

#include <float.h>
#include <math.h>
#include <string.h>

/* Bit-reproducibility needs every double operation rounded to binary64 (no x87 excess precision). */
#if !defined(FLT_EVAL_METHOD) || (FLT_EVAL_METHOD != 0)
#error "host_sim/rng.c needs FLT_EVAL_METHOD == 0 (binary64 evaluation) for reproducible deviates"
#endif

#define SPLITMIX_GAMMA 0x9E3779B97F4A7C15u
#define SPLITMIX_MUL1  0xBF58476D1CE4E5B9u
#define SPLITMIX_MUL2  0x94D049BB133111EBu

#define DBL_EXP_MASK   0x7FF0000000000000u
#define DBL_MANT_MASK  0x000FFFFFFFFFFFFFu
#define DBL_EXP_OF_ONE 0x3FF0000000000000u
#define DBL_EXP_BIAS   1023

/* ln 2 split in two: LN2_HI holds the top 32 significant bits of ln 2 (so e * LN2_HI is exact for
 * any binary64 exponent e), LN2_LO the rest (ln 2 - LN2_HI rounded to double). Derived with
 * Python's decimal module at 50 digits (see tests/unit/test_rng.c). */
static const double LN2_HI = 0x1.62e42feep-1;
static const double LN2_LO = 0x1.a39ef35793c76p-33;

/* The double just above √2: mantissas above it are halved so m lies in [√½, √2]. */
static const double SQRT2_UP = 1.4142135623730951;

const char *SimRngStatusName(SimRngStatus status)
{
    switch (status) {
    case SIM_RNG_OK: return "ok";
    case SIM_RNG_ERR_NULL_POINTER: return "null_pointer";
    case SIM_RNG_ERR_REJECTS: return "rejects";
    default: return "unknown_status";
    }
}

uint64_t SimSplitMix64(uint64_t *state)
{
    uint64_t z;
    if (state == NULL) {
        return 0u;
    }
    *state += SPLITMIX_GAMMA;
    z = *state;
    z = (z ^ (z >> 30)) * SPLITMIX_MUL1;
    z = (z ^ (z >> 27)) * SPLITMIX_MUL2;
    return z ^ (z >> 31);
}

SimRngStatus SimRngSeed(SimRng *rng, uint64_t seed)
{
    uint64_t sm = seed;
    uint32_t i;
    if (rng == NULL) {
        return SIM_RNG_ERR_NULL_POINTER;
    }
    for (i = 0u; i < 4u; ++i) {
        rng->s[i] = SimSplitMix64(&sm);
    }
    rng->spare = 0.0;
    rng->hasSpare = 0u;
    return SIM_RNG_OK;
}

static uint64_t rotl64(uint64_t x, uint32_t k)
{
    return (x << k) | (x >> (64u - k));
}

uint64_t SimRngNextU64(SimRng *rng)
{
    uint64_t result;
    uint64_t t;
    if (rng == NULL) {
        return 0u;
    }
    result = rotl64(rng->s[1] * 5u, 7u) * 9u;
    t = rng->s[1] << 17;
    rng->s[2] ^= rng->s[0];
    rng->s[3] ^= rng->s[1];
    rng->s[1] ^= rng->s[2];
    rng->s[0] ^= rng->s[3];
    rng->s[2] ^= t;
    rng->s[3] = rotl64(rng->s[3], 45u);
    return result;
}

SimRngStatus SimRngJump(SimRng *rng)
{
    /* the jump polynomial of xoshiro256 (Blackman & Vigna), bit i of word j = coefficient 64 j + i */
    static const uint64_t JUMP[4] = { 0x180ec6d33cfd0abau, 0xd5a61266f0c9392cu, 0xa9582618e03fc9aau,
                                      0x39abdc4529b1661cu };
    uint64_t acc[4] = { 0u, 0u, 0u, 0u };
    uint32_t w;
    uint32_t b;
    uint32_t i;
    if (rng == NULL) {
        return SIM_RNG_ERR_NULL_POINTER;
    }
    for (w = 0u; w < 4u; ++w) {
        for (b = 0u; b < 64u; ++b) {
            if (((JUMP[w] >> b) & 1u) != 0u) {
                for (i = 0u; i < 4u; ++i) {
                    acc[i] ^= rng->s[i];
                }
            }
            (void)SimRngNextU64(rng);
        }
    }
    for (i = 0u; i < 4u; ++i) {
        rng->s[i] = acc[i];
    }
    rng->spare = 0.0;
    rng->hasSpare = 0u;
    return SIM_RNG_OK;
}

SimRngStatus SimRngUniform(SimRng *rng, double *out)
{
    if ((rng == NULL) || (out == NULL)) {
        return SIM_RNG_ERR_NULL_POINTER;
    }
    *out = (double)(SimRngNextU64(rng) >> 11) * 0x1.0p-53;
    return SIM_RNG_OK;
}

double SimRngLog(double x)
{
    uint64_t bits;
    int32_t e;
    double m;
    double f;
    double s;
    double r;
    double de;

    if (x != x) {
        return x; /* NaN */
    }
    if (x < 0.0) {
        return (double)NAN;
    }
    if (x == 0.0) {
        return -(double)INFINITY;
    }
    if (x > DBL_MAX) {
        return x; /* +Inf */
    }
    memcpy(&bits, &x, sizeof bits);
    e = (int32_t)((bits & DBL_EXP_MASK) >> 52);
    if (e == 0) {
        /* subnormal: scale into the normal range (exact) */
        double y = x * 0x1.0p54;
        memcpy(&bits, &y, sizeof bits);
        e = (int32_t)((bits & DBL_EXP_MASK) >> 52) - 54;
    }
    e -= DBL_EXP_BIAS;
    bits = (bits & DBL_MANT_MASK) | DBL_EXP_OF_ONE;
    memcpy(&m, &bits, sizeof m); /* m in [1, 2) */
    if (m > SQRT2_UP) {
        m *= 0.5; /* exact */
        e += 1;
    }
    /* ln m = 2 atanh(f), f = (m - 1)/(m + 1), |f| <= 0.1716, s = f^2 <= 0.02944.
     * 2 atanh(f) = 2f + f * s * (2/3 + s (2/5 + s (2/7 + ...))): eleven terms, the first one left
     * out is below 2^-60 relative. m - 1 is exact (Sterbenz). */
    f = (m - 1.0) / (m + 1.0);
    s = f * f;
    r = 2.0 / 23.0;
    r = r * s + 2.0 / 21.0;
    r = r * s + 2.0 / 19.0;
    r = r * s + 2.0 / 17.0;
    r = r * s + 2.0 / 15.0;
    r = r * s + 2.0 / 13.0;
    r = r * s + 2.0 / 11.0;
    r = r * s + 2.0 / 9.0;
    r = r * s + 2.0 / 7.0;
    r = r * s + 2.0 / 5.0;
    r = r * s + 2.0 / 3.0;
    r = r * s;
    de = (double)e;
    return de * LN2_HI + ((f * r + de * LN2_LO) + 2.0 * f);
}

SimRngStatus SimRngNormal(SimRng *rng, double *out)
{
    uint32_t tries;
    if ((rng == NULL) || (out == NULL)) {
        return SIM_RNG_ERR_NULL_POINTER;
    }
    if (rng->hasSpare != 0u) {
        rng->hasSpare = 0u;
        *out = rng->spare;
        return SIM_RNG_OK;
    }
    for (tries = 0u; tries < SIM_RNG_MAX_TRIES; ++tries) {
        /* u, v uniform on [-1, 1): k * 2^-52 - 1 with k the top 53 bits (exact) */
        const double u = (double)(SimRngNextU64(rng) >> 11) * 0x1.0p-52 - 1.0;
        const double v = (double)(SimRngNextU64(rng) >> 11) * 0x1.0p-52 - 1.0;
        const double s = u * u + v * v;
        if ((s < 1.0) && (s > 0.0)) {
            const double factor = sqrt((-2.0 * SimRngLog(s)) / s);
            *out = u * factor;
            rng->spare = v * factor;
            rng->hasSpare = 1u;
            return SIM_RNG_OK;
        }
    }
    return SIM_RNG_ERR_REJECTS;
}
