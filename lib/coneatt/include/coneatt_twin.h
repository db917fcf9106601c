/*
 * coneatt_twin.h — the one vocabulary of code written once for both precision twins: the library
 * (coneatt_api.inc types, coneatt_impl.inc), the twin test bodies (tests/reliability/
 * coneatt_*_twin.inc) and the fuzz harness (tests/fuzz/fuzz_coneatt_impl.inc).
 *
 * No include guard on purpose. Define CA_TWIN as 32 or 64 and include this file: it (re)defines
 *     CA_REAL          float | double
 *     CA_NAME(name)    name##_f32 | name##_f64       (ConeattUpdate -> ConeattUpdate_f32)
 *     CA_C(literal)    a floating literal of CA_REAL  (CA_C(1.5) -> 1.5f | 1.5)
 *     CA_SIN CA_COS CA_ATAN2 CA_SQRT CA_FMA CA_FABS CA_NEXTAFTER   the <math.h> functions
 *     CA_MAX CA_EPS    FLT_MAX/DBL_MAX, FLT_EPSILON/DBL_EPSILON (<float.h>)
 *     CA_TINY          the smallest positive subnormal (<math.h>)
 *     CA_TWO_PI_HI CA_TWO_PI_LO CA_PI_HI CA_INV_TWO_PI CA_DEG      2π as head + tail, π's head,
 *                      1/(2π), π/180 in that precision
 * Include it again with the other CA_TWIN to switch twins; with CA_TWIN undefined it only removes
 * every CA_ name again (coneatt.h does that after declaring both twins' types, so include
 * coneatt.h before defining CA_TWIN). Only the functions a file uses need their headers.
 */
#undef CA_REAL
#undef CA_NAME
#undef CA_C
#undef CA_SIN
#undef CA_COS
#undef CA_ATAN2
#undef CA_SQRT
#undef CA_FMA
#undef CA_FABS
#undef CA_NEXTAFTER
#undef CA_MAX
#undef CA_EPS
#undef CA_TINY
#undef CA_TWO_PI_HI
#undef CA_TWO_PI_LO
#undef CA_PI_HI
#undef CA_INV_TWO_PI
#undef CA_DEG

#if defined(CA_TWIN) && (CA_TWIN == 32)
#define CA_REAL       float
#define CA_NAME(name) name##_f32
#define CA_C(literal) literal##f
#define CA_SIN        sinf
#define CA_COS        cosf
#define CA_ATAN2      atan2f
#define CA_SQRT       sqrtf
#define CA_FMA        fmaf
#define CA_FABS       fabsf
#define CA_NEXTAFTER  nextafterf
#define CA_MAX        FLT_MAX
#define CA_EPS        FLT_EPSILON
#define CA_TINY       nextafterf(0.0f, 1.0f)
/* 2π and π split into a float head and the rounding error of that head (rad). */
#define CA_TWO_PI_HI  6.28318548202514648438f
#define CA_TWO_PI_LO  (-1.748455600074497e-7f)
#define CA_PI_HI      3.14159274101257324219f
#define CA_INV_TWO_PI 0.159154943091895335769f
#define CA_DEG        0.0174532925199432957692f
#elif defined(CA_TWIN) && (CA_TWIN == 64)
#define CA_REAL       double
#define CA_NAME(name) name##_f64
#define CA_C(literal) literal
#define CA_SIN        sin
#define CA_COS        cos
#define CA_ATAN2      atan2
#define CA_SQRT       sqrt
#define CA_FMA        fma
#define CA_FABS       fabs
#define CA_NEXTAFTER  nextafter
#define CA_MAX        DBL_MAX
#define CA_EPS        DBL_EPSILON
#define CA_TINY       nextafter(0.0, 1.0)
#define CA_TWO_PI_HI  6.283185307179586
#define CA_TWO_PI_LO  2.4492935982947064e-16
#define CA_PI_HI      3.141592653589793
#define CA_INV_TWO_PI 0.15915494309189535
#define CA_DEG        0.017453292519943295
#elif defined(CA_TWIN)
#error "coneatt_twin.h: CA_TWIN must be 32 or 64"
#endif
