/*
 * coneatt_q31.c — the fixed-point twin: coneatt_impl.inc's algorithm (RK4 of h = 2/fs over samples
 * k, k+1, k+2; the radial-gyro roll correction of the paper, eqs. 15–26) in integer arithmetic
 * only. No float, no double, no libm (`make q31-check` verifies the objects with nm). Every result
 * is a deterministic function of the inputs: the host build and the Cortex-M builds give the same
 * bits (`make target-test`).
 *
 * Where each equation lives (the same names as coneatt_impl.inc):
 *   eq. (3)          ConeattBodyRatesFromCone_q31
 *   eq. (4)          ConeRatesFromBodySplit (+ ConeattConeRatesFromBody_q31)
 *   eqs. (27)–(31)   Rk4Step
 *   eq. (15)         RadialPhase
 *   eq. (16)         RadialPhaseIncrement
 *   eqs. (20)–(22)   PhaseRateIntegrandLessX, Sum2Step
 *   eqs. (25)–(26)   RollErrorStep
 *
 * Q formats. "Qn" = signed value·2^n; "BAM" = binary angle, 2^32 per turn, wrapping; "T48" =
 * 2^-48 turn. Worst-case ranges are those the code checks or that follow from the checked inputs
 * (|ω| <= maxRate < 2^31 Q20); a value that would leave its range makes the update return
 * CONEATT_ERR_INPUT_RANGE with the state untouched.
 *
 *   variable                       type    format          worst-case range
 *   ---------------------------------------------------------------------------------------------
 *   gyro rates w.x, w.y, w.z       int32   Q20 rad/s       ±maxRate <= ±(2^31 - 1) (±2048 rad/s)
 *   settings maxRate, minRadial    int32   Q20 rad/s       (0, 2^31), [0, 2^31)
 *   angles: phase φ, δ1, δ2, δ3    uint32  BAM             one turn, wraps (δ2 kept in [0, 1 turn))
 *   angle totals (ConeattAngle)    int32 + uint32 + uint16  turns + BAM + T48   ±2^31 turns
 *   δ2 in the state                uint32 + uint16 BAM + T48  [0, 1 turn)
 *   sin, cos (ConeattSinCos_q31)   int32   Q30             [-2^30, 2^30]
 *   sinNutationLimit               int32   Q30             [1, 2^30]
 *   1/sin δ2 mantissa              uint32  2^63/m, m = sin δ2 normalised to [2^31, 2^32)
 *   inPlane = cos φ·ωy + sin φ·ωz  int64   Q50 rad/s       < 2^61.5
 *   cone rates K (δ1', δ2', δ3'-ωx) int64  Q20 rad/s       |K| < 2^34 (16,384 rad/s), checked
 *   phase rate φ' of a stage       int64   Q20 rad/s       < 2^36
 *   stage offset 0.5h·φ', 0.5h·δ2' int64   T48 -> BAM      < 2^61 T48
 *   weighted sums K1+2K2+2K3+K4    int64   Q20 rad/s       < 6·2^34
 *   Simpson sum ωx0+4ωx1+ωx2       int64   Q20 rad/s       < 6·2^31
 *   h/6 constant (step)            uint32 mantissa + shift: T48 per Q20 unit = 2^28/(6π fs),
 *                                  mantissa in [2^31, 2^32) (relative rounding <= 2^-32)
 *   angle increments of a step     int64   T48             < 2^62 (16,384 turns), checked
 *   |ω_r|² = ωy² + ωz²             uint64  Q40             < 2^63
 *   |ω_r| (sqrt of the normalised square) uint32 mantissa + shift, relative error <= 2^-32
 *   cot(reference nutation)        uint32 mantissa + shift + sign, |cot| < 2^31
 *   Sum 2 integrand less ωx (eq. 22) int64 Q24 rad/s       < 2^58, checked
 *   radial phase (eq. 15)          uint32  BAM             one turn
 *   phase increments, Sum 1, Sum 2, Δε  int64 T48          < 2^62, checked
 *   Δε/h (correction rate)         int64   Q20 rad/s       < 2^34, checked
 *   Δε -> Δε/h constant            uint32 mantissa + shift = π·fs·2^-28
 */
#include <stddef.h> /* NULL */

#include "coneatt.h"

#define Q31_GUARD 0x51333143u /* "Q31C" */

/* Bounds (see the table above). */
#define Q31_RATE_BOUND  (INT64_C(1) << 34) /* cone rates K, Δε/h (Q20) */
#define Q31_T48_BOUND   (INT64_C(1) << 62) /* angle increments (T48) */
#define Q31_LESSX_BOUND (INT64_C(1) << 58) /* Sum 2 integrand (Q24) */
#define Q31_TURN_T48    (INT64_C(1) << 48)

/* ---- integer helpers --------------------------------------------------------------------------- */

/* floor(v / 2^s), 0 <= s <= 63: an arithmetic shift. C99 leaves >> of a negative value
 * implementation-defined; gcc and clang (the project's compilers) shift arithmetically, and the
 * bit-identical target test and the dense grids of the unit test would show anything else
 * (docs/MISRA.md, MD-10.1). */
static int64_t Asr64(int64_t v, uint32_t s)
{
    return v >> s;
}

/* round(v / 2^s) (halves up), 1 <= s <= 62, |v| < 2^62. */
static int64_t RoundAsr64(int64_t v, uint32_t s)
{
    return Asr64(v + (INT64_C(1) << (s - 1u)), s);
}

static uint64_t AbsU64(int64_t v)
{
    return (v < 0) ? ((uint64_t)0 - (uint64_t)v) : (uint64_t)v;
}

/* The two's-complement value of a 32-bit pattern (well-defined for every input). */
static int32_t WrapInt32(uint32_t v)
{
    return (v <= (uint32_t)INT32_MAX) ? (int32_t)v : (-(int32_t)(~v) - 1);
}

static uint32_t Clz32(uint32_t v)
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

static uint32_t Clz64(uint64_t v)
{
    const uint32_t hi = (uint32_t)(v >> 32);
    return (hi != 0u) ? Clz32(hi) : (32u + Clz32((uint32_t)v));
}

/* 32x32 -> 64-bit products (one SMULL/UMULL on Armv7-M, a libgcc call on Armv6-M). */
static uint64_t MulU32(uint32_t a, uint32_t b)
{
    return (uint64_t)a * (uint64_t)b;
}

