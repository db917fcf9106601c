/*
 * coneatt_q31_prim.c — the q31 twin's fixed-point primitives: sin/cos, atan2 (and the magnitude
 * from the same CORDIC), square root, reciprocal, and the extended-precision products the angle
 * totals need. Integer only (no float, no double, no libm: `make q31-check`). The products are the
 * 32x32-bit helpers of coneatt_q31_internal.h, so no primitive calls a 64x64-bit multiply.
 */
#include "coneatt_q31_internal.h"

/* ---- extended precision (the angle totals) ----------------------------------------------------- */

bool Q31MulShift(int64_t a, uint32_t m, uint32_t sh, int64_t *out)
{
    const uint64_t ua = Q31AbsU64(a);
    if ((ua >> 32) == 0u) {
        /* |a| < 2^32: the product fits 64 bits (the common case, same result as below) */
        const uint64_t p = Q31MulU64((uint32_t)ua, m);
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
    {
        const uint64_t pLo = Q31MulU64((uint32_t)(ua & 0xFFFFFFFFu), m);
        const uint64_t pHi = Q31MulU64((uint32_t)(ua >> 32), m); /* < 2^63 */
        const uint64_t hi = pHi + (pLo >> 32);                   /* bits 32..95 of the product */
        const uint32_t lo = (uint32_t)pLo;                       /* bits 0..31 */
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
            {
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
        }
        if (r >= (UINT64_C(1) << 62)) {
            return false;
        }
        *out = (a < 0) ? -(int64_t)r : (int64_t)r;
        return true;
    }
}

bool Q31ShiftRoundU64(uint64_t v, int32_t k, uint64_t *out)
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

void Q31Normalise(uint64_t v, uint32_t *mant, int32_t *s)
{
    const int32_t bits = 64 - (int32_t)Q31Clz64(v);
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

/* ---- sin, cos ----------------------------------------------------------------------------------- */

#define Q31_PI_Q29 1686629713 /* round(π·2^29) */

/* Table + Taylor: angle = a0 + x with a0 the nearest of 64 points per quadrant (|x| <= 0.0123
 * rad), sin(a0 + x) = s0 - s0·(1 - cos x) + c0·sin x, cos(a0 + x) = c0 - c0·(1 - cos x) - s0·sin x,
 * 1 - cos x = x²/2 - x⁴/24, sin x = x - x³/6 (truncation < 3e-12). x in Q36, x² in Q40, 1 - cos x
 * in Q41 then Q36; the small terms x³/6 and x⁴/24 from 16-bit parts (one MULS each); the two
 * corrections of each result summed in Q34 and rounded once. Six high-word products per call. */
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
    const uint32_t idx = (r + 0x800000u) >> 24; /* 0..64 */
    /* d = r - idx·2^24 in [-2^23, 2^23) BAM; d·2^8 is the wrapped r·2^8 */
    const int32_t d8 = Q31WrapInt32(r << 8);
    const int32_t x = Q31MulHiR(d8, Q31_PI_Q29); /* Q36 rad = d·π·2^5, |x| < 2^29.7 */
    const int32_t x2 = Q31MulHiR(x, x);          /* Q40, < 2^27.3 */
    const int32_t x2h = x2 >> 14;                /* Q26, < 2^13.3 */
    const int32_t x4q = (x2h * x2h) >> 16;       /* x⁴ Q36, < 1600 */
    const int32_t x3 = ((x >> 14) * x2h) >> 12;  /* x³ Q36, < 2^17 */
    const int32_t vc = ((x2 - ((x4q * 21845) >> 14)) + 16) >> 5; /* 1 - cos x, Q36 */
    const int32_t sx = x - ((x3 * 10923) >> 16);                 /* sin x, Q36 */
    const int32_t s0 = kSinQ30[idx];
    const int32_t c0 = kSinQ30[64u - idx];
    /* corrections in Q34 (|.| < 2^28) */
    const int32_t ds = Q31MulHiR(c0, sx) - Q31MulHiR(s0, vc);
    const int32_t dc = -Q31MulHiR(s0, sx) - Q31MulHiR(c0, vc);
    int32_t s = s0 + ((ds + 8) >> 4);
    int32_t c = c0 + ((dc + 8) >> 4);
    int32_t t;
    if (s > (1 << 30)) {
        s = 1 << 30;
    }
    if (c > (1 << 30)) {
        c = 1 << 30;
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
        *sinQ30 = s;
    }
    if (cosQ30 != NULL) {
        *cosQ30 = c;
    }
}

/* ---- atan2 and magnitude ----------------------------------------------------------------------- */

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

#define Q31_CORDIC_N        12          /* iterations */
#define Q31_CORDIC_INV_GAIN 2608131600u /* round(2^32 / Π sqrt(1 + 2^-2i)), i < 12 */
#define Q31_BAM_PER_RAD     683565276u  /* round(2^32 / 2π) */

/* CORDIC vectoring on the first octant (0 <= yy <= xx, xx > 0), the vector scaled by 2^k so that
 * xx is in [2^29, 2^30) (with the gain 1.647 the magnitude stays below 2^32, held unsigned):
 * Q31_CORDIC_N iterations with rounded shifts, always all of them (the gain must not depend on the
 * input), leave a residual angle θ = atan(y/x) with |y/x| <= 2^-11. The finish: θ = t - t³/3
 * with t = y/x (t³/3 < 2^-34 rad dropped), 1/x from the reciprocal table and one Newton step
 * (relative 2^-14, so |error| <= 2^-25 rad = 20·2^-32 turn), and |v| = x·(1 + t²/2)/gain. Returns
 * the angle (BAM, <= 1/8 turn), *mag = |v|·2^k (relative error <= 2^-25), *k the scale. The
 * shifts of y, which can be negative, use >> on a signed value: implementation-defined in C99,
 * arithmetic on every compiler this project builds with (gcc, clang); the unit test's dense grid
 * and the target test would show anything else. */
static uint32_t CordicOctant(uint32_t xx, uint32_t yy, uint32_t *mag, int32_t *k)
{
    /* atan(2^-i) as binary angles, i = 0..11 (round(atan(2^-i)·2^32/2π)) */
    static const uint32_t kAtanBam[Q31_CORDIC_N] = { 536870912u, 316933406u, 167458907u, 85004756u,
                                                     42667331u,  21354465u,  10679838u,  5340245u,
                                                     2670163u,   1335087u,   667544u,    333772u };
    const uint32_t lz = Q31Clz32(xx);
    uint32_t x;
    int32_t y;
    uint32_t z;
    uint32_t i;
    if (lz >= 2u) {
        x = xx << (lz - 2u);
        y = (int32_t)(yy << (lz - 2u));
    } else {
        x = xx >> (2u - lz);
        y = (int32_t)(yy >> (2u - lz));
    }
    *k = (int32_t)lz - 2;
    if (y == 0) { /* on the axis: exact angle and magnitude */
        *mag = x;
        return 0u;
    }
    { /* i = 0: rotate by -45° (y >= 0 in the first octant) */
        const uint32_t x0 = x;
        x += (uint32_t)y;
        y -= (int32_t)x0;
        z = kAtanBam[0];
    }
    for (i = 1u; i < (uint32_t)Q31_CORDIC_N; i++) {
        const int32_t dx = (y + (1 << (i - 1u))) >> i;
        const int32_t dy = (int32_t)((x + (1u << (i - 1u))) >> i);
        if (y > 0) {
            x += (uint32_t)dx;
            y -= dy;
            z += kAtanBam[i];
        } else {
            x -= (uint32_t)dx;
            y += dy;
            z -= kAtanBam[i];
        }
    }
    {                                    /* the finish: x in [2^29.7, 2^31.3), |y| <= x·2^-11 */
        const uint32_t xl = Q31Clz32(x); /* 0..2 */
        const uint32_t m = x << xl;
        uint32_t r = kRecipStart[(m >> 25) & 63u]; /* 2^63/m within 2^-7 */
        const int32_t e = (int32_t)Q31Asr64(Q31RemainderFromHalf(Q31MulU64(m, r)), 32);
        int32_t t;  /* y/x in Q(31 - xl), |t| <= 2^20.3 */
        int32_t t2; /* t²/2 in Q32, <= 2^9 */
        uint32_t g;
        const int64_t rn = (int64_t)r + Q31MulHiRU(2 * e, r); /* within 2^-14 */
        r = (rn > (int64_t)UINT32_MAX) ? UINT32_MAX : (uint32_t)rn;
        t = Q31MulHiRU(y, r);
        /* θ = t·2^(xl - 31) rad, t²/2 = t²·2^(2xl - 62)/2 in Q32 (|t| << 3 < 2^23.3) */
        z += (uint32_t)Q31MulHiRU(t * (2 << xl), Q31_BAM_PER_RAD);
        t2 = Q31MulHiR(t * (2 << xl), t * (1 << xl));
        g = (uint32_t)((Q31MulU64(x, Q31_CORDIC_INV_GAIN) + 0x80000000u) >> 32);
        *mag = g + (((g >> 9) * (uint32_t)t2) >> 23);
    }
    return z;
}

uint32_t Q31Polar(int32_t y, int32_t x, uint32_t *mag, int32_t *magShift)
{
    const uint32_t ax = Q31AbsU32(x);
    const uint32_t ay = Q31AbsU32(y);
    uint32_t a;
    if (ax == 0u && ay == 0u) {
        *mag = 0u;
        *magShift = 0;
        return 0u;
    }
    if (ay <= ax) {
        a = CordicOctant(ax, ay, mag, magShift);
    } else {
        a = CONEATT_Q31_QUARTER_TURN - CordicOctant(ay, ax, mag, magShift);
    }
    if (x < 0) {
        a = 0x80000000u - a; /* 180° - a */
    }
    if (y < 0) {
        a = (uint32_t)0 - a; /* -a */
    }
    return a;
}

uint32_t ConeattAtan2_q31(int32_t y, int32_t x)
{
    uint32_t mag;
    int32_t shift;
    return Q31Polar(y, x, &mag, &shift);
}

/* ---- square root -------------------------------------------------------------------------------- */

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
    uint32_t s;
    uint64_t s64;
    uint64_t rem;
    uint32_t i;
    if (x == 0u) {
        return 0u;
    }
    shift = Q31Clz64(x) & ~1u;
    halfShift = shift / 2u;
    v = x << shift;
    s = FloorSqrt32((uint32_t)(v >> 32)) << 16;                        /* s <= sqrt(v) */
    rem = v - Q31MulU64(s, s);                                         /* < 2^50 */
    s64 = (uint64_t)s + (uint64_t)((uint32_t)(rem >> 17) / (s >> 16)); /* >= floor(sqrt(v)) - 1 */
    s = (s64 > (uint64_t)UINT32_MAX) ? UINT32_MAX : (uint32_t)s64;
    for (i = 0u; i < 4u && Q31MulU64(s, s) > v; i++) {
        s--;
    }
    for (i = 0u; i < 4u && s < UINT32_MAX && Q31MulU64(s + 1u, s + 1u) <= v; i++) {
        s++;
    }
    s >>= halfShift;
    rem = x - Q31MulU64(s, s); /* x - floor(sqrt x)²; (s + 1/2)² = s² + s + 1/4 */
    if (rem > (uint64_t)s && s < UINT32_MAX) {
        s++;
    }
    return s;
}

