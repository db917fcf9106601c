"""Monte Carlo dispersion campaigns of coneatt-sim on Dask distributed (tools/montecarlo).

A campaign spec (TOML) gives the master seed, the number of runs, the correction modes and
precisions to run, and a distribution for every simulator parameter:

    [campaign]
    runs = 300                 # N runs; every run is done once per (precision, mode)
    seed = 20261217            # master seed
    modes = ["none", "paper"]  # values of coneatt-sim --correction
    precisions = ["f32"]       # values of coneatt-sim --precision
    summary_keys = ["max_roll_err_deg"]   # optional; keys of coneatt-sim --json, flattened
    timeout_s = 600            # optional, per simulator run

    [params]                   # name -> coneatt-sim flag: spin_dps -> --spin-dps
    rate_hz = 10000                                      # a bare value: fixed
    spin_dps = { dist = "uniform", low = 3600, high = 36000 }
    scale_x = { dist = "normal", mean = 0.0, sd = 1e-3, clip = [-0.01, 0.01] }
    alpha_deg = { dist = "fixed", value = 5 }
    scenario = { dist = "choice", values = ["S9", "S17"] }

Reproducibility: run i's parameters are drawn from numpy's PCG64 seeded with
SeedSequence([master seed, i]), parameters in sorted name order; the simulator's noise seed is
drawn the same way unless `seed` is a parameter. So a run depends on (master seed, run index)
and the spec alone, wherever and whenever it runs; every (precision, mode) of a run sees the
same parameters and noise.

Parameter names are checked against the flags the simulator binary lists in its --help, so
flags added to coneatt-sim are usable without changing this file. The error keys are read from
its --json output: every number outside "settings", nested names joined by "_"
(max_abs_err_deg.spin -> max_abs_err_deg_spin).
"""
import hashlib
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time

import numpy as np

try:
    import tomllib
except ImportError:  # Python < 3.11
    tomllib = None

RESERVED = {"correction", "precision", "json", "csv", "help"}
DISTS = {"fixed", "uniform", "normal", "choice"}
CAMPAIGN_KEYS = {"runs", "seed", "modes", "precisions", "summary_keys", "timeout_s", "name"}
JOURNAL_SUFFIX = ".journal"
ROLL_KEY = "max_roll_err_deg"
ROLL_FALLBACK = "max_abs_err_deg_spin"
STATS = ("p50", "p95", "p99", "max")


class SpecError(Exception):
    """A bad spec or command line: one line, exit status 2."""


class RunFailed(Exception):
    """One simulator run failed (its one-line reason)."""


