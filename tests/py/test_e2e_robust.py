"""End to end over a real SocketCAN bus in the robust correction mode (issue 17): scenario F2
(nutation damping 5 -> 2 deg, coning 180 -> 120 deg/s, k_x = 1e-4, 100,000 deg/s at 20 kHz), cut
to DURATION_S of simulated time to keep the test short, through
`tools/sim_over_can --correction robust` (coneatt-fw, coneatt-gyrosim and tools/log in one
tools/vcan-vm guest; tools/score on the host). Bounded by BUS_TIMEOUT_S, not timed (no timed
tests): measured 55 s at a load average of 3-4 (guest: logger ready after 17 s, the stream 4.3 s,
the logger drained 13 s later), 141-148 s at a load average of 15-18 from other sessions (then
with tools/inject's Python start-up in the guest as well); the issue's 90 s holds on a quiet
machine only. Measured (2026-12-17): max roll 1.80059 deg over CAN, 1.80075 in-process, 1.80059
in-process with the bus-rounded rates, 29.80 uncorrected.

Asserted: the bus run's max roll error is within 0.05 deg of the in-process coneatt-sim run of the
same scenario and mode (both the run as is and the one fed the bus-rounded rates), the firmware
ran in mode 2 and published a RobustStatus frame after its Status frames, every RobustStatus
frame decodes through the DBC with a good E2E CRC, and the correction bought what it should: the
same samples uncorrected are more than 10x worse (measured 16x over these 3 s: the roll error
gathered before the first static estimate is committed, ~1.8 deg, weighs more in a short run;
48x over 10 s in `make sim`; the 60 s goal of 30x is make envelope's).
"""
import json
import os
import subprocess

import pytest

from conftest import HOST_BUILD, REPO, require_binary
from test_fw_vcan_smoke import fresh_vm_workdir

import sys
sys.dont_write_bytecode = True       # outputs go only under build/
sys.path.insert(0, str(REPO / "tools"))
import coneatt_can as cc  # noqa: E402

WORK = (REPO / os.environ.get("TEST_WORKDIR", "build/test") / "e2e_robust").resolve()
DURATION_S = 3.0          # of F2's 60 s: 60,001 samples, 12,001 GyroFd frames
BUS_TIMEOUT_S = 360       # the sim_over_can bound of the bus run (boot included)
TOLERANCE_DEG = 0.05      # issue 17: over vcan within 0.05 deg of the in-process run


@pytest.fixture(scope="module")
def run():
    for prog in ("coneatt-fw", "coneatt-gyrosim", "coneatt-sim"):
        require_binary(HOST_BUILD / prog)
    fresh_vm_workdir(WORK)
    p = subprocess.run([sys.executable,
                        str(REPO / "tools" / "sim_over_can"), "--scenario", "F2",
                        "--correction", "robust", "--duration-s", "%g" % DURATION_S,
                        "--out", str(WORK), "--timeout", str(BUS_TIMEOUT_S)],
                       cwd=str(REPO), stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, universal_newlines=True,
                       timeout=BUS_TIMEOUT_S + 120)
    assert p.returncode == 0, (p.stdout[-2000:], p.stderr[-3000:])

    def load(suffix):
        with open(str(WORK / ("F2" + suffix))) as f:
            return json.load(f)
    return {"bus": load(".json"), "sim": load(".sim.json"), "rounded": load(".sim-rounded.json"),
            "none": load(".sim-none.json"), "stdout": p.stdout,
            "log": cc.read_log(str(WORK / "F2.log"))}


def test_bus_run_scores_within_tolerance_of_the_in_process_run(run):
    bus, sim, rounded = run["bus"], run["sim"], run["rounded"]
    assert bus["status"]["run"] == "ok"
    assert sim["settings"]["correction"] == "robust"
    assert sim["settings"]["prefilter"] == "off"      # the firmware has no prefilter
    assert bus["settings"]["correction"] == "robust"  # from the CONFIGURE on the bus
    for ref in (sim, rounded):
        assert abs(bus["max_roll_err_deg"] - ref["max_roll_err_deg"]) <= TOLERANCE_DEG, \
            (bus["max_roll_err_deg"], ref["max_roll_err_deg"])
        assert abs(bus["final_roll_err_deg"] - ref["final_roll_err_deg"]) <= TOLERANCE_DEG
    # nothing lost on the way: every sample processed
    assert bus["bus"]["samples_missing_on_bus"] == 0
    assert bus["bus"]["firmware_status"]["LostSamples"] == 0


def test_the_correction_buys_what_it_should(run):
    bus, none = run["bus"], run["none"]
    assert none["settings"]["correction"] == "none"
    # uncorrected F2: k * wx * t = 1e-4 * 100,000 deg/s * 3 s = 30 deg of roll
    assert none["max_roll_err_deg"] == pytest.approx(30.0, rel=0.05)
    assert bus["max_roll_err_deg"] * 10.0 < none["max_roll_err_deg"], \
        (bus["max_roll_err_deg"], none["max_roll_err_deg"])
    assert "what the correction buys" in run["stdout"]


def test_firmware_publishes_robust_status(run):
    codec = cc.Codec()
    status = [m for m in run["log"] if m.arbitration_id == cc.ID_STATUS]
    robust = [m for m in run["log"] if m.arbitration_id == cc.ID_ROBUST_STATUS]
    assert status and robust
    # one RobustStatus after each Status sent while the mode in use was ROBUST (the handshake's
    # answers before CONFIGURE took effect are in paper mode, the firmware's default)
    in_robust = [m for m in status if int(codec.decode(m).signals["CorrectionMode"]) == 2]
    assert len(robust) == len(in_robust)
    last = None
    for m in robust:
        assert cc.e2e_check(m.arbitration_id, bytes(m.data)), bytes(m.data).hex()
        d = codec.decode(m).signals
        assert 0 <= int(d["Gate"]) <= 3 and 0 <= int(d["Source"]) <= 3
        last = d
    # by the end the estimator has fed an estimate back: k_x = 1e-4 within 20 %
    assert int(last["Source"]) != 0
    assert float(last["KApplied"]) == pytest.approx(1e-4, rel=0.2)
