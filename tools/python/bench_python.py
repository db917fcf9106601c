"""make bench rows of the coneatt Python package (`make bench-python`, also run by `make bench`).

1. Binding overhead on a 1.2 M-sample run (host_sim's stream: 20 kHz, 60 s, 36,000 deg/s, 1 %
   scale error, correction on, float32), median of REPEAT runs, the three interleaved:
     C bare    CpyBareLoop_f32 with no outputs: ConeattUpdate on every sample, nothing else
     C loop    CpyRun_f32 into preallocated arrays: the binding's own C loop (sequencer,
               ConeattGetAttitude after every RK4 step, the 7 output arrays of update()), one
               call from Python
     binding   Coneatt.update(rates): argument checks, output allocation, the C loop, counters
     binding out=  the same writing into the arrays of an earlier result (no allocation)
   overhead = binding / C loop - 1 (the Python layer), and binding / C bare - 1 (everything the
   binding adds to the bare update loop, outputs included).
2. Campaign throughput: the same campaign (CAMPAIGN_RUNS runs x 2 modes of 20 kHz x 30 s) on a
   LocalCluster of 1 and of 2 single-threaded worker processes, runs/s measured from the first
   submit to the last result (cluster start-up excluded); ratio and scaling per worker. Beside
   it the CPU time the workers and their simulator processes got (psutil, on each worker) over
   the wall time: the CPUs the machine actually gave the campaign.
Prints the rows and writes build/bench/python.json. Never fails on a figure: only on a build or
run error. The machine is shared: the 1-minute load average is printed beside the figures.
"""
import argparse
import json
import os
import shutil
import statistics
import sys
import tempfile
import time

# the installed package, not the source tree beside this script
sys.path = [d for d in sys.path
            if os.path.abspath(d or ".") != os.path.dirname(os.path.abspath(__file__))]

import numpy as np  # noqa: E402

import coneatt  # noqa: E402
import coneatt.montecarlo as mc  # noqa: E402
import coneatt.sim as csim  # noqa: E402

REPEAT = 5
CAMPAIGN_RUNS = 16
SIM_ARGS = ["--rate-hz", "20000", "--duration-s", "60", "--spin-dps", "36000", "--scale",
            "0.01", "--correction", "paper", "--precision", "f32"]


def bench_binding():
    s = csim.stream(SIM_ARGS)
    rates = np.ascontiguousarray(s.rates32)
    n = len(rates)
    ffi, lib = coneatt.ffi, coneatt.lib

    def fresh():
        c = csim.coneatt_for(s)
        return c

    # preallocated outputs for the C loop
    arr = {"index": np.empty(n, np.uint32), "precession": np.empty(n), "nutation": np.empty(n),
           "spin": np.empty(n), "status": np.empty(n, np.int8), "flags": np.empty(n, np.uint8),
           "fed": np.empty(n, np.uint64)}
    out = ffi.new("CpyOutputs *")
    for key, fname, ctype in (
            ("index", "index", "uint32_t *"), ("precession", "precession", "double *"),
            ("nutation", "nutation", "double *"), ("spin", "spin", "double *"),
            ("status", "status", "int8_t *"), ("flags", "flags", "uint8_t *"),
            ("fed", "fedAfter", "uint64_t *")):
        setattr(out, fname, ffi.cast(ctype, ffi.from_buffer(arr[key])))
    rp = ffi.cast("float *", ffi.from_buffer(rates))

    def c_bare():
        c = fresh()
        t = time.perf_counter()
        got = lib.CpyBareLoop_f32(c._state, rp, n, ffi.NULL)
        dt = time.perf_counter() - t
        assert got == n
        return dt

    def c_loop():
        c = fresh()
        cnt = ffi.new("CpyCounters *")
        t = time.perf_counter()
        st = lib.CpyRun_f32(c._state, c._seq, rp, ffi.NULL, 0, n, 1, out, cnt)
        dt = time.perf_counter() - t
        assert st == 0 and cnt.fed == n
        return dt

    spin_binding = [None]

    def binding():
        c = fresh()
        t = time.perf_counter()
        att = c.update(rates)
        dt = time.perf_counter() - t
        spin_binding[0] = att.spin[-1]
        return dt

    reuse = [fresh().update(rates)]

    def binding_out():
        c = fresh()
        t = time.perf_counter()
        c.update(rates, out=reuse[0])
        return time.perf_counter() - t

    times = {"c_bare": [], "c_loop": [], "binding": [], "binding_out": []}
    for _ in range(REPEAT):
        for name, fn in (("c_bare", c_bare), ("c_loop", c_loop), ("binding", binding),
                         ("binding_out", binding_out)):
            times[name].append(fn())
    assert spin_binding[0] == arr["spin"][-1]     # the same numbers both ways
    med = {k: statistics.median(v) for k, v in times.items()}
    return {"samples": n, "repeat": REPEAT,
            "seconds_median": med, "seconds_all": times,
            "ns_per_sample": {k: v / n * 1e9 for k, v in med.items()},
            "overhead_vs_c_loop": med["binding"] / med["c_loop"] - 1.0,
            "overhead_out_vs_c_loop": med["binding_out"] / med["c_loop"] - 1.0,
            "overhead_vs_c_bare": med["binding"] / med["c_bare"] - 1.0}


