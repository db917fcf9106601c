"""The python-can tools on the host, no CAN needed: --help, the one-line errors with exit 2
(missing interface, unreadable file, unknown frame, bad option), and what the tools compute from
files: inject's CSV encoding (checked by cantools and by the firmware's own decoder,
coneatt-frametool), score's numbers on a log whose errors are known by construction, plot's PNG,
monitor's decoded lines.

The interface used for "missing interface" is nosuchcan0: on a kernel without CAN (these
machines) the socket fails, on one with CAN the interface does not exist; both must give one
line and exit 2.
"""
import json
import math
import subprocess
import sys

import pytest

from conftest import HOST_BUILD, REPO

sys.dont_write_bytecode = True       # outputs go only under build/
sys.path.insert(0, str(REPO / "tools"))
import coneatt_can as cc  # noqa: E402

PY = str(REPO / ".venv" / "bin" / "python") if (REPO / ".venv" / "bin" / "python").exists() \
    else sys.executable
TOOLS = ["inject", "log", "monitor", "score", "plot", "sim_over_can"]
IFACE = "nosuchcan0"


def run(tool, *args, timeout=120):
    return subprocess.run([PY, str(REPO / "tools" / tool)] + [str(a) for a in args],
                          cwd=str(REPO), stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, universal_newlines=True, timeout=timeout)


def one_line_error(r, prog, *needles):
    assert r.returncode == 2, (r.returncode, r.stdout, r.stderr)
    lines = r.stderr.splitlines()
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith(prog + ": "), lines[0]
    for n in needles:
        assert n in lines[0], (n, lines[0])
    return lines[0]


# ---- logs built with the codec (cantools + E2E) -----------------------------------------------
def attitude_truth_log(path, errors_rad, fs=1000, extra=()):
    """A log with CONFIGURE, Truth and Attitude frames at sample indices 0, 10, ..., whose
    attitude minus truth is errors_rad[i] = (d precession, d nutation, d spin) at frame i."""
    import can
    codec = cc.Codec()
    msgs = [codec.frame("Command", {"CommandCode": 5, "Configure_SampleRateHz": fs,
                                    "Configure_RefNutation": 0, "Configure_OutputRateHz": 100,
                                    "Configure_CorrectionMode": 1}, timestamp=1.0)]
    for i, (dp, dn, ds) in enumerate(errors_rad):
        k = 10 * i
        tp, tn, ts = 0.5 * k / fs, 0.0873, 25.0 * k / fs + 3.0
        msgs.append(codec.frame("Truth", {
            "ScenarioId": 20, "SampleIndex": k, "Precession": int(round(tp * 1e9)),
            "Nutation": int(round(tn * 1e8)), "Spin": int(round(ts * 1e9))}, timestamp=2.0 + i))
        last = i == len(errors_rad) - 1
        msgs.append(codec.frame("Attitude", {
            "CorrectionMode": 1, "SampleIndex": k, "Precession": int(round((tp + dp) * 1e9)),
            "Nutation": int(round((tn + dn) * 1e8)), "Spin": int(round((ts + ds) * 1e9)),
            "FlagValid": 1, "FlagGapFilled": 0, "FlagSaturated": 0, "FlagLibraryError": 0,
            "FlagLargeGap": 0, "FlagFinal": 1 if last else 0, "Health": 0,
            "SubstitutedSamples": 0}, timestamp=2.5 + i))
    msgs.append(codec.frame("EndOfRun", {"Reason": 0, "SamplesSent": 10 * len(errors_rad)},
                            timestamp=1000.0))
    msgs += list(extra)
    for m in msgs:
        m.channel = "vcan0"
    w = can.Logger(str(path))
    for m in msgs:
        w(m)
    w.stop()
    return msgs


def unknown_frame(ts=5.0):
    import can
    return can.Message(timestamp=ts, arbitration_id=0x123, is_extended_id=False, data=b"\x01\x02",
                       channel="vcan0")


# ---- --help -----------------------------------------------------------------------------------
@pytest.mark.parametrize("tool", TOOLS)
def test_help(tool):
    r = run(tool, "--help")
    assert r.returncode == 0 and r.stderr == "", r.stderr
    assert r.stdout.startswith("usage: tools/%s" % tool), r.stdout[:200]
    assert ".venv/bin/python" in r.stdout             # the interpreter is stated
    assert "Exit status" in r.stdout


