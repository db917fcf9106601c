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
   LocalCluster of 1 and of 2 single-threaded worker processes, alternated 1, 2, 2, 1 (--rounds
   pairs), runs/s measured from the first submit to the last result (cluster start-up excluded);
   ratio and scaling per worker. Beside it the CPU time the workers and their simulator
   processes got (psutil, on each worker) over the wall time: the CPUs the machine actually gave
   the campaign; the CPU-s per run; and each worker's occupancy (Dask's task stream: the share of
   the wall time it was computing). Occupancy near 1 with the CPU-s per run unchanged means
   nothing in the campaign serialises the workers (no GIL: each run is a coneatt-sim process; no
   scheduler or client stall); the speed-up is then what the machine's free CPUs allow, printed
   as the work-bound speed-up.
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
CAMPAIGN_ROUNDS = 2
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


def _occupancy(stream, wall):
    """Per worker: the fraction of the wall time it spent computing tasks (Dask's task stream).
    Near 1.0 for every worker: the client, the scheduler and the task hand-over do not starve
    the workers, so a shortfall of the speed-up is the CPUs the machine gave, not a bottleneck."""
    busy = {}
    for t in stream:
        for ss in t.get("startstops", ()):
            if ss.get("action") == "compute":
                busy[t["worker"]] = busy.get(t["worker"], 0.0) + (ss["stop"] - ss["start"])
    return sorted(v / wall for v in busy.values())


class SessionCluster:
    """`dask scheduler` + `dask worker --nthreads 1` processes on 127.0.0.1, each started in its
    own session. With the kernel's autogroup scheduling (kernel.sched_autogroup_enabled = 1, as
    on this machine) the CPU is shared between sessions first: the worker processes of a
    LocalCluster all sit in the session of the command that started them and share ONE slice of
    a busy machine however many there are, while workers in their own sessions get one slice
    each, as workers on their own cores or nodes would."""

    def __init__(self, work, workers, tag):
        import subprocess
        dask = os.path.join(os.path.dirname(sys.executable), "dask")
        self.procs = []
        self.logs = []
        sfile = os.path.join(work, "scheduler-%s.json" % tag)

        def start(name, argv):
            log = open(os.path.join(work, "%s-%s.log" % (name, tag)), "w")
            self.logs.append(log)
            self.procs.append(subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT,
                                               stdin=subprocess.DEVNULL, start_new_session=True))
        start("scheduler", [dask, "scheduler", "--host", "127.0.0.1", "--port", "0",
                            "--no-dashboard", "--scheduler-file", sfile])
        t0 = time.monotonic()
        while not (os.path.isfile(sfile) and os.path.getsize(sfile) > 0):
            if time.monotonic() - t0 > 120 or self.procs[0].poll() is not None:
                self.close()
                raise RuntimeError("dask scheduler did not start (see %s)" % work)
            time.sleep(0.2)
        time.sleep(0.3)
        with open(sfile) as f:
            self.address = json.load(f)["address"]
        for i in range(workers):
            start("worker%d" % i, [dask, "worker", "--scheduler-file", sfile, "--host",
                                   "127.0.0.1", "--nthreads", "1", "--no-nanny",
                                   "--no-dashboard", "--name", "w%d" % i])

    def close(self):
        import signal
        import subprocess
        for p in reversed(self.procs):
            if p.poll() is None:
                try:
                    os.killpg(p.pid, signal.SIGTERM)
                    p.wait(timeout=20)
                except (ProcessLookupError, subprocess.TimeoutExpired):
                    os.killpg(p.pid, signal.SIGKILL)
                    p.wait(timeout=20)
        for log in self.logs:
            log.close()


