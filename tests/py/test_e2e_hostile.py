"""The hostile-bus run (issue 11): coneatt-fw on a real SocketCAN vcan0 with a gyro stream
(tools/inject --scenario S1 --realtime), and an attacker on a raw AF_CAN socket
(tests/e2e/hostile_guest.py) that sends spoofed error frames (bus-off, error-passive), exact
replays of the handshake's commands, CRC-valid commands with forged counters and values out of
range, and a random flood. One tools/vcan-vm guest (bounded by VM_TIMEOUT_S); the assertions
are here, on the host:

  * liveness: the firmware keeps publishing Attitude frames right after the spoofed error frames
    (before the fix one CAN_ERR_BUSOFF frame silenced it for good), ends the run normally, and
    its controller state stays error-active with the spoofed frames counted as ignored;
  * nothing obeyed: only the handshake's commands were accepted; the attitude stays within
    ATTITUDE_BOUND_DEG of the truth frames the whole run (a RESET or CONFIGURE obeyed would
    move it), correction and output rate unchanged;
  * counters: every gyro sample processed, the rejected commands counted.
"""
import json
import math
import os
import sys

import pytest

from conftest import HOST_BUILD, REPO, require_binary
from test_fw_vcan_smoke import counters, fresh_vm_workdir

sys.dont_write_bytecode = True       # outputs go only under build/
sys.path.insert(0, str(REPO / "tests" / "e2e"))
import e2e_support as es  # noqa: E402
import hostile_guest as hg  # noqa: E402

cc = es.cc
WORK = (REPO / os.environ.get("TEST_WORKDIR", "build/test") / "e2e_hostile").resolve()
VM_TIMEOUT_S = 400
DURATION_S = 12.0            # of gyro stream at 1 kHz, real time
WATCH_S = 1.5                # after the spoofed error frames
FLOOD = 20000               # random frames at most ...
FLOOD_S = 4.0                # ... within this many seconds (the stream must outlast it)
# S1 is noise only (static cone, ARW 5e-4 deg/sqrt(s)): its errors stay far below this; an
# obeyed RESET (angles 0) or CONFIGURE would not.
ATTITUDE_BOUND_DEG = 0.5


def forged_payloads(codec):
    """Command payloads with values a receiver must refuse (counter and CRC set in the guest)."""
    cases = [{"CommandCode": 1, "Reset_InitialPrecession": 0, "Reset_InitialNutation": 0,
              "Reset_InitialSpin": 0},                                    # nutation 0
             {"CommandCode": 5, "Configure_SampleRateHz": 0, "Configure_RefNutation": 0,
              "Configure_OutputRateHz": 100, "Configure_CorrectionMode": 1},
             {"CommandCode": 3, "SetOutputRate_Hz": 60000},
             {"CommandCode": 2, "SetCorrection_Mode": 3}]
    out = []
    for sig in cases:
        m = codec.message("Command")
        values = dict(sig, CRC=0, Counter=0)
        for s in m.signals:
            values.setdefault(s.name, 0)
        out.append(m.encode(values, scaling=False, strict=False, padding=False).hex())
    return out


@pytest.fixture(scope="module")
def run():
    require_binary(HOST_BUILD / "coneatt-fw")
    require_binary(HOST_BUILD / "coneatt-gyrosim")
    reuse = os.environ.get("E2E_REUSE") == "1" and (WORK / "results.json").is_file()
    if not reuse:
        fresh_vm_workdir(WORK)
        codec = cc.Codec()
        with open(str(WORK / "config.json"), "w") as f:
            json.dump({"seed": 11, "duration_s": DURATION_S, "watch_s": WATCH_S,
                       "flood": FLOOD, "flood_s": FLOOD_S, "forged": forged_payloads(codec)}, f)
        status, text = es.run_guest("hostile_guest.py", WORK, VM_TIMEOUT_S)
        assert status == 0, text[-3000:]
    with open(str(WORK / "results.json")) as f:
        res = json.load(f)
    assert "error" not in res, res["error"]
    session = es.read_session(WORK)
    msgs = [m for m in cc.read_log(str(WORK / "bus.log")) if not m.is_error_frame]
    return {"res": res, "session": session, "msgs": msgs}


def test_guest_crc_matches_cantools():
    data = bytes(range(16))
    for counter in (0, 1, 200):
        assert cc.e2e_check(cc.ID_COMMAND, hg.protect(cc.ID_COMMAND, data, counter))
        assert not cc.e2e_check(cc.ID_GYRO_FD, hg.protect(cc.ID_COMMAND, data, counter))