CAMPAIGN_TOML = """
[campaign]
name = "bench"
runs = %d
seed = 99
modes = ["none", "paper"]
precisions = ["f32"]
[params]
rate_hz = 20000
duration_s = 30
spin_dps = { dist = "uniform", low = 3600, high = 36000 }
coning_dps = { dist = "uniform", low = 90, high = 360 }
alpha_deg = { dist = "uniform", low = 3, high = 8 }
scale_x = { dist = "normal", mean = 0.0, sd = 1e-3, clip = [-0.01, 0.01] }
"""


def _cpu_seconds():
    """CPU time of this worker process and its finished children (the simulator runs)."""
    import psutil
    t = psutil.Process().cpu_times()
    return t.user + t.system + t.children_user + t.children_system


def bench_campaign(sim):
    work = tempfile.mkdtemp(prefix="coneatt-bench-mc-")
    try:
        spec_path = os.path.join(work, "bench.toml")
        with open(spec_path, "w") as f:
            f.write(CAMPAIGN_TOML % CAMPAIGN_RUNS)
        spec = mc.load_spec(spec_path, sim)
        res = {"runs": CAMPAIGN_RUNS, "sims_per_run": 2, "per_workers": {}}
        tables = {}
        for workers in (1, 2):
            client, cluster = mc.connect(workers=workers)
            try:
                client.wait_for_workers(workers, timeout=120)
                # warm-up: one task per worker (imports, first fork), not timed
                client.gather([client.submit(mc.sim_flags, sim, pure=False)
                               for _ in range(workers)])
                done = {}
                j = mc.Journal(os.path.join(work, "j%d" % workers), mc.spec_hash(spec), True)
                cpu0 = sum(client.run(_cpu_seconds).values())
                t = time.perf_counter()
                mc.run_campaign(spec, done, j, client, progress=False)
                dt = time.perf_counter() - t
                cpu = sum(client.run(_cpu_seconds).values()) - cpu0
                j.close()
            finally:
                client.close()
                cluster.close()
            tables[workers] = mc.table_csv(spec, mc.sorted_rows(spec, done))
            res["per_workers"][workers] = {"seconds": dt, "runs_per_s": CAMPAIGN_RUNS / dt,
                                           "cpu_seconds": cpu, "cpus_used": cpu / dt}
        assert tables[1] == tables[2]               # the same table whatever the cluster
        r1 = res["per_workers"][1]["runs_per_s"]
        r2 = res["per_workers"][2]["runs_per_s"]
        res["speedup_2_vs_1"] = r2 / r1
        res["scaling_per_worker"] = r2 / r1 / 2.0
        return res
    finally:
        shutil.rmtree(work, ignore_errors=True)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--sim", default="build/host/coneatt-sim")
    p.add_argument("--out", default="build/bench/python.json")
    a = p.parse_args()
    load0 = os.getloadavg()[0]
    b = bench_binding()
    load1 = os.getloadavg()[0]
    c = bench_campaign(os.path.abspath(a.sim))
    load2 = os.getloadavg()[0]
    res = {"binding": b, "campaign": c, "loadavg_1min": [load0, load1, load2],
           "cpus": os.cpu_count(), "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())}
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    tmp = a.out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(res, f, indent=2)
    os.replace(tmp, a.out)
    ns = b["ns_per_sample"]
    print("== Python binding (cffi API mode), %d samples, f32, correction paper, median of %d"
          % (b["samples"], b["repeat"]))
    print("  %-40s %8.1f ns/sample  %7.3f s" % ("C bare loop (ConeattUpdate only)", ns["c_bare"],
                                                b["seconds_median"]["c_bare"]))
    print("  %-40s %8.1f ns/sample  %7.3f s" % ("C loop of the binding (preallocated)",
                                                ns["c_loop"], b["seconds_median"]["c_loop"]))
    print("  %-40s %8.1f ns/sample  %7.3f s" % ("Coneatt.update() from Python", ns["binding"],
                                                b["seconds_median"]["binding"]))
    print("  %-40s %8.1f ns/sample  %7.3f s" % ("Coneatt.update(out=...) (arrays reused)",
                                                ns["binding_out"],
                                                b["seconds_median"]["binding_out"]))
    print("  binding over its C loop (goal <= 10 %%): %+.1f %% with new arrays, %+.1f %% with "
          "out=;  over the bare update loop: %+.1f %%" % (
              100 * b["overhead_vs_c_loop"], 100 * b["overhead_out_vs_c_loop"],
              100 * b["overhead_vs_c_bare"]))
    w = c["per_workers"]
    print("== Monte Carlo campaign on a LocalCluster, %d runs x 2 modes (20 kHz x 30 s)"
          % c["runs"])
    for k in (1, 2):
        print("  %d worker%s %6.3f runs/s (%.1f s wall, %.1f CPU-s: %.2f CPUs used)" % (
            k, " " if k == 1 else "s", w[k]["runs_per_s"], w[k]["seconds"], w[k]["cpu_seconds"],
            w[k]["cpus_used"]))
    print("  2 workers / 1 worker: %.2fx (goal >= 1.8x), scaling per worker %.0f %%" % (
        c["speedup_2_vs_1"], 100 * c["scaling_per_worker"]))
    print("  load average (1 min) before/between/after: %.2f / %.2f / %.2f on %d CPUs" % (
        load0, load1, load2, os.cpu_count()))
    print("  written: %s" % a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