/* ---- reciprocal --------------------------------------------------------------------------------- */

/* Table start (2^-7), three Newton steps x <- x + x·(2^63 - m·x)/2^63 on 32x32 products (relative
 * error 2^-7 -> 2^-14 -> 2^-28 -> ~2^-31), then exact rounding with the remainder. */
uint32_t ConeattReciprocal_q31(uint32_t m)
{
    uint32_t x;
    int64_t rem;
    uint32_t i;
    if (m < 0x80000000u) {
        return 0u;
    }
    x = kRecipStart[(m >> 25) & 63u];
    for (i = 0u; i < 3u; i++) {
        const int32_t e = (int32_t)Q31Asr64(Q31RemainderFromHalf(Q31MulU64(m, x)), 32); /* < 2^25 */
        const int64_t next = (int64_t)x + Q31MulHiRU(2 * e, x); /* x·e/2^31 */
        x = (next > (int64_t)UINT32_MAX) ? UINT32_MAX : (uint32_t)next;
    }
    /* exact rounding: |2^63 - m·x| <= m/2 */
    rem = Q31RemainderFromHalf(Q31MulU64(m, x));
    for (i = 0u; i < 8u && (2 * rem > (int64_t)m) && x < UINT32_MAX; i++) {
        x++;
        rem -= (int64_t)m;
    }
    for (i = 0u; i < 8u && (2 * rem < -(int64_t)m); i++) {
        x--;
        rem += (int64_t)m;
    }
    return x;
}
