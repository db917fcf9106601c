#!/usr/bin/env python3
"""Runs the q31 target test (tests/q31/q31_target.c) on the host and on QEMU `microbit` (Cortex-M0)
and `mps2-an385` (Cortex-M3) (and `mps2-an386`, Cortex-M4F, when given), and requires every value line to be bit-identical (the twin is integer
only). Prints the instructions per RK4 step and the stack each image measured for itself.

usage: compare.py --host BIN --m0 ELF --m3 ELF [--m4f ELF] [--qemu qemu-system-arm] [--timeout S] [--json FILE]
Exit 0 when everything matches, 1 on any difference or failure; one line on stderr per problem.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

MACHINES = (("m0", "microbit", "Cortex-M0"), ("m3", "mps2-an385", "Cortex-M3"),
            ("m4f", "mps2-an386", "Cortex-M4F"))


def run(cmd, timeout):
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except (OSError, subprocess.TimeoutExpired) as e:
        return None, str(e)
    return p, None


def parse(text):
    """-> (value lines, ticks dict, stack dict, framed ok, count in end line)"""
    values, ticks, stack = [], {}, {}
    begin = end = False
    count = None
    for line in text.splitlines():
        if line == "q31_target begin":
            begin = True
        elif line.startswith("q31_target end "):
            end = True
            count = int(line.split()[2])
        elif line.startswith("Q31 "):
            values.append(line)
        elif line.startswith("TICKS "):
            _, key, v = line.split()
            ticks[key] = int(v)
        elif line.startswith("STACK "):
            _, key, v = line.split()
            stack[key] = int(v)
    return values, ticks, stack, begin and end, count


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--host", required=True)
    ap.add_argument("--m0", required=True)
    ap.add_argument("--m3", required=True)
    ap.add_argument("--m4f", help="optional: the mps2-an386 image")
    ap.add_argument("--qemu", default="qemu-system-arm")
    ap.add_argument("--timeout", type=float, default=120.0)
    ap.add_argument("--json")
    a = ap.parse_args()
    problems = []
    p, err = run([a.host], a.timeout)
    if p is None or p.returncode != 0:
        print("compare.py: host run failed: %s" % (err or "exit %d" % p.returncode), file=sys.stderr)
        return 1
    host_values, _, _, framed, count = parse(p.stdout)
    if not framed or count != len(host_values) or not host_values:
        print("compare.py: host output not framed or empty", file=sys.stderr)
        return 1
    result = {"value_lines": len(host_values), "targets": {}}
    for key, machine, core in MACHINES:
        elf = getattr(a, key)
        if elf is None:
            continue
        cmd = [a.qemu, "-M", machine, "-nographic", "-semihosting-config", "enable=on,target=native",
               "-icount", "shift=0", "-kernel", elf]
        p, err = run(cmd, a.timeout)
        if p is None:
            problems.append("%s: qemu did not run: %s" % (machine, err))
            continue
        values, ticks, stack, framed, count = parse(p.stdout)
        if p.returncode != 0:
            problems.append("%s: exit status %d (failed expectations or a fault)" % (machine, p.returncode))
        if not framed or count != len(values):
            problems.append("%s: output not framed (printed %d value lines)" % (machine, len(values)))
        diffs = [(h, t) for h, t in zip(host_values, values) if h != t]
        if len(values) != len(host_values) or diffs:
            problems.append("%s: %d of %d value lines differ from the host%s" % (
                machine, len(diffs) + abs(len(values) - len(host_values)), len(host_values),
                (": first host '%s' target '%s'" % diffs[0]) if diffs else ""))
        fig = {"machine": machine, "core": core, "identical": not diffs and len(values) == len(host_values)}
        if {"nops100000", "steps", "none.loop", "none.empty", "paper.loop", "paper.empty"} <= set(ticks):
            scale = 100000.0 / ticks["nops100000"]        # instructions per tick (calibrated)
            for mode in ("none", "paper"):
                fig["instructions_per_step_" + mode] = round(
                    (ticks[mode + ".loop"] - ticks[mode + ".empty"]) * scale / ticks["steps"])
            fig["instructions_per_tick"] = round(scale, 3)
            for prim in ("sincos", "atan2", "sqrt", "reciprocal"):
                if "prim." + prim in ticks:
                    fig["instructions_per_call_" + prim] = round(ticks["prim." + prim] * scale /
                                                                 (2 * ticks["steps"]))
        else:
            problems.append("%s: no instruction counts printed" % machine)
        fig["stack_update_bytes"] = stack.get("update_paper")
        result["targets"][key] = fig
        print("q31 %-10s (%s): %d value lines %s; instructions per RK4 step: none %s, paper %s; "
              "stack per update %s B" % (machine, core, len(values),
                                         "bit-identical to the host" if fig["identical"] else "DIFFER",
                                         fig.get("instructions_per_step_none"),
                                         fig.get("instructions_per_step_paper"),
                                         fig["stack_update_bytes"]))
        print("q31 %-10s primitives, instructions per call (with the loop): %s" % (machine, ", ".join(
            "%s %s" % (k[len("instructions_per_call_"):], v) for k, v in fig.items()
            if k.startswith("instructions_per_call_"))))
    if a.json:
        d = os.path.dirname(os.path.abspath(a.json))
        os.makedirs(d, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=d, prefix=".q31-", suffix=".json")
        with os.fdopen(fd, "w") as f:
            json.dump(result, f, indent=2)
        os.replace(tmp, a.json)
    for pr in problems:
        print("compare.py: " + pr, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