static int64_t MulS32(int32_t a, int32_t b)
{
    return (int64_t)a * (int64_t)b;
}

/* *out = round(a·m / 2^sh) (magnitude rounded half up, sign applied after), 0 <= sh <= 90, exact
 * (the 96-bit product is formed from 32x32 partial products). False when |result| >= 2^62. */
static bool MulShift(int64_t a, uint32_t m, uint32_t sh, int64_t *out)
{
    const uint64_t ua = AbsU64(a);
    if ((ua >> 32) == 0u) {
        /* |a| < 2^32: the product fits 64 bits (the common case, same result as below) */
        const uint64_t p = MulU32((uint32_t)ua, m);
        uint64_t q;
        if (sh == 0u) {
            q = p;
        } else if (sh < 64u) {
            const uint32_t down = sh - 1u;
            const uint64_t roundBit = (p >> down) & UINT64_C(1);
            q = (p >> sh) + roundBit;
        } else {
            q = (sh == 64u) ? (p >> 63) : 0u;
        }
        if (q >= (UINT64_C(1) << 62)) {
            return false;
        }
        *out = (a < 0) ? -(int64_t)q : (int64_t)q;
        return true;
    }
    const uint64_t pLo = MulU32((uint32_t)(ua & 0xFFFFFFFFu), m);
    const uint64_t pHi = MulU32((uint32_t)(ua >> 32), m); /* < 2^63 */
    const uint64_t hi = pHi + (pLo >> 32);                /* bits 32..95 of the product */
    const uint32_t lo = (uint32_t)pLo;                    /* bits 0..31 */
    uint64_t r;
    if (sh >= 32u) {
        const uint32_t t = sh - 32u;
        if (t == 0u) {
            r = hi + (uint64_t)(lo >> 31);
        } else if (t < 64u) {
            r = (hi + (UINT64_C(1) << (t - 1u))) >> t;
        } else {
            r = 0u;
        }
    } else {
        if (hi >= (UINT64_C(1) << (30u + sh))) {
            return false;
        }
        const uint64_t low = (uint64_t)lo;
        const uint32_t up = 32u - sh;
        const uint64_t top = hi << up;
        r = top | (low >> sh);
        if (sh > 0u) {
            const uint32_t down = sh - 1u;
            const uint64_t roundBit = (low >> down) & UINT64_C(1);
            r += roundBit;
        }
    }
    if (r >= (UINT64_C(1) << 62)) {
        return false;
    }
    *out = (a < 0) ? -(int64_t)r : (int64_t)r;
    return true;
}

/* round(v / 2^k) for k >= 0, v·2^-k for k < 0 (k in [-63, 127]); false when the result >= 2^62. */
static bool ShiftRoundU64(uint64_t v, int32_t k, uint64_t *out)
{
    uint64_t r;
    if (k >= 64) {
        r = 0u;
    } else if (k > 0) {
        r = (v >> (uint32_t)k) + ((v >> (uint32_t)(k - 1)) & 1u);
    } else if (k == 0) {
        r = v;
    } else {
        const uint32_t l = (uint32_t)(-k);
        if (v >= (UINT64_C(1) << (62u - l))) {
            return false;
        }
        r = v << l;
    }
    if (r >= (UINT64_C(1) << 62)) {
        return false;
    }
    *out = r;
    return true;
}

/* ---- the primitives ---------------------------------------------------------------------------- */

#define Q31_PI_Q29 1686629713 /* round(π·2^29) */

/* Table + Taylor: a = a0 + d with a0 the nearest of 64 points per quadrant (|d| <= 0.0123 rad),
 * sin(a0 + d) = sin a0·cos d + cos a0·sin d, cos d = 1 - d²/2 + d⁴/24, sin d = d - d³/6
 * (truncation < 3e-12). d and the Taylor terms in Q31 rad. */
void ConeattSinCos_q31(uint32_t angle, int32_t *sinQ30, int32_t *cosQ30)
{
    /* sin(k·90°/64), k = 0..64, Q30 (round(sin·2^30); checked against libm by the unit test) */
    static const int32_t kSinQ30[65] = {
        0,          26350943,   52686014,   78989349,   105245103,  131437462,  157550647,
        183568930,  209476638,  235258165,  260897982,  286380643,  311690799,  336813204,
        361732726,  386434353,  410903207,  435124548,  459083786,  482766489,  506158392,
        529245404,  552013618,  574449320,  596538995,  618269338,  639627258,  660599890,
        681174602,  701339000,  721080937,  740388522,  759250125,  777654384,  795590213,
        813046808,  830013654,  846480531,  862437520,  877875009,  892783698,  907154608,
        920979082,  934248793,  946955747,  959092290,  970651112,  981625251,  992008094,
        1001793390, 1010975242, 1019548121, 1027506862, 1034846671, 1041563127, 1047652185,
        1053110176, 1057933813, 1062120190, 1065666786, 1068571464, 1070832474, 1072448455,
        1073418433, 1073741824
    };
    const uint32_t quadrant = angle >> 30;
    const uint32_t r = angle & 0x3FFFFFFFu;
    const uint32_t idx = (r + 0x800000u) >> 24;                          /* 0..64 */
    const int32_t d = (int32_t)r - (int32_t)(idx << 24);                 /* [-2^23, 2^23] BAM */
    const int32_t dRad = (int32_t)RoundAsr64(MulS32(d, Q31_PI_Q29), 29); /* Q31 rad = d·π, < 2^25 */
    const int32_t d2 = (int32_t)RoundAsr64(MulS32(dRad, dRad), 31);      /* Q31, < 3.3e5 */
    const int32_t d4 = (int32_t)RoundAsr64(MulS32(d2, d2), 31);          /* Q31, <= 51 */
    const int32_t d4over24 = (int32_t)RoundAsr64(MulS32(d4, 89478485), 31); /* d⁴/24: 2^31/24 */
    const int32_t oneMinusCosD = (int32_t)RoundAsr64((int64_t)d2, 1u) - d4over24; /* Q31, >= 0 */
    const int32_t d2over6 = (int32_t)RoundAsr64(MulS32(d2, 715827883), 32);     /* d²/6: 2^32/6 */
    const int32_t sinD = dRad - (int32_t)RoundAsr64(MulS32(dRad, d2over6), 31); /* Q31 */
    const int32_t s0 = kSinQ30[idx];
    const int32_t c0 = kSinQ30[64u - idx];
    int64_t s =
        (int64_t)s0 - RoundAsr64(MulS32(s0, oneMinusCosD), 31) + RoundAsr64(MulS32(c0, sinD), 31);
    int64_t c =
        (int64_t)c0 - RoundAsr64(MulS32(c0, oneMinusCosD), 31) - RoundAsr64(MulS32(s0, sinD), 31);
    int64_t t;
    if (s > (INT64_C(1) << 30)) {
        s = INT64_C(1) << 30;
    }
    if (c > (INT64_C(1) << 30)) {
        c = INT64_C(1) << 30;
    }
    switch (quadrant) {
    case 1u:
        t = s;
        s = c;
        c = -t;
        break;
    case 2u:
        s = -s;
        c = -c;
        break;
    case 3u:
        t = s;
        s = -c;
        c = t;
        break;
    default: break;
    }
    if (sinQ30 != NULL) {
        *sinQ30 = (int32_t)s;
    }
    if (cosQ30 != NULL) {
        *cosQ30 = (int32_t)c;
    }
}

