/*
 * coneatt_q31_internal.h — private to the q31 twin (coneatt_q31_prim.c, coneatt_q31_eq.c,
 * coneatt_q31.c): the integer helpers every part uses, written once, and the internal interfaces
 * between the three parts. Not installed; not part of the public API. The Q formats of every
 * variable are tabled at the top of coneatt_q31.c.
 *
 * Multiplication. Every product of the hot path is a 32x32-bit product Q31MulU64. On Armv7-M and
 * the host it is one UMULL/MUL; Armv6-M (Cortex-M0/M0+) has no 32x32 -> 64 multiply, and there
 * Q31MulU64 is written with four 16x16 MULS and carries (__aeabi_lmul would multiply 64x64). Both
 * forms give the same bits (the unit test compares the 16-bit form, built on the host with
 * Q31_PORTABLE_MUL, with the 64-bit product on random and boundary operands), so host, M0, M3 and
 * M4F results stay bit-identical. The rounded products Q31MulRS/Q31MulRU are built on it.
 */
#ifndef CONEATT_Q31_INTERNAL_H
#define CONEATT_Q31_INTERNAL_H

#include <stddef.h> /* NULL */

#include "coneatt.h"

#define Q31_GUARD 0x51333143u /* "Q31C" */

/* Bounds (see the table in coneatt_q31.c). */
#define Q31_T48_BOUND  (INT64_C(1) << 62)   /* angle increments (T48) */
#define Q31_RATE_MAX   ((int64_t)INT32_MAX) /* every Q20 rate of a stage */
#define Q31_CORR_BOUND (INT64_C(1) << 33)   /* Δε/h (Q20): 8192 rad/s */
#define Q31_TURN_T48   (INT64_C(1) << 48)

/* floor(v / 2^s), 0 <= s <= 63: an arithmetic shift. C99 leaves >> of a negative value
 * implementation-defined; gcc and clang (the project's compilers) shift arithmetically, and the
 * bit-identical target test and the dense grids of the unit test would show anything else
 * (docs/MISRA.md, MD-10.1). */
static inline int64_t Q31Asr64(int64_t v, uint32_t s)
{
    return v >> s;
}

/* round(v / 2^s) (halves up), 1 <= s <= 62, |v| < 2^62. */
static inline int64_t Q31RoundAsr64(int64_t v, uint32_t s)
{
    return Q31Asr64(v + (INT64_C(1) << (s - 1u)), s);
}

static inline uint64_t Q31AbsU64(int64_t v)
{
    return (v < 0) ? ((uint64_t)0 - (uint64_t)v) : (uint64_t)v;
}

static inline uint32_t Q31AbsU32(int32_t v)
{
    return (v < 0) ? ((uint32_t)0 - (uint32_t)v) : (uint32_t)v;
}

/* The two's-complement value of a 32-bit pattern (well-defined for every input). */
static inline int32_t Q31WrapInt32(uint32_t v)
{
    return (v <= (uint32_t)INT32_MAX) ? (int32_t)v : (-(int32_t)(~v) - 1);
}

/* Leading zeros of a 32-bit value (32 for 0); a binary search, no CLZ instruction on Armv6-M. */
static inline uint32_t Q31Clz32(uint32_t v)
{
    uint32_t n = 0u;
    uint32_t x = v;
    if (x == 0u) {
        return 32u;
    }
    if ((x & 0xFFFF0000u) == 0u) {
        n += 16u;
        x <<= 16;
    }
    if ((x & 0xFF000000u) == 0u) {
        n += 8u;
        x <<= 8;
    }
    if ((x & 0xF0000000u) == 0u) {
        n += 4u;
        x <<= 4;
    }
    if ((x & 0xC0000000u) == 0u) {
        n += 2u;
        x <<= 2;
    }
    if ((x & 0x80000000u) == 0u) {
        n += 1u;
    }
    return n;
}

static inline uint32_t Q31Clz64(uint64_t v)
{
    const uint32_t hi = (uint32_t)(v >> 32);
    return (hi != 0u) ? Q31Clz32(hi) : (32u + Q31Clz32((uint32_t)v));
}

