"""coneatt-sim --prefilter: the library's measurement pre-processing (coneatt_prefilter.h) in front
of the update. Its refusals of nonsense (one line, exit 2), its settings in the JSON, and what it
buys on two short envelope runs whose failure without it is large by construction: F5 (a 0.1 deg
tilt couples 175 deg/s of spin into a radial gyro whose coning signal is 16 deg/s) and F6 (a 500 Hz
gyro filter: 4.4 % of radial amplitude lost at 277 Hz).
"""
import json
import subprocess
import sys

import pytest

from conftest import HOST_BUILD, require_binary
from test_tools_cli import one_line_error

sys.dont_write_bytecode = True       # outputs go only under build/

SIM = HOST_BUILD / "coneatt-sim"


def sim(*args):
    return subprocess.run([str(SIM)] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True, timeout=120)


def roll(tmp_path, *args):
    out = tmp_path / ("run%d.json" % len(list(tmp_path.glob("run*.json"))))
    r = sim(*args, "--json", str(out))
    assert r.returncode == 0, r.stderr
    with open(str(out)) as f:
        return json.load(f)


@pytest.mark.parametrize("args,needle", [
    (["--prefilter", "maybe"], "--prefilter"),
    (["--assumed-bandwidth-hz", "500"], "fs/2"),
    (["--assumed-bandwidth-hz", "200"], "need --prefilter on"),
    (["--rest-bias-error-dps", "0.1"], "need --prefilter on"),
    (["--prefilter", "on", "--prefilter-warmup-s", "61"], "--prefilter-warmup-s"),
    (["--prefilter", "on", "--assumed-bandwidth-hz", "-2"], "--assumed-bandwidth-hz"),
])
def test_sim_prefilter_refuses_nonsense(args, needle):
    require_binary(SIM)
    one_line_error(sim(*args), "coneatt-sim", needle)


def test_sim_prefilter_settings_in_json(tmp_path):
    require_binary(SIM)
    d = roll(tmp_path, "--scenario", "F6", "--duration-s", "0.2", "--prefilter", "on",
             "--assumed-bandwidth-hz", "505", "--rest-bias-error-dps", "0.01",
             "--prefilter-warmup-s", "0.5")
    s = d["settings"]
    assert s["prefilter"] == "on" and s["assumed_bandwidth_hz"] == 505
    assert s["rest_bias_error_dps"] == 0.01 and s["prefilter_warmup_s"] == 0.5
    d = roll(tmp_path, "--scenario", "F6", "--duration-s", "0.2")
    assert d["settings"]["prefilter"] == "off"
    assert d["settings"]["assumed_bandwidth_hz"] == 500      # the model's own when not stated


def test_sim_prefilter_rescues_the_paper_mode(tmp_path):
    """2 s of F5 and F6 with the paper's correction: without the pre-processing the roll error is
    large (F5 measured 1.9e5 deg, F6 15 deg); with it the clean-sensor level (measured 1.9 and
    1.7 deg; F1, the same cone with clean sensors, 60 s: 2.2 deg)."""
    require_binary(SIM)
    for scenario, off_at_least in (("F5", 1.0e4), ("F6", 10.0)):
        off = roll(tmp_path, "--scenario", scenario, "--correction", "paper", "--duration-s", "2")
        on = roll(tmp_path, "--scenario", scenario, "--correction", "paper", "--duration-s", "2",
                  "--prefilter", "on")
        assert off["max_roll_err_deg"] > off_at_least, scenario
        assert on["max_roll_err_deg"] < 3.0, scenario
        assert on["status"]["non_ok"] == 0, scenario
