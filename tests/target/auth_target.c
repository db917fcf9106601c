/*
 * auth_target.c — the authenticated commands' AES-128-CMAC (firmware/app_auth.c) on the target:
 * built for the host (Debian's libmbedcrypto) and for QEMU mps2-an386, Cortex-M4F (Mbed TLS
 * cross-built from Debian's source package with AES + CMAC only, mk/mbedtls.mk), and compared by
 * tests/target/compare.py. It prints the four RFC 4493 example MACs byte by byte, and one MAC over
 * a coneatt DataToAuthenticator (19 bytes); the exit status is the number of RFC MACs that differ
 * from the RFC's (expected values copied from RFC 4493 section 4), so each side is also checked
 * on its own.
 */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "app_auth.h"

static const uint8_t rfcKey[16] = { 0x2b, 0x7e, 0x15, 0x16, 0x28, 0xae, 0xd2, 0xa6,
                                    0xab, 0xf7, 0x15, 0x88, 0x09, 0xcf, 0x4f, 0x3c };
static const uint8_t rfcMessage[64] = {
    0x6b, 0xc1, 0xbe, 0xe2, 0x2e, 0x40, 0x9f, 0x96, 0xe9, 0x3d, 0x7e, 0x11, 0x73, 0x93, 0x17, 0x2a,
    0xae, 0x2d, 0x8a, 0x57, 0x1e, 0x03, 0xac, 0x9c, 0x9e, 0xb7, 0x6f, 0xac, 0x45, 0xaf, 0x8e, 0x51,
    0x30, 0xc8, 0x1c, 0x46, 0xa3, 0x5c, 0xe4, 0x11, 0xe5, 0xfb, 0xc1, 0x19, 0x1a, 0x0a, 0x52, 0xef,
    0xf6, 0x9f, 0x24, 0x45, 0xdf, 0x4f, 0x9b, 0x17, 0xad, 0x2b, 0x41, 0x7b, 0xe6, 0x6c, 0x37, 0x10
};
static const uint8_t rfcMacs[4][16] = { { 0xbb, 0x1d, 0x69, 0x29, 0xe9, 0x59, 0x37, 0x28, 0x7f,
                                          0xa3, 0x7d, 0x12, 0x9b, 0x75, 0x67, 0x46 },
                                        { 0x07, 0x0a, 0x16, 0xb4, 0x6b, 0x4d, 0x41, 0x44, 0xf7,
                                          0x9b, 0xdd, 0x9d, 0xd0, 0x4a, 0x28, 0x7c },
                                        { 0xdf, 0xa6, 0x67, 0x47, 0xde, 0x9a, 0xe6, 0x30, 0x30,
                                          0xca, 0x32, 0x61, 0x14, 0x97, 0xc8, 0x27 },
                                        { 0x51, 0xf0, 0xbe, 0xbf, 0x7e, 0x3b, 0x9d, 0x92, 0xfc,
                                          0x49, 0x74, 0x17, 0x79, 0x36, 0x3c, 0xfe } };
static const size_t rfcLengths[4] = { 0u, 16u, 40u, 64u };

static unsigned valueLines;

static void PrintMac(const char *name, const uint8_t mac[16])
{
    unsigned i;
    for (i = 0u; i < 16u; ++i) {
        printf("%s.mac%u int %u\n", name, i, (unsigned)mac[i]);
        ++valueLines;
    }
}

int main(void)
{
    static const char *const names[4] = { "rfc4493_1", "rfc4493_2", "rfc4493_3", "rfc4493_4" };
    /* an AuthCommand's DataToAuthenticator: Data ID 0xC0A1, REQUEST_STATUS, freshness 1 */
    static const uint8_t authData[19] = { 0xc0, 0xa1, 0x04, 0, 0, 0, 0, 0, 0, 0,
                                          0,    0,    0,    0, 0, 0, 0, 0, 1 };
    uint8_t mac[16];
    int failures = 0;
    unsigned k;
    printf("target_test begin\n");
    for (k = 0u; k < 4u; ++k) {
        (void)memset(mac, 0, sizeof(mac));
        if (!AppAuthCmac(rfcKey, rfcMessage, rfcLengths[k], mac) ||
            (memcmp(mac, rfcMacs[k], sizeof(mac)) != 0)) {
            failures++;
        }
        PrintMac(names[k], mac);
    }
    (void)memset(mac, 0, sizeof(mac));
    if (!AppAuthCmac(rfcKey, authData, sizeof(authData), mac)) {
        failures++;
    }
    PrintMac("auth_data", mac);
    printf("target_test end %u\n", valueLines);
    return failures;
}
