/* coneatt_f64.c — the float64 twin (host only): coneatt_impl.inc compiled with double. It exists so
 * tests and benchmarks can measure the float32 round-off against the same algorithm in double. */
#include <math.h>
#include <stddef.h> /* NULL */
#include <string.h> /* memset */

#include "coneatt.h"
#include "coneatt_prefilter.h"

#if !defined(CONEATT_ENABLE_F64)
#error "coneatt_f64.c needs CONEATT_ENABLE_F64 (host builds only)"
#endif

#define CA_TWIN 64
#include "coneatt_twin.h"
#define CA_OWN_MATH    0                  /* the reference twin: the C library's sin, cos, atan2 */
#define CA_ROUND_TURNS 6755399441055744.0 /* 1.5·2^52 */
#if defined(FP_FAST_FMA)
#define CA_FAST_FMA 1
#else
#define CA_FAST_FMA 0
#endif

#include "coneatt_impl.inc"

#include "coneatt_prefilter.inc"
#include "coneatt_prefilter_fit.inc"
#include "coneatt_restbias.inc"
