"""Smoke test of the host firmware over a real SocketCAN bus: coneatt-fw + coneatt-gyrosim (+ a
small raw-socket logger) in ONE tools/vcan-vm guest on vcan0 (each guest is its own bus).

Checks: the handshake (CONFIGURE + RESET acknowledged), every gyro sample processed, deliberately
dropped samples (--drop-every) detected, counted and filled, end-of-run shutdown with counters,
every logged frame's AUTOSAR E2E Profile 5 CRC (cantools), attitude vs truth at matching sample
indices, the classic-CAN gyro layout, and the one-line error for a missing interface.

The full end-to-end suite is a later issue; this only proves the pieces talk to each other.
Skipped, with the reason, when tools/vcan-vm or the host programs are missing or the VM cannot run.
"""

import math
import os
import re
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from conftest import HOST_BUILD, REPO, require_binary

VCAN_VM = REPO / "tools" / "vcan-vm"
WORK = (REPO / os.environ.get("TEST_WORKDIR", "build/test") / "fw_vcan_smoke").resolve()
FW = HOST_BUILD / "coneatt-fw"
GYROSIM = HOST_BUILD / "coneatt-gyrosim"

ONE_LINE_CAN_ERROR = re.compile(
    r"^coneatt-(fw|gyrosim): cannot open CAN interface (\S+): (.+)\n$")

# Logger for the guest: stdlib only (the guest has no venv; `import can` costs seconds there).
LOGGER = textwrap.dedent(r'''
    import socket, struct, sys, time
    out_path, ready_path = sys.argv[1], sys.argv[2]
    s = socket.socket(socket.AF_CAN, socket.SOCK_RAW, socket.CAN_RAW)
    s.setsockopt(socket.SOL_CAN_RAW, socket.CAN_RAW_FD_FRAMES, 1)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 8 << 20)
    ids = (0x200, 0x300, 0x380, 0x3F0)          # Attitude, Status, Truth, EndOfRun
    s.setsockopt(socket.SOL_CAN_RAW, socket.CAN_RAW_FILTER,
                 b"".join(struct.pack("=II", i, 0x7FF) for i in ids))
    s.bind(("vcan0",))
    s.settimeout(1.0)
    open(ready_path, "w").close()
    deadline = time.monotonic() + 120
    with open(out_path, "w") as out:
        final_status_after = None
        while time.monotonic() < deadline:
            try:
                frame = s.recv(72)
            except socket.timeout:
                if final_status_after is not None:
                    break
                continue
            can_id, length = struct.unpack_from("=IB", frame)
            data = frame[8:8 + length]
            out.write("%03X %d %s\n" % (can_id & 0x7FF, 1 if len(frame) == 72 else 0, data.hex()))
            if can_id == 0x200 and length == 32 and data[28] & 0x20:
                final_status_after = True         # FlagFinal seen; its Status follows
            elif can_id == 0x300 and final_status_after:
                break
''')


def vm_available():
    if not VCAN_VM.is_file():
        return "tools/vcan-vm does not exist"
    r = subprocess.run([sys.executable, str(VCAN_VM), "--setup"], cwd=str(REPO),
                       stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True, timeout=1800)
    if r.returncode != 0:
        return "tools/vcan-vm --setup failed: %s" % r.stderr.strip().splitlines()[-1:]
    return None



def fresh_vm_workdir(work):
    """Skips the calling test when the vcan VM cannot run (the reason from vm_available), else
    makes `work` an empty directory for the guest's files (the previous run's are removed)."""
    reason = vm_available()
    if reason:
        pytest.skip(reason)
    if work.exists():
        shutil.rmtree(str(work))
    work.mkdir(parents=True)