/* a·b exactly (unsigned 32x32 -> 64). */
static inline uint64_t Q31MulU64(uint32_t a, uint32_t b)
{
#if defined(__ARM_ARCH_6M__) || defined(Q31_PORTABLE_MUL)
    const uint32_t al = a & 0xFFFFu;
    const uint32_t ah = a >> 16;
    const uint32_t bl = b & 0xFFFFu;
    const uint32_t bh = b >> 16;
    const uint32_t ll = al * bl;
    const uint32_t lh = al * bh;
    const uint32_t mid = lh + (ah * bl); /* < 2^33: a carry is worth 2^48 */
    uint32_t hi = ah * bh;
    uint32_t lo;
    if (mid < lh) {
        hi += 0x10000u;
    }
    lo = ll + (mid << 16);
    if (lo < ll) {
        hi++;
    }
    hi += mid >> 16;
    return ((uint64_t)hi << 32) | (uint64_t)lo;
#else
    return (uint64_t)a * (uint64_t)b;
#endif
}

/* round(a·b / 2^32) (halves up), a and b signed: the high word of the product, the hot path's
 * multiply (|result| <= 2^30). On Armv6-M from four 16x16 MULS: a·b + 2^31 = (ah·bh + m1/2^16 +
 * m2/2^16)·2^32 + (low halves of m1, m2 + ll/2^16 + 2^15)·2^16 + (ll mod 2^16), with
 * m1 = ah·bl, m2 = al·bh (each |.| < 2^31), floor division throughout (arithmetic shifts). */
static inline int32_t Q31MulHiR(int32_t a, int32_t b)
{
#if defined(__ARM_ARCH_6M__) || defined(Q31_PORTABLE_MUL)
    const int32_t ah = a >> 16;
    const int32_t bh = b >> 16;
    const uint32_t al = (uint32_t)a & 0xFFFFu;
    const uint32_t bl = (uint32_t)b & 0xFFFFu;
    const int32_t m1 = ah * (int32_t)bl;
    const int32_t m2 = (int32_t)al * bh;
    const uint32_t t =
        ((al * bl) >> 16) + ((uint32_t)m1 & 0xFFFFu) + ((uint32_t)m2 & 0xFFFFu) + 0x8000u;
    return (ah * bh) + (m1 >> 16) + (m2 >> 16) + (int32_t)(t >> 16);
#else
    return (int32_t)Q31Asr64(((int64_t)a * (int64_t)b) + (INT64_C(1) << 31), 32u);
#endif
}

/* round(a·b / 2^32) (halves up), a signed, b unsigned (|result| < 2^31). */
static inline int32_t Q31MulHiRU(int32_t a, uint32_t b)
{
#if defined(__ARM_ARCH_6M__) || defined(Q31_PORTABLE_MUL)
    const int32_t ah = a >> 16;
    const uint32_t bh = b >> 16;
    const uint32_t al = (uint32_t)a & 0xFFFFu;
    const uint32_t bl = b & 0xFFFFu;
    const int32_t m1 = ah * (int32_t)bl;
    const uint32_t m2 = al * bh;
    const uint32_t t = ((al * bl) >> 16) + ((uint32_t)m1 & 0xFFFFu) + (m2 & 0xFFFFu) + 0x8000u;
    return (ah * (int32_t)bh) + (m1 >> 16) + (int32_t)(m2 >> 16) + (int32_t)(t >> 16);
#else
    return (int32_t)Q31Asr64(((int64_t)a * (int64_t)b) + (INT64_C(1) << 31), 32u);
#endif
}

/* round(±p / 2^s) (halves up) for a magnitude p and a sign, 1 <= s <= 63: -p rounds as
 * -floor((p + 2^(s-1) - 1) / 2^s). */
static inline int64_t Q31RoundSigned(uint64_t p, bool negative, uint32_t s)
{
    const uint64_t half = UINT64_C(1) << (s - 1u);
    return negative ? -(int64_t)((p + (half - 1u)) >> s) : (int64_t)((p + half) >> s);
}

