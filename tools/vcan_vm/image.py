"""vcan-vm --setup: the host packages (apt, pinned), the guest kernel (a Debian package unpacked,
the module closure, the uncompressed vmlinux) and the busybox initramfs, cached in
build/vcan-vm (tools/vcan-vm)."""

import fcntl
import hashlib
import json
import lzma
import os
import re
import shlex
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib
from pathlib import Path

from vcan_vm.common import (CACHE_FORMAT, GUEST_INIT, OPTIONAL_MODULES, PIN_BUSYBOX, PIN_KERNEL,
                            PIN_KERNEL_META, PIN_QEMU, QEMU, QEMU_DATA, REQUIRED_MODULES, VmError,
                            cache_root, log, vlog)


# --------------------------------------------------------------------------
# apt

def run_logged(argv, logfile, env=None):
    """Run argv with output appended to logfile; True on success."""
    vlog("running: " + " ".join(shlex.quote(a) for a in argv))
    with open(logfile, "ab") as out:
        out.write(("\n$ %s\n" % " ".join(argv)).encode())
        out.flush()
        rc = subprocess.call(argv, stdin=subprocess.DEVNULL, stdout=out,
                             stderr=subprocess.STDOUT, env=env)
    return rc == 0


def log_tail(logfile, n=15):
    try:
        lines = Path(logfile).read_text(errors="replace").splitlines()
    except OSError:
        return
    for line in lines[-n:]:
        sys.stderr.write("    %s\n" % line)


def apt_env():
    env = dict(os.environ)
    env["DEBIAN_FRONTEND"] = "noninteractive"
    env["LC_ALL"] = "C"
    return env


def apt_versions(pkg):
    """(candidate, [versions in the version table]) as apt-cache sees them."""
    try:
        out = subprocess.run(["apt-cache", "policy", pkg], stdout=subprocess.PIPE,
                             stderr=subprocess.DEVNULL, env=apt_env(),
                             universal_newlines=True).stdout
    except OSError:
        return None, []
    cand = None
    versions = []
    in_table = False
    for line in out.splitlines():
        s = line.strip()
        if s.startswith("Candidate:"):
            cand = s.split(":", 1)[1].strip()
            if cand == "(none)":
                cand = None
        elif s.startswith("Version table:"):
            in_table = True
        elif in_table:
            m = re.match(r"^(?:\*\*\* )?(\S+) -?\d+$", s)
            if m:
                versions.append(m.group(1))
    return cand, versions


class Apt:
    def __init__(self, logfile):
        self.logfile = logfile
        self.updated = False

    def check_tools(self, what):
        if os.geteuid() != 0:
            raise VmError("%s is needed and must be installed as root "
                          "(run `sudo tools/vcan-vm --setup` once)" % what)
        if not shutil.which("apt-get"):
            raise VmError("%s is needed but apt-get is not available to install it" % what)

    def update(self):
        if self.updated:
            return
        self.updated = True
        log("apt-get update (log: %s)" % self.logfile)
        if not run_logged(["apt-get", "update", "-o", "DPkg::Lock::Timeout=900"],
                          self.logfile, env=apt_env()):
            log_tail(self.logfile)
            raise VmError("apt-get update failed (log: %s)" % self.logfile)

    def pinned(self, pkg, version):
        """Return the version to fetch: the pin, or fail loudly."""
        cand, versions = apt_versions(pkg)
        if version not in versions and not self.updated:
            self.update()
            cand, versions = apt_versions(pkg)
        if version in versions:
            return version
        if os.environ.get("VCAN_VM_UNPINNED") == "1" and cand:
            log("WARNING: %s %s is not offered; using %s because VCAN_VM_UNPINNED=1"
                % (pkg, version, cand))
            return cand
        raise VmError(
            "apt offers %s %s, but vcan-vm was tested with %s; test the new version and "
            "update the pin in tools/vcan-vm (or set VCAN_VM_UNPINNED=1 to try it)"
            % (pkg, ", ".join(versions) if versions else "no version at all", version))

    def install(self, pins):
        self.check_tools(", ".join(p for p, _ in pins))
        specs = ["%s=%s" % (p, self.pinned(p, v)) for p, v in pins]
        log("installing %s (log: %s)" % (" ".join(specs), self.logfile))
        if not run_logged(["apt-get", "install", "-y", "--no-install-recommends",
                           "-o", "DPkg::Lock::Timeout=900"] + specs,
                          self.logfile, env=apt_env()):
            log_tail(self.logfile)
            raise VmError("apt-get install %s failed (log: %s)"
                          % (" ".join(specs), self.logfile))

    def download(self, pkg, version, dest_dir):
        log("downloading %s=%s (log: %s)" % (pkg, version, self.logfile))
        os.chmod(dest_dir, 0o777)  # apt's download sandbox user writes here
        argv = ["apt-get", "download", "-o", "DPkg::Lock::Timeout=900",
                "%s=%s" % (pkg, version)]
        with open(self.logfile, "ab") as out:
            out.write(("\n$ %s\n" % " ".join(argv)).encode())
            out.flush()
            rc = subprocess.call(argv, cwd=dest_dir, stdin=subprocess.DEVNULL,
                                 stdout=out, stderr=subprocess.STDOUT, env=apt_env())
        debs = sorted(Path(dest_dir).glob("*.deb"))
        if rc != 0 or not debs:
            log_tail(self.logfile)
            raise VmError("apt-get download %s=%s failed (log: %s)"
                          % (pkg, version, self.logfile))
        return debs[0], version


