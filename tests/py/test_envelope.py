"""The flight envelope on the host (no CAN): a smoke run of tools/envelope (`make envelope` runs
the whole F1..F9 x modes x 3 seeds; here 2 short scenarios, 1 seed), its one-line errors, the
refusals of nonsense settings by coneatt-sim, and tools/score's frame-independent scores on a log
whose errors are known by construction.
"""
import json
import math
import re
import subprocess
import sys

import pytest

from conftest import HOST_BUILD, REPO, require_binary
from test_tools_cli import PY, attitude_truth_log, one_line_error, run

sys.dont_write_bytecode = True       # outputs go only under build/

SIM = HOST_BUILD / "coneatt-sim"


def help_modes():
    out = subprocess.run([str(SIM), "--help"], stdout=subprocess.PIPE, universal_newlines=True,
                         check=True, timeout=30).stdout
    return re.search(r"--correction\s+(\S+)", out).group(1).split("|")


def test_envelope_smoke(tmp_path):
    require_binary(SIM)
    r = run("envelope", "--scenarios", "F1", "F6", "--seeds", "1", "--duration-s", "2",
            "--out", tmp_path, timeout=300)
    assert r.returncode == 0, r.stderr
    modes = help_modes()
    assert "none" in modes and "paper" in modes
    rows = [l.split() for l in r.stdout.splitlines() if re.match(r"F\d ", l)]
    assert [(x[0], x[1]) for x in rows] == [(s, m) for s in ("F1", "F6") for m in modes]
    with open(str(tmp_path / "envelope.json")) as f:
        res = json.load(f)
    assert res["modes"] == modes and len(res["runs"]) == 2 * len(modes)
    table = {(t["scenario"], t["mode"]): t for t in res["table"]}
    # F1 (static cone, k_x = 1e-4): uncorrected the roll drifts k wx t = 1e-4 * 1e5 * 2 = 20 deg;
    # the paper's correction is made for this case and removes most of it
    assert table[("F1", "none")]["max_roll_err_deg"] == pytest.approx(20.0, rel=0.05)
    assert table[("F1", "none")]["ratio_to_none"] == 1.0
    assert table[("F1", "paper")]["max_roll_err_deg"] < 0.2 * table[("F1", "none")][
        "max_roll_err_deg"]
    for t in res["table"]:
        assert 0.0 <= t["max_attitude_err_deg"] <= 180.0
    with open(str(tmp_path / "envelope.png"), "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    for run_ in res["runs"]:
        assert (tmp_path / run_["json"]).is_file()


def test_envelope_bad_options(tmp_path):
    require_binary(SIM)
    one_line_error(run("envelope", "--scenarios", "F10", "--out", tmp_path), "envelope", "F10")
    one_line_error(run("envelope", "--modes", "sideways", "--out", tmp_path), "envelope",
                   "sideways")
    one_line_error(run("envelope", "--jobs", "0", "--out", tmp_path), "envelope")


@pytest.mark.parametrize("args,needle", [
    (["--bandwidth-hz", "600", "--rate-hz", "1000"], "fs/2"),
    (["--dynamic-start-s", "61"], "beyond the duration"),
    (["--ripple-hz", "300", "--ripple-deg", "0.1"], "fs/4"),
    (["--misalign-y-deg", "7"], "--misalign-y-deg"),
    (["--spin-dps", "200000"], "--spin-dps"),
    (["--axis-rate-dps", "2"], "--axis-rate-dps"),
])
def test_sim_refuses_nonsense(args, needle):
    require_binary(SIM)
    r = subprocess.run([str(SIM)] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True, timeout=60)
    one_line_error(r, "coneatt-sim", needle)


def test_score_attitude_and_roll_errors(tmp_path):
    """A spin-only error e (rad) is a rotation Rx(e) of the body: roll error e, attitude error
    |e| wrapped to [0, pi]. e ramps to 3 pi (540 deg): the roll error is followed past 180 deg."""
    n = 60
    errs = [(0.0, 0.0, 3.0 * math.pi * i / (n - 1)) for i in range(n)]
    path = tmp_path / "r.log"
    attitude_truth_log(path, errs)
    out = tmp_path / "r.json"
    r = run("score", path, "--json", out)
    assert r.returncode == 0, r.stderr
    assert "roll error" in r.stdout
    with open(str(out)) as f:
        res = json.load(f)
    tol = 1e-6
    assert res["final_roll_err_deg"] == pytest.approx(540.0, abs=tol)
    assert res["max_roll_err_deg"] == pytest.approx(540.0, abs=tol)
    assert res["final_attitude_err_deg"] == pytest.approx(180.0, abs=tol)
    assert res["max_attitude_err_deg"] == pytest.approx(180.0, abs=1e-3)
    # a precession error with the spin error equal to it is a rotation about the cone axis (the
    # inertial x axis), 5 deg from body x: the attitude error is that angle
    errs = [(1e-3 * i, 0.0, 1e-3 * i) for i in range(n)]
    attitude_truth_log(path, errs)
    r = run("score", path, "--json", out, "--force")      # replaces the first result
    assert r.returncode == 0, r.stderr
    with open(str(out)) as f:
        res = json.load(f)
    assert res["final_attitude_err_deg"] == pytest.approx(math.degrees(59e-3), rel=1e-6)
    assert abs(res["final_roll_err_deg"]) == pytest.approx(math.degrees(59e-3), rel=0.01)