def run_fw_and_gyrosim(tag, gyrosim_args):
    """One guest: a missing-interface probe, then logger + firmware + simulator on vcan0."""
    require_binary(FW)
    require_binary(GYROSIM)
    reason = vm_available()
    if reason:
        pytest.skip(reason)
    work = WORK / tag
    if work.exists():
        shutil.rmtree(str(work))
    work.mkdir(parents=True)
    (work / "logger.py").write_text(LOGGER)
    python = os.path.realpath(sys.executable)   # the real interpreter, stdlib only in the guest
    script = textwrap.dedent('''
        set -u
        W={work}
        {fw} --can vcan9 >$W/missing.out 2>$W/missing.err; echo $? >$W/missing.rc
        {py} $W/logger.py $W/frames.txt $W/logger.ready 2>$W/logger.err & LOG=$!
        i=0; while [ ! -e $W/logger.ready ] && [ $i -lt 300 ]; do sleep 0.1; i=$((i+1)); done
        {fw} --can vcan0 >$W/fw.out 2>$W/fw.err & FW=$!
        i=0; while ! grep -q running $W/fw.out 2>/dev/null && [ $i -lt 300 ]; do sleep 0.1; i=$((i+1)); done
        (sleep 90; kill $FW 2>/dev/null) & WATCH=$!
        {gs} --can vcan0 {gsargs} >$W/gs.out 2>$W/gs.err; echo $? >$W/gs.rc
        wait $FW; echo $? >$W/fw.rc
        kill $WATCH 2>/dev/null
        wait $LOG; echo $? >$W/logger.rc
        {fw} --can vcan0 >$W/sig.out 2>$W/sig.err & FW=$!
        i=0; while ! grep -q running $W/sig.out 2>/dev/null && [ $i -lt 300 ]; do sleep 0.1; i=$((i+1)); done
        kill -TERM $FW; wait $FW; echo $? >$W/sig.rc
    ''').format(work=work, fw=FW, gs=GYROSIM, py=python, gsargs=" ".join(gyrosim_args))
    r = subprocess.run([sys.executable, str(VCAN_VM), "--timeout", "300", "--", "sh", "-c", script],
                       cwd=str(REPO), stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, universal_newlines=True, timeout=400)
    assert r.returncode == 0, r.stdout + r.stderr
    return work


def read(work, name):
    return (work / name).read_text()


def counters(text, prefix):
    m = re.search(r"^%s (.*)$" % re.escape(prefix), text, re.M)
    assert m, text
    return {k: int(v) for k, v in re.findall(r"(\w+)=(\d+)", m.group(1))}


def decoded_frames(work, dbc):
    from cantools.autosar.end_to_end import check_profile5_crc
    frames = []
    for line in read(work, "frames.txt").splitlines():
        fid, fd, hexdata = line.split()
        data = bytes.fromhex(hexdata)
        msg = dbc.get_message_by_frame_id(int(fid, 16))
        assert check_profile5_crc(data, 0xC000 | msg.frame_id), line
        frames.append((msg.name, msg.decode(data, decode_choices=False)))
    return frames


def check_attitude_against_truth(frames, tolerance_deg):
    truth = {f["SampleIndex"]: f for name, f in frames if name == "Truth"}
    att = [f for name, f in frames if name == "Attitude"]
    assert len(att) >= 10 and len(truth) >= 10
    matched = 0
    for a in att:
        t = truth.get(a["SampleIndex"])
        if t is None:
            continue
        matched += 1
        for s in ("Precession", "Nutation", "Spin"):
            err = math.degrees(a[s] - t[s])
            assert abs(err) < tolerance_deg, (s, a["SampleIndex"], err)
    assert matched >= 10
    assert att[-1]["FlagFinal"] == 1
    return att


