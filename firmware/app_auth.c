/*
 * app_auth.c — AES-128-CMAC for the authenticated commands, see app_auth.h. AES and CMAC are
 * Mbed TLS's (mbedtls_cipher_cmac); nothing cryptographic is written here.
 */
#include "app_auth.h"

#include <stddef.h>

#include "mbedtls/cipher.h"
#include "mbedtls/cmac.h"
#if defined(MBEDTLS_MEMORY_BUFFER_ALLOC_C)
#include "mbedtls/memory_buffer_alloc.h"

/* The target's Mbed TLS (firmware/mbedtls/coneatt_mbedtls_config.h) allocates from this pool, not
 * from a heap: one cipher + CMAC context per MAC, freed before AppAuthCmac returns. */
static unsigned char authPool[1536u];
static bool authPoolReady = false;

/* What Mbed TLS calls instead of exit() (coneatt_mbedtls_config.h): its pool is corrupt, a bug
 * that must not be run past. */
void ConeattMbedtlsTrap(int status)
{
    (void)status;
    __builtin_trap();
}

static void AuthPoolInitialise(void)
{
    if (!authPoolReady) {
        mbedtls_memory_buffer_alloc_init(authPool, sizeof(authPool));
        authPoolReady = true;
    }
}
#else
/* The host's Mbed TLS (Debian's libmbedcrypto) allocates its two contexts with calloc/free. */
static void AuthPoolInitialise(void) {}
#endif

bool AppAuthCmac(const uint8_t key[APP_AUTH_KEY_BYTES], const uint8_t *data, size_t length,
                 uint8_t cmac[APP_AUTH_CMAC_BYTES])
{
    const mbedtls_cipher_info_t *aes;
    if ((key == NULL) || (cmac == NULL) || ((data == NULL) && (length > 0u))) {
        return false;
    }
    AuthPoolInitialise();
    aes = mbedtls_cipher_info_from_type(MBEDTLS_CIPHER_AES_128_ECB);
    if (aes == NULL) {
        return false;
    }
    return mbedtls_cipher_cmac(aes, key, (size_t)APP_AUTH_KEY_BYTES * 8u, data, length, cmac) == 0;
}

bool AppAuthEqual(const uint8_t *a, const uint8_t *b, size_t length)
{
    uint8_t diff = 0u;
    size_t i;
    for (i = 0u; i < length; ++i) {
        diff = (uint8_t)(diff | (uint8_t)(a[i] ^ b[i]));
    }
    return diff == 0u;
}
