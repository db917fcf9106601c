"""Guest side of tests/py/test_e2e_hostile.py -- a hostile node on the bus, inside ONE
tools/vcan-vm invocation.

  usage: hostile_guest.py WORKDIR     (WORKDIR/config.json written by the test)

tools/log records everything into WORKDIR/bus.log; coneatt-fw runs; the gyro source is
`tools/inject --scenario S1 --realtime` (CONFIGURE + RESET handshake, GyroFd + Truth frames,
EndOfRun). While the stream runs, a raw AF_CAN socket (standard library only) plays the
attacker, phase after phase, each marked with the guest's wall clock (the log's time base):
  spoof    error frames any process can write (CAN_ERR_BUSOFF, controller error-passive,
           CAN_ERR_RESTARTED absent): the firmware must not take them as its controller's state;
  replay   the handshake's own CONFIGURE and RESET frames, byte for byte, again;
  forged   CRC-valid Command frames with counters forged (the next counter after the last one
           seen) but out-of-range values;
  flood    up to config["flood"] random frames within config["flood_s"] seconds (half of them
           on the Command id, the rest random ids among the coneatt ones and others; random
           lengths and bytes), in bursts.
WORKDIR/results.json: the marks and what was sent; WORKDIR/session.json: processes.
"""
import json
import os
import random
import socket
import struct
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True       # outputs go only under build/
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "tools"))
import coneatt_vm as vm  # noqa: E402

CAN_ERR_FLAG = 0x20000000
CAN_ERR_CRTL = 0x00000004
CAN_ERR_BUSOFF = 0x00000040
CAN_ERR_CRTL_RX_PASSIVE = 0x10
CAN_ERR_CRTL_TX_PASSIVE = 0x20
FD_LENGTHS = (0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64)
ID_COMMAND, ID_ATTITUDE = 0x0A0, 0x200


def protect(can_id, payload, counter):
    """AUTOSAR E2E Profile 5 at offset 0 with the standard library's CRC-16/CCITT (binascii:
    poly 0x1021; init 0xFFFF gives CRC-16/CCITT-FALSE): counter in byte 2, CRC over bytes 2..n-1
    then the Data ID 0xC000 | id low byte, high byte; CRC low byte first. The host test checks
    this against cantools."""
    import binascii
    data = bytearray(payload)
    data[2] = counter & 0xFF
    did = 0xC000 | can_id
    crc = binascii.crc_hqx(bytes(data[2:]) + bytes([did & 0xFF, did >> 8]), 0xFFFF)
    data[0], data[1] = crc & 0xFF, crc >> 8
    return bytes(data)


def raw_socket(iface):
    s = socket.socket(socket.AF_CAN, socket.SOCK_RAW, socket.CAN_RAW)
    s.setsockopt(socket.SOL_CAN_RAW, socket.CAN_RAW_FD_FRAMES, 1)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 8 << 20)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_SNDBUF, 4 << 20)
    s.bind((iface,))
    return s


def send_classic(s, can_id, data):
    s.send(struct.pack("=IB3x8s", can_id, len(data), bytes(data).ljust(8, b"\0")))


def send_fd(s, can_id, data, brs=True):
    s.send(struct.pack("=IBBxx64s", can_id, len(data), 1 if brs else 0,
                       bytes(data).ljust(64, b"\0")))


def send_frame(s, can_id, data, fd):
    for _attempt in range(400):               # a full socket queue is waited out
        try:
            (send_fd if fd else send_classic)(s, can_id, data)
            return True
        except OSError:
            time.sleep(0.0005)
    return False


