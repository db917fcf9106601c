/*
 * coneatt_mbedtls_config.h — the Mbed TLS configuration of the Cortex-M4F build (mk/mbedtls.mk):
 * AES-128 and CMAC for the authenticated commands (firmware/app_auth.c), nothing else. Its
 * allocations (the cipher and CMAC contexts, one pair per MAC) come from a static pool handed to
 * memory_buffer_alloc by app_auth.c: no heap.
 */
#ifndef CONEATT_MBEDTLS_CONFIG_H
#define CONEATT_MBEDTLS_CONFIG_H

#define MBEDTLS_AES_C
#define MBEDTLS_AES_ROM_TABLES /* the S-box and T-tables in flash, not 8 KiB of RAM */
#define MBEDTLS_CIPHER_C
#define MBEDTLS_CMAC_C
#define MBEDTLS_PLATFORM_C
#define MBEDTLS_PLATFORM_MEMORY
#define MBEDTLS_MEMORY_BUFFER_ALLOC_C
/* no libc calloc/free/exit behind the library (no heap, no exit on the target) */
#define MBEDTLS_PLATFORM_NO_STD_FUNCTIONS
/* memory_buffer_alloc "exits" on a corrupted pool header (a bug): trap (HardFault) instead */
void ConeattMbedtlsTrap(int status);
#define MBEDTLS_PLATFORM_EXIT_MACRO ConeattMbedtlsTrap

#include "mbedtls/check_config.h"

#endif /* CONEATT_MBEDTLS_CONFIG_H */
