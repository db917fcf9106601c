"""coneatt_can.py -- what the coneatt python-can tools share (tools/inject, log, monitor, score,
plot, sim_over_can): the DBC, AUTOSAR E2E Profile 5, frame encode/decode, opening a bus, reading
a log, sending with retry, and scoring attitude against truth.

Run the tools with the project venv (.venv/bin/python, made by `make deps`: python-can, cantools,
numpy, matplotlib pinned in tools/requirements.txt); `#!/usr/bin/env python3` works when that venv
is active. python-can is imported lazily: `import can` costs seconds inside tools/vcan-vm.

Conventions (tools/coneatt.dbc, firmware/protocol.h):
  * E2E Profile 5 at offset 0 on every frame: CRC-16 in bytes 0..1, alive counter in byte 2,
    Data ID = 0xC000 | CAN identifier (checked against the DBC attribute E2E_DataID on load).
  * Errors a user can fix (missing interface, unreadable file, unknown frame, bad option) raise
    ToolError: the tool prints ONE line "<tool>: <message>" on stderr and exits 2. Runtime
    failures (e.g. a send that stays blocked) raise RunError: one line, exit 1.
"""

import math
import os
import signal
import sys
import time

TOOLS_DIR = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(TOOLS_DIR)
DBC_PATH = os.path.join(TOOLS_DIR, "coneatt.dbc")
# The host programs the tools start (coneatt-gyrosim, ...): build/host, or the tree named by
# CONEATT_HOST_BUILD (e.g. `make check`'s sanitized build/asan).
HOST_BUILD = os.environ.get("CONEATT_HOST_BUILD") or os.path.join(REPO, "build", "host")

DATA_ID_BASE = 0xC000

ID_COMMAND = 0x0A0
ID_GYRO_FD = 0x100
ID_GYRO_CLASSIC = 0x101
ID_ATTITUDE = 0x200
ID_STATUS = 0x300
ID_ROBUST_STATUS = 0x301
ID_TRUTH = 0x380
ID_END_OF_RUN = 0x3F0

GYRO_FD_MAX_SAMPLES = 5
RATE_MAX_COUNTS = (1 << 27) - 1          # 28-bit signed, 0.001 deg/s per count
RATE_MIN_COUNTS = -(1 << 27)
RATE_DPS_PER_COUNT = 0.001
ANGLE64_RAD = 1e-9                       # Precession/Spin totals
ANGLE32_RAD = 1e-8                       # Nutation, command angles

COMMAND_CODES = {"RESET": 1, "SET_CORRECTION": 2, "SET_OUTPUT_RATE": 3, "REQUEST_STATUS": 4,
                 "CONFIGURE": 5}
# the protocol's correction codes (Command SetCorrection_Mode/Configure_CorrectionMode, Attitude and
# Status CorrectionMode): the index is the code, as coneatt.h's ConeattCorrection
CORRECTION_MODES = ("none", "paper", "robust")
COMMAND_RESULTS = {0: "NONE", 1: "ACCEPTED", 2: "REJECTED_RANGE", 3: "REJECTED_COUNTER",
                   4: "REJECTED_FRAME", 5: "FAILED", 6: "REJECTED_LOCKED"}

INTERPRETER_NOTE = ("Interpreter: the project venv, .venv/bin/python (python-can, cantools; "
                    "`make deps` makes it); `tools/<name>` works when that venv's python3 is first "
                    "on PATH.")


def _use_venv():
    """Started by an interpreter without python-can/cantools (e.g. `tools/log` through a system
    python3): re-run the same command with the project venv's interpreter if there is one."""
    import importlib.util
    if importlib.util.find_spec("can") and importlib.util.find_spec("cantools"):
        return
    venv = os.path.join(REPO, ".venv", "bin", "python")
    if os.access(venv, os.X_OK) and os.environ.get("CONEATT_TOOLS_REEXEC") != "1" and \
            os.path.realpath(sys.prefix) != os.path.realpath(os.path.join(REPO, ".venv")) and \
            sys.argv[0] and \
            os.path.dirname(os.path.abspath(sys.argv[0])) == TOOLS_DIR:
        os.environ["CONEATT_TOOLS_REEXEC"] = "1"
        os.execv(venv, [venv] + sys.argv)


_use_venv()


from coneatt_cli import (ArgParser, AtomicOutput, RunError, ToolError, number,  # noqa: E402,F401
                         parse_number, write_marker, writable_parent)


class UnknownFrame(ToolError):
    """A frame whose identifier the DBC does not define."""


