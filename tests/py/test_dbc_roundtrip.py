"""tools/coneatt.dbc and firmware/protocol.c must agree, in both directions, for every frame:

  C encodes (coneatt-frametool) -> cantools decodes the same raw values, and cantools' own AUTOSAR
  E2E Profile 5 check (cantools.autosar.end_to_end) accepts the CRC with the frame's Data ID;
  cantools encodes + applies its Profile 5 CRC -> C decodes the same raw values.

Plus: the frame table (ids, lengths, FD), units/scales, and rejection of corrupted frames.
"""

import random
import subprocess
import sys

import pytest

from conftest import DBC_PATH, REPO

sys.dont_write_bytecode = True       # outputs go only under build/
sys.path.insert(0, str(REPO / "tools"))
import coneatt_can as cc  # noqa: E402

e2e = pytest.importorskip("cantools.autosar.end_to_end")

FRAMES = {
    # name: (id, length, fd, data id)
    "Command": (0x0A0, 16, True, 0xC0A0),
    "AuthCommand": (0x0A1, 32, True, 0xC0A1),
    "GyroFd": (0x100, 64, True, 0xC100),
    "GyroClassic": (0x101, 8, False, 0xC101),
    "Attitude": (0x200, 32, True, 0xC200),
    "Status": (0x300, 64, True, 0xC300),
    "Truth": (0x380, 32, True, 0xC380),
    "EndOfRun": (0x3F0, 8, False, 0xC3F0),
    "RobustStatus": (0x301, 48, True, 0xC301),
}

RATE_MIN, RATE_MAX = -(1 << 27), (1 << 27) - 1
I64 = 9_200_000_000_000_000_000          # DBC range of the 1e-9 rad totals (raw)
I32_MIN, I32_MAX = -(1 << 31), (1 << 31) - 1
U32 = (1 << 32) - 1


def random_values(name, rng):
    """Raw signal values valid for both the DBC and the C protocol's range checks."""
    r = rng.randint
    if name == "AuthCommand":
        v = random_values("Command", rng)
        v.update(Freshness=rng.choice([0, U32, r(0, U32)]), MacLow=r(0, U32), MacHigh=r(0, U32))
        return v
    if name == "Command":
        code = rng.choice([1, 2, 3, 4, 5])
        v = {"CommandCode": code}
        if code == 1:
            v.update(Reset_InitialPrecession=r(-628318531, 628318531),
                     Reset_InitialNutation=r(1, 314159264),
                     Reset_InitialSpin=r(-628318531, 628318531))
        elif code == 2:
            v.update(SetCorrection_Mode=r(0, 2))
        elif code == 3:
            v.update(SetOutputRate_Hz=r(0, 65535))
        elif code == 4:
            v.update(RequestStatus_Reserved=0)
        else:
            v.update(Configure_SampleRateHz=r(1, 100000), Configure_RefNutation=r(0, 157079632),
                     Configure_OutputRateHz=r(0, 65535), Configure_CorrectionMode=r(0, 2))
        return v
    if name == "GyroFd":
        count = r(1, 5)
        v = {"FirstSequence": r(0, U32), "SampleCount": count}
        for i in range(5):
            used = i < count
            v["Sat%d" % i] = r(0, 7) if used else 0
            v["Fault%d" % i] = r(0, 1) if used else 0
            for axis in "XYZ":
                v["Rate%s%d" % (axis, i)] = rng.choice([RATE_MIN, RATE_MAX, r(RATE_MIN, RATE_MAX)]) \
                    if used else 0
        return v
    if name == "GyroClassic":
        axis = r(0, 2)
        return {"SequenceLow": r(0, 255), "Axis": axis, "Saturated": r(0, 1), "Fault": r(0, 1),
                "Rate" + "XYZ"[axis]: r(RATE_MIN, RATE_MAX)}
    if name == "Attitude":
        return {"CorrectionMode": r(0, 2), "SampleIndex": r(0, U32), "Precession": r(-I64, I64),
                "Nutation": r(I32_MIN, I32_MAX), "Spin": r(-I64, I64),
                "FlagValid": r(0, 1), "FlagGapFilled": r(0, 1), "FlagSaturated": r(0, 1),
                "FlagLibraryError": r(0, 1), "FlagLargeGap": r(0, 1), "FlagFinal": r(0, 1),
                "Health": r(0, 3), "SubstitutedSamples": r(0, 65535)}
    if name == "Status":
        v = {"Health": r(0, 3), "LastCommand": r(0, 5), "LastCommandResult": r(0, 5),
             "BusState": r(0, 3), "CorrectionMode": r(0, 2), "ProtocolVersion": r(0, 15),
             "TxErrorCounter": r(0, 255),
             "RxErrorCounter": r(0, 255)}
        for s in ("UptimeMs", "SamplesProcessed", "CrcErrors", "FrameErrors", "CounterErrors",
                  "LostSamples", "DuplicateSamples", "OutOfOrderSamples", "Saturations",
                  "GyroFaults", "BusErrors", "RejectedCommands", "LibraryErrors", "TxErrors"):
            v[s] = rng.choice([0, U32, r(0, U32)])
        return v
    if name == "Truth":
        return {"ScenarioId": r(0, 255), "SampleIndex": r(0, U32), "Precession": r(-I64, I64),
                "Nutation": r(I32_MIN, I32_MAX), "Spin": r(-I64, I64)}
    if name == "EndOfRun":
        return {"Reason": r(0, 1), "SamplesSent": r(0, U32)}
    if name == "RobustStatus":
        v = {"Gate": r(0, 3), "Source": r(0, 3)}
        for s in ("SampleIndex", "KSigma", "KStaticSigma", "BlocksCommitted", "CentreEstimates"):
            v[s] = rng.choice([0, U32, r(0, U32)])
        for s in ("KApplied", "KStatic", "KCentre", "CentreResidK", "RadialOffsetY",
                  "RadialOffsetZ"):
            v[s] = rng.choice([I32_MIN, I32_MAX, r(I32_MIN, I32_MAX)])
        return v
    raise AssertionError(name)