def in_window(msgs, t0, t1, frame_id):
    return [m for m in msgs if t0 <= m.timestamp < t1 and m.arbitration_id == frame_id]


def test_spoofed_error_frames_do_not_silence_the_firmware(run):
    res, msgs = run["res"], run["msgs"]
    t0, t1 = res["marks"]["spoof"], res["marks"]["spoof_end"]
    att = in_window(msgs, t0, t1, cc.ID_ATTITUDE)
    # 100 attitude frames per second of stream; the guest is emulated: ask for 60 %
    assert len(att) >= 0.6 * 100 * (t1 - t0), (len(att), t1 - t0)
    fw = run["session"]["procs"]["fw"]
    bus = counters(fw["out"], "coneatt-fw: bus")
    assert bus["busOff"] == 0 and bus["state"] == 0, bus
    assert bus["ignoredErrorFrames"] == res["sent"]["spoofed_error_frames"], bus
    assert bus["errorReports"] == 0, bus
    c = counters(fw["out"], "coneatt-fw: counters")
    assert c["txErrors"] == 0, c
    status = cc.LogAnalysis([m for m in msgs if m.arbitration_id == cc.ID_STATUS]).status
    assert status and all(int(s["BusState"]) == 0 for s in status)


def test_firmware_lives_and_counts(run):
    fw = run["session"]["procs"]["fw"]
    assert fw["status"] == 0 and "stopped (end of run)" in fw["out"], fw
    c = counters(fw["out"], "coneatt-fw: counters")
    inj = run["session"]["procs"]["inject"]
    assert inj["status"] == 0, inj["err"]
    sent = counters(inj["out"], "coneatt-gyrosim: done:")["sent"]
    assert c["samplesProcessed"] == sent and sent >= DURATION_S * 1000, (c, sent)
    assert c["lostSamples"] == 0, c
    handshake = len(run["res"]["handshake_commands"])
    assert c["commandsAccepted"] == handshake, c
    # the replayed RESET (its counter one step after the replayed CONFIGURE's) is locked: in
    # flight (before issue 11 item 6 (a) it was obeyed and the attitude restarted)
    assert c["commandsLocked"] >= 1, c
    assert c["commandsRejected"] + c["commandsFailed"] >= \
        run["res"]["sent"]["replayed_commands"] + run["res"]["sent"]["forged_commands"], c


def test_garbage_is_not_amplified(run):
    """Issue 11 item 5: answers to rejected command frames are rate-limited (at most one per
    100 ms, plus the 10 Hz heartbeat) where before every rejected frame got its own Status."""
    res, msgs = run["res"], run["msgs"]
    t0, t1 = res["marks"]["flood"], res["marks"]["flood_end"]
    # the firmware's Status frames only: the flood itself puts random frames on 0x300 (an earlier
    # version counted those too: 87 "Status frames" in 4 s, 47 of them the attacker's)
    status = [m for m in in_window(msgs, t0, t1, cc.ID_STATUS)
              if len(m.data) == 64 and m.is_fd and cc.e2e_check(cc.ID_STATUS, bytes(m.data))]
    bound = (10 + 10) * (t1 - t0) + 3
    assert res["sent"]["flood"]["command"] > bound, res["sent"]["flood"]   # else no test
    assert len(status) <= bound, (len(status), t1 - t0, res["sent"]["flood"])
    c = counters(run["session"]["procs"]["fw"]["out"], "coneatt-fw: counters")
    assert c["answersSuppressed"] > 0, c


def test_nothing_obeyed_attitude_within_bounds(run):
    a = cc.LogAnalysis(run["msgs"], ignore_unknown=True)
    rows = a.errors_deg()
    assert len(rows) >= 0.9 * DURATION_S * 100, len(rows)
    worst = max(max(abs(e) for e in errs) for _k, errs in rows)
    assert worst < ATTITUDE_BOUND_DEG, worst
    att = a.attitude
    assert all(int(x["CorrectionMode"]) == int(att[0]["CorrectionMode"]) for x in att)
    steps = {int(b["SampleIndex"]) - int(x["SampleIndex"]) for x, b in zip(att, att[1:-1])}
    assert steps == {10}, steps                       # 100 Hz at 1 kHz, never changed
    assert math.isfinite(worst)
