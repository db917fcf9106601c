/*
 * auth_key.h — the AES-128 key of the authenticated commands, provisioned at build time: the
 * definition is generated from a key file (tools/auth-key-c; host build: the TEST key
 * tests/keys/auth_test.key; flight build: AUTH_KEY_FILE, generated, never committed). Only the
 * programs' mains use it (they put it into AppSettings.authKey).
 */
#ifndef AUTH_KEY_H
#define AUTH_KEY_H

#include <stdint.h>

#include "app_auth.h"

extern const uint8_t coneattAuthKey[APP_AUTH_KEY_BYTES];

#endif /* AUTH_KEY_H */
