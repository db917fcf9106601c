/*
 * rng.h — seedable, platform-independent random numbers for the host simulators.
 *
 * Generator: xoshiro256** (Blackman & Vigna), its 256-bit state filled from the 64-bit seed by
 * splitmix64. Uniform doubles take the top 53 bits. Standard normal deviates use Marsaglia's polar
 * method with a logarithm of our own (SimRngLog: exponent taken from the IEEE bits, mantissa
 * reduced to [√½, √2), atanh series with fixed terms), so no libm transcendental function whose last
 * bit differs between glibc, newlib and musl is involved; the only libm call is sqrt, which IEEE 754
 * requires to be correctly rounded. With IEEE binary64 arithmetic evaluated in double
 * (FLT_EVAL_METHOD == 0, checked at compile time) and no contraction (-ffp-contract=off), one seed
 * gives bit-identical outputs on every platform.
 */
#ifndef SIM_RNG_H
#define SIM_RNG_H

#include <stdint.h>

typedef struct {
    uint64_t s[4];     /* xoshiro256** state */
    double spare;      /* second deviate of the last polar pair */
    uint32_t hasSpare; /* 1: spare holds an unused deviate */
} SimRng;

typedef enum {
    SIM_RNG_OK = 0,
    SIM_RNG_ERR_NULL_POINTER = 1, /* a pointer argument was NULL */
    SIM_RNG_ERR_REJECTS = 2 /* polar method rejected SIM_RNG_MAX_TRIES pairs in a row (p < 1e-40) */
} SimRngStatus;

/* Human-readable name of a status (static string, never NULL). */
const char *SimRngStatusName(SimRngStatus status);

/* Bound on the polar method's rejection loop: P(all rejected) = (1 - π/4)^64 ≈ 2e-43. */
#define SIM_RNG_MAX_TRIES 64u

/* One splitmix64 step: advances *state and returns the next output. */
uint64_t SimSplitMix64(uint64_t *state);

/* Seeds the generator (any seed, 0 included). */
SimRngStatus SimRngSeed(SimRng *rng, uint64_t seed);

/* Advances the generator by 2^128 outputs (the xoshiro256 jump polynomial): a second stream from
 * the same seed that never overlaps the first in any run (e.g. the gyro's rate random walk). The
 * cached spare normal is dropped. */
SimRngStatus SimRngJump(SimRng *rng);

/* Next raw 64-bit output of xoshiro256**. rng must not be NULL (returns 0 if it is). */
uint64_t SimRngNextU64(SimRng *rng);

/* Uniform double in [0, 1), multiples of 2^-53. */
SimRngStatus SimRngUniform(SimRng *rng, double *out);

/* Standard normal deviate N(0, 1) (polar method; deviates come in pairs, the second is cached). */
SimRngStatus SimRngNormal(SimRng *rng, double *out);

/* Natural logarithm, deterministic (see above). For x > 0 finite; returns -Inf for x == 0,
 * NaN for x < 0 or NaN, +Inf for +Inf. Accuracy: within 2 ulp of the exact value. */
double SimRngLog(double x);

#endif /* SIM_RNG_H */
