"""vcan-vm's run: the host's own vcan if it has one, else CMD in a throwaway qemu guest with the
project mounted, its output streamed back, its exit status returned (tools/vcan-vm)."""

import errno
import os
import re
import shlex
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from collections import deque
from pathlib import Path

from vcan_vm import common
from vcan_vm.common import QEMU, QEMU_DATA, VmError, cache_root, log, vlog
from vcan_vm.image import setup


# --------------------------------------------------------------------------
# Host capability checks

def _ip(*args):
    ip = shutil.which("ip") or "/sbin/ip"
    try:
        return subprocess.call([ip] + list(args), stdin=subprocess.DEVNULL,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    except OSError:
        return 127


def host_has_vcan():
    """True if CMD can run directly: AF_CAN works and a CAN FD vcan0 is (made) up."""
    af_can = getattr(socket, "AF_CAN", None)
    if af_can is None:
        return False
    try:
        socket.socket(af_can, socket.SOCK_RAW, socket.CAN_RAW).close()
    except OSError:
        return False
    if not os.path.isdir("/sys/class/net/vcan0"):
        if not os.path.isdir("/sys/module/vcan"):
            if _ip("link", "add", "dev", "vcan-probe", "type", "vcan") != 0:
                return False
            _ip("link", "del", "dev", "vcan-probe")
        if _ip("link", "add", "dev", "vcan0", "type", "vcan") != 0:
            return False
    mtu_file = Path("/sys/class/net/vcan0/mtu")
    try:
        if int(mtu_file.read_text()) != 72:
            _ip("link", "set", "vcan0", "mtu", "72")
        _ip("link", "set", "vcan0", "up")
        if int(mtu_file.read_text()) != 72:
            vlog("host vcan0 is not CAN FD (mtu 72) and cannot be made so; using the VM")
            return False
    except (OSError, ValueError):
        return False
    return True


def pick_accel(requested):
    if requested in ("kvm", "tcg"):
        return requested
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("flags"):
                    flags = line.split(":", 1)[1].split()
                    break
            else:
                flags = []
    except OSError:
        flags = []
    if "vmx" not in flags and "svm" not in flags:
        return "tcg"
    try:
        os.close(os.open("/dev/kvm", os.O_RDWR | os.O_CLOEXEC))
    except OSError:
        return "tcg"
    return "kvm"




def project_dir():
    cwd = os.getcwd()
    try:
        r = subprocess.run(["git", "rev-parse", "--show-toplevel"], cwd=cwd,
                           stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                           universal_newlines=True)
        if r.returncode == 0 and r.stdout.strip():
            return os.path.realpath(r.stdout.strip())
    except OSError:
        pass
    return os.path.realpath(cwd)


def guest_path():
    """Host PATH with pyenv shims replaced by the real interpreter's bin dir."""
    pyenv_root = os.path.normpath(os.environ.get("PYENV_ROOT")
                                  or os.path.expanduser("~/.pyenv"))
    real_bin = os.path.dirname(sys.executable) if sys.executable else None
    out = []
    for d in os.environ.get("PATH", "").split(":"):
        if not d:
            continue
        n = os.path.normpath(d)
        if n.startswith(pyenv_root + "/"):
            rel = n[len(pyenv_root) + 1:]
            if rel == "shims" or rel.endswith("/shims"):
                d = real_bin          # a shim would cost seconds per call in the guest
            elif rel == "libexec" or rel.startswith("plugins/"):
                continue              # added to PATH by pyenv itself while running us
        if d and d not in out:
            out.append(d)
    for d in ("/usr/local/sbin", "/usr/local/bin", "/usr/sbin", "/usr/bin", "/sbin", "/bin"):
        if d not in out:
            out.append(d)
    out.append("/run/vcan-vm/bin")  # busybox applets, last resort
    return ":".join(out)


# passed into the guest whenever set (make check runs the sanitized host programs of
# CONEATT_HOST_BUILD, whose sanitizer options name report files under the project directory)
PASSED_THROUGH = ("CONEATT_HOST_BUILD", "ASAN_OPTIONS", "UBSAN_OPTIONS", "LSAN_OPTIONS")


def write_ctl(ctl, argv, envs, proj):
    env = {}
    env["PATH"] = guest_path()
    for name in ("HOME", "USER", "LOGNAME", "LANG", "LC_ALL", "TZ", "TERM"):
        if os.environ.get(name):
            env[name] = os.environ[name]
    env.setdefault("HOME", "/root" if os.geteuid() == 0 else "/tmp")
    env.setdefault("LANG", "C.UTF-8")
    env["VCAN_VM"] = "vm"
    for name in PASSED_THROUGH:               # make check: the sanitized tree and its options
        if os.environ.get(name):
            env[name] = os.environ[name]
    for spec in envs:
        if "=" in spec:
            k, v = spec.split("=", 1)
            env[k] = v
        elif spec in os.environ:
            env[spec] = os.environ[spec]
    cwd = os.getcwd()
    lines = ["# written by tools/vcan-vm"]
    for k, v in env.items():
        if not re.match(r"^[A-Za-z_][A-Za-z0-9_]*$", k):
            raise VmError("bad variable name for --env: %r" % k)
        lines.append("export %s=%s" % (k, shlex.quote(v)))
    lines.append("cd -- %s || exit 125" % shlex.quote(cwd))
    lines.append("exec " + " ".join(shlex.quote(a) for a in argv))
    (ctl / "run.sh").write_text("\n".join(lines) + "\n")
    (ctl / "guest.conf").write_text("VM_PROJ=%s\nVM_HOSTNAME=vcan-vm\n" % shlex.quote(proj))


def qemu_argv(accel, kdir, info, initrd, ctl, proj, mem, smp):
    fs = "local,security_model=none,multidevs=remap"
    argv = [QEMU, "-M", "q35", "-smp", str(smp), "-m", str(mem),
            "-nodefaults", "-no-user-config", "-display", "none", "-no-reboot",
            "-chardev", "stdio,id=con,signal=off", "-serial", "chardev:con",
            "-virtfs", "%s,path=%s,mount_tag=vcanctl" % (fs, ctl),
            "-virtfs", "%s,path=/,mount_tag=vcanroot,readonly=on" % fs,
            "-virtfs", "%s,path=%s,mount_tag=vcanproj" % (fs, proj)]
    if accel == "kvm":
        argv += ["-accel", "kvm", "-cpu", "host"]
    else:
        argv += ["-accel", "tcg", "-cpu", "max"]
    # cryptomgr.notests saves ~1 s of crypto self-tests under TCG.
    append = ("console=ttyS0 quiet loglevel=3 panic=-1 rdinit=/init mitigations=off "
              "cryptomgr.notests 8250.nr_uarts=1 i8042.noaux i8042.nokbd i8042.nopnp")
    if common.VERBOSE:
        append += " vcanvm.trace"
    if info.get("boot") == "pvh":
        argv += ["-bios", str(QEMU_DATA / "qboot.rom"), "-kernel", str(kdir / "vmlinux")]
    else:
        argv += ["-kernel", str(kdir / "vmlinuz")]
    argv += ["-initrd", str(initrd), "-append", append]
    return argv


class Tail:
    """Copy a growing file to an output stream."""

    def __init__(self, path, out):
        self.path, self.out, self.f = path, out, None

    def pump(self):
        if self.f is None:
            try:
                self.f = open(self.path, "rb")
            except OSError:
                return
        while True:
            chunk = self.f.read(65536)
            if not chunk:
                break
            try:
                self.out.write(chunk)
                self.out.flush()
            except BrokenPipeError:
                pass

    def close(self):
        if self.f:
            self.f.close()


def kill_group(proc):
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except OSError:
        pass


def run_vm(argv, opts):
    t_start = time.monotonic()
    proj = project_dir()
    if proj == os.path.realpath("/"):
        raise VmError("the project directory cannot be /")
    accel = pick_accel(opts["accel"])
    kdir, info, initrd = setup()
    t_start = time.monotonic()  # --timeout bounds boot + CMD, not the one-time setup
    ctl = Path(tempfile.mkdtemp(prefix="vcan-vm-"))
    os.chmod(ctl, 0o755)
    console = deque(maxlen=200)
    state = {"error": None, "up": None, "done": None}
    try:
        write_ctl(ctl, argv, opts["env"], proj)
        qargv = qemu_argv(accel, kdir, info, initrd, ctl, proj, opts["mem"], opts["smp"])
        vlog("qemu: " + " ".join(shlex.quote(a) for a in qargv))
        t_boot = time.monotonic()
        try:
            proc = subprocess.Popen(qargv, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                    stderr=subprocess.PIPE, start_new_session=True)
        except OSError as e:
            raise VmError("cannot start %s: %s" % (QEMU, e))
        qemu_err = []

        def read_console():
            for raw in proc.stdout:
                line = raw.decode(errors="replace").rstrip("\r\n")
                if line.startswith("@@VCANVM-UP@@"):
                    state["up"] = time.monotonic()
                    log("%s, kernel %s, vcan0 up in %.1f s"
                        % (accel, info["release"], state["up"] - t_boot))
                elif line.startswith("@@VCANVM-ERROR@@"):
                    state["error"] = line.split(None, 1)[1] if " " in line else "?"
                elif line.startswith("@@VCANVM-DONE@@"):
                    state["done"] = time.monotonic()
                else:
                    console.append(line)
                    if common.VERBOSE:
                        sys.stderr.write("[guest] %s\n" % line)
                        sys.stderr.flush()

        def read_err():
            for raw in proc.stderr:
                qemu_err.append(raw.decode(errors="replace").rstrip("\n"))

        threads = [threading.Thread(target=read_console, daemon=True),
                   threading.Thread(target=read_err, daemon=True)]
        for t in threads:
            t.start()
        outs = [Tail(ctl / "stdout", sys.stdout.buffer), Tail(ctl / "stderr", sys.stderr.buffer)]
        deadline = t_start + opts["timeout"]
        timed_out = False
        try:
            while proc.poll() is None:
                for t in outs:
                    t.pump()
                if time.monotonic() > deadline:
                    timed_out = True
                    kill_group(proc)
                    proc.wait()
                    break
                time.sleep(0.05)
        except BaseException:
            kill_group(proc)
            proc.wait()
            raise
        for t in threads:
            t.join(2)
        for t in outs:
            t.pump()
            t.close()
        (cache_root() / "last-console.log").write_text("\n".join(console) + "\n")
        if timed_out:
            log("timeout: CMD did not finish within %g s; killed qemu" % opts["timeout"])
            return 124
        status_file = ctl / "status"
        if state["error"]:
            raise VmError("guest: " + state["error"])
        if not status_file.is_file():
            msg = "the VM ended without running CMD to completion (qemu exit %s)" % proc.returncode
            tail = [l for l in qemu_err if l.strip()][-5:] + list(console)[-15:]
            for line in tail:
                sys.stderr.write("    %s\n" % line)
            raise VmError(msg + "; console log: %s" % (cache_root() / "last-console.log"))
        try:
            status = int(status_file.read_text().strip())
        except ValueError:
            raise VmError("the guest wrote an unreadable exit status")
        vlog("CMD exited %d; total %.1f s" % (status, time.monotonic() - t_start))
        return status
    finally:
        shutil.rmtree(ctl, ignore_errors=True)


def run_direct(argv, opts):
    log("host kernel has vcan, running directly")
    try:
        proc = subprocess.Popen(argv, start_new_session=True, stdin=subprocess.DEVNULL,
                                env=dict(os.environ, VCAN_VM="host"))
    except OSError as e:
        log("cannot run %s: %s" % (argv[0], e))
        return 127 if e.errno == errno.ENOENT else 126
    try:
        try:
            rc = proc.wait(timeout=opts["timeout"])
        except subprocess.TimeoutExpired:
            kill_group(proc)
            proc.wait()
            log("timeout: CMD did not finish within %g s; killed it" % opts["timeout"])
            return 124
    except BaseException:
        kill_group(proc)
        proc.wait()
        raise
    return 128 - rc if rc < 0 else rc


# --------------------------------------------------------------------------