def test_help_through_the_shebang():
    """`tools/x` straight from a shell (#!/usr/bin/env python3) ends up in the venv too."""
    r = subprocess.run([str(REPO / "tools" / "score"), "--help"], cwd=str(REPO),
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True,
                       timeout=60)
    assert r.returncode == 0 and "usage: tools/score" in r.stdout, r.stderr


# ---- missing interface ------------------------------------------------------------------------
def test_missing_interface(tmp_path):
    cone = tmp_path / "r.csv"
    cone.write_text("t_s,wx_dps,wy_dps,wz_dps\n0,1,2,3\n0.001,1,2,3\n")
    attitude_truth_log(tmp_path / "a.log", [(0, 0, 0)])
    for tool, args in (("log", ["-o", tmp_path / "x.log"]), ("monitor", ["--once", "1"]),
                       ("inject", ["--csv", cone]), ("inject", ["--replay", tmp_path / "a.log"])):
        r = run(tool, "-c", IFACE, *args)
        one_line_error(r, tool, "cannot open CAN interface %s" % IFACE)
    assert not (tmp_path / "x.log").exists()          # no empty log left behind


def test_missing_interface_scenario_mode():
    if not (HOST_BUILD / "coneatt-gyrosim").is_file():
        r = run("inject", "-c", IFACE, "--scenario", "S1")
        one_line_error(r, "inject", "not built")
        return
    r = run("inject", "-c", IFACE, "--scenario", "S1")
    one_line_error(r, "coneatt-gyrosim", "cannot open CAN interface %s" % IFACE)


# ---- unreadable files, bad options ---------------------------------------------------------------
def test_unreadable_files(tmp_path):
    missing = tmp_path / "none.log"
    garbage = tmp_path / "garbage.log"
    garbage.write_text("this is not a candump log\n")
    badsuffix = tmp_path / "frames.txt"
    badsuffix.write_text("x")
    for path, needle in ((missing, "no such file"), (garbage, "cannot read"),
                         (badsuffix, "suffix must be")):
        one_line_error(run("score", path), "score", str(path))
        one_line_error(run("plot", path, "-o", tmp_path / "p.png"), "plot")
        one_line_error(run("monitor", "--input", path), "monitor")
        one_line_error(run("inject", "--replay", path), "inject")
    one_line_error(run("inject", "--csv", tmp_path / "none.csv"), "inject", "cannot read")
    bad = tmp_path / "bad.csv"
    bad.write_text("t,x,y,z\n0,1,2,3\n")
    one_line_error(run("inject", "--csv", bad), "inject", "t_s")
    bad.write_text("t_s,wx_dps,wy_dps\n0,1,2\n")
    one_line_error(run("inject", "--csv", bad), "inject", "wx_dps,wy_dps,wz_dps")
    bad.write_text("t_s,wx_dps,wy_dps,wz_dps\n0,1,2,3\n0.001,1,zz,3\n")
    one_line_error(run("inject", "--csv", bad), "inject", "line 3")
    bad.write_text("t_s,wx_dps,wy_dps,wz_dps\n0.002,1,2,3\n0.001,1,2,3\n")
    one_line_error(run("inject", "--csv", bad), "inject", "not increasing")
    one_line_error(run("log", "-o", tmp_path / "out.mf5"), "log", "suffix")
    one_line_error(run("log", "-o", tmp_path / "no" / "dir" / "x.log"), "log", "does not exist")
    one_line_error(run("score", tmp_path / "a.log", "--settings-from", tmp_path / "n.json"),
                   "score")


def test_bad_options():
    for tool, args in (("inject", []), ("inject", ["--csv", "a.csv", "--replay", "b.log"]),
                       ("inject", ["--csv", "a.csv", "--bogus"]), ("log", []),
                       ("log", ["-o", "x.log", "--duration", "0"]), ("plot", ["x.log"]),
                       ("monitor", ["--once", "0"]), ("score", []),
                       ("sim_over_can", ["--rate-hz", "fast"])):
        r = run(tool, *args)
        assert r.returncode == 2, (tool, args, r.stderr)
        assert r.stderr.strip(), (tool, args)


