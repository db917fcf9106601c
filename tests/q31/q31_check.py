#!/usr/bin/env python3
"""The q31 twin is integer only: checks its Cortex-M objects with nm (no soft-float helper, no libm
function referenced or defined) and, for the M4F object, with objdump (no FPU instruction).

usage: q31_check.py --nm NM --objdump OBJDUMP OBJ... (an object whose path contains "/m4f/" also
gets the FPU-instruction check). Exit 0 clean, 1 with one line per finding on stderr.
"""
import argparse
import re
import subprocess
import sys

# ARM EABI soft-float helpers (__aeabi_f*, __aeabi_d*, conversions to/from float), libgcc's generic
# soft-float names, and every libm function name of C99 (with f/l suffixes).
SOFT_FLOAT = re.compile(r"^(__aeabi_(f|d|[iu]2[fd]|l2[fd]|ul2[fd]|cf|cd)\w*|"
                        r"__\w*(sf|df)[0-9]\w*|__(float|fix)\w*)$")
LIBM = {"sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "exp", "exp2",
        "expm1", "log", "log2", "log10", "log1p", "pow", "sqrt", "cbrt", "hypot", "fabs", "floor",
        "ceil", "round", "lround", "llround", "trunc", "rint", "lrint", "nearbyint", "fmod",
        "remainder", "fma", "fmin", "fmax", "frexp", "ldexp", "modf", "scalbn", "copysign", "sincos",
        "nan", "isnan", "isinf", "finite"}
LIBM_ALL = LIBM | {n + "f" for n in LIBM} | {n + "l" for n in LIBM}
FPU_INSN = re.compile(r"\tv[a-z]+(\.f32|\.f64|\.32|\.64)?\s|\tvmrs|\tvmsr|\tvldr|\tvstr|\tvmov")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nm", required=True)
    ap.add_argument("--objdump", required=True)
    ap.add_argument("objs", nargs="+")
    a = ap.parse_args()
    findings = []
    for obj in a.objs:
        try:
            out = subprocess.run([a.nm, obj], capture_output=True, text=True, check=True).stdout
        except (OSError, subprocess.CalledProcessError) as e:
            print("q31_check.py: cannot read %s: %s" % (obj, e), file=sys.stderr)
            return 1
        names = [line.split()[-1] for line in out.splitlines() if line.split()]
        for n in names:
            if SOFT_FLOAT.match(n) or n in LIBM_ALL:
                findings.append("%s: references a float/libm symbol: %s" % (obj, n))
        if "/m4f/" in obj:
            dis = subprocess.run([a.objdump, "-d", obj], capture_output=True, text=True).stdout
            for line in dis.splitlines():
                if FPU_INSN.search(line + " "):
                    findings.append("%s: FPU instruction: %s" % (obj, line.strip()))
                    break
        print("q31-check %s: %d symbols, %s" % (obj, len(names),
              "no soft-float, libm or FPU use" if not any(f.startswith(obj) for f in findings)
              else "FLOAT USE FOUND"))
    for f in findings:
        print("q31_check.py: " + f, file=sys.stderr)
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