def dpkg_version(pkg):
    try:
        r = subprocess.run(["dpkg-query", "-W", "-f", "${Status}\t${Version}", pkg],
                           stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                           universal_newlines=True)
    except OSError:
        return None
    if r.returncode != 0 or "\t" not in r.stdout:
        return None
    status, version = r.stdout.split("\t", 1)
    return version if status.endswith(" installed") else None


# --------------------------------------------------------------------------
# ELF helpers (64-bit little endian only)

def elf_check(data, what):
    if data[:4] != b"\x7fELF" or data[4] != 2 or data[5] != 1:
        raise VmError("%s is not a 64-bit little-endian ELF file" % what)


def elf_section(data, wanted, what):
    elf_check(data, what)
    shoff, = struct.unpack_from("<Q", data, 0x28)
    shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x3A)

    def sh(i):
        return struct.unpack_from("<IIQQQQ", data, shoff + i * shentsize)

    strtab_off = sh(shstrndx)[4]
    for i in range(shnum):
        name_off, _type, _flags, _addr, off, size = sh(i)
        end = data.index(b"\0", strtab_off + name_off)
        if data[strtab_off + name_off:end].decode() == wanted:
            return data[off:off + size]
    return None


def elf_has_interp(path):
    with open(path, "rb") as f:
        data = f.read(4096)
    elf_check(data, str(path))
    phoff, = struct.unpack_from("<Q", data, 0x20)
    phentsize, phnum = struct.unpack_from("<HH", data, 0x36)
    for i in range(phnum):
        off = phoff + i * phentsize
        if off + 4 <= len(data) and struct.unpack_from("<I", data, off)[0] == 3:  # PT_INTERP
            return True
    return False


def elf_has_pvh_note(data):
    """Does this vmlinux carry XEN_ELFNOTE_PHYS32_ENTRY (what qemu's PVH loader needs)?"""
    elf_check(data, "vmlinux")
    phoff, = struct.unpack_from("<Q", data, 0x20)
    phentsize, phnum = struct.unpack_from("<HH", data, 0x36)
    for i in range(phnum):
        p_type, _fl, p_off, _va, _pa, p_filesz = struct.unpack_from(
            "<IIQQQQ", data, phoff + i * phentsize)
        if p_type != 4:  # PT_NOTE
            continue
        pos, end = p_off, p_off + p_filesz
        while pos + 12 <= end:
            namesz, descsz, ntype = struct.unpack_from("<III", data, pos)
            name = data[pos + 12:pos + 12 + namesz].rstrip(b"\0")
            if name == b"Xen" and ntype == 18:
                return True
            pos += 12 + ((namesz + 3) & ~3) + ((descsz + 3) & ~3)
    return False


