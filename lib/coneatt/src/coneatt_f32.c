/* coneatt_f32.c — the float32 twin: coneatt_impl.inc compiled with float. */
#include <math.h>
#include <stddef.h> /* NULL */
#include <string.h> /* memset */

#include "coneatt.h"

#define CA_TWIN 32
#include "coneatt_twin.h"

#include "coneatt_impl.inc"
