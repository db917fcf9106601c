"""tools/replay's CAN logs (candump .log, python-can .blf/.asc): whole-file checks, then the
GyroFd/GyroClassic samples, the CONFIGURE/RESET commands and the Truth frames."""
import os
import re
import sys

from replay_io.common import ToolError, read_text_lines

TOOLS = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


# ---- CAN logs ----------------------------------------------------------------------------------
CANDUMP_LINE = re.compile(r"\(\d+(\.\d+)?\)\s+\S+\s+[0-9A-Fa-f]{1,8}#(#[0-9A-Fa-f])?[0-9A-Fa-f]*"
                          r"(\s+[RT])?\s*")


def check_log_complete(path, suffix):
    """python-can reads a cut-off log without a word: check the file is whole first."""
    if not os.path.isfile(path):
        raise ToolError("cannot read %s: no such file" % path)
    size = os.path.getsize(path)
    if size == 0:
        raise ToolError("%s: empty file" % path)
    if suffix == ".blf":
        import struct
        with open(path, "rb") as f:
            head = f.read(144)
        if len(head) < 144 or head[:4] != b"LOGG":
            raise ToolError("%s: not a BLF file (no LOGG header)" % path)
        want = struct.unpack_from("<Q", head, 16)[0]     # header: file size in bytes
        if want != size:
            raise ToolError("%s: truncated or damaged BLF: the header says %d bytes, the file "
                            "has %d" % (path, want, size))
        return
    lines = read_text_lines(path, "CAN log")
    if lines[-1] != "":
        raise ToolError("%s line %d: incomplete last line (truncated file?)" % (path,
                                                                              len(lines)))
    if suffix == ".log":
        for i, line in enumerate(lines[:-1], start=1):
            if line.strip() and not CANDUMP_LINE.fullmatch(line):
                raise ToolError("%s line %d: not a candump line: %r" % (path, i, line[:60]))
    elif suffix == ".asc":
        tail = [ln.strip().lower() for ln in lines if ln.strip()][-1:]
        if tail != ["end triggerblock"]:
            raise ToolError("%s: no 'End TriggerBlock' at the end (truncated file?)" % path)


def read_can(path, ignore_unknown):
    sys.path.insert(0, TOOLS)
    import coneatt_can as cc
    check_log_complete(path, os.path.splitext(path)[1].lower())
    try:
        msgs = cc.read_log(path)
        codec = cc.Codec()
    except cc.ToolError as e:
        raise ToolError(str(e))
    if not msgs:
        raise ToolError("%s: no frames" % path)
    out = {"seq": [], "counts": [], "configure": None, "reset": None, "truth": {},
           "crc_bad": 0, "malformed": 0, "unknown": 0, "faults": 0, "frames": 0,
           "layout": set()}
    classic = {}               # sequence -> {axis: counts}
    last_classic = None
    gyro_started = False
    for msg in msgs:
        if msg.is_error_frame:
            continue
        out["frames"] += 1
        try:
            d = codec.decode(msg, scaling=False)
        except cc.UnknownFrame as e:
            if not ignore_unknown:
                raise ToolError("%s: %s (frame %d; --ignore-unknown skips such frames)" % (
                    path, e, out["frames"]))
            out["unknown"] += 1
            continue
        if d.error is not None:
            raise ToolError("%s: frame %d (%s, id 0x%03X): %s" % (
                path, out["frames"], d.name, msg.arbitration_id, d.error))
        if not d.crc_ok:
            out["crc_bad"] += 1
            continue
        s = d.signals
        if d.name == "GyroFd":
            gyro_started = True
            out["layout"].add("fd")
            first = int(s["FirstSequence"])
            for j in range(int(s["SampleCount"])):
                if int(s["Fault%d" % j]):
                    out["faults"] += 1      # the firmware does not feed a faulted sample
                    continue
                out["seq"].append((first + j) & 0xFFFFFFFF)
                out["counts"].append((int(s["RateX%d" % j]), int(s["RateY%d" % j]),
                                      int(s["RateZ%d" % j])))
        elif d.name == "GyroClassic":
            gyro_started = True
            out["layout"].add("classic")
            low = int(s["SequenceLow"])
            if last_classic is None:
                q = low
            else:   # nearest to the next expected number (firmware/protocol.c UnwrapSequence)
                exp = last_classic + 1
                delta = ((low - (exp & 0xFF) + 128) & 0xFF) - 128
                q = (exp + delta) & 0xFFFFFFFF
            axis = int(s["Axis"])
            if axis > 2:
                out["malformed"] += 1
                continue
            rate = int(s[("RateX", "RateY", "RateZ")[axis]])
            cur = classic.setdefault(q, {})
            cur[axis] = rate
            if int(s["Fault"]):
                cur["fault"] = True
            if len([k for k in cur if k != "fault"]) == 3:
                last_classic = q
                if cur.get("fault"):
                    out["faults"] += 1
                else:
                    out["seq"].append(q)
                    out["counts"].append((cur[0], cur[1], cur[2]))
                del classic[q]
        elif d.name == "Command":
            code = int(s["CommandCode"])
            if code == cc.COMMAND_CODES["CONFIGURE"] and (not gyro_started or
                                                          out["configure"] is None):
                out["configure"] = s
            elif code == cc.COMMAND_CODES["RESET"] and (not gyro_started or out["reset"] is None):
                out["reset"] = s
        elif d.name == "Truth":
            out["truth"][int(s["SampleIndex"])] = (int(s["Precession"]) * 1e-9,
                                                   int(s["Nutation"]) * 1e-8,
                                                   int(s["Spin"]) * 1e-9)
    if not out["seq"]:
        raise ToolError("%s: no gyro samples (GyroFd/GyroClassic frames) in %d frames" % (
            path, out["frames"]))
    return out
