/*
 * coneatt_math.inc — the library's own math primitives, written once per precision like
 * coneatt_impl.inc (which includes this file first). The including file defines CA_REAL, CA_NAME,
 * CA_C, CA_FMA, CA_FABS, and CA_OWN_MATH as 1 (float32 twin) or 0 (float64 twin: then also
 * CA_SIN, CA_COS, CA_ATAN2).
 *
 * float32 (CA_OWN_MATH 1): polynomials of our own (minimax fits, coefficients rounded to float),
 * evaluated with fmaf (one vfma instruction on the Cortex-M4F), so the target links no libm
 * trigonometry at all (newlib's sinf/cosf pull in ~3 KB of large-argument reduction, cost 17–112
 * instructions depending on the argument, and atan2f calls fabsf out of line). float64 (host
 * reference twin): the same functions on top of the C library, so both twins run the same
 * algorithm with the same domains and the double twin stays the reference.
 *
 * Maximum errors of the float32 versions (absolute; against the C library in double on the same
 * float inputs), measured by tests/unit/test_coneatt_math.c; with CONEATT_MATH_EXHAUSTIVE=1
 * (`make math-exhaustive`) over every float of the stated ranges, in `make test` every 16th:
 *   SinCosKernel  r in [2^-40, π/4]   sin 4.1e-8 (0.70 ulp), cos − 1 3.8e-8
 *   SinCos        x in [2^-12, 8]     sin 8.0e-8, cos 8.6e-8; every 4096th float of (8, 2e5]:
 *                                     sin 7.6e-8, cos 7.9e-8; beyond (whole turns first, a
 *                                     geometric grid): |Δsin| + |Δcos| 4.2e-7 up to 1e7, 3.1e-5
 *                                     up to the domain's end 6.7e9
 *   Atan2         y/x in [2^-12, 1]   9.3e-8 rad; any quadrant and magnitude (65536-direction
 *                                     rings, |v| from 1e-6 to 1e5): 2.8e-7 rad, i.e. about one
 *                                     ulp of the result, from the final ±π/2, ±π offsets
 *   Rotate        |d| <= 2 rad        2.3e-7 (|Δcos| + |Δsin|)
 * The Atan2 error does not accumulate in the correction: the radial phases of eq. (15) are only
 * ever differenced between samples (eq. 16), so each sample's error cancels in the sum.
 */

/* CA_INLINE (also used by coneatt_impl.inc): functions of the step's hot path that GCC would otherwise keep out of line (called three times
 * each): inlined, they keep their values in FPU registers instead of passing them in memory. */
#if defined(__GNUC__)
#define CA_INLINE inline __attribute__((always_inline))
#else
#define CA_INLINE inline
#endif
/* CA_NOINLINE: functions kept out of line so that their frame and code stay off the hot path. */
#if defined(__GNUC__)
#define CA_NOINLINE __attribute__((noinline))
#else
#define CA_NOINLINE
#endif
/* CA_COLD: functions off the update's usual path (settings, getters, wraps, wide arguments):
 * compiled for size (GCC's cold attribute), which keeps the library's flash down. */
#if defined(__GNUC__)
#define CA_COLD __attribute__((cold))
#else
#define CA_COLD
#endif

/* SinCos's domain. Up to CA_SINCOS_FAST_ARG one reduction by π/2 (below: exact up to
 * n·|π/2 − (hi + lo)| < 1e-10 rad, and x·2/π rounds to within 0.004 of the nearest integer, so
 * |r| stays inside the kernel's fit interval). Above it, up to CA_SINCOS_MAX_ARG (2^30 turns, the
 * range of the library's turn arithmetic), a first reduction by whole turns of 2π: absolute
 * error up to ~2e-5 rad at the top, reached only by steps that are meaningless anyway (the RK4
 * stages of extreme settings, e.g. a roll correction of 1e9 rad per step), which the library
 * must still compute deterministically and finitely. Every physical angle (φ = δ1 − δ3 in
 * [−2π, 2π], the nutation in (0, π), the stage offsets) takes the fast path. */
#define CA_SINCOS_FAST_ARG CA_C(2.0e5)
#define CA_SINCOS_MAX_ARG  CA_C(6.7e9)
#define CA_QUARTER_PI      CA_C(0.785398163397448309616)

#if CA_OWN_MATH

