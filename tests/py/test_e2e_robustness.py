"""End to end over a real SocketCAN bus, robustness: bad command frames, and the interface going
down and up. coneatt-fw, the senders and tools/log run in ONE tools/vcan-vm guest
(tests/e2e/robustness_guest.py); the assertions are here, on the host.

Phase C  coneatt-fw (--status-period-ms 0: every Status frame answers a command) gets one valid
         REQUEST_STATUS, then command frames that must be rejected and counted, never obeyed:
         bad CRC, wrong length, classic instead of FD, repeated alive counter, counter jump > 3
         (E2E_MaxDeltaCounter 3 for 0x0A0), values out of range, an unknown command code,
         non-zero unused bytes, then a valid REQUEST_STATUS (the channel still works). Each
         answer must say REJECTED (frame / counter / range as tools/coneatt.dbc and
         firmware/protocol.h describe), RejectedCommands must step by exactly one, and the
         matching error counter (CrcErrors, FrameErrors, CounterErrors) by exactly one. A 1 s
         analytic gyro stream afterwards shows the rejected SET_CORRECTION / SET_OUTPUT_RATE /
         RESET had no effect (paper correction, 100 Hz attitude, the default initial attitude).
Phase L  a fresh coneatt-fw gets samples 0..4999 (with CONFIGURE + RESET), processes them, then
         `ip link set vcan0 down`; tools/inject --replay starts sending samples 5000..9999 and
         finds the bus down (it waits and retries, never drops); `ip link set vcan0 up`; the
         firmware, alive all along, takes the rest and ends the run: nothing lost, every attitude
         frame there, its failed heartbeats counted (TxErrors), attitude within 0.01 deg of the
         analytic truth.

One VM boot for the module; bounded by VM_TIMEOUT_S.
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

cc = es.cc
WORK = (REPO / os.environ.get("TEST_WORKDIR", "build/test") / "e2e_robustness").resolve()
VM_TIMEOUT_S = 300
N1 = 5000                      # samples before the interface goes down
N_TOTAL = 10000
# Attitude vs the analytic truth (deg): the clean stream drifts ~4e-4 deg/s here (0.001 deg/s
# rate rounding seen through 1/sin(alpha)); 10 s -> ~0.004 deg. The down/up must not add any.
ATTITUDE_BOUND_DEG = 0.01

FRAME, COUNTER, RANGE = 4, 3, 2            # Status.LastCommandResult (tools/coneatt.dbc)
ACCEPTED = 1


def command_cases(codec):
    """The phase C frames: [{name, expect (results), deltas {counter: exact increment}, id, fd,
    brs, hex}]. Alive counters follow the E2E rule for 0x0A0: frames that reach the counter
    check (right length and CRC) take the next counter; a REQUEST_STATUS follows every two
    range cases, because the decoder may refuse a range error before the counter check (then the
    counter state stays put and only a step of at most 3 is accepted)."""
    cases = []
    state = {"next": 0, "uncertain": 0}

    def add(name, expect, deltas, data, fd=True):
        cases.append({"name": name, "expect": list(expect), "deltas": deltas,
                      "id": cc.ID_COMMAND, "fd": fd, "brs": fd, "hex": bytes(data).hex()})

    def checked(raw):                         # reaches the counter check
        c = state["next"]
        state["next"] = (c + 1) & 0xFF
        return codec.payload("Command", raw, c, strict=False)

    def request_status(name="request_status"):
        add(name, (ACCEPTED,), {}, checked({"CommandCode": 4, "RequestStatus_Reserved": 0}))
        state["uncertain"] = 0

    def range_case(name, data_or_raw, expect=(RANGE,), raw=True):
        add(name, expect, {}, checked(data_or_raw) if raw else data_or_raw(state))
        state["uncertain"] += 1
        if state["uncertain"] == 2:
            request_status("request_status_resync")

    def reprotect(data):
        return cc.e2e_protect(cc.ID_COMMAND, bytes(data))

    set_none = {"CommandCode": 2, "SetCorrection_Mode": 0}
    request_status()
    # not checked against the counter: bad CRC, wrong length, wrong format
    bad_crc = bytearray(codec.payload("Command", set_none, state["next"]))
    bad_crc[0] ^= 0xFF
    add("bad_crc_set_correction_none", (FRAME,), {"CrcErrors": 1}, bad_crc)
    short = codec.payload("Command", {"CommandCode": 3, "SetOutputRate_Hz": 50}, state["next"])
    add("wrong_length_12_set_output_rate", (FRAME,), {"FrameErrors": 1}, reprotect(short[:12]))
    classic = codec.payload("Command", set_none, state["next"])
    add("classic_frame_set_correction_none", (FRAME,), {"FrameErrors": 1},
        reprotect(classic[:8]), fd=False)
    # counter errors
    add("repeated_counter_set_correction_none", (COUNTER,), {"CounterErrors": 1},
        codec.payload("Command", set_none, (state["next"] - 1) & 0xFF))
    jump = (state["next"] + 4) & 0xFF                  # a step of 5 > E2E_MaxDeltaCounter 3
    add("counter_jump_5_set_output_rate", (COUNTER,), {"CounterErrors": 1},
        codec.payload("Command", {"CommandCode": 3, "SetOutputRate_Hz": 50}, jump))
    state["next"] = (jump + 1) & 0xFF
    # values out of range
    range_case("output_rate_above_fs_half", {"CommandCode": 3, "SetOutputRate_Hz": 600})
    range_case("reset_precession_1rad_nutation_zero",
               {"CommandCode": 1, "Reset_InitialPrecession": 100000000,
                "Reset_InitialNutation": 0, "Reset_InitialSpin": 0})
    range_case("configure_sample_rate_zero",
               {"CommandCode": 5, "Configure_SampleRateHz": 0, "Configure_RefNutation": 0,
                "Configure_OutputRateHz": 50, "Configure_CorrectionMode": 0})

    def unknown_code(st):
        data = bytearray(16)
        data[2], data[3] = st["next"], 9
        st["next"] = (st["next"] + 1) & 0xFF
        return reprotect(data)
    # protocol.h documents an unknown code both as REJECTED_FRAME (the result enum) and as a
    # decoder range error (-> REJECTED_RANGE): either is a rejection
    range_case("unknown_command_code_9", unknown_code, expect=(RANGE, FRAME), raw=False)

    def unused_bytes(st):
        data = bytearray(checked({"CommandCode": 4, "RequestStatus_Reserved": 0}))
        data[15] = 0xFF
        return reprotect(data)
    range_case("unused_bytes_not_zero", unused_bytes, expect=(RANGE, FRAME), raw=False)
    range_case("set_correction_mode_3", {"CommandCode": 2, "SetCorrection_Mode": 3})
    request_status("request_status_again")
    return cases


@pytest.fixture(scope="module")
def e2e():
    require_binary(HOST_BUILD / "coneatt-fw")
    reuse = os.environ.get("E2E_REUSE") == "1" and (WORK / "results.json").is_file()
    if not reuse:
        fresh_vm_workdir(WORK)
    codec = cc.Codec()
    cases = command_cases(codec)
    cone_c = es.StaticCone(duration_s=1.0)
    cone_l = es.StaticCone(duration_s=(N_TOTAL - 1) / 1000.0)
    assert cone_l.n == N_TOTAL
    if not reuse:
        cone_c.write_csv(WORK / "c.csv")
        es.inject_to_log(WORK / "c.csv", WORK / "stream_c.log")
        # one stream (continuous E2E counters), split after sample N1 - 1
        cone_l.write_csv(WORK / "l.csv")
        whole = es.inject_to_log(WORK / "l.csv", WORK / "l_whole.log",
                                 ["--configure", "--output-rate", "100", "--correction", "paper"])
        def in_part1(m):
            if m.arbitration_id == cc.ID_GYRO_FD:
                return int.from_bytes(bytes(m.data[3:7]), "little") < N1
            return m.arbitration_id == cc.ID_COMMAND
        first = [m for m in whole if in_part1(m)]
        rest = [m for m in whole if not in_part1(m)]
        assert rest[0].arbitration_id == cc.ID_GYRO_FD and \
            int.from_bytes(bytes(rest[0].data[3:7]), "little") == N1
        es.write_log(first, WORK / "part1.log")
        es.write_log(rest, WORK / "part2.log")
        with open(str(WORK / "config.json"), "w") as f:
            json.dump({"cases": cases, "stream_c": str(WORK / "stream_c.log"),
                       "part1": str(WORK / "part1.log"), "part2": str(WORK / "part2.log"),
                       "n1": N1}, f)
        status, text = es.run_guest("robustness_guest.py", WORK, VM_TIMEOUT_S)
        assert status == 0, text[-3000:]
    with open(str(WORK / "results.json")) as f:
        res = json.load(f)
    session = es.read_session(WORK)
    msgs = cc.read_log(str(WORK / "bus.log"))
    runs = es.split_by_marks(msgs, res["marks"], ["C", "L"])
    return {"res": res, "session": session, "cases": cases, "runs": runs, "codec": codec,
            "cone_c": cone_c, "cone_l": cone_l,
            "C": cc.LogAnalysis(runs["C"]), "L": cc.LogAnalysis(runs["L"])}


def decode_status(codec, hexdata):
    import can
    m = can.Message(arbitration_id=cc.ID_STATUS, is_fd=True, bitrate_switch=True,
                    data=bytes.fromhex(hexdata), is_extended_id=False)
    d = codec.decode(m)
    assert d.error is None and d.crc_ok
    return d.signals


# ---- 3. bad command frames: rejected, counted, not obeyed ------------------------------------
def test_bad_commands_rejected_and_counted(e2e):
    codec, cases, answers = e2e["codec"], e2e["cases"], e2e["res"]["answers"]
    assert [a["name"] for a in answers] == [c["name"] for c in cases]
    prev = None
    for case, ans in zip(cases, answers):
        assert ans["status"] is not None, "no Status answer to %s" % case["name"]
        st = decode_status(codec, ans["status"])
        result = int(st["LastCommandResult"])
        assert result in case["expect"], (case["name"], result)
        if prev is not None:
            rejected = int(st["RejectedCommands"]) - int(prev["RejectedCommands"])
            assert rejected == (0 if case["expect"] == [ACCEPTED] else 1), (case["name"],
                                                                             rejected)
            for key in ("CrcErrors", "FrameErrors", "CounterErrors"):
                delta = int(st[key]) - int(prev[key])
                want = case["deltas"].get(key, 0)
                # a frame the decoder refuses leaves the E2E counter state alone, so the next
                # frame may count one "some lost" step: allowed only for CounterErrors
                if key == "CounterErrors" and want == 0:
                    assert delta in (0, 1), (case["name"], key, delta)
                else:
                    assert delta == want, (case["name"], key, delta, want)
        else:
            assert int(st["RejectedCommands"]) == 0 and result == ACCEPTED
        # never obeyed: the correction stays PAPER (1), the firmware keeps going
        assert int(st["CorrectionMode"]) == 1, case["name"]
        assert int(st["LibraryErrors"]) == 0
        prev = st
    rejected = sum(1 for c in cases if c["expect"] != [ACCEPTED])
    assert int(prev["RejectedCommands"]) == rejected == 11
    assert int(prev["CrcErrors"]) == 1 and int(prev["FrameErrors"]) == 2
    # 2 counter cases, plus at most one "some lost" step after each range case the decoder
    # refused before its counter check
    ranged = sum(1 for c in cases if RANGE in c["expect"])
    assert 2 <= int(prev["CounterErrors"]) <= 2 + ranged


def test_rejected_commands_had_no_effect(e2e):
    c, cone = e2e["C"], e2e["cone_c"]
    proc = e2e["session"]["procs"]["fwC"]
    assert proc["status"] == 0 and "stopped (end of run)" in proc["out"], proc
    fw = counters(proc["out"], "coneatt-fw: counters")
    accepted = sum(1 for x in e2e["cases"] if x["expect"] == [ACCEPTED])
    assert fw["commandsAccepted"] == accepted and fw["commandsRejected"] == 11
    assert fw["samplesProcessed"] == cone.n and fw["lostSamples"] == 0
    att = c.attitude
    # SET_OUTPUT_RATE 50 / 600 rejected: still 100 Hz, i.e. every 10th sample (+ the final one)
    assert [int(x["SampleIndex"]) for x in att[:-1]] == list(range(0, cone.n, 10))
    # SET_CORRECTION NONE / mode 2 rejected: still the paper correction
    assert all(int(x["CorrectionMode"]) == 1 for x in att)
    # RESET (precession 1 rad) rejected: the run starts at the default attitude 0, 5 deg, 0
    first = att[0]
    assert int(first["SampleIndex"]) == 0
    assert abs(float(first["Precession"])) < 1e-9 and abs(float(first["Spin"])) < 1e-9
    assert abs(float(first["Nutation"]) - math.radians(5.0)) < 1e-7
    for x in att:
        truth = cone.truth_rad(int(x["SampleIndex"]))
        for i, sig in enumerate(("Precession", "Nutation", "Spin")):
            assert abs(math.degrees(float(x[sig]) - truth[i])) < ATTITUDE_BOUND_DEG, (x, sig)


# ---- 4. the interface goes down and up -------------------------------------------------------
def test_firmware_survives_interface_down_up(e2e):
    res, sess, l, cone = e2e["res"], e2e["session"], e2e["L"], e2e["cone_l"]
    checks = res["checks"]
    assert checks["processed_before_down"] == N1
    assert all(a == ACCEPTED for a in res["part1_acks"]) and len(res["part1_acks"]) == 2
    assert checks["fw_alive_while_down"] and checks["logger_alive_while_down"]
    assert checks["inject_blocked_while_down"], sess["procs"]["injectL2"]["err"]
    assert sess["procs"]["down"]["status"] == 0 and sess["procs"]["up"]["status"] == 0
    inj = sess["procs"]["injectL2"]
    assert inj["status"] == 0, inj["err"]
    retries = int(inj["err"].split(" send retries")[0].rsplit(", ", 1)[1])
    assert retries >= 1, inj["err"]                 # it waited for the interface, not dropped
    fw_proc = sess["procs"]["fwL"]
    assert fw_proc["status"] == 0 and "stopped (end of run)" in fw_proc["out"], fw_proc
    fw = counters(fw_proc["out"], "coneatt-fw: counters")
    assert fw["samplesReceived"] == N_TOTAL and fw["samplesProcessed"] == N_TOTAL
    assert fw["lostSamples"] == 0 and fw["duplicateSamples"] == 0
    # it resumed: every 100 Hz attitude frame of the run, including all after the up
    t_up = res["marks"]["up"]
    indices = [int(x["SampleIndex"]) for x in l.attitude]
    assert indices[:-1] == list(range(0, N_TOTAL, 10))
    after_up = [m for m in e2e["runs"]["L"] if m.arbitration_id == cc.ID_ATTITUDE and
                m.timestamp > t_up]
    assert len(after_up) >= 400
    st = l.status[-1]
    assert int(st["SamplesProcessed"]) == N_TOTAL and int(st["LostSamples"]) == 0
    # its sends while the interface was down failed and were counted (heartbeat at 10 Hz)
    assert int(st["TxErrors"]) >= 1 and int(st["TxErrors"]) == fw["txErrors"]
    # the interface was down from the "down" mark until the `ip link set up` command had run
    # (the "up" mark); down_for_s stops before that command, which alone takes seconds in a
    # loaded emulated guest, so it is no bound
    down_s = res["marks"]["up"] - res["marks"]["down"]
    assert checks["down_for_s"] <= down_s
    assert fw["txErrors"] <= 10 * down_s + 5
    for x in l.attitude:
        truth = cone.truth_rad(int(x["SampleIndex"]))
        for i, sig in enumerate(("Precession", "Nutation", "Spin")):
            assert abs(math.degrees(float(x[sig]) - truth[i])) < ATTITUDE_BOUND_DEG, (x, sig)


def test_logger_kept_recording_across_down_up(e2e):
    sess, res = e2e["session"], e2e["res"]
    log = sess["procs"]["log"]
    assert log["status"] == 0, log["err"]
    msgs = e2e["runs"]["L"]
    before = [m for m in msgs if m.timestamp < res["marks"]["down"]]
    after = [m for m in msgs if m.timestamp > res["marks"]["up"]]
    assert len(before) > 1000 and len(after) > 1000
    assert e2e["L"].gyro_summary()["samples_seen"] == N_TOTAL