/* CORDIC vectoring on the first octant (0 <= yy <= xx, xx > 0), the vector scaled so that xx is in
 * [2^28, 2^29) (with the CORDIC gain 1.65 the magnitude stays below 2^31): 30 iterations with
 * rounded shifts. Returns the angle (BAM, <= 1/8 turn). The shifts of y, which can be negative,
 * use >> on a signed value: implementation-defined in C99, arithmetic on every compiler this
 * project builds with (gcc, clang); the unit test's dense grid and the target test would show
 * anything else. */
static uint32_t CordicOctant(uint32_t xx, uint32_t yy)
{
    /* atan(2^-i) as binary angles, i = 0..29 (round(atan(2^-i)·2^32/2π)) */
    static const uint32_t kAtanBam[30] = { 536870912u, 316933406u, 167458907u, 85004756u, 42667331u,
                                           21354465u,  10679838u,  5340245u,   2670163u,  1335087u,
                                           667544u,    333772u,    166886u,    83443u,    41722u,
                                           20861u,     10430u,     5215u,      2608u,     1304u,
                                           652u,       326u,       163u,       81u,       41u,
                                           20u,        10u,        5u,         3u,        1u };
    const uint32_t lz = Clz32(xx);
    int32_t x;
    int32_t y;
    uint32_t z = 0u;
    uint32_t i;
    if (lz >= 3u) {
        x = (int32_t)(xx << (lz - 3u));
        y = (int32_t)(yy << (lz - 3u));
    } else {
        x = (int32_t)(xx >> (3u - lz));
        y = (int32_t)(yy >> (3u - lz));
    }
    if (y != 0) { /* i = 0: rotate by -45° (y > 0 in the first octant) */
        const int32_t x0 = x;
        x += y;
        y -= x0;
        z = kAtanBam[0];
    }
    for (i = 1u; i < 30u && y != 0; i++) {
        const int32_t dx = (y + (1 << (i - 1u))) >> i;
        const int32_t dy = (x + (1 << (i - 1u))) >> i;
        if (y > 0) {
            x += dx;
            y -= dy;
            z += kAtanBam[i];
        } else {
            x -= dx;
            y += dy;
            z -= kAtanBam[i];
        }
    }
    return z;
}

uint32_t ConeattAtan2_q31(int32_t y, int32_t x)
{
    const uint32_t ax = (x < 0) ? ((uint32_t)0 - (uint32_t)x) : (uint32_t)x;
    const uint32_t ay = (y < 0) ? ((uint32_t)0 - (uint32_t)y) : (uint32_t)y;
    uint32_t a;
    if (ax == 0u && ay == 0u) {
        return 0u;
    }
    if (ay <= ax) {
        a = CordicOctant(ax, ay);
    } else {
        a = CONEATT_Q31_QUARTER_TURN - CordicOctant(ay, ax);
    }
    if (x < 0) {
        a = 0x80000000u - a; /* 180° - a */
    }
    if (y < 0) {
        a = (uint32_t)0 - a; /* -a */
    }
    return a;
}

/* floor(sqrt(v)) for v in [2^30, 2^32): digit by digit, 16 iterations on 32 bits. */
static uint32_t FloorSqrt32(uint32_t v)
{
    uint32_t op = v;
    uint32_t res = 0u;
    uint32_t one = UINT32_C(1) << 30;
    uint32_t i;
    for (i = 0u; i < 16u; i++) {
        if (op >= res + one) {
            op -= res + one;
            res = (res >> 1) + one;
        } else {
            res >>= 1;
        }
        one >>= 2;
    }
    return res;
}

/* x normalised by an even shift to v in [2^62, 2^64); s = floor(sqrt(v >> 32))·2^16 is within
 * 2^16 of sqrt(v); one Newton step s + (v - s²)/(2s), with the quotient from a 32-bit division,
 * and a bounded correction give floor(sqrt(v)); floor(sqrt(x)) = floor(floor(sqrt(v))/2^(shift/2)),
 * then rounded with the exact remainder. */
uint32_t ConeattSqrt_q31(uint64_t x)
{
    uint32_t shift;
    uint32_t halfShift;
    uint64_t v;
    uint64_t s;
    uint64_t rem;
    uint32_t i;
    if (x == 0u) {
        return 0u;
    }
    shift = Clz64(x) & ~1u;
    halfShift = shift / 2u;
    v = x << shift;
    s = (uint64_t)FloorSqrt32((uint32_t)(v >> 32)) << 16;         /* s <= sqrt(v) */
    rem = v - s * s;                                              /* < 2^50 */
    s += (uint64_t)((uint32_t)(rem >> 17) / (uint32_t)(s >> 16)); /* s >= floor(sqrt(v)) - 1 */
    if (s > (uint64_t)UINT32_MAX) {
        s = UINT32_MAX;
    }
    for (i = 0u; i < 4u && s * s > v; i++) {
        s--;
    }
    for (i = 0u; i < 4u && s < (uint64_t)UINT32_MAX && (s + 1u) * (s + 1u) <= v; i++) {
        s++;
    }
    s >>= halfShift;
    rem = x - s * s; /* x - floor(sqrt x)²; (s + 1/2)² = s² + s + 1/4 */
    if (rem > s) {
        s++;
    }
    return (s > (uint64_t)UINT32_MAX) ? UINT32_MAX : (uint32_t)s;
}

/* 2^63 - p as a signed value (p < 2^64). */
static int64_t RemainderFromHalf(uint64_t p)
{
    const uint64_t half = UINT64_C(1) << 63;
    return (p <= half) ? (int64_t)(half - p) : -(int64_t)(p - half);
}

