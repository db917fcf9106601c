"""End to end over a real SocketCAN bus: coneatt-fw, the gyro sources and tools/log in ONE
tools/vcan-vm guest (tests/e2e/scenario_guest.py); every assertion here, on the host.

Run A  the paper's S20 (k = 0.01, paper correction, 1 kHz, 60 s) through `tools/inject
       --scenario` (coneatt-gyrosim) with --quant-dps 0.001, i.e. the gyro model already rounds to
       the frame's 0.001 deg/s, so the firmware and the in-process `coneatt-sim --quant-dps 0.001`
       feed the library the same float32 samples. Expected: the same attitude, to the frames'
       resolution (1e-9 rad for precession/spin, 1e-8 rad for nutation) plus coneatt-sim's CSV
       print precision (%.12g).
Run B  an analytic static cone (tests/e2e/e2e_support.StaticCone, truth by the paper's eq. (3),
       independent of host_sim), encoded by `tools/inject --csv --output` (cantools + E2E), with
       faults injected into the frame list -- a dropped frame, a duplicated one, one with a bad
       CRC, two swapped, one 10 frames late, three consecutive dropped -- and replayed by
       `tools/inject --replay`. Expected counts come from what was injected (the receiver model in
       e2e_support, from firmware/app.h's documented rules and the AUTOSAR P05 counter rule).
Both   every frame the firmware sent decodes with cantools from tools/coneatt.dbc, has the DBC's
       length and FD/BRS flags, a good E2E Profile 5 CRC, and an alive counter stepping by one.

One VM boot for the module; bounded by the vcan-vm timeout (VM_TIMEOUT_S). E2E_REUSE=1 checks
the previous run's outputs again without a VM (development).
"""
import csv
import json
import math
import os
import subprocess
import sys

import pytest

from conftest import HOST_BUILD, REPO, require_binary
from test_fw_vcan_smoke import counters, fresh_vm_workdir

sys.dont_write_bytecode = True       # outputs go only under build/
sys.path.insert(0, str(REPO / "tests" / "e2e"))
import e2e_support as es  # noqa: E402

cc = es.cc
WORK = (REPO / os.environ.get("TEST_WORKDIR", "build/test") / "e2e_scenario").resolve()
VM_TIMEOUT_S = 420
SCENARIO = ["--scenario", "S20", "--quant-dps", "0.001"]

# Run A tolerances. The library state is the same; what differs is the frames' representation:
# the firmware's Attitude encoder (ProtocolAngle64FromParts) rounds the wrapped angle to 1e-9
# rad but truncates the revolutions' fractional nanoradians, so a total precession/spin is within
# 1.5e-9 rad; nutation is rounded to 1e-8 rad (0.5e-8). The Truth frame rounds to 0.5e-9 rad
# (nutation 0.5e-8). coneatt-sim's JSON is exact to ~1e-12 rad.
TOL_EST_DEG = math.degrees(1.5e-9) * 1.01             # attitude frame vs coneatt-sim estimate
TOL_EST_NUTATION_DEG = math.degrees(0.5e-8) * 1.01
TOL_ERR_DEG = math.degrees(2.0e-9) * 1.01             # (attitude - truth) frames vs JSON error
TOL_ERR_NUTATION_DEG = math.degrees(1.0e-8) * 1.01

# Run B: the faults.
FAULTS = [("drop", 150), ("duplicate", 400), ("corrupt", 650), ("reorder", 900), ("late", 1150),
          ("drop", 1400), ("drop", 1401), ("drop", 1402)]
# Run B bound (deg, every attitude frame vs the analytic truth, each axis). The lost samples are
# substituted by linear interpolation of the rates; the radial rates (15.7 deg/s, turning at
# 1260 deg/s) are then off by ~A (w dt)^2 / 8, and their error reaches precession and spin
# divided by sin(alpha) = 0.087: measured ~0.0015 deg per 5-sample gap and ~0.03 deg for the
# 15-sample gap, ~0.04 deg in all after 10 s (the clean stream alone drifts ~0.004 deg from the
# 0.001 deg/s rounding). 0.1 deg leaves margin and still catches a sample fed twice, skipped or
# shifted by one slot (1440 deg/s at 1 kHz: 1.4 deg of spin each).
FAULT_BOUND_DEG = 0.1