def _raw_pair_speedup(sim, reps=2):
    """The machine's parallel capacity right now, without Dask: throughput of two coneatt-sim
    runs at once over one at a time (the same 20 kHz x 30 s run). On 2 free cores about 2; what
    the campaign's own speed-up is to be compared with."""
    import subprocess
    argv = [sim, "--rate-hz", "20000", "--duration-s", "30", "--spin-dps", "20000",
            "--correction", "paper", "--precision", "f32"]
    one = pair = 0.0
    for _ in range(reps):
        t = time.perf_counter()
        subprocess.run(argv, stdout=subprocess.DEVNULL, check=True)
        one += time.perf_counter() - t
        t = time.perf_counter()
        ps = [subprocess.Popen(argv, stdout=subprocess.DEVNULL) for _ in range(2)]
        for p in ps:
            p.wait()
        pair += time.perf_counter() - t
    return 2.0 * one / pair


def _one_campaign(sim, spec, work, workers, tag, cluster_kind="local"):
    from distributed import get_task_stream
    if cluster_kind == "sessions":
        cluster = SessionCluster(work, workers, tag)
        try:
            client, _ = mc.connect(scheduler=cluster.address)
        except Exception:
            cluster.close()
            raise
    else:
        client, cluster = mc.connect(workers=workers)
    try:
        client.wait_for_workers(workers, timeout=120)
        # warm-up: one task per worker (imports, first fork), not timed
        client.gather([client.submit(mc.sim_flags, sim, pure=False) for _ in range(workers)])
        done = {}
        j = mc.Journal(os.path.join(work, "j%s" % tag), mc.spec_hash(spec), True)
        cpu0 = sum(client.run(_cpu_seconds).values())
        load = os.getloadavg()[0]
        with get_task_stream(client) as ts:
            t = time.perf_counter()
            mc.run_campaign(spec, done, j, client, progress=False)
            dt = time.perf_counter() - t
        cpu = sum(client.run(_cpu_seconds).values()) - cpu0
        j.close()
        occ = _occupancy(ts.data, dt)
    finally:
        client.close()
        cluster.close()
    return done, {"seconds": dt, "runs_per_s": CAMPAIGN_RUNS / dt, "cpu_seconds": cpu,
                  "cpus_used": cpu / dt, "cpu_s_per_run": cpu / CAMPAIGN_RUNS,
                  "occupancy": occ, "loadavg_1min": load}


