#!/usr/bin/env python3
"""The q31 column of `make paper` (and `make q31-paper`): S1-S20 and F1 with coneatt-sim's three
twins, f32, f64 and q31, on the same stream; prints each twin's max |error| against the truth and
the q31 twin's departure from the f64 one (|max err q31 - max err f64|), and writes
build/paper/q31.json.

usage: q31_paper.py --sim build/host/coneatt-sim --out DIR [--scenarios S1 ...] [--jobs N]
Exit 0, or 1 when a run fails (one line on stderr); 2 for usage errors.
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys
import tempfile

SCENARIOS = ["S%d" % i for i in range(1, 21)] + ["F1"]
TWINS = ("f32", "f64", "q31")


def run(sim, scenario, twin, out_dir):
    path = os.path.join(out_dir, "%s_%s.json" % (scenario, twin))
    p = subprocess.run([sim, "--scenario", scenario, "--precision", twin, "--json", path],
                       capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError("%s %s: %s" % (scenario, twin, (p.stderr.strip() or "exit %d" % p.returncode)))
    with open(path) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sim", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--scenarios", nargs="+", default=SCENARIOS)
    ap.add_argument("--jobs", type=int, default=2)
    try:
        a = ap.parse_args()
    except SystemExit as e:
        return 2 if e.code else 0
    os.makedirs(a.out, exist_ok=True)
    results = {}
    try:
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
            futs = {(s, t): pool.submit(run, a.sim, s, t, a.out) for s in a.scenarios for t in TWINS}
            for key, fut in futs.items():
                results[key] = fut.result()
    except (RuntimeError, OSError, ValueError) as e:
        print("q31_paper.py: %s" % e, file=sys.stderr)
        return 1
    print("== q31 twin beside f32 and f64 (coneatt-sim --precision, same stream; max |error| vs truth, deg)")
    print("%-5s %-6s %27s %27s %27s   %s" % ("", "corr", "f32: d1 d2 d3", "f64: d1 d2 d3",
                                            "q31: d1 d2 d3", "|q31 - f64| max"))
    table = []
    worst = 0.0
    for s in a.scenarios:
        row = {"scenario": s, "correction": results[(s, "q31")]["settings"].get("correction")}
        cells = []
        for t in TWINS:
            m = results[(s, t)]["max_abs_err_deg"]
            v = [m["precession"], m["nutation"], m["spin"]] if isinstance(m, dict) else list(m)
            row[t] = v
            cells.append("%9.4g %8.3g %9.4g" % tuple(v))
        d = max(abs(x - y) for x, y in zip(row["q31"], row["f64"]))
        row["q31_minus_f64_deg"] = d
        worst = max(worst, d)
        table.append(row)
        print("%-5s %-6s %s   %.2e" % (s, row["correction"], "  ".join(cells), d))
    print("worst |q31 - f64| over the table: %.2e deg" % worst)
    fd, tmp = tempfile.mkstemp(dir=a.out, prefix=".q31-", suffix=".json")
    with os.fdopen(fd, "w") as f:
        json.dump({"rows": table, "worst_q31_minus_f64_deg": worst}, f, indent=2)
    os.replace(tmp, os.path.join(a.out, "q31.json"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