@pytest.fixture(scope="module")
def e2e():
    for prog in ("coneatt-fw", "coneatt-gyrosim", "coneatt-sim"):
        require_binary(HOST_BUILD / prog)
    reuse = os.environ.get("E2E_REUSE") == "1" and (WORK / "session.json").is_file()
    if not reuse:
        fresh_vm_workdir(WORK)
    # in-process reference of run A
    ref_json, ref_csv = WORK / "ref.json", WORK / "ref.csv"
    r = subprocess.run([str(HOST_BUILD / "coneatt-sim")] + SCENARIO +
                       ["--json", str(ref_json), "--csv", str(ref_csv), "--force", "yes"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    # run B input: analytic stream -> frames (tools/inject --csv --output) -> faults
    cone = es.StaticCone(duration_s=10.0)
    cone.write_csv(WORK / "cone.csv")
    clean = es.inject_to_log(WORK / "cone.csv", WORK / "B_clean.log",
                             ["--configure", "--output-rate", "100", "--correction", "paper",
                              "--nutation0-deg", "5"])
    faulty = es.apply_faults(clean, FAULTS)
    es.write_log(faulty, WORK / "B_faulty.log")
    expected = es.expected_receiver_counts(faulty, cone.n)
    with open(str(WORK / "config.json"), "w") as f:
        json.dump({"runs": [
            {"name": "A", "inject_args": SCENARIO},
            {"name": "B", "inject_args": ["--replay", str(WORK / "B_faulty.log")],
             "prestart": True},
        ], "log_drain_timeout": 300}, f)
    if not reuse:
        status, text = es.run_guest("scenario_guest.py", WORK, VM_TIMEOUT_S)
        assert status == 0, text[-3000:]
    session = es.read_session(WORK)
    with open(str(WORK / "marks.json")) as f:
        marks = json.load(f)
    msgs = cc.read_log(str(WORK / "bus.log"))
    runs = es.split_by_marks(msgs, marks, ["A", "B"])
    with open(str(ref_json)) as f:
        ref = json.load(f)
    with open(str(ref_csv)) as f:
        ref_rows = list(csv.DictReader(f))
    return {"session": session, "runs": runs, "ref": ref, "ref_rows": ref_rows, "cone": cone,
            "expected": expected, "faulty": faulty,
            "A": cc.LogAnalysis(runs["A"]), "B": cc.LogAnalysis(runs["B"])}


def proc(e2e, name):
    p = e2e["session"]["procs"][name]
    return p


# ---- 1. a full scenario through the bus = the in-process run ----------------------------------
def test_scenario_over_bus_matches_in_process_run(e2e):
    a, ref = e2e["A"], e2e["ref"]
    assert proc(e2e, "fwA")["status"] == 0, proc(e2e, "fwA")["err"]
    assert proc(e2e, "injectA")["status"] == 0, proc(e2e, "injectA")["err"]
    res = a.score(fs=1000.0)
    assert res["samples"] == ref["samples"] == 60001
    assert res["status"]["run"] == "ok" and not res["status"]["aborted"]
    # the estimate at every sample index both have (coneatt-sim's CSV is decimated)
    by_index = {int(x["SampleIndex"]): x for x in a.attitude}
    compared = 0
    for row in e2e["ref_rows"]:
        k = int(round(float(row["t_s"]) * 1000.0))
        att = by_index.get(k)
        if att is None:
            continue
        compared += 1
        for axis, sig in (("precession", "Precession"), ("nutation", "Nutation"),
                          ("spin", "Spin")):
            sim_deg = float(row["est_%s_deg" % axis])
            bus_deg = math.degrees(float(att[sig]))
            # CSV %.12g: half a unit in the 12th significant digit
            print_tol = 0.5 * 10.0 ** (math.floor(math.log10(max(abs(sim_deg), 1e-30))) - 11)
            tol = (TOL_EST_NUTATION_DEG if axis == "nutation" else TOL_EST_DEG) + print_tol
            assert abs(bus_deg - sim_deg) <= tol, (k, axis, bus_deg, sim_deg)
    assert compared >= 800, compared
    # the final error (sample 60000) and the maxima of the JSON
    for axis in ("precession", "nutation", "spin"):
        tol = TOL_ERR_NUTATION_DEG if axis == "nutation" else TOL_ERR_DEG
        assert abs(res["final_err_deg"][axis] - ref["final_err_deg"][axis]) <= tol, axis
        # the bus is scored at its 100 Hz attitude frames, coneatt-sim at every update
        assert res["max_abs_err_deg"][axis] <= ref["max_abs_err_deg"][axis] + tol, axis
    # the precession error grows monotonically here: its maximum is the final value on both
    assert abs(res["max_abs_err_deg"]["precession"] - ref["max_abs_err_deg"]["precession"]) <= \
        TOL_ERR_DEG
    assert res["final_time_s"] == ref["final_time_s"] == 60.0


def test_scenario_nothing_lost_between_the_programs(e2e):
    a = e2e["A"]
    gs = counters(proc(e2e, "injectA")["out"], "coneatt-gyrosim: done:")
    fw = counters(proc(e2e, "fwA")["out"], "coneatt-fw: counters")
    assert gs["sent"] == 60001 and gs["dropped"] == 0
    assert fw["samplesReceived"] == 60001 and fw["samplesProcessed"] == 60001
    for k in ("lostSamples", "duplicateSamples", "outOfOrderSamples", "crcErrors",
              "frameErrors", "counterErrors", "libraryErrors", "txErrors"):
        assert fw[k] == 0, (k, fw)
    g = a.gyro_summary()
    assert g["samples_sent"] == 60001 and g["samples_seen"] == 60001
    assert g["samples_missing_on_bus"] == 0 and g["samples_repeated_on_bus"] == 0
    # the logger saw every frame the firmware says it sent
    assert len(a.attitude) == fw["attitudeFrames"]
    assert len(a.status) == fw["statusFrames"]
    assert a.gyro_frames == gs["gyroFrames"] and len(a.truth) == gs["truthFrames"]


# ---- 5. the firmware's frames decode with the DBC and their CRCs and counters check --------------
@pytest.mark.parametrize("run", ["A", "B"])
def test_firmware_frames_decode_and_check(e2e, run):
    from cantools.autosar.end_to_end import check_profile5_crc
    codec = cc.Codec()
    frames = es.firmware_frames(e2e["runs"][run])
    assert len(frames) > 100
    last = {}
    for m in frames:
        message = codec.lookup(m)
        assert "FIRMWARE" in message.senders
        assert len(m.data) == message.length and m.is_fd == message.is_fd
        assert m.bitrate_switch == cc.message_brs(codec.db, message)
        assert not m.is_extended_id and not m.is_remote_frame
        data = bytes(m.data)
        assert check_profile5_crc(data, 0xC000 | m.arbitration_id), m
        # the Data ID matters: the same bytes fail under another frame's Data ID
        assert not check_profile5_crc(data, 0xC000 | (m.arbitration_id ^ 0x80)), m
        message.decode(data, decode_choices=False)          # cantools, every signal in range
        counter = data[2]
        if m.arbitration_id in last:
            assert counter == (last[m.arbitration_id] + 1) & 0xFF, (m, last[m.arbitration_id])
        else:
            assert counter == 0                             # a fresh firmware starts at 0
        last[m.arbitration_id] = counter
    assert set(last) == {cc.ID_ATTITUDE, cc.ID_STATUS}


def test_gyrosim_frames_check_with_cantools(e2e):
    """The C encoder of the gyro source (coneatt-gyrosim) against cantools' E2E check."""
    a = e2e["A"]
    assert a.crc_bad == {} and a.malformed == {}
    assert a.gyro_frames == 12001 and len(a.truth) == 6001 and len(a.end_of_run) == 1
    for fid in (cc.ID_GYRO_FD, cc.ID_TRUTH, cc.ID_COMMAND):
        assert a.counter.errors(fid) == 0, hex(fid)


# ---- 2. faults on the bus ------------------------------------------------------------------
def test_faults_detected_and_counted(e2e):
    b, exp, cone = e2e["B"], e2e["expected"], e2e["cone"]
    # sanity of the injection itself: every kind is present in the expectation
    assert exp["CrcErrors"] == 1
    assert exp["LostSamples"] == 5 + 5 + 5 + 5 + 15          # drop, corrupt, reorder, late, drop3
    assert exp["DuplicateSamples"] == 1 and exp["OutOfOrderSamples"] == 4 + 5 + 5
    assert proc(e2e, "injectB")["status"] == 0, proc(e2e, "injectB")["err"]
    assert proc(e2e, "fwB")["status"] == 0, proc(e2e, "fwB")["err"]
    fw = counters(proc(e2e, "fwB")["out"], "coneatt-fw: counters")
    assert "stopped (end of run)" in proc(e2e, "fwB")["out"]
    st = b.status[-1]
    for key, value in exp.items():
        assert int(st[key]) == value, (key, int(st[key]), value)
    assert int(st["FrameErrors"]) == 0 and int(st["LibraryErrors"]) == 0
    # every sample fed (the lost ones substituted), the firmware kept running to the end
    assert int(st["SamplesProcessed"]) == cone.n == fw["samplesProcessed"]
    assert fw["substitutedSamples"] == exp["LostSamples"]
    indices = sorted(int(x["SampleIndex"]) for x in b.attitude)
    assert indices[:-1] == list(range(0, cone.n, 10))         # 100 Hz, no attitude frame missing
    assert b.attitude[-1]["FlagFinal"] == 1
    assert sum(int(x["SubstitutedSamples"]) for x in b.attitude) == exp["LostSamples"]
    assert any(int(x["FlagGapFilled"]) for x in b.attitude)


def test_faults_attitude_error_within_bound(e2e):
    b, cone = e2e["B"], e2e["cone"]
    worst = [0.0, 0.0, 0.0]
    for x in b.attitude:
        truth = cone.truth_rad(int(x["SampleIndex"]))
        for i, sig in enumerate(("Precession", "Nutation", "Spin")):
            err = abs(math.degrees(float(x[sig]) - truth[i]))
            worst[i] = max(worst[i], err)
    assert max(worst) <= FAULT_BOUND_DEG, worst
    print("run B worst |error| (deg): precession %.3g nutation %.3g spin %.3g" % tuple(worst))
