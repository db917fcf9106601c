"""Host-side helpers shared by tests/py/test_e2e_*.py (no CAN needed here):

  * an analytic static cone (delta1 = W t, delta2 = alpha, delta3 = S t) and its body rates by the
    paper's eq. (3) -- the truth of the injected streams, computed independently of host_sim;
  * fault injection on a python-can message list (drop, duplicate, corrupt, reorder, late);
  * the receiver model the expected counts come from: the sample-sequence rules documented in
    firmware/app.h and the AUTOSAR E2E Profile 5 counter rule, applied to what the test sends;
  * running a guest script through tools/vcan-vm, reading and splitting the bus log.
"""
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.dont_write_bytecode = True       # outputs go only under build/
sys.path.insert(0, os.path.join(REPO, "tools"))
import coneatt_can as cc  # noqa: E402
import coneatt_vm as cvm  # noqa: E402


# ---- analytic cone ------------------------------------------------------------------------------
class StaticCone:
    """delta1 = W t, delta2 = alpha, delta3 = S t (deg, deg/s); body rates from eq. (3):
    wx = d1'(cos d2 - 1) + d3',  wy = -d1' cos(d1 - d3) sin d2,  wz = -d1' sin(d1 - d3) sin d2."""

    def __init__(self, coning_dps=180.0, alpha_deg=5.0, spin_dps=1440.0, fs=1000, duration_s=10.0):
        self.w = coning_dps
        self.alpha = alpha_deg
        self.s = spin_dps
        self.fs = fs
        self.n = int(round(duration_s * fs)) + 1

    def rates_dps(self, k):
        t = k / self.fs
        phase = math.radians((self.w - self.s) * t)
        sa = math.sin(math.radians(self.alpha))
        return (self.w * (math.cos(math.radians(self.alpha)) - 1.0) + self.s,
                -self.w * math.cos(phase) * sa, -self.w * math.sin(phase) * sa)

    def truth_rad(self, k):
        t = k / self.fs
        return (math.radians(self.w * t), math.radians(self.alpha), math.radians(self.s * t))

    def write_csv(self, path, first=0, count=None):
        count = self.n - first if count is None else count
        with open(path, "w") as f:
            f.write("t_s,wx_dps,wy_dps,wz_dps\n")
            for k in range(first, first + count):
                x, y, z = self.rates_dps(k)
                f.write("%.6f,%.9f,%.9f,%.9f\n" % (k / self.fs, x, y, z))


def inject_to_log(csv_path, log_path, extra=()):
    """tools/inject --csv ... --output LOG (encodes with cantools; no bus needed)."""
    r = subprocess.run(cvm.tool("inject") + ["--csv", str(csv_path), "--output", str(log_path),
                                             "--force"] +
                       list(extra), cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True, timeout=120)
    assert r.returncode == 0, r.stderr
    return cc.read_log(str(log_path))


def write_log(msgs, path):
    w = cc.open_writer(str(path))
    for m in msgs:
        w(m)
    w.stop()


def copy_msg(m, data=None):
    import can
    return can.Message(timestamp=m.timestamp, arbitration_id=m.arbitration_id,
                       is_extended_id=m.is_extended_id, is_fd=m.is_fd,
                       bitrate_switch=m.bitrate_switch,
                       data=bytes(m.data) if data is None else data, channel=m.channel)


# ---- faults ------------------------------------------------------------------------------------
def apply_faults(msgs, plan):
    """plan: [(kind, gyro_frame_number)] with kind in drop, duplicate, corrupt, reorder (swap
    with the next gyro frame), late (sent after the 10 following gyro frames). Positions are
    indices among the GyroFd frames; faults must be far apart. Returns the new message list."""
    gyro = [i for i, m in enumerate(msgs) if m.arbitration_id == cc.ID_GYRO_FD]
    out = list(msgs)
    actions = {}
    for kind, g in plan:
        actions[gyro[g]] = (kind, g)
    result = []
    held = {}                 # index in gyro list after which a late frame goes
    skip = set()
    for i, m in enumerate(out):
        if i in skip:
            continue
        act = actions.get(i)
        if act is None:
            result.append(m)
        else:
            kind, g = act
            if kind == "drop":
                pass
            elif kind == "duplicate":
                result += [m, copy_msg(m)]
            elif kind == "corrupt":
                data = bytearray(m.data)
                data[20] ^= 0x10                      # a rate bit: the CRC no longer matches
                assert not cc.e2e_check(m.arbitration_id, bytes(data))
                result.append(copy_msg(m, bytes(data)))
            elif kind == "reorder":
                nxt = gyro[g + 1]
                result += [out[nxt], m]
                skip.add(nxt)
            elif kind == "late":
                held.setdefault(gyro[g + 10], []).append(m)
            else:
                raise ValueError(kind)
        for late in held.pop(i, []):
            result.append(late)
    assert not held
    return result


def expected_receiver_counts(msgs, samples_sent):
    """What a receiver following firmware/app.h's documented rules must count for the gyro frames
    in msgs (in order): frames with a bad CRC are dropped (crc); of the rest, per sample sequence:
    next expected -> fed; ahead -> the skipped ones lost (filled); equal to the last -> duplicate;
    behind -> out of order; at EndOfRun the samples after the last one seen are lost. E2E alive
    counter errors by the AUTOSAR Profile 5 rule (coneatt_can.CounterCheck, MaxDeltaCounter 15)."""
    codec = cc.Codec()
    check = cc.CounterCheck(max_delta=15)
    crc = lost = dup = ooo = 0
    last = None
    for m in msgs:
        if m.arbitration_id != cc.ID_GYRO_FD:
            continue
        if not cc.e2e_check(m.arbitration_id, bytes(m.data)):
            crc += 1
            continue
        d = codec.decode(m)
        check.check(m.arbitration_id, d.counter)
        for q in cc.gyro_sequences(d):
            if last is None or q == last + 1:
                last = q
            elif q > last + 1:
                lost += q - last - 1
                last = q
            elif q == last:
                dup += 1
            else:
                ooo += 1
    lost += samples_sent - (last + 1)
    return {"CrcErrors": crc, "LostSamples": lost, "DuplicateSamples": dup,
            "OutOfOrderSamples": ooo, "CounterErrors": check.errors(cc.ID_GYRO_FD)}


# ---- the VM run ------------------------------------------------------------------------------
def run_guest(script, work, timeout_s):
    """Runs tests/e2e/<script> WORK in one tools/vcan-vm guest; returns (status, stderr)."""
    status, out, err, vm_line = cvm.run_vcan_vm(
        [cvm.venv_python(), os.path.join(HERE, script), str(work)], timeout_s)
    return status, out + err


def read_session(work):
    with open(os.path.join(str(work), "session.json")) as f:
        return json.load(f)


def split_by_marks(msgs, marks, names):
    """{name: [msgs]} for consecutive runs that started at marks[name] (guest wall clock)."""
    bounds = [(n, marks[n]) for n in names] + [("end", float("inf"))]
    out = {n: [] for n in names}
    for m in msgs:
        for (n, t0), (_n2, t1) in zip(bounds, bounds[1:]):
            if t0 <= m.timestamp < t1:
                out[n].append(m)
                break
    return out


def firmware_frames(msgs):
    return [m for m in msgs if m.arbitration_id in (cc.ID_ATTITUDE, cc.ID_STATUS)]