# ---- the spec -------------------------------------------------------------------------------
def _num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def sim_flags(sim):
    """The --flags coneatt-sim lists in its --help."""
    try:
        r = subprocess.run([sim, "--help"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True, timeout=60)
    except OSError as e:
        raise SpecError("cannot run the simulator %s: %s" % (sim, e.strerror or e))
    if r.returncode != 0:
        raise SpecError("%s --help failed (exit %d)" % (sim, r.returncode))
    return set(re.findall(r"^\s+--([a-z0-9][a-z0-9-]*)", r.stdout, re.M))


def _check_param(name, p):
    where = "params.%s" % name
    if not isinstance(p, dict):
        if _num(p) or isinstance(p, str):
            return {"dist": "fixed", "value": p}
        raise SpecError("%s: a number, a string or a table with dist = ..." % where)
    d = p.get("dist")
    if d not in DISTS:
        raise SpecError("%s: dist must be one of %s, not %r" % (where, ", ".join(sorted(DISTS)),
                                                                 d))
    allowed = {"fixed": {"value"}, "uniform": {"low", "high"}, "normal": {"mean", "sd", "clip"},
               "choice": {"values"}}[d] | {"dist"}
    extra = set(p) - allowed
    if extra:
        raise SpecError("%s: unknown key(s) %s for dist %s" % (where, ", ".join(sorted(extra)), d))
    if d == "fixed":
        if "value" not in p or not (_num(p["value"]) or isinstance(p["value"], str)):
            raise SpecError("%s: fixed needs value = a number or a string" % where)
    elif d == "uniform":
        if not (_num(p.get("low")) and _num(p.get("high")) and p["low"] <= p["high"]):
            raise SpecError("%s: uniform needs numbers low <= high" % where)
    elif d == "normal":
        if not (_num(p.get("mean")) and _num(p.get("sd")) and p["sd"] >= 0):
            raise SpecError("%s: normal needs numbers mean and sd >= 0" % where)
        c = p.get("clip")
        if c is not None and not (isinstance(c, list) and len(c) == 2 and all(map(_num, c))
                                  and c[0] <= c[1]):
            raise SpecError("%s: clip must be [low, high]" % where)
    elif d == "choice":
        v = p.get("values")
        if not (isinstance(v, list) and v and all(_num(x) or isinstance(x, str) for x in v)):
            raise SpecError("%s: choice needs values = a non-empty list" % where)
    return dict(p)


def load_spec(path, sim, runs=None):
    """The checked spec as a dict (what the workers get). SpecError on any problem."""
    if tomllib is None:
        raise SpecError("this Python has no tomllib (needs 3.11)")
    try:
        with open(path, "rb") as f:
            raw = tomllib.load(f)
    except OSError as e:
        raise SpecError("cannot read %s: %s" % (path, e.strerror or e))
    except tomllib.TOMLDecodeError as e:
        raise SpecError("%s: not valid TOML: %s" % (path, e))
    extra = set(raw) - {"campaign", "params"}
    if extra:
        raise SpecError("%s: unknown table(s) %s (only [campaign] and [params])" % (
            path, ", ".join(sorted(extra))))
    c = raw.get("campaign")
    if not isinstance(c, dict):
        raise SpecError("%s: no [campaign] table" % path)
    extra = set(c) - CAMPAIGN_KEYS
    if extra:
        raise SpecError("campaign: unknown key(s) %s" % ", ".join(sorted(extra)))
    n = c.get("runs") if runs is None else runs
    if not isinstance(n, int) or isinstance(n, bool) or not 1 <= n <= 10_000_000:
        raise SpecError("campaign.runs (or --runs) must be an integer in [1, 10000000], not %r"
                        % (n,))
    seed = c.get("seed")
    if not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed < 2**63:
        raise SpecError("campaign.seed must be an integer in [0, 2**63)")
    modes = c.get("modes", ["none", "paper"])
    precisions = c.get("precisions", ["f32"])
    for key, v in (("modes", modes), ("precisions", precisions)):
        if not (isinstance(v, list) and v and all(isinstance(x, str) and
                                                  re.fullmatch(r"[a-z0-9_]+", x) for x in v)
                and len(set(v)) == len(v)):
            raise SpecError("campaign.%s must be a list of distinct names" % key)
    timeout = c.get("timeout_s", 600)
    if not _num(timeout) or timeout <= 0:
        raise SpecError("campaign.timeout_s must be a positive number")
    params = raw.get("params", {})
    if not isinstance(params, dict):
        raise SpecError("[params] must be a table")
    known = sim_flags(sim)
    checked = {}
    for name in sorted(params):
        flag = name.replace("_", "-")
        if flag in RESERVED:
            raise SpecError("params.%s: set by the campaign (modes, precisions), not a parameter"
                            % name)
        if flag not in known:
            raise SpecError("params.%s: %s has no flag --%s" % (name, os.path.basename(sim),
                                                              flag))
        checked[name] = _check_param(name, params[name])
    keys = c.get("summary_keys")
    if keys is not None and not (isinstance(keys, list) and keys and
                                 all(isinstance(k, str) for k in keys)):
        raise SpecError("campaign.summary_keys must be a list of key names")
    spec = {"name": str(c.get("name", os.path.splitext(os.path.basename(path))[0])),
            "runs": n, "seed": seed, "modes": modes, "precisions": precisions,
            "summary_keys": keys, "timeout_s": float(timeout), "params": checked,
            "sim": os.path.abspath(sim)}
    # for the modes and precisions, ask the simulator now rather than in every worker
    for key, flag in (("modes", "correction"), ("precisions", "precision")):
        for v in spec[key]:
            r = subprocess.run([sim, "--%s" % flag, v, "--duration-s", "0.01", "--rate-hz",
                                "1000"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                               universal_newlines=True, timeout=60)
            if r.returncode == 2:
                raise SpecError("campaign.%s: %s" % (key, (r.stderr.strip().splitlines() or
                                                           ["refused by the simulator"])[-1]))
    return spec


def spec_hash(spec):
    """What a journal must match to be resumed: everything but the number of runs (a larger N
    extends a campaign) and where the simulator lives."""
    d = {k: v for k, v in spec.items() if k not in ("runs", "sim")}
    return hashlib.sha256(json.dumps(d, sort_keys=True).encode()).hexdigest()[:16]


# ---- one run ---------------------------------------------------------------------------------
def draw(spec, run_index):
    """The parameters of run run_index: {name: value}, plus 'seed' (the simulator's noise seed)
    unless the spec fixes it. Depends only on (master seed, run index) and the spec."""
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence([spec["seed"],
                                                                      run_index])))
    out = {}
    for name in sorted(spec["params"]):
        p = spec["params"][name]
        d = p["dist"]
        if d == "fixed":
            v = p["value"]
        elif d == "uniform":
            v = float(rng.uniform(p["low"], p["high"]))
        elif d == "normal":
            v = float(rng.normal(p["mean"], p["sd"]))
            if "clip" in p:
                v = min(max(v, p["clip"][0]), p["clip"][1])
        else:
            v = p["values"][int(rng.integers(len(p["values"])))]
        out[name] = v
    noise_seed = int(rng.integers(0, 2**63))
    out.setdefault("seed", noise_seed)
    return out