def run_main(prog, main, argv=None):
    """Runs main(argv) -> exit status; ToolError/RunError become one line and status 2/1."""
    try:
        status = main(sys.argv[1:] if argv is None else argv)
    except ToolError as e:
        sys.stderr.write("%s: %s\n" % (prog, e))
        status = 2
    except RunError as e:
        sys.stderr.write("%s: %s\n" % (prog, e))
        status = 1
    except KeyboardInterrupt:
        sys.stderr.write("%s: interrupted\n" % prog)
        status = 130
    except BrokenPipeError:
        status = 1
    sys.exit(status if status is not None else 0)


def import_can():
    """python-can, or ToolError if the venv lacks it."""
    try:
        import can  # noqa: F401  (imported lazily on purpose)
    except ImportError as e:
        raise ToolError("python-can is not importable (%s); use the project venv "
                        ".venv/bin/python (make deps)" % e)
    return can


# ---- DBC -----------------------------------------------------------------------------------
_DBC_CACHE = {}


def data_id(frame_id):
    """AUTOSAR E2E Data ID of a coneatt frame (firmware/protocol.h: 0xC000 | identifier)."""
    return DATA_ID_BASE | frame_id


def load_dbc(path=None):
    """tools/coneatt.dbc (or path) loaded strictly by cantools; ToolError if unreadable or if an
    E2E_DataID attribute disagrees with 0xC000 | id."""
    path = path or DBC_PATH
    if path in _DBC_CACHE:
        return _DBC_CACHE[path]
    try:
        import cantools
    except ImportError as e:
        raise ToolError("cantools is not importable (%s); use .venv/bin/python" % e)
    try:
        db = cantools.database.load_file(path, strict=True)
    except OSError as e:
        raise ToolError("cannot read DBC %s: %s" % (path, e.strerror or e))
    except Exception as e:  # cantools raises several parse error types
        raise ToolError("cannot parse DBC %s: %s" % (path, str(e).splitlines()[0]))
    for m in db.messages:
        attr = m.dbc.attributes.get("E2E_DataID") if m.dbc else None
        if attr is not None and int(attr.value) != data_id(m.frame_id):
            raise ToolError("DBC %s: %s E2E_DataID 0x%04X is not 0xC000 | 0x%03X" %
                            (path, m.name, int(attr.value), m.frame_id))
    _DBC_CACHE[path] = db
    return db


def message_brs(db, message):
    """Bit-rate switch of an FD frame from the DBC attribute CANFD_BRS (its default if unset)."""
    if not message.is_fd:
        return False
    attr = message.dbc.attributes.get("CANFD_BRS") if message.dbc else None
    if attr is not None:
        return int(attr.value) == 1
    definition = db.dbc.attribute_definitions.get("CANFD_BRS") if db.dbc else None
    return definition is not None and int(definition.default_value) == 1


# ---- E2E Profile 5 --------------------------------------------------------------------------
def e2e_protect(frame_id, payload):
    """payload with the Profile 5 CRC written into bytes 0..1 (counter already in byte 2)."""
    from cantools.autosar.end_to_end import apply_profile5_crc
    out = apply_profile5_crc(bytes(payload), data_id(frame_id))
    if out is None:
        raise RunError("cantools could not compute the E2E CRC of 0x%03X" % frame_id)
    return bytes(out)


def e2e_check(frame_id, payload):
    """True if the Profile 5 CRC of payload is right for frame_id."""
    from cantools.autosar.end_to_end import check_profile5_crc
    return bool(check_profile5_crc(bytes(payload), data_id(frame_id)))


def max_delta_counter(frame_id, db=None):
    """E2E_MaxDeltaCounter of a frame from the DBC (its own attribute, else the attribute's
    default): the one source the firmware's frame table is checked against
    (tests/py/test_dbc_roundtrip.py)."""
    db = db or load_dbc()
    m = {x.frame_id: x for x in db.messages}.get(frame_id)
    attr = m.dbc.attributes.get("E2E_MaxDeltaCounter") if (m is not None and m.dbc) else None
    if attr is not None:
        return int(attr.value)
    definition = db.dbc.attribute_definitions.get("E2E_MaxDeltaCounter") if db.dbc else None
    if definition is None:
        raise ToolError("DBC has no E2E_MaxDeltaCounter attribute")
    return int(definition.default_value)


E2E_COUNTER_INIT = 0xFF          # the Profile 5 receiver's Counter after init
_UNKNOWN_ID = -1                 # key of the attribute's default (identifiers not in the DBC)