/* π/2 = CA_PIO2_HI + CA_PIO2_LO (float head, then the float of the rest) */
#define CA_PIO2_HI     1.57079637050628662109f
#define CA_PIO2_LO     (-4.37113900018624283e-8f)
#define CA_TWO_OVER_PI 0.636619772367581343076f
#define CA_ROUND_MAGIC 12582912.0f /* 1.5·2^23: (t + M) − M rounds |t| < 2^22 to an integer */
/* 2π = hi + lo */
#define CA_MATH_TWO_PI_HI  6.28318548202514648438f
#define CA_MATH_TWO_PI_LO  (-1.748455600074497e-7f)
#define CA_MATH_INV_TWO_PI 0.159154943091895335769f

/* sin r = r + r³(S1 + r²(S2 + r² S3)), relative error 4.5e-9 on [0, π/4] before rounding;
 * cos r − 1 = r²(−1/2 + r²(C1 + r²(C2 + r² C3))), absolute error 1.2e-10 before rounding. */
#define CA_S1 (-1.666665308e-1f)
#define CA_S2 8.332063860e-3f
#define CA_S3 (-1.950213288e-4f)
#define CA_C1 4.166664438e-2f
#define CA_C2 (-1.388724273e-3f)
#define CA_C3 2.442388714e-5f

/* sin r and cos r − 1 for |r| <= π/4 (a little beyond is fine: the fit interval is 2 % wider).
 * cos − 1 is returned rather than cos so a rotation by a small r keeps its precision. */
static CA_INLINE void CA_NAME(SinCosKernel)(CA_REAL r, CA_REAL *s, CA_REAL *cm1)
{
    const CA_REAL z = r * r;
    const CA_REAL ps = CA_FMA(z, CA_FMA(z, CA_S3, CA_S2), CA_S1);
    const CA_REAL pc = CA_FMA(z, CA_FMA(z, CA_FMA(z, CA_C3, CA_C2), CA_C1), CA_C(-0.5));
    *s = CA_FMA(z * r, ps, r);
    *cm1 = z * pc;
}

/* x − 2π·(nearest whole turn), for CA_SINCOS_FAST_ARG < |x| <= CA_SINCOS_MAX_ARG: the head
 * product is rounded once by the fma, the result is below 2π plus a few rad. */
CA_COLD static CA_REAL CA_NAME(ReduceTurns)(CA_REAL x)
{
    /* whole turns toward zero (|x/2π| < 1.07e9 fits int32): the rest is below one turn */
    const CA_REAL n = (CA_REAL)(int32_t)(x * CA_MATH_INV_TWO_PI);
    return CA_FMA(-n, CA_MATH_TWO_PI_LO, CA_FMA(-n, CA_MATH_TWO_PI_HI, x));
}

/* sin x and cos x for |x| <= CA_SINCOS_FAST_ARG (callers check): x = n·π/2 + r with |r| <= π/4,
 * n the nearest integer to x·2/π, r from the two-part π/2 (the first fma is exact: |x − n·hi| < 1
 * is a multiple of ulp(x) ≥ 2^-24). */
static CA_INLINE void CA_NAME(SinCosReduced)(CA_REAL x, CA_REAL *s, CA_REAL *c)
{
    const CA_REAL nReal = (x * CA_TWO_OVER_PI + CA_ROUND_MAGIC) - CA_ROUND_MAGIC;
    const CA_REAL r = CA_FMA(-nReal, CA_PIO2_LO, CA_FMA(-nReal, CA_PIO2_HI, x));
    const uint32_t quadrant = (uint32_t)(int32_t)nReal; /* two's complement: low bits = n mod 4 */
    CA_REAL sr;
    CA_REAL cm1;
    CA_REAL cr;
    CA_NAME(SinCosKernel)(r, &sr, &cm1);
    cr = CA_C(1.0) + cm1;
    if ((quadrant & 1u) != 0u) {
        const CA_REAL t = sr;
        sr = cr;
        cr = -t;
    }
    if ((quadrant & 2u) != 0u) {
        sr = -sr;
        cr = -cr;
    }
    *s = sr;
    *c = cr;
}

/* sin x and cos x; above CA_SINCOS_FAST_ARG whole turns are taken out first (ReduceTurns). False
 * (and 0, 1 out) when |x| > CA_SINCOS_MAX_ARG or x is NaN. */
