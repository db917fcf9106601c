"""coneatt_vm.py -- running processes on one CAN bus, for tools/sim_over_can and the end-to-end
tests (tests/e2e/*_guest.py). Standard library only (no python-can here: `import can` costs
seconds inside the VM; the tools that need it import it themselves).

Host side:  run_vcan_vm(argv, ...) runs a command through tools/vcan-vm (a throwaway QEMU guest
            with a real CAN FD vcan0 on a kernel without CAN, or directly on a host that has
            vcan) and returns (status, stdout, stderr, vm line).
Guest side: Session(workdir) starts the logger (tools/log), the firmware (coneatt-fw) and gyro
            sources on vcan0, each with stdout/stderr in workdir/<name>.out|.err, every wait
            bounded by a timeout, and writes what happened to workdir/session.json.
"""

import json
import os
import re
import signal
import subprocess
import sys
import time

TOOLS_DIR = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(TOOLS_DIR)
# build/host, or the tree named by CONEATT_HOST_BUILD (`make check`: the sanitized build/asan);
# tools/vcan-vm passes that variable and the sanitizers' options into the guest.
HOST_BUILD = os.environ.get("CONEATT_HOST_BUILD") or os.path.join(REPO, "build", "host")
VCAN_VM = os.path.join(TOOLS_DIR, "vcan-vm")
FW = os.path.join(HOST_BUILD, "coneatt-fw")
GYROSIM = os.path.join(HOST_BUILD, "coneatt-gyrosim")
CONEATT_SIM = os.path.join(HOST_BUILD, "coneatt-sim")


def venv_python():
    """The project venv's interpreter (what the tools need), else this one."""
    venv = os.path.join(REPO, ".venv", "bin", "python")
    return venv if os.access(venv, os.X_OK) else sys.executable


def tool(name):
    """argv prefix to run tools/<name> with the venv interpreter."""
    return [venv_python(), os.path.join(TOOLS_DIR, name)]


# ---- host side ----------------------------------------------------------------------------------
def run_vcan_vm(argv, timeout_s, smp=2, env=(), stream=False, force_vm=False):
    """Runs argv next to a vcan0 (tools/vcan-vm). Returns (status, stdout, stderr, vm_line);
    status 124 = timeout, 125 = the VM could not run. stream=True passes stdout through."""
    cmd = [sys.executable, VCAN_VM, "--smp", str(smp), "--timeout", str(int(timeout_s))]
    if force_vm:
        cmd.append("--force-vm")
    env = ("PYTHONDONTWRITEBYTECODE=1",) + tuple(env)      # outputs go only under build/
    for e in env:
        cmd += ["--env", e]
    cmd += ["--"] + list(argv)
    if stream:
        p = subprocess.run(cmd, cwd=REPO, stdin=subprocess.DEVNULL, stderr=subprocess.PIPE,
                           universal_newlines=True, timeout=timeout_s + 120)
        out = ""
    else:
        p = subprocess.run(cmd, cwd=REPO, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, universal_newlines=True,
                           timeout=timeout_s + 120)
        out = p.stdout
    vm_line = next((l for l in p.stderr.splitlines() if l.startswith("vcan-vm:")), "")
    return p.returncode, out, p.stderr, vm_line


def parse_counters(text, prefix):
    """{name: int} from a 'prefix k=v k=v' line of coneatt-fw/coneatt-gyrosim output."""
    m = re.search(r"^%s(.*)$" % re.escape(prefix), text, re.M)
    if not m:
        return None
    return {k: int(v) for k, v in re.findall(r"(\w+)=(\d+)", m.group(1))}


# ---- guest side -------------------------------------------------------------------------------
class SessionError(Exception):
    """A process of the session did not get ready (or could not start)."""


class Proc:
    def __init__(self, name, popen, out, err):
        self.name = name
        self.popen = popen
        self.out = out
        self.err = err
        self.status = None
        self.started = time.monotonic()
        self.elapsed = None


