/*
 * app_auth.h — the firmware's command authentication, AUTOSAR SecOC style (AuthCommand frames,
 * protocol.h): AES-128-CMAC (RFC 4493) from Mbed TLS, truncated to PROTOCOL_AUTH_MAC_BYTES.
 *
 * The key is provisioned at build time (auth_key.h: a generated constant; the host build's is the
 * committed TEST key tests/keys/auth_test.key, a flight build's is generated into build/keys and
 * never committed) and handed to the app in AppSettings.authKey.
 */
#ifndef APP_AUTH_H
#define APP_AUTH_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define APP_AUTH_KEY_BYTES  16u /* AES-128 */
#define APP_AUTH_CMAC_BYTES 16u /* a full CMAC */

/* The full AES-128-CMAC of data[0 .. length-1] under key (RFC 4493). false if Mbed TLS refused
 * (nothing written then). */
bool AppAuthCmac(const uint8_t key[APP_AUTH_KEY_BYTES], const uint8_t *data, size_t length,
                 uint8_t cmac[APP_AUTH_CMAC_BYTES]);

/* True when the first `length` bytes of a and b are equal, in a time that does not depend on
 * where they differ (a MAC compare must not tell an attacker how many bytes were right). */
bool AppAuthEqual(const uint8_t *a, const uint8_t *b, size_t length);

#endif /* APP_AUTH_H */