static bool CA_NAME(SinCos)(CA_REAL x, CA_REAL *s, CA_REAL *c)
{
    CA_REAL reduced = x;
    if (!(CA_FABS(x) <= CA_SINCOS_FAST_ARG)) {
        if (!(CA_FABS(x) <= CA_SINCOS_MAX_ARG)) {
            *s = CA_C(0.0);
            *c = CA_C(1.0);
            return false;
        }
        reduced = CA_NAME(ReduceTurns)(x);
    }
    CA_NAME(SinCosReduced)(reduced, s, c);
    return true;
}

/* SinCos of two angles (the RK4 step start's φ and δ2) in one call: both on the fast path share
 * the polynomial's coefficients. */
static CA_INLINE bool CA_NAME(SinCosPair)(CA_REAL x1, CA_REAL *s1, CA_REAL *c1, CA_REAL x2,
                                          CA_REAL *s2, CA_REAL *c2)
{
    if ((CA_FABS(x1) <= CA_SINCOS_FAST_ARG) && (CA_FABS(x2) <= CA_SINCOS_FAST_ARG)) {
        CA_NAME(SinCosReduced)(x1, s1, c1);
        CA_NAME(SinCosReduced)(x2, s2, c2);
        return true;
    }
    {
        /* on copies (SinCos is out of line): the caller's outputs keep their registers */
        CA_REAL a;
        CA_REAL b;
        CA_REAL c;
        CA_REAL d;
        const bool ok1 = CA_NAME(SinCos)(x1, &a, &b); /* SinCos writes both outputs always */
        const bool ok2 = CA_NAME(SinCos)(x2, &c, &d);
        *s1 = a;
        *c1 = b;
        *s2 = c;
        *c2 = d;
        return ok1 && ok2;
    }
}

/* atan a = a + a³(A1 + a²(A2 + a²(A3 + a² A4))) on [0, tan(π/8)], relative error 2.1e-8. */
#define CA_A1       (-3.333294631e-1f)
#define CA_A2       1.997758983e-1f
#define CA_A3       (-1.387626796e-1f)
#define CA_A4       8.048829725e-2f
#define CA_TAN_PI_8 0.414213562373095048802f

/* atan2(y, x) in [−π, π], one division: the ratio of the smaller to the larger magnitude is
 * brought below tan(π/8) with atan(n/d) = π/4 + atan((n − d)/(n + d)) before dividing.
 * atan2(0, 0) = 0; the sign of a zero y is not looked at (atan2(−0, −1) = +π). */
static CA_INLINE CA_REAL CA_NAME(Atan2)(CA_REAL y, CA_REAL x)
{
    const CA_REAL ax = CA_FABS(x);
    const CA_REAL ay = CA_FABS(y);
    const bool swap = ay > ax;
    CA_REAL num = swap ? ax : ay;
    CA_REAL den = swap ? ay : ax;
    CA_REAL base = CA_C(0.0);
    CA_REAL a;
    CA_REAL z;
    CA_REAL angle;
    if (num > CA_TAN_PI_8 * den) {
        const CA_REAL diff = num - den;
        den = num + den;
        num = diff;
        base = CA_QUARTER_PI;
    }
    if (!(den > CA_C(0.0))) {
        return CA_C(0.0); /* (0, 0) */
    }
    a = num / den;
    z = a * a;
    angle = base + CA_FMA(a * z, CA_FMA(z, CA_FMA(z, CA_FMA(z, CA_A4, CA_A3), CA_A2), CA_A1), a);
    if (swap) {
        angle = (CA_PIO2_HI - angle) + CA_PIO2_LO;
    }
    if (x < CA_C(0.0)) {
        angle = (CA_C(2.0) * CA_PIO2_HI - angle) + CA_C(2.0) * CA_PIO2_LO;
    }
    return (y < CA_C(0.0)) ? -angle : angle;
}

#else /* the float64 twin: the C library, same domains */

static inline void CA_NAME(SinCosKernel)(CA_REAL r, CA_REAL *s, CA_REAL *cm1)
{
    const CA_REAL h = CA_SIN(CA_C(0.5) * r);
    *s = CA_SIN(r);
    *cm1 = CA_C(-2.0) * h * h; /* cos r − 1 without cancellation */
}

static bool CA_NAME(SinCos)(CA_REAL x, CA_REAL *s, CA_REAL *c)
{
    if (!(CA_FABS(x) <= CA_SINCOS_MAX_ARG)) {
        *s = CA_C(0.0);
        *c = CA_C(1.0);
        return false;
    }
    *s = CA_SIN(x);
    *c = CA_COS(x);
    return true;
}