def max_delta_table(db=None):
    """{frame_id: E2E_MaxDeltaCounter} of every DBC frame, plus the default under -1."""
    db = db or load_dbc()
    table = {m.frame_id: max_delta_counter(m.frame_id, db) for m in db.messages}
    table[_UNKNOWN_ID] = max_delta_counter(_UNKNOWN_ID, db)
    return table


class CounterCheck:
    """The receiver side of the E2E alive counter, per identifier, as AUTOSAR Profile 5 states it:
    the receiver starts with Counter = 0xFF (there is no INITIAL status); delta = (received -
    last) mod 256; 0 REPEATED, 1 OK, 2..MaxDeltaCounter OK_SOME_LOST, else WRONG_SEQUENCE; every
    frame with a good CRC updates `last`. MaxDeltaCounter per identifier from the DBC
    (E2E_MaxDeltaCounter), unless max_delta is given for all.

    The DBC is read here, in the constructor, never in check(): tools/log calls check() in
    python-can's receive thread, and a first DBC load there (seconds in the emulated guest)
    stalled the recording long enough for its drain to end with frames still queued."""

    def __init__(self, max_delta=None, db=None):
        self.max_delta = max_delta
        self._max = max_delta_table(db) if max_delta is None else {}
        self.last = {}
        self.verdicts = {}

    def limit(self, frame_id):
        if self.max_delta is not None:
            return self.max_delta
        return self._max.get(frame_id, self._max[_UNKNOWN_ID])

    def check(self, frame_id, counter):
        delta = (counter - self.last.get(frame_id, E2E_COUNTER_INIT)) & 0xFF
        if delta == 0:
            verdict = "REPEATED"
        elif delta == 1:
            verdict = "OK"
        elif delta <= self.limit(frame_id):
            verdict = "OK_SOME_LOST"
        else:
            verdict = "WRONG_SEQUENCE"
        self.last[frame_id] = counter
        per_id = self.verdicts.setdefault(frame_id, {})
        per_id[verdict] = per_id.get(verdict, 0) + 1
        return verdict

    def errors(self, frame_id):
        v = self.verdicts.get(frame_id, {})
        return sum(n for k, n in v.items() if k != "OK")


# ---- frames ---------------------------------------------------------------------------------
class Decoded:
    __slots__ = ("msg", "message", "name", "signals", "crc_ok", "counter", "error")

    def __init__(self, msg, message, signals, crc_ok, error=None):
        self.msg = msg
        self.message = message
        self.name = message.name
        self.signals = signals
        self.crc_ok = crc_ok
        self.counter = msg.data[2] if len(msg.data) > 2 else None
        self.error = error


class Codec:
    """Encodes and decodes coneatt frames with the DBC; keeps a transmit alive counter per id."""

    def __init__(self, dbc_path=None):
        self.db = load_dbc(dbc_path)
        self.counters = {}
        self._by_id = {m.frame_id: m for m in self.db.messages}

    def message(self, name_or_id):
        try:
            if isinstance(name_or_id, int):
                return self._by_id[name_or_id]
            return self.db.get_message_by_name(name_or_id)
        except KeyError:
            raise UnknownFrame("frame %s is not in %s" % (
                ("0x%03X" % name_or_id) if isinstance(name_or_id, int) else name_or_id,
                os.path.relpath(DBC_PATH)))

    def lookup(self, msg):
        """The DBC message of a python-can Message, or UnknownFrame."""
        m = None if msg.is_extended_id or msg.is_error_frame or msg.is_remote_frame \
            else self._by_id.get(msg.arbitration_id)
        if m is None:
            kind = "error frame" if msg.is_error_frame else (
                "remote frame" if msg.is_remote_frame else (
                    "extended id" if msg.is_extended_id else ""))
            raise UnknownFrame("unknown frame %s (%snot in tools/coneatt.dbc)" % (
                ("%08X" if msg.is_extended_id else "%03X") % msg.arbitration_id,
                (kind + "; ") if kind else ""))
        return m

    def payload(self, name, raw_signals, counter=None, strict=True):
        """Encoded bytes (raw signal values, no scaling) with counter and E2E CRC applied. The
        counter defaults to this codec's next counter for the frame. strict=False lets values
        outside the DBC ranges through (to build frames a receiver must reject)."""
        m = self.message(name)
        if counter is None:
            counter = self.counters.get(m.frame_id, 0)
            self.counters[m.frame_id] = (counter + 1) & 0xFF
        values = dict(raw_signals)
        values["CRC"] = 0
        values["Counter"] = counter & 0xFF
        try:
            data = m.encode(values, scaling=False, strict=strict, padding=False)
        except Exception as e:
            raise RunError("cannot encode %s %r: %s" % (m.name, raw_signals, e))
        return e2e_protect(m.frame_id, data)

    def frame(self, name, raw_signals, counter=None, timestamp=0.0, channel=None):
        """A python-can Message for frame `name` (FD and BRS flags from the DBC)."""
        can = import_can()
        m = self.message(name)
        data = self.payload(name, raw_signals, counter)
        return can.Message(timestamp=timestamp, arbitration_id=m.frame_id, is_extended_id=False,
                           is_fd=m.is_fd, bitrate_switch=message_brs(self.db, m), data=data,
                           channel=channel)

    def decode(self, msg, scaling=True):
        """Decoded(...) for a received frame. UnknownFrame for an id the DBC lacks; a frame of the
        wrong length or FD flag comes back with .error set and empty signals."""
        m = self.lookup(msg)
        data = bytes(msg.data)
        if len(data) != m.length or bool(msg.is_fd) != bool(m.is_fd):
            return Decoded(msg, m, {}, False, error="length %d%s, expected %d%s" % (
                len(data), " FD" if msg.is_fd else "", m.length, " FD" if m.is_fd else ""))
        crc_ok = e2e_check(m.frame_id, data)
        try:
            signals = m.decode(data, decode_choices=False, scaling=scaling)
        except Exception as e:
            return Decoded(msg, m, {}, crc_ok, error="cantools: %s" % e)
        return Decoded(msg, m, signals, crc_ok)


