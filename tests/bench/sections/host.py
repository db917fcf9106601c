"""Section 1: the host (wall clock of the Unity-free bench driver, callgrind instruction counts).

A mixin of run_bench.Bench: uses its helpers (say, fail, run, results, args, out, build)."""

import os
import platform
import re
import shutil
import statistics

from sections.common import HOST_VARIANTS, NULL_FUNCS, NULL_LOOPS, IR_N


class HostSection:
    # ---- 1. host: wall clock ----------------------------------------------------------------
    def host_wallclock(self):
        exe = os.path.join(self.out, "host", "coneatt-bench-host")
        self.say("== 1. Host (%s, %s, gcc -O2, glibc libm)" % (
            platform.machine(), self.results.get("meta", {}).get("cpu", "?")))
        text = self.run([exe, "--time", "--runs", "15"], 300, "host wall-clock benchmark")
        res = {}
        if text is None:
            self.results.setdefault("host", {})["wallclock"] = {"measured": False}
            return
        n = None
        runs = {}
        for line in text.splitlines():
            f = line.split()
            if len(f) == 3 and f[:2] == ["BENCH", "n"]:
                n = int(f[2])
            if len(f) == 5 and f[:2] == ["BENCH", "time"]:
                runs.setdefault(f[2], []).append(float(f[4]))
        names = {v[1]: v[0] for v in HOST_VARIANTS}
        names["null-f32"] = "empty_loop_f32"
        self.say("  wall clock: %d samples per run (%d RK4 steps), 15 runs per variant, round robin "
                 "after a warm-up; median [min, max]" % (n, (n - 1) // 2))
        self.say("  %-20s %26s %14s %16s %14s" % ("variant", "ns/sample (per call)",
                                                  "samples/s", "ns/RK4 step", "RK4 steps/s"))
        for variant, values in runs.items():
            per = [v / n for v in values]
            med = statistics.median(per)
            steps = (n - 1) // 2
            per_step = [v / steps for v in values]
            key = names.get(variant, variant)
            res[key] = {
                "ns_per_sample_median": round(med, 2),
                "ns_per_sample_min": round(min(per), 2),
                "ns_per_sample_max": round(max(per), 2),
                "samples_per_s_median": round(1e9 / med),
                "ns_per_rk4_step_median": round(statistics.median(per_step), 2),
                "ns_per_rk4_step_min": round(min(per_step), 2),
                "ns_per_rk4_step_max": round(max(per_step), 2),
                "rk4_steps_per_s_median": round(1e9 / statistics.median(per_step)),
                "runs": len(values),
                "samples_per_run": n,
            }
            self.say("  %-20s %8.1f [%6.1f, %6.1f] %14s %16.1f %14s" % (
                key, med, min(per), max(per), "{:,}".format(round(1e9 / med)),
                statistics.median(per_step), "{:,}".format(round(1e9 / statistics.median(per_step)))))
        res["method"] = ("CLOCK_MONOTONIC around one loop of N ConeattUpdate calls through a "
                         "function pointer (the call, argument passing and loop included: "
                         "empty_loop_f32 shows that overhead); per RK4 step = run time / number "
                         "of completed steps (floor((N-1)/2)), i.e. two calls per step")
        self.results.setdefault("host", {})["wallclock"] = res

    # ---- 1b. host: callgrind ----------------------------------------------------------------
    def callgrind_incl(self, variant):
        exe = os.path.join(self.out, "host", "coneatt-bench-host")
        cgdir = os.path.join(self.out, "callgrind")
        os.makedirs(cgdir, exist_ok=True)
        cgout = os.path.join(cgdir, "%s.out" % variant)
        if os.path.exists(cgout):
            os.remove(cgout)
        text = self.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=" + cgout,
                         exe, "--ir", variant, "--n", str(IR_N)], 300,
                        "callgrind %s" % variant)
        if text is None:
            return None
        ann = self.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", cgout], 120,
                       "callgrind_annotate %s" % variant)
        if ann is None:
            return None
        incl = {}
        pat = re.compile(r"^\s*([\d,]+)\s+\(\s*[\d.]+%\)\s+(\S.*?):([A-Za-z_][A-Za-z0-9_]*)\s*(\[.*\])?$")
        for line in ann.splitlines():
            m = pat.match(line)
            if m:
                # a function may be listed twice (once per spelling of its file name) with the
                # same cost: keep one
                incl[m.group(3)] = max(incl.get(m.group(3), 0), int(m.group(1).replace(",", "")))
        return incl

    def host_callgrind(self):
        res = {"calls_per_run": IR_N}
        if shutil.which("valgrind") is None or shutil.which("callgrind_annotate") is None:
            self.fail("host callgrind", "valgrind/callgrind_annotate not installed (make deps)")
            self.results.setdefault("host", {})["callgrind"] = {"measured": False}
            return
        nulls = {}
        for nv in NULL_FUNCS:
            incl = self.callgrind_incl(nv)
            if incl is None:
                continue
            nulls[nv] = {"body": incl.get(NULL_FUNCS[nv], 0) / IR_N,
                         "loop": incl.get(NULL_LOOPS[nv], 0)}
        init = {}
        for iv in ("init-update", "init-null"):
            init[iv] = self.callgrind_incl(iv)
        store = None
        if init.get("init-update"):
            store = init["init-update"].get("ConeattUpdate_f32", 0) / IR_N
        steps = (IR_N - 1) // 2
        stores = IR_N - steps
        self.say("")
        self.say("  callgrind (valgrind --tool=callgrind), %d calls per variant: instructions (Ir)"
                 % IR_N)
        self.say("  %-20s %12s %14s %13s %13s %14s" % ("variant", "Ir/sample", "Ir/RK4 step",
                                                       "step call", "store call", "loop-diff chk"))
        for key, variant, func, loop, nv in HOST_VARIANTS:
            incl = self.callgrind_incl(variant)
            if incl is None or func not in incl:
                if incl is not None:
                    self.fail("callgrind %s" % variant, "no inclusive cost for %s" % func)
                continue
            per_sample = incl[func] / IR_N
            entry = {"instr_per_sample": round(per_sample, 2)}
            check = None
            if nv in nulls and loop in incl:
                check = (incl[loop] - nulls[nv]["loop"]) / IR_N + nulls[nv]["body"]
                entry["instr_per_sample_loop_difference_check"] = round(check, 2)
            own_store = store if func == "ConeattUpdate_f32" else None
            if func == "BaselineQuatUpdate":
                own_store = None
            if own_store is not None:
                step_call = (per_sample * IR_N - stores * own_store) / steps
                entry["instr_store_call"] = round(own_store, 2)
                entry["instr_step_call"] = round(step_call, 2)
                entry["instr_per_rk4_step"] = round(step_call + own_store, 2)
            else:
                entry["instr_per_rk4_step"] = round(per_sample * IR_N / steps, 2)
            res[key] = entry
            self.say("  %-20s %12.1f %14.1f %13s %13s %14s" % (
                key, per_sample, entry["instr_per_rk4_step"],
                "%.1f" % entry["instr_step_call"] if "instr_step_call" in entry else "-",
                "%.1f" % entry["instr_store_call"] if "instr_store_call" in entry else "-",
                "%.1f" % check if check is not None else "-"))
        res["empty_standin_instr"] = {k: v["body"] for k, v in nulls.items()}
        res["method"] = (
            "Ir of ConeattUpdate_* (BaselineQuatUpdate) inclusive of callees (libm included) from "
            "callgrind_annotate --inclusive=yes, divided by the number of calls (%d, from a fresh "
            "Initialise). Per RK4 step = step call + store call: store call = inclusive Ir per call "
            "of a loop of {Initialise; first Update} (every call stores), step call = (total - "
            "stores x store)/steps with steps = floor((N-1)/2). 'loop-diff chk' = (Ir of the loop "
            "calling the update - Ir of the same loop calling an empty stand-in)/N + the stand-in's "
            "own Ir: the method used on the Cortex-M targets, here checked against the direct "
            "figure" % IR_N)
        self.say("  (f64 rows: the host-only double twin; baseline = quaternion illustration, "
                 "section 5)")
        self.results.setdefault("host", {})["callgrind"] = res