static bool CA_NAME(SinCosPair)(CA_REAL x1, CA_REAL *s1, CA_REAL *c1, CA_REAL x2, CA_REAL *s2,
                                CA_REAL *c2)
{
    return CA_NAME(SinCos)(x1, s1, c1) && CA_NAME(SinCos)(x2, s2, c2);
}

static CA_REAL CA_NAME(Atan2)(CA_REAL y, CA_REAL x)
{
    return CA_ATAN2(y, x);
}

#endif

#define CA_ROTATE_SMALL CA_C(0.0009765625) /* 2^-10 */

/* (c, s) = (cos, sin) of an angle a, turned to a + d, for any d up to SinCos's domain: below 2^-10
 * by a second-order series, up to π/4 by the kernel (a rotation that keeps the precision of
 * (c, s): it adds c·(cos d − 1) − s·sin d to c), beyond by a full SinCos of d. False (c, s
 * untouched) when d is beyond SinCos's domain. Out of line; the RK4 stages call the inline
 * RotateSmall / RotateMid, which take their own case inline and come here for the others. */
CA_COLD static bool CA_NAME(RotateAny)(CA_REAL d, CA_REAL *c, CA_REAL *s)
{
    CA_REAL sd;
    CA_REAL cm1;
    const CA_REAL c0 = *c;
    const CA_REAL s0 = *s;
    const CA_REAL ad = CA_FABS(d);
    if (ad <= CA_ROTATE_SMALL) {
        /* second order: cos(a + d) = c − d·(s + d/2·c), sin(a + d) = s + d·(c − d/2·s); the first
         * term left out, d³/6, is below 3e-11 */
        const CA_REAL halfD = CA_C(0.5) * d;
        *c = CA_FMA(-d, CA_FMA(halfD, c0, s0), c0);
        *s = CA_FMA(d, CA_FMA(-halfD, s0, c0), s0);
        return true;
    }
    if (ad <= CA_QUARTER_PI) {
        CA_NAME(SinCosKernel)(d, &sd, &cm1);
    } else {
        CA_REAL cd;
        if (!CA_NAME(SinCos)(d, &sd, &cd)) {
            return false;
        }
        cm1 = cd - CA_C(1.0);
    }
    *c = c0 + CA_FMA(c0, cm1, -s0 * sd);
    *s = s0 + CA_FMA(s0, cm1, c0 * sd);
    return true;
}

/* RotateAny on copies of *c and *s: the inline callers' (c, s) do not have their address taken by
 * the out-of-line call, so they stay in registers on the usual path. */
static CA_INLINE bool CA_NAME(RotateAnyCopy)(CA_REAL d, CA_REAL *c, CA_REAL *s)
{
    CA_REAL cc = *c;
    CA_REAL ss = *s;
    const bool ok = CA_NAME(RotateAny)(d, &cc, &ss);
    *c = cc;
    *s = ss;
    return ok;
}

/* RotateAny with its |d| <= 2^-10 case inline (the nutation's stage offsets, stage 3's phase). */
static CA_INLINE bool CA_NAME(RotateSmall)(CA_REAL d, CA_REAL *c, CA_REAL *s)
{
    if (CA_FABS(d) <= CA_ROTATE_SMALL) {
        const CA_REAL c0 = *c;
        const CA_REAL s0 = *s;
        const CA_REAL halfD = CA_C(0.5) * d;
        *c = CA_FMA(-d, CA_FMA(halfD, c0, s0), c0);
        *s = CA_FMA(d, CA_FMA(-halfD, s0, c0), s0);
        return true;
    }
    return CA_NAME(RotateAnyCopy)(d, c, s);
}

/* RotateAny with its |d| <= π/4 case inline, by the kernel (the phase's stage offsets at stages 2
 * and 4, h/2·φ' and h·φ'). */
static CA_INLINE bool CA_NAME(RotateMid)(CA_REAL d, CA_REAL *c, CA_REAL *s)
{
    if (CA_FABS(d) <= CA_QUARTER_PI) {
        const CA_REAL c0 = *c;
        const CA_REAL s0 = *s;
        CA_REAL sd;
        CA_REAL cm1;
        CA_NAME(SinCosKernel)(d, &sd, &cm1);
        *c = c0 + CA_FMA(c0, cm1, -s0 * sd);
        *s = s0 + CA_FMA(s0, cm1, c0 * sd);
        return true;
    }
    return CA_NAME(RotateAnyCopy)(d, c, s);
}
