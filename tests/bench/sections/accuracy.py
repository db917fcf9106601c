"""Sections 4 and 5: float32 round-off against the float64 twin, and the quaternion baseline.

A mixin of run_bench.Bench: uses its helpers (say, fail, run, results, args, out, build)."""

import json
import os
import subprocess

from sections.common import SCENARIOS, ROLL_SCENARIOS, ANGLES


class AccuracySection:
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
