/*
 * test_fw_auth.c — the firmware's AES-128-CMAC (firmware/app_auth.c, Mbed TLS) against the test
 * vectors of RFC 4493 section 4 (expected values copied from the RFC), and the constant-time
 * compare.
 */
#include <stdint.h>
#include <string.h>

#include "app_auth.h"
#include "unity.h"

void setUp(void) {}
void tearDown(void) {}

static const uint8_t rfcKey[16] = { 0x2b, 0x7e, 0x15, 0x16, 0x28, 0xae, 0xd2, 0xa6,
                                    0xab, 0xf7, 0x15, 0x88, 0x09, 0xcf, 0x4f, 0x3c };

/* M: the 64-byte message of RFC 4493; examples 1-4 use its first 0, 16, 40 and 64 bytes. */
static const uint8_t rfcMessage[64] = {
    0x6b, 0xc1, 0xbe, 0xe2, 0x2e, 0x40, 0x9f, 0x96, 0xe9, 0x3d, 0x7e, 0x11, 0x73, 0x93, 0x17, 0x2a,
    0xae, 0x2d, 0x8a, 0x57, 0x1e, 0x03, 0xac, 0x9c, 0x9e, 0xb7, 0x6f, 0xac, 0x45, 0xaf, 0x8e, 0x51,
    0x30, 0xc8, 0x1c, 0x46, 0xa3, 0x5c, 0xe4, 0x11, 0xe5, 0xfb, 0xc1, 0x19, 0x1a, 0x0a, 0x52, 0xef,
    0xf6, 0x9f, 0x24, 0x45, 0xdf, 0x4f, 0x9b, 0x17, 0xad, 0x2b, 0x41, 0x7b, 0xe6, 0x6c, 0x37, 0x10
};

static void CheckExample(size_t length, const uint8_t expected[16])
{
    uint8_t mac[APP_AUTH_CMAC_BYTES];
    (void)memset(mac, 0, sizeof(mac));
    TEST_ASSERT_TRUE(AppAuthCmac(rfcKey, rfcMessage, length, mac));
    TEST_ASSERT_EQUAL_HEX8_ARRAY(expected, mac, 16);
}

void test_rfc4493_example1_empty(void)
{
    static const uint8_t t[16] = { 0xbb, 0x1d, 0x69, 0x29, 0xe9, 0x59, 0x37, 0x28,
                                   0x7f, 0xa3, 0x7d, 0x12, 0x9b, 0x75, 0x67, 0x46 };
    CheckExample(0u, t);
}

void test_rfc4493_example2_16_bytes(void)
{
    static const uint8_t t[16] = { 0x07, 0x0a, 0x16, 0xb4, 0x6b, 0x4d, 0x41, 0x44,
                                   0xf7, 0x9b, 0xdd, 0x9d, 0xd0, 0x4a, 0x28, 0x7c };
    CheckExample(16u, t);
}

void test_rfc4493_example3_40_bytes(void)
{
    static const uint8_t t[16] = { 0xdf, 0xa6, 0x67, 0x47, 0xde, 0x9a, 0xe6, 0x30,
                                   0x30, 0xca, 0x32, 0x61, 0x14, 0x97, 0xc8, 0x27 };
    CheckExample(40u, t);
}

void test_rfc4493_example4_64_bytes(void)
{
    static const uint8_t t[16] = { 0x51, 0xf0, 0xbe, 0xbf, 0x7e, 0x3b, 0x9d, 0x92,
                                   0xfc, 0x49, 0x74, 0x17, 0x79, 0x36, 0x3c, 0xfe };
    CheckExample(64u, t);
}

void test_one_key_bit_changes_the_mac(void)
{
    uint8_t key[16];
    uint8_t a[16];
    uint8_t b[16];
    (void)memcpy(key, rfcKey, sizeof(key));
    TEST_ASSERT_TRUE(AppAuthCmac(key, rfcMessage, 19u, a));
    key[15] ^= 0x01u;
    TEST_ASSERT_TRUE(AppAuthCmac(key, rfcMessage, 19u, b));
    TEST_ASSERT_FALSE(AppAuthEqual(a, b, 8u));
}

void test_bad_arguments_are_refused(void)
{
    uint8_t mac[16];
    TEST_ASSERT_FALSE(AppAuthCmac(NULL, rfcMessage, 16u, mac));
    TEST_ASSERT_FALSE(AppAuthCmac(rfcKey, NULL, 16u, mac));
    TEST_ASSERT_FALSE(AppAuthCmac(rfcKey, rfcMessage, 16u, NULL));
}

void test_equal_compares_every_byte(void)
{
    uint8_t a[8] = { 1, 2, 3, 4, 5, 6, 7, 8 };
    uint8_t b[8] = { 1, 2, 3, 4, 5, 6, 7, 8 };
    uint32_t i;
    TEST_ASSERT_TRUE(AppAuthEqual(a, b, 8u));
    for (i = 0u; i < 8u; ++i) {
        b[i] ^= 0x80u;
        TEST_ASSERT_FALSE(AppAuthEqual(a, b, 8u));
        b[i] ^= 0x80u;
    }
    TEST_ASSERT_TRUE(AppAuthEqual(a, b, 0u));
}
