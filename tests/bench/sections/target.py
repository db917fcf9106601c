"""Sections 2 and 3: Cortex-M images under QEMU (instructions counted by SysTick) and the footprint.

A mixin of run_bench.Bench: uses its helpers (say, fail, run, results, args, out, build)."""

import os
import re

from sections.common import MACHINES


class TargetSection:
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
