"""Careless users (issue 11, items 8-11): nothing a user has is lost, every bad value is one line
and exit 2 before any long work starts, one rule for repeated flags, decimal numbers only.

Failures in the middle of a write are made real with RLIMIT_FSIZE (the kernel refuses writes past
a size with EFBIG, as a full disk refuses them with ENOSPC): the old file must be left as it was.
The python-can `virtual` interface gives tools/log a bus that opens on a kernel without CAN.
"""
import importlib.machinery
import importlib.util
import json
import os
import resource
import signal
import subprocess
import sys

import pytest

from conftest import HOST_BUILD, REPO

sys.dont_write_bytecode = True
sys.path.insert(0, str(REPO / "tools"))
import coneatt_can as cc  # noqa: E402
from test_tools_cli import PY, IFACE, attitude_truth_log, one_line_error, run  # noqa: E402

SIM = HOST_BUILD / "coneatt-sim"
PRECIOUS = "precious user data\n"


def limited(max_bytes):
    """preexec_fn: writes beyond max_bytes fail with EFBIG (SIGXFSZ ignored)."""
    def f():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (max_bytes, max_bytes))
    return f


def run_limited(argv, max_bytes, timeout=120):
    return subprocess.run([str(a) for a in argv], cwd=str(REPO), stdin=subprocess.DEVNULL,
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True, timeout=timeout,
                          preexec_fn=limited(max_bytes))


def tool_argv(tool, *args):
    return [PY, str(REPO / "tools" / tool)] + [str(a) for a in args]


def precious(path):
    path.write_text(PRECIOUS)
    return path


def intact(path):
    assert path.read_text() == PRECIOUS
    leftovers = [p.name for p in path.parent.iterdir() if ".tmp" in p.name]
    assert not leftovers, leftovers


def load_tool(name):
    loader = importlib.machinery.SourceFileLoader("tool_" + name, str(REPO / "tools" / name))
    spec = importlib.util.spec_from_loader(loader.name, loader)
    mod = importlib.util.module_from_spec(spec)
    loader.exec_module(mod)
    return mod


def rates_csv(path, rows=20, fs=1000.0, extra=""):
    with open(str(path), "w") as f:
        f.write("t_s,wx_dps,wy_dps,wz_dps\n")
        for k in range(rows):
            f.write("%r,1,2,3\n" % (k / fs))
        f.write(extra)
    return path


# ---- item 8: no user file lost -----------------------------------------------------------------
def test_log_keeps_the_file_when_the_bus_cannot_open(tmp_path):
    out = precious(tmp_path / "important.log")
    r = run("log", "-o", out, "-c", IFACE, "--force")
    one_line_error(r, "log", "cannot open CAN interface")
    intact(out)


@pytest.mark.parametrize("case", ["log", "score", "plot", "inject"])
def test_existing_output_refused_without_force(tmp_path, case):
    src = tmp_path / "a.log"
    attitude_truth_log(src, [(0, 0, 0)] * 3)
    out = {"log": tmp_path / "o.log", "score": tmp_path / "o.json", "plot": tmp_path / "o.png",
           "inject": tmp_path / "o.log"}[case]
    args = {"log": ("log", "-o", out, "-i", "virtual", "-c", "t", "--duration", "0.2"),
            "score": ("score", src, "--json", out),
            "plot": ("plot", src, "-o", out),
            "inject": ("inject", "--csv", rates_csv(tmp_path / "r.csv"), "--output", out)}[case]
    precious(out)
    one_line_error(run(*args), case, "exists", "--force")
    intact(out)
    r = run(*(args + ("--force",)))
    assert r.returncode == 0, r.stderr
    assert out.read_text(errors="replace") != PRECIOUS


def test_failed_writes_leave_the_old_file(tmp_path):
    """A write that fails half way (EFBIG here, ENOSPC on a full disk) keeps the old file."""
    src = tmp_path / "a.log"
    attitude_truth_log(src, [(1e-4 * i, 0, 0) for i in range(40)])
    csv = rates_csv(tmp_path / "r.csv", rows=3000)
    cases = [("score", [src, "--json"], "o.json", 600),
             ("plot", [src, "-o"], "o.png", 4000),
             ("inject", ["--csv", csv, "--output"], "o.log", 4000)]
    for tool, args, name, limit in cases:
        out = precious(tmp_path / name)
        r = run_limited(tool_argv(tool, *(args + [out, "--force"])), limit)
        assert r.returncode != 0, (tool, r.stderr)
        assert len(r.stderr.splitlines()) == 1 and r.stderr.startswith(tool + ": "), r.stderr
        intact(out)


