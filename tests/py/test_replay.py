"""tools/replay: CSV and CAN logs (candump .log, .blf, .asc; GyroFd and GyroClassic) made here,
the error keys against coneatt-sim on the same samples, gaps reported and filled as the firmware
fills them, and truncated / garbage / malformed inputs refused with one line and exit 2.
"""
import json
import math
import subprocess
import sys

import numpy as np
import pytest

from conftest import HOST_BUILD, REPO, require_binary

import coneatt
import coneatt.sim as csim

sys.dont_write_bytecode = True
sys.path.insert(0, str(REPO / "tools"))
import coneatt_can as cc  # noqa: E402

PY = str(REPO / ".venv" / "bin" / "python")
TOOL = str(REPO / "tools" / "replay")
D = 180.0 / math.pi
SIM_ARGS = ["--scenario", "S20", "--duration-s", "2"]


def replay(*args, timeout=300):
    return subprocess.run([PY, TOOL] + [str(a) for a in args], stdin=subprocess.DEVNULL,
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True, timeout=timeout, cwd=str(REPO))


def one_line(r, *needles):
    assert r.returncode == 2, (r.returncode, r.stdout, r.stderr)
    lines = r.stderr.splitlines()
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith("replay: ") and "Traceback" not in r.stderr
    for n in needles:
        assert n in lines[0], lines[0]


@pytest.fixture(scope="module")
def stream():
    return csim.stream(SIM_ARGS)


def write_rates_csv(path, s, drop=(), unit="radps", values=None):
    vals = s.rates64 if values is None else values
    scale = 1.0 if unit == "radps" else D
    with open(path, "w") as f:
        f.write("t_s,wx_%s,wy_%s,wz_%s\n" % (unit, unit, unit))
        for i in range(len(vals)):
            if i in drop:
                continue
            f.write("%.9f,%.17g,%.17g,%.17g\n" % (i / s.rate_hz, *(vals[i] * scale)))


def write_truth_csv(path, s):
    with open(path, "w") as f:
        f.write("sample_index,precession_rad,nutation_rad,spin_rad\n")
        for i in range(len(s.t)):
            f.write("%d,%.17g,%.17g,%.17g\n" % (
                i, 2 * math.pi * (s.precession_turns[i] + s.precession_frac[i]), s.nutation[i],
                2 * math.pi * (s.spin_turns[i] + s.spin_frac[i])))


def read_out(path):
    lines = path.read_text().splitlines()
    head = lines[0].split(",")
    return head, [ln.split(",") for ln in lines[1:]]


def test_csv_with_truth_gives_coneatt_sims_errors(tmp_path, stream):
    sim = require_binary(HOST_BUILD / "coneatt-sim")
    write_rates_csv(tmp_path / "g.csv", stream)
    write_truth_csv(tmp_path / "truth.csv", stream)
    r = replay(tmp_path / "g.csv", "-o", tmp_path / "a.csv", "--json", tmp_path / "a.json",
               "--plot", tmp_path / "a.png", "--truth", tmp_path / "truth.csv",
               "--initial-nutation-deg", "5")
    assert r.returncode == 0, r.stderr
    got = json.loads((tmp_path / "a.json").read_text())
    subprocess.run([str(sim)] + SIM_ARGS + ["--json", str(tmp_path / "s.json")], check=True,
                   stdout=subprocess.DEVNULL)
    ref = json.loads((tmp_path / "s.json").read_text())
    assert got["updates"] == ref["updates"] and got["samples"] == ref["samples"]
    for key in ("max_abs_err_deg", "max_signed_err_deg", "final_err_deg"):
        for ax in csim.AXES:
            # the same samples and library; only the error's last rounding differs
            assert got[key][ax] == pytest.approx(ref[key][ax], rel=1e-9, abs=1e-9), (key, ax)
    assert got["max_abs_err_time_s"] == ref["max_abs_err_time_s"]
    for key in ("max_attitude_err_deg", "max_roll_err_deg", "final_attitude_err_deg",
                "final_roll_err_deg"):
        assert got[key] == pytest.approx(ref[key], rel=1e-9, abs=1e-9), key
    assert got["max_roll_err_deg"] > 1.0
    assert got["roll_correction_deg"] == ref["roll_correction_deg"]
    assert got["gaps"]["lost_samples"] == 0 and got["gaps"]["gaps"] == 0
    assert (tmp_path / "a.png").stat().st_size > 10000
    head, rows = read_out(tmp_path / "a.csv")
    assert head[:6] == ["sample_index", "sequence", "t_s", "precession_deg", "nutation_deg",
                        "spin_deg"] and "err_spin_deg" in head
    assert len(rows) == ref["updates"] + 1               # + the initial attitude
    # outputs exist now: refused without --force, replaced with it
    one_line(replay(tmp_path / "g.csv", "-o", tmp_path / "a.csv"), "exists", "--force")
    assert replay(tmp_path / "g.csv", "-o", tmp_path / "a.csv", "--force").returncode == 0