def test_help_and_missing_interface_on_this_host():
    for prog in (require_binary(FW), require_binary(GYROSIM)):
        r = subprocess.run([str(prog), "--help"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True, timeout=30)
        assert r.returncode == 0 and "--can IFACE" in r.stdout and r.stderr == ""
        r = subprocess.run([str(prog), "--can", "nosuchcan0"], stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, universal_newlines=True, timeout=30)
        assert r.returncode == 2, r.stderr
        m = ONE_LINE_CAN_ERROR.match(r.stderr)
        assert m and m.group(2) == "nosuchcan0", r.stderr
        # a kernel without CAN (this project's machines) or one without that interface
        assert ("kernel without CAN? try tools/vcan-vm" in r.stderr or
                "no such interface" in r.stderr), r.stderr
        r = subprocess.run([str(prog)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True, timeout=30)
        assert r.returncode == 2 and "--can IFACE is required" in r.stderr


def test_fd_stream_with_dropped_samples(dbc):
    duration_s, fs, drop_every = 2, 1000, 50
    work = run_fw_and_gyrosim("fd", ["--scenario", "S1", "--duration-s", str(duration_s),
                                     "--fast", "--drop-every", str(drop_every)])
    samples = duration_s * fs + 1
    dropped = samples // drop_every
    # interface missing inside the guest: one line, exit 2
    assert read(work, "missing.rc").strip() == "2"
    assert read(work, "missing.err") == ("coneatt-fw: cannot open CAN interface vcan9: no such "
                                         "interface (e.g. ip link add dev vcan0 type vcan; "
                                         "ip link set vcan0 mtu 72 up)\n")
    assert read(work, "gs.rc").strip() == "0", read(work, "gs.err")
    assert read(work, "fw.rc").strip() == "0", read(work, "fw.err")
    # SIGTERM: clean exit with counters
    assert read(work, "sig.rc").strip() == "0", read(work, "sig.err")
    assert "coneatt-fw: stopped (signal)" in read(work, "sig.out")
    assert counters(read(work, "sig.out"), "coneatt-fw: counters")["samplesReceived"] == 0
    gs = counters(read(work, "gs.out"), "coneatt-gyrosim: done:")
    assert gs["sent"] == samples - dropped and gs["dropped"] == dropped
    fw_out = read(work, "fw.out")
    assert "coneatt-fw: stopped (end of run)" in fw_out
    c = counters(fw_out, "coneatt-fw: counters")
    assert c["samplesReceived"] == samples - dropped
    assert c["lostSamples"] == dropped
    assert c["substitutedSamples"] == dropped
    assert c["samplesProcessed"] == samples
    assert c["commandsAccepted"] == 2 and c["commandsRejected"] == 0
    for k in ("duplicateSamples", "outOfOrderSamples", "libraryErrors", "crcErrors",
              "frameErrors", "txErrors", "largeGaps"):
        assert c[k] == 0, (k, c)
    link = counters(fw_out, "coneatt-fw: gyro-link")
    assert link["crcErrors"] == 0 and link["overruns"] == 0
    frames = decoded_frames(work, dbc)
    att = check_attitude_against_truth(frames, tolerance_deg=0.05)
    assert any(a["FlagGapFilled"] for a in att)
    status = [f for name, f in frames if name == "Status"][-1]
    assert status["LostSamples"] == dropped and status["SamplesProcessed"] == samples
    assert [f for name, f in frames if name == "EndOfRun"][-1]["SamplesSent"] == samples


def test_classic_layout_realtime(dbc):
    work = run_fw_and_gyrosim("classic", ["--scenario", "S2", "--duration-s", "0.5",
                                          "--rate-hz", "500", "--layout", "classic",
                                          "--realtime", "--output-rate", "50"])
    assert read(work, "gs.rc").strip() == "0", read(work, "gs.err")
    assert read(work, "fw.rc").strip() == "0", read(work, "fw.err")
    c = counters(read(work, "fw.out"), "coneatt-fw: counters")
    assert c["samplesReceived"] == 251 and c["samplesProcessed"] == 251
    assert c["lostSamples"] == 0 and c["crcErrors"] == 0
    link = counters(read(work, "fw.out"), "coneatt-fw: gyro-link")
    assert link["frames"] == 3 * 251 and link["lengthErrors"] == 0
    check_attitude_against_truth(decoded_frames(work, dbc), tolerance_deg=0.05)