/* round(a·b / 2^s) (halves up), a and b signed, 1 <= s <= 63. */
static inline int64_t Q31MulRS(int32_t a, int32_t b, uint32_t s)
{
#if defined(__ARM_ARCH_6M__) || defined(Q31_PORTABLE_MUL)
    return Q31RoundSigned(Q31MulU64(Q31AbsU32(a), Q31AbsU32(b)), (a < 0) != (b < 0), s);
#else
    return Q31Asr64(((int64_t)a * (int64_t)b) + (INT64_C(1) << (s - 1u)), s);
#endif
}

/* round(a·b / 2^s) (halves up), a signed, b unsigned, 1 <= s <= 63. */
static inline int64_t Q31MulRU(int32_t a, uint32_t b, uint32_t s)
{
#if defined(__ARM_ARCH_6M__) || defined(Q31_PORTABLE_MUL)
    return Q31RoundSigned(Q31MulU64(Q31AbsU32(a), b), a < 0, s);
#else
    return Q31Asr64(((int64_t)a * (int64_t)b) + (INT64_C(1) << (s - 1u)), s);
#endif
}

/* 2^63 - p as a signed value (p < 2^64). */
static inline int64_t Q31RemainderFromHalf(uint64_t p)
{
    const uint64_t half = UINT64_C(1) << 63;
    return (p <= half) ? (int64_t)(half - p) : -(int64_t)(p - half);
}

/* ---- coneatt_q31_prim.c ------------------------------------------------------------------------ */

/* CORDIC vectoring of (x, y): the angle (binary angle, as ConeattAtan2_q31) and the magnitude
 * |(x, y)| = *mag·2^-*magShift, *mag in [2^29, 2^31) (relative error <= 2^-25); *mag = 0 for (0, 0). */
uint32_t Q31Polar(int32_t y, int32_t x, uint32_t *mag, int32_t *magShift);

/* *out = round(a·m / 2^sh), 0 <= sh <= 90, exact; false when |result| >= 2^62. */
bool Q31MulShift(int64_t a, uint32_t m, uint32_t sh, int64_t *out);

/* round(v / 2^k) for k >= 0, v·2^-k for k < 0 (k in [-62, 127]); false when the result >= 2^62. */
bool Q31ShiftRoundU64(uint64_t v, int32_t k, uint64_t *out);

/* v > 0 as a normalised mantissa in [2^31, 2^32) and the exponent s: v ≈ mant·2^s. */
void Q31Normalise(uint64_t v, uint32_t *mant, int32_t *s);

/* ---- coneatt_q31_eq.c -------------------------------------------------------------------------- */

/* Sample k+2's correction values, kept for the next step's sample k. */
typedef struct {
    int32_t lessX;  /* Sum 2 integrand less ωx, Q20 rad/s */
    uint32_t phase; /* radial phase, binary angle */
    uint32_t valid; /* 1: computed */
} Q31Radial;

/* Angle increments of one RK4 step, T48. */
typedef struct {
    int64_t precession;
    int64_t nutation;
    int64_t spinLessX;
} Q31Increment;

/* Increment (T48) of `sum` rates (Q20 rad/s, weights of h/6) over h/6: sum·stepConstant. */
bool Q31StepIncrement(const ConeattState_q31 *st, int64_t sum, int64_t *inc);

/* Eqs. (25)–(26): 1 with Δε (T48) in *err, 0 when the radial phase is not observable, -1 when a
 * value leaves its format. */
int32_t Q31RollErrorStep(const ConeattState_q31 *st, const ConeattVector3_q31 *const w[3],
                         int64_t simpsonX, int64_t *err, Q31Radial *last);

/* Eqs. (27)–(31): one RK4 step; correctionRate = Δε/h (Q20, |.| < 2^33). */
ConeattStatus Q31Rk4Step(const ConeattState_q31 *st, const ConeattVector3_q31 *const w[3],
                         int64_t correctionRate, Q31Increment *inc);

#endif /* CONEATT_Q31_INTERNAL_H */
