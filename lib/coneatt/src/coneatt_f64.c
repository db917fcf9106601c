/* coneatt_f64.c — the float64 twin (host only): coneatt_impl.inc compiled with double. It exists so
 * tests and benchmarks can measure the float32 round-off against the same algorithm in double. */
#include <math.h>
#include <stddef.h> /* NULL */
#include <string.h> /* memset */

#include "coneatt.h"

#if !defined(CONEATT_ENABLE_F64)
#error "coneatt_f64.c needs CONEATT_ENABLE_F64 (host builds only)"
#endif

#define CA_TWIN 64
#include "coneatt_twin.h"

#include "coneatt_impl.inc"
