"""vcan-vm's shared part: the pinned versions, the modules the guest needs, the cache, the
errors and the log (tools/vcan-vm)."""

import os
import sys
from pathlib import Path


# --------------------------------------------------------------------------
# Pinned, tested versions (Debian bookworm, amd64).
PIN_QEMU = ("qemu-system-x86", "1:7.2+dfsg-7+deb12u18+b3")
PIN_BUSYBOX = ("busybox-static", "1:1.35.0-4+deb12u1+b1")
# The kernel image package that linux-image-amd64 6.1.194-1 depends on.
PIN_KERNEL_META = ("linux-image-amd64", "6.1.194-1")
PIN_KERNEL = ("linux-image-6.1.0-58-amd64", "6.1.194-1")

# Modules the guest needs (dependencies are added automatically), and ones
# loaded only if the kernel has them.
REQUIRED_MODULES = ["virtio_pci", "9pnet_virtio", "9p", "can", "can_raw",
                    "can_dev", "vcan"]
OPTIONAL_MODULES = ["can_bcm", "can_gw", "can_isotp", "can_j1939"]

CACHE_FORMAT = 1          # bump when the cached kernel directory layout changes
DEFAULT_TIMEOUT = 600.0
QEMU = "qemu-system-x86_64"
QEMU_DATA = Path("/usr/share/qemu")

TOOLS_DIR = Path(__file__).resolve().parent.parent
GUEST_INIT = TOOLS_DIR / "vcan_vm" / "init"

VERBOSE = False


class VmError(Exception):
    """A failure of vcan-vm itself (not of CMD): one line, exit 125."""


class Interrupted(BaseException):
    def __init__(self, signum):
        super().__init__(signum)
        self.signum = signum


def log(msg):
    sys.stderr.write("vcan-vm: %s\n" % msg)
    sys.stderr.flush()


def vlog(msg):
    if VERBOSE:
        log(msg)


def cache_root():
    env = os.environ.get("VCAN_VM_CACHE")
    if env:
        return Path(env).resolve()
    return TOOLS_DIR.parent / "build" / "vcan-vm"