def _flag_value(v):
    if isinstance(v, float):
        return repr(v)
    return str(v)


def _flatten(d, prefix, out):
    for k, v in d.items():
        key = prefix + k
        if isinstance(v, dict):
            _flatten(v, key + "_", out)
        elif isinstance(v, bool):
            out[key] = int(v)
        elif isinstance(v, (int, float)):
            out[key] = v
        elif v is None:
            out[key] = None
        elif k in ("name", "run") and prefix == "status_":
            out[key] = v


def sim_keys(result):
    """The error keys of one coneatt-sim --json document, flattened."""
    out = {}
    _flatten({k: v for k, v in result.items()
              if k not in ("settings", "program", "scenario", "paper_table", "error_convention")},
             "", out)
    return out


def run_sim(spec, params, precision, mode):
    """One coneatt-sim run: its flattened keys, or RunFailed."""
    args = [spec["sim"]]
    for name in sorted(params):
        args += ["--" + name.replace("_", "-"), _flag_value(params[name])]
    tmpdir = tempfile.mkdtemp(prefix="coneatt-mc-")
    path = os.path.join(tmpdir, "run.json")     # not created here: coneatt-sim refuses to replace
    try:
        # the temporary file exists (mkstemp): coneatt-sim replaces it only with --force
        args += ["--correction", mode, "--precision", precision, "--json", path, "--force", "yes"]
        try:
            r = subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                               universal_newlines=True, timeout=spec["timeout_s"])
        except subprocess.TimeoutExpired:
            raise RunFailed("coneatt-sim took longer than %g s" % spec["timeout_s"])
        except OSError as e:
            raise RunFailed("cannot run %s: %s" % (spec["sim"], e.strerror or e))
        if r.returncode != 0:
            lines = r.stderr.strip().splitlines()
            raise RunFailed("coneatt-sim exit %d: %s" % (r.returncode,
                                                         lines[-1] if lines else "no message"))
        try:
            with open(path) as f:
                return sim_keys(json.load(f))
        except (OSError, ValueError) as e:
            raise RunFailed("unreadable coneatt-sim JSON: %s" % e)
    finally:
        for f in (path, tmpdir):
            try:
                (os.rmdir if f == tmpdir else os.unlink)(f)
            except OSError:
                pass


def run_task(spec, run_index, attempt):
    """A Dask task: run run_index for every precision and mode. Returns a list of rows. Raises
    RunFailed (the client retries once, then records the run as failed)."""
    params = draw(spec, run_index)
    rows = []
    for precision in spec["precisions"]:
        for mode in spec["modes"]:
            keys = run_sim(spec, params, precision, mode)
            row = {"run": run_index, "precision": precision, "mode": mode, "ok": 1,
                   "error": ""}
            row.update({"param_" + k: v for k, v in params.items()})
            row.update(keys)
            rows.append(row)
    return rows


def failed_rows(spec, run_index, reason):
    params = draw(spec, run_index)
    rows = []
    for precision in spec["precisions"]:
        for mode in spec["modes"]:
            row = {"run": run_index, "precision": precision, "mode": mode, "ok": 0,
                   "error": reason}
            row.update({"param_" + k: v for k, v in params.items()})
            rows.append(row)
    return rows


