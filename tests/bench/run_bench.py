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
import re
import shutil
import statistics
import subprocess
import sys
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


class Bench:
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

    # ---- 2. Cortex-M ------------------------------------------------------------------------
    def null_body_instr(self, elf, func):
        objdump = self.args.arm_prefix + "objdump"
        text = self.run([objdump, "-d", "--disassemble=" + func, elf], 60, "objdump " + func)
        if text is None:
            return None
        count = sum(1 for line in text.splitlines() if re.match(r"^\s+[0-9a-f]+:\s", line))
        return count if count > 0 else None

    def target(self):
        self.say("")
        self.say("== 2. Cortex-M under QEMU (%s -icount shift=0): instructions counted by the image "
                 "itself (SysTick)" % self.args.qemu)
        res = {}
        table = []
        for machine, core, folder in MACHINES:
            elf = os.path.join(self.out, folder, "coneatt-bench.elf")
            what = "QEMU %s" % machine
            if not os.path.exists(elf):
                self.fail(what, "%s not built" % elf)
                continue
            cmd = [self.args.qemu, "-M", machine, "-nographic", "-semihosting-config",
                   "enable=on,target=native", "-icount", "shift=0", "-kernel", elf]
            outputs = []
            for _ in range(2):
                text = self.run(cmd, self.args.timeout, what)
                if text is None:
                    break
                outputs.append(text)
            if len(outputs) < 2:
                continue
            b = self.bench_lines(outputs[0])
            if b.get("end") != "1" or b.get("machine") != machine:
                self.fail(what, "image printed no complete result (semihosting output: %r)"
                          % outputs[0][-200:])
                continue
            repeat_runs = outputs[0] == outputs[1]
            i = {k: int(v) for k, v in b.items() if re.match(r"^-?\d+$", v)}
            n = i["n_samples"]
            n_init = i["n_init"]
            expected = i["check_nop_expected_instr"]
            block_ticks = i["check_nop_ticks"] - i["check_empty_ticks"]
            scale = round(expected / block_ticks)
            measured_block = block_ticks * scale
            pass_diff = max(abs(i["p0_" + k] - i["p1_" + k]) for k in (
                "loop_null_ticks", "loop_none_ticks", "loop_paper_ticks", "loop_robust_ticks",
                "init_null_ticks",
                "init_update_ticks", "quat_null_ticks", "quat_update_ticks"))
            repeat_passes = pass_diff <= 1
            null32 = self.null_body_instr(elf, "BenchNullUpdate_f32")
            nullq = self.null_body_instr(elf, "BenchNullUpdateQuat")
            if null32 is None or nullq is None:
                self.fail(what, "could not count the empty stand-in's instructions")
                continue
            steps = (n - 1) // 2
            stores = n - steps
            res_m = {
                "core": core,
                "check": {
                    "block_expected_instr": expected,
                    "block_measured_instr": measured_block,
                    "error_instr": measured_block - expected,
                    "instr_per_systick_tick": scale,
                    "resolution_instr": scale,
                    "max_tick_difference_between_passes": pass_diff,
                    "repeatable_between_passes_within_1_tick": repeat_passes,
                    "repeatable_between_qemu_runs": repeat_runs,
                },
                "samples_per_loop": n,
                "empty_standin_instr": null32,
                "sizeof_state_f32_bytes": i["sizeof_state_f32"],
                "sizeof_robust_state_f32_bytes": i.get("sizeof_robust_state_f32", -1),
                "sizeof_baseline_state_bytes": i["sizeof_baseline_state"],
                "stack_high_water_update_bytes": i["stack_update_bytes"],
            }
            store = (i["p0_init_update_ticks"] - i["p0_init_null_ticks"]) * scale / n_init + null32
            for corr in ("none", "paper", "robust"):
                per = ((i["p0_loop_%s_ticks" % corr] - i["p0_loop_null_ticks"]) * scale / n
                       + null32)
                step_call = (per * n - stores * store) / steps
                res_m["f32_" + corr] = {
                    "instr_per_sample": round(per, 1),
                    "instr_per_rk4_step": round(step_call + store, 1),
                    "instr_step_call": round(step_call, 1),
                    "instr_store_call": round(store, 1),
                    "uncertainty_instr_per_sample": round(2 * scale / n, 2),
                }
            if "rep" in i:
                rep_n = i["rep"]
                null_t = i["null_call_ticks"]
                worst = {}
                for run in ("run", "sweep"):
                    for corr in ("none", "paper"):
                        pre = "%s_%s_" % (run, corr)
                        if pre + "steps" not in i:
                            continue
                        pc_calls = i[pre + "calls"]
                        pc_steps = i[pre + "steps"]
                        wc = (i[pre + "worst_call_ticks"] - null_t) * scale / rep_n + null32
                        ws = (i[pre + "worst_step_ticks"] - 2 * null_t) * scale / rep_n + 2 * null32
                        tot = ((i[pre + "sum_ticks"] - pc_calls * null_t) * scale / rep_n
                               + pc_calls * null32)
                        # mean per step: every call of the stream over its completed steps
                        mean_step = tot / pc_steps
                        worst[pre[:-1]] = {
                            "worst_call_instr": round(wc, 1),
                            "worst_step_instr": round(ws, 1),
                            "mean_step_instr": round(mean_step, 1),
                            "worst_step_over_mean": round(ws / mean_step, 3),
                            "calls": pc_calls, "steps": pc_steps,
                        }
                res_m["per_call"] = {
                    "repetitions": rep_n,
                    "resolution_instr": round(scale / rep_n, 1),
                    "streams": worst,
                    "method": ("every call timed alone: %d times {restore the state from a copy; "
                               "call}, minus the same loop with the empty stand-in; a step = a "
                               "store call + the step call after it; sweep = nutation 1, 2, 5, "
                               "10, 20, 40, 60, 80 deg x spin phase 0..315 deg in 45 deg steps, "
                               "600 samples each, the bench motion otherwise" % rep_n),
                }
            perq = ((i["p0_quat_update_ticks"] - i["p0_quat_null_ticks"]) * scale / n + nullq)
            res_m["baseline_quat_f32"] = {
                "instr_per_sample": round(perq, 1),
                "instr_per_rk4_step": round(perq * n / steps, 1),
            }
            res[machine] = res_m
            table.append((machine, core, res_m))
            self.say("  %s (%s): check: a block of %s instructions measured as %s (error %+d; "
                     "1 SysTick tick = %d instructions); two passes in one run differ by at most "
                     "%d tick(s); two QEMU runs %s" % (
                         machine, core, "{:,}".format(expected), "{:,}".format(measured_block),
                         measured_block - expected, scale, pass_diff,
                         "print identical output" if repeat_runs else "DIFFER"))
        if table:
            self.say("  %-12s %-9s %11s %12s %11s %11s %9s" % (
                "machine", "variant", "instr/samp", "instr/step", "step call", "store call",
                "+-/samp"))
            for machine, core, r in table:
                for key in ("f32_none", "f32_paper", "f32_robust", "baseline_quat_f32"):
                    e = r[key]
                    self.say("  %-12s %-9s %11.1f %12.1f %11s %11s %9s" % (
                        machine, key.replace("_f32", "").replace("f32_", ""),
                        e["instr_per_sample"], e["instr_per_rk4_step"],
                        "%.1f" % e["instr_step_call"] if "instr_step_call" in e else "-",
                        "%.1f" % e["instr_store_call"] if "instr_store_call" in e else "-",
                        "%.2f" % e.get("uncertainty_instr_per_sample", r["f32_none"][
                            "uncertainty_instr_per_sample"])))
            self.say("  robust / paper instructions per RK4 step (goal <= 1.5): " + ", ".join(
                "%s %.2f" % (m, r["f32_robust"]["instr_per_rk4_step"] /
                             r["f32_paper"]["instr_per_rk4_step"]) for m, _, r in table))
            for machine, core, r in table:
                pc = r.get("per_call")
                if not pc:
                    continue
                self.say("  %s per call (each timed alone, +-%.0f instr): worst RK4 step (store "
                         "call + step call) and worst single call, against the mean per step:"
                         % (machine, pc["resolution_instr"]))
                for key, e in sorted(pc["streams"].items()):
                    self.say("    %-12s mean/step %7.1f  worst step %7.1f (x%.3f)  worst call %7.1f"
                             "  (%d steps)" % (key, e["mean_step_instr"], e["worst_step_instr"],
                                               e["worst_step_over_mean"], e["worst_call_instr"],
                                               e["steps"]))
            self.say("  stack high-water of one ConeattUpdate_f32 call (libm included): " + ", ".join(
                "%s %d B" % (m, r["stack_high_water_update_bytes"]) for m, _, r in table))
        res["method"] = (
            "QEMU -icount shift=0: 1 instruction = 1 ns of virtual time; SysTick counts the 25 MHz "
            "core clock down (reload 0xFFFFFF, exception counts wraps, reads masked, pending reload "
            "re-read), so 1 tick = 40 instructions, confirmed by the check block (1 + 1000 x (1000 "
            "nop + subs + bne)). Per sample = (ticks of a loop of N updates called through a "
            "pointer - ticks of the same loop calling an empty stand-in) x 40 / N + the stand-in's "
            "own instructions (counted in the disassembly: movs r0,#0; bx lr). Store call from "
            "loops of {Initialise; Update} minus {Initialise; stand-in}; step call = (N x per "
            "sample - stores x store)/steps. Uncertainty: +-1 tick on each of two segments. Same "
            "workload as the host (1440 deg/s spin, 180 deg/s coning, alpha 5 deg, 1 kHz, k=1e-3). "
            "Instructions, not cycles: QEMU models no pipeline, cache or wait states")
        self.results["target"] = res

    # ---- 3. footprint -----------------------------------------------------------------------
    def size_of(self, elf):
        size = self.args.arm_prefix + "size"
        text = self.run([size, elf], 60, "size " + elf)
        if text is None:
            return None
        rows = text.strip().splitlines()
        f = rows[-1].split()
        return {"text": int(f[0]), "data": int(f[1]), "bss": int(f[2])}

    def symbols(self, elf):
        nm = self.args.arm_prefix + "nm"
        text = self.run([nm, "-S", "--size-sort", "-t", "d", elf], 60, "nm " + elf)
        out = {}
        if text is None:
            return out
        for line in text.splitlines():
            f = line.split()
            if len(f) == 4:
                out[f[3]] = (int(f[1]), f[2])
        return out

    def footprint(self):
        self.say("")
        self.say("== 3. Footprint (arm-none-eabi-size; flash = text incl. rodata [+ .data init], "
                 "RAM = data + bss)")
        res = {}
        objs = self.args.m4f_lib_objs.split()
        if objs and all(os.path.exists(o) for o in objs):
            size = self.args.arm_prefix + "size"
            text = self.run([size, "-t"] + objs, 60, "size of the M4F library objects")
            if text is not None:
                f = text.strip().splitlines()[-1].split()
                res["m4f_library_objects_all_functions"] = {
                    "text_rodata_bytes": int(f[0]), "data_bytes": int(f[1]), "bss_bytes": int(f[2]),
                    "note": "every function of lib/coneatt f32 (no gc), libm not included"}
                self.say("  M4F library objects, all functions, without libm: text+rodata %d B, "
                         "data %d B, bss %d B" % (int(f[0]), int(f[1]), int(f[2])))
        for machine, core, folder in MACHINES:
            lib = os.path.join(self.out, folder, "footprint-lib.elf")
            empty = os.path.join(self.out, folder, "footprint-empty.elf")
            if not (os.path.exists(lib) and os.path.exists(empty)):
                self.fail("footprint %s" % folder, "images not built")
                continue
            a = self.size_of(lib)
            b = self.size_of(empty)
            if a is None or b is None:
                continue
            d = {k: a[k] - b[k] for k in a}
            syms_a = self.symbols(lib)
            syms_b = self.symbols(empty)
            extra = sorted(((s, v[0], v[1]) for s, v in syms_a.items() if s not in syms_b),
                           key=lambda t: -t[1])
            res["%s_library_in_image" % folder] = {
                "flash_text_rodata_bytes": d["text"],
                "data_bytes": d["data"],
                "bss_bytes": d["bss"],
                "flash_total_bytes": d["text"] + d["data"],
                "ram_data_bss_bytes": d["data"] + d["bss"],
                "largest_symbols_bytes": {s: sz for s, sz, _ in extra[:12]},
                "board": "hal/mps2_an386 + newlib-nano" if folder == "m4f"
                         else "tests/bench/boards + newlib-nano",
            }
            self.say("  %-4s library in an image (init+update+getters, minus empty image): flash "
                     "%d B (text+rodata %d + data %d), RAM %d B (data %d + bss %d; bss = the "
                     "static state)" % (folder.upper(), d["text"] + d["data"], d["text"], d["data"],
                                        d["data"] + d["bss"], d["data"], d["bss"]))
            if folder == "m4f":
                self.say("       largest parts: " + ", ".join("%s %d" % (s, sz)
                                                             for s, sz, _ in extra[:8]))
        fw = os.path.join(self.build, "m4f", "coneatt-fw.elf")
        images = [fw] + [e for e in self.args.m4f_elfs.split() if os.path.normpath(e) != fw]
        res["firmware_images"] = {}
        for elf in images:
            if not os.path.exists(elf):
                res["firmware_images"][elf] = {"built": False}
                self.say("  firmware image %s: not built" % elf)
                continue
            s = self.size_of(elf)
            if s is None:
                continue
            res["firmware_images"][elf] = {
                "built": True, "flash_text_rodata_bytes": s["text"], "data_bytes": s["data"],
                "bss_bytes": s["bss"], "flash_total_bytes": s["text"] + s["data"],
                "ram_data_bss_bytes": s["data"] + s["bss"]}
            self.say("  firmware image %s: flash %d B (text+rodata %d + data %d), RAM %d B "
                     "(data %d + bss %d, stack and heap reserve not included)" % (
                         elf, s["text"] + s["data"], s["text"], s["data"], s["data"] + s["bss"],
                         s["data"], s["bss"]))
        exe = os.path.join(self.out, "host", "coneatt-bench-host")
        text = self.run([exe, "--sizeof"], 60, "host sizeof")
        sizes = {"host_x86_64": {}}
        if text is not None:
            b = self.bench_lines(text)
            sizes["host_x86_64"] = {k + "_bytes": int(v) for k, v in b.items()}
        for machine, r in self.results.get("target", {}).items():
            if isinstance(r, dict) and "sizeof_state_f32_bytes" in r:
                sizes[machine] = {"sizeof_state_f32_bytes": r["sizeof_state_f32_bytes"],
                                  "sizeof_robust_state_f32_bytes":
                                      r.get("sizeof_robust_state_f32_bytes", -1),
                                  "sizeof_baseline_state_bytes": r["sizeof_baseline_state_bytes"]}
        res["sizeof"] = sizes
        h = sizes["host_x86_64"]
        self.say("  sizeof(ConeattState_f32): host %s B, %s; sizeof(ConeattState_f64) host %s B" % (
            h.get("sizeof_state_f32_bytes", "?"),
            ", ".join("%s %d B" % (m, v["sizeof_state_f32_bytes"]) for m, v in sizes.items()
                      if m != "host_x86_64") or "targets not measured",
            h.get("sizeof_state_f64_bytes", "?")))
        self.say("  sizeof(ConeattRobustState_f32) (robust mode only, attached): host %s B, %s; "
                 "sizeof(ConeattRobustState_f64) host %s B" % (
                     h.get("sizeof_robust_state_f32_bytes", "?"),
                     ", ".join("%s %d B" % (m, v["sizeof_robust_state_f32_bytes"])
                               for m, v in sizes.items() if m != "host_x86_64") or
                     "targets not measured",
                     h.get("sizeof_robust_state_f64_bytes", "?")))
        res["method"] = ("minimal image calling ConeattInitialise/Update/GetAttitude/GetRollCorrection "
                         "on a static state, -ffunction-sections -fdata-sections -Wl,--gc-sections, "
                         "minus the same image without the library (both newlib-nano); the delta "
                         "includes the libm/libgcc routines the library pulls in")
        self.results["footprint"] = res

    # ---- 4./5. accuracy and baseline ---------------------------------------------------------
    def accuracy(self):
        self.say("")
        self.say("== 4. Accuracy: float32 round-off against the float64 twin (max over every "
                 "attitude update, deg)")
        exe = os.path.join(self.out, "host", "coneatt-bench-accuracy")
        text = self.run([exe, "--scenarios"], 300, "accuracy driver (scenarios)")
        acc = {}
        b = self.bench_lines(text) if text else {}
        stream = b.get("acc.stream", "?")
        sim = self.coneatt_sim_finals()
        if text:
            self.say("  stream: %s; f32 = ConeattUpdate_f32 on float32 samples, f64 = float64 twin "
                     "on double samples, f64r = float64 twin on the same float32 samples" % (
                         "host_sim SimStream (the samples coneatt-sim uses)" if stream == "host_sim"
                         else "own eq. (2) stream with the preset's scale error, no noise"))
            self.say("  %-4s %-5s %11s %11s %11s | %11s %11s | %s" % (
                "scen", "corr", "d1 f32-f64", "d2 f32-f64", "d3 f32-f64", "d1 f32-f64r",
                "d3 f32-f64r", "final d3 f32-f64: this driver / coneatt-sim JSON"))
            for s in SCENARIOS:
                p = "acc.%s." % s
                if p + "correction" not in b:
                    self.fail("accuracy %s" % s, "no result")
                    continue
                e = {
                    "correction": b[p + "correction"],
                    "updates": int(b[p + "updates"]),
                }
                for a in ANGLES:
                    e["max_abs_f32_minus_f64_%s_deg" % a] = float(
                        b[p + "max_abs_f32_minus_f64_deg." + a])
                    e["final_f32_minus_f64_%s_deg" % a] = float(b[p + "final_f32_minus_f64_deg." + a])
                    e["max_abs_f32_minus_f64r_%s_deg" % a] = float(
                        b[p + "max_abs_f32_minus_f64r_deg." + a])
                    e["max_abs_err_f32_%s_deg" % a] = float(b[p + "max_abs_err_f32_deg." + a])
                simtxt = "not measured"
                if s in sim:
                    e["coneatt_sim_final_f32_minus_f64_deg"] = sim[s]
                    simtxt = "%.3e" % sim[s]["spin"]
                acc[s] = e
                self.say("  %-4s %-5s %11.2e %11.2e %11.2e | %11.2e %11.2e | %.3e / %s" % (
                    s, e["correction"], e["max_abs_f32_minus_f64_precession_deg"],
                    e["max_abs_f32_minus_f64_nutation_deg"], e["max_abs_f32_minus_f64_spin_deg"],
                    e["max_abs_f32_minus_f64r_precession_deg"],
                    e["max_abs_f32_minus_f64r_spin_deg"], e["final_f32_minus_f64_spin_deg"],
                    simtxt))
            if sim:
                agree = max(abs(acc[s]["final_f32_minus_f64_%s_deg" % a] - sim[s][a])
                            for s in sim if s in acc for a in ANGLES)
                acc["coneatt_sim_cross_check_max_abs_difference_deg"] = agree
                self.say("  cross-check: final f32-f64 of this driver vs coneatt-sim --json "
                         "(final_err_deg f32 minus f64), all scenarios and angles: max |diff| "
                         "%.1e deg" % agree)
            else:
                self.say("  coneatt-sim --json: not measured (%s)" % self.sim_reason)
        fast = self.run([exe, "--fast"], 300, "accuracy driver (300 rev/s)")
        fres = {}
        if fast:
            fb = self.bench_lines(fast)
            self.say("  300 rev/s (108,000 deg/s), coning 180 deg/s, alpha 5 deg, 20 kHz, %s s, exact "
                     "eq. (2) rates (no gyro error):" % fb.get("fast.duration_s", "?"))
            self.say("  %-6s %-28s %11s %11s %11s" % ("corr", "figure (deg)", "precession",
                                                      "nutation", "spin"))
            for corr in ("none", "paper"):
                p = "fast.%s." % corr
                e = {"updates": int(fb[p + "updates"])}
                for fig, label in (("max_abs_f32_minus_f64", "max |f32 - f64|"),
                                   ("max_abs_f32_minus_f64r", "max |f32 - f64r| (library)"),
                                   ("max_abs_err_f32", "max |f32 - truth|"),
                                   ("max_abs_err_f64", "max |f64 - truth|")):
                    vals = [float(fb[p + fig + "_deg." + a]) for a in ANGLES]
                    for a, v in zip(ANGLES, vals):
                        e["%s_%s_deg" % (fig, a)] = v
                    self.say("  %-6s %-28s %11.2e %11.2e %11.2e" % (corr, label, *vals))
                fres[corr] = e
            self.say("  (f32 - f64 includes the float32 rounding of the input samples: ~1.8e-8 "
                     "relative on wx = 1885 rad/s is 0.23 deg of roll after 120 s; f32 - f64r is "
                     "the library's own round-off)")
        acc["fast_300revps_20kHz"] = fres
        acc["method"] = (
            "bench_accuracy.c feeds each scenario's stream sample by sample to the f32 library "
            "(float32 samples), the f64 twin (double samples, = coneatt-sim --precision f64) and "
            "the f64 twin on the float32 samples widened (f64r); at every attitude update it "
            "takes |f32 - f64| per angle (d1 and d3 as totals with revolutions) and keeps the "
            "maximum. coneatt-sim's JSON gives only final values, used as a cross-check")
        self.results["accuracy"] = acc
        self.baseline(b)

    def coneatt_sim_finals(self):
        exe = os.path.join(self.build, "host", "coneatt-sim")
        self.sim_reason = ""
        if not os.path.exists(exe):
            self.sim_reason = "%s not built" % exe
            return {}
        out = {}
        jdir = os.path.join(self.out, "coneatt-sim")
        os.makedirs(jdir, exist_ok=True)
        for s in SCENARIOS:
            finals = {}
            for prec in ("f32", "f64"):
                path = os.path.join(jdir, "%s-%s.json" % (s, prec))
                try:
                    p = subprocess.run([exe, "--scenario", s, "--precision", prec, "--json", path,
                                        "--force", "yes"],
                                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                       timeout=120, universal_newlines=True)
                    if p.returncode != 0:
                        raise RuntimeError("exit %d %s" % (p.returncode, p.stderr.strip()[-200:]))
                    with open(path) as f:
                        finals[prec] = json.load(f)["final_err_deg"]
                except (OSError, ValueError, KeyError, RuntimeError,
                        subprocess.TimeoutExpired) as e:
                    self.sim_reason = "coneatt-sim %s %s: %s" % (s, prec, e)
                    return {}
            out[s] = {a: finals["f32"][a] - finals["f64"][a] for a in ANGLES}
        return out

    def baseline(self, b):
        self.say("")
        self.say("== 5. Baseline (an ILLUSTRATION, not the paper's method): float32 quaternion "
                 "strapdown, two-sample coning")
        self.say("  phi = dth1 + dth2 + 2/3 dth1 x dth2, dth = trapezoid of the rate samples over one "
                 "sample step; q <- q (x) exp(phi/2), normalised; same 3 samples per update as "
                 "coneatt")
        res = {}
        host = self.results.get("host", {}).get("callgrind", {}).get("baseline_quat_f32")
        m4f = self.results.get("target", {}).get("mps2-an386", {}).get("baseline_quat_f32")
        c_host = self.results.get("host", {}).get("callgrind", {})
        c_m4f = self.results.get("target", {}).get("mps2-an386", {})
        if host:
            res["host_instr_per_sample"] = host["instr_per_sample"]
            res["host_instr_per_rk4_step_equivalent"] = host["instr_per_rk4_step"]
        if m4f:
            res["m4f_instr_per_sample"] = m4f["instr_per_sample"]
            res["m4f_instr_per_update"] = m4f["instr_per_rk4_step"]
        self.say("  instructions per attitude update (2 samples): host %s (coneatt none %s, paper %s);"
                 " M4F %s (coneatt none %s, paper %s)" % tuple(
                     "%.0f" % v if isinstance(v, float) else v for v in (
                     host["instr_per_rk4_step"] if host else "not measured",
                     c_host.get("f32_none", {}).get("instr_per_rk4_step", "-"),
                     c_host.get("f32_paper", {}).get("instr_per_rk4_step", "-"),
                     m4f["instr_per_rk4_step"] if m4f else "not measured",
                     c_m4f.get("f32_none", {}).get("instr_per_rk4_step", "-"),
                     c_m4f.get("f32_paper", {}).get("instr_per_rk4_step", "-"))))
        self.say("  roll (d3, total, deg) against the truth on the same float32 samples; baseline d3 "
                 "from q = qx(d1) qz(d2) qx(d3-d1), unwrapped per update:")
        self.say("  %-4s %-22s %12s %12s %12s" % ("scen", "figure", "baseline", "coneatt none",
                                                  "coneatt paper"))
        for s in ["S%d" % i for i in range(1, 13)]:
            p = "acc.%s." % s
            if p + "max_abs_err_baseline_deg.spin" not in b:
                continue
            e = {
                "baseline_max_abs_roll_err_deg": float(b[p + "max_abs_err_baseline_deg.spin"]),
                "baseline_final_roll_err_deg": float(b[p + "final_err_baseline_deg.spin"]),
                "coneatt_none_max_abs_roll_err_deg": float(b[p + "max_abs_err_f32_deg.spin"]),
                "coneatt_none_final_roll_err_deg": float(b[p + "final_err_f32_deg.spin"]),
                "coneatt_paper_max_abs_roll_err_deg": float(
                    b[p + "max_abs_err_f32_other_correction_deg.spin"]),
                "coneatt_paper_final_roll_err_deg": float(
                    b[p + "final_err_f32_other_correction_deg.spin"]),
                "baseline_max_abs_nutation_err_deg": float(b[p + "max_abs_err_baseline_deg.nutation"]),
            }
            res[s] = e
            if s in ROLL_SCENARIOS or s == "S1":
                self.say("  %-4s %-22s %12.4g %12.4g %12.4g" % (
                    s, "max |roll err|", e["baseline_max_abs_roll_err_deg"],
                    e["coneatt_none_max_abs_roll_err_deg"], e["coneatt_paper_max_abs_roll_err_deg"]))
        self.say("  (S1 = noise only: a soundness check of the baseline; S5-S12 carry the scale error "
                 "k on all three gyros; 'coneatt paper' = the same stream with the radial-gyro "
                 "correction, i.e. S13-S20)")
        res["what_is_compared"] = (
            "d3 (the cone-frame spin angle = total roll) against the truth. The baseline's q is "
            "decomposed as qx(d1) qz(d2) qx(d3-d1) - the rotation sequence whose body rates are "
            "eq. (3) - and d3 is tracked unwrapped by summing the per-update change of the "
            "extracted d3 wrapped to (-pi, pi]. coneatt's d3 is its total spin (revolutions + "
            "angle). Both see the same float32 samples of the same SimStream")
        res["note"] = "illustration of the conventional algorithm family (refs [4]-[8]), not the paper's method"
        self.results["baseline_quaternion"] = res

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
        with open(path, "w") as f:
            json.dump(self.results, f, indent=2, sort_keys=False)
            f.write("\n")
        with open(os.path.join(self.out, "bench.txt"), "w") as f:
            f.write("\n".join(self.lines) + "\n")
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