def test_csv_gaps_reported_and_filled_as_the_firmware_does(tmp_path, stream):
    drop = {100, 101, 102, 700}
    write_rates_csv(tmp_path / "g.csv", stream, drop=drop, unit="dps")
    r = replay(tmp_path / "g.csv", "-o", tmp_path / "a.csv", "--json", tmp_path / "a.json")
    assert r.returncode == 0, r.stderr
    assert "3 missing before line 102: filled" in r.stdout
    assert "1 missing before line 699: filled" in r.stdout
    j = json.loads((tmp_path / "a.json").read_text())
    assert j["gaps"]["lost_samples"] == 4 and j["gaps"]["filled_samples"] == 4
    assert [g["missing"] for g in j["gaps"]["list"]] == [3, 1]
    assert j["samples"] == len(stream.t)
    # the same as the binding fed the samples with the gaps filled by hand (float32 lerp)
    keep = [i for i in range(len(stream.t)) if i not in drop]
    r32 = (stream.rates64[keep] * D).astype(np.float64) / D
    r32 = r32.astype(np.float32)
    filled = []
    prev = None
    for n, i in enumerate(keep):
        if prev is not None and i - prev > 1:
            a, b = filled[-1], r32[n]
            g = i - prev
            for k in range(1, g):
                t = np.float32(k) / np.float32(g)
                filled.append((a + (b - a) * t).astype(np.float32))
        filled.append(r32[n])
        prev = i
    c = coneatt.Coneatt("f32", sample_rate_hz=1000.0, correction="paper")
    att = c.update(np.array(filled))
    head, rows = read_out(tmp_path / "a.csv")
    assert float(rows[-1][head.index("spin_deg")]) == pytest.approx(att.spin[-1] * D,
                                                                    rel=1e-11)
    # a gap longer than --max-gap-fill is not filled, and believed only when 16 consecutive
    # samples continue it (issue 11 item 4): samples 103..117 are held (dropped), 118 confirms
    # it, so 100..117 (18) are missing before sample 118, i.e. CSV line 118 - 3 dropped + 2
    r = replay(tmp_path / "g.csv", "-o", tmp_path / "b.csv", "--max-gap-fill", "2")
    assert r.returncode == 0, r.stderr
    assert "18 missing before line 117: NOT filled" in r.stdout


def can_log(path, s, layout="fd", drop_frame=None, truth=True, bad_crc_frame=None):
    codec = cc.Codec()
    counts = np.rint(s.rates64 * D / 0.001).astype(int)
    w = cc.open_writer(str(path))
    t = [0.0]

    def put(m):
        m.timestamp = t[0]
        t[0] += 1e-4
        w.on_message_received(m)
    nut = int(round(math.radians(5) * 1e8))
    put(codec.frame("Command", {"CommandCode": 5, "Configure_SampleRateHz": 1000,
                                "Configure_RefNutation": nut, "Configure_OutputRateHz": 100,
                                "Configure_CorrectionMode": 1}))
    put(codec.frame("Command", {"CommandCode": 1, "Reset_InitialPrecession": 0,
                                "Reset_InitialNutation": nut, "Reset_InitialSpin": 0}))
    n = len(s.t)
    frame = 0
    for first in range(0, n, 5):
        ks = range(first, min(first + 5, n))
        if layout == "fd":
            msgs = [codec.frame("GyroFd", cc.gyro_fd_signals(
                first, [(int(counts[k, 0]), int(counts[k, 1]), int(counts[k, 2]), 0)
                        for k in ks]))]
        else:
            msgs = [codec.frame("GyroClassic", {"SequenceLow": k & 0xFF, "Axis": a,
                                                "Saturated": 0, "Fault": 0,
                                                ("RateX", "RateY", "RateZ")[a]:
                                                int(counts[k, a])})
                    for k in ks for a in range(3)]
        for m in msgs:
            if frame == bad_crc_frame:
                m.data[0] ^= 0xFF
            if frame != drop_frame:
                put(m)
            frame += 1
        if truth and first % 10 == 0:
            P = 2 * math.pi * (s.precession_turns[first] + s.precession_frac[first])
            S = 2 * math.pi * (s.spin_turns[first] + s.spin_frac[first])
            put(codec.frame("Truth", {"ScenarioId": 20, "SampleIndex": first,
                                      "Precession": int(round(P * 1e9)),
                                      "Nutation": int(round(s.nutation[first] * 1e8)),
                                      "Spin": int(round(S * 1e9))}))
    w.stop()
    return counts