# ---- journal (resume) ------------------------------------------------------------------------
def read_journal(path, want_hash):
    """{run index: rows} of a journal written for the same spec; None if there is none;
    SpecError if it belongs to another spec. A torn last line (crash while writing) is
    ignored."""
    if not os.path.exists(path):
        return None
    done = {}
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    try:
        head = json.loads(lines[0])
    except ValueError:
        raise SpecError("%s is not a campaign journal" % path)
    if head.get("spec_hash") != want_hash:
        raise SpecError("%s belongs to another spec (hash %s, this spec %s): --force starts "
                        "afresh" % (path, head.get("spec_hash"), want_hash))
    for line in lines[1:]:
        if not line.strip():
            continue
        try:
            rec = json.loads(line)
        except ValueError:
            continue          # torn write
        done[int(rec["run"])] = rec["rows"]
    return done


class Journal:
    def __init__(self, path, spec_h, fresh):
        self.path = path
        if fresh:
            tmp = path + ".tmp"
            with open(tmp, "w", encoding="utf-8") as f:
                f.write(json.dumps({"spec_hash": spec_h, "started": time.time()}) + "\n")
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, path)
        self.f = open(path, "a", encoding="utf-8")

    def add(self, run_index, rows, attempts):
        self.f.write(json.dumps({"run": run_index, "attempts": attempts, "rows": rows},
                                allow_nan=True) + "\n")
        self.f.flush()
        os.fsync(self.f.fileno())

    def close(self):
        self.f.close()


# ---- the table -------------------------------------------------------------------------------
def columns_of(spec, rows):
    first = ["run", "precision", "mode", "ok", "error"]
    params = sorted({k for r in rows for k in r if k.startswith("param_")})
    keys = sorted({k for r in rows for k in r} - set(first) - set(params))
    return first + params + keys


def _cell(v):
    if v is None:
        return ""
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else ("nan" if v != v else ("inf" if v > 0 else
                                                                       "-inf"))
    s = str(v)
    if any(c in s for c in ',"\n'):
        s = '"' + s.replace('"', '""') + '"'
    return s


def sorted_rows(spec, done):
    order_p = {p: i for i, p in enumerate(spec["precisions"])}
    order_m = {m: i for i, m in enumerate(spec["modes"])}
    rows = [r for i in sorted(done) for r in done[i]]
    rows.sort(key=lambda r: (r["run"], order_p[r["precision"]], order_m[r["mode"]]))
    return rows


def atomic_write(path, text_or_fn, binary=False):
    d = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=d)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)          # mkstemp makes 0600; a user's file gets the usual mode
    try:
        with os.fdopen(fd, "wb" if binary else "w") as f:
            if callable(text_or_fn):
                text_or_fn(f)
            else:
                f.write(text_or_fn)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def table_csv(spec, rows):
    cols = columns_of(spec, rows)
    lines = [",".join(cols)]
    for r in rows:
        lines.append(",".join(_cell(r.get(c)) for c in cols))
    return "\n".join(lines) + "\n"


def _column_type(values):
    """"int", "float" or "str" for the Parquet column of these cells (None = missing)."""
    seen = [v for v in values if v is not None]
    if seen and all(isinstance(v, (bool, int)) for v in seen):
        return "int"
    if seen and all(isinstance(v, (bool, int, float)) for v in seen):
        return "float"
    return "str"


def write_parquet(path, spec, rows):
    """The table of table_csv as Parquet (pyarrow, pinned in tools/requirements.txt), with the
    same columns in the same order: whole numbers int64, other numbers float64, text string,
    a missing cell null. Written atomically (temp + rename)."""
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError:
        raise SpecError("--parquet needs pyarrow (tools/deps.sh installs it into .venv)")
    cols = columns_of(spec, rows)
    arrays = {}
    for c in cols:
        values = [r.get(c) for r in rows]
        kind = _column_type(values)
        if kind == "int":
            arrays[c] = pa.array([None if v is None else int(v) for v in values], pa.int64())
        elif kind == "float":
            arrays[c] = pa.array([None if v is None else float(v) for v in values], pa.float64())
        else:
            arrays[c] = pa.array([None if v is None else str(v) for v in values], pa.string())
    table = pa.table(arrays)
    atomic_write(path, lambda f: pq.write_table(table, f), binary=True)