def test_coneatt_sim_outputs_atomic_and_checked_first(tmp_path):
    if not SIM.is_file():
        pytest.skip("coneatt-sim not built")
    j, c = precious(tmp_path / "r.json"), precious(tmp_path / "r.csv")
    base = [SIM, "--scenario", "S1", "--duration-s", "2"]
    r = subprocess.run([str(a) for a in base + ["--json", j]], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, universal_newlines=True, timeout=60)
    assert r.returncode == 2 and "exists" in r.stderr and r.stdout == "", r.stderr
    intact(j)
    for args in (["--json", j, "--csv", c], ["--csv", c]):
        r = run_limited(base + args + ["--force", "yes"], 700)
        assert r.returncode == 1 and len(r.stderr.splitlines()) == 1, r.stderr
        assert "File too large" in r.stderr, r.stderr          # the reason, not just "error"
        intact(j)
        intact(c)
    # an unwritable place is found before the run (no summary printed), with its reason
    r = subprocess.run([str(SIM), "--scenario", "S1", "--json", str(tmp_path / "no" / "x.json")],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True,
                       timeout=60)
    assert r.returncode == 2 and r.stdout == "", (r.stdout, r.stderr)
    assert "No such file or directory" in r.stderr, r.stderr
    # --json and --csv naming one file
    r = subprocess.run([str(SIM), "--scenario", "S1", "--json", str(tmp_path / "same"),
                        "--csv", str(tmp_path / "." / "same")],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True,
                       timeout=60)
    assert r.returncode == 2 and "same file" in r.stderr, r.stderr
    r = subprocess.run([str(a) for a in base + ["--json", j, "--csv", c, "--force", "yes"]],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True,
                       timeout=60)
    assert r.returncode == 0, r.stderr
    assert json.loads(j.read_text())["scenario"] == "S1"
    assert c.read_text().startswith("t_s,")


# ---- item 9: sim_over_can keeps the old results, runs do not share files -------------------------
def test_sim_over_can_keeps_results_and_stages_each_run(tmp_path):
    soc = load_tool("sim_over_can")
    old = precious(tmp_path / "S1.json")
    r = run("sim_over_can", "--scenario", "S1", "--out", tmp_path, "--output-rate", "-5",
            timeout=30)
    one_line_error(r, "sim_over_can", "--output-rate")
    intact(old)
    # two runs stage into two directories; results are installed together, under a lock
    a, b = soc.Staging(str(tmp_path), "S1"), soc.Staging(str(tmp_path), "S1")
    assert a.dir != b.dir and os.path.isdir(a.dir) and os.path.isdir(b.dir)
    with open(a.path(".json"), "w") as f:
        f.write("{}\n")
    b.discard()
    intact(old)
    a.install(force=True)
    assert old.read_text() == "{}\n" and not os.path.exists(a.dir) and not os.path.exists(b.dir)