def test_sim_over_can_refuses_a_bad_scenario_before_any_vm(tmp_path):
    if not all((HOST_BUILD / p).is_file() for p in ("coneatt-fw", "coneatt-gyrosim",
                                                     "coneatt-sim")):
        pytest.skip("host programs not built")
    r = run("sim_over_can", "--scenario", "S99", "--out", tmp_path, timeout=60)
    assert r.returncode == 2, r.stderr
    assert r.stderr.startswith("sim_over_can: coneatt-sim refused the scenario"), r.stderr
    assert not (tmp_path / "S99.log").exists()


# ---- unknown frames -------------------------------------------------------------------------
def test_unknown_frame(tmp_path):
    path = tmp_path / "u.log"
    attitude_truth_log(path, [(0, 0, 0)] * 3, extra=[unknown_frame()])
    for tool, args in (("score", [path]), ("plot", [path, "-o", tmp_path / "u.png"]),
                       ("monitor", ["--input", path]), ("inject", ["--replay", path])):
        one_line_error(run(tool, *args), tool, "unknown frame 123")
    r = run("score", path, "--ignore-unknown", "--json", tmp_path / "u.json")
    assert r.returncode == 0, r.stderr
    with open(str(tmp_path / "u.json")) as f:
        assert json.load(f)["bus"]["unknown_frames"] == 1
    r = run("monitor", "--input", path, "--ignore-unknown")
    assert r.returncode == 0 and "123" not in r.stdout.split()


# ---- score / plot / monitor on a log with known errors --------------------------------------
def test_score_numbers_and_keys(tmp_path):
    # errors (rad) chosen here: precession ramps to 1e-3, nutation peaks at -2e-4 mid-run,
    # spin jumps by a whole turn + 0.5 rad at the end (totals, revolutions included)
    n = 50
    errs = [(1e-3 * i / (n - 1), -2e-4 if i == 20 else 1e-5, 0.0) for i in range(n)]
    errs[-1] = (errs[-1][0], errs[-1][1], 2 * math.pi + 0.5)
    path = tmp_path / "k.log"
    attitude_truth_log(path, errs)
    out = tmp_path / "k.json"
    r = run("score", path, "--json", out)
    assert r.returncode == 0, r.stderr
    assert "scenario S20" in r.stdout
    with open(str(out)) as f:
        res = json.load(f)
    deg = math.degrees
    tol = deg(2e-9)
    assert res["scenario"] == "S20" and res["updates"] == n
    assert abs(res["max_abs_err_deg"]["precession"] - deg(1e-3)) < tol
    assert abs(res["max_signed_err_deg"]["nutation"] - deg(-2e-4)) < deg(2e-8)
    assert abs(res["max_abs_err_time_s"]["nutation"] - 0.2) < 1e-12      # index 200 at 1 kHz
    assert abs(res["final_err_deg"]["spin"] - deg(2 * math.pi + 0.5)) < tol
    assert abs(res["final_wrapped_err_deg"]["spin"] - deg(0.5)) < tol
    assert res["final_time_s"] == pytest.approx(0.49)
    assert res["settings"]["rate_hz"] == 1000 and res["settings"]["correction"] == "paper"
    assert res["status"]["aborted"] is False
    sim = HOST_BUILD / "coneatt-sim"
    if sim.is_file():
        ref = tmp_path / "ref.json"
        subprocess.run([str(sim), "--scenario", "S1", "--duration-s", "0.1", "--json", str(ref)],
                       check=True, stdout=subprocess.DEVNULL, timeout=60)
        with open(str(ref)) as f:
            want = json.load(f)
        assert set(want) <= set(res), set(want) - set(res)           # the same keys (+ "bus")
        assert set(want["settings"]) == set(res["settings"])
        for k in ("max_abs_err_deg", "final_err_deg", "max_signed_err_deg"):
            assert set(want[k]) == set(res[k])


def test_score_nothing_to_score(tmp_path):
    import can
    path = tmp_path / "e.log"
    codec = cc.Codec()
    w = can.Logger(str(path))
    w(codec.frame("EndOfRun", {"Reason": 0, "SamplesSent": 0}, timestamp=1.0, channel="vcan0"))
    w.stop()
    r = run("score", path, "--rate-hz", "1000")
    assert r.returncode == 1 and "no Attitude frame" in r.stderr
    r = run("score", path)
    one_line_error(r, "score", "no CONFIGURE")


