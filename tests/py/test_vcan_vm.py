"""Tests of tools/vcan-vm: a real SocketCAN vcan0 for CMD, in a throwaway VM
when the host kernel has no CAN (or directly on a host that has vcan).

Each call boots its own guest (a few seconds under TCG); the first call may
also install qemu and fetch the kernel into build/vcan-vm/.
"""

import os
import re
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
VCAN_VM = REPO / "tools" / "vcan-vm"

pytestmark = pytest.mark.skipif(
    not sys.platform.startswith("linux") or os.uname().machine != "x86_64",
    reason="tools/vcan-vm needs an x86_64 Linux host")

MODE_LINE = re.compile(
    r"^vcan-vm: ((kvm|tcg), kernel \S+, vcan0 up in [0-9.]+ s"
    r"|host kernel has vcan, running directly)$", re.M)


def vcan_vm(*args, timeout=300):
    return subprocess.run([sys.executable, str(VCAN_VM)] + list(args), cwd=str(REPO),
                          stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, universal_newlines=True,
                          timeout=timeout)


@pytest.fixture(scope="module", autouse=True)
def prepared_cache():
    """Install/fetch once up front, so no single test pays for it."""
    r = vcan_vm("--setup", timeout=1800)
    assert r.returncode == 0, r.stderr


def test_vcan0_is_can_fd():
    r = vcan_vm("--", "sh", "-c", "ip -details link show vcan0")
    assert r.returncode == 0, r.stderr
    assert MODE_LINE.search(r.stderr), r.stderr
    assert re.search(r"^\d+: vcan0: <[^>]*\bUP\b[^>]*> mtu 72 ", r.stdout, re.M), r.stdout
    assert "link/can" in r.stdout
    assert re.search(r"^\s+vcan\b", r.stdout, re.M), r.stdout


RAW_CAN_FD = textwrap.dedent("""
    import socket, struct
    FD_FMT = "=IBBBB64s"          # struct canfd_frame
    CANFD_BRS = 0x01

    def sock():
        s = socket.socket(socket.AF_CAN, socket.SOCK_RAW, socket.CAN_RAW)
        s.setsockopt(socket.SOL_CAN_RAW, socket.CAN_RAW_FD_FRAMES, 1)
        s.settimeout(10)
        s.bind(("vcan0",))
        return s

    tx, rx = sock(), sock()
    payload = bytes(range(64))
    tx.send(struct.pack(FD_FMT, 0x123, len(payload), CANFD_BRS, 0, 0, payload))
    frame = rx.recv(struct.calcsize(FD_FMT))
    assert len(frame) == 72, len(frame)
    can_id, length, flags, _, _, data = struct.unpack(FD_FMT, frame)
    assert can_id == 0x123 and length == 64 and data == payload, (can_id, length, data)
    assert flags & CANFD_BRS, flags
    # A classic frame on the same bus, received by the FD-enabled socket.
    tx.send(struct.pack("=IB3x8s", 0x7FF, 2, b"hi"))
    frame = rx.recv(struct.calcsize(FD_FMT))
    assert len(frame) == 16, len(frame)
    can_id, dlc, data = struct.unpack("=IB3x8s", frame)
    assert (can_id, dlc, data[:2]) == (0x7FF, 2, b"hi"), (can_id, dlc, data)
    print("CAN FD raw socket OK")
""")


def test_raw_can_fd_send_receive():
    r = vcan_vm("--", "python3", "-c", RAW_CAN_FD)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "CAN FD raw socket OK" in r.stdout


def test_exit_status_is_propagated():
    r = vcan_vm("--", "sh", "-c", "exit 3")
    assert r.returncode == 3, r.stderr


def test_environment_and_filesystems(tmp_path):
    marker = REPO / "build" / ("vcan-vm-test-%d" % os.getpid())
    marker.parent.mkdir(exist_ok=True)
    script = ('pwd; echo "FOO=$FOO BAR=$BAR HOME=$HOME"; echo to-stderr >&2; '
              'echo "san=$ASAN_OPTIONS|$UBSAN_OPTIONS|$CONEATT_HOST_BUILD|$NOT_PASSED"; '
              'echo written >"$1"; ip link set vcan0 down; ip link set vcan0 up; '
              'cat /sys/class/net/vcan0/operstate; '
              'if [ "$VCAN_VM" = vm ] && touch /usr/.vcan-vm-ro-probe 2>/dev/null; then '
              'echo root-writable; fi')
    try:
        r = subprocess.run([sys.executable, str(VCAN_VM), "--env", "FOO", "--env", "BAR=b a r",
                            "--", "sh", "-c", script, "sh", str(marker)],
                           cwd=str(REPO / "tools"), stdin=subprocess.DEVNULL,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True, timeout=300,
                           env=dict(os.environ, FOO="from-host", ASAN_OPTIONS="a=1:b=2",
                                    UBSAN_OPTIONS="u=1", CONEATT_HOST_BUILD="/x/asan",
                                    NOT_PASSED="n"))
        assert r.returncode == 0, r.stderr
        lines = r.stdout.splitlines()
        assert lines[0] == str(REPO / "tools")
        assert lines[1] == "FOO=from-host BAR=b a r HOME=%s" % os.environ.get("HOME", "/root")
        assert "to-stderr" in r.stderr and "to-stderr" not in r.stdout
        # make check's variables reach the guest without --env; others do not
        assert lines[2] == "san=a=1:b=2|u=1|/x/asan|", lines
        assert lines[3] in ("unknown", "up"), lines
        assert "root-writable" not in r.stdout
        assert marker.read_text() == "written\n"
    finally:
        if marker.exists():
            marker.unlink()


def test_timeout_kills_the_run():
    t0 = time.monotonic()
    r = vcan_vm("--timeout", "20", "--", "sh", "-c", "echo started; sleep 600")
    elapsed = time.monotonic() - t0
    assert r.returncode == 124, r.stderr
    assert "timeout" in r.stderr
    assert "started" in r.stdout          # output is streamed before the kill
    assert elapsed < 60, elapsed