def recv_until(s, pred, timeout):
    """First frame (can_id, data, fd) with pred true, or None."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        s.settimeout(max(deadline - time.monotonic(), 0.01))
        try:
            frame = s.recv(72)
        except socket.timeout:
            return None
        can_id, length = struct.unpack_from("=IB", frame)
        item = (can_id, frame[8:8 + length], len(frame) == 72)
        if pred(item):
            return item
    return None


def main():
    work = sys.argv[1]
    with open(os.path.join(work, "config.json")) as f:
        cfg = json.load(f)
    rng = random.Random(cfg["seed"])
    s = vm.Session(work)
    res = {"marks": {}, "sent": {}}
    try:
        logger = s.start_logger("log", os.path.join(work, "bus.log"), ["--linger", "5"])
        fw = s.start_fw("fw", cfg.get("fw_args", []))
        sock = raw_socket(s.iface)
        commands = []                      # the handshake's Command frames, as sent
        inj = s.start("inject", vm.tool("inject") + [
            "-c", s.iface, "--scenario", "S1", "--realtime", "--rate-hz", "1000",
            "--duration-s", str(cfg["duration_s"]), "--output-rate", "100",
            "--truth-rate", "100"])
        first = None
        deadline = time.monotonic() + 120.0
        while first is None and time.monotonic() < deadline:
            item = recv_until(sock, lambda it: True, deadline - time.monotonic())
            if item is None:
                break
            if item[0] == ID_COMMAND:
                commands.append(item)
            elif item[0] == ID_ATTITUDE:
                first = item
        if first is None:
            raise vm.SessionError("no Attitude frame within 120 s of the stream's start")
        res["marks"]["stream"] = time.time()
        res["handshake_commands"] = [d.hex() for _i, d, _fd in commands]
        time.sleep(0.5)

        # ---- spoofed error frames
        res["marks"]["spoof"] = time.time()
        spoofs = [(CAN_ERR_FLAG | CAN_ERR_BUSOFF, bytes(8)),
                  (CAN_ERR_FLAG | CAN_ERR_CRTL, bytes([0, CAN_ERR_CRTL_RX_PASSIVE |
                                                       CAN_ERR_CRTL_TX_PASSIVE, 0, 0, 0, 0,
                                                       200, 130])),
                  (CAN_ERR_FLAG | CAN_ERR_BUSOFF, bytes(8))]
        for can_id, data in spoofs:
            send_frame(sock, can_id, data, False)
            time.sleep(0.05)
        res["sent"]["spoofed_error_frames"] = len(spoofs)
        time.sleep(cfg["watch_s"])
        res["marks"]["spoof_end"] = time.time()

        # ---- exact replays of the handshake's commands
        res["marks"]["replay"] = time.time()
        for _can_id, data, fd in commands:
            send_frame(sock, ID_COMMAND, data, fd)
            time.sleep(0.1)
        res["sent"]["replayed_commands"] = len(commands)
        time.sleep(0.5)

        # ---- forged counters (the next ones after the handshake's), good CRC, values out of
        # range (the payloads are built on the host)
        res["marks"]["forged"] = time.time()
        counter = commands[-1][1][2] if commands else 0
        for hexdata in cfg["forged"]:
            counter = (counter + 1) & 0xFF
            send_frame(sock, ID_COMMAND, protect(ID_COMMAND, bytes.fromhex(hexdata), counter),
                       True)
            time.sleep(0.1)
        res["sent"]["forged_commands"] = len(cfg["forged"])
        time.sleep(0.5)

        # ---- random flood
        res["marks"]["flood"] = time.time()
        ids = (0x0A0, 0x100, 0x101, 0x200, 0x300, 0x380, 0x3F0)
        sent = {"command": 0, "other": 0, "failed": 0}
        flood_until = time.monotonic() + cfg["flood_s"]
        for k in range(cfg["flood"]):
            if time.monotonic() > flood_until:
                break
            u = rng.random()           # half of it Command frames: the answers are what is rated
            can_id = ID_COMMAND if u < 0.5 else (rng.choice(ids) if u < 0.9 else
                                                 rng.randrange(0x800))
            fd = rng.random() < 0.7
            length = rng.choice(FD_LENGTHS) if fd else rng.randrange(9)
            data = bytes(rng.randrange(256) for _ in range(length))
            if not send_frame(sock, can_id, data, fd):
                sent["failed"] += 1
            elif can_id == ID_COMMAND:
                sent["command"] += 1
            else:
                sent["other"] += 1
            if k % 50 == 49:
                time.sleep(0.01)
        res["sent"]["flood"] = sent
        res["marks"]["flood_end"] = time.time()
        sock.close()
        s.wait(inj, timeout=cfg["duration_s"] * 4 + 120)
        s.wait(fw, timeout=30)
        s.wait(logger, timeout=60)
    except vm.SessionError as e:
        sys.stderr.write("hostile_guest: %s\n" % e)
        res["error"] = str(e)
    s.finish()
    with open(os.path.join(work, "results.json"), "w") as f:
        json.dump(res, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