def test_plot_writes_png(tmp_path):
    path = tmp_path / "p.log"
    attitude_truth_log(path, [(1e-4 * i, 0.0, -1e-4 * i) for i in range(30)])
    png = tmp_path / "p.png"
    r = run("plot", path, "-o", png)
    assert r.returncode == 0, r.stderr
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10000
    one_line_error(run("plot", path, "-o", tmp_path / "p.jpg"), "plot", ".png")


def test_monitor_lines_and_table(tmp_path):
    path = tmp_path / "m.log"
    attitude_truth_log(path, [(0, 0, 0)] * 4)
    r = run("monitor", "--input", path, "--once", 3)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert len(lines) == 3
    assert "Command" in lines[0] and "CommandCode=CONFIGURE" in lines[0] and "crc ok" in lines[0]
    assert "Truth" in lines[1] and "SampleIndex=0" in lines[1]
    assert "Attitude" in lines[2] and "ctr   0" in lines[2]
    r = run("monitor", "--input", path, "--table")
    assert r.returncode == 0, r.stderr
    assert "200 Attitude" in r.stdout and "frames 4" in r.stdout
    # a corrupted CRC is shown, not hidden
    import can
    msgs = cc.read_log(str(path))
    bad = bytearray(msgs[1].data)
    bad[10] ^= 1
    msgs[1] = can.Message(timestamp=msgs[1].timestamp, arbitration_id=msgs[1].arbitration_id,
                          is_extended_id=False, is_fd=True, bitrate_switch=True, data=bytes(bad),
                          channel="vcan0")
    w = can.Logger(str(tmp_path / "bad.log"))
    for m in msgs:
        w(m)
    w.stop()
    r = run("monitor", "--input", tmp_path / "bad.log", "--once", 2)
    assert "crc BAD" in r.stdout.splitlines()[1]


# ---- inject --csv: the encoding, checked two ways -----------------------------------------------
def test_inject_csv_encoding(tmp_path, frametool):
    rates = [(0.0, 1440.0004, -15.6875, 0.0), (0.001, -0.0006, 1.2345, 200000.0),
             (0.002, 3.0, 2.0, 1.0), (0.003, 0.0, 0.0, -0.0014), (0.004, 7.0, 8.0, 9.0),
             (0.005, 1.0, 2.0, 3.0), (0.006, -1.0, -2.0, -3.0)]
    src = tmp_path / "r.csv"
    with open(str(src), "w") as f:
        f.write("t_s,wx_dps,wy_dps,wz_dps\n")
        for row in rates:
            f.write("%r,%r,%r,%r\n" % row)
    out = tmp_path / "r.blf"                                   # a binary format too
    r = run("inject", "--csv", src, "--output", out, "--configure", "--output-rate", "50",
            "--correction", "none", "--nutation0-deg", "10", "--first-sequence", "1000")
    assert r.returncode == 0, r.stderr
    assert "(1 saturated)" in r.stderr
    msgs = cc.read_log(str(out))
    codec = cc.Codec()
    dec = [codec.decode(m, scaling=False) for m in msgs]
    assert [d.name for d in dec] == ["Command", "Command", "GyroFd", "GyroFd", "EndOfRun"]
    assert all(d.crc_ok and d.error is None for d in dec)
    cfg, reset = dec[0].signals, dec[1].signals
    assert cfg["CommandCode"] == 5 and cfg["Configure_SampleRateHz"] == 1000
    assert cfg["Configure_OutputRateHz"] == 50 and cfg["Configure_CorrectionMode"] == 0
    assert reset["CommandCode"] == 1 and reset["Reset_InitialNutation"] == \
        round(math.radians(10) * 1e8)
    assert [d.counter for d in dec] == [0, 1, 0, 1, 0]              # per identifier
    g0, g1 = dec[2].signals, dec[3].signals
    assert g0["FirstSequence"] == 1000 and g0["SampleCount"] == 5
    assert g1["FirstSequence"] == 1005 and g1["SampleCount"] == 2
    assert g0["RateX0"] == 1440000 and g0["RateY0"] == -15688 and g0["RateX1"] == -1
    assert g0["RateZ1"] == (1 << 27) - 1 and g0["Sat1"] == 0b100          # clamped, flagged
    assert g0["RateZ3"] == -1 and g1["RateZ1"] == -3000 and g1["RateX2"] == 0
    assert dec[4].signals["SamplesSent"] == 1007
    # the firmware's own decoder (firmware/protocol.c) takes every frame as it is
    for m in msgs:
        answer = frametool.decode(m.arbitration_id, m.is_fd, bytes(m.data))
        assert answer[0] == "ok", (answer, m)
        # a fresh receiver (Counter 0xFF): counter 0 is OK, 1 is "some lost" (1 frame missed)
        assert answer[2] == ("OK" if m.data[2] == 0 else "OK_SOME_LOST"), (answer, m)
    first = frametool.decode(msgs[2].arbitration_id, True, bytes(msgs[2].data))[3]
    assert first["RateX0"] == 1440000 and first["FirstSequence"] == 1000