# ---- gyro samples -----------------------------------------------------------------------------
def rate_counts(dps):
    """deg/s -> frame counts (0.001 deg/s, round to nearest) and a saturated flag when clamped."""
    if not math.isfinite(dps):
        return 0, True
    counts = int(round(dps / RATE_DPS_PER_COUNT))
    if counts > RATE_MAX_COUNTS:
        return RATE_MAX_COUNTS, True
    if counts < RATE_MIN_COUNTS:
        return RATE_MIN_COUNTS, True
    return counts, False


def gyro_fd_signals(first_sequence, samples):
    """Raw GyroFd signals for up to 5 consecutive samples [(counts_x, counts_y, counts_z, flags)],
    flags = sat x | sat y << 1 | sat z << 2 | fault << 3. Unused slots are 0."""
    if not 1 <= len(samples) <= GYRO_FD_MAX_SAMPLES:
        raise RunError("a GyroFd frame carries 1..5 samples, not %d" % len(samples))
    sig = {"FirstSequence": first_sequence & 0xFFFFFFFF, "SampleCount": len(samples)}
    for i in range(GYRO_FD_MAX_SAMPLES):
        cx, cy, cz, flags = samples[i] if i < len(samples) else (0, 0, 0, 0)
        sig["RateX%d" % i] = cx
        sig["RateY%d" % i] = cy
        sig["RateZ%d" % i] = cz
        sig["Sat%d" % i] = flags & 0x7
        sig["Fault%d" % i] = (flags >> 3) & 1
    return sig


def gyro_sequences(decoded):
    """Sample sequence numbers carried by a decoded GyroFd frame."""
    s = decoded.signals
    first = int(s["FirstSequence"])
    return range(first, first + int(s["SampleCount"]))


# ---- bus ----------------------------------------------------------------------------------
def open_bus(channel, interface="socketcan", fd=True, can_filters=None, rcvbuf=None):
    """A python-can bus; ToolError (one line) when the interface cannot be opened."""
    can = import_can()
    try:
        bus = can.Bus(channel=channel, interface=interface, fd=fd, can_filters=can_filters)
    except (OSError, can.CanError, ValueError, ImportError, NotImplementedError) as e:
        reason = getattr(e, "strerror", None) or str(e) or type(e).__name__
        hint = ""
        if isinstance(e, OSError) and e.errno == 97:
            hint = " (kernel without CAN? run inside tools/vcan-vm)"
        elif isinstance(e, OSError) and e.errno == 19:
            hint = " (no such interface; e.g. ip link add dev vcan0 type vcan; ip link set vcan0 " \
                   "mtu 72 up)"
        raise ToolError("cannot open CAN interface %s (%s): %s%s" % (channel, interface,
                                                                    reason, hint))
    if rcvbuf and hasattr(bus, "socket"):
        import socket
        for opt in (getattr(socket, "SO_RCVBUFFORCE", 33), socket.SO_RCVBUF):
            try:
                bus.socket.setsockopt(socket.SOL_SOCKET, opt, int(rcvbuf))
                break
            except OSError:
                continue
    return bus


