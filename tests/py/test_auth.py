"""Authenticated commands (AuthCommand, SecOC style) on the host side: tools/coneatt_auth.py's
AES-128-CMAC (Debian's Mbed TLS through ctypes) against RFC 4493's test vectors, and the
DataToAuthenticator it signs against the C codec's (coneatt-frametool authdata), for frames
encoded by cantools from the DBC; the key file and inject's flag checks."""
import subprocess
import sys

import pytest

from conftest import REPO

sys.dont_write_bytecode = True
sys.path.insert(0, str(REPO / "tools"))
import coneatt_auth as auth  # noqa: E402
import coneatt_can as cc  # noqa: E402

RFC_KEY = bytes.fromhex("2b7e151628aed2a6abf7158809cf4f3c")
RFC_M = bytes.fromhex("6bc1bee22e409f96e93d7e117393172aae2d8a571e03ac9c9eb76fac45af8e51"
                      "30c81c46a35ce411e5fbc1191a0a52eff69f2445df4f9b17ad2b417be66c3710")
RFC_MACS = [(0, "bb1d6929e95937287fa37d129b756746"), (16, "070a16b46b4d4144f79bdd9dd04a287c"),
            (40, "dfa66747de9ae63030ca32611497c827"), (64, "51f0bebf7e3b9d92fc49741779363cfe")]


@pytest.mark.parametrize("length,mac", RFC_MACS)
def test_rfc4493_vectors(length, mac):
    assert auth.aes_cmac(RFC_KEY, RFC_M[:length]).hex() == mac


def test_signed_frame_matches_the_c_codec(frametool):
    codec = cc.Codec()
    key = auth.read_key_file(str(REPO / "tests" / "keys" / "auth_test.key"))
    cmd = {"CommandCode": 1, "Reset_InitialPrecession": 100000000,
           "Reset_InitialNutation": 8726646, "Reset_InitialSpin": -5}
    values = auth.signed_signals(codec, cmd, key, 77)
    data = codec.payload("AuthCommand", values, counter=3)
    out = frametool.decode(0x0A1, True, data)
    assert out[0] == "ok" and out[1] == "AuthCommand", out
    got = frametool.request("authdata 0A1 1 " + data.hex())
    expected = auth.auth_data(data[3:16], 77)
    assert got == "ok " + expected.hex().upper()
    assert data[20:28] == auth.aes_cmac(key, expected)[:8]
    # another freshness or key gives another MAC
    assert auth.signed_signals(codec, cmd, key, 78)["MacLow"] != values["MacLow"]


def test_key_file_checks(tmp_path):
    bad = tmp_path / "k"
    bad.write_text("00112233\n")
    with pytest.raises(cc.ToolError):
        auth.read_key_file(str(bad))
    r = subprocess.run([sys.executable, str(REPO / "tools" / "inject"), "--command", "reset",
                        "--key-file", str(bad), "--freshness", "1", "-c", "none0"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True,
                       timeout=120)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr
    r = subprocess.run([sys.executable, str(REPO / "tools" / "inject"), "--command", "reset",
                        "--key-file", str(bad)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True, timeout=120)
    assert r.returncode == 2 and "go together" in r.stderr
