"""What every section of run_bench.py shares: the scenario/machine/variant lists and the helpers
that print, record a failure and run a command (the base class of run_bench.Bench)."""

import subprocess
import time


SCENARIOS = ["S%d" % i for i in range(1, 21)]
ROLL_SCENARIOS = ["S%d" % i for i in range(5, 13)]
ANGLES = ["precession", "nutation", "spin"]

MACHINES = [
    # key, QEMU machine, core, build folder
    ("mps2-an386", "Cortex-M4F (FPv4-SP, hard float)", "m4f"),
    ("mps2-an500", "Cortex-M7 (FPv5-D16, hard float)", "m7"),
    ("mps2-an385", "Cortex-M3 (soft float)", "m3"),
]

HOST_VARIANTS = [
    # key, bench-host variant, update function, loop function, null variant
    ("f32_none", "f32-none", "ConeattUpdate_f32", "BenchRunLoop_f32", "null-f32"),
    ("f32_paper", "f32-paper", "ConeattUpdate_f32", "BenchRunLoop_f32", "null-f32"),
    ("f64_none", "f64-none", "ConeattUpdate_f64", "BenchRunLoop_f64", "null-f64"),
    ("f64_paper", "f64-paper", "ConeattUpdate_f64", "BenchRunLoop_f64", "null-f64"),
    ("baseline_quat_f32", "quat", "BaselineQuatUpdate", "BenchRunLoopQuat", "null-quat"),
]
NULL_FUNCS = {"null-f32": "BenchNullUpdate_f32", "null-f64": "BenchNullUpdate_f64",
              "null-quat": "BenchNullUpdateQuat"}
NULL_LOOPS = {"null-f32": "BenchRunLoop_f32", "null-f64": "BenchRunLoop_f64",
              "null-quat": "BenchRunLoopQuat"}

IR_N = 20000


class Runner:
    def __init__(self, args):
        self.args = args
        self.build = args.build
        self.out = args.out
        self.results = {}
        self.failures = []      # things that had to run and did not
        self.lines = []         # the printed table
        self.t_start = time.monotonic()

    # ---- helpers --------------------------------------------------------------------------
    def fail(self, what, why):
        self.failures.append("%s: %s" % (what, why))
        self.say("  ** %s: %s" % (what, why))

    def say(self, text=""):
        print(text, flush=True)
        self.lines.append(text)

    def run(self, cmd, timeout, what):
        try:
            p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               timeout=timeout, universal_newlines=True)
        except subprocess.TimeoutExpired:
            self.fail(what, "timed out after %s s" % timeout)
            return None
        except OSError as e:
            self.fail(what, "could not start: %s" % e)
            return None
        if p.returncode != 0:
            tail = (p.stderr or p.stdout or "").strip().splitlines()[-3:]
            self.fail(what, "exit status %d%s" % (p.returncode,
                                                  (": " + " | ".join(tail)) if tail else ""))
            return None
        return p.stdout

    @staticmethod
    def bench_lines(text):
        """'BENCH key value...' lines -> {key: value string}."""
        out = {}
        for line in text.splitlines():
            if line.startswith("BENCH "):
                parts = line.split(None, 2)
                if len(parts) == 3:
                    out[parts[1]] = parts[2].strip()
        return out