class Sender:
    """bus.send with back-pressure: a full queue (ENOBUFS/EAGAIN) or an interface that is down
    (can.CanOperationError) is waited out and the frame sent again, never dropped; `retries`
    counts the repeated attempts. RunError if one frame stays unsendable for give_up_s."""

    def __init__(self, bus, give_up_s=30.0, on_blocked=None):
        self.bus = bus
        self.give_up_s = give_up_s
        self.on_blocked = on_blocked     # called once per blocked episode with the error
        self.sent = 0
        self.retries = 0
        self.blocked_episodes = 0
        self.last_error = None

    def send(self, msg):
        can = import_can()
        start = None
        wait = 0.0005
        while True:
            try:
                self.bus.send(msg, timeout=0.2)
                self.sent += 1
                return
            except can.CanOperationError as e:
                self.last_error = e
                self.retries += 1
                now = time.monotonic()
                if start is None:
                    start = now
                    self.blocked_episodes += 1
                    if self.on_blocked is not None:
                        self.on_blocked(e)
                elif now - start > self.give_up_s:
                    raise RunError("frame 0x%03X unsendable for %.0f s (%d retries): %s" % (
                        msg.arbitration_id, self.give_up_s, self.retries, e))
                time.sleep(wait)
                wait = min(wait * 2.0, 0.05)


class StopFlag:
    """Set by SIGINT/SIGTERM (installed by install())."""

    def __init__(self):
        self.signal = None
        self.count = 0

    def install(self):
        def handler(signum, _frame):
            self.signal = signum
            self.count += 1
        signal.signal(signal.SIGINT, handler)
        signal.signal(signal.SIGTERM, handler)
        return self

    def __bool__(self):
        return self.signal is not None


# ---- log files ------------------------------------------------------------------------------
LOG_SUFFIXES = (".log", ".blf", ".asc")


def check_log_suffix(path, what="log file"):
    suffix = os.path.splitext(path)[1].lower()
    if suffix not in LOG_SUFFIXES:
        raise ToolError("%s %s: suffix must be one of %s" % (what, path, ", ".join(LOG_SUFFIXES)))
    return suffix


def read_log(path):
    """Every frame of a .log (candump), .blf or .asc file, as a list of python-can Messages;
    ToolError if the file is missing, unreadable or not in that format."""
    can = import_can()
    check_log_suffix(path)
    if not os.path.isfile(path):
        raise ToolError("cannot read %s: no such file" % path)
    if not os.access(path, os.R_OK):
        raise ToolError("cannot read %s: permission denied" % path)
    try:
        with can.LogReader(path) as reader:
            msgs = list(reader)
    except Exception as e:  # python-can readers raise ValueError, struct.error, ...
        raise ToolError("cannot read %s: %s" % (path, str(e).splitlines()[0] if str(e)
                                                  else type(e).__name__))
    return msgs


def open_writer(path):
    """can.Logger for .log/.blf/.asc at path (give an AtomicOutput's .tmp: the suffix chooses the
    format); ToolError if it cannot be created."""
    can = import_can()
    check_log_suffix(path, "output file")
    writable_parent(path)
    try:
        return can.Logger(path)
    except OSError as e:
        raise ToolError("cannot write %s: %s" % (path, e.strerror or e))


def log_output(path, force):
    """AtomicOutput for a log file the tool will write (suffix and target checked first)."""
    check_log_suffix(path, "output file")
    return AtomicOutput(path, force, "output file")


def stop_writer(writer, out):
    """Stops a can.Logger writing out.tmp; RunError (one line) if the last writes fail."""
    try:
        writer.stop()
    except OSError as e:
        raise RunError("cannot write %s: %s" % (out.path, e.strerror or e))


# ---- scoring ----------------------------------------------------------------------------------
def wrap_deg(x):
    """Angle (deg) wrapped to (-180, 180]."""
    w = math.fmod(x, 360.0)
    if w <= -180.0:
        w += 360.0
    elif w > 180.0:
        w -= 360.0
    return w


AXES = ("precession", "nutation", "spin")
SIGNAL_OF_AXIS = {"precession": "Precession", "nutation": "Nutation", "spin": "Spin"}