def modinfo(path):
    sec = elf_section(Path(path).read_bytes(), ".modinfo", str(path))
    info = {}
    for item in (sec or b"").split(b"\0"):
        if b"=" in item:
            k, v = item.decode(errors="replace").split("=", 1)
            info.setdefault(k, v)
    return info


def extract_vmlinux(vmlinuz):
    """Find the compressed payload in a bzImage and inflate it (the method of
    the kernel's scripts/extract-vmlinux)."""
    data = Path(vmlinuz).read_bytes()

    def xz(blob):
        return lzma.LZMADecompressor(format=lzma.FORMAT_XZ).decompress(blob)

    def gz(blob):
        return zlib.decompressobj(16 + zlib.MAX_WBITS).decompress(blob)

    def zst(blob):
        if not shutil.which("zstd"):
            raise VmError("the kernel is zstd-compressed and the zstd tool is missing")
        return subprocess.run(["zstd", "-dcq"], input=blob, stdout=subprocess.PIPE,
                              stderr=subprocess.DEVNULL).stdout

    for magic, fn in ((b"\xfd7zXZ\x00", xz), (b"\x28\xb5\x2f\xfd", zst),
                      (b"\x1f\x8b\x08", gz)):
        pos = data.find(magic)
        while pos >= 0:
            try:
                out = fn(data[pos:])
            except (lzma.LZMAError, zlib.error, EOFError):
                out = b""
            if out[:4] == b"\x7fELF":
                return out
            pos = data.find(magic, pos + 1)
    raise VmError("could not find a compressed vmlinux inside %s" % vmlinuz)


# --------------------------------------------------------------------------
# initramfs (cpio "newc")

class Cpio:
    def __init__(self):
        self.parts = []
        self.ino = 1

    def _entry(self, name, mode, data=b"", rdev=(0, 0)):
        namb = name.encode() + b"\0"
        hdr = "070701" + "".join("%08X" % v for v in (
            self.ino, mode, 0, 0, 1, 0, len(data), 0, 0, rdev[0], rdev[1], len(namb), 0))
        self.ino += 1
        blob = hdr.encode() + namb
        blob += b"\0" * (-len(blob) % 4)
        blob += data
        blob += b"\0" * (-len(blob) % 4)
        self.parts.append(blob)

    def dir(self, name):
        self._entry(name, 0o040755)

    def file(self, name, data, mode=0o644):
        self._entry(name, 0o100000 | mode, data)

    def chardev(self, name, major, minor, mode=0o600):
        self._entry(name, 0o020000 | mode, rdev=(major, minor))

    def finish(self):
        self._entry("TRAILER!!!", 0)
        out = b"".join(self.parts)
        return out + b"\0" * (-len(out) % 512)


def find_static_busybox():
    for cand in ("/bin/busybox", "/usr/bin/busybox", "/usr/sbin/busybox"):
        if os.path.isfile(cand):
            try:
                if not elf_has_interp(cand):
                    return cand
            except VmError:
                pass
    return None


def build_initramfs(kdir, busybox, dest):
    c = Cpio()
    for d in ("bin", "dev", "proc", "sys", "ctl", "newroot", "lib", "lib/modules"):
        c.dir(d)
    c.chardev("dev/console", 5, 1)
    c.chardev("dev/null", 1, 3, 0o666)
    c.file("bin/busybox", Path(busybox).read_bytes(), 0o755)
    c.file("init", GUEST_INIT.read_bytes(), 0o755)
    load = (kdir / "modules" / "load.list").read_text()
    c.file("lib/modules/load.list", load.encode())
    for line in load.splitlines():
        fname = line.split()[1]
        c.file("lib/modules/" + fname, (kdir / "modules" / fname).read_bytes())
    tmp = dest.with_name(dest.name + ".tmp%d" % os.getpid())
    tmp.write_bytes(c.finish())
    os.replace(tmp, dest)


# --------------------------------------------------------------------------
# Setup: host packages, kernel cache, initramfs

def setup_lock(root):
    root.mkdir(parents=True, exist_ok=True)
    f = open(root / ".lock", "w")
    fcntl.flock(f, fcntl.LOCK_EX)
    return f


