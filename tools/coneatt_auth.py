"""Authenticated commands (AuthCommand, AUTOSAR SecOC style) for the host tools.

The MAC is AES-128-CMAC (RFC 4493) from Mbed TLS: Debian's libmbedcrypto (the library the host
firmware links, tools/deps.sh pins it), called through ctypes -- no cryptography written here. It
is computed over the DataToAuthenticator of lib/coneatt_can/include/protocol.h: Data ID 0xC0A1
(2 bytes, big endian) | bytes 3..15 of the frame (the Command layout) | Freshness (4 bytes, big
endian), truncated to its first 8 bytes and sent in bytes 20..27 (DBC: MacLow = bytes 20..23,
MacHigh = bytes 24..27, little endian).

A key file holds 32 hex digits on one line (tests/keys/auth_test.key is the host build's TEST key).
"""
import ctypes
import ctypes.util
import struct

from coneatt_cli import ToolError

ID_AUTH_COMMAND = 0x0A1
AUTH_DATA_ID = 0xC000 | ID_AUTH_COMMAND
MAC_BYTES = 8
FRESHNESS_MAX = 0xFFFFFFFF
_MBEDTLS_CIPHER_AES_128_ECB = 2          # mbedtls/cipher.h, mbedtls_cipher_type_t
_LIB = []


def _mbedcrypto():
    if _LIB:
        return _LIB[0]
    names = ["libmbedcrypto.so.7", ctypes.util.find_library("mbedcrypto")]
    lib = None
    for name in names:
        if not name:
            continue
        try:
            lib = ctypes.CDLL(name)
            break
        except OSError:
            continue
    if lib is None:
        raise ToolError("Mbed TLS (libmbedcrypto) is not installed: tools/deps.sh installs "
                        "Debian's libmbedtls-dev")
    lib.mbedtls_cipher_info_from_type.restype = ctypes.c_void_p
    lib.mbedtls_cipher_info_from_type.argtypes = [ctypes.c_int]
    lib.mbedtls_cipher_cmac.restype = ctypes.c_int
    lib.mbedtls_cipher_cmac.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_size_t,
                                        ctypes.c_char_p, ctypes.c_size_t, ctypes.c_char_p]
    _LIB.append(lib)
    return lib


def aes_cmac(key, data):
    """The full 16-byte AES-128-CMAC of data under the 16-byte key (Mbed TLS)."""
    if len(key) != 16:
        raise ToolError("an AES-128 key has 16 bytes, not %d" % len(key))
    lib = _mbedcrypto()
    info = lib.mbedtls_cipher_info_from_type(_MBEDTLS_CIPHER_AES_128_ECB)
    if not info:
        raise ToolError("this Mbed TLS has no AES-128")
    out = ctypes.create_string_buffer(16)
    rc = lib.mbedtls_cipher_cmac(info, bytes(key), 128, bytes(data), len(data), out)
    if rc != 0:
        raise ToolError("mbedtls_cipher_cmac failed (%d)" % rc)
    return out.raw


def read_key_file(path):
    """The 16-byte key of a key file (32 hex digits on one line); ToolError otherwise."""
    try:
        with open(path, "rb") as f:
            raw = f.read(4096)
    except OSError as e:
        raise ToolError("cannot read key file %s: %s" % (path, e.strerror or e))
    text = raw.decode("ascii", "replace").strip()
    if "\n" in text or len(text) != 32 or any(c not in "0123456789abcdefABCDEF" for c in text):
        raise ToolError("key file %s: not 32 hex digits on one line (AES-128)" % path)
    return bytes.fromhex(text)


def auth_data(authentic, freshness):
    """SecOC DataToAuthenticator: Data ID (BE) | bytes 3..15 of the frame | freshness (BE)."""
    if len(authentic) != 13:
        raise ToolError("the authentic part of an AuthCommand has 13 bytes, not %d" %
                        len(authentic))
    return struct.pack(">H", AUTH_DATA_ID) + bytes(authentic) + struct.pack(">I", freshness)


def signed_signals(codec, command_signals, key, freshness):
    """The raw signals of an AuthCommand carrying command_signals (a Command's CommandCode and
    arguments), with Freshness and the truncated MAC (MacLow, MacHigh) filled in."""
    if not 1 <= freshness <= FRESHNESS_MAX:
        raise ToolError("--freshness must be 1..%d (above the last one the firmware accepted)" %
                        FRESHNESS_MAX)
    values = dict(command_signals, Freshness=freshness, MacLow=0, MacHigh=0)
    unsigned = codec.payload("AuthCommand", values, counter=0)
    mac = aes_cmac(key, auth_data(unsigned[3:16], freshness))[:MAC_BYTES]
    values["MacLow"] = int.from_bytes(mac[0:4], "little")
    values["MacHigh"] = int.from_bytes(mac[4:8], "little")
    return values