SIM_SETTINGS_KEYS = (
    "spin_dps", "coning_dps", "alpha_deg", "alpha_rate_dps", "coning_accel_dps2",
    "spin_accel_dps2", "ripple_deg", "ripple_hz", "ripple_phase_deg", "precession0_deg",
    "spin0_deg", "rate_hz", "duration_s", "scale", "paper_stated_proportional_error",
    "scale_from_paper", "paper_reading", "arw_dps_rthz", "noise_sigma_dps", "bias_dps",
    "saturation_dps", "quant_dps", "seed", "correction", "precision", "truth_model",
    "noise_choice", "saturation_x_dps", "saturation_r_dps", "rrw_dps_rts", "misalign_deg",
    "bandwidth_hz", "oversample", "axis_rate_dps", "dynamic_start_s", "prefilter",
    "assumed_bandwidth_hz", "rest_bias_error_dps", "prefilter_warmup_s")

ATTITUDE_ERROR_CONVENTION = (
    "E = C_true^T C_est (body frame, C = Rx(d1) Rz(d2) Rx(d3 - d1)); attitude error = angle of E "
    "in [0, 180] deg; roll error = twist of E about body x, followed continuously (a total, can "
    "exceed 180 deg)")


def cone_dcm(precession, nutation, spin):
    """Rotation body -> cone frame of the cone attitude (rad): Rx(d1) Rz(d2) Rx(d3 - d1), as
    host_sim/attitude.h (derived from the paper's eq. 3). Row-major 3x3 list."""
    ca, sa = math.cos(precession), math.sin(precession)
    cb, sb = math.cos(nutation), math.sin(nutation)
    psi = math.remainder(spin - precession, 2.0 * math.pi)
    cc, sc = math.cos(psi), math.sin(psi)
    m1 = (sb, cb * cc, -cb * sc)
    m2 = (0.0, sc, cc)
    return [[cb, -sb * cc, sb * sc],
            [ca * m1[j] - sa * m2[j] for j in range(3)],
            [sa * m1[j] + ca * m2[j] for j in range(3)]]