def bench_campaign(sim, rounds=CAMPAIGN_ROUNDS, cluster_kind="local"):
    """1 and 2 workers in the order 1, 2, 2, 1, ... (rounds pairs: a load that drifts during the
    measurement weighs on both alike); the figures per worker count are the means."""
    work = tempfile.mkdtemp(prefix="coneatt-bench-mc-")
    try:
        spec_path = os.path.join(work, "bench.toml")
        with open(spec_path, "w") as f:
            f.write(CAMPAIGN_TOML % CAMPAIGN_RUNS)
        spec = mc.load_spec(spec_path, sim)
        res = {"runs": CAMPAIGN_RUNS, "sims_per_run": 2, "rounds": [], "per_workers": {},
               "cluster": cluster_kind}
        tables = {}
        order = []
        for r in range(rounds):
            order += [1, 2] if r % 2 == 0 else [2, 1]
        for k, workers in enumerate(order):
            done, fig = _one_campaign(sim, spec, work, workers, "%d-%d" % (k, workers),
                                      cluster_kind)
            fig["workers"] = workers
            fig["raw_pair_speedup"] = _raw_pair_speedup(sim)
            res["rounds"].append(fig)
            table = mc.table_csv(spec, mc.sorted_rows(spec, done))
            assert tables.setdefault(workers, table) == table   # reproducible
        assert tables[1] == tables[2]               # the same table whatever the cluster
        for workers in (1, 2):
            rs = [f for f in res["rounds"] if f["workers"] == workers]
            agg = {key: statistics.mean(f[key] for f in rs)
                   for key in ("seconds", "runs_per_s", "cpu_seconds", "cpus_used",
                               "cpu_s_per_run", "loadavg_1min")}
            agg["occupancy"] = [statistics.mean(f["occupancy"][i] if i < len(f["occupancy"])
                                                else 0.0 for f in rs) for i in range(workers)]
            res["per_workers"][workers] = agg
        r1 = res["per_workers"][1]["runs_per_s"]
        r2 = res["per_workers"][2]["runs_per_s"]
        res["raw_pair_speedup"] = statistics.mean(f["raw_pair_speedup"] for f in res["rounds"])
        res["speedup_2_vs_1"] = r2 / r1
        res["scaling_per_worker"] = r2 / r1 / 2.0
        # what the work itself allows on 2 free cores: both workers as busy as measured, each run
        # costing the CPU time measured with 2 workers instead of 1
        w1, w2 = res["per_workers"][1], res["per_workers"][2]
        res["work_bound_speedup"] = (sum(w2["occupancy"]) / max(w1["occupancy"][0], 1e-9) *
                                     w1["cpu_s_per_run"] / w2["cpu_s_per_run"])
        return res
    finally:
        shutil.rmtree(work, ignore_errors=True)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--sim", default="build/host/coneatt-sim")
    p.add_argument("--out", default="build/bench/python.json")
    p.add_argument("--campaign-only", action="store_true", help="skip the binding rows")
    p.add_argument("--rounds", type=int, default=CAMPAIGN_ROUNDS,
                   help="campaign pairs (1 and 2 workers), alternated 1,2,2,1,...")
    p.add_argument("--cluster", choices=("local", "sessions"), default="local",
                   help="local: a LocalCluster (tools/montecarlo's default); sessions: dask "
                        "scheduler + workers each in its own session (own autogroup)")
    a = p.parse_args()
    load0 = os.getloadavg()[0]
    b = None if a.campaign_only else bench_binding()
    load1 = os.getloadavg()[0]
    c = bench_campaign(os.path.abspath(a.sim), max(1, a.rounds), a.cluster)
    load2 = os.getloadavg()[0]
    res = {"binding": b, "campaign": c, "loadavg_1min": [load0, load1, load2],
           "cpus": os.cpu_count(), "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())}
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    tmp = a.out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(res, f, indent=2)
    os.replace(tmp, a.out)
    if b is not None:
        print_binding(b)
    print_campaign(c)
    print("  load average (1 min) before/between/after: %.2f / %.2f / %.2f on %d CPUs" % (
        load0, load1, load2, os.cpu_count()))
    print("  written: %s" % a.out)
    return 0


def print_binding(b):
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


def print_campaign(c):
    w = c["per_workers"]
    print("== Monte Carlo campaign on %s, %d runs x 2 modes (20 kHz x 30 s), "
          "%d rounds alternated 1,2,2,1" % (
              "a LocalCluster" if c["cluster"] == "local" else
              "dask scheduler + workers, each in its own session", c["runs"],
              len(c["rounds"]) // 2))
    for f in c["rounds"]:
        print("  round: %d worker%s %6.3f runs/s (%.1f s, %.2f CPUs used, busy %s, load %.1f; "
              "2 bare sims at once %.2fx one)" % (
                  f["workers"], " " if f["workers"] == 1 else "s", f["runs_per_s"], f["seconds"],
                  f["cpus_used"], "/".join("%.2f" % o for o in f["occupancy"]),
                  f["loadavg_1min"], f["raw_pair_speedup"]))
    for k in (1, 2):
        print("  %d worker%s %6.3f runs/s (%.1f s wall, %.2f CPU-s per run, %.2f CPUs used, "
              "workers busy %s of the wall time)" % (
                  k, " " if k == 1 else "s", w[k]["runs_per_s"], w[k]["seconds"],
                  w[k]["cpu_s_per_run"], w[k]["cpus_used"],
                  "/".join("%.2f" % o for o in w[k]["occupancy"])))
    print("  2 workers / 1 worker: %.2fx (goal >= 1.8x), scaling per worker %.0f %%" % (
        c["speedup_2_vs_1"], 100 * c["scaling_per_worker"]))
    print("  work-bound speed-up (occupancy x CPU-s per run, what 2 free cores would give): "
          "%.2fx" % c["work_bound_speedup"])
    print("  the machine meanwhile: 2 coneatt-sim at once (no Dask) ran %.2fx one at a time"
          % c["raw_pair_speedup"])


if __name__ == "__main__":
    sys.exit(main())