@pytest.mark.parametrize("suffix", [".log", ".blf", ".asc"])
def test_can_logs_equal_the_csv_of_the_same_counts(tmp_path, stream, suffix):
    log = tmp_path / ("bus" + suffix)
    counts = can_log(log, stream, drop_frame=10)
    r = replay(log, "-o", tmp_path / "a.csv", "--json", tmp_path / "a.json")
    assert r.returncode == 0, r.stderr
    assert "5 missing before sample 55: filled" in r.stdout
    j = json.loads((tmp_path / "a.json").read_text())
    assert j["settings"]["correction"] == "paper" and j["settings"]["rate_hz"] == 1000.0
    assert j["settings"]["initial_nutation"] == pytest.approx(math.radians(5), rel=1e-7)
    assert j["gaps"]["filled_samples"] == 5
    # Truth frames scored: S20's corrected error ~ k*coning*T = 0.01 * 180 * 2 = 3.6 deg
    assert j["max_abs_err_deg"]["spin"] == pytest.approx(3.6, rel=0.05)
    # the same counts as a CSV in rad/s (the firmware's conversion) give the same attitudes
    radps = counts * (math.pi / 180000.0)
    write_rates_csv(tmp_path / "g.csv", stream, drop=set(range(50, 55)), values=radps)
    r2 = replay(tmp_path / "g.csv", "-o", tmp_path / "b.csv", "--initial-nutation-deg", "5",
                "--rate-hz", "1000")
    assert r2.returncode == 0, r2.stderr
    h1, a = read_out(tmp_path / "a.csv")
    h2, b = read_out(tmp_path / "b.csv")
    cols = ["sample_index", "precession_deg", "nutation_deg", "spin_deg"]
    assert [[x[h1.index(c)] for c in cols] for x in a] == \
        [[x[h2.index(c)] for c in cols] for x in b]


def test_classic_frames_equal_fd_frames(tmp_path, stream):
    can_log(tmp_path / "fd.log", stream)
    can_log(tmp_path / "cl.log", stream, layout="classic")
    for n in ("fd", "cl"):
        r = replay(tmp_path / ("%s.log" % n), "-o", tmp_path / ("%s.csv" % n))
        assert r.returncode == 0, r.stderr
    assert (tmp_path / "fd.csv").read_text() == (tmp_path / "cl.csv").read_text()


def test_bad_crc_frame_is_skipped_and_counted(tmp_path, stream):
    can_log(tmp_path / "c.log", stream, bad_crc_frame=20)
    r = replay(tmp_path / "c.log", "-o", tmp_path / "a.csv", "--json", tmp_path / "a.json")
    assert r.returncode == 0, r.stderr
    j = json.loads((tmp_path / "a.json").read_text())
    assert j["source"]["crc_errors"] == 1 and j["gaps"]["filled_samples"] == 5


