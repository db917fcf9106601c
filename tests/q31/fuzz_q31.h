/* fuzz_q31.h — the q31 twin's fuzz harness (tests/q31/fuzz_q31.c). */
#ifndef FUZZ_Q31_H
#define FUZZ_Q31_H

#include <stddef.h>
#include <stdint.h>

/* Runs one input; aborts when a contract of coneatt_q31.h does not hold. Returns 0. */
int Q31FuzzOne(const uint8_t *data, size_t size);

#endif /* FUZZ_Q31_H */
