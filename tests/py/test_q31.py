"""The fixed-point twin _q31 on the targets (part of `make test`): bit-identical results on the host,
QEMU microbit (Cortex-M0), mps2-an385 (Cortex-M3) and mps2-an386 (Cortex-M4F) (tests/q31/compare.py), and no float or libm
use in its Cortex-M objects (tests/q31/q31_check.py, what `make q31-check` runs).

The images and objects are built by `make test` (Q31_TEST_PREREQS in tests/q31/module.mk); a missing
one fails the test rather than skipping it.
"""
import shutil
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
BUILD = REPO / "build"
HOST = BUILD / "host" / "q31" / "q31_target"
M0 = BUILD / "q31" / "m0" / "q31_target.elf"
M3 = BUILD / "q31" / "m3" / "q31_target.elf"
M4F = BUILD / "q31" / "m4f" / "q31_target.elf"
OBJS = [BUILD / "q31" / core / "obj" / "lib" / "coneatt" / "src" / (part + ".o")
        for core in ("m0", "m3", "m4f") for part in ("coneatt_q31", "coneatt_q31_eq", "coneatt_q31_prim")]


def _require(paths):
    missing = [str(p.relative_to(REPO)) for p in paths if not p.is_file()]
    assert not missing, "not built: %s" % ", ".join(missing)


def test_q31_bit_identical_on_m0_m3_m4f_and_host():
    _require([HOST, M0, M3, M4F])
    assert shutil.which("qemu-system-arm"), "qemu-system-arm missing"
    p = subprocess.run([sys.executable, str(REPO / "tests" / "q31" / "compare.py"), "--host", str(HOST),
                        "--m0", str(M0), "--m3", str(M3), "--m4f", str(M4F)], capture_output=True, text=True, timeout=600)
    print(p.stdout)
    assert p.returncode == 0, p.stderr
    assert p.stdout.count("bit-identical to the host") == 3


def test_q31_objects_use_no_float():
    _require(OBJS)
    p = subprocess.run([sys.executable, str(REPO / "tests" / "q31" / "q31_check.py"),
                        "--nm", "arm-none-eabi-nm", "--objdump", "arm-none-eabi-objdump"] +
                       [str(o) for o in OBJS], capture_output=True, text=True, timeout=120)
    print(p.stdout)
    assert p.returncode == 0, p.stderr