uint32_t ConeattReciprocal_q31(uint32_t m)
{
    /* round(2^63 / (2^31 + (j + 1/2)·2^25)), j = 0..63: the Newton start */
    static const uint32_t kRecipStart[64] = {
        4261672976u, 4196609266u, 4133502360u, 4072265288u, 4012816160u, 3955077798u, 3898977403u,
        3844446251u, 3791419406u, 3739835469u, 3689636335u, 3640766979u, 3593175254u, 3546811703u,
        3501629388u, 3457583735u, 3414632384u, 3372735055u, 3331853418u, 3291950981u, 3252992982u,
        3214946280u, 3177779271u, 3141461794u, 3105965050u, 3071261530u, 3037324939u, 3004130131u,
        2971653048u, 2939870663u, 2908760920u, 2878302691u, 2848475720u, 2819260584u, 2790638649u,
        2762592030u, 2735103552u, 2708156719u, 2681735678u, 2655825188u, 2630410593u, 2605477791u,
        2581013211u, 2557003786u, 2533436930u, 2510300520u, 2487582868u, 2465272708u, 2443359173u,
        2421831779u, 2400680410u, 2379895298u, 2359467012u, 2339386442u, 2319644784u, 2300233531u,
        2281144456u, 2262369604u, 2243901281u, 2225732040u, 2207854674u, 2190262207u, 2172947881u,
        2155905153u
    };
    uint64_t x;
    int64_t rem;
    uint32_t i;
    if (m < 0x80000000u) {
        return 0u;
    }
    x = (uint64_t)kRecipStart[(m >> 25) & 63u];
    /* Newton: x <- x + x·(2^63 - m·x)/2^63; relative error 2^-7 -> 2^-14 -> 2^-28 -> ~2^-31 (the shift of e) */
    for (i = 0u; i < 3u; i++) {
        const int64_t e = Asr64(RemainderFromHalf((uint64_t)m * x), 32); /* |e| < 2^25 */
        x = (uint64_t)((int64_t)x + Asr64((int64_t)x * e, 31));
    }
    /* exact rounding: |2^63 - m·x| <= m/2 */
    rem = RemainderFromHalf((uint64_t)m * x);
    for (i = 0u; i < 8u && (2 * rem > (int64_t)m); i++) {
        x++;
        rem -= (int64_t)m;
    }
    for (i = 0u; i < 8u && (2 * rem < -(int64_t)m); i++) {
        x--;
        rem += (int64_t)m;
    }
    return (x > (uint64_t)UINT32_MAX) ? UINT32_MAX : (uint32_t)x;
}

/* ---- unbounded angles -------------------------------------------------------------------------- */

static int64_t AngleT48(uint32_t angle, uint16_t low)
{
    return (int64_t)(((uint64_t)angle << 16) | (uint64_t)low);
}

/* angle += inc (T48, |inc| < 2^62). False, *angle untouched, when the revolutions leave int32. */
static bool AngleAdd(ConeattAngle_q31 *angle, int64_t inc)
{
    const int64_t v = AngleT48(angle->angle, angle->angleLow) + inc;
    const int64_t turns = Asr64(v, 48u);
    const int64_t frac = v - turns * Q31_TURN_T48; /* [0, 2^48) */
    const int64_t revolutions = (int64_t)angle->revolutions + turns;
    if (revolutions > (int64_t)INT32_MAX || revolutions < (int64_t)INT32_MIN) {
        return false;
    }
    angle->revolutions = (int32_t)revolutions;
    angle->angle = (uint32_t)((uint64_t)frac >> 16);
    angle->angleLow = (uint16_t)((uint64_t)frac & 0xFFFFu);
    return true;
}

/* ---- the equations ----------------------------------------------------------------------------- */

static bool RateInt32(int64_t v, int32_t *out)
{
    if (v > (int64_t)INT32_MAX || v < -(int64_t)INT32_MAX) {
        return false;
    }
    *out = (int32_t)v;
    return true;
}