# ---- bad input: one line, exit 2 --------------------------------------------------------------
def test_truncated_and_garbage_files(tmp_path, stream):
    write_rates_csv(tmp_path / "g.csv", stream)
    full = (tmp_path / "g.csv").read_bytes()
    (tmp_path / "cut.csv").write_bytes(full[:5000])
    last = full[:5000].decode().count("\n") + 1
    one_line(replay(tmp_path / "cut.csv", "-o", tmp_path / "o.csv"),
             "line %d" % last, "truncated")
    can_log(tmp_path / "bus.log", stream)
    can_log(tmp_path / "bus.blf", stream)
    can_log(tmp_path / "bus.asc", stream)
    for name in ("bus.log", "bus.blf", "bus.asc"):
        data = (tmp_path / name).read_bytes()
        cut = tmp_path / ("cut-" + name)
        cut.write_bytes(data[:len(data) // 2 + 7])
        one_line(replay(cut, "-o", tmp_path / "o.csv"))
    rng = np.random.default_rng(1)
    for name in ("junk.csv", "junk.log", "junk.blf", "junk.asc"):
        (tmp_path / name).write_bytes(rng.integers(0, 256, 3000, dtype=np.uint8).tobytes())
        one_line(replay(tmp_path / name, "-o", tmp_path / "o.csv"))
    (tmp_path / "text.log").write_text("hello\nworld\n")
    one_line(replay(tmp_path / "text.log", "-o", tmp_path / "o.csv"), "line 1", "candump")
    (tmp_path / "empty.csv").write_text("")
    one_line(replay(tmp_path / "empty.csv", "-o", tmp_path / "o.csv"), "empty")
    assert not (tmp_path / "o.csv").exists()


@pytest.mark.parametrize("body,needles", [
    ("t,wx,wy,wz\n0,1,2,3\n", ("line 1", "time unit")),
    ("t_s,wx_dps,wy_dps,wz_furlongs\n0,1,2,3\n", ("line 1", "wz_furlongs")),
    ("t_s,wx_dps,wy_dps,wz_dps\n0,1,2,3\n0.001,1,x2,3\n", ("line 3", "wy_dps", "x2")),
    ("t_s,wx_dps,wy_dps,wz_dps\n0,1,2,3\n0.001,1,2\n0.002,1,2,3\n", ("line 3", "3 columns")),
    ("t_s,wx_dps,wy_dps,wz_dps\n0,1,2,3\n0.001,nan,2,3\n", ("line 3", "not finite")),
    ("t_s,wx_dps,wy_dps,wz_dps\n0,1,2,3\n0.001,1,2,3\n0.0025,1,2,3\n0.003,1,2,3\n",
     ("line 4", "off the")),
    ("t_s,wx_dps,wy_dps,wz_dps,seq\n0,1,2,3,0\n0.001,1,2,3,-4\n", ("line 3", "seq")),
])
def test_bad_csv_rows_name_the_line(tmp_path, body, needles):
    (tmp_path / "b.csv").write_text(body)
    one_line(replay(tmp_path / "b.csv", "-o", tmp_path / "o.csv", "--rate-hz", "1000"),
             *needles)


def test_bad_options_and_missing_things(tmp_path, stream):
    write_rates_csv(tmp_path / "g.csv", stream)
    one_line(replay(tmp_path / "g.xyz", "-o", tmp_path / "o.csv"), "suffix")
    one_line(replay(tmp_path / "nope.csv", "-o", tmp_path / "o.csv"), "no such file")
    one_line(replay(tmp_path / "g.csv", "-o", tmp_path / "o.txt"), ".csv")
    one_line(replay(tmp_path / "g.csv", "-o", tmp_path / "o.csv", "--rate-hz", "-1"),
             "rate")
    one_line(replay(tmp_path / "g.csv"), "required")
    one_line(replay(tmp_path / "g.csv", "-o", tmp_path / "o.csv", "--truth",
                    tmp_path / "missing.csv"), "no such file")
    (tmp_path / "t.csv").write_text("sample_index,precession_deg,nutation_deg\n")
    one_line(replay(tmp_path / "g.csv", "-o", tmp_path / "o.csv", "--truth", tmp_path / "t.csv"),
             "truth needs 4 columns")
    one_line(replay(tmp_path / "g.csv", "-o", tmp_path / "nodir" / "o.csv"), "does not exist")
    can_log(tmp_path / "nogyro.log", stream)
    text = "\n".join(ln for ln in (tmp_path / "nogyro.log").read_text().splitlines()
                     if " 100##" not in ln) + "\n"
    (tmp_path / "nogyro.log").write_text(text)
    one_line(replay(tmp_path / "nogyro.log", "-o", tmp_path / "o.csv"), "no gyro samples")
    (tmp_path / "unknown.log").write_text("(0.000000) vcan0 123#DEADBEEF\n")
    one_line(replay(tmp_path / "unknown.log", "-o", tmp_path / "o.csv"), "unknown frame")
    (tmp_path / "short.log").write_text("(0.000000) vcan0 100##1DEAD\n")
    one_line(replay(tmp_path / "short.log", "-o", tmp_path / "o.csv"), "GyroFd", "length")
    r = replay("--help")
    assert r.returncode == 0 and "GyroClassic" in r.stdout and "--max-gap-fill" in r.stdout