def attitude_error(est, truth):
    """(angle, twist about body x) in rad of E = truth^T est (3x3 lists), from its quaternion."""
    e = [[sum(truth[k][i] * est[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    tr = e[0][0] + e[1][1] + e[2][2]
    if tr >= max(e[0][0], e[1][1], e[2][2]):
        s = 2.0 * math.sqrt(1.0 + tr)
        q = (0.25 * s, (e[2][1] - e[1][2]) / s, (e[0][2] - e[2][0]) / s, (e[1][0] - e[0][1]) / s)
    elif e[0][0] >= e[1][1] and e[0][0] >= e[2][2]:
        s = 2.0 * math.sqrt(1.0 + e[0][0] - e[1][1] - e[2][2])
        q = ((e[2][1] - e[1][2]) / s, 0.25 * s, (e[0][1] + e[1][0]) / s, (e[0][2] + e[2][0]) / s)
    elif e[1][1] >= e[2][2]:
        s = 2.0 * math.sqrt(1.0 + e[1][1] - e[0][0] - e[2][2])
        q = ((e[0][2] - e[2][0]) / s, (e[0][1] + e[1][0]) / s, 0.25 * s, (e[1][2] + e[2][1]) / s)
    else:
        s = 2.0 * math.sqrt(1.0 + e[2][2] - e[0][0] - e[1][1])
        q = ((e[1][0] - e[0][1]) / s, (e[0][2] + e[2][0]) / s, (e[1][2] + e[2][1]) / s, 0.25 * s)
    w, x, y, z = q
    if w < 0.0:
        w, x, y, z = -w, -x, -y, -z
    return (2.0 * math.atan2(math.sqrt(x * x + y * y + z * z), w), 2.0 * math.atan2(x, w))


class LogAnalysis:
    """Everything the tools read from a coneatt bus log: decoded frames by kind, E2E results,
    attitude vs truth matched by SampleIndex, gyro sequence accounting."""

    def __init__(self, msgs, codec=None, ignore_unknown=False):
        self.codec = codec or Codec()
        self.frames = 0
        self.unknown = 0
        self.malformed = {}
        self.crc_bad = {}
        self.by_name = {}
        self.counter = CounterCheck()
        self.attitude = []         # signal dicts (CRC good), in log order
        self.truth = {}            # SampleIndex -> signal dict
        self.status = []
        self.commands = []
        self.end_of_run = []
        self.gyro_frames = 0
        self.gyro_seq_count = {}   # sequence -> times seen in CRC-good gyro frames
        self.gyro_order_breaks = 0
        last_seq = None
        for msg in msgs:
            if msg.is_error_frame:
                continue
            self.frames += 1
            try:
                d = self.codec.decode(msg)
            except UnknownFrame:
                if not ignore_unknown:
                    raise
                self.unknown += 1
                continue
            self.by_name[d.name] = self.by_name.get(d.name, 0) + 1
            if d.error is not None:
                self.malformed[d.name] = self.malformed.get(d.name, 0) + 1
                continue
            if not d.crc_ok:
                self.crc_bad[d.name] = self.crc_bad.get(d.name, 0) + 1
                continue
            self.counter.check(msg.arbitration_id, d.counter)
            s = d.signals
            if d.name == "Attitude":
                self.attitude.append(s)
            elif d.name == "Truth":
                self.truth[int(s["SampleIndex"])] = s
            elif d.name == "Status":
                self.status.append(s)
            elif d.name == "Command":
                self.commands.append(s)
            elif d.name == "EndOfRun":
                self.end_of_run.append(s)
            elif d.name == "GyroFd":
                self.gyro_frames += 1
                for q in gyro_sequences(d):
                    self.gyro_seq_count[q] = self.gyro_seq_count.get(q, 0) + 1
                    if last_seq is not None and q != last_seq + 1:
                        self.gyro_order_breaks += 1
                    last_seq = q

    # -- configuration seen on the bus
    def last_command(self, code):
        found = [c for c in self.commands if int(c["CommandCode"]) == code]
        return found[-1] if found else None

    def sample_rate_hz(self, default=None):
        c = self.last_command(COMMAND_CODES["CONFIGURE"])
        return float(c["Configure_SampleRateHz"]) if c else default

    def correction(self):
        c = self.last_command(COMMAND_CODES["CONFIGURE"])
        if c is None:
            a = self.attitude[-1] if self.attitude else None
            return None if a is None else CORRECTION_MODES[int(a["CorrectionMode"])]
        return CORRECTION_MODES[int(c["Configure_CorrectionMode"])]

    def scenario_id(self):
        ids = {int(t["ScenarioId"]) for t in self.truth.values()}
        return ids.pop() if len(ids) == 1 else None

    # -- gyro accounting
    def gyro_summary(self):
        seen = self.gyro_seq_count
        sent = int(self.end_of_run[-1]["SamplesSent"]) if self.end_of_run else None
        top = (max(seen) + 1) if seen else 0
        span = sent if sent is not None else top
        missing = sum(1 for q in range(span) if q not in seen) if span else 0
        repeated = sum(n - 1 for n in seen.values() if n > 1)
        return {"gyro_frames": self.gyro_frames, "samples_sent": sent,
                "samples_seen": len(seen), "samples_missing_on_bus": missing,
                "samples_repeated_on_bus": repeated, "order_breaks": self.gyro_order_breaks}

    # -- attitude vs truth
    def matched(self):
        """[(sample_index, attitude, truth)] for every attitude frame with a truth frame at its
        SampleIndex (later attitude frames for an index replace earlier ones)."""
        out = {}
        for a in self.attitude:
            k = int(a["SampleIndex"])
            t = self.truth.get(k)
            if t is not None:
                out[k] = (k, a, t)
        return [out[k] for k in sorted(out)]

    def errors_deg(self):
        """[(sample_index, [err precession, nutation, spin] in deg)], estimate minus truth,
        precession and spin as totals (revolutions included)."""
        rows = []
        for k, a, t in self.matched():
            rows.append((k, [math.degrees(float(a[SIGNAL_OF_AXIS[ax]]) -
                                          float(t[SIGNAL_OF_AXIS[ax]])) for ax in AXES]))
        return rows

    def attitude_errors_deg(self):
        """[(sample_index, attitude error, roll error)] in deg, frame-independent (see
        ATTITUDE_ERROR_CONVENTION); the roll error is followed continuously over the pairs."""
        out = []
        roll = 0.0
        for k, a, t in self.matched():
            est = cone_dcm(*(float(a[SIGNAL_OF_AXIS[ax]]) for ax in AXES))
            tru = cone_dcm(*(float(t[SIGNAL_OF_AXIS[ax]]) for ax in AXES))
            angle, twist = attitude_error(est, tru)
            roll += math.remainder(twist - roll, 2.0 * math.pi)
            out.append((k, math.degrees(angle), math.degrees(roll)))
        return out

    def score(self, scenario=None, settings=None, fs=None):
        """A dict with the keys of `coneatt-sim --json` (plus "bus"), from this log."""
        fs = fs or self.sample_rate_hz()
        rows = self.errors_deg()
        status = self.status[-1] if self.status else None
        final_att = [a for a in self.attitude if int(a["FlagFinal"])]
        sid = self.scenario_id()
        scenario = scenario or (("S%d" % sid) if sid else None)
        sets = {k: None for k in SIM_SETTINGS_KEYS}
        sets["rate_hz"] = fs
        sets["correction"] = self.correction()
        sets["precision"] = "f32"
        sets["prefilter"] = "off"      # the firmware runs the update on the raw rates
        if settings:
            sets.update(settings)
        res = {"program": "tools/score", "scenario": scenario, "paper_table": None,
               "settings": sets}
        samples = int(status["SamplesProcessed"]) if status else None
        res["samples"] = samples
        res["updates"] = len(rows)
        last_index = rows[-1][0] if rows else None
        res["final_time_s"] = (last_index / fs) if (rows and fs) else None
        res["error_convention"] = ("estimate minus truth (deg); precession and spin as total "
                                   "angles, revolutions included; Attitude (0x200) matched to "
                                   "Truth (0x380) by SampleIndex; 'updates' = matched pairs")
        mx = [0.0, 0.0, 0.0]
        sg = [0.0, 0.0, 0.0]
        tm = [None, None, None]
        for k, e in rows:
            for i in range(3):
                if abs(e[i]) > mx[i]:
                    mx[i] = abs(e[i])
                    sg[i] = e[i]
                    tm[i] = (k / fs) if fs else None
        fin = rows[-1][1] if rows else [None, None, None]

        def triple(v):
            return {ax: v[i] for i, ax in enumerate(AXES)}
        nothing = not rows
        res["max_abs_err_deg"] = triple([None] * 3 if nothing else mx)
        res["max_signed_err_deg"] = triple([None] * 3 if nothing else sg)
        res["max_abs_err_time_s"] = triple(tm)
        res["final_err_deg"] = triple(fin)
        res["final_wrapped_err_deg"] = triple([None if v is None else
                                               (wrap_deg(v) if i != 1 else v)
                                               for i, v in enumerate(fin)])
        res["attitude_error_convention"] = ATTITUDE_ERROR_CONVENTION
        att = self.attitude_errors_deg()
        res["max_attitude_err_deg"] = max((a for _, a, _ in att), default=None)
        res["max_roll_err_deg"] = max((abs(r) for _, _, r in att), default=None)
        res["final_attitude_err_deg"] = att[-1][1] if att else None
        res["final_roll_err_deg"] = att[-1][2] if att else None
        res["roll_correction_deg"] = None        # internal to the library, not on the bus
        res["correction_skips"] = None
        lib_errors = int(status["LibraryErrors"]) if status else None
        aborted = (not self.end_of_run) or int(self.end_of_run[-1]["Reason"]) != 0 or \
            not final_att
        res["status"] = {
            "name": "ok" if lib_errors == 0 else ("unknown" if lib_errors is None
                                                  else "library_error"),
            "run": "ok" if (rows and not aborted and lib_errors == 0) else "failed",
            "counts": {} if samples is None else {"ok": samples},
            "non_ok": lib_errors, "first_error_sample": None,
            "filled_samples": sum(int(a["SubstitutedSamples"]) for a in self.attitude),
            "saturated_samples": int(status["Saturations"]) if status else None,
            "aborted": aborted}
        res["bus"] = self.bus_summary()
        return res

    def bus_summary(self):
        g = self.gyro_summary()
        status = self.status[-1] if self.status else None
        fw = None
        if status:
            fw = {k: int(status[k]) for k in (
                "SamplesProcessed", "LostSamples", "DuplicateSamples", "OutOfOrderSamples",
                "CrcErrors", "FrameErrors", "CounterErrors", "BusErrors", "RejectedCommands",
                "LibraryErrors", "TxErrors", "Saturations", "GyroFaults", "Health")}
        g.update({
            "frames": self.frames, "frames_by_name": dict(sorted(self.by_name.items())),
            "unknown_frames": self.unknown, "malformed_frames": self.malformed,
            "crc_errors": self.crc_bad,
            "counter_errors": {("0x%03X" % i): self.counter.errors(i)
                               for i in sorted(self.counter.last)},
            "attitude_frames": len(self.attitude), "truth_frames": len(self.truth),
            "final_attitude": any(int(a["FlagFinal"]) for a in self.attitude),
            "firmware_status": fw,
        })
        # frames lost: what the bus log shows missing vs what the firmware counted as lost
        if fw is not None:
            g["lost_samples_bus_vs_firmware"] = [g["samples_missing_on_bus"], fw["LostSamples"]]
        return g