def test_inject_csv_radians(tmp_path):
    src = tmp_path / "r.csv"
    src.write_text("t_s,wx_radps,wy_radps,wz_radps\n0,%r,0,0\n0.0005,0,%r,0\n" %
                   (math.radians(100.0), math.radians(-2.5)))
    out = tmp_path / "r.log"
    r = run("inject", "--csv", src, "--output", out, "--no-end-of-run")
    assert r.returncode == 0 and "at 2000 Hz" in r.stderr, r.stderr
    msgs = cc.read_log(str(out))
    assert len(msgs) == 1
    s = cc.Codec().decode(msgs[0], scaling=False).signals
    assert s["RateX0"] == 100000 and s["RateY1"] == -2500


# ---- the shared module ------------------------------------------------------------------------
def test_counter_check_rules():
    """AUTOSAR Profile 5: the receiver starts at 0xFF, there is no INITIAL (issue 11 item 2)."""
    c = cc.CounterCheck(max_delta=3)
    assert [c.check(1, x) for x in (250, 251, 251, 253, 0, 200, 201)] == [
        "WRONG_SEQUENCE", "OK", "REPEATED", "OK_SOME_LOST", "OK_SOME_LOST", "WRONG_SEQUENCE", "OK"]
    assert c.errors(1) == 5
    c = cc.CounterCheck()                       # MaxDeltaCounter from the DBC: 3 for commands
    assert [c.check(cc.ID_COMMAND, x) for x in (0, 4)] == ["OK", "WRONG_SEQUENCE"]
    assert [c.check(cc.ID_GYRO_FD, x) for x in (0, 15, 31)] == [
        "OK", "OK_SOME_LOST", "WRONG_SEQUENCE"]



def test_counter_check_reads_the_dbc_only_when_made(monkeypatch):
    """tools/log runs check() in python-can's receive thread: a first DBC load there stalled the
    recording for seconds in the guest and its drain ended with run B's frames still queued
    (test_e2e_scenario run B). The DBC is read when the checker is made, never in check()."""
    c = cc.CounterCheck()

    def no_dbc(*args, **kwargs):
        raise AssertionError("DBC read inside check()")
    monkeypatch.setattr(cc, "load_dbc", no_dbc)
    monkeypatch.setattr(cc, "max_delta_counter", no_dbc)
    assert [c.check(cc.ID_STATUS, x) for x in (0, 5, 100)] == [
        "OK", "OK_SOME_LOST", "WRONG_SEQUENCE"]
    assert [c.check(cc.ID_COMMAND, x) for x in (0, 4)] == ["OK", "WRONG_SEQUENCE"]
    assert c.check(0x7FF, 9) == "OK_SOME_LOST"          # not in the DBC: the default, 15

def test_e2e_data_id_from_dbc():
    db = cc.load_dbc()
    for m in db.messages:
        assert int(m.dbc.attributes["E2E_DataID"].value) == cc.data_id(m.frame_id)
    data = cc.Codec().payload("EndOfRun", {"Reason": 0, "SamplesSent": 7}, 3)
    assert cc.e2e_check(cc.ID_END_OF_RUN, data) and not cc.e2e_check(cc.ID_COMMAND, data)


def test_score_reads_every_pair(tmp_path):
    """score reads every frame: a log of 3000 pairs gives 3000 updates."""
    path = tmp_path / "big.log"
    attitude_truth_log(path, [(1e-6, 0.0, 2e-6)] * 3000)
    r = run("score", path, "--json", tmp_path / "big.json", "-q")
    assert r.returncode == 0 and r.stdout == ""
    with open(str(tmp_path / "big.json")) as f:
        res = json.load(f)
    assert res["updates"] == 3000 and res["bus"]["attitude_frames"] == 3000
    assert abs(res["max_abs_err_deg"]["spin"] - math.degrees(2e-6)) < math.degrees(2e-9)