# ---- summary and plots -----------------------------------------------------------------------
def summary_keys(spec, rows):
    have = {k for r in rows for k in r}
    if spec["summary_keys"]:
        missing = [k for k in spec["summary_keys"] if k not in have]
        keys = [k for k in spec["summary_keys"] if k in have]
        return keys, missing
    first = ROLL_KEY if ROLL_KEY in have else ROLL_FALLBACK
    keys = [first] + [k for k in ("max_attitude_err_deg", "max_abs_err_deg_spin",
                                  "max_abs_err_deg_precession", "max_abs_err_deg_nutation")
                      if k in have and k != first]
    return keys, []


def summarise(spec, rows):
    """{key: {(precision, mode): {"n", "failed", p50, p95, p99, max, ratio_*}}}"""
    keys, missing = summary_keys(spec, rows)
    out = {}
    for key in keys:
        per = {}
        for p in spec["precisions"]:
            for m in spec["modes"]:
                sel = [r for r in rows if r["precision"] == p and r["mode"] == m]
                vals = np.array([abs(r[key]) for r in sel if r["ok"] and r.get(key) is not None
                                 and isinstance(r.get(key), (int, float))], dtype=float)
                vals = vals[np.isfinite(vals)]
                st = {"n": int(len(vals)), "failed": sum(1 for r in sel if not r["ok"])}
                if len(vals):
                    q = np.percentile(vals, [50, 95, 99])
                    st.update(p50=float(q[0]), p95=float(q[1]), p99=float(q[2]),
                              max=float(vals.max()))
                per[(p, m)] = st
        for (p, m), st in per.items():
            base = per.get((p, "none"))
            for s in STATS:
                if base and s in st and base.get(s):
                    st["ratio_" + s] = st[s] / base[s]
        out[key] = per
    return out, missing


def format_summary(spec, summ, nruns, nfailed):
    lines = ["campaign %s: %d runs x %d mode(s) x %d precision(s), master seed %d, %d run(s) "
             "failed" % (spec["name"], nruns, len(spec["modes"]), len(spec["precisions"]),
                         spec["seed"], nfailed)]
    for key, per in summ.items():
        alias = " -- the roll error (this coneatt-sim writes no %s)" % ROLL_KEY \
            if key == ROLL_FALLBACK and ROLL_KEY not in summ else ""
        lines.append("")
        lines.append("|%s| (deg)%s" % (key, alias))
        lines.append("%-6s %-9s %5s %12s %12s %12s %12s   %s" % (
            "prec", "mode", "n", "p50", "p95", "p99", "max", "ratio to none p50/p95/p99/max"))
        for (p, m), st in per.items():
            if "p50" not in st:
                lines.append("%-6s %-9s %5d %12s" % (p, m, st["n"], "no data"))
                continue
            ratio = "/".join("%.3g" % st["ratio_" + s] if ("ratio_" + s) in st else "-"
                             for s in STATS)
            lines.append("%-6s %-9s %5d %12.6g %12.6g %12.6g %12.6g   %s" % (
                p, m, st["n"], st["p50"], st["p95"], st["p99"], st["max"],
                ratio if m != "none" else "1"))
    return "\n".join(lines)


