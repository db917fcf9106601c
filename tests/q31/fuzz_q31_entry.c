/* fuzz_q31_entry.c — libFuzzer entry point of the q31 harness (`make q31-fuzz`). */
#include <stddef.h>
#include <stdint.h>

#include "fuzz_q31.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return Q31FuzzOne(data, size);
}
