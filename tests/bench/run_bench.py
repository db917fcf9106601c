#!/usr/bin/env python3
"""run_bench.py -- `make bench`: run every benchmark of coneatt, print a table, write bench.json.

Figures only: nothing here asserts a time or an instruction count, and a slow machine never fails
the run. The exit status is non-zero only when something that must run could not be built or run
at all (a benchmark binary or image missing, crashing, timing out, or printing no result).
Optional inputs (coneatt-sim, the firmware image, the vcan end-to-end set-up) are reported as
"not measured"/"not built" with the reason when absent.

Standard library only.
"""

import argparse
import datetime
import json
import os
import platform
import subprocess
import sys
import time

from sections.accuracy import AccuracySection
from sections.common import Runner
from sections.e2e import E2eSection
from sections.host import HostSection
from sections.target import TargetSection


def write_atomic(path, text):
    """Writes text to path through a temporary file beside it and a rename."""
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


class Bench(Runner, HostSection, TargetSection, AccuracySection, E2eSection):
    """The sections in tests/bench/sections/, run in order by main()."""

    # ---- all ------------------------------------------------------------------------------
    def main(self):
        os.makedirs(self.out, exist_ok=True)
        self.say("coneatt benchmark -- figures only, no pass/fail on timing (%s)" %
                 datetime.datetime.now().isoformat(timespec="seconds"))
        meta = {"date": datetime.datetime.now().isoformat(timespec="seconds"),
                "host": platform.node(), "machine": platform.machine(),
                "python": platform.python_version()}
        try:
            meta["git_commit"] = subprocess.run(
                ["git", "rev-parse", "HEAD"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                universal_newlines=True).stdout.strip()
            meta["git_worktree_dirty"] = bool(subprocess.run(
                ["git", "status", "--porcelain", "--untracked-files=no"], stdout=subprocess.PIPE,
                stderr=subprocess.DEVNULL, universal_newlines=True).stdout.strip())
        except OSError:
            pass
        try:
            meta["cpu"] = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo")
                                if l.startswith("model name")), "")
            meta["cpus"] = os.cpu_count()
        except OSError:
            pass
        self.results["meta"] = meta
        steps = (self.host_wallclock, self.host_callgrind, self.target, self.footprint,
                 self.accuracy, self.e2e)
        only = [w for w in self.args.only.split(",") if w]
        for step in steps:
            if only and step.__name__ not in only:
                continue
            try:
                step()
            except Exception as e:  # a bug or an unexpected output: report it, go on
                self.fail(step.__name__, "%s: %s" % (type(e).__name__, e))
        meta["duration_s"] = round(time.monotonic() - self.t_start, 1)
        self.results["failures"] = self.failures
        path = os.path.join(self.out, "bench.json")
        write_atomic(path, json.dumps(self.results, indent=2, sort_keys=False) + "\n")
        write_atomic(os.path.join(self.out, "bench.txt"), "\n".join(self.lines) + "\n")
        self.say("")
        self.say("wrote %s (and bench.txt); %.0f s%s" % (
            path, meta["duration_s"],
            "" if not self.failures else "; could not run: " + "; ".join(self.failures)))
        return 1 if self.failures else 0


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default="build", help="the build folder (default build)")
    ap.add_argument("--out", default="build/bench", help="bench outputs (default build/bench)")
    ap.add_argument("--qemu", default="qemu-system-arm")
    ap.add_argument("--timeout", type=float, default=120.0, help="per QEMU run (s)")
    ap.add_argument("--arm-prefix", default="arm-none-eabi-")
    ap.add_argument("--m4f-lib-objs", default="", help="the M4F library objects (space separated)")
    ap.add_argument("--m4f-elfs", default="", help="the project's M4F images (M4F_ELFS)")
    ap.add_argument("--only", default="",
                    help="comma-separated sections to run (host_wallclock, host_callgrind, target, "
                         "footprint, accuracy, e2e); default all")
    return ap.parse_args(argv)


if __name__ == "__main__":
    sys.exit(Bench(parse_args(sys.argv[1:])).main())