def plot(spec, rows, key, cdf_path, hist_path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    groups = []
    for p in spec["precisions"]:
        for m in spec["modes"]:
            v = np.array([abs(r[key]) for r in rows if r["precision"] == p and r["mode"] == m
                          and r["ok"] and isinstance(r.get(key), (int, float))], dtype=float)
            v = v[np.isfinite(v)]
            if len(v):
                groups.append(("%s %s" % (m, p), np.sort(v)))
    pos = np.concatenate([g[1][g[1] > 0] for g in groups]) if groups else np.array([])
    logx = len(pos) > 0 and pos.max() / max(pos.min(), 1e-300) > 100

    def save(fig, path):
        atomic_write(path, lambda f: fig.savefig(f, format="png", dpi=110), binary=True)
        plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for label, v in groups:
        ax.step(v, np.arange(1, len(v) + 1) / len(v), where="post", label=label)
    if logx:
        ax.set_xscale("log")
    ax.set_xlabel("|%s| (deg)" % key)
    ax.set_ylabel("fraction of runs")
    ax.set_title("%s: CDF over %d runs" % (spec["name"], len({r["run"] for r in rows})))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    save(fig, cdf_path)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    if groups:
        if logx:
            lo = max(pos.min(), 1e-12)
            bins = np.logspace(np.log10(lo), np.log10(pos.max()), 40)
            ax.set_xscale("log")
        else:
            allv = np.concatenate([g[1] for g in groups])
            bins = np.linspace(allv.min(), allv.max() if allv.max() > allv.min()
                               else allv.min() + 1.0, 40)
        for label, v in groups:
            ax.hist(v, bins=bins, histtype="step", label=label)
    ax.set_xlabel("|%s| (deg)" % key)
    ax.set_ylabel("runs")
    ax.set_title("%s: histogram" % spec["name"])
    ax.legend()
    save(fig, hist_path)


# ---- the campaign on Dask --------------------------------------------------------------------
def _quiet_dask():
    import logging
    for name in ("distributed", "distributed.client", "distributed.scheduler",
                 "distributed.worker", "distributed.nanny", "distributed.core",
                 "distributed.comm", "tornado", "asyncio"):
        logging.getLogger(name).setLevel(logging.CRITICAL)


def connect(scheduler=None, scheduler_file=None, workers=None, threads_per_worker=1,
            timeout_s=30.0):
    """(Client, LocalCluster or None). An existing cluster by address or scheduler file, else a
    LocalCluster on this machine's cores (one single-threaded worker process per core)."""
    _quiet_dask()
    from distributed import Client, LocalCluster
    if scheduler or scheduler_file:
        what = scheduler or scheduler_file
        if scheduler_file and not os.path.isfile(scheduler_file):
            raise SpecError("scheduler file %s does not exist" % scheduler_file)
        try:
            if scheduler:
                client = Client(scheduler, timeout="%gs" % timeout_s)
            else:
                client = Client(scheduler_file=scheduler_file, timeout="%gs" % timeout_s)
        except (OSError, TimeoutError, ValueError) as e:
            raise SpecError("cannot reach the Dask scheduler %s: %s" % (
                what, str(e).splitlines()[0] if str(e) else type(e).__name__))
        return client, None
    n = workers or os.cpu_count() or 1
    cluster = LocalCluster(n_workers=n, threads_per_worker=threads_per_worker, processes=True,
                           dashboard_address=None, silence_logs=50)
    client = Client(cluster)
    client.run(own_session)
    return client, cluster


def own_session():
    """Moves this (worker) process into a session of its own. With the kernel's autogroup
    scheduling (kernel.sched_autogroup_enabled = 1, the default of many distributions) a busy
    machine's CPU is shared between sessions first: the workers of a LocalCluster, all in the
    session of the command that started them, then share ONE slice however many there are
    (measured: 2 workers 0.99x one worker at load 14 on 2 cores; each in its own session 1.73x,
    `make bench-python`). In its own session each worker gets its slice, as a worker on its own
    core or node. Returns True if it moved (False: already a session/group leader)."""
    try:
        os.setsid()
    except OSError:
        return False
    return True


def run_campaign(spec, done, journal, client, progress=True, out=sys.stderr):
    """Runs every run index of spec not in done (dict, updated in place) on the Dask client.
    Each run is one task (every precision and mode); a task that raises, or whose worker dies
    (Dask then reports it failed), is submitted once more, then recorded as failed. Results go
    to the journal as they come, so an interrupted campaign resumes from it."""
    from distributed import as_completed
    todo = [i for i in range(spec["runs"]) if i not in done]
    if not todo:
        return
    h = spec_hash(spec)
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=spec["runs"], initial=spec["runs"] - len(todo), unit="run",
                   file=out, dynamic_ncols=True, desc="montecarlo")
    meta = {}
    spec_f = spec

    def submit(i, attempt):
        f = client.submit(run_task, spec_f, i, attempt, pure=False, retries=0,
                          key="coneatt-mc-%s-%d-%d" % (h, i, attempt))
        meta[f.key] = (i, attempt)
        return f

    ac = as_completed([submit(i, 0) for i in todo])
    for fut in ac:
        i, attempt = meta.pop(fut.key)
        if i in done:               # already recorded: never count a run twice
            fut.release()
            continue
        if fut.status == "finished":
            try:
                rows = fut.result()
            except Exception as e:  # a result that cannot be fetched counts as a failure
                rows, err = None, e
        else:
            rows, err = None, fut.exception()
        fut.release()
        if rows is None:
            if attempt == 0:
                ac.add(submit(i, 1))
                continue
            reason = str(err).splitlines()[0] if str(err) else type(err).__name__
            rows = failed_rows(spec, i, "%s: %s" % (type(err).__name__, reason))
        done[i] = rows
        journal.add(i, rows, attempt + 1)
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()