def test_sim_over_can_refuses_bad_out_and_values_before_any_vm(tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    afile = precious(tmp_path / "file")
    for out, needle in ((afile, "not a directory"), ("/proc/self/xyz", "cannot"),
                        (ro, "not writable")):
        if out is ro and os.geteuid() == 0:
            continue                                   # root writes anywhere
        one_line_error(run("sim_over_can", "--out", out, timeout=30), "sim_over_can", needle)
    for flag, value in (("--rate-hz", "1000.5"), ("--rate-hz", "nan"), ("--duration-s", "inf"),
                        ("--duration-s", "-1"), ("--output-rate", "-5"),
                        ("--output-rate", "10001"), ("--truth-rate", "0x10"),
                        ("--timeout", "0")):
        one_line_error(run("sim_over_can", flag, value, "--out", tmp_path / "o", timeout=30),
                       "sim_over_can", flag)
    assert not (tmp_path / "o").exists()
    intact(afile)


def test_make_sim_validates_variables_before_any_guest():
    """Each bad make variable is refused in seconds (before the in-process run and any VM)."""
    env = {k: v for k, v in os.environ.items() if not k.startswith(("MAKE", "MFLAGS"))}
    for var, needle in (("OUTPUT_RATE=-5", "--output-rate"), ("RATE=1000.5", "--rate-hz"),
                        ("DURATION=0", "--duration-s"), ("REALTIME=maybe", "REALTIME"),
                        ("SCENARIO=S99", "S99"), ("CORRECTION=bogus", "--correction")):
        r = subprocess.run(["make", "-s", "--no-print-directory", "sim-can", var],
                           cwd=str(REPO), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True, timeout=90, env=env)
        assert r.returncode != 0, (var, r.stdout[-500:])
        assert needle in r.stderr and "vcan-vm" not in r.stdout + r.stderr, (var, r.stderr)


# ---- item 10: log --------------------------------------------------------------------------------
def test_log_blf_ends_cleanly(tmp_path):
    out = tmp_path / "x.blf"
    r = run("log", "-o", out, "-i", "virtual", "-c", "t", "--duration", "0.3")
    assert r.returncode == 0, r.stderr
    assert len(r.stderr.splitlines()) == 1 and "Traceback" not in r.stderr, r.stderr
    assert cc.read_log(str(out)) == []


def test_log_checks_end_of_run_frames_before_acting():
    import can
    log = load_tool("log")
    codec = cc.Codec()
    w = log.EndWatcher()
    good = codec.frame("EndOfRun", {"Reason": 0, "SamplesSent": 5})
    bad_crc = can.Message(arbitration_id=0x3F0, is_extended_id=False,
                          data=bytes([good.data[0] ^ 1]) + bytes(good.data[1:]))
    short = can.Message(arbitration_id=0x3F0, is_extended_id=False, data=b"\x00")
    fd = can.Message(arbitration_id=0x3F0, is_extended_id=False, is_fd=True,
                     data=bytes(good.data) + bytes(4))
    for m in (bad_crc, short, fd):
        w.on_message_received(m)
        assert w.end_seen_at is None, m
    w.on_message_received(good)
    assert w.end_seen_at is not None


# ---- item 11: every value checked, one line, exit 2 -----------------------------------------------
def test_plot_rate_zero_and_dollar_signs(tmp_path):
    src = tmp_path / "a$b.log"
    attitude_truth_log(src, [(1e-4 * i, 0, 0) for i in range(10)])
    one_line_error(run("plot", src, "-o", tmp_path / "p.png", "--rate-hz", "0"), "plot",
                   "--rate-hz")
    for title in ("cost $5 and $6", "a $\\frac$ b"):
        png = tmp_path / "p$.png"
        r = run("plot", src, "-o", png, "--title", title, "--force")
        assert r.returncode == 0, r.stderr
        assert png.read_bytes()[:4] == b"\x89PNG"
    r = run("plot", src, "-o", tmp_path / "q.png")            # default title has the $ name
    assert r.returncode == 0, r.stderr


def test_score_settings_with_a_string_rate(tmp_path):
    src = tmp_path / "a.log"
    attitude_truth_log(src, [(0, 0, 0)] * 3)
    ref = tmp_path / "ref.json"
    ref.write_text(json.dumps({"scenario": "S1", "settings": {"rate_hz": "fast"}}))
    one_line_error(run("score", src, "--settings-from", ref), "score", "rate_hz")


def test_inject_csv_hostile_inputs(tmp_path):
    binary = tmp_path / "b.csv"
    binary.write_bytes(bytes(range(256)) * 8)
    one_line_error(run("inject", "--csv", binary, "--output", tmp_path / "o.log"), "inject",
                   str(binary))
    nul = tmp_path / "n.csv"
    nul.write_bytes(b"t_s,wx_dps,wy_dps,wz_dps\n0,1,2\x00,3\n")
    one_line_error(run("inject", "--csv", nul, "--output", tmp_path / "o.log"), "inject")
    for bad in ("nan", "inf", "-inf", "NaN"):
        src = rates_csv(tmp_path / "r.csv", rows=10, extra="0.01,%s,0,0\n" % bad)
        one_line_error(run("inject", "--csv", src, "--output", tmp_path / "o.log"), "inject",
                       "line 12", "not finite")
    gap = tmp_path / "g.csv"
    gap.write_text("t_s,wx_dps,wy_dps,wz_dps\n" + "".join(
        "%r,1,2,3\n" % t for t in [k / 1000.0 for k in range(10)] + [0.5 + k / 1000.0
                                                                      for k in range(10)]))
    one_line_error(run("inject", "--csv", gap, "--output", tmp_path / "o.log"), "inject",
                   "gap", "line 12")
    assert not (tmp_path / "o.log").exists()
    src = rates_csv(tmp_path / "r.csv")
    one_line_error(run("inject", "--csv", src, "--configure", "--nutation0-deg", "nan",
                       "--output", tmp_path / "o.log"), "inject", "--nutation0-deg")
    one_line_error(run("inject", "--csv", src, "-c", IFACE, "--ready-file",
                       tmp_path / "no" / "ready"), "inject", "--ready-file")
    one_line_error(run("inject", "--replay", tmp_path / "x.log", "--output",
                       tmp_path / "o.log"), "inject", "--output")


def test_log_ready_file_in_a_missing_directory(tmp_path):
    r = run("log", "-o", tmp_path / "x.log", "-i", "virtual", "-c", "t", "--duration", "0.2",
            "--ready-file", tmp_path / "no" / "ready")
    one_line_error(r, "log", "--ready-file")
    assert not (tmp_path / "x.log").exists()


@pytest.mark.parametrize("tool,args", [
    ("log", ["-o", "x.log", "--duration", "1", "--duration", "2"]),
    ("score", ["a.log", "-q", "-q"]),
    ("plot", ["a.log", "-o", "a.png", "-o", "b.png"]),
    ("monitor", ["--once", "1", "--once", "2"]),
    ("inject", ["--csv", "a.csv", "--rate-hz", "1000", "--rate-hz", "2000"]),
    ("sim_over_can", ["--scenario", "S1", "--scenario", "S2"]),
])
def test_repeated_flags_refused_everywhere(tool, args):
    one_line_error(run(tool, *args), tool, "given twice")


@pytest.mark.parametrize("tool,flag,value,extra", [
    ("log", "--duration", "nan", ["-o", "x.log"]),
    ("log", "--idle", "inf", ["-o", "x.log"]),
    ("log", "--linger", "-1", ["-o", "x.log"]),
    ("log", "--drain", "0x10", ["-o", "x.log"]),
    ("log", "--rcvbuf", "-5", ["-o", "x.log"]),
    ("monitor", "--refresh", "0", []),
    ("monitor", "--timeout", "nan", []),
    ("monitor", "--once", "1e3", []),
    ("score", "--rate-hz", "inf", ["a.log"]),
    ("score", "--rate-hz", "1_000", ["a.log"]),
    ("plot", "--rate-hz", "-1000", ["a.log", "-o", "a.png"]),
    ("inject", "--give-up", "-1", ["--csv", "a.csv"]),
    ("inject", "--ack-timeout", "nan", ["--replay", "a.log"]),
    ("inject", "--first-sequence", "-1", ["--csv", "a.csv"]),
    ("inject", "--output-rate", "-5", ["--csv", "a.csv"]),
    ("inject", "--precession0-deg", "inf", ["--csv", "a.csv"]),
    ("inject", "--rate-hz", "0x1p10", ["--csv", "a.csv"]),
    ("sim_over_can", "--rate-hz", "infinity", []),
])
def test_numeric_options_checked(tool, flag, value, extra):
    one_line_error(run(tool, *(extra + [flag, value])), tool, flag)


def test_argparse_usage_errors_are_one_line():
    for tool, args in (("inject", []), ("log", []), ("score", []), ("plot", ["x.log"]),
                       ("inject", ["--csv", "a", "--replay", "b"]), ("monitor", ["--bogus"]),
                       ("sim_over_can", ["--bogus"])):
        one_line_error(run(tool, *args), tool)