def ensure_host_packages(apt):
    need = []
    if not shutil.which(QEMU) or not (QEMU_DATA / "qboot.rom").is_file():
        need.append(PIN_QEMU)
    if not find_static_busybox():
        need.append(PIN_BUSYBOX)
    if need:
        apt.install(need)
        if not shutil.which(QEMU):
            raise VmError("%s still missing after installing %s" % (QEMU, PIN_QEMU[0]))
        if not find_static_busybox():
            raise VmError("no static busybox after installing %s" % PIN_BUSYBOX[0])
    for pkg, ver in (PIN_QEMU, PIN_BUSYBOX):
        have = dpkg_version(pkg)
        if have and have != ver:
            vlog("note: %s %s installed, tested with %s" % (pkg, have, ver))


def module_closure(moddir, builtin):
    """Map module name -> .ko path, and return the load list in dependency order."""
    by_name = {}
    for ko in moddir.rglob("*.ko"):
        by_name.setdefault(ko.name[:-3].replace("-", "_"), ko)
    order = []
    state = {}

    def visit(name, required, chain):
        name = name.replace("-", "_")
        if state.get(name) == "done":
            return True
        if name in builtin:
            state[name] = "done"
            return True
        if name not in by_name:
            if required:
                raise VmError("the guest kernel lacks module %s%s"
                              % (name, " (needed by %s)" % chain[-1] if chain else ""))
            return False
        if state.get(name) == "busy":
            raise VmError("module dependency loop at %s" % name)
        state[name] = "busy"
        deps = [d for d in modinfo(by_name[name]).get("depends", "").split(",") if d]
        for dep in deps:
            visit(dep, True, chain + [name])
        state[name] = "done"
        order.append((name, by_name[name], required))
        return True

    for m in REQUIRED_MODULES:
        visit(m, True, [])
    for m in OPTIONAL_MODULES:
        visit(m, False, [])
    return order


def cached_kernel(root, pkg):
    """(kdir, info) of a complete cache entry for kernel package pkg, or None."""
    release = pkg[len("linux-image-"):]
    kdir = root / ("kernel-" + release)
    want = {"format": CACHE_FORMAT, "package": pkg, "release": release,
            "modules": REQUIRED_MODULES + OPTIONAL_MODULES}
    try:
        info = json.loads((kdir / "info.json").read_text())
    except (OSError, ValueError):
        return None
    if all(info.get(k) == v for k, v in want.items()):
        return kdir, info
    return None


def choose_kernel(apt):
    """The kernel package to fetch: the pinned one, or fail loudly."""
    pkg, ver = PIN_KERNEL
    if not shutil.which("apt-get"):
        raise VmError("apt-get is not available to download the kernel package %s" % pkg)
    _, versions = apt_versions(pkg)
    if ver not in versions:
        apt.update()
        _, versions = apt_versions(pkg)
    if ver in versions:
        return pkg, ver
    meta, meta_ver = PIN_KERNEL_META
    cand, _ = apt_versions(meta)
    dep = None
    if cand:
        show = subprocess.run(["apt-cache", "show", "%s=%s" % (meta, cand)],
                              stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                              universal_newlines=True, env=apt_env()).stdout
        m = re.search(r"^Depends:.*?\b(linux-image-[0-9][^\s,]*) \(= ([^)]+)\)", show, re.M)
        if m:
            dep = (m.group(1), m.group(2))
    offered = "%s %s (%s %s)" % (meta, cand, dep[0], dep[1]) if dep else "no %s" % meta
    if dep and os.environ.get("VCAN_VM_UNPINNED") == "1":
        log("WARNING: using untested kernel %s %s because VCAN_VM_UNPINNED=1" % dep)
        return dep
    raise VmError(
        "apt offers %s, but vcan-vm was tested with %s %s (%s %s), which apt no longer "
        "offers; test the new kernel and update PIN_KERNEL* in tools/vcan-vm (or set "
        "VCAN_VM_UNPINNED=1 to try it)" % (offered, meta, meta_ver, PIN_KERNEL[0], PIN_KERNEL[1]))