# ---- command line ----------------------------------------------------------------------------
DEFAULT_SIM = os.path.join("build", "host", "coneatt-sim")


def default_sim():
    """build/host/coneatt-sim of $CONEATT_REPO (else the current directory), or coneatt-sim in
    $CONEATT_HOST_BUILD when that is set (`make check`: the sanitized build/asan)."""
    build = os.environ.get("CONEATT_HOST_BUILD")
    if build:
        return os.path.join(build, "coneatt-sim")
    return os.path.join(os.environ.get("CONEATT_REPO") or os.getcwd(), DEFAULT_SIM)

HELP_EPILOG = """
Outputs (each written atomically, temp + rename; an existing one is refused unless --force):
  OUTPUT                     the table, CSV: one row per (run, precision, mode) with every
                             parameter (param_*) and every error key of coneatt-sim --json
  OUTPUT stem + _summary.txt the printed summary
  OUTPUT stem + _cdf.png, _hist.png   CDF and histogram of the first summary key per mode
  OUTPUT stem + .parquet     with --parquet: the same table as Parquet (typed columns)
While it runs, OUTPUT + '.journal' holds every finished run; a campaign interrupted (Ctrl-C, a
lost client, a reboot) and started again with the same spec and OUTPUT skips the runs in it
(--runs may grow). It is removed when the table is written. A run that fails, or whose worker
dies, is tried once more, then recorded as failed (ok = 0, error = the reason).

Cluster: --scheduler tcp://HOST:PORT or --scheduler-file FILE (e.g. from `dask scheduler
--scheduler-file`, dask-jobqueue, Kubernetes); without them a LocalCluster with --workers
single-threaded worker processes (default: every core). Every worker needs the coneatt Python
package (`make python` into its venv) and runs the simulator at the same absolute path (the
tree on shared storage, or the same install path on every node).

Exit status: 0 table written (failed runs are in it), 1 runtime failure, 2 bad spec or
command line, unreachable scheduler, existing output without --force.
"""


