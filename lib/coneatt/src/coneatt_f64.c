/* coneatt_f64.c — the float64 twin (host only): coneatt_impl.inc compiled with double. It exists so
 * tests and benchmarks can measure the float32 round-off against the same algorithm in double. */
#include <math.h>
#include <stddef.h> /* NULL */
#include <string.h> /* memset */

#include "coneatt.h"

#if !defined(CONEATT_ENABLE_F64)
#error "coneatt_f64.c needs CONEATT_ENABLE_F64 (host builds only)"
#endif

#define CA_REAL double
#define CA_NAME(name) name##_f64
#define CA_C(literal) literal
#define CA_SIN sin
#define CA_COS cos
#define CA_ATAN2 atan2
#define CA_SQRT sqrt
#define CA_FMA fma
#define CA_FABS fabs
#define CA_TWO_PI_HI 6.283185307179586
#define CA_TWO_PI_LO 2.4492935982947064e-16
#define CA_PI_HI 3.141592653589793
#define CA_INV_TWO_PI 0.15915494309189535
#define CA_DEG 0.017453292519943295

#include "coneatt_impl.inc"