/* Eq. (3): body rates from the cone attitude (δ1, δ2, δ3) and its rates. */
ConeattStatus ConeattBodyRatesFromCone_q31(const ConeattCone_q31 *angles,
                                           const ConeattConeRates_q31 *coneRates,
                                           ConeattVector3_q31 *bodyRates)
{
    int32_t sinPhase;
    int32_t cosPhase;
    int32_t sinNutation;
    int32_t cosNutation;
    int64_t precSin; /* δ1'·sin δ2, Q20 */
    int64_t x;
    int64_t y;
    int64_t z;
    ConeattVector3_q31 out;
    if (angles == NULL || coneRates == NULL || bodyRates == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    ConeattSinCos_q31(angles->precession - angles->spin, &sinPhase, &cosPhase);
    ConeattSinCos_q31(angles->nutation, &sinNutation, &cosNutation);
    precSin = RoundAsr64((int64_t)coneRates->precession * sinNutation, 30);
    x = RoundAsr64((int64_t)coneRates->precession * ((int64_t)cosNutation - CONEATT_Q31_TRIG_ONE),
                   30) +
        (int64_t)coneRates->spin;
    y = -RoundAsr64(precSin * cosPhase + (int64_t)coneRates->nutation * sinPhase, 30);
    z = RoundAsr64(-precSin * sinPhase + (int64_t)coneRates->nutation * cosPhase, 30);
    if (!RateInt32(x, &out.x) || !RateInt32(y, &out.y) || !RateInt32(z, &out.z)) {
        return CONEATT_ERR_INPUT_RANGE;
    }
    *bodyRates = out;
    return CONEATT_OK;
}

/* Cone-attitude rates of one stage, Q20 rad/s (int64: they can exceed the sample format). */
typedef struct {
    int64_t precession;
    int64_t nutation;
    int64_t spinLessX; /* δ3' - ωx */
} Q31Rates;

/* Eq. (4): cone-attitude rates from body rates, for the phase φ = δ1 - δ3 and the nutation δ2
 * (binary angles). The spin rate without its ωx term, as in coneatt_impl.inc:
 *   δ1' = -(cos φ ωy + sin φ ωz)/sin δ2,  δ2' = -sin φ ωy + cos φ ωz,
 *   δ3' - ωx = δ1'·(1 - cos δ2)            (= -inPlane·tan(δ2/2)).
 * 1/sin δ2 by ConeattReciprocal_q31 on sin δ2 normalised to [2^31, 2^32). */
static ConeattStatus ConeRatesFromBodySplit(uint32_t phase, uint32_t nutation,
                                            const ConeattVector3_q31 *w, int32_t sinNutationLimit,
                                            Q31Rates *rates)
{
    int32_t sinNutation;
    int32_t cosNutation;
    int32_t sinPhase;
    int32_t cosPhase;
    uint32_t lz;
    uint32_t recip;
    int64_t inPlane; /* Q50 */
    int64_t precession;
    int64_t spinLessX;
    ConeattSinCos_q31(nutation, &sinNutation, &cosNutation);
    if (sinNutation < sinNutationLimit || sinNutation <= 0) {
        return CONEATT_ERR_SINGULAR_NUTATION;
    }
    ConeattSinCos_q31(phase, &sinPhase, &cosPhase);
    inPlane = MulS32(cosPhase, w->y) + MulS32(sinPhase, w->z);
    lz = Clz32((uint32_t)sinNutation);                          /* 1..31 */
    recip = ConeattReciprocal_q31((uint32_t)sinNutation << lz); /* 1/sin δ2 = recip·2^(lz-33) */
    /* δ1' = -inPlane·2^-30·recip·2^(lz-33) in Q20 */
    if (!MulShift(-inPlane, recip, 63u - lz, &precession) || precession >= Q31_RATE_BOUND ||
        precession <= -Q31_RATE_BOUND) {
        return CONEATT_ERR_INPUT_RANGE;
    }
    if (!MulShift(precession, (uint32_t)((int64_t)CONEATT_Q31_TRIG_ONE - cosNutation), 30u,
                  &spinLessX)) {
        return CONEATT_ERR_INPUT_RANGE;
    }
    rates->precession = precession;
    rates->nutation = RoundAsr64(MulS32(cosPhase, w->z) - MulS32(sinPhase, w->y), 30);
    rates->spinLessX = spinLessX;
    return CONEATT_OK;
}

ConeattStatus ConeattConeRatesFromBody_q31(const ConeattCone_q31 *angles,
                                           const ConeattVector3_q31 *bodyRates,
                                           int32_t sinNutationLimitQ30,
                                           ConeattConeRates_q31 *coneRates)
{
    Q31Rates rates;
    ConeattConeRates_q31 out;
    ConeattStatus status;
    if (angles == NULL || bodyRates == NULL || coneRates == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    status = ConeRatesFromBodySplit(angles->precession - angles->spin, angles->nutation, bodyRates,
                                    sinNutationLimitQ30, &rates);
    if (status != CONEATT_OK) {
        return status;
    }
    if (!RateInt32(rates.precession, &out.precession) ||
        !RateInt32(rates.nutation, &out.nutation) ||
        !RateInt32(rates.spinLessX + (int64_t)bodyRates->x, &out.spin)) {
        return CONEATT_ERR_INPUT_RANGE;
    }
    *coneRates = out;
    return CONEATT_OK;
}

/* Eq. (15): the radial phase δ1 - δ3 seen by the radial gyros, atan2(ωz, ωy) (binary angle; the
 * constant offset of π cancels in the increments of eq. 16, as in coneatt_impl.inc). */
static uint32_t RadialPhase(const ConeattVector3_q31 *w)
{
    return ConeattAtan2_q31(w->z, w->y);
}

/* Eqs. (20)–(22): the integrand of Sum 2 without ωx, ∓|ω_r|·cot δ2ref (sign of ωx, eq. 20), Q24.
 * |ω_r| = sqrt(ωy² + ωz²) from the square normalised to [2^62, 2^64) (32 significant bits). */
static bool PhaseRateIntegrandLessX(const ConeattState_q31 *st, const ConeattVector3_q31 *w,
                                    uint64_t radialSq, int64_t *lessX)
{
    const uint32_t shift = Clz64(radialSq) & ~1u;             /* even */
    const uint32_t root = ConeattSqrt_q31(radialSq << shift); /* |ω_r|·2^(shift/2), Q20 */
    const uint64_t product = MulU32(root, st->cotMant);
    uint64_t magnitude;
    bool negative;
    /* Q24 = root·2^(-shift/2)·cotMant·2^-cotShift·2^4 */
    if (!ShiftRoundU64(product, (int32_t)(shift / 2u) + (int32_t)st->cotShift - 4, &magnitude) ||
        magnitude >= (uint64_t)Q31_LESSX_BOUND) {
        return false;
    }
    negative = (w->x >= 0) ? (st->cotNegative == 0u) : (st->cotNegative != 0u);
    *lessX = negative ? -(int64_t)magnitude : (int64_t)magnitude;
    return true;
}

/* Eq. (16): the increment from radial phase a to b (T48), its 2π ambiguity resolved with the
 * increment predicted from the gyro integral of eq. (22) (T48). */
static int64_t RadialPhaseIncrement(uint32_t phaseA, uint32_t phaseB, int64_t predicted)
{
    const int64_t d = (int64_t)WrapInt32(phaseB - phaseA) * INT64_C(65536); /* |d| <= 2^47 */
    const int64_t turns = Asr64((predicted - d) + (Q31_TURN_T48 / 2), 48u);
    return d + turns * Q31_TURN_T48;
}

/* Increment (T48) of `sum` rates (Q20 rad/s, weights of h/6) over h/6: sum·stepConstant. */
static bool StepIncrement(const ConeattState_q31 *st, int64_t sum, uint32_t extraShift,
                          int64_t *inc)
{
    return MulShift(sum, st->stepMant, (uint32_t)st->stepShift + extraShift, inc);
}

/* Sum 2 of eq. (22) over one step, T48: h/6·Σ(ωx - ±|ω_r|/tan δ2), Simpson weights 1, 4, 1 (the
 * quadrature RK4 applies to ωx). simpsonX = ωx0 + 4ωx1 + ωx2 (Q20), lessX in Q24. */
static bool Sum2Step(const ConeattState_q31 *st, int64_t simpsonX, const int64_t lessX[3],
                     int64_t *sum2)
{
    const int64_t total = simpsonX * 16 + lessX[0] + 4 * lessX[1] + lessX[2]; /* Q24 */
    return StepIncrement(st, total, 4u, sum2);
}

/* The per-sample part of the correction: the radial phase (eq. 15) and the Sum 2 integrand less
 * ωx (eq. 22) of one sample. 1: computed; 0: the radial phase is not observable (|ω_r| <= the
 * settings' minimum); -1: a value out of its format. A pure function of the sample and the
 * settings, so the values of sample k+2 are kept in the state for the next step's sample k. */
typedef struct {
    int64_t lessX;
    uint32_t phase;
    uint32_t valid;
} Q31Radial;

static int32_t SampleRadial(const ConeattState_q31 *st, const ConeattVector3_q31 *w, uint64_t minSq,
                            Q31Radial *out)
{
    const uint64_t radialSq = (uint64_t)MulS32(w->y, w->y) + (uint64_t)MulS32(w->z, w->z);
    if (!(radialSq > minSq)) {
        return 0;
    }
    if (!PhaseRateIntegrandLessX(st, w, radialSq, &out->lessX)) {
        return -1;
    }
    out->phase = RadialPhase(w);
    out->valid = 1u;
    return 1;
}

/* Eqs. (25)–(26): the roll error of this step, Δε = ΔSum1 + ΔSum2 (T48). 1: Δε in *err; 0: the
 * radial phase not observable, correction skipped; -1: a value out of its format
 * (CONEATT_ERR_INPUT_RANGE). *last gets sample k+2's per-sample values when they were computed. */
static int32_t RollErrorStep(const ConeattState_q31 *st, const ConeattVector3_q31 *const w[3],
                             int64_t simpsonX, int64_t *err, Q31Radial *last)
{
    const uint64_t minSq = (uint64_t)((int64_t)st->minRadialRate * st->minRadialRate);
    Q31Radial r[3];
    int64_t lessX[3];
    int64_t sum1 = 0;
    int64_t sum2;
    uint32_t i;
    for (i = 0u; i < 3u; i++) {
        if (i == 0u && st->cacheValid == 1u) {
            r[0].lessX = st->cacheLessX;
            r[0].phase = st->cachePhase;
            r[0].valid = 1u;
        } else {
            const int32_t status = SampleRadial(st, w[i], minSq, &r[i]);
            if (status <= 0) {
                return status;
            }
        }
        lessX[i] = r[i].lessX;
    }
    *last = r[2];
    for (i = 0u; i < 2u; i++) {
        /* predicted increment over one sample interval: -(g_i + g_i+1)/2·Δt (trapezoid), with
         * Δt = 3·(h/6): -1.5·(g_i + g_i+1)·(h/6) */
        const int64_t gSum = (((int64_t)w[i]->x + w[i + 1u]->x) * 16) + lessX[i] + lessX[i + 1u];
        int64_t t;
        if (!StepIncrement(st, gSum, 4u, &t) || t >= (Q31_T48_BOUND / 2) ||
            t <= -(Q31_T48_BOUND / 2)) {
            return -1;
        }
        sum1 += RadialPhaseIncrement(r[i].phase, r[i + 1u].phase, -(t + RoundAsr64(t, 1u)));
    }
    if (!Sum2Step(st, simpsonX, lessX, &sum2)) {
        return -1;
    }
    if (sum1 + sum2 >= Q31_T48_BOUND / 2 || sum1 + sum2 <= -(Q31_T48_BOUND / 2)) {
        return -1;
    }
    *err = sum1 + sum2;
    return 1;
}

/* Eqs. (27)–(31): one RK4 step of h = 2/fs; K1 at sample k, K2 and K3 at k+1, K4 at k+2; the
 * stages carry φ = δ1 - δ3 and δ2 (binary angles), as in coneatt_impl.inc. correctionRate is Δε/h
 * (Q20), removed from ωx inside the step. Increments in T48. */
typedef struct {
    int64_t precession;
    int64_t nutation;
    int64_t spinLessX;
} Q31Increment;

/* round(inc·sixths / 2^16) modulo 2^32: a stage offset (T48 per h/6 times the sixths of h) as a
 * binary angle; exact modulo one turn for any inc. */
static uint32_t StageOffset(int64_t inc, uint64_t sixths)
{
    const uint64_t frac = (uint64_t)inc & 0xFFFFFFFFFFFFu; /* inc modulo one turn */
    return (uint32_t)(((frac * sixths) + 0x8000u) >> 16);
}

static ConeattStatus Rk4Step(const ConeattState_q31 *st, const ConeattVector3_q31 *const w[3],
                             int64_t correctionRate, Q31Increment *inc)
{
    static const uint32_t stageSample[4] = { 0u, 1u, 1u, 2u };
    static const uint64_t stageOffsetSixths[4] = { 0u, 3u, 3u,
                                                   6u }; /* 0, h/2, h/2, h in units of h/6 */
    static const int64_t stageWeight[4] = { 1, 2, 2, 1 };
    const uint32_t phase0 = st->precession.angle - st->spin.angle;
    int64_t phaseRate = 0;
    int64_t nutationRate = 0;
    int64_t sumPrecession = 0;
    int64_t sumNutation = 0;
    int64_t sumSpin = 0;
    uint32_t i;
    for (i = 0u; i < 4u; i++) {
        const ConeattVector3_q31 *wi = w[stageSample[i]];
        uint32_t phase = phase0;
        uint32_t nutation = st->nutation;
        Q31Rates k;
        ConeattStatus status;
        if (i > 0u) {
            int64_t dPhase;
            int64_t dNutation;
            if (!StepIncrement(st, phaseRate, 0u, &dPhase) ||
                !StepIncrement(st, nutationRate, 0u, &dNutation)) {
                return CONEATT_ERR_INPUT_RANGE;
            }
            /* the offsets matter modulo one turn (binary angles wrap): take the increments
             * modulo 2^48 T48 first, so the product cannot overflow whatever the rates */
            phase += StageOffset(dPhase, stageOffsetSixths[i]);
            nutation += StageOffset(dNutation, stageOffsetSixths[i]);
        }
        status = ConeRatesFromBodySplit(phase, nutation, wi, st->sinNutationLimit, &k);
        if (status != CONEATT_OK) {
            return status;
        }
        phaseRate = k.precession - (k.spinLessX + ((int64_t)wi->x - correctionRate));
        nutationRate = k.nutation;
        if (nutationRate >= Q31_RATE_BOUND || nutationRate <= -Q31_RATE_BOUND) {
            return CONEATT_ERR_INPUT_RANGE;
        }
        sumPrecession += stageWeight[i] * k.precession;
        sumNutation += stageWeight[i] * k.nutation;
        sumSpin += stageWeight[i] * k.spinLessX;
    }
    if (!StepIncrement(st, sumPrecession, 0u, &inc->precession) ||
        !StepIncrement(st, sumNutation, 0u, &inc->nutation) ||
        !StepIncrement(st, sumSpin, 0u, &inc->spinLessX)) {
        return CONEATT_ERR_INPUT_RANGE;
    }
    return CONEATT_OK;
}

/* ---- settings, state --------------------------------------------------------------------------- */

const ConeattSettings_q31 coneattSettingsDefault_q31 = {
    1000u,                    /* sampleRateHz */
    { 0u, 59652324u, 0u },    /* initial δ1, δ2 = 5°, δ3 (binary angles) */
    CONEATT_CORRECTION_PAPER, /* correction */
    59652324u,                /* referenceNutation: 5° */
    596523u,                  /* nutationLimit: 0.05° */
    1049,                     /* minRadialRate: 1e-3 rad/s in Q20 */
    2097152000                /* maxRate: 2000 rad/s in Q20 */
};

#define Q31_INV_TWO_PI_Q64 2935890503282001226u /* round(2^64/2π) */
#define Q31_PI_Q30         3373259426u          /* round(π·2^30) */
#define Q31_MAX_RATE_HZ    1000000u

static int32_t SinQ30(uint32_t angle)
{
    int32_t s;
    ConeattSinCos_q31(angle, &s, NULL);
    return s;
}

static bool SettingsValid(const ConeattSettings_q31 *c, int32_t *sinLimit)
{
    if (c->sampleRateHz < 1u || c->sampleRateHz > Q31_MAX_RATE_HZ) {
        return false;
    }
    if (c->correction != CONEATT_CORRECTION_NONE && c->correction != CONEATT_CORRECTION_PAPER) {
        return false;
    }
    if (c->nutationLimit == 0u || c->nutationLimit > (CONEATT_Q31_QUARTER_TURN / 2u)) {
        return false;
    }
    *sinLimit = SinQ30(c->nutationLimit);
    if (*sinLimit <= 0) {
        return false;
    }
    /* sin >= sin(limit) > 0 puts δ2 in (0, 180°) */
    if (SinQ30(c->initial.nutation) < *sinLimit || SinQ30(c->referenceNutation) < *sinLimit) {
        return false;
    }
    if (c->minRadialRate < 0 || c->maxRate <= 0) {
        return false;
    }
    return true;
}

/* v = mant·2^-(32 - s)... : the normalised 32-bit mantissa of v (> 0) and s = bitlength - 32. */
static void Normalise(uint64_t v, uint32_t *mant, int32_t *s)
{
    const int32_t bits = 64 - (int32_t)Clz64(v);
    const int32_t excess = bits - 32;
    uint64_t m;
    if (excess > 0) {
        m = (v >> (uint32_t)excess) + ((v >> (uint32_t)(excess - 1)) & 1u);
    } else {
        m = v << (uint32_t)(-excess);
    }
    if (m > (uint64_t)UINT32_MAX) { /* rounding carried into bit 32 */
        m >>= 1;
        *s = excess + 1;
    } else {
        *s = excess;
    }
    *mant = (uint32_t)m;
}

static bool StateValid(const ConeattState_q31 *s);

ConeattStatus ConeattInitialise_q31(ConeattState_q31 *state, const ConeattSettings_q31 *settings)
{
    ConeattState_q31 st;
    int32_t sinLimit = 0;
    int32_t sinRef;
    int32_t cosRef;
    uint64_t q;
    int32_t e;
    if (state == NULL || settings == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!SettingsValid(settings, &sinLimit)) {
        return CONEATT_ERR_INVALID_SETTINGS;
    }
    st.guard = Q31_GUARD;
    st.correction = (uint8_t)settings->correction;
    st.samplesInStep = 0u;
    st.maxRate = settings->maxRate;
    st.minRadialRate = settings->minRadialRate;
    st.sinNutationLimit = sinLimit;
    /* h/6 per Q20 unit in T48: 2^28/(2π·3fs) = (2^64/2π)/(3fs)·2^-36 */
    q = Q31_INV_TWO_PI_Q64 / (3u * (uint64_t)settings->sampleRateHz);
    Normalise(q, &st.stepMant, &e);
    st.stepShift = (uint8_t)(36 - e);
    /* Δε (T48) -> Δε/h (Q20): 2π·2^-48·fs/2·2^20 = π·fs·2^-28 = (π·2^30)·fs·2^-58 */
    q = Q31_PI_Q30 * (uint64_t)settings->sampleRateHz;
    Normalise(q, &st.corrMant, &e);
    st.corrShift = (uint8_t)(58 - e);
    /* |cot δ2ref| = |cos|/sin: q = |cos|·2^32/sin = cot·2^32 */
    ConeattSinCos_q31(settings->referenceNutation, &sinRef, &cosRef);
    q = ((uint64_t)((cosRef < 0) ? -(int64_t)cosRef : (int64_t)cosRef) << 32) / (uint64_t)sinRef;
    if (q == 0u) {
        st.cotMant = 0u;
        st.cotShift = 0u;
    } else {
        Normalise(q, &st.cotMant, &e);
        st.cotShift = (uint8_t)(32 - e);
    }
    st.cotNegative = (uint8_t)((cosRef < 0) ? 1u : 0u);
    st.nutation = settings->initial.nutation;
    st.nutationLow = 0u;
    st.precession.revolutions = 0;
    st.precession.angle = settings->initial.precession;
    st.precession.angleLow = 0u;
    st.spin.revolutions = 0;
    st.spin.angle = settings->initial.spin;
    st.spin.angleLow = 0u;
    st.rollCorrection.revolutions = 0;
    st.rollCorrection.angle = 0u;
    st.rollCorrection.angleLow = 0u;
    st.sampleK.x = 0;
    st.sampleK.y = 0;
    st.sampleK.z = 0;
    st.sampleMid = st.sampleK;
    st.sampleIndex = 0u;
    st.correctionSkips = 0u;
    st.cacheLessX = 0;
    st.cachePhase = 0u;
    st.cacheValid = 0u;
    if (!StateValid(&st)) {
        return CONEATT_ERR_INVALID_SETTINGS;
    }
    *state = st;
    return CONEATT_OK;
}

static bool SampleValid(const ConeattVector3_q31 *v, int32_t maxRate)
{
    return v->x >= -maxRate && v->x <= maxRate && v->y >= -maxRate && v->y <= maxRate &&
           v->z >= -maxRate && v->z <= maxRate;
}

/* The guard word and every field an update relies on for its ranges: a state corrupted after
 * ConeattInitialise_q31 (a stray write, a bit flip) with a value out of its format is refused
 * (CONEATT_ERR_NOT_INITIALISED). Values in range but wrong cannot be told from right ones. */
static bool StateValid(const ConeattState_q31 *s)
{
    return s->guard == Q31_GUARD && s->samplesInStep <= 2u &&
           (s->correction == (uint8_t)CONEATT_CORRECTION_NONE ||
            s->correction == (uint8_t)CONEATT_CORRECTION_PAPER) &&
           s->maxRate > 0 && s->minRadialRate >= 0 && s->sinNutationLimit > 0 &&
           s->sinNutationLimit <= CONEATT_Q31_TRIG_ONE && s->stepMant >= 0x80000000u &&
           s->corrMant >= 0x80000000u && s->stepShift >= 8u && s->stepShift <= 28u &&
           s->corrShift >= 38u && s->corrShift <= 58u && s->cotShift <= 64u &&
           (s->cotMant == 0u || s->cotMant >= 0x80000000u) && s->cotNegative <= 1u &&
           SampleValid(&s->sampleK, s->maxRate) && SampleValid(&s->sampleMid, s->maxRate) &&
           s->cacheValid <= 1u && s->cacheLessX < Q31_LESSX_BOUND &&
           s->cacheLessX > -Q31_LESSX_BOUND;
}

ConeattStatus ConeattUpdate_q31(ConeattState_q31 *state, const ConeattVector3_q31 *rates)
{
    ConeattVector3_q31 w;
    const ConeattVector3_q31 *samples[3];
    Q31Increment inc;
    ConeattAngle_q31 spin;
    ConeattAngle_q31 precession;
    ConeattAngle_q31 correction;
    int64_t simpsonX;
    int64_t simpsonInc;
    int64_t err = 0; /* Δε of this step, eqs. (25)–(26), T48 */
    int64_t correctionRate = 0;
    int64_t nutation;
    ConeattStatus status;
    bool skipped = false;
    Q31Radial next; /* sample k+2's correction values, cached for the next step */
    next.lessX = 0;
    next.phase = 0u;
    next.valid = 0u;
    if (state == NULL || rates == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!StateValid(state)) {
        return CONEATT_ERR_NOT_INITIALISED;
    }
    w = *rates;
    if (!SampleValid(&w, state->maxRate)) {
        return CONEATT_ERR_INPUT_RANGE;
    }
    if (state->samplesInStep == 0u) {
        state->sampleK = w;
        state->cacheValid = 0u;
        state->samplesInStep = 1u;
        return CONEATT_OK;
    }
    if (state->samplesInStep == 1u) {
        state->sampleMid = w;
        state->samplesInStep = 2u;
        return CONEATT_OK;
    }

    samples[0] = &state->sampleK;
    samples[1] = &state->sampleMid;
    samples[2] = &w;
    simpsonX = (int64_t)samples[0]->x + 4 * (int64_t)samples[1]->x + (int64_t)samples[2]->x;
    if (state->correction == (uint8_t)CONEATT_CORRECTION_PAPER) {
        const int32_t r = RollErrorStep(state, samples, simpsonX, &err, &next);
        if (r < 0) {
            return CONEATT_ERR_INPUT_RANGE;
        }
        if (r == 0) {
            skipped = true; /* radial phase not observable: no correction this step */
            err = 0;
        } else if (!MulShift(err, state->corrMant, state->corrShift, &correctionRate) ||
                   correctionRate >= Q31_RATE_BOUND || correctionRate <= -Q31_RATE_BOUND) {
            return CONEATT_ERR_INPUT_RANGE;
        } else {
            /* Δε/h in range */
        }
    }
    status = Rk4Step(state, samples, correctionRate, &inc);
    if (status != CONEATT_OK) {
        return status;
    }
    if (!StepIncrement(state, simpsonX, 0u, &simpsonInc)) {
        return CONEATT_ERR_INPUT_RANGE;
    }
    correction = state->rollCorrection;
    precession = state->precession;
    spin = state->spin;
    nutation = AngleT48(state->nutation, state->nutationLow) + inc.nutation;
    /* δ3 increment = Simpson(ωx) + the rest of eq. (4)'s spin rate - Δε (eq. 26); each term
     * < 2^62, the sum checked by AngleAdd's range only if it is formed safely: */
    if (simpsonInc + inc.spinLessX >= Q31_T48_BOUND ||
        simpsonInc + inc.spinLessX <= -Q31_T48_BOUND || !AngleAdd(&correction, err) ||
        !AngleAdd(&precession, inc.precession) || !AngleAdd(&spin, simpsonInc + inc.spinLessX) ||
        !AngleAdd(&spin, -err) || nutation < 0 || nutation >= Q31_TURN_T48) {
        return CONEATT_ERR_INPUT_RANGE;
    }

    /* commit */
    state->precession = precession;
    state->nutation = (uint32_t)((uint64_t)nutation >> 16);
    state->nutationLow = (uint16_t)((uint64_t)nutation & 0xFFFFu);
    state->spin = spin;
    state->rollCorrection = correction;
    if (skipped) {
        state->correctionSkips++;
    }
    state->sampleK = w;
    state->cacheLessX = next.lessX;
    state->cachePhase = next.phase;
    state->cacheValid = next.valid;
    state->samplesInStep = 1u;
    state->sampleIndex += 2u;
    return CONEATT_OK;
}

ConeattStatus ConeattGetAttitude_q31(const ConeattState_q31 *state, ConeattAttitude_q31 *attitude)
{
    if (state == NULL || attitude == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!StateValid(state)) {
        return CONEATT_ERR_NOT_INITIALISED;
    }
    attitude->sampleIndex = state->sampleIndex;
    attitude->precession = state->precession;
    attitude->nutation = state->nutation;
    attitude->spin = state->spin;
    return CONEATT_OK;
}

ConeattStatus ConeattGetRollCorrection_q31(const ConeattState_q31 *state,
                                           ConeattAngle_q31 *correction, uint32_t *skippedSteps)
{
    if (state == NULL || correction == NULL || skippedSteps == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!StateValid(state)) {
        return CONEATT_ERR_NOT_INITIALISED;
    }
    *correction = state->rollCorrection;
    *skippedSteps = state->correctionSkips;
    return CONEATT_OK;
}