class Session:
    """Processes on one bus (guest side). Every wait has a timeout; overdue processes are killed
    and their status recorded as "timeout"."""

    def __init__(self, workdir, iface="vcan0"):
        self.workdir = os.path.abspath(workdir)
        self.iface = iface
        os.makedirs(self.workdir, exist_ok=True)
        self.procs = {}
        self.events = []
        self.t0 = time.monotonic()

    def note(self, text):
        self.events.append("%.3f %s" % (time.monotonic() - self.t0, text))

    def path(self, name):
        return os.path.join(self.workdir, name)

    def start(self, name, argv):
        out = self.path(name + ".out")
        err = self.path(name + ".err")
        with open(out, "w") as fo, open(err, "w") as fe:
            p = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=fo, stderr=fe,
                                 cwd=REPO)
        proc = Proc(name, p, out, err)
        self.procs[name] = proc
        self.note("start %s: %s" % (name, " ".join(argv)))
        return proc

    def wait(self, proc, timeout):
        try:
            proc.status = proc.popen.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            proc.popen.kill()
            proc.popen.wait()
            proc.status = "timeout"
        proc.elapsed = time.monotonic() - proc.started
        self.note("end %s: %s after %.2f s" % (proc.name, proc.status, proc.elapsed))
        return proc.status

    def signal(self, proc, signo=signal.SIGTERM):
        if proc.popen.poll() is None:
            proc.popen.send_signal(signo)
            self.note("signal %d to %s" % (signo, proc.name))

    def alive(self, proc):
        return proc.popen.poll() is None

    def wait_for(self, predicate, timeout, what):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if predicate():
                return True
            time.sleep(0.05)
        self.note("gave up waiting for %s after %g s" % (what, timeout))
        return False

    def text(self, proc, which="out"):
        try:
            with open(proc.out if which == "out" else proc.err) as f:
                return f.read()
        except OSError:
            return ""

    def start_logger(self, name, log_path, extra=(), timeout=150.0, wait=True):
        """tools/log -o log_path; returns once it records (or after timeout); wait=False
        returns at once (then wait_ready(proc))."""
        ready = self.path(name + ".ready")
        if os.path.exists(ready):
            os.unlink(ready)
        proc = self.start(name, tool("log") + ["-c", self.iface, "-o", log_path, "--force",
                                               "--ready-file", ready] + list(extra))
        proc.ready_file = ready
        if wait:
            self.wait_ready(proc, timeout)
        return proc

    def start_ready(self, name, argv, timeout=150.0, wait=False):
        """A tool with --ready-file/--go-file (tools/inject): started now, sends after go()."""
        proc = self.start(name, argv + ["--ready-file", self.path(name + ".ready"),
                                        "--go-file", self.path(name + ".go")])
        proc.ready_file = self.path(name + ".ready")
        proc.go_file = self.path(name + ".go")
        if wait:
            self.wait_ready(proc, timeout)
        return proc

    def wait_ready(self, proc, timeout=150.0, required=True):
        """Waits for proc's ready file (python-can imports take 4-40 s in the VM). Not ready in
        time, or exited: SessionError if required, else False."""
        ok = self.wait_for(lambda: os.path.exists(proc.ready_file) or not self.alive(proc),
                           timeout, "%s ready" % proc.name)
        ok = ok and self.alive(proc) and os.path.exists(proc.ready_file)
        self.note("%s ready" % proc.name if ok else "%s not ready" % proc.name)
        if not ok and required:
            raise SessionError("%s did not get ready within %g s (%s)" % (
                proc.name, timeout, (self.text(proc, "err").strip().splitlines() or
                                     ["exit %s" % proc.popen.poll()])[-1]))
        return ok

    def go(self, proc):
        with open(proc.go_file, "w") as f:
            f.write("go\n")
        self.note("go %s" % proc.name)

    def start_fw(self, name, args=(), timeout=20.0):
        """coneatt-fw --can IFACE args; returns once it prints 'running'; SessionError if it does
        not within timeout."""
        proc = self.start(name, [FW, "--can", self.iface] + list(args))
        if not self.wait_for(lambda: "running on" in self.text(proc) or not self.alive(proc),
                             timeout, "%s running" % name) or not self.alive(proc):
            raise SessionError("%s is not running (%s)" % (
                name, (self.text(proc, "err").strip().splitlines() or ["?"])[-1]))
        return proc

    def run(self, name, argv, timeout):
        return self.wait(self.start(name, argv), timeout)

    def sh(self, name, command, timeout=30.0):
        return self.run(name, ["sh", "-c", command], timeout)

    def finish(self, kill_after=5.0):
        """Stops whatever still runs (SIGTERM, then SIGKILL), writes session.json, returns it."""
        for proc in self.procs.values():
            if proc.status is None:
                if self.alive(proc):
                    self.signal(proc)
                self.wait(proc, kill_after)
        result = {"iface": self.iface, "events": self.events,
                  "procs": {n: {"status": p.status, "elapsed_s": p.elapsed,
                                "out": self.text(p, "out"), "err": self.text(p, "err")}
                            for n, p in self.procs.items()}}
        with open(self.path("session.json"), "w") as f:
            json.dump(result, f, indent=1)
        return result