def cantools_decode(msg, data):
    return msg.decode(data, decode_choices=False, scaling=False, allow_truncated=False)


def same_fields(expected, decoded):
    """Every value we set must come back; every other decoded signal must be 0."""
    for k, v in decoded.items():
        if k in ("CRC", "Counter"):
            continue
        assert v == expected.get(k, 0), "%s: %r != %r" % (k, v, expected.get(k, 0))
    for k, v in expected.items():
        assert k in decoded, k


def test_cantools_dump_lists_every_frame():
    r = subprocess.run([sys.executable, "-m", "cantools", "dump", str(DBC_PATH)], cwd=str(REPO),
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    for name, (frame_id, length, _, _) in FRAMES.items():
        assert "Name:           %s\n" % name in r.stdout, name
        assert "Id:             0x%x\n" % frame_id in r.stdout, name
        assert "Length:         %d bytes" % length in r.stdout, name


def test_frame_table_matches_dbc(dbc):
    assert sorted(m.name for m in dbc.messages) == sorted(FRAMES)
    for name, (frame_id, length, fd, data_id) in FRAMES.items():
        m = dbc.get_message_by_name(name)
        assert (m.frame_id, m.length, m.is_fd, m.is_extended_frame) == (frame_id, length, fd, False)
        assert m.dbc.attributes["E2E_DataID"].value == data_id
        assert data_id == 0xC000 | frame_id
        crc, counter = m.get_signal_by_name("CRC"), m.get_signal_by_name("Counter")
        assert (crc.start, crc.length, crc.byte_order) == (0, 16, "little_endian")
        assert (counter.start, counter.length) == (16, 8)


@pytest.mark.parametrize("name", sorted(FRAMES))
def test_c_encode_cantools_decode(name, dbc, frametool):
    msg = dbc.get_message_by_name(name)
    frame_id, length, fd, data_id = FRAMES[name]
    rng = random.Random("c2py-" + name)
    for i in range(60):
        values = random_values(name, rng)
        counter = rng.randint(0, 255)
        # RequestStatus_Reserved is DBC-only (a byte the protocol requires to be 0)
        out = frametool.encode(name, counter,
                               {k: v for k, v in values.items() if k != "RequestStatus_Reserved"})
        assert out[0] != "err", (values, out)
        got_id, got_len, got_fd, data = out
        assert (got_id, got_len, got_fd) == (frame_id, length, fd)
        assert len(data) == length
        assert e2e.check_profile5_crc(data, data_id), data.hex()
        # the Data ID really is folded in: another one must fail
        assert not e2e.check_profile5_crc(data, data_id ^ 0x0001)
        decoded = cantools_decode(msg, data)
        assert decoded["Counter"] == counter
        assert decoded["CRC"] == e2e.compute_profile5_crc(data, data_id)
        same_fields(values, decoded)


@pytest.mark.parametrize("name", sorted(FRAMES))
def test_cantools_encode_c_decode(name, dbc, frametool):
    msg = dbc.get_message_by_name(name)
    frame_id, length, fd, data_id = FRAMES[name]
    rng = random.Random("py2c-" + name)
    for i in range(60):
        values = random_values(name, rng)
        counter = rng.randint(0, 255)
        raw = msg.encode(dict(values, CRC=0, Counter=counter), scaling=False, strict=True)
        data = e2e.apply_profile5_crc(bytes(raw), data_id)
        assert len(data) == length
        out = frametool.decode(frame_id, fd, data)
        assert out[0] == "ok", (values, out, data.hex())
        _, kind, verdict, fields = out
        assert kind == name
        assert verdict == spec_verdict(counter, cc.max_delta_counter(frame_id))
        assert fields.pop("Counter") == counter
        expected = {k: v for k, v in values.items() if k != "RequestStatus_Reserved"}
        assert fields == expected


def test_units_and_scales(dbc, frametool):
    """Physical values: rates in 0.001 deg/s, totals in 1e-9 rad, nutation in 1e-8 rad."""
    gyro = dbc.get_message_by_name("GyroFd")
    _, _, _, data = frametool.encode("GyroFd", 0, {"FirstSequence": 1, "SampleCount": 1,
                                                  "RateX0": 100_000_000, "RateY0": -1,
                                                  "RateZ0": 0})
    phys = gyro.decode(data)
    assert phys["RateX0"] == pytest.approx(100000.0)          # ±100,000 deg/s fits
    assert phys["RateY0"] == pytest.approx(-0.001)            # 0.001 deg/s resolution
    assert gyro.get_signal_by_name("RateX0").unit == "deg/s"
    att = dbc.get_message_by_name("Attitude")
    two_pi_27000 = 27000 * 6283185307  # ~27,000 revolutions (270 rev/s for 100 s)
    _, _, _, data = frametool.encode("Attitude", 0, {"Spin": two_pi_27000, "Nutation": 8726646,
                                                    "Precession": -5})
    phys = att.decode(data, decode_choices=False)
    assert phys["Spin"] == pytest.approx(27000 * 6.283185307, rel=1e-12)
    assert phys["Nutation"] == pytest.approx(0.08726646)     # 5 deg
    assert phys["Precession"] == pytest.approx(-5e-9)
    for s in ("Precession", "Spin", "Nutation"):
        assert att.get_signal_by_name(s).unit == "rad"
    robust = dbc.get_message_by_name("RobustStatus")
    _, _, _, data = frametool.encode("RobustStatus", 0, {"KApplied": 100_000, "KSigma": 25,
                                                        "RadialOffsetY": -315_000_000})
    phys = robust.decode(data, decode_choices=False)
    assert phys["KApplied"] == pytest.approx(1e-4)            # k in 1e-9
    assert phys["KSigma"] == pytest.approx(2.5e-8)
    assert phys["RadialOffsetY"] == pytest.approx(-315.0)     # 1e-6 deg/s
    assert robust.get_signal_by_name("RadialOffsetY").unit == "deg/s"


def frame_for(frametool, name, values, counter=0):
    out = frametool.encode(name, counter, values)
    assert out[0] != "err", out
    return out


def test_corrupted_frames_are_rejected(frametool):
    rng = random.Random("corrupt")
    for name in sorted(FRAMES):
        frame_id, length, fd, data = frame_for(frametool, name, random_values(name, rng))
        for _ in range(20):
            bad = bytearray(data)
            bit = rng.randrange(length * 8)
            bad[bit // 8] ^= 1 << (bit % 8)
            assert frametool.decode(frame_id, fd, bad) == ("err", "CRC"), (name, bit)
        assert frametool.decode(frame_id, fd, data[:-1] if length > 8 else data[:7]) == \
            ("err", "WRONG_LENGTH")
        assert frametool.decode(frame_id, not fd, data) == ("err", "WRONG_FORMAT")
    assert frametool.decode(0x123, True, bytes(64)) == ("err", "UNKNOWN_ID")


def test_reserved_bits_and_ranges_rejected_with_good_crc(dbc, frametool):
    """A frame with a correct CRC but a value the protocol does not allow is still rejected."""
    def with_crc(name, payload):
        return e2e.apply_profile5_crc(bytes(payload), FRAMES[name][3])

    _, _, _, data = frame_for(frametool, "GyroFd", {"FirstSequence": 0, "SampleCount": 1})
    bad = bytearray(data)
    bad[63] = 0x01                           # reserved tail bits
    assert frametool.decode(0x100, True, with_crc("GyroFd", bad)) == ("err", "RANGE")
    bad = bytearray(data)
    bad[7] = 0x06                            # SampleCount 6
    assert frametool.decode(0x100, True, with_crc("GyroFd", bad)) == ("err", "RANGE")
    bad = bytearray(data)
    bad[7] = 0x00                            # SampleCount 0
    assert frametool.decode(0x100, True, with_crc("GyroFd", bad)) == ("err", "RANGE")
    _, _, _, data = frame_for(frametool, "RobustStatus", {"Gate": 1, "Source": 2})
    for bit in range(4, 8):                  # RobustStatus byte 3, bits 4..7 reserved
        bad = bytearray(data)
        bad[3] |= 1 << bit
        assert frametool.decode(0x301, True, with_crc("RobustStatus", bad)) == ("err", "RANGE")

    cmd = dbc.get_message_by_name("Command")
    for values in ({"CommandCode": 2, "SetCorrection_Mode": 1},
                   {"CommandCode": 5, "Configure_SampleRateHz": 1000, "Configure_RefNutation": 0,
                    "Configure_OutputRateHz": 100, "Configure_CorrectionMode": 1}):
        raw = bytearray(cmd.encode(dict(values, CRC=0, Counter=0), scaling=False))
        assert frametool.decode(0xA0, True, with_crc("Command", raw))[0] == "ok"
    raw = bytearray(cmd.encode({"CommandCode": 2, "SetCorrection_Mode": 1, "CRC": 0, "Counter": 0},
                               scaling=False))
    raw[4] = 2                               # correction mode 2 (robust)
    assert frametool.decode(0xA0, True, with_crc("Command", raw))[0] == "ok"
    raw[4] = 3                               # correction mode 3: none such
    assert frametool.decode(0xA0, True, with_crc("Command", raw)) == ("err", "RANGE")
    raw[4] = 1
    raw[9] = 1                               # unused byte not zero
    assert frametool.decode(0xA0, True, with_crc("Command", raw)) == ("err", "RANGE")
    raw = bytearray(16)
    raw[3] = 9                               # unknown command code
    assert frametool.decode(0xA0, True, with_crc("Command", raw)) == ("err", "RANGE")
    raw = bytearray(cmd.encode({"CommandCode": 1, "Reset_InitialPrecession": 0,
                                "Reset_InitialNutation": 1, "Reset_InitialSpin": 0,
                                "CRC": 0, "Counter": 0}, scaling=False))
    raw[8:12] = (0).to_bytes(4, "little")    # nutation 0: singular
    assert frametool.decode(0xA0, True, with_crc("Command", raw)) == ("err", "RANGE")
    raw = bytearray(cmd.encode({"CommandCode": 5, "Configure_SampleRateHz": 1,
                                "Configure_RefNutation": 0, "Configure_OutputRateHz": 0,
                                "Configure_CorrectionMode": 0, "CRC": 0, "Counter": 0},
                               scaling=False))
    raw[4:8] = (100001).to_bytes(4, "little")  # sample rate above 100 kHz
    assert frametool.decode(0xA0, True, with_crc("Command", raw)) == ("err", "RANGE")


def test_encoder_refuses_out_of_range(frametool):
    assert frametool.encode("GyroFd", 0, {"SampleCount": 1, "RateX0": RATE_MAX + 1}) == \
        ("err", "RANGE")
    assert frametool.encode("GyroFd", 0, {"SampleCount": 0}) == ("err", "RANGE")
    assert frametool.encode("GyroFd", 0, {"SampleCount": 1, "RateX3": 5}) == ("err", "RANGE")
    assert frametool.encode("Command", 0, {"CommandCode": 6}) == ("err", "RANGE")
    assert frametool.encode("Command", 0, {"CommandCode": 1, "Reset_InitialNutation": 0}) == \
        ("err", "RANGE")
    assert frametool.encode("GyroClassic", 0, {"Axis": 3}) == ("err", "RANGE")
    assert frametool.encode("EndOfRun", 0, {"Reason": 2}) == ("err", "RANGE")
    assert frametool.encode("Status", 0, {"Health": 4}) == ("err", "RANGE")
    assert frametool.encode("Attitude", 0, {"CorrectionMode": 3}) == ("err", "RANGE")
    assert frametool.encode("Status", 0, {"CorrectionMode": 3}) == ("err", "RANGE")
    assert frametool.encode("RobustStatus", 0, {"Gate": 4}) == ("err", "RANGE")
    assert frametool.encode("RobustStatus", 0, {"Source": 4}) == ("err", "RANGE")
    assert frametool.encode("GyroFd", 0, {"SampleCount": 1, "Bogus": 1})[0] == "err"


def test_dbc_version_is_the_protocol_version(dbc):
    """The DBC's VERSION string names the frame-layout version the firmware sends in Status."""
    import re
    header = (REPO / "lib" / "coneatt_can" / "include" / "protocol.h").read_text()
    version = int(re.search(r"^#define PROTOCOL_VERSION (\d+)u$", header, re.M).group(1))
    assert dbc.version == "coneatt-%d" % version
    signal = dbc.get_message_by_name("Status").get_signal_by_name("ProtocolVersion")
    assert signal.length == 4 and version < 16


def spec_verdict(counter, max_delta):
    """AUTOSAR Profile 5 verdict of a fresh receiver (Counter 0xFF after init, no INITIAL)."""
    delta = (counter - 0xFF) & 0xFF
    if delta == 0:
        return "REPEATED"
    if delta == 1:
        return "OK"
    return "OK_SOME_LOST" if delta <= max_delta else "WRONG_SEQUENCE"


@pytest.mark.parametrize("name", sorted(FRAMES))
def test_max_delta_counter_one_source(name, dbc, frametool):
    """E2E_MaxDeltaCounter: the firmware's frame table, tools/coneatt_can.py and the DBC agree
    (issue 11 item 7: the tools used 15 for every frame, the firmware 3 for commands). A fresh
    receiver (0xFF) takes counter maxDelta - 1 (delta maxDelta) as OK_SOME_LOST and counter
    maxDelta (delta maxDelta + 1) as WRONG_SEQUENCE; counter 0 is OK, 255 REPEATED."""
    import cantools.autosar.end_to_end as e2e
    msg = dbc.get_message_by_name(name)
    frame_id, length, fd, data_id = FRAMES[name]
    attr = msg.dbc.attributes.get("E2E_MaxDeltaCounter")
    want = int(attr.value) if attr is not None else \
        int(dbc.dbc.attribute_definitions["E2E_MaxDeltaCounter"].default_value)
    assert cc.max_delta_counter(frame_id) == want
    rng = random.Random("maxdelta-" + name)
    values = random_values(name, rng)
    for counter, verdict in ((0, "OK"), (want - 1, "OK_SOME_LOST" if want > 1 else "OK"),
                             (want, "WRONG_SEQUENCE"), (255, "REPEATED")):
        raw = msg.encode(dict(values, CRC=0, Counter=counter), scaling=False, strict=True)
        data = e2e.apply_profile5_crc(bytes(raw), data_id)
        out = frametool.decode(frame_id, fd, data)
        assert out[0] == "ok" and out[2] == verdict, (counter, out[:3])
        assert cc.CounterCheck().check(frame_id, counter) == verdict, counter
