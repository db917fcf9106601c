/* coneatt_f32.c — the float32 twin: coneatt_impl.inc compiled with float. */
#include <math.h>
#include <stddef.h> /* NULL */
#include <string.h> /* memset */

#include "coneatt.h"

#define CA_REAL float
#define CA_NAME(name) name##_f32
#define CA_C(literal) literal##f
#define CA_SIN sinf
#define CA_COS cosf
#define CA_ATAN2 atan2f
#define CA_SQRT sqrtf
#define CA_FMA fmaf
#define CA_FABS fabsf
/* 2π and π split into a float head and the rounding error of that head (rad). */
#define CA_TWO_PI_HI 6.28318548202514648438f
#define CA_TWO_PI_LO (-1.748455600074497e-7f)
#define CA_PI_HI 3.14159274101257324219f
#define CA_INV_TWO_PI 0.159154943091895335769f
#define CA_DEG 0.0174532925199432957692f

#include "coneatt_impl.inc"
