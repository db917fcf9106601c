/* coneatt_f32.c — the float32 twin: coneatt_impl.inc compiled with float. */
#include <math.h>
#include <stddef.h> /* NULL */
#include <string.h> /* memset */

#include "coneatt.h"
#include "coneatt_prefilter.h"

#define CA_TWIN 32
#include "coneatt_twin.h"
/* the update's sin/cos/atan2 are the library's own (coneatt_math.inc); only the public helpers of
 * eqs. (3)/(4), which take any angle, use the C library's */
#define CA_OWN_MATH    1
#define CA_ROUND_TURNS 12582912.0f /* 1.5·2^23: (t + M) − M rounds |t| < 2^22 to an integer */
#if defined(__ARM_FEATURE_FMA) || defined(FP_FAST_FMAF)
#define CA_FAST_FMA 1 /* fmaf is one instruction (Cortex-M4F/M7: vfma.f32) */
#else
#define CA_FAST_FMA 0
#endif

#include "coneatt_impl.inc"

#include "coneatt_prefilter.inc"
#include "coneatt_prefilter_fit.inc"
#include "coneatt_restbias.inc"