def prepare_kernel(root, apt):
    """Return the cached kernel directory, fetching and extracting if needed."""
    hit = cached_kernel(root, PIN_KERNEL[0])
    if hit:
        return hit
    if os.environ.get("VCAN_VM_UNPINNED") == "1":
        for d in sorted(root.glob("kernel-*"), reverse=True):
            hit = cached_kernel(root, "linux-image-" + d.name[len("kernel-"):])
            if hit:
                return hit
    pkg, ver = choose_kernel(apt)
    release = pkg[len("linux-image-"):]
    kdir = root / ("kernel-" + release)
    want = {"format": CACHE_FORMAT, "package": pkg, "release": release,
            "modules": REQUIRED_MODULES + OPTIONAL_MODULES}
    t0 = time.monotonic()
    if kdir.exists():
        shutil.rmtree(kdir)
    work = Path(tempfile.mkdtemp(prefix=".fetch-", dir=str(root)))
    try:
        deb, got_ver = apt.download(pkg, ver, work)
        unpack = work / "x"
        log("unpacking %s" % deb.name)
        r = subprocess.run(["dpkg-deb", "-x", str(deb), str(unpack)],
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                           universal_newlines=True)
        if r.returncode != 0:
            raise VmError("dpkg-deb -x %s failed: %s" % (deb.name, r.stderr.strip()))
        vmlinuz = unpack / "boot" / ("vmlinuz-" + release)
        moddir = unpack / "lib" / "modules" / release
        if not vmlinuz.is_file() or not moddir.is_dir():
            raise VmError("%s does not contain vmlinuz-%s and its modules" % (deb.name, release))
        builtin = set()
        bfile = moddir / "modules.builtin"
        if bfile.is_file():
            for line in bfile.read_text().split():
                builtin.add(line.rsplit("/", 1)[-1][:-3].replace("-", "_"))
        order = module_closure(moddir, builtin)
        stage = work / "kernel"
        (stage / "modules").mkdir(parents=True)
        lines = []
        for name, ko, required in order:
            shutil.copyfile(ko, stage / "modules" / ko.name)
            lines.append("%s %s" % ("req" if required else "opt", ko.name))
        (stage / "modules" / "load.list").write_text("\n".join(lines) + "\n")
        shutil.copyfile(vmlinuz, stage / "vmlinuz")
        cfg = unpack / "boot" / ("config-" + release)
        if cfg.is_file():
            shutil.copyfile(cfg, stage / "config")
        vmlinux = extract_vmlinux(vmlinuz)
        boot = "pvh" if elf_has_pvh_note(vmlinux) else "bzimage"
        if boot == "pvh":
            (stage / "vmlinux").write_bytes(vmlinux)
        info = dict(want, version=got_ver, boot=boot,
                    loaded=[n for n, _, _ in order])
        (stage / "info.json").write_text(json.dumps(info, indent=1) + "\n")
        os.replace(stage, kdir)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    log("kernel %s (%s) cached in %s in %.1f s" % (release, info["version"], kdir,
                                                   time.monotonic() - t0))
    return kdir, info


def prepare_initramfs(kdir):
    busybox = find_static_busybox()
    if not busybox:
        raise VmError("no static busybox found (package %s)" % PIN_BUSYBOX[0])
    h = hashlib.sha256()
    h.update(GUEST_INIT.read_bytes())
    h.update((kdir / "modules" / "load.list").read_bytes())
    st = os.stat(busybox)
    h.update(("%s %d %d" % (busybox, st.st_size, st.st_mtime_ns)).encode())
    dest = kdir / ("initramfs-%s.cpio" % h.hexdigest()[:16])
    if not dest.is_file():
        for old in kdir.glob("initramfs-*.cpio"):
            old.unlink()
        build_initramfs(kdir, busybox, dest)
        vlog("built %s" % dest)
    return dest


def setup():
    root = cache_root()
    with setup_lock(root):
        apt = Apt(str(root / "setup.log"))
        ensure_host_packages(apt)
        kdir, info = prepare_kernel(root, apt)
        initrd = prepare_initramfs(kdir)
    return kdir, info, initrd


# --------------------------------------------------------------------------
# Running
