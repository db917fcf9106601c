"""Section 6: end to end over vcan in the guest (rates, latencies).

A mixin of run_bench.Bench: uses its helpers (say, fail, run, results, args, out, build)."""

import os
import re
import shutil
import statistics
import subprocess
import sys
import time


class E2eSection:
    # ---- 6. end to end -------------------------------------------------------------------------
    E2E_DURATION_S = 2
    E2E_LATENCY_RATE = 1000
    E2E_FAST_RATE = 100000
    E2E_SWEEP = [1000, 5000, 10000, 20000, 30000, 40000, 50000, 100000]

    @staticmethod
    def counters(path):
        out = {}
        try:
            with open(path) as f:
                for m in re.finditer(r"(\w+)=([-\d.]+)", f.read()):
                    out.setdefault(m.group(1), m.group(2))
        except OSError:
            pass
        return out

    def e2e_run_figures(self, edir, name, duration):
        fw = self.counters(os.path.join(edir, name + ".fw"))
        gs = self.counters(os.path.join(edir, name + ".gs"))
        if "samplesProcessed" not in fw or "sent" not in gs or "elapsed" not in gs:
            return None
        sent = int(gs["sent"])
        lost = sum(int(fw.get(k, 0)) for k in (
            "lostSamples", "substitutedSamples", "duplicateSamples", "outOfOrderSamples",
            "rxOverflowDrops", "overruns", "crcErrors", "frameErrors", "counterErrors"))
        lost += int(gs.get("dropped", 0))
        processed = int(fw["samplesProcessed"])
        elapsed = float(gs["elapsed"])
        return {
            "samples_sent": sent,
            "samples_processed": processed,
            "lost_or_damaged": lost + max(0, sent - processed),
            "zero_lost": lost == 0 and processed == sent,
            "elapsed_s": elapsed,
            "achieved_samples_per_s": round(sent / elapsed) if elapsed > 0 else None,
            "realtime_held": elapsed <= duration * 1.02 + 0.05,
            "gyro_frames": int(gs.get("gyroFrames", 0)),
        }

    @staticmethod
    def latencies_us(path):
        gyro = {}
        rows = []
        with open(path) as f:
            for line in f:
                p = line.split()
                if len(p) >= 3:
                    rows.append(p)
        for p in rows:
            if p[1] == "G":
                for k in range(int(p[3])):
                    gyro.setdefault(int(p[2]) + k, int(p[0]))
        lat = sorted((int(p[0]) - gyro[int(p[2])]) / 1000.0 for p in rows
                     if p[1] == "A" and int(p[2]) in gyro and int(p[2]) > 0)
        return lat

    def e2e(self):
        self.say("")
        need = [os.path.join(self.build, "host", "coneatt-fw"),
                os.path.join(self.build, "host", "coneatt-gyrosim"), "tools/vcan-vm"]
        missing = [p for p in need if not os.access(p, os.X_OK)]
        res = {"measured": False}
        self.results["end_to_end_vcan"] = res
        if missing:
            res["reason"] = "missing: " + ", ".join(missing)
            self.say("== 6. end-to-end: not measured (%s)" % res["reason"])
            return
        edir = os.path.join(self.out, "e2e")
        root = os.path.realpath(os.getcwd())
        if not all(os.path.realpath(p).startswith(root + os.sep) for p in (edir, need[0])):
            res["reason"] = ("the build folder is outside the project directory, and the VM "
                             "shares only the project directory (its /tmp is its own)")
            self.say("== 6. end-to-end: not measured (%s)" % res["reason"])
            return
        shutil.rmtree(edir, ignore_errors=True)
        os.makedirs(edir)
        py = os.path.realpath(sys.executable)
        cmd = ["tools/vcan-vm", "--smp", "2", "--timeout", "300", "--", "sh",
               "tests/bench/e2e_guest.sh", os.path.join(self.build, "host"), edir, py, str(self.E2E_DURATION_S),
               str(self.E2E_LATENCY_RATE), str(self.E2E_FAST_RATE)] + [str(r) for r in self.E2E_SWEEP]
        t0 = time.monotonic()
        try:
            p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               universal_newlines=True, timeout=400)
            vm_line = next((l for l in p.stderr.splitlines() if l.startswith("vcan-vm:")), "")
            rc = p.returncode
        except (OSError, subprocess.TimeoutExpired) as e:
            vm_line, rc = str(e), -1
        if rc != 0:
            res["reason"] = "tools/vcan-vm run failed (status %s) %s" % (rc, vm_line)
            self.say("== 6. end-to-end: not measured (%s)" % res["reason"])
            return
        sweep = {}
        for r in self.E2E_SWEEP:
            f = self.e2e_run_figures(edir, str(r), self.E2E_DURATION_S)
            if f is not None:
                sweep[str(r)] = f
        fast = self.e2e_run_figures(edir, "fast", self.E2E_DURATION_S)
        lat_run = self.e2e_run_figures(edir, "lat", self.E2E_DURATION_S)
        try:
            lat = self.latencies_us(os.path.join(edir, "lat.log"))
        except OSError:
            lat = []
        if not sweep or not lat:
            res["reason"] = "the VM ran but left no usable counters/log in %s" % edir
            self.say("== 6. end-to-end: not measured (%s)" % res["reason"])
            return
        ok = [int(r) for r, f in sweep.items() if f["zero_lost"] and f["realtime_held"]]
        contiguous = None
        for r in sorted(int(x) for x in sweep):
            f = sweep[str(r)]
            if not (f["zero_lost"] and f["realtime_held"]):
                break
            contiguous = r
        lost_any = [int(r) for r, f in sweep.items() if not f["zero_lost"]]
        res.update({
            "measured": True,
            "where": "inside tools/vcan-vm (%s): x86-64 guest under TCG, about 10x slower than "
                     "the host; vcan has no bit rate, so bus bandwidth is not a limit" % vm_line,
            "highest_rate_zero_lost_realtime_held_hz": max(ok) if ok else None,
            "highest_rate_zero_lost_realtime_held_at_it_and_below_hz": contiguous,
            "rates_with_lost_frames_hz": sorted(lost_any),
            "realtime_sweep": sweep,
            "fast_backpressure_run": fast,
            "latency_run": lat_run,
            "latency_sample_rate_hz": self.E2E_LATENCY_RATE,
            "latency_gyro_to_attitude_us_median": round(statistics.median(lat), 1),
            "latency_gyro_to_attitude_us_p99": round(lat[min(len(lat) - 1, int(0.99 * len(lat)))], 1),
            "latency_gyro_to_attitude_us_max": round(lat[-1], 1),
            "latency_pairs": len(lat),
            "vm_wall_s": round(time.monotonic() - t0, 1),
            "method": "coneatt-gyrosim --realtime sends %d s of a scenario (GyroFd, 5 samples per "
                      "CAN FD frame) to coneatt-fw on vcan0; a run counts as zero-lost when the "
                      "firmware's counters show every sent sample processed and no lost, "
                      "substituted, duplicate, out-of-order, overflowed or damaged sample/frame, "
                      "and as sustained when the sender kept real time (elapsed <= 1.02 x "
                      "duration). Latency: a logger socket stamps every GyroFd and Attitude frame "
                      "(SO_TIMESTAMPNS, kernel loopback time on vcan); latency = stamp of the "
                      "Attitude frame of sample s - stamp of the GyroFd frame carrying s, at %d Hz "
                      "with an Attitude frame on every update" % (
                          self.E2E_DURATION_S, self.E2E_LATENCY_RATE),
        })
        self.say("== 6. End to end over vcan (coneatt-gyrosim -> coneatt-fw -> bus), inside the "
                 "TCG x86 VM of tools/vcan-vm (~10x slower than the host)")
        self.say("  %-10s %10s %10s %8s %9s %12s" % ("rate Hz", "sent", "processed", "lost",
                                                     "elapsed", "real time"))
        for r, f in sorted(sweep.items(), key=lambda t: int(t[0])):
            self.say("  %-10s %10d %10d %8d %8.3fs %12s" % (
                r, f["samples_sent"], f["samples_processed"], f["lost_or_damaged"],
                f["elapsed_s"], "held" if f["realtime_held"] else
                "NOT held (%d/s)" % f["achieved_samples_per_s"]))
        self.say("  highest gyro rate with zero lost frames and real time held: %s Hz (%s Hz counting "
                 "only rates held at every lower rate too); rates with lost frames: %s. 'NOT held' "
                 "= the sender (same VM) fell behind, the offered rate was lower" % (
                     max(ok) if ok else "none", contiguous if contiguous else "none",
                     ", ".join(str(r) for r in sorted(lost_any)) or "none (up to the firmware's "
                     "100 kHz maximum)"))
        if fast:
            self.say("  back-pressure run (gyrosim --fast, fs %d Hz): %d samples in %.2f s = %s "
                     "samples/s processed, lost %d" % (
                         self.E2E_FAST_RATE, fast["samples_sent"], fast["elapsed_s"],
                         "{:,}".format(fast["achieved_samples_per_s"]), fast["lost_or_damaged"]))
        self.say("  latency gyro frame -> attitude frame at %d Hz (attitude every update), %d pairs: "
                 "median %.0f us, p99 %.0f us, max %.0f us" % (
                     self.E2E_LATENCY_RATE, len(lat), res["latency_gyro_to_attitude_us_median"],
                     res["latency_gyro_to_attitude_us_p99"], res["latency_gyro_to_attitude_us_max"]))