def parse_args(argv):
    import argparse

    class Parser(argparse.ArgumentParser):
        def error(self, message):          # one line, exit 2 (not argparse's usage block)
            raise SpecError("%s (try --help)" % message)
    p = Parser(
        prog="tools/montecarlo",
        description="Monte Carlo dispersion campaign of coneatt-sim on Dask distributed: draws "
                    "every parameter of run i from (master seed, i), runs each correction mode "
                    "and precision, writes a table and prints p50/p95/p99/max of the roll error "
                    "(and the other keys) per mode with the ratio to 'none'. The spec format is "
                    "in the docstring of coneatt/montecarlo.py and in README.md.",
        epilog=HELP_EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("spec", help="campaign spec (TOML)")
    p.add_argument("-o", "--output", required=True, metavar="FILE.csv", help="the table (CSV)")
    p.add_argument("--runs", type=int, metavar="N", help="number of runs (overrides the spec)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--scheduler", metavar="ADDRESS", help="an existing Dask scheduler")
    g.add_argument("--scheduler-file", metavar="FILE", help="its scheduler file")
    p.add_argument("--connect-timeout", type=float, default=30.0, metavar="S",
                   help="give up reaching the scheduler after S seconds (default 30)")
    p.add_argument("--workers", type=int, metavar="N",
                   help="LocalCluster worker processes (default: the number of cores)")
    p.add_argument("--sim", metavar="PATH", default=None,
                   help="the simulator (default: %s in the repository of tools/montecarlo, "
                        "else in the current directory)" % DEFAULT_SIM)
    p.add_argument("--force", action="store_true",
                   help="replace existing outputs; discard a journal of another spec")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--no-plots", action="store_true", help="write no PNG")
    p.add_argument("--parquet", action="store_true",
                   help="also write the table as Parquet: OUTPUT stem + .parquet (pyarrow)")
    return p.parse_args(argv)


def outputs_of(output):
    stem = output[:-4] if output.lower().endswith(".csv") else output
    return {"table": output, "summary": stem + "_summary.txt", "cdf": stem + "_cdf.png",
            "hist": stem + "_hist.png", "parquet": stem + ".parquet",
            "journal": output + JOURNAL_SUFFIX}


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    sim = a.sim or default_sim()
    if not (os.path.isfile(sim) and os.access(sim, os.X_OK)):
        raise SpecError("no simulator at %s (build it with `make all`, or give --sim)" % sim)
    if a.workers is not None and a.workers < 1:
        raise SpecError("--workers must be at least 1")
    if not a.output.lower().endswith(".csv"):
        raise SpecError("--output must be a .csv file (the table is CSV)")
    outdir = os.path.dirname(os.path.abspath(a.output))
    if not os.path.isdir(outdir):
        raise SpecError("cannot write %s: directory %s does not exist" % (a.output, outdir))
    if a.parquet:
        try:
            import pyarrow.parquet  # noqa: F401 -- before the campaign, not after it
        except ImportError:
            raise SpecError("--parquet needs pyarrow (tools/deps.sh installs it into .venv)")
    spec = load_spec(a.spec, sim, a.runs)
    outs = outputs_of(a.output)
    h = spec_hash(spec)
    kinds = ("table", "summary", "cdf", "hist") + (("parquet",) if a.parquet else ())
    existing = [outs[k] for k in kinds if os.path.exists(outs[k])]
    try:
        done = read_journal(outs["journal"], h)
    except SpecError:
        if not a.force:
            raise
        done = None
    if existing and not a.force and done is None:
        raise SpecError("%s exists (use --force to replace it)" % existing[0])
    fresh = done is None
    done = {} if done is None else {i: r for i, r in done.items() if i < spec["runs"]}
    if not fresh:
        sys.stderr.write("montecarlo: resuming %s: %d of %d runs already done\n" % (
            outs["journal"], len(done), spec["runs"]))
    n_todo = spec["runs"] - len(done)
    t0 = time.time()
    client = cluster = journal = None
    try:
        client, cluster = connect(a.scheduler, a.scheduler_file, a.workers,
                                  timeout_s=a.connect_timeout)
        journal = Journal(outs["journal"], h, fresh)
        nworkers = len(client.scheduler_info().get("workers", {}))
        sys.stderr.write("montecarlo: %d runs to do on %s (%d workers)\n" % (
            spec["runs"] - len(done), "scheduler " + (a.scheduler or a.scheduler_file)
            if (a.scheduler or a.scheduler_file) else "a LocalCluster", nworkers))
        run_campaign(spec, done, journal, client, progress=not a.no_progress)
    finally:
        if journal is not None:
            journal.close()
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
    elapsed = time.time() - t0
    rows = sorted_rows(spec, done)
    atomic_write(outs["table"], table_csv(spec, rows))
    if a.parquet:
        write_parquet(outs["parquet"], spec, rows)
    summ, missing = summarise(spec, rows)
    nfailed = len({r["run"] for r in rows if not r["ok"]})
    text = format_summary(spec, summ, spec["runs"], nfailed)
    if missing:
        text += "\n(summary keys not in the table: %s)" % ", ".join(missing)
    text += "\n\nwall time %.1f s for the %d run(s) done in this session\n" % (elapsed, n_todo)
    atomic_write(outs["summary"], text)
    if not a.no_plots and summ:
        plot(spec, rows, next(iter(summ)), outs["cdf"], outs["hist"])
    os.unlink(outs["journal"])
    sys.stdout.write(text)
    sys.stdout.write("table %s%s, summary %s%s\n" % (
        outs["table"], " and %s" % outs["parquet"] if a.parquet else "", outs["summary"],
        "" if a.no_plots or not summ else
        ", plots %s, %s" % (outs["cdf"], outs["hist"])))
    return 0


def cli(argv=None):
    """tools/montecarlo: main() with one-line errors (exit 2 usage, 1 runtime, 130 Ctrl-C)."""
    try:
        status = main(argv)
    except SpecError as e:
        sys.stderr.write("montecarlo: %s\n" % e)
        status = 2
    except KeyboardInterrupt:
        sys.stderr.write("\nmontecarlo: interrupted; finished runs are kept in the journal, "
                         "start the same command again to resume\n")
        status = 130
    except OSError as e:
        sys.stderr.write("montecarlo: %s\n" % (e.strerror and "%s: %s" % (
            e.filename or "", e.strerror) or e))
        status = 1
    except Exception as e:  # noqa: BLE001 -- one line, never a traceback
        sys.stderr.write("montecarlo: %s: %s\n" % (type(e).__name__,
                                                  str(e).splitlines()[0] if str(e) else ""))
        status = 1
    return status
